//! Scenarios: a truck, a load case, a driving profile and a road, put
//! together into runs (`docs/model.md`, "Scenarios").

use crate::error::Result;
use crate::input::load::LoadCase;
use crate::input::manoeuvre::DrivingProfile;
use crate::input::truck::TruckSpec;
use crate::model::{solve_equilibrium, Equilibrium, Model, Params};
use crate::road::source::RoadSource;
use crate::road::RoadProfile;
use crate::sim::{integrate, Observer, Recorder, Statistics, StepView, TimeSeries};

/// The paper's road level `G_d(n0) = 2000e-6 m^3` (Section 2.4).
pub const PAPER_GD0: f64 = 2000e-6;
/// Default road length (m), MODEL.md Section 7.
pub const DEFAULT_ROAD_LENGTH: f64 = 1000.0;

/// A truck model in one load case at its static equilibrium.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The equations of motion.
    pub model: Model,
    /// Its static equilibrium.
    pub equilibrium: Equilibrium,
}

impl Prepared {
    /// Resolves the load case, builds the model and solves the equilibrium.
    pub fn new(truck: &TruckSpec, load: LoadCase) -> Result<Prepared> {
        Prepared::from_model(Model::new(&Params::new(truck, load)))
    }

    /// Solves the equilibrium of an already built model.
    pub fn from_model(model: Model) -> Result<Prepared> {
        let equilibrium = solve_equilibrium(&model)?;
        Ok(Prepared { model, equilibrium })
    }

    /// Seat point `(x, y)` in the cabin frame (m).
    pub fn seat(&self) -> (f64, f64) {
        (self.model.params.x_seat, self.model.params.y_seat)
    }

    /// Runs `profile` on `road` keeping only statistics.
    pub fn run(&self, road: &RoadProfile, profile: &DrivingProfile, dt: f64) -> Result<Statistics> {
        let mut stats = Statistics::new(self.equilibrium.q, self.seat());
        integrate(
            &self.model,
            &self.equilibrium,
            road,
            profile,
            dt,
            &mut stats,
        )?;
        Ok(stats)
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
        let decimation = ((1.0 / dt) / output_hz).round().max(1.0) as usize;
        let mut both = Both(
            Statistics::new(self.equilibrium.q, self.seat()),
            Recorder::new(self.equilibrium.q, self.seat(), dt, decimation),
        );
        integrate(&self.model, &self.equilibrium, road, profile, dt, &mut both)?;
        Ok((both.0, both.1.series))
    }
}

/// Two observers fed the same steps.
pub(crate) struct Both<A, B>(pub(crate) A, pub(crate) B);

impl<A: Observer, B: Observer> Observer for Both<A, B> {
    fn observe(&mut self, s: &StepView) {
        self.0.observe(s);
        self.1.observe(s);
    }
}

/// The generated road for `truck`: level `gd0` (m^3), `seed`, at least
/// `length` metres (track width `B = 2*b_tf`, MODEL.md Section 7).
pub fn generated_road(truck: &TruckSpec, gd0: f64, seed: u64, length: f64) -> Result<RoadProfile> {
    RoadSource::Generated { gd0_m3: gd0, seed }.profile(truck, length)
}

/// Road length that covers `distance` with the rear axle and a margin.
pub fn road_length_for(distance: f64) -> f64 {
    DEFAULT_ROAD_LENGTH.max((distance * 1.05 + 20.0).ceil())
}
