//! The closed set of this crate's algorithms, chosen at run time by name
//! (from a command line or a checkpoint): their settings
//! ([`AlgorithmConfig`], what a checkpoint stores), the algorithm
//! ([`AnyAlgorithm`]) and its state ([`AnyState`]).

use serde::{Deserialize, Serialize};

use super::algorithm::{Algorithm, GenerationRecord, PopulationState};
use super::config::Nsga2Config;
use super::error::OptimError;
use super::individual::Individual;
use super::nsga2::Nsga2;
use super::nsga2_state::Nsga2State;
use super::nsga3::{Nsga3, Nsga3Config, Nsga3State};
use super::problem::Problem;
use super::surrogate::{SurrogateConfig, SurrogateNsga2, SurrogateState};

/// Which algorithm, with its settings: what a checkpoint stores to rebuild
/// the algorithm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AlgorithmConfig {
    /// NSGA-II (the paper's optimiser).
    Nsga2(Nsga2Config),
    /// NSGA-III with Das-Dennis reference directions.
    Nsga3(Nsga3Config),
    /// NSGA-II whose offspring a surrogate model pre-screens
    /// ([`crate::surrogate`]).
    #[serde(rename = "nsga2-surrogate")]
    Nsga2Surrogate(SurrogateConfig),
}

/// Names accepted by [`AlgorithmConfig::by_name`].
pub const ALGORITHM_NAMES: &[&str] = &["nsga2", "nsga3"];

/// Name of NSGA-II with surrogate pre-screening, as stored in run metadata
/// and checkpoints (made with [`AlgorithmConfig::with_surrogate`], not by
/// name).
pub const SURROGATE_NAME: &str = "nsga2-surrogate";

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

    /// `nsga2`, `nsga3` or `nsga2-surrogate`.
    pub fn name(&self) -> &'static str {
        match self {
            AlgorithmConfig::Nsga2(_) => "nsga2",
            AlgorithmConfig::Nsga3(_) => "nsga3",
            AlgorithmConfig::Nsga2Surrogate(_) => SURROGATE_NAME,
        }
    }

    /// These NSGA-II settings with surrogate pre-screening of the
    /// offspring (`surrogate` with its `nsga2` field replaced); `None` for
    /// another algorithm.
    pub fn with_surrogate(&self, surrogate: SurrogateConfig) -> Option<Self> {
        match self {
            AlgorithmConfig::Nsga2(c) => Some(AlgorithmConfig::Nsga2Surrogate(SurrogateConfig {
                nsga2: c.clone(),
                ..surrogate
            })),
            _ => None,
        }
    }

    /// The surrogate's settings, when the algorithm has one.
    pub fn surrogate(&self) -> Option<&SurrogateConfig> {
        match self {
            AlgorithmConfig::Nsga2Surrogate(c) => Some(c),
            _ => None,
        }
    }

    /// Population size.
    pub fn pop_size(&self) -> usize {
        match self {
            AlgorithmConfig::Nsga2(c) => c.pop_size,
            AlgorithmConfig::Nsga3(c) => c.pop_size,
            AlgorithmConfig::Nsga2Surrogate(c) => c.nsga2.pop_size,
        }
    }

    /// Seed of the random stream.
    pub fn seed(&self) -> u64 {
        match self {
            AlgorithmConfig::Nsga2(c) => c.seed,
            AlgorithmConfig::Nsga3(c) => c.seed,
            AlgorithmConfig::Nsga2Surrogate(c) => c.nsga2.seed,
        }
    }

    /// The algorithm, its settings checked.
    pub fn build(&self) -> Result<AnyAlgorithm, OptimError> {
        Ok(match self {
            AlgorithmConfig::Nsga2(c) => AnyAlgorithm::Nsga2(Nsga2::new(c.clone())?),
            AlgorithmConfig::Nsga3(c) => AnyAlgorithm::Nsga3(Nsga3::new(c.clone())?),
            AlgorithmConfig::Nsga2Surrogate(c) => {
                AnyAlgorithm::Nsga2Surrogate(SurrogateNsga2::new(c.clone())?)
            }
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
    /// Surrogate-assisted NSGA-II.
    Nsga2Surrogate(SurrogateNsga2),
}

/// The state of an [`AnyAlgorithm`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AnyState {
    /// NSGA-II's state.
    Nsga2(Nsga2State),
    /// NSGA-III's state.
    Nsga3(Nsga3State),
    /// Surrogate-assisted NSGA-II's state.
    #[serde(rename = "nsga2-surrogate")]
    Nsga2Surrogate(SurrogateState),
}

impl AnyState {
    /// The name of the algorithm this state belongs to.
    pub fn algorithm_name(&self) -> &'static str {
        match self {
            AnyState::Nsga2(_) => "nsga2",
            AnyState::Nsga3(_) => "nsga3",
            AnyState::Nsga2Surrogate(_) => SURROGATE_NAME,
        }
    }

    /// Candidates a surrogate predicted so far (`None` without one).
    pub fn n_predicted(&self) -> Option<usize> {
        match self {
            AnyState::Nsga2Surrogate(s) => Some(s.n_predicted),
            _ => None,
        }
    }
}

impl PopulationState for AnyState {
    fn population(&self) -> &[Individual] {
        match self {
            AnyState::Nsga2(s) => s.population(),
            AnyState::Nsga3(s) => s.population(),
            AnyState::Nsga2Surrogate(s) => s.population(),
        }
    }
    fn generation(&self) -> usize {
        match self {
            AnyState::Nsga2(s) => s.generation(),
            AnyState::Nsga3(s) => s.generation(),
            AnyState::Nsga2Surrogate(s) => s.generation(),
        }
    }
    fn n_evaluations(&self) -> usize {
        match self {
            AnyState::Nsga2(s) => s.n_evaluations(),
            AnyState::Nsga3(s) => s.n_evaluations(),
            AnyState::Nsga2Surrogate(s) => s.n_evaluations(),
        }
    }
    fn first_front_size(&self) -> usize {
        match self {
            AnyState::Nsga2(s) => s.first_front_size(),
            AnyState::Nsga3(s) => s.first_front_size(),
            AnyState::Nsga2Surrogate(s) => s.first_front_size(),
        }
    }
}

impl Algorithm for AnyAlgorithm {
    type State = AnyState;

    fn name(&self) -> &'static str {
        match self {
            AnyAlgorithm::Nsga2(a) => a.name(),
            AnyAlgorithm::Nsga3(a) => a.name(),
            AnyAlgorithm::Nsga2Surrogate(a) => a.name(),
        }
    }

    fn init<P: Problem + ?Sized>(&self, problem: &P) -> Result<AnyState, OptimError> {
        Ok(match self {
            AnyAlgorithm::Nsga2(a) => AnyState::Nsga2(a.init(problem)?),
            AnyAlgorithm::Nsga3(a) => AnyState::Nsga3(a.init(problem)?),
            AnyAlgorithm::Nsga2Surrogate(a) => AnyState::Nsga2Surrogate(a.init(problem)?),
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
            (AnyAlgorithm::Nsga2Surrogate(a), AnyState::Nsga2Surrogate(s)) => a.step(problem, s),
            (a, _) => Err(OptimError::StateMismatch {
                reason: format!("it is the state of another algorithm than {}", a.name()),
            }),
        }
    }
}
