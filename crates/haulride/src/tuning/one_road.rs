//! One scenario of a set made ready for many designs ([`RoadScenario`]:
//! the truck, the stroke band, the one road realisation and the driving
//! profiles) and the one design evaluation on it: the designs in groups of
//! one lane per design of the kernel (the last group padded), the groups
//! spread over the rayon pool, each group integrated together by
//! [`crate::sim::side_by_side::integrate_batch_with`] on road inputs
//! evaluated once per load case and shared by every group.
//!
//! A group is computed the same way whatever thread runs it and the groups
//! are independent, so the results do not depend on the thread count; the
//! kernels of one arithmetic (one `f64` lane included) give bitwise the
//! same values, and a fused kernel agrees with them to rounding. A design
//! leaves its group's later runs as soon as it is infeasible (bad design, no
//! static equilibrium, failed run), with a penalty and the reason.
//!
//! A design travels from its values to the kernel without the truck file:
//! it is checked once on its values ([`Design::check`]), its struts are
//! resolved once, and each load case's [`Params`] is the case's own with
//! those struts put in.

use super::outcome::{ScenarioValue, SeatValue, FAILED_RUN_PENALTY, NO_EQUILIBRIUM_PENALTY};
use super::scenario::{CabinObjective, RunCase, TuningScenario};
use crate::comfort::{Weighting, WeightingFilter};
use crate::error::{Error, Result};
use crate::input::design::Design;
use crate::input::manoeuvre::DrivingProfile;
use crate::input::truck::{Struts, TruckSpec};
use crate::lanes::Kernel;
use crate::model::kernel::pack_states;
use crate::model::seat::{SeatLanes, SeatParams};
use crate::model::{solve_equilibrium, state_name, Model, Params, State};
use crate::road::RoadProfile;
use crate::sim::scenario::{generated_road, road_length_for};
use crate::sim::side_by_side::{integrate_batch_seated, BatchSeats, DriveTable, SeatWeighting};
use crate::sim::Statistics;
use rayon::prelude::*;
use std::sync::{Arc, OnceLock};

/// One scenario made ready for many designs: the truck, the stroke band,
/// the one road realisation and each run's driving profile and parameters.
///
/// The fields describe the prepared scenario: make a new one rather than
/// changing them, since the driving profiles (and, on first use, the road
/// inputs of every step) are derived from them once.
#[derive(Clone, Debug)]
pub struct RoadScenario {
    /// The baseline truck (its struts give the reference design R).
    pub truck: TruckSpec,
    /// The scenario.
    pub scenario: TuningScenario,
    /// Stroke band `[lower, upper]` (m); the bump stops sit at `upper`.
    pub stroke_band: [f64; 2],
    /// The shared road.
    pub road: RoadProfile,
    profiles: Vec<DrivingProfile>,
    /// The truck's parameters in each run's load case.
    params: Vec<Params>,
    /// The truck's suspended seat, when objective 1 is taken at its pan
    /// ([`CabinObjective::needs_seat`]).
    seat: Option<SeatParams>,
    /// The per-case inputs of every step, built on first use and shared by
    /// clones.
    inputs: SharedInputs,
}

/// The per-case inputs of a [`RoadScenario`], computed once (on the first
/// evaluation) and shared by its clones.
type SharedInputs = OnceLock<Arc<Vec<Result<CaseInputs>>>>;

/// What every run of one case is given: its road and manoeuvre inputs and,
/// for a seat objective, the seat filter (at the floor's seat point) or
/// the pan's `Wk` filter (a seat-pan objective).
#[derive(Debug)]
struct CaseInputs {
    table: DriveTable,
    seat: Option<SeatWeighting>,
    pan: Option<WeightingFilter>,
}

impl RoadScenario {
    /// Prepares the scenario for `truck` (road generated once). A
    /// seat-pan objective ([`CabinObjective::SeatAw`]) needs the truck's
    /// `[seat]` section.
    pub fn new(truck: &TruckSpec, scenario: &TuningScenario) -> Result<RoadScenario> {
        if scenario.cases.is_empty() {
            return Err(Error::Scenario(
                "the optimisation scenario has no runs".into(),
            ));
        }
        let seat = if scenario.cabin_objective.needs_seat() {
            let spec = truck.seat.as_ref().ok_or_else(|| {
                Error::invalid(
                    "truck",
                    "[seat]",
                    "missing",
                    format!(
                        "--cabin-objective {} takes objective 1 at the seat pan: the truck \
                         needs a [seat] section (the preset's is in docs/wbv.md)",
                        scenario.cabin_objective.name()
                    ),
                )
            })?;
            Some(SeatParams::new(spec))
        } else {
            None
        };
        let profiles = scenario
            .cases
            .iter()
            .map(|c| DrivingProfile::new(c.speed_kmh / 3.6, c.duration_s, scenario.manoeuvres))
            .collect::<Result<Vec<_>>>()?;
        let longest = profiles
            .iter()
            .map(|p| p.total_distance())
            .fold(0.0, f64::max);
        let road = generated_road(
            truck,
            scenario.gd0_m3,
            scenario.road_seed,
            road_length_for(longest),
        )?;
        let b = truck.optimisation.stroke_mm;
        Ok(RoadScenario {
            truck: truck.clone(),
            scenario: scenario.clone(),
            stroke_band: [b[0] * 1e-3, b[1] * 1e-3],
            road,
            params: scenario
                .cases
                .iter()
                .map(|c| Params::new(truck, c.load))
                .collect(),
            seat,
            profiles,
            inputs: Default::default(),
        })
    }

    /// The runs of the scenario with their driving profiles.
    pub fn runs(&self) -> impl Iterator<Item = (&RunCase, &DrivingProfile)> {
        self.scenario.cases.iter().zip(&self.profiles)
    }

    /// The model of run `case` (an index into the scenario's runs) for a
    /// design's struts, bump stops at the band's top: the case's
    /// parameters with those struts.
    pub fn model(&self, case: usize, struts: &Struts) -> Model {
        Model::new(&self.params[case].with_struts(struts)).with_bump_stops_at(self.stroke_band[1])
    }

    /// Evaluates `designs` on this scenario, in parallel over the rayon
    /// pool, with the lane kernel `kernel`; in the order of `designs`,
    /// independent of the thread count and bitwise the same for every
    /// kernel of one arithmetic. The values carry no margin (`violation_m` is the band's).
    ///
    /// # Panics
    ///
    /// If the CPU lacks the kernel's instruction set.
    pub fn evaluate(&self, kernel: Kernel, designs: &[Design]) -> Vec<ScenarioValue> {
        if designs.is_empty() {
            return vec![];
        }
        let tables = self.inputs.get_or_init(|| Arc::new(self.case_inputs()));
        self.evaluate_on(kernel, designs, tables)
    }

    /// [`RoadScenario::evaluate`] for a scenario met once: the road inputs
    /// of every step are built for this call and dropped at its end (unless
    /// an earlier [`RoadScenario::evaluate`] keeps them, which are then
    /// used), so a set of many such scenarios holds only the inputs of the
    /// scenarios being run. The values are bitwise those of
    /// [`RoadScenario::evaluate`]: the inputs are the same.
    ///
    /// # Panics
    ///
    /// As [`RoadScenario::evaluate`].
    pub fn evaluate_once(&self, kernel: Kernel, designs: &[Design]) -> Vec<ScenarioValue> {
        if designs.is_empty() {
            return vec![];
        }
        match self.inputs.get() {
            Some(kept) => self.evaluate_on(kernel, designs, kept),
            None => self.evaluate_on(kernel, designs, &self.case_inputs()),
        }
    }

    /// The groups of `designs` through every case on `tables`, over the
    /// rayon pool, in the order of `designs`.
    fn evaluate_on(
        &self,
        kernel: Kernel,
        designs: &[Design],
        tables: &[Result<CaseInputs>],
    ) -> Vec<ScenarioValue> {
        let groups: Vec<Vec<ScenarioValue>> = designs
            .par_chunks(kernel.lanes())
            .map(|group| self.evaluate_group(kernel, group, None, tables))
            .collect();
        groups.into_iter().flatten().collect()
    }

    /// Evaluates designs that each bring their own seat (`optimize
    /// --seat`) on this scenario: [`RoadScenario::evaluate`] with the seat
    /// of `designs[i].1` riding design `i`'s lane, and the seat's
    /// penetration into its end stops beyond `stop_allowance_m` (m) added
    /// to each value's violation (docs/wbv.md, "Tuning the seat"). The
    /// road inputs are kept for the next call if `keep_inputs`, else built
    /// for this one (unless kept already), as
    /// [`RoadScenario::evaluate_once`]. The scenario's objective must be
    /// taken at the seat pan ([`CabinObjective::needs_seat`]); a seat the
    /// truck file's checks refuse (an air column too short for the travel)
    /// is a failed design with the reason.
    ///
    /// # Panics
    ///
    /// As [`RoadScenario::evaluate`], and if the scenario's objective has
    /// no seat.
    pub fn evaluate_seated(
        &self,
        kernel: Kernel,
        designs: &[(Design, crate::input::truck::SeatSpec)],
        stop_allowance_m: f64,
        keep_inputs: bool,
    ) -> Vec<ScenarioValue> {
        assert!(
            self.seat.is_some(),
            "a seated evaluation needs a seat-pan objective"
        );
        if designs.is_empty() {
            return vec![];
        }
        let built;
        let tables: &[Result<CaseInputs>] = match (keep_inputs, self.inputs.get()) {
            (_, Some(kept)) => kept,
            (true, None) => self.inputs.get_or_init(|| Arc::new(self.case_inputs())),
            (false, None) => {
                built = self.case_inputs();
                &built
            }
        };
        let groups: Vec<Vec<ScenarioValue>> = designs
            .par_chunks(kernel.lanes())
            .map(|group| {
                let xs: Vec<Design> = group.iter().map(|d| d.0).collect();
                let seats: Vec<std::result::Result<SeatParams, String>> = group
                    .iter()
                    .map(|(_, s)| {
                        crate::input::truck::check_seat(s, "design")
                            .map(|()| SeatParams::new(s))
                            .map_err(|e| e.to_string())
                    })
                    .collect();
                self.evaluate_group(kernel, &xs, Some((&seats, stop_allowance_m)), tables)
            })
            .collect();
        groups.into_iter().flatten().collect()
    }

    /// The road and manoeuvre inputs of run `case` (an index into the
    /// scenario's runs), built on first use and shared with the passive
    /// evaluation; or why the case cannot be run.
    pub(crate) fn drive_table(&self, case: usize) -> std::result::Result<&DriveTable, String> {
        let tables = self.inputs.get_or_init(|| Arc::new(self.case_inputs()));
        match &tables[case] {
            Ok(c) => Ok(&c.table),
            Err(e) => Err(e.to_string()),
        }
    }

    /// The inputs of every case of the scenario, or why a case cannot be
    /// run (the filter's error, then the run's checks).
    fn case_inputs(&self) -> Vec<Result<CaseInputs>> {
        let dt = self.scenario.dt_s;
        self.scenario
            .cases
            .par_iter()
            .zip(&self.profiles)
            .zip(&self.params)
            .map(|((_, profile), params)| {
                let seat = match self.scenario.cabin_objective {
                    CabinObjective::Unweighted | CabinObjective::SeatAw => None,
                    CabinObjective::Weighted => {
                        let filter = WeightingFilter::new(Weighting::Wk, 1.0 / dt)
                            .map_err(Error::Comfort)?;
                        Some(SeatWeighting::new(&filter))
                    }
                    CabinObjective::AV => {
                        let wk = WeightingFilter::new(Weighting::Wk, 1.0 / dt)
                            .map_err(Error::Comfort)?;
                        let wd = WeightingFilter::new(Weighting::Wd, 1.0 / dt)
                            .map_err(Error::Comfort)?;
                        Some(SeatWeighting::three_axis(
                            &wd,
                            &wk,
                            self.truck.cabin.seat_z_m,
                        ))
                    }
                };
                let pan = if self.scenario.cabin_objective.needs_seat() {
                    Some(WeightingFilter::new(Weighting::Wk, 1.0 / dt).map_err(Error::Comfort)?)
                } else {
                    None
                };
                let table = DriveTable::new(&self.road, params.L, profile, dt)?;
                Ok(CaseInputs { table, seat, pan })
            })
            .collect()
    }

    /// Up to [`Kernel::lanes`] designs through every case, together: the
    /// one design evaluation, whatever the lane type.
    ///
    /// With `seats` (one per design, and the allowed end-stop penetration,
    /// m), each design's lane carries its own seat (a seat that cannot be
    /// built fails its design) and the seat's end-stop penetration beyond
    /// the allowance joins the violation; without, every lane carries the
    /// truck's seat, if the objective needs one.
    fn evaluate_group(
        &self,
        kernel: Kernel,
        xs: &[Design],
        seats: Option<(&[std::result::Result<SeatParams, String>], f64)>,
        tables: &[Result<CaseInputs>],
    ) -> Vec<ScenarioValue> {
        let [lo, hi] = self.stroke_band;
        let mut outs: Vec<ScenarioValue> = xs
            .iter()
            .map(|_| ScenarioValue {
                objectives: [f64::INFINITY; 3],
                band_violation_m: 0.0,
                violation_m: 0.0,
                strokes_mm: [f64::NAN; 4],
                failure: None,
                control: None,
                seat: None,
            })
            .collect();
        // The struts of each design; `None` once a design is out (bad
        // design or seat, no equilibrium, failed run).
        let mut struts: Vec<Option<Struts>> = xs
            .iter()
            .zip(&mut outs)
            .enumerate()
            .map(|(d, (x, out))| {
                let checked = x.check(&self.truck, "design").map_err(|e| e.to_string());
                let seat = seats.map_or(Ok(()), |(s, _)| {
                    s[d].as_ref().map(|_| ()).map_err(Clone::clone)
                });
                match checked.and(seat) {
                    Ok(()) => Some(x.struts(&self.truck.strut)),
                    Err(e) => {
                        out.band_violation_m = FAILED_RUN_PENALTY;
                        out.failure = Some(e);
                        None
                    }
                }
            })
            .collect();
        // The seat of design `d`'s lane.
        let seat_of = |d: usize| -> Option<&SeatParams> {
            match seats {
                Some((s, _)) => s[d].as_ref().ok(),
                None => self.seat.as_ref(),
            }
        };
        let mut stats: Vec<Vec<Statistics>> = vec![vec![]; xs.len()];
        for (c, (case, table)) in self.scenario.cases.iter().zip(tables).enumerate() {
            let mut lanes: Vec<Lane> = vec![];
            for (d, slot) in struts.iter_mut().enumerate() {
                let Some(s) = slot else { continue };
                let model = self.model(c, s);
                match solve_equilibrium(&model) {
                    Ok(eq) => lanes.push(Lane {
                        design: d,
                        model,
                        y0: eq.state(),
                    }),
                    Err(e) => {
                        outs[d].band_violation_m =
                            NO_EQUILIBRIUM_PENALTY + static_excursion(&model, lo, hi);
                        outs[d].failure = Some(format!("{}: {e}", case.load));
                        *slot = None;
                    }
                }
            }
            if lanes.is_empty() {
                break;
            }
            let inputs = match table {
                Ok(t) => t,
                Err(e) => {
                    for lane in &lanes {
                        outs[lane.design].band_violation_m = FAILED_RUN_PENALTY;
                        outs[lane.design].failure = Some(format!("{}: {e}", case.load));
                        struts[lane.design] = None;
                    }
                    continue;
                }
            };
            // Lanes beyond the live ones repeat the last; their results are
            // dropped.
            let models: Vec<&Model> = lanes.iter().map(|l| &l.model).collect();
            let states: Vec<&State> = lanes.iter().map(|l| &l.y0).collect();
            let batch = Model::side_by_side(&models);
            let lane_seats: Option<Vec<SeatParams>> =
                lanes.iter().map(|l| seat_of(l.design).cloned()).collect();
            let seat_lanes = lane_seats.map(|s| SeatLanes::side_by_side(&s));
            let ride = seat_lanes
                .as_ref()
                .zip(inputs.pan.as_ref())
                .map(|(seats, wk)| BatchSeats { seats, wk });
            let run = integrate_batch_seated(
                kernel,
                &batch,
                &pack_states(&states),
                &inputs.table,
                inputs.seat.as_ref(),
                ride,
            );
            for (k, lane) in lanes.iter().enumerate() {
                let d = lane.design;
                match run.failure[k] {
                    Some(f) => {
                        let e = Error::NonFinite {
                            time_s: f.time_s,
                            dof: f.dof,
                            dof_name: state_name(f.dof),
                        };
                        outs[d].band_violation_m = FAILED_RUN_PENALTY;
                        outs[d].failure = Some(format!("{}: {e}", case.load));
                        struts[d] = None;
                    }
                    None => stats[d].push(run.lane(k)),
                }
            }
        }
        for (d, out) in outs.iter_mut().enumerate() {
            if struts[d].is_some() {
                let (mut objectives, strokes, violation) = combine(&stats[d], lo, hi);
                match self.scenario.cabin_objective {
                    CabinObjective::Unweighted => {}
                    CabinObjective::Weighted => {
                        let t: f64 = stats[d].iter().map(|s| s.duration).sum();
                        let int: f64 = stats[d].iter().map(|s| s.int_seat_weighted2).sum();
                        objectives[0] = (int / t).sqrt();
                    }
                    CabinObjective::AV => objectives[0] = seat_a_v(&stats[d]),
                    CabinObjective::SeatAw => objectives[0] = pan_a_w(&stats[d]),
                }
                out.objectives = objectives;
                out.strokes_mm = strokes;
                out.band_violation_m = violation;
                out.seat = seat_of(d).map(|p| seat_value(&stats[d], p));
            }
            if !out.band_violation_m.is_finite() {
                out.band_violation_m = FAILED_RUN_PENALTY;
            }
            out.violation_m = out.band_violation_m;
            if let (Some((_, allowance)), Some(v)) = (seats, out.seat) {
                out.violation_m += if v.stop_penetration_mm.is_finite() {
                    (v.stop_penetration_mm * 1e-3 - allowance).max(0.0)
                } else {
                    FAILED_RUN_PENALTY
                };
            }
        }
        outs
    }
}

/// One live lane of a run: design index, model and starting state.
struct Lane {
    design: usize,
    model: Model,
    y0: State,
}

/// The vector sum `a_v` (ISO 2631-1 8.2.3, `k = 1.4, 1.4, 1`) over the
/// runs: `k_i^2 a_wi^2` summed over the axes, each run's mean-removed sums
/// pooled over the samples of every run.
fn seat_a_v(stats: &[Statistics]) -> f64 {
    let k = crate::comfort::triaxial::K_HEALTH;
    let mut n = 0usize;
    let mut sum = 0.0;
    for s in stats {
        let Some(x) = &s.seat_axes else {
            return f64::NAN;
        };
        n += x.samples;
        let c = x.sum_centred2();
        sum += (0..3).map(|i| k[i] * k[i] * c[i]).sum::<f64>();
    }
    (sum / n.max(1) as f64).sqrt()
}

/// The seat's travel over the runs: the most travel used and how far the
/// seat went into its end-stop bumpers beyond the free travel `p.free`
/// (mm); infinite if a run had no seat.
fn seat_value(stats: &[Statistics], p: &SeatParams) -> SeatValue {
    let mut v = SeatValue {
        travel_used_mm: 0.0,
        stop_penetration_mm: 0.0,
    };
    for s in stats {
        let Some(r) = &s.seat_ride else {
            return SeatValue {
                travel_used_mm: f64::INFINITY,
                stop_penetration_mm: f64::INFINITY,
            };
        };
        v.travel_used_mm = v.travel_used_mm.max(r.travel_used_m() * 1e3);
        let beyond = r.compression_max_m.max(r.extension_max_m) - p.free;
        v.stop_penetration_mm = v.stop_penetration_mm.max(beyond.max(0.0) * 1e3);
    }
    v
}

/// The seat pan's `Wk` r.m.s. `a_w` over the runs (ISO 2631-1 6.4.2):
/// each run's mean-removed sum of squares pooled over the samples of
/// every run; NaN if a run had no seat.
fn pan_a_w(stats: &[Statistics]) -> f64 {
    let mut n = 0usize;
    let mut sum = 0.0;
    for s in stats {
        let Some((ride, pan)) = s.seat_ride.as_ref().and_then(|r| Some((r, r.pan?))) else {
            return f64::NAN;
        };
        n += ride.samples;
        sum += pan.sum_centred2(ride.samples);
    }
    (sum / n.max(1) as f64).sqrt()
}

/// Combines run statistics into the objectives, strokes and violation
/// (docs/model.md Section 8).
pub fn combine(stats: &[Statistics], lo: f64, hi: f64) -> ([f64; 3], [f64; 4], f64) {
    let t: f64 = stats.iter().map(|s| s.duration).sum();
    let rms = |f: &dyn Fn(&Statistics) -> f64| (stats.iter().map(f).sum::<f64>() / t).sqrt();
    let deg = 180.0 / std::f64::consts::PI;
    let objectives = [
        rms(&|s| s.int_cabin_acc2),
        rms(&|s| s.int_dq2[4]) * deg,
        rms(&|s| s.int_dq2[5]) * deg,
    ];
    let mut smin = [f64::INFINITY; 4];
    let mut smax = [f64::NEG_INFINITY; 4];
    for s in stats {
        for j in 0..4 {
            smin[j] = smin[j].min(s.stroke_min[j]);
            smax[j] = smax[j].max(s.stroke_max[j]);
        }
    }
    let mut violation = 0.0;
    for j in 0..4 {
        violation += (smax[j] - hi).max(0.0).max(lo - smin[j]);
    }
    let strokes = [
        smax[0].max(smax[1]) * 1e3,
        smax[2].max(smax[3]) * 1e3,
        smin[0].min(smin[1]) * 1e3,
        smin[2].min(smin[3]) * 1e3,
    ];
    (objectives, strokes, violation.max(0.0))
}

/// How far the statically determined strut strokes lie outside the usable
/// travel (the band, or less where the gas volume runs out first), in m
/// summed over the struts: it grows with how much gas is missing or in
/// excess.
pub(crate) fn static_excursion(model: &Model, lo: f64, hi: f64) -> f64 {
    let loads = crate::model::static_strut_loads(model);
    (0..4)
        .map(|j| {
            let s = model.gas[j].stroke_for_force(loads[j].max(1.0));
            // Usable travel ends at the band's top or where the gas runs out.
            let top = hi.min(model.gas[j].s_lin);
            if s.is_finite() {
                (s - top).max(0.0).max(lo - s).max(0.0)
            } else {
                1.0
            }
        })
        .sum()
}
