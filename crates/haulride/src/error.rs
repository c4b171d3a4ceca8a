//! The crate's error type: every failure a user can cause reads as a sentence
//! that names the input, the value and what is allowed.

use std::path::PathBuf;

/// Result alias used throughout haulride.
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong in haulride.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A value in an input (file or command line) is out of its allowed range.
    #[error("{source_name}: `{key}` = {value} is not allowed: {allowed}")]
    InvalidValue {
        /// File name or "command line".
        source_name: String,
        /// The key or option.
        key: String,
        /// The offending value as written.
        value: String,
        /// What would be accepted.
        allowed: String,
    },
    /// A file could not be parsed at all.
    #[error("{file}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// The parser's description.
        message: String,
    },
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// No static equilibrium exists for this truck and load (MODEL.md Section 6).
    #[error("no static equilibrium: {0}")]
    Equilibrium(String),
    /// The integration produced a non-finite state (MODEL.md Section 11).
    #[error("the simulation became non-finite at t = {time_s:.4} s in DOF {dof} ({dof_name}); try a smaller --dt or check the truck file")]
    NonFinite {
        /// Simulated time of the failure.
        time_s: f64,
        /// State index (0..20).
        dof: usize,
        /// MODEL.md name of that state.
        dof_name: String,
    },
    /// A scenario that cannot be run as asked (road too short, duration too short, ...).
    #[error("{0}")]
    Scenario(String),
    /// A road input or generation problem (ISO 8608 module).
    #[error("{0}")]
    Road(#[from] crate::road::RoadError),
    /// A whole-body vibration evaluation or acceleration-log problem
    /// (ISO 2631-1 module).
    #[error("{0}")]
    Comfort(#[from] crate::comfort::ComfortError),
    /// The whole-body vibration of one design's run could not be evaluated.
    #[error("whole-body vibration of {point}: {source}")]
    WholeBody {
        /// The design or measurement point evaluated.
        point: String,
        /// What went wrong.
        #[source]
        source: Box<Error>,
    },
    /// The optimiser rejected a setting or an evaluation.
    #[error(transparent)]
    Optim(#[from] haulride_optim::OptimError),
    /// Running, saving or resuming an optimisation campaign failed.
    #[error(transparent)]
    Run(#[from] haulride_optim::runner::RunError),
    /// A figure or the report could not be drawn.
    #[error(transparent)]
    Plot(#[from] haulride_plot::ReportError),
    /// A value could not be written as JSON.
    #[error("cannot write JSON: {0}")]
    Json(#[from] serde_json::Error),
}

impl From<haulride_io::FileError> for Error {
    fn from(e: haulride_io::FileError) -> Self {
        Error::Io {
            path: e.path,
            source: e.source,
        }
    }
}

impl Error {
    /// Shorthand for [`Error::InvalidValue`].
    pub fn invalid(
        source_name: impl Into<String>,
        key: impl Into<String>,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        Error::InvalidValue {
            source_name: source_name.into(),
            key: key.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }

    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}
