//! The three translational seat axes of a simulated run.
//!
//! The model's cabin has heave, roll and pitch (docs/model.md Section 2);
//! its seat point `(x_s, y_s, h_s)` in the cabin frame (x forward, y left,
//! z up from the cabin CG; truck file `cabin.seat_x_m`, `seat_y_m`,
//! `seat_z_m`) accelerates, for small angles, by
//!
//! ```text
//! a_z = z_ddot_c + x_s theta_ddot_c + y_s phi_ddot_c
//! a_x = a_x,man - h_s theta_ddot_c + g theta_c
//! a_y = a_y,man - h_s phi_ddot_c   + g phi_c
//! ```
//!
//! Signs (docs/model.md Section 1): pitch `theta` is positive nose up, so a
//! point above the CG (`h_s > 0`) moves **rearward**, `-h_s theta`; roll
//! `phi` is positive left side up, so a point above the CG moves **right**,
//! `-h_s phi`. `a_x,man`, `a_y,man` are the manoeuvre's longitudinal
//! (forward positive) and lateral (left positive) accelerations.
//!
//! The `g theta_c`, `g phi_c` terms: an accelerometer fixed to the seat
//! tilts with the cabin and measures specific force along its own axes, so
//! it reads gravity's component `g sin(theta) ~ g theta` on its x axis and
//! `g phi` on its y axis. ISO 2631-1 measures that way (a seat-pad
//! accelerometer), and below 1 Hz the tilt term is of the same order as the
//! rotational one, so it is **included**. Angles are taken about the static
//! equilibrium: a static lean is a constant the evaluation removes anyway.
//! The cabin has no fore-aft or lateral DOF of its own and the chassis
//! pitch and roll reach the seat only through the cabin's angles, which is
//! what the model offers.

use crate::comfort::triaxial::{evaluate_triaxial, K_HEALTH};
use crate::comfort::{ExposureSettings, TriaxialEvaluation};
use crate::error::Result;
use crate::lanes::Lanes;
use crate::sim::TimeSeries;

/// Gravity (m/s^2), docs/model.md Section 1.
pub const G: f64 = 9.81;

/// Fore-aft and lateral seat acceleration `[a_x, a_y]` (the formulas
/// above) from the manoeuvre's `[a_x,man, a_y,man]`, the cabin's pitch and
/// roll about their static values and their accelerations, for a seat
/// `h_s` above the cabin CG; per lane, for the recorded run (`f64`) and the
/// optimiser's on-the-fly three-axis objective alike.
#[inline(always)]
pub fn horizontal_seat_accel<V: Lanes>(
    manoeuvre: [f64; 2],
    theta: V,
    phi: V,
    theta_dd: V,
    phi_dd: V,
    h_s: f64,
) -> [V; 2] {
    [
        V::splat(manoeuvre[0]) - theta_dd * h_s + theta * G,
        V::splat(manoeuvre[1]) - phi_dd * h_s + phi * G,
    ]
}

/// The three seat accelerations of a run at the full integration rate.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatAxes {
    /// Sampling rate (Hz).
    pub fs_hz: f64,
    /// Fore-aft `a_x` (m/s^2).
    pub x: Vec<f64>,
    /// Lateral `a_y` (m/s^2).
    pub y: Vec<f64>,
    /// Vertical `a_z` (m/s^2), the recorder's seat signal.
    pub z: Vec<f64>,
}

impl SeatAxes {
    /// The seat axes of a recorded run for a seat `seat_z_m` above the
    /// cabin CG (the vertical signal is the recorded seat point's).
    pub fn from_series(series: &TimeSeries, seat_z_m: f64) -> SeatAxes {
        let h = seat_z_m;
        let n = series.seat_accel.len();
        let mut x = Vec::with_capacity(n);
        let mut y = Vec::with_capacity(n);
        for (r, m) in series.cabin_rotation.iter().zip(&series.manoeuvre_full) {
            let [phi, theta, phi_dd, theta_dd] = *r;
            let [ax, ay] = horizontal_seat_accel([m[0], m[1]], theta, phi, theta_dd, phi_dd, h);
            x.push(ax);
            y.push(ay);
        }
        SeatAxes {
            fs_hz: series.full_rate_hz,
            x,
            y,
            z: series.seat_accel.clone(),
        }
    }

    /// ISO 2631-1 three-axis evaluation (Wd, Wd, Wk; k = 1.4, 1.4, 1).
    pub fn evaluate(&self, settings: &ExposureSettings) -> Result<TriaxialEvaluation> {
        Ok(evaluate_triaxial(
            &self.x, &self.y, &self.z, self.fs_hz, K_HEALTH, settings,
        )?)
    }
}
