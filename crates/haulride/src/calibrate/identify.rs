//! Identifiability of the free parameters at the calibrated point
//! (`docs/calibration.md`, "Identifiability").
//!
//! The sensitivity matrix `J[i][j] = d r_i / d u_j` of the weighted
//! residuals `r` with respect to the normalised parameters `u` (each range
//! mapped to `[0, 1]`) is taken by central differences (one-sided at a
//! bound). Its singular values `sigma` are the square roots of the
//! eigenvalues of `J^T J`; the condition number `sigma_max / sigma_min`
//! says how far the targets pin the parameters down as a whole (infinite:
//! some combination does not move any target). The linearised covariance
//! `(J^T J)^-1` gives each pair's correlation; a pair near +-1 trades off:
//! the targets fix a combination of the two, not each one.

use serde::{Deserialize, Serialize};

/// A pair of parameters that trade off.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CorrelatedPair {
    /// First parameter's key.
    pub a: String,
    /// Second parameter's key.
    pub b: String,
    /// Their correlation in `(J^T J)^-1`.
    pub correlation: f64,
}

/// The identifiability check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Identifiability {
    /// Parameter keys (columns).
    pub parameters: Vec<String>,
    /// Target labels (rows).
    pub targets: Vec<String>,
    /// `J[i][j] = d r_i / d u_j`.
    pub sensitivity: Vec<Vec<f64>>,
    /// Singular values of `J`, largest first.
    pub singular_values: Vec<f64>,
    /// `sigma_max / sigma_min` (infinite when `sigma_min` is 0).
    pub condition_number: f64,
    /// Column norms of `J`: how strongly each parameter moves the targets.
    pub column_norms: Vec<f64>,
    /// Pairs whose correlation magnitude reaches the threshold.
    pub correlated_pairs: Vec<CorrelatedPair>,
    /// The full correlation matrix (empty when `J^T J` is singular).
    pub correlation: Vec<Vec<f64>>,
}

/// The identifiability check of residual function `r` (normalised
/// arguments) at `u`, with difference step `h`.
pub fn identifiability(
    r: &dyn Fn(&[f64]) -> Vec<f64>,
    u: &[f64],
    h: f64,
    parameters: &[String],
    targets: &[String],
    threshold: f64,
) -> Identifiability {
    let p = u.len();
    let m = targets.len();
    let mut jac = vec![vec![0.0; p]; m];
    for j in 0..p {
        let up = (u[j] + h).min(1.0);
        let dn = (u[j] - h).max(0.0);
        let mut a = u.to_vec();
        a[j] = up;
        let mut b = u.to_vec();
        b[j] = dn;
        let ra = r(&a);
        let rb = r(&b);
        for i in 0..m {
            jac[i][j] = (ra[i] - rb[i]) / (up - dn);
        }
    }
    let mut jtj = vec![vec![0.0; p]; p];
    for a in 0..p {
        for b in 0..p {
            jtj[a][b] = (0..m).map(|i| jac[i][a] * jac[i][b]).sum();
        }
    }
    let (vals, vecs) = symmetric_eigen(&jtj);
    let mut sv: Vec<f64> = vals.iter().map(|v| v.max(0.0).sqrt()).collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    let condition_number = match (sv.first(), sv.last()) {
        (Some(&hi), Some(&lo)) if lo > hi * 1e-12 => hi / lo,
        (Some(_), Some(_)) => f64::INFINITY,
        _ => f64::NAN,
    };
    let column_norms = (0..p)
        .map(|j| (0..m).map(|i| jac[i][j] * jac[i][j]).sum::<f64>().sqrt())
        .collect();
    // Covariance (J^T J)^-1 from the eigen decomposition, when regular.
    let lmax = vals.iter().cloned().fold(0.0, f64::max);
    let regular = p > 0 && vals.iter().all(|&l| l > lmax * 1e-14 && l > 0.0);
    let mut correlation: Vec<Vec<f64>> = vec![];
    let mut pairs = vec![];
    if regular {
        let mut cov = vec![vec![0.0; p]; p];
        for a in 0..p {
            for b in 0..p {
                cov[a][b] = (0..p).map(|k| vecs[a][k] * vecs[b][k] / vals[k]).sum();
            }
        }
        correlation = (0..p)
            .map(|a| {
                (0..p)
                    .map(|b| cov[a][b] / (cov[a][a] * cov[b][b]).sqrt())
                    .collect()
            })
            .collect();
        for a in 0..p {
            for b in a + 1..p {
                let c: f64 = correlation[a][b];
                if c.abs() >= threshold {
                    pairs.push(CorrelatedPair {
                        a: parameters[a].clone(),
                        b: parameters[b].clone(),
                        correlation: c,
                    });
                }
            }
        }
    }
    Identifiability {
        parameters: parameters.to_vec(),
        targets: targets.to_vec(),
        sensitivity: jac,
        singular_values: sv,
        condition_number,
        column_norms,
        correlated_pairs: pairs,
        correlation,
    }
}

/// Eigenvalues and eigenvectors (columns of the second result) of a
/// symmetric matrix by cyclic Jacobi rotations.
pub fn symmetric_eigen(a: &[Vec<f64>]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let mut a: Vec<Vec<f64>> = a.to_vec();
    let mut v = vec![vec![0.0; n]; n];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    crate::model::linalg::jacobi_diagonalise(&mut a, &mut v);
    ((0..n).map(|i| a[i][i]).collect(), v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigen_of_a_known_matrix() {
        let a = vec![vec![2.0, 1.0], vec![1.0, 2.0]];
        let (mut l, _) = symmetric_eigen(&a);
        l.sort_by(|a, b| a.total_cmp(b));
        assert!((l[0] - 1.0).abs() < 1e-12 && (l[1] - 3.0).abs() < 1e-12);
    }

    #[test]
    fn a_pure_combination_is_flagged() {
        // r depends on u0 + u1 (plus a weak separate term): strongly correlated.
        let r = |u: &[f64]| vec![u[0] + u[1], 0.01 * (u[0] - u[1]), u[2]];
        let names = ["a".to_string(), "b".to_string(), "c".to_string()];
        let t = ["r0".to_string(), "r1".to_string(), "r2".to_string()];
        let id = identifiability(&r, &[0.5, 0.5, 0.5], 0.01, &names, &t, 0.9);
        // Singular values sqrt(2), 1 and 0.01*sqrt(2): condition number 100.
        assert!(
            (id.condition_number - 100.0).abs() < 1e-6,
            "{}",
            id.condition_number
        );
        assert_eq!(id.correlated_pairs.len(), 1);
        assert_eq!(id.correlated_pairs[0].a, "a");
        assert!(id.correlated_pairs[0].correlation < -0.99);
    }
}
