//! Reading a study's saved results back ([`StudyData::read`]): the JSON
//! files and the optimiser's CSV files (read with [`crate::input::table`],
//! so errors name the file, line and column).

use super::data::{files, ParetoRow, StudyData};
use crate::error::{Error, Result};
use crate::input::table::{not_a_number, Table};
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

/// A saved CSV table whose every cell is a number: the header names and
/// the rows.
struct NumberTable {
    table: Table,
    rows: Vec<Vec<f64>>,
}

/// Rows of a CSV file with a header, as numbers by column name (see
/// [`crate::input::table`] for the accepted format).
fn read_csv(path: &Path) -> Result<NumberTable> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let table = Table::parse(&text, &path.display().to_string())?;
    if table.header.is_empty() {
        return Err(table
            .error(1, None, "the file is empty: expected a header row".into())
            .into());
    }
    let mut rows = Vec::with_capacity(table.rows.len());
    for row in &table.rows {
        if row.fields.len() != table.header.len() {
            return Err(table
                .error(
                    row.line,
                    None,
                    format!(
                        "the row has {} cells, the header {}",
                        row.fields.len(),
                        table.header.len()
                    ),
                )
                .into());
        }
        // Saved results may hold `inf` or `NaN` (a failed run), so any
        // number is accepted here, as written by Rust's float formatting.
        let values = row
            .fields
            .iter()
            .enumerate()
            .map(|(c, f)| {
                f.parse::<f64>()
                    .map_err(|_| table.error(row.line, Some(c), not_a_number(f)))
            })
            .collect::<std::result::Result<Vec<f64>, _>>()?;
        rows.push(values);
    }
    Ok(NumberTable { table, rows })
}

impl NumberTable {
    /// Index of the column `name`, or an error at the header line.
    fn column(&self, name: &str) -> Result<usize> {
        self.table.column(name).ok_or_else(|| {
            self.table
                .error(
                    self.table.header_line,
                    None,
                    format!("no column `{name}`; the columns are {}", self.table.names()),
                )
                .into()
        })
    }
}

/// `pareto.csv` as rows of parameters, objectives and the further columns.
pub fn read_pareto(path: &Path) -> Result<Vec<ParetoRow>> {
    use crate::input::design::{Design, DESIGN_KEYS};
    use crate::tuning::OBJECTIVE_NAMES;
    let t = read_csv(path)?;
    let xi = DESIGN_KEYS
        .iter()
        .map(|k| t.column(k))
        .collect::<Result<Vec<_>>>()?;
    let fi = OBJECTIVE_NAMES
        .iter()
        .map(|k| t.column(k))
        .collect::<Result<Vec<_>>>()?;
    let extra: Vec<usize> = (0..t.table.header.len())
        .filter(|c| !xi.contains(c) && !fi.contains(c))
        .collect();
    Ok(t.rows
        .iter()
        .map(|r| ParetoRow {
            x: Design::new(std::array::from_fn(|i| r[xi[i]])),
            objectives: std::array::from_fn(|i| r[fi[i]]),
            extra: extra
                .iter()
                .map(|&c| (t.table.header[c].clone(), r[c]))
                .collect(),
        })
        .collect())
}

/// `history.csv` as history rows.
pub fn read_history(path: &Path) -> Result<Vec<HistoryRow>> {
    let t = read_csv(path)?;
    let c = |n: &str| t.column(n);
    let (g, e, f, s, h, w) = (
        c("generation")?,
        c("evaluations")?,
        c("feasible_fraction")?,
        c("front_size")?,
        c("hypervolume")?,
        c("wall_s")?,
    );
    Ok(t.rows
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
    pub fn read(dir: &Path) -> Result<StudyData> {
        let meta_path = dir.join(files::META);
        if !meta_path.exists() {
            return Err(Error::NoStudy {
                dir: dir.to_path_buf(),
                missing: files::META.to_string(),
            });
        }
        let opt = dir.join(files::OPTIMIZE_DIR);
        let kp = opt.join("keypoints.json");
        let sweep = dir.join(files::EXPOSURE_DIR).join(files::SWEEP_JSON);
        let advise = dir.join(files::EXPOSURE_DIR).join(files::ADVISE_JSON);
        let comparison = dir.join(files::CONTROL_DIR).join(files::COMPARISON_JSON);
        let control_sweep = dir.join(files::CONTROL_DIR).join(files::CONTROL_SWEEP_JSON);
        let optional = |p: &Path| p.exists();
        let data = StudyData {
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
            exposure: if sweep.exists() {
                Some(read_json(&sweep)?)
            } else {
                None
            },
            advise: if advise.exists() {
                Some(read_json(&advise)?)
            } else {
                None
            },
            control: if optional(&comparison) {
                Some(read_json(&comparison)?)
            } else {
                None
            },
            control_sweep: if optional(&control_sweep) {
                Some(read_json(&control_sweep)?)
            } else {
                None
            },
        };
        data.check_digests(dir)?;
        data.check_budget(dir)?;
        Ok(data)
    }

    /// Every result file `study.json` records must be there as the study
    /// wrote it: a missing or edited file is named, and no report is built.
    fn check_digests(&self, dir: &Path) -> Result<()> {
        let now = super::data::result_digests(dir)?;
        for (name, digest) in &self.meta.result_digests {
            let problem = match now.get(name) {
                None => "is missing",
                Some(d) if d != digest => "was edited or replaced",
                Some(_) => continue,
            };
            return Err(Error::Parse {
                file: dir.join(name).display().to_string(),
                message: format!(
                    "{problem} since the study wrote it (study.json records {digest}); no report \
                     is built from results that are not the study's (run the study again)"
                ),
            });
        }
        Ok(())
    }

    /// The budget in `study.json` (population, generations, seed, budget
    /// name) must be the one the stored optimisation ran with: its
    /// `run.json`, `history.csv` and the rows of `evaluations.csv`. A
    /// report never prints a budget its evaluations contradict.
    fn check_budget(&self, dir: &Path) -> Result<()> {
        let opt = dir.join(files::OPTIMIZE_DIR);
        let (m, run) = (&self.meta, &self.run);
        let archive = opt.join("evaluations.csv");
        let rows = std::fs::read_to_string(&archive)
            .map_err(|e| Error::io(&archive, e))?
            .lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .count();
        let last = self.history.last().map_or(0, |h| h.evaluations);
        let name = super::pipeline::budget_name(m.pop, m.gens);
        let mut wrong = Vec::new();
        if (m.pop, m.gens, m.optimiser_seed) != (run.pop, run.gens, run.seed) {
            wrong.push(format!(
                "population {} x {} generations, seed {} in study.json, but {} x {}, seed {} in {}/run.json",
                m.pop, m.gens, m.optimiser_seed, run.pop, run.gens, run.seed, files::OPTIMIZE_DIR
            ));
        }
        if m.budget != name {
            wrong.push(format!(
                "budget `{}` for population {} x {} generations, which is the `{name}` budget",
                m.budget, m.pop, m.gens
            ));
        }
        if rows != run.evaluations || last != run.evaluations {
            wrong.push(format!(
                "{} evaluations in run.json, {last} in history.csv and {rows} rows in evaluations.csv",
                run.evaluations
            ));
        }
        if run.evaluations > m.pop.saturating_mul(m.gens) {
            wrong.push(format!(
                "{} evaluations, more than population {} x {} generations allows",
                run.evaluations, m.pop, m.gens
            ));
        }
        if wrong.is_empty() {
            return Ok(());
        }
        Err(Error::Parse {
            file: dir.join(files::META).display().to_string(),
            message: format!(
                "the saved study contradicts itself: {}; the files were edited or belong to \
                 different runs, so no report is built from them (run the study again)",
                wrong.join("; ")
            ),
        })
    }
}
