//! Pareto dominance and Deb's constraint domination.

use super::problem::Evaluation;

/// Pareto dominance for minimisation: `a` dominates `b` when it is no worse
/// in every objective and strictly better in at least one
/// (Deb et al. 2002, Section II).
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut strictly_better = false;
    for (&ai, &bi) in a.iter().zip(b) {
        if ai > bi {
            return false;
        }
        if ai < bi {
            strictly_better = true;
        }
    }
    strictly_better
}

/// Constraint domination (Deb et al. 2002, Section IV-B, Definition 1):
/// `a` constraint-dominates `b` when `a` is feasible and `b` is not, or both
/// are infeasible and `a` has the smaller aggregated violation, or both are
/// feasible and `a` Pareto-dominates `b`. Without constraints it is plain
/// Pareto dominance.
pub fn constraint_dominates(a: &Evaluation, b: &Evaluation) -> bool {
    match (a.is_feasible(), b.is_feasible()) {
        (true, false) => true,
        (false, true) => false,
        (false, false) => a.violation < b.violation,
        (true, true) => dominates(&a.objectives, &b.objectives),
    }
}

/// Indices (ascending) of the points that no other point of `points`
/// dominates; exact duplicates of a non-dominated point are all kept.
/// Two objectives use an `O(n log n)` sweep, more use pairwise comparison.
pub fn non_dominated_indices<V: AsRef<[f64]>>(points: &[V]) -> Vec<usize> {
    let dim = points.first().map_or(0, |p| p.as_ref().len());
    if dim == 2 {
        return non_dominated_2d(points);
    }
    (0..points.len())
        .filter(|&i| {
            !points
                .iter()
                .any(|q| dominates(q.as_ref(), points[i].as_ref()))
        })
        .collect()
}

fn non_dominated_2d<V: AsRef<[f64]>>(points: &[V]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (points[i].as_ref(), points[j].as_ref());
        a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1]))
    });
    let mut kept = Vec::new();
    let mut last: Option<(f64, f64)> = None;
    for i in order {
        let p = points[i].as_ref();
        let keep = match last {
            None => true,
            // Strictly lower f2 than every point with smaller-or-equal f1,
            // or an exact duplicate of the last kept point.
            Some((f1, f2)) => p[1] < f2 || (p[0] == f1 && p[1] == f2),
        };
        if keep {
            kept.push(i);
            last = Some((p[0], p[1]));
        }
    }
    kept.sort_unstable();
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    fn infeasible(objectives: Vec<f64>, violation: f64) -> Evaluation {
        Evaluation {
            objectives,
            violation,
            extras: vec![],
        }
    }

    #[test]
    fn pareto_dominance() {
        assert!(dominates(&[1.0, 2.0], &[1.0, 3.0]));
        assert!(dominates(&[0.0, 2.0], &[1.0, 3.0]));
        assert!(!dominates(&[1.0, 3.0], &[1.0, 3.0]));
        assert!(!dominates(&[0.0, 4.0], &[1.0, 3.0]));
        assert!(!dominates(&[1.0, 3.0], &[1.0, 2.0]));
    }

    #[test]
    fn constraint_domination_cases() {
        let good_objectives_infeasible = infeasible(vec![0.0, 0.0], 0.1);
        let feasible = Evaluation::new(vec![5.0, 5.0]);
        // Feasible beats infeasible whatever the objectives.
        assert!(constraint_dominates(&feasible, &good_objectives_infeasible));
        assert!(!constraint_dominates(
            &good_objectives_infeasible,
            &feasible
        ));
        // Two infeasible: the smaller violation wins, objectives ignored.
        let worse = infeasible(vec![-9.0, -9.0], 0.2);
        assert!(constraint_dominates(&good_objectives_infeasible, &worse));
        assert!(!constraint_dominates(&worse, &good_objectives_infeasible));
        // Equal violation: neither.
        let same = infeasible(vec![9.0, 9.0], 0.1);
        assert!(!constraint_dominates(&same, &good_objectives_infeasible));
        assert!(!constraint_dominates(&good_objectives_infeasible, &same));
        // Two feasible: Pareto dominance.
        let better = Evaluation::new(vec![4.0, 5.0]);
        let trade_off = Evaluation::new(vec![6.0, 1.0]);
        assert!(constraint_dominates(&better, &feasible));
        assert!(!constraint_dominates(&feasible, &better));
        assert!(!constraint_dominates(&trade_off, &better));
        assert!(!constraint_dominates(&better, &trade_off));
    }

    #[test]
    fn non_dominated_filter_2d_matches_pairwise() {
        let pts = vec![
            vec![1.0, 5.0],
            vec![2.0, 3.0],
            vec![3.0, 1.0],
            vec![2.0, 5.0],
            vec![4.0, 4.0],
            vec![1.0, 5.0],
            vec![3.0, 3.0],
            vec![3.0, 1.0],
            vec![0.5, 6.0],
        ];
        assert_eq!(non_dominated_indices(&pts), vec![0, 1, 2, 5, 7, 8]);
        let pairwise: Vec<usize> = (0..pts.len())
            .filter(|&i| !pts.iter().any(|q| dominates(q, &pts[i])))
            .collect();
        assert_eq!(non_dominated_indices(&pts), pairwise);
        let pts3 = vec![
            vec![1.0, 1.0, 1.0],
            vec![1.0, 1.0, 2.0],
            vec![0.0, 2.0, 2.0],
        ];
        assert_eq!(non_dominated_indices(&pts3), vec![0, 2]);
    }
}
