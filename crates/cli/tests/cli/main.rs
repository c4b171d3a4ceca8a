//! The command-line tool end to end.
//!
//! One test binary for the subject; each file is one part of it.

mod commands;
mod common;
mod optimize;
mod robust;
mod study;
mod wbv;
