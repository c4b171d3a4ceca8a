//! Exact hypervolume for two and three objectives.

use super::check_points;
use crate::error::OptimError;

/// Hypervolume (Zitzler & Thiele 1998, "S metric") of `points` with respect
/// to `reference`, for minimisation: the Lebesgue measure of the union of
/// the boxes `[p, reference]`. Points that do not strictly dominate the
/// reference in every coordinate are ignored (they add no volume).
///
/// Exact for 1, 2 and 3 objectives: 2-D by a sweep over the staircase of
/// non-dominated points sorted by `f1`; 3-D by the dimension-sweep
/// algorithm HV3D of Beume, Fonseca, López-Ibáñez, Paquete & Vahrenhold
/// 2009 ("On the complexity of computing the hypervolume indicator", IEEE
/// TEC 13(5), Section III): points in increasing `f3`, the area of the
/// staircase of the points seen so far (in `f1`, `f2`) kept in a balanced
/// search tree and updated with each insertion, so `O(n log n)` time
/// ([`sweep_3d`]). Other dimensions are rejected.
pub fn hypervolume<V: AsRef<[f64]>>(points: &[V], reference: &[f64]) -> Result<f64, OptimError> {
    let dim = reference.len();
    if !(1..=3).contains(&dim) {
        return Err(OptimError::InvalidIndicatorInput {
            indicator: "hypervolume",
            reason: format!("the reference point has {dim} coordinates, but exact hypervolume is implemented for 1, 2 or 3 objectives"),
        });
    }
    check_points("hypervolume", "reference", &[reference], dim)?;
    check_points("hypervolume", "obtained", points, dim)?;
    let inside: Vec<&[f64]> = points
        .iter()
        .map(|p| p.as_ref())
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .collect();
    if inside.is_empty() {
        return Ok(0.0);
    }
    Ok(match dim {
        1 => reference[0] - inside.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
        2 => {
            let mut stair = Staircase::default();
            for p in &inside {
                stair.insert(p[0], p[1]);
            }
            stair.area(reference[0], reference[1])
        }
        _ => sweep_3d(inside, reference),
    })
}

/// A total order on `f64` for tree keys (inputs are finite).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key(f64);

impl Eq for Key {}

impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Key {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// 3-D hypervolume of points that all strictly dominate `reference`, by
/// the `O(n log n)` dimension sweep: the 2-D staircase (`f1` ascending, so
/// `f2` descending) lives in a `BTreeMap` from `f1` to `f2` together with
/// its dominated area inside `[.., r1] x [.., r2]`. A new point that the
/// staircase already dominates in (`f1`, `f2`) is skipped; otherwise the
/// steps it dominates are removed (each point is removed at most once) and
/// the area grows by the part of `[f1, r1] x [f2, r2]` not covered yet.
/// Between consecutive `f3` values the volume grows by area times height.
pub fn sweep_3d(mut points: Vec<&[f64]>, reference: &[f64]) -> f64 {
    use std::collections::BTreeMap;
    points.sort_by(|a, b| a[2].total_cmp(&b[2]));
    let (r1, r2) = (reference[0], reference[1]);
    let mut stair: BTreeMap<Key, f64> = BTreeMap::new();
    let mut area = 0.0;
    let mut volume = 0.0;
    for (k, p) in points.iter().enumerate() {
        let (x, y) = (p[0], p[1]);
        // A step at x with f2 <= y, or strictly left of x with f2 <= y,
        // dominates (x, y) in the first two objectives.
        let left = stair.range(..Key(x)).next_back().map(|(_, &ly)| ly);
        let dominated =
            stair.get(&Key(x)).is_some_and(|&ay| ay <= y) || left.is_some_and(|ly| ly <= y);
        if !dominated {
            // Walk the steps at or right of x: those with f2 >= y are
            // dominated by p; between them the uncovered strip is
            // [from, step) x [y, upper).
            let mut upper = left.unwrap_or(r2);
            let mut from = x;
            let mut removed = Vec::new();
            let mut right_x = r1;
            for (kx, &ky) in stair.range(Key(x)..) {
                if ky < y {
                    right_x = kx.0;
                    break;
                }
                area += (kx.0 - from) * (upper - y);
                from = kx.0;
                upper = ky;
                removed.push(*kx);
            }
            area += (right_x - from) * (upper - y);
            for kx in removed {
                stair.remove(&kx);
            }
            stair.insert(Key(x), y);
        }
        let next = points.get(k + 1).map_or(reference[2], |q| q[2]);
        let height = next - p[2];
        if height > 0.0 {
            volume += area * height;
        }
    }
    volume
}

/// The former `O(n^2)` 3-D sweep (the staircase recomputed per slab), kept
/// as an independent reference to check [`sweep_3d`] against. Points must
/// strictly dominate `reference`.
pub fn sweep_3d_quadratic(mut points: Vec<&[f64]>, reference: &[f64]) -> f64 {
    points.sort_by(|a, b| a[2].total_cmp(&b[2]));
    let mut stair = Staircase::default();
    let mut volume = 0.0;
    for k in 0..points.len() {
        stair.insert(points[k][0], points[k][1]);
        let next = points.get(k + 1).map_or(reference[2], |p| p[2]);
        let height = next - points[k][2];
        if height > 0.0 {
            volume += stair.area(reference[0], reference[1]) * height;
        }
    }
    volume
}

/// Mutually non-dominated 2-D points sorted by `x` ascending (so `y`
/// strictly descending).
#[derive(Default)]
struct Staircase {
    steps: Vec<(f64, f64)>,
}

impl Staircase {
    fn insert(&mut self, x: f64, y: f64) {
        if self.steps.iter().any(|&(sx, sy)| sx <= x && sy <= y) {
            return;
        }
        self.steps.retain(|&(sx, sy)| !(x <= sx && y <= sy));
        let at = self.steps.partition_point(|&(sx, _)| sx < x);
        self.steps.insert(at, (x, y));
    }

    fn area(&self, rx: f64, ry: f64) -> f64 {
        let mut area = 0.0;
        let mut upper = ry;
        for &(x, y) in &self.steps {
            area += (rx - x) * (upper - y);
            upper = y;
        }
        area
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_2d() {
        let pts = [
            [1.0, 3.0],
            [2.0, 2.0],
            [3.0, 1.0],
            [3.0, 3.0], // dominated
            [5.0, 0.0], // beyond the reference in f1: ignored
            [4.0, 0.0], // on the reference boundary: ignored
        ];
        // 3*1 + 2*1 + 1*1
        assert_eq!(hypervolume(&pts, &[4.0, 4.0]).unwrap(), 6.0);
        assert_eq!(hypervolume(&pts[..1], &[4.0, 4.0]).unwrap(), 3.0);
        assert_eq!(hypervolume::<[f64; 2]>(&[], &[4.0, 4.0]).unwrap(), 0.0);
    }

    #[test]
    fn hand_computed_3d() {
        let r = [2.0, 2.0, 2.0];
        assert_eq!(
            hypervolume(&[[0.0, 0.0, 0.0]], &[1.0, 2.0, 3.0]).unwrap(),
            6.0
        );
        // 4 + 2 - overlap 1
        assert_eq!(
            hypervolume(&[[0.0, 0.0, 1.0], [1.0, 1.0, 0.0]], &r).unwrap(),
            5.0
        );
        // 3 * 4 - 3 * 2 + 1 (inclusion-exclusion)
        let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(hypervolume(&axes, &r).unwrap(), 7.0);
        // Adding dominated and outside points changes nothing.
        let more = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [1.0, 0.0, 0.0],
            [0.0, 0.0, 2.5],
        ];
        assert_eq!(hypervolume(&more, &r).unwrap(), 7.0);
    }

    #[test]
    fn bad_input_is_rejected() {
        assert!(hypervolume(&[[0.0; 4]], &[1.0; 4]).is_err());
        assert!(hypervolume(&[vec![0.0, 0.0, 0.0]], &[1.0, 1.0]).is_err());
        assert!(hypervolume(&[[f64::NAN, 0.0]], &[1.0, 1.0]).is_err());
        assert!(hypervolume(&[[0.0, 0.0]], &[f64::INFINITY, 1.0]).is_err());
        assert_eq!(hypervolume(&[[0.5], [0.25]], &[1.0]).unwrap(), 0.75);
    }
}
