//! Multi-scenario runs from the command line: `evaluate --road-seeds` rows
//! against single-road runs, a robust optimisation resumed byte for byte and
//! independent of the thread count, `eval-batch`, and the held-out objects
//! of `keypoints.json`.

use crate::common::{empty_dir, fresh_dir, haulride, json, read, two_short_roads};

#[test]
fn evaluate_road_seeds_rows_equal_single_road_runs() {
    let (code, out, err) = haulride(&["evaluate", "--road-seeds", "3,5", "--json"]);
    assert_eq!(code, 0, "{err}");
    let many = json(&out);
    let rows = many["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for (row, seed) in rows.iter().zip([3, 5]) {
        assert_eq!(row["road_seed"], seed);
        let (code, out, err) = haulride(&["evaluate", "--road-seed", &seed.to_string(), "--json"]);
        assert_eq!(code, 0, "{err}");
        let one = json(&out);
        for k in [
            "cabin_accel_rms_mps2",
            "chassis_roll_rms_deg",
            "chassis_pitch_rms_deg",
            "stroke_max_front_mm",
            "stroke_max_rear_mm",
            "stroke_min_front_mm",
            "stroke_min_rear_mm",
            "violation_m",
            "feasible",
        ] {
            assert_eq!(row[k], one[k], "seed {seed}: {k}");
        }
    }
    let s = &many["summary"];
    assert_eq!(s["scenarios"], 2);
    let mean = (rows[0]["cabin_accel_rms_mps2"].as_f64().unwrap()
        + rows[1]["cabin_accel_rms_mps2"].as_f64().unwrap())
        / 2.0;
    assert!((s["cabin_accel_rms_mps2"]["mean"].as_f64().unwrap() - mean).abs() < 1e-12);
    // The text form prints one row per road and the summary.
    let (code, out, err) = haulride(&["evaluate", "--road-seeds", "3,5"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("mean ± sd") && out.contains("stroke band"),
        "{out}"
    );
}

#[test]
fn robust_run_resumes_byte_for_byte_and_ignores_the_thread_count() {
    let dir = empty_dir("robust-resume");
    let sc = two_short_roads(&dir);
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let mut a = vec![
            "optimize",
            "--scenarios",
            &sc,
            "--pop",
            "8",
            "--gens",
            "3",
            "--seed",
            "7",
            "--holdout-seeds",
            "31-33",
            "--quiet",
        ];
        let o = out.display().to_string();
        a.extend(["--out", &o]);
        a.extend(extra);
        let (code, _, err) = haulride(&a);
        (code, err, out)
    };
    let (code, err, full) = run("full", &["--threads", "2"]);
    assert_eq!(code, 0, "{err}");
    let (code, err, one) = run("one-thread", &["--threads", "1"]);
    assert_eq!(code, 0, "{err}");
    let (code, err, part) = run("part", &["--stop-after-gen", "2"]);
    assert_eq!(code, 130, "{err}");
    let (code, _, err) = haulride(&["optimize", "--resume", part.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "pareto.csv",
        "evaluations.csv",
        "keypoints.json",
        "keypoints.md",
    ] {
        let a = read(&full.join(f));
        assert_eq!(a, read(&part.join(f)), "{f} differs after resume");
        assert_eq!(a, read(&one.join(f)), "{f} differs with one thread");
    }
    let k = json(&read(&full.join("keypoints.json")));
    for p in ["R", "O", "A", "B", "C"] {
        let h = &k[p]["holdout"];
        assert_eq!(h["seeds"], serde_json::json!([31, 32, 33]), "{p}");
        assert_eq!(h["per_scenario"].as_array().unwrap().len(), 3);
        assert_eq!(k[p]["training"]["seeds"], serde_json::json!([1, 2]));
        let f = h["feasible_fraction"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&f));
    }
    assert!(read(&full.join("keypoints.md")).contains("Held-out roads"));
    // Held-out seeds must differ from the training seeds.
    let o = dir.join("overlap").display().to_string();
    let (code, _, err) = haulride(&[
        "optimize",
        "--scenarios",
        &sc,
        "--holdout-seeds",
        "2-4",
        "--pop",
        "8",
        "--gens",
        "1",
        "--out",
        &o,
        "--quiet",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--holdout-seeds"), "{err}");
    let (code, _, err) = haulride(&["optimize", "--road-seeds", "3", "--aggregate", "cvar:1.5"]);
    assert_ne!(code, 0);
    assert!(err.contains("cvar"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

/// On the one road of `--road-seed` there is nothing to aggregate or race:
/// the options are refused instead of silently having no effect.
#[test]
fn aggregation_options_without_several_roads_are_refused() {
    let dir = fresh_dir("one-road-aggregate");
    let d = dir.to_str().unwrap();
    for args in [
        &[
            "optimize",
            "--aggregate",
            "worst",
            "--pop",
            "8",
            "--gens",
            "2",
            "--out",
            d,
        ][..],
        &[
            "optimize",
            "--no-racing",
            "--pop",
            "8",
            "--gens",
            "2",
            "--out",
            d,
        ][..],
    ] {
        let (code, _, err) = haulride(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("applies only to several scenarios"), "{err}");
        assert!(err.contains(args[1]), "{err}");
    }
}

#[test]
fn eval_batch_writes_one_row_per_design_and_names_bad_cells() {
    let dir = empty_dir("eval-batch");
    let sc = two_short_roads(&dir);
    let designs = dir.join("designs.csv");
    std::fs::write(
        &designs,
        "P_g0f_kpa,P_g0r_kpa,V_g0f_l,V_g0r_l,D_ballf_mm,D_ballr_mm,D_dvf_mm,D_dvr_mm,note\n\
         2600,1800,5.18,3.11,15.9,15.9,4.5,7.3,R\n\
         2994,1842,6.00,5.97,17.86,17.95,3.00,6.00,O\n",
    )
    .unwrap();
    let out = dir.join("results.csv");
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        designs.to_str().unwrap(),
        "--scenarios",
        &sc,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = read(&out);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(lines[0].starts_with("P_g0f_kpa,"));
    assert!(
        lines[0].ends_with("stroke_min_rear_mm,violation_m,outside_bounds,failure"),
        "{}",
        lines[0]
    );
    assert!(lines[1].starts_with("2600,1800,5.18,"));
    // A bad cell is named by file, line and column.
    std::fs::write(
        &designs,
        "P_g0f_kpa,P_g0r_kpa,V_g0f_l,V_g0r_l,D_ballf_mm,D_ballr_mm,D_dvf_mm,D_dvr_mm\n\
         2600,1800,5.18,3.11,15.9,15.9,4.5,7.3\n\
         2600,1800,five,3.11,15.9,15.9,4.5,7.3\n",
    )
    .unwrap();
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        designs.to_str().unwrap(),
        "--out",
        fresh_dir("eval-batch-bad").join("r.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("designs.csv") && err.contains("line 3") && err.contains("column 3"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

/// `--holdout-front N` re-runs N front designs on the held-out roads: they
/// are rows of `pareto.csv`, spread along the cabin objective (both ends
/// included), each with the held-out summary of the key points; the count
/// is kept by a resumed run, 0 writes none, too many are refused.
#[test]
fn holdout_front_reruns_front_designs_across_the_front() {
    let dir = empty_dir("holdout-front");
    let sc = two_short_roads(&dir);
    let run = |name: &str, extra: &[&str]| {
        let o = dir.join(name).display().to_string();
        let mut a = vec![
            "optimize",
            "--scenarios",
            &sc,
            "--pop",
            "12",
            "--gens",
            "2",
            "--holdout-seeds",
            "31-32",
            "--quiet",
            "--out",
            &o,
        ];
        a.extend(extra);
        let (code, _, err) = haulride(&a);
        (code, err, dir.join(name))
    };
    let (code, err, out) = run("three", &["--holdout-front", "3"]);
    assert_eq!(code, 0, "{err}");
    let k = json(&read(&out.join("keypoints.json")));
    let rows = k["front_holdout"].as_array().expect("front_holdout");
    let pareto = read(&out.join("pareto.csv"));
    let header: Vec<&str> = pareto.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let front: Vec<Vec<f64>> = pareto
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), front.len().min(3));
    let cabin = col("cabin_accel_rms_mps2");
    for row in rows {
        let h = &row["holdout"];
        assert_eq!(h["seeds"], serde_json::json!([31, 32]));
        assert_eq!(h["per_scenario"].as_array().unwrap().len(), 2);
        let on_front = front.iter().any(|f| {
            ["P_g0f_kpa", "V_g0r_l", "D_dvr_mm"]
                .iter()
                .all(|key| f[col(key)] == row[*key].as_f64().unwrap())
        });
        assert!(on_front, "{row} is not a row of pareto.csv");
    }
    if front.len() >= 3 {
        let lo = front.iter().map(|f| f[cabin]).fold(f64::INFINITY, f64::min);
        let hi = front
            .iter()
            .map(|f| f[cabin])
            .fold(f64::NEG_INFINITY, f64::max);
        let picked: Vec<f64> = rows
            .iter()
            .map(|r| {
                let x = r["P_g0f_kpa"].as_f64().unwrap();
                front.iter().find(|f| f[col("P_g0f_kpa")] == x).unwrap()[cabin]
            })
            .collect();
        assert!(picked.contains(&lo) && picked.contains(&hi), "{picked:?}");
    }
    // The count is stored with the run and kept on resume.
    let (code, err, part) = run("part", &["--holdout-front", "3", "--stop-after-gen", "1"]);
    assert_eq!(code, 130, "{err}");
    let (code, _, err) = haulride(&["optimize", "--resume", part.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        read(&part.join("keypoints.json")),
        read(&out.join("keypoints.json"))
    );
    let (code, err, none) = run("none", &["--holdout-front", "0"]);
    assert_eq!(code, 0, "{err}");
    assert!(json(&read(&none.join("keypoints.json")))
        .get("front_holdout")
        .is_none());
    let (code, err, _) = run("many", &["--holdout-front", "5000"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--holdout-front") && err.contains("1000"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
