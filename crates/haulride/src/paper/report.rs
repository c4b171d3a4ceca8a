//! Assembling `report.html` (and the figure files) from a study's saved
//! results: metadata, Table 3 and Table 4 beside the paper's, the
//! whole-body vibration summary and the figures, each with a caption saying
//! what to look at. The same data always give the same bytes.

use super::data::{files, StudyData};
use super::figures;
use super::tables::{
    changes_table, class_text, gd0_text, pct, reference_note, report_err, seat_axes_table, table3,
    table4_ours, table4_paper, wbv_table,
};
use crate::error::Result;
use haulride_plot::{svg_to_png, HtmlReport, Section};
use std::path::{Path, PathBuf};

/// One figure of the report.
#[derive(Clone, Debug)]
pub struct StudyFigure {
    /// File stem under `figures/`.
    pub stem: &'static str,
    /// The SVG document.
    pub svg: String,
    /// One-line caption: what the figure shows and what to look at.
    pub caption: String,
}

/// The files a report build writes.
#[derive(Clone, Debug)]
pub struct ReportFiles {
    /// `report.html`.
    pub report: PathBuf,
    /// `figures/*.svg` (and `.png` when asked).
    pub figures: Vec<PathBuf>,
}

/// Stems of every figure file, in report order (the two Pareto figures
/// need a non-empty front; the others are always drawn).
pub const FIGURE_STEMS: [&str; 11] = [
    "road_profiles",
    "road_psd",
    "gas_pressure",
    "pareto_front",
    "pareto_parameters",
    "hypervolume",
    super::holdout_section::HOLDOUT_STEM,
    "r_vs_o",
    "strut_characteristics",
    EXPOSURE_STEM,
    super::advise_section::ADVISE_STEM,
];

/// Stem of the exposure map's heat map.
pub const EXPOSURE_STEM: &str = "exposure_map";

/// The shifts the exposure map's statements are about (h).
pub const SHIFTS_H: [f64; 2] = [8.0, 12.0];

/// Draws every figure of the report.
pub fn figures(data: &StudyData) -> Result<Vec<StudyFigure>> {
    let points = data.key_points();
    let road = &data.road;
    let mut out = vec![
        StudyFigure {
            stem: "road_profiles",
            svg: figures::road_profiles(&data.validation_series).map_err(report_err)?,
            caption: "Road height under the left and right tyres in the first 30 s of the \
                      validation runs (paper Fig. 2): the rear axle meets the front axle's \
                      profile one wheelbase later, and the left and right tracks are only \
                      partly correlated."
                .into(),
        },
        StudyFigure {
            stem: "road_psd",
            svg: figures::road_psd(road).map_err(report_err)?,
            caption: format!(
                "Displacement PSD of the generated tracks ({:.0} m, seed {}) on the ISO 8608 \
                 class bands: the estimates follow the dashed target G_d(n0) = {} with \
                 slope −2; the fit gives G_d(n0) = {} ({}).",
                road.length_m,
                road.seed,
                gd0_text(road.gd0_m3),
                gd0_text(road.fitted_gd0_m3),
                class_text(road.fitted_gd0_m3)
            ),
        },
        StudyFigure {
            stem: "gas_pressure",
            svg: figures::gas_pressures(&data.validation_series, &data.validation)
                .map_err(report_err)?,
            caption: "Model gas pressure of the four struts over the validation runs (paper \
                      Fig. 3; no measured time history is available, so the dashed lines give \
                      the paper's measured RMS): compare each strut's level with its dashed \
                      line; the model is symmetric left/right, the measurements are not."
                .into(),
        },
        StudyFigure {
            stem: "hypervolume",
            svg: figures::hypervolume(&data.history).map_err(report_err)?,
            caption: "Hypervolume of the feasible front (objectives divided by twice R's, \
                      reference point (1, 1, 1)) and the feasible share of the population per \
                      generation: a curve that has flattened means the budget was enough."
                .into(),
        },
    ];
    // Without a feasible design there is no front to draw.
    if !data.pareto.is_empty() {
        out.splice(
            3..3,
            [
                StudyFigure {
                    stem: "pareto_front",
                    svg: figures::pareto_front(&data.pareto, &points).map_err(report_err)?,
                    caption: "The final Pareto front in its three pairwise projections (paper \
                              Fig. 4) with R the reference design (Table 2), E the ideal point, O the \
                              member nearest E and A, B, C the least cabin acceleration, roll and \
                              pitch: see how far R lies from the front and where O sits between A, B \
                              and C."
                        .into(),
                },
                StudyFigure {
                    stem: "pareto_parameters",
                    svg: figures::pareto_parameters(&data.pareto, &points, &data.meta.bounds)
                        .map_err(report_err)?,
                    caption: "Each grey line is one design of the front across the eight parameters \
                              (each axis spans the optimiser's bounds): the parameters where O departs \
                              from R, and those the front crowds against a bound, are what the \
                              optimisation changes."
                        .into(),
                },
            ],
        );
    }
    if let Some((svg, caption)) = super::holdout_section::figure(data)? {
        out.push(StudyFigure {
            stem: super::holdout_section::HOLDOUT_STEM,
            svg,
            caption,
        });
    }
    if !data.designs.designs.is_empty() {
        out.push(StudyFigure {
            stem: "r_vs_o",
            svg: figures::r_vs_o(&data.designs).map_err(report_err)?,
            caption: "R and O in the optimisation runs (paper Fig. 5; start, lane change at \
                      mid-run, brake): the start and brake drive pitch, the lane change drives \
                      roll; the legends give each run's RMS."
                .into(),
        });
    }
    if !data.struts.designs.is_empty() {
        out.push(StudyFigure {
            stem: "strut_characteristics",
            svg: figures::strut_characteristics(&data.struts).map_err(report_err)?,
            caption: "Gas force against stroke and oil force against stroke velocity of R and \
                      O: a flatter gas curve is a softer spring, and the steep rebound branch \
                      (check valves shut) is where the damping orifice acts alone."
                .into(),
        });
    }
    if let Some(x) = &data.exposure {
        out.push(StudyFigure {
            stem: EXPOSURE_STEM,
            svg: crate::exposure::heat_map(&x.cells)
                .to_svg()
                .map_err(report_err)?,
            caption: format!(
                "Daily hours before the seat vibration reaches the lower bound of the ISO \
                 2631-1 health guidance caution zone (Annex B, Eq. (B.1), dominant axis k·a_w), \
                 by road class and speed, one panel per design and load ({} road seeds of {:.0} \
                 s per cell, constant speed): green holds a long shift, red not even one hour.",
                x.seeds.len(),
                x.duration_s
            ),
        });
    }
    if let Some((svg, caption)) = super::advise_section::figure(data)? {
        out.push(StudyFigure {
            stem: super::advise_section::ADVISE_STEM,
            svg,
            caption,
        });
    }
    out.extend(control_figures(data)?);
    Ok(out)
}

/// The figures of the controlled comparison (a study with `--control`).
fn control_figures(data: &StudyData) -> Result<Vec<StudyFigure>> {
    use super::control_section as cs;
    let mut out = vec![];
    let Some(c) = &data.control else {
        return Ok(out);
    };
    if let Some(svg) = cs::front_figure(c)? {
        out.push(StudyFigure {
            stem: cs::FRONT_STEM,
            svg,
            caption: format!(
                "The active run's non-dominated feasible designs in cabin acceleration and mean                  pump power on the training roads (every design within the {} kW limit): how                  much cabin acceleration each further kW buys, and where O sits.",
                c.max_power_kw.map_or("-".into(), |p| format!("{p:.0}"))
            ),
        });
    }
    if let Some(svg) = cs::signals_figure(c)? {
        out.push(StudyFigure {
            stem: cs::SIGNALS_STEM,
            svg,
            caption: format!(
                "{:.0} s of the controlled O's signals from {:.0} s into a held-out run ({}):                  the stroke rate the controller measures, the valve area (semi-active) or pump                  flow (active) it sets, and the one against the other: a valve that opens with                  the stroke rate's sign changes is the skyhook law at work.",
                super::control_stages::TRACE_LENGTH_S,
                super::control_stages::TRACE_START_S,
                c.signals.first().map_or(String::new(), |s| s.run.clone())
            ),
        });
    }
    if let Some(svg) = cs::maps_figure(data)? {
        let x = data.control_sweep.as_ref();
        out.push(StudyFigure {
            stem: cs::MAPS_STEM,
            svg,
            caption: format!(
                "Exposure maps of passive, semi-active and active O side by side: daily hours                  before the ISO 2631-1 caution zone's lower bound by road class and speed, one                  panel per design and load ({} road seeds of {:.0} s per cell).",
                x.map_or(0, |x| x.seeds.len()),
                x.map_or(0.0, |x| x.duration_s)
            ),
        });
    }
    Ok(out)
}

fn add_figure(section: &mut Section, figs: &[StudyFigure], stem: &str) -> Result<()> {
    if let Some(f) = figs.iter().find(|f| f.stem == stem) {
        section.figure(&f.svg, &f.caption).map_err(report_err)?;
    }
    Ok(())
}

fn secs(v: f64) -> String {
    if v < 100.0 {
        format!("{v:.1} s")
    } else {
        format!("{v:.0} s ({:.1} min)", v / 60.0)
    }
}

fn sc_robust(data: &StudyData) -> Option<crate::tuning::ScenarioSpec> {
    data.meta.robust.clone()
}

fn scenario_text(data: &StudyData) -> String {
    let sc = &data.meta.scenario;
    let runs: Vec<String> = sc
        .cases
        .iter()
        .map(|c| {
            format!(
                "{} at {:.0} km/h for {:.0} s",
                c.load, c.speed_kmh, c.duration_s
            )
        })
        .collect();
    if let Some(r) = &sc_robust(data) {
        return format!(
            "robust: {}; objectives aggregated by {}; stroke band held on every scenario with a \
             {} mm margin; racing {}; dt = {} ms",
            r.set.describe(),
            r.aggregate.label(),
            r.stroke_margin_mm,
            if r.racing { "on" } else { "off" },
            r.set.dt_s * 1e3
        );
    }
    format!(
        "{}; manoeuvres: {}; road G_d(n0) = {} ({}), seed {}; dt = {} ms",
        runs.join(" and "),
        sc.manoeuvres.label(),
        gd0_text(sc.gd0_m3),
        class_text(sc.gd0_m3),
        sc.road_seed,
        sc.dt_s * 1e3
    )
}

/// The whole report as an HTML document.
pub fn report_html(data: &StudyData, figs: &[StudyFigure]) -> Result<String> {
    let m = &data.meta;
    let points = data.key_points();
    let mut r = HtmlReport::new(&format!("haulride study: {}", m.truck));
    r.meta("haulride version", &m.haulride_version)
        .meta("Truck", &format!("{}; {}", m.truck, m.truck_source))
        .meta("Optimisation scenario", &scenario_text(data))
        .meta(
            "Validation scenario",
            &format!(
                "empty at 30 km/h and loaded at 20 km/h, {:.0} s each at constant speed, same road",
                data.validation.duration_s
            ),
        )
        .meta(
            "Optimiser",
            &format!(
                "{}, population {} × {} generations = {} designs, seed {} ({} budget{})",
                algorithm_label(&data.run.algorithm),
                m.pop,
                m.gens,
                data.run.evaluations,
                m.optimiser_seed,
                m.budget,
                if m.budget == "quick" {
                    "; the paper's is 400 × 30"
                } else {
                    ", as the paper"
                }
            ),
        )
        .meta(
            "Wall time",
            &format!(
                "{} in all on {} threads: validation {}, optimisation {}, R and O runs {}, \
                 exposure map {}, road and speed limits {}",
                secs(m.wall.total_s),
                m.threads,
                secs(m.wall.validation_s),
                secs(m.wall.optimisation_s),
                secs(m.wall.designs_s),
                secs(m.wall.exposure_s),
                secs(m.wall.advise_s)
            ),
        );

    let s = r.section("Summary");
    let mut items = vec![];
    if let (Some(rp), Some(op)) = (
        points.iter().find(|p| p.name == "R"),
        points.iter().find(|p| p.name == "O"),
    ) {
        items.push(format!(
            "Point O against R: cabin acceleration {} %, chassis roll {} %, chassis pitch {} % \
             (the paper: −4 %, −19 %, −29 %).",
            pct(op.objectives[0], rp.objectives[0]),
            pct(op.objectives[1], rp.objectives[1]),
            pct(op.objectives[2], rp.objectives[2]),
        ));
        items.push(format!(
            "R: {:.3} m/s², {:.3} deg, {:.3} deg (the paper: 1.97 m/s², 0.75 deg, 0.90 deg); \
             O: {:.3} m/s², {:.3} deg, {:.3} deg.",
            rp.objectives[0],
            rp.objectives[1],
            rp.objectives[2],
            op.objectives[0],
            op.objectives[1],
            op.objectives[2]
        ));
    } else {
        items.push(
            "No feasible design was found: there is no front, no point O and no Table 4; \
             see optimize/evaluations.csv for the violations."
                .to_string(),
        );
    }
    for w in &data.wbv {
        let axes = w.seat_axes.as_ref().map_or(String::new(), |a| {
            format!(
                "; three axes: a_v = {:.2} m/s², dominant axis {}",
                a.a_v_mps2, a.dominant_axis
            )
        });
        items.push(format!(
            "Point {} {}: a_w = {:.2} m/s² (Wk, at the seat), {} for {} h a day{axes}.",
            w.point, w.load, w.a_w_mps2, w.zone, w.exposure_h
        ));
    }
    s.list(&items);

    let s = r.section("Road (paper Figure 2)");
    s.paragraph(&format!(
        "One realisation of G_d(n0) = {} serves the validation and every design of the \
         optimisation.",
        gd0_text(data.road.gd0_m3)
    ));
    add_figure(s, figs, "road_profiles")?;
    add_figure(s, figs, "road_psd")?;

    let s = r.section("Validation (paper Table 3, Figure 3)");
    s.table(table3(data)?);
    add_figure(s, figs, "gas_pressure")?;

    let s = r.section("Optimisation (paper Figure 4, Table 4)");
    s.paragraph(&format!(
        "{} over the eight strut parameters, minimising {}, chassis roll and chassis pitch \
         combined over both runs, with every strut's stroke kept in the band; {} designs \
         evaluated, {} in the final front.",
        algorithm_label(&data.run.algorithm),
        cabin_objective_text(data),
        data.run.evaluations,
        data.pareto.len()
    ));
    add_figure(s, figs, "pareto_front")?;
    if points.is_empty() {
        s.paragraph("No feasible design was found, so there are no key points.");
    } else {
        if let Some(note) = reference_note(&points, m.stroke_band_mm) {
            s.paragraph(&note);
        }
        s.table(table4_ours(&points, data.pareto.len())?);
        if let Some(t) = changes_table(&points)? {
            s.table(t);
        }
    }
    s.table(table4_paper()?);
    add_figure(s, figs, "pareto_parameters")?;
    add_figure(s, figs, "hypervolume")?;
    super::explorer::add_section(&mut r, data)?;

    let s = r.section("Does the answer hold on other roads?");
    let holdout = figs
        .iter()
        .find(|f| f.stem == super::holdout_section::HOLDOUT_STEM)
        .map(|f| (f.svg.as_str(), f.caption.as_str()));
    super::holdout_section::section(s, data, holdout).map_err(report_err)?;

    let s = r.section("R against O (paper Figure 5)");
    add_figure(s, figs, "r_vs_o")?;
    add_figure(s, figs, "strut_characteristics")?;

    let s = r.section("Whole-body vibration (ISO 2631-1)");
    s.paragraph(
        "The paper judges comfort by the unweighted RMS of the cabin's vertical acceleration \
         at its centre of gravity; ISO 2631-1 takes the acceleration at the seat (where cabin \
         roll and pitch add to heave) and weights it with Wk before the RMS, which discounts \
         content outside roughly 4-12.5 Hz, where Wk is close to one.",
    );
    s.table(wbv_table(data)?);
    if let Some(t) = seat_axes_table(data)? {
        s.paragraph(
            "The seat also moves fore-aft and sideways: cabin pitch and roll swing a seat above \
             the cabin's centre of gravity and tilt it against gravity, and the start, lane \
             change and brake add their own accelerations. ISO 2631-1 weights those axes with \
             Wd and multiplies them by 1.4 for health.",
        );
        s.table(t);
    }

    if let Some(x) = &data.exposure {
        let s = r.section("Exposure map");
        exposure_section(s, x, figs)?;
    } else if let Some(e) = &m.exposure_error {
        r.section("Exposure map").paragraph(&format!(
            "The exposure map (classes C to F, 10 to 40 km/h, empty and loaded) could not be \
             made: {e}"
        ));
    }

    let s = r.section("What keeps a shift within the limit");
    let advise = figs
        .iter()
        .find(|f| f.stem == super::advise_section::ADVISE_STEM)
        .map(|f| (f.svg.as_str(), f.caption.as_str()));
    super::advise_section::section(s, data, advise)?;

    if m.control {
        let s = r.section("Controlled struts: what they buy");
        let control: Vec<(&str, &str, &str)> = figs
            .iter()
            .filter(|f| super::control_section::CONTROL_FIGURE_STEMS.contains(&f.stem))
            .map(|f| (f.stem, f.svg.as_str(), f.caption.as_str()))
            .collect();
        super::control_section::section(s, data, &control)?;
    }

    let s = r.section("Files");
    s.paragraph("Everything above is rebuilt from these files by `haulride report --from DIR`:");
    s.list(&[
        format!("{}: run metadata and wall times", files::META),
        format!("{}: Table 3", files::VALIDATION),
        format!(
            "{}, {}: validation histories and road spectrum",
            files::VALIDATION_SERIES,
            files::ROAD_PSD
        ),
        format!(
            "{}/: the optimiser's outputs (pareto.csv, evaluations.csv, history.csv, \
             keypoints.json, keypoints.md, run.json, checkpoint.json)",
            files::OPTIMIZE_DIR
        ),
        format!(
            "{}, {}, {}: R and O histories, strut characteristics, whole-body vibration",
            files::DESIGN_SERIES,
            files::STRUTS,
            files::WBV
        ),
        format!(
            "{}/{}, {}: the exposure map's cells (the outputs of `haulride sweep`)",
            files::EXPOSURE_DIR,
            files::SWEEP_JSON,
            files::SWEEP_CSV
        ),
        format!(
            "{}/{}: the road and speed limits (the output of `haulride advise --json`)",
            files::EXPOSURE_DIR,
            files::ADVISE_JSON
        ),
        format!("{}/: the figures as SVG", files::FIGURES_DIR),
    ]);
    if m.control {
        s.paragraph(&format!(
            "With --control also: {}/ and {}/ (the controlled optimisations, as {}/, with the              design files O.json, A.json, B.json, C.json), {}/{} (the comparison) and {}/{}              (the three O's exposure map).",
            files::SEMI_ACTIVE_DIR,
            files::ACTIVE_DIR,
            files::OPTIMIZE_DIR,
            files::CONTROL_DIR,
            files::COMPARISON_JSON,
            files::CONTROL_DIR,
            files::CONTROL_SWEEP_JSON
        ));
    }
    Ok(r.to_html())
}

/// The exposure map: what was run, the heat map, the hours table and which
/// road class and speed keep each of [`SHIFTS_H`] below the caution zone.
fn exposure_section(
    s: &mut Section,
    x: &crate::exposure::SweepReport,
    figs: &[StudyFigure],
) -> Result<()> {
    let designs = {
        let mut d: Vec<&str> = vec![];
        for c in &x.cells {
            if !d.contains(&c.design.as_str()) {
                d.push(&c.design);
            }
        }
        d.join(" and ")
    };
    s.paragraph(&format!(
        "How many hours a day can a driver spend on a road of each ISO 8608 class at each speed \
         before the seat vibration enters the ISO 2631-1 health guidance caution zone? Each cell \
         drives design {designs} at constant speed over {} road realisations (seeds {}) of {:.0} \
         s, records the seat's three axes (Wd, Wd, Wk; k = 1.4, 1.4, 1) and carries the \
         dominant axis's k·a_w to the daily exposure at which it meets the zone's lower bound \
         (0.47 m/s² at 8 h, Eq. (B.1)): T = 8 h × (0.47 / k·a_w)². The same numbers come from \
         `haulride sweep --keypoints optimize/keypoints.json`.",
        x.seeds.len(),
        x.seeds
            .iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        x.duration_s
    ));
    add_figure(s, figs, EXPOSURE_STEM)?;
    s.table(exposure_table(&x.cells)?);
    let mut items = vec![];
    for shift in SHIFTS_H {
        for f in crate::exposure::shift_fits(&x.cells, shift) {
            items.push(f.sentence());
        }
    }
    s.paragraph(
        "Which combinations keep a shift below the caution zone (hours to its lower bound at \
         least the shift's length):",
    );
    s.list(&items);
    Ok(())
}

/// Hours to the caution zone's lower bound as the report prints them.
pub fn hours_text(h: f64) -> String {
    if h.is_infinite() {
        "never".to_string()
    } else {
        format!("{h:.2}")
    }
}

/// The exposure map's table: one row per design, load and road level, one
/// column per speed.
fn exposure_table(cells: &[crate::exposure::Cell]) -> Result<haulride_plot::Table> {
    let panels = crate::exposure::map::panels(cells);
    let speeds = panels
        .first()
        .map(|p| p.speeds_kmh.clone())
        .unwrap_or_default();
    let mut header = vec!["Design".to_string(), "Load".into(), "Road".into()];
    header.extend(
        speeds
            .iter()
            .map(|&v| format!("{} [h]", crate::exposure::map::speed_label(v))),
    );
    let mut t = haulride_plot::Table::new(&header).caption(
        "Exposure map: daily hours before the ISO 2631-1 health guidance caution zone's lower \
         bound, by design, load, road class and speed.",
    );
    for p in &panels {
        for (road, row) in p.roads.iter().zip(&p.cells) {
            let mut r = vec![p.design.to_string(), p.load.to_string(), road.to_string()];
            r.extend(row.iter().map(|c| hours_text(c.hours_to_hgcz_lower)));
            t.row(&r).map_err(report_err)?;
        }
    }
    Ok(t)
}

/// Draws the figures into `dir/figures/` (SVG, and PNG when `png`) and
/// writes `dir/report.html`.
pub fn build_report(data: &StudyData, dir: &Path, png: bool) -> Result<ReportFiles> {
    let figs = figures(data)?;
    let fig_dir = dir.join(files::FIGURES_DIR);
    let mut written = vec![];
    for f in &figs {
        let path = fig_dir.join(format!("{}.svg", f.stem));
        haulride_io::write_atomic(&path, f.svg.as_bytes())?;
        written.push(path);
        if png {
            let path = fig_dir.join(format!("{}.png", f.stem));
            let bytes = svg_to_png(&f.svg).map_err(report_err)?;
            haulride_io::write_atomic(&path, &bytes)?;
            written.push(path);
        }
    }
    let html = report_html(data, &figs)?;
    let report = dir.join(files::REPORT);
    haulride_io::write_atomic(&report, html.as_bytes())?;
    Ok(ReportFiles {
        report,
        figures: written,
    })
}

/// Objective 1 in words: the paper's RMS, or the ISO 2631-1 measure the
/// study was asked for (then not comparable with the paper's Table 4 row).
fn cabin_objective_text(data: &StudyData) -> String {
    let c = data.meta.scenario.cabin_objective;
    match c {
        crate::tuning::CabinObjective::Unweighted => {
            "the RMS cabin vertical acceleration".to_string()
        }
        _ => format!(
            "{} as objective 1 (`--cabin-objective {}`; the paper's Table 4 row of the cabin \
             acceleration is then not directly comparable)",
            c.describe(),
            c.name()
        ),
    }
}

/// The display name of the algorithm recorded in `run.json` (`nsga2` is the
/// paper's NSGA-II).
fn algorithm_label(name: &str) -> String {
    match name {
        "nsga2" => "NSGA-II (the paper's optimiser)".to_string(),
        "nsga3" => "NSGA-III (Deb & Jain 2014, Das-Dennis reference directions)".to_string(),
        other => other.to_string(),
    }
}
