//! An optimisation campaign: NSGA-II driven generation by generation over
//! any [`Problem`], with everything a long run needs around the pure
//! algorithm: an archive of every evaluation, a per-generation history
//! (evaluations, feasible fraction, front size, hypervolume in a fixed
//! frame, wall time) and a checkpoint from which an interrupted run resumes
//! to exactly the same result.
//!
//! Generation counting: generation 1 is the random initial population and
//! every further generation evaluates `pop` offspring, so `gens`
//! generations cost `pop * gens` evaluations (the paper's 400 x 30 = 12,000
//! designs).

mod driver;
mod outputs;

pub use driver::{drive, CampaignFiles, CampaignObserver, Ending, Flow, RunSummary};
pub use outputs::{write_evaluations_csv, write_history_csv, write_pareto_csv, Columns};

mod error;
pub use error::{Result, RunError};

use crate::{GenerationRecord, Individual, Nsga2, Nsga2Config, Nsga2State, ParetoFront, Problem};
use haulride_io::FileError;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Size and seed of a campaign, plus the operator settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CampaignSettings {
    /// Population size.
    pub pop: usize,
    /// Generations, the initial population counted as the first.
    pub gens: usize,
    /// Seed of the optimiser's random stream.
    pub seed: u64,
    /// NSGA-II operator settings (SBX, polynomial mutation).
    pub nsga2: Nsga2Config,
}

impl CampaignSettings {
    /// Settings with the default operators (Deb et al. 2002).
    pub fn new(pop: usize, gens: usize, seed: u64) -> Result<CampaignSettings> {
        if gens < 2 {
            return Err(RunError::Setting {
                field: "gens",
                value: gens.to_string(),
                allowed: "at least 2 (the initial population and one offspring generation)".into(),
            });
        }
        let nsga2 = Nsga2Config {
            pop_size: pop,
            n_gen: gens - 1,
            seed,
            ..Nsga2Config::default()
        };
        nsga2.validate().map_err(|e| RunError::Setting {
            field: "pop",
            value: pop.to_string(),
            allowed: e.to_string(),
        })?;
        Ok(CampaignSettings {
            pop,
            gens,
            seed,
            nsga2,
        })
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

/// Everything needed to continue a campaign.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Format version of this file.
    pub format: u32,
    /// haulride version that wrote it.
    pub haulride_version: String,
    /// Which problem (e.g. `suspension`, `zdt1`).
    pub problem: String,
    /// Problem-specific context (e.g. the truck and scenario), opaque here.
    pub context: serde_json::Value,
    /// Size and seed.
    pub settings: CampaignSettings,
    /// The optimiser state after the last completed generation.
    pub state: Nsga2State,
    /// History so far.
    pub history: Vec<HistoryRow>,
    /// Every evaluation so far.
    pub archive: Vec<ArchiveRow>,
}

/// Current checkpoint format.
pub const CHECKPOINT_FORMAT: u32 = 1;

/// Hypervolume of a set of objective vectors in a campaign's fixed frame.
pub type HypervolumeFn = Box<dyn Fn(&[Vec<f64>]) -> f64 + Send + Sync>;

/// A running campaign.
pub struct Campaign<'p, P: Problem + ?Sized> {
    problem: &'p P,
    nsga2: Nsga2,
    /// Size and seed.
    pub settings: CampaignSettings,
    /// Optimiser state.
    pub state: Nsga2State,
    /// History so far.
    pub history: Vec<HistoryRow>,
    /// Every evaluation so far.
    pub archive: Vec<ArchiveRow>,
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
        let nsga2 = Nsga2::new(settings.nsga2.clone()).map_err(optim_err)?;
        let started = Instant::now();
        let state = nsga2.init(problem).map_err(optim_err)?;
        let mut c = Campaign {
            problem,
            nsga2,
            settings,
            state,
            history: vec![],
            archive: vec![],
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
        let nsga2 = Nsga2::new(checkpoint.settings.nsga2.clone()).map_err(optim_err)?;
        let wall_before = checkpoint.history.last().map_or(0.0, |h| h.wall_s);
        Ok(Campaign {
            problem,
            nsga2,
            settings: checkpoint.settings,
            state: checkpoint.state,
            history: checkpoint.history,
            archive: checkpoint.archive,
            hypervolume,
            started: Instant::now(),
            wall_before,
        })
    }

    /// Generations completed (1 after the initial population).
    pub fn generation(&self) -> usize {
        self.state.generation + 1
    }

    /// True when all generations are done.
    pub fn finished(&self) -> bool {
        self.nsga2.is_finished(&self.state)
    }

    /// Runs one more generation.
    pub fn step(&mut self) -> Result<&HistoryRow> {
        let record = self
            .nsga2
            .step(self.problem, &mut self.state)
            .map_err(optim_err)?;
        self.record(&record);
        Ok(self.history.last().expect("just recorded"))
    }

    fn record(&mut self, record: &GenerationRecord) {
        let generation = record.generation + 1;
        for ind in &record.offspring {
            self.archive.push(ArchiveRow {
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
            wall_s: self.wall_before + self.started.elapsed().as_secs_f64(),
        });
    }

    /// The feasible non-dominated members of the current population.
    pub fn front(&self) -> ParetoFront {
        self.state.pareto_front()
    }

    /// A checkpoint of the campaign as it stands.
    pub fn checkpoint(&self, problem: &str, context: serde_json::Value) -> Checkpoint {
        Checkpoint {
            format: CHECKPOINT_FORMAT,
            haulride_version: env!("CARGO_PKG_VERSION").to_string(),
            problem: problem.to_string(),
            context,
            settings: self.settings.clone(),
            state: self.state.clone(),
            history: self.history.clone(),
            archive: self.archive.clone(),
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
