//! Constrained two-objective test problems from Deb 2001, "Multi-Objective
//! Optimization Using Evolutionary Algorithms", Wiley, Section 14.1.2 /
//! Table 35: BNH (Binh & Korn 1997), TNK (Tanaka 1995) and OSY (Osyczka &
//! Kundu 1995). Constraints are written `g_j(x) <= 0`, aggregated with
//! `aggregate_violation`, and the raw `g_j` are carried in the evaluation's
//! `extras`.

use super::{evaluate_each, filtered_front, linspace, TestProblem};
use crate::problem::{Evaluation, Problem};

fn constrained(objectives: Vec<f64>, g: Vec<f64>) -> Evaluation {
    Evaluation::with_constraints(objectives, &g).with_extras(g)
}

/// BNH: `f1 = 4 x1^2 + 4 x2^2`, `f2 = (x1 - 5)^2 + (x2 - 5)^2` on
/// `x1 in [0, 5]`, `x2 in [0, 3]`, with `(x1 - 5)^2 + x2^2 <= 25` and
/// `(x1 - 8)^2 + (x2 + 3)^2 >= 7.7` (neither is active on the front).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Bnh;

impl Bnh {
    /// Objectives and constraint values `g <= 0` of one decision vector.
    pub fn evaluate(x: &[f64]) -> Evaluation {
        let (x1, x2) = (x[0], x[1]);
        let f1 = 4.0 * x1 * x1 + 4.0 * x2 * x2;
        let f2 = (x1 - 5.0).powi(2) + (x2 - 5.0).powi(2);
        let g1 = (x1 - 5.0).powi(2) + x2 * x2 - 25.0;
        let g2 = 7.7 - (x1 - 8.0).powi(2) - (x2 + 3.0).powi(2);
        constrained(vec![f1, f2], vec![g1, g2])
    }
}

impl Problem for Bnh {
    fn n_var(&self) -> usize {
        2
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn n_constr(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 5.0), (0.0, 3.0)]
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        evaluate_each(xs, 2, 2, Bnh::evaluate)
    }
}

impl TestProblem for Bnh {
    fn name(&self) -> &'static str {
        "bnh"
    }

    /// Analytic: the Pareto set is `x1 = x2 = t in [0, 3]` followed by
    /// `x2 = 3, x1 in [3, 5]`; `n_points` values of `f1` evenly spaced in
    /// `[0, 136]`, mapped back to that set.
    fn true_front(&self, n_points: usize) -> Vec<Vec<f64>> {
        linspace(0.0, 136.0, n_points)
            .into_iter()
            .map(|f1| {
                let x = if f1 <= 72.0 {
                    let t = (f1 / 8.0).sqrt();
                    [t, t]
                } else {
                    [((f1 - 36.0) / 4.0).sqrt(), 3.0]
                };
                Bnh::evaluate(&x).objectives
            })
            .collect()
    }

    /// `(140, 55)`.
    fn hv_reference(&self) -> Vec<f64> {
        vec![140.0, 55.0]
    }
}

/// TNK: `f1 = x1`, `f2 = x2` on `[0, pi]^2`, with
/// `x1^2 + x2^2 - 1 - 0.1 cos(16 atan(x1/x2)) >= 0` and
/// `(x1 - 0.5)^2 + (x2 - 0.5)^2 <= 0.5`. `atan(x1/x2)` is evaluated as
/// `atan2(x1, x2)`, equal for `x2 > 0` and defined on the bound `x2 = 0`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tnk;

impl Tnk {
    /// Objectives and constraint values `g <= 0` of one decision vector.
    pub fn evaluate(x: &[f64]) -> Evaluation {
        let (x1, x2) = (x[0], x[1]);
        let g1 = -(x1 * x1 + x2 * x2 - 1.0 - 0.1 * (16.0 * x1.atan2(x2)).cos());
        let g2 = (x1 - 0.5).powi(2) + (x2 - 0.5).powi(2) - 0.5;
        constrained(vec![x1, x2], vec![g1, g2])
    }
}

impl Problem for Tnk {
    fn n_var(&self) -> usize {
        2
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn n_constr(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, std::f64::consts::PI); 2]
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        evaluate_each(xs, 2, 2, Tnk::evaluate)
    }
}

impl TestProblem for Tnk {
    fn name(&self) -> &'static str {
        "tnk"
    }

    /// Sampled: the front lies on the wavy boundary of the first
    /// constraint. In polar form `x = r (cos th, sin th)` that boundary is
    /// `r(th) = sqrt(1 + 0.1 cos(16 th))` (since `atan(x1/x2) = pi/2 - th`).
    /// `max(50 n, 20000)` angles in `[0, pi/2]` are mapped to the boundary,
    /// points violating the second constraint dropped, the non-dominated
    /// rest kept (a disconnected front) and thinned evenly to `n_points`.
    fn true_front(&self, n_points: usize) -> Vec<Vec<f64>> {
        let dense = linspace(0.0, 0.5 * std::f64::consts::PI, (50 * n_points).max(20_000))
            .into_iter()
            .map(|th: f64| {
                let r = (1.0 + 0.1 * (16.0 * th).cos()).sqrt();
                vec![r * th.cos(), r * th.sin()]
            })
            .filter(|x| (x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2) <= 0.5)
            .collect();
        filtered_front(dense, n_points)
    }

    /// `(1.2, 1.2)`.
    fn hv_reference(&self) -> Vec<f64> {
        vec![1.2, 1.2]
    }
}

/// OSY: six variables, `f1 = -(25 (x1-2)^2 + (x2-2)^2 + (x3-1)^2 + (x4-4)^2
/// + (x5-1)^2)`, `f2 = sum x_i^2`, with six constraints:
/// `x1 + x2 >= 2`, `x1 + x2 <= 6`, `x2 - x1 <= 2`, `x1 - 3 x2 <= 2`,
/// `(x3 - 3)^2 + x4 <= 4`, `(x5 - 3)^2 + x6 >= 4`; bounds
/// `x1, x2, x6 in [0, 10]`, `x3, x5 in [1, 5]`, `x4 in [0, 6]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Osy;

impl Osy {
    /// Objectives and constraint values `g <= 0` of one decision vector.
    pub fn evaluate(x: &[f64]) -> Evaluation {
        let f1 = -(25.0 * (x[0] - 2.0).powi(2)
            + (x[1] - 2.0).powi(2)
            + (x[2] - 1.0).powi(2)
            + (x[3] - 4.0).powi(2)
            + (x[4] - 1.0).powi(2));
        let f2 = x.iter().map(|v| v * v).sum();
        // Each constraint divided by its constant, as in pymoo's OSY, so
        // that the aggregated violation weighs them alike (Deb 2000,
        // Section 4.1 normalises constraints the same way).
        let g = vec![
            (2.0 - x[0] - x[1]) / 2.0,
            (x[0] + x[1] - 6.0) / 6.0,
            (x[1] - x[0] - 2.0) / 2.0,
            (x[0] - 3.0 * x[1] - 2.0) / 2.0,
            ((x[2] - 3.0).powi(2) + x[3] - 4.0) / 4.0,
            (4.0 - (x[4] - 3.0).powi(2) - x[5]) / 4.0,
        ];
        constrained(vec![f1, f2], g)
    }

    /// Decision vectors on the five segments of Deb's Table for OSY
    /// (regions AB, BC, CD, DE, EF; CD and DE sampled beyond their optimal
    /// parts, which the non-dominated filter removes), `m` per segment.
    fn boundary_segments(m: usize) -> Vec<[f64; 6]> {
        let mut xs = Vec::with_capacity(5 * m);
        for t in linspace(0.0, 1.0, m) {
            xs.push([5.0, 1.0, 1.0 + 4.0 * t, 0.0, 5.0, 0.0]); // AB
            xs.push([5.0, 1.0, 1.0 + 4.0 * t, 0.0, 1.0, 0.0]); // BC
            let x1 = 2.0 + 3.0 * t;
            xs.push([x1, (x1 - 2.0) / 3.0, 1.0, 0.0, 1.0, 0.0]); // CD
            xs.push([0.0, 2.0, 1.0 + 4.0 * t, 0.0, 1.0, 0.0]); // DE
            xs.push([t, 2.0 - t, 1.0, 0.0, 1.0, 0.0]); // EF
        }
        xs
    }
}

impl Problem for Osy {
    fn n_var(&self) -> usize {
        6
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn n_constr(&self) -> usize {
        6
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![
            (0.0, 10.0),
            (0.0, 10.0),
            (1.0, 5.0),
            (0.0, 6.0),
            (1.0, 5.0),
            (0.0, 10.0),
        ]
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        evaluate_each(xs, 6, 2, Osy::evaluate)
    }
}

impl TestProblem for Osy {
    fn name(&self) -> &'static str {
        "osy"
    }

    /// Sampled: the Pareto set is known to lie on five segments of the
    /// constraint boundaries (Deb 2001, Section 14.1.2: `x4 = x6 = 0`;
    /// AB, BC: `x1 = 5, x2 = 1`, `x3 in [1, 5]`, `x5 = 5` resp. `1`;
    /// CD: `x2 = (x1 - 2)/3, x3 = x5 = 1`; DE: `x1 = 0, x2 = 2, x5 = 1`;
    /// EF: `x2 = 2 - x1, x1 in [0, 1], x3 = x5 = 1`). Each segment is sampled
    /// at `max(20 n, 4000)` points, the objectives are filtered to the
    /// non-dominated set and thinned evenly to `n_points`.
    fn true_front(&self, n_points: usize) -> Vec<Vec<f64>> {
        let dense = Osy::boundary_segments((20 * n_points).max(4000))
            .iter()
            .map(|x| Osy::evaluate(x).objectives)
            .collect();
        filtered_front(dense, n_points)
    }

    /// `(0, 80)`.
    fn hv_reference(&self) -> Vec<f64> {
        vec![0.0, 80.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bnh_front_is_feasible_and_spans_the_known_range() {
        let f = Bnh.true_front(101);
        assert_eq!(f.len(), 101);
        assert_eq!(f[0], vec![0.0, 50.0]);
        assert!((f[100][0] - 136.0).abs() < 1e-9 && (f[100][1] - 4.0).abs() < 1e-9);
        assert!(f.windows(2).all(|w| w[1][0] > w[0][0] && w[1][1] < w[0][1]));
    }

    #[test]
    fn tnk_front_points_are_feasible_boundary_points() {
        let f = Tnk.true_front(200);
        assert_eq!(f.len(), 200);
        for p in &f {
            let e = Tnk::evaluate(p);
            assert!(e.extras[0].abs() < 1e-9 && e.extras[1] <= 1e-12, "{p:?}");
        }
        // Known extent: f1 from about 0.04 to about 1.04.
        assert!(f[0][0] < 0.1 && f[199][0] > 1.0);
    }

    #[test]
    fn osy_front_is_feasible_and_joins_the_known_corners() {
        let f = Osy.true_front(300);
        assert_eq!(f.len(), 300);
        // A = (-274, 76) and F = (-42, 4).
        assert!((f[0][0] + 274.0).abs() < 1e-9 && (f[0][1] - 76.0).abs() < 1e-9);
        assert!((f[299][0] + 42.0).abs() < 1e-9 && (f[299][1] - 4.0).abs() < 1e-9);
        for x in Osy::boundary_segments(50) {
            assert!(Osy::evaluate(&x).violation < 1e-12);
        }
    }
}
