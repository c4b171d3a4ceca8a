//! A two-track road profile on a uniform grid, and its hot-loop reader.

use super::{Result, RoadError};

/// Largest number of grid points of one profile (2^23, 419 km at 0.05 m);
/// keeps a mistyped length or spacing from exhausting memory.
pub const MAX_GRID_POINTS: usize = 1 << 23;

/// Heights and slopes of both tracks at one distance (docs/model.md Section 7):
/// the tyre reads `q = left` or `right` and `qdot = dq/dS * v(t)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackSample {
    /// Left track height (m).
    pub left: f64,
    /// Right track height (m).
    pub right: f64,
    /// Left track slope `dq/dS` (m/m).
    pub dleft_ds: f64,
    /// Right track slope `dq/dS` (m/m).
    pub dright_ds: f64,
}

/// One grid cell `[S_i, S_i + dx)`: start heights and their increments over
/// the cell, `[left_i, left_{i+1} - left_i, right_i, right_{i+1} - right_i]`,
/// interleaved so that one lookup (and one bounds check) serves both tracks.
type Cell = [f64; 4];

/// Left and right track heights (m) on the grid `S_i = i*dx`, `i = 0..len`,
/// from `S = 0`. The road is flat at zero for `S < 0`.
///
/// Built by [`crate::road::generate`], [`crate::road::read_csv`] or
/// [`RoadProfile::new`]; immutable afterwards so the reader's cell table
/// cannot go stale.
#[derive(Clone, Debug)]
pub struct RoadProfile {
    dx: f64,
    inv_dx: f64,
    left: Vec<f64>,
    right: Vec<f64>,
    cells: Vec<Cell>,
    end: TrackSample,
}

impl PartialEq for RoadProfile {
    fn eq(&self, other: &Self) -> bool {
        self.dx == other.dx && self.left == other.left && self.right == other.right
    }
}

impl RoadProfile {
    /// A profile from grid spacing `dx` (m) and the heights (m) of both
    /// tracks at `S_i = i*dx`. Needs `dx > 0`, two tracks of equal length with
    /// 2 to [`MAX_GRID_POINTS`] points and finite heights. (The simulator's
    /// profiles come from [`crate::road::generate`] or
    /// [`crate::road::read_csv`], which keep `dx <= 0.05 m`.)
    pub fn new(dx: f64, left: Vec<f64>, right: Vec<f64>) -> Result<Self> {
        if !(dx.is_finite() && dx > 0.0) {
            return Err(RoadError::InvalidParameter {
                field: "dx",
                value: dx,
                allowed: "finite and greater than 0 m".into(),
            });
        }
        if left.len() != right.len() || left.len() < 2 || left.len() > MAX_GRID_POINTS {
            return Err(RoadError::BadProfile {
                detail: format!(
                    "got {} left and {} right points (allowed: equal, 2 to {MAX_GRID_POINTS})",
                    left.len(),
                    right.len()
                ),
            });
        }
        for (name, track) in [("left", &left), ("right", &right)] {
            if let Some(i) = track.iter().position(|q| !q.is_finite()) {
                return Err(RoadError::BadProfile {
                    detail: format!(
                        "the {name} height at point {i} (S = {} m) is {}, not finite",
                        i as f64 * dx,
                        track[i]
                    ),
                });
            }
        }
        let cells = left
            .windows(2)
            .zip(right.windows(2))
            .map(|(l, r)| [l[0], l[1] - l[0], r[0], r[1] - r[0]])
            .collect();
        let end = TrackSample {
            left: left[left.len() - 1],
            right: right[right.len() - 1],
            dleft_ds: 0.0,
            dright_ds: 0.0,
        };
        Ok(RoadProfile {
            dx,
            inv_dx: 1.0 / dx,
            left,
            right,
            cells,
            end,
        })
    }

    /// Grid spacing (m).
    pub fn dx(&self) -> f64 {
        self.dx
    }

    /// Left track heights (m) at `S_i = i*dx`.
    pub fn left(&self) -> &[f64] {
        &self.left
    }

    /// Right track heights (m) at `S_i = i*dx`.
    pub fn right(&self) -> &[f64] {
        &self.right
    }

    /// Number of grid points.
    pub fn n_points(&self) -> usize {
        self.left.len()
    }

    /// Distance of the last grid point (m): the profile covers `[0, length]`.
    pub fn length(&self) -> f64 {
        (self.left.len() - 1) as f64 * self.dx
    }

    /// Fails if a run that reads the road up to `distance_max_m` (m) would
    /// drive past the end: running past the end of a profile is an error,
    /// not an extrapolation (docs/model.md Section 7). Call before every run.
    pub fn check_covers(&self, distance_max_m: f64) -> Result<()> {
        if distance_max_m <= self.length() {
            Ok(())
        } else {
            Err(RoadError::ProfileTooShort {
                distance_m: distance_max_m,
                length_m: self.length(),
            })
        }
    }

    /// Heights and slopes of both tracks at distance `s` (m) by linear
    /// interpolation; the slope is that of the grid cell holding `s`
    /// (at a grid point, the cell that starts there).
    ///
    /// Zero for `s < 0` (flat ground before the road). Beyond the end it
    /// returns the last heights with zero slope; that is outside the valid
    /// range, which [`RoadProfile::check_covers`] guards. A NaN `s` gives NaN.
    /// Allocation-free, one branch for the start and one lookup for the end.
    #[inline]
    pub fn sample(&self, s: f64) -> TrackSample {
        let x = s * self.inv_dx;
        if x < 0.0 {
            return TrackSample::default();
        }
        // `as` saturates: NaN -> 0 (NaN then propagates through `t`),
        // +inf -> usize::MAX (past the end).
        let i = x as usize;
        match self.cells.get(i) {
            Some(c) => {
                let t = x - i as f64;
                TrackSample {
                    left: c[0] + t * c[1],
                    right: c[2] + t * c[3],
                    dleft_ds: c[1] * self.inv_dx,
                    dright_ds: c[3] * self.inv_dx,
                }
            }
            None => self.end,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hand_made() -> RoadProfile {
        // S = 0, 0.5, 1.0, 1.5
        RoadProfile::new(0.5, vec![0.0, 0.1, 0.3, 0.2], vec![0.0, -0.2, -0.2, 0.4]).unwrap()
    }

    #[test]
    fn interpolates_heights_and_cell_slopes() {
        let p = hand_made();
        assert_eq!(p.length(), 1.5);
        let a = p.sample(0.25);
        assert!((a.left - 0.05).abs() < 1e-15 && (a.right + 0.1).abs() < 1e-15);
        assert!((a.dleft_ds - 0.2).abs() < 1e-15 && (a.dright_ds + 0.4).abs() < 1e-15);
        let b = p.sample(0.5); // grid point: value exact, slope of the next cell
        assert_eq!((b.left, b.right), (0.1, -0.2));
        assert!((b.dleft_ds - 0.4).abs() < 1e-15 && b.dright_ds == 0.0);
        let c = p.sample(1.2);
        assert!((c.left - 0.26).abs() < 1e-15 && (c.right - 0.04).abs() < 1e-15);
        assert!((c.dleft_ds + 0.2).abs() < 1e-15 && (c.dright_ds - 1.2).abs() < 1e-15);
    }

    #[test]
    fn flat_before_start_and_held_past_end() {
        let p = hand_made();
        assert_eq!(p.sample(-1e-12), TrackSample::default());
        assert_eq!(p.sample(-100.0), TrackSample::default());
        let end = TrackSample {
            left: 0.2,
            right: 0.4,
            dleft_ds: 0.0,
            dright_ds: 0.0,
        };
        assert_eq!(p.sample(1.5), end);
        assert_eq!(p.sample(7.0), end);
        assert_eq!(p.sample(f64::INFINITY), end);
        assert!(p.sample(f64::NAN).left.is_nan());
        assert!(p.check_covers(1.5).is_ok());
        let msg = p.check_covers(1.6).unwrap_err().to_string();
        assert!(msg.contains("1.6") && msg.contains("1.5"), "{msg}");
        assert!(p.check_covers(f64::NAN).is_err());
    }

    #[test]
    fn rejects_bad_tracks() {
        assert!(RoadProfile::new(0.0, vec![0.0; 3], vec![0.0; 3]).is_err());
        assert!(RoadProfile::new(0.1, vec![0.0; 3], vec![0.0; 2]).is_err());
        assert!(RoadProfile::new(0.1, vec![0.0], vec![0.0]).is_err());
        let msg = RoadProfile::new(0.1, vec![0.0, f64::NAN], vec![0.0; 2])
            .unwrap_err()
            .to_string();
        assert!(msg.contains("left") && msg.contains("NaN"), "{msg}");
    }
}
