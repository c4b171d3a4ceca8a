//! The command-line tool end to end.
//!
//! One test binary for the subject; each file is one part of it.

mod advise;
mod calibrate;
mod commands;
mod common;
mod control;
mod control_study;
mod exposure;
mod interrupts;
mod misuse;
mod optimize;
mod readme_maps;
mod reliability;
mod resume;
mod road_files;
mod robust;
mod screening;
mod seat_tuning;
mod spine;
mod study;
mod wbv;
