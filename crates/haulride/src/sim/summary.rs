//! The summary of one run: what `simulate` prints and writes to
//! `summary.json`. Angles and accelerations are about the static
//! equilibrium (docs/model.md Section 1).

use super::Statistics;
use crate::model::{Equilibrium, STRUT_NAMES, TYRE_NAMES};
use serde::Serialize;

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Per-strut figures.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct StrutSummary {
    /// `FL`, `FR`, `RL`, `RR`.
    pub name: String,
    /// RMS of the gas pressure, static level included (kPa, paper Table 3).
    pub gas_pressure_rms_kpa: f64,
    /// Gas pressure at rest (kPa).
    pub static_gas_pressure_kpa: f64,
    /// Stroke at rest (mm, 0 = fully extended).
    pub static_stroke_mm: f64,
    /// Smallest stroke of the run (mm).
    pub stroke_min_mm: f64,
    /// Largest stroke of the run (mm).
    pub stroke_max_mm: f64,
    /// Largest strut force (kN).
    pub peak_force_kn: f64,
    /// Time in the gas low-volume continuation (s).
    pub bottoming_s: f64,
    /// Time on an end stop (s).
    pub end_stop_s: f64,
}

/// Per-tyre figures.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct TyreSummary {
    /// `FL`, `FR`, `RLo`, `RLi`, `RRi`, `RRo`.
    pub name: String,
    /// Static load (kN).
    pub static_load_kn: f64,
    /// Time off the ground (s).
    pub liftoff_s: f64,
    /// Largest load (kN).
    pub peak_load_kn: f64,
}

/// The summary of one run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    /// Simulated time (s).
    pub duration_s: f64,
    /// RMS cabin vertical acceleration at the cabin CG (m/s^2, unweighted,
    /// as the paper).
    pub cabin_accel_rms_mps2: f64,
    /// RMS unweighted vertical acceleration at the seat point (m/s^2).
    pub seat_accel_rms_mps2: f64,
    /// RMS cabin roll about static (deg).
    pub cabin_roll_rms_deg: f64,
    /// RMS cabin pitch about static (deg).
    pub cabin_pitch_rms_deg: f64,
    /// RMS chassis roll about static (deg).
    pub chassis_roll_rms_deg: f64,
    /// RMS chassis pitch about static (deg).
    pub chassis_pitch_rms_deg: f64,
    /// RMS chassis heave about static (mm).
    pub chassis_heave_rms_mm: f64,
    /// Struts FL, FR, RL, RR.
    pub struts: Vec<StrutSummary>,
    /// Tyres in docs/model.md order.
    pub tyres: Vec<TyreSummary>,
}

impl Summary {
    /// Builds the summary from a run's statistics and its equilibrium.
    pub fn new(stats: &Statistics, eq: &Equilibrium) -> Summary {
        let p_rms = stats.gas_pressure_rms();
        let struts = (0..4)
            .map(|j| StrutSummary {
                name: STRUT_NAMES[j].to_string(),
                gas_pressure_rms_kpa: p_rms[j] / 1e3,
                static_gas_pressure_kpa: eq.gas_pressure[j] / 1e3,
                static_stroke_mm: eq.stroke[j] * 1e3,
                stroke_min_mm: stats.stroke_min[j] * 1e3,
                stroke_max_mm: stats.stroke_max[j] * 1e3,
                peak_force_kn: stats.strut_force_peak[j] / 1e3,
                bottoming_s: stats.bottoming[j],
                end_stop_s: stats.end_stop[j],
            })
            .collect();
        let tyres = (0..6)
            .map(|k| TyreSummary {
                name: TYRE_NAMES[k].to_string(),
                static_load_kn: eq.tyre_load[k] / 1e3,
                liftoff_s: stats.liftoff[k],
                peak_load_kn: stats.tyre_peak[k] / 1e3,
            })
            .collect();
        Summary {
            duration_s: stats.duration,
            cabin_accel_rms_mps2: stats.cabin_accel_rms(),
            seat_accel_rms_mps2: stats.seat_accel_rms(),
            cabin_roll_rms_deg: stats.dof_rms(1) * DEG,
            cabin_pitch_rms_deg: stats.dof_rms(2) * DEG,
            chassis_roll_rms_deg: stats.dof_rms(4) * DEG,
            chassis_pitch_rms_deg: stats.dof_rms(5) * DEG,
            chassis_heave_rms_mm: stats.dof_rms(3) * 1e3,
            struts,
            tyres,
        }
    }

    /// A human-readable table with units.
    pub fn to_table(&self) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "  cabin vertical acceleration RMS  {:>9.3} m/s^2",
            self.cabin_accel_rms_mps2
        );
        let _ = writeln!(
            s,
            "  seat vertical acceleration RMS   {:>9.3} m/s^2 (unweighted)",
            self.seat_accel_rms_mps2
        );
        let _ = writeln!(
            s,
            "  chassis roll RMS                 {:>9.3} deg",
            self.chassis_roll_rms_deg
        );
        let _ = writeln!(
            s,
            "  chassis pitch RMS                {:>9.3} deg",
            self.chassis_pitch_rms_deg
        );
        let _ = writeln!(
            s,
            "  chassis heave RMS                {:>9.2} mm",
            self.chassis_heave_rms_mm
        );
        let _ = writeln!(
            s,
            "  cabin roll / pitch RMS           {:>9.3} / {:.3} deg",
            self.cabin_roll_rms_deg, self.cabin_pitch_rms_deg
        );
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "  strut  P_gas RMS  P_gas static  stroke static   min     max   peak force  bottoming  end stop"
        );
        let _ = writeln!(
            s,
            "         [kPa]      [kPa]         [mm]           [mm]    [mm]  [kN]        [s]        [s]"
        );
        for t in &self.struts {
            let _ = writeln!(
                s,
                "  {:<5}  {:>9.0}  {:>12.0}  {:>13.1}  {:>6.1}  {:>6.1}  {:>10.1}  {:>9.3}  {:>8.3}",
                t.name,
                t.gas_pressure_rms_kpa,
                t.static_gas_pressure_kpa,
                t.static_stroke_mm,
                t.stroke_min_mm,
                t.stroke_max_mm,
                t.peak_force_kn,
                t.bottoming_s,
                t.end_stop_s
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "  tyre  static load  peak load  lift-off");
        let _ = writeln!(s, "        [kN]         [kN]       [s]");
        for t in &self.tyres {
            let _ = writeln!(
                s,
                "  {:<4}  {:>11.1}  {:>9.1}  {:>8.3}",
                t.name, t.static_load_kn, t.peak_load_kn, t.liftoff_s
            );
        }
        s
    }
}
