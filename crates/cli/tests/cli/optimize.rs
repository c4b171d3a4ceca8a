//! `haulride optimize` and `evaluate` end to end: output files and their
//! columns, the key points, R equal to `evaluate`, resume after an
//! interruption giving exactly the uninterrupted result, and infeasible
//! designs handled without a crash.

use crate::common::{haulride, read};

fn temp_dir(name: &str) -> std::path::PathBuf {
    crate::common::fresh_dir(&format!("opt-{name}"))
}

#[test]
fn suspension_run_writes_every_output_and_r_equals_evaluate() {
    let dir = temp_dir("susp");
    let d = dir.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "optimize", "--pop", "8", "--gens", "2", "--out", d, "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let pareto = read(&dir.join("pareto.csv"));
    assert_eq!(
        pareto.lines().next().unwrap(),
        "P_g0f_kpa,P_g0r_kpa,V_g0f_l,V_g0r_l,D_ballf_mm,D_ballr_mm,D_dvf_mm,D_dvr_mm,\
         cabin_accel_rms_mps2,chassis_roll_rms_deg,chassis_pitch_rms_deg,stroke_max_front_mm,\
         stroke_max_rear_mm,stroke_min_front_mm,stroke_min_rear_mm"
    );
    let evals = read(&dir.join("evaluations.csv"));
    assert_eq!(
        evals.lines().count(),
        1 + 16,
        "8 x 2 evaluations and a header"
    );
    assert!(evals
        .lines()
        .next()
        .unwrap()
        .starts_with("generation,P_g0f_kpa"));
    let history = read(&dir.join("history.csv"));
    assert_eq!(history.lines().count(), 3);
    let k: serde_json::Value = serde_json::from_str(&read(&dir.join("keypoints.json"))).unwrap();
    for p in ["R", "E", "O", "A", "B", "C"] {
        assert!(k[p]["cabin_accel_rms_mps2"].is_number(), "{p}");
    }
    assert!(k["E"]["P_g0f_kpa"].is_null(), "E carries only objectives");
    assert_eq!(k["R"]["P_g0f_kpa"].as_f64(), Some(2600.0));
    let md = read(&dir.join("keypoints.md"));
    assert!(md.contains("Point O") && md.contains("paper's Table 4"));
    // R in keypoints.json is exactly what `evaluate` reports for R.
    let (code, out, err) = haulride(&["evaluate", "--json"]);
    assert_eq!(code, 0, "{err}");
    let e: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "cabin_accel_rms_mps2",
        "chassis_roll_rms_deg",
        "chassis_pitch_rms_deg",
        "stroke_max_front_mm",
    ] {
        assert_eq!(e[key], k["R"][key], "{key}");
    }
    // The key points are members of the front (E is their minimum).
    let e_acc = k["E"]["cabin_accel_rms_mps2"].as_f64().unwrap();
    assert_eq!(k["A"]["cabin_accel_rms_mps2"].as_f64().unwrap(), e_acc);
    let _ = std::fs::remove_dir_all(dir);
}

fn interrupted_equals_uninterrupted(problem: &str, pop: &str, gens: &str, stop: &str) {
    interrupted_equals_uninterrupted_with(problem, pop, gens, stop, "nsga2");
}

fn interrupted_equals_uninterrupted_with(
    problem: &str,
    pop: &str,
    gens: &str,
    stop: &str,
    algorithm: &str,
) {
    resumed_run_matches(problem, pop, gens, stop, algorithm, &[]);
}

/// A run stopped after generation `stop` and resumed writes the same
/// front and archive as the run without a stop; `extra` options are given
/// to both (not to the resume).
fn resumed_run_matches(
    problem: &str,
    pop: &str,
    gens: &str,
    stop: &str,
    algorithm: &str,
    extra: &[&str],
) {
    let label = if extra.is_empty() { "" } else { "-extra" };
    let full = temp_dir(&format!("{problem}-{algorithm}{label}-full"));
    let part = temp_dir(&format!("{problem}-{algorithm}{label}-part"));
    let mut base = vec![
        "optimize",
        "--problem",
        problem,
        "--pop",
        pop,
        "--gens",
        gens,
        "--seed",
        "7",
        "--algorithm",
        algorithm,
        "--quiet",
    ];
    base.extend_from_slice(extra);
    let mut a: Vec<&str> = base.to_vec();
    a.extend(["--out", full.to_str().unwrap()]);
    let (code, _, err) = haulride(&a);
    assert_eq!(code, 0, "{err}");
    let mut b: Vec<&str> = base.to_vec();
    b.extend(["--out", part.to_str().unwrap(), "--stop-after-gen", stop]);
    let (code, _, err) = haulride(&b);
    assert_eq!(code, 130, "an interrupted run exits with 130: {err}");
    assert!(err.contains("--resume"), "{err}");
    let hist = read(&part.join("history.csv"));
    assert_eq!(hist.lines().count() - 1, stop.parse::<usize>().unwrap());
    let (code, _, err) = haulride(&["optimize", "--resume", part.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, 0, "{err}");
    for f in ["pareto.csv", "evaluations.csv"] {
        assert_eq!(
            read(&full.join(f)),
            read(&part.join(f)),
            "{problem}: {f} differs after resume"
        );
    }
    let run: serde_json::Value = serde_json::from_str(&read(&part.join("run.json"))).unwrap();
    if extra.contains(&"--surrogate") {
        assert_eq!(run["algorithm"], "nsga2-surrogate");
        let evaluations = run["evaluations"].as_u64().unwrap();
        assert_eq!(run["surrogate"]["simulations"].as_u64(), Some(evaluations));
        let archived = read(&part.join("evaluations.csv")).lines().count() as u64 - 1;
        assert_eq!(archived, evaluations);
        assert!(run["surrogate"]["predicted"].as_u64().unwrap() > evaluations);
    } else {
        assert_eq!(run["algorithm"], algorithm);
    }
    let _ = std::fs::remove_dir_all(full);
    let _ = std::fs::remove_dir_all(part);
}

#[test]
fn resume_after_interruption_gives_the_uninterrupted_front() {
    interrupted_equals_uninterrupted("zdt1", "20", "30", "12");
    interrupted_equals_uninterrupted("tnk", "20", "10", "4");
}

#[test]
fn nsga3_resumes_to_the_uninterrupted_front() {
    interrupted_equals_uninterrupted_with("dtlz2", "20", "12", "5", "nsga3");
    interrupted_equals_uninterrupted_with("suspension", "8", "3", "2", "nsga3");
    let (code, _, err) = haulride(&["optimize", "--problem", "zdt1", "--algorithm", "moead"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("moead") && err.contains("nsga3"), "{err}");
}

#[test]
fn surrogate_runs_resume_to_the_uninterrupted_front() {
    let batch = ["--surrogate", "--surrogate-batch", "5"];
    resumed_run_matches("zdt1", "20", "10", "4", "nsga2", &batch);
    resumed_run_matches("suspension", "8", "3", "2", "nsga2", &batch[..1]);
    // A plain run is not continued with the surrogate, nor a surrogate
    // run with another batch.
    for (extra, flag) in [
        (vec!["--surrogate"], "--surrogate"),
        (
            vec!["--surrogate", "--surrogate-batch", "6"],
            "--surrogate-batch",
        ),
    ] {
        let dir = temp_dir("surrogate-resume-misuse");
        let mut args = vec![
            "optimize",
            "--problem",
            "zdt1",
            "--pop",
            "20",
            "--gens",
            "6",
        ];
        args.extend([
            "--quiet",
            "--stop-after-gen",
            "2",
            "--out",
            dir.to_str().unwrap(),
        ]);
        if extra.len() > 1 {
            args.extend(["--surrogate", "--surrogate-batch", "5"]);
        }
        let (code, _, err) = haulride(&args);
        assert_eq!(code, 130, "{err}");
        let mut again = vec!["optimize", "--resume", dir.to_str().unwrap(), "--quiet"];
        again.extend(extra);
        let (code, _, err) = haulride(&again);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(&format!("`{flag}`")), "{err}");
        let _ = std::fs::remove_dir_all(dir);
    }
    // Surrogate options must fit the population and the algorithm.
    for (extra, flag) in [
        (
            vec!["--surrogate", "--surrogate-batch", "21"],
            "--surrogate-batch",
        ),
        (
            vec!["--surrogate", "--surrogate-candidates", "0"],
            "--surrogate-candidates",
        ),
        (vec!["--surrogate", "--algorithm", "nsga3"], "--algorithm"),
    ] {
        let dir = temp_dir("surrogate-misuse");
        let mut args = vec!["optimize", "--problem", "zdt1", "--pop", "20", "--quiet"];
        args.extend(extra);
        args.extend(["--out", dir.to_str().unwrap()]);
        let (code, _, err) = haulride(&args);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(flag) && !err.contains("panicked"), "{err}");
        assert!(!dir.join("run.json").exists());
        let _ = std::fs::remove_dir_all(dir);
    }
}

#[test]
fn suspension_resume_gives_the_uninterrupted_front() {
    interrupted_equals_uninterrupted("suspension", "8", "3", "2");
}

#[test]
fn test_problems_write_generic_columns_and_igd() {
    let dir = temp_dir("zdt1");
    let d = dir.to_str().unwrap();
    let (code, out, err) = haulride(&[
        "optimize",
        "--problem",
        "zdt1",
        "--pop",
        "40",
        "--gens",
        "250",
        "--out",
        d,
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["igd"].as_f64().unwrap() < 0.05, "{}", v["igd"]);
    let header = read(&dir.join("pareto.csv"))
        .lines()
        .next()
        .unwrap()
        .to_string();
    assert!(
        header.starts_with("x1,x2,") && header.ends_with("x30,f1,f2"),
        "{header}"
    );
    let (code, _, err) = haulride(&["optimize", "--problem", "zdt9"]);
    assert_eq!(code, 2);
    assert!(err.contains("zdt9") && err.contains("dtlz2"), "{err}");
    let (code, _, err) = haulride(&["optimize", "--resume", "/no/such/dir"]);
    assert_eq!(code, 2);
    assert!(err.contains("/no/such/dir/checkpoint.json"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

/// `--cabin-objective a_v`: objective 1 is the three-axis seat vector sum,
/// for the optimiser and `evaluate` alike, and the checkpoint keeps it.
#[test]
fn optimize_with_the_a_v_cabin_objective() {
    let dir = temp_dir("a-v");
    let d = dir.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "optimize",
        "--pop",
        "8",
        "--gens",
        "2",
        "--cabin-objective",
        "a_v",
        "--out",
        d,
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let k: serde_json::Value = serde_json::from_str(&read(&dir.join("keypoints.json"))).unwrap();
    let md = read(&dir.join("keypoints.md"));
    assert!(md.contains("`--cabin-objective a_v`"), "{md}");
    let cp: serde_json::Value = serde_json::from_str(&read(&dir.join("checkpoint.json"))).unwrap();
    assert_eq!(cp["context"]["scenario"]["cabin_objective"], "a_v");
    let evaluate = |objective: &str| -> serde_json::Value {
        let (code, out, err) = haulride(&["evaluate", "--cabin-objective", objective, "--json"]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    let a_v = evaluate("a_v");
    assert_eq!(a_v["cabin_accel_rms_mps2"], k["R"]["cabin_accel_rms_mps2"]);
    // The seat's Wk-weighted vertical axis alone is less than a_v.
    let wk = evaluate("weighted");
    assert!(
        a_v["cabin_accel_rms_mps2"].as_f64().unwrap()
            > wk["cabin_accel_rms_mps2"].as_f64().unwrap()
    );
    // Roll and pitch do not depend on objective 1's definition.
    assert_eq!(a_v["chassis_roll_rms_deg"], wk["chassis_roll_rms_deg"]);
    let (code, _, err) = haulride(&["evaluate", "--cabin-objective", "vector"]);
    assert_eq!(code, 2);
    assert!(err.contains("a_v"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

/// `--cabin-objective seat-aw`: objective 1 is the `Wk` a_w at the pan of
/// the truck's suspended seat, for the optimiser and `evaluate` alike, the
/// checkpoint keeps it; a truck file without `[seat]` and controlled
/// struts are refused with the file, the section and the flag named.
#[test]
fn optimize_with_the_seat_pan_objective() {
    let dir = temp_dir("seat-aw");
    let d = dir.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "optimize",
        "--pop",
        "8",
        "--gens",
        "2",
        "--cabin-objective",
        "seat-aw",
        "--holdout-front",
        "0",
        "--out",
        d,
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let k: serde_json::Value = serde_json::from_str(&read(&dir.join("keypoints.json"))).unwrap();
    let md = read(&dir.join("keypoints.md"));
    assert!(md.contains("`--cabin-objective seat-aw`"), "{md}");
    let cp: serde_json::Value = serde_json::from_str(&read(&dir.join("checkpoint.json"))).unwrap();
    assert_eq!(cp["context"]["scenario"]["cabin_objective"], "seat-aw");
    let evaluate = |objective: &str| -> serde_json::Value {
        let (code, out, err) = haulride(&["evaluate", "--cabin-objective", objective, "--json"]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    let pan = evaluate("seat-aw");
    assert_eq!(pan["cabin_accel_rms_mps2"], k["R"]["cabin_accel_rms_mps2"]);
    // The seat moves objective 1 away from the floor's a_w; the chassis
    // objectives do not depend on it.
    let floor = evaluate("weighted");
    let (p, f) = (
        pan["cabin_accel_rms_mps2"].as_f64().unwrap(),
        floor["cabin_accel_rms_mps2"].as_f64().unwrap(),
    );
    assert!((p / f - 1.0).abs() > 0.02, "pan {p} vs floor {f}");
    assert_eq!(pan["chassis_roll_rms_deg"], floor["chassis_roll_rms_deg"]);
    // A truck file without a seat.
    let preset =
        read(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/cat775.toml"));
    let start = preset.find("\n[seat]").unwrap();
    let end = start + 1 + preset[start + 1..].find("\n[").unwrap();
    let seatless = dir.join("seatless.toml");
    std::fs::write(&seatless, format!("{}{}", &preset[..start], &preset[end..])).unwrap();
    let s = seatless.to_str().unwrap();
    for cmd in ["optimize", "evaluate"] {
        let out = dir.join(format!("seatless-{cmd}"));
        let (code, _, err) = haulride(
            &[
                cmd,
                "--truck",
                s,
                "--cabin-objective",
                "seat-aw",
                "--pop",
                "8",
                "--gens",
                "2",
                "--out",
                out.to_str().unwrap(),
            ]
            .into_iter()
            .take(if cmd == "evaluate" { 5 } else { 11 })
            .collect::<Vec<_>>(),
        );
        assert_ne!(code, 0, "{cmd}");
        assert!(
            err.contains(s) && err.contains("[seat]") && err.contains("seat-aw"),
            "{cmd}: {err}"
        );
    }
    // The floor's objectives need no seat.
    let (code, _, err) = haulride(&["evaluate", "--truck", s, "--cabin-objective", "weighted"]);
    assert_eq!(code, 0, "{err}");
    // Controlled struts are tuned on the unweighted cabin r.m.s. only.
    let (code, _, err) = haulride(&[
        "optimize",
        "--control",
        "semi-active",
        "--cabin-objective",
        "seat-aw",
        "--pop",
        "8",
        "--gens",
        "2",
        "--out",
        dir.join("controlled").to_str().unwrap(),
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("--cabin-objective") && err.contains("seat-aw"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
