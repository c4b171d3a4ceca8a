//! What a design achieves: on each scenario of a set ([`ScenarioValue`],
//! the paper's combination of its runs, docs/model.md Section 8) and over
//! the whole set ([`DesignOutcome`], the objectives aggregated and the
//! stroke constraint required on every scenario). A single road is the set
//! of one scenario.

use crate::input::design::Design;
use serde::{Deserialize, Serialize};

/// Penalty base of a design without static equilibrium (m).
pub const NO_EQUILIBRIUM_PENALTY: f64 = 1.0;
/// Penalty of a design whose run fails (non-finite state) (m).
pub const FAILED_RUN_PENALTY: f64 = 10.0;

/// One design on one scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScenarioValue {
    /// The three objectives of this scenario (its runs combined): RMS
    /// cabin vertical acceleration (m/s^2), roll (deg), pitch (deg), each
    /// `sqrt(sum_k int x^2 dt / sum_k T_k)`; infinite for a design that
    /// could not be simulated.
    pub objectives: [f64; 3],
    /// The paper's violation on this scenario (m, no margin): per strut the
    /// worst excursion outside the band over the runs, summed over the
    /// struts; larger penalties for designs without equilibrium
    /// ([`NO_EQUILIBRIUM_PENALTY`]) or with a failed run
    /// ([`FAILED_RUN_PENALTY`]).
    pub band_violation_m: f64,
    /// The violation with the set's stroke margin (m).
    pub violation_m: f64,
    /// `[max front, max rear, min front, min rear]` stroke over the runs
    /// (mm); NaN for a design that could not be simulated.
    pub strokes_mm: [f64; 4],
    /// Why the design is infeasible on this scenario beyond its strokes,
    /// if it is.
    pub failure: Option<String>,
    /// A controlled design's tyre lift-off and pump power on this scenario;
    /// absent for a passive design.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<ControlValue>,
    /// The seat's travel on this scenario, when objective 1 is taken at
    /// the seat pan; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat: Option<SeatValue>,
}

/// What the seat's runs on a scenario show of its travel (docs/wbv.md,
/// "Tuning the seat").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatValue {
    /// Travel used, from the largest extension to the largest compression,
    /// the largest over the runs (mm).
    pub travel_used_mm: f64,
    /// How far the seat went into its end-stop bumpers beyond the free
    /// travel, the largest over the runs and both ends (mm; 0: it never
    /// touched a stop).
    pub stop_penetration_mm: f64,
}

/// What a controlled design's run adds to its values on a scenario
/// (docs/control.md Section 7).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlValue {
    /// Tyre lift-off time, the six tyres and every run summed (s).
    pub liftoff_s: f64,
    /// Mean pump power of the truck over every run (kW; 0 without pumps).
    pub mean_power_kw: f64,
}

impl ScenarioValue {
    /// The value of a scenario that was not run because a stop was asked
    /// for ([`crate::stop`]): failed, never a result.
    pub fn not_run() -> ScenarioValue {
        ScenarioValue {
            objectives: [f64::INFINITY; 3],
            band_violation_m: FAILED_RUN_PENALTY,
            violation_m: FAILED_RUN_PENALTY,
            strokes_mm: [f64::NAN; 4],
            failure: Some("not run: interrupted".into()),
            control: None,
            seat: None,
        }
    }

    /// True when every strut stays in the stroke band (no margin).
    pub fn in_band(&self) -> bool {
        self.band_violation_m <= 0.0
    }

    /// The largest excursion of an axle's strokes outside the band (mm);
    /// negative: the least clearance to the band's ends. Infinite for a
    /// failed run.
    pub fn worst_excursion_mm(&self, band_mm: [f64; 2]) -> f64 {
        let s = self.strokes_mm;
        if self.failure.is_some() || s.iter().any(|v| !v.is_finite()) {
            return f64::INFINITY;
        }
        band_excursion_mm(&s, band_mm)
    }
}

/// The largest excursion of `[max front, max rear, min front, min rear]`
/// strokes outside the stroke band (mm); negative: the least clearance to
/// the band's ends (the stroke-band margin with its sign turned).
pub fn band_excursion_mm(strokes_mm: &[f64; 4], band_mm: [f64; 2]) -> f64 {
    let s = strokes_mm;
    (s[0] - band_mm[1])
        .max(s[1] - band_mm[1])
        .max(band_mm[0] - s[2])
        .max(band_mm[0] - s[3])
}

/// What a design achieves over a scenario set (of one scenario for a
/// single road).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignOutcome {
    /// The design.
    pub x: Design,
    /// Aggregated objectives: cabin (m/s^2), roll (deg), pitch (deg);
    /// infinite where a scenario could not be simulated.
    pub objectives: [f64; 3],
    /// Largest violation over the scenarios, margin included (m); 0 when
    /// the design is feasible on every scenario.
    pub violation: f64,
    /// `[max front, max rear, min front, min rear]` stroke over every
    /// scenario run (mm); NaN where a scenario could not be simulated.
    pub strokes_mm: [f64; 4],
    /// Per scenario in the set's order; `None` where racing skipped it.
    pub scenarios: Vec<Option<ScenarioValue>>,
    /// The first failure, if any (on several scenarios, with the scenario
    /// it happened on).
    pub failure: Option<String>,
}

impl DesignOutcome {
    /// True when the design meets the constraint on every scenario.
    pub fn feasible(&self) -> bool {
        self.violation <= 0.0
    }
}
