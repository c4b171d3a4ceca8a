//! The controlled struts' comparison of `study --control`
//! (docs/control.md Section 7, "The study's answer"): the passive robust
//! O, the semi-active O and the active O, each optimised on the same training roads with the
//! same budget and seed, run again on the held-out roads with the seat
//! riding, and the exposure answer for each: the exposure map, the hours
//! to the ISO 2631-1 caution zone on class D at 20 km/h and the roughest
//! road that keeps a shift below it at 20 km/h. Everything is written to
//! `control/comparison.json` and `control/sweep.json`; the report's
//! section is drawn from them ([`super::control_section`]).

use super::data::{files, to_f32};
use crate::control::design::ControlDesign;
use crate::error::{Error, Result};
use crate::exposure::advise::{advise, AdviseSpec, Bracket, Position, RoadLimit};
use crate::exposure::{sweep, Cell, RoadLevel, SeatAxes, SweepDesign, SweepReport, SweepSpec};
use crate::input::design::Design;
use crate::input::seeds::SeedList;
use crate::input::truck::TruckSpec;
use crate::road::Iso8608Class;
use crate::sim::scenario::Prepared;
use crate::tuning::{RoadScenario, ScenarioSpec};
use haulride_io::write_json;
use rayon::prelude::*;
use serde::{Deserialize, Deserializer, Serialize};
use std::path::Path;

/// Road class of the exposure answer's hours.
pub const ANSWER_CLASS: Iso8608Class = Iso8608Class::D;
/// Speed of the exposure answer (km/h).
pub const ANSWER_SPEED_KMH: f64 = 20.0;
/// Shifts of the exposure answer's road limits (h).
pub const ANSWER_SHIFTS_H: [f64; 2] = [8.0, 12.0];
/// Start of the recorded controller signals in the held-out run (s).
pub const TRACE_START_S: f64 = 20.0;
/// Length of the recorded controller signals (s).
pub const TRACE_LENGTH_S: f64 = 4.0;
/// Sampling rate of the stored controller signals (Hz).
pub const TRACE_HZ: f64 = 200.0;
/// Simulated time of one exposure run of the quick budget (s).
pub const QUICK_EXPOSURE_DURATION_S: f64 = 30.0;

/// One compared design on the held-out roads. Every r.m.s. figure is the
/// root of the mean square over the held-out runs (all of one length), so
/// a road that shakes more counts as it would over a shift.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComparedDesign {
    /// `passive O`, `semi-active O` or `active O`.
    pub name: String,
    /// The eight strut values.
    pub x: Design,
    /// The controller.
    pub control: ControlDesign,
    /// Held-out scenarios (roads x run groups).
    pub scenarios: usize,
    /// Runs (scenarios x runs each).
    pub runs: usize,
    /// Cabin vertical acceleration at the cabin's centre of gravity (m/s^2).
    pub cabin_rms_mps2: f64,
    /// ISO 2631-1 Wk-weighted vertical a_w at the cab floor under the seat (m/s^2).
    pub floor_a_w_mps2: f64,
    /// Three-axis vector sum a_v at the cab floor (m/s^2).
    pub floor_a_v_mps2: f64,
    /// Wk-weighted vertical a_w at the seat pan (m/s^2; absent without a `[seat]`).
    pub seat_a_w_mps2: Option<f64>,
    /// Three-axis a_v at the seat pan (m/s^2; absent without a `[seat]`).
    pub seat_a_v_mps2: Option<f64>,
    /// Chassis roll (deg).
    pub roll_rms_deg: f64,
    /// Chassis pitch (deg).
    pub pitch_rms_deg: f64,
    /// Largest stroke over every strut and run (mm).
    pub stroke_max_mm: f64,
    /// Smallest stroke over every strut and run (mm).
    pub stroke_min_mm: f64,
    /// Scenarios on which every strut stayed in the stroke band (no margin).
    pub roads_in_band: usize,
    /// Tyre lift-off time per scenario, the six tyres and both runs summed (s).
    pub liftoff_s_per_road: f64,
    /// Mean pump power of the truck over every run (kW; 0 without pumps).
    pub mean_power_kw: f64,
    /// Largest pump power of the truck, the four struts together (kW).
    pub peak_power_kw: f64,
    /// Pump energy per km driven (kWh/km).
    pub energy_kwh_per_km: f64,
}

/// A road limit of the exposure answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LimitCell {
    /// Shift (h).
    pub shift_h: f64,
    /// Found in the searched range, or beyond one of its ends.
    pub status: Bracket,
    /// `G_d(n0)` of the limit (m^3).
    pub g_d_n0_m3: f64,
    /// Its IRI (m/km).
    pub iri_m_per_km: f64,
    /// Its ISO 8608 class.
    pub class: Iso8608Class,
}

/// One design, load and position of the exposure answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExposureRow {
    /// Design name.
    pub design: String,
    /// Load case.
    pub load: String,
    /// Where: the cab floor under the seat or the seat pan.
    pub position: Position,
    /// Daily hours before the caution zone's lower bound on class D at
    /// 20 km/h (infinite: never; stored as `null`).
    #[serde(deserialize_with = "hours")]
    pub hours_class_d_20kmh: f64,
    /// The roughest road keeping each shift below the zone at 20 km/h.
    pub limits: Vec<LimitCell>,
}

fn hours<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

/// The exposure answer: how the rows were run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExposureAnswer {
    /// Road seeds of every exposure run.
    pub seeds: Vec<u64>,
    /// Simulated time of each run (s).
    pub duration_s: f64,
    /// Truck runs of the road-limit searches.
    pub advise_runs: usize,
    /// One row per design, load and position.
    pub rows: Vec<ExposureRow>,
}

/// One non-dominated feasible design of the active run: cabin against
/// mean power.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrontPoint {
    /// Cabin r.m.s. acceleration on the training roads (m/s^2).
    pub cabin_accel_rms_mps2: f64,
    /// Mean pump power of the truck on the training roads (kW).
    pub mean_power_kw: f64,
}

/// A few seconds of one controlled O's signals in a held-out run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlSignals {
    /// `semi-active O` or `active O`.
    pub design: String,
    /// The run: load, speed and road seed.
    pub run: String,
    /// What `signal` is: `Valve area` or `Pump flow`.
    pub signal_label: String,
    /// Its unit: `mm²` or `L/s`.
    pub signal_unit: String,
    /// Time (s).
    pub time_s: Vec<f32>,
    /// Front-left and rear-left strut: the stroke rate the controller
    /// measured (m/s).
    pub stroke_rate_mps: [Vec<f32>; 2],
    /// Front-left and rear-left strut: effective valve area (mm^2) of the
    /// semi-active strut, pump flow (L/s, into the strut positive) of the
    /// active one.
    pub signal: [Vec<f32>; 2],
}

/// `control/comparison.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlComparison {
    /// Held-out road seeds.
    pub holdout_seeds: SeedList,
    /// Stroke band (mm).
    pub stroke_band_mm: [f64; 2],
    /// The active run's limit of the mean pump power (kW).
    pub max_power_kw: Option<f64>,
    /// Passive O, semi-active O, active O (those the runs found).
    pub designs: Vec<ComparedDesign>,
    /// Hours and road limits of each design.
    pub exposure: ExposureAnswer,
    /// Feasible designs the active run evaluated.
    pub active_feasible: usize,
    /// The active run's non-dominated feasible designs, cabin against
    /// mean power, by rising power.
    pub active_front: Vec<FrontPoint>,
    /// The active O on the training roads.
    pub active_o: Option<FrontPoint>,
    /// The controllers' signals.
    pub signals: Vec<ControlSignals>,
}

/// A design of the comparison: name, struts and controller.
#[derive(Clone, Debug)]
pub struct ComparisonDesign {
    /// `passive O`, `semi-active O`, `active O`.
    pub name: String,
    /// The eight strut values.
    pub x: Design,
    /// The controller.
    pub control: ControlDesign,
}

impl ComparisonDesign {
    /// The truck with the design's struts and controller.
    pub fn truck(&self, base: &TruckSpec) -> Result<TruckSpec> {
        let mut t = self.x.apply(base, &format!("design {}", self.name))?;
        t.control.controller = self.control.clone();
        Ok(t)
    }
}

/// What one held-out run gives.
#[derive(Clone, Debug)]
struct RunFigures {
    cabin2: f64,
    roll2: f64,
    pitch2: f64,
    floor_aw2: f64,
    floor_av2: f64,
    seat: Option<(f64, f64)>,
    stroke: [f64; 2],
    in_band: bool,
    liftoff_s: f64,
    pump_work_j: f64,
    duration_s: f64,
    distance_m: f64,
    peak_w: f64,
}

/// Runs `d` through every run of the scenario `road` (recorded, seat
/// riding, the accelerometer noise of the road seed).
fn scenario_runs(road: &RoadScenario, d: &ComparisonDesign) -> Result<Vec<RunFigures>> {
    let deg = 180.0 / std::f64::consts::PI;
    let struts = d.x.struts(&road.truck.strut);
    let mut section = road.truck.control.clone();
    section.controller = d.control.clone();
    let [lo, hi] = road.stroke_band;
    let settings = crate::comfort::ExposureSettings::default();
    let z = road.truck.cabin.seat_z_m;
    road.runs()
        .enumerate()
        .map(|(c, (_, profile))| {
            let prepared =
                Prepared::from_model(road.model(c, &struts))?.with_seat(road.truck.seat.as_ref());
            let run = prepared.run_recorded_controlled(
                &road.road,
                profile,
                road.scenario.dt_s,
                1.0,
                &section,
                road.scenario.road_seed,
            )?;
            let st = &run.stats;
            let floor = SeatAxes::from_series(&run.series, z).evaluate(&settings)?;
            let seat = SeatAxes::at_pan(&run.series, z)
                .map(|a| a.evaluate(&settings))
                .transpose()?
                .map(|e| (e.axes[2].a_w_mps2.powi(2), e.a_v_mps2.powi(2)));
            let smax = st
                .stroke_max
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max);
            let smin = st.stroke_min.iter().copied().fold(f64::INFINITY, f64::min);
            let ctl = run.control.clone().unwrap_or_default();
            Ok(RunFigures {
                cabin2: st.cabin_accel_rms().powi(2),
                roll2: (st.dof_rms(4) * deg).powi(2),
                pitch2: (st.dof_rms(5) * deg).powi(2),
                floor_aw2: floor.axes[2].a_w_mps2.powi(2),
                floor_av2: floor.a_v_mps2.powi(2),
                seat,
                stroke: [smin, smax],
                in_band: smin >= lo && smax <= hi,
                liftoff_s: st.liftoff.iter().sum(),
                pump_work_j: ctl.pump_work_j.map_or(0.0, |w| w.iter().sum()),
                duration_s: st.duration,
                distance_m: profile.total_distance(),
                peak_w: ctl.peak_truck_power_w.unwrap_or(0.0),
            })
        })
        .collect()
}

/// The held-out figures of `designs` on `holdout`'s roads, the roads
/// built one at a time (a stop asked for ends the stage).
pub fn held_out(
    truck: &TruckSpec,
    holdout: &ScenarioSpec,
    designs: &[ComparisonDesign],
) -> Result<Vec<ComparedDesign>> {
    let scenarios = holdout.set.scenarios();
    let jobs: Vec<(usize, usize)> = (0..scenarios.len())
        .flat_map(|s| (0..designs.len()).map(move |d| (s, d)))
        .collect();
    let results: Vec<Vec<RunFigures>> = jobs
        .par_iter()
        .map(|&(s, d)| {
            if crate::stop::requested() {
                return Err(Error::Interrupted("the controlled comparison".into()));
            }
            let road = RoadScenario::new(truck, &scenarios[s])?;
            scenario_runs(&road, &designs[d])
        })
        .collect::<Result<_>>()?;
    Ok(designs
        .iter()
        .enumerate()
        .map(|(d, des)| {
            let per: Vec<&Vec<RunFigures>> = jobs
                .iter()
                .zip(&results)
                .filter(|(j, _)| j.1 == d)
                .map(|(_, r)| r)
                .collect();
            let runs: Vec<&RunFigures> = per.iter().flat_map(|r| r.iter()).collect();
            let n = runs.len().max(1) as f64;
            let rms = |f: &dyn Fn(&RunFigures) -> f64| {
                (runs.iter().map(|r| f(r)).sum::<f64>() / n).sqrt()
            };
            let seat: Option<Vec<(f64, f64)>> = runs.iter().map(|r| r.seat).collect();
            let work: f64 = runs.iter().map(|r| r.pump_work_j).sum();
            let time: f64 = runs.iter().map(|r| r.duration_s).sum();
            let km: f64 = runs.iter().map(|r| r.distance_m).sum::<f64>() / 1e3;
            ComparedDesign {
                name: des.name.clone(),
                x: des.x,
                control: des.control.clone(),
                scenarios: per.len(),
                runs: runs.len(),
                cabin_rms_mps2: rms(&|r| r.cabin2),
                floor_a_w_mps2: rms(&|r| r.floor_aw2),
                floor_a_v_mps2: rms(&|r| r.floor_av2),
                seat_a_w_mps2: seat
                    .as_ref()
                    .map(|s| (s.iter().map(|v| v.0).sum::<f64>() / n).sqrt()),
                seat_a_v_mps2: seat
                    .as_ref()
                    .map(|s| (s.iter().map(|v| v.1).sum::<f64>() / n).sqrt()),
                roll_rms_deg: rms(&|r| r.roll2),
                pitch_rms_deg: rms(&|r| r.pitch2),
                stroke_max_mm: runs
                    .iter()
                    .map(|r| r.stroke[1] * 1e3)
                    .fold(f64::NEG_INFINITY, f64::max),
                stroke_min_mm: runs
                    .iter()
                    .map(|r| r.stroke[0] * 1e3)
                    .fold(f64::INFINITY, f64::min),
                roads_in_band: per.iter().filter(|r| r.iter().all(|f| f.in_band)).count(),
                liftoff_s_per_road: runs.iter().map(|r| r.liftoff_s).sum::<f64>()
                    / per.len().max(1) as f64,
                mean_power_kw: if time > 0.0 { work / time / 1e3 } else { 0.0 },
                peak_power_kw: runs.iter().map(|r| r.peak_w).fold(0.0, f64::max) / 1e3,
                energy_kwh_per_km: if km > 0.0 { work / 3.6e6 / km } else { 0.0 },
            }
        })
        .collect())
}

/// The exposure map of the compared designs (bump stops at the band's
/// top, as the optimisation judged them): the default grid, or with the
/// quick budget classes C and D at 10 and 20 km/h, seed 1 of
/// [`QUICK_EXPOSURE_DURATION_S`].
pub fn exposure_spec(
    truck: &TruckSpec,
    designs: &[ComparisonDesign],
    quick: bool,
) -> Result<SweepSpec> {
    let ds = designs
        .iter()
        .map(|d| Ok(SweepDesign::at_band_stops(&d.name, d.truck(truck)?)))
        .collect::<Result<Vec<_>>>()?;
    let mut spec = SweepSpec::default_grid(ds);
    if quick {
        spec.levels = vec![
            RoadLevel::Class(Iso8608Class::C),
            RoadLevel::Class(ANSWER_CLASS),
        ];
        spec.speeds_kmh = vec![10.0, ANSWER_SPEED_KMH];
        spec.seeds = vec![1];
        spec.duration_s = QUICK_EXPOSURE_DURATION_S;
    }
    Ok(spec)
}

/// The road-limit search of the exposure answer: at 20 km/h, 8 h and
/// 12 h, the map's seeds and duration.
pub fn answer_advise_spec(map: &SweepSpec) -> AdviseSpec {
    let mut spec = AdviseSpec::new(map.designs.clone());
    spec.speeds_kmh = vec![ANSWER_SPEED_KMH];
    spec.classes = vec![];
    spec.shifts_h = ANSWER_SHIFTS_H.to_vec();
    spec.seeds = map.seeds.clone();
    spec.duration_s = map.duration_s;
    spec
}

/// The rows of the exposure answer from the map's cells and the limits.
fn answer_rows(
    cells: &[Cell],
    limits: &[RoadLimit],
    designs: &[ComparisonDesign],
) -> Vec<ExposureRow> {
    let class = format!("class {}", ANSWER_CLASS.letter());
    let mut rows = vec![];
    for d in designs {
        for load in ["empty", "loaded"] {
            let Some(cell) = cells.iter().find(|c| {
                c.design == d.name
                    && c.load == load
                    && c.road == class
                    && (c.speed_kmh - ANSWER_SPEED_KMH).abs() < 1e-9
            }) else {
                continue;
            };
            let mut positions = vec![(Position::Floor, cell.hours_to_hgcz_lower)];
            if let Some(p) = &cell.seat_pan {
                positions.push((Position::Seat, p.hours_to_hgcz_lower));
            }
            for (position, h) in positions {
                let limits = ANSWER_SHIFTS_H
                    .iter()
                    .filter_map(|&shift| {
                        limits
                            .iter()
                            .find(|l| {
                                l.design == d.name
                                    && l.load == load
                                    && l.position == position
                                    && l.shift_h == shift
                            })
                            .map(|l| LimitCell {
                                shift_h: shift,
                                status: l.status,
                                g_d_n0_m3: l.g_d_n0_m3,
                                iri_m_per_km: l.iri_m_per_km,
                                class: l.class,
                            })
                    })
                    .collect();
                rows.push(ExposureRow {
                    design: d.name.clone(),
                    load: load.to_string(),
                    position,
                    hours_class_d_20kmh: h,
                    limits,
                });
            }
        }
    }
    rows
}

/// The active run's feasible designs from its `evaluations.csv`: how many,
/// and the non-dominated ones in cabin acceleration and mean power.
pub fn active_front(evaluations: &Path) -> Result<(usize, Vec<FrontPoint>)> {
    let text = std::fs::read_to_string(evaluations).map_err(|e| Error::io(evaluations, e))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| Error::Parse {
                file: evaluations.display().to_string(),
                message: format!("no column `{name}` (not the evaluations of an active run)"),
            })
    };
    let (c, p, f) = (
        col("cabin_accel_rms_mps2")?,
        col("mean_power_kw")?,
        col("feasible")?,
    );
    let mut points: Vec<FrontPoint> = lines
        .filter(|l| !l.trim().is_empty())
        .filter_map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            if v.get(f)?.trim() != "1" {
                return None;
            }
            Some(FrontPoint {
                cabin_accel_rms_mps2: v.get(c)?.parse().ok()?,
                mean_power_kw: v.get(p)?.parse().ok()?,
            })
        })
        .collect();
    let feasible = points.len();
    points.sort_by(|a, b| {
        a.mean_power_kw
            .total_cmp(&b.mean_power_kw)
            .then(a.cabin_accel_rms_mps2.total_cmp(&b.cabin_accel_rms_mps2))
    });
    let mut front: Vec<FrontPoint> = vec![];
    for q in points {
        if front
            .last()
            .is_none_or(|l| q.cabin_accel_rms_mps2 < l.cabin_accel_rms_mps2)
        {
            front.push(q);
        }
    }
    Ok((feasible, front))
}

/// A few seconds of the controller's signals of `d` in the loaded run of
/// the first held-out road; `None` for passive struts.
fn signals(
    truck: &TruckSpec,
    holdout: &ScenarioSpec,
    d: &ComparisonDesign,
) -> Result<Option<ControlSignals>> {
    if d.control == ControlDesign::Passive {
        return Ok(None);
    }
    let scenarios = holdout.set.scenarios();
    let Some(sc) = scenarios.first() else {
        return Ok(None);
    };
    let road = RoadScenario::new(truck, sc)?;
    let Some((c, (case, profile))) = road
        .runs()
        .enumerate()
        .find(|(_, (case, _))| case.load == crate::input::load::LoadCase::Loaded)
        .or_else(|| road.runs().enumerate().next())
    else {
        return Ok(None);
    };
    let struts = d.x.struts(&road.truck.strut);
    let mut section = road.truck.control.clone();
    section.controller = d.control.clone();
    let dt = road.scenario.dt_s;
    let prepared = Prepared::from_model(road.model(c, &struts))?;
    let run =
        prepared.run_recorded_controlled(&road.road, profile, dt, 1.0, &section, sc.road_seed)?;
    let Some(trace) = run.trace else {
        return Ok(None);
    };
    let every = ((1.0 / (TRACE_HZ * dt)).round() as usize).max(1);
    let first = (TRACE_START_S / dt).round() as usize;
    let last = ((TRACE_START_S + TRACE_LENGTH_S) / dt).round() as usize;
    let rows: Vec<(f64, &crate::control::lanes::TraceRow)> = trace
        .rows
        .iter()
        .enumerate()
        .filter(|(i, _)| *i >= first && *i <= last && (i - first).is_multiple_of(every))
        .map(|(i, r)| (i as f64 * dt, r))
        .collect();
    let semi = matches!(d.control, ControlDesign::SemiActive(_));
    let value = |r: &crate::control::lanes::TraceRow, j: usize| {
        if semi {
            r.valve_area_m2[j] * 1e6
        } else {
            r.flow_m3_per_s[j] * 1e3
        }
    };
    Ok(Some(ControlSignals {
        design: d.name.clone(),
        run: format!(
            "{} at {:.0} km/h, held-out road seed {}",
            case.load, case.speed_kmh, sc.road_seed
        ),
        signal_label: if semi { "Valve area" } else { "Pump flow" }.into(),
        signal_unit: if semi { "mm²" } else { "L/s" }.into(),
        time_s: to_f32(rows.iter().map(|r| r.0)),
        stroke_rate_mps: [0, 2].map(|j| to_f32(rows.iter().map(|r| r.1.stroke_rate_mps[j]))),
        signal: [0, 2].map(|j| to_f32(rows.iter().map(|r| value(r.1, j)))),
    }))
}

/// Everything the comparison stage is given.
pub struct ComparisonInputs<'a> {
    /// The study's truck.
    pub truck: &'a TruckSpec,
    /// How the truck is named in the saved files.
    pub truck_label: &'a str,
    /// The held-out roads (the training set's runs on the held-out seeds).
    pub holdout: ScenarioSpec,
    /// Passive O, semi-active O, active O, as the runs found them.
    pub designs: Vec<ComparisonDesign>,
    /// The active run's directory (its `evaluations.csv`, `keypoints.json`).
    pub active_dir: &'a Path,
    /// The active run's power limit (kW).
    pub max_power_kw: Option<f64>,
    /// The quick budget.
    pub quick: bool,
}

/// Runs the comparison and writes `control/comparison.json` and
/// `control/sweep.json` under `dir`.
pub fn run_comparison(inp: &ComparisonInputs, dir: &Path) -> Result<ControlComparison> {
    let truck = inp.truck;
    let designs = held_out(truck, &inp.holdout, &inp.designs)?;
    let map = exposure_spec(truck, &inp.designs, inp.quick)?;
    let cells = sweep(&map, &|| {})?;
    let limits = advise(&answer_advise_spec(&map), inp.truck_label, &|| {})?;
    let rows = answer_rows(&cells, &limits.road_limits, &inp.designs);
    let evaluations = inp.active_dir.join("evaluations.csv");
    let (active_feasible, front) = if evaluations.exists() {
        active_front(&evaluations)?
    } else {
        (0, vec![])
    };
    let active_o = read_active_o(&inp.active_dir.join("keypoints.json"));
    let signals = inp
        .designs
        .iter()
        .map(|d| signals(truck, &inp.holdout, d))
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .flatten()
        .collect();
    let out = dir.join(files::CONTROL_DIR);
    let report = SweepReport {
        haulride_version: env!("CARGO_PKG_VERSION").to_string(),
        truck: inp.truck_label.to_string(),
        seeds: map.seeds.clone(),
        duration_s: map.duration_s,
        exposure_h: map.exposure.daily_exposure_h,
        cells,
    };
    write_json(out.join(files::CONTROL_SWEEP_JSON), &report)?;
    let comparison = ControlComparison {
        holdout_seeds: inp.holdout.set.seeds.clone(),
        stroke_band_mm: truck.optimisation.stroke_mm,
        max_power_kw: inp.max_power_kw,
        designs,
        exposure: ExposureAnswer {
            seeds: map.seeds.clone(),
            duration_s: map.duration_s,
            advise_runs: limits.runs,
            rows,
        },
        active_feasible,
        active_front: front,
        active_o,
        signals,
    };
    write_json(out.join(files::COMPARISON_JSON), &comparison)?;
    Ok(comparison)
}

/// Point O of the active run's `keypoints.json`: its training cabin
/// objective and mean power.
fn read_active_o(path: &Path) -> Option<FrontPoint> {
    let text = std::fs::read_to_string(path).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let o = v.get("O")?;
    Some(FrontPoint {
        cabin_accel_rms_mps2: o.get("cabin_accel_rms_mps2")?.as_f64()?,
        mean_power_kw: o.get("mean_power_kw")?.as_f64()?,
    })
}
