//! `optimize --surrogate`: the options of surrogate-assisted NSGA-II
//! (`haulride_optim::surrogate`) and how they turn campaign settings into
//! a surrogate run, or are checked against a resumed one.

use crate::error::{CliError, Result};
use haulride_optim::runner::{CampaignSettings, Checkpoint};
use haulride_optim::{SurrogateConfig, SURROGATE_NAME};
use std::path::Path;

/// Options of the surrogate pre-screening.
#[derive(clap::Args, Debug, Default)]
pub struct SurrogateArgs {
    /// Pre-screen each generation's offspring with an RBF model of the
    /// objectives and the constraint fitted on the designs simulated so
    /// far; only the most promising are simulated (NSGA-II only;
    /// docs/optimiser.md, "Surrogate assistance").
    #[arg(long)]
    pub surrogate: bool,
    /// Designs simulated per generation with --surrogate, from 1 to the
    /// population (default a quarter of the population).
    #[arg(long, value_name = "N", requires = "surrogate")]
    pub surrogate_batch: Option<usize>,
    /// Candidates made and predicted per population member and generation
    /// with --surrogate, from 1 to 64 (default 8).
    #[arg(long, value_name = "K", requires = "surrogate")]
    pub surrogate_candidates: Option<usize>,
}

impl SurrogateArgs {
    /// The surrogate's settings from these options over the defaults; the
    /// models are fitted on 600 samples, or on the population when it is
    /// larger.
    fn config(&self, pop: usize) -> SurrogateConfig {
        let default = SurrogateConfig::default();
        SurrogateConfig {
            max_samples: default.max_samples.max(pop),
            batch: self.surrogate_batch,
            candidates_per_offspring: self
                .surrogate_candidates
                .unwrap_or(default.candidates_per_offspring),
            ..default
        }
    }

    /// `settings` with the surrogate when `--surrogate` is given, its
    /// options checked (an error names the flag, the value and the range).
    pub fn apply(&self, mut settings: CampaignSettings) -> Result<CampaignSettings> {
        if !self.surrogate {
            return Ok(settings);
        }
        let algorithm = settings
            .algorithm
            .with_surrogate(self.config(settings.pop))
            .ok_or_else(|| {
                CliError::usage(
                    "--algorithm",
                    settings.algorithm.name(),
                    "--surrogate pre-screens NSGA-II's offspring: use --algorithm nsga2 (the default) with it",
                )
            })?;
        if let Err(e) = algorithm.build() {
            let text = e.to_string();
            let (flag, value) = if text.contains("candidates_per_offspring") {
                (
                    "--surrogate-candidates",
                    self.surrogate_candidates.unwrap_or_default().to_string(),
                )
            } else if text.contains("max_samples") {
                ("--pop", settings.pop.to_string())
            } else {
                (
                    "--surrogate-batch",
                    self.surrogate_batch.unwrap_or_default().to_string(),
                )
            };
            return Err(CliError::usage(
                flag,
                value,
                format!(
                    "with --surrogate and a population of {}: {text}",
                    settings.pop
                ),
            ));
        }
        settings.algorithm = algorithm;
        Ok(settings)
    }

    /// The algorithm these options ask for beside `--algorithm`, for the
    /// comparison with a checkpoint.
    pub fn algorithm<'a>(&self, algorithm: Option<&'a str>) -> Option<&'a str> {
        match (self.surrogate, algorithm) {
            (true, None | Some("nsga2")) => Some(SURROGATE_NAME),
            (_, given) => given,
        }
    }

    /// The surrogate options given beside `--resume DIR` must agree with
    /// its checkpoint.
    pub fn check_resume(&self, dir: &Path, cp: &Checkpoint) -> Result<()> {
        use crate::resume::same;
        let stored = cp.settings.algorithm.surrogate();
        if let Some(s) = stored {
            same(
                dir,
                "--surrogate-batch",
                self.surrogate_batch,
                s.batch_size(),
            )?;
            same(
                dir,
                "--surrogate-candidates",
                self.surrogate_candidates,
                s.candidates_per_offspring,
            )?;
        } else if self.surrogate {
            same(dir, "--surrogate", Some("on"), "off")?;
        }
        Ok(())
    }
}
