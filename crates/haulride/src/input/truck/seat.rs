//! The truck file's optional `[seat]` section: the driver's suspended seat
//! and its occupant (docs/wbv.md, "The suspended seat"). A truck without
//! the section has no seat, and every result is the cab floor's.
//!
//! ```toml
//! [seat]
//! spring = "air"            # "air" (level-controlled air spring) or "linear"
//! f_n_hz = 1.4              # natural frequency with the seated mass
//! zeta = 0.3                # damping ratio of the shock absorber
//! ```
//!
//! Every other key has the default of [`SeatSpec::default`]; the values and
//! where they come from are in docs/wbv.md.

use serde::{Deserialize, Serialize};

/// How the seat suspension's spring is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SeatSpring {
    /// A level-controlled air spring: the ride height is restored for any
    /// occupant, and the force follows a polytropic law about it
    /// (progressive in compression, softer in extension).
    #[default]
    Air,
    /// A linear spring of the same stiffness at mid-ride (the linearised
    /// air spring), for closed-form checks and for mechanical seats.
    Linear,
}

/// How the occupant is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum OccupantModel {
    /// A single-degree-of-freedom biodynamic occupant: part of the seated
    /// mass on a spring and damper tuned to the seated body's apparent
    /// mass (5 Hz, damping 0.475), the rest rigid on the pan.
    #[default]
    Biodynamic,
    /// The whole seated mass rigid on the pan (the inert mass of a
    /// laboratory damping test).
    Rigid,
}

/// The `[seat]` section (engineering units, as in the file).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SeatSpec {
    /// Spring law, `air` or `linear`.
    pub spring: SeatSpring,
    /// Natural frequency of the suspension with the whole seated mass
    /// (seat top and occupant) taken as rigid, at mid-ride (Hz).
    pub f_n_hz: f64,
    /// Damping ratio of the linear shock absorber at `f_n_hz` with that
    /// mass.
    pub zeta: f64,
    /// Polytropic index of the air spring.
    pub n_air: f64,
    /// Total suspension travel (mm), centred on the ride height.
    pub travel_mm: f64,
    /// Length of the elastomer end stop at each end of the travel (mm).
    pub bumper_mm: f64,
    /// End-stop stiffness at full bumper compression (N/m).
    pub k_bumper_n_per_m: f64,
    /// End-stop damping at full bumper compression (N s/m).
    pub c_bumper_ns_per_m: f64,
    /// Moving seat top above the suspension: cushion, pan and frame (kg).
    pub m_top_kg: f64,
    /// `biodynamic` or `rigid`.
    pub occupant: OccupantModel,
    /// The occupant's mass carried by the seat pan (kg): about three
    /// quarters of the body mass, the feet and part of the legs resting on
    /// the floor.
    pub m_occupant_kg: f64,
    /// Share of `m_occupant_kg` that moves on the body's spring
    /// (biodynamic occupant); the rest moves with the pan.
    pub occupant_moving_share: f64,
    /// Natural frequency of the biodynamic occupant (Hz).
    pub f_occupant_hz: f64,
    /// Damping ratio of the biodynamic occupant.
    pub zeta_occupant: f64,
}

impl Default for SeatSpec {
    /// An air-suspended haul-truck seat with an occupant of 60 kg on the
    /// pan (docs/wbv.md, "Defaults and where they come from").
    fn default() -> SeatSpec {
        SeatSpec {
            spring: SeatSpring::Air,
            f_n_hz: 1.4,
            zeta: 0.3,
            n_air: 1.3,
            travel_mm: 100.0,
            bumper_mm: 10.0,
            k_bumper_n_per_m: 2.5e5,
            c_bumper_ns_per_m: 500.0,
            m_top_kg: 18.0,
            occupant: OccupantModel::Biodynamic,
            m_occupant_kg: 60.0,
            occupant_moving_share: 0.9,
            f_occupant_hz: 5.0,
            zeta_occupant: 0.475,
        }
    }
}

impl SeatSpec {
    /// The same seat with an inert mass of `mass_kg` instead of the
    /// occupant (the laboratory damping test's load).
    pub fn with_inert_mass(&self, mass_kg: f64) -> SeatSpec {
        SeatSpec {
            occupant: OccupantModel::Rigid,
            m_occupant_kg: mass_kg,
            ..self.clone()
        }
    }
}

/// The two seat values a design may set beside its strut values (the
/// `seat` block of a design file, the seat variables of `optimize
/// --seat`): the suspension's natural frequency and damping ratio. The
/// rest of the seat is the truck's `[seat]` section.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeatSetting {
    /// Natural frequency with the seated mass, at mid-ride (Hz).
    pub f_n_hz: f64,
    /// Damping ratio of the shock absorber.
    pub zeta: f64,
}

impl SeatSetting {
    /// The setting of `seat`.
    pub fn of(seat: &SeatSpec) -> SeatSetting {
        SeatSetting {
            f_n_hz: seat.f_n_hz,
            zeta: seat.zeta,
        }
    }

    /// `seat` with this setting.
    pub fn applied_to(&self, seat: &SeatSpec) -> SeatSpec {
        SeatSpec {
            f_n_hz: self.f_n_hz,
            zeta: self.zeta,
            ..seat.clone()
        }
    }
}
