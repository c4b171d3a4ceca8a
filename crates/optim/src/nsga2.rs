//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002, "A fast and elitist
//! multiobjective genetic algorithm: NSGA-II", IEEE TEC 6(2)) as a pure
//! state machine: [`Nsga2::init`] builds the initial [`Nsga2State`],
//! [`Nsga2::step`] advances it by one generation. The algorithm never
//! prints, writes files or looks at the clock; logging, progress and
//! checkpoints are observers around it ([`run`], [`Nsga2::resume`]).

use std::ops::ControlFlow;

use super::config::Nsga2Config;
use super::crossover::SimulatedBinaryCrossover;
use super::error::OptimError;
use super::individual::Individual;
use super::mutation::PolynomialMutation;
use super::problem::{
    check_evaluation, evaluate_population, validated_bounds, Evaluation, Problem,
};
use super::sampling::uniform_sampling;
use super::selection::tournament_selection;
use super::state::{GenerationRecord, Nsga2State};
use super::survival::{rank_and_crowding, rank_and_crowding_survival};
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

    /// Generation 0: `pop_size` decision vectors drawn uniformly inside the
    /// bounds from `Rng::new(seed)`, evaluated in one batch, ranked.
    pub fn init<P: Problem + ?Sized>(&self, problem: &P) -> Result<Nsga2State, OptimError> {
        let bounds = validated_bounds(problem)?;
        let mut rng = Rng::new(self.config.seed);
        let xs = uniform_sampling(&bounds, self.config.pop_size, &mut rng);
        let evaluations = evaluate_population(problem, &xs)?;
        let population: Vec<Individual> = xs
            .into_iter()
            .zip(evaluations)
            .map(|(x, evaluation)| Individual { x, evaluation })
            .collect();
        let (rank, crowding) = rank_and_crowding(&evaluations_of(&population));
        Ok(Nsga2State {
            generation: 0,
            n_evaluations: population.len(),
            population,
            rank,
            crowding,
            rng,
        })
    }

    /// One generation: `pop_size` offspring by binary tournament, SBX and
    /// polynomial mutation (all random draws, in a fixed order, before the
    /// batch is evaluated), evaluation, then survival of the best
    /// `pop_size` of parents and offspring. On error `state` is unchanged.
    pub fn step<P: Problem + ?Sized>(
        &self,
        problem: &P,
        state: &mut Nsga2State,
    ) -> Result<GenerationRecord, OptimError> {
        let bounds = validated_bounds(problem)?;
        self.check_state(problem, &bounds, state)?;
        let mut rng = state.rng.clone();
        let offspring_x = self.make_offspring(state, &bounds, &mut rng);
        let evaluations = evaluate_population(problem, &offspring_x)?;
        let offspring: Vec<Individual> = offspring_x
            .into_iter()
            .zip(evaluations)
            .map(|(x, evaluation)| Individual { x, evaluation })
            .collect();

        let merged: Vec<&Individual> = state.population.iter().chain(&offspring).collect();
        let merged_evaluations: Vec<&Evaluation> = merged.iter().map(|i| &i.evaluation).collect();
        let survivors = rank_and_crowding_survival(&merged_evaluations, self.config.pop_size);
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
        Ok(GenerationRecord {
            generation: state.generation,
            offspring,
            n_evaluations: state.n_evaluations,
            feasible_fraction: state.feasible_fraction(),
            first_front_size: state.first_front_size(),
        })
    }

    /// `true` once `state` has completed `n_gen` generations.
    pub fn is_finished(&self, state: &Nsga2State) -> bool {
        state.generation >= self.config.n_gen
    }

    /// Steps `state` until [`Nsga2::is_finished`] or until `observer`
    /// returns `ControlFlow::Break`; the observer sees the state and record
    /// after every generation (e.g. to log offspring and write a JSON
    /// checkpoint). Returns the final state.
    pub fn resume<P, F>(
        &self,
        problem: &P,
        mut state: Nsga2State,
        mut observer: F,
    ) -> Result<Nsga2State, OptimError>
    where
        P: Problem + ?Sized,
        F: FnMut(&Nsga2State, &GenerationRecord) -> ControlFlow<()>,
    {
        while !self.is_finished(&state) {
            let record = self.step(problem, &mut state)?;
            if observer(&state, &record).is_break() {
                break;
            }
        }
        Ok(state)
    }

    fn make_offspring(
        &self,
        state: &Nsga2State,
        bounds: &[(f64, f64)],
        rng: &mut Rng,
    ) -> Vec<Vec<f64>> {
        let n = self.config.pop_size;
        let n_matings = n.div_ceil(2);
        let crossover = SimulatedBinaryCrossover {
            eta: self.config.eta_c,
            probability: self.config.p_c,
        };
        let mutation = PolynomialMutation {
            eta: self.config.eta_m,
            probability: self.config.mutation_probability(bounds.len()),
        };
        let evaluations = evaluations_of(&state.population);
        let parents = tournament_selection(
            2 * n_matings,
            &evaluations,
            &state.rank,
            &state.crowding,
            rng,
        );
        let mut offspring = Vec::with_capacity(n + 1);
        for pair in parents.chunks_exact(2) {
            let (mut c1, mut c2) = crossover.mate(
                &state.population[pair[0]].x,
                &state.population[pair[1]].x,
                bounds,
                rng,
            );
            mutation.mutate(&mut c1, bounds, rng);
            offspring.push(c1);
            if offspring.len() < n {
                mutation.mutate(&mut c2, bounds, rng);
                offspring.push(c2);
            }
        }
        offspring
    }

    fn check_state<P: Problem + ?Sized>(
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

/// Runs NSGA-II from scratch: [`Nsga2::init`], the observer with
/// [`GenerationRecord::initial`], then [`Nsga2::resume`] up to `n_gen`
/// generations (or until the observer breaks). Returns the final state;
/// its [`Nsga2State::pareto_front`] is the result.
pub fn run<P, F>(
    problem: &P,
    config: &Nsga2Config,
    mut observer: F,
) -> Result<Nsga2State, OptimError>
where
    P: Problem + ?Sized,
    F: FnMut(&Nsga2State, &GenerationRecord) -> ControlFlow<()>,
{
    let algorithm = Nsga2::new(config.clone())?;
    let state = algorithm.init(problem)?;
    if observer(&state, &GenerationRecord::initial(&state)).is_break() {
        return Ok(state);
    }
    algorithm.resume(problem, state, observer)
}

fn evaluations_of(population: &[Individual]) -> Vec<&Evaluation> {
    population.iter().map(|i| &i.evaluation).collect()
}
