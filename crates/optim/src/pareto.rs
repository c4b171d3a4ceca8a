//! The result of an optimisation: the feasible non-dominated set.

use serde::{Deserialize, Serialize};

use super::dominance::non_dominated_indices;
use super::individual::Individual;

/// Feasible individuals that no other feasible individual of the same set
/// dominates (what pymoo's `Result.opt` holds).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParetoFront {
    /// The members, in the order of the population they came from.
    pub members: Vec<Individual>,
}

impl ParetoFront {
    /// Keeps the feasible, non-dominated individuals of `individuals`;
    /// repeated decision vectors (bitwise equal) are kept once.
    pub fn from_individuals(individuals: &[Individual]) -> Self {
        let feasible: Vec<&Individual> = individuals.iter().filter(|i| i.is_feasible()).collect();
        let objectives: Vec<&[f64]> = feasible.iter().map(|i| i.objectives()).collect();
        let mut members: Vec<Individual> = Vec::new();
        for k in non_dominated_indices(&objectives) {
            let candidate = feasible[k];
            let repeated = members.iter().any(|m| {
                m.x.len() == candidate.x.len()
                    && m.x
                        .iter()
                        .zip(&candidate.x)
                        .all(|(a, b)| a.to_bits() == b.to_bits())
            });
            if !repeated {
                members.push(candidate.clone());
            }
        }
        ParetoFront { members }
    }

    /// Objective vectors of the members.
    pub fn objectives(&self) -> Vec<Vec<f64>> {
        self.members
            .iter()
            .map(|m| m.evaluation.objectives.clone())
            .collect()
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// `true` when no feasible individual was found.
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::Evaluation;

    #[test]
    fn keeps_feasible_non_dominated_once() {
        let ind = |x: f64, o: [f64; 2], v: f64| Individual {
            x: vec![x],
            evaluation: Evaluation {
                objectives: o.to_vec(),
                violation: v,
                extras: vec![],
            },
        };
        let pop = vec![
            ind(0.0, [1.0, 3.0], 0.0),
            ind(1.0, [0.0, 0.0], 0.1), // infeasible, would dominate all
            ind(2.0, [2.0, 2.0], 0.0),
            ind(3.0, [2.0, 4.0], 0.0), // dominated
            ind(0.0, [1.0, 3.0], 0.0), // repeated decision vector
            ind(4.0, [3.0, 1.0], 0.0),
        ];
        let front = ParetoFront::from_individuals(&pop);
        let xs: Vec<f64> = front.members.iter().map(|m| m.x[0]).collect();
        assert_eq!(xs, vec![0.0, 2.0, 4.0]);
        assert_eq!(front.objectives()[1], vec![2.0, 2.0]);
        assert!(ParetoFront::from_individuals(&pop[1..2]).is_empty());
    }
}
