//! `haulride advise`: its JSON, the file it writes, a limit against
//! `haulride sweep` at the level found, and bad flag values.

use crate::common::{fresh_dir, haulride, read};

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("`{key}` is not a number in {v}"))
}

#[test]
fn advise_json_holds_the_limits_and_agrees_with_sweep() {
    let dir = fresh_dir("cli-advise");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("advise.json");
    let (code, stdout, err) = haulride(&[
        "advise",
        "--loads",
        "loaded",
        "--speeds-kmh",
        "20",
        "--shift-hours",
        "8,12",
        "--classes",
        "A,C",
        "--seeds",
        "1",
        "--duration-s",
        "30",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let saved: serde_json::Value = serde_json::from_str(&read(&out)).unwrap();
    assert_eq!(v, saved, "--out holds the JSON printed");
    assert_eq!(v["seeds"], serde_json::json!([1]));
    assert_eq!(num(&v, "duration_s"), 30.0);
    assert_eq!(num(&v, "tolerance"), 0.005);
    assert_eq!(num(&v, "hgcz_lower_mps2"), 0.47);
    assert_eq!(v["shifts_h"], serde_json::json!([8.0, 12.0]));
    assert_eq!(num(&v, "runs"), num(&v, "cells"));
    let roads = v["road_limits"].as_array().unwrap();
    // R, loaded, 20 km/h: floor and seat, 8 h and 12 h.
    assert_eq!(roads.len(), 4);
    for (l, (position, shift)) in roads.iter().zip([
        ("floor", 8.0),
        ("floor", 12.0),
        ("seat", 8.0),
        ("seat", 12.0),
    ]) {
        assert_eq!(l["design"], "R");
        assert_eq!(l["load"], "loaded");
        assert_eq!(num(l, "speed_kmh"), 20.0);
        assert_eq!(l["position"], position);
        assert_eq!(num(l, "shift_h"), shift);
        assert_eq!(l["status"], "found");
        let g = num(l, "g_d_n0_m3");
        assert!((num(l, "iri_m_per_km") - 539.0 * g.sqrt()).abs() < 1e-9);
        assert!(l["class"].is_string());
        assert!((num(l, "hours") / shift - 1.0).abs() <= 0.005, "{l}");
        assert!(num(l, "evaluations") >= 1.0);
    }
    let speeds = v["speed_limits"].as_array().unwrap();
    assert_eq!(speeds.len(), 8);
    assert!(speeds
        .iter()
        .all(|l| ["A", "C"].contains(&l["class"].as_str().unwrap())
            && ["found", "below_range", "above_range"].contains(&l["status"].as_str().unwrap())));
    // On class A the loaded truck's floor keeps an 8 h shift at the top of
    // the range: reported there, as beyond it.
    let a = &speeds[0];
    assert_eq!(
        (&a["class"], &a["position"], num(a, "shift_h")),
        (&"A".into(), &"floor".into(), 8.0)
    );
    assert_eq!(a["status"], "above_range", "{a}");
    assert_eq!(num(a, "speed_kmh"), 60.0);
    assert!(num(a, "hours") >= 8.0);

    // The floor's and the seat's 8 h limits, run by `sweep` at exactly
    // those levels, give the same hours.
    let (gf, gs) = (num(&roads[0], "g_d_n0_m3"), num(&roads[2], "g_d_n0_m3"));
    let (code, stdout, err) = haulride(&[
        "sweep",
        "--designs",
        "R",
        "--gd0",
        &format!("{gf},{gs}"),
        "--speeds-kmh",
        "20",
        "--loads",
        "loaded",
        "--seeds",
        "1",
        "--duration-s",
        "30",
        "--out",
        dir.join("sweep").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let s: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let (cf, cs) = (&s["cells"][0], &s["cells"][1]);
    assert_eq!(num(cf, "g_d_n0_m3"), gf);
    assert_eq!(num(cf, "hours_to_hgcz_lower"), num(&roads[0], "hours"));
    assert_eq!(
        num(&cs["seat_pan"], "hours_to_hgcz_lower"),
        num(&roads[2], "hours")
    );

    // The table: units in the headers.
    let (code, stdout, err) = haulride(&[
        "advise",
        "--loads",
        "empty",
        "--speeds-kmh",
        "30",
        "--shift-hours",
        "8",
        "--classes",
        "none",
        "--seeds",
        "1",
        "--duration-s",
        "20",
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    for h in ["speed [km/h]", "8 h G_d [1e-6 m^3]", "IRI [m/km]", "class"] {
        assert!(stdout.contains(h), "{h}: {stdout}");
    }
    assert!(!stdout.contains("v max"), "no speed limits: {stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn advise_refuses_bad_values_naming_the_flag() {
    for (args, flag, value) in [
        (vec!["--shift-hours", "30"], "--shift-hours", "30"),
        (vec!["--shift-hours", "8,x"], "--shift-hours", "x"),
        (vec!["--speeds-kmh=-10"], "--speeds-kmh", "-10"),
        (vec!["--classes", "Z"], "--classes", "Z"),
        (vec!["--tolerance", "0.5"], "--tolerance", "0.5"),
        (vec!["--duration-s", "2"], "--duration-s", "2"),
        (vec!["--seeds", "one"], "--seeds", "one"),
        (vec!["--loads", "heavy"], "--loads", "heavy"),
    ] {
        let mut a = vec!["advise", "--quiet"];
        a.extend(&args);
        let (code, out, err) = haulride(&a);
        assert_eq!(code, 2, "{args:?}: {out} {err}");
        assert!(err.contains(flag) && err.contains(value), "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: nothing on stdout: {out}");
    }
    // A keypoints file without O is named.
    let dir = fresh_dir("cli-advise-bad");
    std::fs::create_dir_all(&dir).unwrap();
    let kp = dir.join("keypoints.json");
    std::fs::write(&kp, "{}").unwrap();
    let (code, _, err) = haulride(&["advise", "--quiet", "--keypoints", kp.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("keypoints.json") && err.contains("O"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
