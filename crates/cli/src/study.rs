//! `haulride study`: the paper's whole study in one command (validation,
//! optimisation, R against O, figures, report.html).

use crate::common::{BudgetArgs, TruckArgs};
use crate::error::Result;
use crate::options::CabinChoice;
use crate::scenarios::HoldoutArgs;
use haulride::paper::{run_study, Stage, StudyObserver, StudySettings};
use haulride::tuning::{CabinObjective, StudyContext};
use haulride_optim::runner::{Checkpoint, Flow, HistoryRow};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;

/// Options of `study`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "out/study")]
    out: PathBuf,
    /// A first look in seconds: population 24, 4 generations (the runs stay
    /// the paper's 50 s).
    #[arg(long)]
    quick: bool,
    #[command(flatten)]
    truck: TruckArgs,
    #[command(flatten)]
    budget: BudgetArgs,
    /// Seed of the road shared by the validation and every design (default 1).
    #[arg(long)]
    road_seed: Option<u64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Robust study: train on roads 1-8 (the paper's two runs on each),
    /// objectives averaged, the stroke band held on every road with a 3 mm
    /// margin (docs/scenarios.md); the report compares it with the held-out roads.
    #[arg(long)]
    robust: bool,
    /// Also optimise semi-active and active struts on the robust study's
    /// training roads with the same budget and seed (the passive O the
    /// tyre-contact reference), and compare the three O's on the held-out
    /// roads and in the exposure map (docs/control.md Section 7). Implies
    /// --robust; with --quick the training roads are 1-2.
    #[arg(long)]
    control: bool,
    #[command(flatten)]
    holdout: HoldoutArgs,
    /// Objective 1: `unweighted` RMS at the cabin CG (the paper's),
    /// `weighted` (ISO 2631-1 Wk a_w at the seat point of the floor), `a_v`
    /// (the ISO 2631-1 three-axis vector sum there) or `seat-aw` (Wk a_w at
    /// the pan of the truck's suspended seat).
    #[arg(long, value_enum)]
    cabin_objective: Option<CabinChoice>,
    /// Search at this RK4 step (ms, from 1 to 2.5; default 1, the
    /// scenarios' own step); the final population is confirmed at the
    /// scenarios' step, which every reported number comes from (as
    /// `optimize --screen-step-ms`).
    #[arg(long, value_name = "MS", value_parser = crate::options::screen_step_ms)]
    screen_step_ms: Option<f64>,
    /// Also write PNG copies of the figures.
    #[arg(long)]
    png: bool,
    /// Continue an interrupted study in --out DIR from its optimiser
    /// checkpoint (truck, scenario, budget and seeds come from it; options
    /// given beside it must agree with it).
    #[arg(long)]
    resume: bool,
    /// Replace whatever the output directory holds (by default a directory
    /// that holds files is refused).
    #[arg(long, conflicts_with = "resume")]
    force: bool,
    /// Start even when the estimated work passes the documented limit
    /// (docs/reliability.md, "Budgets").
    #[arg(long)]
    yes: bool,
    /// No progress bar and no closing message.
    #[arg(long)]
    quiet: bool,
    /// Stop as if interrupted at this stage (for testing resume).
    #[arg(long, hide = true, value_enum)]
    stop_at: Option<StopAt>,
}

/// A bar over the stages: validation, each generation, R and O, the
/// exposure map, the road and speed limits, report; a line per stage on
/// standard error where the bar is not drawn (not a terminal); and the
/// stage at which to stop as if interrupted (for testing resume).
struct Bar {
    bar: ProgressBar,
    stop_at: Option<StopAt>,
    /// Print `study stage: LABEL` lines (standard error is not a terminal).
    lines: bool,
    /// The stage entered last.
    last: Option<Stage>,
}

/// Where `--stop-at` stops a study as an interrupt there would: a stop is
/// asked for as the stage starts (`holdout`: as the last generation ends,
/// so the held-out validation is under way).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum StopAt {
    /// The paper's validation (before the first checkpoint).
    Validation,
    /// The optimisation's first generation.
    Optimisation,
    /// The semi-active optimisation's first generation (`--control`).
    SemiActive,
    /// The active optimisation's first generation (`--control`).
    Active,
    /// After the last generation, in the held-out validation.
    Holdout,
    /// The R and O runs.
    Designs,
    /// The exposure map.
    Exposure,
    /// The road and speed limits of a shift (`advise`).
    Advise,
    /// The controlled comparison (`--control`).
    Comparison,
    /// The figures and report.
    Report,
}

impl StopAt {
    /// The study stage this stop is asked for at, if it is asked for at a
    /// stage's start.
    fn stage(self) -> Option<Stage> {
        match self {
            StopAt::Validation => Some(Stage::Validation),
            StopAt::Optimisation => Some(Stage::Optimisation),
            StopAt::SemiActive => Some(Stage::SemiActiveOptimisation),
            StopAt::Active => Some(Stage::ActiveOptimisation),
            StopAt::Holdout => None,
            StopAt::Designs => Some(Stage::Designs),
            StopAt::Exposure => Some(Stage::Exposure),
            StopAt::Advise => Some(Stage::Advise),
            StopAt::Comparison => Some(Stage::Comparison),
            StopAt::Report => Some(Stage::Report),
        }
    }
}

impl StudyObserver for Bar {
    fn stage(&mut self, stage: Stage) {
        self.last = Some(stage);
        if self.lines {
            errln!("study stage: {}", stage.label());
        }
        if self.stop_at.and_then(StopAt::stage) == Some(stage) {
            // Exactly as a Ctrl-C as the stage starts (an optimisation's
            // first generation is finished and checkpointed).
            crate::common::request_interrupt();
        }
        // The stage before is done (the generations count themselves).
        if matches!(
            stage,
            Stage::Optimisation
                | Stage::Exposure
                | Stage::Advise
                | Stage::Comparison
                | Stage::Report
        ) {
            self.bar.inc(1);
        }
        self.bar.set_message(stage.label());
    }

    fn generation(&mut self, row: &HistoryRow, gens: usize) -> Flow {
        if row.generation >= gens && self.stop_at == Some(StopAt::Holdout) {
            haulride::stop::request();
        }
        if self.lines {
            errln!(
                "study generation: {}/{gens}, {} designs",
                row.generation,
                row.evaluations
            );
        }
        self.bar.inc(1);
        self.bar.set_message(format!(
            "optimisation: generation {}/{gens}, {} designs, {:.0} % feasible, front {}",
            row.generation,
            row.evaluations,
            row.feasible_fraction * 100.0,
            row.front_size
        ));
        if crate::common::interrupted() {
            Flow::Stop
        } else {
            Flow::Continue
        }
    }
}

/// The options given beside `study --resume` must agree with the
/// checkpoint of `DIR/optimize`.
/// Refuses a `--resume` whose options contradict the settings the study
/// was started with (a study stopped before its first checkpoint).
fn check_start_options(a: &Args, start: &haulride::paper::pipeline::StudyStart) -> Result<()> {
    use crate::resume::{same, same_truck};
    let file = a.out.join(haulride::paper::data::files::START);
    let dir = file.parent().unwrap_or(&a.out).to_path_buf();
    if a.quick && !start.quick {
        same(
            &dir,
            "--quick",
            Some("the quick budget".to_string()),
            format!("population {} x {} generations", start.pop, start.gens),
        )?;
    }
    let b = &a.budget;
    same(&dir, "--pop", b.pop, start.pop)?;
    same(&dir, "--gens", b.gens, start.gens)?;
    same(&dir, "--seed", b.seed, start.seed)?;
    same(
        &dir,
        "--algorithm",
        b.algorithm.as_deref(),
        start.algorithm.as_str(),
    )?;
    same_truck(&dir, &a.truck, Some(&start.truck_toml))?;
    same(&dir, "--road-seed", a.road_seed, start.road_seed)?;
    same(
        &dir,
        "--cabin-objective",
        a.cabin_objective.map(|c| CabinObjective::from(c).name()),
        start.cabin_objective.name(),
    )?;
    same(
        &dir,
        "--screen-step-ms",
        a.screen_step_ms,
        start
            .screen_step_ms
            .unwrap_or(haulride::tuning::MIN_SCREEN_STEP_MS),
    )?;
    if a.control && !start.control {
        same(
            &dir,
            "--control",
            Some("the controlled study".to_string()),
            "a study without --control".to_string(),
        )?;
    }
    if a.robust && start.robust.is_none() {
        same(
            &dir,
            "--robust",
            Some("the robust study".to_string()),
            "the single road, not robust".to_string(),
        )?;
    }
    Ok(())
}

fn check_resume_options(a: &Args, cp: &Checkpoint) -> Result<()> {
    use crate::resume::{same, same_truck};
    let dir = a.out.join("optimize");
    if a.quick {
        let (p, g) = (cp.settings.pop, cp.settings.gens);
        same(
            &dir,
            "--quick",
            Some("population 24 x 4 generations".to_string()),
            format!("population {p} x {g} generations"),
        )?;
    }
    let b = &a.budget;
    same(&dir, "--pop", b.pop, cp.settings.pop)?;
    same(&dir, "--gens", b.gens, cp.settings.gens)?;
    same(&dir, "--seed", b.seed, cp.settings.seed)?;
    same(
        &dir,
        "--algorithm",
        b.algorithm.as_deref(),
        cp.algorithm.as_str(),
    )?;
    let file = dir.join("checkpoint.json").display().to_string();
    let ctx = StudyContext::from_value(&cp.context, &file)?;
    same_truck(&dir, &a.truck, Some(&ctx.truck_toml))?;
    same(&dir, "--road-seed", a.road_seed, ctx.scenario.road_seed)?;
    same(
        &dir,
        "--cabin-objective",
        a.cabin_objective.map(|c| CabinObjective::from(c).name()),
        ctx.scenario.cabin_objective.name(),
    )?;
    same(
        &dir,
        "--screen-step-ms",
        a.screen_step_ms,
        ctx.screen_step_ms
            .unwrap_or(haulride::tuning::MIN_SCREEN_STEP_MS),
    )?;
    if a.control {
        let started = haulride::paper::pipeline::StudyStart::read(&a.out)?;
        if !started.is_some_and(|s| s.control) {
            same(
                &dir,
                "--control",
                Some("the controlled study".to_string()),
                "a study without --control".to_string(),
            )?;
        }
    }
    if a.robust && !a.control {
        let stored_robust = ctx.robust.as_ref().map(|r| &r.set);
        let wanted = haulride::paper::pipeline::robust_study_spec();
        same(
            &dir,
            "--robust",
            Some(wanted.set.describe()),
            stored_robust.map_or_else(|| "the single road, not robust".into(), |s| s.describe()),
        )?;
    }
    if let Some(given) = a.holdout.seeds()? {
        if ctx.holdout_seeds.as_ref() != Some(&given) {
            same(
                &dir,
                "--holdout-seeds",
                Some(given.text()),
                ctx.holdout_seeds
                    .as_ref()
                    .map_or_else(|| "the default seeds".into(), |s| s.text()),
            )?;
        }
    }
    Ok(())
}

/// The combinations `--control` refuses: a cabin objective other than the
/// unweighted r.m.s. (the controlled struts are tuned on that one) and a
/// single-road `--road-seed` (the controlled study trains on roads 1-8).
fn check_control_options(a: &Args) -> Result<()> {
    if let Some(c) = a.cabin_objective {
        let c = CabinObjective::from(c);
        if c != CabinObjective::Unweighted {
            return Err(crate::error::CliError::usage(
                "--cabin-objective",
                c.name(),
                "applies to a study without --control only: the controlled struts are tuned on                  the unweighted cabin r.m.s. (leave --cabin-objective out)",
            ));
        }
    }
    if let Some(seed) = a.road_seed {
        return Err(crate::error::CliError::usage(
            "--road-seed",
            seed,
            "applies to the single-road study only: --control trains on the robust study's              roads (1-8, or 1-2 with --quick)",
        ));
    }
    Ok(())
}

pub fn run(a: Args) -> Result<()> {
    crate::common::set_threads(a.threads)?;
    a.budget.check()?;
    if a.control {
        check_control_options(&a)?;
    }
    a.holdout.check_budget(a.yes, a.quiet)?;
    // The folder is claimed (locked, checked writable, emptied or kept)
    // before anything is computed; Ctrl-C and SIGTERM are handled from here
    // on, the validation and the initial population included.
    let lock = crate::common::claim_output(
        &a.out,
        crate::common::OutputMode {
            resume: a.resume,
            force: a.force,
            resumable: true,
        },
        &a.truck.inputs(),
    )?;
    crate::common::install_interrupt_handler("generation");
    let truck = a.truck.read()?;
    let mut settings = StudySettings::new(truck, &a.truck.label(), &a.out, a.quick);
    let defaults = (settings.pop, settings.gens);
    let campaign = a.budget.settings(defaults)?;
    settings.pop = campaign.pop;
    settings.gens = campaign.gens;
    settings.seed = campaign.seed;
    settings.algorithm = campaign.algorithm.name().to_string();
    settings.road_seed = a.road_seed.unwrap_or(1);
    settings.png = a.png;
    settings.cabin_objective = a.cabin_objective.unwrap_or(CabinChoice::Unweighted).into();
    crate::common::check_seat_objective(
        &settings.truck,
        &a.truck.label(),
        settings.cabin_objective,
    )?;
    if a.robust {
        settings.robust = Some(haulride::paper::pipeline::robust_study_spec());
    }
    if a.control {
        let spec = haulride::paper::pipeline::control_study_spec(a.quick);
        if !a.resume {
            let training_runs = spec.set.scenarios().len() * 2;
            let holdout = a
                .holdout
                .seeds()?
                .map_or(haulride::tuning::DEFAULT_HOLDOUT_COUNT, |s| {
                    s.to_vec().len()
                });
            crate::budget::check(
                &haulride::budget::control_study(
                    settings.pop,
                    settings.gens,
                    training_runs,
                    holdout,
                ),
                "--control",
                "on",
                a.yes,
                a.quiet,
            )?;
        }
        settings.robust = Some(spec);
        settings.control = true;
    }
    settings.holdout_seeds = a.holdout.seeds()?;
    settings.holdout_front = a.holdout.holdout_front;
    settings.screen_step_ms = a.screen_step_ms;
    settings.resume = a.resume;
    let mut done_gens = 0;
    let checkpoint_file = a.out.join("optimize").join("checkpoint.json");
    let start = if a.resume && !checkpoint_file.exists() {
        haulride::paper::pipeline::StudyStart::read(&a.out)?
    } else {
        None
    };
    if let Some(start) = &start {
        // Stopped before its first checkpoint: the study starts again from
        // the settings it was started with.
        check_start_options(&a, start)?;
        settings.pop = start.pop;
        settings.gens = start.gens;
        if !a.quiet {
            errln!(
                "the study in {} stopped before its first checkpoint: starting it again with \
                 the settings it was started with ({})",
                a.out.display(),
                a.out.join(haulride::paper::data::files::START).display()
            );
        }
    } else if a.resume {
        if !checkpoint_file.exists() {
            return Err(crate::error::CliError::usage(
                "--resume",
                a.out.display(),
                format!(
                    "{} does not exist and the folder holds no study's start: there is \
                     nothing to continue; start a study with `haulride study --out {}`",
                    checkpoint_file.display(),
                    a.out.display()
                ),
            ));
        }
        // Size the progress bar by the checkpoint's budget.
        let cp = Checkpoint::read(&checkpoint_file)?;
        check_resume_options(&a, &cp)?;
        settings.pop = cp.settings.pop;
        settings.gens = cp.settings.gens;
        done_gens = cp.history.len();
        if !a.quiet {
            errln!(
                "resuming the study in {} at generation {} of {}",
                a.out.display(),
                cp.history.len(),
                cp.settings.gens
            );
        }
    } else if !a.quiet {
        errln!(
            "haulride study: {}; {}; {} population {} x {} generations{}{} -> {}",
            settings.truck.name,
            settings.truck_source,
            if settings.algorithm == "nsga3" {
                "NSGA-III"
            } else {
                "NSGA-II"
            },
            settings.pop,
            settings.gens,
            if a.quick { " (quick)" } else { "" },
            match &settings.robust {
                Some(r) => format!(
                    "; robust: {}, {}, stroke margin {} mm",
                    r.set.describe(),
                    r.aggregate.label(),
                    r.stroke_margin_mm
                ),
                None => String::new(),
            },
            a.out.display()
        );
    }
    // Validation, the generations, R and O, the exposure map, the road and
    // speed limits, the report.
    let controlled = settings.control
        || (a.resume
            && haulride::paper::pipeline::StudyStart::read(&a.out)?.is_some_and(|s| s.control));
    let bar = if controlled {
        ProgressBar::new(3 * settings.gens as u64 + 6)
    } else {
        ProgressBar::new(settings.gens as u64 + 5)
    };
    if a.quiet {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar.set_style(
        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:30} {msg}  (ETA {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(250));
    // The optimiser reports the checkpoint's last generation once more.
    bar.set_position(done_gens.saturating_sub(1) as u64);
    let mut observer = Bar {
        bar,
        stop_at: a.stop_at,
        lines: !a.quiet && !std::io::stderr().is_terminal(),
        last: None,
    };
    let outcome = match run_study(&settings, &mut observer) {
        Ok(outcome) => outcome,
        Err(e @ haulride::error::Error::Interrupted(_)) if !checkpoint_file.exists() => {
            observer.bar.abandon();
            return Err(crate::error::CliError::hinted(
                e,
                format!(
                    "no generation was checkpointed yet; `haulride study --resume --out {}` \
                     starts the study again with the settings it was started with",
                    a.out.display()
                ),
            ));
        }
        Err(e) => {
            observer.bar.abandon();
            return Err(e.into());
        }
    };
    let Some(outcome) = outcome else {
        observer.bar.abandon();
        let (what, folder) = match observer.last {
            Some(Stage::SemiActiveOptimisation) => (
                "the semi-active optimisation",
                haulride::paper::data::files::SEMI_ACTIVE_DIR,
            ),
            Some(Stage::ActiveOptimisation) => (
                "the active optimisation",
                haulride::paper::data::files::ACTIVE_DIR,
            ),
            _ => (
                "the optimisation",
                haulride::paper::data::files::OPTIMIZE_DIR,
            ),
        };
        errln!(
            "stopped during {what}; the checkpoint is in {}/{folder}; continue with\n  haulride study --resume --out {}",
            a.out.display(),
            a.out.display()
        );
        drop(lock);
        std::process::exit(130);
    };
    observer.bar.finish_and_clear();
    if !a.quiet {
        let m = &outcome.data.meta;
        outln!(
            "study done in {:.1} s: {} designs evaluated, front of {}",
            m.wall.total_s,
            outcome.data.run.evaluations,
            outcome.data.pareto.len()
        );
        outln!("report: {}", outcome.files.report.display());
    }
    Ok(())
}
