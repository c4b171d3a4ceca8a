//! A radial-basis-function interpolant: the cheap model of the objectives
//! and the constraint violation that [`crate::surrogate`] fits on the
//! designs already evaluated.
//!
//! The model of one output over `n` samples `x_i` (scaled to the unit box
//! of the problem's bounds) is
//!
//! ```text
//! s(x) = sum_i w_i phi(|x - x_i|) + c_0 + sum_k c_k x_k,   phi(r) = r^3,
//! ```
//!
//! the cubic kernel with a linear polynomial tail (Powell 1992, "The theory
//! of radial basis function approximation in 1990", Section 4; Gutmann 2001
//! for its use in optimisation). The weights solve the interpolation
//! conditions `s(x_i) = y_i` with the side conditions `sum_i w_i = 0`,
//! `sum_i w_i x_i = 0`:
//!
//! ```text
//! [ Phi + lambda I   P ] [w]   [y]
//! [ P^T              0 ] [c] = [0],   Phi_ij = phi(|x_i - x_j|), P_i = (1, x_i),
//! ```
//!
//! which has a unique solution whenever the samples do not all lie on one
//! hyperplane (the cubic kernel is conditionally positive definite of
//! order 2). `lambda` is a small ridge relative to the largest kernel
//! value, which keeps nearly coincident samples from making the system
//! singular; with `lambda = 0` the samples are reproduced to round-off.
//! Because of the tail, a linear function is reproduced exactly everywhere.
//! The system is solved once for all outputs by Gaussian elimination with
//! partial pivoting, in a fixed order, so the model is deterministic.

/// Why a model could not be fitted.
#[derive(Clone, Debug, PartialEq)]
pub enum RbfError {
    /// Inputs of different lengths, or outputs of different lengths.
    Shape(String),
    /// Too few samples for the linear tail (`n_var + 1` at least).
    TooFewSamples {
        /// Samples given.
        samples: usize,
        /// Samples needed.
        needed: usize,
    },
    /// The system is singular to working precision (samples on a
    /// hyperplane, or coincident samples without a ridge).
    Singular,
}

impl std::fmt::Display for RbfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RbfError::Shape(reason) => write!(f, "inconsistent samples: {reason}"),
            RbfError::TooFewSamples { samples, needed } => write!(
                f,
                "{samples} samples, but a linear tail needs at least {needed}"
            ),
            RbfError::Singular => write!(f, "the interpolation system is singular"),
        }
    }
}

impl std::error::Error for RbfError {}

/// A fitted cubic RBF interpolant with a linear tail, of one or more
/// outputs over the same samples.
#[derive(Clone, Debug)]
pub struct Rbf {
    lower: Vec<f64>,
    width: Vec<f64>,
    /// Samples scaled to the unit box, one row per sample.
    centres: Vec<Vec<f64>>,
    /// Per output: `n` kernel weights followed by `n_var + 1` tail
    /// coefficients (`c_0`, then one per variable).
    coefficients: Vec<Vec<f64>>,
}

fn cubic(a: &[f64], b: &[f64]) -> f64 {
    let r2: f64 = a.iter().zip(b).map(|(p, q)| (p - q) * (p - q)).sum();
    r2 * r2.sqrt()
}

impl Rbf {
    /// Fits the interpolant of `ys[i]` (one value per output) at `xs[i]`,
    /// both scaled by `bounds` (per variable `(lower, upper)`, `lower <
    /// upper`) to the unit box; `ridge >= 0` is relative to the largest
    /// kernel value among the samples.
    pub fn fit(
        xs: &[Vec<f64>],
        ys: &[Vec<f64>],
        bounds: &[(f64, f64)],
        ridge: f64,
    ) -> Result<Rbf, RbfError> {
        let d = bounds.len();
        let n = xs.len();
        if ys.len() != n {
            return Err(RbfError::Shape(format!(
                "{n} inputs but {} outputs",
                ys.len()
            )));
        }
        if n < d + 1 {
            return Err(RbfError::TooFewSamples {
                samples: n,
                needed: d + 1,
            });
        }
        let n_out = ys[0].len();
        if let Some(i) = xs.iter().position(|x| x.len() != d) {
            return Err(RbfError::Shape(format!(
                "input {i} has {} variables, the bounds {d}",
                xs[i].len()
            )));
        }
        if let Some(i) = ys.iter().position(|y| y.len() != n_out) {
            return Err(RbfError::Shape(format!(
                "output {i} has {} values, output 0 has {n_out}",
                ys[i].len()
            )));
        }
        let lower: Vec<f64> = bounds.iter().map(|b| b.0).collect();
        let width: Vec<f64> = bounds.iter().map(|b| b.1 - b.0).collect();
        let centres: Vec<Vec<f64>> = xs.iter().map(|x| scale(x, &lower, &width)).collect();

        // The augmented system, row-major, with all outputs as right-hand
        // sides.
        let m = n + d + 1;
        let mut a = vec![0.0; m * m];
        let mut largest: f64 = 0.0;
        for i in 0..n {
            for j in 0..i {
                let v = cubic(&centres[i], &centres[j]);
                a[i * m + j] = v;
                a[j * m + i] = v;
                largest = largest.max(v);
            }
        }
        let lambda = ridge * largest.max(f64::MIN_POSITIVE);
        for i in 0..n {
            a[i * m + i] = lambda;
            a[i * m + n] = 1.0;
            a[n * m + i] = 1.0;
            for k in 0..d {
                a[i * m + n + 1 + k] = centres[i][k];
                a[(n + 1 + k) * m + i] = centres[i][k];
            }
        }
        let mut b = vec![0.0; m * n_out];
        for (i, y) in ys.iter().enumerate() {
            b[i * n_out..(i + 1) * n_out].copy_from_slice(y);
        }
        solve_in_place(&mut a, &mut b, m, n_out)?;
        let coefficients = (0..n_out)
            .map(|o| (0..m).map(|r| b[r * n_out + o]).collect())
            .collect();
        Ok(Rbf {
            lower,
            width,
            centres,
            coefficients,
        })
    }

    /// Number of samples the model interpolates.
    pub fn n_samples(&self) -> usize {
        self.centres.len()
    }

    /// The model's value of every output at `x` (unscaled, `n_var`
    /// entries).
    pub fn predict(&self, x: &[f64]) -> Vec<f64> {
        let u = scale(x, &self.lower, &self.width);
        let n = self.centres.len();
        let phi: Vec<f64> = self.centres.iter().map(|c| cubic(&u, c)).collect();
        self.coefficients
            .iter()
            .map(|c| {
                let kernel: f64 = phi.iter().zip(&c[..n]).map(|(p, w)| p * w).sum();
                let tail: f64 = u.iter().zip(&c[n + 1..]).map(|(v, ck)| v * ck).sum();
                kernel + c[n] + tail
            })
            .collect()
    }

    /// Euclidean distance in the unit box from `x` to the nearest sample.
    pub fn distance_to_samples(&self, x: &[f64]) -> f64 {
        let u = scale(x, &self.lower, &self.width);
        self.centres
            .iter()
            .map(|c| cubic(&u, c).cbrt())
            .fold(f64::INFINITY, f64::min)
    }
}

/// `x` mapped to the unit box of the bounds given as `lower` and `width`.
pub(crate) fn scale(x: &[f64], lower: &[f64], width: &[f64]) -> Vec<f64> {
    x.iter()
        .zip(lower.iter().zip(width))
        .map(|(v, (l, w))| (v - l) / w)
        .collect()
}

/// Solves `A X = B` for the `m x m` matrix `a` and the `m x k` right-hand
/// sides `b` (both row-major; `b` becomes `X`) by Gaussian elimination with
/// partial pivoting.
fn solve_in_place(a: &mut [f64], b: &mut [f64], m: usize, k: usize) -> Result<(), RbfError> {
    let scale = a.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    let tiny = scale * m as f64 * f64::EPSILON * 1e-3;
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|&i, &j| a[i * m + col].abs().total_cmp(&a[j * m + col].abs()))
            .expect("non-empty");
        let size = a[pivot * m + col].abs();
        if size.is_nan() || size <= tiny {
            return Err(RbfError::Singular);
        }
        if pivot != col {
            for c in 0..m {
                a.swap(col * m + c, pivot * m + c);
            }
            for c in 0..k {
                b.swap(col * k + c, pivot * k + c);
            }
        }
        let p = a[col * m + col];
        let (upper, lower) = a.split_at_mut((col + 1) * m);
        let pivot_row = &upper[col * m..];
        let (b_upper, b_lower) = b.split_at_mut((col + 1) * k);
        let pivot_rhs = &b_upper[col * k..];
        for (row, rhs) in lower.chunks_exact_mut(m).zip(b_lower.chunks_exact_mut(k)) {
            let f = row[col] / p;
            if f == 0.0 {
                continue;
            }
            for c in col..m {
                row[c] -= f * pivot_row[c];
            }
            for c in 0..k {
                rhs[c] -= f * pivot_rhs[c];
            }
        }
    }
    for col in (0..m).rev() {
        let p = a[col * m + col];
        for c in 0..k {
            let mut v = b[col * k + c];
            for j in col + 1..m {
                v -= a[col * m + j] * b[j * k + c];
            }
            b[col * k + c] = v / p;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    fn samples(n: usize, bounds: &[(f64, f64)], seed: u64) -> Vec<Vec<f64>> {
        let mut rng = Rng::new(seed);
        (0..n)
            .map(|_| bounds.iter().map(|&(l, h)| rng.uniform(l, h)).collect())
            .collect()
    }

    #[test]
    fn solver_solves_a_small_system() {
        // [2 1; 1 3] x = [3; 5] -> x = [0.8, 1.4]; pivoting needed for
        // [0 1; 1 0].
        let mut a = vec![2.0, 1.0, 1.0, 3.0];
        let mut b = vec![3.0, 5.0];
        solve_in_place(&mut a, &mut b, 2, 1).unwrap();
        assert!(
            (b[0] - 0.8).abs() < 1e-15 && (b[1] - 1.4).abs() < 1e-15,
            "{b:?}"
        );
        let mut a = vec![0.0, 1.0, 1.0, 0.0];
        let mut b = vec![2.0, 7.0];
        solve_in_place(&mut a, &mut b, 2, 1).unwrap();
        assert_eq!(b, vec![7.0, 2.0]);
        let mut a = vec![1.0, 2.0, 2.0, 4.0];
        let mut b = vec![1.0, 1.0];
        assert_eq!(
            solve_in_place(&mut a, &mut b, 2, 1),
            Err(RbfError::Singular)
        );
    }

    #[test]
    fn reproduces_its_samples_and_linear_functions() {
        let bounds = [(0.0, 1.0), (-2.0, 3.0), (10.0, 20.0)];
        let xs = samples(80, &bounds, 3);
        let smooth = |x: &[f64]| (3.0 * x[0]).sin() + 0.2 * x[1] * x[1] + (x[2] / 7.0).cos();
        let linear = |x: &[f64]| 1.5 - 2.0 * x[0] + 0.25 * x[1] + 0.1 * x[2];
        let ys: Vec<Vec<f64>> = xs.iter().map(|x| vec![smooth(x), linear(x)]).collect();
        let model = Rbf::fit(&xs, &ys, &bounds, 0.0).unwrap();
        assert_eq!(model.n_samples(), 80);
        for (x, y) in xs.iter().zip(&ys) {
            let p = model.predict(x);
            assert!((p[0] - y[0]).abs() < 1e-9, "{p:?} vs {y:?}");
            assert!((p[1] - y[1]).abs() < 1e-9, "{p:?} vs {y:?}");
            assert_eq!(model.distance_to_samples(x), 0.0);
        }
        for x in samples(200, &bounds, 4) {
            let p = model.predict(&x);
            assert!(
                (p[1] - linear(&x)).abs() < 1e-9,
                "{} vs {}",
                p[1],
                linear(&x)
            );
        }
    }

    #[test]
    fn predicts_a_smooth_function_closely() {
        // 300 random samples of a smooth function of four variables: the
        // interpolant's error on 500 fresh points is below 2 % of the
        // function's range at every point and 0.5 % on average.
        let bounds = [(0.0, 1.0); 4];
        let f = |x: &[f64]| {
            (2.0 * x[0]).sin() * (1.0 + x[1]) + (x[2] - 0.5).powi(2) + 0.3 * (x[3] * 3.0).cos()
        };
        let xs = samples(300, &bounds, 11);
        let ys: Vec<Vec<f64>> = xs.iter().map(|x| vec![f(x)]).collect();
        let model = Rbf::fit(&xs, &ys, &bounds, 1e-12).unwrap();
        let test = samples(500, &bounds, 12);
        let values: Vec<f64> = test.iter().map(|x| f(x)).collect();
        let range = values.iter().cloned().fold(f64::MIN, f64::max)
            - values.iter().cloned().fold(f64::MAX, f64::min);
        let errors: Vec<f64> = test
            .iter()
            .zip(&values)
            .map(|(x, v)| (model.predict(x)[0] - v).abs() / range)
            .collect();
        let max = errors.iter().cloned().fold(0.0, f64::max);
        let mean = errors.iter().sum::<f64>() / errors.len() as f64;
        assert!(max < 0.02, "largest error {max} of the range");
        assert!(mean < 0.005, "mean error {mean} of the range");
    }

    #[test]
    fn bad_samples_are_refused() {
        let bounds = [(0.0, 1.0), (0.0, 1.0)];
        let xs = vec![vec![0.1, 0.2], vec![0.5, 0.5]];
        let ys = vec![vec![1.0], vec![2.0]];
        assert!(matches!(
            Rbf::fit(&xs, &ys, &bounds, 0.0),
            Err(RbfError::TooFewSamples { needed: 3, .. })
        ));
        // All on the line x0 = x1: the linear tail is not determined.
        let xs: Vec<Vec<f64>> = (0..6).map(|i| vec![i as f64 / 6.0; 2]).collect();
        let ys: Vec<Vec<f64>> = (0..6).map(|i| vec![i as f64]).collect();
        assert_eq!(
            Rbf::fit(&xs, &ys, &bounds, 0.0).unwrap_err(),
            RbfError::Singular
        );
        assert!(matches!(
            Rbf::fit(&xs, &ys[..5], &bounds, 0.0),
            Err(RbfError::Shape(_))
        ));
    }
}
