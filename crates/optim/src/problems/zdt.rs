//! The ZDT test suite (Zitzler, Deb & Thiele 2000, "Comparison of
//! multiobjective evolutionary algorithms: empirical results",
//! Evolutionary Computation 8(2), Section 4, problems T1-T4 and T6).

use std::f64::consts::PI;

use super::{evaluate_each, filtered_front, linspace, TestProblem};
use crate::problem::{Evaluation, Problem};

/// Which ZDT problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ZdtKind {
    /// Convex front `f2 = 1 - sqrt(f1)`, 30 variables in `[0, 1]`.
    Zdt1,
    /// Non-convex front `f2 = 1 - f1^2`, 30 variables in `[0, 1]`.
    Zdt2,
    /// Disconnected front (five pieces), 30 variables in `[0, 1]`.
    Zdt3,
    /// Multimodal (`21^9` local fronts), front of ZDT1; `x1` in `[0, 1]`,
    /// nine variables in `[-5, 5]`.
    Zdt4,
    /// Non-uniform density, front `f2 = 1 - f1^2` for
    /// `f1 >= 0.2807753191`; 10 variables in `[0, 1]`.
    Zdt6,
}

/// A ZDT problem with its usual number of variables (30, 30, 30, 10, 10).
/// Two objectives `f1(x1)` and `f2 = g(x2..n) h(f1, g)`, minimised; the
/// front is reached for `g = 1` (`x2..n = 0`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Zdt {
    kind: ZdtKind,
    n_var: usize,
}

/// Smallest `f1 = 1 - exp(-4 x1) sin^6(6 pi x1)` of ZDT6 on `[0, 1]`, the
/// left end of its front (value as used by pymoo; checked by a test).
pub const ZDT6_F1_MIN: f64 = 0.280_775_319_1;

impl Zdt {
    /// The problem `kind` with its usual number of variables.
    pub fn new(kind: ZdtKind) -> Self {
        let n_var = match kind {
            ZdtKind::Zdt1 | ZdtKind::Zdt2 | ZdtKind::Zdt3 => 30,
            ZdtKind::Zdt4 | ZdtKind::Zdt6 => 10,
        };
        Zdt { kind, n_var }
    }

    /// Objectives of one decision vector.
    pub fn objectives(&self, x: &[f64]) -> [f64; 2] {
        let tail = &x[1..];
        let m = tail.len() as f64;
        match self.kind {
            ZdtKind::Zdt1 | ZdtKind::Zdt2 | ZdtKind::Zdt3 => {
                let f1 = x[0];
                let g = 1.0 + 9.0 * tail.iter().sum::<f64>() / m;
                let r = f1 / g;
                let h = match self.kind {
                    ZdtKind::Zdt1 => 1.0 - r.sqrt(),
                    ZdtKind::Zdt2 => 1.0 - r * r,
                    _ => 1.0 - r.sqrt() - r * (10.0 * PI * f1).sin(),
                };
                [f1, g * h]
            }
            ZdtKind::Zdt4 => {
                let f1 = x[0];
                let g = 1.0
                    + 10.0 * m
                    + tail
                        .iter()
                        .map(|&xi| xi * xi - 10.0 * (4.0 * PI * xi).cos())
                        .sum::<f64>();
                [f1, g * (1.0 - (f1 / g).sqrt())]
            }
            ZdtKind::Zdt6 => {
                let f1 = 1.0 - (-4.0 * x[0]).exp() * (6.0 * PI * x[0]).sin().powi(6);
                let g = 1.0 + 9.0 * (tail.iter().sum::<f64>() / m).powf(0.25);
                let r = f1 / g;
                [f1, g * (1.0 - r * r)]
            }
        }
    }
}

impl Problem for Zdt {
    fn n_var(&self) -> usize {
        self.n_var
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        let mut b = vec![(0.0, 1.0); self.n_var];
        if self.kind == ZdtKind::Zdt4 {
            b[1..].fill((-5.0, 5.0));
        }
        b
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        evaluate_each(xs, self.n_var, 2, |x| {
            Evaluation::new(self.objectives(x).to_vec())
        })
    }
}

impl TestProblem for Zdt {
    fn name(&self) -> &'static str {
        match self.kind {
            ZdtKind::Zdt1 => "zdt1",
            ZdtKind::Zdt2 => "zdt2",
            ZdtKind::Zdt3 => "zdt3",
            ZdtKind::Zdt4 => "zdt4",
            ZdtKind::Zdt6 => "zdt6",
        }
    }

    /// `n_points` values of `f1` evenly spaced over the front's range with
    /// `f2 = h(f1, 1)`. ZDT3: `f2 = 1 - sqrt(f1) - f1 sin(10 pi f1)` on a
    /// grid of `max(50 n, 10000)` values of `f1` in `[0, 1]`, filtered to its
    /// non-dominated part (the five disconnected pieces) and thinned evenly.
    fn true_front(&self, n_points: usize) -> Vec<Vec<f64>> {
        match self.kind {
            ZdtKind::Zdt1 | ZdtKind::Zdt4 => linspace(0.0, 1.0, n_points)
                .into_iter()
                .map(|f1| vec![f1, 1.0 - f1.sqrt()])
                .collect(),
            ZdtKind::Zdt2 => linspace(0.0, 1.0, n_points)
                .into_iter()
                .map(|f1| vec![f1, 1.0 - f1 * f1])
                .collect(),
            ZdtKind::Zdt6 => linspace(ZDT6_F1_MIN, 1.0, n_points)
                .into_iter()
                .map(|f1| vec![f1, 1.0 - f1 * f1])
                .collect(),
            ZdtKind::Zdt3 => {
                let dense = linspace(0.0, 1.0, (50 * n_points).max(10_000))
                    .into_iter()
                    .map(|f1| vec![f1, 1.0 - f1.sqrt() - f1 * (10.0 * PI * f1).sin()])
                    .collect();
                filtered_front(dense, n_points)
            }
        }
    }

    /// `(1.1, 1.1)` for all ZDT problems (ZDT3's `f2` reaches about -0.77,
    /// still below the reference).
    fn hv_reference(&self) -> Vec<f64> {
        vec![1.1, 1.1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_optimal_decisions_lie_on_the_true_front() {
        for kind in [ZdtKind::Zdt1, ZdtKind::Zdt2, ZdtKind::Zdt4] {
            let p = Zdt::new(kind);
            let front = p.true_front(11);
            assert_eq!(front.len(), 11);
            for (i, point) in front.iter().enumerate() {
                let mut x = vec![0.0; p.n_var()];
                x[0] = i as f64 / 10.0;
                let f = p.objectives(&x);
                assert!((f[0] - point[0]).abs() < 1e-12 && (f[1] - point[1]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn zdt3_front_is_disconnected_and_zdt6_starts_at_its_minimum() {
        let front = Zdt::new(ZdtKind::Zdt3).true_front(500);
        assert_eq!(front.len(), 500);
        // Five pieces: gaps in f1 much larger than the sampling step.
        let gaps = front
            .windows(2)
            .filter(|w| w[1][0] - w[0][0] > 0.05)
            .count();
        assert_eq!(gaps, 4);
        assert!(front.iter().any(|p| p[1] < -0.77));

        let p = Zdt::new(ZdtKind::Zdt6);
        let min_f1 = (0..=200_000)
            .map(|i| {
                let mut x = vec![0.0; 10];
                x[0] = i as f64 / 200_000.0;
                p.objectives(&x)[0]
            })
            .fold(f64::INFINITY, f64::min);
        assert!((min_f1 - ZDT6_F1_MIN).abs() < 1e-8, "{min_f1}");
    }

    #[test]
    fn batch_evaluation_keeps_order_and_bounds_match() {
        let p = Zdt::new(ZdtKind::Zdt4);
        assert_eq!(p.bounds()[0], (0.0, 1.0));
        assert_eq!(p.bounds()[9], (-5.0, 5.0));
        let xs: Vec<Vec<f64>> = (0..50).map(|i| vec![i as f64 / 50.0; 10]).collect();
        let batch = p.evaluate_batch(&xs);
        for (x, e) in xs.iter().zip(&batch) {
            assert_eq!(e.objectives, p.objectives(x).to_vec());
        }
        assert!(p.evaluate_batch(&[vec![0.5]])[0].objectives[0].is_nan());
    }
}
