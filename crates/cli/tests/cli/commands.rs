//! The command line as a user meets it: exit codes, JSON keys, files
//! written, and clear errors for bad input.

use crate::common::haulride;

fn temp_dir(name: &str) -> std::path::PathBuf {
    crate::common::empty_dir(&format!("cli-{name}"))
}

#[test]
fn params_json_has_the_model_symbols_and_the_equilibrium() {
    let (code, out, err) = haulride(&["params", "--load", "loaded", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "L", "b_tf", "k_t", "m_b", "X_b", "I_bx", "I_by", "m_c", "h_ra", "k_c",
    ] {
        assert!(v[key].is_number(), "missing {key}");
    }
    // Loaded chassis = empty chassis + rated payload (docs/model.md Section 5).
    let t = haulride::input::truck::TruckSpec::cat775();
    let m_b = t.chassis.m_b0_kg + t.payload.m_p_kg;
    assert!((v["m_b"].as_f64().unwrap() - m_b).abs() < 1e-6);
    assert!(v["strut_front"]["P_g0"].as_f64().unwrap() == 2.6e6);
    let eq = &v["equilibrium"];
    assert_eq!(eq["struts"].as_array().unwrap().len(), 4);
    assert_eq!(eq["tyres"].as_array().unwrap().len(), 6);
    assert!(eq["positions"]["z_b"].as_f64().unwrap() < 0.0);
    let s = eq["struts"][0]["stroke_mm"].as_f64().unwrap();
    assert!(s > 0.0 && s < 234.0);
}

#[test]
fn simulate_writes_timeseries_and_summary_with_units() {
    let dir = temp_dir("sim");
    let d = dir.to_str().unwrap();
    let (code, out, err) = haulride(&[
        "simulate",
        "--duration-s",
        "20",
        "--out",
        d,
        "--output-hz",
        "100",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "seed",
        "dt_s",
        "duration_s",
        "cabin_accel_rms_mps2",
        "chassis_roll_rms_deg",
        "chassis_pitch_rms_deg",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    let strut = &v["struts"][0];
    for key in [
        "name",
        "gas_pressure_rms_kpa",
        "static_gas_pressure_kpa",
        "static_stroke_mm",
        "stroke_min_mm",
        "stroke_max_mm",
        "bottoming_s",
        "end_stop_s",
    ] {
        assert!(!strut[key].is_null(), "missing struts[0].{key}");
    }
    for key in ["name", "liftoff_s", "peak_load_kn"] {
        assert!(!v["tyres"][0][key].is_null(), "missing tyres[0].{key}");
    }
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for col in [
        "t_s",
        "z_c_m",
        "phi_b_deg",
        "z_c_ddot_mps2",
        "stroke_FL_mm",
        "gas_pressure_RR_kpa",
        "tyre_force_RLo_kn",
    ] {
        assert!(header.split(',').any(|h| h == col), "missing column {col}");
    }
    // 20 s at 100 Hz: 2001 rows plus the header, whatever the step.
    assert_eq!(csv.lines().count(), 2002);
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(saved["cabin_accel_rms_mps2"], v["cabin_accel_rms_mps2"]);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn validate_json_lists_both_cases_with_paper_values() {
    let (code, out, err) = haulride(&["validate", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 2);
    assert_eq!(cases[0]["load"], "empty");
    assert_eq!(cases[1]["load"], "loaded");
    for c in cases {
        for s in c["struts"].as_array().unwrap() {
            let ours = s["gas_pressure_rms_kpa"].as_f64().unwrap();
            let paper = s["paper_model_kpa"].as_f64().unwrap();
            assert!(s["paper_measured_kpa"].as_f64().unwrap() > 0.0);
            // The calibration target of docs/calibration.md.
            assert!(
                (ours / paper - 1.0).abs() < 0.10,
                "{}: {ours} vs {paper}",
                s["name"]
            );
        }
    }
}

#[test]
fn validate_mean_over_five_seeds_stays_within_ten_percent() {
    let (code, out, err) = haulride(&["validate", "--seeds", "5", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["seeds"].as_array().unwrap().len(), 5);
    for c in v["cases"].as_array().unwrap() {
        for s in c["struts"].as_array().unwrap() {
            let ours = s["gas_pressure_rms_kpa"].as_f64().unwrap();
            let paper = s["paper_model_kpa"].as_f64().unwrap();
            assert!(
                (ours / paper - 1.0).abs() < 0.10,
                "{}: {ours} vs {paper}",
                s["name"]
            );
        }
    }
    for spread in v["spread_kpa"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap())
    {
        assert!(
            spread.as_f64().unwrap() > 0.0,
            "different seeds give different roads"
        );
    }
}

#[test]
fn bad_input_gives_a_clear_error_and_exit_code_2() {
    let dir = temp_dir("bad");
    let truck = dir.join("t.toml");
    std::fs::write(&truck, "name = \"x\"\n[geometry]\nL_m = 3\n").unwrap();
    let t = truck.to_str().unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["simulate", "--load", "heavy"], vec!["--load", "heavy"]),
        (
            vec!["simulate", "--speed-kmh=-5"],
            vec!["--speed-kmh", "-5"],
        ),
        (vec!["simulate", "--dt", "0.5"], vec!["--dt"]),
        (vec!["simulate", "--truck", t], vec!["t.toml"]),
        (
            vec!["simulate", "--truck", "/no/such/file.toml"],
            vec!["/no/such/file.toml"],
        ),
        (
            vec!["simulate", "--manoeuvres", "standard", "--duration-s", "5"],
            vec!["start and brake"],
        ),
        (
            vec!["simulate", "--duration-s", "200000"],
            vec!["--duration-s"],
        ),
    ];
    for (args, needles) in cases {
        let (code, _, err) = haulride(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{err}` should mention {n}");
        }
        assert!(!err.contains("panicked"), "{err}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn modes_lists_ten_frequencies() {
    let (code, out, err) = haulride(&["modes", "--load", "empty", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let modes = v.as_array().unwrap();
    assert_eq!(modes.len(), 10);
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    // Sprung modes of a haul truck sit near 1-3 Hz, wheel hop near 5-15 Hz.
    assert!(f[0] > 0.3 && f[0] < 3.0, "{f:?}");
    assert!(f[9] > 4.0 && f[9] < 30.0, "{f:?}");
}

#[test]
fn exit_code_2_for_bad_input_and_1_for_a_failed_computation() {
    // Bad input: a usage error, an invalid value and an unparsable file.
    let dir = temp_dir("exit-codes");
    let road = dir.join("road.csv");
    std::fs::write(&road, "distance_m;left_m;right_m\n0;0;0\n1;x;0\n").unwrap();
    for args in [
        vec!["simulate", "--no-such-flag"],
        vec!["simulate", "--load", "heavy"],
        vec!["simulate", "--road-file", road.to_str().unwrap()],
    ] {
        let (code, _, err) = haulride(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
    }
    let (_, _, err) = haulride(&["simulate", "--road-file", road.to_str().unwrap()]);
    assert!(err.contains("line 3") && err.contains("column 2"), "{err}");
    // A valid truck whose struts cannot carry the load: no static
    // equilibrium, a failed computation.
    let truck = dir.join("weak.toml");
    let preset = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../presets/cat775.toml"
    ))
    .unwrap();
    let t = truck.to_str().unwrap();
    std::fs::write(&truck, &preset).unwrap();
    let (code, _, err) = haulride(&["params", "--truck", t, "--load", "loaded"]);
    assert_eq!(code, 0, "the preset copy works: {err}");
    let weak = preset.replacen("P_g0_kpa = 2600.0", "P_g0_kpa = 100.0", 1);
    assert_ne!(weak, preset);
    std::fs::write(&truck, &weak).unwrap();
    let (code, _, err) = haulride(&["params", "--truck", t, "--load", "loaded"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.starts_with("error: no static equilibrium"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}
