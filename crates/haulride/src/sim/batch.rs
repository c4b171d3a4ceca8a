//! The optimisation's fast path: four designs integrated together by the
//! same fixed-step RK4 as [`super::integrate`] (MODEL.md Section 11), in
//! structure-of-arrays form over [`F4`] lanes, keeping only what
//! [`crate::suspension::combine`] needs.
//!
//! - The road and manoeuvre inputs of a run depend only on time, so they
//!   are evaluated once per load case into a [`DriveTable`] (at the same
//!   instants and with the same arithmetic as `integrate`) and read by every
//!   batch.
//! - The time loop allocates nothing and stores no signal: the integrals of
//!   `z_ddot_c^2`, `(phi_b - phi_b,static)^2` and `(theta_b -
//!   theta_b,static)^2` and the stroke extremes are accumulated on the fly
//!   with the trapezoid weights of `integrate`.
//! - The loop is generic over the lane type and compiled once per
//!   [`Kernel`]: portable code, AVX2 (four lanes) and AVX-512 (eight
//!   lanes), the fastest the CPU has chosen at run time. Every operation is
//!   a plain IEEE add, mul or div in the same order (never a fused
//!   multiply-add), so every kernel gives bitwise the same results.

use super::{check_run, road_input, step_count, Statistics};
use crate::comfort::WeightingFilter;
use crate::error::Result;
use crate::input::manoeuvre::DrivingProfile;
use crate::lanes::{Kernel, Lanes, F4, MAX_LANES};
use crate::model::batch::{BatchModel, LaneStates, PerLane};
use crate::model::{Inertial, RoadInput, N_DOF, N_STATE};
use crate::road::RoadProfile;

/// The road and manoeuvre input of every RK4 stage of one run: entry `2i`
/// at step `t_i`, entry `2i + 1` at `t_i + dt/2`.
#[derive(Clone)]
pub struct DriveTable {
    dt: f64,
    steps: usize,
    wheelbase: f64,
    inputs: Vec<(RoadInput, Inertial)>,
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
        let at = |t: f64| {
            let kin = profile.at(t);
            (
                road_input(road, wheelbase, kin.distance, kin.speed),
                kin.inertial,
            )
        };
        let mut inputs = Vec::with_capacity(2 * n + 1);
        inputs.push(at(0.0));
        for i in 0..n {
            // The same instants as `integrate`: t + dt/2 and t + dt.
            let t = i as f64 * dt;
            inputs.push(at(t + 0.5 * dt));
            inputs.push(at(t + dt));
        }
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

/// Where a lane's state first became non-finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneFailure {
    /// Simulated time (s), as [`crate::Error::NonFinite`].
    pub time_s: f64,
    /// First non-finite state index (0..20).
    pub dof: usize,
}

/// What the optimisation keeps of a batch of runs, one column per lane.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchStatistics {
    /// Number of meaningful lanes.
    pub lanes: usize,
    /// Integrated time (s), the same for every lane.
    pub duration: f64,
    /// Integral of `z_ddot_c^2` (m^2/s^3).
    pub int_cabin_acc2: PerLane,
    /// Integral of `(phi_b - phi_b,static)^2` (rad^2 s).
    pub int_roll2: PerLane,
    /// Integral of `(theta_b - theta_b,static)^2` (rad^2 s).
    pub int_pitch2: PerLane,
    /// Integral of the squared weighted seat acceleration (m^2/s^3), with a
    /// [`SeatWeighting`]; zero without.
    pub int_seat_weighted2: PerLane,
    /// Smallest stroke per strut (m).
    pub stroke_min: [PerLane; 4],
    /// Largest stroke per strut (m).
    pub stroke_max: [PerLane; 4],
    /// Lanes whose state became non-finite; their other figures are
    /// meaningless.
    pub failure: [Option<LaneFailure>; MAX_LANES],
    /// Static positions (the starting state's `q`).
    pub q_static: [PerLane; N_DOF],
}

impl BatchStatistics {
    /// Lane `l` as [`Statistics`] with the fields that
    /// [`crate::suspension::combine`] reads (duration, cabin acceleration,
    /// chassis roll and pitch, stroke extremes) and the weighted seat
    /// integral filled in; the others keep the values of
    /// [`Statistics::new`].
    pub fn lane(&self, l: usize) -> Statistics {
        let q = std::array::from_fn(|i| self.q_static[i][l]);
        let mut s = Statistics::new(q, (0.0, 0.0));
        s.duration = self.duration;
        s.int_cabin_acc2 = self.int_cabin_acc2[l];
        s.int_dq2[4] = self.int_roll2[l];
        s.int_dq2[5] = self.int_pitch2[l];
        s.int_seat_weighted2 = self.int_seat_weighted2[l];
        for j in 0..4 {
            s.stroke_min[j] = self.stroke_min[j][l];
            s.stroke_max[j] = self.stroke_max[j][l];
        }
        s
    }
}

/// Most sections a [`SeatWeighting`] holds.
pub const MAX_SECTIONS: usize = 6;

/// An ISO 2631-1 weighting filter ([`WeightingFilter`]) run lane by lane
/// on the seat acceleration at every step, with the arithmetic of
/// [`WeightingFilter::process`] (gain, then the biquads in transposed
/// direct form II), as [`Statistics::with_seat_filter`] does on the scalar
/// path.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatWeighting {
    gain: f64,
    sections: usize,
    b: [[f64; 3]; MAX_SECTIONS],
    a: [[f64; 2]; MAX_SECTIONS],
}

impl SeatWeighting {
    /// The coefficients of `filter` (its state is not used: every lane
    /// starts at rest).
    ///
    /// # Panics
    ///
    /// If the filter has more than [`MAX_SECTIONS`] sections.
    pub fn new(filter: &WeightingFilter) -> SeatWeighting {
        let sec = filter.sections();
        assert!(sec.len() <= MAX_SECTIONS, "{} filter sections", sec.len());
        let mut w = SeatWeighting {
            gain: filter.gain(),
            sections: sec.len(),
            b: [[0.0; 3]; MAX_SECTIONS],
            a: [[0.0; 2]; MAX_SECTIONS],
        };
        for (k, s) in sec.iter().enumerate() {
            w.b[k] = s.b;
            w.a[k] = s.a;
        }
        w
    }
}

/// The state of a [`SeatWeighting`] in every lane.
struct SeatFilterLanes<V> {
    s1: [V; MAX_SECTIONS],
    s2: [V; MAX_SECTIONS],
}

impl<V: Lanes> SeatFilterLanes<V> {
    /// One output sample per lane, as [`WeightingFilter::process`].
    #[inline(always)]
    fn process(&mut self, w: &SeatWeighting, x: V) -> V {
        let mut y = x * w.gain;
        for k in 0..w.sections {
            let (b, a) = (w.b[k], w.a[k]);
            let out = y * b[0] + self.s1[k];
            self.s1[k] = y * b[1] - out * a[0] + self.s2[k];
            self.s2[k] = y * b[2] - out * a[1];
            y = out;
        }
        y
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
    model: &BatchModel,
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
    model: &BatchModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    assert!(
        kernel.available(),
        "the CPU cannot run the {} kernel",
        kernel.name()
    );
    assert!(
        model.wheelbase() == table.wheelbase,
        "the drive table was made for another wheelbase"
    );
    let mut st = run_kernel(kernel, model, y0, table, seat);
    let mut first = kernel.lanes();
    while first < model.lanes() {
        // The next lanes, moved down to lane 0.
        let pass_model = model.shifted(first);
        let last = model.lanes() - 1;
        let pass_y0: LaneStates =
            std::array::from_fn(|i| std::array::from_fn(|l| y0[i][(first + l).min(last)]));
        let pass = run_kernel(kernel, &pass_model, &pass_y0, table, seat);
        let n = kernel.lanes().min(model.lanes() - first);
        let copy =
            |dst: &mut PerLane, src: &PerLane| dst[first..first + n].copy_from_slice(&src[..n]);
        copy(&mut st.int_cabin_acc2, &pass.int_cabin_acc2);
        copy(&mut st.int_roll2, &pass.int_roll2);
        copy(&mut st.int_pitch2, &pass.int_pitch2);
        copy(&mut st.int_seat_weighted2, &pass.int_seat_weighted2);
        for j in 0..4 {
            copy(&mut st.stroke_min[j], &pass.stroke_min[j]);
            copy(&mut st.stroke_max[j], &pass.stroke_max[j]);
        }
        for i in 0..N_DOF {
            copy(&mut st.q_static[i], &pass.q_static[i]);
        }
        st.failure[first..first + n].copy_from_slice(&pass.failure[..n]);
        first += kernel.lanes();
    }
    st.lanes = model.lanes();
    st
}

/// One pass of the kernel over the first [`Kernel::lanes`] lanes.
fn run_kernel(
    kernel: Kernel,
    model: &BatchModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    match kernel {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 (asserted by the caller).
        Kernel::Avx2 => unsafe { run_avx2(model, y0, table, seat) },
        #[cfg(all(target_arch = "x86_64", haulride_avx512))]
        // SAFETY: the CPU has AVX-512F (asserted by the caller).
        Kernel::Avx512 => unsafe { run_avx512(model, y0, table, seat) },
        _ => run::<F4>(model, y0, table, seat),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2(
    model: &BatchModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    run::<crate::lanes::x86::Avx2F4>(model, y0, table, seat)
}

#[cfg(all(target_arch = "x86_64", haulride_avx512))]
#[target_feature(enable = "avx512f")]
fn run_avx512(
    model: &BatchModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    run::<crate::lanes::x86::Avx512F8>(model, y0, table, seat)
}

/// `[q_dot, q_ddot]` of the lanes.
#[inline(always)]
fn derivative<V: Lanes, const SF: bool>(
    model: &BatchModel,
    y: &[V; N_STATE],
    input: &(RoadInput, Inertial),
    stroke: &mut [V; 4],
) -> [V; N_STATE] {
    let acc = model.accelerations_law::<V, SF>(y, &input.0, &input.1, stroke);
    let mut d = [V::splat(0.0); N_STATE];
    // An element loop: a slice copy would become a `memcpy` call here.
    #[allow(clippy::manual_memcpy)]
    for i in 0..N_DOF {
        d[i] = y[N_DOF + i];
        d[N_DOF + i] = acc[i];
    }
    d
}

/// `base + k*h`, element by element.
#[inline(always)]
fn stage<V: Lanes>(base: &[V; N_STATE], k: &[V; N_STATE], h: f64) -> [V; N_STATE] {
    let mut out = [V::splat(0.0); N_STATE];
    for j in 0..N_STATE {
        out[j] = base[j] + k[j] * h;
    }
    out
}

/// The RK4 loop of `integrate` for `V::N` lanes at a time, compiled once
/// per gas law.
#[inline(always)]
fn run<V: Lanes>(
    model: &BatchModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    if model.seven_fifths() {
        run_law::<V, true>(model, y0, table, seat)
    } else {
        run_law::<V, false>(model, y0, table, seat)
    }
}

#[inline(always)]
fn run_law<V: Lanes, const SF: bool>(
    model: &BatchModel,
    y0: &LaneStates,
    table: &DriveTable,
    seat: Option<&SeatWeighting>,
) -> BatchStatistics {
    let dt = table.dt;
    let n = table.steps;
    let inputs = &table.inputs[..2 * n + 1];
    let start: [V; N_STATE] = std::array::from_fn(|i| V::load(&y0[i]));
    let (roll0, pitch0) = (start[4], start[5]);
    let mut y = start;
    let zero = V::splat(0.0);
    let mut duration = 0.0;
    let mut int_acc2 = zero;
    let mut int_roll2 = zero;
    let mut int_pitch2 = zero;
    let mut int_weighted2 = zero;
    let mut filter = SeatFilterLanes {
        s1: [zero; MAX_SECTIONS],
        s2: [zero; MAX_SECTIONS],
    };
    let (seat_x, seat_y) = model.seat();
    let mut stroke_min = [V::splat(f64::INFINITY); 4];
    let mut stroke_max = [V::splat(f64::NEG_INFINITY); 4];
    let mut failure = [None; MAX_LANES];
    let mut stroke = [zero; 4];
    let mut scratch = [zero; 4];
    for i in 0..=n {
        let t = i as f64 * dt;
        let k1 = derivative::<V, SF>(model, &y, &inputs[2 * i], &mut stroke);
        // Statistics at t_i with the trapezoid weights of `integrate`.
        let w = if i == 0 || i == n { 0.5 * dt } else { dt };
        duration += w;
        let acc_c = k1[N_DOF];
        int_acc2 = int_acc2 + acc_c * w * acc_c;
        let d_roll = y[4] - roll0;
        int_roll2 = int_roll2 + d_roll * w * d_roll;
        let d_pitch = y[5] - pitch0;
        int_pitch2 = int_pitch2 + d_pitch * w * d_pitch;
        if let Some(wt) = seat {
            // z_ddot_c + x theta_ddot_c + y phi_ddot_c at the seat.
            let a_seat = acc_c + k1[N_DOF + 2] * seat_x + k1[N_DOF + 1] * seat_y;
            let aw = filter.process(wt, a_seat);
            int_weighted2 = int_weighted2 + aw * w * aw;
        }
        for j in 0..4 {
            stroke_min[j] = stroke_min[j].min(stroke[j]);
            stroke_max[j] = stroke_max[j].max(stroke[j]);
        }
        if i == n {
            break;
        }
        // y += dt/6 (k1 + 2 k2 + 2 k3 + k4), summed left to right as
        // `integrate` does, so only one stage is alive at a time.
        let half = &inputs[2 * i + 1];
        let end = &inputs[2 * i + 2];
        let mut sum = k1;
        let k2 = derivative::<V, SF>(model, &stage(&y, &k1, 0.5 * dt), half, &mut scratch);
        for j in 0..N_STATE {
            sum[j] = sum[j] + k2[j] * 2.0;
        }
        let k3 = derivative::<V, SF>(model, &stage(&y, &k2, 0.5 * dt), half, &mut scratch);
        for j in 0..N_STATE {
            sum[j] = sum[j] + k3[j] * 2.0;
        }
        let k4 = derivative::<V, SF>(model, &stage(&y, &k3, dt), end, &mut scratch);
        let mut probe = zero;
        for j in 0..N_STATE {
            y[j] = y[j] + (sum[j] + k4[j]) * (dt / 6.0);
            probe = probe + y[j];
        }
        // The sum is finite when every state is (and rarely infinite when
        // they all are: `fail_lanes` then finds nothing to do); 0 times it
        // is NaN exactly when it is not finite.
        if (probe * 0.0).any_nan() {
            fail_lanes(&mut y, &start, &mut failure, t + dt);
        }
    }
    let store = |v: V| {
        let mut out = [0.0; MAX_LANES];
        v.store(&mut out);
        out
    };
    BatchStatistics {
        lanes: V::N,
        duration,
        int_cabin_acc2: store(int_acc2),
        int_roll2: store(int_roll2),
        int_pitch2: store(int_pitch2),
        int_seat_weighted2: store(int_weighted2),
        stroke_min: stroke_min.map(store),
        stroke_max: stroke_max.map(store),
        failure,
        q_static: std::array::from_fn(|i| y0[i]),
    }
}

/// Records the lanes of `y` that are no longer finite and restarts them
/// from `start`, so that they cannot slow the other lanes down; a lane
/// keeps its first failure.
#[cold]
#[inline(never)]
fn fail_lanes<V: Lanes>(
    y: &mut [V; N_STATE],
    start: &[V; N_STATE],
    failure: &mut [Option<LaneFailure>; MAX_LANES],
    time_s: f64,
) {
    let mut cur = [[0.0; MAX_LANES]; N_STATE];
    let mut init = [[0.0; MAX_LANES]; N_STATE];
    for i in 0..N_STATE {
        y[i].store(&mut cur[i]);
        start[i].store(&mut init[i]);
    }
    for l in 0..V::N {
        if let Some(dof) = (0..N_STATE).position(|i| !cur[i][l].is_finite()) {
            if failure[l].is_none() {
                failure[l] = Some(LaneFailure { time_s, dof });
            }
            for i in 0..N_STATE {
                cur[i][l] = init[i][l];
            }
        }
    }
    for i in 0..N_STATE {
        y[i] = V::load(&cur[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::load::LoadCase;
    use crate::input::manoeuvre::Manoeuvres;
    use crate::input::truck::TruckSpec;
    use crate::model::batch::pack_states;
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
    fn lanes_match_the_scalar_run_and_every_kernel_gives_the_same_bits() {
        let (models, states, road, profile) = setup();
        let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
        let refs: Vec<&Model> = models.iter().collect();
        let ys: Vec<&State> = states.iter().collect();
        let batch = BatchModel::new(&refs);
        let y0 = pack_states(&ys);
        // Every kernel on all eight lanes (the four-lane ones in two passes).
        let runs: Vec<BatchStatistics> = Kernel::ALL
            .into_iter()
            .filter(|k| k.available())
            .map(|k| integrate_batch_with(k, &batch, &y0, &table, None))
            .collect();
        for r in &runs[1..] {
            assert_eq!(r, &runs[0]);
        }
        let all = integrate_batch(&batch, &y0, &table, None);
        for l in 0..all.lanes {
            let p = Prepared::from_model(models[l].clone()).unwrap();
            let s = p.run(&road, &profile, 1e-3).unwrap();
            let b = all.lane(l);
            let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(1e-30);
            assert_eq!(s.duration, b.duration);
            assert!(rel(s.int_cabin_acc2, b.int_cabin_acc2) < 1e-12, "lane {l}");
            assert!(rel(s.int_dq2[4], b.int_dq2[4]) < 1e-12, "lane {l}");
            assert!(rel(s.int_dq2[5], b.int_dq2[5]) < 1e-12, "lane {l}");
            for j in 0..4 {
                assert!(rel(s.stroke_min[j], b.stroke_min[j]) < 1e-12, "lane {l}");
                assert!(rel(s.stroke_max[j], b.stroke_max[j]) < 1e-12, "lane {l}");
            }
        }
    }

    #[test]
    fn a_non_finite_lane_is_reported_and_leaves_the_others_alone() {
        let (models, mut states, road, profile) = setup();
        let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
        let refs: Vec<&Model> = models[..4].iter().collect();
        let batch = BatchModel::new(&refs);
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
