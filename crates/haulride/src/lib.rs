//! # haulride
//!
//! Ride simulation and hydropneumatic-suspension optimisation for haul
//! trucks: the 10-DOF multibody model of a CAT 775 class truck defined in
//! `docs/model.md` (after Silva et al., "A procedure based on multibody
//! dynamics and genetic algorithm to study the influence of the
//! hydropneumatic suspension on the cabin vibration of haul trucks").
//!
//! A study is one chain, and the modules follow it:
//!
//! ```text
//! road -> force elements -> equations of motion -> integrator -> signals
//!      -> metrics -> optimiser -> report
//!
//! input       the truck, the decision variables, load cases,       (feed the chain)
//!             manoeuvres, seed lists
//! road        ISO 8608 realisations and measured profiles, IRI    road
//! model       state layout, force elements, parameters, the one   force elements,
//!             right-hand side, equilibrium, modes                 equations of motion
//! lanes       the number types the equations run on (f64, SIMD, a counting lane)
//! sim         RK4, statistics, time series, seat kinematics       integrator, signals
//! comfort     ISO 2631-1 whole-body vibration, ISO 2631-5 spine   metrics
//! exposure    the driver's exposure map (road x speed x load)     metrics
//! tuning      the optimisation problem, its one evaluator,        optimiser (problem)
//!             held-out roads, key points
//! calibrate   fitting truck and road parameters to measurements   optimiser (truck)
//! paper       the published study end to end, its report          report
//! error       the error type and its kinds (bad input, failed computation)
//! ```
//!
//! The crates of the workspace (`cargo tree -e normal`, workspace crates
//! only):
//!
//! ```text
//! haulride-cli          the `haulride` binary, a thin layer over this library
//! ├── haulride          this crate
//! │   ├── haulride-io       atomic file output
//! │   ├── haulride-optim    the generic optimiser (NSGA-II, indicators, runner)
//! │   │   └── haulride-io
//! │   └── haulride-plot     charts and HTML primitives
//! │       └── haulride-io
//! ├── haulride-io
//! ├── haulride-optim
//! └── haulride-plot
//! haulride-python       the Python package's native module, beside the CLI
//! ├── haulride
//! ├── haulride-io
//! └── haulride-optim
//! ```
#![warn(missing_docs)]
// The equations index parallel fixed-size arrays (strut j, tyre k) the way
// docs/model.md writes them; iterator chains would hide that correspondence.
#![allow(clippy::needless_range_loop)]

pub mod budget;
pub mod calibrate;
pub mod comfort;
pub mod control;
pub mod error;
pub mod exposure;
pub mod input;
pub mod lanes;
pub mod model;
pub mod paper;
pub mod road;
pub mod sim;
pub mod stop;
pub mod tuning;

pub use error::{Error, Result};
