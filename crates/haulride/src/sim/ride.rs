//! The suspended seat riding on the cab floor inside the truck's time loop
//! (docs/wbv.md, "The suspended seat"): an observer of [`super::rk4`] that
//! integrates the seat equations of [`crate::model::seat`] by the same RK4
//! step as the truck, from the floor's vertical acceleration at the seat
//! point in each of the step's four stages (the stage rates the loop hands
//! to [`LaneObserver::stage`]). The truck and the seat together are then
//! the RK4 solution of one system; the seat does not act back on the
//! cabin (one-way coupling), so the truck's own results stay those of a
//! run without a seat, bit for bit.
//!
//! It keeps, per lane, the seat pan's `Wk`-weighted sums (the seat-pan
//! `a_w` of the objectives and of `haulride advise`), the travel used and
//! the end-stop engagements, and, for a recorded run, the pan's
//! acceleration and the suspension's compression of lane 0 at the full
//! rate.

use super::rk4::{LaneObserver, LaneStep};
use super::stats::{AxisLanes, AxisSums};
use crate::comfort::WeightingFilter;
use crate::lanes::{Lanes, MAX_LANES};
use crate::model::seat::{SeatLanes, SeatState, SeatStep, SEAT_STATES};
use crate::model::{N_DOF, N_STATE};
use serde::Serialize;

/// What a run shows of one seat: travel, end stops and the pan's weighted
/// sums.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeatRideStats {
    /// Largest suspension compression (m, pan down towards the floor;
    /// 0 at the ride height).
    pub compression_max_m: f64,
    /// Largest extension (m, pan up; positive).
    pub extension_max_m: f64,
    /// Half the travel (m): where the pan meets the end of its stroke
    /// when the bumpers are fully compressed.
    pub half_travel_m: f64,
    /// Times the bump (compression) stop was engaged.
    pub bump_hits: u64,
    /// Times the rebound (extension) stop was engaged.
    pub rebound_hits: u64,
    /// Time on either stop (s).
    pub on_stops_s: f64,
    /// Number of samples of `pan`.
    #[serde(skip)]
    pub samples: usize,
    /// `Wk` sums of the pan's vertical acceleration (if weighted).
    #[serde(skip)]
    pub pan: Option<AxisSums>,
}

impl SeatRideStats {
    /// Travel used, from the largest extension to the largest compression
    /// (m).
    pub fn travel_used_m(&self) -> f64 {
        self.compression_max_m + self.extension_max_m
    }

    /// Total end-stop engagements.
    pub fn stop_hits(&self) -> u64 {
        self.bump_hits + self.rebound_hits
    }

    /// The pan's `Wk` r.m.s. (m/s^2), when the run weighted it.
    pub fn pan_a_w(&self) -> Option<f64> {
        self.pan.map(|p| p.a_w(self.samples))
    }
}

/// Full-rate signals of lane 0 of a recorded run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SeatSignals {
    /// Absolute vertical acceleration of the pan (m/s^2).
    pub pan_accel: Vec<f64>,
    /// Suspension compression (m).
    pub compression: Vec<f64>,
}

/// The seat observer of the time loop (see the module docs).
pub struct SeatRide<'s, V> {
    seats: &'s SeatLanes,
    /// Seat point `(x, y)` in the cabin frame (m).
    point: (f64, f64),
    state: SeatState<V>,
    /// The floor's acceleration at the four stages of the current step.
    floor: [V; 4],
    /// The seats at the current step's start, as `observe` viewed them
    /// (the first RK4 stage of the seat's step).
    start: SeatStep<V>,
    pan: Option<AxisLanes<V>>,
    compression_max: V,
    extension_max: V,
    bump_hits: V,
    rebound_hits: V,
    was_bump: V,
    was_rebound: V,
    on_stops: V,
    record: Option<SeatSignals>,
}

impl<'s, V: Lanes> SeatRide<'s, V> {
    /// The seats `seats` at rest at the seat point `point` (m, cabin
    /// frame); with `wk`, the pan's acceleration is weighted on the fly;
    /// with `record`, lane 0's signals are kept.
    pub fn new(
        seats: &'s SeatLanes,
        point: (f64, f64),
        wk: Option<&WeightingFilter>,
        record: bool,
    ) -> SeatRide<'s, V> {
        let zero = V::splat(0.0);
        SeatRide {
            seats,
            point,
            state: seats.rest(),
            floor: [zero; 4],
            start: seats.view(&seats.rest()),
            pan: wk.map(AxisLanes::new),
            compression_max: zero,
            extension_max: zero,
            bump_hits: zero,
            rebound_hits: zero,
            was_bump: zero,
            was_rebound: zero,
            on_stops: zero,
            record: record.then(SeatSignals::default),
        }
    }

    /// The floor's vertical acceleration at the seat point from the
    /// cabin's accelerations `[z_ddot_c, phi_ddot_c, theta_ddot_c]`
    /// (docs/model.md Section 1), as the statistics compute it.
    #[inline(always)]
    fn floor_accel(&self, acc: &[V]) -> V {
        acc[0] + acc[2] * self.point.0 + acc[1] * self.point.1
    }

    /// The first `lanes` lanes' statistics.
    pub fn finish(&self, lanes: usize) -> Vec<SeatRideStats> {
        let lane = |v: V| {
            let mut a = [0.0; MAX_LANES];
            v.store(&mut a);
            a
        };
        let (c, e) = (lane(self.compression_max), lane(self.extension_max));
        let (b, r, on) = (
            lane(self.bump_hits),
            lane(self.rebound_hits),
            lane(self.on_stops),
        );
        (0..lanes.min(V::N))
            .map(|l| SeatRideStats {
                compression_max_m: c[l],
                extension_max_m: e[l],
                half_travel_m: self.seats.half_travel(l),
                bump_hits: b[l] as u64,
                rebound_hits: r[l] as u64,
                on_stops_s: on[l],
                samples: self.pan.as_ref().map_or(0, |p| p.samples()),
                pan: self.pan.as_ref().map(|p| p.sums(l)),
            })
            .collect()
    }

    /// The recorded signals (empty unless made with `record`).
    pub fn into_signals(self) -> SeatSignals {
        self.record.unwrap_or_default()
    }

    /// Restarts the lanes whose seat state is no longer finite (a truck
    /// lane that failed and restarted).
    #[cold]
    #[inline(never)]
    fn restart_failed(&mut self) {
        let mut cur = [[0.0; MAX_LANES]; SEAT_STATES];
        for (j, v) in self.state.iter().enumerate() {
            v.store(&mut cur[j]);
        }
        for l in 0..V::N {
            if (0..SEAT_STATES).any(|j| !cur[j][l].is_finite()) {
                self.seats.reset_lane(&mut self.state, l);
            }
        }
    }
}

impl<V: Lanes, I> LaneObserver<V, I> for SeatRide<'_, V> {
    const STAGES: bool = true;

    #[inline(always)]
    fn observe(&mut self, s: &LaneStep<'_, V, I>) {
        self.floor[0] = self.floor_accel(&s.accel[..3]);
        let v = self.seats.view(&self.state);
        self.start = v;
        if let Some(p) = &mut self.pan {
            p.push(v.pan_accel);
        }
        let zero = V::splat(0.0);
        let one = V::splat(1.0);
        self.compression_max = self.compression_max.max(v.compression);
        self.extension_max = self.extension_max.max(zero - v.compression);
        self.bump_hits = self.bump_hits + v.on_bump * (one - self.was_bump);
        self.rebound_hits = self.rebound_hits + v.on_rebound * (one - self.was_rebound);
        self.was_bump = v.on_bump;
        self.was_rebound = v.on_rebound;
        self.on_stops = (v.on_bump + v.on_rebound).mul_add_s(s.weight, self.on_stops);
        if let Some(r) = &mut self.record {
            let mut a = [0.0; MAX_LANES];
            v.pan_accel.store(&mut a);
            r.pan_accel.push(a[0]);
            v.compression.store(&mut a);
            r.compression.push(a[0]);
        }
    }

    #[inline(always)]
    fn stage(&mut self, j: usize, rate: &[V; N_STATE], dt: f64) {
        self.floor[j - 1] = self.floor_accel(&rate[N_DOF..N_DOF + 3]);
        if j == 4 {
            // The step starts from the states `observe` viewed.
            self.seats
                .step_from(&mut self.state, &self.start, self.floor, dt);
            let mut probe = V::splat(0.0);
            for v in &self.state {
                probe = probe + *v;
            }
            if (probe * 0.0).any_nan() {
                self.restart_failed();
            }
        }
    }
}
