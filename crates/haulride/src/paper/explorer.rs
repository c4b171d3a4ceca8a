//! The report's front explorer: the final Pareto front of a study as an
//! [`Explorer`] (parameters, objectives, strokes, the stroke-band margin,
//! held-out spread, and every further column of `pareto.csv`), with the key
//! points R, E, O, A, B, C marked, and its section of the report.
//!
//! Everything comes from the saved results ([`StudyData`]): `pareto.csv`'s
//! rows in file order (design `k` is row `k`), `keypoints.json` for the key
//! points and their held-out spread, `study.json` for the bounds, the band
//! and the scenario. A design's held-out spread is shown wherever the data
//! hold one: [`holdout_runs`] collects them (today those of the key points)
//! and [`front_explorer`] attaches each to the front row with the same
//! eight parameters.

use super::data::{KeyPointValues, ParetoRow, StudyData};
use super::figures::{key_point_description, OBJECTIVE_AXES, PARAMETER_AXES};
use super::tables::report_err;
use crate::error::Result;
use crate::input::design::{Design, DESIGN_KEYS};
use crate::tuning::{
    band_excursion_mm, front_holdout, point_roads, CabinObjective, RoadSummary, OBJECTIVE_NAMES,
    STROKE_NAMES,
};
use haulride_plot::{
    ColumnGroup, Explorer, ExplorerColumn, ExplorerMark, ExplorerRow, HtmlReport, Spread,
    SpreadStat,
};

/// Heading of the report's explorer section.
pub const SECTION: &str = "Explore the front";

/// Key of the stroke-band margin column (mm; negative: outside the band).
pub const MARGIN_KEY: &str = "stroke_band_margin_mm";

/// Keys of the held-out columns: the mean of each objective, the share of
/// held-out roads on which the band holds (%) and the worst excursion (mm).
pub const HOLDOUT_KEYS: [&str; 5] = [
    "holdout_mean_cabin_accel_rms_mps2",
    "holdout_mean_chassis_roll_rms_deg",
    "holdout_mean_chassis_pitch_rms_deg",
    "holdout_in_band_pct",
    "holdout_worst_excursion_mm",
];

/// Labels of the four extreme strokes (order of [`STROKE_NAMES`]).
const STROKE_LABELS: [&str; 4] = [
    "max stroke front",
    "max stroke rear",
    "min stroke front",
    "min stroke rear",
];

/// Short names of the three objectives for axis titles.
fn objective_labels(c: CabinObjective) -> [&'static str; 3] {
    let cabin = match c {
        CabinObjective::Unweighted => "cabin acceleration RMS",
        CabinObjective::Weighted => "seat a_w (Wk)",
        CabinObjective::AV => "seat a_v",
        CabinObjective::SeatAw => "seat-pan a_w (Wk)",
    };
    [cabin, "chassis roll RMS", "chassis pitch RMS"]
}

/// Decimals shown for a unit (the data keep every digit).
fn decimals(unit: &str) -> u8 {
    match unit {
        "kPa" => 1,
        "m/s²" | "deg" => 4,
        _ => 3,
    }
}

/// Unit of a further column of `pareto.csv`, from its name's suffix.
fn unit_of(key: &str) -> (&str, &'static str) {
    const SUFFIXES: [(&str, &str); 11] = [
        ("_mps2", "m/s²"),
        ("_mps", "m/s"),
        ("_kpa", "kPa"),
        ("_deg", "deg"),
        ("_mm", "mm"),
        ("_kw", "kW"),
        ("_w", "W"),
        ("_l", "L"),
        ("_s", "s"),
        ("_hz", "Hz"),
        ("_pct", "%"),
    ];
    for (suffix, unit) in SUFFIXES {
        if let Some(stem) = key.strip_suffix(suffix) {
            return (stem, unit);
        }
    }
    (key, "")
}

/// A design on the held-out roads: its eight parameters and summary.
pub struct HoldoutRun {
    /// The eight parameters.
    pub x: Design,
    /// The held-out summary.
    pub roads: RoadSummary,
}

/// Every design of the study with a held-out summary: the key points R, O,
/// A, B and C and the front designs of `front_holdout` (`optimize
/// --holdout-front`) from `keypoints.json`.
pub fn holdout_runs(data: &StudyData) -> Vec<HoldoutRun> {
    let Some(k) = &data.keypoints else {
        return vec![];
    };
    let mut runs: Vec<HoldoutRun> = data
        .key_points()
        .into_iter()
        .filter_map(|p| {
            Some(HoldoutRun {
                x: p.x?,
                roads: point_roads(k, &p.name, "holdout")?,
            })
        })
        .collect();
    for (x, roads) in front_holdout(k) {
        if !runs.iter().any(|r| r.x == x) {
            runs.push(HoldoutRun { x, roads });
        }
    }
    runs
}

/// The held-out spread as the explorer shows it.
fn spread(r: &RoadSummary) -> Spread {
    let stats = OBJECTIVE_NAMES
        .iter()
        .enumerate()
        .map(|(i, k)| {
            let s = r.objective(i);
            SpreadStat {
                column: k.to_string(),
                mean: s.mean,
                sd: s.sd,
                min: s.min,
                max: s.max,
            }
        })
        .collect();
    let mut facts = vec![
        (
            "stroke band kept on".to_string(),
            format!(
                "{} of {} scenarios ({:.0} %)",
                r.in_band,
                r.scenarios,
                100.0 * r.feasible_fraction
            ),
        ),
        (
            "worst excursion outside the band".to_string(),
            format!(
                "{:+.1} mm (negative: the least clearance)",
                r.worst_excursion_mm
            ),
        ),
    ];
    if r.failed > 0 {
        facts.push((
            "scenarios that could not be simulated".to_string(),
            r.failed.to_string(),
        ));
    }
    Spread {
        label: format!(
            "On {} held-out scenarios (road seeds {}), never seen by the optimiser",
            r.scenarios,
            r.seeds.text()
        ),
        stats,
        facts,
    }
}

/// The held-out columns' values of a summary (order of [`HOLDOUT_KEYS`]).
fn holdout_values(r: &RoadSummary) -> [f64; 5] {
    [
        r.cabin_accel_rms_mps2.mean,
        r.chassis_roll_rms_deg.mean,
        r.chassis_pitch_rms_deg.mean,
        100.0 * r.feasible_fraction,
        r.worst_excursion_mm,
    ]
}

/// The columns: the eight parameters (over the optimiser's bounds, part of
/// a design file), the objectives, the strokes, the margin, the held-out
/// columns and every other column of `pareto.csv`.
fn columns(data: &StudyData, extra: &[String]) -> (Vec<ColumnGroup>, Vec<ExplorerColumn>) {
    let mut cols = vec![];
    for (i, key) in DESIGN_KEYS.iter().enumerate() {
        let (label, unit) = PARAMETER_AXES[i];
        let mut c = ExplorerColumn::new(key, label, unit, "parameter", decimals(unit)).design();
        if let Some(&[lo, hi]) = data.meta.bounds.get(i) {
            if lo.is_finite() && hi.is_finite() && lo < hi {
                c = c.domain(lo, hi);
            }
        }
        cols.push(c);
    }
    let labels = objective_labels(data.meta.scenario.cabin_objective);
    for (i, key) in OBJECTIVE_NAMES.iter().enumerate() {
        let unit = OBJECTIVE_AXES[i].1;
        cols.push(ExplorerColumn::new(
            key,
            labels[i],
            unit,
            "objective",
            decimals(unit),
        ));
    }
    let mut more = false;
    for key in extra {
        match STROKE_NAMES.iter().position(|s| s == key) {
            Some(i) => cols.push(ExplorerColumn::new(
                key,
                STROKE_LABELS[i],
                "mm",
                "stroke",
                1,
            )),
            None => {
                let (stem, unit) = unit_of(key);
                more = true;
                cols.push(ExplorerColumn::new(
                    key,
                    &stem.replace('_', " "),
                    unit,
                    "more",
                    decimals(unit),
                ));
            }
        }
    }
    cols.push(ExplorerColumn::new(
        MARGIN_KEY,
        "stroke-band margin",
        "mm",
        "constraint",
        1,
    ));
    let holdout_labels = [
        format!("held-out mean {}", labels[0]),
        format!("held-out mean {}", labels[1]),
        format!("held-out mean {}", labels[2]),
        "held-out roads in band".to_string(),
        "held-out worst excursion".to_string(),
    ];
    let holdout_units = [
        OBJECTIVE_AXES[0].1,
        OBJECTIVE_AXES[1].1,
        OBJECTIVE_AXES[2].1,
        "%",
        "mm",
    ];
    for i in 0..HOLDOUT_KEYS.len() {
        let d = if i == 3 {
            0
        } else {
            decimals(holdout_units[i])
        };
        cols.push(ExplorerColumn::new(
            HOLDOUT_KEYS[i],
            &holdout_labels[i],
            holdout_units[i],
            "holdout",
            d,
        ));
    }
    let mut groups = vec![
        ColumnGroup::new("parameter", "strut parameters", true),
        ColumnGroup::new("objective", "objectives", true),
        ColumnGroup::new("stroke", "extreme strokes", false),
        ColumnGroup::new("constraint", "stroke-band margin", false),
        ColumnGroup::new("holdout", "held-out roads", false),
    ];
    if more {
        groups.push(ColumnGroup::new("more", "further columns", false));
    }
    (groups, cols)
}

/// Values of one design in column order: parameters, objectives, extras by
/// name, the margin from the strokes, the held-out columns.
fn values(
    cols: &[ExplorerColumn],
    x: Option<&Design>,
    objectives: &[f64; 3],
    extra: &[(String, f64)],
    holdout: Option<&RoadSummary>,
    band_mm: [f64; 2],
) -> Vec<Option<f64>> {
    let named = |key: &str| extra.iter().find(|(k, _)| k == key).map(|&(_, v)| v);
    let strokes: Option<[f64; 4]> = STROKE_NAMES
        .iter()
        .map(|k| named(k))
        .collect::<Option<Vec<f64>>>()
        .map(|v| std::array::from_fn(|i| v[i]));
    let held = holdout.map(holdout_values);
    cols.iter()
        .map(|c| {
            if let Some(i) = DESIGN_KEYS.iter().position(|k| *k == c.key) {
                return x.map(|x| x.values()[i]);
            }
            if let Some(i) = OBJECTIVE_NAMES.iter().position(|k| *k == c.key) {
                return Some(objectives[i]);
            }
            if c.key == MARGIN_KEY {
                return strokes.map(|s| -band_excursion_mm(&s, band_mm));
            }
            if let Some(i) = HOLDOUT_KEYS.iter().position(|k| *k == c.key) {
                return held.map(|h| h[i]);
            }
            named(&c.key)
        })
        .map(|v| v.filter(|v| v.is_finite()))
        .collect()
}

/// The strokes of a key point as (name, value) pairs like a front row's.
fn key_point_extra(p: &KeyPointValues) -> Vec<(String, f64)> {
    p.strokes_mm
        .map(|s| {
            STROKE_NAMES
                .iter()
                .zip(s)
                .map(|(k, v)| (k.to_string(), v))
                .collect()
        })
        .unwrap_or_default()
}

/// The command that runs a downloaded design through the study's scenario.
fn design_command(data: &StudyData) -> String {
    let sc = &data.meta.scenario;
    let mut cmd = "haulride evaluate --design {file}".to_string();
    match &data.meta.robust {
        Some(r) => cmd.push_str(&format!(" --road-seeds {}", r.set.seeds.text())),
        None if sc.road_seed != 1 => cmd.push_str(&format!(" --road-seed {}", sc.road_seed)),
        None => {}
    }
    if sc.cabin_objective != CabinObjective::Unweighted {
        cmd.push_str(&format!(" --cabin-objective {}", sc.cabin_objective.name()));
    }
    cmd
}

/// The study's front as an explorer; `None` without a front.
pub fn front_explorer(data: &StudyData) -> Result<Option<Explorer>> {
    let Some(first) = data.pareto.first() else {
        return Ok(None);
    };
    let extra: Vec<String> = first.extra.iter().map(|(k, _)| k.clone()).collect();
    let (groups, cols) = columns(data, &extra);
    let band = data.meta.stroke_band_mm;
    let runs = holdout_runs(data);
    let run_of = |x: &Design| runs.iter().find(|r| &r.x == x).map(|r| &r.roads);
    let mut e = Explorer::new("Pareto front explorer", groups, cols.clone());
    e.rows = data
        .pareto
        .iter()
        .enumerate()
        .map(|(i, r): (usize, &ParetoRow)| {
            let held = run_of(&r.x);
            let mut row = ExplorerRow::new(
                &(i + 1).to_string(),
                values(&cols, Some(&r.x), &r.objectives, &r.extra, held, band),
            );
            row.spread = held.map(spread);
            row
        })
        .collect();
    for p in data.key_points() {
        let row =
            p.x.as_ref()
                .and_then(|x| data.pareto.iter().position(|r| &r.x == x));
        let held = p.x.as_ref().and_then(run_of);
        let v = match row {
            Some(i) => e.rows[i].values.clone(),
            None => values(
                &cols,
                p.x.as_ref(),
                &p.objectives,
                &key_point_extra(&p),
                held,
                band,
            ),
        };
        e.marks.push(ExplorerMark {
            description: key_point_description(&p.name).to_string(),
            name: p.name,
            row,
            values: v,
            spread: held.map(spread),
        });
    }
    e.projections = [(0, 1), (0, 2), (1, 2)]
        .iter()
        .map(|&(a, b)| {
            (
                OBJECTIVE_NAMES[a].to_string(),
                OBJECTIVE_NAMES[b].to_string(),
            )
        })
        .collect();
    e.reference = e.marks.iter().any(|m| m.name == "R").then(|| "R".into());
    e.design_command = Some(design_command(data));
    e.check().map_err(report_err)?;
    Ok(Some(e))
}

/// Adds the explorer's section to the report (nothing without a front).
pub fn add_section(r: &mut HtmlReport, data: &StudyData) -> Result<()> {
    let Some(e) = front_explorer(data)? else {
        return Ok(());
    };
    let s = r.section(SECTION);
    s.paragraph(&format!(
        "The {} designs of the final front (design k is row k of optimize/pareto.csv), linked \
         in three views: the pairwise projections of the objectives, parallel coordinates \
         (the eight parameters over the optimiser's bounds and the objectives; the checkboxes \
         add the extreme strokes, the stroke-band margin and the held-out columns) and the \
         table of the selected designs. Brush a range on any axis or a rectangle in a \
         projection to narrow the front; every view shows the designs that pass every brush. \
         Click a design for its parameters, objectives with the change against R, strokes, \
         stroke-band margin (the least clearance to the band's ends, {:.0}-{:.0} mm; \
         negative: outside) and, where it was run on the held-out roads, its spread there. \
         A downloaded design file runs as it is with `haulride evaluate --design FILE` (add \
         the study's `--truck` if it had one), which gives back the design's objectives as \
         in pareto.csv, and with `haulride simulate --design FILE`.",
        data.pareto.len(),
        data.meta.stroke_band_mm[0],
        data.meta.stroke_band_mm[1]
    ));
    s.explorer(
        &e,
        "The explorer needs JavaScript, which is off: the figures of the section \
         \"Optimisation\" above show the same front (its pairwise projections and its \
         parameters in parallel coordinates), and optimize/pareto.csv holds every design.",
    )
    .map_err(report_err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn further_columns_take_their_unit_from_the_name() {
        assert_eq!(unit_of("hydraulic_power_kw"), ("hydraulic_power", "kW"));
        assert_eq!(unit_of("seat_accel_rms_mps2"), ("seat_accel_rms", "m/s²"));
        assert_eq!(unit_of("k_gain"), ("k_gain", ""));
        assert_eq!(decimals("kPa"), 1);
        assert_eq!(decimals("deg"), 4);
    }
}
