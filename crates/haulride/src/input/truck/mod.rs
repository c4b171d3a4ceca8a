//! Truck descriptions: the TOML format, its strict parsing and range checks,
//! and the built-in CAT 775 preset (embedded from `presets/cat775.toml`).
//!
//! The format is documented in `docs/truck-format.md`.

mod seat;
mod spec;
mod validate;

pub use seat::{OccupantModel, SeatSetting, SeatSpec, SeatSpring};

pub use spec::{
    Axles, Cabin, Chassis, Geometry, Hydraulics, OptimisationBounds, Payload, StrutSpec, Struts,
    TruckSpec, Tyre,
};
pub use validate::{check_seat, validate, validate_strut};

use crate::error::{Error, Result};
use std::path::Path;

/// The CAT 775 preset as shipped (docs/model.md Section 10, calibrated as
/// described in `docs/calibration.md`).
pub const CAT775_TOML: &str = include_str!("../../../../../presets/cat775.toml");

impl TruckSpec {
    /// Parses and checks a truck description; `source` names it in errors.
    pub fn from_toml_str(text: &str, source: &str) -> Result<TruckSpec> {
        let spec: TruckSpec = toml::from_str(text).map_err(|e| Error::Parse {
            file: source.to_string(),
            message: e.to_string().trim_end().replace('\n', "\n  "),
        })?;
        validate(&spec, source)?;
        Ok(spec)
    }

    /// Reads, parses and checks a truck file.
    pub fn from_file(path: &Path) -> Result<TruckSpec> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        TruckSpec::from_toml_str(&text, &path.display().to_string())
    }

    /// The built-in CAT 775 preset.
    pub fn cat775() -> TruckSpec {
        TruckSpec::from_toml_str(CAT775_TOML, "preset cat775.toml")
            .expect("the embedded CAT 775 preset is valid (checked by tests)")
    }

    /// Serialises back to TOML (e.g. to show a user the preset as a template).
    pub fn to_toml_string(&self) -> String {
        toml::to_string_pretty(self).unwrap_or_default()
    }
}
