//! Driving a campaign to its end with the outputs of a long run around it:
//! the campaign's files rewritten after generations (so an interrupted run
//! can resume), an observer told about every generation that may ask to
//! stop, and the run's summary (`run.json`).
//!
//! The algorithm itself never prints or writes: `optimize` and `study` plug
//! their progress bars and interrupt handling in as observers.

use super::Result;
use super::{
    evaluation_rows, evaluations_header, write_history_csv, write_pareto_csv, Campaign,
    CampaignSettings, Checkpoint, Columns, HistoryRow, HypervolumeFn, RunError,
};
use crate::Problem;
use haulride_io::FileError;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Where a campaign's files go and what they are labelled with.
#[derive(Clone, Debug)]
pub struct CampaignFiles {
    /// Output directory.
    pub dir: PathBuf,
    /// Problem name stored in the checkpoint (e.g. `suspension`).
    pub problem: String,
    /// Problem context stored in the checkpoint (to rebuild the problem).
    pub context: serde_json::Value,
    /// Column names of the CSV files.
    pub columns: Columns,
    /// Objective value that marks a design that could not be evaluated
    /// (its objectives are left empty in `evaluations.csv`).
    pub failed_objective: f64,
}

impl CampaignFiles {
    fn evaluations_path(&self) -> PathBuf {
        self.dir.join("evaluations.csv")
    }

    /// Makes `evaluations.csv` hold exactly the rows the campaign has
    /// archived: a fresh file with its header for a new campaign; for a
    /// resumed one the header and the first `archive_rows` rows (rows
    /// appended after the last checkpoint are dropped, they will be
    /// evaluated again identically), which must match the digest the
    /// checkpoint recorded (else the files belong to different runs).
    pub fn prepare_archive<P: Problem + ?Sized>(&self, c: &mut Campaign<'_, P>) -> Result<()> {
        let path = self.evaluations_path();
        std::fs::create_dir_all(&self.dir).map_err(|e| FileError::new(&self.dir, e))?;
        if c.archive_rows == 0 {
            let header = evaluations_header(&self.columns);
            haulride_io::write_atomic(&path, header.as_bytes())?;
            c.archive_digest = haulride_io::Fnv1a64::new();
            c.archive_digest.update(header.as_bytes());
            return Ok(());
        }
        let text = std::fs::read_to_string(&path).map_err(|e| FileError::new(&path, e))?;
        let keep = 1 + c.archive_rows;
        let mut end = 0;
        let mut lines = 0;
        for (i, b) in text.bytes().enumerate() {
            if b == b'\n' {
                lines += 1;
                if lines == keep {
                    end = i + 1;
                    break;
                }
            }
        }
        if lines < keep {
            return Err(RunError::Checkpoint {
                file: path.display().to_string(),
                message: format!(
                    "holds {} evaluations, but the checkpoint counts {}; the run cannot be resumed from these files",
                    lines.saturating_sub(1),
                    c.archive_rows
                ),
            });
        }
        let mut digest = haulride_io::Fnv1a64::new();
        digest.update(&text.as_bytes()[..end]);
        if let Some(expected) = c.take_resumed_archive_digest() {
            if digest.text() != expected {
                return Err(RunError::Checkpoint {
                    file: path.display().to_string(),
                    message: format!(
                        "its first {} evaluations do not match the digest in checkpoint.json ({}, recorded {expected}): \
                         the archive was edited or belongs to another run, so the run is not resumed; \
                         start it again with --force",
                        c.archive_rows,
                        digest.text()
                    ),
                });
            }
        }
        c.archive_digest = digest;
        if end < text.len() {
            haulride_io::write_atomic(&path, &text.as_bytes()[..end])?;
        }
        Ok(())
    }

    /// Appends the campaign's pending evaluations to `evaluations.csv`,
    /// then rewrites `pareto.csv`, `history.csv` and `checkpoint.json`
    /// (in this order, so a checkpoint never counts rows the archive lacks).
    pub fn write<P: Problem + ?Sized>(&self, c: &mut Campaign<'_, P>) -> Result<()> {
        if !c.pending.is_empty() {
            let path = self.evaluations_path();
            let rows = evaluation_rows(&c.pending, &self.columns, self.failed_objective);
            let mut file = std::fs::OpenOptions::new()
                .append(true)
                .open(&path)
                .map_err(|e| FileError::new(&path, e))?;
            file.write_all(rows.as_bytes())
                .and_then(|()| file.sync_data())
                .map_err(|e| FileError::new(&path, e))?;
            c.archive_digest.update(rows.as_bytes());
            c.archive_rows += c.pending.len();
            c.pending.clear();
        }
        let front = c.front();
        write_pareto_csv(&self.dir.join("pareto.csv"), &front, &self.columns)?;
        write_history_csv(&self.dir.join("history.csv"), &c.history)?;
        c.checkpoint(&self.problem, self.context.clone())?
            .write(&self.dir.join("checkpoint.json"))
    }
}

/// What an observer wants after a generation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flow {
    /// Go on to the next generation.
    Continue,
    /// Write the files and stop (the run can be resumed from them).
    Stop,
}

/// How [`drive`] ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ending {
    /// Every generation is done and the files hold the final state.
    Finished,
    /// The observer asked to stop; the files hold the last generation.
    Stopped,
}

/// Told about every completed generation, the initial population included.
pub trait CampaignObserver {
    /// `row` is the generation just completed, `gens` the run's total.
    fn generation(&mut self, row: &HistoryRow, gens: usize) -> Flow;
}

impl<F: FnMut(&HistoryRow, usize) -> Flow> CampaignObserver for F {
    fn generation(&mut self, row: &HistoryRow, gens: usize) -> Flow {
        self(row, gens)
    }
}

/// Runs `campaign` to its last generation (or until `observer` says stop),
/// writing its files first, after every generation and at the end.
///
/// Writing is skipped after a generation when the last write took more than
/// a tenth of the time since (long test-problem runs with tiny
/// generations); the final state is always written.
pub fn drive<P: Problem + ?Sized>(
    campaign: &mut Campaign<'_, P>,
    files: &CampaignFiles,
    observer: &mut dyn CampaignObserver,
) -> Result<Ending> {
    let gens = campaign.settings.gens;
    let t = Instant::now();
    files.prepare_archive(campaign)?;
    files.write(campaign)?;
    let mut write_cost = t.elapsed().as_secs_f64();
    let mut last_write = Instant::now();
    loop {
        let row = campaign
            .history
            .last()
            .expect("at least the initial generation");
        let flow = observer.generation(row, gens);
        if campaign.finished() {
            return Ok(Ending::Finished);
        }
        if flow == Flow::Stop {
            files.write(campaign)?;
            return Ok(Ending::Stopped);
        }
        campaign.step()?;
        if last_write.elapsed().as_secs_f64() >= 10.0 * write_cost || campaign.finished() {
            let t = Instant::now();
            files.write(campaign)?;
            write_cost = t.elapsed().as_secs_f64();
            last_write = Instant::now();
        }
    }
}

/// `run.json`: the summary of a finished campaign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Problem name.
    pub problem: String,
    /// The algorithm that produced the front (`nsga2`, `nsga3`); files
    /// written before it was recorded read as `nsga2`.
    #[serde(default = "nsga2_name")]
    pub algorithm: String,
    /// Optimiser seed.
    pub seed: u64,
    /// Population size.
    pub pop: usize,
    /// Generations (the initial population counted).
    pub gens: usize,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Worker threads.
    pub threads: usize,
    /// Wall time of the campaign (s), resumed runs included.
    pub wall_s: f64,
    /// Feasible non-dominated designs in the final population.
    pub front_size: usize,
    /// Hypervolume of the final front in the campaign's fixed frame.
    pub hypervolume_normalised: f64,
    /// Inverted generational distance to the true front (test problems).
    pub igd: Option<f64>,
    /// Output directory.
    pub out: String,
    /// The key points (suspension problem), as in `keypoints.json`.
    pub keypoints: Option<serde_json::Value>,
    /// The surrogate's settings and use, for a surrogate-assisted run
    /// (absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surrogate: Option<SurrogateUse>,
}

/// What a surrogate-assisted run spent: `evaluations` of the summary are
/// its simulations, the model's predictions are counted here.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurrogateUse {
    /// Designs simulated per generation after the initial population.
    pub batch: usize,
    /// Candidates predicted per population member and generation.
    pub candidates_per_offspring: usize,
    /// Samples the models are fitted on, at most.
    pub max_samples: usize,
    /// Fraction of each batch chosen for distance to the samples.
    pub explore_fraction: f64,
    /// Simulated designs, the initial population included (the run's
    /// evaluations).
    pub simulations: usize,
    /// Candidates the models predicted.
    pub predicted: usize,
}

impl RunSummary {
    /// The summary of `campaign` as it stands (no IGD, no key points).
    pub fn of<P: Problem + ?Sized>(
        campaign: &Campaign<'_, P>,
        files: &CampaignFiles,
        threads: usize,
    ) -> RunSummary {
        let last = campaign.history.last().expect("history");
        RunSummary {
            problem: files.problem.clone(),
            algorithm: campaign.algorithm_name().to_string(),
            seed: campaign.settings.seed,
            pop: campaign.settings.pop,
            gens: campaign.settings.gens,
            evaluations: last.evaluations,
            threads,
            wall_s: last.wall_s,
            front_size: last.front_size,
            hypervolume_normalised: last.hypervolume,
            igd: None,
            out: files.dir.display().to_string(),
            keypoints: None,
            surrogate: campaign
                .settings
                .algorithm
                .surrogate()
                .map(|c| SurrogateUse {
                    batch: c.batch_size(),
                    candidates_per_offspring: c.candidates_per_offspring,
                    max_samples: c.max_samples,
                    explore_fraction: c.explore_fraction,
                    simulations: last.evaluations,
                    predicted: campaign.state.n_predicted().unwrap_or(0),
                }),
        }
    }
}

fn nsga2_name() -> String {
    "nsga2".into()
}

/// Starts a campaign over a caller-provided `problem` and drives it to its
/// end (or until `observer` says stop), writing its files into `files.dir`:
/// the whole of `optimize` without the command line. Returns the campaign
/// (its [`Campaign::front`] is the result) and how it ended.
pub fn run_campaign<'p, P: Problem + ?Sized>(
    problem: &'p P,
    settings: CampaignSettings,
    files: &CampaignFiles,
    hypervolume: HypervolumeFn,
    observer: &mut dyn CampaignObserver,
) -> Result<(Campaign<'p, P>, Ending)> {
    let mut campaign = Campaign::start(problem, settings, hypervolume)?;
    let ending = drive(&mut campaign, files, observer)?;
    Ok((campaign, ending))
}

/// Continues the campaign whose files are in `dir` (its `checkpoint.json`)
/// over the same `problem`, as [`run_campaign`] does.
pub fn resume_campaign<'p, P: Problem + ?Sized>(
    problem: &'p P,
    dir: &Path,
    columns: Columns,
    failed_objective: f64,
    hypervolume: HypervolumeFn,
    observer: &mut dyn CampaignObserver,
) -> Result<(Campaign<'p, P>, Ending)> {
    let checkpoint = Checkpoint::read(&dir.join("checkpoint.json"))?;
    let files = CampaignFiles {
        dir: dir.to_path_buf(),
        problem: checkpoint.problem.clone(),
        context: checkpoint.context.clone(),
        columns,
        failed_objective,
    };
    let mut campaign = Campaign::resume(problem, checkpoint, hypervolume)?;
    let ending = drive(&mut campaign, &files, observer)?;
    Ok((campaign, ending))
}
