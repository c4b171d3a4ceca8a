//! The optimisation's fast path: several designs integrated together by
//! the one time loop of [`super::rk4`] (docs/model.md Section 11), keeping only
//! what [`crate::tuning::combine`] needs.
//!
//! - The road and manoeuvre inputs of a run depend only on time, so they
//!   are evaluated once per load case into a [`DriveTable`] (at the same
//!   instants and with the same arithmetic as [`super::integrate`]) and read
//!   by every batch.
//! - The time loop allocates nothing and stores no signal: the statistics
//!   accumulator [`LaneStats`] keeps the integrals and extremes of the
//!   objectives on the fly.
//! - The loop is generic over the lane type and compiled once per
//!   [`Kernel`]: one `f64` lane (the scalar path), portable code, AVX2
//!   (four lanes) and AVX-512 (eight lanes), the fastest the CPU has
//!   chosen at run time. The kernels of one arithmetic give bitwise the
//!   same results; the fused ones (AVX2, AVX-512) agree with the unfused
//!   ones to rounding ([`Kernel::fused`], docs/performance.md).

use super::ride::SeatRide;
use super::rk4::{self, entry_time, Drive};
use super::stats::LaneStats;
use super::{check_run, road_input, step_count, Statistics};
use crate::comfort::WeightingFilter;
use crate::error::Result;
use crate::input::manoeuvre::DrivingProfile;
use crate::lanes::count::{self, Counting, OpCount};
use crate::lanes::{Kernel, Lanes, F4, MAX_LANES};
use crate::model::kernel::{LaneModel, LaneStates};
use crate::model::seat::SeatLanes;
use crate::model::{Inertial, Model, RoadInput, State, N_STATE};
use crate::road::RoadProfile;

pub use super::rk4::LaneFailure;
pub use super::stats::{SeatWeighting, MAX_SECTIONS};

/// The suspended seats of a batch (one per lane, [`SeatLanes`]) riding on
/// the cab floor in the same time loop ([`super::SeatRide`]), with the
/// pan's vertical acceleration weighted on the fly by `wk` (ISO 2631-1
/// `Wk` at the run's rate): each lane's [`Statistics::seat_ride`].
#[derive(Clone, Copy, Debug)]
pub struct BatchSeats<'a> {
    /// The seats, lane `l` riding on lane `l`'s truck.
    pub seats: &'a SeatLanes,
    /// The pan's weighting filter.
    pub wk: &'a WeightingFilter,
}

/// The road and manoeuvre input of every RK4 stage of one run: entry `2i`
/// at step `t_i`, entry `2i + 1` at `t_i + dt/2`.
#[derive(Clone)]
pub struct DriveTable {
    dt: f64,
    steps: usize,
    wheelbase: f64,
    pub(crate) inputs: Vec<(RoadInput, Inertial)>,
}

impl std::fmt::Debug for DriveTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DriveTable")
            .field("dt", &self.dt)
            .field("steps", &self.steps)
            .field("wheelbase", &self.wheelbase)
            .finish_non_exhaustive()
    }
}

impl DriveTable {
    /// Evaluates the inputs of a run of `profile` on `road` with step `dt`
    /// for a truck of wheelbase `wheelbase` (m); fails like
    /// [`super::integrate`] for a bad step or a road that is too short.
    pub fn new(
        road: &RoadProfile,
        wheelbase: f64,
        profile: &DrivingProfile,
        dt: f64,
    ) -> Result<DriveTable> {
        check_run(road, profile, dt)?;
        let n = step_count(profile.duration, dt);
        let inputs = (0..2 * n + 1)
            .map(|k| {
                let kin = profile.at(entry_time(k, dt));
                (
                    road_input(road, wheelbase, kin.distance, kin.speed),
                    kin.inertial,
                )
            })
            .collect();
        Ok(DriveTable {
            dt,
            steps: n,
            wheelbase,
            inputs,
        })
    }

    /// Integration step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Number of steps `N` (the run has `N + 1` step points).
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The wheelbase the table was built for (m).
    pub fn wheelbase(&self) -> f64 {
        self.wheelbase
    }
}

/// A [`DriveTable`] read by the time loop.
pub(crate) struct TableDrive<'a>(pub(crate) &'a [(RoadInput, Inertial)]);

impl Drive for TableDrive<'_> {
    type Input = (RoadInput, Inertial);
    #[inline(always)]
    fn input(&mut self, k: usize) -> (RoadInput, Inertial) {
        self.0[k]
    }
}

/// What the optimisation keeps of a batch of runs, one [`Statistics`] per
/// lane with the figures of the objectives (duration, cabin acceleration,
/// chassis roll and pitch, stroke extremes, weighted seat acceleration).
#[derive(Clone, Debug, PartialEq)]
pub struct BatchStatistics {
    /// Number of meaningful lanes.
    pub lanes: usize,
    /// The runs, lane by lane; a failed lane's figures are meaningless.
    pub runs: Vec<Statistics>,
    /// Lanes whose state became non-finite.
    pub failure: [Option<LaneFailure>; MAX_LANES],
}

impl BatchStatistics {
    /// The statistics of lane `l`.
    pub fn lane(&self, l: usize) -> Statistics {
        self.runs[l].clone()
    }
}

/// Integrates the runs of every lane of `model` from the states `y0`
/// (their static equilibria, velocities zero) over the inputs of `table`,
/// with the fastest [`Kernel`] of this CPU ([`Kernel::detect`]); with
/// `seat`, the weighted seat acceleration is integrated too.
///
/// # Panics
///
/// As [`integrate_batch_with`].
pub fn integrate_batch(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    integrate_batch_with(Kernel::detect(), model, y0, table, seat)
}

/// [`integrate_batch`] with a chosen kernel; a model with more lanes than
/// the kernel runs in several passes (with the same results: the lanes are
/// independent).
///
/// # Panics
///
/// If the CPU lacks the kernel's instruction set or the table was made for
/// another wheelbase.
pub fn integrate_batch_with(
    kernel: Kernel,
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    integrate_batch_seated(kernel, model, y0, table, seat, None)
}

/// [`integrate_batch_with`] with, given `ride`, a suspended seat riding on
/// each lane's cab floor (one way: the trucks' statistics are those of
/// the runs without seats, bit for bit); each lane's statistics then carry
/// its seat's ([`Statistics::seat_ride`], with the pan's `Wk` sums).
///
/// # Panics
///
/// As [`integrate_batch_with`], and if `ride` has another number of lanes
/// than `model`.
pub fn integrate_batch_seated(
    kernel: Kernel,
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    ride: Option<BatchSeats<'_>>,
) -> BatchStatistics {
    if let Some(r) = &ride {
        assert!(
            r.seats.lanes() == model.lanes(),
            "{} seats for {} lanes",
            r.seats.lanes(),
            model.lanes()
        );
    }
    assert!(
        kernel.available(),
        "the CPU cannot run the {} kernel",
        kernel.name()
    );
    assert!(
        model.wheelbase() == table.wheelbase,
        "the drive table was made for another wheelbase"
    );
    let mut out = BatchStatistics {
        lanes: model.lanes(),
        runs: Vec::with_capacity(model.lanes()),
        failure: [None; MAX_LANES],
    };
    let mut first = 0;
    while first < model.lanes() {
        // The next lanes, moved down to lane 0.
        let (pass_model, pass_y0) = if first == 0 {
            (model.clone(), *y0)
        } else {
            let last = model.lanes() - 1;
            let y: LaneStates =
                std::array::from_fn(|i| std::array::from_fn(|l| y0[i][(first + l).min(last)]));
            (model.shifted(first), y)
        };
        let pass_seats = ride.map(|r| r.seats.shifted(first));
        let pass_ride = ride
            .zip(pass_seats.as_ref())
            .map(|(r, seats)| BatchSeats { seats, wk: r.wk });
        let (runs, failure) = run_kernel(kernel, &pass_model, &pass_y0, table, seat, pass_ride);
        let n = kernel.lanes().min(model.lanes() - first);
        out.runs.extend(runs.into_iter().take(n));
        out.failure[first..first + n].copy_from_slice(&failure[..n]);
        first += kernel.lanes();
    }
    out
}

/// What one pass of a kernel gives: the statistics and failures of its
/// lanes.
type Pass = (Vec<Statistics>, [Option<LaneFailure>; MAX_LANES]);

/// One pass of the kernel over the first [`Kernel::lanes`] lanes.
fn run_kernel(
    kernel: Kernel,
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    ride: Option<BatchSeats<'_>>,
) -> Pass {
    match kernel {
        Kernel::Scalar => run::<f64>(model, y0, table, seat, ride),
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 (asserted by the caller).
        Kernel::Avx2 => unsafe { run_avx2(model, y0, table, seat, ride) },
        #[cfg(all(target_arch = "x86_64", haulride_avx512))]
        // SAFETY: the CPU has AVX-512F (asserted by the caller).
        Kernel::Avx512 => unsafe { run_avx512(model, y0, table, seat, ride) },
        _ => run::<F4>(model, y0, table, seat, ride),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn run_avx2(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    ride: Option<BatchSeats<'_>>,
) -> Pass {
    run::<crate::lanes::x86::Avx2F4>(model, y0, table, seat, ride)
}

#[cfg(all(target_arch = "x86_64", haulride_avx512))]
#[target_feature(enable = "avx512f")]
fn run_avx512(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    ride: Option<BatchSeats<'_>>,
) -> Pass {
    run::<crate::lanes::x86::Avx512F8>(model, y0, table, seat, ride)
}

/// The time loop for `V::N` lanes at a time with the objectives'
/// statistics (and, with `ride`, the seats riding on the floor).
#[inline(always)]
fn run<V: Lanes>(
    model: &LaneModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
    ride: Option<BatchSeats<'_>>,
) -> Pass {
    let start: [V; N_STATE] = std::array::from_fn(|i| V::from_array(&y0[i]));
    let mut stats = LaneStats::<V, false>::new(&start, model.seat(), seat);
    let inputs = &table.inputs[..2 * table.steps + 1];
    let Some(r) = ride else {
        let failure = rk4::run(
            model,
            &start,
            table.dt,
            table.steps,
            &mut TableDrive(inputs),
            &mut stats,
        );
        return (stats.finish(V::N), failure);
    };
    let seats = SeatRide::<V>::new(r.seats, model.seat(), Some(r.wk), false);
    let mut both = (stats, seats);
    let failure = rk4::run(
        model,
        &start,
        table.dt,
        table.steps,
        &mut TableDrive(inputs),
        &mut both,
    );
    let (stats, seats) = both;
    let mut runs = stats.finish(V::N);
    for (run, s) in runs.iter_mut().zip(seats.finish(V::N)) {
        run.seat_ride = Some(s);
    }
    (runs, failure)
}

/// The lane operations of one run of `model` from `y0` over the inputs of
/// `table`, per lane, in the arithmetic of `kernel` (fused multiply-adds
/// or not, [`Kernel::fused`]), with the statistics of the objectives:
/// the one generic kernel run with the counting lane type
/// [`crate::lanes::count::Counting`].
pub fn operation_count(kernel: Kernel, model: &Model, y0: &State, table: &DriveTable) -> OpCount {
    if kernel.fused() {
        count_run::<true>(model, y0, table)
    } else {
        count_run::<false>(model, y0, table)
    }
}

fn count_run<const FUSED: bool>(model: &Model, y0: &State, table: &DriveTable) -> OpCount {
    let batch = Model::side_by_side(&[model]);
    let start: [Counting<FUSED>; N_STATE] = std::array::from_fn(|i| Counting(y0[i]));
    let mut stats = LaneStats::<Counting<FUSED>, false>::new(&start, batch.seat(), None);
    let inputs = &table.inputs[..2 * table.steps + 1];
    count::reset();
    rk4::run(
        &batch,
        &start,
        table.dt,
        table.steps,
        &mut TableDrive(inputs),
        &mut stats,
    );
    count::tally_now()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::load::LoadCase;
    use crate::input::manoeuvre::Manoeuvres;
    use crate::input::truck::TruckSpec;
    use crate::model::kernel::pack_states;
    use crate::model::{solve_equilibrium, Model, Params, State};
    use crate::sim::scenario::{generated_road, Prepared};

    /// Eight designs on a short run with every manoeuvre.
    fn setup() -> (Vec<Model>, Vec<State>, RoadProfile, DrivingProfile) {
        let truck = TruckSpec::cat775();
        let profile = DrivingProfile::new(20.0 / 3.6, 20.0, Manoeuvres::STANDARD).unwrap();
        let road = generated_road(&truck, 2000e-6, 7, 200.0).unwrap();
        let mut models = vec![];
        let mut states = vec![];
        for l in 0..MAX_LANES {
            let mut t = truck.clone();
            t.strut.front.P_g0_kpa = 1800.0 + 150.0 * l as f64;
            t.strut.rear.V_g0_l = 2.6 + 0.4 * l as f64;
            let m = Model::new(&Params::new(&t, LoadCase::Empty)).with_bump_stops_at(0.25);
            states.push(solve_equilibrium(&m).unwrap().state());
            models.push(m);
        }
        (models, states, road, profile)
    }

    #[test]
    fn operation_count_is_the_same_arithmetic_fused_or_not() {
        let (models, states, road, profile) = setup();
        let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
        let plain = operation_count(Kernel::Scalar, &models[0], &states[0], &table);
        let fused = operation_count(Kernel::Avx512, &models[0], &states[0], &table);
        assert_eq!(plain.fma, 0);
        assert!(fused.fma > 0);
        // Each fused multiply-add replaces a multiplication and an addition.
        assert_eq!(plain.flops(), fused.flops());
        assert_eq!(plain.mul, fused.mul + fused.fma);
        assert_eq!(plain.add, fused.add + fused.fma);
        assert_eq!(plain.other, fused.other);
        // Four right-hand sides per step and some hundred operations each.
        let per_step = plain.flops() / table.steps() as f64;
        assert!((400.0..4000.0).contains(&per_step), "{per_step}");
    }

    #[test]
    fn every_kernel_gives_the_bits_of_the_one_lane_run() {
        let (models, states, road, profile) = setup();
        let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
        let refs: Vec<&Model> = models.iter().collect();
        let ys: Vec<&State> = states.iter().collect();
        let batch = Model::side_by_side(&refs);
        let y0 = pack_states(&ys);
        // Every kernel on all eight lanes (the narrower ones in passes).
        let runs: Vec<BatchStatistics> = Kernel::ALL
            .into_iter()
            .filter(|k| k.available())
            .map(|k| integrate_batch_with(k, &batch, &y0, &table, None))
            .collect();
        assert!(runs.len() >= 2);
        // The kernels of one arithmetic agree bit for bit, the fused ones
        // with the unfused to rounding.
        let kernels: Vec<Kernel> = Kernel::ALL.into_iter().filter(|k| k.available()).collect();
        let fused_ref = kernels.iter().position(|k| k.fused());
        for (k, r) in kernels.iter().zip(&runs) {
            match fused_ref {
                Some(f) if k.fused() => {
                    assert_eq!(r, &runs[f], "{k:?}");
                    for l in 0..MAX_LANES {
                        let (a, b) = (r.lane(l), runs[0].lane(l));
                        let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
                        assert!(rel(a.int_cabin_acc2, b.int_cabin_acc2) < 1e-9, "{k:?} {l}");
                        assert!(rel(a.int_dq2[4], b.int_dq2[4]) < 1e-9, "{k:?} {l}");
                        assert!(rel(a.stroke_max[0], b.stroke_max[0]) < 1e-9, "{k:?} {l}");
                    }
                }
                _ => assert_eq!(r, &runs[0], "{k:?}"),
            }
        }
        // The same figures from the live inputs of `Prepared::run`.
        for (l, m) in models.iter().enumerate() {
            let p = Prepared::from_model(m.clone()).unwrap();
            let s = p.run(&road, &profile, 1e-3).unwrap();
            let b = runs[0].lane(l);
            assert_eq!(s.duration, b.duration);
            assert_eq!(s.int_cabin_acc2, b.int_cabin_acc2, "lane {l}");
            assert_eq!(s.int_dq2[4..6], b.int_dq2[4..6], "lane {l}");
            assert_eq!(s.stroke_min, b.stroke_min, "lane {l}");
            assert_eq!(s.stroke_max, b.stroke_max, "lane {l}");
        }
    }

    #[test]
    fn a_non_finite_lane_is_reported_and_leaves_the_others_alone() {
        let (models, mut states, road, profile) = setup();
        let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
        let refs: Vec<&Model> = models[..4].iter().collect();
        let batch = Model::side_by_side(&refs);
        let clean = {
            let ys: Vec<&State> = states[..4].iter().collect();
            integrate_batch(&batch, &pack_states(&ys), &table, None)
        };
        states[2][13] = f64::NAN; // theta_c_dot
        let ys: Vec<&State> = states[..4].iter().collect();
        let hurt = integrate_batch(&batch, &pack_states(&ys), &table, None);
        let f = hurt.failure[2].expect("lane 2 fails");
        assert_eq!(f.time_s, 1e-3);
        assert!(f.dof < N_STATE);
        for l in [0, 1, 3] {
            assert!(hurt.failure[l].is_none());
            assert_eq!(hurt.lane(l), clean.lane(l), "lane {l}");
        }
    }

    #[test]
    fn tables_check_the_run_like_integrate() {
        let (models, _, road, _) = setup();
        let long = DrivingProfile::new(30.0 / 3.6, 100.0, Manoeuvres::NONE).unwrap();
        let err = DriveTable::new(&road, models[0].params.L, &long, 1e-3).unwrap_err();
        assert!(err.to_string().contains("road profile ends"), "{err}");
        let short = DrivingProfile::new(30.0 / 3.6, 5.0, Manoeuvres::NONE).unwrap();
        assert!(DriveTable::new(&road, models[0].params.L, &short, 0.5).is_err());
        let t = DriveTable::new(&road, models[0].params.L, &short, 1e-3).unwrap();
        assert_eq!(t.steps(), 5000);
        assert_eq!(t.dt(), 1e-3);
    }
}
