//! Reader for measured acceleration logs (CSV with a header row).
//!
//! Format: delimited values (comma, semicolon or tab, detected from the
//! header; fields may be quoted, see [`crate::input::table`]), a header row
//! of column names, one sample per line. Whitespace around names and values
//! is ignored, blank lines are skipped, and lines starting with `#`
//! (comments, e.g. above the header) are skipped. Times are in seconds.

use std::fs;
use std::path::Path;

use super::error::ComfortError;
use crate::input::table::Table;

/// Fewest samples a log must hold.
pub const MIN_LOG_SAMPLES: usize = 100;

/// Shortest record a log must hold (s).
pub const MIN_LOG_DURATION_S: f64 = 2.0;

/// A time step longer than this many median steps is a gap.
pub const GAP_FACTOR: f64 = 1.5;

/// A time step differing from the median step by more than this fraction
/// (and not a gap) makes the sampling irregular.
pub const IRREGULARITY_TOLERANCE: f64 = 0.05;

/// Where the sampling rate of a log comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum TimeBase {
    /// A time column (s) of this name: the rate is `1 / median step`, and
    /// the steps are checked for order, gaps and regularity.
    Column(String),
    /// A known sampling rate (Hz); no time column is read.
    SampleRate(f64),
}

/// Reads column `column` of the CSV log at `path`, returning the samples
/// and the sampling rate (Hz).
///
/// Errors (each naming the file, and the line and value where there is
/// one): unreadable file, no header, unknown column (the available ones are
/// listed), a row too short, a value that is not a finite number, fewer
/// than 100 samples or less than 2 s, a time that does not increase, a gap
/// (a step over 1.5 median steps) or irregular sampling (a step more than
/// 5 % off the median).
pub fn read_log(
    path: impl AsRef<Path>,
    column: &str,
    time: TimeBase,
) -> Result<(Vec<f64>, f64), ComfortError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    if let TimeBase::SampleRate(fs) = time {
        if !(fs.is_finite() && fs > 0.0) {
            return Err(ComfortError::InvalidSampleRate { fs_hz: fs });
        }
    }
    let text = fs::read_to_string(path).map_err(|e| ComfortError::LogRead {
        path: name.clone(),
        reason: e.to_string(),
    })?;

    let table = Table::parse(&text, &name).map_err(ComfortError::LogTable)?;
    if table.header.is_empty() {
        return Err(ComfortError::LogNoHeader { path: name.clone() });
    }
    let find = |wanted: &str| {
        table
            .column(wanted)
            .ok_or_else(|| ComfortError::LogNoColumn {
                path: name.clone(),
                column: wanted.to_string(),
                available: table.names(),
            })
    };
    let value_col = find(column)?;
    let time_col = match &time {
        TimeBase::Column(t) => Some((find(t)?, t.as_str())),
        TimeBase::SampleRate(_) => None,
    };

    let mut samples = Vec::with_capacity(table.rows.len());
    let mut times = Vec::with_capacity(if time_col.is_some() {
        table.rows.len()
    } else {
        0
    });
    let mut line_numbers = Vec::with_capacity(table.rows.len());
    for row in &table.rows {
        let line = row.line;
        let fields = &row.fields;
        let parse = |col: usize, col_name: &str| -> Result<f64, ComfortError> {
            let text = fields
                .get(col)
                .ok_or_else(|| ComfortError::LogFieldMissing {
                    path: name.clone(),
                    line,
                    column: col_name.to_string(),
                    fields: fields.len(),
                    field_number: col + 1,
                })?;
            text.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| ComfortError::LogNotNumber {
                    path: name.clone(),
                    line,
                    column: col_name.to_string(),
                    field_number: col + 1,
                    value: text.to_string(),
                })
        };
        samples.push(parse(value_col, column)?);
        if let Some((col, col_name)) = time_col {
            times.push(parse(col, col_name)?);
        }
        line_numbers.push(line);
    }

    let fs = match time {
        TimeBase::SampleRate(fs) => fs,
        TimeBase::Column(_) => {
            if samples.len() < 2 {
                return Err(too_few(&name, samples.len(), f64::NAN));
            }
            sample_rate_from_times(&name, &times, &line_numbers)?
        }
    };
    let duration = samples.len() as f64 / fs;
    if samples.len() < MIN_LOG_SAMPLES || duration < MIN_LOG_DURATION_S {
        return Err(too_few(&name, samples.len(), fs));
    }
    Ok((samples, fs))
}

fn too_few(path: &str, samples: usize, fs: f64) -> ComfortError {
    ComfortError::LogTooFewSamples {
        path: path.to_string(),
        samples,
        duration_s: if fs.is_finite() {
            samples as f64 / fs
        } else {
            0.0
        },
        fs_hz: if fs.is_finite() { fs } else { 0.0 },
        min_samples: MIN_LOG_SAMPLES,
        min_duration_s: MIN_LOG_DURATION_S,
    }
}

/// `1 / median step` after checking that the times increase strictly and
/// have neither gaps nor irregular steps.
fn sample_rate_from_times(path: &str, times: &[f64], lines: &[usize]) -> Result<f64, ComfortError> {
    for i in 1..times.len() {
        if times[i] <= times[i - 1] {
            return Err(ComfortError::LogNonMonotonicTime {
                path: path.to_string(),
                line: lines[i],
                time: times[i],
                previous: times[i - 1],
            });
        }
    }
    let steps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let mut sorted = steps.clone();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    let median = if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    };
    for (i, &step) in steps.iter().enumerate() {
        if step > GAP_FACTOR * median {
            return Err(ComfortError::LogGap {
                path: path.to_string(),
                line: lines[i + 1],
                step: tidy(step),
                median: tidy(median),
                factor: GAP_FACTOR,
            });
        }
        if (step - median).abs() > IRREGULARITY_TOLERANCE * median {
            return Err(ComfortError::LogIrregular {
                path: path.to_string(),
                line: lines[i + 1],
                step: tidy(step),
                median: tidy(median),
                tolerance_pct: IRREGULARITY_TOLERANCE * 100.0,
            });
        }
    }
    Ok(1.0 / median)
}

/// `v` rounded to 9 significant digits, so a step computed from printed
/// times reads 0.11 s in a message, not 0.10999999999999943 s.
fn tidy(v: f64) -> f64 {
    format!("{v:.8e}").parse().unwrap_or(v)
}
