//! The algorithm interface every optimiser of this crate implements, the
//! termination criteria, and [`minimize`], the file-less loop that drives
//! any [`Algorithm`] over any [`Problem`].
//!
//! The split follows argmin (a solver with `init` / `next_iter` and an
//! executor that owns the loop, observers and stopping) and pymoo
//! (termination objects separate from the algorithm): an algorithm is a
//! pure state machine whose whole state serialises, so a run can be
//! stopped after any generation and continued bit for bit; it never prints,
//! writes files or reads the clock.
//!
//! Generation numbering (one convention everywhere): generation 1 is the
//! initial population; every further generation evaluates up to `pop_size`
//! offspring. `Termination::generations(250)` with a population of 100
//! therefore costs 25,000 evaluations, as pymoo's `("n_gen", 250)` does.

use std::ops::ControlFlow;
use std::time::Instant;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use super::config::Nsga2Config;
use super::error::OptimError;
use super::individual::Individual;
use super::nsga2::Nsga2;
use super::nsga3::{Nsga3, Nsga3Config, Nsga3State};
use super::pareto::ParetoFront;
use super::problem::Problem;
use super::sorting::non_dominated_fronts;
use super::state::GenerationRecord;
use super::state::Nsga2State;

/// What every algorithm state exposes to observers and runners.
pub trait PopulationState {
    /// The current population (evaluated).
    fn population(&self) -> &[Individual];
    /// Generations completed, the initial population counted (1 after
    /// `init`).
    fn generation(&self) -> usize;
    /// Decision vectors evaluated so far.
    fn n_evaluations(&self) -> usize;

    /// Fraction of the population that is feasible, in `[0, 1]`.
    fn feasible_fraction(&self) -> f64 {
        let pop = self.population();
        if pop.is_empty() {
            return 0.0;
        }
        pop.iter().filter(|i| i.is_feasible()).count() as f64 / pop.len() as f64
    }

    /// Members of the first constraint-non-dominated front.
    fn first_front_size(&self) -> usize {
        let evaluations: Vec<_> = self.population().iter().map(|i| &i.evaluation).collect();
        non_dominated_fronts(&evaluations)
            .first()
            .map_or(0, Vec::len)
    }

    /// The feasible non-dominated members of the population: the result.
    fn pareto_front(&self) -> ParetoFront {
        ParetoFront::from_individuals(self.population())
    }
}

/// A population-based optimiser as a state machine.
pub trait Algorithm {
    /// Everything carried from one generation to the next; serialised, it
    /// continues the run bit for bit (serde_json needs `float_roundtrip`).
    type State: Clone + Serialize + DeserializeOwned + PopulationState;

    /// Short lower-case name (`nsga2`, `nsga3`), as stored in run metadata.
    fn name(&self) -> &'static str;

    /// Generation 1: the initial population, sampled, evaluated in one
    /// batch and prepared for mating.
    fn init<P: Problem + ?Sized>(&self, problem: &P) -> Result<Self::State, OptimError>;

    /// One more generation: offspring made (all random draws before the
    /// batch is evaluated), evaluated, survival. On error `state` is
    /// unchanged.
    fn step<P: Problem + ?Sized>(
        &self,
        problem: &P,
        state: &mut Self::State,
    ) -> Result<GenerationRecord, OptimError>;
}

/// When a run stops: the first criterion met ends it. `None` fields are not
/// checked; with all of them `None` only the observer can stop the run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Termination {
    /// Generations, the initial population counted.
    pub max_generations: Option<usize>,
    /// Evaluations (the run stops after the first generation reaching it).
    pub max_evaluations: Option<usize>,
    /// Wall time in seconds, checked after each generation.
    pub max_wall_s: Option<f64>,
}

impl Termination {
    /// Stop after `n` generations (the initial population counted).
    pub fn generations(n: usize) -> Self {
        Termination {
            max_generations: Some(n),
            ..Default::default()
        }
    }

    /// `true` when a criterion is met after `generation` generations,
    /// `n_evaluations` evaluations and `wall_s` seconds.
    pub fn is_met(&self, generation: usize, n_evaluations: usize, wall_s: f64) -> bool {
        self.max_generations.is_some_and(|g| generation >= g)
            || self.max_evaluations.is_some_and(|e| n_evaluations >= e)
            || self.max_wall_s.is_some_and(|t| wall_s >= t)
    }
}

/// Runs `algorithm` on `problem` from scratch until `termination` is met or
/// `observer` returns `ControlFlow::Break`; the observer sees the state and
/// the record of every generation, the initial one included. Returns the
/// final state; its [`PopulationState::pareto_front`] is the result.
pub fn minimize<A, P, F>(
    algorithm: &A,
    problem: &P,
    termination: &Termination,
    mut observer: F,
) -> Result<A::State, OptimError>
where
    A: Algorithm,
    P: Problem + ?Sized,
    F: FnMut(&A::State, &GenerationRecord) -> ControlFlow<()>,
{
    let started = Instant::now();
    let mut state = algorithm.init(problem)?;
    let mut record = GenerationRecord::initial(&state);
    loop {
        if observer(&state, &record).is_break()
            || termination.is_met(
                state.generation(),
                state.n_evaluations(),
                started.elapsed().as_secs_f64(),
            )
        {
            return Ok(state);
        }
        record = algorithm.step(problem, &mut state)?;
    }
}

/// Which algorithm, with its settings: what a checkpoint stores to rebuild
/// the algorithm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AlgorithmConfig {
    /// NSGA-II (the paper's optimiser).
    Nsga2(Nsga2Config),
    /// NSGA-III with Das-Dennis reference directions.
    Nsga3(Nsga3Config),
}

/// Names accepted by [`AlgorithmConfig::by_name`].
pub const ALGORITHM_NAMES: &[&str] = &["nsga2", "nsga3"];

impl AlgorithmConfig {
    /// The default settings of the algorithm called `name` (`nsga2` or
    /// `nsga3`, ASCII case ignored) for a population of `pop_size` and a
    /// seed; `None` for another name.
    pub fn by_name(name: &str, pop_size: usize, seed: u64) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "nsga2" => Some(AlgorithmConfig::Nsga2(Nsga2Config {
                pop_size,
                seed,
                ..Default::default()
            })),
            "nsga3" => Some(AlgorithmConfig::Nsga3(Nsga3Config {
                pop_size,
                seed,
                ..Default::default()
            })),
            _ => None,
        }
    }

    /// `nsga2` or `nsga3`.
    pub fn name(&self) -> &'static str {
        match self {
            AlgorithmConfig::Nsga2(_) => "nsga2",
            AlgorithmConfig::Nsga3(_) => "nsga3",
        }
    }

    /// Population size.
    pub fn pop_size(&self) -> usize {
        match self {
            AlgorithmConfig::Nsga2(c) => c.pop_size,
            AlgorithmConfig::Nsga3(c) => c.pop_size,
        }
    }

    /// Seed of the random stream.
    pub fn seed(&self) -> u64 {
        match self {
            AlgorithmConfig::Nsga2(c) => c.seed,
            AlgorithmConfig::Nsga3(c) => c.seed,
        }
    }

    /// The algorithm, its settings checked.
    pub fn build(&self) -> Result<AnyAlgorithm, OptimError> {
        Ok(match self {
            AlgorithmConfig::Nsga2(c) => AnyAlgorithm::Nsga2(Nsga2::new(c.clone())?),
            AlgorithmConfig::Nsga3(c) => AnyAlgorithm::Nsga3(Nsga3::new(c.clone())?),
        })
    }
}

/// One of this crate's algorithms, chosen at run time (e.g. from a command
/// line or a checkpoint).
#[derive(Clone, Debug, PartialEq)]
pub enum AnyAlgorithm {
    /// NSGA-II.
    Nsga2(Nsga2),
    /// NSGA-III.
    Nsga3(Nsga3),
}

/// The state of an [`AnyAlgorithm`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AnyState {
    /// NSGA-II's state.
    Nsga2(Nsga2State),
    /// NSGA-III's state.
    Nsga3(Nsga3State),
}

impl PopulationState for AnyState {
    fn population(&self) -> &[Individual] {
        match self {
            AnyState::Nsga2(s) => s.population(),
            AnyState::Nsga3(s) => s.population(),
        }
    }
    fn generation(&self) -> usize {
        match self {
            AnyState::Nsga2(s) => s.generation(),
            AnyState::Nsga3(s) => s.generation(),
        }
    }
    fn n_evaluations(&self) -> usize {
        match self {
            AnyState::Nsga2(s) => s.n_evaluations(),
            AnyState::Nsga3(s) => s.n_evaluations(),
        }
    }
    fn first_front_size(&self) -> usize {
        match self {
            AnyState::Nsga2(s) => s.first_front_size(),
            AnyState::Nsga3(s) => s.first_front_size(),
        }
    }
}

impl Algorithm for AnyAlgorithm {
    type State = AnyState;

    fn name(&self) -> &'static str {
        match self {
            AnyAlgorithm::Nsga2(a) => a.name(),
            AnyAlgorithm::Nsga3(a) => a.name(),
        }
    }

    fn init<P: Problem + ?Sized>(&self, problem: &P) -> Result<AnyState, OptimError> {
        Ok(match self {
            AnyAlgorithm::Nsga2(a) => AnyState::Nsga2(a.init(problem)?),
            AnyAlgorithm::Nsga3(a) => AnyState::Nsga3(a.init(problem)?),
        })
    }

    fn step<P: Problem + ?Sized>(
        &self,
        problem: &P,
        state: &mut AnyState,
    ) -> Result<GenerationRecord, OptimError> {
        match (self, state) {
            (AnyAlgorithm::Nsga2(a), AnyState::Nsga2(s)) => a.step(problem, s),
            (AnyAlgorithm::Nsga3(a), AnyState::Nsga3(s)) => a.step(problem, s),
            (a, _) => Err(OptimError::StateMismatch {
                reason: format!("it is the state of another algorithm than {}", a.name()),
            }),
        }
    }
}
