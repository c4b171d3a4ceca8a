//! Three-axis seat vibration after ISO 2631-1:1997: fore-aft `x` and
//! lateral `y` weighted with `Wd`, vertical `z` with `Wk`, the vector sum
//! `a_v` and the combined vibration dose value.
//!
//! * Vector sum (8.2.3; also 6.5): `a_v = (k_x^2 a_wx^2 + k_y^2 a_wy^2 +
//!   k_z^2 a_wz^2)^(1/2)`, here with `k = 1.4, 1.4, 1` (the health factors
//!   of 7.2.3 for a seated person, which the EU Directive uses too; the
//!   comfort factors of 8.2.3 for the seat surface are 1, 1, 1, so pass
//!   those for a comfort figure).
//! * Combined VDV: `VDV = (sum_i k_i^4 VDV_i^4)^(1/4)`, the fourth-power
//!   counterpart of `a_v` (6.5, 8.2.3).
//! * Health (7.2.3): each axis is assessed on its own and the assessment is
//!   made for the axis with the highest `k a_w`, the **dominant axis**;
//!   [`TriaxialEvaluation::health`] is that axis's Annex B evaluation.

use std::fmt;

use serde::Serialize;

use super::error::ComfortError;
use super::health::ExposureSettings;
use super::summary::{evaluate, WbvSummary};
use super::weighting::Weighting;

/// Axis factors `k_x, k_y, k_z` for the health of a seated person
/// (ISO 2631-1:1997, 7.2.3).
pub const K_HEALTH: [f64; 3] = [1.4, 1.4, 1.0];

/// Weightings of the seat axes `x, y, z` (ISO 2631-1:1997, Table 1).
pub const SEAT_WEIGHTINGS: [Weighting; 3] = [Weighting::Wd, Weighting::Wd, Weighting::Wk];

/// A translational seat axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// Fore-aft (x, forward positive).
    X,
    /// Lateral (y, left positive).
    Y,
    /// Vertical (z, up positive).
    Z,
}

impl Axis {
    /// `x`, `y`, `z` in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// `x`, `y` or `z`.
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    /// The axis in words.
    pub fn describe(self) -> &'static str {
        match self {
            Axis::X => "fore-aft (x)",
            Axis::Y => "lateral (y)",
            Axis::Z => "vertical (z)",
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Vector sum `(sum_i k_i^2 a_i^2)^(1/2)` (ISO 2631-1:1997, 8.2.3).
pub fn vector_sum(k: [f64; 3], a_w: [f64; 3]) -> f64 {
    (0..3).map(|i| (k[i] * a_w[i]).powi(2)).sum::<f64>().sqrt()
}

/// Combined vibration dose value `(sum_i k_i^4 VDV_i^4)^(1/4)`
/// (ISO 2631-1:1997, 6.5 and 8.2.3).
pub fn combined_vdv(k: [f64; 3], vdv: [f64; 3]) -> f64 {
    (0..3)
        .map(|i| (k[i] * vdv[i]).powi(4))
        .sum::<f64>()
        .powf(0.25)
}

/// Index of the axis with the largest `k a_w` (the first on ties).
pub fn dominant(k: [f64; 3], a_w: [f64; 3]) -> Axis {
    let mut best = 0;
    for i in 1..3 {
        if k[i] * a_w[i] > k[best] * a_w[best] {
            best = i;
        }
    }
    Axis::ALL[best]
}

/// The three-axis evaluation of one seat record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TriaxialEvaluation {
    /// Axis factors `k_x, k_y, k_z` applied.
    pub k: [f64; 3],
    /// Vector sum `a_v` (m/s^2), 8.2.3.
    pub a_v_mps2: f64,
    /// Combined VDV `(sum k^4 VDV^4)^(1/4)` (m/s^1.75).
    pub vdv_mps1_75: f64,
    /// The axis with the largest `k a_w`.
    pub dominant_axis: Axis,
    /// `k a_w` of the dominant axis (m/s^2), the health value of 7.2.3.
    pub dominant_k_a_w_mps2: f64,
    /// Per-axis evaluations `x, y, z` (each with its own `k_factor`).
    pub axes: [WbvSummary; 3],
}

impl TriaxialEvaluation {
    /// The Annex B evaluation of the dominant axis (7.2.3).
    pub fn health(&self) -> &WbvSummary {
        &self.axes[self.dominant_axis as usize]
    }

    /// Weighted r.m.s. per axis `x, y, z` (m/s^2).
    pub fn a_w(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| self.axes[i].a_w_mps2)
    }

    /// VDV per axis `x, y, z` (m/s^1.75), unscaled by `k`.
    pub fn vdv(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| self.axes[i].vdv_mps175)
    }
}

/// Evaluates a three-axis seat record (`x` fore-aft, `y` lateral, `z`
/// vertical, m/s^2, all at `fs_hz` and of equal length) with
/// [`SEAT_WEIGHTINGS`] and the axis factors `k`; `settings.k_factor` is
/// replaced by each axis's factor.
///
/// Errors: those of [`evaluate`] for any axis, and records of unequal
/// length or a non-finite or negative `k`.
pub fn evaluate_triaxial(
    x: &[f64],
    y: &[f64],
    z: &[f64],
    fs_hz: f64,
    k: [f64; 3],
    settings: &ExposureSettings,
) -> Result<TriaxialEvaluation, ComfortError> {
    if x.len() != z.len() || y.len() != z.len() {
        return Err(ComfortError::UnequalAxes {
            x: x.len(),
            y: y.len(),
            z: z.len(),
        });
    }
    let signals = [x, y, z];
    let mut axes = Vec::with_capacity(3);
    for i in 0..3 {
        let s = ExposureSettings {
            k_factor: k[i],
            ..*settings
        };
        axes.push(evaluate(signals[i], fs_hz, SEAT_WEIGHTINGS[i], &s)?);
    }
    let axes: [WbvSummary; 3] = axes.try_into().expect("three axes");
    let a_w = [0, 1, 2].map(|i| axes[i].a_w_mps2);
    let vdv = [0, 1, 2].map(|i| axes[i].vdv_mps175);
    let d = dominant(k, a_w);
    Ok(TriaxialEvaluation {
        k,
        a_v_mps2: vector_sum(k, a_w),
        vdv_mps1_75: combined_vdv(k, vdv),
        dominant_axis: d,
        dominant_k_a_w_mps2: k[d as usize] * a_w[d as usize],
        axes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_and_dominance() {
        let k = K_HEALTH;
        let a = [0.3, 0.1, 0.4];
        let av = vector_sum(k, a);
        assert!((av - (0.42f64 * 0.42 + 0.14 * 0.14 + 0.16).sqrt()).abs() < 1e-15);
        assert_eq!(dominant(k, a), Axis::X);
        assert_eq!(dominant(k, [0.1, 0.1, 0.5]), Axis::Z);
        let v = combined_vdv([1.0; 3], [1.0, 1.0, 1.0]);
        assert!((v - 3f64.powf(0.25)).abs() < 1e-15);
    }
}
