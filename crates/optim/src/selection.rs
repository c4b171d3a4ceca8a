//! Mating selection: binary tournaments with Deb's constraint-domination
//! rule, then either Pareto dominance and crowding (pymoo) or the
//! crowded-comparison operator (Deb et al. 2002).

use std::cmp::Ordering;

use serde::{Deserialize, Serialize};

use super::dominance::constraint_dominates;
use super::problem::Evaluation;
use crate::rng::Rng;

/// How two feasible competitors of a binary tournament that do not
/// dominate each other are compared.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TournamentRule {
    /// The larger crowding distance wins, whatever the ranks (pymoo 0.6's
    /// `comp_by_dom_and_crowding`, its NSGA-II default). Crowding distances
    /// of different fronts are compared as numbers.
    #[default]
    DominanceThenCrowding,
    /// The lower non-domination rank wins, then the larger crowding
    /// distance: the crowded-comparison operator `≺n` of Deb et al. 2002,
    /// Section III-C.
    RankThenCrowding,
}

/// A random permutation of `0..n` (Fisher–Yates, drawing `n - 1` numbers).
pub fn random_permutation(n: usize, rng: &mut Rng) -> Vec<usize> {
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = rng.below(i + 1);
        p.swap(i, j);
    }
    p
}

/// The population a tournament draws from: each member's evaluation,
/// non-domination rank and crowding distance.
#[derive(Clone, Copy, Debug)]
pub struct Contestants<'a> {
    /// Evaluation of every member.
    pub evaluations: &'a [&'a Evaluation],
    /// Non-domination rank of every member (0 = first front).
    pub rank: &'a [usize],
    /// Crowding distance of every member within its front.
    pub crowding: &'a [f64],
}

/// Winner of a binary tournament between members `a` and `b`.
///
/// In order: (1) constraint domination decides (feasible beats infeasible;
/// of two infeasible the smaller violation wins; of two feasible the
/// Pareto-dominating one wins), as in Deb's reference `tselect`; (2) with
/// [`TournamentRule::RankThenCrowding`] the lower non-domination rank wins;
/// (3) the larger crowding distance wins; (4) a fair coin (one draw)
/// decides a complete tie. Draws happen only in case (4).
pub fn binary_tournament(
    a: usize,
    b: usize,
    contestants: &Contestants<'_>,
    rule: TournamentRule,
    rng: &mut Rng,
) -> usize {
    let Contestants {
        evaluations,
        rank,
        crowding,
    } = *contestants;
    if constraint_dominates(evaluations[a], evaluations[b]) {
        return a;
    }
    if constraint_dominates(evaluations[b], evaluations[a]) {
        return b;
    }
    if rule == TournamentRule::RankThenCrowding {
        match rank[a].cmp(&rank[b]) {
            Ordering::Less => return a,
            Ordering::Greater => return b,
            Ordering::Equal => {}
        }
    }
    if crowding[a] > crowding[b] {
        return a;
    }
    if crowding[b] > crowding[a] {
        return b;
    }
    if rng.next_f64() < 0.5 {
        a
    } else {
        b
    }
}

/// Selects `n_parents` parents by binary tournaments. Competitors are taken
/// pairwise from concatenated random permutations of the population (as in
/// pymoo's `TournamentSelection` and Deb's reference code, where every
/// member enters about two tournaments per generation).
pub fn tournament_selection(
    n_parents: usize,
    contestants: &Contestants<'_>,
    rule: TournamentRule,
    rng: &mut Rng,
) -> Vec<usize> {
    let n = contestants.evaluations.len();
    let mut competitors = Vec::with_capacity(2 * n_parents + n);
    while competitors.len() < 2 * n_parents {
        competitors.extend(random_permutation(n, rng));
    }
    (0..n_parents)
        .map(|k| {
            binary_tournament(
                competitors[2 * k],
                competitors[2 * k + 1],
                contestants,
                rule,
                rng,
            )
        })
        .collect()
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
    fn permutation_is_a_permutation() {
        let mut rng = Rng::new(5);
        let mut p = random_permutation(50, &mut rng);
        assert_ne!(p, (0..50).collect::<Vec<_>>());
        p.sort_unstable();
        assert_eq!(p, (0..50).collect::<Vec<_>>());
    }

    #[test]
    fn tournament_rules() {
        let pop = [
            e(&[0.0, 0.0], 1.0),  // 0 infeasible
            e(&[9.0, 9.0], 0.0),  // 1 feasible, dominated by 2
            e(&[1.0, 1.0], 0.0),  // 2 feasible
            e(&[0.0, 5.0], 0.0),  // 3 feasible, non-dominated with 2
            e(&[5.0, 0.0], 0.0),  // 4 feasible, same rank and crowding as 3
            e(&[0.0, 0.0], 0.5),  // 5 infeasible, smaller violation
            e(&[6.0, -1.0], 0.0), // 6 feasible, non-dominated with 2, worse rank
        ];
        let evals: Vec<&Evaluation> = pop.iter().collect();
        let rank = [2, 1, 0, 0, 0, 2, 1];
        let crowding = [1.0, 1.0, 0.5, 2.0, 2.0, 1.0, 9.0];
        let contestants = Contestants {
            evaluations: &evals,
            rank: &rank,
            crowding: &crowding,
        };
        let mut rng = Rng::new(1);
        let mut by_crowding = |a, b| {
            binary_tournament(
                a,
                b,
                &contestants,
                TournamentRule::DominanceThenCrowding,
                &mut rng,
            )
        };
        // pymoo's rule: no rank; the larger crowding distance wins.
        assert_eq!(by_crowding(6, 2), 6);
        assert_eq!(by_crowding(1, 2), 2); // Pareto dominance still first
        let mut rng = Rng::new(1);
        let mut t = |a, b| {
            binary_tournament(
                a,
                b,
                &contestants,
                TournamentRule::RankThenCrowding,
                &mut rng,
            )
        };
        assert_eq!(t(0, 1), 1); // feasible beats infeasible
        assert_eq!(t(0, 5), 5); // smaller violation wins
        assert_eq!(t(1, 2), 2); // Pareto dominance
        assert_eq!(t(6, 2), 2); // lower rank (no dominance between them)
        assert_eq!(t(3, 2), 3); // same rank: larger crowding
                                // Complete tie: both outcomes occur over many coin flips.
        let mut wins = [0, 0];
        for _ in 0..200 {
            wins[usize::from(t(3, 4) == 4)] += 1;
        }
        assert!(wins[0] > 60 && wins[1] > 60, "{wins:?}");
    }

    #[test]
    fn selection_size_and_pressure() {
        let pop: Vec<Evaluation> = (0..10).map(|i| e(&[i as f64], 0.0)).collect();
        let evals: Vec<&Evaluation> = pop.iter().collect();
        let rank: Vec<usize> = (0..10).collect();
        let crowding = vec![f64::INFINITY; 10];
        let mut rng = Rng::new(2);
        let contestants = Contestants {
            evaluations: &evals,
            rank: &rank,
            crowding: &crowding,
        };
        let parents =
            tournament_selection(25, &contestants, TournamentRule::RankThenCrowding, &mut rng);
        assert_eq!(parents.len(), 25);
        // The worst member can never win a tournament.
        assert!(parents.iter().all(|&p| p != 9));
    }
}
