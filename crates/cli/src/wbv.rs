//! `haulride wbv`: ISO 2631-1 evaluation of a measured acceleration log.

use crate::common::{positive, print_json, WbvArgs};
use crate::error::{CliError, Result};
use haulride::comfort::{evaluate, read_log, ComfortError, TimeBase, WbvSummary, Weighting};
use serde::Serialize;
use std::path::PathBuf;

/// Time column read when neither `--time-column` nor `--fs` is given (the
/// one `haulride simulate --out` writes).
const DEFAULT_TIME_COLUMN: &str = "t_s";

/// Axis factor `k` for the health evaluation of a horizontal seat axis
/// (ISO 2631-1, 7.2.3), applied with `Wd`.
const K_HORIZONTAL: f64 = 1.4;

/// Options of `wbv`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Acceleration log: CSV with a header row of column names (lines
    /// starting with # are skipped).
    #[arg(long, value_name = "FILE.csv")]
    input: PathBuf,
    /// Column holding the acceleration (m/s^2; rad/s^2 for we).
    #[arg(long, value_name = "NAME")]
    column: String,
    /// Column holding the time (s); its steps give the sampling rate and
    /// are checked for order and gaps. Default: t_s.
    #[arg(long, value_name = "NAME", conflicts_with = "fs")]
    time_column: Option<String>,
    /// Sampling rate (Hz), for a log without a time column.
    #[arg(long, value_name = "HZ")]
    fs: Option<f64>,
    #[command(flatten)]
    wbv: WbvArgs,
    /// Print the evaluation as JSON on stdout.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Report<'a> {
    haulride_version: &'static str,
    input: String,
    column: &'a str,
    /// The time column read, or null when `--fs` was given.
    time_column: Option<&'a str>,
    /// The sample count read from the log.
    samples: usize,
    #[serde(flatten)]
    summary: &'a WbvSummary,
}

pub fn run(a: Args) -> Result<()> {
    // Horizontal seat axes count 1.4 times in the health evaluation.
    let k = if a.wbv.weighting == Weighting::Wd {
        K_HORIZONTAL
    } else {
        1.0
    };
    let (weighting, exposure) = a.wbv.settings(k)?;
    if a.fs.is_some() {
        // The log's own time base wins over a rate typed by hand: a 500 Hz
        // log read at --fs 250 would give a_w 45 % low without a word.
        if let Some(t) = time_column_in_header(&a.input) {
            return Err(CliError::usage(
                "--fs",
                a.fs.unwrap_or_default(),
                format!(
                    "conflicts with the time column `{t}` of {}: the log's own time base is \
                     used; leave out --fs (or name the time column with --time-column)",
                    a.input.display()
                ),
            ));
        }
    }
    let time = match (&a.time_column, a.fs) {
        (_, Some(fs)) => TimeBase::SampleRate(positive("--fs", fs, 1e6, "Hz")?),
        (Some(t), None) => TimeBase::Column(t.clone()),
        (None, None) => TimeBase::Column(DEFAULT_TIME_COLUMN.to_string()),
    };
    let time_column = match &time {
        TimeBase::Column(t) => Some(t.as_str()),
        TimeBase::SampleRate(_) => None,
    };
    let (signal, fs) = read_log(&a.input, &a.column, time.clone()).map_err(|e| match e {
        // The default time column was not there: say how to name another.
        ComfortError::LogNoColumn { ref column, .. }
            if a.time_column.is_none() && time_column == Some(column.as_str()) =>
        {
            CliError::hinted(
                e,
                "name the time column with --time-column NAME, or give the sampling rate with \
                 --fs HZ",
            )
        }
        e => CliError::from(e),
    })?;
    // A measured channel without any variation is a dead sensor or a
    // DC-only channel: its crest factor and MTVV would be rounding noise.
    if let Some(&first) = signal.first() {
        if signal.len() > 1 && signal.iter().all(|&v| v == first) {
            return Err(CliError::from(ComfortError::ConstantSignal {
                value: first,
                samples: signal.len(),
            }));
        }
    }
    let summary = evaluate(&signal, fs, weighting, &exposure)?;
    let input = a.input.display().to_string();
    if a.json {
        return print_json(&Report {
            haulride_version: env!("CARGO_PKG_VERSION"),
            input,
            column: &a.column,
            time_column,
            samples: signal.len(),
            summary: &summary,
        });
    }
    let rate = match time_column {
        Some(t) => format!("from time column '{t}'"),
        None => "as given by --fs".to_string(),
    };
    outln!(
        "haulride wbv: {input}, column '{}', {} samples at {fs:.3} Hz ({rate})",
        a.column,
        signal.len()
    );
    outln!();
    out!("{}", summary.to_table());
    Ok(())
}

/// Names of a time column that `--fs` must not override.
const TIME_COLUMN_NAMES: [&str; 4] = [DEFAULT_TIME_COLUMN, "time", "time_s", "t"];

/// The time column in the header (first line) of `path`, if it has one; an
/// unreadable file is left to the log reader to report.
fn time_column_in_header(path: &std::path::Path) -> Option<String> {
    use std::io::BufRead;
    let file = std::fs::File::open(path).ok()?;
    // The header is the first line that is neither blank nor a comment.
    let line = std::io::BufReader::new(file)
        .lines()
        .take(1000)
        .map_while(|l| l.ok())
        .find(|l| {
            let t = l.trim_start_matches('\u{feff}').trim();
            !t.is_empty() && !t.starts_with('#')
        })?;
    line.trim_start_matches('\u{feff}')
        .split(',')
        .map(|c| c.trim().trim_matches('"'))
        .find(|c| TIME_COLUMN_NAMES.iter().any(|t| c.eq_ignore_ascii_case(t)))
        .map(str::to_string)
}
