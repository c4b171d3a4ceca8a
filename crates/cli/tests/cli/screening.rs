//! `optimize --screen-step-ms`: the search at a coarser step, every
//! reported number from runs at the scenarios' own step. The confirmed
//! front's rows equal `evaluate --design` of the same designs to the bit,
//! the files do not depend on the thread count, a resumed run keeps its
//! step and refuses another, and a step outside 1-2.5 ms is refused.

use crate::common::{empty_dir, haulride, json, read, two_short_roads};
use serde_json::json;
use std::path::Path;

/// `optimize` on the short scenarios (population 8, 3 generations) into
/// `dir/name` with `extra` options; returns (code, stderr, folder).
fn run(dir: &Path, sc: &str, name: &str, extra: &[&str]) -> (i32, String, std::path::PathBuf) {
    let out = dir.join(name);
    let o = out.display().to_string();
    let mut a = vec![
        "optimize",
        "--scenarios",
        sc,
        "--pop",
        "8",
        "--gens",
        "3",
        "--seed",
        "3",
        "--holdout-seeds",
        "31-32",
        "--quiet",
        "--out",
        &o,
    ];
    a.extend(extra);
    let (code, _, err) = haulride(&a);
    (code, err, out)
}

fn csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn screened_rows_are_the_scenarios_step_runs_to_the_bit() {
    let dir = empty_dir("screening-rows");
    let sc = two_short_roads(&dir);
    let (code, err, two) = run(
        &dir,
        &sc,
        "two",
        &["--screen-step-ms", "2.5", "--threads", "2"],
    );
    assert_eq!(code, 0, "{err}");
    let (code, err, one) = run(
        &dir,
        &sc,
        "one",
        &["--screen-step-ms", "2.5", "--threads", "1"],
    );
    assert_eq!(code, 0, "{err}");
    for f in [
        "pareto.csv",
        "confirmed.csv",
        "evaluations.csv",
        "keypoints.json",
    ] {
        assert_eq!(
            read(&two.join(f)),
            read(&one.join(f)),
            "{f} differs with one thread"
        );
    }
    let run_json = json(&read(&two.join("run.json")));
    let s = &run_json["screening"];
    assert_eq!(s["step_ms"], 2.5);
    assert_eq!(s["confirmed_designs"], 8);
    let (header, pareto) = csv(&read(&two.join("pareto.csv")));
    assert!(!pareto.is_empty(), "a feasible front");
    assert_eq!(s["confirmed_front"], pareto.len());
    assert_eq!(run_json["front_size"], pareto.len());
    // Every confirmed run is in confirmed.csv; the front's rows are among
    // them.
    let (_, confirmed) = csv(&read(&two.join("confirmed.csv")));
    assert_eq!(confirmed.len(), 8);
    // Each front row is what `evaluate --design` gives at the scenarios'
    // step: the mean of the two roads' objectives, the extreme strokes.
    for row in &pareto {
        let mut design = serde_json::Map::new();
        for (k, v) in header.iter().zip(row).take(8) {
            design.insert(k.clone(), json!(v.parse::<f64>().unwrap()));
        }
        let f = dir.join("design.json");
        std::fs::write(&f, serde_json::Value::Object(design).to_string()).unwrap();
        let (code, out, err) = haulride(&[
            "evaluate",
            "--scenarios",
            &sc,
            "--design",
            f.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let e = json(&out);
        let rows = e["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 2);
        let value = |name: &str| -> f64 {
            let i = header.iter().position(|h| h == name).unwrap();
            row[i].parse().unwrap()
        };
        let at = |r: usize, k: &str| rows[r][k].as_f64().unwrap();
        for k in [
            "cabin_accel_rms_mps2",
            "chassis_roll_rms_deg",
            "chassis_pitch_rms_deg",
        ] {
            let mean = (at(0, k) + at(1, k)) / 2.0;
            assert_eq!(value(k).to_bits(), mean.to_bits(), "{k} of {row:?}");
        }
        for (k, max) in [
            ("stroke_max_front_mm", true),
            ("stroke_max_rear_mm", true),
            ("stroke_min_front_mm", false),
            ("stroke_min_rear_mm", false),
        ] {
            let v = if max {
                at(0, k).max(at(1, k))
            } else {
                at(0, k).min(at(1, k))
            };
            assert_eq!(value(k).to_bits(), v.to_bits(), "{k} of {row:?}");
        }
        assert!(rows.iter().all(|r| r["feasible"] == true), "{out}");
        // The confirmed row of this design carries the same values, and
        // says it is feasible.
        let found = confirmed
            .iter()
            .find(|c| c[1..1 + row.len()] == row[..])
            .unwrap_or_else(|| panic!("{row:?} not in confirmed.csv"));
        assert_eq!(found.last().map(String::as_str), Some("1"));
    }
    // Key point O is a member of the confirmed front.
    let k = json(&read(&two.join("keypoints.json")));
    let o_cabin = k["O"]["cabin_accel_rms_mps2"].as_f64().unwrap();
    let i = header
        .iter()
        .position(|h| h == "cabin_accel_rms_mps2")
        .unwrap();
    assert!(
        pareto
            .iter()
            .any(|r| r[i].parse::<f64>().unwrap() == o_cabin),
        "O {o_cabin} is not a confirmed front member"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_step_of_one_ms_is_the_plain_run_and_resume_keeps_the_step() {
    let dir = empty_dir("screening-resume");
    let sc = two_short_roads(&dir);
    let (code, err, plain) = run(&dir, &sc, "plain", &[]);
    assert_eq!(code, 0, "{err}");
    let (code, err, off) = run(&dir, &sc, "off", &["--screen-step-ms", "1"]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "pareto.csv",
        "evaluations.csv",
        "keypoints.json",
        "keypoints.md",
    ] {
        assert_eq!(
            read(&plain.join(f)),
            read(&off.join(f)),
            "{f}: 1 ms is no screening"
        );
    }
    assert!(json(&read(&plain.join("run.json")))
        .get("screening")
        .is_none());
    assert!(!plain.join("confirmed.csv").exists());

    let (code, err, full) = run(&dir, &sc, "full", &["--screen-step-ms", "2"]);
    assert_eq!(code, 0, "{err}");
    let (code, err, part) = run(
        &dir,
        &sc,
        "part",
        &["--screen-step-ms", "2", "--stop-after-gen", "2"],
    );
    assert_eq!(code, 130, "{err}");
    let p = part.display().to_string();
    for other in ["2.5", "1"] {
        let (code, _, err) = haulride(&["optimize", "--resume", &p, "--screen-step-ms", other]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains("--screen-step-ms") && err.contains(other) && err.contains("2"),
            "{err}"
        );
    }
    let (code, _, err) = haulride(&["optimize", "--resume", &p, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "pareto.csv",
        "confirmed.csv",
        "evaluations.csv",
        "keypoints.json",
    ] {
        assert_eq!(
            read(&full.join(f)),
            read(&part.join(f)),
            "{f} differs after resume"
        );
    }
    assert_eq!(
        json(&read(&part.join("run.json")))["screening"]["step_ms"],
        2.0
    );
    // A plain run's resume refuses a screening step.
    let (code, _, err) = haulride(&[
        "optimize",
        "--resume",
        plain.to_str().unwrap(),
        "--screen-step-ms",
        "2",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--screen-step-ms 1"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_step_outside_the_range_is_refused() {
    for (cmd, bad) in [("optimize", "5"), ("optimize", "0.5"), ("study", "2.6")] {
        let (code, _, err) = haulride(&[cmd, "--screen-step-ms", bad]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains("--screen-step-ms")
                && err.contains(bad)
                && err.contains("from 1 ms (no screening) to 2.5 ms"),
            "{err}"
        );
    }
    let dir = empty_dir("screening-refused");
    let out = |n: &str| dir.join(n).display().to_string();
    let (code, _, err) = haulride(&[
        "optimize",
        "--problem",
        "zdt1",
        "--screen-step-ms",
        "2",
        "--out",
        &out("zdt1"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("suspension problem only"), "{err}");
    let (code, _, err) = haulride(&[
        "optimize",
        "--control",
        "semi-active",
        "--screen-step-ms",
        "2",
        "--pop",
        "8",
        "--gens",
        "2",
        "--out",
        &out("control"),
    ]);
    assert_ne!(code, 0, "{err}");
    assert!(
        err.contains("--screen-step-ms") && err.contains("passive struts only"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
