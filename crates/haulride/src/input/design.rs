//! The eight strut parameters of the optimisation (docs/model.md Section 8, paper
//! Section 3.2) as a design: read from JSON, applied to a truck.

use crate::error::{Error, Result};
use crate::input::truck::TruckSpec;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Names of the eight decision variables, in optimiser order, as JSON keys.
pub const DESIGN_KEYS: [&str; 8] = [
    "P_g0f_kpa",
    "P_g0r_kpa",
    "V_g0f_l",
    "V_g0r_l",
    "D_ballf_mm",
    "D_ballr_mm",
    "D_dvf_mm",
    "D_dvr_mm",
];

/// A suspension design; `None` keeps the truck file's value.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Design {
    /// Front gas pressure fully extended (kPa).
    pub P_g0f_kpa: Option<f64>,
    /// Rear gas pressure fully extended (kPa).
    pub P_g0r_kpa: Option<f64>,
    /// Front gas volume fully extended (L).
    pub V_g0f_l: Option<f64>,
    /// Rear gas volume fully extended (L).
    pub V_g0r_l: Option<f64>,
    /// Front check-valve ball diameter (mm).
    pub D_ballf_mm: Option<f64>,
    /// Rear check-valve ball diameter (mm).
    pub D_ballr_mm: Option<f64>,
    /// Front damping-valve orifice diameter (mm).
    pub D_dvf_mm: Option<f64>,
    /// Rear damping-valve orifice diameter (mm).
    pub D_dvr_mm: Option<f64>,
}

impl Design {
    /// A complete design from the optimiser's vector (order of [`DESIGN_KEYS`]).
    pub fn from_vector(x: &[f64; 8]) -> Design {
        Design {
            P_g0f_kpa: Some(x[0]),
            P_g0r_kpa: Some(x[1]),
            V_g0f_l: Some(x[2]),
            V_g0r_l: Some(x[3]),
            D_ballf_mm: Some(x[4]),
            D_ballr_mm: Some(x[5]),
            D_dvf_mm: Some(x[6]),
            D_dvr_mm: Some(x[7]),
        }
    }

    /// The truck's own (reference) design, all eight values filled in.
    pub fn of_truck(truck: &TruckSpec) -> [f64; 8] {
        let (f, r) = (&truck.strut.front, &truck.strut.rear);
        [
            f.P_g0_kpa,
            r.P_g0_kpa,
            f.V_g0_l,
            r.V_g0_l,
            f.D_ball_mm,
            r.D_ball_mm,
            f.D_dv_mm,
            r.D_dv_mm,
        ]
    }

    /// Reads a design JSON file (keys of [`DESIGN_KEYS`], all optional).
    pub fn from_file(path: &Path) -> Result<Design> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        serde_json::from_str(&text).map_err(|e| Error::Parse {
            file: path.display().to_string(),
            message: format!(
                "{e} (a design is a JSON object with any of the keys {})",
                DESIGN_KEYS.join(", ")
            ),
        })
    }

    /// The truck with this design's values put into its struts, checked like
    /// a truck file (so e.g. `D_ball >= D_cvmax` is reported with `source`).
    pub fn apply(&self, truck: &TruckSpec, source: &str) -> Result<TruckSpec> {
        let mut t = truck.clone();
        let set = |dst: &mut f64, v: Option<f64>| {
            if let Some(v) = v {
                *dst = v;
            }
        };
        set(&mut t.strut.front.P_g0_kpa, self.P_g0f_kpa);
        set(&mut t.strut.rear.P_g0_kpa, self.P_g0r_kpa);
        set(&mut t.strut.front.V_g0_l, self.V_g0f_l);
        set(&mut t.strut.rear.V_g0_l, self.V_g0r_l);
        set(&mut t.strut.front.D_ball_mm, self.D_ballf_mm);
        set(&mut t.strut.rear.D_ball_mm, self.D_ballr_mm);
        set(&mut t.strut.front.D_dv_mm, self.D_dvf_mm);
        set(&mut t.strut.rear.D_dv_mm, self.D_dvr_mm);
        crate::input::truck::validate(&t, source)?;
        Ok(t)
    }

    /// The eight values of this design with gaps filled from `truck`.
    pub fn resolved(&self, truck: &TruckSpec) -> [f64; 8] {
        let base = Design::of_truck(truck);
        let own = [
            self.P_g0f_kpa,
            self.P_g0r_kpa,
            self.V_g0f_l,
            self.V_g0r_l,
            self.D_ballf_mm,
            self.D_ballr_mm,
            self.D_dvf_mm,
            self.D_dvr_mm,
        ];
        let mut x = base;
        for (xi, o) in x.iter_mut().zip(own) {
            if let Some(v) = o {
                *xi = v;
            }
        }
        x
    }
}
