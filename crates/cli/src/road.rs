//! `haulride road`: generate an ISO 8608 profile or analyse one.

use crate::common::{positive, print_json, RoadArgs};
use crate::error::{CliError, Result};
use haulride::road::source::RoadSource;
use haulride::road::{gd0_for_iri, write_csv, Iri, ProfileImport, IRI_PER_SQRT_GD0};
use serde::Serialize;
use std::path::PathBuf;

/// Options of `road`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    road: RoadArgs,
    /// Length of a generated profile (m).
    #[arg(long, default_value_t = 1000.0)]
    length_m: f64,
    /// Where to write the generated profile (CSV distance_m,left_m,right_m).
    #[arg(long, value_name = "CSV", default_value = "road.csv")]
    out: PathBuf,
    /// The truck, whose front track width sets the left/right coherence.
    #[command(flatten)]
    truck: crate::common::TruckFileArgs,
    /// Ask for a generated road by its International Roughness Index (m/km):
    /// G_d(n0) = (IRI / 539)^2, the mean relation of generated roads
    /// (docs/wbv.md, "Roads by IRI").
    #[arg(long, value_name = "M_PER_KM", conflicts_with_all = ["road_class", "gd0", "road_file"])]
    iri: Option<f64>,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Report {
    source: String,
    file: String,
    length_m: f64,
    dx_m: f64,
    requested_gd0_m3: Option<f64>,
    /// The IRI asked for with --iri (m/km).
    #[serde(skip_serializing_if = "Option::is_none")]
    requested_iri_m_per_km: Option<f64>,
    fitted: haulride::road::source::Roughness,
    /// What the import of a measured profile did (stationing, removed
    /// offset and grade, fade-in, the IRI's samples); absent for a
    /// generated road.
    #[serde(skip_serializing_if = "Option::is_none")]
    road_import: Option<ProfileImport>,
    /// Warnings about the file's numbers and the fit (empty when none).
    warnings: Vec<String>,
    /// IRI of the left and right track (golden quarter-car, ASTM E1926).
    #[serde(flatten)]
    iri: Iri,
}

pub fn run(a: Args) -> Result<()> {
    let truck = a.truck.read()?;
    let source = match a.iri {
        Some(v) => RoadSource::Generated {
            gd0_m3: gd0_for_iri(v)?,
            seed: a.road.seed,
        },
        None => a.road.source()?,
    };
    let length = positive("--length-m", a.length_m, 400_000.0, "m")?;
    let road = source.load(&truck, length)?;
    let profile = &road.profile;
    let mut warnings = road.warnings.clone();
    let (file, requested) = match &source {
        RoadSource::File(p) => (p.display().to_string(), None),
        RoadSource::Generated { gd0_m3, .. } => {
            if a.out.as_os_str().is_empty() {
                return Err(CliError::usage("--out", "\"\"", "must name a file"));
            }
            // Atomic, through the same writer as every other output.
            write_csv(profile, &a.out)?;
            (a.out.display().to_string(), Some(*gd0_m3))
        }
    };
    let fitted = road.roughness()?;
    warnings.extend(
        fitted
            .warnings
            .iter()
            .map(|w| format!("not ISO 8608-like: {w}")),
    );
    for w in &warnings {
        errln!("warning: {w}");
    }
    let iri = road.iri()?;
    let report = Report {
        source: source.describe(),
        file,
        length_m: profile.length(),
        dx_m: profile.dx(),
        requested_gd0_m3: requested,
        requested_iri_m_per_km: a.iri,
        fitted,
        road_import: road.import.clone(),
        warnings,
        iri,
    };
    if a.json {
        return print_json(&report);
    }
    outln!("haulride road: {}", report.source);
    match requested {
        Some(_) => outln!(
            "  wrote {} ({:.1} m, dx = {} m)",
            report.file,
            report.length_m,
            report.dx_m
        ),
        None => outln!(
            "  read {} ({:.1} m, resampled to dx = {} m)",
            report.file,
            report.length_m,
            report.dx_m
        ),
    }
    if let Some(imp) = &report.road_import {
        for line in imp.describe() {
            outln!("  {line}");
        }
        outln!("  {}", imp.iri_method());
    }
    let f = &report.fitted;
    let class = if f.iso8608_like {
        format!(
            "ISO 8608 {}",
            haulride::road::Iso8608Class::level_label(f.gd0_m3)
        )
    } else {
        "not ISO 8608-like, so no class (see the warnings)".to_string()
    };
    outln!(
        "  fitted G_d(n0) = {} m^3 (left {}, right {}), {class}",
        haulride::road::Iso8608Class::level_text(f.gd0_m3),
        haulride::road::Iso8608Class::level_text(f.left_gd0_m3),
        haulride::road::Iso8608Class::level_text(f.right_gd0_m3),
    );
    outln!(
        "  IRI (golden quarter-car, ASTM E1926) {:.2} m/km left, {:.2} m/km right",
        iri.iri_left_m_per_km,
        iri.iri_right_m_per_km
    );
    if let Some(v) = a.iri {
        outln!(
            "  asked for IRI {v} m/km: G_d(n0) = ({v} / {IRI_PER_SQRT_GD0})^2 = {:.1}e-6 m^3",
            gd0_for_iri(v)? * 1e6
        );
    }
    outln!(
        "  free-fit waviness w = {:.2} (left), {:.2} (right); ISO 8608 uses w = 2",
        f.waviness[0],
        f.waviness[1]
    );
    Ok(())
}
