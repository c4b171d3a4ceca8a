//! `optimize`: the paper's NSGA-II (the Rust one, driven by the library's
//! campaign runner with its files, checkpoints and resume) whose batch
//! evaluations are handed to a Python callable, e.g. one that sends them
//! to a Dask cluster.
//!
//! The study is the library's [`TuningStudy`], built as `haulride optimize`
//! builds it (one road: the paper's single-road problem; several road
//! seeds: the raced training set with its margin) and stored in the one
//! checkpoint format of the tuning problem ([`StudyContext`]), so either
//! side resumes what the other started.

use crate::evaluate::{aggregate as parse_aggregate, TruckSource};
use crate::{cabin, input_err, py_err, seed_list, DEFAULT_CVAR_ALPHA};
use haulride::input::seeds::SeedList;
use haulride::tuning::{
    finite_evaluation, Aggregate, ScenarioSet, ScenarioSpec, TuningScenario, TuningStudy,
};
use haulride_io::{Claim, OutputLock};
use haulride_optim::runner::{
    drive, Campaign, CampaignSettings, Checkpoint, Ending, Flow, RunSummary,
};
use haulride_optim::{Evaluation, Problem};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Default population of a new run (the paper's, as `haulride optimize`).
const POPULATION: usize = 400;
/// Default generations of a new run, the initial population counted.
const GENERATIONS: usize = 30;

/// The suspension problem evaluated by a Python callable: `callback(X,
/// scenario)` with `X` the generation's designs `(n, 8)` and `scenario`
/// `{"study": context}` (the study's checkpoint context as JSON text),
/// returning the fields of `evaluate_designs` (`F`, `violation`,
/// `strokes`).
struct PythonProblem {
    bounds: Vec<(f64, f64)>,
    callback: Py<PyAny>,
    scenario: Py<PyDict>,
    /// The first error of a callback: the campaign fails on the short
    /// answer, and this is what is raised.
    error: Mutex<Option<PyErr>>,
}

impl PythonProblem {
    fn call(&self, py: Python<'_>, xs: &[Vec<f64>]) -> PyResult<Vec<Evaluation>> {
        let x = Array2::from_shape_fn((xs.len(), 8), |(i, j)| xs[i][j]).into_pyarray(py);
        let out = self.callback.bind(py).call1((x, self.scenario.bind(py)))?;
        let f: PyReadonlyArray2<'_, f64> = out.get_item("F")?.extract()?;
        let v: PyReadonlyArray1<'_, f64> = out.get_item("violation")?.extract()?;
        let s: PyReadonlyArray2<'_, f64> = out.get_item("strokes")?.extract()?;
        let (f, v, s) = (f.as_array(), v.as_array(), s.as_array());
        let n = xs.len();
        if f.dim() != (n, 3) || v.len() != n || s.dim() != (n, 4) {
            return Err(PyRuntimeError::new_err(format!(
                "the evaluation callback returned F {:?}, violation ({},), strokes {:?} for {n} designs",
                f.dim(),
                v.len(),
                s.dim()
            )));
        }
        Ok((0..n)
            .map(|i| {
                // Converted exactly as `TuningProblem` converts an outcome.
                finite_evaluation(
                    &std::array::from_fn(|j| f[[i, j]]),
                    v[i],
                    &std::array::from_fn(|j| s[[i, j]]),
                )
            })
            .collect())
    }
}

impl Problem for PythonProblem {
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
        Python::with_gil(|py| match self.call(py, xs) {
            Ok(e) => e,
            Err(e) => {
                let mut slot = self.error.lock().expect("error slot");
                if slot.is_none() {
                    *slot = Some(e);
                }
                vec![]
            }
        })
    }
}

/// What a new run optimises, as given.
struct NewRun {
    truck: TruckSource,
    seeds: SeedList,
    aggregate: Aggregate,
    cabin: String,
    stroke_margin_mm: Option<f64>,
    holdout: Option<SeedList>,
}

impl NewRun {
    /// The study `haulride optimize` builds for the same options: on one
    /// road without a margin the paper's single-road problem, otherwise a
    /// training set of the paper's scenario on each seed, raced, with the
    /// margin (by default the library's for that many roads).
    fn study(&self) -> PyResult<TuningStudy> {
        let (spec, _) = self.truck.read().map_err(py_err)?;
        let base = TuningScenario {
            road_seed: self.seeds[0],
            cabin_objective: cabin(&self.cabin)?,
            ..TuningScenario::default()
        };
        let margin = self
            .stroke_margin_mm
            .unwrap_or(ScenarioSpec::default_margin_mm(self.seeds.len()));
        ScenarioSpec::check_margin_mm(margin, "argument", "stroke_margin_mm").map_err(py_err)?;
        let training = (self.seeds.len() > 1 || margin > 0.0).then(|| {
            ScenarioSpec::new(
                ScenarioSet::from_tuning(&base, self.seeds.clone()),
                self.aggregate,
                Some(margin),
                true,
            )
        });
        TuningStudy::with_scenarios(&spec, &base, training, self.holdout.clone()).map_err(py_err)
    }
}

/// `name` given as `given` must be the run's `stored`, or an `InputError`
/// names both: a run is continued, never silently changed.
fn same<T: PartialEq + Display>(
    dir: &Path,
    name: &str,
    given: Option<T>,
    stored: T,
) -> PyResult<()> {
    match given {
        Some(g) if g != stored => Err(input_err(format!(
            "{name} = {g} contradicts the run in {}, which has {name} = {stored}; \
             leave {name} out to continue it, or start a new run in another folder",
            dir.display()
        ))),
        _ => Ok(()),
    }
}

/// Seeds as the messages show them.
fn seeds_text(seeds: &[u64]) -> String {
    format!("{seeds:?}")
}

/// The options given beside `resume` against the study of its checkpoint.
fn check_resume(dir: &Path, cp: &Checkpoint, study: &TuningStudy, given: &Given) -> PyResult<()> {
    same(dir, "pop", given.pop, cp.settings.pop)?;
    same(dir, "gens", given.gens, cp.settings.gens)?;
    same(dir, "seed", given.seed, cp.settings.seed)?;
    let spec = study.training_spec();
    same(
        dir,
        "road_seeds",
        given.road_seeds.as_deref().map(seeds_text),
        seeds_text(&spec.set.seeds),
    )?;
    let stored_agg = spec.aggregate;
    if given.aggregate.is_some() || given.cvar_alpha.is_some() {
        let stored_alpha = match stored_agg {
            Aggregate::Cvar(a) => a,
            _ => DEFAULT_CVAR_ALPHA,
        };
        let name = given.aggregate.clone().unwrap_or_else(|| match stored_agg {
            Aggregate::Cvar(_) => "cvar".into(),
            a => a.label(),
        });
        let agg =
            parse_aggregate(&name, given.cvar_alpha.unwrap_or(stored_alpha)).map_err(input_err)?;
        same(dir, "aggregate", Some(agg.label()), stored_agg.label())?;
    }
    same(
        dir,
        "holdout_seeds",
        given.holdout_seeds.as_deref().map(seeds_text),
        seeds_text(&study.holdout_seeds),
    )?;
    same(
        dir,
        "stroke_margin_mm",
        given.stroke_margin_mm,
        spec.stroke_margin_mm,
    )?;
    same(
        dir,
        "cabin_objective",
        given
            .cabin_objective
            .as_deref()
            .map(|c| cabin(c).map(|c| c.name().to_string()))
            .transpose()?,
        study.scenario().cabin_objective.name().to_string(),
    )?;
    if let Some(path) = &given.truck {
        let (truck, _) = TruckSource::File(path.clone()).read().map_err(py_err)?;
        if truck.to_toml_string() != study.evaluator().truck().to_toml_string() {
            return Err(input_err(format!(
                "truck = {path} differs from the truck the run in {} was made with; \
                 leave truck out to continue it",
                dir.display()
            )));
        }
    }
    Ok(())
}

/// The options of a call, as given (None: not given).
struct Given {
    road_seeds: Option<Vec<u64>>,
    holdout_seeds: Option<Vec<u64>>,
    aggregate: Option<String>,
    cvar_alpha: Option<f64>,
    stroke_margin_mm: Option<f64>,
    cabin_objective: Option<String>,
    truck: Option<String>,
    pop: Option<usize>,
    gens: Option<usize>,
    seed: Option<u64>,
}

/// A finished run's summary and its final front `(x, objectives,
/// strokes)`, sorted by objective 1.
type Finished = (RunSummary, Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>);

/// Runs (or resumes) a campaign to its end with `problem`, writing the
/// CLI's files (`pareto.csv`, `evaluations.csv`, `history.csv`,
/// `checkpoint.json`, `run.json`, `keypoints.*`) to `dir`; `None` when
/// `observer` stopped it.
fn run_campaign(
    problem: &(dyn Problem + Sync),
    study: &TuningStudy,
    start: Result<CampaignSettings, Checkpoint>,
    dir: &Path,
    observer: &mut dyn FnMut(usize) -> Flow,
) -> haulride::error::Result<Option<Finished>> {
    let mut campaign = match start {
        Ok(settings) => Campaign::start(problem, settings, study.hypervolume_fn()),
        Err(cp) => Campaign::resume(problem, cp, study.hypervolume_fn()),
    }?;
    let files = study.campaign_files(dir);
    let mut obs = |h: &haulride_optim::runner::HistoryRow, _gens: usize| observer(h.generation);
    if drive(&mut campaign, &files, &mut obs)? == Ending::Stopped {
        return Ok(None);
    }
    let front = campaign.front();
    let mut summary = RunSummary::of(&campaign, &files, rayon::current_num_threads());
    if let Some(k) = study.write_key_points(dir, &front)? {
        summary.keypoints = Some(k.json);
    }
    haulride_io::write_json(dir.join("run.json"), &summary)?;
    let mut members: Vec<_> = front.members.iter().collect();
    members.sort_by(|a, b| a.evaluation.objectives[0].total_cmp(&b.evaluation.objectives[0]));
    let rows = members
        .iter()
        .map(|m| {
            (
                m.x.clone(),
                m.evaluation.objectives.clone(),
                m.evaluation.extras.clone(),
            )
        })
        .collect();
    Ok(Some((summary, rows)))
}

/// Claims the run's folder before anything is computed (the library's
/// folder discipline, as `haulride optimize`).
fn claim(dir: &Path, claim: Claim) -> PyResult<OutputLock> {
    OutputLock::claim(dir, claim).map_err(|e| match e {
        haulride_io::FolderError::NotEmpty { .. } => input_err(format!(
            "out: {e}; pass force=True to replace it, or resume={:?} to continue it",
            dir.display().to_string()
        )),
        e => input_err(format!("out: {e}")),
    })
}

/// The estimate of a new run ([`haulride::budget`]): the optimisation's
/// runs on the training roads (the paper's two 50 s runs on each) and the
/// held-out validation's; printed on standard error, refused past the
/// library's limits unless `yes`, naming the argument that sets it.
fn check_budget(given: &Given, yes: bool) -> PyResult<()> {
    use haulride::budget;
    let roads = given.road_seeds.as_ref().map_or(1, Vec::len);
    let held = given
        .holdout_seeds
        .as_ref()
        .map_or(haulride::tuning::DEFAULT_HOLDOUT_COUNT, Vec::len);
    let optimisation = budget::optimisation(
        given.pop.unwrap_or(POPULATION),
        given.gens.unwrap_or(GENERATIONS),
        2 * roads,
    );
    let holdout = budget::holdout(
        held,
        haulride::tuning::DEFAULT_HOLDOUT_FRONT,
        rayon::current_num_threads(),
    );
    for (estimate, argument) in [
        (&optimisation, "pop x gens x road_seeds"),
        (&holdout, "holdout_seeds"),
    ] {
        if let Some(beyond) = estimate.beyond_limits().filter(|_| !yes) {
            return Err(input_err(format!(
                "{argument}: {beyond}; pass yes=True to run it anyway"
            )));
        }
    }
    let all = optimisation.and(&holdout);
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "estimate of {}", all.line());
    Ok(())
}

/// See `haulride.distributed.optimize`.
#[pyfunction]
#[pyo3(signature = (evaluate, *, out=None, resume=None, force=false, road_seeds=None, holdout_seeds=None, aggregate=None, cvar_alpha=None, stroke_margin_mm=None, cabin_objective=None, truck=None, pop=None, gens=None, seed=None, stop_after_gen=None, yes=false))]
#[allow(clippy::too_many_arguments)]
pub fn optimize<'py>(
    py: Python<'py>,
    evaluate: Py<PyAny>,
    out: Option<PathBuf>,
    resume: Option<PathBuf>,
    force: bool,
    road_seeds: Option<Vec<u64>>,
    holdout_seeds: Option<Vec<u64>>,
    aggregate: Option<String>,
    cvar_alpha: Option<f64>,
    stroke_margin_mm: Option<f64>,
    cabin_objective: Option<String>,
    truck: Option<String>,
    pop: Option<usize>,
    gens: Option<usize>,
    seed: Option<u64>,
    stop_after_gen: Option<usize>,
    yes: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let given = Given {
        road_seeds,
        holdout_seeds,
        aggregate,
        cvar_alpha,
        stroke_margin_mm,
        cabin_objective,
        truck,
        pop,
        gens,
        seed,
    };
    let (study, start, dir, lock) = match &resume {
        Some(dir) => {
            if force {
                return Err(input_err(
                    "force = True replaces a folder's run, resume continues it: give one of them",
                ));
            }
            if let Some(o) = &out {
                let canon = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
                if canon(o) != canon(dir) {
                    return Err(input_err(format!(
                        "out = {} is not resume = {}: a resumed run writes into the folder it \
                         continues; leave out out",
                        o.display(),
                        dir.display()
                    )));
                }
            }
            let lock = claim(dir, Claim::Resume)?;
            let file = dir.join("checkpoint.json");
            let cp = Checkpoint::read(&file).map_err(|e| py_err(e.into()))?;
            let study =
                TuningStudy::from_checkpoint(&cp, &file.display().to_string()).map_err(py_err)?;
            check_resume(dir, &cp, &study, &given)?;
            (study, Err(cp), dir.clone(), lock)
        }
        None => {
            let truck = match &given.truck {
                Some(p) => TruckSource::File(p.clone()),
                None => TruckSource::Preset,
            };
            let seeds = seed_list(given.road_seeds.clone().unwrap_or_else(|| vec![1]))?;
            let run = NewRun {
                truck,
                seeds,
                aggregate: parse_aggregate(
                    given.aggregate.as_deref().unwrap_or("mean"),
                    given.cvar_alpha.unwrap_or(DEFAULT_CVAR_ALPHA),
                )
                .map_err(input_err)?,
                cabin: given
                    .cabin_objective
                    .clone()
                    .unwrap_or_else(|| "unweighted".into()),
                stroke_margin_mm: given.stroke_margin_mm,
                holdout: given
                    .holdout_seeds
                    .clone()
                    .map(|h| SeedList::new(h, "argument", "holdout_seeds"))
                    .transpose()
                    .map_err(py_err)?,
            };
            cabin(&run.cabin)?;
            check_budget(&given, yes)?;
            let settings = CampaignSettings::new(
                given.pop.unwrap_or(POPULATION),
                given.gens.unwrap_or(GENERATIONS),
                given.seed.unwrap_or(1),
            )
            .map_err(|e| py_err(e.into()))?;
            let dir = out.unwrap_or_else(|| PathBuf::from("out/optimize"));
            let lock = claim(&dir, if force { Claim::Replace } else { Claim::Fresh })?;
            let study = py.allow_threads(|| run.study())?;
            (study, Ok(settings), dir, lock)
        }
    };
    let scenario = PyDict::new(py);
    scenario.set_item("study", study.context().to_string())?;
    let problem = PythonProblem {
        bounds: study.evaluator().space().bounds().to_vec(),
        callback: evaluate,
        scenario: scenario.unbind(),
        error: Mutex::new(None),
    };
    let mut interrupted = false;
    let mut observer = |generation: usize| {
        let signal = Python::with_gil(|py| py.check_signals());
        if signal.is_err() {
            interrupted = true;
            return Flow::Stop;
        }
        if stop_after_gen.is_some_and(|g| generation >= g) {
            Flow::Stop
        } else {
            Flow::Continue
        }
    };
    let result = py.allow_threads(|| run_campaign(&problem, &study, start, &dir, &mut observer));
    drop(lock);
    if let Some(e) = problem.error.lock().expect("error slot").take() {
        return Err(e);
    }
    let result = result.map_err(py_err)?;
    if interrupted {
        return Err(PyKeyboardInterrupt::new_err(format!(
            "interrupted; the results so far are in {d}; continue with resume={d:?}",
            d = dir.display()
        )));
    }
    let d = PyDict::new(py);
    d.set_item("out", dir.display().to_string())?;
    match result {
        None => {
            d.set_item("finished", false)?;
        }
        Some((summary, rows)) => {
            let n = rows.len();
            let x = Array2::from_shape_fn((n, 8), |(i, j)| rows[i].0[j]);
            let f = Array2::from_shape_fn((n, 3), |(i, j)| rows[i].1[j]);
            let s = Array2::from_shape_fn((n, 4), |(i, j)| rows[i].2[j]);
            d.set_item("finished", true)?;
            d.set_item("X", x.into_pyarray(py))?;
            d.set_item("F", f.into_pyarray(py))?;
            d.set_item("strokes", s.into_pyarray(py))?;
            d.set_item("summary", crate::json::value_to_py(py, &summary)?)?;
        }
    }
    Ok(d)
}
