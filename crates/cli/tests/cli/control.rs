//! `optimize --control`: controlled struts tuned with the eight strut
//! values end to end (key points with their controllers and held-out
//! summaries, design files that `evaluate` takes and that evaluate to
//! their rows), resume and thread count, the power limit of the active
//! strut, and the options' misuse.

use super::common::{empty_dir, haulride, json, read, two_short_roads};
use std::path::{Path, PathBuf};

/// `optimize --scenarios SC` with `args`, into `dir/name`.
fn optimize(dir: &Path, sc: &str, name: &str, args: &[&str]) -> (i32, String, PathBuf) {
    let out = dir.join(name);
    let o = out.display().to_string();
    let mut a = vec![
        "optimize",
        "--scenarios",
        sc,
        "--holdout-seeds",
        "31-32",
        "--seed",
        "3",
        "--quiet",
        "--out",
        &o,
    ];
    a.extend(args);
    let (code, _, err) = haulride(&a);
    (code, err, out)
}

/// The rows of a CSV file as maps from column to text.
fn csv_rows(p: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let text = read(p);
    let mut lines = text.lines();
    let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            head.iter()
                .cloned()
                .zip(l.split(',').map(String::from))
                .collect()
        })
        .collect()
}

#[test]
fn a_semi_active_run_resumes_ignores_threads_and_its_design_files_evaluate_to_their_rows() {
    let dir = empty_dir("control-semi");
    let sc = two_short_roads(&dir);
    let base = ["--control", "semi-active", "--pop", "16", "--gens", "3"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> { [&base[..], extra].concat() };
    let (code, err, full) = optimize(&dir, &sc, "full", &with(&["--threads", "2"]));
    assert_eq!(code, 0, "{err}");
    let (code, err, one) = optimize(&dir, &sc, "one", &with(&["--threads", "1"]));
    assert_eq!(code, 0, "{err}");
    let (code, err, part) = optimize(&dir, &sc, "part", &with(&["--stop-after-gen", "2"]));
    assert_eq!(code, 130, "{err}");
    // A contradicting --control is refused, naming both kinds.
    let p = part.display().to_string();
    let (code, _, err) = haulride(&["optimize", "--resume", &p, "--control", "active", "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--control") && err.contains("active") && err.contains("semi-active"),
        "{err}"
    );
    let (code, _, err) = haulride(&["optimize", "--resume", &p, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "pareto.csv",
        "evaluations.csv",
        "keypoints.json",
        "keypoints.md",
        "O.json",
    ] {
        let a = read(&full.join(f));
        assert_eq!(a, read(&part.join(f)), "{f} differs after resume");
        assert_eq!(a, read(&one.join(f)), "{f} differs with one thread");
    }
    // The columns carry the controller and the constraints' values.
    let rows = csv_rows(&full.join("pareto.csv"));
    assert!(!rows.is_empty());
    for key in [
        "beta_sky_f_per_s",
        "valve_max_r_mm",
        "tyre_liftoff_s_per_road",
        "mean_power_kw",
    ] {
        assert!(rows[0].contains_key(key), "{key}");
    }
    // Every key point carries its controller and held-out summary.
    let k = json(&read(&full.join("keypoints.json")));
    for p in ["O", "A", "B", "C"] {
        assert_eq!(k[p]["control"]["kind"], "semi-active", "{p}");
        let h = &k[p]["holdout"];
        assert_eq!(h["seeds"], serde_json::json!([31, 32]), "{p}");
        assert!(h["control"]["tyre_liftoff_s"]["mean"].is_number(), "{p}");
        assert_eq!(k[p]["training"]["seeds"], serde_json::json!([1, 2]));
    }
    assert!(k["R"]["holdout"].get("control").is_none(), "R is passive");
    // O.json is a design file: evaluate takes it on the training roads and
    // gives the optimiser's values for its row.
    let o_file = full.join("O.json").display().to_string();
    let (code, out, err) = haulride(&[
        "evaluate",
        "--design",
        &o_file,
        "--scenarios",
        &sc,
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let e = json(&out);
    assert_eq!(e["control"]["kind"], "semi-active");
    for key in [
        "cabin_accel_rms_mps2",
        "chassis_roll_rms_deg",
        "chassis_pitch_rms_deg",
        "stroke_max_front_mm",
        "stroke_min_rear_mm",
        "tyre_liftoff_s_per_road",
    ] {
        assert_eq!(e[key], k["O"][key], "{key}");
    }
    assert_eq!(e["feasible"], true);
    let o_row = rows
        .iter()
        .find(|r| {
            r["cabin_accel_rms_mps2"].parse::<f64>().unwrap()
                == k["O"]["cabin_accel_rms_mps2"].as_f64().unwrap()
        })
        .expect("O is a row of pareto.csv");
    assert_eq!(
        o_row["tyre_liftoff_s_per_road"].parse::<f64>().unwrap(),
        e["tyre_liftoff_s_per_road"].as_f64().unwrap()
    );
    // The text form names the controller.
    let (code, out, err) = haulride(&["evaluate", "--design", &o_file, "--scenarios", &sc]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("semi-active struts") && out.contains("tyre lift-off"),
        "{out}"
    );
}

#[test]
fn every_feasible_active_row_keeps_the_power_limit() {
    let dir = empty_dir("control-active");
    let sc = two_short_roads(&dir);
    let (code, err, out) = optimize(
        &dir,
        &sc,
        "active",
        &[
            "--control",
            "active",
            "--max-power-kw",
            "9",
            "--pop",
            "16",
            "--gens",
            "3",
        ],
    );
    assert_eq!(code, 0, "{err}");
    // Every row above the limit is infeasible, by at least its excess
    // (1 mm of violation per kW), so no feasible row passes it.
    let rows = csv_rows(&out.join("evaluations.csv"));
    let (mut under, mut over) = (0, 0);
    for r in &rows {
        let Ok(power) = r["mean_power_kw"].parse::<f64>() else {
            continue;
        };
        let violation: f64 = r["violation"].parse().unwrap();
        if power > 9.0 {
            over += 1;
            assert_eq!(r["feasible"], "0", "a feasible row at {power} kW");
            assert!(violation >= (power - 9.0) * 1e-3, "{power} kW: {violation}");
        } else if power > 0.0 {
            under += 1;
        }
    }
    assert!(
        over > 0 && under > 0,
        "the limit splits no rows: {over} over, {under} under"
    );
    // The power as a fourth objective: a column of pareto.csv's objectives.
    let (code, err, out) = optimize(
        &dir,
        &sc,
        "objective",
        &[
            "--control",
            "active",
            "--power-objective",
            "--pop",
            "8",
            "--gens",
            "2",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let head = read(&out.join("evaluations.csv"));
    let head = head.lines().next().unwrap();
    assert!(
        head.contains("chassis_pitch_rms_deg,mean_power_kw,stroke_max_front_mm"),
        "{head}"
    );
}

#[test]
fn control_options_are_checked() {
    let dir = empty_dir("control-misuse");
    let sc = two_short_roads(&dir);
    let bad: [(&[&str], &str); 7] = [
        (&["--control", "full"], "passive, semi-active or active"),
        (
            &["--control", "semi-active", "--max-power-kw", "30"],
            "active only",
        ),
        (
            &["--control", "semi-active", "--power-objective"],
            "active only",
        ),
        (&["--control", "active", "--max-power-kw", "0"], "above 0"),
        (&["--control", "active", "--max-power-kw", "nan"], "above 0"),
        (&["--power-objective"], "controlled struts only"),
        (
            &[
                "--control",
                "active",
                "--passive-keypoints",
                "/nonexistent/keypoints.json",
            ],
            "/nonexistent/keypoints.json",
        ),
    ];
    for (i, (args, says)) in bad.iter().enumerate() {
        let name = format!("bad{i}");
        let mut a = args.to_vec();
        a.extend(["--pop", "8", "--gens", "2"]);
        let (code, err, _) = optimize(&dir, &sc, &name, &a);
        assert_ne!(code, 0, "{args:?} accepted");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    // A file without point O is named.
    let not_keypoints = dir.join("not-keypoints.json");
    std::fs::write(&not_keypoints, "{\"R\": {}}").unwrap();
    let f = not_keypoints.display().to_string();
    let (code, err, _) = optimize(
        &dir,
        &sc,
        "bad-o",
        &[
            "--control",
            "active",
            "--passive-keypoints",
            &f,
            "--pop",
            "8",
            "--gens",
            "2",
        ],
    );
    assert_ne!(code, 0, "{err}");
    assert!(
        err.contains("not-keypoints.json") && err.contains("point O"),
        "{err}"
    );
    // No struts to control in a test problem.
    let zdt = dir.join("zdt").display().to_string();
    let (code, _, err) = haulride(&[
        "optimize",
        "--problem",
        "zdt1",
        "--control",
        "active",
        "--out",
        &zdt,
        "--quiet",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--control"), "{err}");
}

/// A design file with a `control` block runs its controller in `sweep`
/// (`--designs FILE` and `--design FILE` alike), as in `simulate`: the
/// same struts without the block give another a_w.
#[test]
fn sweep_runs_a_design_files_controller() {
    let dir = empty_dir("control-sweep");
    let struts = r#""P_g0f_kpa": 2700.0, "D_dvf_mm": 6.0, "D_dvr_mm": 7.0"#;
    let passive = dir.join("passive.json");
    std::fs::write(&passive, format!("{{{struts}}}")).unwrap();
    let semi = dir.join("semi.json");
    std::fs::write(
        &semi,
        format!(
            r#"{{{struts}, "control": {{"kind": "semi-active", "law": {{"beta_sky": [40.0, 40.0]}}}}}}"#
        ),
    )
    .unwrap();
    let hours = |name: &str, args: &[&str]| -> Vec<f64> {
        let out = dir.join(name);
        let mut all = vec![
            "sweep",
            "--classes",
            "D",
            "--speeds-kmh",
            "20",
            "--loads",
            "empty",
            "--seeds",
            "1",
            "--duration-s",
            "20",
            "--quiet",
            "--json",
            "--force",
            "--out",
        ];
        let o = out.display().to_string();
        all.push(&o);
        all.extend_from_slice(args);
        let (code, stdout, err) = haulride(&all);
        assert_eq!(code, 0, "{err}");
        json(&stdout)["cells"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["a_w_mps2"].as_f64().unwrap())
            .collect()
    };
    let (p, s) = (passive.display().to_string(), semi.display().to_string());
    let both = hours("both", &["--designs", &format!("{p},{s}")]);
    assert_eq!(both.len(), 2);
    assert_ne!(both[0], both[1], "the controller changes the ride");
    // `--design FILE` makes the same truck as `--designs FILE`.
    let via_truck = hours("via-truck", &["--designs", "R", "--design", &s]);
    assert_eq!(via_truck, vec![both[1]]);
    let _ = std::fs::remove_dir_all(dir);
}
