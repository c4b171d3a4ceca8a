//! Error type of the optimisation module.

use thiserror::Error;

/// Everything that can go wrong when configuring or running an optimiser,
/// evaluating a problem or computing an indicator. Each message is a sentence
/// naming the input, the offending value and what is allowed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OptimError {
    /// A field of an algorithm configuration is out of range.
    #[error("optimiser setting `{field}` is {value}, but it must be {allowed}.")]
    InvalidConfig {
        /// Name of the configuration field, e.g. `pop_size`.
        field: &'static str,
        /// The rejected value, formatted.
        value: String,
        /// What would have been accepted.
        allowed: &'static str,
    },
    /// The problem reports a dimension that cannot be optimised.
    #[error("the problem has {what} = {value}, but it must be at least 1.")]
    InvalidDimension {
        /// `n_var` or `n_obj`.
        what: &'static str,
        /// The reported value.
        value: usize,
    },
    /// `bounds()` returned a different number of entries than `n_var()`.
    #[error("the problem returned {got} bounds, but it has n_var = {expected}; give one (lower, upper) pair per variable.")]
    BoundsCount {
        /// `n_var()`.
        expected: usize,
        /// Length of `bounds()`.
        got: usize,
    },
    /// A variable's bounds are not finite or not increasing.
    #[error("the bounds of variable {index} are ({lower}, {upper}), but both must be finite with lower < upper.")]
    InvalidBounds {
        /// Index of the variable.
        index: usize,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A decision vector handed to the problem has the wrong length.
    #[error("decision vector {index} has {got} entries, but the problem has n_var = {expected}.")]
    DecisionLength {
        /// Index of the vector in the batch.
        index: usize,
        /// `n_var()`.
        expected: usize,
        /// Length of the vector.
        got: usize,
    },
    /// `evaluate_batch` returned a different number of evaluations.
    #[error("the problem returned {got} evaluations for a batch of {expected} decision vectors; return exactly one per vector, in the same order.")]
    EvaluationCount {
        /// Batch size.
        expected: usize,
        /// Number of returned evaluations.
        got: usize,
    },
    /// One evaluation is malformed (wrong objective count, NaN, negative violation, ...).
    #[error("evaluation {index} of the batch is invalid: {reason}.")]
    InvalidEvaluation {
        /// Index in the batch.
        index: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// A saved optimiser state does not fit the configuration or the problem.
    #[error("the optimiser state does not fit: {reason}.")]
    StateMismatch {
        /// What does not fit.
        reason: String,
    },
    /// Input of an indicator or of a normalisation is malformed.
    #[error("invalid input to {indicator}: {reason}.")]
    InvalidIndicatorInput {
        /// Name of the indicator or helper (`hypervolume`, `IGD`, ...).
        indicator: &'static str,
        /// What is wrong with it.
        reason: String,
    },
}
