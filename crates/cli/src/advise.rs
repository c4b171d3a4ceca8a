//! `haulride advise`: the roughest road and the highest speed that keep a
//! shift below the ISO 2631-1 caution zone (library:
//! `haulride::exposure::advise`).

use crate::common::{positive, print_json, set_threads, TruckArgs};
use crate::error::{CliError, Result};
use crate::sweep::{design_o, list, number};
use haulride::exposure::advise::{advise, road_table, speed_table, AdviseSpec};
use haulride::exposure::SweepDesign;
use haulride::input::truck::TruckSpec;
use haulride::road::Iso8608Class;
use std::path::PathBuf;

/// Options of `advise`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The truck (its struts are design R) and, with --design, a further
    /// design named after its file.
    #[command(flatten)]
    truck: TruckArgs,
    /// keypoints.json of a study or an optimisation: adds its design O.
    #[arg(long, value_name = "FILE")]
    keypoints: Option<PathBuf>,
    /// Bump stops at the top of the truck's stroke band, as the
    /// optimisation and the study run designs (default: the truck file's
    /// maximum strokes, as `simulate`).
    #[arg(long)]
    band_stops: bool,
    /// Load cases, comma-separated: empty, loaded or a payload in tonnes.
    #[arg(long, value_name = "LOAD,..", default_value = "empty,loaded")]
    loads: String,
    /// Speeds of the road limit (km/h), comma-separated.
    #[arg(
        long,
        visible_alias = "speeds",
        value_name = "KMH,..",
        default_value = "10,20,30,40"
    )]
    speeds_kmh: String,
    /// Shifts (daily hours), comma-separated.
    #[arg(long, value_name = "H,..", default_value = "8,12")]
    shift_hours: String,
    /// Road classes of the speed limit (ISO 8608, at their geometric
    /// means), comma-separated; `none` for no speed limits.
    #[arg(long, value_name = "A,B,..", default_value = "A,B,C,D,E")]
    classes: String,
    /// Road seeds of every cell, comma-separated.
    #[arg(long, value_name = "N,..", default_value = "1,2,3")]
    seeds: String,
    /// Simulated time per seed (s).
    #[arg(
        long,
        visible_alias = "duration",
        value_name = "S",
        default_value_t = 60.0
    )]
    duration_s: f64,
    /// Relative tolerance of the hours at a limit (0.005: within 0.5 % of
    /// the shift).
    #[arg(long, default_value_t = haulride::exposure::advise::DEFAULT_TOLERANCE)]
    tolerance: f64,
    /// Write the results as JSON to this file.
    #[arg(long, value_name = "FILE.json")]
    out: Option<PathBuf>,
    /// Replace --out if it exists.
    #[arg(long)]
    force: bool,
    /// Start even when the estimated work passes the documented limit.
    #[arg(long)]
    yes: bool,
    /// Worker threads (default: all cores); results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Print the JSON on stdout instead of the tables.
    #[arg(long)]
    json: bool,
}

fn designs(a: &Args, truck: &TruckSpec) -> Result<Vec<SweepDesign>> {
    let design = |name: &str, truck: TruckSpec| {
        if a.band_stops {
            SweepDesign::at_band_stops(name, truck)
        } else {
            SweepDesign::new(name, truck)
        }
    };
    let mut out = vec![design("R", truck.clone())];
    if a.keypoints.is_some() {
        let (name, x) = design_o(&a.keypoints, truck)?;
        out.push(design(&name, x.apply(truck, "design O")?));
    }
    if let Some(p) = &a.truck.design {
        let taken: Vec<String> = out.iter().map(|d| d.name.clone()).collect();
        let name = crate::common::design_file_name(p, &taken);
        out.push(design(&name, a.truck.read()?));
    }
    Ok(out)
}

pub fn run(a: Args) -> Result<()> {
    set_threads(a.threads)?;
    let mut inputs = a.truck.inputs();
    inputs.extend(
        a.keypoints
            .iter()
            .map(|p| haulride_io::Input::new("--keypoints", p)),
    );
    let lock = a
        .out
        .as_ref()
        .map(|p| {
            crate::common::claim_output_file(
                p,
                crate::common::OutputMode {
                    resume: false,
                    force: a.force,
                    resumable: false,
                },
                &inputs,
            )
        })
        .transpose()?;
    let truck = a.truck.file.read()?;
    let mut spec = AdviseSpec::new(designs(&a, &truck)?);
    spec.loads = list("--loads", &a.loads, |s| {
        crate::options::load_case(s).map_err(|e| CliError::usage("--loads", s, e))
    })?;
    spec.speeds_kmh = list("--speeds-kmh", &a.speeds_kmh, number("--speeds-kmh"))?
        .into_iter()
        .map(|v| positive("--speeds-kmh", v, 144.0, "km/h"))
        .collect::<Result<_>>()?;
    spec.shifts_h = list("--shift-hours", &a.shift_hours, number("--shift-hours"))?
        .into_iter()
        .map(|v| positive("--shift-hours", v, 24.0, "h (one day)"))
        .collect::<Result<_>>()?;
    spec.classes = if a.classes.trim() == "none" {
        vec![]
    } else {
        list("--classes", &a.classes, |s| {
            s.parse::<Iso8608Class>()
                .map_err(|e| CliError::usage("--classes", s, e.to_string()))
        })?
    };
    spec.seeds = list("--seeds", &a.seeds, |s| {
        s.parse::<u64>()
            .map_err(|_| CliError::usage("--seeds", s, "must be whole numbers"))
    })?;
    if !(a.duration_s.is_finite() && (10.0..=1e4).contains(&a.duration_s)) {
        return Err(CliError::usage(
            "--duration-s",
            a.duration_s,
            "must be from 10 s (for the weighting filters) to 10000 s",
        ));
    }
    spec.duration_s = a.duration_s;
    if !(a.tolerance.is_finite() && (1e-4..=0.1).contains(&a.tolerance)) {
        return Err(CliError::usage(
            "--tolerance",
            a.tolerance,
            "must be from 0.0001 to 0.1 (a relative tolerance of the hours)",
        ));
    }
    spec.tolerance = a.tolerance;
    spec.validate()?;

    let runs = spec.estimated_runs() as f64;
    let quiet = a.quiet || a.json;
    crate::budget::check(
        &crate::budget::Estimate::runs("advise", runs, spec.duration_s),
        "--seeds",
        &format!(
            "{} with {} searches' jobs of {} s runs",
            a.seeds,
            spec.job_count(),
            spec.duration_s
        ),
        a.yes,
        quiet,
    )?;
    crate::common::install_interrupt_handler("search");
    let bar = crate::progress::counter(spec.job_count() as u64, "searches", quiet);
    let started = std::time::Instant::now();
    let report = advise(&spec, &a.truck.label(), &|| bar.inc(1))?;
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    if let Some(p) = &a.out {
        haulride_io::write_json(p, &report)?;
    }
    drop(lock);
    if a.json {
        return print_json(&report);
    }
    outln!(
        "haulride advise: {} cells x {} seeds of {} s ({} truck runs) in {wall:.1} s; \
         limit: hours to the ISO 2631-1 caution zone's lower bound ({} m/s^2 at {} h) equal \
         the shift, within {} %",
        report.cells,
        report.seeds.len(),
        report.duration_s,
        report.runs,
        report.hgcz_lower_mps2,
        report.reference_exposure_h,
        report.tolerance * 100.0
    );
    if !report.road_limits.is_empty() {
        outln!("\nroughest road that keeps the shift below the caution zone:");
        out!("{}", road_table(&report));
    }
    if !report.speed_limits.is_empty() {
        outln!(
            "\nhighest speed that keeps the shift below the caution zone (searched {}-{} km/h):",
            report.speed_range_kmh[0],
            report.speed_range_kmh[1]
        );
        out!("{}", speed_table(&report));
    }
    if let Some(p) = &a.out {
        outln!("wrote {}", p.display());
    }
    Ok(())
}
