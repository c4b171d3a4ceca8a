//! Held-out validation: the key designs re-run on roads the optimiser never
//! saw (seeds disjoint from the training seeds), summarised per objective
//! (mean, standard deviation, min, max), with the share of scenarios on
//! which every strut stays in the stroke band and the worst excursion.

use super::evaluator::Evaluator;
use super::outcome::{DesignOutcome, ScenarioValue};
use super::problem::OBJECTIVE_NAMES;
use super::scenario_set::ScenarioLabel;
use super::spec::ScenarioSpec;
use crate::error::Result;
use crate::input::design::Design;
use crate::input::seeds::SeedList;
use crate::input::truck::TruckSpec;
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// Mean, sample standard deviation (`n - 1`; 0 for one value), min and max
/// of one objective over the scenarios that ran.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObjectiveStats {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl ObjectiveStats {
    /// The statistics of `values` (all zero for none).
    pub fn of(values: &[f64]) -> ObjectiveStats {
        if values.is_empty() {
            return ObjectiveStats {
                mean: 0.0,
                sd: 0.0,
                min: 0.0,
                max: 0.0,
            };
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let sd = if values.len() > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        ObjectiveStats {
            mean,
            sd,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

/// One design on one scenario (a row of the held-out table).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadRow {
    /// Road seed.
    pub seed: u64,
    /// Road level `G_d(n0)` (m^3).
    pub gd0_m3: f64,
    /// Run group index.
    pub group: usize,
    /// Objective 1 (m/s^2); `None` when the run failed.
    pub cabin_accel_rms_mps2: Option<f64>,
    /// Objective 2 (deg).
    pub chassis_roll_rms_deg: Option<f64>,
    /// Objective 3 (deg).
    pub chassis_pitch_rms_deg: Option<f64>,
    /// `[max front, max rear, min front, min rear]` stroke (mm).
    pub strokes_mm: [Option<f64>; 4],
    /// Every strut stayed in the stroke band.
    pub in_band: bool,
    /// Largest excursion outside the band (mm; negative: least clearance).
    pub worst_excursion_mm: Option<f64>,
}

impl RoadRow {
    /// The three objectives (`None` where the run failed).
    pub fn objectives(&self) -> [Option<f64>; 3] {
        [
            self.cabin_accel_rms_mps2,
            self.chassis_roll_rms_deg,
            self.chassis_pitch_rms_deg,
        ]
    }
}

/// A design over a set of roads: the `holdout` (and `training`) object of
/// `keypoints.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadSummary {
    /// Road seeds.
    pub seeds: SeedList,
    /// Number of scenarios (seeds x levels x run groups).
    pub scenarios: usize,
    /// Objective 1 over the scenarios.
    pub cabin_accel_rms_mps2: ObjectiveStats,
    /// Objective 2.
    pub chassis_roll_rms_deg: ObjectiveStats,
    /// Objective 3.
    pub chassis_pitch_rms_deg: ObjectiveStats,
    /// Scenarios on which the design could not be simulated.
    pub failed: usize,
    /// Scenarios on which every strut stayed in the band.
    pub in_band: usize,
    /// `in_band / scenarios`.
    pub feasible_fraction: f64,
    /// Largest excursion outside the band over the scenarios that ran (mm;
    /// negative: the least clearance).
    pub worst_excursion_mm: f64,
    /// One row per scenario, in the set's order.
    pub per_scenario: Vec<RoadRow>,
    /// A controlled design's tyre lift-off and pump power over the
    /// scenarios that ran; absent for a passive design.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<ControlSummary>,
    /// The seat's travel over the scenarios that ran, when objective 1 is
    /// taken at the seat pan; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat: Option<SeatSummary>,
}

/// The seat's travel over a set of roads (the `seat` object of a
/// `holdout` or `training` summary of a seat-pan study).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatSummary {
    /// Travel used per scenario (mm).
    pub travel_used_mm: ObjectiveStats,
    /// Penetration into the end-stop bumpers per scenario (mm).
    pub stop_penetration_mm: ObjectiveStats,
    /// Scenarios on which the seat never reached a bumper.
    pub off_stops: usize,
}

impl SeatSummary {
    /// The summary of a design's seated scenario values; `None` when
    /// none carries a seat.
    pub fn of(scenarios: &[Option<ScenarioValue>]) -> Option<SeatSummary> {
        let values: Vec<_> = scenarios
            .iter()
            .flatten()
            .filter(|s| s.failure.is_none())
            .filter_map(|s| s.seat)
            .collect();
        if values.is_empty() {
            return None;
        }
        let of = |f: &dyn Fn(&super::outcome::SeatValue) -> f64| {
            ObjectiveStats::of(&values.iter().map(f).collect::<Vec<_>>())
        };
        Some(SeatSummary {
            travel_used_mm: of(&|v| v.travel_used_mm),
            stop_penetration_mm: of(&|v| v.stop_penetration_mm),
            off_stops: values
                .iter()
                .filter(|v| v.stop_penetration_mm <= 0.0)
                .count(),
        })
    }
}

/// A controlled design's tyre lift-off and pump power over a set of roads
/// (the `control` object of a `holdout` or `training` summary).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlSummary {
    /// Tyre lift-off time per scenario (s; the six tyres and both runs).
    pub tyre_liftoff_s: ObjectiveStats,
    /// Mean pump power of the truck per scenario (kW).
    pub mean_power_kw: ObjectiveStats,
}

impl ControlSummary {
    /// The summary of a design's controlled scenario values; `None` when
    /// no scenario carries them (a passive design).
    pub fn of(scenarios: &[Option<ScenarioValue>]) -> Option<ControlSummary> {
        let values: Vec<_> = scenarios
            .iter()
            .flatten()
            .filter(|s| s.failure.is_none())
            .filter_map(|s| s.control)
            .collect();
        if values.is_empty() {
            return None;
        }
        let of = |f: &dyn Fn(&super::outcome::ControlValue) -> f64| {
            ObjectiveStats::of(&values.iter().map(f).collect::<Vec<_>>())
        };
        Some(ControlSummary {
            tyre_liftoff_s: of(&|v| v.liftoff_s),
            mean_power_kw: of(&|v| v.mean_power_kw),
        })
    }
}

impl RoadSummary {
    /// Statistics of objective `i` (0 cabin, 1 roll, 2 pitch).
    pub fn objective(&self, i: usize) -> &ObjectiveStats {
        match i {
            0 => &self.cabin_accel_rms_mps2,
            1 => &self.chassis_roll_rms_deg,
            _ => &self.chassis_pitch_rms_deg,
        }
    }

    /// Summarises an outcome evaluated without racing on `ev`'s scenarios.
    pub fn of(ev: &Evaluator, o: &DesignOutcome) -> RoadSummary {
        RoadSummary::of_values(
            &ev.spec().set.seeds,
            ev.labels(),
            ev.stroke_band_mm(),
            &o.scenarios,
        )
    }

    /// Summarises the values of one design on the scenarios `labels` of
    /// the roads `seeds` (`None`: not run), stroke band `band_mm`.
    fn of_values(
        seeds: &SeedList,
        labels: &[ScenarioLabel],
        band: [f64; 2],
        scenarios: &[Option<ScenarioValue>],
    ) -> RoadSummary {
        let fin = |v: f64| v.is_finite().then_some(v);
        let rows: Vec<RoadRow> = labels
            .iter()
            .zip(scenarios)
            .filter_map(|(l, s)| {
                let s = s.as_ref()?;
                let failed = s.failure.is_some();
                let obj = |i: usize| if failed { None } else { fin(s.objectives[i]) };
                Some(RoadRow {
                    seed: l.seed,
                    gd0_m3: l.gd0_m3,
                    group: l.group,
                    cabin_accel_rms_mps2: obj(0),
                    chassis_roll_rms_deg: obj(1),
                    chassis_pitch_rms_deg: obj(2),
                    strokes_mm: s.strokes_mm.map(fin),
                    in_band: s.in_band(),
                    worst_excursion_mm: fin(s.worst_excursion_mm(band)),
                })
            })
            .collect();
        let stats = |i: usize| {
            let v: Vec<f64> = rows.iter().filter_map(|r| r.objectives()[i]).collect();
            ObjectiveStats::of(&v)
        };
        let in_band = rows.iter().filter(|r| r.in_band).count();
        RoadSummary {
            seeds: seeds.clone(),
            scenarios: rows.len(),
            cabin_accel_rms_mps2: stats(0),
            chassis_roll_rms_deg: stats(1),
            chassis_pitch_rms_deg: stats(2),
            failed: rows.iter().filter(|r| r.objectives()[0].is_none()).count(),
            in_band,
            feasible_fraction: in_band as f64 / rows.len().max(1) as f64,
            worst_excursion_mm: rows
                .iter()
                .filter_map(|r| r.worst_excursion_mm)
                .fold(f64::NEG_INFINITY, f64::max),
            per_scenario: rows,
            control: ControlSummary::of(scenarios),
            seat: SeatSummary::of(scenarios),
        }
    }
}

/// Runs `designs` on every scenario of `spec` (without racing) and
/// summarises each. The scenarios' road inputs are streamed
/// ([`Evaluator::streamed`]): the memory does not grow with the number of
/// roads.
pub fn road_summaries(
    truck: &TruckSpec,
    spec: &ScenarioSpec,
    designs: &[Design],
) -> Result<Vec<RoadSummary>> {
    spec.validate("scenario set")?;
    // The roads a few at a time (one per thread), each batch's roads and
    // road inputs dropped before the next: seeds are the outermost nesting
    // of the set's order, so the batches' scenarios follow one another in
    // that order.
    let seeds = spec.set.seeds.to_vec();
    let per_batch = rayon::current_num_threads().max(1);
    let mut values: Vec<Vec<Option<ScenarioValue>>> = vec![vec![]; designs.len()];
    let mut band = [f64::NAN; 2];
    for batch in seeds.chunks(per_batch) {
        let batch = SeedList::new(batch.to_vec(), "held-out roads", "seeds")?;
        let part = ScenarioSpec {
            set: spec.set.with_seeds(batch),
            ..spec.clone()
        };
        let ev = Evaluator::new(truck, &part)?.streamed();
        band = ev.stroke_band_mm();
        let outcomes = ev.evaluate_stoppable(designs, "the held-out validation")?;
        for (v, o) in values.iter_mut().zip(outcomes) {
            v.extend(o.scenarios);
        }
    }
    let labels = spec.set.labels();
    Ok(values
        .iter()
        .map(|v| RoadSummary::of_values(&spec.set.seeds, &labels, band, v))
        .collect())
}

/// A key point on its training scenarios and on the held-out roads.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PointRoads {
    /// `R`, `O`, `A`, `B` or `C`.
    pub point: String,
    /// On the training scenarios.
    pub training: RoadSummary,
    /// On the held-out roads.
    pub holdout: RoadSummary,
}

/// Adds `training` and `holdout` to each key point of a `keypoints.json`
/// value.
pub fn attach_roads(json: &mut serde_json::Value, roads: &[PointRoads]) {
    for p in roads {
        if let Some(obj) = json.get_mut(&p.point).and_then(|v| v.as_object_mut()) {
            obj.insert(
                "training".into(),
                serde_json::to_value(&p.training).unwrap_or_default(),
            );
            obj.insert(
                "holdout".into(),
                serde_json::to_value(&p.holdout).unwrap_or_default(),
            );
        }
    }
}

/// Reads the `holdout` (or `training`, by `key`) object of key point
/// `point` back from a `keypoints.json` value.
pub fn point_roads(json: &serde_json::Value, point: &str, key: &str) -> Option<RoadSummary> {
    serde_json::from_value(json.get(point)?.get(key)?.clone()).ok()
}

/// `mean ± sd` with `digits` decimals.
pub fn mean_sd(s: &ObjectiveStats, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", s.mean, s.sd)
}

/// The held-out section of `keypoints.md` (and of the CLI summary):
/// training value, held-out mean ± sd and range of each objective, the
/// share of held-out scenarios in the band and the worst excursion.
pub fn roads_markdown(
    roads: &[PointRoads],
    training_values: &[(String, [f64; 3])],
    band_mm: [f64; 2],
    aggregate: &str,
) -> String {
    let mut s = String::new();
    let Some(first) = roads.first() else {
        return s;
    };
    let _ = writeln!(
        s,
        "\n## Held-out roads: does the answer hold on other roads?\n"
    );
    let _ =
        writeln!(
        s,
        "Training: {} scenario{} (seeds {}), objectives aggregated by {aggregate}. Held-out: {} \
         scenario{} on seeds {}, never seen by the optimiser, the same runs. In band: share of \
         held-out scenarios on which every strut stays in the {:.0}-{:.0} mm band; worst \
         excursion: the largest stroke outside the band (negative: the least clearance).\n",
        first.training.scenarios,
        if first.training.scenarios == 1 { "" } else { "s" },
        first.training.seeds.text(),
        first.holdout.scenarios,
        if first.holdout.scenarios == 1 { "" } else { "s" },
        first.holdout.seeds.text(),
        band_mm[0],
        band_mm[1]
    );
    let _ = writeln!(
        s,
        "| Point | Cabin (m/s^2) training | held-out mean ± sd | Roll (deg) training | held-out \
         mean ± sd | Pitch (deg) training | held-out mean ± sd | In band (held-out) | Worst \
         excursion (mm) |"
    );
    let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for p in roads {
        let train = training_values
            .iter()
            .find(|(n, _)| *n == p.point)
            .map(|t| t.1)
            .unwrap_or([f64::NAN; 3]);
        let h = &p.holdout;
        let _ = writeln!(
            s,
            "| {} | {:.3} | {} | {:.3} | {} | {:.3} | {} | {}/{} | {:+.1} |",
            p.point,
            train[0],
            mean_sd(h.objective(0), 3),
            train[1],
            mean_sd(h.objective(1), 3),
            train[2],
            mean_sd(h.objective(2), 3),
            h.in_band,
            h.scenarios,
            h.worst_excursion_mm
        );
    }
    let names = OBJECTIVE_NAMES;
    let _ = writeln!(
        s,
        "\nRanges over the held-out scenarios (min-max): {}",
        roads
            .iter()
            .map(|p| {
                let r: Vec<String> = (0..3)
                    .map(|i| {
                        let o = p.holdout.objective(i);
                        format!("{} {:.3}-{:.3}", names[i], o.min, o.max)
                    })
                    .collect();
                format!("{}: {}", p.point, r.join(", "))
            })
            .collect::<Vec<_>>()
            .join("; ")
    );
    s
}
