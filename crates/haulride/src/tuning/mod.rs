//! The optimisation problem, the link between the metrics and the
//! optimiser: the paper's multi-objective tuning of the eight strut
//! parameters, with three RMS objectives, the stroke constraint and the
//! key points of a front (docs/model.md Section 8, paper Sections 3-4),
//! on one road or over a scenario set with a held-out check.
//!
//! - [`scenario`]: the runs of one scenario and what objective 1 measures;
//! - [`scenario_set`]: sets of scenarios (seeds x road levels x run groups)
//!   and their file format; [`spec`]: how a set is treated (aggregation,
//!   stroke margin, racing);
//! - [`one_road`]: one scenario made ready and the one design evaluation
//!   on it; [`evaluator`]: the evaluator over a set ([`Evaluator`]), of one
//!   scenario for a single road; [`outcome`]: what a design achieves;
//! - [`problem`]: the optimiser's view ([`TuningProblem`]);
//!   [`controlled`]: the same with controlled struts, the controller's
//!   parameters tuned with the eight ([`ControlledProblem`]); [`seated`]:
//!   the same with the driver's seat tuned with the eight
//!   ([`SeatedProblem`], its key points in [`seated_outputs`]); [`campaign`]:
//!   the study around it, its checkpoint context and key points;
//! - [`screening`]: the search at a coarser step, its front confirmed at
//!   the scenarios' own step;
//! - [`holdout`], [`keypoints`], [`outputs`]: held-out validation, the key
//!   points R, E, O, A, B, C and the text outputs.

pub mod aggregate;
pub mod campaign;
pub mod controlled;
pub mod controlled_outputs;
pub mod evaluator;
pub mod holdout;
pub mod keypoints;
pub mod one_road;
pub mod outcome;
pub mod outputs;
pub mod problem;
pub mod scenario;
pub mod scenario_set;
pub mod screening;
pub mod seated;
pub mod seated_outputs;
pub mod spec;

pub use aggregate::Aggregate;
pub use campaign::{
    front_holdout, KeyPointOutputs, StudyContext, TuningStudy, DEFAULT_HOLDOUT_FRONT,
    MAX_HOLDOUT_FRONT, SUSPENSION_PROBLEM,
};
pub use controlled::{
    evaluate_controlled_set, ControlKind, ControlTuning, ControlledDesignOutcome,
    ControlledProblem, DEFAULT_MAX_POWER_KW,
};
pub use evaluator::{EvalMode, Evaluator};
pub use holdout::{
    attach_roads, mean_sd, point_roads, road_summaries, roads_markdown, ControlSummary,
    ObjectiveStats, PointRoads, RoadRow, RoadSummary, SeatSummary,
};
pub use keypoints::{key_points, FrontMember, KeyPoints, PAPER_E, PAPER_TABLE4};
pub use one_road::{combine, RoadScenario};
pub use outcome::{
    band_excursion_mm, ControlValue, DesignOutcome, ScenarioValue, SeatValue, FAILED_RUN_PENALTY,
    NO_EQUILIBRIUM_PENALTY,
};
pub use outputs::{keypoints_json, keypoints_markdown, tuning_columns, TABLE4_ROWS};
pub use problem::{
    finite_evaluation, outside_validity, TuningProblem, FAILED_OBJECTIVE, OBJECTIVE_NAMES,
    STROKE_NAMES, VALIDITY_PENALTY,
};
pub use scenario::{CabinObjective, RunCase, TuningScenario};
pub use scenario_set::{
    check_disjoint, default_holdout_seeds, ScenarioLabel, ScenarioSet, DEFAULT_HOLDOUT_COUNT,
    HOLDOUT_FIRST_SEED, MAX_SCENARIOS,
};
pub use screening::{
    check_screen_step_ms, ScreeningProblem, ScreeningReport, MAX_SCREEN_STEP_MS, MIN_SCREEN_STEP_MS,
};
pub use seated::{
    SeatTuning, SeatedDesignOutcome, SeatedProblem, SEAT_EXTRA_NAMES, SEAT_VARIABLES,
};
pub use spec::{ScenarioSpec, MAX_MARGIN_MM, SEVERAL_SCENARIOS_MARGIN_MM};
