//! The force elements of docs/model.md Section 3, each a small value type with a
//! closed-form force law. They know nothing about the vehicle: the vehicle
//! model computes their deflections and applies their forces.

mod cabin_mount;
mod end_stop;
mod gas_spring;
mod orifice_damper;
mod tyre;

pub use cabin_mount::CabinMount;
pub use end_stop::EndStop;
pub use gas_spring::{GasSpring, GasState};
pub use orifice_damper::OrificeDamper;
pub use tyre::Tyre;
