//! The driver's exposure over a grid of roads, speeds, loads and designs:
//! the library side of `haulride sweep`.
//!
//! Each **cell** (road level x speed x load x design) runs the truck at a
//! constant speed over `seeds.len()` road realisations of the level, each
//! for `duration_s`, records the seat, and evaluates after ISO 2631-1:
//!
//! * `a_w`: `Wk` r.m.s. of the vertical seat acceleration;
//! * `a_v`: vector sum over the three seat axes ([`SeatAxes`]; `Wd`, `Wd`,
//!   `Wk`, `k = 1.4, 1.4, 1`);
//! * `vdv`: combined VDV `(sum k^4 VDV^4)^(1/4)` of the record (s);
//! * `msdv`: `Wf` motion sickness dose of the vertical axis, carried to the
//!   daily exposure (Annex D);
//! * hours to the health guidance caution zone (Annex B, Eq. (B.1)): the
//!   daily exposure at which `k a_w` of the dominant axis (7.2.3) reaches
//!   the lower (0.47 m/s^2 at 8 h) and upper (0.93 m/s^2) bound,
//!   `8 h (limit / (k a_w))^2`.
//!
//! Seeds are combined as one long record: `a_w`, `a_v` and the dominant
//! `k a_w` as the root mean square over seeds (equal durations), the VDV
//! as `(sum VDV^4)^(1/4)`, the MSDV of the exposure from the seeds' mean
//! `a_wf^2`. Cells run in parallel (rayon); each cell's result depends only
//! on its inputs, so the output is the same for any thread count.

pub mod advise;
pub mod map;
pub mod pan;
pub mod seat;
pub mod seat_test;

pub use map::{heat_map, hours_table, shift_fits, ShiftFit, SweepReport};
pub use pan::{FloorAndPan, PointExposure};
pub use seat::SeatAxes;
pub use seat_test::{seat_test, SeatTest};

use rayon::prelude::*;
use serde::{Deserialize, Deserializer, Serialize};

use crate::comfort::{motion_sickness, ExposureSettings};
use crate::error::{Error, Result};
use crate::input::load::LoadCase;
use crate::input::manoeuvre::{DrivingProfile, Manoeuvres};
use crate::input::truck::TruckSpec;
use crate::model::{Model, Params};
use crate::road::{gd0_for_iri, iri_for_gd0, Iso8608Class};
use crate::sim::scenario::{generated_road, road_length_for, Prepared};

/// How a road level is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RoadLevel {
    /// The geometric mean of an ISO 8608 class.
    Class(Iso8608Class),
    /// An IRI (m/km), through [`gd0_for_iri`].
    Iri(f64),
    /// `G_d(n0)` (m^3).
    Gd0(f64),
}

impl RoadLevel {
    /// `G_d(n0)` of the level (m^3).
    pub fn gd0_m3(&self) -> Result<f64> {
        Ok(match *self {
            RoadLevel::Class(c) => c.gd0_m3(),
            RoadLevel::Iri(v) => gd0_for_iri(v)?,
            RoadLevel::Gd0(g) => g,
        })
    }

    /// Label: `class D`, `IRI 6`, `G_d 2000e-6`.
    pub fn label(&self) -> String {
        match self {
            RoadLevel::Class(c) => format!("class {}", c.letter()),
            RoadLevel::Iri(v) => format!("IRI {v}"),
            RoadLevel::Gd0(g) => format!("G_d {:.0}e-6", g * 1e6),
        }
    }
}

/// One design of the sweep: a name and the truck with it applied.
#[derive(Clone, Debug)]
pub struct SweepDesign {
    /// `R`, `O` or a file name.
    pub name: String,
    /// The truck with the design's strut values.
    pub truck: TruckSpec,
    /// Where the bump stops sit (m of stroke): `None` at the truck file's
    /// maximum strokes (as `simulate`), or at the top of the optimisation's
    /// stroke band, as the optimisation scenario judges designs
    /// (docs/model.md Section 3.2 item 3, `Model::with_bump_stops_at`).
    pub bump_stops_m: Option<f64>,
}

impl SweepDesign {
    /// The design with the truck file's bump stops.
    pub fn new(name: &str, truck: TruckSpec) -> SweepDesign {
        SweepDesign {
            name: name.to_string(),
            truck,
            bump_stops_m: None,
        }
    }

    /// The design with its bump stops at the top of the truck's stroke
    /// band (`[optimisation] stroke_mm`), as the optimisation runs it.
    pub fn at_band_stops(name: &str, truck: TruckSpec) -> SweepDesign {
        let top = truck.optimisation.stroke_mm[1] * 1e-3;
        SweepDesign {
            name: name.to_string(),
            truck,
            bump_stops_m: Some(top),
        }
    }
}

/// The grid and the run settings of a sweep.
#[derive(Clone, Debug)]
pub struct SweepSpec {
    /// Road levels (rows of the map).
    pub levels: Vec<RoadLevel>,
    /// Speeds (km/h).
    pub speeds_kmh: Vec<f64>,
    /// Load cases.
    pub loads: Vec<LoadCase>,
    /// Designs.
    pub designs: Vec<SweepDesign>,
    /// Road seeds per cell.
    pub seeds: Vec<u64>,
    /// Simulated time per seed (s).
    pub duration_s: f64,
    /// Integration step (s).
    pub dt: f64,
    /// Daily exposure and caution-zone limits (`k_factor` is set per axis).
    pub exposure: ExposureSettings,
}

/// Default road seeds per cell.
pub const DEFAULT_SEEDS: [u64; 3] = [1, 2, 3];
/// Default simulated time per seed (s).
pub const DEFAULT_DURATION_S: f64 = 60.0;

impl SweepSpec {
    /// The default grid: classes C to F, 10/20/30/40 km/h, empty and loaded,
    /// for `designs`; seeds 1-3, 60 s each, `dt = 1 ms`, 8 h exposure.
    pub fn default_grid(designs: Vec<SweepDesign>) -> SweepSpec {
        SweepSpec {
            levels: [
                Iso8608Class::C,
                Iso8608Class::D,
                Iso8608Class::E,
                Iso8608Class::F,
            ]
            .map(RoadLevel::Class)
            .to_vec(),
            speeds_kmh: vec![10.0, 20.0, 30.0, 40.0],
            loads: vec![LoadCase::Empty, LoadCase::Loaded],
            designs,
            seeds: DEFAULT_SEEDS.to_vec(),
            duration_s: DEFAULT_DURATION_S,
            dt: crate::sim::DEFAULT_DT,
            exposure: ExposureSettings::default(),
        }
    }

    /// Number of cells.
    pub fn cell_count(&self) -> usize {
        self.levels.len() * self.speeds_kmh.len() * self.loads.len() * self.designs.len()
    }

    /// The cells in output order: design, load, level, speed (speed fastest).
    pub fn cells(&self) -> Vec<CellSpec> {
        let mut out = Vec::with_capacity(self.cell_count());
        for d in 0..self.designs.len() {
            for &load in &self.loads {
                for &level in &self.levels {
                    for &speed_kmh in &self.speeds_kmh {
                        out.push(CellSpec {
                            design: d,
                            load,
                            level,
                            speed_kmh,
                        });
                    }
                }
            }
        }
        out
    }

    /// Checks the grid before anything runs: not empty, speeds, levels and
    /// the duration in range, no level, speed, load, seed or design given
    /// twice (it would be one cell counted twice), every payload within
    /// what each design's truck carries ([`LoadCase::check`]).
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String, allowed: &str| {
            Err(Error::invalid("sweep", field, value, allowed))
        };
        fn twice<T, K: PartialEq>(items: &[T], key: impl Fn(&T) -> K) -> Option<&T> {
            let keys: Vec<K> = items.iter().map(&key).collect();
            (1..items.len())
                .find(|&i| keys[..i].contains(&keys[i]))
                .map(|i| &items[i])
        }
        let given_twice = "is given twice: each value is one row or column of the map";
        if let Some(l) = twice(&self.levels, |l| {
            l.gd0_m3().map(f64::to_bits).map_err(|_| l.label())
        }) {
            return bad("levels", l.label(), given_twice);
        }
        if let Some(v) = twice(&self.speeds_kmh, |v| v.to_bits()) {
            return bad("speeds_kmh", v.to_string(), given_twice);
        }
        let rated = self.designs.first().map_or(0.0, |d| d.truck.payload.m_p_kg);
        if let Some(l) = twice(&self.loads, |l| l.payload_kg(rated).to_bits()) {
            return bad("loads", l.to_string(), given_twice);
        }
        if let Some(s) = twice(&self.seeds, |s| *s) {
            return bad(
                "seeds",
                s.to_string(),
                "is given twice: each seed is one road",
            );
        }
        if let Some(d) = twice(&self.designs, |d| d.name.clone()) {
            return bad("designs", d.name.clone(), "is given twice");
        }
        for d in &self.designs {
            for l in &self.loads {
                l.check(&d.truck, "sweep", "loads")?;
            }
        }
        if self.cell_count() == 0 {
            return bad(
                "grid",
                "empty".into(),
                "needs at least one level, speed, load and design",
            );
        }
        if self.seeds.is_empty() {
            return bad("seeds", "none".into(), "needs at least one seed");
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
        for l in &self.levels {
            let g = l.gd0_m3()?;
            if !(g.is_finite() && g > 0.0 && g <= 1.0) {
                return bad(
                    "g_d_n0_m3",
                    g.to_string(),
                    "must be above 0 and at most 1 m^3",
                );
            }
        }
        if !(self.duration_s.is_finite() && self.duration_s >= 10.0 && self.duration_s <= 1e4) {
            return bad(
                "duration_s",
                self.duration_s.to_string(),
                "must be from 10 s (for the weighting filters) to 10000 s",
            );
        }
        self.exposure.validate()?;
        Ok(())
    }
}

/// One cell of the grid, before it is run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellSpec {
    /// Index into [`SweepSpec::designs`].
    pub design: usize,
    /// Load case.
    pub load: LoadCase,
    /// Road level.
    pub level: RoadLevel,
    /// Speed (km/h).
    pub speed_kmh: f64,
}

/// The exposure of one cell (the JSON `cells` entries and CSV rows).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Road level as asked (`class D`, `IRI 6`, `G_d 2000e-6`).
    pub road: String,
    /// `G_d(n0)` (m^3).
    pub g_d_n0_m3: f64,
    /// Expected IRI of the level (m/km), [`iri_for_gd0`].
    pub iri_m_per_km: f64,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// `empty`, `loaded` or a payload.
    pub load: String,
    /// Design name.
    pub design: String,
    /// `Wk` r.m.s. of the vertical seat acceleration (m/s^2).
    pub a_w_mps2: f64,
    /// Three-axis vector sum (m/s^2).
    pub a_v_mps2: f64,
    /// Combined VDV of the simulated time, all seeds (m/s^1.75).
    pub vdv: f64,
    /// `Wf` MSDV of the vertical axis over the daily exposure (m/s^1.5).
    pub msdv: f64,
    /// Dominant axis (`x`, `y` or `z`) of the health evaluation.
    pub dominant_axis: String,
    /// `k a_w` of the dominant axis (m/s^2).
    pub k_a_w_mps2: f64,
    /// Daily hours before `k a_w` reaches the caution zone's lower bound
    /// (infinite, `null` in JSON, for a still seat).
    #[serde(deserialize_with = "hours")]
    pub hours_to_hgcz_lower: f64,
    /// Daily hours before `k a_w` reaches the caution zone's upper bound.
    #[serde(deserialize_with = "hours")]
    pub hours_to_hgcz_upper: f64,
    /// At the seat pan of the truck's suspended seat (`[seat]`); absent
    /// without one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_pan: Option<PanCell>,
}

/// A cell's exposure at the seat pan (the floor's fore-aft and lateral
/// axes, the pan's vertical one), combined over seeds as the floor's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PanCell {
    /// `Wk` r.m.s. of the pan's vertical acceleration (m/s^2).
    pub a_w_mps2: f64,
    /// SEAT value, pan over floor `Wk` r.m.s. of the vertical axis.
    pub seat_value: f64,
    /// Three-axis vector sum (m/s^2).
    pub a_v_mps2: f64,
    /// Combined VDV (m/s^1.75).
    pub vdv: f64,
    /// `Wf` MSDV over the daily exposure (m/s^1.5).
    pub msdv: f64,
    /// `k a_w` of the dominant axis (m/s^2).
    pub k_a_w_mps2: f64,
    /// Daily hours before it reaches the caution zone's lower bound.
    #[serde(deserialize_with = "hours")]
    pub hours_to_hgcz_lower: f64,
}

/// Hours read back from JSON, where an infinite value was written `null`.
fn hours<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

/// The metrics of one seed, to be combined into a cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedRun {
    /// `Wk` a_w of z.
    pub a_w: f64,
    /// a_v.
    pub a_v: f64,
    /// Combined VDV.
    pub vdv: f64,
    /// `Wf` r.m.s. of z.
    pub a_wf: f64,
    /// `k a_w` per axis.
    pub k_a_w: [f64; 3],
}

impl SeedRun {
    fn of(axes: &SeatAxes, exposure: &ExposureSettings) -> Result<SeedRun> {
        let e = axes.evaluate(exposure)?;
        let ms = motion_sickness(&axes.z, axes.fs_hz, exposure.daily_exposure_h)?;
        Ok(SeedRun {
            a_w: e.axes[2].a_w_mps2,
            a_v: e.a_v_mps2,
            vdv: e.vdv_mps1_75,
            a_wf: ms.a_wf_mps2,
            k_a_w: [0, 1, 2].map(|i| e.k[i] * e.axes[i].a_w_mps2),
        })
    }
}

/// One seed of one cell: the run `simulate` makes for the same truck, load,
/// speed (no manoeuvres), duration, `dt`, road level and seed, evaluated at
/// the seat point of the floor and, with the truck's `[seat]`, at the seat
/// pan; with `bump_stops_m`, the bump stops moved there first.
#[allow(clippy::too_many_arguments)]
pub fn run_seed(
    truck: &TruckSpec,
    bump_stops_m: Option<f64>,
    load: LoadCase,
    gd0_m3: f64,
    speed_kmh: f64,
    seed: u64,
    duration_s: f64,
    dt: f64,
    exposure: &ExposureSettings,
) -> Result<(SeedRun, Option<SeedRun>)> {
    let profile = DrivingProfile::new(speed_kmh / 3.6, duration_s, Manoeuvres::default())?;
    let road = generated_road(
        truck,
        gd0_m3,
        seed,
        road_length_for(profile.total_distance()),
    )?;
    let model = Model::new(&Params::new(truck, load));
    let prepared = Prepared::from_model(match bump_stops_m {
        Some(s) => model.with_bump_stops_at(s),
        None => model,
    })?
    .with_seat(truck.seat.as_ref());
    // The time series are only needed at full rate; keep the decimated
    // ones sparse. The truck's struts as its `[control]` section drives
    // them (passive struts run the passive loop itself), the accelerometer
    // noise from the road seed, as `simulate` runs them.
    let series = prepared
        .run_recorded_controlled(&road, &profile, dt, 1.0, &truck.control, seed)?
        .series;
    let floor = SeedRun::of(
        &SeatAxes::from_series(&series, truck.cabin.seat_z_m),
        exposure,
    )?;
    let pan = SeatAxes::at_pan(&series, truck.cabin.seat_z_m)
        .map(|a| SeedRun::of(&a, exposure))
        .transpose()?;
    Ok((floor, pan))
}

/// Combines the seeds of a cell (see the module docs).
pub fn combine(runs: &[SeedRun], exposure: &ExposureSettings) -> (f64, f64, f64, f64, usize, f64) {
    let n = runs.len() as f64;
    let rms =
        |f: &dyn Fn(&SeedRun) -> f64| (runs.iter().map(|r| f(r).powi(2)).sum::<f64>() / n).sqrt();
    let a_w = rms(&|r| r.a_w);
    let a_v = rms(&|r| r.a_v);
    let vdv = runs.iter().map(|r| r.vdv.powi(4)).sum::<f64>().powf(0.25);
    let msdv = rms(&|r| r.a_wf) * (exposure.daily_exposure_h * 3600.0).sqrt();
    let k_a_w: [f64; 3] = [0, 1, 2].map(|i| rms(&|r| r.k_a_w[i]));
    let mut dom = 2;
    for i in 0..2 {
        if k_a_w[i] > k_a_w[dom] {
            dom = i;
        }
    }
    (a_w, a_v, vdv, msdv, dom, k_a_w[dom])
}

/// Daily hours at which `k a_w` meets `limit` (m/s^2 at the reference
/// exposure), Eq. (B.1): `T_ref (limit / k a_w)^2`; infinite for 0.
pub fn hours_to(limit: f64, k_a_w: f64, reference_h: f64) -> f64 {
    if k_a_w > 0.0 {
        reference_h * (limit / k_a_w).powi(2)
    } else {
        f64::INFINITY
    }
}

/// Runs one cell.
pub fn run_cell(spec: &SweepSpec, c: &CellSpec) -> Result<Cell> {
    let design = &spec.designs[c.design];
    let gd0 = c.level.gd0_m3()?;
    let runs = spec
        .seeds
        .iter()
        .map(|&seed| {
            run_seed(
                &design.truck,
                design.bump_stops_m,
                c.load,
                gd0,
                c.speed_kmh,
                seed,
                spec.duration_s,
                spec.dt,
                &spec.exposure,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let (runs, pans): (Vec<SeedRun>, Vec<Option<SeedRun>>) = runs.into_iter().unzip();
    let (a_w, a_v, vdv, msdv, dom, k_a_w) = combine(&runs, &spec.exposure);
    let x = &spec.exposure;
    let seat_pan = pans.into_iter().collect::<Option<Vec<_>>>().map(|pans| {
        let (pa_w, pa_v, pvdv, pmsdv, _, pk) = combine(&pans, x);
        PanCell {
            a_w_mps2: pa_w,
            seat_value: pa_w / a_w,
            a_v_mps2: pa_v,
            vdv: pvdv,
            msdv: pmsdv,
            k_a_w_mps2: pk,
            hours_to_hgcz_lower: hours_to(x.rms_lower_mps2, pk, x.reference_exposure_h),
        }
    });
    Ok(Cell {
        road: c.level.label(),
        g_d_n0_m3: gd0,
        iri_m_per_km: iri_for_gd0(gd0),
        speed_kmh: c.speed_kmh,
        load: c.load.to_string(),
        design: design.name.clone(),
        a_w_mps2: a_w,
        a_v_mps2: a_v,
        vdv,
        msdv,
        dominant_axis: ["x", "y", "z"][dom].to_string(),
        k_a_w_mps2: k_a_w,
        hours_to_hgcz_lower: hours_to(x.rms_lower_mps2, k_a_w, x.reference_exposure_h),
        hours_to_hgcz_upper: hours_to(x.rms_upper_mps2, k_a_w, x.reference_exposure_h),
        seat_pan,
    })
}

/// Runs every cell of `spec` in parallel, calling `done` after each cell
/// (from any thread). Cells come back in [`SweepSpec::cells`] order.
pub fn sweep(spec: &SweepSpec, done: &(dyn Fn() + Sync)) -> Result<Vec<Cell>> {
    spec.validate()?;
    spec.cells()
        .par_iter()
        .map(|c| {
            if crate::stop::requested() {
                return Err(Error::Interrupted("the exposure map".into()));
            }
            let r = run_cell(spec, c);
            done();
            r
        })
        .collect()
}

/// CSV of the cells: one header row with units, one row per cell; with a
/// suspended seat, the seat-pan columns (`seat_`) follow.
pub fn to_csv(cells: &[Cell]) -> String {
    let seat = cells.iter().any(|c| c.seat_pan.is_some());
    let mut s = String::from(
        "road,g_d_n0_m3,iri_m_per_km,speed_kmh,load,design,a_w_mps2,a_v_mps2,vdv_mps1_75,\
         msdv_mps1_5,dominant_axis,k_a_w_mps2,hours_to_hgcz_lower,hours_to_hgcz_upper",
    );
    if seat {
        s.push_str(
            ",seat_a_w_mps2,seat_value,seat_a_v_mps2,seat_vdv_mps1_75,seat_msdv_mps1_5,\
             seat_k_a_w_mps2,seat_hours_to_hgcz_lower",
        );
    }
    s.push('\n');
    for c in cells {
        s.push_str(&format!(
            "{},{:e},{:.3},{},{},{},{:.5},{:.5},{:.5},{:.4},{},{:.5},{:.4},{:.4}",
            c.road,
            c.g_d_n0_m3,
            c.iri_m_per_km,
            c.speed_kmh,
            c.load,
            c.design,
            c.a_w_mps2,
            c.a_v_mps2,
            c.vdv,
            c.msdv,
            c.dominant_axis,
            c.k_a_w_mps2,
            c.hours_to_hgcz_lower,
            c.hours_to_hgcz_upper
        ));
        if let (true, Some(p)) = (seat, &c.seat_pan) {
            s.push_str(&format!(
                ",{:.5},{:.4},{:.5},{:.5},{:.4},{:.5},{:.4}",
                p.a_w_mps2,
                p.seat_value,
                p.a_v_mps2,
                p.vdv,
                p.msdv,
                p.k_a_w_mps2,
                p.hours_to_hgcz_lower
            ));
        } else if seat {
            s.push_str(",,,,,,,");
        }
        s.push('\n');
    }
    s
}
