//! # haulride
//!
//! Ride simulation and hydropneumatic-suspension optimisation for haul
//! trucks: the 10-DOF multibody model of a CAT 775 class truck described in
//! `docs/model.md` (after Silva et al., "A procedure based on multibody
//! dynamics and genetic algorithm to study the influence of the
//! hydropneumatic suspension on the cabin vibration of haul trucks").
//!
//! Data flow one way along the chain, and the modules mirror it:
//!
//! ```text
//! input (truck, design, load, manoeuvre)
//!   -> road (ISO 8608 profiles, files)
//!   -> model (force elements, parameters, equations of motion, equilibrium)
//!   -> lanes (the arithmetic the equations run on: f64 or SIMD lanes)
//!   -> sim (RK4 integration, statistics, time series, seat signal)
//!   -> comfort (ISO 2631-1 whole-body vibration)
//!   -> suspension (the eight-parameter optimisation problem, key points)
//!   -> paper (the published study end to end, its report)
//! ```
//!
//! The generic optimiser is the crate `haulride-optim`, the charts and
//! HTML primitives are `haulride-plot`, atomic file output is
//! `haulride-io`; the command-line tool `haulride` (crate `haulride-cli`)
//! is a thin layer over this library.
#![warn(missing_docs)]
// The equations index parallel fixed-size arrays (strut j, tyre k) the way
// docs/model.md writes them; iterator chains would hide that correspondence.
#![allow(clippy::needless_range_loop)]

pub mod calibrate;
pub mod comfort;
pub mod error;
pub mod input;
pub mod lanes;
pub mod model;
pub mod paper;
pub mod road;
pub mod sim;
pub mod suspension;

pub use error::{Error, Result};
