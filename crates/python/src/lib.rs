//! `haulride._haulride`: the native module of the `haulride` Python
//! package, a thin layer over the library API (NumPy in, NumPy out). The
//! pure-Python package in `python/haulride/` wraps it with argument
//! handling, typed results and docstrings; see `docs/python.md`.
//!
//! Every call takes its options as keywords. Every computation releases
//! the GIL and runs on rayon threads; results do not depend on the thread
//! count. Errors are `haulride.InputError` (bad input) or
//! `haulride.SimulationError` (a failed computation), by the library
//! error's kind ([`errors`]).

mod control;
mod errors;
mod evaluate;
mod json;
mod optimize;
mod options;
mod simulate;

pub(crate) use errors::{input_err, py_err};
use evaluate::TruckSource;
use evaluate::{
    aggregate as parse_aggregate, pool, scenario_evaluator, study_evaluator, with_threads, SeedSet,
};
use haulride::input::design::{Design, DesignSpace, DESIGN_KEYS, STRUT_VARIABLES};
use haulride::input::seeds::{SeedList, MAX_SEEDS};
use haulride::tuning::{
    CabinObjective, DesignOutcome, EvalMode, ScenarioSpec, FAILED_OBJECTIVE, MAX_MARGIN_MM,
    OBJECTIVE_NAMES, SEVERAL_SCENARIOS_MARGIN_MM, STROKE_NAMES,
};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// CVaR level of `aggregate="cvar"` when none is given.
pub const DEFAULT_CVAR_ALPHA: f64 = 0.8;

/// The truck named by a path or given as TOML text.
pub(crate) fn truck_source(
    truck: Option<String>,
    truck_toml: Option<String>,
) -> PyResult<TruckSource> {
    match (truck, truck_toml) {
        (Some(_), Some(_)) => Err(input_err(
            "give either truck (a file) or truck_toml (its text), not both",
        )),
        (Some(p), None) => Ok(TruckSource::File(p)),
        (None, Some(t)) => Ok(TruckSource::Text(t, "truck_toml".into())),
        (None, None) => Ok(TruckSource::Preset),
    }
}

/// The design matrix as rows, checked for its shape.
pub(crate) fn design_rows(x: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<Vec<f64>>> {
    let a = x.as_array();
    if a.ncols() != DESIGN_KEYS.len() {
        return Err(input_err(format!(
            "X has shape ({}, {}), but it must be (n, {}) with columns {}",
            a.nrows(),
            a.ncols(),
            DESIGN_KEYS.len(),
            DESIGN_KEYS.join(", ")
        )));
    }
    Ok(a.rows().into_iter().map(|r| r.to_vec()).collect())
}

/// The designs of `xs` in `space`, or an `InputError` naming the first
/// value that is not finite or outside its bounds by row and key.
pub(crate) fn designs_in(xs: &[Vec<f64>], space: &DesignSpace) -> PyResult<Vec<Design>> {
    evaluate::check_designs(xs, space).map_err(input_err)?;
    Ok(xs
        .iter()
        .map(|x| Design::from_slice(x).expect("checked shape"))
        .collect())
}

/// The outcomes as the dict of arrays `evaluate_designs` returns.
pub(crate) fn outcomes_dict<'py>(
    py: Python<'py>,
    outs: &[DesignOutcome],
) -> PyResult<Bound<'py, PyDict>> {
    let n = outs.len();
    let f = Array2::from_shape_fn((n, 3), |(i, j)| outs[i].objectives[j]);
    let s = Array2::from_shape_fn((n, 4), |(i, j)| outs[i].strokes_mm[j]);
    let v: Vec<f64> = outs.iter().map(|o| o.violation).collect();
    // The optimiser's constraint, converted exactly as `haulride optimize`
    // converts an outcome (a failed run's penalty, the validity penalty).
    let constraint: Vec<f64> = outs
        .iter()
        .map(|o| haulride::tuning::TuningProblem::to_evaluation(o).violation)
        .collect();
    let feasible: Vec<bool> = outs.iter().map(|o| o.feasible()).collect();
    let failure: Vec<Option<String>> = outs.iter().map(|o| o.failure.clone()).collect();
    let d = PyDict::new(py);
    d.set_item("F", f.into_pyarray(py))?;
    d.set_item("violation", PyArray1::from_vec(py, v))?;
    d.set_item("constraint", PyArray1::from_vec(py, constraint))?;
    d.set_item("strokes", s.into_pyarray(py))?;
    d.set_item("feasible", PyArray1::from_vec(py, feasible))?;
    d.set_item("failure", failure)?;
    Ok(d)
}

/// The outcomes of controlled designs as `evaluate_designs` returns them:
/// the passive dict (the constraint the controlled problem's, with the
/// lift-off and power limits) and the tyre lift-off per road (s) and the
/// truck's mean pump power (kW).
fn controlled_dict<'py>(
    py: Python<'py>,
    problem: &haulride::tuning::ControlledProblem,
    outs: &[haulride::tuning::ControlledDesignOutcome],
) -> PyResult<Bound<'py, PyDict>> {
    let passive: Vec<DesignOutcome> = outs.iter().map(|o| o.outcome.clone()).collect();
    let d = outcomes_dict(py, &passive)?;
    let constraint: Vec<f64> = outs
        .iter()
        .map(|o| problem.to_evaluation(o).violation)
        .collect();
    let liftoff: Vec<f64> = outs.iter().map(|o| o.liftoff_s_per_road).collect();
    let power: Vec<f64> = outs.iter().map(|o| o.mean_power_kw).collect();
    // Feasible: every constraint holds (the stroke band, the lift-off
    // and the power limit).
    let feasible: Vec<bool> = outs
        .iter()
        .zip(&constraint)
        .map(|(o, c)| o.outcome.feasible() && *c <= 0.0)
        .collect();
    d.set_item("constraint", PyArray1::from_vec(py, constraint))?;
    d.set_item("feasible", PyArray1::from_vec(py, feasible))?;
    d.set_item("liftoff_s_per_road", PyArray1::from_vec(py, liftoff))?;
    d.set_item("mean_power_kw", PyArray1::from_vec(py, power))?;
    Ok(d)
}

/// Parses the cabin objective.
pub(crate) fn cabin(text: &str) -> PyResult<CabinObjective> {
    options::cabin_objective(text)
}

/// The road seeds, checked by the library's rule (from 1 to
/// `haulride.MAX_SEEDS` distinct seeds).
pub(crate) fn seed_list(seeds: Vec<u64>) -> PyResult<SeedList> {
    SeedList::new(seeds, "argument", "road_seeds").map_err(py_err)
}

/// See `haulride.evaluate_designs`.
#[pyfunction]
#[pyo3(signature = (x, *, road_seeds=vec![1], aggregate="mean", cvar_alpha=DEFAULT_CVAR_ALPHA, cabin_objective="unweighted", truck=None, truck_toml=None, threads=None, fast=true, stroke_margin_mm=None, control=None, max_power_kw=None, power_objective=false, passive_keypoints=None))]
#[allow(clippy::too_many_arguments)]
fn evaluate_designs<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
    road_seeds: Vec<u64>,
    aggregate: &str,
    cvar_alpha: f64,
    cabin_objective: &str,
    truck: Option<String>,
    truck_toml: Option<String>,
    threads: Option<usize>,
    fast: bool,
    stroke_margin_mm: Option<f64>,
    control: Option<String>,
    max_power_kw: Option<f64>,
    power_objective: bool,
    passive_keypoints: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let options = control::ControlOptions {
        control,
        max_power_kw,
        power_objective,
        passive_keypoints,
    };
    let controlled = control::kind(options.control.as_deref())?.is_some();
    let xs = if controlled {
        x.as_array()
            .rows()
            .into_iter()
            .map(|r| r.to_vec())
            .collect()
    } else {
        design_rows(&x)?
    };
    let seeds = seed_list(road_seeds)?;
    let margin = stroke_margin_mm.unwrap_or(ScenarioSpec::default_margin_mm(seeds.len()));
    ScenarioSpec::check_margin_mm(margin, "argument", "stroke_margin_mm").map_err(py_err)?;
    let set = SeedSet {
        aggregate: parse_aggregate(aggregate, cvar_alpha).map_err(input_err)?,
        cabin: cabin(cabin_objective)?,
        stroke_margin_mm: margin,
        seeds: seeds.to_vec(),
    };
    let source = truck_source(truck, truck_toml)?;
    let pool = pool(threads).map_err(input_err)?;
    if let Some(tuning) = options.tuning(&source)? {
        let (problem, outs) = py.allow_threads(|| {
            with_threads(&pool, || -> PyResult<_> {
                let problem = control::problem(&source, &set, tuning)?;
                control::check_rows(&xs, &problem)?;
                let outs = control::evaluate(&problem, &xs);
                Ok((problem, outs))
            })
        })?;
        return controlled_dict(py, &problem, &outs);
    }
    let outs = py.allow_threads(|| -> PyResult<Vec<DesignOutcome>> {
        with_threads(&pool, || {
            let ev = scenario_evaluator(&source, &set).map_err(py_err)?;
            let designs = designs_in(&xs, ev.space())?;
            let mode = if fast {
                EvalMode::fastest(false)
            } else {
                EvalMode::REFERENCE
            };
            Ok(ev.evaluate_with(&designs, mode))
        })
    })?;
    outcomes_dict(py, &outs)
}

/// The designs through the training problem of a study context (a
/// checkpoint's `context`, as JSON text) exactly as `haulride optimize`
/// evaluates a generation: the fastest kernel, the study's racing. The
/// evaluation `haulride.distributed.optimize` sends to its workers.
#[pyfunction]
#[pyo3(signature = (x, *, study, threads=None))]
fn evaluate_study<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
    study: String,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let xs = design_rows(&x)?;
    let pool = pool(threads).map_err(input_err)?;
    let outs = py.allow_threads(|| -> PyResult<Vec<DesignOutcome>> {
        with_threads(&pool, || {
            let ev = study_evaluator(&study).map_err(py_err)?;
            let designs = designs_in(&xs, ev.space())?;
            Ok(ev.evaluate(&designs))
        })
    })?;
    outcomes_dict(py, &outs)
}

/// Why the designs `x` cannot be evaluated for a truck (shape, NaN, out of
/// bounds, naming the row and the design key), or `None`.
#[pyfunction]
#[pyo3(signature = (x, *, truck=None, truck_toml=None))]
fn check_designs(
    x: PyReadonlyArray2<'_, f64>,
    truck: Option<String>,
    truck_toml: Option<String>,
) -> PyResult<Option<String>> {
    let xs = design_rows(&x)?;
    let (spec, _) = truck_source(truck, truck_toml)?.read().map_err(py_err)?;
    Ok(evaluate::check_designs(&xs, &DesignSpace::of_truck(&spec)).err())
}

/// Bounds `(8, 2)` and reference design `(8,)` as NumPy arrays.
type SpaceArrays<'py> = (Bound<'py, numpy::PyArray2<f64>>, Bound<'py, PyArray1<f64>>);

/// Bounds (n x 2) and the reference design R of a truck (default: the
/// built-in CAT 775 preset).
#[pyfunction]
#[pyo3(signature = (*, truck=None, truck_toml=None))]
fn truck_design_space<'py>(
    py: Python<'py>,
    truck: Option<String>,
    truck_toml: Option<String>,
) -> PyResult<SpaceArrays<'py>> {
    let (spec, _) = truck_source(truck, truck_toml)?.read().map_err(py_err)?;
    let space = DesignSpace::of_truck(&spec);
    let bounds = space.bounds();
    let b = Array2::from_shape_fn((space.len(), 2), |(i, j)| {
        if j == 0 {
            bounds[i].0
        } else {
            bounds[i].1
        }
    });
    let r = Design::of_truck(&spec).to_vec();
    Ok((b.into_pyarray(py), PyArray1::from_vec(py, r)))
}

#[pymodule]
fn _haulride(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("SimulationError", py.get_type::<errors::SimulationError>())?;
    m.add("DESIGN_KEYS", DESIGN_KEYS.to_vec())?;
    m.add(
        "DESIGN_UNITS",
        STRUT_VARIABLES.iter().map(|v| v.unit).collect::<Vec<_>>(),
    )?;
    m.add(
        "DESIGN_LABELS",
        STRUT_VARIABLES.iter().map(|v| v.label).collect::<Vec<_>>(),
    )?;
    m.add("OBJECTIVE_NAMES", OBJECTIVE_NAMES.to_vec())?;
    m.add("STROKE_NAMES", STROKE_NAMES.to_vec())?;
    m.add("FAILED_OBJECTIVE", FAILED_OBJECTIVE)?;
    m.add("MAX_MARGIN_MM", MAX_MARGIN_MM)?;
    m.add("SEVERAL_SCENARIOS_MARGIN_MM", SEVERAL_SCENARIOS_MARGIN_MM)?;
    m.add("MAX_SEEDS", MAX_SEEDS)?;
    m.add("DEFAULT_CVAR_ALPHA", DEFAULT_CVAR_ALPHA)?;
    m.add("MAX_THREADS", evaluate::MAX_THREADS)?;
    m.add("LANES", haulride::lanes::Kernel::detect().lanes())?;
    m.add_function(wrap_pyfunction!(evaluate_designs, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_study, m)?)?;
    m.add_function(wrap_pyfunction!(truck_design_space, m)?)?;
    m.add_function(wrap_pyfunction!(check_designs, m)?)?;
    m.add_function(wrap_pyfunction!(control::control_variables, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::road, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::wbv, m)?)?;
    m.add_function(wrap_pyfunction!(optimize::optimize, m)?)?;
    Ok(())
}
