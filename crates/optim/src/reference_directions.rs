//! Das & Dennis (1998) reference directions: the simplex lattice of
//! "Normal-boundary intersection", used by NSGA-III (Deb & Jain 2014,
//! Section IV-B, eq. 1).

/// Number of Das-Dennis directions for `n_obj` objectives and `p`
/// partitions: `C(p + M - 1, M - 1)`.
pub fn das_dennis_count(n_obj: usize, p: usize) -> usize {
    (1..n_obj).fold(1usize, |c, i| c * (p + i) / i)
}

/// All points with coordinates `k_m / p`, integers `k_m >= 0`,
/// `sum k_m = p`: [`das_dennis_count`] points on the unit simplex, in
/// lexicographic order of `(k_1, k_2, ...)`. `n_obj >= 1`, `p >= 1`.
pub fn das_dennis(n_obj: usize, p: usize) -> Vec<Vec<f64>> {
    let mut out = Vec::with_capacity(das_dennis_count(n_obj, p));
    let mut current = Vec::with_capacity(n_obj);
    if n_obj > 0 && p > 0 {
        lattice(n_obj, p, p, &mut current, &mut out);
    }
    out
}

fn lattice(n_obj: usize, p: usize, left: usize, current: &mut Vec<f64>, out: &mut Vec<Vec<f64>>) {
    if current.len() == n_obj - 1 {
        current.push(left as f64 / p as f64);
        out.push(current.clone());
        current.pop();
        return;
    }
    for k in 0..=left {
        current.push(k as f64 / p as f64);
        lattice(n_obj, p, left - k, current, out);
        current.pop();
    }
}
