//! What keeps a shift within the limit: the library side of
//! `haulride advise` (docs/wbv.md, "How advise searches").
//!
//! For each design, load and speed, the roughest road (`G_d(n0)`, its IRI
//! and ISO 8608 class) on which a shift of `T` hours stays below the lower
//! bound of the ISO 2631-1 Annex B health guidance caution zone: the level
//! where the hours to that bound ([`crate::exposure::hours_to`]) equal `T`.
//! For each design, load and road class (its geometric-mean `G_d(n0)`), the
//! highest speed that does so. Both at the cab floor under the seat and,
//! when the truck has a `[seat]`, at the seat pan.
//!
//! Every point a search tries is a cell of the exposure map
//! ([`crate::exposure::run_cell`]: the same seeds, duration and step), so
//! the road seeds are the same at every level and speed: with these common
//! random numbers the hours change smoothly with the level (`a_w` grows
//! about as `sqrt(G_d(n0))`) and a root search ([`root`]) finds the level
//! instead of a coarse grid. A cell is run once ([`cache`]) and shared by
//! the searches that meet at it.

pub mod cache;
pub mod root;
pub mod search;
pub mod table;

pub use cache::{CellHours, RunCache};
pub use root::{find_root, Bracket, Root};
pub use table::{road_table, speed_table};

use super::{SweepDesign, DEFAULT_DURATION_S, DEFAULT_SEEDS};
use crate::comfort::ExposureSettings;
use crate::error::{Error, Result};
use crate::input::load::LoadCase;
use crate::road::Iso8608Class;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Default relative tolerance of a limit: the hours at the reported level
/// or speed lie within 0.5 % of the shift (and since the hours go as
/// `1 / G_d(n0)`, the level within about 0.5 % of the exact limit).
pub const DEFAULT_TOLERANCE: f64 = 0.005;
/// Range of the road search, `G_d(n0)` (m^3): a quarter of class A's
/// geometric mean (IRI 1.1 m/km) to class F's upper bound (IRI 98 m/km).
pub const DEFAULT_GD0_RANGE_M3: [f64; 2] = [4e-6, 32768e-6];
/// Range of the speed search (km/h).
pub const DEFAULT_SPEED_RANGE_KMH: [f64; 2] = [5.0, 60.0];
/// Where the road search starts: class D's geometric mean (m^3).
pub const GD0_START_M3: f64 = 1024e-6;
/// Where the speed search starts (km/h).
pub const SPEED_START_KMH: f64 = 20.0;
/// Default shifts (h).
pub const DEFAULT_SHIFTS_H: [f64; 2] = [8.0, 12.0];

/// Where the driver's exposure is taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Position {
    /// The cab floor under the seat (the seat point of the cabin).
    Floor,
    /// The seat pan of the truck's suspended seat.
    Seat,
}

impl Position {
    /// `floor` or `seat`.
    pub fn name(self) -> &'static str {
        match self {
            Position::Floor => "floor",
            Position::Seat => "seat",
        }
    }

    /// The hours of a cell at this position.
    pub fn hours(self, h: &CellHours) -> Option<f64> {
        match self {
            Position::Floor => Some(h.floor_h),
            Position::Seat => h.pan_h,
        }
    }
}

/// What `advise` runs.
#[derive(Clone, Debug)]
pub struct AdviseSpec {
    /// Designs.
    pub designs: Vec<SweepDesign>,
    /// Load cases.
    pub loads: Vec<LoadCase>,
    /// Speeds of the road search (km/h).
    pub speeds_kmh: Vec<f64>,
    /// Shifts (daily hours).
    pub shifts_h: Vec<f64>,
    /// Road classes of the speed search (at their geometric means).
    pub classes: Vec<Iso8608Class>,
    /// Road seeds of every cell.
    pub seeds: Vec<u64>,
    /// Simulated time per seed (s).
    pub duration_s: f64,
    /// Integration step (s).
    pub dt: f64,
    /// The caution zone's bounds.
    pub exposure: ExposureSettings,
    /// Relative tolerance of the hours at a limit ([`DEFAULT_TOLERANCE`]).
    pub tolerance: f64,
    /// Range of the road search (m^3).
    pub gd0_range_m3: [f64; 2],
    /// Range of the speed search (km/h).
    pub speed_range_kmh: [f64; 2],
}

impl AdviseSpec {
    /// The defaults for `designs`: empty and loaded, 10-40 km/h, 8 h and
    /// 12 h, classes A to E, the exposure map's seeds 1-3 of 60 s at
    /// `dt = 1 ms`, 0.5 % tolerance.
    pub fn new(designs: Vec<SweepDesign>) -> AdviseSpec {
        AdviseSpec {
            designs,
            loads: vec![LoadCase::Empty, LoadCase::Loaded],
            speeds_kmh: vec![10.0, 20.0, 30.0, 40.0],
            shifts_h: DEFAULT_SHIFTS_H.to_vec(),
            classes: Iso8608Class::ALL[..5].to_vec(),
            seeds: DEFAULT_SEEDS.to_vec(),
            duration_s: DEFAULT_DURATION_S,
            dt: crate::sim::DEFAULT_DT,
            exposure: ExposureSettings::default(),
            tolerance: DEFAULT_TOLERANCE,
            gd0_range_m3: DEFAULT_GD0_RANGE_M3,
            speed_range_kmh: DEFAULT_SPEED_RANGE_KMH,
        }
    }

    /// Positions of design `d`: the floor, and the seat pan with a `[seat]`.
    pub fn positions(&self, d: usize) -> Vec<Position> {
        let mut p = vec![Position::Floor];
        if self.designs[d].truck.seat.is_some() {
            p.push(Position::Seat);
        }
        p
    }

    /// The searches' jobs: (design, load) x (speeds, then classes).
    fn jobs(&self) -> Vec<Job> {
        let mut out = vec![];
        for d in 0..self.designs.len() {
            for l in 0..self.loads.len() {
                out.extend(self.speeds_kmh.iter().map(|&v| Job::Road(d, l, v)));
                out.extend(self.classes.iter().map(|&c| Job::Speed(d, l, c)));
            }
        }
        out
    }

    /// Number of jobs (the progress bar's length): one per design, load and
    /// speed or class.
    pub fn job_count(&self) -> usize {
        self.designs.len() * self.loads.len() * (self.speeds_kmh.len() + self.classes.len())
    }

    /// A budget estimate of the truck runs: per job a shared start and
    /// three cells per search (secant steps usually need two or three).
    pub fn estimated_runs(&self) -> usize {
        let per_design: usize = (0..self.designs.len())
            .map(|d| self.positions(d).len())
            .sum();
        let searches = per_design
            * self.loads.len()
            * self.shifts_h.len()
            * (self.speeds_kmh.len() + self.classes.len());
        (self.job_count() + 3 * searches) * self.seeds.len()
    }

    /// Checks every field, naming it and its allowed range.
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String, allowed: &str| {
            Err(Error::invalid("advise", field, value, allowed))
        };
        if self.designs.is_empty() || self.loads.is_empty() {
            return bad(
                "designs/loads",
                "none".into(),
                "needs at least one design and one load",
            );
        }
        if self.speeds_kmh.is_empty() && self.classes.is_empty() {
            return bad(
                "speeds/classes",
                "none".into(),
                "needs a speed (road search) or a class (speed search)",
            );
        }
        if self.seeds.is_empty() {
            return bad("seeds", "none".into(), "needs at least one seed");
        }
        if self.shifts_h.is_empty() {
            return bad("shift_h", "none".into(), "needs at least one shift");
        }
        for &v in &self.speeds_kmh {
            if !(v.is_finite() && v > 0.0 && v <= 144.0) {
                return bad(
                    "speed_kmh",
                    v.to_string(),
                    "must be above 0 and at most 144 km/h",
                );
            }
        }
        for &t in &self.shifts_h {
            if !(t.is_finite() && t > 0.0 && t <= 24.0) {
                return bad("shift_h", t.to_string(), "must be above 0 and at most 24 h");
            }
        }
        if !(self.duration_s.is_finite() && self.duration_s >= 10.0 && self.duration_s <= 1e4) {
            return bad(
                "duration_s",
                self.duration_s.to_string(),
                "must be from 10 s (for the weighting filters) to 10000 s",
            );
        }
        if !(self.tolerance.is_finite() && self.tolerance >= 1e-4 && self.tolerance <= 0.1) {
            return bad(
                "tolerance",
                self.tolerance.to_string(),
                "must be from 0.0001 to 0.1",
            );
        }
        let [g0, g1] = self.gd0_range_m3;
        if !(g0.is_finite() && g1.is_finite() && g0 > 0.0 && g0 < g1 && g1 <= 1.0) {
            return bad(
                "gd0_range_m3",
                format!("{g0}..{g1}"),
                "must be an increasing range above 0 and at most 1 m^3",
            );
        }
        let [v0, v1] = self.speed_range_kmh;
        if !(v0.is_finite() && v1.is_finite() && v0 > 0.0 && v0 < v1 && v1 <= 144.0) {
            return bad(
                "speed_range_kmh",
                format!("{v0}..{v1}"),
                "must be an increasing range above 0 and at most 144 km/h",
            );
        }
        Ok(self.exposure.validate()?)
    }
}

/// One job of the searches.
#[derive(Clone, Copy, Debug)]
enum Job {
    /// The road limits of (design, load) at a speed.
    Road(usize, usize, f64),
    /// The speed limits of (design, load) on a class.
    Speed(usize, usize, Iso8608Class),
}

/// What one job found.
enum Found {
    Road(Vec<RoadLimit>),
    Speed(Vec<SpeedLimit>),
}

/// The roughest road that keeps a shift below the caution zone at one
/// design, load, speed and position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadLimit {
    /// Design name.
    pub design: String,
    /// Load case.
    pub load: String,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// `floor` or `seat`.
    pub position: Position,
    /// Shift (h).
    pub shift_h: f64,
    /// `found`, or `below_range` (the shift exceeds the bound even on the
    /// smoothest road searched, reported here) or `above_range` (it stays
    /// below on the roughest road searched, reported here).
    pub status: Bracket,
    /// `G_d(n0)` of the limit (m^3).
    pub g_d_n0_m3: f64,
    /// Its IRI (m/km), [`crate::road::iri_for_gd0`].
    pub iri_m_per_km: f64,
    /// Its ISO 8608 class.
    pub class: Iso8608Class,
    /// Hours to the caution zone's lower bound at that level.
    #[serde(deserialize_with = "super::hours")]
    pub hours: f64,
    /// Cells this search asked for.
    pub evaluations: usize,
}

/// The highest speed that keeps a shift below the caution zone at one
/// design, load, road class and position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedLimit {
    /// Design name.
    pub design: String,
    /// Load case.
    pub load: String,
    /// Road class, at its geometric mean.
    pub class: Iso8608Class,
    /// Its `G_d(n0)` (m^3).
    pub g_d_n0_m3: f64,
    /// Its IRI (m/km).
    pub iri_m_per_km: f64,
    /// `floor` or `seat`.
    pub position: Position,
    /// Shift (h).
    pub shift_h: f64,
    /// `found`, `below_range` (even the lowest speed searched exceeds the
    /// bound) or `above_range` (the highest speed searched stays below).
    pub status: Bracket,
    /// The speed limit, or the range end (km/h).
    pub speed_kmh: f64,
    /// Hours to the caution zone's lower bound at that speed.
    #[serde(deserialize_with = "super::hours")]
    pub hours: f64,
    /// Cells this search asked for.
    pub evaluations: usize,
}

/// Everything `advise` found (`advise --json`, a study's
/// `exposure/advise.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdviseReport {
    /// haulride version.
    pub haulride_version: String,
    /// Where the truck came from.
    pub truck: String,
    /// Road seeds of every cell.
    pub seeds: Vec<u64>,
    /// Simulated time per seed (s).
    pub duration_s: f64,
    /// Integration step (s).
    pub dt_s: f64,
    /// Relative tolerance of the hours at a limit.
    pub tolerance: f64,
    /// Range of the road search (m^3).
    pub gd0_range_m3: [f64; 2],
    /// Range of the speed search (km/h).
    pub speed_range_kmh: [f64; 2],
    /// The shifts (h).
    pub shifts_h: Vec<f64>,
    /// The caution zone's lower bound (m/s^2) at the reference exposure.
    pub hgcz_lower_mps2: f64,
    /// The reference exposure of that bound (h).
    pub reference_exposure_h: f64,
    /// Road limits: design, load, speed, position, shift (shift fastest).
    pub road_limits: Vec<RoadLimit>,
    /// Speed limits: design, load, class, position, shift.
    pub speed_limits: Vec<SpeedLimit>,
    /// Distinct cells run.
    pub cells: usize,
    /// Truck runs (cells x seeds).
    pub runs: usize,
}

/// Runs every search of `spec` (jobs in parallel, rayon), calling `done`
/// after each job; `truck` names the truck's source in the report. The
/// result does not depend on the thread count.
///
/// Errors: an invalid spec; [`Error::Interrupted`] after
/// [`crate::stop::request`]; those of the runs.
pub fn advise(spec: &AdviseSpec, truck: &str, done: &(dyn Fn() + Sync)) -> Result<AdviseReport> {
    spec.validate()?;
    let cache = RunCache::default();
    let results = spec
        .jobs()
        .par_iter()
        .map(|job| {
            let r = match *job {
                Job::Road(d, l, v) => search::road_limits(spec, &cache, d, l, v).map(Found::Road),
                Job::Speed(d, l, c) => {
                    search::speed_limits(spec, &cache, d, l, c).map(Found::Speed)
                }
            };
            done();
            r
        })
        .collect::<Result<Vec<_>>>()?;
    let mut road_limits = vec![];
    let mut speed_limits = vec![];
    for r in results {
        match r {
            Found::Road(v) => road_limits.extend(v),
            Found::Speed(v) => speed_limits.extend(v),
        }
    }
    Ok(AdviseReport {
        haulride_version: env!("CARGO_PKG_VERSION").to_string(),
        truck: truck.to_string(),
        seeds: spec.seeds.clone(),
        duration_s: spec.duration_s,
        dt_s: spec.dt,
        tolerance: spec.tolerance,
        gd0_range_m3: spec.gd0_range_m3,
        speed_range_kmh: spec.speed_range_kmh,
        shifts_h: spec.shifts_h.clone(),
        hgcz_lower_mps2: spec.exposure.rms_lower_mps2,
        reference_exposure_h: spec.exposure.reference_exposure_h,
        road_limits,
        speed_limits,
        cells: cache.cells(),
        runs: cache.runs(),
    })
}
