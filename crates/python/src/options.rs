//! The words Python callers pass for the library's typed inputs (load case,
//! manoeuvres, cabin objective). The library takes only typed values; like
//! the CLI, the bindings own the words, and a bad word is a `ValueError`
//! naming the keyword argument.

use crate::value_err;
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::Manoeuvres;
use haulride::suspension::CabinObjective;
use pyo3::PyResult;

/// `load`: `"empty"`, `"loaded"` (or `"full"`) or a payload in tonnes from
/// 0 to 1000 (`"32"`).
pub(crate) fn load_case(text: &str) -> PyResult<LoadCase> {
    match text.trim().to_ascii_lowercase().as_str() {
        "empty" => Ok(LoadCase::Empty),
        "loaded" | "full" => Ok(LoadCase::Loaded),
        other => match other.parse::<f64>() {
            Ok(t) if t.is_finite() && (0.0..=1000.0).contains(&t) => {
                Ok(LoadCase::Payload(t * 1000.0))
            }
            _ => Err(value_err(format!(
                "load = {text:?} must be \"empty\", \"loaded\" or a payload in tonnes from 0 to 1000"
            ))),
        },
    }
}

/// `manoeuvres`: `"none"`, `"standard"` (or `"all"`), or a comma list of
/// `start`, `brake`, `lane-change`.
pub(crate) fn manoeuvres(text: &str) -> PyResult<Manoeuvres> {
    let t = text.trim().to_ascii_lowercase();
    match t.as_str() {
        "none" => return Ok(Manoeuvres::NONE),
        "standard" | "all" => return Ok(Manoeuvres::STANDARD),
        _ => {}
    }
    let mut m = Manoeuvres::NONE;
    for part in t.split(',') {
        match part.trim() {
            "start" => m.start = true,
            "brake" => m.brake = true,
            "lane-change" | "lane" | "lanechange" => m.lane_change = true,
            _ => {
                return Err(value_err(format!(
                    "manoeuvres = {text:?} must be \"none\", \"standard\", or a comma list of \
                     start, brake, lane-change"
                )))
            }
        }
    }
    Ok(m)
}

/// `cabin_objective`: `"unweighted"` or `"weighted"`.
pub(crate) fn cabin_objective(text: &str) -> PyResult<CabinObjective> {
    match text.trim().to_ascii_lowercase().as_str() {
        "unweighted" => Ok(CabinObjective::Unweighted),
        "weighted" => Ok(CabinObjective::Weighted),
        _ => Err(value_err(format!(
            "cabin_objective = {text:?} must be \"unweighted\" (the paper's RMS at the cabin CG) \
             or \"weighted\" (ISO 2631-1 Wk at the seat)"
        ))),
    }
}
