//! Time integration of one run (MODEL.md Section 11): fixed-step classical
//! Runge-Kutta 4 from the static equilibrium, with the road read at the
//! front and rear axle positions and the manoeuvre's inertial loads.
//!
//! What is kept of a run is decided by an [`Observer`]: the statistics of
//! the summary and the objectives ([`Statistics`]), or full time histories
//! ([`Recorder`]). The integration loop itself stores nothing. A recorded
//! run's cabin acceleration is evaluated after ISO 2631-1 by [`CabinWbv`].

pub mod batch;
mod recorder;
pub mod scenario;
mod stats;
mod summary;
mod wbv;

pub use recorder::{Recorder, TimeSeries};
pub use stats::Statistics;
pub use summary::{StrutSummary, Summary, TyreSummary};
pub use wbv::{CabinWbv, MeasurementPoint};

use crate::error::{Error, Result};
use crate::input::manoeuvre::{DrivingProfile, Kinematics};
use crate::model::{Equilibrium, Forces, Model, RoadInput, State, N_DOF, N_STATE};
use crate::road::RoadProfile;

/// Default integration step (s), MODEL.md Section 11.
pub const DEFAULT_DT: f64 = 1e-3;

/// Sees the state at every integration step `t_n = n*dt`, `n = 0..=N`.
pub trait Observer {
    /// Called once per step with the trapezoid weight of that step (`dt`
    /// inside, `dt/2` at both ends), the state, its accelerations and the
    /// force elements.
    fn observe(&mut self, step: &StepView);
}

/// Everything known at one integration step.
pub struct StepView<'a> {
    /// Step index `n`.
    pub index: usize,
    /// Time `t_n` (s).
    pub time: f64,
    /// Trapezoid weight of the step (s).
    pub weight: f64,
    /// State `[q, q_dot]`.
    pub state: &'a State,
    /// Accelerations `q_ddot`.
    pub accel: &'a [f64; N_DOF],
    /// Force elements.
    pub forces: &'a Forces,
    /// Speed, distance and manoeuvre.
    pub kinematics: &'a Kinematics,
    /// Road under the tyres.
    pub road: &'a RoadInput,
}

/// Road heights and rates under the axles at distance `s` and speed `v`:
/// front tyres read `S`, rear tyres `S - L` (MODEL.md Section 7).
#[inline(always)]
pub fn road_input(road: &RoadProfile, wheelbase: f64, s: f64, v: f64) -> RoadInput {
    let f = road.sample(s);
    let r = road.sample(s - wheelbase);
    RoadInput {
        q: [f.left, f.right, r.left, r.right],
        q_dot: [
            f.dleft_ds * v,
            f.dright_ds * v,
            r.dleft_ds * v,
            r.dright_ds * v,
        ],
    }
}

fn first_non_finite(y: &State) -> Option<usize> {
    y.iter().position(|v| !v.is_finite())
}

/// Number of steps of a run of `duration` with step `dt`.
pub fn step_count(duration: f64, dt: f64) -> usize {
    (duration / dt).round().max(1.0) as usize
}

/// The checks every run passes before its first step: a step in
/// `(0, 0.01]` s and a road that covers the whole run.
pub(crate) fn check_run(road: &RoadProfile, profile: &DrivingProfile, dt: f64) -> Result<()> {
    if !(dt.is_finite() && dt > 0.0 && dt <= 0.01) {
        return Err(Error::invalid(
            "scenario",
            "dt",
            format!("{dt} s"),
            "must be greater than 0 and at most 0.01 s",
        ));
    }
    let needed = profile.total_distance();
    if needed > road.length() {
        return Err(Error::Scenario(format!(
            "the run covers {needed:.1} m but the road profile ends at {:.1} m; shorten the run \
             (its duration or speed) or give a longer profile (a road is never extrapolated)",
            road.length()
        )));
    }
    Ok(())
}

/// Integrates one run from the static equilibrium `eq` over the driving
/// profile, feeding every step to `observer`.
pub fn integrate(
    model: &Model,
    eq: &Equilibrium,
    road: &RoadProfile,
    profile: &DrivingProfile,
    dt: f64,
    observer: &mut dyn Observer,
) -> Result<()> {
    check_run(road, profile, dt)?;
    let n = step_count(profile.duration, dt);
    let wb = model.params.L;
    let mut y = eq.state();
    let mut kin = profile.at(0.0);
    let mut rin = road_input(road, wb, kin.distance, kin.speed);
    for i in 0..=n {
        let t = i as f64 * dt;
        let forces = model.forces(&y, &rin);
        let gf = model.generalised_forces(&forces, &kin.inertial);
        let acc = model.accelerations_of(&gf);
        let weight = if i == 0 || i == n { 0.5 * dt } else { dt };
        observer.observe(&StepView {
            index: i,
            time: t,
            weight,
            state: &y,
            accel: &acc,
            forces: &forces,
            kinematics: &kin,
            road: &rin,
        });
        if i == n {
            break;
        }
        let mut k1 = [0.0; N_STATE];
        k1[..N_DOF].copy_from_slice(&y[N_DOF..]);
        k1[N_DOF..].copy_from_slice(&acc);
        let kin_h = profile.at(t + 0.5 * dt);
        let rin_h = road_input(road, wb, kin_h.distance, kin_h.speed);
        let kin_e = profile.at(t + dt);
        let rin_e = road_input(road, wb, kin_e.distance, kin_e.speed);
        let stage = |base: &State, k: &State, h: f64| -> State {
            let mut out = *base;
            for j in 0..N_STATE {
                out[j] += h * k[j];
            }
            out
        };
        let k2 = model.derivative(&stage(&y, &k1, 0.5 * dt), &rin_h, &kin_h.inertial);
        let k3 = model.derivative(&stage(&y, &k2, 0.5 * dt), &rin_h, &kin_h.inertial);
        let k4 = model.derivative(&stage(&y, &k3, dt), &rin_e, &kin_e.inertial);
        for j in 0..N_STATE {
            y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        if let Some(dof) = first_non_finite(&y) {
            return Err(Error::NonFinite {
                time_s: t + dt,
                dof,
                dof_name: crate::model::state_name(dof),
            });
        }
        kin = kin_e;
        rin = rin_e;
    }
    Ok(())
}
