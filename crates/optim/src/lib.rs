//! # haulride-optim
//!
//! Multi-objective optimisation: NSGA-II and NSGA-III with their operators,
//! quality indicators and standard test problems. Nothing here knows what
//! is being optimised; a caller implements [`Problem`].
//!
//! The vocabulary follows pymoo: a batch-first [`Problem`] returns an
//! [`Evaluation`] (objectives, aggregated constraint violation, extras) per
//! decision vector; a genetic algorithm is assembled from operators
//! ([`operators`]: sampling, crossover, mutation, duplicate elimination),
//! mating selection ([`selection`]) and survival ([`survival`] for NSGA-II,
//! [`nsga3`] for NSGA-III). As in argmin, an [`Algorithm`] is a pure state
//! machine (`init`, `step`) whose whole state serialises to JSON; the loop,
//! its [`Termination`] and its observers belong to the driver:
//! [`minimize`] without files, [`runner`] with the archive, history and
//! checkpoints of a long campaign.
//!
//! # Example
//! ```
//! use std::ops::ControlFlow;
//! use haulride_optim::{minimize, problems, Nsga2, Nsga2Config, PopulationState, Termination};
//!
//! let problem = problems::by_name("zdt1").unwrap();
//! let nsga2 = Nsga2::new(Nsga2Config { pop_size: 20, ..Default::default() }).unwrap();
//! let state = minimize(&nsga2, &*problem, &Termination::generations(6), |_, record| {
//!     // e.g. append record.offspring to a log, write a checkpoint ...
//!     assert!(record.n_evaluations <= 120);
//!     ControlFlow::Continue(())
//! })
//! .unwrap();
//! assert!(!state.pareto_front().is_empty());
//! ```
//!
//! # Decisions
//! - Determinism: every random draw is made by the algorithm thread from
//!   [`crate::rng::Rng`] in a fixed order (sampling; per generation: the
//!   tournament permutations and tie coins, then per mating SBX followed by
//!   the mutation of both children), strictly before the batch is
//!   evaluated. Results are therefore bitwise identical whatever the number
//!   of threads `evaluate_batch` uses, provided the problem's evaluation of
//!   one vector is itself deterministic.
//! - Generation counting, one convention everywhere (algorithms, runner,
//!   CLI, as pymoo's): generation 1 is the random initial population, so
//!   `Termination::generations(n)` costs at most `pop_size * n` evaluations.
//! - Duplicate elimination (pymoo's default, on in both algorithms): an
//!   offspring equal to a population member or another offspring is
//!   replaced by mating again ([`operators::make_offspring`]).
//! - Mating selection: binary tournament where constraint domination
//!   decides first, then rank, then crowding distance, then a coin
//!   ([`selection::binary_tournament`]); rank and crowding are those
//!   assigned at the previous survival (the truncated front's distances are
//!   computed over the whole front, as in the paper) and are part of the
//!   state.
//! - SBX and polynomial mutation are the bounded versions of Deb's
//!   reference code (per-variable crossover probability 0.5 and a random
//!   swap of the two children). Odd `pop_size` is allowed: the last
//!   mating's second child is dropped.
//! - See `docs/optimiser.md` for the comparison with pymoo 0.6.2.
//! - Invalid evaluations (wrong number of objectives, non-finite
//!   objectives/extras, negative or non-finite violation) stop the run with
//!   an error instead of being silently ranked; a problem whose model can
//!   fail should report the failure as a large finite violation.
//! - Checkpoints: infinite crowding distances are written as JSON `null`;
//!   bit-exact resumption needs serde_json's `float_roundtrip` feature.
//! - Crowding distance of an objective on which a front is flat adds
//!   nothing (the paper's formula would divide by zero).
#![warn(missing_docs)]

pub mod algorithm;
pub mod config;
pub mod crossover;
pub mod crowding;
pub mod dominance;
pub mod error;
pub mod indicators;
pub mod individual;
pub mod mutation;
pub mod nsga2;
pub mod nsga2_state;
pub mod nsga3;
pub mod operators;
pub mod pareto;
pub mod problem;
pub mod problems;
pub mod rbf;
pub mod reference_directions;
pub mod registry;
pub mod rng;
pub mod runner;
pub mod sampling;
pub mod selection;
pub mod sorting;
pub mod surrogate;
pub mod survival;

pub use algorithm::{minimize, Algorithm, GenerationRecord, PopulationState, Termination};
pub use config::Nsga2Config;
pub use error::OptimError;
pub use indicators::{hypervolume, igd, ObjectiveFrame};
pub use individual::Individual;
pub use nsga2::Nsga2;
pub use nsga2_state::Nsga2State;
pub use nsga3::{Nsga3, Nsga3Config, Nsga3State};
pub use pareto::ParetoFront;
pub use problem::{aggregate_violation, evaluate_population, Evaluation, Problem};
pub use problems::{by_name, TestProblem, TEST_PROBLEM_NAMES};
pub use registry::{AlgorithmConfig, AnyAlgorithm, AnyState, ALGORITHM_NAMES, SURROGATE_NAME};
pub use surrogate::{SurrogateConfig, SurrogateNsga2, SurrogateState};
