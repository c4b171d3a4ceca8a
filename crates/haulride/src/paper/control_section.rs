//! The report's section "Controlled struts: what they buy" of a study
//! with `--control`: the held-out table of passive, semi-active and active
//! O, the exposure answer (hours on class D at 20 km/h, the roughest road
//! for an 8 h and a 12 h shift), the active run's cabin-against-power
//! front, the controllers' signals against stroke velocity and the three
//! exposure maps side by side. Every number is read from
//! `control/comparison.json` and `control/sweep.json`
//! ([`super::control_stages`]).

use super::control_stages::{ControlComparison, ANSWER_CLASS, ANSWER_SPEED_KMH, TRACE_LENGTH_S};
use super::data::{to_f64, StudyData};
use super::report::hours_text;
use super::tables::{gd0_text, pct, report_err};
use crate::error::Result;
use crate::exposure::advise::Bracket;
use haulride_plot::{
    Figure, Highlight, LegendPosition, LineChart, PointCloud, ScatterChart, Section, Series, Table,
    PALETTE,
};

/// Stem of the active run's cabin-against-power front.
pub const FRONT_STEM: &str = "control_front";
/// Stem of the controllers' signals.
pub const SIGNALS_STEM: &str = "control_signals";
/// Stem of the three exposure maps side by side.
pub const MAPS_STEM: &str = "control_exposure_maps";
/// The section's figure stems, in report order.
pub const CONTROL_FIGURE_STEMS: [&str; 3] = [FRONT_STEM, SIGNALS_STEM, MAPS_STEM];

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// The held-out table: one row per design.
pub fn held_out_table(c: &ControlComparison) -> Result<Table> {
    let mut t = Table::new(&[
        "Design",
        "Cabin r.m.s. [m/s²]",
        "vs passive O",
        "Floor a_w [m/s²]",
        "Floor a_v [m/s²]",
        "Seat a_w [m/s²]",
        "Seat a_v [m/s²]",
        "Roll [deg]",
        "Pitch [deg]",
        "Strokes [mm]",
        "Roads in band",
        "Tyre lift-off [s/road]",
        "Mean power [kW]",
        "Peak power [kW]",
        "Energy [kWh/km]",
    ])
    .caption(&format!(
        "Passive, semi-active and active O on the {} held-out roads (seeds {}), both runs each \
         with the seat riding: r.m.s. over every run; strokes the smallest and largest of any \
         strut; power the truck's pumps.",
        c.holdout_seeds.to_vec().len(),
        c.holdout_seeds.text()
    ));
    let passive = c.designs.iter().find(|d| d.name == "passive O");
    for d in &c.designs {
        t.row(&[
            d.name.clone(),
            format!("{:.3}", d.cabin_rms_mps2),
            passive.map_or("-".into(), |p| {
                format!("{} %", pct(d.cabin_rms_mps2, p.cabin_rms_mps2))
            }),
            format!("{:.3}", d.floor_a_w_mps2),
            format!("{:.3}", d.floor_a_v_mps2),
            opt(d.seat_a_w_mps2, 3),
            opt(d.seat_a_v_mps2, 3),
            format!("{:.3}", d.roll_rms_deg),
            format!("{:.3}", d.pitch_rms_deg),
            format!("{:.1} to {:.1}", d.stroke_min_mm, d.stroke_max_mm),
            format!("{} of {}", d.roads_in_band, d.scenarios),
            format!("{:.3}", d.liftoff_s_per_road),
            format!("{:.2}", d.mean_power_kw),
            format!("{:.2}", d.peak_power_kw),
            format!("{:.4}", d.energy_kwh_per_km),
        ])
        .map_err(report_err)?;
    }
    Ok(t)
}

fn limit_text(l: Option<&super::control_stages::LimitCell>) -> String {
    match l {
        None => "-".into(),
        Some(l) => {
            let edge = match l.status {
                Bracket::Found => "",
                Bracket::Below => "below ",
                _ => "above ",
            };
            format!(
                "{edge}{} (IRI {:.1}, class {})",
                gd0_text(l.g_d_n0_m3),
                l.iri_m_per_km,
                l.class.letter()
            )
        }
    }
}

/// The exposure answer: one row per design, load and position.
pub fn exposure_table(c: &ControlComparison) -> Result<Table> {
    let mut t = Table::new(&[
        "Design",
        "Load",
        "Position",
        "Hours on class D at 20 km/h",
        "8 h shift: roughest road at 20 km/h",
        "12 h shift: roughest road at 20 km/h",
    ])
    .caption(&format!(
        "Hours before the ISO 2631-1 health guidance caution zone's lower bound on class {} at \
         {:.0} km/h, and the roughest road (G_d(n0), IRI, class) on which a shift stays below \
         it, with and without control (seeds {} of {:.0} s per point).",
        ANSWER_CLASS.letter(),
        ANSWER_SPEED_KMH,
        c.exposure
            .seeds
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        c.exposure.duration_s
    ));
    for r in &c.exposure.rows {
        let find = |h: f64| r.limits.iter().find(|l| l.shift_h == h);
        t.row(&[
            r.design.clone(),
            r.load.clone(),
            r.position.name().to_string(),
            hours_text(r.hours_class_d_20kmh),
            limit_text(find(8.0)),
            limit_text(find(12.0)),
        ])
        .map_err(report_err)?;
    }
    Ok(t)
}

/// The active run's cabin-against-mean-power front; `None` without
/// feasible active designs.
pub fn front_figure(c: &ControlComparison) -> Result<Option<String>> {
    if c.active_front.is_empty() {
        return Ok(None);
    }
    let xs: Vec<f64> = c.active_front.iter().map(|p| p.mean_power_kw).collect();
    let ys: Vec<f64> = c
        .active_front
        .iter()
        .map(|p| p.cabin_accel_rms_mps2)
        .collect();
    let mut chart = ScatterChart::new(&format!(
        "Active struts: {} non-dominated of {} feasible designs",
        c.active_front.len(),
        c.active_feasible
    ))
    .x_axis("Mean pump power of the truck", "kW")
    .y_axis("RMS cabin vertical acceleration (training roads)", "m/s²")
    .cloud(PointCloud::new("non-dominated feasible designs", &xs, &ys).map_err(report_err)?)
    .legend(LegendPosition::UpperRight);
    if let Some(o) = c.active_o {
        chart = chart.highlight(Highlight::new(
            "O",
            "active O",
            o.mean_power_kw,
            o.cabin_accel_rms_mps2,
        ));
    }
    Figure::new("Cabin acceleration against power", 1)
        .panel(chart)
        .to_svg()
        .map(Some)
        .map_err(report_err)
}

/// The controllers' signals: per controlled O, the stroke rate and the
/// valve area or pump flow against time, and the signal against the
/// stroke rate (front-left and rear-left strut).
pub fn signals_figure(c: &ControlComparison) -> Result<Option<String>> {
    if c.signals.is_empty() {
        return Ok(None);
    }
    let mut fig = Figure::new(
        &format!("{TRACE_LENGTH_S:.0} s of the controllers' signals"),
        3,
    )
    .panel_size(420, 300);
    for s in &c.signals {
        let t = to_f64(&s.time_s);
        let strut = ["front left", "rear left"];
        let mut rate = LineChart::new(&format!("{}: stroke rate", s.design))
            .x_axis("Time", "s")
            .y_axis("Stroke rate", "m/s")
            .legend(LegendPosition::Above);
        let mut signal =
            LineChart::new(&format!("{}: {}", s.design, s.signal_label.to_lowercase()))
                .x_axis("Time", "s")
                .y_axis(&s.signal_label, &s.signal_unit)
                .legend(LegendPosition::Above);
        let mut phase = ScatterChart::new(&format!("{}: against stroke rate", s.design))
            .x_axis("Stroke rate", "m/s")
            .y_axis(&s.signal_label, &s.signal_unit)
            .legend(LegendPosition::Above);
        for j in 0..2 {
            let v = to_f64(&s.stroke_rate_mps[j]);
            let y = to_f64(&s.signal[j]);
            rate = rate.series(
                Series::new(strut[j], &t, &v)
                    .map_err(report_err)?
                    .colour(PALETTE[j])
                    .width(1),
            );
            signal = signal.series(
                Series::new(strut[j], &t, &y)
                    .map_err(report_err)?
                    .colour(PALETTE[j])
                    .width(1),
            );
            phase = phase.cloud(
                PointCloud::new(strut[j], &v, &y)
                    .map_err(report_err)?
                    .colour(PALETTE[j]),
            );
        }
        fig = fig.panel(rate).panel(signal).panel(phase);
    }
    fig.to_svg().map(Some).map_err(report_err)
}

/// The exposure maps of the three O's side by side; `None` without
/// `control/sweep.json`.
pub fn maps_figure(data: &StudyData) -> Result<Option<String>> {
    let Some(x) = &data.control_sweep else {
        return Ok(None);
    };
    crate::exposure::heat_map(&x.cells)
        .to_svg()
        .map(Some)
        .map_err(report_err)
}

/// What the comparison finds, in sentences built from the numbers.
fn findings(c: &ControlComparison) -> Vec<String> {
    let mut out = vec![];
    let Some(p) = c.designs.iter().find(|d| d.name == "passive O") else {
        return out;
    };
    for d in c.designs.iter().filter(|d| d.name != "passive O") {
        out.push(format!(
            "{}: cabin r.m.s. {} % against passive O ({:.3} against {:.3} m/s²), roll {} %, \
             pitch {} %, stroke band held on {} of {} held-out scenarios, tyre lift-off {:.3} \
             against {:.3} s per road, mean power {:.2} kW (peak {:.2} kW), {:.4} kWh/km.",
            d.name,
            pct(d.cabin_rms_mps2, p.cabin_rms_mps2),
            d.cabin_rms_mps2,
            p.cabin_rms_mps2,
            pct(d.roll_rms_deg, p.roll_rms_deg),
            pct(d.pitch_rms_deg, p.pitch_rms_deg),
            d.roads_in_band,
            d.scenarios,
            d.liftoff_s_per_road,
            p.liftoff_s_per_road,
            d.mean_power_kw,
            d.peak_power_kw,
            d.energy_kwh_per_km
        ));
    }
    for r in &c.exposure.rows {
        let reached = r.hours_class_d_20kmh >= 8.0;
        out.push(format!(
            "{} {} at the {}: {} h on class D at 20 km/h, so an 8 h shift {} the caution zone.",
            r.design,
            r.load,
            r.position.name(),
            hours_text(r.hours_class_d_20kmh),
            if reached { "stays below" } else { "reaches" }
        ));
    }
    out
}

/// Fills the section: what was compared and how, the two tables, the
/// findings and the figures (`figs`: stem, SVG, caption).
pub fn section(s: &mut Section, data: &StudyData, figs: &[(&str, &str, &str)]) -> Result<()> {
    let Some(c) = &data.control else {
        let why = data
            .meta
            .comparison_error
            .clone()
            .unwrap_or_else(|| "control/comparison.json is missing".into());
        s.paragraph(&format!(
            "The controlled comparison could not be made: {why}."
        ));
        return Ok(());
    };
    s.paragraph(&format!(
        "Would controlled struts keep the driver below the ISO 2631-1 caution zone, and at what \
         power? Semi-active struts (a continuously variable damping valve) and active struts (a \
         pump that adds or removes oil) were optimised with their controllers' parameters \
         beside the eight strut values, on the same training roads, with the same budget and \
         seed as the passive study (optimize-semi-active/, optimize-active/), the same stroke \
         band and margin, no more tyre lift-off on any training road than the passive O, and \
         for the active struts a mean pump power of at most {} kW. All three O's then run the \
         same held-out roads, which none of the optimisations saw.",
        opt(c.max_power_kw, 0)
    ));
    s.table(held_out_table(c)?);
    s.list(&findings(c));
    s.table(exposure_table(c)?);
    for (_, svg, caption) in figs {
        s.figure(svg, caption).map_err(report_err)?;
    }
    Ok(())
}
