//! The truck suspension as an [`optim::Problem`]: eight strut parameters in,
//! three RMS objectives and the stroke-band violation out; the four extreme
//! strokes travel along as extras.

use super::evaluate::{DesignOutcome, Evaluator};
use haulride_optim::{Evaluation, Problem};

/// Objective values given to designs that could not be simulated: finite
/// (the optimiser rejects non-finite values) and never compared, because
/// constraint domination ranks infeasible designs by violation alone.
pub const FAILED_OBJECTIVE: f64 = 1.0e6;

/// Names of the three objectives, with units, in order.
pub const OBJECTIVE_NAMES: [&str; 3] = [
    "cabin_accel_rms_mps2",
    "chassis_roll_rms_deg",
    "chassis_pitch_rms_deg",
];

/// Names of the extras (strokes), with units, in order.
pub const STROKE_NAMES: [&str; 4] = [
    "stroke_max_front_mm",
    "stroke_max_rear_mm",
    "stroke_min_front_mm",
    "stroke_min_rear_mm",
];

/// The paper's optimisation problem over an [`Evaluator`].
pub struct SuspensionProblem {
    /// The scenario with its shared road.
    pub evaluator: Evaluator,
}

impl SuspensionProblem {
    /// Converts an outcome into the optimiser's evaluation.
    pub fn to_evaluation(o: &DesignOutcome) -> Evaluation {
        finite_evaluation(&o.objectives, o.violation, &o.strokes_mm)
    }
}

impl Problem for SuspensionProblem {
    fn n_var(&self) -> usize {
        8
    }
    fn n_obj(&self) -> usize {
        3
    }
    fn n_constr(&self) -> usize {
        1
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.evaluator.bounds()
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        let designs: Vec<[f64; 8]> = xs.iter().map(|x| std::array::from_fn(|i| x[i])).collect();
        self.evaluator
            .evaluate_batch(&designs)
            .iter()
            .map(SuspensionProblem::to_evaluation)
            .collect()
    }
}

/// The optimiser's evaluation of a design's objectives, constraint
/// violation (m) and strokes (mm), with every non-finite value (a failed
/// run) replaced by its penalty: [`FAILED_OBJECTIVE`] for an objective,
/// [`super::FAILED_RUN_PENALTY`] for the violation, 0 for a stroke. The
/// optimiser ranks only finite numbers.
pub(crate) fn finite_evaluation(
    objectives: &[f64; 3],
    violation: f64,
    strokes_mm: &[f64; 4],
) -> Evaluation {
    let finite = |v: f64, fallback: f64| if v.is_finite() { v } else { fallback };
    Evaluation {
        objectives: objectives
            .iter()
            .map(|&v| finite(v, FAILED_OBJECTIVE))
            .collect(),
        violation: finite(violation, super::FAILED_RUN_PENALTY),
        extras: strokes_mm.iter().map(|&v| finite(v, 0.0)).collect(),
    }
}
