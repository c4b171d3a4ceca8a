//! Polytropic gas spring of a hydropneumatic strut (paper Eqs. (3)-(6),
//! docs/model.md Section 3.2 item 1), with the low-volume continuation.

/// Gas pressure and whether the strut is in the low-volume continuation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasState {
    /// Gas pressure `P_g` (Pa).
    pub pressure: f64,
    /// True below `V_min = 0.05*V_g0` ("gas bottoming").
    pub bottomed: bool,
}

/// Gas spring `F_gas = P_g0*(V_g0/V_g)^r * A` with `V_g = V_g0 - s*A`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasSpring {
    /// Pressure with the strut fully extended `P_g0` (Pa).
    pub p0: f64,
    /// Gas volume with the strut fully extended `V_g0` (m^3).
    pub v0: f64,
    /// Effective area `A = A1 - A2` (m^2).
    pub area: f64,
    /// Polytropic index `r`.
    pub r: f64,
    /// Stroke at which `V_g = V_min = 0.05*V_g0` (m).
    pub s_lin: f64,
    /// Pressure at `s_lin` (Pa).
    pub p_lin: f64,
    /// Slope `dP/ds` at `s_lin` (Pa/m), continued linearly beyond it.
    pub slope_lin: f64,
}

/// Fraction of `V_g0` below which the pressure is continued linearly.
pub const V_MIN_FRACTION: f64 = 0.05;

impl GasSpring {
    /// Builds the spring from `P_g0` (Pa), `V_g0` (m^3), `A = A1 - A2` (m^2)
    /// and the polytropic index `r`.
    pub fn new(p0: f64, v0: f64, area: f64, r: f64) -> GasSpring {
        let v_min = V_MIN_FRACTION * v0;
        let s_lin = (v0 - v_min) / area;
        let p_lin = p0 * (1.0 / V_MIN_FRACTION).powf(r);
        // dP/ds = r*P*A/V_g (differentiating Eq. (4) with Eq. (5)).
        let slope_lin = r * p_lin * area / v_min;
        GasSpring {
            p0,
            v0,
            area,
            r,
            s_lin,
            p_lin,
            slope_lin,
        }
    }

    /// Gas pressure at stroke `s` (m): Eq. (4) with Eq. (5), continued
    /// linearly (C1) beyond `V_min`.
    #[inline(always)]
    pub fn state(&self, s: f64) -> GasState {
        if s < self.s_lin {
            let vg = self.v0 - s * self.area;
            GasState {
                pressure: self.p0 * (self.v0 / vg).powf(self.r),
                bottomed: false,
            }
        } else {
            GasState {
                pressure: self.p_lin + self.slope_lin * (s - self.s_lin),
                bottomed: true,
            }
        }
    }

    /// Gas force `F_gas = P_g*A` (N), paper Eq. (6).
    #[inline(always)]
    pub fn force(&self, s: f64) -> f64 {
        self.state(s).pressure * self.area
    }

    /// Local stiffness `dF_gas/ds` (N/m).
    pub fn stiffness(&self, s: f64) -> f64 {
        if s < self.s_lin {
            let vg = self.v0 - s * self.area;
            self.r * self.state(s).pressure * self.area * self.area / vg
        } else {
            self.slope_lin * self.area
        }
    }

    /// The stroke at which the gas force equals `force` (N): the inverse of
    /// Eq. (6), used for the initial guess of the static equilibrium.
    pub fn stroke_for_force(&self, force: f64) -> f64 {
        let p = force / self.area;
        if p <= self.p_lin {
            (self.v0 - self.v0 * (self.p0 / p).powf(1.0 / self.r)) / self.area
        } else {
            self.s_lin + (p - self.p_lin) / self.slope_lin
        }
    }

    /// Stored energy from `s = 0` to `s` (J), closed form of the integral of
    /// Eq. (6); used by the energy-conservation tests.
    pub fn energy(&self, s: f64) -> f64 {
        let adiabatic = |s: f64| {
            let vg = self.v0 - s * self.area;
            if (self.r - 1.0).abs() < 1e-12 {
                self.p0 * self.v0 * (self.v0 / vg).ln()
            } else {
                self.p0 * self.v0 / (self.r - 1.0) * ((self.v0 / vg).powf(self.r - 1.0) - 1.0)
            }
        };
        if s < self.s_lin {
            adiabatic(s)
        } else {
            let ds = s - self.s_lin;
            adiabatic(self.s_lin) + self.area * (self.p_lin * ds + 0.5 * self.slope_lin * ds * ds)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn front() -> GasSpring {
        GasSpring::new(2.6e6, 5.18e-3, 0.03246 - 0.00765, 1.4)
    }

    #[test]
    fn closed_form_polytropic_law() {
        let g = front();
        assert_eq!(g.state(0.0).pressure, 2.6e6);
        // Halving the volume multiplies the pressure by 2^r.
        let s_half = 0.5 * g.v0 / g.area;
        let p = g.state(s_half).pressure;
        assert!((p / (2.6e6 * 2f64.powf(1.4)) - 1.0).abs() < 1e-12);
        assert!((g.force(s_half) - p * g.area).abs() < 1e-6);
        assert!(!g.state(s_half).bottomed);
    }

    #[test]
    fn low_volume_continuation_is_c1() {
        let g = front();
        let h = 1e-7;
        let below = g.state(g.s_lin - h).pressure;
        let at = g.state(g.s_lin).pressure;
        let above = g.state(g.s_lin + h).pressure;
        assert!(g.state(g.s_lin + h).bottomed);
        assert!(((at - below) / h / g.slope_lin - 1.0).abs() < 1e-4);
        assert!(((above - at) / h / g.slope_lin - 1.0).abs() < 1e-9);
        // About 209 mm for the front strut (docs/model.md Section 3.2 note).
        assert!((g.s_lin - 0.95 * 5.18e-3 / 0.02481).abs() < 1e-12);
    }

    #[test]
    fn inverse_and_energy_are_consistent() {
        let g = front();
        for &s in &[0.01, 0.1, 0.2, 0.25] {
            let f = g.force(s);
            assert!((g.stroke_for_force(f) - s).abs() < 1e-9, "s = {s}");
            // dE/ds = F
            let h = 1e-6;
            let de = (g.energy(s + h) - g.energy(s - h)) / (2.0 * h);
            assert!((de / f - 1.0).abs() < 1e-6, "s = {s}");
            let k = (g.force(s + h) - g.force(s - h)) / (2.0 * h);
            assert!((k / g.stiffness(s) - 1.0).abs() < 1e-5, "s = {s}");
        }
    }
}
