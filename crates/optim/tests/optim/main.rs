//! The optimiser on its test problems.
//!
//! One test binary for the subject; each file is one part of it.

mod convergence;
mod indicators;
mod nsga2;
mod nsga3;
mod surrogate;
