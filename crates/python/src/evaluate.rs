//! Designs through the optimisation scenario, on one or more road seeds:
//! the evaluators (cached per process, so the chunks a Dask worker runs
//! one after the other share one road), the input checks, and the seed
//! aggregation.

use haulride::error::{Error, Result};
use haulride::input::design::DESIGN_KEYS;
use haulride::input::truck::TruckSpec;
use haulride::suspension::{CabinObjective, DesignOutcome, Evaluator, TuningScenario};
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Where the truck comes from.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum TruckSource {
    /// The built-in CAT 775 preset.
    Preset,
    /// A truck file (TOML) read from this path.
    File(String),
    /// A truck file's text (TOML), e.g. from a checkpoint; the string
    /// names it in messages.
    Text(String, String),
}

impl TruckSource {
    /// Reads and checks the truck, as the CLI's `--truck` does; also
    /// returns the text it was read from (the cache key).
    pub fn load(&self) -> Result<(TruckSpec, String)> {
        match self {
            TruckSource::Preset => Ok((TruckSpec::cat775(), String::new())),
            TruckSource::File(path) => {
                let p = std::path::Path::new(path);
                let text = std::fs::read_to_string(p).map_err(|e| Error::io(p, e))?;
                Ok((
                    TruckSpec::from_toml_str(&text, &p.display().to_string())?,
                    text,
                ))
            }
            TruckSource::Text(text, name) => {
                Ok((TruckSpec::from_toml_str(text, name)?, text.clone()))
            }
        }
    }
}

/// How the objectives of one design over several road seeds are combined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Aggregate {
    /// The arithmetic mean over the seeds (in seed order).
    Mean,
    /// Conditional value at risk: the mean of the worst `ceil((1 - alpha) n)`
    /// values (at least one) of the `n` seeds.
    Cvar(f64),
    /// The largest value over the seeds.
    Worst,
}

impl Aggregate {
    /// Parses `mean`, `cvar` (with `alpha` in [0, 1)) or `worst`.
    pub fn parse(text: &str, alpha: f64) -> std::result::Result<Aggregate, String> {
        match text.trim().to_ascii_lowercase().as_str() {
            "mean" => Ok(Aggregate::Mean),
            "worst" | "max" => Ok(Aggregate::Worst),
            "cvar" => {
                if alpha.is_finite() && (0.0..1.0).contains(&alpha) {
                    Ok(Aggregate::Cvar(alpha))
                } else {
                    Err(format!("cvar_alpha = {alpha} must lie in [0, 1)"))
                }
            }
            _ => Err(format!(
                "aggregate = {text:?} must be \"mean\", \"cvar\" or \"worst\""
            )),
        }
    }

    /// Combines one value per seed (in seed order).
    pub fn combine(self, values: &[f64]) -> f64 {
        let n = values.len();
        match self {
            Aggregate::Mean => values.iter().sum::<f64>() / n as f64,
            Aggregate::Worst => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Aggregate::Cvar(alpha) => {
                let mut sorted = values.to_vec();
                sorted.sort_by(|a, b| b.total_cmp(a));
                let k = (((1.0 - alpha) * n as f64).ceil() as usize).clamp(1, n);
                sorted[..k].iter().sum::<f64>() / k as f64
            }
        }
    }
}

/// Key of the evaluator cache: truck text, road seed, cabin objective.
type EvaluatorKey = (String, u64, CabinObjective);

/// Evaluators built so far in this process (a Dask worker runs many chunks
/// of one study: each seed's road is generated once).
fn cache() -> &'static Mutex<HashMap<EvaluatorKey, Arc<Evaluator>>> {
    static CACHE: OnceLock<Mutex<HashMap<EvaluatorKey, Arc<Evaluator>>>> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// Most evaluators kept: the cache is emptied when it would hold more.
const CACHE_LIMIT: usize = 64;

/// The evaluator of every seed, as `haulride evaluate --road-seed S
/// --cabin-objective C` builds it (the paper's scenario otherwise).
pub fn evaluators(
    truck: &TruckSource,
    seeds: &[u64],
    cabin: CabinObjective,
) -> Result<Vec<Arc<Evaluator>>> {
    let (spec, text) = truck.load()?;
    seeds
        .iter()
        .map(|&seed| {
            let key = (text.clone(), seed, cabin);
            if let Some(ev) = cache().lock().expect("cache").get(&key) {
                return Ok(ev.clone());
            }
            let scenario = TuningScenario {
                road_seed: seed,
                cabin_objective: cabin,
                ..TuningScenario::default()
            };
            let ev = Arc::new(Evaluator::new(&spec, &scenario)?);
            let mut c = cache().lock().expect("cache");
            if c.len() >= CACHE_LIMIT {
                c.clear();
            }
            c.insert(key, ev.clone());
            Ok(ev)
        })
        .collect()
}

/// Why a design matrix cannot be evaluated: a non-finite value or a value
/// outside the bounds, named by row and design key.
pub fn check_designs(xs: &[[f64; 8]], bounds: &[(f64, f64)]) -> std::result::Result<(), String> {
    for (row, x) in xs.iter().enumerate() {
        for (col, (&v, &(lo, hi))) in x.iter().zip(bounds).enumerate() {
            let key = DESIGN_KEYS[col];
            if !v.is_finite() {
                return Err(format!(
                    "X[{row}, {col}] ({key}) is {v}: every value must be finite"
                ));
            }
            if v < lo || v > hi {
                return Err(format!(
                    "X[{row}, {col}] ({key}) = {v} is outside its bounds [{lo}, {hi}]"
                ));
            }
        }
    }
    Ok(())
}

/// Evaluates every design on every seed's evaluator and combines the seeds.
///
/// `fast = false` runs the scalar reference path ([`Evaluator::evaluate`],
/// as `haulride evaluate`), `fast = true` the batched SIMD path
/// ([`Evaluator::evaluate_batch`], as `haulride optimize`). One seed gives
/// the evaluator's outcome unchanged; several give, per design, the
/// objectives combined by `aggregate`, the worst violation (a design is
/// feasible only if it keeps the stroke band on every road) and the stroke
/// envelope (NaN if any seed failed), with the first failing seed's text.
///
/// The result is in the order of `xs` and independent of the thread count.
///
// integration: replace by the library's multi-scenario evaluator (the
// scenario set of `haulride::suspension`) once it lands; this function is
// the only place the bindings combine seeds.
pub fn evaluate_over_seeds(
    evaluators: &[Arc<Evaluator>],
    seeds: &[u64],
    xs: &[[f64; 8]],
    aggregate: Aggregate,
    fast: bool,
) -> Vec<DesignOutcome> {
    let per_seed: Vec<Vec<DesignOutcome>> = evaluators
        .iter()
        .map(|ev| {
            if fast {
                ev.evaluate_batch(xs)
            } else {
                xs.par_iter().map(|x| ev.evaluate(x)).collect()
            }
        })
        .collect();
    if per_seed.len() == 1 {
        return per_seed.into_iter().next().unwrap_or_default();
    }
    (0..xs.len())
        .map(|d| {
            let outs: Vec<&DesignOutcome> = per_seed.iter().map(|s| &s[d]).collect();
            let objectives = std::array::from_fn(|j| {
                let v: Vec<f64> = outs.iter().map(|o| o.objectives[j]).collect();
                aggregate.combine(&v)
            });
            let violation = outs.iter().map(|o| o.violation).fold(0.0, f64::max);
            let any_nan = |j: usize| outs.iter().any(|o| o.strokes_mm[j].is_nan());
            let strokes_mm = std::array::from_fn(|j| {
                if any_nan(j) {
                    f64::NAN
                } else if j < 2 {
                    outs.iter()
                        .map(|o| o.strokes_mm[j])
                        .fold(f64::NEG_INFINITY, f64::max)
                } else {
                    outs.iter()
                        .map(|o| o.strokes_mm[j])
                        .fold(f64::INFINITY, f64::min)
                }
            });
            let failure = outs
                .iter()
                .zip(seeds)
                .find_map(|(o, s)| o.failure.as_ref().map(|f| format!("road seed {s}: {f}")));
            DesignOutcome {
                x: xs[d],
                objectives,
                violation,
                strokes_mm,
                failure,
            }
        })
        .collect()
}

/// Rayon pools by thread count (built once each).
pub fn pool(threads: Option<usize>) -> std::result::Result<Option<Arc<rayon::ThreadPool>>, String> {
    let Some(n) = threads else { return Ok(None) };
    if n == 0 || n > 1024 {
        return Err(format!(
            "threads = {n} must be from 1 to 1024 (or None: all cores)"
        ));
    }
    static POOLS: OnceLock<Mutex<HashMap<usize, Arc<rayon::ThreadPool>>>> = OnceLock::new();
    let mut pools = POOLS.get_or_init(Default::default).lock().expect("pools");
    if let Some(p) = pools.get(&n) {
        return Ok(Some(p.clone()));
    }
    let p = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| e.to_string())?,
    );
    pools.insert(n, p.clone());
    Ok(Some(p))
}

/// Runs `f` on `threads` rayon threads (None: the global pool, all cores).
pub fn with_threads<T: Send>(
    pool: &Option<Arc<rayon::ThreadPool>>,
    f: impl FnOnce() -> T + Send,
) -> T {
    match pool {
        Some(p) => p.install(f),
        None => f(),
    }
}
