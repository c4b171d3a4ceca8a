//! An optimisation campaign: any of the crate's algorithms
//! ([`AlgorithmConfig`]) driven generation by generation over any
//! [`Problem`], with everything a long run needs around the pure
//! algorithm: an append-only archive of every evaluation
//! (`evaluations.csv`), a per-generation history (evaluations, feasible
//! fraction, front size, hypervolume in a fixed frame, wall time),
//! termination (generations, evaluations, wall time, or an observer's
//! interrupt) and a checkpoint from which an interrupted run resumes to
//! exactly the same result.
//!
//! Generation counting (the same as the algorithms'): generation 1 is the
//! random initial population and every further generation evaluates up to
//! `pop` offspring, so `gens` generations cost `pop * gens` evaluations
//! (the paper's 400 x 30 = 12,000 designs).
//!
//! For a caller-provided problem (e.g. one whose evaluation calls back into
//! another language) the whole loop with its files is [`run_campaign`]
//! and, after an interruption, [`resume_campaign`].

mod driver;
mod outputs;

pub use driver::{
    drive, resume_campaign, run_campaign, CampaignFiles, CampaignObserver, Ending, Flow, RunSummary,
};
pub use outputs::{
    evaluation_rows, evaluations_header, write_evaluations_csv, write_history_csv,
    write_pareto_csv, Columns,
};

mod error;
pub use error::{Result, RunError};

use crate::{
    Algorithm, AlgorithmConfig, AnyAlgorithm, AnyState, GenerationRecord, Individual, ParetoFront,
    PopulationState, Problem, Termination, ALGORITHM_NAMES,
};
use haulride_io::FileError;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Size, seed and algorithm of a campaign, and when it ends.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CampaignSettings {
    /// Population size.
    pub pop: usize,
    /// Generations, the initial population counted as the first.
    pub gens: usize,
    /// Seed of the optimiser's random stream.
    pub seed: u64,
    /// The algorithm with its operator settings (population and seed
    /// equal to `pop` and `seed`).
    pub algorithm: AlgorithmConfig,
    /// Optional further limits: evaluations and wall time (s).
    #[serde(default)]
    pub max_evaluations: Option<usize>,
    /// Wall-time limit in seconds (resumed sessions included).
    #[serde(default)]
    pub max_wall_s: Option<f64>,
}

impl CampaignSettings {
    /// NSGA-II with the default operators (Deb et al. 2002; the paper's
    /// optimiser).
    pub fn new(pop: usize, gens: usize, seed: u64) -> Result<CampaignSettings> {
        CampaignSettings::with_algorithm("nsga2", pop, gens, seed)
    }

    /// The algorithm called `algorithm` (one of [`ALGORITHM_NAMES`]) with
    /// its default operators.
    pub fn with_algorithm(
        algorithm: &str,
        pop: usize,
        gens: usize,
        seed: u64,
    ) -> Result<CampaignSettings> {
        if gens < 2 {
            return Err(RunError::Setting {
                field: "gens",
                value: gens.to_string(),
                allowed: "at least 2 (the initial population and one offspring generation)".into(),
            });
        }
        let config =
            AlgorithmConfig::by_name(algorithm, pop, seed).ok_or_else(|| RunError::Setting {
                field: "algorithm",
                value: algorithm.to_string(),
                allowed: format!("one of {}", ALGORITHM_NAMES.join(", ")),
            })?;
        config.build().map_err(|e| RunError::Setting {
            field: "pop",
            value: pop.to_string(),
            allowed: e.to_string(),
        })?;
        Ok(CampaignSettings {
            pop,
            gens,
            seed,
            algorithm: config,
            max_evaluations: None,
            max_wall_s: None,
        })
    }

    /// The termination criteria of these settings.
    pub fn termination(&self) -> Termination {
        Termination {
            max_generations: Some(self.gens),
            max_evaluations: self.max_evaluations,
            max_wall_s: self.max_wall_s,
        }
    }
}

/// One generation's figures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HistoryRow {
    /// Generation (1 = initial population).
    pub generation: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Feasible fraction of the population.
    pub feasible_fraction: f64,
    /// Feasible non-dominated members of the population.
    pub front_size: usize,
    /// Hypervolume of that front in the campaign's fixed frame.
    pub hypervolume: f64,
    /// Wall time since the campaign started (s), resumed runs included.
    pub wall_s: f64,
}

/// One evaluated design with its generation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArchiveRow {
    /// Generation it was evaluated in.
    pub generation: usize,
    /// The design and its evaluation.
    pub individual: Individual,
}

/// Everything needed to continue a campaign. The evaluations themselves
/// are not in it: they are in the append-only `evaluations.csv`, of which
/// the checkpoint records how many rows belong to the run so far.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Format version of this file.
    pub format: u32,
    /// haulride version that wrote it.
    pub haulride_version: String,
    /// Which problem (e.g. `suspension`, `zdt1`).
    pub problem: String,
    /// Which algorithm (`nsga2`, `nsga3`); also inside `settings`.
    pub algorithm: String,
    /// Problem-specific context (e.g. the truck and scenario), opaque here.
    pub context: serde_json::Value,
    /// Size, seed and algorithm.
    pub settings: CampaignSettings,
    /// The optimiser state after the last completed generation.
    pub state: AnyState,
    /// History so far.
    pub history: Vec<HistoryRow>,
    /// Data rows of `evaluations.csv` written up to this checkpoint.
    pub archive_rows: usize,
}

/// Current checkpoint format.
pub const CHECKPOINT_FORMAT: u32 = 2;

/// Hypervolume of a set of objective vectors in a campaign's fixed frame.
pub type HypervolumeFn = Box<dyn Fn(&[Vec<f64>]) -> f64 + Send + Sync>;

/// A running campaign.
pub struct Campaign<'p, P: Problem + ?Sized> {
    problem: &'p P,
    algorithm: AnyAlgorithm,
    /// Size, seed and algorithm.
    pub settings: CampaignSettings,
    /// Optimiser state.
    pub state: AnyState,
    /// History so far.
    pub history: Vec<HistoryRow>,
    /// Evaluations not yet appended to `evaluations.csv`.
    pub pending: Vec<ArchiveRow>,
    /// Data rows already appended to `evaluations.csv`.
    pub archive_rows: usize,
    hypervolume: HypervolumeFn,
    started: Instant,
    wall_before: f64,
}

fn optim_err(e: crate::OptimError) -> RunError {
    RunError::Optim(e)
}

impl<'p, P: Problem + ?Sized> Campaign<'p, P> {
    /// Starts a campaign: evaluates the initial population (generation 1).
    pub fn start(
        problem: &'p P,
        settings: CampaignSettings,
        hypervolume: HypervolumeFn,
    ) -> Result<Self> {
        let algorithm = settings.algorithm.build().map_err(optim_err)?;
        let started = Instant::now();
        let state = algorithm.init(problem).map_err(optim_err)?;
        let mut c = Campaign {
            problem,
            algorithm,
            settings,
            state,
            history: vec![],
            pending: vec![],
            archive_rows: 0,
            hypervolume,
            started,
            wall_before: 0.0,
        };
        let record = GenerationRecord::initial(&c.state);
        c.record(&record);
        Ok(c)
    }

    /// Continues from a checkpoint.
    pub fn resume(
        problem: &'p P,
        checkpoint: Checkpoint,
        hypervolume: HypervolumeFn,
    ) -> Result<Self> {
        let algorithm = checkpoint.settings.algorithm.build().map_err(optim_err)?;
        let wall_before = checkpoint.history.last().map_or(0.0, |h| h.wall_s);
        Ok(Campaign {
            problem,
            algorithm,
            settings: checkpoint.settings,
            state: checkpoint.state,
            history: checkpoint.history,
            pending: vec![],
            archive_rows: checkpoint.archive_rows,
            hypervolume,
            started: Instant::now(),
            wall_before,
        })
    }

    /// `nsga2` or `nsga3`.
    pub fn algorithm_name(&self) -> &'static str {
        self.algorithm.name()
    }

    /// Generations completed (1 after the initial population).
    pub fn generation(&self) -> usize {
        self.state.generation()
    }

    /// Wall time of the campaign so far (s), resumed sessions included.
    pub fn wall_s(&self) -> f64 {
        self.wall_before + self.started.elapsed().as_secs_f64()
    }

    /// True when a termination criterion is met.
    pub fn finished(&self) -> bool {
        self.settings.termination().is_met(
            self.state.generation(),
            self.state.n_evaluations(),
            self.wall_s(),
        )
    }

    /// Runs one more generation.
    pub fn step(&mut self) -> Result<&HistoryRow> {
        let record = self
            .algorithm
            .step(self.problem, &mut self.state)
            .map_err(optim_err)?;
        self.record(&record);
        Ok(self.history.last().expect("just recorded"))
    }

    fn record(&mut self, record: &GenerationRecord) {
        let generation = record.generation;
        for ind in &record.offspring {
            self.pending.push(ArchiveRow {
                generation,
                individual: ind.clone(),
            });
        }
        let front = self.front();
        let hv = (self.hypervolume)(&front.objectives());
        self.history.push(HistoryRow {
            generation,
            evaluations: record.n_evaluations,
            feasible_fraction: record.feasible_fraction,
            front_size: front.len(),
            hypervolume: hv,
            wall_s: self.wall_s(),
        });
    }

    /// The feasible non-dominated members of the current population.
    pub fn front(&self) -> ParetoFront {
        self.state.pareto_front()
    }

    /// A checkpoint of the campaign as it stands (with every evaluation so
    /// far counted as archived: write `pending` first).
    pub fn checkpoint(&self, problem: &str, context: serde_json::Value) -> Checkpoint {
        Checkpoint {
            format: CHECKPOINT_FORMAT,
            haulride_version: env!("CARGO_PKG_VERSION").to_string(),
            problem: problem.to_string(),
            algorithm: self.algorithm_name().to_string(),
            context,
            settings: self.settings.clone(),
            state: self.state.clone(),
            history: self.history.clone(),
            archive_rows: self.archive_rows + self.pending.len(),
        }
    }
}

impl Checkpoint {
    /// Reads a checkpoint file.
    pub fn read(path: &std::path::Path) -> Result<Checkpoint> {
        let text = std::fs::read_to_string(path).map_err(|e| FileError::new(path, e))?;
        let cp: Checkpoint = serde_json::from_str(&text).map_err(|e| RunError::Checkpoint {
            file: path.display().to_string(),
            message: format!("not a haulride checkpoint: {e}"),
        })?;
        if cp.format != CHECKPOINT_FORMAT {
            return Err(RunError::Checkpoint {
                file: path.display().to_string(),
                message: format!(
                    "checkpoint format {} is not supported (this haulride reads format {CHECKPOINT_FORMAT})",
                    cp.format
                ),
            });
        }
        Ok(cp)
    }

    /// Writes the checkpoint atomically.
    pub fn write(&self, path: &std::path::Path) -> Result<()> {
        let text = serde_json::to_string(self).map_err(|e| RunError::Checkpoint {
            file: path.display().to_string(),
            message: format!("cannot serialise the checkpoint: {e}"),
        })?;
        Ok(haulride_io::write_atomic(path, text.as_bytes())?)
    }
}
