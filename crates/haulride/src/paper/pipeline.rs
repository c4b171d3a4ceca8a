//! Running the whole study: validation, optimisation, the R-vs-O runs, and
//! the report, with every result saved on the way (see [`super::data`]).

use super::data::{
    files, to_f32, write_compact_json, AxleCurves, DesignRun, DesignRuns, DesignSeries,
    DesignStruts, RoadSpectrum, SeatAxesRow, StageTimes, StrutCurves, StudyData, StudyMeta,
    ValidationResults, ValidationRun, ValidationSeries, WbvRow,
};
use super::report::{build_report, ReportFiles};
use super::validation::{validate, ValidationScenario};
use crate::comfort::{ExposureSettings, Weighting};
use crate::error::{Error, Result};
use crate::exposure::{sweep, to_csv, SeatAxes, SweepDesign, SweepReport, SweepSpec};
use crate::input::design::Design;
use crate::input::load::LoadCase;
use crate::input::manoeuvre::{DrivingProfile, Manoeuvres};
use crate::input::truck::TruckSpec;
use crate::model::{Model, Params};
use crate::road::{welch_psd, RoadProfile, WelchOptions, DEFAULT_N_MAX, DEFAULT_N_MIN};
use crate::sim::scenario::{generated_road, road_length_for, Prepared};
use crate::sim::{CabinWbv, MeasurementPoint, Statistics, TimeSeries};
use crate::suspension::{
    combine, CabinObjective, Evaluator, RobustSpec, ScenarioSet, StudyContext, SuspensionStudy,
    TuningScenario, DEFAULT_ROBUST_MARGIN_MM,
};
use haulride_io::write_json;
use haulride_optim::runner::{
    drive, Campaign, CampaignSettings, Checkpoint, Ending, Flow, HistoryRow, RunSummary,
};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The paper's optimiser budget: population 400, 30 generations.
pub const PAPER_BUDGET: (usize, usize) = (400, 30);
/// A first look in seconds: population 24, 4 generations (96 designs).
pub const QUICK_BUDGET: (usize, usize) = (24, 4);
/// Sampling rate of the stored validation histories (Hz).
pub const VALIDATION_OUTPUT_HZ: f64 = 100.0;
/// Sampling rate of the stored R and O histories (Hz).
pub const DESIGN_OUTPUT_HZ: f64 = 200.0;
/// Length of the road histories of Figure 2 (s).
pub const ROAD_WINDOW_S: f64 = 30.0;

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
    pub robust: Option<RobustSpec>,
    /// Seeds of the held-out roads; `None`: the default 20.
    pub holdout_seeds: Option<Vec<u64>>,
    /// What objective 1 measures (the paper's: [`CabinObjective::Unweighted`]),
    /// of the single road and of every scenario of a robust study.
    pub cabin_objective: CabinObjective,
}

/// Training roads of `study --robust`: seeds 1-8.
pub const ROBUST_STUDY_SEEDS: std::ops::RangeInclusive<u64> = 1..=8;

/// The default scenario set of `haulride study --robust`: the paper's two
/// runs (empty 30 km/h, loaded 20 km/h, 50 s each, standard manoeuvres) on
/// the paper's road level with seeds 1-8, objectives averaged, the stroke
/// band held on every road with the margin [`DEFAULT_ROBUST_MARGIN_MM`],
/// racing on.
pub fn robust_study_spec() -> RobustSpec {
    RobustSpec {
        set: ScenarioSet::paper(ROBUST_STUDY_SEEDS.collect()),
        aggregate: crate::suspension::Aggregate::Mean,
        stroke_margin_mm: DEFAULT_ROBUST_MARGIN_MM,
        racing: true,
    }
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
            road_seed: 1,
            png: false,
            resume: false,
            robust: None,
            holdout_seeds: None,
            cabin_objective: CabinObjective::Unweighted,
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
    /// R and O through the scenario, strut characteristics, WBV.
    Designs,
    /// The exposure map: the default sweep of R and O.
    Exposure,
    /// Figures and report.
    Report,
}

impl Stage {
    /// A short description for progress displays.
    pub fn label(self) -> &'static str {
        match self {
            Stage::Validation => "validation (Table 3)",
            Stage::Optimisation => "optimisation",
            Stage::Designs => "R and O runs",
            Stage::Exposure => "exposure map (road class x speed x load)",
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
    let checkpoint = if settings.resume {
        Some(Checkpoint::read(&opt_dir.join("checkpoint.json"))?)
    } else {
        None
    };
    let (truck, scenario, robust, holdout_seeds) = match &checkpoint {
        Some(cp) => {
            let ctx: StudyContext =
                serde_json::from_value(cp.context.clone()).map_err(|e| Error::Parse {
                    file: opt_dir.join("checkpoint.json").display().to_string(),
                    message: format!("not a suspension checkpoint: {e}"),
                })?;
            (
                TruckSpec::from_toml_str(&ctx.truck_toml, "checkpoint truck")?,
                ctx.scenario,
                ctx.robust,
                ctx.holdout_seeds,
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
        ),
    };
    let truck = &truck;
    // A directory that held an earlier study must not mix old and new
    // results: study.json marks a complete study and is written last.
    remove_if_present(&dir.join(files::META))?;
    remove_if_present(&opt_dir.join("keypoints.json"))?;
    remove_if_present(&opt_dir.join("keypoints.md"))?;
    remove_if_present(&dir.join(files::EXPOSURE_DIR).join(files::SWEEP_JSON))?;

    observer.stage(Stage::Validation);
    let t = Instant::now();
    // A robust study validates on its first training road.
    let validation_seed = robust
        .as_ref()
        .and_then(|r| r.set.seeds.first().copied())
        .unwrap_or(scenario.road_seed);
    run_validation(truck, validation_seed, dir)?;
    let validation_s = t.elapsed().as_secs_f64();

    observer.stage(Stage::Optimisation);
    let study = SuspensionStudy::with_scenarios(truck, &scenario, robust, holdout_seeds)?;
    // The study's scenario is the training set's first (its road is the
    // one the validation and Figure 2 show).
    let scenario = study.problem.evaluator.scenario.clone();
    let problem = study.optimisation_problem();
    let mut campaign = match checkpoint {
        Some(cp) => Campaign::resume(problem, cp, study.hypervolume_fn())?,
        None => {
            let cs = CampaignSettings::new(settings.pop, settings.gens, settings.seed)?;
            Campaign::start(problem, cs, study.hypervolume_fn())?
        }
    };
    let campaign_files = study.campaign_files(&opt_dir);
    let mut on_generation = |row: &HistoryRow, gens: usize| observer.generation(row, gens);
    if drive(&mut campaign, &campaign_files, &mut on_generation)? == Ending::Stopped {
        return Ok(None);
    }
    let threads = rayon::current_num_threads();
    let mut summary = RunSummary::of(&campaign, &campaign_files, threads);
    let key_points = study.write_key_points(&opt_dir, &campaign.front())?;
    summary.keypoints = key_points.as_ref().map(|k| k.json.clone());
    write_json(opt_dir.join("run.json"), &summary)?;
    // The campaign's own wall time, earlier sessions of a resumed run included.
    let optimisation_s = summary.wall_s;

    observer.stage(Stage::Designs);
    let t = Instant::now();
    let evaluator = &study.problem.evaluator;
    let mut points = vec![("R", Design::of_truck(truck))];
    if let Some(k) = &key_points {
        points.push(("O", k.points.o.x));
    }
    run_designs(evaluator, &points, dir)?;
    let designs_s = t.elapsed().as_secs_f64();

    observer.stage(Stage::Exposure);
    let t = Instant::now();
    let truck_label = if settings.resume {
        truck.name.clone()
    } else {
        settings.truck_source.clone()
    };
    // A design the map cannot run (no equilibrium on a road, a run that
    // fails) leaves the map out; the study's other results stand.
    let exposure_error = run_exposure(truck, &truck_label, &points, dir)
        .err()
        .map(|e| e.to_string());
    let exposure_s = t.elapsed().as_secs_f64();

    let meta = StudyMeta {
        haulride_version: env!("CARGO_PKG_VERSION").to_string(),
        truck: truck.name.clone(),
        truck_source: if settings.resume {
            "the truck of the resumed checkpoint".to_string()
        } else {
            settings.truck_source.clone()
        },
        budget: budget_name(campaign.settings.pop, campaign.settings.gens).to_string(),
        stroke_band_mm: evaluator.stroke_band.map(|v| v * 1e3),
        bounds: evaluator.bounds().iter().map(|b| [b.0, b.1]).collect(),
        scenario,
        robust: study.robust.as_ref().map(|p| p.evaluator.spec.clone()),
        optimiser_seed: campaign.settings.seed,
        pop: campaign.settings.pop,
        gens: campaign.settings.gens,
        threads,
        wall: StageTimes {
            validation_s,
            optimisation_s,
            designs_s,
            exposure_s,
            total_s: validation_s + optimisation_s + designs_s + exposure_s,
        },
        exposure_error,
    };
    write_json(dir.join(files::META), &meta)?;

    observer.stage(Stage::Report);
    // The report is built from the files just written, exactly as
    // `haulride report --from DIR` builds it.
    let data = StudyData::load(dir)?;
    let files = build_report(&data, dir, settings.png)?;
    Ok(Some(StudyOutcome { data, files }))
}

fn remove_if_present(path: &Path) -> Result<()> {
    match std::fs::remove_file(path) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(Error::io(path, e)),
    }
}

/// The validation scenario's runs: Table 3 (`validation.json`), their time
/// histories and the road's spectrum.
fn run_validation(truck: &TruckSpec, seed: u64, dir: &Path) -> Result<()> {
    let sc = ValidationScenario::default();
    let cases = validate(truck, seed, &sc)?;
    write_json(
        dir.join(files::VALIDATION),
        &ValidationResults {
            seeds: vec![seed],
            duration_s: sc.duration,
            road_gd0_m3: sc.gd0,
            cases,
        },
    )?;
    // The same runs again, recorded (`validate` keeps only statistics).
    let runs = [(LoadCase::Empty, 30.0), (LoadCase::Loaded, 20.0)];
    let longest = runs
        .iter()
        .map(|c| c.1 / 3.6 * sc.duration)
        .fold(0.0, f64::max);
    let road = generated_road(truck, sc.gd0, seed, road_length_for(longest))?;
    let mut series = ValidationSeries {
        output_hz: VALIDATION_OUTPUT_HZ,
        road_window_s: ROAD_WINDOW_S,
        runs: vec![],
    };
    for (load, kmh) in runs {
        let prepared = Prepared::new(truck, load)?;
        let profile = DrivingProfile::new(kmh / 3.6, sc.duration, Manoeuvres::NONE)?;
        let (_, ts) = prepared.run_recorded(&road, &profile, sc.dt, VALIDATION_OUTPUT_HZ)?;
        let window = ts
            .time
            .iter()
            .take_while(|&&t| t <= ROAD_WINDOW_S + 1e-9)
            .count();
        series.runs.push(ValidationRun {
            load: load.to_string(),
            speed_kmh: kmh,
            time_s: to_f32(ts.time.iter().copied()),
            road_mm: std::array::from_fn(|j| to_f32(ts.road[..window].iter().map(|r| r[j] * 1e3))),
            gas_pressure_kpa: std::array::from_fn(|j| {
                to_f32(ts.gas_pressure.iter().map(|p| p[j] / 1e3))
            }),
        });
    }
    write_compact_json(&dir.join(files::VALIDATION_SERIES), &series)?;
    write_json(
        dir.join(files::ROAD_PSD),
        &road_spectrum(&road, sc.gd0, seed)?,
    )?;
    Ok(())
}

/// Welch PSD of both tracks inside the generated band, and the fitted level.
fn road_spectrum(road: &RoadProfile, gd0: f64, seed: u64) -> Result<RoadSpectrum> {
    let opts = WelchOptions::default();
    let left = welch_psd(road.left(), road.dx(), &opts)?;
    let right = welch_psd(road.right(), road.dx(), &opts)?;
    let keep: Vec<usize> = (0..left.n.len())
        .filter(|&k| left.n[k] >= DEFAULT_N_MIN && left.n[k] <= DEFAULT_N_MAX)
        .collect();
    let fit = crate::road::source::analyse(road)?;
    Ok(RoadSpectrum {
        gd0_m3: gd0,
        seed,
        length_m: road.length(),
        n_cycles_per_m: keep.iter().map(|&k| left.n[k]).collect(),
        left_m3: keep.iter().map(|&k| left.gd[k]).collect(),
        right_m3: keep.iter().map(|&k| right.gd[k]).collect(),
        fitted_gd0_m3: fit.gd0_m3,
        fitted_class: fit.class,
    })
}

/// One design's recorded runs through the optimisation scenario, exactly as
/// the evaluator runs them (same road, bump stops at the band's top).
fn recorded_runs(
    evaluator: &Evaluator,
    truck: &TruckSpec,
) -> Result<Vec<(LoadCase, f64, Statistics, TimeSeries)>> {
    let sc = &evaluator.scenario;
    sc.cases
        .iter()
        .map(|case| {
            let model = Model::new(&Params::new(truck, case.load))
                .with_bump_stops_at(evaluator.stroke_band[1]);
            let prepared = Prepared::from_model(model)?;
            let profile =
                DrivingProfile::new(case.speed_kmh / 3.6, case.duration_s, sc.manoeuvres)?;
            let (stats, ts) =
                prepared.run_recorded(&evaluator.road, &profile, sc.dt_s, DESIGN_OUTPUT_HZ)?;
            Ok((case.load, case.speed_kmh, stats, ts))
        })
        .collect()
}

/// R and O: time histories, strut characteristics and whole-body vibration.
fn run_designs(evaluator: &Evaluator, points: &[(&str, [f64; 8])], dir: &Path) -> Result<()> {
    let deg = 180.0 / std::f64::consts::PI;
    let [lo, hi] = evaluator.stroke_band;
    let mut designs = DesignRuns {
        output_hz: DESIGN_OUTPUT_HZ,
        designs: vec![],
    };
    let mut struts = StrutCurves {
        stroke_band_top_mm: hi * 1e3,
        designs: vec![],
    };
    let mut wbv = vec![];
    for &(point, x) in points {
        let truck = Design::from_vector(&x).apply(&evaluator.truck, &format!("point {point}"))?;
        let runs = recorded_runs(evaluator, &truck)?;
        let stats: Vec<Statistics> = runs.iter().map(|r| r.2.clone()).collect();
        let (objectives, _, _) = combine(&stats, lo, hi);
        let mut series = DesignSeries {
            point: point.to_string(),
            x,
            objectives,
            runs: vec![],
        };
        for (load, kmh, st, ts) in &runs {
            series.runs.push(DesignRun {
                load: load.to_string(),
                speed_kmh: *kmh,
                time_s: to_f32(ts.time.iter().copied()),
                cabin_accel_mps2: to_f32(ts.q_ddot.iter().map(|a| a[0])),
                roll_deg: to_f32(ts.q.iter().map(|q| q[4] * deg)),
                pitch_deg: to_f32(ts.q.iter().map(|q| q[5] * deg)),
                rms: [
                    st.cabin_accel_rms(),
                    st.dof_rms(4) * deg,
                    st.dof_rms(5) * deg,
                ],
            });
            let settings = ExposureSettings::default();
            let seat = CabinWbv::evaluate(ts, st, MeasurementPoint::Seat, Weighting::Wk, &settings)
                .map_err(|source| Error::WholeBody {
                    point: point.to_string(),
                    source: Box::new(source),
                })?;
            let w = seat.evaluation;
            let axes = SeatAxes::from_series(ts, truck.cabin.seat_z_m)
                .evaluate(&settings)
                .map_err(|source| Error::WholeBody {
                    point: point.to_string(),
                    source: Box::new(source),
                })?;
            wbv.push(WbvRow {
                point: point.to_string(),
                load: load.to_string(),
                seat_x_m: seat.point_x_m,
                seat_y_m: seat.point_y_m,
                cabin_rms_mps2: st.cabin_accel_rms(),
                seat_rms_mps2: seat.unweighted_rms_mps2,
                a_w_mps2: w.a_w_mps2,
                mtvv_mps2: w.mtvv_mps2,
                vdv_mps175: w.vdv_mps175,
                exposure_h: w.exposure_h,
                zone: w.zone,
                vdv_zone: w.vdv_zone,
                a8_mps2: w.a8_mps2,
                basic_method_sufficient: w.basic_method_sufficient,
                seat_axes: Some(SeatAxesRow {
                    seat_z_m: truck.cabin.seat_z_m,
                    a_w_mps2: [0, 1, 2].map(|i| axes.axes[i].a_w_mps2),
                    a_v_mps2: axes.a_v_mps2,
                    dominant_axis: axes.dominant_axis.name().to_string(),
                    dominant_k_a_w_mps2: axes.dominant_k_a_w_mps2,
                    vdv_mps1_75: axes.vdv_mps1_75,
                }),
            });
        }
        designs.designs.push(series);
        struts.designs.push(strut_curves(point, &truck, hi)?);
    }
    write_compact_json(&dir.join(files::DESIGN_SERIES), &designs)?;
    write_compact_json(&dir.join(files::STRUTS), &struts)?;
    Ok(write_json(dir.join(files::WBV), &wbv)?)
}

/// The exposure map: [`SweepSpec::default_grid`] (classes C to F, 10 to
/// 40 km/h, empty and loaded, seeds 1-3 of 60 s) for the key designs
/// (R, and the study's own O when the front has one) with the bump stops
/// at the top of the stroke band, as the optimisation judged them, written
/// as `exposure/sweep.json` and `exposure/sweep.csv` exactly as
/// `haulride sweep --keypoints optimize/keypoints.json --band-stops`
/// writes them.
fn run_exposure(
    truck: &TruckSpec,
    truck_label: &str,
    points: &[(&str, [f64; 8])],
    dir: &Path,
) -> Result<()> {
    let designs = points
        .iter()
        .map(|&(name, x)| {
            Ok(SweepDesign::at_band_stops(
                name,
                Design::from_vector(&x).apply(truck, &format!("design {name}"))?,
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    let spec = SweepSpec::default_grid(designs);
    let cells = sweep(&spec, &|| {})?;
    let out = dir.join(files::EXPOSURE_DIR);
    haulride_io::write_atomic(out.join(files::SWEEP_CSV), to_csv(&cells).as_bytes())?;
    let report = SweepReport {
        haulride_version: env!("CARGO_PKG_VERSION").to_string(),
        truck: truck_label.to_string(),
        seeds: spec.seeds.clone(),
        duration_s: spec.duration_s,
        exposure_h: spec.exposure.daily_exposure_h,
        cells,
    };
    Ok(write_json(out.join(files::SWEEP_JSON), &report)?)
}

/// Stroke velocity range of the oil-force curves (m/s).
pub const STRUT_VELOCITY_RANGE_MPS: f64 = 0.5;

/// Gas force over the stroke band and oil force over +-0.5 m/s, front and
/// rear, with the static strokes.
fn strut_curves(point: &str, truck: &TruckSpec, band_top: f64) -> Result<DesignStruts> {
    // As in the scenario: the bump stops sit at the stroke band's top.
    let model = |load| Model::new(&Params::new(truck, load)).with_bump_stops_at(band_top);
    let statics: Vec<[f64; 4]> = [LoadCase::Empty, LoadCase::Loaded]
        .iter()
        .map(|&l| Prepared::from_model(model(l)).map(|p| p.equilibrium.stroke))
        .collect::<Result<_>>()?;
    let model = model(LoadCase::Empty);
    let n_s = 251;
    let n_v = 201;
    let axles = [("front", 0usize), ("rear", 2usize)]
        .iter()
        .map(|&(axle, j)| {
            let strokes: Vec<f64> = (0..n_s)
                .map(|i| band_top * i as f64 / (n_s - 1) as f64)
                .collect();
            let velocities: Vec<f64> = (0..n_v)
                .map(|i| STRUT_VELOCITY_RANGE_MPS * (2.0 * i as f64 / (n_v - 1) as f64 - 1.0))
                .collect();
            AxleCurves {
                axle: axle.to_string(),
                stroke_mm: strokes.iter().map(|s| s * 1e3).collect(),
                gas_force_kn: strokes
                    .iter()
                    .map(|&s| model.gas[j].force(s) / 1e3)
                    .collect(),
                velocity_mps: velocities.clone(),
                oil_force_kn: velocities
                    .iter()
                    .map(|&v| model.damper[j].force(v) / 1e3)
                    .collect(),
                static_stroke_mm: [statics[0][j] * 1e3, statics[1][j] * 1e3],
            }
        })
        .collect();
    Ok(DesignStruts {
        point: point.to_string(),
        axles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recorded_runs_reproduce_the_evaluator() {
        let truck = TruckSpec::cat775();
        let ev = Evaluator::new(&truck, &TuningScenario::default()).unwrap();
        let x = Design::of_truck(&truck);
        let runs = recorded_runs(&ev, &truck).unwrap();
        let stats: Vec<Statistics> = runs.iter().map(|r| r.2.clone()).collect();
        let (f, _, _) = combine(&stats, ev.stroke_band[0], ev.stroke_band[1]);
        assert_eq!(f, ev.evaluate(&x).objectives);
    }
}
