//! `haulride simulate`: one run, summary table or JSON, optional CSV/JSON files.

use crate::common::{positive, print_json, AxesJson, RoadArgs, TruckArgs, WbvArgs};
use crate::error::Result;
use haulride::comfort::TriaxialEvaluation;
use haulride::comfort::{assess_both, ComfortError, SeatRecord, SpinalAssessment};
use haulride::control::power::HydraulicPower;
use haulride::error::Error;
use haulride::exposure::{FloorAndPan, SeatAxes};
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::sim::scenario::{road_length_for, Prepared};
use haulride::sim::{CabinWbv, MeasurementPoint, Summary, Validity, MAX_DT, MIN_DT};
use serde::Serialize;
use std::path::PathBuf;

/// Options of `simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    truck: TruckArgs,
    /// Load case: empty, loaded (rated payload) or a payload in tonnes.
    #[arg(long, default_value = "empty", value_parser = crate::options::load_case)]
    load: LoadCase,
    /// Cruise speed (km/h).
    #[arg(long, default_value_t = 30.0)]
    speed_kmh: f64,
    /// Simulated time (s).
    #[arg(long, default_value_t = 100.0)]
    duration_s: f64,
    #[command(flatten)]
    road: RoadArgs,
    /// none, standard (start, lane change, brake) or a list: start,brake,lane-change.
    #[arg(long, default_value = "none", value_parser = crate::options::manoeuvres)]
    manoeuvres: Manoeuvres,
    /// Integration step (s).
    #[arg(long, default_value_t = 1e-3)]
    dt: f64,
    /// Directory for timeseries.csv and summary.json.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Sample rate of timeseries.csv (Hz); the integration step is unchanged.
    #[arg(long, default_value_t = 200.0)]
    output_hz: f64,
    #[command(flatten)]
    wbv: WbvArgs,
    #[command(flatten)]
    lifetime: crate::spine::LifetimeArgs,
    /// Cabin point of the whole-body vibration evaluation.
    #[arg(long, value_enum, default_value_t = Point::Seat)]
    point: Point,
    /// Print the summary as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Make a run that leaves the model's validity (large angles, tyres
    /// mostly airborne, struts on their stops) an error (exit code 1)
    /// instead of a warning.
    #[arg(long)]
    strict: bool,
}

/// `--point`: where in the cabin the vibration is evaluated.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum Point {
    /// The truck file's driver seat point.
    Seat,
    /// The cabin CG.
    Cg,
}

#[derive(Serialize)]
struct Report<'a> {
    haulride_version: &'static str,
    truck: String,
    load: String,
    speed_kmh: f64,
    manoeuvres: String,
    road: String,
    seed: u64,
    dt_s: f64,
    #[serde(flatten)]
    summary: &'a Summary,
    /// Whether the run stayed inside the model's validity.
    validity: &'a Validity,
    /// Warnings about the inputs (a road file's unit); empty when none.
    warnings: Vec<String>,
    /// What the import of a road file did (stationing, removed offset and
    /// grade, fade-in); absent for a generated road.
    #[serde(skip_serializing_if = "Option::is_none")]
    road_import: Option<&'a haulride::road::ProfileImport>,
    /// ISO 2631-1 evaluation; null when the run is too short for it.
    wbv: Option<&'a CabinWbv>,
    /// Why `wbv` is null.
    #[serde(skip_serializing_if = "Option::is_none")]
    wbv_not_evaluated: Option<String>,
    /// Three seat axes (fore-aft and lateral from cabin pitch, roll and the
    /// manoeuvres; vertical as `wbv` at the seat), ISO 2631-1 with Wd, Wd,
    /// Wk and k = 1.4, 1.4, 1; null when the run is too short.
    seat_axes: Option<SeatAxesReport>,
    /// Repeated shocks after ISO 2631-5 on the seat axes: the 2004
    /// edition on x, y, z and the 2018 edition on z, each with the
    /// `warnings` of its scope; null when the run is too short.
    spine: Option<SpinalAssessment>,
    /// The struts' controller and what it did (docs/control.md); absent
    /// for passive struts.
    #[serde(skip_serializing_if = "Option::is_none")]
    control: Option<ControlReport>,
    /// Where `spine` is evaluated: `seat pan` with a suspended seat (the
    /// truck file's `[seat]`), else `floor` (the seat point of the cab).
    spine_point: &'static str,
    /// The suspended seat: ISO 2631-1 at the floor under the seat and at
    /// the seat pan, the SEAT value, travel and end stops; null without a
    /// `[seat]` or when the run is too short.
    seat: Option<FloorAndPan>,
}

/// The `control` block: the controller, the hardware it ran on, the
/// accelerometer noise seed (the road seed) and its results.
#[derive(Serialize)]
struct ControlReport {
    kind: &'static str,
    controller: haulride::control::design::ControlDesign,
    hardware: haulride::control::hardware::ControlHardware,
    noise_seed: u64,
    /// Semi-active: mean effective valve area `Cd A_v` per strut (mm^2).
    #[serde(skip_serializing_if = "Option::is_none")]
    mean_valve_area_mm2: Option<[f64; 4]>,
    /// Active: the pump power (pressure x flow, pumping only).
    #[serde(skip_serializing_if = "Option::is_none")]
    hydraulic_power: Option<HydraulicPower>,
}

/// The `seat_axes` block.
#[derive(Serialize)]
struct SeatAxesReport {
    /// Seat height above the cabin CG (m), truck key cabin.seat_z_m.
    seat_z_m: f64,
    #[serde(flatten)]
    axes: AxesJson,
    hours_to_enter_zone: Option<f64>,
    hours_to_leave_zone: Option<f64>,
}

fn seat_axes_report(e: &TriaxialEvaluation, seat_z_m: f64) -> SeatAxesReport {
    let h = e.health();
    SeatAxesReport {
        seat_z_m,
        axes: AxesJson::of(e),
        hours_to_enter_zone: h.hours_to_enter_zone,
        hours_to_leave_zone: h.hours_to_leave_zone,
    }
}

pub fn run(a: Args) -> Result<()> {
    let truck = a.truck.read()?;
    let load = a.load;
    load.check(&truck, "command line", "--load")?;
    let speed = positive("--speed-kmh", a.speed_kmh, 144.0, "km/h")? / 3.6;
    let duration = positive("--duration-s", a.duration_s, 1e5, "s")?;
    let dt = a.dt;
    if !(dt.is_finite() && (MIN_DT..=MAX_DT).contains(&dt)) {
        return Err(crate::error::CliError::usage(
            "--dt",
            dt,
            format!("must be from {MIN_DT} to {MAX_DT} s"),
        ));
    }
    let output_hz = positive(
        "--output-hz",
        a.output_hz,
        1.0 / dt,
        "Hz (the integration rate)",
    )?;
    // The simulated signal is vertical: axis factor k = 1 (ISO 2631-1, 7.2.3).
    let (weighting, exposure) = a.wbv.settings(1.0)?;
    let point = match a.point {
        Point::Seat => MeasurementPoint::Seat,
        Point::Cg => MeasurementPoint::Cg,
    };
    let manoeuvres = a.manoeuvres;
    let profile = DrivingProfile::new(speed, duration, manoeuvres)?;
    let source = a.road.source()?;
    let loaded = source.load(&truck, road_length_for(profile.total_distance()))?;
    let (road, road_warnings, road_import) = (loaded.profile, loaded.warnings, loaded.import);
    for w in &road_warnings {
        errln!("warning: {w}");
    }
    let prepared = Prepared::new(&truck, load)?;
    let started = std::time::Instant::now();
    let run = prepared.run_recorded_controlled(
        &road,
        &profile,
        dt,
        output_hz,
        &truck.control,
        a.road.seed,
    )?;
    let (stats, series) = (run.stats, run.series);
    let control = run.control.map(|c| ControlReport {
        kind: truck.control.controller.kind(),
        controller: truck.control.controller.clone(),
        hardware: truck.control.hardware(),
        noise_seed: a.road.seed,
        mean_valve_area_mm2: c.mean_valve_area_m2.map(|a| a.map(|x| x * 1e6)),
        hydraulic_power: HydraulicPower::of(&c, profile.total_distance()),
    });
    let wall = started.elapsed().as_secs_f64();
    let summary = Summary::new(&stats, &prepared.equilibrium);
    let validity = Validity::of(&summary);
    // A run too short for ISO 2631-1 (under 2 s) is still a valid run: its
    // report says why there is no evaluation instead of failing.
    let (wbv, wbv_not_evaluated) =
        match CabinWbv::evaluate(&series, &stats, point, weighting, &exposure) {
            Ok(w) => (Some(w), None),
            Err(Error::Comfort(e @ ComfortError::SignalTooShort { .. })) => {
                (None, Some(e.to_string()))
            }
            Err(e) => return Err(e.into()),
        };
    // Three seat axes; a run too short for ISO 2631-1 has none.
    let axes = SeatAxes::from_series(&series, truck.cabin.seat_z_m);
    let seat_axes = match axes.evaluate(&exposure) {
        Ok(e) => Some(e),
        Err(Error::Comfort(ComfortError::SignalTooShort { .. })) => None,
        Err(e) => return Err(e.into()),
    };
    // The suspended seat: floor and pan side by side.
    let seat = match FloorAndPan::evaluate(
        &series,
        stats.seat_ride.as_ref(),
        truck.cabin.seat_z_m,
        &exposure,
    ) {
        Ok(s) => s,
        Err(Error::Comfort(ComfortError::SignalTooShort { .. })) => None,
        Err(e) => return Err(e.into()),
    };
    // Repeated shocks after both editions of ISO 2631-5, on the three seat
    // axes at the full rate (at the pan of a suspended seat); a run too
    // short for them has none.
    let life = a.lifetime.lifetime()?;
    let pan = SeatAxes::at_pan(&series, truck.cabin.seat_z_m);
    let spine_point = if pan.is_some() { "seat pan" } else { "floor" };
    let spine_axes = pan.as_ref().unwrap_or(&axes);
    let record = SeatRecord::triaxial(
        &spine_axes.x,
        &spine_axes.y,
        &spine_axes.z,
        spine_axes.fs_hz,
    );
    let spine = match assess_both(&record, exposure.daily_exposure_h, &life) {
        Ok(d) => Some(d),
        Err(ComfortError::SignalTooShort { .. }) => None,
        Err(e) => return Err(crate::spine::evaluation_error(e)),
    };
    let report = Report {
        haulride_version: env!("CARGO_PKG_VERSION"),
        truck: truck.name.clone(),
        load: load.to_string(),
        // The user's value, not recomputed from m/s (30 km/h stays 30).
        speed_kmh: a.speed_kmh,
        manoeuvres: manoeuvres.label(),
        road: source.describe(),
        seed: a.road.seed,
        dt_s: dt,
        summary: &summary,
        validity: &validity,
        warnings: road_warnings,
        road_import: road_import.as_ref(),
        wbv: wbv.as_ref(),
        wbv_not_evaluated,
        seat_axes: seat_axes
            .as_ref()
            .map(|e| seat_axes_report(e, truck.cabin.seat_z_m)),
        spine,
        control,
        spine_point,
        seat,
    };
    if let Some(dir) = &a.out {
        haulride_io::write_atomic(dir.join("timeseries.csv"), series.to_csv().as_bytes())?;
        haulride_io::write_json(dir.join("summary.json"), &report)?;
    }
    if a.json {
        print_json::<_, crate::error::CliError>(&report)?;
    } else {
        outln!(
            "haulride simulate: {} ({}), {}, {:.1} km/h, {} s, manoeuvres {}",
            truck.name,
            a.truck.label(),
            load,
            a.speed_kmh,
            duration,
            manoeuvres.label()
        );
        outln!(
            "road: {}; dt = {} s ({:.2} s wall)",
            source.describe(),
            dt,
            wall
        );
        for line in road_import.iter().flat_map(|i| i.describe()) {
            outln!("  {line}");
        }
        outln!();
        out!("{}", summary.to_table());
        outln!();
        match (&wbv, &report.wbv_not_evaluated) {
            (Some(w), _) => out!("{}", w.to_table()),
            (None, Some(why)) => outln!("whole-body vibration not evaluated: {why}"),
            (None, None) => {}
        }
        if let Some(e) = &seat_axes {
            outln!();
            outln!(
                "three seat axes (seat {:+.2} m above the cabin CG; Wd, Wd, Wk; k = 1.4, 1.4, 1)",
                truck.cabin.seat_z_m
            );
            for (i, ax) in ["x fore-aft", "y lateral", "z vertical"].iter().enumerate() {
                outln!(
                    "  {ax:<11} a_w {:.4} m/s^2, VDV {:.4} m/s^1.75",
                    e.axes[i].a_w_mps2,
                    e.axes[i].vdv_mps175
                );
            }
            outln!(
                "  vector sum a_v {:.4} m/s^2, combined VDV {:.4} m/s^1.75, dominant axis {}",
                e.a_v_mps2,
                e.vdv_mps1_75,
                e.dominant_axis.describe()
            );
        }
        if let Some(c) = &report.control {
            outln!();
            outln!(
                "controlled struts: {} (accelerometer noise seed {})",
                c.kind,
                c.noise_seed
            );
            if let Some(a) = c.mean_valve_area_mm2 {
                outln!(
                    "  mean valve area Cd A_v  FL {:.2}  FR {:.2}  RL {:.2}  RR {:.2} mm^2",
                    a[0],
                    a[1],
                    a[2],
                    a[3]
                );
            }
            if let Some(p) = &c.hydraulic_power {
                out!("{}", p.to_table());
            }
        }
        if let Some(s) = &report.seat {
            outln!();
            out!("{}", s.to_table());
        }
        if let Some(d) = &report.spine {
            outln!();
            outln!(
                "repeated shocks at the {} (ISO 2631-5, both editions)",
                report.spine_point
            );
            out!("{}", d.to_table());
        }
        if !validity.valid {
            outln!();
            out!("{}", validity.to_text());
        }
        if let Some(dir) = &a.out {
            outln!();
            outln!("wrote {}/timeseries.csv and summary.json", dir.display());
        }
    }
    if !validity.valid {
        let text = validity.warnings.join("; ");
        if a.strict {
            return Err(crate::error::CliError::Failed(format!(
                "--strict: the run leaves the model's validity: {text}"
            )));
        }
        if a.json {
            errln!("warning: the run leaves the model's validity: {text}");
        }
    }
    Ok(())
}
