//! The report's section "What keeps a shift within the limit": the road
//! limits (`G_d(n0)`, IRI, ISO 8608 class) of R and O per load, speed and
//! position for each shift, their figure against speed, the speed limits
//! per road class, and the SEAT values of the exposure map's cells. Every
//! number is read from `exposure/advise.json` and `exposure/sweep.json`.

use super::data::StudyData;
use super::tables::report_err;
use crate::error::Result;
use crate::exposure::advise::{AdviseReport, Bracket, Position};
use haulride_plot::{Figure, LegendPosition, LineChart, Scale, Section, Series, Table, PALETTE};

/// File stem of the road-limit figure.
pub const ADVISE_STEM: &str = "advise_limits";

fn colour(design: &str) -> (u8, u8, u8) {
    if design == "R" {
        PALETTE[1]
    } else {
        PALETTE[0]
    }
}

fn unique<'a>(items: impl Iterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = vec![];
    for i in items {
        if !out.contains(&i) {
            out.push(i);
        }
    }
    out
}

/// The road limits against speed: one panel per load and shift, one line
/// per design and position (the seat pan dashed); limits outside the
/// searched range are left out.
pub fn figure(data: &StudyData) -> Result<Option<(String, String)>> {
    let Some(a) = &data.advise else {
        return Ok(None);
    };
    if a.road_limits.is_empty() {
        return Ok(None);
    }
    let loads = unique(a.road_limits.iter().map(|l| l.load.as_str()));
    let designs = unique(a.road_limits.iter().map(|l| l.design.as_str()));
    let mut fig = Figure::new(
        "Roughest road that keeps a shift below the ISO 2631-1 caution zone",
        a.shifts_h.len().max(1),
    )
    .panel_size(600, 380);
    for load in &loads {
        for &shift in &a.shifts_h {
            let mut chart = LineChart::new(&format!("{load}, {shift} h shift"))
                .x_axis("Speed", "km/h")
                .y_axis("G_d(n0) limit", "m³")
                .scales(Scale::Linear, Scale::Log)
                .legend(LegendPosition::UpperRight);
            for d in &designs {
                for position in [Position::Floor, Position::Seat] {
                    let points: Vec<(f64, f64)> = a
                        .road_limits
                        .iter()
                        .filter(|l| {
                            l.load == *load
                                && l.design == *d
                                && l.position == position
                                && l.shift_h == shift
                                && l.status == Bracket::Found
                        })
                        .map(|l| (l.speed_kmh, l.g_d_n0_m3))
                        .collect();
                    if points.is_empty() {
                        continue;
                    }
                    let s = Series::from_points(&format!("{d} {}", position.name()), points)
                        .colour(colour(d));
                    chart = chart.series(if position == Position::Seat {
                        s.dashed()
                    } else {
                        s
                    });
                }
            }
            fig = fig.panel(chart);
        }
    }
    let caption = format!(
        "The roughest road (G_d(n0), log scale) on which a shift stays below the lower bound of \
         the ISO 2631-1 health guidance caution zone, against speed, for {} at the cab floor \
         (solid) and the seat pan (dashed): below a line the shift fits. Each point is a root \
         search on the road level over {} road seeds of {:.0} s (hours within {} % of the \
         shift); limits outside {:.0}e-6 to {:.0}e-6 m³ are left out.",
        designs.join(" and "),
        a.seeds.len(),
        a.duration_s,
        a.tolerance * 100.0,
        a.gd0_range_m3[0] * 1e6,
        a.gd0_range_m3[1] * 1e6
    );
    Ok(Some((fig.to_svg().map_err(report_err)?, caption)))
}

fn shift_text(h: f64) -> String {
    format!("{h} h")
}

/// The road-limit table: design, load, position, speed; per shift the
/// `G_d(n0)` limit, its IRI and class.
pub fn road_table(a: &AdviseReport) -> Result<Table> {
    let mut header = vec![
        "Design".to_string(),
        "Load".into(),
        "Position".into(),
        "Speed [km/h]".into(),
    ];
    for &t in &a.shifts_h {
        let s = shift_text(t);
        header.push(format!("{s}: G_d(n0) limit [10⁻⁶ m³]"));
        header.push(format!("{s}: IRI limit [m/km]"));
        header.push(format!("{s}: class"));
    }
    let mut table = Table::new(&header).caption(
        "Road limits: the roughest road (G_d(n0), IRI, ISO 8608 class) on which the shift stays \
         below the caution zone's lower bound; < and > mark a limit beyond the searched range, \
         none: no road of the range, any: every road of the range.",
    );
    for row in a.road_limits.chunks(a.shifts_h.len().max(1)) {
        let f = &row[0];
        let mut cells = vec![
            f.design.clone(),
            f.load.clone(),
            f.position.name().to_string(),
            f.speed_kmh.to_string(),
        ];
        for l in row {
            cells.extend([l.gd0_text(), l.iri_text(), l.class_text()]);
        }
        table.row(&cells).map_err(report_err)?;
    }
    Ok(table)
}

/// The speed-limit table: design, load, position, class; per shift the
/// highest speed.
pub fn speed_table(a: &AdviseReport) -> Result<Table> {
    let mut header = vec![
        "Design".to_string(),
        "Load".into(),
        "Position".into(),
        "Class".into(),
    ];
    header.extend(
        a.shifts_h
            .iter()
            .map(|&t| format!("{}: highest speed [km/h]", shift_text(t))),
    );
    let mut table = Table::new(&header).caption(&format!(
        "Speed limits: the highest speed (searched {}-{} km/h) at which the shift stays below \
         the caution zone's lower bound on a road at the class's geometric mean G_d(n0).",
        a.speed_range_kmh[0], a.speed_range_kmh[1]
    ));
    for row in a.speed_limits.chunks(a.shifts_h.len().max(1)) {
        let f = &row[0];
        let mut cells = vec![
            f.design.clone(),
            f.load.clone(),
            f.position.name().to_string(),
            f.class.letter().to_string(),
        ];
        cells.extend(row.iter().map(|l| l.speed_text()));
        table.row(&cells).map_err(report_err)?;
    }
    Ok(table)
}

/// The SEAT values of the exposure map's cells (pan over floor `Wk` a_w),
/// when they have a seat pan.
pub fn seat_table(data: &StudyData) -> Result<Option<Table>> {
    let Some(x) = &data.exposure else {
        return Ok(None);
    };
    if x.cells.iter().all(|c| c.seat_pan.is_none()) {
        return Ok(None);
    }
    let panels = crate::exposure::map::panels(&x.cells);
    let speeds = panels
        .first()
        .map(|p| p.speeds_kmh.clone())
        .unwrap_or_default();
    let mut header = vec!["Design".to_string(), "Load".into(), "Road".into()];
    header.extend(
        speeds
            .iter()
            .map(|&v| format!("SEAT at {}", crate::exposure::map::speed_label(v))),
    );
    let mut t = Table::new(&header).caption(
        "SEAT of the suspended seat: seat-pan over cab-floor Wk a_w of the vertical axis in the \
         exposure map's cells (below 1 the seat isolates, above 1 it amplifies).",
    );
    for p in &panels {
        for (road, row) in p.roads.iter().zip(&p.cells) {
            let mut r = vec![p.design.to_string(), p.load.to_string(), road.to_string()];
            r.extend(row.iter().map(|c| {
                c.seat_pan
                    .as_ref()
                    .map_or(String::new(), |s| format!("{:.3}", s.seat_value))
            }));
            t.row(&r).map_err(report_err)?;
        }
    }
    Ok(Some(t))
}

/// The `advise` options beyond its defaults that give `a`'s seeds and
/// classes.
fn cli_options(a: &AdviseReport) -> String {
    let mut out = String::new();
    if a.seeds != crate::exposure::DEFAULT_SEEDS {
        let seeds: Vec<String> = a.seeds.iter().map(|v| v.to_string()).collect();
        out.push_str(&format!(" --seeds {}", seeds.join(",")));
    }
    if a.duration_s != crate::exposure::DEFAULT_DURATION_S {
        out.push_str(&format!(" --duration-s {}", a.duration_s));
    }
    let classes = unique(a.speed_limits.iter().map(|l| l.class.letter()));
    if classes != ["A", "B", "C", "D", "E"] {
        out.push_str(&format!(" --classes {}", classes.join(",")));
    }
    out
}

/// Fills the section.
pub fn section(s: &mut Section, data: &StudyData, figure: Option<(&str, &str)>) -> Result<()> {
    let Some(a) = &data.advise else {
        let why = data.meta.advise_error.as_ref().map_or(
            "the study folder has no exposure/advise.json (a study made before this stage); run \
             the study again, or `haulride advise --keypoints optimize/keypoints.json \
             --band-stops` for the limits alone"
                .to_string(),
            |e| format!("they could not be found: {e}"),
        );
        s.paragraph(&format!("The road and speed limits were not run: {why}."));
        if let Some(t) = seat_table(data)? {
            s.table(t);
        }
        return Ok(());
    };
    s.paragraph(&format!(
        "How smooth must the road be, or how slow must the truck go, for a shift to stay below \
         the lower bound of the ISO 2631-1 health guidance caution zone ({} m/s² at {} h, \
         Annex B)? For each design, load and speed a root search on the road level finds the \
         G_d(n0) at which the hours to that bound equal the shift, within {} %; for each road \
         class (at its geometric mean) a root search on speed finds the highest speed. Every \
         point tried is an exposure-map cell: seeds {} of {:.0} s, the same road seeds at every \
         level and speed. {} cells ({} truck runs) were run. The same numbers come from \
         `haulride advise --keypoints optimize/keypoints.json --band-stops{}`.",
        a.hgcz_lower_mps2,
        a.reference_exposure_h,
        a.tolerance * 100.0,
        a.seeds
            .iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        a.duration_s,
        a.cells,
        a.runs,
        cli_options(a)
    ));
    s.table(road_table(a)?);
    if let Some((svg, caption)) = figure {
        s.figure(svg, caption).map_err(report_err)?;
    }
    if !a.speed_limits.is_empty() {
        s.table(speed_table(a)?);
    }
    if let Some(t) = seat_table(data)? {
        s.table(t);
    }
    Ok(())
}
