//! `haulride eval-batch`: many designs (a CSV with the eight parameters) over
//! one road or a scenario set, one output row per design with the columns of
//! `pareto.csv`, the violation, the parameters outside the truck's design
//! bounds and the reason of a failure. Rows are streamed to disk in batches
//! (a progress bar shows them); an interrupted run keeps its rows and
//! `--resume` finishes the table exactly as an uninterrupted run writes it.

use crate::common::{claim_output_file, OutputMode, TruckFileArgs};
use crate::error::{CliError, Result};
use crate::scenarios::{ScenarioArgs, SpecArgs};
use haulride::error::Error;
use haulride::input::design::{Design, DesignSpace, DESIGN_KEYS, N_STRUT_VARIABLES};
use haulride::tuning::{tuning_columns, DesignOutcome, EvalMode, Evaluator};
use std::path::{Path, PathBuf};

/// Options of `eval-batch`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Designs: a CSV file whose header names the eight parameters
    /// (the design columns of pareto.csv; other columns are ignored, so a
    /// pareto.csv will do).
    #[arg(long, value_name = "FILE.csv")]
    designs: PathBuf,
    #[command(flatten)]
    truck: TruckFileArgs,
    #[command(flatten)]
    scenarios: ScenarioArgs,
    #[command(flatten)]
    spec: SpecArgs,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Output CSV.
    #[arg(long, value_name = "FILE.csv", default_value = "out/eval-batch.csv")]
    out: PathBuf,
    /// Evaluate rows whose parameters lie outside the truck's design bounds
    /// (`[optimisation]` of the truck file); they are marked in the column
    /// `outside_bounds`. By default such a row is refused.
    #[arg(long)]
    allow_outside_bounds: bool,
    /// Finish the interrupted table of --out (the same options as the run
    /// that started it).
    #[arg(long)]
    resume: bool,
    /// Replace the results (or the interrupted rows) of --out.
    #[arg(long, conflicts_with = "resume")]
    force: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Start even when the estimated work passes the documented limit
    /// (docs/reliability.md, "Budgets").
    #[arg(long)]
    yes: bool,
    /// Stop as if interrupted after this many rows (for testing resume).
    #[arg(long, hide = true)]
    stop_after_rows: Option<usize>,
}

/// Designs per streamed batch and thread: small enough for an interrupt
/// to stop the run within about a second on one road, large enough to
/// fill the kernel's lanes.
const BATCH_PER_THREAD: usize = 16;

/// The designs of a CSV file; errors name the file, line and column.
/// Each design comes with its line in the file; a row that repeats an
/// earlier one (all eight values equal) is refused naming both lines.
pub fn read_designs(path: &Path) -> haulride::error::Result<Vec<(u64, Design)>> {
    let file = path.display().to_string();
    let parse_err = |message: String| Error::Parse {
        file: file.clone(),
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| parse_err(e.to_string()))?;
    let header = reader
        .headers()
        .map_err(|e| parse_err(e.to_string()))?
        .clone();
    let semicolons = header.len() == 1 && header.get(0).is_some_and(|h| h.contains(';'));
    // The rows of a seated run carry seats that this evaluation of strut
    // values with the truck's seat would silently drop.
    if let Some(k) = haulride::tuning::SEAT_VARIABLES
        .iter()
        .map(|v| v.key)
        .find(|k| header.iter().any(|h| h == *k))
    {
        return Err(parse_err(format!(
            "line 1: the column `{k}` holds a seat of `optimize --seat`, which eval-batch does \
             not apply (it runs the truck's own seat): evaluate such a design from its design \
             file with `haulride evaluate --design O.json`"
        )));
    }
    let columns = DESIGN_KEYS
        .iter()
        .map(|k| {
            let mut at = header.iter().enumerate().filter(|(_, h)| h == k);
            match (at.next(), at.next()) {
                (Some((i, _)), None) => Ok(i),
                (Some((i, _)), Some((j, _))) => Err(parse_err(format!(
                    "line 1: the column `{k}` appears twice (columns {} and {}); each parameter must be given once",
                    i + 1,
                    j + 1
                ))),
                (None, _) => Err(parse_err(format!(
                    "line 1: the header has no column `{k}` (it needs all of {}){}",
                    DESIGN_KEYS.join(", "),
                    if semicolons {
                        "; the file seems separated by semicolons: separate columns with commas \
                         and write numbers with a decimal point"
                    } else {
                        ""
                    }
                ))),
            }
        })
        .collect::<haulride::error::Result<Vec<usize>>>()?;
    let mut designs = vec![];
    // The first line of each design, to refuse a repeated one.
    let mut seen = std::collections::HashMap::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let hint = match e.kind() {
                csv::ErrorKind::UnequalLengths { .. } => {
                    "; a row with more cells than the header often holds decimal commas: \
                     write numbers with a decimal point (2600.5, not 2600,5)"
                }
                _ => "",
            };
            parse_err(format!("{e}{hint}"))
        })?;
        let line = record.position().map(|p| p.line()).unwrap_or(0);
        let mut x = [0.0; N_STRUT_VARIABLES];
        for (i, &c) in columns.iter().enumerate() {
            let cell = record.get(c).unwrap_or("");
            x[i] = match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    let hint =
                        if cell.contains(',') && cell.replace(',', ".").parse::<f64>().is_ok() {
                            " (a decimal comma: write numbers with a decimal point)"
                        } else {
                            ""
                        };
                    return Err(parse_err(format!(
                        "line {line}, column {} (`{}`): `{cell}` is not a finite number{hint}",
                        c + 1,
                        DESIGN_KEYS[i]
                    )));
                }
            };
        }
        let bits = x.map(f64::to_bits);
        if let Some(&first) = seen.get(&bits) {
            return Err(parse_err(format!(
                "line {line} repeats the design of line {first} (all eight values equal): each \
                 design is evaluated once, so remove the repeated row"
            )));
        }
        seen.insert(bits, line);
        designs.push((line, Design::new(x)));
    }
    if designs.is_empty() {
        return Err(parse_err("no design rows below the header".into()));
    }
    Ok(designs)
}

/// The parameters of `x` outside `space`'s bounds, as `key=value`
/// separated by spaces (empty inside).
fn outside(space: &DesignSpace, x: &Design) -> String {
    let mut keys = vec![];
    for (i, (&v, &(lo, hi))) in x.values().iter().zip(space.bounds()).enumerate() {
        if v < lo || v > hi {
            keys.push(format!("{}={v}", DESIGN_KEYS[i]));
        }
    }
    keys.join(" ")
}

/// A CSV cell: quoted when it holds a comma, a quote or a line break.
fn cell(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!(
            "\"{}\"",
            text.replace('"', "\"\"").replace(['\n', '\r'], " ")
        )
    } else {
        text.to_string()
    }
}

/// One output row: the design, objectives, strokes, violation, the
/// parameters outside the bounds and the failure's reason. Values of
/// designs that could not be simulated are left empty.
fn row(o: &DesignOutcome, outside_bounds: &str) -> String {
    let num = |v: f64| {
        if v.is_finite() {
            format!("{v}")
        } else {
            String::new()
        }
    };
    let mut row: Vec<String> = o.x.values().iter().map(|&v| num(v)).collect();
    row.extend(o.objectives.iter().map(|&v| num(v)));
    row.extend(o.strokes_mm.iter().map(|&v| num(v)));
    row.push(num(o.violation));
    row.push(cell(outside_bounds));
    row.push(cell(o.failure.as_deref().unwrap_or("")));
    row.join(",")
}

pub fn run(a: Args) -> Result<()> {
    crate::common::set_threads(a.threads)?;
    // The output is claimed (locked, checked writable, never an input)
    // before anything is read or computed.
    let mut inputs = a.truck.inputs();
    inputs.extend(a.scenarios.inputs());
    inputs.push(haulride_io::Input::new("--designs", &a.designs));
    let lock = claim_output_file(
        &a.out,
        OutputMode {
            resume: a.resume,
            force: a.force,
            resumable: true,
        },
        &inputs,
    )?;
    let truck = a.truck.read()?;
    let spec = a.spec.spec(a.scenarios.set_or_single()?, false)?;
    spec.validate("command line")?;
    let designs = read_designs(&a.designs)?;
    let space = DesignSpace::of_truck(&truck);
    let marks: Vec<String> = designs.iter().map(|(_, x)| outside(&space, x)).collect();
    if !a.allow_outside_bounds {
        if let Some(((line, x), _)) = designs.iter().zip(&marks).find(|(_, m)| !m.is_empty()) {
            let (i, (v, (lo, hi))) = x
                .values()
                .iter()
                .zip(space.bounds())
                .enumerate()
                .find(|(_, (&v, &(lo, hi)))| v < lo || v > hi)
                .expect("a value outside the bounds");
            return Err(CliError::from(Error::invalid(
                format!("{}, line {line}", a.designs.display()),
                DESIGN_KEYS[i],
                v,
                format!(
                    "must lie in the truck's design bounds [{lo}, {hi}] (its [optimisation] section); \
                     give --allow-outside-bounds to evaluate such rows, marked in the column outside_bounds"
                ),
            )));
        }
    }
    let per_design: f64 = spec
        .set
        .groups
        .iter()
        .flatten()
        .map(|c| c.duration_s)
        .sum::<f64>()
        * (spec.set.len() / spec.set.groups.len().max(1)) as f64;
    let runs_per_design = (spec.set.groups.iter().map(Vec::len).sum::<usize>()
        * (spec.set.len() / spec.set.groups.len().max(1))) as f64;
    crate::budget::check(
        &crate::budget::Estimate {
            what: "eval-batch",
            runs: runs_per_design * designs.len() as f64,
            simulated_s: per_design * designs.len() as f64,
            memory_bytes: 0.0,
        },
        "--designs",
        &format!("{} designs", designs.len()),
        a.yes,
        a.quiet,
    )?;
    let ev = Evaluator::new(&truck, &spec)?;
    let cols = tuning_columns();
    let mut header: Vec<&str> = cols.x.iter().map(String::as_str).collect();
    header.extend(cols.f.iter().map(String::as_str));
    header.extend(cols.extras.iter().map(String::as_str));
    header.extend(["violation_m", "outside_bounds", "failure"]);
    let header = header.join(",");
    // The rows of an interrupted run are kept only for the same inputs.
    let digest = {
        let mut h = haulride_io::Fnv1a64::new();
        let bytes = std::fs::read(&a.designs).map_err(|e| Error::io(&a.designs, e))?;
        h.update(&bytes);
        h.update(truck.to_toml_string().as_bytes());
        h.update(serde_json::to_string(&spec)?.as_bytes());
        h.update(if a.allow_outside_bounds { b"1" } else { b"0" });
        h.text()
    };
    let mut table = if a.resume {
        haulride_io::RowWriter::resume(&a.out, &digest, &header).map_err(|e| match e {
            haulride_io::ResumeError::File(f) => CliError::from(f),
            other => CliError::usage("--resume", a.out.display(), other.to_string()),
        })?
    } else {
        haulride_io::RowWriter::create(&a.out, &digest, &header)?
    };
    let done = table.rows();
    if done > designs.len() {
        return Err(CliError::usage(
            "--resume",
            a.out.display(),
            format!(
                "the interrupted table holds {done} rows, more than the {} designs",
                designs.len()
            ),
        ));
    }
    crate::common::install_interrupt_handler("batch of designs");
    let bar = crate::progress::counter(designs.len() as u64, "designs", a.quiet);
    bar.set_position(done as u64);
    let t = std::time::Instant::now();
    let batch = BATCH_PER_THREAD * rayon::current_num_threads();
    let mut feasible = 0;
    let mut failed = 0;
    let mut next = done;
    while next < designs.len() {
        let stop_here = a.stop_after_rows.is_some_and(|s| next >= s);
        if crate::common::interrupted() || stop_here {
            bar.abandon();
            errln!(
                "stopped after {next} of {} designs; the rows so far are kept; finish with the same \
                 options and --resume",
                designs.len()
            );
            drop(table);
            drop(lock);
            std::process::exit(130);
        }
        let end = (next + batch).min(designs.len());
        let end = a.stop_after_rows.map_or(end, |s| end.min(s.max(next + 1)));
        let xs: Vec<Design> = designs[next..end].iter().map(|(_, x)| *x).collect();
        let outs = ev.evaluate_with(&xs, EvalMode::fastest(false));
        let rows: Vec<String> = outs
            .iter()
            .zip(&marks[next..end])
            .map(|(o, m)| row(o, m))
            .collect();
        table.append(&rows)?;
        feasible += outs.iter().filter(|o| o.feasible()).count();
        failed += outs.iter().filter(|o| o.failure.is_some()).count();
        next = end;
        bar.set_position(next as u64);
    }
    table.finish()?;
    bar.finish_and_clear();
    let outside_count = marks.iter().filter(|m| !m.is_empty()).count();
    errln!(
        "{} designs on {} ({}, stroke margin {} mm) in {:.1} s on {} threads: {} feasible, {} failed{}{} -> {}",
        designs.len(),
        spec.set.describe(),
        spec.aggregate.label(),
        spec.stroke_margin_mm,
        t.elapsed().as_secs_f64(),
        rayon::current_num_threads(),
        feasible,
        failed,
        if outside_count > 0 {
            format!(", {outside_count} outside the design bounds")
        } else {
            String::new()
        },
        if done > 0 {
            format!(" (the first {done} from the interrupted run)")
        } else {
            String::new()
        },
        a.out.display()
    );
    drop(lock);
    Ok(())
}
