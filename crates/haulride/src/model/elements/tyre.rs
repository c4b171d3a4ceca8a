//! Point-follower tyre with lift-off (docs/model.md Section 3.1).

/// Linear spring-damper tyre that can only push.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tyre {
    /// Vertical stiffness `k_t` (N/m).
    pub k: f64,
    /// Vertical damping `c_t` (N s/m).
    pub c: f64,
}

impl Tyre {
    /// Contact force `F_t = max(0, k_t*d + c_t*d_dot)` (docs/model.md Section 3.1), with
    /// `d = q - w` the deflection (compression positive) and `d_dot` its rate.
    /// The force pushes the wheel up; zero means the tyre has lifted off.
    #[inline(always)]
    pub fn force(&self, deflection: f64, deflection_rate: f64) -> f64 {
        (self.k * deflection + self.c * deflection_rate).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_in_contact_and_zero_in_lift_off() {
        let t = Tyre { k: 1.8e6, c: 8.0e3 };
        assert_eq!(t.force(0.01, 0.0), 18_000.0);
        assert_eq!(t.force(0.01, 0.5), 18_000.0 + 4_000.0);
        // Wheel above the road: no tension.
        assert_eq!(t.force(-0.01, 0.0), 0.0);
        // Deflected but unloading fast enough to leave the road.
        assert_eq!(t.force(0.001, -1.0), 0.0);
    }
}
