//! `haulride sweep`: the driver's exposure over a grid of road level x
//! speed x load x design (library: `haulride::exposure`).

use crate::common::{positive, print_json, set_threads, TruckArgs};
use crate::error::{CliError, Result};
use haulride::error::Error;
use haulride::exposure::{
    heat_map, hours_table, sweep, to_csv, RoadLevel, SweepDesign, SweepReport, SweepSpec,
};
use haulride::input::design::Design;
use haulride::input::load::LoadCase;
use haulride::road::Iso8608Class;
use haulride::tuning::PAPER_TABLE4;
use std::path::PathBuf;

/// Options of `sweep`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    truck: TruckArgs,
    /// Road levels as ISO 8608 classes, comma-separated.
    #[arg(long, value_name = "C,D,..", default_value = "C,D,E,F", conflicts_with_all = ["iri", "gd0"])]
    classes: String,
    /// Road levels as IRI values (m/km), comma-separated.
    #[arg(long, value_name = "M_PER_KM,..", conflicts_with = "gd0")]
    iri: Option<String>,
    /// Road levels as G_d(n0) values (m^3), comma-separated.
    #[arg(long, value_name = "M3,..")]
    gd0: Option<String>,
    /// Speeds (km/h), comma-separated.
    #[arg(long, value_name = "KMH,..", default_value = "10,20,30,40")]
    speeds_kmh: String,
    /// Load cases, comma-separated: empty, loaded or a payload in tonnes.
    #[arg(long, value_name = "LOAD,..", default_value = "empty,loaded")]
    loads: String,
    /// Designs, comma-separated: R (the truck file's struts), O (key point O
    /// of --keypoints, or the paper's Table 4 O without it), or a design
    /// JSON file (with its optional `control` and `seat` blocks, as `--design`).
    #[arg(long, value_name = "R,O,FILE", default_value = "R,O")]
    designs: String,
    /// keypoints.json of a study, for the design O.
    #[arg(long, value_name = "FILE")]
    keypoints: Option<PathBuf>,
    /// Bump stops at the top of the truck's stroke band (`[optimisation]
    /// stroke_mm`), as the optimisation and the study's exposure map run
    /// designs; by default at the truck file's maximum strokes, as
    /// `simulate`.
    #[arg(long)]
    band_stops: bool,
    /// Road seeds per cell, comma-separated.
    #[arg(long, value_name = "N,..", default_value = "1,2,3")]
    seeds: String,
    /// Simulated time per seed (s).
    #[arg(long, default_value_t = 60.0)]
    duration_s: f64,
    /// Daily exposure (h) for the MSDV.
    #[arg(long, value_name = "H", default_value_t = 8.0)]
    exposure_h: f64,
    /// Output directory: sweep.csv, sweep.json and sweep.svg (the heat map).
    #[arg(long, value_name = "DIR", default_value = "sweep")]
    out: PathBuf,
    /// Replace whatever the output directory holds (by default a directory
    /// that holds files is refused).
    #[arg(long)]
    force: bool,
    /// Start even when the estimated work passes the documented limit
    /// (docs/reliability.md, "Budgets").
    #[arg(long)]
    yes: bool,
    /// Worker threads (default: all cores); results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Print the JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub(crate) fn list<T>(
    flag: &'static str,
    text: &str,
    parse: impl Fn(&str) -> Result<T>,
) -> Result<Vec<T>> {
    let items: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if items.is_empty() {
        return Err(CliError::usage(flag, text, "must list at least one value"));
    }
    items.into_iter().map(parse).collect()
}

pub(crate) fn number(flag: &'static str) -> impl Fn(&str) -> Result<f64> {
    move |s: &str| {
        s.parse::<f64>()
            .map_err(|_| CliError::usage(flag, s, "must be a number"))
    }
}

/// The paper's Table 4 design O.
fn paper_o() -> Design {
    Design::new(std::array::from_fn(|i| PAPER_TABLE4[i][1]))
}

/// Refuses key points of another truck than `truck`: the run's
/// `checkpoint.json` beside the key points names the truck it optimised;
/// without one, key point R (the struts of the run's truck) must be
/// `truck`'s struts.
fn same_truck_as_keypoints(
    path: &std::path::Path,
    v: &serde_json::Value,
    truck: &haulride::input::truck::TruckSpec,
) -> Result<()> {
    let checkpoint = path.with_file_name("checkpoint.json");
    let given = truck.name.as_str();
    if checkpoint.exists() {
        let cp = haulride_optim::runner::Checkpoint::read(&checkpoint)?;
        let file = checkpoint.display().to_string();
        let ctx = haulride::tuning::StudyContext::from_value(&cp.context, &file)?;
        let theirs = ctx.truck()?;
        if theirs.to_toml_string() != truck.to_toml_string() {
            return Err(CliError::usage(
                "--keypoints",
                path.display(),
                format!(
                    "holds the key points of the truck `{}` (as {file} says), not of the truck \
                     of this sweep, `{given}` ({}); give the truck the run optimised with --truck",
                    theirs.name,
                    if theirs.name == given {
                        "same name, other values"
                    } else {
                        "another truck"
                    }
                ),
            ));
        }
        return Ok(());
    }
    let own = Design::of_truck(truck);
    let r = haulride::paper::data::key_point(v, "R").and_then(|k| k.x);
    if let Some(r) = r {
        if r.values() != own.values() {
            return Err(CliError::usage(
                "--keypoints",
                path.display(),
                format!(
                    "holds the key points of another truck: its design R (the struts of the \
                     truck it optimised, P_g0f {} kPa, P_g0r {} kPa) is not the struts of the \
                     truck of this sweep, `{given}` (P_g0f {} kPa, P_g0r {} kPa); give the truck \
                     the run optimised with --truck",
                    r.values()[0],
                    r.values()[1],
                    own.values()[0],
                    own.values()[1]
                ),
            ));
        }
    }
    Ok(())
}

pub(crate) fn design_o(
    keypoints: &Option<PathBuf>,
    truck: &haulride::input::truck::TruckSpec,
) -> Result<(String, Design)> {
    let Some(path) = keypoints else {
        return Ok(("O".into(), paper_o()));
    };
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| Error::Parse {
        file: path.display().to_string(),
        message: e.to_string(),
    })?;
    same_truck_as_keypoints(path, &v, truck)?;
    // Only the eight strut values are taken from here: a key point that
    // carries more would silently lose it.
    for block in ["seat", "control"] {
        if v.get("O").and_then(|o| o.get(block)).is_some() {
            return Err(Error::invalid(
                path.display().to_string(),
                format!("O.{block}"),
                "present",
                format!(
                    "key point O carries a `{block}` block that --keypoints does not apply: \
                     give its design file (O.json beside keypoints.json) with --designs or \
                     --design"
                ),
            )
            .into());
        }
    }
    let o = haulride::paper::data::key_point(&v, "O")
        .and_then(|k| k.x)
        .ok_or_else(|| {
            Error::invalid(
                path.display().to_string(),
                "O",
                "missing",
                "must hold key point O with its eight parameters",
            )
        })?;
    Ok(("O".into(), o))
}

/// A grid error in the words of the command line (`--loads` for the
/// library's `loads`).
fn sweep_flag(e: Error) -> CliError {
    let Error::InvalidValue {
        source_name,
        key,
        value,
        allowed,
    } = &e
    else {
        return e.into();
    };
    let flag = match key.as_str() {
        "levels" => "--classes/--iri/--gd0",
        "speeds_kmh" => "--speeds-kmh",
        "loads" => "--loads",
        "seeds" => "--seeds",
        "designs" => "--designs",
        _ => return e.into(),
    };
    if source_name != "sweep" {
        return e.into();
    }
    CliError::usage(flag, value, allowed.clone())
}

pub fn run(a: Args) -> Result<()> {
    set_threads(a.threads)?;
    // The folder is claimed (locked, checked writable, never an input)
    // before anything is read or computed.
    let design_files: Vec<PathBuf> = a
        .designs
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty() && !matches!(*s, "R" | "r" | "O" | "o"))
        .map(PathBuf::from)
        .collect();
    let mut inputs = a.truck.inputs();
    inputs.extend(
        a.keypoints
            .iter()
            .map(|p| haulride_io::Input::new("--keypoints", p)),
    );
    inputs.extend(
        design_files
            .iter()
            .map(|p| haulride_io::Input::new("--designs", p)),
    );
    let lock = crate::common::claim_output(
        &a.out,
        crate::common::OutputMode {
            resume: false,
            force: a.force,
            resumable: false,
        },
        &inputs,
    )?;
    let truck = a.truck.read()?;
    let levels: Vec<RoadLevel> = match (&a.iri, &a.gd0) {
        (Some(t), _) => list("--iri", t, |s| Ok(RoadLevel::Iri(number("--iri")(s)?)))?,
        (None, Some(t)) => list("--gd0", t, |s| Ok(RoadLevel::Gd0(number("--gd0")(s)?)))?,
        (None, None) => list("--classes", &a.classes, |s| {
            s.parse::<Iso8608Class>()
                .map(RoadLevel::Class)
                .map_err(|e| CliError::usage("--classes", s, e.to_string()))
        })?,
    };
    let speeds = list("--speeds-kmh", &a.speeds_kmh, number("--speeds-kmh"))?;
    let loads: Vec<LoadCase> = list("--loads", &a.loads, |s| {
        crate::options::load_case(s).map_err(|e| CliError::usage("--loads", s, e))
    })?;
    let seeds = list("--seeds", &a.seeds, |s| {
        s.parse::<u64>()
            .map_err(|_| CliError::usage("--seeds", s, "must be whole numbers"))
    })?;
    let design = |name: &str, truck: haulride::input::truck::TruckSpec| {
        if a.band_stops {
            SweepDesign::at_band_stops(name, truck)
        } else {
            SweepDesign::new(name, truck)
        }
    };
    // The key points are named first, so that a design file called `O.json`
    // beside a study's O gets a name of its own; the order stays the given one.
    let given = list("--designs", &a.designs, |s| Ok(s.to_string()))?;
    let mut slots: Vec<Option<SweepDesign>> = Vec::with_capacity(given.len());
    for s in &given {
        slots.push(match s.as_str() {
            "R" | "r" => Some(design("R", truck.clone())),
            "O" | "o" => {
                let (name, x) = design_o(&a.keypoints, &truck)?;
                Some(design(&name, x.apply(&truck, "design O")?))
            }
            _ => None,
        });
    }
    let same_file = |a: &str, b: &str| {
        let (a, b) = (std::fs::canonicalize(a), std::fs::canonicalize(b));
        matches!((a, b), (Ok(a), Ok(b)) if a == b)
    };
    for (i, s) in given.iter().enumerate() {
        if slots[i].is_none() {
            let p = PathBuf::from(s);
            // The same file again keeps its name, so the grid's check
            // refuses it as given twice.
            let again = (0..i).find(|&j| same_file(&given[j], s));
            let name = match again.and_then(|j| slots[j].as_ref()) {
                Some(d) => d.name.clone(),
                None => {
                    let taken: Vec<String> =
                        slots.iter().flatten().map(|d| d.name.clone()).collect();
                    crate::common::design_file_name(&p, &taken)
                }
            };
            slots[i] = Some(design(&name, crate::common::with_design_file(&truck, &p)?));
        }
    }
    let designs: Vec<SweepDesign> = slots.into_iter().flatten().collect();
    let exposure_h = positive("--exposure-h", a.exposure_h, 24.0, "h (one day)")?;
    let mut spec = SweepSpec::default_grid(designs);
    spec.levels = levels;
    spec.speeds_kmh = speeds;
    spec.loads = loads;
    spec.seeds = seeds;
    spec.duration_s = a.duration_s;
    spec.exposure.daily_exposure_h = exposure_h;
    spec.validate().map_err(sweep_flag)?;

    let runs = (spec.cell_count() * spec.seeds.len()) as f64;
    crate::budget::check(
        &crate::budget::Estimate {
            what: "sweep",
            runs,
            simulated_s: runs * spec.duration_s,
            memory_bytes: 0.0,
        },
        "--seeds",
        &format!(
            "{} with {} cells of {} s",
            a.seeds,
            spec.cell_count(),
            spec.duration_s
        ),
        a.yes,
        a.quiet || a.json,
    )?;
    let bar = indicatif::ProgressBar::new(spec.cell_count() as u64);
    if a.quiet || a.json {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} cell {pos}/{len} (ETA {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let started = std::time::Instant::now();
    let cells = sweep(&spec, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();

    let report = SweepReport {
        haulride_version: env!("CARGO_PKG_VERSION").to_string(),
        truck: a.truck.label(),
        seeds: spec.seeds.clone(),
        duration_s: spec.duration_s,
        exposure_h,
        cells,
    };
    let cells = &report.cells;
    haulride_io::write_atomic(a.out.join("sweep.csv"), to_csv(cells).as_bytes())?;
    haulride_io::write_json(a.out.join("sweep.json"), &report)?;
    let svg = heat_map(cells).to_svg().map_err(Error::Plot)?;
    haulride_io::write_atomic(a.out.join("sweep.svg"), svg.as_bytes())?;
    drop(lock);
    if a.json {
        return print_json(&report);
    }
    outln!(
        "haulride sweep: {} cells x {} seeds x {} s in {wall:.1} s; wrote {}/sweep.csv, sweep.json, sweep.svg",
        cells.len(),
        spec.seeds.len(),
        spec.duration_s,
        a.out.display()
    );
    out!("{}", hours_table(cells));
    Ok(())
}
