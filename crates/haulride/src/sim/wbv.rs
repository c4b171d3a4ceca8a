//! Whole-body vibration of a simulated run (docs/model.md Section 9): the cabin
//! vertical acceleration at the measurement point, at the full integration
//! rate, evaluated after ISO 2631-1 by [`crate::comfort::evaluate`].
//!
//! For small angles a cabin point at `(x, y)` from the cabin CG (cabin
//! frame, x forward, y left) accelerates vertically by
//! `z_ddot_c + x*theta_ddot_c + y*phi_ddot_c` (docs/model.md Section 1); the
//! [`Recorder`](super::Recorder) keeps that signal for the truck's seat
//! point (`cabin.seat_x_m`, `cabin.seat_y_m`) and `z_ddot_c` for the CG.

use super::{Statistics, TimeSeries};
use crate::comfort::{evaluate, ExposureSettings, WbvSummary, Weighting};
use crate::error::Result;
use serde::Serialize;
use std::fmt;

/// Where in the cabin the vibration is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MeasurementPoint {
    /// The driver seat point of the truck file (`cabin.seat_x_m`,
    /// `cabin.seat_y_m`): heave, roll and pitch of the cabin.
    Seat,
    /// The cabin CG: cabin heave only (the paper's signal).
    Cg,
}

impl MeasurementPoint {
    /// The command-line name: `seat` or `cg`.
    pub fn name(self) -> &'static str {
        match self {
            MeasurementPoint::Seat => "seat",
            MeasurementPoint::Cg => "cg",
        }
    }
}

impl fmt::Display for MeasurementPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The whole-body vibration of one run at one cabin point, ready for
/// `summary.json`: the point, the paper's unweighted r.m.s. there, and the
/// full ISO 2631-1 evaluation (flattened).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CabinWbv {
    /// `seat` or `cg`.
    pub point: MeasurementPoint,
    /// Point ahead of the cabin CG (m, cabin frame); 0 for the CG.
    pub point_x_m: f64,
    /// Point left of the cabin CG (m, cabin frame); 0 for the CG.
    pub point_y_m: f64,
    /// Unweighted r.m.s. vertical acceleration at the point (m/s^2), with
    /// the same trapezoid rule as the paper's `cabin_accel_rms_mps2`.
    pub unweighted_rms_mps2: f64,
    /// The ISO 2631-1 evaluation of the point's signal.
    #[serde(flatten)]
    pub evaluation: WbvSummary,
}

impl CabinWbv {
    /// Evaluates the run recorded in `series` (with its `stats`) at `point`
    /// with `weighting` and the exposure `settings`.
    ///
    /// The signal is vertical, so a weighting meant for another axis (`Wd`
    /// horizontal, `We` rotational) adds a warning. Errors: those of
    /// [`evaluate`], e.g. a run shorter than 2 s.
    pub fn evaluate(
        series: &TimeSeries,
        stats: &Statistics,
        point: MeasurementPoint,
        weighting: Weighting,
        settings: &ExposureSettings,
    ) -> Result<CabinWbv> {
        let (signal, (x, y), rms) = match point {
            MeasurementPoint::Seat => (&series.seat_accel, stats.seat, stats.seat_accel_rms()),
            MeasurementPoint::Cg => (&series.cabin_accel, (0.0, 0.0), stats.cabin_accel_rms()),
        };
        let mut evaluation = evaluate(signal, series.full_rate_hz, weighting, settings)?;
        if matches!(weighting, Weighting::Wd | Weighting::We) {
            evaluation.warnings.push(format!(
                "weighting {weighting} is for {} vibration, but the simulated signal is the \
                 vertical acceleration; ISO 2631-1 weights it with Wk (health, comfort) or Wf \
                 (motion sickness)",
                if weighting == Weighting::Wd {
                    "horizontal (x, y)"
                } else {
                    "rotational"
                }
            ));
        }
        Ok(CabinWbv {
            point,
            point_x_m: x,
            point_y_m: y,
            unweighted_rms_mps2: rms,
            evaluation,
        })
    }

    /// Where the point is, in words, e.g. "the driver seat, x = -0.30 m,
    /// y = +0.20 m from the cabin CG (x forward, y left)".
    pub fn describe_point(&self) -> String {
        match self.point {
            MeasurementPoint::Cg => "the cabin CG".to_string(),
            MeasurementPoint::Seat => format!(
                "the driver seat, x = {:+.2} m, y = {:+.2} m from the cabin CG (x forward, y left)",
                self.point_x_m, self.point_y_m
            ),
        }
    }

    /// A human-readable section with units: the point, its unweighted
    /// r.m.s., then the ISO 2631-1 table with its warnings.
    pub fn to_table(&self) -> String {
        format!(
            "whole-body vibration at {}\n  unweighted r.m.s. at that point  {:.4} m/s^2\n{}",
            self.describe_point(),
            self.unweighted_rms_mps2,
            self.evaluation.to_table()
        )
    }
}
