//! The simulations of the study's stages: the validation runs with their
//! recorded histories and the road's spectrum, R and O through the
//! optimisation scenario (time histories, strut characteristics,
//! whole-body vibration) and the exposure map, each written to the
//! study's directory (see [`super::data`]); [`super::pipeline`] runs them
//! in order.

use super::data::{
    files, to_f32, write_compact_json, AxleCurves, DesignRun, DesignRuns, DesignSeries,
    DesignStruts, RoadSpectrum, SeatAxesRow, StrutCurves, ValidationResults, ValidationRun,
    ValidationSeries, WbvRow,
};
use super::validation::{validate, ValidationScenario};
use crate::comfort::{ExposureSettings, Weighting};
use crate::error::{Error, Result};
use crate::exposure::advise::{advise, AdviseSpec};
use crate::exposure::{sweep, to_csv, SeatAxes, SweepDesign, SweepReport, SweepSpec};
use crate::input::design::Design;
use crate::input::load::LoadCase;
use crate::input::manoeuvre::{DrivingProfile, Manoeuvres};
use crate::input::truck::TruckSpec;
use crate::model::{Model, Params};
use crate::road::{
    welch_psd, Iso8608Class, RoadProfile, WelchOptions, DEFAULT_N_MAX, DEFAULT_N_MIN,
};
use crate::sim::scenario::{generated_road, road_length_for, Prepared};
use crate::sim::{CabinWbv, MeasurementPoint, Statistics, TimeSeries};
use crate::tuning::{combine, Evaluator, RoadScenario};
use haulride_io::write_json;
use std::path::Path;

/// Sampling rate of the stored validation histories (Hz).
pub const VALIDATION_OUTPUT_HZ: f64 = 100.0;
/// Sampling rate of the stored R and O histories (Hz).
pub const DESIGN_OUTPUT_HZ: f64 = 200.0;
/// Length of the road histories of Figure 2 (s).
pub const ROAD_WINDOW_S: f64 = 30.0;

/// The validation scenario's runs: Table 3 (`validation.json`), their time
/// histories and the road's spectrum.
pub(super) fn run_validation(truck: &TruckSpec, seed: u64, dir: &Path) -> Result<()> {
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
    road: &RoadScenario,
    design: &Design,
) -> Result<Vec<(LoadCase, f64, Statistics, TimeSeries)>> {
    let struts = design.struts(&road.truck.strut);
    road.runs()
        .enumerate()
        .map(|(c, (case, profile))| {
            let prepared = Prepared::from_model(road.model(c, &struts))?;
            let (stats, ts) =
                prepared.run_recorded(&road.road, profile, road.scenario.dt_s, DESIGN_OUTPUT_HZ)?;
            Ok((case.load, case.speed_kmh, stats, ts))
        })
        .collect()
}

/// R and O: time histories, strut characteristics and whole-body vibration.
pub(super) fn run_designs(
    evaluator: &Evaluator,
    points: &[(&str, Design)],
    dir: &Path,
) -> Result<()> {
    let deg = 180.0 / std::f64::consts::PI;
    let road = evaluator.first();
    let [lo, hi] = road.stroke_band;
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
        let truck = x.apply(&road.truck, &format!("point {point}"))?;
        let runs = recorded_runs(road, &x)?;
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
pub(super) fn run_exposure(
    truck: &TruckSpec,
    truck_label: &str,
    points: &[(&str, Design)],
    dir: &Path,
) -> Result<()> {
    let designs = points
        .iter()
        .map(|&(name, x)| {
            Ok(SweepDesign::at_band_stops(
                name,
                x.apply(truck, &format!("design {name}"))?,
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

/// The spec of the study's "what keeps a shift within the limit" stage:
/// [`AdviseSpec::new`] (empty and loaded, 10-40 km/h, 8 h and 12 h, classes
/// A to E, seeds 1-3 of 60 s, 0.5 %) for the key designs with the bump
/// stops at the top of the stroke band, as the exposure map; the quick
/// budget searches with seed 1 alone, [`QUICK_ADVISE_DURATION_S`] per run,
/// and the speed limits on classes C and D only.
pub fn advise_spec(
    truck: &TruckSpec,
    points: &[(&str, Design)],
    quick: bool,
) -> Result<AdviseSpec> {
    let designs = points
        .iter()
        .map(|&(name, x)| {
            Ok(SweepDesign::at_band_stops(
                name,
                x.apply(truck, &format!("design {name}"))?,
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    let mut spec = AdviseSpec::new(designs);
    if quick {
        spec.seeds = vec![1];
        spec.duration_s = QUICK_ADVISE_DURATION_S;
        spec.classes = vec![Iso8608Class::C, Iso8608Class::D];
    }
    Ok(spec)
}

/// Simulated time of one run of the quick budget's limits (s).
pub const QUICK_ADVISE_DURATION_S: f64 = 30.0;

/// Runs [`advise_spec`] and writes `exposure/advise.json` exactly as
/// `haulride advise --keypoints optimize/keypoints.json --band-stops`
/// (with the quick budget's `--seeds 1 --duration-s 30 --classes C,D`)
/// writes it.
pub(super) fn run_advise(
    truck: &TruckSpec,
    truck_label: &str,
    points: &[(&str, Design)],
    dir: &Path,
    quick: bool,
) -> Result<()> {
    let spec = advise_spec(truck, points, quick)?;
    let report = advise(&spec, truck_label, &|| {})?;
    let out = dir.join(files::EXPOSURE_DIR);
    Ok(write_json(out.join(files::ADVISE_JSON), &report)?)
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
    use crate::tuning::TuningScenario;

    #[test]
    fn recorded_runs_reproduce_the_evaluator() {
        let truck = TruckSpec::cat775();
        let ev = Evaluator::single(&truck, &TuningScenario::default()).unwrap();
        let x = Design::of_truck(&truck);
        let runs = recorded_runs(ev.first(), &x).unwrap();
        let stats: Vec<Statistics> = runs.iter().map(|r| r.2.clone()).collect();
        let [lo, hi] = ev.stroke_band();
        let (f, _, _) = combine(&stats, lo, hi);
        // The recorded runs are the scalar path: bit for bit the reference
        // evaluation, and to rounding the fused batched kernel.
        assert_eq!(f, ev.evaluate_one(&x).objectives);
        let batched = ev.evaluate(&[x])[0].objectives;
        for (a, b) in f.iter().zip(batched) {
            assert!((a - b).abs() <= 1e-9 * a.abs(), "{a} vs {b}");
        }
    }
}
