//! Scenarios: a truck, a load case, a driving profile and a road, put
//! together into runs (`docs/model.md`, "Scenarios").

use crate::error::{Error, Result};
use crate::input::load::LoadCase;
use crate::input::manoeuvre::DrivingProfile;
use crate::input::truck::{SeatSpec, TruckSpec};
use crate::model::seat::{SeatLanes, SeatParams};
use crate::model::{solve_equilibrium, Equilibrium, Model, Params};
use crate::road::source::RoadSource;
use crate::road::RoadProfile;
use crate::sim::SeatRide;
use crate::sim::{integrate_lane, LaneStats, Recorder, ScalarObserver, Statistics, TimeSeries};

/// The paper's road level `G_d(n0) = 2000e-6 m^3` (Section 2.4).
pub const PAPER_GD0: f64 = 2000e-6;
/// Default road length (m), docs/model.md Section 7.
pub const DEFAULT_ROAD_LENGTH: f64 = 1000.0;

/// A truck model in one load case at its static equilibrium.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The equations of motion.
    pub model: Model,
    /// Its static equilibrium.
    pub equilibrium: Equilibrium,
    /// The driver's suspended seat riding on the floor at the seat point
    /// (the truck file's `[seat]`), or none.
    pub seat: Option<SeatParams>,
}

impl Prepared {
    /// Resolves the load case, builds the model and solves the equilibrium.
    /// With the truck's `[seat]`, the seat rides on the floor. A payload
    /// beyond [`crate::input::load::MAX_PAYLOAD_FACTOR`] times the rated one
    /// is refused ([`LoadCase::check`]).
    pub fn new(truck: &TruckSpec, load: LoadCase) -> Result<Prepared> {
        load.check(truck, "load case", "load")?;
        Ok(Prepared::from_model(Model::new(&Params::new(truck, load)))?
            .with_seat(truck.seat.as_ref()))
    }

    /// Solves the equilibrium of an already built model (without a seat:
    /// [`Prepared::with_seat`]).
    pub fn from_model(model: Model) -> Result<Prepared> {
        let equilibrium = solve_equilibrium(&model)?;
        Ok(Prepared {
            model,
            equilibrium,
            seat: None,
        })
    }

    /// The same runs with the seat `seat` (or none).
    pub fn with_seat(self, seat: Option<&SeatSpec>) -> Prepared {
        Prepared {
            seat: seat.map(SeatParams::new),
            ..self
        }
    }

    /// Seat point `(x, y)` in the cabin frame (m).
    pub fn seat(&self) -> (f64, f64) {
        (self.model.params.x_seat, self.model.params.y_seat)
    }

    /// Runs `profile` on `road` keeping only statistics.
    pub fn run(&self, road: &RoadProfile, profile: &DrivingProfile, dt: f64) -> Result<Statistics> {
        let y0 = self.equilibrium.state();
        let mut stats = LaneStats::<f64, true>::new(&y0, self.seat(), None);
        integrate_lane(
            &self.model,
            &self.equilibrium,
            road,
            profile,
            dt,
            &mut stats,
        )?;
        Ok(stats.finish(1).remove(0))
    }

    /// Runs `profile` on `road` keeping statistics and time series at about
    /// `output_hz` (an integer decimation of the integration rate).
    pub fn run_recorded(
        &self,
        road: &RoadProfile,
        profile: &DrivingProfile,
        dt: f64,
        output_hz: f64,
    ) -> Result<(Statistics, TimeSeries)> {
        self.run_recorded_with(
            road,
            profile,
            dt,
            output_hz,
            &mut crate::model::kernel::Passive,
        )
    }

    /// [`Prepared::run_recorded`] with the struts driven by `control`
    /// (passive struts with [`crate::model::kernel::Passive`]); with the
    /// truck's suspended seat, the seat rides on the cab floor in the same
    /// step (its signals in [`TimeSeries::seat`], its statistics in
    /// `seat_ride`), whatever drives the struts.
    pub(crate) fn run_recorded_with<C: crate::control::StrutController<f64>>(
        &self,
        road: &RoadProfile,
        profile: &DrivingProfile,
        dt: f64,
        output_hz: f64,
        control: &mut C,
    ) -> Result<(Statistics, TimeSeries)> {
        let y0 = self.equilibrium.state();
        let mut recorder = self.recorder(road, profile, dt, output_hz)?;
        let stats = LaneStats::<f64, true>::new(&y0, self.seat(), None);
        let Some(seat) = &self.seat else {
            let mut both = (stats, ScalarObserver(&mut recorder));
            self.integrate_with(road, profile, dt, &mut both, control)?;
            return Ok((both.0.finish(1).remove(0), recorder.series));
        };
        let lanes = SeatLanes::new(seat);
        let ride = SeatRide::<f64>::new(&lanes, self.seat(), None, true);
        let mut all = ((stats, ScalarObserver(&mut recorder)), ride);
        self.integrate_with(road, profile, dt, &mut all, control)?;
        let ((stats, _), ride) = all;
        let mut stats = stats.finish(1).remove(0);
        stats.seat_ride = ride.finish(1).pop();
        let mut series = recorder.series;
        series.seat = Some(ride.into_signals());
        Ok((stats, series))
    }
}

impl Prepared {
    /// The recorder of a run of `profile` on `road` at about `output_hz`
    /// (an integer decimation of the integration rate), after the run's
    /// checks: the step and the run length first, then what recording
    /// costs.
    pub(crate) fn recorder(
        &self,
        road: &RoadProfile,
        profile: &DrivingProfile,
        dt: f64,
        output_hz: f64,
    ) -> Result<Recorder> {
        crate::sim::check_run(road, profile, dt)?;
        let decimation = ((1.0 / dt) / output_hz).round().max(1.0);
        let samples = profile.duration / dt / decimation;
        if samples.is_nan() || samples > MAX_OUTPUT_SAMPLES as f64 {
            return Err(Error::invalid(
                "scenario",
                "output_hz",
                format!("{output_hz} Hz over {} s ({samples:.3e} samples)", profile.duration),
                format!(
                    "must give at most {MAX_OUTPUT_SAMPLES} recorded samples (duration x output rate)"
                ),
            ));
        }
        Ok(Recorder::new(
            self.equilibrium.q,
            self.seat(),
            dt,
            decimation as usize,
        ))
    }

    /// The one-lane run from the static equilibrium with the struts driven
    /// by `control`, every step point fed to `observer`.
    pub(crate) fn integrate_with<
        O: crate::sim::rk4::LaneObserver<
            f64,
            (crate::model::RoadInput, crate::input::manoeuvre::Kinematics),
        >,
        C: crate::control::StrutController<f64>,
    >(
        &self,
        road: &RoadProfile,
        profile: &DrivingProfile,
        dt: f64,
        observer: &mut O,
        control: &mut C,
    ) -> Result<()> {
        crate::sim::integrate_lane_controlled(
            &self.model,
            &self.equilibrium,
            road,
            profile,
            dt,
            observer,
            control,
        )
    }
}

/// Most samples a recorded run keeps at its output rate (each holds every
/// signal of [`TimeSeries`], about 0.5 kB).
pub const MAX_OUTPUT_SAMPLES: usize = 1_000_000;

/// The generated road for `truck`: level `gd0` (m^3), `seed`, at least
/// `length` metres (track width `B = 2*b_tf`, docs/model.md Section 7).
pub fn generated_road(truck: &TruckSpec, gd0: f64, seed: u64, length: f64) -> Result<RoadProfile> {
    RoadSource::Generated { gd0_m3: gd0, seed }.profile(truck, length)
}

/// Road length that covers `distance` with the rear axle and a margin.
pub fn road_length_for(distance: f64) -> f64 {
    DEFAULT_ROAD_LENGTH.max((distance * 1.05 + 20.0).ceil())
}
