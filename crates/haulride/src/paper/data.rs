//! The saved results of a study: everything its figures and report are made
//! from, as JSON (and the optimiser's CSV) files in the output directory, so
//! that `haulride report --from DIR` rebuilds the report without running
//! anything.
//!
//! Time histories are stored as `f32` rounded to six significant digits
//! (plenty for drawing, and a short file);
//! every other number as `f64`. Reading a file back gives exactly the values
//! written, so a report built from the files is byte for byte the report
//! built at the end of the study.

use crate::error::Result;
use crate::input::design::Design;
use crate::paper::validation::ValidationCase;
use crate::tuning::{ScenarioSpec, TuningScenario};
use haulride_optim::runner::{HistoryRow, RunSummary};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// File names inside a study's output directory.
pub mod files {
    /// Run metadata ([`super::StudyMeta`]).
    pub const META: &str = "study.json";
    /// Validation table ([`super::ValidationResults`]).
    pub const VALIDATION: &str = "validation.json";
    /// Validation time histories ([`super::ValidationSeries`]).
    pub const VALIDATION_SERIES: &str = "validation_series.json";
    /// Road spectrum ([`super::RoadSpectrum`]).
    pub const ROAD_PSD: &str = "road_psd.json";
    /// R and O time histories ([`super::DesignRuns`]).
    pub const DESIGN_SERIES: &str = "design_series.json";
    /// Strut characteristics ([`super::StrutCurves`]).
    pub const STRUTS: &str = "struts.json";
    /// Whole-body vibration ([`super::WbvRow`] list).
    pub const WBV: &str = "wbv.json";
    /// The exposure map's directory (the outputs of `haulride sweep`).
    pub const EXPOSURE_DIR: &str = "exposure";
    /// The exposure map's cells under [`EXPOSURE_DIR`]
    /// ([`crate::exposure::SweepReport`]).
    pub const SWEEP_JSON: &str = "sweep.json";
    /// The same cells as CSV under [`EXPOSURE_DIR`].
    pub const SWEEP_CSV: &str = "sweep.csv";
    /// What keeps a shift within the limit, under [`EXPOSURE_DIR`]
    /// ([`crate::exposure::advise::AdviseReport`]).
    pub const ADVISE_JSON: &str = "advise.json";
    /// The optimiser's directory (the outputs of `haulride optimize`).
    pub const OPTIMIZE_DIR: &str = "optimize";
    /// The settings a study started with, written before its first stage
    /// ([`crate::paper::pipeline::StudyStart`]): what `--resume` continues
    /// from when the study stopped before its first checkpoint.
    pub const START: &str = "optimize/start.json";
    /// The semi-active optimisation's directory of `study --control` (the
    /// outputs of `haulride optimize --control semi-active`).
    pub const SEMI_ACTIVE_DIR: &str = "optimize-semi-active";
    /// The active optimisation's directory of `study --control`.
    pub const ACTIVE_DIR: &str = "optimize-active";
    /// The controlled comparison's directory of `study --control`.
    pub const CONTROL_DIR: &str = "control";
    /// Passive, semi-active and active O compared, under [`CONTROL_DIR`]
    /// ([`crate::paper::control_stages::ControlComparison`]).
    pub const COMPARISON_JSON: &str = "comparison.json";
    /// The exposure map of the three O's under [`CONTROL_DIR`]
    /// ([`crate::exposure::SweepReport`]).
    pub const CONTROL_SWEEP_JSON: &str = "sweep.json";
    /// The figures' directory.
    pub const FIGURES_DIR: &str = "figures";
    /// The report.
    pub const REPORT: &str = "report.html";
}

/// Wall time of the study's computing stages (s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StageTimes {
    /// Validation runs (Table 3 and the time histories).
    pub validation_s: f64,
    /// The optimisation.
    pub optimisation_s: f64,
    /// R and O runs, strut characteristics, whole-body vibration.
    pub designs_s: f64,
    /// The exposure map (absent in studies made before it: 0).
    #[serde(default)]
    pub exposure_s: f64,
    /// The road and speed limits (absent in studies made before them: 0).
    #[serde(default)]
    pub advise_s: f64,
    /// The semi-active and active optimisations of `study --control` (0
    /// without them).
    #[serde(default)]
    pub control_optimisation_s: f64,
    /// The controlled comparison of `study --control` (0 without it).
    #[serde(default)]
    pub comparison_s: f64,
    /// All of them.
    pub total_s: f64,
}

/// What was run, with what, and how long it took (`study.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StudyMeta {
    /// haulride version that ran the study.
    pub haulride_version: String,
    /// Truck name.
    pub truck: String,
    /// Where the truck came from (file or built-in preset).
    pub truck_source: String,
    /// `quick` or `paper`.
    pub budget: String,
    /// The optimisation scenario (of a robust study: its first).
    pub scenario: TuningScenario,
    /// The training scenario set of a robust study (absent: the paper's
    /// single road).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust: Option<ScenarioSpec>,
    /// Stroke band every strut must stay in (mm).
    pub stroke_band_mm: [f64; 2],
    /// Bounds of the eight parameters (order of [`crate::input::design::DESIGN_KEYS`]).
    pub bounds: Vec<[f64; 2]>,
    /// Optimiser seed.
    pub optimiser_seed: u64,
    /// Population size.
    pub pop: usize,
    /// Generations (the initial population counted).
    pub gens: usize,
    /// Worker threads.
    pub threads: usize,
    /// Wall times.
    pub wall: StageTimes,
    /// Why the exposure map could not be made, if it could not (the rest
    /// of the study stands without it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub exposure_error: Option<String>,
    /// Why the road and speed limits could not be found, if they could not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub advise_error: Option<String>,
    /// The study also optimised and compared controlled struts
    /// (`study --control`).
    #[serde(default)]
    pub control: bool,
    /// Why the controlled comparison could not be made, if it could not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comparison_error: Option<String>,
    /// FNV-1a 64 digest of every result file the study wrote, by its path
    /// in the study's folder (`/`-separated): a report is built only from
    /// these files as they were written ([`RESULT_FILES`]).
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub result_digests: std::collections::BTreeMap<String, String>,
}

/// The result files of a study that its report reads, by their path in
/// the study's folder; `keypoints.json`, the exposure map's files and
/// `advise.json` are there when the study made them.
pub const RESULT_FILES: [&str; 25] = [
    "validation.json",
    "validation_series.json",
    "road_psd.json",
    "design_series.json",
    "struts.json",
    "wbv.json",
    "optimize/pareto.csv",
    "optimize/history.csv",
    "optimize/evaluations.csv",
    "optimize/run.json",
    "optimize/keypoints.json",
    "optimize/keypoints.md",
    "exposure/sweep.json",
    "exposure/sweep.csv",
    "exposure/advise.json",
    "optimize-semi-active/pareto.csv",
    "optimize-semi-active/evaluations.csv",
    "optimize-semi-active/run.json",
    "optimize-semi-active/keypoints.json",
    "optimize-active/pareto.csv",
    "optimize-active/evaluations.csv",
    "optimize-active/run.json",
    "optimize-active/keypoints.json",
    "control/comparison.json",
    "control/sweep.json",
];

/// The digests of the [`RESULT_FILES`] present in `dir`.
pub fn result_digests(dir: &Path) -> Result<std::collections::BTreeMap<String, String>> {
    let mut out = std::collections::BTreeMap::new();
    for name in RESULT_FILES {
        let p = dir.join(name);
        match std::fs::read(&p) {
            Ok(bytes) => {
                out.insert(
                    name.to_string(),
                    haulride_io::digest_text(haulride_io::fnv1a64(&bytes)),
                );
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(crate::error::Error::io(&p, e)),
        }
    }
    Ok(out)
}

/// The validation table (`validation.json`), the layout of
/// `haulride validate --json` for one seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationResults {
    /// Road seed.
    pub seeds: Vec<u64>,
    /// Duration of each run (s).
    pub duration_s: f64,
    /// Road level `G_d(n0)` (m^3).
    pub road_gd0_m3: f64,
    /// Empty and loaded.
    pub cases: Vec<ValidationCase>,
}

/// Time histories of one validation run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationRun {
    /// `empty` or `loaded`.
    pub load: String,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// Output times (s).
    pub time_s: Vec<f32>,
    /// Road height under the tyres `[FL, FR, RL, RR]` (mm), for the first
    /// `road_window_s` seconds only.
    pub road_mm: [Vec<f32>; 4],
    /// Gas pressure `[FL, FR, RL, RR]` (kPa), whole run.
    pub gas_pressure_kpa: [Vec<f32>; 4],
}

/// The validation runs' time histories (`validation_series.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationSeries {
    /// Sampling rate of the stored histories (Hz).
    pub output_hz: f64,
    /// Length of the stored road histories (s).
    pub road_window_s: f64,
    /// Empty and loaded.
    pub runs: Vec<ValidationRun>,
}

/// Welch PSD of the study's road (`road_psd.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadSpectrum {
    /// Target level `G_d(n0)` (m^3).
    pub gd0_m3: f64,
    /// Road seed.
    pub seed: u64,
    /// Length of the realisation (m).
    pub length_m: f64,
    /// Spatial frequencies (cycles/m), inside the generated band.
    pub n_cycles_per_m: Vec<f64>,
    /// PSD of the left track (m^3).
    pub left_m3: Vec<f64>,
    /// PSD of the right track (m^3).
    pub right_m3: Vec<f64>,
    /// `G_d(n0)` fitted to both tracks (m^3).
    pub fitted_gd0_m3: f64,
    /// ISO 8608 class of the fit.
    pub fitted_class: String,
}

/// One run of a key design through the optimisation scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignRun {
    /// `empty` or `loaded`.
    pub load: String,
    /// Cruise speed (km/h).
    pub speed_kmh: f64,
    /// Output times (s).
    pub time_s: Vec<f32>,
    /// Cabin vertical acceleration at its centre of gravity (m/s^2).
    pub cabin_accel_mps2: Vec<f32>,
    /// Chassis roll about static (deg).
    pub roll_deg: Vec<f32>,
    /// Chassis pitch about static (deg).
    pub pitch_deg: Vec<f32>,
    /// RMS of the three over this run (m/s^2, deg, deg).
    pub rms: [f64; 3],
}

/// A key design and its runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignSeries {
    /// Key point (`R` or `O`).
    pub point: String,
    /// The design.
    pub x: Design,
    /// Objectives combined over the runs, as the optimiser computes them.
    pub objectives: [f64; 3],
    /// One per scenario run.
    pub runs: Vec<DesignRun>,
}

/// R and O through the optimisation scenario (`design_series.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignRuns {
    /// Sampling rate of the stored histories (Hz).
    pub output_hz: f64,
    /// R, then O when the front is not empty.
    pub designs: Vec<DesignSeries>,
}

/// Characteristics of one axle's strut.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxleCurves {
    /// `front` or `rear`.
    pub axle: String,
    /// Stroke (mm, 0 = fully extended).
    pub stroke_mm: Vec<f64>,
    /// Gas force at that stroke (kN).
    pub gas_force_kn: Vec<f64>,
    /// Stroke velocity (m/s, compression positive).
    pub velocity_mps: Vec<f64>,
    /// Oil (damping) force at that velocity (kN).
    pub oil_force_kn: Vec<f64>,
    /// Static stroke empty and loaded (mm).
    pub static_stroke_mm: [f64; 2],
}

/// A key design's struts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignStruts {
    /// Key point (`R` or `O`).
    pub point: String,
    /// Front, rear.
    pub axles: Vec<AxleCurves>,
}

/// Strut characteristics of R and O (`struts.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrutCurves {
    /// Upper end of the stroke band (mm): the bump stops of the scenario.
    pub stroke_band_top_mm: f64,
    /// R, then O.
    pub designs: Vec<DesignStruts>,
}

/// Whole-body vibration of one run of a key design (`wbv.json` rows).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WbvRow {
    /// Key point.
    pub point: String,
    /// `empty` or `loaded`.
    pub load: String,
    /// Seat point ahead of the cabin CG (m, cabin frame).
    pub seat_x_m: f64,
    /// Seat point left of the cabin CG (m, cabin frame).
    pub seat_y_m: f64,
    /// Unweighted RMS vertical acceleration at the cabin's centre of
    /// gravity (m/s^2): the paper's measure.
    pub cabin_rms_mps2: f64,
    /// Unweighted RMS vertical acceleration at the seat point (m/s^2).
    pub seat_rms_mps2: f64,
    /// ISO 2631-1 `Wk`-weighted RMS at the seat, `a_w` (m/s^2).
    pub a_w_mps2: f64,
    /// Maximum transient vibration value (m/s^2).
    pub mtvv_mps2: f64,
    /// Vibration dose value of the run (m/s^1.75).
    pub vdv_mps175: f64,
    /// Daily exposure the zones are for (h).
    pub exposure_h: f64,
    /// Health guidance caution zone of `a_w`, in words.
    pub zone: String,
    /// Zone of the VDV carried to the daily exposure, in words.
    pub vdv_zone: String,
    /// `A(8)` (m/s^2).
    pub a8_mps2: f64,
    /// Whether the basic RMS method suffices (ISO 2631-1, 6.3.3).
    pub basic_method_sufficient: bool,
    /// The three seat axes of the same run (absent in studies made before
    /// them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_axes: Option<SeatAxesRow>,
}

/// The three seat axes of one run after ISO 2631-1 (fore-aft and lateral
/// `Wd`, vertical `Wk`; `k = 1.4, 1.4, 1`; `exposure::SeatAxes`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatAxesRow {
    /// Seat height above the cabin CG (m).
    pub seat_z_m: f64,
    /// `a_w` of `x`, `y`, `z` (m/s^2).
    pub a_w_mps2: [f64; 3],
    /// Vector sum `a_v` (8.2.3) (m/s^2).
    pub a_v_mps2: f64,
    /// Dominant axis of the health evaluation (7.2.3): `x`, `y` or `z`.
    pub dominant_axis: String,
    /// `k a_w` of the dominant axis (m/s^2).
    pub dominant_k_a_w_mps2: f64,
    /// Combined VDV `(sum k^4 VDV^4)^(1/4)` of the run (m/s^1.75).
    pub vdv_mps1_75: f64,
}

/// One row of `optimize/pareto.csv`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParetoRow {
    /// The design.
    pub x: Design,
    /// The three objectives.
    pub objectives: [f64; 3],
    /// Every further column of `pareto.csv` as (header, value), in the
    /// file's order: the four extreme strokes, and whatever else the
    /// optimiser writes.
    pub extra: Vec<(String, f64)>,
}

/// Everything a report is built from.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyData {
    /// Run metadata.
    pub meta: StudyMeta,
    /// Table 3.
    pub validation: ValidationResults,
    /// Validation time histories.
    pub validation_series: ValidationSeries,
    /// Road spectrum.
    pub road: RoadSpectrum,
    /// The final non-dominated set.
    pub pareto: Vec<ParetoRow>,
    /// Per-generation history.
    pub history: Vec<HistoryRow>,
    /// The optimiser's summary.
    pub run: RunSummary,
    /// `keypoints.json`, absent when no feasible design was found.
    pub keypoints: Option<serde_json::Value>,
    /// R and O time histories.
    pub designs: DesignRuns,
    /// Strut characteristics.
    pub struts: StrutCurves,
    /// Whole-body vibration.
    pub wbv: Vec<WbvRow>,
    /// The exposure map (`exposure/sweep.json`; absent in studies made
    /// before it).
    pub exposure: Option<crate::exposure::SweepReport>,
    /// The road and speed limits (`exposure/advise.json`; absent in
    /// studies made before them).
    pub advise: Option<crate::exposure::advise::AdviseReport>,
    /// Passive, semi-active and active O compared
    /// (`control/comparison.json`; a study with `--control` only).
    pub control: Option<crate::paper::control_stages::ControlComparison>,
    /// The exposure map of the three O's (`control/sweep.json`).
    pub control_sweep: Option<crate::exposure::SweepReport>,
}

/// Writes `value` as compact JSON (for the long time histories; the
/// small files are pretty-printed by [`haulride_io::write_json`]).
pub fn write_compact_json<T: Serialize>(path: &Path, value: &T) -> Result<()> {
    let text = serde_json::to_string(value)?;
    Ok(haulride_io::write_atomic(
        path,
        format!("{text}\n").as_bytes(),
    )?)
}

/// Converts samples to `f32` for storage, rounded to six significant
/// digits (far below a pixel; it keeps the JSON short).
pub fn to_f32(v: impl IntoIterator<Item = f64>) -> Vec<f32> {
    v.into_iter()
        .map(|x| {
            if x == 0.0 || !x.is_finite() {
                return x as f32;
            }
            let scale = 10f64.powi(5 - x.abs().log10().floor() as i32);
            ((x * scale).round() / scale) as f32
        })
        .collect()
}

/// Converts stored samples back to `f64` for drawing.
pub fn to_f64(v: &[f32]) -> Vec<f64> {
    v.iter().map(|&x| f64::from(x)).collect()
}

/// One key point read back from `keypoints.json`.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyPointValues {
    /// `R`, `E`, `O`, `A`, `B` or `C`.
    pub name: String,
    /// The design (none for E).
    pub x: Option<Design>,
    /// The three objectives.
    pub objectives: [f64; 3],
    /// `[max front, max rear, min front, min rear]` stroke (mm; none for E).
    pub strokes_mm: Option<[f64; 4]>,
}

/// The names of the key points in `keypoints.json`, in the paper's order.
pub const KEY_POINT_NAMES: [&str; 6] = ["R", "E", "O", "A", "B", "C"];

/// Key point `name` of a `keypoints.json` value, if it is there.
pub fn key_point(keypoints: &serde_json::Value, name: &str) -> Option<KeyPointValues> {
    use crate::input::design::DESIGN_KEYS;
    use crate::tuning::{OBJECTIVE_NAMES, STROKE_NAMES};
    let p = keypoints.get(name)?;
    let nums = |keys: &[&str]| -> Option<Vec<f64>> {
        keys.iter()
            .map(|k| p.get(*k).and_then(|v| v.as_f64()))
            .collect()
    };
    let objectives = nums(&OBJECTIVE_NAMES)?;
    Some(KeyPointValues {
        name: name.to_string(),
        x: nums(&DESIGN_KEYS).and_then(|v| Design::from_slice(&v)),
        objectives: std::array::from_fn(|i| objectives[i]),
        strokes_mm: nums(&STROKE_NAMES).map(|v| std::array::from_fn(|i| v[i])),
    })
}

impl StudyData {
    /// The key points found in `keypoints.json`, in the paper's order.
    pub fn key_points(&self) -> Vec<KeyPointValues> {
        self.keypoints
            .as_ref()
            .map(|k| {
                KEY_POINT_NAMES
                    .iter()
                    .filter_map(|n| key_point(k, n))
                    .collect()
            })
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stored_samples_keep_six_significant_digits() {
        let v = to_f32([1.234_567_89, -0.000_123_456_789, 0.0, 98_765.432_1]);
        assert_eq!(v, vec![1.23457, -0.000_123_457, 0.0, 98_765.4]);
    }
}
