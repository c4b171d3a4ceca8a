//! Fast non-dominated sorting (Deb et al. 2002, Section III-A), with
//! constraint domination so that constrained problems are sorted by
//! Definition 1 of Section IV-B.

use std::borrow::Borrow;

use super::dominance::constraint_dominates;
use super::problem::Evaluation;

/// Splits `evaluations` into fronts under constraint domination: front 0
/// holds the indices no other evaluation constraint-dominates, front 1 those
/// dominated only by front 0, and so on. Indices within a front are
/// ascending. `O(M N^2)` comparisons, `O(N^2)` memory for the domination
/// lists, as in the paper.
pub fn non_dominated_fronts<E: Borrow<Evaluation>>(evaluations: &[E]) -> Vec<Vec<usize>> {
    let n = evaluations.len();
    // S_p: the solutions p dominates; n_p: how many dominate p.
    let mut dominated_by: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut domination_count = vec![0usize; n];
    for p in 0..n {
        for q in (p + 1)..n {
            let (ep, eq) = (evaluations[p].borrow(), evaluations[q].borrow());
            if constraint_dominates(ep, eq) {
                dominated_by[p].push(q);
                domination_count[q] += 1;
            } else if constraint_dominates(eq, ep) {
                dominated_by[q].push(p);
                domination_count[p] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&p| domination_count[p] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &p in &current {
            for &q in &dominated_by[p] {
                domination_count[q] -= 1;
                if domination_count[q] == 0 {
                    next.push(q);
                }
            }
        }
        next.sort_unstable();
        fronts.push(current);
        current = next;
    }
    fronts
}

/// The front index (rank, 0 = best) of every evaluation.
pub fn ranks_from_fronts(fronts: &[Vec<usize>], n: usize) -> Vec<usize> {
    let mut rank = vec![0; n];
    for (r, front) in fronts.iter().enumerate() {
        for &i in front {
            rank[i] = r;
        }
    }
    rank
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(objectives: &[f64], violation: f64) -> Evaluation {
        Evaluation {
            objectives: objectives.to_vec(),
            violation,
            extras: vec![],
        }
    }

    #[test]
    fn hand_made_unconstrained_fronts() {
        let pop = vec![
            e(&[1.0, 5.0], 0.0), // 0: front 0
            e(&[2.0, 3.0], 0.0), // 1: front 0
            e(&[3.0, 1.0], 0.0), // 2: front 0
            e(&[2.0, 5.0], 0.0), // 3: dominated by 0 and 1 -> front 1
            e(&[4.0, 4.0], 0.0), // 4: dominated by 6 -> front 2
            e(&[1.0, 5.0], 0.0), // 5: duplicate of 0 -> front 0
            e(&[3.0, 3.0], 0.0), // 6: dominated by 1 -> front 1
            e(&[5.0, 5.0], 0.0), // 7: dominated by 4 -> front 3
        ];
        let fronts = non_dominated_fronts(&pop);
        assert_eq!(fronts, vec![vec![0, 1, 2, 5], vec![3, 6], vec![4], vec![7]]);
        assert_eq!(
            ranks_from_fronts(&fronts, pop.len()),
            vec![0, 0, 0, 1, 2, 0, 1, 3]
        );
    }

    #[test]
    fn hand_made_constrained_fronts() {
        let pop = vec![
            e(&[0.0, 0.0], 2.0),   // 0: worst violation -> last
            e(&[5.0, 5.0], 0.0),   // 1: feasible, dominated by 2 -> front 1
            e(&[1.0, 4.0], 0.0),   // 2: feasible non-dominated -> front 0
            e(&[4.0, 1.0], 0.0),   // 3: feasible non-dominated -> front 0
            e(&[-1.0, -1.0], 0.5), // 4: infeasible, least violation -> front 2
            e(&[9.0, 9.0], 0.5),   // 5: same violation as 4 -> front 2
            e(&[3.0, 3.0], 1.0),   // 6: -> front 3
        ];
        let fronts = non_dominated_fronts(&pop);
        assert_eq!(
            fronts,
            vec![vec![2, 3], vec![1], vec![4, 5], vec![6], vec![0]]
        );
    }

    #[test]
    fn three_objectives_and_empty() {
        let pop = vec![
            e(&[1.0, 2.0, 3.0], 0.0),
            e(&[3.0, 2.0, 1.0], 0.0),
            e(&[2.0, 2.0, 3.0], 0.0),
            e(&[2.0, 3.0, 4.0], 0.0),
        ];
        assert_eq!(
            non_dominated_fronts(&pop),
            vec![vec![0, 1], vec![2], vec![3]]
        );
        let empty: Vec<Evaluation> = vec![];
        assert!(non_dominated_fronts(&empty).is_empty());
    }
}
