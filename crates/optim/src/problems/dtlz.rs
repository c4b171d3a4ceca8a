//! DTLZ1 and DTLZ2 with three objectives (Deb, Thiele, Laumanns & Zitzler
//! 2005, "Scalable test problems for evolutionary multiobjective
//! optimization", in Evolutionary Multiobjective Optimization, Springer,
//! Section 5.1 (DTLZ1) and 5.2 (DTLZ2)).

use std::f64::consts::PI;

use super::{evaluate_each, simplex_lattice, TestProblem};
use crate::problem::{Evaluation, Problem};

/// Number of objectives of the DTLZ problems provided here.
const N_OBJ: usize = 3;

/// Which DTLZ problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DtlzKind {
    /// Linear front `sum f_m = 0.5`, multimodal `g` (`11^k - 1` local
    /// fronts); `k = 5`, 7 variables.
    Dtlz1,
    /// Spherical front `sum f_m^2 = 1`; `k = 10`, 12 variables.
    Dtlz2,
}

/// A three-objective DTLZ problem with its usual `n_var = M - 1 + k`, all
/// variables in `[0, 1]`; the front is reached for `x_M.. = 0.5` (`g = 0`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dtlz {
    kind: DtlzKind,
    n_var: usize,
}

impl Dtlz {
    /// The problem `kind` with three objectives and its usual `n_var`.
    pub fn new(kind: DtlzKind) -> Self {
        let k = match kind {
            DtlzKind::Dtlz1 => 5,
            DtlzKind::Dtlz2 => 10,
        };
        Dtlz {
            kind,
            n_var: N_OBJ - 1 + k,
        }
    }

    /// Objectives of one decision vector.
    pub fn objectives(&self, x: &[f64]) -> Vec<f64> {
        let (position, distance) = x.split_at(N_OBJ - 1);
        let mut f = vec![0.0; N_OBJ];
        match self.kind {
            DtlzKind::Dtlz1 => {
                let k = distance.len() as f64;
                let g = 100.0
                    * (k + distance
                        .iter()
                        .map(|&xi| (xi - 0.5).powi(2) - (20.0 * PI * (xi - 0.5)).cos())
                        .sum::<f64>());
                for (m, fm) in f.iter_mut().enumerate() {
                    // f_m = 0.5 (1 + g) x_1 ... x_{M-m-1} (1 - x_{M-m}), 0-based m.
                    let n_prod = N_OBJ - 1 - m;
                    let mut v = 0.5 * (1.0 + g);
                    v *= position[..n_prod].iter().product::<f64>();
                    if m > 0 {
                        v *= 1.0 - position[n_prod];
                    }
                    *fm = v;
                }
            }
            DtlzKind::Dtlz2 => {
                let g: f64 = distance.iter().map(|&xi| (xi - 0.5).powi(2)).sum();
                for (m, fm) in f.iter_mut().enumerate() {
                    let n_prod = N_OBJ - 1 - m;
                    let mut v = 1.0 + g;
                    v *= position[..n_prod]
                        .iter()
                        .map(|&xi| (0.5 * PI * xi).cos())
                        .product::<f64>();
                    if m > 0 {
                        v *= (0.5 * PI * position[n_prod]).sin();
                    }
                    *fm = v;
                }
            }
        }
        f
    }
}

impl Problem for Dtlz {
    fn n_var(&self) -> usize {
        self.n_var
    }
    fn n_obj(&self) -> usize {
        N_OBJ
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); self.n_var]
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        evaluate_each(xs, self.n_var, N_OBJ, |x| {
            Evaluation::new(self.objectives(x))
        })
    }
}

impl TestProblem for Dtlz {
    fn name(&self) -> &'static str {
        match self.kind {
            DtlzKind::Dtlz1 => "dtlz1",
            DtlzKind::Dtlz2 => "dtlz2",
        }
    }

    /// The largest Das–Dennis simplex lattice with at most `n_points`
    /// points (`(p+1)(p+2)/2`, e.g. 91 for 100, 990 for 1000), scaled to
    /// `sum f = 0.5` (DTLZ1) or projected radially onto the unit sphere
    /// (DTLZ2).
    fn true_front(&self, n_points: usize) -> Vec<Vec<f64>> {
        if n_points == 0 {
            return Vec::new();
        }
        simplex_lattice(N_OBJ, n_points)
            .into_iter()
            .map(|w| match self.kind {
                DtlzKind::Dtlz1 => w.iter().map(|v| 0.5 * v).collect(),
                DtlzKind::Dtlz2 => {
                    let norm = w.iter().map(|v| v * v).sum::<f64>().sqrt();
                    w.iter().map(|v| v / norm).collect()
                }
            })
            .collect()
    }

    /// `(0.55, 0.55, 0.55)` for DTLZ1, `(1.1, 1.1, 1.1)` for DTLZ2.
    fn hv_reference(&self) -> Vec<f64> {
        match self.kind {
            DtlzKind::Dtlz1 => vec![0.55; N_OBJ],
            DtlzKind::Dtlz2 => vec![1.1; N_OBJ],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn optimal_decisions_land_on_the_analytic_front() {
        let mut rng = Rng::new(4);
        for kind in [DtlzKind::Dtlz1, DtlzKind::Dtlz2] {
            let p = Dtlz::new(kind);
            for _ in 0..100 {
                let mut x = vec![0.5; p.n_var()];
                x[0] = rng.next_f64();
                x[1] = rng.next_f64();
                let f = p.objectives(&x);
                let on_front = match kind {
                    DtlzKind::Dtlz1 => f.iter().sum::<f64>() - 0.5,
                    DtlzKind::Dtlz2 => f.iter().map(|v| v * v).sum::<f64>() - 1.0,
                };
                assert!(on_front.abs() < 1e-12, "{kind:?}: {f:?}");
            }
        }
        assert_eq!(Dtlz::new(DtlzKind::Dtlz1).n_var(), 7);
        assert_eq!(Dtlz::new(DtlzKind::Dtlz2).n_var(), 12);
        let front = Dtlz::new(DtlzKind::Dtlz2).true_front(1000);
        assert_eq!(front.len(), 990);
        assert!(front
            .iter()
            .all(|f| (f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12));
    }
}
