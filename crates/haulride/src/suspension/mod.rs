//! The optimisation problem, the link between the metrics and the
//! optimiser: the paper's multi-objective tuning of the eight strut
//! parameters, with three RMS objectives, the stroke constraint and the
//! key points of a front (docs/model.md Section 8, paper Sections 3-4).

mod batch;
mod campaign;
mod evaluate;
mod keypoints;
mod outputs;
mod problem;

pub use campaign::{KeyPointOutputs, StudyContext, SuspensionStudy, SUSPENSION_PROBLEM};
pub use evaluate::{
    combine, CabinObjective, DesignOutcome, Evaluator, RunCase, TuningScenario, FAILED_RUN_PENALTY,
    NO_EQUILIBRIUM_PENALTY,
};
pub use keypoints::{key_points, FrontMember, KeyPoints, PAPER_E, PAPER_TABLE4};
pub use outputs::{keypoints_json, keypoints_markdown, suspension_columns, TABLE4_ROWS};
pub use problem::{SuspensionProblem, FAILED_OBJECTIVE, OBJECTIVE_NAMES, STROKE_NAMES};
