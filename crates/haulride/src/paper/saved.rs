//! Reading a study's saved results back ([`StudyData::load`]): the JSON
//! files and the optimiser's CSV files.

use super::data::{files, ParetoRow, StudyData};
use crate::error::{Error, Result};
use haulride_optim::runner::HistoryRow;
use serde::de::DeserializeOwned;
use std::path::Path;

/// Reads and parses a JSON file.
pub fn read_json<T: DeserializeOwned>(path: &Path) -> Result<T> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| Error::Parse {
        file: path.display().to_string(),
        message: format!("not a haulride study file: {e}"),
    })
}

/// Rows of a CSV file with a header, as numbers by column name.
fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>)> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or("")
        .split(',')
        .map(str::to_string)
        .collect();
    let mut rows = vec![];
    for (i, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let row = line
            .split(',')
            .map(|c| c.trim().parse::<f64>())
            .collect::<std::result::Result<Vec<f64>, _>>()
            .map_err(|e| Error::Parse {
                file: path.display().to_string(),
                message: format!("line {}: {e}", i + 2),
            })?;
        if row.len() != header.len() {
            return Err(Error::Parse {
                file: path.display().to_string(),
                message: format!(
                    "line {} has {} cells, the header {}",
                    i + 2,
                    row.len(),
                    header.len()
                ),
            });
        }
        rows.push(row);
    }
    Ok((header, rows))
}

fn column(path: &Path, header: &[String], name: &str) -> Result<usize> {
    header
        .iter()
        .position(|h| h == name)
        .ok_or_else(|| Error::Parse {
            file: path.display().to_string(),
            message: format!("no column `{name}`"),
        })
}

/// `pareto.csv` as rows of parameters and objectives.
pub fn read_pareto(path: &Path) -> Result<Vec<ParetoRow>> {
    use crate::input::design::DESIGN_KEYS;
    use crate::suspension::OBJECTIVE_NAMES;
    let (header, rows) = read_csv(path)?;
    let xi = DESIGN_KEYS
        .iter()
        .map(|k| column(path, &header, k))
        .collect::<Result<Vec<_>>>()?;
    let fi = OBJECTIVE_NAMES
        .iter()
        .map(|k| column(path, &header, k))
        .collect::<Result<Vec<_>>>()?;
    Ok(rows
        .iter()
        .map(|r| ParetoRow {
            x: std::array::from_fn(|i| r[xi[i]]),
            objectives: std::array::from_fn(|i| r[fi[i]]),
        })
        .collect())
}

/// `history.csv` as history rows.
pub fn read_history(path: &Path) -> Result<Vec<HistoryRow>> {
    let (header, rows) = read_csv(path)?;
    let c = |n: &str| column(path, &header, n);
    let (g, e, f, s, h, w) = (
        c("generation")?,
        c("evaluations")?,
        c("feasible_fraction")?,
        c("front_size")?,
        c("hypervolume")?,
        c("wall_s")?,
    );
    Ok(rows
        .iter()
        .map(|r| HistoryRow {
            generation: r[g] as usize,
            evaluations: r[e] as usize,
            feasible_fraction: r[f],
            front_size: r[s] as usize,
            hypervolume: r[h],
            wall_s: r[w],
        })
        .collect())
}

impl StudyData {
    /// Reads a study's saved results from its output directory.
    pub fn load(dir: &Path) -> Result<StudyData> {
        let meta_path = dir.join(files::META);
        if !meta_path.exists() {
            return Err(Error::Scenario(format!(
                "{} holds no study results ({} is missing); run `haulride study --out {}` first",
                dir.display(),
                files::META,
                dir.display()
            )));
        }
        let opt = dir.join(files::OPTIMIZE_DIR);
        let kp = opt.join("keypoints.json");
        Ok(StudyData {
            meta: read_json(&meta_path)?,
            validation: read_json(&dir.join(files::VALIDATION))?,
            validation_series: read_json(&dir.join(files::VALIDATION_SERIES))?,
            road: read_json(&dir.join(files::ROAD_PSD))?,
            pareto: read_pareto(&opt.join("pareto.csv"))?,
            history: read_history(&opt.join("history.csv"))?,
            run: read_json(&opt.join("run.json"))?,
            keypoints: if kp.exists() {
                Some(read_json(&kp)?)
            } else {
                None
            },
            designs: read_json(&dir.join(files::DESIGN_SERIES))?,
            struts: read_json(&dir.join(files::STRUTS))?,
            wbv: read_json(&dir.join(files::WBV))?,
        })
    }
}
