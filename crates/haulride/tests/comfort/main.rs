//! ISO 2631-1 whole-body vibration.
//!
//! One test binary for the subject; each file is one part of it.

mod advise;
mod evaluate;
mod exposure;
mod filter_accuracy;
mod log;
mod spine;
mod streaming;
mod weighting_tables;
