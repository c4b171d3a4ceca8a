//! Inverted generational distance.

use super::check_points;
use crate::error::OptimError;

/// IGD (Coello Coello & Reyes Sierra 2004; as in pymoo's `IGD`): the mean,
/// over the points of `reference_front`, of the Euclidean distance to the
/// nearest point of `obtained`. Zero when every reference point is
/// obtained; it grows both with distance from the front and with gaps in
/// coverage. Both sets must be non-empty with equal dimensions.
pub fn igd<A: AsRef<[f64]>, B: AsRef<[f64]>>(
    obtained: &[A],
    reference_front: &[B],
) -> Result<f64, OptimError> {
    let (Some(first), false) = (reference_front.first(), obtained.is_empty()) else {
        return Err(OptimError::InvalidIndicatorInput {
            indicator: "IGD",
            reason: format!(
                "the obtained set has {} points and the reference front {}, but both must be non-empty",
                obtained.len(),
                reference_front.len()
            ),
        });
    };
    let dim = first.as_ref().len();
    check_points("IGD", "reference-front", reference_front, dim)?;
    check_points("IGD", "obtained", obtained, dim)?;
    let mut total = 0.0;
    for z in reference_front {
        let z = z.as_ref();
        let nearest_sq = obtained
            .iter()
            .map(|a| {
                a.as_ref()
                    .iter()
                    .zip(z)
                    .map(|(ai, zi)| (ai - zi) * (ai - zi))
                    .sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min);
        total += nearest_sq.sqrt();
    }
    Ok(total / reference_front.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed() {
        let front = [[0.0, 0.0], [1.0, 1.0]];
        assert_eq!(igd(&front, &front).unwrap(), 0.0);
        assert_eq!(igd(&[[0.0, 1.0]], &front).unwrap(), 1.0);
        // Reference (0,0) is obtained; (4,9) is 4 away from (4,5): mean 2.
        assert_eq!(
            igd(&[[0.0, 0.0], [4.0, 5.0]], &[[0.0, 0.0], [4.0, 9.0]]).unwrap(),
            2.0
        );
    }

    #[test]
    fn rejects_empty_and_mismatched() {
        let empty: [[f64; 2]; 0] = [];
        assert!(igd(&empty, &[[0.0, 0.0]]).is_err());
        assert!(igd(&[[0.0, 0.0]], &empty).is_err());
        assert!(igd(&[vec![0.0]], &[vec![0.0, 0.0]]).is_err());
    }
}
