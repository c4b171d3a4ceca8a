//! Orifice and check-valve damping of a hydropneumatic strut (paper
//! Eqs. (7)-(10), docs/model.md Section 3.2 item 2).

use std::f64::consts::PI;

/// Quadratic orifice damper with check valves open in compression only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrificeDamper {
    /// `rho/2 * A2 * (A2/C_eff)^2` in compression (N s^2/m^2).
    pub k_compression: f64,
    /// The same with the check valves shut, in rebound (N s^2/m^2).
    pub k_rebound: f64,
}

impl OrificeDamper {
    /// From the oil density `rho` (kg/m^3), annulus area `A2` (m^2),
    /// discharge coefficient `Cd`, damping valves (`q_dv`, diameter `D_dv` m)
    /// and check valves (`q_cv`, orifice `D_cvmax` m, ball `D_ball` m).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        rho: f64,
        a2: f64,
        cd: f64,
        q_dv: f64,
        d_dv: f64,
        q_cv: f64,
        d_cvmax: f64,
        d_ball: f64,
    ) -> OrificeDamper {
        let a_dv = PI / 4.0 * d_dv * d_dv;
        let a_cv = PI / 4.0 * (d_cvmax * d_cvmax - d_ball * d_ball);
        let c_comp = q_dv * cd * a_dv + q_cv * cd * a_cv;
        let c_reb = q_dv * cd * a_dv;
        let coef = |c: f64| 0.5 * rho * a2 * (a2 / c) * (a2 / c);
        OrificeDamper {
            k_compression: coef(c_comp),
            k_rebound: coef(c_reb),
        }
    }

    /// Oil force `F_oil = rho/2 * A2 * (A2*s_dot/C_eff)^2 * sign(s_dot)`
    /// (paper Eq. (10)), written as `k*v*|v|`; positive in compression.
    #[inline(always)]
    pub fn force(&self, s_dot: f64) -> f64 {
        let k = if s_dot > 0.0 {
            self.k_compression
        } else {
            self.k_rebound
        };
        k * s_dot * s_dot.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_eq_10() {
        // Front strut of Table 2.
        let (rho, a2, cd) = (994.0, 0.00765, 0.7);
        let d = OrificeDamper::new(rho, a2, cd, 2.0, 4.5e-3, 1.0, 19.05e-3, 15.9e-3);
        let a_dv = PI / 4.0 * 4.5e-3f64.powi(2);
        let a_cv = PI / 4.0 * (19.05e-3f64.powi(2) - 15.9e-3f64.powi(2));
        let v = 0.3;
        let comp = (v * a2 / (2.0 * cd * a_dv + cd * a_cv)).powi(2) * rho / 2.0 * a2;
        let reb = (v * a2 / (2.0 * cd * a_dv)).powi(2) * rho / 2.0 * a2;
        assert!((d.force(v) / comp - 1.0).abs() < 1e-12);
        assert!((d.force(-v) / -reb - 1.0).abs() < 1e-12);
        assert_eq!(d.force(0.0), 0.0);
        // Check valves make compression softer than rebound.
        assert!(d.force(v) < -d.force(-v));
    }
}
