//! Whether a run stayed inside what the model can describe. The model is
//! small-angle (the rotations enter linearised, docs/model.md Section 1)
//! with point-contact tyres and struts that end in stops: a run whose body
//! rolls by tens of degrees, whose tyres are mostly in the air or whose
//! struts spend their time on the stops still produces numbers, but they
//! describe the model, not the truck. [`Validity`] says so.

use super::Summary;
use serde::Serialize;

/// Largest angle (deg) for which the small-angle model is taken as valid.
pub const MAX_ANGLE_DEG: f64 = 10.0;
/// Ratio of a random response's peak to its RMS used to judge the angles
/// (about three standard deviations of a Gaussian response).
pub const PEAK_TO_RMS: f64 = 3.0;
/// Largest fraction of the run a tyre may spend off the ground.
pub const MAX_AIRBORNE_FRACTION: f64 = 0.2;
/// Largest fraction of the run a strut may spend on its bump or extension
/// stop (beyond the travel the gas spring describes).
pub const MAX_END_STOP_FRACTION: f64 = 0.1;

/// The validity checks of one run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Validity {
    /// True when no check failed.
    pub valid: bool,
    /// One sentence per failed check, naming the quantity, its value and
    /// the limit.
    pub warnings: Vec<String>,
}

impl Validity {
    /// Checks a run's summary against [`MAX_ANGLE_DEG`] (through
    /// [`PEAK_TO_RMS`]), [`MAX_AIRBORNE_FRACTION`] and
    /// [`MAX_END_STOP_FRACTION`].
    pub fn of(s: &Summary) -> Validity {
        let mut warnings = Vec::new();
        let rms_limit = MAX_ANGLE_DEG / PEAK_TO_RMS;
        for (name, rms) in [
            ("chassis roll", s.chassis_roll_rms_deg),
            ("chassis pitch", s.chassis_pitch_rms_deg),
            ("cabin roll", s.cabin_roll_rms_deg),
            ("cabin pitch", s.cabin_pitch_rms_deg),
        ] {
            if exceeds(rms, rms_limit) {
                warnings.push(format!(
                    "{name} RMS {rms:.3} deg: its peaks (about {PEAK_TO_RMS} x RMS) pass the \
                     {MAX_ANGLE_DEG} deg the small-angle model is valid for"
                ));
            }
        }
        let duration = s.duration_s.max(f64::MIN_POSITIVE);
        for t in &s.tyres {
            let f = t.liftoff_s / duration;
            if exceeds(f, MAX_AIRBORNE_FRACTION) {
                warnings.push(format!(
                    "tyre {} off the ground {:.0} % of the run (limit {:.0} %): the \
                     point-contact tyre model does not describe a truck in the air",
                    t.name,
                    100.0 * f,
                    100.0 * MAX_AIRBORNE_FRACTION
                ));
            }
        }
        for st in &s.struts {
            let f = (st.bottoming_s + st.end_stop_s) / duration;
            if exceeds(f, MAX_END_STOP_FRACTION) {
                warnings.push(format!(
                    "strut {} on its stops {:.0} % of the run (limit {:.0} %; stroke {:.0} to \
                     {:.0} mm): the motion is beyond the strut travel",
                    st.name,
                    100.0 * f,
                    100.0 * MAX_END_STOP_FRACTION,
                    st.stroke_min_mm,
                    st.stroke_max_mm
                ));
            }
        }
        Validity {
            valid: warnings.is_empty(),
            warnings,
        }
    }

    /// The warning block of a text summary (empty when valid).
    pub fn to_text(&self) -> String {
        if self.valid {
            return String::new();
        }
        let mut t = String::from("WARNING: this run leaves the model's validity:\n");
        for w in &self.warnings {
            t.push_str(&format!("  - {w}\n"));
        }
        t
    }
}

/// `value > limit`, a NaN counting as beyond any limit.
fn exceeds(value: f64, limit: f64) -> bool {
    value.is_nan() || value > limit
}
