//! The optimisation scenario (docs/model.md Section 8, paper Sections
//! 3-4): the empty truck at 30 km/h and the loaded truck at 20 km/h, 50 s
//! each with start, lane change and brake, on one road realisation shared
//! by every design, and what objective 1 measures.

use crate::input::load::LoadCase;
use crate::input::manoeuvre::Manoeuvres;
use crate::sim::scenario::PAPER_GD0;
use crate::sim::DEFAULT_DT;
use serde::{Deserialize, Serialize};

/// One run of the scenario.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunCase {
    /// Load case.
    pub load: LoadCase,
    /// Cruise speed (km/h).
    pub speed_kmh: f64,
    /// Duration (s).
    pub duration_s: f64,
}

/// What the first objective measures.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CabinObjective {
    /// RMS of the unweighted cabin vertical acceleration at the cabin CG, as
    /// the paper (its Section 2.2).
    #[default]
    Unweighted,
    /// RMS of the ISO 2631-1 `Wk`-weighted vertical acceleration at the
    /// driver seat point, i.e. the `a_w` the standard's health evaluation
    /// uses (docs/model.md Section 9).
    Weighted,
    /// The ISO 2631-1 vector sum of the three seat axes (8.2.3),
    /// `a_v = (1.4^2 a_wx^2 + 1.4^2 a_wy^2 + a_wz^2)^(1/2)`, fore-aft and
    /// lateral weighted with `Wd`, vertical with `Wk`, each record's mean
    /// removed: the `a_v` that `simulate` reports for the same run
    /// (`exposure::SeatAxes`). Over several runs, `a_v^2` is averaged over
    /// the samples of all of them.
    #[serde(rename = "a_v")]
    AV,
    /// The ISO 2631-1 `Wk`-weighted r.m.s. `a_w` of the vertical
    /// acceleration at the seat pan of the truck's suspended seat (its
    /// `[seat]` section), the seat riding on the cab floor in every run
    /// (docs/wbv.md, "Seat tuning"), each record's mean removed: the
    /// `seat.pan.a_w_mps2` that `simulate` reports for the same run. Over
    /// several runs, `a_w^2` is averaged over the samples of all of them.
    #[serde(rename = "seat-aw")]
    SeatAw,
}

impl CabinObjective {
    /// The word of the file formats and front ends.
    pub fn name(self) -> &'static str {
        match self {
            CabinObjective::Unweighted => "unweighted",
            CabinObjective::Weighted => "weighted",
            CabinObjective::AV => "a_v",
            CabinObjective::SeatAw => "seat-aw",
        }
    }

    /// What objective 1 is, in words.
    pub fn describe(self) -> &'static str {
        match self {
            CabinObjective::Unweighted => "the unweighted RMS vertical acceleration at the cabin CG",
            CabinObjective::Weighted => "the ISO 2631-1 Wk-weighted RMS a_w at the driver seat",
            CabinObjective::AV => {
                "the ISO 2631-1 three-axis vector sum a_v at the driver seat (Wd, Wd, Wk; k = 1.4, 1.4, 1)"
            }
            CabinObjective::SeatAw => {
                "the ISO 2631-1 Wk-weighted a_w at the seat pan of the suspended seat"
            }
        }
    }

    /// True when the truck's suspended seat rides in the runs (the
    /// objective is taken at its pan).
    pub fn needs_seat(self) -> bool {
        self == CabinObjective::SeatAw
    }
}

/// The words of the file formats and front ends: `unweighted`,
/// `weighted`, `a_v` or `seat-aw`. The error is what is allowed.
impl std::str::FromStr for CabinObjective {
    type Err = &'static str;

    fn from_str(text: &str) -> std::result::Result<CabinObjective, Self::Err> {
        match text.trim().to_ascii_lowercase().as_str() {
            "unweighted" => Ok(CabinObjective::Unweighted),
            "weighted" => Ok(CabinObjective::Weighted),
            "a_v" | "av" => Ok(CabinObjective::AV),
            "seat-aw" => Ok(CabinObjective::SeatAw),
            _ => Err("must be `unweighted` (the paper's RMS at the cabin CG), `weighted` (ISO 2631-1 Wk a_w at the seat point of the floor), `a_v` (ISO 2631-1 three-axis vector sum at the seat point of the floor) or `seat-aw` (ISO 2631-1 Wk a_w at the pan of the suspended seat)"),
        }
    }
}

/// The optimisation scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TuningScenario {
    /// What objective 1 measures.
    #[serde(default)]
    pub cabin_objective: CabinObjective,
    /// The runs whose objectives are combined.
    pub cases: Vec<RunCase>,
    /// Road level `G_d(n0)` (m^3).
    pub gd0_m3: f64,
    /// Road seed (one realisation for every design and every run).
    pub road_seed: u64,
    /// Manoeuvres of every run.
    pub manoeuvres: Manoeuvres,
    /// Integration step (s).
    pub dt_s: f64,
}

impl Default for TuningScenario {
    /// The paper's study.
    fn default() -> Self {
        TuningScenario {
            cases: vec![
                RunCase {
                    load: LoadCase::Empty,
                    speed_kmh: 30.0,
                    duration_s: 50.0,
                },
                RunCase {
                    load: LoadCase::Loaded,
                    speed_kmh: 20.0,
                    duration_s: 50.0,
                },
            ],
            gd0_m3: PAPER_GD0,
            road_seed: 1,
            manoeuvres: Manoeuvres::STANDARD,
            dt_s: DEFAULT_DT,
            cabin_objective: CabinObjective::Unweighted,
        }
    }
}
