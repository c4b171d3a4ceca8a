//! Multi-fidelity screening (docs/optimiser.md, "Screening at a coarser
//! step"): the search evaluates its candidates with RK4 at a coarser step
//! ([`ScreeningProblem`]), and the final population is run again at the
//! scenario's own step, so that every reported number (the front, its key
//! points, the held-out validation, the hypervolume) comes from runs at
//! that step ([`confirm`]).
//!
//! Two guards keep the coarse step from deciding a result:
//!
//! - the step is capped at [`MAX_SCREEN_STEP_MS`]: at 2 ms the study's
//!   designs change by at most about 1e-4 relative, while at 5 ms RK4
//!   leaves its stability region on the stiffest struts
//!   (docs/performance.md, "Time step");
//! - a design whose run is not finite at the coarse step is run again at
//!   the scenario's step inside the search, and that evaluation is the one
//!   the optimiser ranks, so a blow-up of the coarse step never drops a
//!   design that the fine step describes ([`ScreeningProblem::rescued`]
//!   counts them).

use super::evaluator::Evaluator;
use super::problem::{TuningProblem, FAILED_OBJECTIVE};
use crate::error::{Error, Result};
use crate::input::design::Design;
use haulride_optim::{Evaluation, Individual, ParetoFront, Problem};
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Smallest screening step (ms): the paper's 1 ms, i.e. no screening.
pub const MIN_SCREEN_STEP_MS: f64 = 1.0;
/// Largest screening step (ms): the first guard against the coarse step's
/// failures (docs/performance.md, "Time step").
pub const MAX_SCREEN_STEP_MS: f64 = 2.5;

/// Checks a screening step (ms): from [`MIN_SCREEN_STEP_MS`] to
/// [`MAX_SCREEN_STEP_MS`]; `source` and `key` name it in errors.
pub fn check_screen_step_ms(step_ms: f64, source: &str, key: &str) -> Result<()> {
    if step_ms.is_finite() && (MIN_SCREEN_STEP_MS..=MAX_SCREEN_STEP_MS).contains(&step_ms) {
        Ok(())
    } else {
        Err(Error::invalid(
            source,
            key,
            step_ms,
            format!(
                "must be from {MIN_SCREEN_STEP_MS} ms (no screening) to {MAX_SCREEN_STEP_MS} ms"
            ),
        ))
    }
}

/// The tuning problem as the search sees it under screening: each design
/// over the training scenarios at the coarse step, and again at the
/// scenario's own step when the coarse run is not finite.
pub struct ScreeningProblem {
    coarse: TuningProblem,
    fine: Evaluator,
    step_ms: f64,
    rescued: AtomicUsize,
}

impl ScreeningProblem {
    /// The screening of `fine`'s scenarios at `step_ms` (checked, above the
    /// scenarios' own step); `fine` evaluates the designs the coarse step
    /// cannot simulate.
    pub fn new(fine: &Evaluator, step_ms: f64) -> Result<ScreeningProblem> {
        check_screen_step_ms(step_ms, "command line", "--screen-step-ms")?;
        let mut spec = fine.spec().clone();
        spec.set.dt_s = step_ms * 1e-3;
        let coarse = Evaluator::new(fine.truck(), &spec)?;
        Ok(ScreeningProblem {
            coarse: TuningProblem { evaluator: coarse },
            fine: fine.clone(),
            step_ms,
            rescued: AtomicUsize::new(0),
        })
    }

    /// The screening step (ms).
    pub fn step_ms(&self) -> f64 {
        self.step_ms
    }

    /// The evaluator at the screening step.
    pub fn coarse(&self) -> &Evaluator {
        &self.coarse.evaluator
    }

    /// Designs this problem has evaluated (in this process) whose run was
    /// not finite at the screening step and that were run again at the
    /// scenarios' own step.
    pub fn rescued(&self) -> usize {
        self.rescued.load(Ordering::Relaxed)
    }
}

impl Problem for ScreeningProblem {
    fn n_var(&self) -> usize {
        self.coarse.n_var()
    }
    fn n_obj(&self) -> usize {
        self.coarse.n_obj()
    }
    fn n_constr(&self) -> usize {
        self.coarse.n_constr()
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.coarse.bounds()
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        let designs: Vec<Design> = xs
            .iter()
            .map(|x| Design::from_slice(x).expect("one value per variable"))
            .collect();
        let mut outcomes = self.coarse.evaluator.evaluate(&designs);
        let failed: Vec<usize> = (0..outcomes.len())
            .filter(|&i| outcomes[i].objectives.iter().any(|v| !v.is_finite()))
            .collect();
        if !failed.is_empty() {
            let again: Vec<Design> = failed.iter().map(|&i| designs[i]).collect();
            let fine = self.fine.evaluate(&again);
            for (&i, o) in failed.iter().zip(fine) {
                if o.objectives.iter().all(|v| v.is_finite()) {
                    self.rescued.fetch_add(1, Ordering::Relaxed);
                }
                outcomes[i] = o;
            }
        }
        outcomes.iter().map(TuningProblem::to_evaluation).collect()
    }
}

/// What the confirmation at the scenarios' own step changed, as `run.json`
/// records it under `screening`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScreeningReport {
    /// The screening step (ms).
    pub step_ms: f64,
    /// Designs of the final population run again at the scenarios' step.
    pub confirmed_designs: usize,
    /// Feasible at the screening step, infeasible at the scenarios' step.
    pub became_infeasible: usize,
    /// Infeasible at the screening step, feasible at the scenarios' step.
    pub became_feasible: usize,
    /// Members of the screened front.
    pub screened_front: usize,
    /// Members of the confirmed front (the reported one).
    pub confirmed_front: usize,
    /// Members of the screened front that are not on the confirmed one.
    pub left_front: usize,
    /// Members of the confirmed front that were not on the screened one.
    pub joined_front: usize,
    /// Largest relative change `|f_screen - f| / |f|` of each objective
    /// over the designs feasible at both steps (0 when there are none).
    pub max_relative_change: [f64; 3],
    /// Largest change of an extreme stroke (mm) over the same designs.
    pub max_stroke_change_mm: f64,
    /// Designs not finite at the screening step that the search ran again
    /// at the scenarios' step and found finite
    /// ([`ScreeningProblem::rescued`]; counted in the process that ran the
    /// generations, so a resumed run counts the generations since it
    /// resumed).
    pub rescued_in_search: usize,
}

/// The confirmed front of a population and what confirmation changed:
/// `screened` is the final population as the search evaluated it,
/// `confirmed` the same designs (in the same order) evaluated at the
/// scenarios' own step. Feasibility is decided, and the front formed,
/// from `confirmed` alone.
///
/// # Panics
///
/// If the two lists differ in length.
pub fn confirm(
    screened: &[Individual],
    confirmed: &[Individual],
    step_ms: f64,
    rescued_in_search: usize,
) -> (ParetoFront, ScreeningReport) {
    assert_eq!(
        screened.len(),
        confirmed.len(),
        "one confirmation per design"
    );
    let front = ParetoFront::from_individuals(confirmed);
    let before = ParetoFront::from_individuals(screened);
    let on = |f: &ParetoFront, x: &[f64]| {
        f.members.iter().any(|m| {
            m.x.len() == x.len() && m.x.iter().zip(x).all(|(a, b)| a.to_bits() == b.to_bits())
        })
    };
    let mut report = ScreeningReport {
        step_ms,
        confirmed_designs: confirmed.len(),
        became_infeasible: 0,
        became_feasible: 0,
        screened_front: before.len(),
        confirmed_front: front.len(),
        left_front: before.members.iter().filter(|m| !on(&front, &m.x)).count(),
        joined_front: front.members.iter().filter(|m| !on(&before, &m.x)).count(),
        max_relative_change: [0.0; 3],
        max_stroke_change_mm: 0.0,
        rescued_in_search,
    };
    for (s, c) in screened.iter().zip(confirmed) {
        match (s.is_feasible(), c.is_feasible()) {
            (true, false) => report.became_infeasible += 1,
            (false, true) => report.became_feasible += 1,
            (true, true) => {
                for (i, change) in report.max_relative_change.iter_mut().enumerate() {
                    let (a, b) = (s.objectives()[i], c.objectives()[i]);
                    if a != FAILED_OBJECTIVE && b != FAILED_OBJECTIVE && b != 0.0 {
                        *change = change.max(((a - b) / b).abs());
                    }
                }
                for (a, b) in s.evaluation.extras.iter().zip(&c.evaluation.extras) {
                    report.max_stroke_change_mm = report.max_stroke_change_mm.max((a - b).abs());
                }
            }
            (false, false) => {}
        }
    }
    (front, report)
}

/// Writes `run.json` to `path`: `summary` itself, or with screening the
/// summary with the confirmation's record under `screening`.
pub fn write_run_json(
    path: &std::path::Path,
    summary: &haulride_optim::runner::RunSummary,
    screening: Option<&ScreeningReport>,
) -> Result<()> {
    match screening {
        None => haulride_io::write_json(path, summary)?,
        Some(r) => {
            let mut v = serde_json::to_value(summary).unwrap_or_default();
            v["screening"] = serde_json::to_value(r).unwrap_or_default();
            haulride_io::write_json(path, &v)?
        }
    }
    Ok(())
}

/// The designs of `population` evaluated over `fine`'s scenarios at their
/// own step, every scenario run (no racing), with the fastest kernel: the
/// values `haulride evaluate --design` gives for each design. A stop
/// request ([`crate::stop`]) ends it between scenarios with
/// [`Error::Interrupted`].
pub fn confirmation_runs(fine: &Evaluator, population: &[Individual]) -> Result<Vec<Individual>> {
    let designs: Vec<Design> = population
        .iter()
        .map(|i| Design::from_slice(&i.x).expect("one value per variable"))
        .collect();
    let outcomes = fine.evaluate_stoppable(&designs, "the confirmation at the scenarios' step")?;
    Ok(population
        .iter()
        .zip(&outcomes)
        .map(|(i, o)| Individual {
            x: i.x.clone(),
            evaluation: TuningProblem::to_evaluation(o),
        })
        .collect())
}
