//! Runs with controlled struts (docs/control.md): the time loop of
//! [`super::rk4`] with a strut controller, for a batch of designs (the
//! optimisation's fast path, like [`super::side_by_side`]) or one run.

use super::rk4;
use super::side_by_side::{BatchStatistics, DriveTable, TableDrive};
use super::stats::{LaneStats, SeatWeighting};
use crate::control::active::ActiveLanes;
use crate::control::design::{ActiveParams, SemiActiveParams};
use crate::control::hardware::ControlHardware;
use crate::control::lanes::ControlStatistics;
use crate::control::semi_active::SemiActiveLanes;
use crate::lanes::{Kernel, Lanes, F4, MAX_LANES};
use crate::model::kernel::{LaneModel, LaneStates};
use crate::model::{Model, State, N_STATE};

/// The controllers of a batch, lane by lane.
#[derive(Clone, Debug)]
pub enum ControlLanes<'a> {
    /// Semi-active struts: each lane's model, starting state and controller.
    SemiActive(Vec<(&'a Model, &'a State, &'a SemiActiveParams)>),
    /// Active struts.
    Active(Vec<(&'a Model, &'a State, &'a ActiveParams)>),
}

/// The controllers of a batch and their shared hardware.
#[derive(Clone, Debug)]
pub struct ControlSetup<'a> {
    /// Sensors, valves and pumps.
    pub hardware: &'a ControlHardware,
    /// Seed of the accelerometer noise (the road seed).
    pub noise_seed: u64,
    /// The lanes' controllers.
    pub lanes: ControlLanes<'a>,
}

impl ControlSetup<'_> {
    fn len(&self) -> usize {
        match &self.lanes {
            ControlLanes::SemiActive(v) => v.len(),
            ControlLanes::Active(v) => v.len(),
        }
    }

    fn shifted(&self, first: usize) -> ControlSetup<'_> {
        let last = self.len() - 1;
        let take = |n: usize| (first..n.max(first + 1)).map(move |l| l.min(last));
        ControlSetup {
            hardware: self.hardware,
            noise_seed: self.noise_seed,
            lanes: match &self.lanes {
                ControlLanes::SemiActive(v) => {
                    ControlLanes::SemiActive(take(v.len()).map(|l| v[l]).collect())
                }
                ControlLanes::Active(v) => {
                    ControlLanes::Active(take(v.len()).map(|l| v[l]).collect())
                }
            },
        }
    }
}

/// [`super::side_by_side::integrate_batch_with`] with controlled struts: every
/// lane of `model` driven by its controller of `control` (the same lanes).
///
/// # Panics
///
/// As `integrate_batch_with`, and if `control` has another number of lanes
/// than `model`.
pub fn integrate_batch_controlled(
    kernel: Kernel,
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    control: &ControlSetup,
) -> (BatchStatistics, Vec<ControlStatistics>) {
    assert!(
        kernel.available(),
        "the CPU cannot run the {} kernel",
        kernel.name()
    );
    assert!(
        model.wheelbase() == table.wheelbase(),
        "the drive table was made for another wheelbase"
    );
    assert_eq!(control.len(), model.lanes(), "one controller per lane");
    let mut out = BatchStatistics {
        lanes: model.lanes(),
        runs: Vec::with_capacity(model.lanes()),
        failure: [None; MAX_LANES],
    };
    let mut ctl = Vec::with_capacity(model.lanes());
    let mut first = 0;
    while first < model.lanes() {
        let (pass_model, pass_y0, pass_ctl) = if first == 0 {
            (model.clone(), *y0, control.shifted(0))
        } else {
            let last = model.lanes() - 1;
            let y: LaneStates =
                std::array::from_fn(|i| std::array::from_fn(|l| y0[i][(first + l).min(last)]));
            (model.shifted(first), y, control.shifted(first))
        };
        let (runs, failure, stats) =
            run_kernel(kernel, &pass_model, &pass_y0, table, seat, &pass_ctl);
        let n = kernel.lanes().min(model.lanes() - first);
        out.runs.extend(runs.into_iter().take(n));
        ctl.extend(stats.into_iter().take(n));
        out.failure[first..first + n].copy_from_slice(&failure[..n]);
        first += kernel.lanes();
    }
    (out, ctl)
}

type Pass = (
    Vec<super::Statistics>,
    [Option<rk4::LaneFailure>; MAX_LANES],
    Vec<ControlStatistics>,
);

fn run_kernel(
    kernel: Kernel,
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    control: &ControlSetup,
) -> Pass {
    match kernel {
        Kernel::Scalar => run::<f64>(model, y0, table, seat, control),
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 (asserted by the caller).
        Kernel::Avx2 => unsafe { run_avx2(model, y0, table, seat, control) },
        #[cfg(all(target_arch = "x86_64", haulride_avx512))]
        // SAFETY: the CPU has AVX-512F (asserted by the caller).
        Kernel::Avx512 => unsafe { run_avx512(model, y0, table, seat, control) },
        _ => run::<F4>(model, y0, table, seat, control),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    control: &ControlSetup,
) -> Pass {
    run::<crate::lanes::x86::Avx2F4>(model, y0, table, seat, control)
}

#[cfg(all(target_arch = "x86_64", haulride_avx512))]
#[target_feature(enable = "avx512f")]
fn run_avx512(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    control: &ControlSetup,
) -> Pass {
    run::<crate::lanes::x86::Avx512F8>(model, y0, table, seat, control)
}

#[inline(always)]
fn run<V: Lanes>(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    control: &ControlSetup,
) -> Pass {
    let start: [V; N_STATE] = std::array::from_fn(|i| V::from_array(&y0[i]));
    let mut stats = LaneStats::<V, false>::new(&start, model.seat(), seat);
    let inputs = &table.inputs[..2 * table.steps() + 1];
    let dt = table.dt();
    let hw = control.hardware;
    let (failure, ctl) = match &control.lanes {
        ControlLanes::SemiActive(v) => {
            let mut c =
                SemiActiveLanes::<V>::new(v, hw, dt, table.steps(), control.noise_seed, false);
            let f = rk4::run_controlled(
                model,
                &start,
                dt,
                table.steps(),
                &mut TableDrive(inputs),
                &mut stats,
                &mut c,
            );
            (f, c.statistics())
        }
        ControlLanes::Active(v) => {
            let mut c = ActiveLanes::<V>::new(v, hw, dt, table.steps(), control.noise_seed, false);
            let f = rk4::run_controlled(
                model,
                &start,
                dt,
                table.steps(),
                &mut TableDrive(inputs),
                &mut stats,
                &mut c,
            );
            (f, c.statistics())
        }
    };
    (stats.finish(V::N), failure, ctl)
}

/// One recorded run with the struts a truck file's `[control]` section
/// gives them: the run's statistics and time series (as
/// [`crate::sim::scenario::Prepared::run_recorded`]) and, with a
/// controller, what it did and, for lane 0, its signals at every sample.
#[derive(Clone, Debug)]
pub struct ControlledRun {
    /// The run's statistics.
    pub stats: super::Statistics,
    /// The recorded time series.
    pub series: super::TimeSeries,
    /// What the controller did; `None` for passive struts.
    pub control: Option<ControlStatistics>,
    /// The controller's signals at every sample; `None` for passive struts.
    pub trace: Option<crate::control::lanes::ControlTrace>,
}

impl crate::sim::scenario::Prepared {
    /// [`crate::sim::scenario::Prepared::run_recorded`] with the struts of
    /// `control` (docs/control.md): passive struts run the passive time
    /// loop itself; a controller runs in the same kernel with its state
    /// beside the integrator. The accelerometer noise comes from
    /// `noise_seed` (the road seed).
    pub fn run_recorded_controlled(
        &self,
        road: &crate::road::RoadProfile,
        profile: &crate::input::manoeuvre::DrivingProfile,
        dt: f64,
        output_hz: f64,
        control: &crate::control::section::ControlSection,
        noise_seed: u64,
    ) -> crate::error::Result<ControlledRun> {
        use crate::control::design::ControlDesign;
        if control.controller == ControlDesign::Passive {
            let (stats, series) = self.run_recorded(road, profile, dt, output_hz)?;
            return Ok(ControlledRun {
                stats,
                series,
                control: None,
                trace: None,
            });
        }
        // The run's checks before the controller's trace is sized by them.
        self.recorder(road, profile, dt, output_hz)?;
        let hardware = control.hardware();
        let y0 = self.equilibrium.state();
        let steps = crate::sim::step_count(profile.duration, dt);
        let lane = [(&self.model, &y0)];
        let (stats, series, control_stats, trace) = match &control.controller {
            ControlDesign::Passive => unreachable!("handled above"),
            ControlDesign::SemiActive(p) => {
                let mut c = SemiActiveLanes::<f64>::new(
                    &[(lane[0].0, lane[0].1, p)],
                    &hardware,
                    dt,
                    steps,
                    noise_seed,
                    true,
                );
                let (stats, series) =
                    self.run_recorded_with(road, profile, dt, output_hz, &mut c)?;
                (stats, series, c.statistics().remove(0), c.trace().cloned())
            }
            ControlDesign::Active(p) => {
                let mut c = ActiveLanes::<f64>::new(
                    &[(lane[0].0, lane[0].1, p)],
                    &hardware,
                    dt,
                    steps,
                    noise_seed,
                    true,
                );
                let (stats, series) =
                    self.run_recorded_with(road, profile, dt, output_hz, &mut c)?;
                (stats, series, c.statistics().remove(0), c.trace().cloned())
            }
        };
        Ok(ControlledRun {
            stats,
            series,
            control: Some(control_stats),
            trace,
        })
    }
}
