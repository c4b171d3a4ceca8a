//! `optimize --seat`: the seat's natural frequency and damping ratio tuned
//! with the eight strut values on the seat pan's a_w, under the seat-travel
//! constraint; the key points' design files carry the seat and evaluate to
//! their rows; the checkpoint keeps the constraint; what cannot be honoured
//! is refused with the option named.

use crate::common::{empty_dir, fresh_dir, haulride, json, read};

/// A scenario file in `dir` of two roads with the paper's runs cut to 4 s,
/// no manoeuvres and objective 1 at the seat pan, so that a seated
/// optimisation takes seconds and finds seats that keep off the stops.
fn two_short_seated_roads(dir: &std::path::Path) -> String {
    let p = dir.join("short-seat.toml");
    std::fs::write(
        &p,
        "seeds = \"1-2\"\nduration_s = 4\nmanoeuvres = \"none\"\ncabin_objective = \"seat-aw\"\n",
    )
    .unwrap();
    p.display().to_string()
}

/// The rows of a CSV file as maps from the header's names.
fn rows(text: &str) -> Vec<std::collections::HashMap<String, String>> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines
        .map(|l| {
            header
                .iter()
                .zip(l.split(','))
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

#[test]
fn the_seat_is_tuned_with_the_struts_and_its_design_files_evaluate_to_their_rows() {
    let dir = fresh_dir("seat-opt");
    let d = dir.to_str().unwrap();
    let inputs = empty_dir("seat-opt-inputs");
    let scenarios = two_short_seated_roads(&inputs);
    let (code, _, err) = haulride(&[
        "optimize",
        "--seat",
        "--scenarios",
        &scenarios,
        "--pop",
        "16",
        "--gens",
        "3",
        "--holdout-front",
        "2",
        "--out",
        d,
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let pareto = read(&dir.join("pareto.csv"));
    let header = pareto.lines().next().unwrap();
    for column in [
        "seat_fn_hz",
        "seat_zeta",
        "seat_travel_used_mm",
        "seat_stop_penetration_mm",
    ] {
        assert!(header.contains(column), "{header}");
    }
    // Every front design keeps the constraint; the seats are the
    // optimiser's, within their bounds.
    let front = rows(&pareto);
    assert!(!front.is_empty());
    for r in &front {
        let v = |k: &str| r[k].parse::<f64>().unwrap();
        assert!(v("seat_stop_penetration_mm") <= 10.0, "{r:?}");
        assert!((0.8..=2.0).contains(&v("seat_fn_hz")), "{r:?}");
        assert!((0.1..=0.6).contains(&v("seat_zeta")), "{r:?}");
    }
    let cp = json(&read(&dir.join("checkpoint.json")));
    // The default allowance, the bumper's length, is resolved on the
    // stored truck's seat.
    assert!(cp["context"]["seat"].is_object(), "{cp}");
    assert!(cp["context"]["seat"]["stop_allowance_mm"].is_null(), "{cp}");
    assert_eq!(cp["context"]["scenario"]["cabin_objective"], "seat-aw");
    let k = json(&read(&dir.join("keypoints.json")));
    assert_eq!(k["O"]["seat"]["f_n_hz"], k["O"]["seat_fn_hz"]);
    assert_eq!(k["O"]["seat"]["zeta"], k["O"]["seat_zeta"]);
    assert_eq!(k["R"]["seat"]["f_n_hz"], 1.4);
    assert!(k["O"]["holdout"]["seat"]["off_stops"].is_u64(), "{k}");
    let held = k["front_holdout"].as_array().unwrap();
    assert!(!held.is_empty() && held.iter().all(|h| h["seat"]["f_n_hz"].is_f64()));
    let md = read(&dir.join("keypoints.md"));
    assert!(
        md.contains("Seats of the key points") && md.contains("no deeper than 10 mm"),
        "{md}"
    );
    // R's own seat is held to the same constraint: the note says so exactly
    // when its training roads take it deeper than the allowance.
    let r_depth = k["R"]["training"]["seat"]["stop_penetration_mm"]["max"]
        .as_f64()
        .unwrap();
    assert_eq!(
        md.contains("R's own seat goes"),
        r_depth > 10.0,
        "{r_depth}: {md}"
    );
    // O.json carries the seat: `evaluate` with it on the training roads
    // gives O's row.
    let o = dir.join("O.json");
    let file = json(&read(&o));
    assert_eq!(file["seat"], k["O"]["seat"]);
    let (code, out, err) = haulride(&[
        "evaluate",
        "--design",
        o.to_str().unwrap(),
        "--scenarios",
        &scenarios,
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let e = json(&out);
    for key in [
        "cabin_accel_rms_mps2",
        "chassis_roll_rms_deg",
        "chassis_pitch_rms_deg",
    ] {
        let got = e["summary"][key]["mean"].as_f64().unwrap();
        let want = k["O"][key].as_f64().unwrap();
        assert!((got / want - 1.0).abs() < 1e-12, "{key}: {got} vs {want}");
    }
    // Without the seat block, the truck's own seat: another pan a_w.
    let mut plain = file.clone();
    plain.as_object_mut().unwrap().remove("seat");
    let p = dir.join("plain.json");
    std::fs::write(&p, plain.to_string()).unwrap();
    let (_, out, _) = haulride(&[
        "evaluate",
        "--design",
        p.to_str().unwrap(),
        "--scenarios",
        &scenarios,
        "--json",
    ]);
    let own = &json(&out)["summary"]["cabin_accel_rms_mps2"]["mean"];
    assert!(own.is_f64() && *own != e["summary"]["cabin_accel_rms_mps2"]["mean"]);
    // `evaluate` shows the seat's travel of O's seat within the allowance.
    let pen = e["summary"]["seat"]["stop_penetration_mm"]["max"]
        .as_f64()
        .unwrap();
    assert!(pen <= 10.0, "{pen}");
    // The seat is not silently dropped where only strut values are taken.
    let out = dir.join("sweep-out");
    let (code, _, err) = haulride(&[
        "sweep",
        "--keypoints",
        dir.join("keypoints.json").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("O.seat") && err.contains("O.json"), "{err}");
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        dir.join("pareto.csv").to_str().unwrap(),
        "--out",
        dir.join("batch.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("seat_fn_hz") && err.contains("--design"),
        "{err}"
    );
    // --resume keeps the constraint it was started with (the preset's
    // 10 mm bumpers).
    let (code, _, err) = haulride(&["optimize", "--resume", d, "--seat-stop-mm", "5"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--seat-stop-mm") && err.contains('5') && err.contains("10"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(inputs);
}

#[test]
fn seat_tuning_refuses_what_it_cannot_honour() {
    let refused = |args: &[&str], words: &[&str]| {
        let dir = fresh_dir("seat-refused");
        let mut all = vec!["optimize", "--pop", "8", "--gens", "2", "--quiet"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", dir.to_str().unwrap()]);
        let (code, _, err) = haulride(&all);
        assert_ne!(code, 0, "{args:?}");
        for w in words {
            assert!(err.contains(w), "{args:?}: {err}");
        }
        let _ = std::fs::remove_dir_all(dir);
    };
    refused(
        &["--seat", "--cabin-objective", "weighted"],
        &["--cabin-objective", "weighted", "seat-aw"],
    );
    refused(&["--seat", "--control", "active"], &["--seat", "--control"]);
    refused(&["--seat", "--problem", "zdt1"], &["--seat", "zdt1"]);
    refused(
        &["--seat", "--seat-stop-mm", "12"],
        &["--seat-stop-mm", "12", "10 mm"],
    );
    refused(&["--seat-stop-mm", "3"], &["--seat"]);
    refused(
        &["--seat", "--screen-step-ms", "2"],
        &["--screen-step-ms", "--seat"],
    );
    // A scenario file owns the objective: one asked for beside it must agree.
    let inputs = empty_dir("seat-refused-inputs");
    let floor = inputs.join("floor.toml");
    std::fs::write(
        &floor,
        "seeds = \"1-2\"\nduration_s = 4\nmanoeuvres = \"none\"\n",
    )
    .unwrap();
    let f = floor.to_str().unwrap();
    refused(
        &["--seat", "--scenarios", f],
        &["--seat", "cabin_objective = \"seat-aw\"", "unweighted"],
    );
    refused(
        &["--cabin-objective", "weighted", "--scenarios", f],
        &[f, "--cabin-objective", "weighted"],
    );
    let _ = std::fs::remove_dir_all(inputs);
    // A run that keeps the truck's own seat is not continued as a seated one.
    let dir = fresh_dir("seat-resume-passive");
    let d = dir.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "optimize",
        "--pop",
        "8",
        "--gens",
        "2",
        "--holdout-front",
        "0",
        "--out",
        d,
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = haulride(&["optimize", "--resume", d, "--seat"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--seat") && err.contains("own seat"), "{err}");
    let (code, _, err) = haulride(&["optimize", "--resume", d, "--seat-stop-mm", "0"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--seat-stop-mm") && err.contains("own seat"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
    refused(
        &["--problem", "zdt1", "--seat-stop-mm", "3"],
        &["--seat-stop-mm", "zdt1"],
    );
    // A truck without a seat: the message is about --seat.
    let preset =
        read(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/cat775.toml"));
    let start = preset.find("\n[seat]").unwrap();
    let end = start + 1 + preset[start + 1..].find("\n[").unwrap();
    let inputs = empty_dir("seat-refused-truck");
    let seatless = inputs.join("seatless.toml");
    std::fs::write(&seatless, format!("{}{}", &preset[..start], &preset[end..])).unwrap();
    let t = seatless.to_str().unwrap();
    refused(&["--seat", "--truck", t], &[t, "[seat]", "--seat"]);
    let _ = std::fs::remove_dir_all(inputs);
}

/// A seated run over several roads stopped after a generation continues
/// with the options it was started with repeated beside `--resume`.
#[test]
fn a_seated_run_resumes_with_its_options_repeated() {
    let dir = fresh_dir("seat-resume");
    let d = dir.to_str().unwrap();
    let start = |extra: &[&str]| {
        let mut args = vec![
            "optimize",
            "--seat",
            "--road-seeds",
            "1-2",
            "--holdout-front",
            "0",
            "--quiet",
        ];
        args.extend_from_slice(extra);
        haulride(&args)
    };
    let (code, _, err) = start(&[
        "--pop",
        "8",
        "--gens",
        "3",
        "--out",
        d,
        "--stop-after-gen",
        "1",
    ]);
    assert_eq!(code, 130, "{err}");
    let (code, _, err) = start(&["--resume", d]);
    assert_eq!(code, 0, "{err}");
    let history = read(&dir.join("history.csv"));
    assert_eq!(history.lines().count(), 4, "{history}");
    let _ = std::fs::remove_dir_all(dir);
}
