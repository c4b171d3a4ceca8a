//! `haulride calibrate`: fit a truck (and the road model) to measured
//! quantities listed in a target file, with a progress bar, a checkpoint
//! after every iteration, Ctrl-C handling and `--resume`.

use crate::common::print_json;
use crate::error::{CliError, Result};
use haulride::calibrate::{
    identifiability_markdown, parameters_markdown, residuals_markdown, CalibrationCheckpoint,
    Calibrator, Ending, Flow,
};
use haulride::error::Error;
use std::path::PathBuf;

/// Options of `calibrate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Target file (TOML, see docs/calibration.md), e.g. presets/targets-paper.toml.
    #[arg(long, value_name = "FILE.toml", required_unless_present = "resume")]
    targets: Option<PathBuf>,
    #[command(flatten)]
    truck: crate::common::TruckFileArgs,
    /// Output folder: calibrated.toml, residuals.md/.csv, parameters.md,
    /// identifiability.md, history.csv, result.json, checkpoint.json.
    /// (default out/calibrate).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Continue an interrupted calibration from DIR/checkpoint.json (writes to DIR).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["targets", "truck"])]
    resume: Option<PathBuf>,
    /// Replace whatever the output directory holds (by default a directory
    /// that holds files is refused).
    #[arg(long, conflicts_with = "resume")]
    force: bool,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Start even when the estimated work passes the documented limit
    /// (docs/reliability.md, "Budgets").
    #[arg(long)]
    yes: bool,
    /// No progress bar and no tables.
    #[arg(long)]
    quiet: bool,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Stop as if interrupted after this iteration (for testing resume).
    #[arg(long, hide = true)]
    stop_after: Option<usize>,
}

pub fn run(a: Args) -> Result<()> {
    crate::common::set_threads(a.threads)?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/calibrate"));
    if let Some(dir) = &a.resume {
        crate::resume::same_folder(dir, a.out.as_deref())?;
    }
    // The folder is claimed (locked, checked writable, emptied or kept)
    // before the checkpoint is read or anything is computed.
    let mut inputs = a.truck.inputs();
    inputs.extend(
        a.targets
            .iter()
            .map(|p| haulride_io::Input::new("--targets", p)),
    );
    let lock = crate::common::claim_output(
        a.resume.as_ref().unwrap_or(&out),
        crate::common::OutputMode {
            resume: a.resume.is_some(),
            force: a.force,
            resumable: true,
        },
        &inputs,
    )?;
    let (mut cal, dir) = match &a.resume {
        Some(dir) => {
            let cp = CalibrationCheckpoint::read(&dir.join("checkpoint.json"))?;
            if !a.quiet {
                errln!(
                    "resuming the calibration in {} at iteration {} ({} evaluations so far)",
                    dir.display(),
                    cp.state.history.len(),
                    cp.state.evaluations
                );
            }
            (Calibrator::resume(cp)?, dir.clone())
        }
        None => {
            let path = a
                .targets
                .as_ref()
                .ok_or_else(|| CliError::usage("--targets", "(missing)", "give a target file"))?;
            let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
            let truck = a.truck.read()?;
            let c = Calibrator::new(&truck, &text, &path.display().to_string())?;
            if !a.quiet {
                let f = &c.calibration.file;
                errln!(
                    "calibrating {} against {} ({} targets, {} free parameters, road seeds {:?}, search seed {}) -> {}",
                    truck.name,
                    path.display(),
                    f.targets.len(),
                    f.parameters.len(),
                    f.seeds,
                    f.search.seed,
                    out.display()
                );
            }
            (c, out.clone())
        }
    };
    if a.resume.is_none() {
        // Every cost evaluation runs each used scenario's two load cases on
        // every road seed; the search makes about global_samples +
        // local_iterations x 2 x dim of them, the identifiability 2 x dim.
        let f = &cal.calibration.file;
        let dim = f.parameters.len() as f64;
        let evaluations = f.search.global_samples as f64
            + f.search.local_iterations as f64 * 2.0 * dim.max(1.0)
            + 2.0 * dim
            + 2.0;
        let per_eval: f64 = f
            .scenarios_used()
            .iter()
            .map(|&k| 2.0 * f.scenario.duration_s(k))
            .sum::<f64>()
            * f.seeds.len() as f64;
        let runs_per_eval = 2.0 * f.scenarios_used().len() as f64 * f.seeds.len() as f64;
        crate::budget::check(
            &crate::budget::Estimate {
                what: "calibrate",
                runs: evaluations * runs_per_eval,
                simulated_s: evaluations * per_eval,
                memory_bytes: 0.0,
            },
            "--targets",
            &a.targets
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            a.yes,
            a.quiet,
        )?;
    }
    crate::common::install_interrupt_handler("iteration");
    let total = cal.state.total_iterations() as u64;
    let bar = crate::progress::bar(total, a.quiet);
    let stop_after = a.stop_after;
    let mut observer = |p: &haulride::calibrate::Progress| {
        bar.set_length(p.total as u64);
        bar.set_position(p.iteration as u64);
        bar.set_message(format!(
            "{} {} evals, cost {:.3e}",
            p.row.stage, p.row.evaluations, p.row.best_cost
        ));
        if crate::common::interrupted() || stop_after.is_some_and(|s| p.iteration >= s) {
            Flow::Stop
        } else {
            Flow::Continue
        }
    };
    let (ending, result) = cal.run(&dir, &mut observer)?;
    if ending == Ending::Stopped {
        bar.abandon();
        errln!(
            "stopped after iteration {}; continue with\n  haulride calibrate --resume {}",
            cal.state.history.len(),
            dir.display()
        );
        drop(lock);
        std::process::exit(130);
    }
    bar.finish_and_clear();
    let result = result
        .ok_or_else(|| CliError::from(Error::Scenario("the calibration has no result".into())))?;
    if a.json {
        return print_json(&result);
    }
    if !a.quiet {
        outln!("Residuals (mean over road seeds {:?}):\n", result.seeds);
        outln!("{}", residuals_markdown(&result));
        if !result.parameters.is_empty() {
            outln!("Parameters:\n\n{}", parameters_markdown(&result));
            outln!("Identifiability:\n\n{}", identifiability_markdown(&result));
        }
        outln!(
            "calibrated truck: {}; all tables in {}",
            dir.join("calibrated.toml").display(),
            dir.display()
        );
    }
    Ok(())
}
