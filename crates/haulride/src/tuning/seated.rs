//! The tuning problem with the driver's seat (docs/wbv.md, "Tuning the
//! seat"): the eight strut values and the seat's natural frequency and
//! damping ratio ([`SEAT_VARIABLES`]) tuned together, objective 1 the seat
//! pan's `Wk` a_w ([`CabinObjective::SeatAw`]), every design through every
//! training scenario of the passive problem's [`Evaluator`] (the same
//! aggregation, stroke margin and racing).
//!
//! # The seat-travel constraint
//!
//! A softer, less damped seat isolates the pan better until it runs out of
//! travel and meets its end stops, where the bumper's shock is what the
//! spine feels. The constraint keeps the seat off its stops: on each
//! scenario the seat's penetration into its bumpers beyond the free travel
//! (`travel / 2 - bumper`, the deepest over the runs and both ends, in m),
//! less the allowance [`SeatTuning::stop_allowance_mm`], adds to the
//! stroke violation, so a millimetre too deep into a bumper weighs as a
//! millimetre outside the strut's stroke band. By default the allowance
//! is the bumper's length: the seat may compress its bumpers but not
//! bottom through them, i.e. it stays within its travel. An allowance of
//! 0 keeps it off the bumpers altogether, which on the robust study's
//! rough roads no seat of [`SEAT_VARIABLES`]' range achieves for the
//! preset (docs/wbv.md, "Tuning the seat").

use super::controlled::{var, ControlVariable};
use super::evaluator::{EvalMode, Evaluator};
use super::outcome::DesignOutcome;
use super::problem::{finite_evaluation, OBJECTIVE_NAMES, STROKE_NAMES};
use super::scenario::CabinObjective;
use crate::error::{Error, Result};
use crate::input::design::{Design, DESIGN_KEYS, N_STRUT_VARIABLES};
use crate::input::truck::{SeatSetting, SeatSpec};
use haulride_optim::runner::Columns;
use haulride_optim::{Evaluation, Problem};
use serde::{Deserialize, Serialize};

/// How a seated study constrains its seats: what a checkpoint stores of
/// it beside the passive study's context.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SeatTuning {
    /// How far the seat may go into its end-stop bumpers (mm; 0: it must
    /// stay off them); `None`: the bumper's length (it stays within its
    /// travel).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_allowance_mm: Option<f64>,
}

impl SeatTuning {
    /// The allowance (mm) for the seat `seat`.
    pub fn allowance_mm(&self, seat: &SeatSpec) -> f64 {
        self.stop_allowance_mm.unwrap_or(seat.bumper_mm)
    }

    /// Checks the allowance against the seat's bumpers (`bumper_mm` long);
    /// `source` and `key` name it in errors.
    pub fn validate(&self, bumper_mm: f64, source: &str, key: &str) -> Result<()> {
        let Some(a) = self.stop_allowance_mm else {
            return Ok(());
        };
        if !(a.is_finite() && (0.0..=bumper_mm).contains(&a)) {
            return Err(Error::invalid(
                source,
                key,
                a,
                format!("must be from 0 to the seat's bumper length, {bumper_mm} mm"),
            ));
        }
        Ok(())
    }
}

/// The seat's decision variables, after the eight strut values: the
/// natural frequency with the seated mass and the damping ratio (the
/// `f_n_hz` and `zeta` of the truck's `[seat]`). The range spans the
/// air-suspended seats of earth-moving machines, from a soft long-travel
/// seat to a firm mechanical one.
pub const SEAT_VARIABLES: [ControlVariable; 2] = [
    var(
        "seat_fn_hz",
        "Hz",
        "Seat suspension natural frequency",
        0.8,
        2.0,
    ),
    var("seat_zeta", "-", "Seat damping ratio", 0.1, 0.6),
];

/// Names of the extras of a seated design (after [`STROKE_NAMES`]), with
/// units: the most seat travel used and the deepest end-stop penetration
/// over the training scenarios.
pub const SEAT_EXTRA_NAMES: [&str; 2] = ["seat_travel_used_mm", "seat_stop_penetration_mm"];

/// A seated design over a scenario set: the passive outcome's fields
/// (objective 1 at the pan, the violation with the seat-travel
/// constraint) and the seat's travel.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatedDesignOutcome {
    /// The eight strut values' outcome.
    pub outcome: DesignOutcome,
    /// The seat's setting.
    pub seat: SeatSetting,
    /// The most travel used on a scenario that ran to its end (mm; NaN if
    /// none did).
    pub travel_used_mm: f64,
    /// The deepest end-stop penetration on a scenario that ran to its end
    /// (mm; NaN if none did).
    pub stop_penetration_mm: f64,
}

/// Runs designs with their seats through every scenario of `ev` by
/// [`Evaluator`]'s one evaluation (its margin and aggregation; racing if
/// `racing`, a stop between scenarios ending the stage if `stoppable`)
/// and the seat-travel constraint with the allowance `stop_allowance_mm`.
/// The scenarios' objective must be taken at the seat pan.
pub fn evaluate_seated_set(
    ev: &Evaluator,
    designs: &[(Design, SeatSpec)],
    stop_allowance_mm: f64,
    racing: bool,
    stoppable: bool,
) -> Vec<SeatedDesignOutcome> {
    let allowance_m = stop_allowance_mm * 1e-3;
    let kernel = EvalMode::fastest(racing).kernel;
    let outcomes = ev.evaluate_by(
        designs,
        racing,
        stoppable,
        |d| d.0,
        |_, road, xs| road.evaluate_seated(kernel, xs, allowance_m, ev.keeps_inputs()),
    );
    outcomes
        .into_iter()
        .zip(designs)
        .map(|(outcome, (_, seat))| {
            // The scenarios that ran and carry the seat's travel (a failed
            // run has none); no such scenario: not a number.
            let values: Vec<[f64; 2]> = outcome
                .scenarios
                .iter()
                .flatten()
                .filter_map(|s| s.seat)
                .map(|v| [v.travel_used_mm, v.stop_penetration_mm])
                .collect();
            let most = |i: usize| {
                values
                    .iter()
                    .map(|v| v[i])
                    .reduce(f64::max)
                    .unwrap_or(f64::NAN)
            };
            SeatedDesignOutcome {
                travel_used_mm: most(0),
                stop_penetration_mm: most(1),
                outcome,
                seat: SeatSetting::of(seat),
            }
        })
        .collect()
}

/// The seated tuning problem as an [`haulride_optim::Problem`]: the eight
/// strut values and the seat's two in, the three objectives (the first at
/// the seat pan) and one violation out; the strokes and the seat's travel
/// as extras.
pub struct SeatedProblem {
    /// The training scenarios (the passive problem's).
    pub evaluator: Evaluator,
    /// The truck's seat, whose `f_n_hz` and `zeta` the optimiser sets.
    pub base: SeatSpec,
    /// The seat-travel constraint.
    pub tuning: SeatTuning,
    bounds: Vec<(f64, f64)>,
}

impl SeatedProblem {
    /// The problem over `evaluator`'s training scenarios; an error when
    /// the truck has no `[seat]` or objective 1 is not the seat pan's.
    pub fn new(evaluator: Evaluator, tuning: SeatTuning) -> Result<SeatedProblem> {
        let cabin = evaluator.first().scenario.cabin_objective;
        if cabin != CabinObjective::SeatAw {
            return Err(Error::invalid(
                "command line",
                "--cabin-objective",
                cabin.name(),
                "--seat tunes the seat on the seat pan's a_w: use --cabin-objective seat-aw \
                 (the default with --seat; in a scenario file, cabin_objective = \"seat-aw\")",
            ));
        }
        let base = evaluator.truck().seat.clone().ok_or_else(|| {
            Error::invalid(
                "truck",
                "[seat]",
                "missing",
                "--seat tunes the truck's suspended seat: the truck needs a [seat] section \
                 (the preset's is in docs/wbv.md)",
            )
        })?;
        tuning.validate(base.bumper_mm, "command line", "--seat-stop-mm")?;
        let bounds = evaluator
            .space()
            .bounds()
            .iter()
            .copied()
            .chain(SEAT_VARIABLES.iter().map(|v| (v.bounds[0], v.bounds[1])))
            .collect();
        Ok(SeatedProblem {
            evaluator,
            base,
            tuning,
            bounds,
        })
    }

    /// How far the seat may go into its bumpers (mm).
    pub fn stop_allowance_mm(&self) -> f64 {
        self.tuning.allowance_mm(&self.base)
    }

    /// Columns of the CSV files: the eight strut values and the seat's,
    /// the objectives, the strokes and the seat's travel.
    pub fn columns() -> Columns {
        Columns {
            x: DESIGN_KEYS
                .iter()
                .copied()
                .chain(SEAT_VARIABLES.iter().map(|v| v.key))
                .map(String::from)
                .collect(),
            f: OBJECTIVE_NAMES.iter().map(|s| s.to_string()).collect(),
            extras: STROKE_NAMES
                .iter()
                .chain(&SEAT_EXTRA_NAMES)
                .map(|s| s.to_string())
                .collect(),
        }
    }

    /// The seat setting of an optimiser's vector.
    pub fn setting(x: &[f64]) -> SeatSetting {
        SeatSetting {
            f_n_hz: x[N_STRUT_VARIABLES],
            zeta: x[N_STRUT_VARIABLES + 1],
        }
    }

    /// The design of an optimiser's vector: the eight strut values and the
    /// truck's seat with the vector's setting.
    pub fn design(&self, x: &[f64]) -> (Design, SeatSpec) {
        let d = Design::from_slice(x).expect("one value per variable");
        (d, SeatedProblem::setting(x).applied_to(&self.base))
    }

    /// Evaluates optimiser vectors on the training scenarios with the
    /// spec's racing.
    pub fn evaluate_vectors(&self, xs: &[Vec<f64>]) -> Vec<SeatedDesignOutcome> {
        let designs: Vec<(Design, SeatSpec)> = xs.iter().map(|x| self.design(x)).collect();
        evaluate_seated_set(
            &self.evaluator,
            &designs,
            self.stop_allowance_mm(),
            self.evaluator.spec().racing,
            false,
        )
    }

    /// The optimiser's evaluation of an outcome: the passive problem's
    /// ([`finite_evaluation`]) with the seat's travel as extras.
    pub fn to_evaluation(o: &SeatedDesignOutcome) -> Evaluation {
        let d = &o.outcome;
        let mut e = finite_evaluation(&d.objectives, d.violation, &d.strokes_mm);
        let fin = |v: f64| if v.is_finite() { v } else { 0.0 };
        e.extras.push(fin(o.travel_used_mm));
        e.extras.push(fin(o.stop_penetration_mm));
        e
    }
}

impl Problem for SeatedProblem {
    fn n_var(&self) -> usize {
        self.bounds.len()
    }
    fn n_obj(&self) -> usize {
        3
    }
    fn n_constr(&self) -> usize {
        1
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.clone()
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        self.evaluate_vectors(xs)
            .iter()
            .map(SeatedProblem::to_evaluation)
            .collect()
    }
}
