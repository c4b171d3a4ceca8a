//! Standard test problems with known Pareto fronts, for checking and
//! benchmarking optimisers: ZDT1-4, ZDT6 (two objectives), DTLZ1-2 (three
//! objectives) and the constrained BNH, TNK and OSY from Deb's book. All of
//! them evaluate their batch in parallel with rayon.

pub mod constrained;
pub mod dtlz;
pub mod zdt;

use rayon::prelude::*;

use super::dominance::non_dominated_indices;
use super::problem::{Evaluation, Problem};

pub use constrained::{Bnh, Osy, Tnk};
pub use dtlz::{Dtlz, DtlzKind};
pub use zdt::{Zdt, ZdtKind};

/// A [`Problem`] whose Pareto front is known.
pub trait TestProblem: Problem {
    /// Lower-case name, one of [`TEST_PROBLEM_NAMES`].
    fn name(&self) -> &'static str;
    /// About `n_points` points on the true Pareto front, in objective space
    /// (exactly `n_points` for two objectives; see each problem for how
    /// they are placed).
    fn true_front(&self, n_points: usize) -> Vec<Vec<f64>>;
    /// A reference point for hypervolume, dominated by the whole front
    /// (about 1.1 times its nadir point, rounded).
    fn hv_reference(&self) -> Vec<f64>;
}

/// Names accepted by [`by_name`].
pub const TEST_PROBLEM_NAMES: &[&str] = &[
    "zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz1", "dtlz2", "bnh", "tnk", "osy",
];

/// The test problem called `name` (ASCII case ignored) with its usual
/// dimensions, or `None` for a name not in [`TEST_PROBLEM_NAMES`].
pub fn by_name(name: &str) -> Option<Box<dyn TestProblem>> {
    let problem: Box<dyn TestProblem> = match name.to_ascii_lowercase().as_str() {
        "zdt1" => Box::new(Zdt::new(ZdtKind::Zdt1)),
        "zdt2" => Box::new(Zdt::new(ZdtKind::Zdt2)),
        "zdt3" => Box::new(Zdt::new(ZdtKind::Zdt3)),
        "zdt4" => Box::new(Zdt::new(ZdtKind::Zdt4)),
        "zdt6" => Box::new(Zdt::new(ZdtKind::Zdt6)),
        "dtlz1" => Box::new(Dtlz::new(DtlzKind::Dtlz1)),
        "dtlz2" => Box::new(Dtlz::new(DtlzKind::Dtlz2)),
        "bnh" => Box::new(Bnh),
        "tnk" => Box::new(Tnk),
        "osy" => Box::new(Osy),
        _ => return None,
    };
    Some(problem)
}

/// Evaluates `xs` in parallel (rayon `par_iter`, order preserved) with the
/// single-point function `f`. A vector of the wrong length (never passed by
/// the optimiser, see `evaluate_population`) gets NaN objectives, which the
/// optimiser's checks reject, instead of a panic.
pub(crate) fn evaluate_each<F>(xs: &[Vec<f64>], n_var: usize, n_obj: usize, f: F) -> Vec<Evaluation>
where
    F: Fn(&[f64]) -> Evaluation + Sync,
{
    xs.par_iter()
        .map(|x| {
            if x.len() == n_var {
                f(x)
            } else {
                Evaluation::new(vec![f64::NAN; n_obj])
            }
        })
        .collect()
}

/// `n` evenly spaced values from `a` to `b` inclusive (`[a]` for `n = 1`).
pub(crate) fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![a],
        _ => (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// The non-dominated points of a dense two-objective sample, sorted by
/// `f1`, thinned to `n` points evenly spaced by index (all of them if there
/// are fewer). Used where the front is the non-dominated part of a known
/// curve (ZDT3, TNK, OSY).
pub(crate) fn filtered_front(dense: Vec<Vec<f64>>, n: usize) -> Vec<Vec<f64>> {
    let mut front: Vec<Vec<f64>> = non_dominated_indices(&dense)
        .into_iter()
        .map(|i| dense[i].clone())
        .collect();
    front.sort_by(|a, b| a[0].total_cmp(&b[0]));
    front.dedup();
    if front.len() <= n {
        return front;
    }
    if n == 1 {
        return vec![front[0].clone()];
    }
    let last = front.len() - 1;
    (0..n)
        .map(|i| front[(i * last + (n - 1) / 2) / (n - 1)].clone())
        .collect()
}

/// The Das & Dennis (1998) simplex lattice: all points with coordinates
/// `k_m / p`, `sum k_m = p`, for the largest number of partitions `p >= 1`
/// whose lattice has at most `n_points` points (`C(p + M - 1, M - 1)`; the
/// `M` corners at least).
pub(crate) fn simplex_lattice(n_obj: usize, n_points: usize) -> Vec<Vec<f64>> {
    let count = |p: usize| -> usize {
        // C(p + M - 1, M - 1), computed incrementally.
        (1..n_obj).fold(1usize, |c, i| c * (p + i) / i)
    };
    let mut p = 1;
    while count(p + 1) <= n_points {
        p += 1;
    }
    let mut points = Vec::with_capacity(count(p));
    let mut current = Vec::with_capacity(n_obj);
    lattice_rec(n_obj, p, p, &mut current, &mut points);
    points
}

fn lattice_rec(
    n_obj: usize,
    p: usize,
    left: usize,
    current: &mut Vec<f64>,
    out: &mut Vec<Vec<f64>>,
) {
    if current.len() == n_obj - 1 {
        current.push(left as f64 / p as f64);
        out.push(current.clone());
        current.pop();
        return;
    }
    for k in 0..=left {
        current.push(k as f64 / p as f64);
        lattice_rec(n_obj, p, left - k, current, out);
        current.pop();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_resolves_to_itself() {
        for &name in TEST_PROBLEM_NAMES {
            let p = by_name(name).unwrap();
            assert_eq!(p.name(), name);
            assert_eq!(p.hv_reference().len(), p.n_obj());
        }
        assert!(by_name("ZDT1").is_some());
        assert!(by_name("zdt5").is_none());
    }

    #[test]
    fn lattice_sizes() {
        let l = simplex_lattice(3, 100);
        assert_eq!(l.len(), 91); // p = 12
        assert!(l
            .iter()
            .all(|p| (p.iter().sum::<f64>() - 1.0).abs() < 1e-12));
        assert_eq!(simplex_lattice(3, 1).len(), 3);
        assert_eq!(simplex_lattice(2, 11).len(), 11);
    }

    #[test]
    fn thinning_keeps_ends_and_count() {
        let dense: Vec<Vec<f64>> = (0..101).map(|i| vec![i as f64, 100.0 - i as f64]).collect();
        let f = filtered_front(dense, 5);
        let f1: Vec<f64> = f.iter().map(|p| p[0]).collect();
        assert_eq!(f1, vec![0.0, 25.0, 50.0, 75.0, 100.0]);
    }
}
