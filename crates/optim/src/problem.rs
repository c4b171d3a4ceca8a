//! What is optimised: the batch-first [`Problem`] interface and its
//! [`Evaluation`] (pymoo's `core/problem.py`: objectives `F` and constraint
//! values `G` come back side by side for a whole population).

use serde::{Deserialize, Serialize};

use super::error::OptimError;

/// A multi-objective minimisation problem over a box of real variables.
///
/// The unit of work is a *batch*: [`Problem::evaluate_batch`] receives all
/// decision vectors of one generation and may evaluate them in parallel
/// (e.g. with rayon's `par_iter`), as long as it returns the evaluations in
/// the order of the inputs and each evaluation depends only on its own
/// decision vector. The optimiser draws no random numbers inside this call,
/// so results are bitwise independent of the number of threads used.
pub trait Problem: Sync {
    /// Number of decision variables.
    fn n_var(&self) -> usize;
    /// Number of objectives (all minimised).
    fn n_obj(&self) -> usize;
    /// Number of inequality constraints `g_j(x) <= 0` (informational; the
    /// optimiser only uses the aggregated [`Evaluation::violation`]).
    fn n_constr(&self) -> usize {
        0
    }
    /// Per-variable `(lower, upper)` bounds; finite with `lower < upper`.
    fn bounds(&self) -> Vec<(f64, f64)>;
    /// Evaluates every decision vector of `xs`; the result has the same
    /// length and order as `xs`. Each `xs[i]` has `n_var()` entries when the
    /// call comes from the optimiser (see [`evaluate_population`]).
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation>;
}

/// The outcome of evaluating one decision vector.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Objective values, all minimised; `n_obj()` finite entries.
    pub objectives: Vec<f64>,
    /// Aggregated constraint violation, finite and `>= 0`; `0` means
    /// feasible. See [`aggregate_violation`].
    pub violation: f64,
    /// Auxiliary outputs carried along unchanged (e.g. strut strokes);
    /// finite, any length.
    pub extras: Vec<f64>,
}

impl Evaluation {
    /// A feasible evaluation without extras.
    pub fn new(objectives: Vec<f64>) -> Self {
        Evaluation {
            objectives,
            violation: 0.0,
            extras: Vec::new(),
        }
    }

    /// An evaluation whose violation is aggregated from constraint values
    /// `g_j(x) <= 0` with [`aggregate_violation`].
    pub fn with_constraints(objectives: Vec<f64>, g: &[f64]) -> Self {
        Evaluation {
            objectives,
            violation: aggregate_violation(g),
            extras: Vec::new(),
        }
    }

    /// The same evaluation carrying `extras`.
    pub fn with_extras(mut self, extras: Vec<f64>) -> Self {
        self.extras = extras;
        self
    }

    /// `true` when the violation is zero.
    pub fn is_feasible(&self) -> bool {
        self.violation <= 0.0
    }
}

/// Aggregated violation of constraints written as `g_j(x) <= 0`: the sum of
/// the positive parts, `sum_j max(g_j, 0)` (Deb 2000, "An efficient
/// constraint handling method for genetic algorithms", eq. 5, without
/// normalisation: scale the `g_j` beforehand if they have different units).
/// A NaN constraint value makes the result NaN, which the optimiser rejects,
/// so a failed constraint computation is never mistaken for feasibility.
pub fn aggregate_violation(g: &[f64]) -> f64 {
    let mut sum = 0.0;
    for &gj in g {
        // Positive values add up; NaN is carried into the sum.
        if gj > 0.0 || gj.is_nan() {
            sum += gj;
        }
    }
    sum
}

/// The problem's bounds, checked: at least one variable and one objective,
/// one finite `(lower, upper)` pair with `lower < upper` per variable.
pub fn validated_bounds<P: Problem + ?Sized>(problem: &P) -> Result<Vec<(f64, f64)>, OptimError> {
    let n_var = problem.n_var();
    if n_var == 0 {
        return Err(OptimError::InvalidDimension {
            what: "n_var",
            value: 0,
        });
    }
    if problem.n_obj() == 0 {
        return Err(OptimError::InvalidDimension {
            what: "n_obj",
            value: 0,
        });
    }
    let bounds = problem.bounds();
    if bounds.len() != n_var {
        return Err(OptimError::BoundsCount {
            expected: n_var,
            got: bounds.len(),
        });
    }
    for (index, &(lower, upper)) in bounds.iter().enumerate() {
        if !(lower.is_finite() && upper.is_finite() && lower < upper) {
            return Err(OptimError::InvalidBounds {
                index,
                lower,
                upper,
            });
        }
    }
    Ok(bounds)
}

/// Evaluates `xs` with [`evaluate_population`] and pairs each decision
/// vector with its evaluation, in order.
pub fn evaluate_individuals<P: Problem + ?Sized>(
    problem: &P,
    xs: Vec<Vec<f64>>,
) -> Result<Vec<crate::Individual>, OptimError> {
    let evaluations = evaluate_population(problem, &xs)?;
    Ok(xs
        .into_iter()
        .zip(evaluations)
        .map(|(x, evaluation)| crate::Individual { x, evaluation })
        .collect())
}

/// Evaluates a batch through [`Problem::evaluate_batch`] and checks the
/// answer: every input has `n_var()` entries (checked before the call), one
/// evaluation per input comes back, each with `n_obj()` finite objectives, a
/// finite non-negative violation and finite extras.
pub fn evaluate_population<P: Problem + ?Sized>(
    problem: &P,
    xs: &[Vec<f64>],
) -> Result<Vec<Evaluation>, OptimError> {
    let n_var = problem.n_var();
    for (index, x) in xs.iter().enumerate() {
        if x.len() != n_var {
            return Err(OptimError::DecisionLength {
                index,
                expected: n_var,
                got: x.len(),
            });
        }
    }
    let evaluations = problem.evaluate_batch(xs);
    if evaluations.len() != xs.len() {
        return Err(OptimError::EvaluationCount {
            expected: xs.len(),
            got: evaluations.len(),
        });
    }
    let n_obj = problem.n_obj();
    for (index, e) in evaluations.iter().enumerate() {
        check_evaluation(e, n_obj)
            .map_err(|reason| OptimError::InvalidEvaluation { index, reason })?;
    }
    Ok(evaluations)
}

/// Why `e` is not a valid evaluation of a problem with `n_obj` objectives.
pub(crate) fn check_evaluation(e: &Evaluation, n_obj: usize) -> Result<(), String> {
    if e.objectives.len() != n_obj {
        return Err(format!(
            "it has {} objective values, but the problem has n_obj = {n_obj}",
            e.objectives.len()
        ));
    }
    if let Some((j, v)) = e
        .objectives
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite())
    {
        return Err(format!(
            "objective {j} is {v}, but objectives must be finite (map failed evaluations to a large finite violation instead)"
        ));
    }
    if !(e.violation.is_finite() && e.violation >= 0.0) {
        return Err(format!(
            "the constraint violation is {}, but it must be finite and >= 0",
            e.violation
        ));
    }
    if let Some((j, v)) = e.extras.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(format!(
            "extra output {j} is {v}, but extras must be finite"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn violation_sums_positive_parts_and_keeps_nan() {
        assert_eq!(aggregate_violation(&[]), 0.0);
        assert_eq!(aggregate_violation(&[-1.0, 0.0, -3.0]), 0.0);
        assert_eq!(aggregate_violation(&[-1.0, 0.5, 2.0]), 2.5);
        assert!(aggregate_violation(&[-1.0, f64::NAN]).is_nan());
    }

    struct Bad {
        bounds: Vec<(f64, f64)>,
        objective: f64,
        count: usize,
    }

    impl Problem for Bad {
        fn n_var(&self) -> usize {
            2
        }
        fn n_obj(&self) -> usize {
            1
        }
        fn bounds(&self) -> Vec<(f64, f64)> {
            self.bounds.clone()
        }
        fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
            xs.iter()
                .take(self.count)
                .map(|_| Evaluation::new(vec![self.objective]))
                .collect()
        }
    }

    #[test]
    fn bounds_and_evaluations_are_checked() {
        let good = Bad {
            bounds: vec![(0.0, 1.0), (-1.0, 1.0)],
            objective: 1.0,
            count: usize::MAX,
        };
        assert!(validated_bounds(&good).is_ok());
        let xs = vec![vec![0.5, 0.0]; 3];
        assert_eq!(evaluate_population(&good, &xs).unwrap().len(), 3);
        assert!(matches!(
            evaluate_population(&good, &[vec![0.5]]),
            Err(OptimError::DecisionLength { index: 0, .. })
        ));

        let flipped = Bad {
            bounds: vec![(0.0, 1.0), (1.0, 1.0)],
            ..good
        };
        let err = validated_bounds(&flipped).unwrap_err();
        assert!(matches!(err, OptimError::InvalidBounds { index: 1, .. }));
        assert!(err.to_string().contains("variable 1"));

        let nan = Bad {
            bounds: vec![(0.0, 1.0), (0.0, 1.0)],
            objective: f64::NAN,
            count: usize::MAX,
        };
        assert!(matches!(
            evaluate_population(&nan, &xs),
            Err(OptimError::InvalidEvaluation { index: 0, .. })
        ));

        let short = Bad {
            bounds: vec![(0.0, 1.0), (0.0, 1.0)],
            objective: 1.0,
            count: 2,
        };
        assert!(matches!(
            evaluate_population(&short, &xs),
            Err(OptimError::EvaluationCount {
                expected: 3,
                got: 2
            })
        ));
    }
}
