//! The measured-log reader: good files and each kind of bad file.

use std::fmt::Write as _;
use std::fs;
use std::path::PathBuf;

use haulride::comfort::{evaluate, read_log, ComfortError, ExposureSettings, TimeBase, Weighting};

/// A fresh directory for one test under the system temp dir, removed when
/// dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn join(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn temp_dir(test: &str) -> TempDir {
    let dir = std::env::temp_dir().join(format!("haulride_comfort_{}_{test}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    TempDir(dir)
}

/// Writes `text` to `name` in `dir` and returns the path.
fn write(dir: &TempDir, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    fs::write(&p, text).unwrap();
    p
}

/// A regular log: `n` rows at `fs`, columns time, az, ax.
fn regular(n: usize, fs: f64) -> String {
    let mut s = String::from("# cabin accelerometer, m/s^2\n time_s , az , ax\n");
    for i in 0..n {
        let t = i as f64 / fs;
        let _ = writeln!(s, "{t:.6}, {:.5},{:.5}", (7.0 * t).sin(), 0.1 * t);
    }
    s
}

fn time() -> TimeBase {
    TimeBase::Column("time_s".to_string())
}

#[test]
fn reads_a_regular_log_with_time_column_and_comment() {
    let dir = temp_dir("regular");
    let p = write(&dir, "ok.csv", &regular(500, 200.0));
    let (x, fs) = read_log(&p, "az", time()).unwrap();
    assert_eq!(x.len(), 500);
    assert!((fs - 200.0).abs() < 1e-6, "{fs}");
    assert!((x[10] - (7.0 * 0.05f64).sin()).abs() < 1e-5);
    let (ax, fs2) = read_log(&p, "ax", TimeBase::SampleRate(200.0)).unwrap();
    assert_eq!(fs2, 200.0);
    assert!((ax[100] - 0.05).abs() < 1e-9);
}

#[test]
fn missing_file_names_the_path() {
    let dir = temp_dir("missing");
    let p = dir.join("nope.csv");
    let e = read_log(&p, "az", time()).unwrap_err();
    assert!(matches!(e, ComfortError::LogRead { .. }));
    assert!(e.to_string().contains("nope.csv"), "{e}");
}

#[test]
fn wrong_column_lists_the_available_ones() {
    let dir = temp_dir("column");
    let p = write(&dir, "log.csv", &regular(500, 200.0));
    let e = read_log(&p, "az_cabin", time()).unwrap_err().to_string();
    assert!(e.contains("'az_cabin'"), "{e}");
    assert!(e.contains("'time_s', 'az', 'ax'"), "{e}");
    let e = read_log(&p, "az", TimeBase::Column("t".into())).unwrap_err();
    assert!(matches!(e, ComfortError::LogNoColumn { ref column, .. } if column == "t"));
}

#[test]
fn non_numeric_value_names_line_column_and_value() {
    let dir = temp_dir("nan");
    let mut text = regular(500, 200.0);
    text = text.replacen("0.050000, ", "0.050000, abc", 1);
    let p = write(&dir, "bad.csv", &text);
    let e = read_log(&p, "az", time()).unwrap_err().to_string();
    // Two header lines, then row k is line k + 3: t = 0.05 is row 10.
    assert!(e.contains("line 13") && e.contains("'az'"), "{e}");
    assert!(e.contains("'abc") && e.contains("bad.csv"), "{e}");
    let p = write(&dir, "inf.csv", "t,az\n0,1\n0.01,inf\n");
    let e = read_log(&p, "az", TimeBase::Column("t".into())).unwrap_err();
    assert!(
        matches!(e, ComfortError::LogNotNumber { line: 3, .. }),
        "{e}"
    );
}

#[test]
fn short_row_is_reported() {
    let dir = temp_dir("short_row");
    let p = write(&dir, "rows.csv", "t,ax,az\n0,1,2\n0.01,3\n");
    let e = read_log(&p, "az", TimeBase::Column("t".into())).unwrap_err();
    assert!(
        matches!(
            e,
            ComfortError::LogFieldMissing {
                line: 3,
                fields: 2,
                field_number: 3,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn too_few_samples_or_too_short() {
    let dir = temp_dir("few");
    // 99 samples at 10 Hz: too few.
    let p = write(&dir, "few.csv", &regular(99, 10.0));
    let e = read_log(&p, "az", time()).unwrap_err();
    assert!(
        matches!(e, ComfortError::LogTooFewSamples { samples: 99, .. }),
        "{e}"
    );
    // 150 samples at 100 Hz = 1.5 s: too short.
    let p = write(&dir, "short.csv", &regular(150, 100.0));
    let e = read_log(&p, "az", time()).unwrap_err().to_string();
    assert!(e.contains("1.500 s") && e.contains("2 s"), "{e}");
    // Header only.
    let p = write(&dir, "empty.csv", "t,az\n");
    assert!(matches!(
        read_log(&p, "az", TimeBase::Column("t".into())),
        Err(ComfortError::LogTooFewSamples { samples: 0, .. })
    ));
    let p = write(&dir, "nothing.csv", "# only a comment\n\n");
    assert!(matches!(
        read_log(&p, "az", time()),
        Err(ComfortError::LogNoHeader { .. })
    ));
}

#[test]
fn non_monotonic_time_is_reported() {
    let dir = temp_dir("monotonic");
    let text = regular(500, 200.0).replacen("0.100000,", "0.090000,", 1);
    let p = write(&dir, "back.csv", &text);
    let e = read_log(&p, "az", time()).unwrap_err();
    // t = 0.1 is row 20, line 23; it now reads 0.09 after 0.095.
    assert!(
        matches!(e, ComfortError::LogNonMonotonicTime { line: 23, .. }),
        "{e}"
    );
    assert!(
        e.to_string().contains("0.09 s does not follow 0.095 s"),
        "{e}"
    );
}

#[test]
fn a_gap_is_reported() {
    let dir = temp_dir("gap");
    let mut text = String::from("t,az\n");
    for i in (0..600).filter(|i| !(300..303).contains(i)) {
        let _ = writeln!(text, "{},{}", i as f64 / 100.0, 0.0);
    }
    let p = write(&dir, "gap.csv", &text);
    let e = read_log(&p, "az", TimeBase::Column("t".into())).unwrap_err();
    // Row of t = 3.03 is data row 300, line 302; the step there is 0.04 s.
    assert!(matches!(e, ComfortError::LogGap { line: 302, .. }), "{e}");
    let msg = e.to_string();
    assert!(msg.contains("gap") && msg.contains("0.01"), "{msg}");
}

#[test]
fn irregular_sampling_is_reported() {
    let dir = temp_dir("irregular");
    let mut text = String::from("t,az\n");
    let mut t = 0.0;
    for i in 0..600 {
        let _ = writeln!(text, "{t:.6},0");
        // Every 50th step is 20 % long: not a gap, but irregular.
        t += if i % 50 == 49 { 0.012 } else { 0.010 };
    }
    let p = write(&dir, "jitter.csv", &text);
    let e = read_log(&p, "az", TimeBase::Column("t".into())).unwrap_err();
    assert!(
        matches!(e, ComfortError::LogIrregular { line: 52, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("5 %"), "{e}");
    // Small jitter within 5 % is accepted, and fs is 1 / median step.
    let mut text = String::from("t,az\n");
    for i in 0..600 {
        let jitter = if i % 2 == 0 { 0.0001 } else { -0.0001 };
        let _ = writeln!(text, "{:.6},0", i as f64 * 0.01 + jitter);
    }
    let p = write(&dir, "ok_jitter.csv", &text);
    let (_, fs) = read_log(&p, "az", TimeBase::Column("t".into())).unwrap();
    assert!((fs - 100.0).abs() < 5.0, "{fs}");
}

#[test]
fn bad_sample_rate_is_rejected() {
    let dir = temp_dir("rate");
    let p = write(&dir, "ok.csv", &regular(500, 200.0));
    let e = read_log(&p, "az", TimeBase::SampleRate(-1.0)).unwrap_err();
    assert!(matches!(e, ComfortError::InvalidSampleRate { .. }));
}

#[test]
fn a_log_feeds_the_evaluation() {
    let dir = temp_dir("evaluate");
    let p = write(&dir, "run.csv", &regular(2000, 200.0));
    let (x, fs) = read_log(&p, "az", time()).unwrap();
    let s = evaluate(&x, fs, Weighting::Wk, &ExposureSettings::default()).unwrap();
    // A 7 rad/s (1.114 Hz) unit sine: a_w = |Wk(1.114 Hz)| / sqrt(2).
    let expected = Weighting::Wk.analog_magnitude(7.0 / (2.0 * std::f64::consts::PI)) / 2f64.sqrt();
    assert!(
        (s.a_w_mps2 / expected - 1.0).abs() < 0.02,
        "{} vs {expected}",
        s.a_w_mps2
    );
}

#[test]
fn semicolon_tab_and_quoted_logs_read_like_the_comma_one() {
    let dir = temp_dir("delimiters");
    let text = regular(500, 200.0);
    let (x, fs) = read_log(write(&dir, "c.csv", &text), "az", time()).unwrap();
    let variants = [
        ("s.csv", text.replace(',', ";")),
        ("t.tsv", text.replace(',', "\t")),
        (
            "q.csv",
            text.replacen(" time_s , az , ax", "\"time_s\",\"az\",\"ax\"", 1),
        ),
    ];
    for (name, t) in variants {
        let (y, fs2) = read_log(write(&dir, name, &t), "az", time()).unwrap();
        assert_eq!((y, fs2), (x.clone(), fs), "{name}");
    }
    // A quoted column name may hold the delimiter.
    let mut q = String::from("t;\"a;z\"\n");
    for i in 0..300 {
        let _ = writeln!(q, "{};{}", i as f64 / 100.0, i);
    }
    let (y, fs) = read_log(
        write(&dir, "qq.csv", &q),
        "a;z",
        TimeBase::Column("t".into()),
    )
    .unwrap();
    assert!(y[299] == 299.0 && (fs - 100.0).abs() < 1e-9, "{fs}");
}

#[test]
fn a_decimal_comma_is_named_with_line_and_field() {
    let dir = temp_dir("decimal_comma");
    let p = write(&dir, "eu.csv", "t;az\n0;1\n0,01;2\n");
    let e = read_log(&p, "az", TimeBase::Column("t".into())).unwrap_err();
    assert!(
        matches!(
            e,
            ComfortError::LogNotNumber {
                line: 3,
                field_number: 1,
                ..
            }
        ),
        "{e}"
    );
    let msg = e.to_string();
    assert!(msg.contains("eu.csv") && msg.contains("'0,01'"), "{msg}");
    assert!(msg.contains("decimal point"), "{msg}");
}
