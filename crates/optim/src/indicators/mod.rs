//! Quality indicators of an approximation set (all for minimisation):
//! hypervolume, inverted generational distance, and a fixed normalisation
//! frame for reporting them comparably across runs.

pub mod hypervolume;
pub mod igd;
pub mod normalise;

pub use hypervolume::hypervolume;
pub use igd::igd;
pub use normalise::ObjectiveFrame;

use super::error::OptimError;

/// Checks that every point has `dim` finite coordinates.
pub(crate) fn check_points<V: AsRef<[f64]>>(
    indicator: &'static str,
    what: &str,
    points: &[V],
    dim: usize,
) -> Result<(), OptimError> {
    for (i, p) in points.iter().enumerate() {
        let p = p.as_ref();
        if p.len() != dim {
            return Err(OptimError::InvalidIndicatorInput {
                indicator,
                reason: format!(
                    "{what} point {i} has {} coordinates, but {dim} are expected",
                    p.len()
                ),
            });
        }
        if let Some(v) = p.iter().find(|v| !v.is_finite()) {
            return Err(OptimError::InvalidIndicatorInput {
                indicator,
                reason: format!("{what} point {i} has the coordinate {v}, but all must be finite"),
            });
        }
    }
    Ok(())
}
