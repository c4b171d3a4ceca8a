//! Errors of the runner: the optimiser's own, file output and checkpoints.

use crate::OptimError;
use haulride_io::FileError;

/// Result alias of the runner.
pub type Result<T> = std::result::Result<T, RunError>;

/// Everything that can go wrong while running, saving or resuming a
/// campaign.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A setting of the run is out of its range.
    #[error("the run's `{field}` = {value} is not allowed: {allowed}")]
    Setting {
        /// The setting (`pop`, `gens`, ...).
        field: &'static str,
        /// The rejected value.
        value: String,
        /// What would be accepted.
        allowed: String,
    },
    /// The algorithm or the problem's evaluation failed.
    #[error(transparent)]
    Optim(#[from] OptimError),
    /// Reading or writing a file failed.
    #[error(transparent)]
    File(#[from] FileError),
    /// A checkpoint could not be used.
    #[error("{file}: {message}")]
    Checkpoint {
        /// The checkpoint file.
        file: String,
        /// What is wrong with it.
        message: String,
    },
}
