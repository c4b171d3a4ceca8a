//! CSV export and import of road profiles (docs/model.md Section 7).

use std::path::PathBuf;

use haulride::road::{
    generate, read_csv, read_csv_str, write_csv, CsvImportOptions, RoadError, RoadSpec,
};

fn temp_file(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("haulride-road-{}-{name}", std::process::id()))
}

#[test]
fn export_then_import_gives_the_same_profile() {
    let mut spec = RoadSpec::new(2000e-6, 3.6, 17);
    spec.length_m = 300.0;
    for dx in [0.05, 0.02] {
        spec.dx_m = dx;
        let p = generate(&spec).unwrap();
        let path = temp_file(&format!("roundtrip-{dx}.csv"));
        write_csv(&p, &path).unwrap();
        let back = read_csv(&path, &CsvImportOptions::default()).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert!((back.dx() - p.dx()).abs() <= 1e-12 * p.dx());
        assert_eq!(back.n_points(), p.n_points());
        for (a, b) in p.left().iter().zip(back.left()) {
            assert!((a - b).abs() <= 1e-12, "left {a} vs {b}");
        }
        for (a, b) in p.right().iter().zip(back.right()) {
            assert!((a - b).abs() <= 1e-12, "right {a} vs {b}");
        }
    }
}

#[test]
fn profile_with_an_offset_start_rises_continuously_from_zero() {
    let text = "distance_m,left_m,right_m\n0,0.05,-0.02\n100,0.06,-0.02\n";
    let p = read_csv_str(text, "offset.csv", &CsvImportOptions::default()).unwrap();
    assert_eq!(p.dx(), 0.05);
    assert_eq!((p.left()[0], p.right()[0]), (0.0, 0.0));
    // each grid step changes the height by little: no step at S = 0
    let max_step = p
        .left()
        .windows(2)
        .fold(0.0f64, |m, w| m.max((w[1] - w[0]).abs()));
    assert!(max_step < 1e-3, "{max_step}");
    // the data are kept after the fade
    assert!((p.sample(50.0).left - 0.055).abs() < 1e-12);
    assert!((p.sample(50.0).right + 0.02).abs() < 1e-12);
    // without the fade the data start with their step
    let raw = read_csv_str(text, "offset.csv", &CsvImportOptions { fade_in_m: 0.0 }).unwrap();
    assert_eq!(raw.left()[0], 0.05);
    assert!((raw.sample(0.05).left - 0.050005).abs() < 1e-12);
}

fn csv_error(text: &str) -> (usize, String) {
    match read_csv_str(text, "bad.csv", &CsvImportOptions::default()) {
        Err(e @ RoadError::Csv { line, .. }) => (line, e.to_string()),
        other => panic!("expected a CSV error for {text:?}, got {other:?}"),
    }
}

#[test]
fn bad_files_name_the_file_line_and_value() {
    let h = "distance_m,left_m,right_m\n";
    let cases: Vec<(String, usize, &str)> = vec![
        (String::new(), 1, "empty"),
        ("dist,left,right\n0,0,0\n".into(), 1, "`dist,left,right`"),
        (format!("{h}0,0,0\n0.05,0\n"), 3, "found 2"),
        (
            format!("{h}0,0,0\n0.05,abc,0\n"),
            3,
            "`abc` in column left_m",
        ),
        (
            format!("{h}0,0,0\n0.05,0,NaN\n"),
            3,
            "right_m = NaN is not finite",
        ),
        (format!("{h}0,0,0\n0.05,inf,0\n"), 3, "left_m = inf"),
        (format!("{h}-0.1,0,0\n0.05,0,0\n"), 2, "-0.1 is negative"),
        (
            format!("{h}0,0,0\n0.1,0,0\n0.1,0,0\n"),
            4,
            "0.1 is not greater",
        ),
        (
            format!("{h}0,0,0\n0.1,0,0\n0.05,0,0\n"),
            4,
            "0.05 is not greater",
        ),
        (format!("{h}0,0,0\n"), 2, "1 data row"),
        (h.to_string(), 1, "0 data row"),
    ];
    for (text, line, needle) in cases {
        let (got_line, msg) = csv_error(&text);
        assert_eq!(got_line, line, "{msg}");
        assert!(msg.starts_with(&format!("bad.csv, line {line}: ")), "{msg}");
        assert!(msg.contains(needle), "`{needle}` not in: {msg}");
    }
}

#[test]
fn comments_blank_lines_and_crlf_are_accepted() {
    let text =
        "# measured 2024\r\n\r\ndistance_m, left_m, right_m\r\n0,0,0\r\n0.05,0.001,0\r\n\r\n";
    let p = read_csv_str(text, "ok.csv", &CsvImportOptions::default()).unwrap();
    assert_eq!(p.n_points(), 2);
}

#[test]
fn missing_file_is_named() {
    let path = temp_file("does-not-exist.csv");
    let err = read_csv(&path, &CsvImportOptions::default()).unwrap_err();
    assert!(matches!(err, RoadError::Io { .. }));
    assert!(err.to_string().contains("does-not-exist.csv"), "{err}");
}

#[test]
fn quoted_fields_and_semicolon_or_tab_delimiters_are_read() {
    let comma = read_csv_str(
        "distance_m,left_m,right_m\n0,0,0\n0.05,0.001,-0.002\n",
        "c.csv",
        &CsvImportOptions { fade_in_m: 0.0 },
    )
    .unwrap();
    for (text, name) in [
        (
            "\"distance_m\",\"left_m\",\"right_m\"\n\"0\",\"0\",\"0\"\n\"0.05\",\"0.001\",\"-0.002\"\n",
            "quoted.csv",
        ),
        (
            "distance_m;left_m;right_m\n0;0;0\n0.05;0.001;-0.002\n",
            "semi.csv",
        ),
        ("distance_m\tleft_m\tright_m\n0\t0\t0\n0.05\t0.001\t-0.002\n", "tab.tsv"),
    ] {
        let p = read_csv_str(text, name, &CsvImportOptions { fade_in_m: 0.0 }).unwrap();
        assert_eq!(p.left(), comma.left(), "{name}");
        assert_eq!(p.right(), comma.right(), "{name}");
    }
}

#[test]
fn errors_name_the_column_and_a_decimal_comma() {
    let text = "distance_m;left_m;right_m\n0;0;0\n0.05;0,001;0\n";
    match read_csv_str(text, "semi.csv", &CsvImportOptions::default()) {
        Err(
            e @ RoadError::Csv {
                line: 3,
                column: Some(2),
                ..
            },
        ) => {
            let msg = e.to_string();
            assert!(msg.starts_with("semi.csv, line 3: "), "{msg}");
            assert!(msg.contains("`0,001` in column left_m (column 2)"), "{msg}");
            assert!(msg.contains("decimal point"), "{msg}");
        }
        other => panic!("expected a CSV error in line 3, column 2, got {other:?}"),
    }
}
