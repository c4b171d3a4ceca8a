//! `haulride evaluate`: one design through the optimisation scenario, on one
//! road or (`--road-seeds`, `--scenarios`) on many, with per-road rows and a
//! summary.

use crate::common::{print_json, TruckArgs};
use crate::error::{CliError, Result};
use crate::scenarios::ScenarioArgs;
use haulride::control::design::ControlDesign;
use haulride::input::design::Design;
use haulride::input::truck::TruckSpec;
use haulride::tuning::{
    evaluate_controlled_set, mean_sd, Aggregate, EvalMode, Evaluator, RoadSummary, ScenarioSet,
    ScenarioSpec, TuningScenario, OBJECTIVE_NAMES, STROKE_NAMES,
};
use serde_json::{json, Map, Value};

/// Options of `evaluate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    truck: TruckArgs,
    #[command(flatten)]
    scenarios: ScenarioArgs,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    // The design (if any) is applied to the truck by TruckArgs::read.
    let truck = a.truck.read()?;
    let scenario = a.scenarios.base();
    crate::common::check_seat_objective(&truck, &a.truck.label(), scenario.cabin_objective)?;
    if truck.control.controller != ControlDesign::Passive {
        return run_controlled(&truck, &a, &scenario);
    }
    if let Some(set) = a.scenarios.set(&scenario)? {
        return run_many(&truck, &a, set);
    }
    let evaluator = Evaluator::single(&truck, &scenario)?;
    // The optimiser's own path (the fastest kernel of this CPU), so a
    // design taken from pareto.csv evaluates to its row bit for bit.
    let o = evaluator
        .evaluate_with(&[Design::of_truck(&truck)], EvalMode::fastest(false))
        .remove(0);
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
    for (v, x) in o.x.named() {
        m.insert(v.key.to_string(), json!(x));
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
    for (v, x) in o.x.named() {
        outln!("  {:<22} {x:>10.3}", v.key);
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
        evaluator.stroke_band_mm()[0],
        evaluator.stroke_band_mm()[1],
        if o.feasible() {
            "kept (feasible)".to_string()
        } else {
            format!("left by {:.1} mm in total (infeasible)", o.violation * 1e3)
        }
    );
    Ok(())
}

/// One design over a scenario set: per-scenario rows (each exactly the
/// single-road evaluation of that scenario) and their summary.
fn run_many(truck: &haulride::input::truck::TruckSpec, a: &Args, set: ScenarioSet) -> Result<()> {
    let ev = Evaluator::new(
        truck,
        &ScenarioSpec::new(set, Aggregate::Mean, Some(0.0), false),
    )?
    .streamed();
    let o = ev
        .evaluate_with(&[Design::of_truck(truck)], EvalMode::fastest(false))
        .remove(0);
    let summary = RoadSummary::of(&ev, &o);
    // A design that fails on any scenario is a failed evaluation (exit 1):
    // its rows say where and why, and no summary of the others stands in
    // for its result.
    let failure = o.failure.as_ref().map(|f| {
        CliError::Failed(format!(
            "the design cannot be evaluated on every scenario: {f}"
        ))
    });
    if a.json {
        let mut design = Map::new();
        for (v, x) in o.x.named() {
            design.insert(v.key.to_string(), json!(x));
        }
        let rows: Vec<Value> = ev
            .labels()
            .iter()
            .zip(&o.scenarios)
            .filter_map(|(l, s)| {
                let s = s.as_ref()?;
                let failed = s.failure.is_some();
                let value = |v: f64| {
                    if failed || !v.is_finite() {
                        Value::Null
                    } else {
                        json!(v)
                    }
                };
                let mut m = Map::new();
                m.insert("road_seed".into(), json!(l.seed));
                m.insert("gd0_m3".into(), json!(l.gd0_m3));
                m.insert("group".into(), json!(l.group));
                for (k, v) in OBJECTIVE_NAMES.iter().zip(s.objectives) {
                    m.insert(k.to_string(), value(v));
                }
                for (k, v) in STROKE_NAMES.iter().zip(s.strokes_mm) {
                    m.insert(k.to_string(), value(v));
                }
                m.insert("violation_m".into(), value(s.band_violation_m));
                m.insert("feasible".into(), json!(s.in_band() && !failed));
                m.insert("failure".into(), json!(s.failure));
                Some(Value::Object(m))
            })
            .collect();
        let summary = if failure.is_some() {
            Value::Null
        } else {
            serde_json::to_value(&summary)?
        };
        print_json::<_, CliError>(&json!({
            "design": Value::Object(design),
            "rows": rows,
            "summary": summary,
            "failure": o.failure,
        }))?;
        return failure.map_or(Ok(()), Err);
    }
    outln!(
        "haulride evaluate: {} ({}) on {}",
        truck.name,
        a.truck.label(),
        ev.spec().set.describe()
    );
    outln!();
    outln!(
        "{:>8} {:>10} {:>6} {:>9} {:>9} {:>9} {:>10} {:>10} {:>10} {:>10}  band",
        "seed",
        "G_d(n0)",
        "group",
        "cabin",
        "roll",
        "pitch",
        "max front",
        "max rear",
        "min front",
        "min rear"
    );
    outln!(
        "{:>8} {:>10} {:>6} {:>9} {:>9} {:>9} {:>10} {:>10} {:>10} {:>10}",
        "",
        "1e-6 m^3",
        "",
        "m/s^2",
        "deg",
        "deg",
        "mm",
        "mm",
        "mm",
        "mm"
    );
    for (l, s) in ev.labels().iter().zip(&o.scenarios) {
        let Some(s) = s else { continue };
        outln!(
            "{:>8} {:>10.0} {:>6} {:>9.4} {:>9.4} {:>9.4} {:>10.1} {:>10.1} {:>10.1} {:>10.1}  {}",
            l.seed,
            l.gd0_m3 * 1e6,
            l.group,
            s.objectives[0],
            s.objectives[1],
            s.objectives[2],
            s.strokes_mm[0],
            s.strokes_mm[1],
            s.strokes_mm[2],
            s.strokes_mm[3],
            match &s.failure {
                Some(f) => format!("failed: {f}"),
                None if s.in_band() => "kept".to_string(),
                None => format!("left by {:.1} mm", s.band_violation_m * 1e3),
            }
        );
    }
    if let Some(e) = failure {
        return Err(e);
    }
    outln!();
    let units = ["m/s^2", "deg", "deg"];
    for (i, (k, u)) in OBJECTIVE_NAMES.iter().zip(units).enumerate() {
        let st = summary.objective(i);
        outln!(
            "  {k:<22} mean ± sd {} {u}, min {:.4}, max {:.4}",
            mean_sd(st, 4),
            st.min,
            st.max
        );
    }
    let band = ev.stroke_band_mm();
    outln!(
        "  stroke band {:.0}-{:.0} mm kept on {} of {} scenarios ({:.0} %), worst excursion {:+.1} mm (seeds {})",
        band[0],
        band[1],
        summary.in_band,
        summary.scenarios,
        100.0 * summary.feasible_fraction,
        summary.worst_excursion_mm,
        summary.seeds.text()
    );
    Ok(())
}

/// A controlled design (the truck's `[control]` section or the design
/// file's `control` block) through the scenario or the set, by the
/// optimiser's controlled path (`optimize --control`), so a design file of
/// a controlled run evaluates to its row: the objectives (the mean over
/// the scenarios), the strokes, the tyre lift-off per scenario and the
/// mean pump power, with per-scenario rows for a set.
fn run_controlled(truck: &TruckSpec, a: &Args, scenario: &TuningScenario) -> Result<()> {
    let set = match a.scenarios.set(scenario)? {
        Some(set) => set,
        None => ScenarioSet::from_tuning(
            scenario,
            haulride::input::seeds::SeedList::single(scenario.road_seed),
        ),
    };
    let ev = Evaluator::new(
        truck,
        &ScenarioSpec::new(set, Aggregate::Mean, Some(0.0), false),
    )?;
    let control = truck.control.controller.clone();
    let o = evaluate_controlled_set(
        &ev,
        &[(Design::of_truck(truck), control.clone())],
        &truck.control.hardware(),
        None,
        false,
        false,
    )
    .remove(0);
    let summary = RoadSummary::of(&ev, &o.outcome);
    let failed = o.outcome.failure.is_some();
    let number = |v: f64| {
        if failed || !v.is_finite() {
            Value::Null
        } else {
            json!(v)
        }
    };
    let mut m = Map::new();
    for (v, x) in o.outcome.x.named() {
        m.insert(v.key.to_string(), json!(x));
    }
    m.insert("control".into(), serde_json::to_value(&control)?);
    for (k, v) in OBJECTIVE_NAMES.iter().zip(o.outcome.objectives) {
        m.insert(k.to_string(), number(v));
    }
    for (k, v) in STROKE_NAMES.iter().zip(o.outcome.strokes_mm) {
        m.insert(k.to_string(), number(v));
    }
    m.insert(
        "tyre_liftoff_s_per_road".into(),
        number(o.liftoff_s_per_road),
    );
    m.insert("mean_power_kw".into(), number(o.mean_power_kw));
    m.insert("violation_m".into(), number(o.outcome.violation));
    m.insert("feasible".into(), json!(o.outcome.feasible() && !failed));
    m.insert("failure".into(), json!(o.outcome.failure));
    let rows: Vec<Value> = summary
        .per_scenario
        .iter()
        .zip(o.outcome.scenarios.iter().flatten())
        .map(|(r, s)| {
            let mut v = serde_json::to_value(r).unwrap_or_default();
            if let Some(c) = s.control {
                v["tyre_liftoff_s"] = json!(c.liftoff_s);
                v["mean_power_kw"] = json!(c.mean_power_kw);
            }
            v
        })
        .collect();
    m.insert("rows".into(), Value::Array(rows));
    let failure = o
        .outcome
        .failure
        .as_ref()
        .map(|f| CliError::Failed(format!("the controlled design cannot be evaluated: {f}")));
    if a.json {
        print_json::<_, CliError>(&Value::Object(m))?;
        return failure.map_or(Ok(()), Err);
    }
    outln!(
        "haulride evaluate: {} ({}) with {} struts on {}",
        truck.name,
        a.truck.label(),
        control.kind(),
        ev.spec().set.describe()
    );
    outln!();
    for (v, x) in o.outcome.x.named() {
        outln!("  {:<22} {x:>10.3}", v.key);
    }
    if let Some(e) = failure {
        return Err(e);
    }
    outln!();
    let units = ["m/s^2", "deg", "deg"];
    for ((k, v), u) in OBJECTIVE_NAMES.iter().zip(o.outcome.objectives).zip(units) {
        outln!("  {k:<22} {v:>10.4} {u} (mean over the scenarios)");
    }
    for (k, v) in STROKE_NAMES.iter().zip(o.outcome.strokes_mm) {
        outln!("  {k:<22} {v:>10.1} mm");
    }
    outln!(
        "  tyre lift-off          {:>10.3} s per scenario",
        o.liftoff_s_per_road
    );
    outln!("  mean pump power        {:>10.2} kW", o.mean_power_kw);
    let band = ev.stroke_band_mm();
    outln!(
        "  stroke band {:.0}-{:.0} mm kept on {} of {} scenarios",
        band[0],
        band[1],
        summary.in_band,
        summary.scenarios
    );
    Ok(())
}
