//! `haulride study --quick --control` end to end: the controlled stages'
//! folders, `control/comparison.json` against the report's tables, the
//! section's figures, the design files `evaluate --design` takes, a study
//! stopped in a controlled stage resuming to the uninterrupted files, and
//! the combinations `--control` refuses.

use std::path::Path;

use crate::common::{fresh_dir, haulride, read};
use crate::study::{table_rows, texts};

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&read(p)).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Two held-out roads keep the comparison short.
const HOLDOUT: &str = "101-102";

/// The files a controlled study computes (wall times aside), which a
/// resumed study must write exactly as an uninterrupted one.
const COMPUTED: [&str; 9] = [
    "optimize/keypoints.json",
    "optimize-semi-active/pareto.csv",
    "optimize-semi-active/evaluations.csv",
    "optimize-semi-active/keypoints.json",
    "optimize-active/pareto.csv",
    "optimize-active/evaluations.csv",
    "optimize-active/keypoints.json",
    "control/comparison.json",
    "control/sweep.json",
];

fn f(v: &serde_json::Value, digits: usize) -> String {
    match v.as_f64() {
        Some(x) => format!("{x:.digits$}"),
        None => "-".into(),
    }
}

fn check_report(dir: &Path) {
    let c = json(&dir.join("control/comparison.json"));
    let html = read(&dir.join("report.html"));
    assert!(html.contains("Controlled struts: what they buy"), "section");
    let designs = c["designs"].as_array().unwrap();
    let names: Vec<&str> = designs
        .iter()
        .map(|d| d["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["passive O", "semi-active O", "active O"]);
    // The held-out table is comparison.json, row by row.
    let rows = table_rows(&html, "Passive, semi-active and active O on the");
    assert_eq!(rows.len(), designs.len());
    for (row, d) in rows.iter().zip(designs) {
        assert_eq!(row[0], d["name"].as_str().unwrap());
        assert_eq!(row[1], f(&d["cabin_rms_mps2"], 3));
        assert_eq!(row[3], f(&d["floor_a_w_mps2"], 3));
        assert_eq!(row[4], f(&d["floor_a_v_mps2"], 3));
        assert_eq!(row[5], f(&d["seat_a_w_mps2"], 3));
        assert_eq!(row[7], f(&d["roll_rms_deg"], 3));
        assert_eq!(row[8], f(&d["pitch_rms_deg"], 3));
        assert_eq!(
            row[10],
            format!("{} of {}", d["roads_in_band"], d["scenarios"])
        );
        assert_eq!(row[12], f(&d["mean_power_kw"], 2));
        assert_eq!(row[13], f(&d["peak_power_kw"], 2));
        // Two held-out roads, the paper's two runs on each.
        assert_eq!(d["scenarios"], 2);
        assert_eq!(d["runs"], 4);
    }
    // Passive struts draw no power; the active ones do, within the limit
    // the optimisation held them to on the training roads.
    assert_eq!(designs[0]["mean_power_kw"], 0.0);
    assert_eq!(designs[1]["mean_power_kw"], 0.0);
    let p = designs[2]["mean_power_kw"].as_f64().unwrap();
    assert!(p > 0.0, "active power {p}");
    assert!(designs[2]["peak_power_kw"].as_f64().unwrap() >= p);
    // The exposure answer's table.
    let answer = c["exposure"]["rows"].as_array().unwrap();
    let rows = table_rows(&html, "and the roughest road (G_d(n0), IRI, class)");
    assert_eq!(rows.len(), answer.len());
    // Three designs, two loads, the floor and the preset's seat pan.
    assert_eq!(answer.len(), 12);
    for (row, a) in rows.iter().zip(answer) {
        assert_eq!(row[0], a["design"].as_str().unwrap());
        assert_eq!(row[1], a["load"].as_str().unwrap());
        assert_eq!(row[2], a["position"].as_str().unwrap());
        let h = &a["hours_class_d_20kmh"];
        let text = if h.is_null() { "never".into() } else { f(h, 2) };
        assert_eq!(row[3], text);
        assert_eq!(a["limits"].as_array().unwrap().len(), 2, "8 h and 12 h");
    }
    // The figures: valid SVG with their axes, inline in the report.
    let figures: [(&str, &[&str]); 3] = [
        ("control_front", &["Mean pump power of the truck [kW]"]),
        (
            "control_signals",
            &["Stroke rate [m/s]", "Valve area [mm²]", "Pump flow [L/s]"],
        ),
        ("control_exposure_maps", &[]),
    ];
    for (stem, labels) in figures {
        let svg = read(&dir.join(format!("figures/{stem}.svg")));
        let body = svg.trim();
        assert!(
            body.starts_with("<svg") && body.ends_with("</svg>") && svg.len() > 1000,
            "{stem}.svg"
        );
        assert_eq!(
            body.matches("<text").count(),
            body.matches("</text>").count(),
            "{stem}.svg"
        );
        let t = texts(&svg);
        for l in labels {
            assert!(t.iter().any(|x| x == l), "{stem}.svg lacks {l:?}: {t:?}");
        }
        assert!(html.contains(body), "{stem} is inline in report.html");
    }
    let maps = texts(&read(&dir.join("figures/control_exposure_maps.svg")));
    for name in ["passive O", "semi-active O", "active O"] {
        assert!(
            maps.iter().any(|x| x.contains(name)),
            "the maps show {name}: {maps:?}"
        );
    }
    // The result digests cover the controlled files.
    let meta = json(&dir.join("study.json"));
    for name in COMPUTED {
        if name != "optimize/keypoints.json" {
            assert!(
                meta["result_digests"].get(name).is_some(),
                "{name} digested"
            );
        }
    }
}

#[test]
fn a_controlled_study_compares_the_three_o_and_resumes_to_the_same_files() {
    let dir = fresh_dir("control-study");
    let d = dir.to_str().unwrap();
    let (code, out, err) = haulride(&[
        "study",
        "--quick",
        "--control",
        "--holdout-seeds",
        HOLDOUT,
        "--out",
        d,
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    for stage in [
        "semi-active optimisation",
        "active optimisation",
        "passive, semi-active and active O compared",
    ] {
        assert!(err.contains(&format!("study stage: {stage}")), "{err}");
    }
    assert!(err.contains("estimate of the controlled study"), "{err}");
    check_report(&dir);
    // The controlled O's design files run by `evaluate --design`.
    for kind in ["semi-active", "active"] {
        let design = dir.join(format!("optimize-{kind}/O.json"));
        let (code, out, err) =
            haulride(&["evaluate", "--design", design.to_str().unwrap(), "--json"]);
        assert_eq!(code, 0, "{kind}: {out}\n{err}");
        assert!(out.contains(kind), "{kind}: {out}");
    }
    // The report is rebuilt from the files, byte for byte.
    let before = read(&dir.join("report.html"));
    let (code, _, err) = haulride(&["report", "--from", d, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(read(&dir.join("report.html")), before);

    // Stopped in the semi-active optimisation, then in the comparison,
    // then resumed: the files of the uninterrupted study.
    let again = fresh_dir("control-study-stopped");
    let a = again.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "study",
        "--quick",
        "--control",
        "--holdout-seeds",
        HOLDOUT,
        "--out",
        a,
        "--stop-at",
        "semi-active",
    ]);
    assert_eq!(code, 130, "{err}");
    assert!(
        err.contains("stopped during the semi-active optimisation")
            && err.contains("optimize-semi-active"),
        "{err}"
    );
    assert!(again.join("optimize-semi-active/checkpoint.json").exists());
    assert!(!again.join("study.json").exists());
    let (code, _, err) = haulride(&["study", "--resume", "--out", a, "--stop-at", "comparison"]);
    assert_eq!(code, 130, "{err}");
    assert!(
        err.contains("interrupted during passive, semi-active and active O compared"),
        "{err}"
    );
    assert!(!again.join("control/comparison.json").exists());
    let (code, _, err) = haulride(&["study", "--resume", "--quiet", "--out", a]);
    assert_eq!(code, 0, "{err}");
    for name in COMPUTED {
        assert_eq!(
            read(&again.join(name)),
            read(&dir.join(name)),
            "{name}: resumed against uninterrupted"
        );
    }
    check_report(&again);
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(again);
}

#[test]
fn control_refuses_what_it_cannot_honour() {
    let dir = fresh_dir("control-refused");
    let d = dir.to_str().unwrap();
    for (args, flag) in [
        (vec!["--cabin-objective", "weighted"], "--cabin-objective"),
        (vec!["--road-seed", "3"], "--road-seed"),
    ] {
        let mut all = vec!["study", "--quick", "--control", "--out", d];
        all.extend(&args);
        let (code, _, err) = haulride(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(flag) && err.contains("--control"), "{err}");
        assert!(!dir.join("optimize").exists(), "{args:?}: nothing computed");
    }
    // The paper's budget for all three optimisations passes the documented
    // limit: it asks for --yes before starting.
    let (code, _, err) = haulride(&["study", "--control", "--out", d]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--control") && err.contains("--yes"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}
