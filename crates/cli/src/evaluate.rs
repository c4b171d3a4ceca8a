//! `haulride evaluate`: one design through the optimisation scenario.

use crate::common::{print_json, TruckArgs};
use crate::error::{CliError, Result};
use crate::options::CabinChoice;
use haulride::input::design::{Design, DESIGN_KEYS};
use haulride::suspension::{Evaluator, TuningScenario, OBJECTIVE_NAMES, STROKE_NAMES};
use serde_json::{json, Map, Value};

/// Options of `evaluate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    truck: TruckArgs,
    /// Seed of the road realisation (as `optimize --road-seed`).
    #[arg(long, default_value_t = 1)]
    road_seed: u64,
    /// Objective 1: `unweighted` (the paper's) or `weighted` (ISO 2631-1 Wk at the seat).
    #[arg(long, value_enum, default_value_t = CabinChoice::Unweighted)]
    cabin_objective: CabinChoice,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    // The design (if any) is applied to the truck by TruckArgs::load.
    let truck = a.truck.load()?;
    let scenario = TuningScenario {
        road_seed: a.road_seed,
        cabin_objective: a.cabin_objective.into(),
        ..TuningScenario::default()
    };
    let evaluator = Evaluator::new(&truck, &scenario)?;
    let x = Design::of_truck(&truck);
    let o = evaluator.evaluate(&x);
    // A design that failed (no equilibrium, a diverging run) has no
    // objectives: they are null in the JSON, never inf or NaN.
    let failed = o.failure.is_some();
    let number = |v: f64| {
        if failed || !v.is_finite() {
            Value::Null
        } else {
            json!(v)
        }
    };
    let mut m = Map::new();
    for (k, v) in DESIGN_KEYS.iter().zip(o.x) {
        m.insert(k.to_string(), json!(v));
    }
    for (k, v) in OBJECTIVE_NAMES.iter().zip(o.objectives) {
        m.insert(k.to_string(), number(v));
    }
    for (k, v) in STROKE_NAMES.iter().zip(o.strokes_mm) {
        m.insert(k.to_string(), number(v));
    }
    m.insert("violation_m".into(), number(o.violation));
    m.insert("feasible".into(), json!(o.feasible() && !failed));
    m.insert("failure".into(), json!(o.failure));
    let value = Value::Object(m);
    let failure = o
        .failure
        .as_ref()
        .map(|f| CliError::Failed(format!("the design cannot be evaluated: {f}")));
    if a.json {
        print_json::<_, CliError>(&value)?;
        return failure.map_or(Ok(()), Err);
    }
    outln!(
        "haulride evaluate: {} ({}), empty 30 km/h + loaded 20 km/h, 50 s each, standard manoeuvres, \
         G_d(n0) = {:.0}e-6 m^3, road seed {}",
        truck.name,
        a.truck.label(),
        scenario.gd0_m3 * 1e6,
        scenario.road_seed
    );
    outln!();
    for (k, v) in DESIGN_KEYS.iter().zip(o.x) {
        outln!("  {k:<22} {v:>10.3}");
    }
    if let Some(e) = failure {
        return Err(e);
    }
    outln!();
    let units = ["m/s^2", "deg", "deg"];
    for ((k, v), u) in OBJECTIVE_NAMES.iter().zip(o.objectives).zip(units) {
        outln!("  {k:<22} {v:>10.4} {u}");
    }
    for (k, v) in STROKE_NAMES.iter().zip(o.strokes_mm) {
        outln!("  {k:<22} {v:>10.1} mm");
    }
    outln!(
        "  stroke band {:.0}-{:.0} mm: {}",
        evaluator.stroke_band[0] * 1e3,
        evaluator.stroke_band[1] * 1e3,
        if o.feasible() {
            "kept (feasible)".to_string()
        } else {
            format!("left by {:.1} mm in total (infeasible)", o.violation * 1e3)
        }
    );
    Ok(())
}
