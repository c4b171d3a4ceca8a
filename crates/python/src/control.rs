//! Controlled struts from Python: the controlled tuning problem
//! (`haulride::tuning::controlled`) over the same scenario set as the
//! passive `evaluate_designs`, its options checked by name, and the
//! controller's decision variables.

use crate::evaluate::{scenario_evaluator, SeedSet, TruckSource};
use crate::{input_err, py_err};
use haulride::input::design::{Design, DESIGN_KEYS};
use haulride::tuning::controlled::{
    passive_point_o, ControlledDesignOutcome, ControlledProblem, MAX_POWER_LIMIT_KW,
};
use haulride::tuning::{ControlKind, ControlTuning, DEFAULT_MAX_POWER_KW};
use pyo3::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The control keywords of `evaluate_designs`, as given.
#[derive(Clone, Debug, Default)]
pub struct ControlOptions {
    /// `None`, `"passive"`, `"semi-active"` or `"active"`.
    pub control: Option<String>,
    /// Limit of the truck's mean pump power (kW, active only).
    pub max_power_kw: Option<f64>,
    /// The mean pump power is a fourth objective (active only).
    pub power_objective: bool,
    /// A passive run's `keypoints.json` whose point O is the lift-off
    /// reference (default: the truck's own struts R).
    pub passive_keypoints: Option<String>,
}

/// The controlled strut `word` names (`None` for `None` or `"passive"`),
/// or an `InputError` naming `control` and the allowed words.
pub fn kind(word: Option<&str>) -> PyResult<Option<ControlKind>> {
    match word {
        None => Ok(None),
        Some(w) => ControlKind::parse(w, "argument", "control").map_err(|_| {
            input_err(format!(
                "control = {w:?} must be None, \"passive\", \"semi-active\" or \"active\""
            ))
        }),
    }
}

impl ControlOptions {
    /// The tuning the options ask for (`None`: passive struts), as
    /// `haulride optimize --control` builds it: an active strut without the
    /// power objective has the default power limit. Options that belong to
    /// another strut are refused by name.
    pub fn tuning(&self, truck: &TruckSource) -> PyResult<Option<ControlTuning>> {
        let Some(kind) = kind(self.control.as_deref())? else {
            for (given, name) in [
                (self.max_power_kw.is_some(), "max_power_kw"),
                (self.power_objective, "power_objective"),
                (self.passive_keypoints.is_some(), "passive_keypoints"),
            ] {
                if given {
                    return Err(input_err(format!(
                        "{name} applies to controlled struts only: give control=\"semi-active\" or control=\"active\""
                    )));
                }
            }
            return Ok(None);
        };
        if kind != ControlKind::Active {
            if let Some(p) = self.max_power_kw {
                return Err(input_err(format!(
                    "max_power_kw = {p} applies to control=\"active\" only (semi-active struts have no pump)"
                )));
            }
            if self.power_objective {
                return Err(input_err(
                    "power_objective = True applies to control=\"active\" only (semi-active struts have no pump)",
                ));
            }
        }
        if let Some(p) = self.max_power_kw {
            if !(p.is_finite() && p > 0.0 && p <= MAX_POWER_LIMIT_KW) {
                return Err(input_err(format!(
                    "max_power_kw = {p} must be above 0 and at most {MAX_POWER_LIMIT_KW} kW"
                )));
            }
        }
        let max_power_kw = match kind {
            ControlKind::SemiActive => None,
            ControlKind::Active if self.power_objective => self.max_power_kw,
            ControlKind::Active => Some(self.max_power_kw.unwrap_or(DEFAULT_MAX_POWER_KW)),
        };
        let (liftoff_reference, liftoff_reference_source) = match &self.passive_keypoints {
            Some(p) => (
                passive_point_o(std::path::Path::new(p)).map_err(py_err)?,
                format!("point O of {p}"),
            ),
            None => {
                let (spec, _) = truck.read().map_err(py_err)?;
                (
                    Design::of_truck(&spec),
                    "R, the truck's own struts".to_string(),
                )
            }
        };
        Ok(Some(ControlTuning {
            kind,
            max_power_kw,
            power_objective: self.power_objective,
            liftoff_reference,
            liftoff_reference_source,
        }))
    }
}

/// Problems built so far in this process, by truck, seed set and tuning
/// (each measures its lift-off reference once).
type ProblemCache = Mutex<HashMap<String, Arc<ControlledProblem>>>;

fn problems() -> &'static ProblemCache {
    static CACHE: OnceLock<ProblemCache> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// The controlled problem over the seed set's evaluator (the passive
/// `evaluate_designs`' scenarios), with the truck's `[control]` hardware.
pub fn problem(
    truck: &TruckSource,
    set: &SeedSet,
    tuning: ControlTuning,
) -> PyResult<Arc<ControlledProblem>> {
    let key = format!("{truck:?}|{set:?}|{tuning:?}");
    if let Some(p) = problems().lock().expect("cache").get(&key) {
        return Ok(p.clone());
    }
    let ev = scenario_evaluator(truck, set).map_err(py_err)?;
    let hardware = ev.truck().control.hardware();
    let p = Arc::new(ControlledProblem::new((*ev).clone(), tuning, hardware).map_err(py_err)?);
    let mut c = problems().lock().expect("cache");
    if c.len() >= 16 {
        c.clear();
    }
    c.insert(key, p.clone());
    Ok(p)
}

/// Why the rows cannot be a controlled design of `problem` (a wrong
/// column count, a non-finite value or a value out of its bounds, named
/// by row, column and key), or `Ok`.
pub fn check_rows(xs: &[Vec<f64>], problem: &ControlledProblem) -> PyResult<()> {
    use haulride_optim::Problem;
    let kind = problem.tuning.kind;
    let keys: Vec<&str> = DESIGN_KEYS
        .iter()
        .copied()
        .chain(kind.variables().iter().map(|v| v.key))
        .collect();
    let bounds = problem.bounds();
    for (row, x) in xs.iter().enumerate() {
        if x.len() != keys.len() {
            return Err(input_err(format!(
                "X has {} columns, but control=\"{}\" needs {} (the eight strut values, then {})",
                x.len(),
                kind.name(),
                keys.len(),
                kind.variables()
                    .iter()
                    .map(|v| v.key)
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        for (j, ((v, (lo, hi)), key)) in x.iter().zip(&bounds).zip(&keys).enumerate() {
            if !(v.is_finite() && *lo <= *v && *v <= *hi) {
                return Err(input_err(format!(
                    "X[{row}, {j}] ({key}) = {v} must be finite and lie in [{lo}, {hi}]"
                )));
            }
        }
    }
    Ok(())
}

/// Runs the rows through the problem (its training scenarios, lift-off
/// reference and racing).
pub fn evaluate(problem: &ControlledProblem, xs: &[Vec<f64>]) -> Vec<ControlledDesignOutcome> {
    problem.evaluate_vectors(xs)
}

/// One controller variable as Python sees it: key, unit, label, lower and
/// upper bound.
type VariableRow = (String, String, String, f64, f64);

/// The controller's variables of `kind`: (key, unit, label, lower, upper)
/// per variable, in the order of the columns after the eight strut values.
#[pyfunction]
pub fn control_variables(kind: &str) -> PyResult<Vec<VariableRow>> {
    let k = self::kind(Some(kind))?.ok_or_else(|| {
        input_err(
            "control = \"passive\" has no controller variables: give \"semi-active\" or \"active\"",
        )
    })?;
    Ok(k.variables()
        .iter()
        .map(|v| {
            (
                v.key.to_string(),
                v.unit.to_string(),
                v.label.to_string(),
                v.bounds[0],
                v.bounds[1],
            )
        })
        .collect())
}
