//! Running the whole study: the stages in order (validation, optimisation,
//! the R-vs-O runs, the exposure map, the road and speed limits, the
//! report), with every result saved on the way (see [`super::data`]); the
//! stages' own simulations are in [`super::stages`].
//!
//! Every stage is entered through one function (`Stages::enter`), which
//! tells the observer and honours a stop asked for ([`crate::stop`]) since the stage
//! before began: a study stops at the next stage boundary at the latest
//! (the optimisation at the end of its generation, the held-out validation
//! and the exposure map between their runs), with the files of the stages
//! done kept and nothing of the stopped one written. A stage added to the
//! chain gets this by being entered the same way.

use super::control_stages::{run_comparison, ComparisonDesign, ComparisonInputs};
use super::data::{files, StageTimes, StudyData, StudyMeta};
use super::report::{build_report, ReportFiles};
use super::stages::{run_advise, run_designs, run_exposure, run_validation};
use crate::control::design::ControlDesign;
use crate::error::{Error, Result};
use crate::input::design::Design;
use crate::input::seeds::SeedList;
use crate::input::truck::TruckSpec;
use crate::tuning::controlled::DEFAULT_MAX_POWER_KW;
use crate::tuning::{
    Aggregate, CabinObjective, ControlKind, ControlTuning, ScenarioSet, ScenarioSpec, StudyContext,
    TuningScenario, TuningStudy,
};
use haulride_io::write_json;
use haulride_optim::runner::{
    drive, Campaign, CampaignSettings, Checkpoint, Ending, Flow, HistoryRow, RunSummary,
};
use haulride_optim::PopulationState;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The paper's optimiser budget: population 400, 30 generations.
pub const PAPER_BUDGET: (usize, usize) = (400, 30);
/// A first look in seconds: population 24, 4 generations (96 designs).
pub const QUICK_BUDGET: (usize, usize) = (24, 4);

/// What to study and where to put it.
#[derive(Clone, Debug)]
pub struct StudySettings {
    /// The truck (its struts are design R).
    pub truck: TruckSpec,
    /// Where the truck came from, for the report.
    pub truck_source: String,
    /// Output directory.
    pub out: PathBuf,
    /// Small optimiser budget ([`QUICK_BUDGET`]) instead of the paper's.
    pub quick: bool,
    /// Population size.
    pub pop: usize,
    /// Generations (the initial population counted).
    pub gens: usize,
    /// Optimiser seed.
    pub seed: u64,
    /// Optimiser (`nsga2`, the paper's, or `nsga3`).
    pub algorithm: String,
    /// Seed of the road shared by the validation and the optimisation.
    pub road_seed: u64,
    /// Also write PNG copies of the figures.
    pub png: bool,
    /// Continue the optimisation from `optimize/checkpoint.json` in `out`
    /// (truck, scenario, population, generations and seed then come from
    /// the checkpoint).
    pub resume: bool,
    /// The training scenario set of a robust study ([`robust_study_spec`]);
    /// `None`: the paper's single road.
    pub robust: Option<ScenarioSpec>,
    /// Seeds of the held-out roads; `None`: the default 20.
    pub holdout_seeds: Option<SeedList>,
    /// Front designs re-run on the held-out roads besides the key points;
    /// `None`: [`crate::tuning::DEFAULT_HOLDOUT_FRONT`].
    pub holdout_front: Option<usize>,
    /// What objective 1 measures (the paper's: [`CabinObjective::Unweighted`]),
    /// of the single road and of every scenario of a robust study.
    pub cabin_objective: CabinObjective,
    /// The RK4 step (ms) of the optimisation's search under screening
    /// ([`crate::tuning::screening`]); `None`: the scenarios' own step.
    pub screen_step_ms: Option<f64>,
    /// Also optimise semi-active and active struts on the training set and
    /// compare the three O's ([`control_study_spec`]; docs/control.md
    /// Section 7).
    pub control: bool,
}

/// The settings a study started with, as `optimize/start.json` keeps them
/// from before its first stage: a study stopped before its optimisation's
/// first checkpoint (in the validation or the initial population) resumes
/// by starting again from these, to the same files.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StudyStart {
    /// The truck file's text (TOML) as used.
    pub truck_toml: String,
    /// Where the truck came from, for the report.
    pub truck_source: String,
    /// [`StudySettings::quick`].
    pub quick: bool,
    /// [`StudySettings::pop`].
    pub pop: usize,
    /// [`StudySettings::gens`].
    pub gens: usize,
    /// [`StudySettings::seed`].
    pub seed: u64,
    /// [`StudySettings::algorithm`].
    pub algorithm: String,
    /// [`StudySettings::road_seed`].
    pub road_seed: u64,
    /// [`StudySettings::png`].
    pub png: bool,
    /// [`StudySettings::robust`].
    pub robust: Option<ScenarioSpec>,
    /// [`StudySettings::holdout_seeds`].
    pub holdout_seeds: Option<SeedList>,
    /// [`StudySettings::holdout_front`].
    pub holdout_front: Option<usize>,
    /// [`StudySettings::cabin_objective`].
    pub cabin_objective: CabinObjective,
    /// [`StudySettings::screen_step_ms`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub screen_step_ms: Option<f64>,
    /// [`StudySettings::control`].
    #[serde(default)]
    pub control: bool,
}

impl StudyStart {
    /// The start of `s`.
    pub fn of(s: &StudySettings) -> StudyStart {
        StudyStart {
            truck_toml: s.truck.to_toml_string(),
            truck_source: s.truck_source.clone(),
            quick: s.quick,
            pop: s.pop,
            gens: s.gens,
            seed: s.seed,
            algorithm: s.algorithm.clone(),
            road_seed: s.road_seed,
            png: s.png,
            robust: s.robust.clone(),
            holdout_seeds: s.holdout_seeds.clone(),
            holdout_front: s.holdout_front,
            cabin_objective: s.cabin_objective,
            screen_step_ms: s.screen_step_ms,
            control: s.control,
        }
    }

    /// Reads the start of the study in `dir`, if it wrote one.
    pub fn read(dir: &Path) -> Result<Option<StudyStart>> {
        let path = dir.join(files::START);
        if !path.exists() {
            return Ok(None);
        }
        super::saved::read_json(&path).map(Some)
    }

    /// The settings of a fresh start of this study into `out`.
    pub fn settings(&self, out: &Path) -> Result<StudySettings> {
        let truck = TruckSpec::from_toml_str(
            &self.truck_toml,
            &out.join(files::START).display().to_string(),
        )?;
        Ok(StudySettings {
            truck,
            truck_source: self.truck_source.clone(),
            out: out.to_path_buf(),
            quick: self.quick,
            pop: self.pop,
            gens: self.gens,
            seed: self.seed,
            algorithm: self.algorithm.clone(),
            road_seed: self.road_seed,
            png: self.png,
            resume: false,
            robust: self.robust.clone(),
            holdout_seeds: self.holdout_seeds.clone(),
            holdout_front: self.holdout_front,
            cabin_objective: self.cabin_objective,
            screen_step_ms: self.screen_step_ms,
            control: self.control,
        })
    }
}

/// Training roads of `study --robust`: seeds 1-8.
pub const ROBUST_STUDY_SEEDS: std::ops::RangeInclusive<u64> = 1..=8;

/// The default scenario set of `haulride study --robust`: the paper's two
/// runs (empty 30 km/h, loaded 20 km/h, 50 s each, standard manoeuvres) on
/// the paper's road level with seeds 1-8, objectives averaged, the stroke
/// band held on every road with the default margin of several scenarios
/// ([`crate::tuning::SEVERAL_SCENARIOS_MARGIN_MM`]), racing on.
pub fn robust_study_spec() -> ScenarioSpec {
    let seeds = SeedList::new(ROBUST_STUDY_SEEDS.collect(), "study --robust", "seeds")
        .expect("seeds 1-8 are a seed list");
    ScenarioSpec::new(ScenarioSet::paper(seeds), Aggregate::Mean, None, true)
}

/// Training roads of `study --quick --control`: seeds 1-2, so that the
/// three optimisations of a first look stay short.
pub const QUICK_CONTROL_SEEDS: std::ops::RangeInclusive<u64> = 1..=2;

/// The training set of `study --control`: the robust study's
/// ([`robust_study_spec`]), with the quick budget on roads 1-2 alone
/// ([`QUICK_CONTROL_SEEDS`]).
pub fn control_study_spec(quick: bool) -> ScenarioSpec {
    if !quick {
        return robust_study_spec();
    }
    let seeds = SeedList::new(QUICK_CONTROL_SEEDS.collect(), "study --control", "seeds")
        .expect("seeds 1-2 are a seed list");
    ScenarioSpec::new(ScenarioSet::paper(seeds), Aggregate::Mean, None, true)
}

impl StudySettings {
    /// The paper's study (or the quick budget) of `truck` into `out`, seeds 1.
    pub fn new(truck: TruckSpec, truck_source: &str, out: &Path, quick: bool) -> StudySettings {
        let (pop, gens) = if quick { QUICK_BUDGET } else { PAPER_BUDGET };
        StudySettings {
            truck,
            truck_source: truck_source.to_string(),
            out: out.to_path_buf(),
            quick,
            pop,
            gens,
            seed: 1,
            algorithm: "nsga2".into(),
            road_seed: 1,
            png: false,
            resume: false,
            robust: None,
            holdout_seeds: None,
            holdout_front: None,
            cabin_objective: CabinObjective::Unweighted,
            screen_step_ms: None,
            control: false,
        }
    }
}

/// The stages of a study, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The paper's validation (Table 3) and the road.
    Validation,
    /// NSGA-II over the eight strut parameters.
    Optimisation,
    /// The semi-active struts' optimisation on the same training roads.
    SemiActiveOptimisation,
    /// The active struts' optimisation on the same training roads.
    ActiveOptimisation,
    /// R and O through the scenario, strut characteristics, WBV.
    Designs,
    /// The exposure map: the default sweep of R and O.
    Exposure,
    /// What keeps a shift within the limit: road and speed limits of R
    /// and O.
    Advise,
    /// Passive, semi-active and active O on the held-out roads, and their
    /// exposure.
    Comparison,
    /// Figures and report.
    Report,
}

impl Stage {
    /// Whether the stage is an optimiser campaign (checkpointed generation
    /// by generation).
    pub fn is_optimisation(self) -> bool {
        matches!(
            self,
            Stage::Optimisation | Stage::SemiActiveOptimisation | Stage::ActiveOptimisation
        )
    }

    /// A short description for progress displays.
    pub fn label(self) -> &'static str {
        match self {
            Stage::Validation => "validation (Table 3)",
            Stage::Optimisation => "optimisation",
            Stage::SemiActiveOptimisation => "semi-active optimisation",
            Stage::ActiveOptimisation => "active optimisation",
            Stage::Designs => "R and O runs",
            Stage::Exposure => "exposure map (road class x speed x load)",
            Stage::Advise => "road and speed limits of a shift",
            Stage::Comparison => "passive, semi-active and active O compared",
            Stage::Report => "figures and report",
        }
    }
}

/// Told what the study is doing (for progress bars).
pub trait StudyObserver {
    /// A stage starts.
    fn stage(&mut self, stage: Stage);
    /// An optimiser generation is done (`gens` in all); [`Flow::Stop`]
    /// stops the study there (the checkpoint is written, so it can resume).
    fn generation(&mut self, row: &HistoryRow, gens: usize) -> Flow;
}

/// The chain of stages a study goes through: each is entered with
/// [`Stages::enter`], the one place that honours a stop asked for
/// ([`crate::stop::requested`]) between stages.
struct Stages<'a> {
    observer: &'a mut dyn StudyObserver,
    /// The stage running, if one started.
    current: Option<Stage>,
}

impl<'a> Stages<'a> {
    fn new(observer: &'a mut dyn StudyObserver) -> Self {
        Stages {
            observer,
            current: None,
        }
    }

    /// Starts `stage`: ends the study with [`Error::Interrupted`] naming
    /// the stage that ran if a stop was asked for during it, else tells the
    /// observer and ends it naming `stage` if a stop is asked for as it
    /// starts. An optimisation stage is the exception: a stop asked for as
    /// it starts is its campaign's, which finishes its first generation and
    /// checkpoints it, so that what a stop leaves behind does not depend on
    /// the microseconds between the announcement and the first generation.
    fn enter(&mut self, stage: Stage) -> Result<()> {
        self.check()?;
        self.current = Some(stage);
        self.observer.stage(stage);
        if stage.is_optimisation() {
            Ok(())
        } else {
            self.check()
        }
    }

    /// [`Error::Interrupted`] naming the stage running if a stop was asked for.
    fn check(&self) -> Result<()> {
        if crate::stop::requested() {
            let stage = self.current.map_or("the start", Stage::label);
            return Err(Error::Interrupted(stage.to_string()));
        }
        Ok(())
    }
}

/// The observer's answer after a generation, or [`Flow::Stop`] if a stop
/// was asked for ([`crate::stop::requested`]): the campaign ends there with
/// its checkpoint written, whoever asked.
fn stop_or(flow: Flow) -> Flow {
    if crate::stop::requested() {
        Flow::Stop
    } else {
        flow
    }
}

/// An observer that ignores everything.
pub struct Silent;

impl StudyObserver for Silent {
    fn stage(&mut self, _: Stage) {}
    fn generation(&mut self, _: &HistoryRow, _: usize) -> Flow {
        Flow::Continue
    }
}

/// What a finished study leaves behind.
#[derive(Clone, Debug)]
pub struct StudyOutcome {
    /// The saved results.
    pub data: StudyData,
    /// The report and figures written.
    pub files: ReportFiles,
}

/// Name of an optimiser budget: `quick`, `paper` or `custom`.
pub fn budget_name(pop: usize, gens: usize) -> &'static str {
    if (pop, gens) == QUICK_BUDGET {
        "quick"
    } else if (pop, gens) == PAPER_BUDGET {
        "paper"
    } else {
        "custom"
    }
}

/// Runs the whole study into `settings.out`; `None` when the observer
/// stopped it during the optimisation (resume with
/// [`StudySettings::resume`]).
pub fn run_study(
    settings: &StudySettings,
    observer: &mut dyn StudyObserver,
) -> Result<Option<StudyOutcome>> {
    let dir = &settings.out;
    let opt_dir = dir.join(files::OPTIMIZE_DIR);
    let checkpoint_file = opt_dir.join("checkpoint.json");
    if settings.resume && !checkpoint_file.exists() {
        // Stopped before the first checkpoint: nothing but the validation
        // was done, so the study starts again as it was started.
        return match StudyStart::read(dir)? {
            Some(start) => run_study(&start.settings(dir)?, observer),
            None => Err(Error::invalid(
                checkpoint_file.display().to_string(),
                "checkpoint",
                "missing",
                "a study to resume: this folder holds no study's start (optimize/start.json) \
                 or checkpoint",
            )),
        };
    }
    let checkpoint = if settings.resume {
        Some(Checkpoint::read(&checkpoint_file)?)
    } else {
        // What `--resume` starts again from if the study stops before its
        // first checkpoint.
        std::fs::create_dir_all(&opt_dir).map_err(|e| Error::io(&opt_dir, e))?;
        write_json(dir.join(files::START), &StudyStart::of(settings))?;
        None
    };
    let (truck, scenario, robust, holdout_seeds, holdout_front, screen_step_ms) = match &checkpoint
    {
        Some(cp) => {
            let file = opt_dir.join("checkpoint.json").display().to_string();
            let ctx = StudyContext::from_value(&cp.context, &file)?;
            (
                ctx.truck()?,
                ctx.scenario,
                ctx.robust,
                ctx.holdout_seeds,
                ctx.holdout_front,
                ctx.screen_step_ms,
            )
        }
        None => (
            settings.truck.clone(),
            TuningScenario {
                road_seed: settings.road_seed,
                cabin_objective: settings.cabin_objective,
                ..TuningScenario::default()
            },
            settings.robust.clone().map(|mut r| {
                r.set.cabin_objective = settings.cabin_objective;
                r
            }),
            settings.holdout_seeds.clone(),
            settings.holdout_front,
            settings.screen_step_ms,
        ),
    };
    let truck = &truck;
    // A controlled study resumed keeps the choice it was started with.
    let control =
        settings.control || (settings.resume && StudyStart::read(dir)?.is_some_and(|s| s.control));
    let controlled_inputs = (
        scenario.clone(),
        robust.clone(),
        holdout_seeds.clone(),
        holdout_front,
    );
    // A directory that held an earlier study must not mix old and new
    // results: study.json marks a complete study and is written last.
    remove_if_present(&dir.join(files::META))?;
    remove_if_present(&opt_dir.join("keypoints.json"))?;
    remove_if_present(&opt_dir.join("keypoints.md"))?;
    remove_if_present(&dir.join(files::EXPOSURE_DIR).join(files::SWEEP_JSON))?;
    remove_if_present(&dir.join(files::EXPOSURE_DIR).join(files::ADVISE_JSON))?;
    remove_if_present(&dir.join(files::CONTROL_DIR).join(files::COMPARISON_JSON))?;
    remove_if_present(&dir.join(files::CONTROL_DIR).join(files::CONTROL_SWEEP_JSON))?;
    for d in [files::SEMI_ACTIVE_DIR, files::ACTIVE_DIR] {
        remove_if_present(&dir.join(d).join("keypoints.json"))?;
        remove_if_present(&dir.join(d).join("keypoints.md"))?;
    }

    let mut stages = Stages::new(observer);
    stages.enter(Stage::Validation)?;
    let t = Instant::now();
    // A robust study validates on its first training road.
    let validation_seed = robust
        .as_ref()
        .and_then(|r| r.set.seeds.first().copied())
        .unwrap_or(scenario.road_seed);
    run_validation(truck, validation_seed, dir)?;
    let validation_s = t.elapsed().as_secs_f64();

    stages.enter(Stage::Optimisation)?;
    let mut study = TuningStudy::with_scenarios(truck, &scenario, robust, holdout_seeds)?;
    if let Some(n) = holdout_front {
        study = study.with_holdout_front(n)?;
    }
    if let Some(ms) = screen_step_ms {
        study = study.with_screening(ms)?;
    }
    // The study's scenario is the training set's first (its road is the
    // one the validation and Figure 2 show).
    let scenario = study.scenario().clone();
    let problem = study.optimisation_problem();
    let mut campaign = match checkpoint {
        Some(cp) => Campaign::resume(problem, cp, study.hypervolume_fn())?,
        None => {
            let cs = CampaignSettings::with_algorithm(
                &settings.algorithm,
                settings.pop,
                settings.gens,
                settings.seed,
            )?;
            Campaign::start(problem, cs, study.hypervolume_fn())?
        }
    };
    let campaign_files = study.campaign_files(&opt_dir);
    let mut on_generation =
        |row: &HistoryRow, gens: usize| stop_or(stages.observer.generation(row, gens));
    if drive(&mut campaign, &campaign_files, &mut on_generation)? == Ending::Stopped {
        return Ok(None);
    }
    let threads = rayon::current_num_threads();
    let mut summary = RunSummary::of(&campaign, &campaign_files, threads);
    // Under screening the reported front is the one confirmed at the
    // scenarios' own step.
    let (front, screening) = study.final_front(
        &opt_dir,
        campaign.state.population(),
        campaign.front(),
        campaign.generation(),
    )?;
    if screening.is_some() {
        summary.front_size = front.len();
        summary.hypervolume_normalised = study.hypervolume_fn()(&front.objectives());
    }
    let key_points = study.write_key_points(&opt_dir, &front)?;
    summary.keypoints = key_points.as_ref().map(|k| k.json.clone());
    crate::tuning::screening::write_run_json(
        &opt_dir.join("run.json"),
        &summary,
        screening.as_ref(),
    )?;
    // The campaign's own wall time, earlier sessions of a resumed run included.
    let optimisation_s = summary.wall_s;

    // The controlled struts: the same training roads, budget and seed,
    // the passive O as the tyre-contact reference.
    let mut controlled = vec![];
    let mut control_optimisation_s = 0.0;
    if control {
        let reference = match &key_points {
            Some(k) => (
                k.points.o.x,
                format!(
                    "point O of the study's passive run ({}/keypoints.json)",
                    files::OPTIMIZE_DIR
                ),
            ),
            None => (
                Design::of_truck(truck),
                "R, the truck's own struts (the passive run found no feasible design)".to_string(),
            ),
        };
        for (kind, stage) in [
            (ControlKind::SemiActive, Stage::SemiActiveOptimisation),
            (ControlKind::Active, Stage::ActiveOptimisation),
        ] {
            stages.enter(stage)?;
            let run = ControlledRun {
                kind,
                truck,
                inputs: &controlled_inputs,
                reference: reference.clone(),
                campaign: &campaign.settings,
                dir: &dir.join(controlled_dir(kind)),
            };
            match run_controlled(&run, &mut stages)? {
                None => return Ok(None),
                Some((o, wall_s)) => {
                    control_optimisation_s += wall_s;
                    controlled.push(o);
                }
            }
        }
    }

    stages.enter(Stage::Designs)?;
    let t = Instant::now();
    let evaluator = study.evaluator();
    let mut points = vec![("R", Design::of_truck(truck))];
    if let Some(k) = &key_points {
        points.push(("O", k.points.o.x));
    }
    run_designs(evaluator, &points, dir)?;
    let designs_s = t.elapsed().as_secs_f64();

    stages.enter(Stage::Exposure)?;
    let t = Instant::now();
    // A resumed study names the truck as the run that started it did when
    // the truck is the one given (the preset or the same file); else as
    // the checkpoint's.
    let truck_label =
        if !settings.resume || settings.truck.to_toml_string() == truck.to_toml_string() {
            settings.truck_source.clone()
        } else {
            format!("the truck of the resumed checkpoint ({})", truck.name)
        };
    // A design the map cannot run (no equilibrium on a road, a run that
    // fails) leaves the map out; the study's other results stand.
    let exposure_error = match run_exposure(truck, &truck_label, &points, dir) {
        Ok(()) => None,
        // A stop asked for ends the study here (resumed, the map is made
        // again); any other failure leaves the map out.
        Err(e @ Error::Interrupted(_)) => return Err(e),
        Err(e) => Some(e.to_string()),
    };
    let exposure_s = t.elapsed().as_secs_f64();

    stages.enter(Stage::Advise)?;
    let t = Instant::now();
    // The quick budget searches with fewer seeds; the budget is the
    // campaign's, so a resumed study searches as the one it continues.
    let quick = budget_name(campaign.settings.pop, campaign.settings.gens) == "quick";
    let advise_error = match run_advise(truck, &truck_label, &points, dir, quick) {
        Ok(()) => None,
        Err(e @ Error::Interrupted(_)) => return Err(e),
        Err(e) => Some(e.to_string()),
    };
    let advise_s = t.elapsed().as_secs_f64();

    let mut comparison_s = 0.0;
    let mut comparison_error = None;
    if control {
        stages.enter(Stage::Comparison)?;
        let t = Instant::now();
        let mut designs = vec![];
        if let Some(k) = &key_points {
            designs.push(ComparisonDesign {
                name: "passive O".into(),
                x: k.points.o.x,
                control: ControlDesign::Passive,
            });
        }
        designs.extend(controlled.iter().flatten().cloned());
        let inputs = ComparisonInputs {
            truck,
            truck_label: &truck_label,
            holdout: study.training_spec().holdout(study.holdout_seeds.clone()),
            designs,
            active_dir: &dir.join(files::ACTIVE_DIR),
            max_power_kw: Some(DEFAULT_MAX_POWER_KW),
            quick,
        };
        comparison_error = match run_comparison(&inputs, dir) {
            Ok(_) => None,
            Err(e @ Error::Interrupted(_)) => return Err(e),
            Err(e) => Some(e.to_string()),
        };
        comparison_s = t.elapsed().as_secs_f64();
    }

    let meta = StudyMeta {
        haulride_version: env!("CARGO_PKG_VERSION").to_string(),
        truck: truck.name.clone(),
        truck_source: truck_label.clone(),
        budget: budget_name(campaign.settings.pop, campaign.settings.gens).to_string(),
        stroke_band_mm: evaluator.stroke_band_mm(),
        bounds: evaluator
            .space()
            .bounds()
            .iter()
            .map(|b| [b.0, b.1])
            .collect(),
        scenario,
        robust: study.given_spec().cloned(),
        optimiser_seed: campaign.settings.seed,
        pop: campaign.settings.pop,
        gens: campaign.settings.gens,
        threads,
        wall: StageTimes {
            validation_s,
            optimisation_s,
            designs_s,
            exposure_s,
            advise_s,
            control_optimisation_s,
            comparison_s,
            total_s: validation_s
                + optimisation_s
                + control_optimisation_s
                + designs_s
                + exposure_s
                + advise_s
                + comparison_s,
        },
        exposure_error,
        advise_error,
        control,
        comparison_error,
        result_digests: super::data::result_digests(dir)?,
    };
    write_json(dir.join(files::META), &meta)?;

    stages.enter(Stage::Report)?;
    // The report is built from the files just written, exactly as
    // `haulride report --from DIR` builds it.
    let data = StudyData::read(dir)?;
    let files = build_report(&data, dir, settings.png)?;
    // A stop asked for during the report ends the study as one in any
    // other stage does (the report is rebuilt by `--resume`).
    stages.check()?;
    Ok(Some(StudyOutcome { data, files }))
}

/// The folder of a controlled optimisation under the study's.
pub fn controlled_dir(kind: ControlKind) -> &'static str {
    match kind {
        ControlKind::SemiActive => files::SEMI_ACTIVE_DIR,
        ControlKind::Active => files::ACTIVE_DIR,
    }
}

/// The training inputs of the passive study: scenario, training set,
/// held-out seeds and front designs re-run on them.
type TrainingInputs = (
    TuningScenario,
    Option<ScenarioSpec>,
    Option<SeedList>,
    Option<usize>,
);

/// One controlled optimisation of a study.
struct ControlledRun<'a> {
    kind: ControlKind,
    truck: &'a TruckSpec,
    inputs: &'a TrainingInputs,
    /// The tyre-contact reference and where it comes from.
    reference: (Design, String),
    /// The passive campaign's budget, seed and algorithm.
    campaign: &'a CampaignSettings,
    dir: &'a Path,
}

/// Runs (or continues from its checkpoint) one controlled optimisation
/// into its folder, as `haulride optimize --control KIND --passive-keypoints
/// optimize/keypoints.json` with the study's training set, budget and seed
/// writes it; its O (`None` without a feasible design) and the campaign's
/// wall time, or `None` when the observer stopped it.
fn run_controlled(
    run: &ControlledRun,
    stages: &mut Stages,
) -> Result<Option<(Option<ComparisonDesign>, f64)>> {
    let checkpoint_file = run.dir.join("checkpoint.json");
    let (study, checkpoint) = if checkpoint_file.exists() {
        let cp = Checkpoint::read(&checkpoint_file)?;
        let study = TuningStudy::from_checkpoint(&cp, &checkpoint_file.display().to_string())?;
        (study, Some(cp))
    } else {
        std::fs::create_dir_all(run.dir).map_err(|e| Error::io(run.dir, e))?;
        let (scenario, robust, holdout_seeds, holdout_front) = run.inputs;
        let mut study = TuningStudy::with_scenarios(
            run.truck,
            scenario,
            robust.clone(),
            holdout_seeds.clone(),
        )?;
        if let Some(n) = holdout_front {
            study = study.with_holdout_front(*n)?;
        }
        let tuning = ControlTuning {
            kind: run.kind,
            max_power_kw: (run.kind == ControlKind::Active).then_some(DEFAULT_MAX_POWER_KW),
            power_objective: false,
            liftoff_reference: run.reference.0,
            liftoff_reference_source: run.reference.1.clone(),
        };
        (study.with_control(tuning)?, None)
    };
    let problem = study.optimisation_problem();
    let mut campaign = match checkpoint {
        Some(cp) => Campaign::resume(problem, cp, study.hypervolume_fn())?,
        None => Campaign::start(problem, run.campaign.clone(), study.hypervolume_fn())?,
    };
    let campaign_files = study.campaign_files(run.dir);
    let mut on_generation =
        |row: &HistoryRow, gens: usize| stop_or(stages.observer.generation(row, gens));
    if drive(&mut campaign, &campaign_files, &mut on_generation)? == Ending::Stopped {
        return Ok(None);
    }
    let mut summary = RunSummary::of(&campaign, &campaign_files, rayon::current_num_threads());
    let key_points = study.write_key_points(run.dir, &campaign.front())?;
    summary.keypoints = key_points.as_ref().map(|k| k.json.clone());
    write_json(run.dir.join("run.json"), &summary)?;
    let o = match &key_points {
        None => None,
        Some(k) => {
            let control: ControlDesign = serde_json::from_value(k.json["O"]["control"].clone())
                .map_err(|e| Error::Parse {
                    file: run.dir.join("keypoints.json").display().to_string(),
                    message: format!("point O's control block: {e}"),
                })?;
            Some(ComparisonDesign {
                name: format!("{} O", run.kind.name()),
                x: k.points.o.x,
                control,
            })
        }
    };
    Ok(Some((o, summary.wall_s)))
}

fn remove_if_present(path: &Path) -> Result<()> {
    match std::fs::remove_file(path) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(Error::io(path, e)),
    }
}
