//! `haulride calibrate` end to end: a small calibration writes its tables,
//! a stopped one resumes to the same result, and a bad target file is a
//! clear error with exit code 2.

use crate::common::{empty_dir, fresh_dir, haulride, read};

/// A small target file: short runs, one seed, one free parameter.
const SMALL: &str = r#"
seeds = [1]
[scenario.tuning]
duration_s = 18.0
[search]
global_samples = 2
local_iterations = 3

[[parameter]]
key = "cabin.c_c_ns_per_m"
min = 4.0e3
max = 1.6e4
source = "test"

[[target]]
scenario = "tuning"
quantity = "cabin_accel_rms_mps2"
value = 1.5

[[target]]
scenario = "tuning"
quantity = "seat_aw_mps2"
value = 1.0
"#;

#[test]
fn calibrate_writes_its_tables_and_resumes_to_the_same_result() {
    let tmp = empty_dir("calib-in");
    let targets = tmp.join("t.toml");
    std::fs::write(&targets, SMALL).unwrap();
    let t = targets.to_str().unwrap();

    let whole = fresh_dir("calib-whole");
    let (code, out, err) = haulride(&[
        "calibrate",
        "--targets",
        t,
        "--out",
        whole.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("| target | measured | before"), "{out}");
    assert!(out.contains("cabin.c_c_ns_per_m"), "{out}");
    assert!(out.contains("Condition number"), "{out}");
    for f in [
        "calibrated.toml",
        "residuals.md",
        "residuals.csv",
        "parameters.md",
        "identifiability.md",
        "result.json",
    ] {
        assert!(whole.join(f).is_file(), "{f}");
    }

    let parted = fresh_dir("calib-parted");
    let p = parted.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "calibrate",
        "--targets",
        t,
        "--out",
        p,
        "--quiet",
        "--stop-after",
        "2",
    ]);
    assert_eq!(code, 130, "{err}");
    assert!(err.contains("--resume"), "{err}");
    assert!(!parted.join("result.json").exists());
    let (code, _, err) = haulride(&["calibrate", "--resume", p, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        read(&whole.join("residuals.csv")),
        read(&parted.join("residuals.csv"))
    );
    assert_eq!(
        read(&whole.join("calibrated.toml")),
        read(&parted.join("calibrated.toml"))
    );
}

#[test]
fn a_bad_target_file_is_a_clear_error() {
    let tmp = empty_dir("calib-bad");
    let targets = tmp.join("bad.toml");
    std::fs::write(
        &targets,
        SMALL.replace("value = 1.0", "value = 1.0\nweight = 0.0"),
    )
    .unwrap();
    let (code, _, err) = haulride(&[
        "calibrate",
        "--targets",
        targets.to_str().unwrap(),
        "--out",
        tmp.join("out").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("bad.toml") && err.contains("weight") && err.contains("greater than 0"),
        "{err}"
    );
    let (code, _, err) = haulride(&["calibrate", "--resume", "/no/such/dir"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("checkpoint.json"), "{err}");
}
