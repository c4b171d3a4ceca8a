//! The report, last link of the chain: the paper's whole study in one
//! call. The validation (Table 3, Figures 2 and 3), the optimisation
//! (Figure 4, Table 4), R against O (Figure 5), strut characteristics and
//! whole-body vibration, the driver's exposure map by road class and speed
//! ([`crate::exposure`]), saved as data files and drawn into one
//! self-contained `report.html` (scenarios: docs/model.md Section 8).
//!
//! * [`pipeline`] runs the stages in order ([`run_study`]), reusing the
//!   optimiser's campaign machinery ([`haulride_optim::runner::drive`]) so
//!   that `study`'s `optimize/` directory is exactly what `haulride
//!   optimize` writes, and [`stages`] holds the stages' own simulations;
//! * [`data`] is what is saved and what a report is built from, and
//!   [`saved`] reads it back ([`StudyData::read`]), so
//!   `haulride report --from DIR` recomputes nothing;
//! * [`figures`] draws each figure from plain data;
//! * [`tables`] builds the report's tables, [`explorer`] the interactive
//!   front explorer, and [`report`] assembles the report ([`build_report`]).
//!
//! Output layout (under the study's directory):
//!
//! ```text
//! study.json              metadata, wall times (written last: marks a complete study)
//! validation.json         Table 3
//! validation_series.json  validation time histories (road, gas pressures)
//! road_psd.json           Welch PSD of the road
//! optimize/               pareto.csv, evaluations.csv, history.csv, keypoints.json,
//!                         keypoints.md, run.json, checkpoint.json
//! design_series.json      R and O time histories
//! struts.json             strut characteristics of R and O
//! wbv.json                whole-body vibration of R and O
//! exposure/               sweep.json, sweep.csv: the default exposure map of R and O
//! optimize-semi-active/   with --control: the semi-active optimisation (as optimize/)
//! optimize-active/        with --control: the active optimisation (as optimize/)
//! control/                with --control: comparison.json (passive, semi-active and
//!                         active O on the held-out roads, exposure answer, active
//!                         front, controller signals), sweep.json (their exposure map)
//! figures/*.svg (.png)    the figures
//! report.html             the report
//! ```

pub mod advise_section;
pub mod control_section;
pub mod control_stages;
pub mod data;
pub mod explorer;
pub mod figures;
pub mod holdout_section;
pub mod pipeline;
pub mod report;
pub mod saved;
pub mod stages;
pub mod tables;
pub mod validation;

pub use data::StudyData;
pub use pipeline::{run_study, Silent, Stage, StudyObserver, StudyOutcome, StudySettings};
pub use report::{build_report, ReportFiles, FIGURE_STEMS};
