//! One evaluated candidate: a decision vector with its [`Evaluation`].

use serde::{Deserialize, Serialize};

use super::problem::Evaluation;

/// A decision vector `x` together with its evaluation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Individual {
    /// Decision variables, inside the problem's bounds.
    pub x: Vec<f64>,
    /// Objectives, violation and extras of `x`.
    pub evaluation: Evaluation,
}

impl Individual {
    /// Objective values of this individual.
    pub fn objectives(&self) -> &[f64] {
        &self.evaluation.objectives
    }

    /// `true` when the individual violates no constraint.
    pub fn is_feasible(&self) -> bool {
        self.evaluation.is_feasible()
    }
}
