//! The paper's validation (`docs/model.md`, "Scenarios"; paper Section 2.4
//! and Table 3): RMS strut gas pressures of the empty truck at 30 km/h and
//! the loaded truck at 20 km/h, against the paper's model and measurements.

use crate::error::Result;
use crate::input::load::LoadCase;
use crate::input::manoeuvre::{DrivingProfile, Manoeuvres};
use crate::input::truck::TruckSpec;
use crate::sim::scenario::{generated_road, road_length_for, Prepared, PAPER_GD0};
use crate::sim::DEFAULT_DT;
use serde::{Deserialize, Serialize};

/// The paper's Table 3: `(strut, empty model, empty measured, loaded model,
/// loaded measured)` RMS gas pressures in kPa.
pub const PAPER_TABLE3: [(&str, f64, f64, f64, f64); 4] = [
    ("FL", 4644.0, 4767.0, 8518.0, 6626.0),
    ("FR", 4526.0, 3834.0, 8464.0, 8560.0),
    ("RL", 2690.0, 2170.0, 11532.0, 15775.0),
    ("RR", 2658.0, 2514.0, 11359.0, 6117.0),
];

/// One strut's row of the validation table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationStrut {
    /// Strut name.
    pub name: String,
    /// Our RMS gas pressure (kPa).
    pub gas_pressure_rms_kpa: f64,
    /// The paper's model value (kPa).
    pub paper_model_kpa: f64,
    /// The paper's measured value (kPa).
    pub paper_measured_kpa: f64,
}

/// One load case of the validation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationCase {
    /// `empty` or `loaded`.
    pub load: String,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// The four struts.
    pub struts: Vec<ValidationStrut>,
}

/// The validation scenario's definition (docs/model.md Section 8).
#[derive(Clone, Copy, Debug)]
pub struct ValidationScenario {
    /// Duration of each run (s).
    pub duration: f64,
    /// Road level (m^3).
    pub gd0: f64,
    /// Integration step (s).
    pub dt: f64,
}

impl Default for ValidationScenario {
    fn default() -> Self {
        ValidationScenario {
            duration: 100.0,
            gd0: PAPER_GD0,
            dt: DEFAULT_DT,
        }
    }
}

/// Runs the validation for one seed: empty at 30 km/h and loaded (64 t) at
/// 20 km/h, constant speed, one road realisation for both.
pub fn validate(
    truck: &TruckSpec,
    seed: u64,
    sc: &ValidationScenario,
) -> Result<Vec<ValidationCase>> {
    let cases = [
        (LoadCase::Empty, 30.0, 0usize),
        (LoadCase::Loaded, 20.0, 1usize),
    ];
    let longest = cases
        .iter()
        .map(|c| c.1 / 3.6 * sc.duration)
        .fold(0.0, f64::max);
    let road = generated_road(truck, sc.gd0, seed, road_length_for(longest))?;
    let mut out = vec![];
    for (load, kmh, col) in cases {
        let prepared = Prepared::new(truck, load)?;
        let profile = DrivingProfile::new(kmh / 3.6, sc.duration, Manoeuvres::NONE)?;
        let stats = prepared.run(&road, &profile, sc.dt)?;
        let rms = stats.gas_pressure_rms();
        let struts = PAPER_TABLE3
            .iter()
            .enumerate()
            .map(|(j, row)| ValidationStrut {
                name: row.0.to_string(),
                gas_pressure_rms_kpa: rms[j] / 1e3,
                paper_model_kpa: if col == 0 { row.1 } else { row.3 },
                paper_measured_kpa: if col == 0 { row.2 } else { row.4 },
            })
            .collect();
        out.push(ValidationCase {
            load: load.to_string(),
            speed_kmh: kmh,
            struts,
        });
    }
    Ok(out)
}
