//! Environmental selection of NSGA-II: whole (constraint-)non-dominated
//! fronts first, the last front truncated by crowding distance
//! (Deb et al. 2002, Section III-C, main loop, and Fig. 2).

use super::crowding::crowding_distance;
use super::problem::Evaluation;
use super::selection::random_permutation;
use super::sorting::non_dominated_fronts;
use crate::rng::Rng;

/// Who survives, with the rank and crowding distance each survivor carries
/// into the next mating selection.
#[derive(Clone, Debug, PartialEq)]
pub struct Survivors {
    /// Indices into the merged population, in survival order.
    pub indices: Vec<usize>,
    /// Non-domination rank of each survivor (0 = first front).
    pub rank: Vec<usize>,
    /// Crowding distance of each survivor within its front (for the
    /// truncated front: computed over the whole front, as in the paper).
    pub crowding: Vec<f64>,
}

/// Chooses `n` of `evaluations` (`n <= evaluations.len()`): fronts are
/// taken whole while they fit; of the first front that does not fit, the
/// members with the largest crowding distance are taken. Ties in crowding
/// distance (the boundary members, all infinite, are the common case) keep
/// index order when `tie_break` is `None`; with `Some(rng)` they are put in
/// random order first, as pymoo's `randomized_argsort` does (one random
/// permutation of the truncated front is drawn, nothing else).
pub fn rank_and_crowding_survival(
    evaluations: &[&Evaluation],
    n: usize,
    mut tie_break: Option<&mut Rng>,
) -> Survivors {
    let fronts = non_dominated_fronts(evaluations);
    let mut survivors = Survivors {
        indices: Vec::with_capacity(n),
        rank: Vec::with_capacity(n),
        crowding: Vec::with_capacity(n),
    };
    for (rank, front) in fronts.iter().enumerate() {
        let remaining = n - survivors.indices.len();
        if remaining == 0 {
            break;
        }
        let objectives: Vec<&[f64]> = front
            .iter()
            .map(|&i| evaluations[i].objectives.as_slice())
            .collect();
        let distance = crowding_distance(&objectives);
        let mut order: Vec<usize> = (0..front.len()).collect();
        if front.len() > remaining {
            if let Some(rng) = tie_break.as_deref_mut() {
                order = random_permutation(front.len(), rng);
            }
            order.sort_by(|&a, &b| distance[b].total_cmp(&distance[a]));
            order.truncate(remaining);
        }
        for k in order {
            survivors.indices.push(front[k]);
            survivors.rank.push(rank);
            survivors.crowding.push(distance[k]);
        }
    }
    survivors
}

/// Rank and crowding distance of every member of a population, in the
/// population's own order (used for the initial population, which is not
/// truncated).
pub fn rank_and_crowding(evaluations: &[&Evaluation]) -> (Vec<usize>, Vec<f64>) {
    let all = rank_and_crowding_survival(evaluations, evaluations.len(), None);
    let mut rank = vec![0; evaluations.len()];
    let mut crowding = vec![0.0; evaluations.len()];
    for (k, &i) in all.indices.iter().enumerate() {
        rank[i] = all.rank[k];
        crowding[i] = all.crowding[k];
    }
    (rank, crowding)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_fronts_then_truncates_by_crowding() {
        let pop: Vec<Evaluation> = [
            [0.0, 4.0], // front 0
            [1.0, 3.0], // front 0, crowding 1.125
            [3.0, 1.0], // front 0, crowding 1.625
            [8.0, 0.0], // front 0
            [1.1, 3.1], // front 1 (alone after front 0 is full)
            [2.0, 2.0], // front 0, between 1 and 2
        ]
        .iter()
        .map(|o| Evaluation::new(o.to_vec()))
        .collect();
        let evals: Vec<&Evaluation> = pop.iter().collect();
        // Front 0 = {0, 1, 2, 3, 5}; keep 4: both extremes and the two most
        // isolated interior points.
        let s = rank_and_crowding_survival(&evals, 4, None);
        assert_eq!(s.rank, vec![0; 4]);
        // Crowding (ranges 8 and 4): 1 -> 2/8 + 2/4 = 0.75,
        // 5 -> 2/8 + 2/4 = 0.75, 2 -> 6/8 + 2/4 = 1.25.
        assert_eq!(s.indices, vec![0, 3, 2, 1]);
        assert_eq!(s.crowding, vec![f64::INFINITY, f64::INFINITY, 1.25, 0.75]);

        let s = rank_and_crowding_survival(&evals, 6, None);
        assert_eq!(s.indices, vec![0, 1, 2, 3, 5, 4]);
        assert_eq!(s.rank, vec![0, 0, 0, 0, 0, 1]);

        let (rank, crowding) = rank_and_crowding(&evals);
        assert_eq!(rank, vec![0, 0, 0, 0, 1, 0]);
        assert_eq!(crowding[2], 1.25);
        assert_eq!(crowding[4], f64::INFINITY);
    }

    #[test]
    fn random_tie_order_only_reorders_equal_crowding() {
        // Front 0 has two boundary members (infinite crowding) and two
        // interior ones; front 1 (five points on a line) is cut to 3 of 5:
        // its two boundary members tie, and which interior one survives
        // is decided by crowding alone.
        let pop: Vec<Evaluation> = [
            [0.0, 4.0],
            [4.0, 0.0],
            [1.0, 3.0],
            [3.0, 1.0],
            [1.0, 5.0],
            [2.0, 4.0],
            [2.5, 3.5],
            [3.0, 3.0],
            [5.0, 1.0],
        ]
        .iter()
        .map(|o| Evaluation::new(o.to_vec()))
        .collect();
        let evals: Vec<&Evaluation> = pop.iter().collect();
        let stable = rank_and_crowding_survival(&evals, 7, None);
        let mut orders = std::collections::BTreeSet::new();
        for seed in 0..20 {
            let mut rng = Rng::new(seed);
            let s = rank_and_crowding_survival(&evals, 7, Some(&mut rng));
            let mut chosen = s.indices.clone();
            chosen.sort_unstable();
            let mut expected = stable.indices.clone();
            expected.sort_unstable();
            assert_eq!(chosen, expected, "seed {seed}");
            orders.insert(s.indices[4..].to_vec());
        }
        // Both orders of the tied boundary pair occur.
        assert!(orders.len() >= 2, "{orders:?}");
    }
}
