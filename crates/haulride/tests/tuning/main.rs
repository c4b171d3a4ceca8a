//! The suspension optimisation problem.
//!
//! One test binary for the subject; each file is one part of it.

mod problem;
mod robust;
mod screening;
mod seat;
mod seat_tuning;
