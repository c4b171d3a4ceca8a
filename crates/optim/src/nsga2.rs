//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002, "A fast and elitist
//! multiobjective genetic algorithm: NSGA-II", IEEE TEC 6(2)) as a pure
//! [`Algorithm`]: [`Nsga2::init`] builds the initial [`Nsga2State`]
//! (generation 1), [`Nsga2::step`] advances it by one generation. The
//! algorithm never prints, writes files or looks at the clock; logging,
//! progress, checkpoints and termination are the driver's
//! ([`crate::minimize`], [`crate::runner`]).

use super::config::Nsga2Config;
use super::crossover::SimulatedBinaryCrossover;
use super::error::OptimError;
use super::individual::Individual;
use super::mutation::{ChildMutation, PolynomialMutation};
use super::nsga2_state::Nsga2State;
use super::operators::{make_offspring, Sampling};
use super::problem::{
    check_evaluation, evaluate_individuals, validated_bounds, Evaluation, Problem,
};
use super::sampling::UniformSampling;
use super::selection::{tournament_selection, Contestants};
use super::survival::{rank_and_crowding, rank_and_crowding_survival};
use crate::algorithm::{Algorithm, GenerationRecord};
use crate::rng::Rng;

/// The NSGA-II algorithm with a validated configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Nsga2 {
    config: Nsga2Config,
}

impl Nsga2 {
    /// Checks `config` (see [`Nsga2Config::validate`]).
    pub fn new(config: Nsga2Config) -> Result<Self, OptimError> {
        config.validate()?;
        Ok(Nsga2 { config })
    }

    /// The configuration.
    pub fn config(&self) -> &Nsga2Config {
        &self.config
    }

    /// `n` new decision vectors of `state`'s population by binary
    /// tournament, SBX and polynomial mutation, duplicates eliminated (all
    /// random draws from `rng`, in the documented order).
    pub(crate) fn offspring(
        &self,
        state: &Nsga2State,
        bounds: &[(f64, f64)],
        n: usize,
        rng: &mut Rng,
    ) -> Vec<Vec<f64>> {
        let crossover = SimulatedBinaryCrossover {
            eta: self.config.eta_c,
            probability: self.config.p_c,
        };
        let mutation = ChildMutation {
            inner: PolynomialMutation {
                eta: self.config.eta_m,
                probability: self.config.mutation_probability(bounds.len()),
            },
            child_probability: self.config.p_mutate_child,
        };
        let evaluations = evaluations_of(&state.population);
        let contestants = Contestants {
            evaluations: &evaluations,
            rank: &state.rank,
            crowding: &state.crowding,
        };
        let select = |missing: usize, rng: &mut Rng| {
            tournament_selection(
                2 * missing.div_ceil(2),
                &contestants,
                self.config.tournament,
                rng,
            )
        };
        make_offspring(
            &state.population,
            n,
            bounds,
            select,
            &crossover,
            &mutation,
            self.config.eliminate_duplicates,
            rng,
        )
    }

    /// Survival of the best `pop_size` of `state`'s population and
    /// `offspring` (already evaluated), which become the next generation;
    /// ties in crowding are cut with `rng` when the configuration says so.
    pub(crate) fn survive(&self, state: &mut Nsga2State, offspring: &[Individual], mut rng: Rng) {
        let merged: Vec<&Individual> = state.population.iter().chain(offspring).collect();
        let merged_evaluations: Vec<&Evaluation> = merged.iter().map(|i| &i.evaluation).collect();
        let tie_break = self.config.random_ties.then_some(&mut rng);
        let survivors =
            rank_and_crowding_survival(&merged_evaluations, self.config.pop_size, tie_break);
        let population: Vec<Individual> = survivors
            .indices
            .iter()
            .map(|&i| merged[i].clone())
            .collect();
        state.population = population;
        state.rank = survivors.rank;
        state.crowding = survivors.crowding;
        state.rng = rng;
        state.generation += 1;
        state.n_evaluations += offspring.len();
    }

    pub(crate) fn check_state<P: Problem + ?Sized>(
        &self,
        problem: &P,
        bounds: &[(f64, f64)],
        state: &Nsga2State,
    ) -> Result<(), OptimError> {
        let n = self.config.pop_size;
        let mismatch = |reason: String| Err(OptimError::StateMismatch { reason });
        if state.population.len() != n || state.rank.len() != n || state.crowding.len() != n {
            return mismatch(format!(
                "it holds {} individuals, {} ranks and {} crowding distances, but pop_size is {n}",
                state.population.len(),
                state.rank.len(),
                state.crowding.len()
            ));
        }
        for (i, ind) in state.population.iter().enumerate() {
            if ind.x.len() != bounds.len() {
                return mismatch(format!(
                    "individual {i} has {} variables, but the problem has n_var = {}",
                    ind.x.len(),
                    bounds.len()
                ));
            }
            for (j, (&v, &(lo, hi))) in ind.x.iter().zip(bounds).enumerate() {
                if !(v >= lo && v <= hi) {
                    return mismatch(format!(
                        "variable {j} of individual {i} is {v}, outside the problem's bounds ({lo}, {hi})"
                    ));
                }
            }
            check_evaluation(&ind.evaluation, problem.n_obj()).map_err(|reason| {
                OptimError::StateMismatch {
                    reason: format!("individual {i}: {reason}"),
                }
            })?;
        }
        Ok(())
    }
}

impl Algorithm for Nsga2 {
    type State = Nsga2State;

    fn name(&self) -> &'static str {
        "nsga2"
    }

    /// Generation 1: `pop_size` decision vectors drawn uniformly inside the
    /// bounds from `Rng::new(seed)`, evaluated in one batch, ranked.
    fn init<P: Problem + ?Sized>(&self, problem: &P) -> Result<Nsga2State, OptimError> {
        let bounds = validated_bounds(problem)?;
        let mut rng = Rng::new(self.config.seed);
        let xs = UniformSampling.sample(&bounds, self.config.pop_size, &mut rng);
        let population = evaluate_individuals(problem, xs)?;
        let (rank, crowding) = rank_and_crowding(&evaluations_of(&population));
        Ok(Nsga2State {
            generation: 1,
            n_evaluations: population.len(),
            population,
            rank,
            crowding,
            rng,
        })
    }

    /// One generation: up to `pop_size` new offspring by binary tournament,
    /// SBX and polynomial mutation, duplicates eliminated (all random
    /// draws, in a fixed order, before the batch is evaluated), evaluation,
    /// then survival of the best `pop_size` of parents and offspring. On
    /// error `state` is unchanged.
    fn step<P: Problem + ?Sized>(
        &self,
        problem: &P,
        state: &mut Nsga2State,
    ) -> Result<GenerationRecord, OptimError> {
        let bounds = validated_bounds(problem)?;
        self.check_state(problem, &bounds, state)?;
        let mut rng = state.rng.clone();
        let offspring_x = self.offspring(state, &bounds, self.config.pop_size, &mut rng);
        let offspring = evaluate_individuals(problem, offspring_x)?;
        self.survive(state, &offspring, rng);
        Ok(GenerationRecord::after(&*state, offspring))
    }
}

fn evaluations_of(population: &[Individual]) -> Vec<&Evaluation> {
    population.iter().map(|i| &i.evaluation).collect()
}
