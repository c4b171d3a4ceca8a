//! A fixed objective frame for normalised reporting.

use super::check_points;
use super::hypervolume::hypervolume;
use crate::error::OptimError;

/// An (ideal, nadir) frame: objective `f_m` maps to
/// `(f_m - ideal_m) / (nadir_m - ideal_m)`, so the ideal point becomes 0
/// and the nadir point 1 in every coordinate. Fix the frame once (e.g. from
/// the true front, or from engineering limits) to report hypervolume in the
/// same units across runs and generations.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectiveFrame {
    ideal: Vec<f64>,
    nadir: Vec<f64>,
}

impl ObjectiveFrame {
    /// A frame from explicit points; both finite, same length `>= 1`, and
    /// `nadir_m > ideal_m` in every objective.
    pub fn new(ideal: Vec<f64>, nadir: Vec<f64>) -> Result<Self, OptimError> {
        let bad = |reason: String| {
            Err(OptimError::InvalidIndicatorInput {
                indicator: "objective normalisation",
                reason,
            })
        };
        if ideal.is_empty() || ideal.len() != nadir.len() {
            return bad(format!(
                "the ideal point has {} and the nadir point {} coordinates, but they need the same number, at least 1",
                ideal.len(),
                nadir.len()
            ));
        }
        for (m, (&lo, &hi)) in ideal.iter().zip(&nadir).enumerate() {
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return bad(format!(
                    "objective {m} has ideal {lo} and nadir {hi}, but both must be finite with nadir > ideal"
                ));
            }
        }
        Ok(ObjectiveFrame { ideal, nadir })
    }

    /// The frame spanned by a point set: componentwise minimum (ideal) and
    /// maximum (nadir estimate). Fails if the set is empty or flat in some
    /// objective.
    pub fn from_points<V: AsRef<[f64]>>(points: &[V]) -> Result<Self, OptimError> {
        let dim = points.first().map_or(0, |p| p.as_ref().len());
        check_points("objective normalisation", "frame", points, dim)?;
        let mut ideal = vec![f64::INFINITY; dim];
        let mut nadir = vec![f64::NEG_INFINITY; dim];
        for p in points {
            for (m, &v) in p.as_ref().iter().enumerate() {
                ideal[m] = ideal[m].min(v);
                nadir[m] = nadir[m].max(v);
            }
        }
        ObjectiveFrame::new(ideal, nadir)
    }

    /// The ideal point.
    pub fn ideal(&self) -> &[f64] {
        &self.ideal
    }

    /// The nadir point.
    pub fn nadir(&self) -> &[f64] {
        &self.nadir
    }

    /// The normalised images of `points`.
    pub fn normalise<V: AsRef<[f64]>>(&self, points: &[V]) -> Result<Vec<Vec<f64>>, OptimError> {
        check_points("objective normalisation", "input", points, self.ideal.len())?;
        Ok(points
            .iter()
            .map(|p| {
                p.as_ref()
                    .iter()
                    .zip(self.ideal.iter().zip(&self.nadir))
                    .map(|(f, (lo, hi))| (f - lo) / (hi - lo))
                    .collect()
            })
            .collect())
    }

    /// Hypervolume of `points` after normalisation, with respect to a
    /// reference point given in the normalised frame (commonly `1.1` in
    /// every coordinate).
    pub fn hypervolume<V: AsRef<[f64]>>(
        &self,
        points: &[V],
        normalised_reference: &[f64],
    ) -> Result<f64, OptimError> {
        hypervolume(&self.normalise(points)?, normalised_reference)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_ideal_to_zero_and_nadir_to_one() {
        let frame = ObjectiveFrame::new(vec![1.0, -2.0], vec![3.0, 2.0]).unwrap();
        let n = frame
            .normalise(&[[1.0, -2.0], [3.0, 2.0], [2.0, 0.0]])
            .unwrap();
        assert_eq!(n, vec![vec![0.0, 0.0], vec![1.0, 1.0], vec![0.5, 0.5]]);
        // Box from (0.5, 0.5) to (1, 1).
        assert_eq!(frame.hypervolume(&[[2.0, 0.0]], &[1.0, 1.0]).unwrap(), 0.25);
        let from = ObjectiveFrame::from_points(&[[1.0, 2.0], [3.0, -2.0]]).unwrap();
        assert_eq!(from, frame);
    }

    #[test]
    fn rejects_flat_or_inverted_frames() {
        assert!(ObjectiveFrame::new(vec![0.0], vec![0.0]).is_err());
        assert!(ObjectiveFrame::new(vec![0.0, 1.0], vec![1.0]).is_err());
        assert!(ObjectiveFrame::from_points(&[[1.0, 2.0]]).is_err());
        let empty: [[f64; 2]; 0] = [];
        assert!(ObjectiveFrame::from_points(&empty).is_err());
    }
}
