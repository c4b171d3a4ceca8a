//! The seat's right-hand side and RK4 step, generic over the lane type:
//! one seat (`f64`) or several side by side (the optimisation's lanes, each
//! with its own seat parameters), with the arithmetic of the truck's time
//! loop ([`crate::sim::rk4`]), so that a seat integrated in the truck's
//! stages is the RK4 solution of the truck and seat together.

use super::laws::{air_spring, bumper};
use super::SeatParams;
use crate::input::truck::SeatSpring;
use crate::lanes::{Lanes, MAX_LANES};

/// Number of seat states: `[u_p, u_o, u_p_dot, u_o_dot]`.
pub const SEAT_STATES: usize = 4;

/// The seat states of every lane.
pub type SeatState<V> = [V; SEAT_STATES];

type PerLane = [f64; MAX_LANES];

/// What the seat shows at one instant, one value per lane.
#[derive(Clone, Copy, Debug)]
pub struct SeatStep<V> {
    /// Absolute vertical acceleration of the seat pan (m/s^2).
    pub pan_accel: V,
    /// Suspension compression `c` (m, positive: pan down relative to the
    /// floor, 0 at the ride height).
    pub compression: V,
    /// 1 while the bump (compression) stop is engaged, else 0.
    pub on_bump: V,
    /// 1 while the rebound (extension) stop is engaged, else 0.
    pub on_rebound: V,
    /// Absolute vertical acceleration of the moving occupant mass (m/s^2):
    /// with `pan_accel`, what the first RK4 stage of a step from these
    /// states needs ([`SeatLanes::step_from`]).
    pub occupant_accel: V,
}

/// Up to [`MAX_LANES`] seats side by side: every constant of the
/// equations per lane (the spring law and the air spring's polytropic
/// index are shared).
#[derive(Clone, Debug, PartialEq)]
pub struct SeatLanes {
    lanes: usize,
    spring: SeatSpring,
    n_air: f64,
    inv_m_p: PerLane,
    inv_m_o: PerLane,
    /// 1 with a moving occupant, 0 for a rigid one.
    occupant: PerLane,
    weight: PerLane,
    k: PerLane,
    c: PerLane,
    column: PerLane,
    free: PerLane,
    bumper: PerLane,
    k_bumper: PerLane,
    c_bumper: PerLane,
    k_o: PerLane,
    c_o: PerLane,
}

impl SeatLanes {
    /// One seat (every lane repeats it).
    pub fn new(p: &SeatParams) -> SeatLanes {
        SeatLanes::side_by_side(std::slice::from_ref(p))
    }

    /// Up to [`MAX_LANES`] seats side by side, lane `l` the seat `seats[l]`
    /// (the lanes beyond repeat the last).
    ///
    /// # Panics
    ///
    /// If there are no seats or more than [`MAX_LANES`], or if they differ
    /// in their spring law or polytropic index (a programming error: the
    /// optimisation varies neither).
    pub fn side_by_side(seats: &[SeatParams]) -> SeatLanes {
        assert!(
            !seats.is_empty() && seats.len() <= MAX_LANES,
            "SeatLanes::side_by_side: {} seats (allowed: 1 to {MAX_LANES})",
            seats.len()
        );
        let s0 = &seats[0];
        assert!(
            seats
                .iter()
                .all(|s| s.spring == s0.spring && s.n_air == s0.n_air),
            "SeatLanes::side_by_side: the seats differ in their spring law"
        );
        let per = |f: &dyn Fn(&SeatParams) -> f64| -> PerLane {
            std::array::from_fn(|l| f(&seats[l.min(seats.len() - 1)]))
        };
        SeatLanes {
            lanes: seats.len(),
            spring: s0.spring,
            n_air: s0.n_air,
            inv_m_p: per(&|s| 1.0 / s.m_p),
            inv_m_o: per(&|s| if s.m_o > 0.0 { 1.0 / s.m_o } else { 0.0 }),
            occupant: per(&|s| if s.m_o > 0.0 { 1.0 } else { 0.0 }),
            weight: per(&|s| s.weight),
            k: per(&|s| s.k),
            c: per(&|s| s.c),
            column: per(&|s| s.column),
            free: per(&|s| s.free),
            bumper: per(&|s| s.bumper),
            k_bumper: per(&|s| s.k_bumper),
            c_bumper: per(&|s| s.c_bumper),
            k_o: per(&|s| s.k_o),
            c_o: per(&|s| s.c_o),
        }
    }

    /// Number of meaningful lanes.
    pub fn lanes(&self) -> usize {
        self.lanes
    }

    /// Half the travel of lane `l` (m).
    pub fn half_travel(&self, l: usize) -> f64 {
        self.free[l] + self.bumper[l]
    }

    /// The same seats with lane `l` taken from lane `first + l` (the lanes
    /// past the end repeat the last), as [`crate::model::kernel::LaneModel::shifted`].
    ///
    /// # Panics
    ///
    /// If `first` is not below [`SeatLanes::lanes`].
    pub fn shifted(&self, first: usize) -> SeatLanes {
        assert!(first < self.lanes, "lane {first} of {}", self.lanes);
        let last = self.lanes - 1;
        let s = |v: &PerLane| -> PerLane { std::array::from_fn(|l| v[(first + l).min(last)]) };
        SeatLanes {
            lanes: self.lanes - first,
            spring: self.spring,
            n_air: self.n_air,
            inv_m_p: s(&self.inv_m_p),
            inv_m_o: s(&self.inv_m_o),
            occupant: s(&self.occupant),
            weight: s(&self.weight),
            k: s(&self.k),
            c: s(&self.c),
            column: s(&self.column),
            free: s(&self.free),
            bumper: s(&self.bumper),
            k_bumper: s(&self.k_bumper),
            c_bumper: s(&self.c_bumper),
            k_o: s(&self.k_o),
            c_o: s(&self.c_o),
        }
    }

    /// The seats at rest: every lane at its ride height.
    pub fn rest<V: Lanes>(&self) -> SeatState<V> {
        [V::splat(0.0); SEAT_STATES]
    }

    /// The pan's and the occupant's absolute accelerations `[a_p, a_o]`
    /// and the stops' engagement at the seat states `s` (docs: [`super`]).
    #[inline(always)]
    fn forces<V: Lanes>(&self, s: &SeatState<V>) -> ([V; 2], [V; 2]) {
        let load = |v: &PerLane| V::from_array(v);
        let (u_p, u_o, v_p, v_o) = (s[0], s[1], s[2], s[3]);
        let zero = V::splat(0.0);
        let c = zero - u_p;
        let c_dot = zero - v_p;
        let spring = match self.spring {
            SeatSpring::Air => air_spring(c, load(&self.weight), load(&self.column), self.n_air),
            SeatSpring::Linear => load(&self.k) * c,
        };
        let (free, delta) = (load(&self.free), load(&self.bumper));
        let (k_b, c_b) = (load(&self.k_bumper), load(&self.c_bumper));
        let bump = bumper(c - free, c_dot, delta, k_b, c_b);
        let rebound = bumper((zero - c) - free, v_p, delta, k_b, c_b);
        let suspension = load(&self.c).mul_add(c_dot, spring) + (bump - rebound);
        let body = load(&self.c_o).mul_add(v_p - v_o, load(&self.k_o) * (u_p - u_o));
        let a_p = (suspension - body) * load(&self.inv_m_p);
        let a_o = body * load(&self.inv_m_o);
        let one = V::splat(1.0);
        let on_bump = free.select_lt(c, one, zero);
        let on_rebound = free.select_lt(zero - c, one, zero);
        ([a_p, a_o], [on_bump, on_rebound])
    }

    /// The time derivative of the seat states `s` under the floor's
    /// absolute vertical acceleration `a_floor`.
    #[inline(always)]
    pub fn rate<V: Lanes>(&self, s: &SeatState<V>, a_floor: V) -> SeatState<V> {
        let (accel, _) = self.forces(s);
        self.rate_of(s, accel, a_floor)
    }

    /// [`SeatLanes::rate`] from the absolute accelerations `[a_p, a_o]` at
    /// the states `s`, computed already.
    #[inline(always)]
    fn rate_of<V: Lanes>(&self, s: &SeatState<V>, [a_p, a_o]: [V; 2], a_floor: V) -> SeatState<V> {
        let occupant = V::from_array(&self.occupant);
        [s[2], s[3], a_p - a_floor, (a_o - a_floor) * occupant]
    }

    /// What the seat shows at the states `s`.
    #[inline(always)]
    pub fn view<V: Lanes>(&self, s: &SeatState<V>) -> SeatStep<V> {
        let ([a_p, a_o], [on_bump, on_rebound]) = self.forces(s);
        SeatStep {
            pan_accel: a_p,
            compression: V::splat(0.0) - s[0],
            on_bump,
            on_rebound,
            occupant_accel: a_o,
        }
    }

    /// One classical RK4 step of `dt` from `s`, with the floor's
    /// accelerations `a` at the four stages (the step point, the two
    /// midpoint stages, the end), combined as the truck's time loop does:
    /// `s + dt/6 ((k1 + 2 k2) + 2 k3 + k4)`, `2 k` as `k + k`.
    #[inline(always)]
    pub fn step<V: Lanes>(&self, s: &mut SeatState<V>, a: [V; 4], dt: f64) {
        let start = self.view(s);
        self.step_from(s, &start, a, dt);
    }

    /// [`SeatLanes::step`] from `start`, the [`SeatLanes::view`] of `s`
    /// taken already (an observer of the step's start has it): the first
    /// stage's forces are not computed again, and the step is bit for bit
    /// that of [`SeatLanes::step`].
    #[inline(always)]
    pub fn step_from<V: Lanes>(
        &self,
        s: &mut SeatState<V>,
        start: &SeatStep<V>,
        a: [V; 4],
        dt: f64,
    ) {
        let stage = |base: &SeatState<V>, k: &SeatState<V>, h: f64| -> SeatState<V> {
            std::array::from_fn(|j| k[j].mul_add_s(h, base[j]))
        };
        let k1 = self.rate_of(s, [start.pan_accel, start.occupant_accel], a[0]);
        let k2 = self.rate(&stage(s, &k1, 0.5 * dt), a[1]);
        let k3 = self.rate(&stage(s, &k2, 0.5 * dt), a[2]);
        let k4 = self.rate(&stage(s, &k3, dt), a[3]);
        for j in 0..SEAT_STATES {
            let sum = (k1[j] + (k2[j] + k2[j])) + (k3[j] + k3[j]);
            s[j] = (sum + k4[j]).mul_add_s(dt / 6.0, s[j]);
        }
    }

    /// Resets lane `l` of `s` to rest.
    pub fn reset_lane<V: Lanes>(&self, s: &mut SeatState<V>, l: usize) {
        for v in s.iter_mut() {
            let mut a = [0.0; MAX_LANES];
            v.store(&mut a);
            a[l] = 0.0;
            *v = V::from_array(&a);
        }
    }
}
