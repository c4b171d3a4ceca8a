//! The command-line tool end to end.
//!
//! One test binary for the subject; each file is one part of it.

mod commands;
mod common;
mod misuse;
mod optimize;
mod study;
mod wbv;
