//! `haulride optimize`: NSGA-II over the eight strut parameters (the paper's
//! study) or over a standard test problem, with progress, per-generation
//! checkpoints, Ctrl-C handling and `--resume`.

use crate::common::{claim_output, print_json, BudgetArgs, OutputMode, TruckArgs};
use crate::error::{CliError, Result};
use crate::scenarios::{training_spec, HoldoutArgs, ScenarioArgs, SpecArgs};
use haulride::input::design::Design;
use haulride::input::truck::TruckSpec;
use haulride::tuning::controlled::MAX_POWER_LIMIT_KW;
use haulride::tuning::{
    CabinObjective, ControlKind, ControlTuning, SeatTuning, StudyContext, TuningStudy,
    DEFAULT_MAX_POWER_KW, FAILED_OBJECTIVE, SUSPENSION_PROBLEM,
};
use haulride_optim::runner::{
    drive, Campaign, CampaignFiles, Checkpoint, Columns, Ending, Flow, HypervolumeFn, RunSummary,
};
use haulride_optim::{
    by_name, hypervolume, igd, PopulationState, Problem, TestProblem, TEST_PROBLEM_NAMES,
};
use std::path::{Path, PathBuf};

/// Default population of the suspension problem (the paper's).
pub(super) const SUSPENSION_POPULATION: usize = 400;
/// Default generations of the suspension problem, the initial population
/// counted (the paper's).
pub(super) const SUSPENSION_GENERATIONS: usize = 30;

/// Options of `optimize`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// What to optimise: `suspension` (the paper's study) or a test problem
    /// (zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1, dtlz2, bnh, tnk, osy).
    /// (default suspension).
    #[arg(long)]
    problem: Option<String>,
    #[command(flatten)]
    truck: TruckArgs,
    #[command(flatten)]
    budget: BudgetArgs,
    #[command(flatten)]
    surrogate: crate::surrogate::SurrogateArgs,
    #[command(flatten)]
    scenarios: ScenarioArgs,
    #[command(flatten)]
    spec: SpecArgs,
    /// Run every design on every scenario even once it is infeasible (no
    /// racing; slower, same results for the feasible designs).
    #[arg(long)]
    no_racing: bool,
    #[command(flatten)]
    holdout: HoldoutArgs,
    /// Tune controlled struts, the controller's parameters with the eight
    /// strut values: `semi-active` or `active` (docs/control.md Section 7);
    /// default `passive`, the eight strut values alone.
    #[arg(long, value_name = "KIND")]
    control: Option<String>,
    /// Limit of the active truck's mean pump power over the training roads
    /// (kW, above 0; default 30, none with --power-objective).
    #[arg(long, value_name = "KW")]
    max_power_kw: Option<f64>,
    /// The active truck's mean pump power as a fourth objective.
    #[arg(long)]
    power_objective: bool,
    /// The `keypoints.json` of a passive run whose point O sets the
    /// tyre-contact constraint (no more lift-off on a training road than
    /// it); default: the truck's own struts.
    #[arg(long, value_name = "FILE")]
    passive_keypoints: Option<PathBuf>,
    /// Tune the driver's seat with the struts: its natural frequency and
    /// damping ratio join the eight strut values, objective 1 is the seat
    /// pan's a_w (`--cabin-objective seat-aw`, the default with it), and a
    /// design is feasible only if the seat goes no deeper into its end-stop
    /// bumpers than `--seat-stop-mm` on every training run, by default
    /// their length: it may compress them, not bottom through them
    /// (docs/wbv.md, "Tuning the seat"). The truck needs a `[seat]` section
    /// (the preset has one).
    #[arg(long)]
    seat: bool,
    /// With --seat: how far the seat may go into its end-stop bumpers (mm,
    /// from 0, off them, to the bumper length, the default: it may
    /// compress them but not bottom through them).
    #[arg(long, value_name = "MM")]
    seat_stop_mm: Option<f64>,
    /// Search at this RK4 step (ms, from 1 to 2.5; default 1, the
    /// scenarios' own step): the final population is run again at the
    /// scenarios' step and every reported number comes from those runs
    /// (docs/optimiser.md, "Screening at a coarser step").
    #[arg(long, value_name = "MS", value_parser = crate::options::screen_step_ms)]
    screen_step_ms: Option<f64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Output directory (default out/optimize).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Continue an interrupted run from DIR/checkpoint.json (writes to DIR).
    /// Options given beside it must agree with the checkpoint.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
    /// Replace whatever the output directory holds (by default a directory
    /// that holds files is refused).
    #[arg(long, conflicts_with = "resume")]
    force: bool,
    /// Start even when the estimated work passes the documented limit
    /// (docs/reliability.md, "Budgets").
    #[arg(long)]
    yes: bool,
    /// No progress bar and no summary table.
    #[arg(long)]
    quiet: bool,
    /// Print the final summary as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Stop as if interrupted after this generation (for testing resume).
    #[arg(long, hide = true)]
    stop_after_gen: Option<usize>,
}

impl Args {
    /// The first of the control options given, with its value.
    fn control_option(&self) -> Option<(&'static str, String)> {
        self.control
            .as_ref()
            .map(|c| ("--control", c.clone()))
            .or(self.max_power_kw.map(|p| ("--max-power-kw", p.to_string())))
            .or(self
                .power_objective
                .then(|| ("--power-objective", "on".to_string())))
            .or(self
                .passive_keypoints
                .as_ref()
                .map(|p| ("--passive-keypoints", p.display().to_string())))
    }

    /// The first option of the training set or the held-out roads given,
    /// with its value as given.
    fn first_scenario_option(&self) -> Option<(&'static str, String)> {
        self.scenarios
            .first_given()
            .or(self.spec.first_given())
            .or(self.no_racing.then(|| ("--no-racing", "on".to_string())))
            .or(self
                .holdout
                .holdout_seeds
                .as_ref()
                .map(|s| ("--holdout-seeds", s.clone())))
    }
}

/// The problem being optimised.
enum Target {
    Suspension(Box<TuningStudy>),
    Test(Box<dyn TestProblem>),
}

impl Target {
    fn build(name: &str, a: &Args) -> Result<Target> {
        if name == SUSPENSION_PROBLEM {
            let t = a.truck.read()?;
            if a.seat && t.seat.is_none() {
                return Err(haulride::error::Error::invalid(
                    a.truck.label(),
                    "[seat]",
                    "missing",
                    "--seat tunes the truck's suspended seat: the truck file needs a [seat] \
                     section (the preset's is in docs/wbv.md)",
                )
                .into());
            }
            let scenarios = seat_scenarios(a)?;
            crate::common::check_seat_objective(&t, &a.truck.label(), scenarios.cabin())?;
            let mut study = TuningStudy::with_scenarios(
                &t,
                &scenarios.base(),
                training_spec(&scenarios, &a.spec, a.no_racing)?,
                a.holdout.seeds()?,
            )?;
            if let Some(n) = a.holdout.holdout_front {
                study = study.with_holdout_front(n)?;
            }
            if let Some(tuning) = control_tuning(a, &t)? {
                study = study.with_control(tuning)?;
            }
            if a.seat {
                study = study.with_seat(SeatTuning {
                    stop_allowance_mm: a.seat_stop_mm,
                })?;
            }
            if let Some(ms) = a.screen_step_ms {
                study = study.with_screening(ms)?;
            }
            return Ok(Target::Suspension(Box::new(study)));
        }
        if let Some((flag, value)) = a
            .control_option()
            .or(a
                .screen_step_ms
                .map(|v| ("--screen-step-ms", v.to_string())))
            .or(a.seat.then(|| ("--seat", "on".to_string())))
            .or(a.seat_stop_mm.map(|v| ("--seat-stop-mm", v.to_string())))
        {
            return Err(CliError::usage(
                flag,
                value,
                format!("applies to the suspension problem only, not to the test problem {name}"),
            ));
        }
        by_name(name).map(Target::Test).ok_or_else(|| {
            CliError::usage(
                "--problem",
                name,
                format!(
                    "must be {SUSPENSION_PROBLEM} or one of {}",
                    TEST_PROBLEM_NAMES.join(", ")
                ),
            )
        })
    }

    fn from_checkpoint(cp: &Checkpoint) -> Result<Target> {
        if cp.problem == SUSPENSION_PROBLEM {
            Ok(Target::Suspension(Box::new(TuningStudy::from_checkpoint(
                cp,
                "checkpoint.json",
            )?)))
        } else {
            by_name(&cp.problem).map(Target::Test).ok_or_else(|| {
                CliError::from(haulride_optim::runner::RunError::Checkpoint {
                    file: "checkpoint.json".into(),
                    message: format!("unknown problem `{}`", cp.problem),
                })
            })
        }
    }

    fn name(&self) -> String {
        match self {
            Target::Suspension(_) => SUSPENSION_PROBLEM.into(),
            Target::Test(p) => p.name().into(),
        }
    }

    fn problem(&self) -> &dyn Problem {
        match self {
            Target::Suspension(s) => s.optimisation_problem(),
            Target::Test(p) => &**p,
        }
    }

    fn columns(&self) -> Columns {
        match self {
            Target::Suspension(s) => s.columns(),
            Target::Test(p) => Columns::generic(p.n_var(), p.n_obj()),
        }
    }

    fn hypervolume_fn(&self) -> HypervolumeFn {
        match self {
            Target::Suspension(s) => s.hypervolume_fn(),
            Target::Test(p) => {
                let r = p.hv_reference();
                Box::new(move |pts: &[Vec<f64>]| hypervolume(pts, &r).unwrap_or(0.0))
            }
        }
    }

    fn context(&self) -> serde_json::Value {
        match self {
            Target::Suspension(s) => s.context(),
            Target::Test(_) => serde_json::Value::Null,
        }
    }

    fn defaults(&self) -> (usize, usize) {
        match self {
            Target::Suspension(_) => (SUSPENSION_POPULATION, SUSPENSION_GENERATIONS),
            Target::Test(_) => (100, 250),
        }
    }

    fn files(&self, dir: &Path) -> CampaignFiles {
        match self {
            Target::Suspension(s) => s.campaign_files(dir),
            Target::Test(_) => CampaignFiles {
                dir: dir.to_path_buf(),
                problem: self.name(),
                context: self.context(),
                columns: self.columns(),
                failed_objective: FAILED_OBJECTIVE,
            },
        }
    }
}

/// Point O of a passive run's `keypoints.json`.
fn passive_o(path: &Path) -> Result<Design> {
    Ok(haulride::tuning::controlled::passive_point_o(path)?)
}

/// The scenario options with `--seat`'s objective: the seat pan's a_w
/// unless `--cabin-objective` names it already; another objective beside
/// `--seat` is refused.
fn seat_scenarios(a: &Args) -> Result<crate::scenarios::ScenarioArgs> {
    let mut scenarios = a.scenarios.clone();
    if let (false, Some(mm)) = (a.seat, a.seat_stop_mm) {
        return Err(CliError::usage(
            "--seat-stop-mm",
            mm,
            "applies to a seated run only: give --seat",
        ));
    }
    if let (true, Some(kind)) = (a.seat, &a.control) {
        if kind != "passive" {
            return Err(CliError::usage(
                "--seat",
                "on",
                format!("the seat is tuned with passive struts (leave --control {kind} out)"),
            ));
        }
    }
    if a.seat {
        match scenarios.cabin_objective {
            // A scenario file owns the objective; without one, --seat asks
            // for the pan's.
            None if scenarios.scenarios.is_some() => {}
            None => scenarios.cabin_objective = Some(crate::options::CabinChoice::SeatAw),
            Some(c) if CabinObjective::from(c) != CabinObjective::SeatAw => {
                return Err(CliError::usage(
                    "--cabin-objective",
                    CabinObjective::from(c).name(),
                    "--seat tunes the seat on the seat pan's a_w: give seat-aw or leave the option out",
                ))
            }
            Some(_) => {}
        }
    }
    Ok(scenarios)
}

/// The controlled study the options ask for; `None` for the passive one.
fn control_tuning(a: &Args, truck: &TruckSpec) -> Result<Option<ControlTuning>> {
    let kind = match &a.control {
        Some(word) => ControlKind::parse(word, "command line", "--control").map_err(|_| {
            CliError::usage("--control", word, "must be passive, semi-active or active")
        })?,
        None => None,
    };
    let Some(kind) = kind else {
        if let Some((flag, value)) = a.control_option().filter(|(f, _)| *f != "--control") {
            return Err(CliError::usage(
                flag,
                value,
                "applies to controlled struts only: give --control semi-active or --control active",
            ));
        }
        return Ok(None);
    };
    if kind != ControlKind::Active {
        if let Some(p) = a.max_power_kw {
            return Err(CliError::usage(
                "--max-power-kw",
                p,
                "applies to --control active only (semi-active struts have no pump)",
            ));
        }
        if a.power_objective {
            return Err(CliError::usage(
                "--power-objective",
                "on",
                "applies to --control active only (semi-active struts have no pump)",
            ));
        }
    }
    if let Some(p) = a.max_power_kw {
        if !(p.is_finite() && p > 0.0 && p <= MAX_POWER_LIMIT_KW) {
            return Err(CliError::usage(
                "--max-power-kw",
                p,
                format!("must be above 0 and at most {MAX_POWER_LIMIT_KW} kW"),
            ));
        }
    }
    let max_power_kw = match kind {
        ControlKind::SemiActive => None,
        ControlKind::Active if a.power_objective => a.max_power_kw,
        ControlKind::Active => Some(a.max_power_kw.unwrap_or(DEFAULT_MAX_POWER_KW)),
    };
    let (liftoff_reference, liftoff_reference_source) = match &a.passive_keypoints {
        Some(p) => (passive_o(p)?, format!("point O of {}", p.display())),
        None => (
            Design::of_truck(truck),
            "R, the truck's own struts".to_string(),
        ),
    };
    Ok(Some(ControlTuning {
        kind,
        max_power_kw,
        power_objective: a.power_objective,
        liftoff_reference,
        liftoff_reference_source,
    }))
}

/// The control options given beside `--resume DIR` must agree with the
/// checkpoint's controlled study (`stored`; `None`: a passive run).
fn check_resume_control(a: &Args, dir: &Path, stored: Option<&ControlTuning>) -> Result<()> {
    let stored_kind = stored.map_or("passive", |c| c.kind.name());
    if let Some(given) = &a.control {
        if given != stored_kind {
            return Err(CliError::usage(
                "--control",
                given,
                format!(
                    "it contradicts the checkpoint in {}, whose run has --control {stored_kind}; \
                     leave the option out to continue the stored run, or start a new run with --force",
                    dir.display()
                ),
            ));
        }
    }
    let contradiction = |flag: &'static str, given: String, has: String| {
        Err(CliError::usage(
            flag,
            given,
            format!(
                "it contradicts the checkpoint in {}, whose run has {has}; \
                 leave the option out to continue the stored run, or start a new run with --force",
                dir.display()
            ),
        ))
    };
    if let Some(p) = a.max_power_kw {
        if stored.and_then(|c| c.max_power_kw) != Some(p) {
            let has = match stored.and_then(|c| c.max_power_kw) {
                Some(s) => format!("--max-power-kw {s}"),
                None => "no power limit".into(),
            };
            return contradiction("--max-power-kw", p.to_string(), has);
        }
    }
    if a.power_objective && !stored.is_some_and(|c| c.power_objective) {
        return contradiction(
            "--power-objective",
            "on".into(),
            "no power objective".into(),
        );
    }
    if let Some(p) = &a.passive_keypoints {
        let o = passive_o(p)?;
        if stored.map(|c| c.liftoff_reference) != Some(o) {
            let has = stored.map_or("no tyre-contact reference".into(), |c| {
                format!("the lift-off reference {}", c.liftoff_reference_source)
            });
            return contradiction("--passive-keypoints", p.display().to_string(), has);
        }
    }
    Ok(())
}

/// The options given beside `--resume DIR` must agree with its checkpoint.
fn check_resume_options(a: &Args, dir: &Path, cp: &Checkpoint) -> Result<()> {
    use crate::resume::{same, same_folder, same_truck};
    same(dir, "--problem", a.problem.as_deref(), cp.problem.as_str())?;
    a.surrogate.check_resume(dir, cp)?;
    same(
        dir,
        "--algorithm",
        a.surrogate.algorithm(a.budget.algorithm.as_deref()),
        cp.algorithm.as_str(),
    )?;
    same(dir, "--pop", a.budget.pop, cp.settings.pop)?;
    same(dir, "--gens", a.budget.gens, cp.settings.gens)?;
    same(dir, "--seed", a.budget.seed, cp.settings.seed)?;
    same_folder(dir, a.out.as_deref())?;
    let ctx: Option<StudyContext> = (cp.problem == SUSPENSION_PROBLEM)
        .then(|| serde_json::from_value(cp.context.clone()).ok())
        .flatten();
    same_truck(dir, &a.truck, ctx.as_ref().map(|c| c.truck_toml.as_str()))?;
    let Some(ctx) = ctx else {
        if let Some((flag, value)) = a.control_option() {
            return Err(CliError::usage(
                flag,
                value,
                format!(
                    "the run in {} optimises the test problem {}, which has no struts to control; \
                     leave the option out to continue it",
                    dir.display(),
                    cp.problem
                ),
            ));
        }
        let given = a
            .scenarios
            .road_seed
            .map(|s| ("--road-seed", s.to_string()))
            .or(a.scenarios.cabin_objective.map(|c| {
                (
                    "--cabin-objective",
                    CabinObjective::from(c).name().to_string(),
                )
            }))
            .or(a.first_scenario_option());
        return match given {
            Some((flag, value)) => Err(CliError::usage(
                flag,
                value,
                format!(
                    "the run in {} optimises the test problem {}, which has no road or cabin; \
                     leave the option out to continue it",
                    dir.display(),
                    cp.problem
                ),
            )),
            None => Ok(()),
        };
    };
    check_resume_control(a, dir, ctx.control.as_ref())?;
    if a.seat && ctx.seat.is_none() {
        return Err(CliError::usage(
            "--seat",
            "on",
            format!(
                "it contradicts the checkpoint in {}, whose run keeps the truck's own seat; \
                 leave the option out to continue the stored run, or start a new run with --force",
                dir.display()
            ),
        ));
    }
    if let Some(mm) = a.seat_stop_mm {
        // The stored run's allowance, resolved on its own truck's seat.
        let stored = match (ctx.seat, ctx.truck()?.seat) {
            (Some(t), Some(s)) => t.allowance_mm(&s),
            _ => {
                return Err(CliError::usage(
                    "--seat-stop-mm",
                    mm,
                    format!(
                        "the run in {} keeps the truck's own seat, with no seat-travel \
                         constraint; leave the option out to continue it",
                        dir.display()
                    ),
                ))
            }
        };
        same(dir, "--seat-stop-mm", Some(mm), stored)?;
    }
    same(
        dir,
        "--screen-step-ms",
        a.screen_step_ms,
        ctx.screen_step_ms
            .unwrap_or(haulride::tuning::MIN_SCREEN_STEP_MS),
    )?;
    same(
        dir,
        "--road-seed",
        a.scenarios.road_seed,
        ctx.scenario.road_seed,
    )?;
    same(
        dir,
        "--cabin-objective",
        a.scenarios
            .cabin_objective
            .map(|c| CabinObjective::from(c).name()),
        ctx.scenario.cabin_objective.name(),
    )?;
    if let Some((flag, value)) = a.first_scenario_option() {
        let stored = match &ctx.robust {
            Some(r) => format!(
                "{}, {}, stroke margin {} mm, racing {}",
                r.set.describe(),
                r.aggregate.label(),
                r.stroke_margin_mm,
                if r.racing { "on" } else { "off" }
            ),
            None => format!("the single road of seed {}", ctx.scenario.road_seed),
        };
        // Without --cabin-objective, the scenarios given are those of the
        // stored run's objective (a seated run's seat-aw included).
        let mut scenarios = a.scenarios.clone();
        if scenarios.cabin_objective.is_none() {
            scenarios.cabin_objective = Some(ctx.scenario.cabin_objective.into());
        }
        let training = training_spec(&scenarios, &a.spec, a.no_racing)?;
        let holdout = a.holdout.seeds()?;
        let holdout_differs = holdout.is_some() && holdout != ctx.holdout_seeds;
        let training_differs = flag != "--holdout-seeds" && training != ctx.robust;
        if training_differs || holdout_differs {
            let (flag, value, stored) = if training_differs {
                (flag, value, stored)
            } else {
                (
                    "--holdout-seeds",
                    a.holdout.holdout_seeds.clone().unwrap_or_default(),
                    match &ctx.holdout_seeds {
                        Some(h) => {
                            format!("held-out seeds {}", h.text())
                        }
                        None => "the default held-out seeds".into(),
                    },
                )
            };
            return Err(CliError::usage(
                flag,
                value,
                format!(
                    "the scenarios it gives contradict the checkpoint in {}, whose run has {stored}; \
                     leave the option out to continue the stored run, or start a new run with --force",
                    dir.display()
                ),
            ));
        }
    }
    Ok(())
}

pub fn run(a: Args) -> Result<()> {
    crate::common::set_threads(a.threads)?;
    let threads = rayon::current_num_threads();
    a.budget.check()?;
    a.holdout.check_budget(a.yes, a.quiet)?;
    // The folder is claimed (locked, checked writable, emptied or kept)
    // before anything is computed.
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/optimize"));
    let mut inputs = a.truck.inputs();
    inputs.extend(a.scenarios.inputs());
    let lock = claim_output(
        a.resume.as_ref().unwrap_or(&out),
        OutputMode {
            resume: a.resume.is_some(),
            force: a.force,
            resumable: true,
        },
        &inputs,
    )?;
    // Ctrl-C and SIGTERM stop the run at the next generation, the initial
    // population's included.
    crate::common::install_interrupt_handler("generation");
    let (target, dir, checkpoint) = match &a.resume {
        Some(dir) => {
            let cp = Checkpoint::read(&dir.join("checkpoint.json"))?;
            check_resume_options(&a, dir, &cp)?;
            (Target::from_checkpoint(&cp)?, dir.clone(), Some(cp))
        }
        None => (
            Target::build(a.problem.as_deref().unwrap_or(SUSPENSION_PROBLEM), &a)?,
            out,
            None,
        ),
    };
    let problem = target.problem();
    let mut campaign = match checkpoint {
        Some(cp) => {
            if !a.quiet {
                errln!(
                    "resuming {} in {} at generation {} of {} (seed {})",
                    cp.problem,
                    dir.display(),
                    cp.history.len(),
                    cp.settings.gens,
                    cp.settings.seed
                );
            }
            Campaign::resume(problem, cp, target.hypervolume_fn())?
        }
        None => {
            let settings = a.surrogate.apply(a.budget.settings(target.defaults())?)?;
            if !a.quiet {
                errln!(
                    "optimising {} with {}: population {}, {} generations, seed {}, {} threads -> {}",
                    target.name(),
                    settings.algorithm.name(),
                    settings.pop,
                    settings.gens,
                    settings.seed,
                    threads,
                    dir.display()
                );
                if let Target::Suspension(study) = &target {
                    crate::scenarios::print_training(study);
                }
            }
            Campaign::start(problem, settings, target.hypervolume_fn())?
        }
    };
    let gens = campaign.settings.gens;
    let files = target.files(&dir);
    let bar = crate::progress::bar(gens as u64, a.quiet);
    let stop_after = a.stop_after_gen;
    let mut observer = |h: &haulride_optim::runner::HistoryRow, _gens: usize| {
        bar.set_position(h.generation as u64);
        bar.set_message(format!(
            "{} evals, {:.0} % feasible, front {}",
            h.evaluations,
            h.feasible_fraction * 100.0,
            h.front_size
        ));
        let stop_here = stop_after.is_some_and(|g| h.generation >= g);
        if crate::common::interrupted() || stop_here {
            Flow::Stop
        } else {
            Flow::Continue
        }
    };
    if drive(&mut campaign, &files, &mut observer)? == Ending::Stopped {
        bar.abandon();
        errln!(
            "stopped after generation {} of {}; the results so far are in {}; continue with\n  haulride optimize --resume {}",
            campaign.generation(),
            gens,
            dir.display(),
            dir.display()
        );
        drop(lock);
        std::process::exit(130);
    }
    bar.finish_and_clear();
    let mut front = campaign.front();
    let mut finish = RunSummary::of(&campaign, &files, threads);
    let mut screening = None;
    if let Target::Suspension(study) = &target {
        if let Some(s) = study.screening() {
            if !a.quiet {
                errln!(
                    "confirming the final population of {} designs at the scenarios' step ({} ms; searched at {} ms)",
                    campaign.state.population().len(),
                    study.scenario().dt_s * 1e3,
                    s.step_ms()
                );
            }
        }
        let (confirmed, report) = study.final_front(
            &dir,
            campaign.state.population(),
            front,
            campaign.generation(),
        )?;
        front = confirmed;
        if report.is_some() {
            finish.front_size = front.len();
            finish.hypervolume_normalised = study.hypervolume_fn()(&front.objectives());
        }
        screening = report;
    }
    let mut table = String::new();
    let mut written = "pareto.csv, evaluations.csv, history.csv, run.json".to_string();
    if screening.is_some() {
        written.push_str(", confirmed.csv");
    }
    match &target {
        Target::Suspension(study) => {
            if let Some(k) = study.write_key_points(&dir, &front)? {
                table = k.markdown;
                finish.keypoints = Some(k.json);
                written.push_str(", keypoints.json, keypoints.md");
                if study.control().is_some() || study.seat().is_some() {
                    written.push_str(", O.json, A.json, B.json, C.json");
                }
            } else {
                // No key points of this run: none of an earlier one may stay.
                for stale in [
                    "keypoints.json",
                    "keypoints.md",
                    "O.json",
                    "A.json",
                    "B.json",
                    "C.json",
                ] {
                    let p = dir.join(stale);
                    if p.exists() {
                        std::fs::remove_file(&p).map_err(|e| haulride_io::FileError::new(&p, e))?;
                    }
                }
                table = "no feasible design was found, so there are no key points \
                         (keypoints.json not written); see evaluations.csv for the violations\n"
                    .into();
            }
        }
        Target::Test(p) => {
            let reference = p.true_front(1000);
            finish.igd = igd(&front.objectives(), &reference).ok();
        }
    }
    haulride::tuning::screening::write_run_json(
        &dir.join("run.json"),
        &finish,
        screening.as_ref(),
    )?;
    if a.json {
        return match &screening {
            None => print_json(&finish),
            Some(r) => {
                let mut v = serde_json::to_value(&finish).unwrap_or_default();
                v["screening"] = serde_json::to_value(r).unwrap_or_default();
                print_json(&v)
            }
        };
    }
    if !a.quiet {
        outln!(
            "{} ({}): {} evaluations in {:.1} s on {} threads (seed {}); front of {} designs, normalised hypervolume {:.4}{}",
            finish.problem,
            finish.algorithm,
            finish.evaluations,
            finish.wall_s,
            threads,
            finish.seed,
            finish.front_size,
            finish.hypervolume_normalised,
            finish.igd.map(|v| format!(", IGD {v:.5}")).unwrap_or_default()
        );
        if let Some(r) = &screening {
            outln!(
                "searched at {} ms, confirmed at the scenarios' step: {} of {} designs changed feasibility, {} left the front and {} joined it; largest relative change of the objectives {:.2e}, {:.2e}, {:.2e}",
                r.step_ms,
                r.became_infeasible + r.became_feasible,
                r.confirmed_designs,
                r.left_front,
                r.joined_front,
                r.max_relative_change[0],
                r.max_relative_change[1],
                r.max_relative_change[2]
            );
        }
        if !table.is_empty() {
            outln!();
            out!("{table}");
        }
        outln!("\nwrote {}: {written}", dir.display());
    }
    Ok(())
}
