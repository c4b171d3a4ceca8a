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
    drive, resume_campaign, run_campaign, CampaignFiles, CampaignObserver, Ending, Flow,
    RunSummary, SurrogateUse,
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
    /// Integrity digests of the inputs, the state and the archive, checked
    /// before a run resumes.
    pub digests: CheckpointDigests,
}

/// Current checkpoint format: 3 added [`CheckpointDigests`]. Format 2
/// (without digests) is refused with a message saying so: its integrity
/// cannot be checked.
///
/// The digests are taken over the typed settings and state written out
/// again, so a field added to them (even one with a serde default) changes
/// the digest of every older checkpoint: such a change must raise this
/// number, so that older files are refused as "of another format", not
/// as "edited".
pub const CHECKPOINT_FORMAT: u32 = 3;

/// Integrity digests of a checkpoint, each FNV-1a 64
/// ([`haulride_io::Fnv1a64`], written `fnv1a64:` and 16 hex digits) over
/// canonical bytes: the compact JSON serialisation of the named fields
/// (struct fields in declaration order, maps sorted by key, floats in their
/// shortest round-trip form), so reading and writing a checkpoint again
/// gives the same digests.
///
/// They detect an edited or corrupted checkpoint (a changed objective, RNG
/// state or truck) and files of two runs mixed in one folder; they are no
/// protection against someone who recomputes them.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct CheckpointDigests {
    /// The run's inputs: the problem's name and context (truck, scenario,
    /// road seeds, objective), the algorithm and the settings (population,
    /// generations, seed, operators, limits).
    pub inputs: String,
    /// The optimiser state (population, ranks, RNG), the history and the
    /// archived row count.
    pub state: String,
    /// The bytes of `evaluations.csv` up to the archived rows, header
    /// included.
    pub archive: String,
}

impl CheckpointDigests {
    fn of(cp: &Checkpoint) -> Result<(String, String)> {
        let inputs = serde_json::to_vec(&(&cp.problem, &cp.algorithm, &cp.context, &cp.settings));
        let state = serde_json::to_vec(&(&cp.state, &cp.history, cp.archive_rows));
        match (inputs, state) {
            (Ok(i), Ok(s)) => Ok((
                haulride_io::digest_text(haulride_io::fnv1a64(&i)),
                haulride_io::digest_text(haulride_io::fnv1a64(&s)),
            )),
            (Err(e), _) | (_, Err(e)) => Err(RunError::Checkpoint {
                file: "checkpoint".into(),
                message: format!("cannot serialise the checkpoint: {e}"),
            }),
        }
    }
}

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
    /// Running digest of the bytes of `evaluations.csv` appended so far
    /// (header included); of a resumed campaign, the value its checkpoint
    /// promises until [`CampaignFiles::prepare_archive`] has checked it.
    pub archive_digest: haulride_io::Fnv1a64,
    /// The archive digest a resumed campaign's checkpoint recorded.
    resumed_archive_digest: Option<String>,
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
            archive_digest: haulride_io::Fnv1a64::new(),
            resumed_archive_digest: None,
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
        checkpoint.check_consistency(problem)?;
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
            archive_digest: haulride_io::Fnv1a64::new(),
            resumed_archive_digest: Some(checkpoint.digests.archive),
            hypervolume,
            started: Instant::now(),
            wall_before,
        })
    }

    /// The archive digest of the checkpoint this campaign resumed from,
    /// once (for [`CampaignFiles::prepare_archive`]).
    fn take_resumed_archive_digest(&mut self) -> Option<String> {
        self.resumed_archive_digest.take()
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

    /// A checkpoint of the campaign as it stands, with its digests (with
    /// every evaluation so far counted as archived: append `pending` to
    /// `evaluations.csv` and to [`Campaign::archive_digest`] first, as
    /// [`CampaignFiles::write`] does).
    pub fn checkpoint(&self, problem: &str, context: serde_json::Value) -> Result<Checkpoint> {
        let mut cp = Checkpoint {
            format: CHECKPOINT_FORMAT,
            haulride_version: env!("CARGO_PKG_VERSION").to_string(),
            problem: problem.to_string(),
            algorithm: self.algorithm_name().to_string(),
            context,
            settings: self.settings.clone(),
            state: self.state.clone(),
            history: self.history.clone(),
            archive_rows: self.archive_rows + self.pending.len(),
            digests: CheckpointDigests {
                inputs: String::new(),
                state: String::new(),
                archive: self.archive_digest.text(),
            },
        };
        cp.seal()?;
        Ok(cp)
    }
}

impl Checkpoint {
    /// Reads a checkpoint file and checks it: its format, its inputs and
    /// state against their digests, and the state's consistency (a history
    /// that ends at the state's generation and evaluations, a population of
    /// the stored size, the stored algorithm). Any mismatch is a
    /// [`RunError::Checkpoint`] saying what is wrong.
    pub fn read(path: &std::path::Path) -> Result<Checkpoint> {
        let text = std::fs::read_to_string(path).map_err(|e| FileError::new(path, e))?;
        Checkpoint::from_json(&text, path)
    }

    /// [`Checkpoint::read`] of a checkpoint's text; `path` names it in
    /// messages.
    pub fn from_json(text: &str, path: &std::path::Path) -> Result<Checkpoint> {
        let file = path.display().to_string();
        let bad = |message: String| RunError::Checkpoint {
            file: file.clone(),
            message,
        };
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| bad(format!("not a haulride checkpoint: {e}")))?;
        match value.get("format").and_then(serde_json::Value::as_u64) {
            Some(f) if f == u64::from(CHECKPOINT_FORMAT) => {}
            Some(2) => {
                return Err(bad(format!(
                    "checkpoint format 2 was written by an earlier haulride without integrity \
                     digests and cannot be checked, so it is not resumed (this haulride reads \
                     format {CHECKPOINT_FORMAT}); finish the run with the haulride that started it, \
                     or start it again with --force"
                )))
            }
            Some(f) => {
                return Err(bad(format!(
                    "checkpoint format {f} is not supported (this haulride reads format {CHECKPOINT_FORMAT})"
                )))
            }
            None => {
                return Err(bad(
                    "not a haulride checkpoint: it has no numeric `format`".into(),
                ))
            }
        }
        let cp: Checkpoint = serde_json::from_value(value)
            .map_err(|e| bad(format!("not a haulride checkpoint: {e}")))?;
        let (inputs, state) = CheckpointDigests::of(&cp)?;
        if inputs != cp.digests.inputs {
            return Err(bad(format!(
                "the run's inputs (problem, truck, scenario, seeds, budget, algorithm) do not match \
                 their digest ({inputs}, recorded {}): the file was edited or corrupted and is not \
                 resumed; start the run again with --force",
                cp.digests.inputs
            )));
        }
        if state != cp.digests.state {
            return Err(bad(format!(
                "the optimiser state (population, objectives, random stream, history) does not \
                 match its digest ({state}, recorded {}): the file was edited or corrupted and is \
                 not resumed; start the run again with --force",
                cp.digests.state
            )));
        }
        cp.check_structure().map_err(bad)?;
        Ok(cp)
    }

    /// Recomputes the input and state digests of this checkpoint (after a
    /// deliberate change of a field, e.g. in a test of the checks that do
    /// not rely on the digests). The archive digest is left as it is.
    pub fn seal(&mut self) -> Result<()> {
        let (inputs, state) = CheckpointDigests::of(self)?;
        self.digests.inputs = inputs;
        self.digests.state = state;
        Ok(())
    }

    /// The consistency of the state with the history and the settings.
    fn check_structure(&self) -> std::result::Result<(), String> {
        let Some(last) = self.history.last() else {
            return Err(
                "its history is empty, so it holds no completed generation to resume from; \
                 start the run again with --force"
                    .into(),
            );
        };
        let generation = self.state.generation();
        if last.generation != generation || self.history.len() != generation {
            return Err(format!(
                "its history has {} rows ending at generation {}, but the optimiser state is at \
                 generation {generation}",
                self.history.len(),
                last.generation
            ));
        }
        let evaluations = self.state.n_evaluations();
        if last.evaluations != evaluations || self.archive_rows != evaluations {
            return Err(format!(
                "it counts {evaluations} evaluations in the optimiser state, {} in its history \
                 and {} archived rows; they must agree",
                last.evaluations, self.archive_rows
            ));
        }
        let state_algorithm = self.state.algorithm_name();
        let config = &self.settings.algorithm;
        if self.algorithm != state_algorithm || config.name() != state_algorithm {
            return Err(format!(
                "its algorithm is `{}` with settings of `{}`, but the optimiser state is `{state_algorithm}`'s",
                self.algorithm,
                config.name()
            ));
        }
        if config.pop_size() != self.settings.pop || config.seed() != self.settings.seed {
            return Err(format!(
                "its algorithm settings (population {}, seed {}) contradict the run's (population {}, seed {})",
                config.pop_size(),
                config.seed(),
                self.settings.pop,
                self.settings.seed
            ));
        }
        let population = self.state.population().len();
        if population != self.settings.pop {
            return Err(format!(
                "its population holds {population} designs, but the run's population size is {}",
                self.settings.pop
            ));
        }
        if self.settings.gens < 2 || generation > self.settings.gens {
            return Err(format!(
                "it is at generation {generation} of a run of {} generations",
                self.settings.gens
            ));
        }
        Ok(())
    }

    /// Checks that the checkpoint fits `problem` and is consistent (see
    /// [`Checkpoint::read`]): the variables and objectives of every
    /// member match the problem's.
    pub fn check_consistency<P: Problem + ?Sized>(&self, problem: &P) -> Result<()> {
        let bad = |message: String| RunError::Checkpoint {
            file: "checkpoint".into(),
            message,
        };
        self.check_structure().map_err(bad)?;
        let (n_var, n_obj) = (problem.n_var(), problem.n_obj());
        for (i, ind) in self.state.population().iter().enumerate() {
            if ind.x.len() != n_var || ind.evaluation.objectives.len() != n_obj {
                return Err(bad(format!(
                    "member {} of its population has {} variables and {} objectives, but the problem `{}` has {n_var} and {n_obj}",
                    i + 1,
                    ind.x.len(),
                    ind.evaluation.objectives.len(),
                    self.problem
                )));
            }
        }
        Ok(())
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
