//! Elastomer end stops of a strut (docs/model.md Section 3.2, item 3).

/// Bump (compression) and rebound (extension) stops outside `0 <= s <= s_max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndStop {
    /// Stop stiffness `k_stop` (N/m).
    pub k: f64,
    /// Stop damping `c_stop` (N s/m).
    pub c: f64,
    /// Stroke at which the bump stop engages `s_max` (m).
    pub s_max: f64,
}

impl EndStop {
    /// Stop force (positive pushes the chassis up, like the strut force):
    /// `k*(s - s_max) + c*s_dot` beyond `s_max` (never negative),
    /// `k*s + c*s_dot` below 0 (never positive), zero in between.
    #[inline(always)]
    pub fn force(&self, s: f64, s_dot: f64) -> f64 {
        if s > self.s_max {
            (self.k * (s - self.s_max) + self.c * s_dot).max(0.0)
        } else if s < 0.0 {
            (self.k * s + self.c * s_dot).min(0.0)
        } else {
            0.0
        }
    }

    /// True when a stop is engaged at stroke `s`.
    #[inline(always)]
    pub fn engaged(&self, s: f64) -> bool {
        s > self.s_max || s < 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_and_one_sided() {
        let e = EndStop {
            k: 2.0e7,
            c: 2.0e4,
            s_max: 0.234,
        };
        assert_eq!(e.force(0.1, 5.0), 0.0);
        assert!((e.force(0.244, 0.0) - 2.0e5).abs() < 1e-6);
        assert!((e.force(0.244, 1.0) - 2.2e5).abs() < 1e-6);
        // Leaving the bump stop fast: it cannot pull.
        assert_eq!(e.force(0.235, -10.0), 0.0);
        assert!((e.force(-0.01, 0.0) + 2.0e5).abs() < 1e-6);
        // Leaving the rebound stop fast: it cannot push.
        assert_eq!(e.force(-0.001, 10.0), 0.0);
        assert!(e.engaged(0.3) && e.engaged(-0.1) && !e.engaged(0.1));
    }
}
