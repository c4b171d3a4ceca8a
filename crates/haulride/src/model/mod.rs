//! The model (second link of the chain, after the inputs and the road):
//! the force elements, resolved parameters of a load case, the 10-DOF equations of
//! motion, static equilibrium and linearised natural frequencies.

pub mod batch;
pub mod elements;
mod equations;
mod equilibrium;
mod linalg;
mod modes;
pub mod params;

pub use equations::{
    state_name, Forces, Inertial, Model, RoadInput, State, DOF_NAMES, N_DOF, N_STATE, STRUT_NAMES,
    TYRE_NAMES,
};
pub use equilibrium::{solve_equilibrium, static_strut_loads, Equilibrium};
pub use modes::{natural_modes, Mode};
pub use params::{Params, StrutParams};
