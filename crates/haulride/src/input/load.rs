//! Load cases (docs/model.md Section 5): empty, loaded with the rated payload, or
//! any payload in tonnes.

use serde::{Deserialize, Serialize};
use std::fmt;

/// How much ore the truck carries.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum LoadCase {
    /// No payload.
    Empty,
    /// The truck file's rated payload `m_p` (64 t for the CAT 775).
    Loaded,
    /// A payload of this many kilograms, placed as the payload block.
    Payload(f64),
}

/// Largest payload a run accepts, as a multiple of the truck file's rated
/// payload `payload.m_p_kg`: the ceiling of the haul-truck makers' 10/10/20
/// payload policy (no load above 120 % of the rated payload). A heavier
/// one is a typo (kilograms for tonnes) or a truck the file does not
/// describe, and it would end in "no static equilibrium" instead of
/// saying so.
pub const MAX_PAYLOAD_FACTOR: f64 = 1.2;

impl LoadCase {
    /// Checks the payload against `truck`'s rated payload: from 0 to
    /// [`MAX_PAYLOAD_FACTOR`] times it; `source` and `key` name where the
    /// load was given (`"command line"`, `"--load"`).
    pub fn check(
        &self,
        truck: &crate::input::truck::TruckSpec,
        source: &str,
        key: &str,
    ) -> crate::error::Result<()> {
        let rated = truck.payload.m_p_kg;
        let kg = self.payload_kg(rated);
        let max = MAX_PAYLOAD_FACTOR * rated;
        if kg.is_finite() && (0.0..=max * (1.0 + 1e-12)).contains(&kg) {
            return Ok(());
        }
        Err(crate::error::Error::invalid(
            source,
            key,
            format!("{} t", kg / 1000.0),
            format!(
                "a payload must be from 0 to {} t for {}: {MAX_PAYLOAD_FACTOR} times the truck \
                 file's rated payload `payload.m_p_kg` = {} t (the 10/10/20 payload policy's \
                 ceiling)",
                max / 1000.0,
                truck.name,
                rated / 1000.0
            ),
        ))
    }

    /// Payload mass (kg) for a truck whose rated payload is `rated_kg`.
    pub fn payload_kg(&self, rated_kg: f64) -> f64 {
        match *self {
            LoadCase::Empty => 0.0,
            LoadCase::Loaded => rated_kg,
            LoadCase::Payload(kg) => kg,
        }
    }
}

impl fmt::Display for LoadCase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadCase::Empty => write!(f, "empty"),
            LoadCase::Loaded => write!(f, "loaded"),
            LoadCase::Payload(kg) => write!(f, "{} t", kg / 1000.0),
        }
    }
}

/// The words of the file formats (scenario and target files) and of the
/// front ends: `empty`, `loaded` (or `full`) or a payload in tonnes from 0
/// to 1000 (`32`, `48.5`); case and surrounding whitespace are ignored. The
/// error is what is allowed.
impl std::str::FromStr for LoadCase {
    type Err = &'static str;

    fn from_str(text: &str) -> std::result::Result<LoadCase, Self::Err> {
        match text.trim().to_ascii_lowercase().as_str() {
            "empty" => Ok(LoadCase::Empty),
            "loaded" | "full" => Ok(LoadCase::Loaded),
            other => match other.parse::<f64>() {
                Ok(t) if t.is_finite() && (0.0..=1000.0).contains(&t) => {
                    Ok(LoadCase::Payload(t * 1000.0))
                }
                _ => Err("must be `empty`, `loaded` or a payload in tonnes from 0 to 1000"),
            },
        }
    }
}

/// Mass, CG and inertias of the chassis with its payload (docs/model.md
/// Section 5, parallel-axis theorem).
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_snake_case)]
pub struct SprungBody {
    /// Mass `m_b` (kg).
    pub m: f64,
    /// CG behind the front axle `X_b` (m).
    pub X: f64,
    /// CG height `h_b` (m).
    pub h: f64,
    /// Roll inertia about the combined CG `I_bx` (kg m^2).
    pub I_x: f64,
    /// Pitch inertia about the combined CG `I_by` (kg m^2).
    pub I_y: f64,
}

/// Combines the empty chassis with a payload block.
///
/// `I_bx = I_bx0 + m_b0 (h_b0-h_b)^2 + m_p (w_p^2+t_p^2)/12 + m_p (h_p-h_b)^2`,
/// `I_by = I_by0 + m_b0 ((X_b0-X_b)^2+(h_b0-h_b)^2) + m_p (l_p^2+t_p^2)/12
///        + m_p ((X_p-X_b)^2+(h_p-h_b)^2)` (docs/model.md Section 5).
pub fn combine(
    chassis: &crate::input::truck::Chassis,
    payload: &crate::input::truck::Payload,
    m_p: f64,
) -> SprungBody {
    let m_b0 = chassis.m_b0_kg;
    let m = m_b0 + m_p;
    let x = (m_b0 * chassis.X_b0_m + m_p * payload.X_p_m) / m;
    let h = (m_b0 * chassis.h_b0_m + m_p * payload.h_p_m) / m;
    let sq = |v: f64| v * v;
    let i_x = chassis.I_bx0_kgm2
        + m_b0 * sq(chassis.h_b0_m - h)
        + m_p * (sq(payload.w_p_m) + sq(payload.t_p_m)) / 12.0
        + m_p * sq(payload.h_p_m - h);
    let i_y = chassis.I_by0_kgm2
        + m_b0 * (sq(chassis.X_b0_m - x) + sq(chassis.h_b0_m - h))
        + m_p * (sq(payload.l_p_m) + sq(payload.t_p_m)) / 12.0
        + m_p * (sq(payload.X_p_m - x) + sq(payload.h_p_m - h));
    SprungBody {
        m,
        X: x,
        h,
        I_x: i_x,
        I_y: i_y,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::truck::TruckSpec;

    #[test]
    fn empty_is_the_chassis_and_parallel_axis_by_hand() {
        let t = TruckSpec::cat775();
        let e = combine(&t.chassis, &t.payload, 0.0);
        assert_eq!(e.m, t.chassis.m_b0_kg);
        assert_eq!(e.I_x, t.chassis.I_bx0_kgm2);
        assert_eq!(e.I_y, t.chassis.I_by0_kgm2);
        // Two point-like bodies: a chassis with no own inertia and a tiny
        // payload block; the inertia is then m1*m2/(m1+m2)*d^2.
        let mut c = t.chassis.clone();
        c.I_bx0_kgm2 = 0.0;
        c.I_by0_kgm2 = 0.0;
        let mut p = t.payload.clone();
        p.l_p_m = 1e-9;
        p.w_p_m = 1e-9;
        p.t_p_m = 1e-9;
        let l = combine(&c, &p, 64000.0);
        let mu = c.m_b0_kg * 64000.0 / (c.m_b0_kg + 64000.0);
        let dh = p.h_p_m - c.h_b0_m;
        let dx = p.X_p_m - c.X_b0_m;
        assert!((l.I_x / (mu * dh * dh) - 1.0).abs() < 1e-9);
        assert!((l.I_y / (mu * (dh * dh + dx * dx)) - 1.0).abs() < 1e-9);
        assert!(l.X > c.X_b0_m && l.X < p.X_p_m);
    }
}
