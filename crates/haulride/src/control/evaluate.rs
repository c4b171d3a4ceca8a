//! Controlled designs through an optimisation scenario (docs/control.md
//! Section 7): every run of the scenario's cases on its road, the designs
//! side by side in the batched kernel with their controllers, combined into
//! the optimisation's objectives and stroke violation, with the tyre
//! lift-off time and the pump power beside them.

use super::design::{ActiveParams, ControlDesign, SemiActiveParams};
use super::hardware::ControlHardware;
use crate::input::design::Design;
use crate::input::truck::TruckSpec;
use crate::lanes::{Kernel, MAX_LANES};
use crate::model::kernel::pack_states;
use crate::model::{solve_equilibrium, Model, Params, State};
use crate::sim::controlled::{integrate_batch_controlled, ControlLanes, ControlSetup};
use crate::sim::Statistics;
use crate::tuning::one_road::static_excursion;
use crate::tuning::{combine, Evaluator, RoadScenario, NO_EQUILIBRIUM_PENALTY};
use rayon::prelude::*;
use serde::Serialize;

/// One controlled design's result on a scenario.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ControlledOutcome {
    /// Cabin r.m.s. acceleration (m/s^2), chassis roll and pitch r.m.s.
    /// (deg), over every run, as the optimisation's objectives.
    pub objectives: [f64; 3],
    /// Largest front, largest rear, smallest front, smallest rear stroke (mm).
    pub strokes_mm: [f64; 4],
    /// Stroke-band violation (m; 0 when every strut stayed in the band);
    /// of a design that could not be run, the optimisation's penalty
    /// (graded by the static strokes for a design without static
    /// equilibrium, infinite otherwise).
    pub violation: f64,
    /// Tyre lift-off time, the six tyres and every run summed (s).
    pub liftoff_s: f64,
    /// Mean pump power of the truck over every run (kW; 0 without pumps).
    pub mean_power_kw: f64,
    /// Why the design could not be evaluated, if it could not.
    pub failed: Option<String>,
}

/// Runs every design of `designs` (eight strut values and a controller,
/// all of one kind) through the cases of the first scenario of `ev` on its
/// road: [`evaluate_controlled_on`] of that scenario.
///
/// # Panics
///
/// If the designs are of different kinds.
pub fn evaluate_controlled(
    ev: &Evaluator,
    designs: &[([f64; 8], ControlDesign)],
    hardware: &ControlHardware,
) -> Vec<ControlledOutcome> {
    evaluate_controlled_on(ev.first(), designs, hardware)
}

/// Runs every design of `designs` (eight strut values and a controller,
/// all of one kind) through the cases of the scenario `road` on its road,
/// with the hardware `hardware` and the accelerometer noise of the road
/// seed. A passive design runs as an active strut with zero gains and
/// levelling off, which is the passive run bit for bit and keeps the
/// lift-off time. A design that cannot be run (values out of range, no
/// static equilibrium, a run that stops being finite) fails alone, with
/// the reason; the others of its group of lanes are unaffected, since the
/// lanes are independent. The result is in the order of `designs` and
/// independent of the thread count (the groups of eight lanes are
/// independent).
///
/// # Panics
///
/// If the designs are of different kinds.
pub fn evaluate_controlled_on(
    road: &RoadScenario,
    designs: &[([f64; 8], ControlDesign)],
    hardware: &ControlHardware,
) -> Vec<ControlledOutcome> {
    let kind = designs.first().map(|d| d.1.kind());
    assert!(
        designs.iter().all(|d| Some(d.1.kind()) == kind),
        "one kind of controller per call"
    );
    let mut hw = hardware.clone();
    let designs: Vec<([f64; 8], ControlDesign)> = designs
        .iter()
        .map(|(x, c)| match c {
            ControlDesign::Passive => {
                hw.pump.levelling_s = 0.0;
                (*x, ControlDesign::Active(ActiveParams::default()))
            }
            _ => (*x, c.clone()),
        })
        .collect();
    designs
        .par_chunks(MAX_LANES)
        .flat_map_iter(|group| evaluate_group(road, group, &hw))
        .collect()
}

fn failed(why: String) -> ControlledOutcome {
    ControlledOutcome {
        objectives: [f64::INFINITY; 3],
        strokes_mm: [f64::NAN; 4],
        violation: f64::INFINITY,
        liftoff_s: f64::INFINITY,
        mean_power_kw: f64::INFINITY,
        failed: Some(why),
    }
}

fn evaluate_group(
    road: &RoadScenario,
    group: &[([f64; 8], ControlDesign)],
    hw: &ControlHardware,
) -> Vec<ControlledOutcome> {
    let [lo, hi] = road.stroke_band;
    let mut runs: Vec<Vec<Statistics>> = vec![vec![]; group.len()];
    let mut liftoff = vec![0.0; group.len()];
    let mut work = vec![0.0; group.len()];
    let mut time = 0.0;
    let mut penalty = vec![f64::INFINITY; group.len()];
    // Each design's truck; the reason once a design is out.
    let mut trucks: Vec<std::result::Result<TruckSpec, String>> = group
        .iter()
        .map(|(x, _)| {
            Design::from_slice(x)
                .ok_or_else(|| "a design needs its eight values".to_string())
                .and_then(|d| d.apply(&road.truck, "design").map_err(|e| e.to_string()))
        })
        .collect();
    for (c, (case, profile)) in road.runs().enumerate() {
        let table = match road.drive_table(c) {
            Ok(t) => t,
            Err(e) => {
                return group
                    .iter()
                    .map(|_| failed(format!("{}: {e}", case.load)))
                    .collect()
            }
        };
        let mut live: Vec<usize> = vec![];
        let mut models = vec![];
        let mut states: Vec<State> = vec![];
        for (d, truck) in trucks.iter_mut().enumerate() {
            let Ok(t) = truck else { continue };
            let m = Model::new(&Params::new(t, case.load)).with_bump_stops_at(hi);
            match solve_equilibrium(&m) {
                Ok(eq) => {
                    states.push(eq.state());
                    models.push(m);
                    live.push(d);
                }
                Err(e) => {
                    penalty[d] = NO_EQUILIBRIUM_PENALTY + static_excursion(&m, lo, hi);
                    *truck = Err(format!("{}: {e}", case.load));
                }
            }
        }
        if live.is_empty() {
            break;
        }
        let refs: Vec<&Model> = models.iter().collect();
        let ys: Vec<&State> = states.iter().collect();
        let batch = Model::side_by_side(&refs);
        let y0 = pack_states(&ys);
        let lanes = match &group[0].1 {
            ControlDesign::SemiActive(_) => ControlLanes::SemiActive(
                live.iter()
                    .enumerate()
                    .map(|(l, &d)| (refs[l], ys[l], semi(&group[d].1)))
                    .collect(),
            ),
            _ => ControlLanes::Active(
                live.iter()
                    .enumerate()
                    .map(|(l, &d)| (refs[l], ys[l], active(&group[d].1)))
                    .collect(),
            ),
        };
        let setup = ControlSetup {
            hardware: hw,
            noise_seed: road.scenario.road_seed,
            lanes,
        };
        let (out, ctl) =
            integrate_batch_controlled(Kernel::detect(), &batch, &y0, table, None, &setup);
        time += profile.duration;
        for (l, &d) in live.iter().enumerate() {
            if out.failure[l].is_some() {
                trucks[d] = Err(format!("{}: a run stopped being finite", case.load));
                continue;
            }
            runs[d].push(out.runs[l].clone());
            liftoff[d] += ctl[l].liftoff_s.iter().sum::<f64>();
            work[d] += ctl[l].pump_work_j.map_or(0.0, |w| w.iter().sum());
        }
    }
    (0..group.len())
        .map(|d| {
            if let Err(e) = &trucks[d] {
                return ControlledOutcome {
                    violation: penalty[d],
                    ..failed(e.clone())
                };
            }
            let (objectives, strokes_mm, violation) = combine(&runs[d], lo, hi);
            ControlledOutcome {
                objectives,
                strokes_mm,
                violation,
                liftoff_s: liftoff[d],
                mean_power_kw: work[d] / time * 1e-3,
                failed: None,
            }
        })
        .collect()
}

fn semi(c: &ControlDesign) -> &SemiActiveParams {
    match c {
        ControlDesign::SemiActive(p) => p,
        _ => unreachable!("one kind per call"),
    }
}

fn active(c: &ControlDesign) -> &ActiveParams {
    match c {
        ControlDesign::Active(p) => p,
        _ => unreachable!("one kind per call"),
    }
}
