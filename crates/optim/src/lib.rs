//! # haulride-optim
//!
//! Multi-objective optimisation: NSGA-II with its operators, quality
//! indicators and standard test problems. Nothing here knows what is being
//! optimised; a caller implements [`Problem`].
//!
//! The vocabulary follows pymoo: a batch-first [`Problem`] returns an
//! [`Evaluation`] (objectives, aggregated constraint violation, extras) per
//! decision vector; NSGA-II is assembled from sampling
//! ([`sampling`]), mating selection ([`selection`]), crossover
//! ([`crossover`]), mutation ([`mutation`]) and survival ([`survival`],
//! built on [`sorting`] and [`crowding`]). As in argmin, the algorithm is a
//! pure state machine ([`Nsga2::init`], [`Nsga2::step`]) whose whole state
//! ([`Nsga2State`]) serialises to JSON; logging, progress and checkpoints
//! are observers passed to [`run`] / [`Nsga2::resume`].
//!
//! # Example
//! ```
//! use std::ops::ControlFlow;
//! use haulride_optim::{self as optim, problems, Nsga2Config};
//!
//! let problem = problems::by_name("zdt1").unwrap();
//! let config = Nsga2Config { pop_size: 20, n_gen: 5, ..Default::default() };
//! let state = optim::run(&*problem, &config, |_, record| {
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
//! - Generation counting follows Deb's code: generation 0 is the random
//!   initial population, `n_gen` further generations follow, so a full run
//!   costs `pop_size * (n_gen + 1)` evaluations.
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
//! - Invalid evaluations (wrong number of objectives, non-finite
//!   objectives/extras, negative or non-finite violation) stop the run with
//!   an error instead of being silently ranked; a problem whose model can
//!   fail should report the failure as a large finite violation.
//! - Checkpoints: infinite crowding distances are written as JSON `null`;
//!   bit-exact resumption needs serde_json's `float_roundtrip` feature.
//! - Crowding distance of an objective on which a front is flat adds
//!   nothing (the paper's formula would divide by zero).
#![warn(missing_docs)]

pub mod config;
pub mod crossover;
pub mod crowding;
pub mod dominance;
pub mod error;
pub mod indicators;
pub mod individual;
pub mod mutation;
pub mod nsga2;
pub mod pareto;
pub mod problem;
pub mod problems;
pub mod rng;
pub mod runner;
pub mod sampling;
pub mod selection;
pub mod sorting;
pub mod state;
pub mod survival;

pub use config::Nsga2Config;
pub use error::OptimError;
pub use indicators::{hypervolume, igd, ObjectiveFrame};
pub use individual::Individual;
pub use nsga2::{run, Nsga2};
pub use pareto::ParetoFront;
pub use problem::{aggregate_violation, evaluate_population, Evaluation, Problem};
pub use problems::{by_name, TestProblem, TEST_PROBLEM_NAMES};
pub use state::{GenerationRecord, Nsga2State};
