//! The calibration tool (`haulride::calibrate`): target-file errors, the
//! model values against the optimisation and validation code paths, a twin
//! experiment (targets made by the model itself, with noise), the residual
//! table against re-running the calibrated truck, and resume.

#![allow(clippy::needless_range_loop)]

mod common;
mod target_file;
mod twin;
