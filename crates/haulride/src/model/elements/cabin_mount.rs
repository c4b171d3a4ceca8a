//! Linear cabin mount (docs/model.md Section 3.3).

/// Linear spring-damper between chassis and cabin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CabinMount {
    /// Stiffness `k_c` (N/m).
    pub k: f64,
    /// Damping `c_c` (N s/m).
    pub c: f64,
}

impl CabinMount {
    /// `F_c = k_c*e + c_c*e_dot` with `e = z_chassis_point - z_cabin_point`;
    /// the force pushes the cabin up and the chassis down (docs/model.md Section 3.3).
    #[inline(always)]
    pub fn force(&self, e: f64, e_dot: f64) -> f64 {
        self.k * e + self.c * e_dot
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_both_ways() {
        let m = CabinMount { k: 4.0e5, c: 8.0e3 };
        assert_eq!(m.force(0.01, 0.0), 4_000.0);
        assert_eq!(m.force(-0.01, 0.0), -4_000.0);
        assert_eq!(m.force(0.0, 0.1), 800.0);
    }
}
