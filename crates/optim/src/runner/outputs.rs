//! CSV outputs of a campaign: the non-dominated set, every evaluation, and
//! the per-generation history. Units are in the column names.

use super::Result;
use super::{ArchiveRow, HistoryRow};
use crate::ParetoFront;
use std::fmt::Write;
use std::path::Path;

/// Column names of a problem's variables, objectives and extras.
#[derive(Clone, Debug)]
pub struct Columns {
    /// Decision variables.
    pub x: Vec<String>,
    /// Objectives.
    pub f: Vec<String>,
    /// Extras carried with each evaluation.
    pub extras: Vec<String>,
}

impl Columns {
    /// `x1..xn`, `f1..fm`, no extras (test problems).
    pub fn generic(n_var: usize, n_obj: usize) -> Columns {
        Columns {
            x: (1..=n_var).map(|i| format!("x{i}")).collect(),
            f: (1..=n_obj).map(|i| format!("f{i}")).collect(),
            extras: vec![],
        }
    }
}

fn num(v: f64) -> String {
    format!("{v}")
}

/// `pareto.csv`: one row per feasible non-dominated design.
pub fn write_pareto_csv(path: &Path, front: &ParetoFront, cols: &Columns) -> Result<()> {
    let mut s = String::new();
    let mut header: Vec<&str> = cols.x.iter().map(String::as_str).collect();
    header.extend(cols.f.iter().map(String::as_str));
    header.extend(cols.extras.iter().map(String::as_str));
    let _ = writeln!(s, "{}", header.join(","));
    let mut members: Vec<_> = front.members.iter().collect();
    members.sort_by(|a, b| a.evaluation.objectives[0].total_cmp(&b.evaluation.objectives[0]));
    for m in members {
        let mut row: Vec<String> = m.x.iter().map(|&v| num(v)).collect();
        row.extend(m.evaluation.objectives.iter().map(|&v| num(v)));
        row.extend(
            m.evaluation
                .extras
                .iter()
                .take(cols.extras.len())
                .map(|&v| num(v)),
        );
        let _ = writeln!(s, "{}", row.join(","));
    }
    Ok(haulride_io::write_atomic(path, s.as_bytes())?)
}

/// The header line of `evaluations.csv` (with its newline).
pub fn evaluations_header(cols: &Columns) -> String {
    let mut header: Vec<&str> = vec!["generation"];
    header.extend(cols.x.iter().map(String::as_str));
    header.extend(cols.f.iter().map(String::as_str));
    header.extend(cols.extras.iter().map(String::as_str));
    header.push("violation");
    header.push("feasible");
    format!("{}\n", header.join(","))
}

/// Data lines of `evaluations.csv` for `rows`: generation, variables,
/// objectives, extras, violation and whether it is feasible. Objectives and
/// extras of designs that could not be simulated (an objective at or above
/// `failed_objective`) are left empty.
pub fn evaluation_rows(rows: &[ArchiveRow], cols: &Columns, failed_objective: f64) -> String {
    let mut s = String::with_capacity(rows.len() * 160);
    for r in rows {
        let e = &r.individual.evaluation;
        let failed = e.objectives.iter().any(|&v| v >= failed_objective);
        let mut row: Vec<String> = vec![r.generation.to_string()];
        row.extend(r.individual.x.iter().map(|&v| num(v)));
        if failed {
            row.extend(cols.f.iter().map(|_| String::new()));
            row.extend(cols.extras.iter().map(|_| String::new()));
        } else {
            row.extend(e.objectives.iter().map(|&v| num(v)));
            row.extend(e.extras.iter().take(cols.extras.len()).map(|&v| num(v)));
        }
        row.push(num(e.violation));
        row.push(if e.is_feasible() {
            "1".into()
        } else {
            "0".into()
        });
        let _ = writeln!(s, "{}", row.join(","));
    }
    s
}

/// `evaluations.csv` written whole (header and `archive`), atomically.
/// Campaigns append to it instead ([`super::CampaignFiles::write`]).
pub fn write_evaluations_csv(
    path: &Path,
    archive: &[ArchiveRow],
    cols: &Columns,
    failed_objective: f64,
) -> Result<()> {
    let mut s = evaluations_header(cols);
    s.push_str(&evaluation_rows(archive, cols, failed_objective));
    Ok(haulride_io::write_atomic(path, s.as_bytes())?)
}

/// `history.csv`: per generation.
pub fn write_history_csv(path: &Path, history: &[HistoryRow]) -> Result<()> {
    let mut s =
        String::from("generation,evaluations,feasible_fraction,front_size,hypervolume,wall_s\n");
    for h in history {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.3}",
            h.generation, h.evaluations, h.feasible_fraction, h.front_size, h.hypervolume, h.wall_s
        );
    }
    Ok(haulride_io::write_atomic(path, s.as_bytes())?)
}
