//! Crowding distance (Deb et al. 2002, Section III-B, Fig. 3 and the
//! `crowding-distance-assignment` procedure).

/// Crowding distance of every member of one front, given its objective
/// vectors. For each objective the front is sorted (ties keep input order);
/// the two boundary members get `f64::INFINITY`, every other member adds
/// `(f_m[next] - f_m[prev]) / (f_m^max - f_m^min)`. An objective on which
/// the whole front is equal carries no information and adds nothing (no
/// boundary marks either), which avoids the division by zero of the
/// paper's formula. Fronts of one or two members are all boundary.
pub fn crowding_distance<V: AsRef<[f64]>>(front: &[V]) -> Vec<f64> {
    let n = front.len();
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let n_obj = front[0].as_ref().len();
    let mut distance = vec![0.0; n];
    let mut order: Vec<usize> = (0..n).collect();
    for m in 0..n_obj {
        let value = |i: usize| front[i].as_ref()[m];
        order.sort_by(|&i, &j| value(i).total_cmp(&value(j)));
        let (first, last) = (order[0], order[n - 1]);
        let range = value(last) - value(first);
        if range <= 0.0 {
            continue;
        }
        distance[first] = f64::INFINITY;
        distance[last] = f64::INFINITY;
        for k in 1..n - 1 {
            let i = order[k];
            if distance[i].is_finite() {
                distance[i] += (value(order[k + 1]) - value(order[k - 1])) / range;
            }
        }
    }
    distance
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_made_two_objectives() {
        // f1 range 8, f2 range 4.
        let front = [[0.0, 4.0], [1.0, 3.0], [3.0, 1.0], [8.0, 0.0]];
        let d = crowding_distance(&front);
        assert_eq!(d[0], f64::INFINITY);
        assert_eq!(d[3], f64::INFINITY);
        // (3 - 0)/8 + (4 - 1)/4 = 0.375 + 0.75
        assert_eq!(d[1], 1.125);
        // (8 - 1)/8 + (3 - 0)/4 = 0.875 + 0.75
        assert_eq!(d[2], 1.625);
    }

    #[test]
    fn hand_made_three_objectives_unordered_input() {
        // Ranges: f1 4, f2 2, f3 8.
        let front = [
            [2.0, 1.0, 4.0], // interior in all three
            [0.0, 2.0, 8.0], // boundary (min f1, max f2, max f3)
            [4.0, 0.0, 0.0], // boundary
            [1.0, 1.5, 6.0], // interior
        ];
        let d = crowding_distance(&front);
        assert_eq!(d[1], f64::INFINITY);
        assert_eq!(d[2], f64::INFINITY);
        // sorted f1: 0,1,2,4 -> member 0: (4-1)/4; f2 sorted 0,1,1.5,2 -> (1.5-0)/2;
        // f3 sorted 0,4,6,8 -> (6-0)/8
        assert_eq!(d[0], 0.75 + 0.75 + 0.75);
        // member 3: f1 (2-0)/4, f2 (2-1)/2, f3 (8-4)/8
        assert_eq!(d[3], 0.5 + 0.5 + 0.5);
    }

    #[test]
    fn small_and_degenerate_fronts() {
        assert!(crowding_distance::<[f64; 2]>(&[]).is_empty());
        assert_eq!(
            crowding_distance(&[[1.0, 2.0], [2.0, 1.0]]),
            vec![f64::INFINITY; 2]
        );
        // f2 constant: only f1 counts.
        let d = crowding_distance(&[[0.0, 1.0], [1.0, 1.0], [4.0, 1.0]]);
        assert_eq!(d, vec![f64::INFINITY, 1.0, f64::INFINITY]);
    }
}
