//! `haulride study --quick` end to end: every output file, every figure
//! with its axis labels, the report's tables against keypoints.json and
//! validation.json, and `haulride report --from DIR` rebuilding the same
//! report byte for byte.

use std::path::Path;

use crate::common::{haulride, read};

fn temp_dir(name: &str) -> std::path::PathBuf {
    crate::common::fresh_dir(&format!("study-{name}"))
}

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&read(p)).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The text content of every `<text>` element of an SVG, unescaped and
/// trimmed.
pub(crate) fn texts(svg: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text") {
        rest = &rest[i..];
        let open_end = rest.find('>').expect("unterminated <text> tag");
        let close = rest.find("</text>").expect("<text> without </text>");
        out.push(
            rest[open_end + 1..close]
                .trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&#39;", "'")
                .replace("&amp;", "&"),
        );
        rest = &rest[close + 7..];
    }
    out
}

/// The body rows of the report table whose caption contains `caption`,
/// cell texts only.
pub(crate) fn table_rows(html: &str, caption: &str) -> Vec<Vec<String>> {
    let tables: Vec<&str> = html.split("<table id=").skip(1).collect();
    let table = tables
        .iter()
        .find(|t| {
            t.split("</caption>")
                .next()
                .is_some_and(|c| c.contains(caption))
        })
        .unwrap_or_else(|| panic!("no table with caption {caption:?}"));
    let body = table
        .split("<tbody>")
        .nth(1)
        .and_then(|b| b.split("</tbody>").next())
        .expect("table body");
    body.split("<tr>")
        .skip(1)
        .map(|row| {
            row.split("<td")
                .skip(1)
                .map(|cell| {
                    let start = cell.find('>').expect("cell start") + 1;
                    let end = cell.find("</td>").expect("cell end");
                    cell[start..end].to_string()
                })
                .collect()
        })
        .collect()
}

/// Each figure and the texts its axes must carry.
const FIGURES: [(&str, &[&str]); 11] = [
    (
        "road_profiles",
        &["Time [s]", "Road height [mm]", "left track"],
    ),
    (
        "road_psd",
        &[
            "Spatial frequency n [cycles/m]",
            "Displacement PSD G_d(n) [m³]",
            "A",
            "H",
        ],
    ),
    (
        "gas_pressure",
        &["Time [s]", "Gas pressure [kPa]", "measured RMS (paper)"],
    ),
    (
        "pareto_front",
        &[
            "RMS cabin vertical acceleration [m/s²]",
            "RMS chassis roll [deg]",
            "RMS chassis pitch [deg]",
            "R",
            "E",
            "O",
            "A",
            "B",
            "C",
        ],
    ),
    (
        "pareto_parameters",
        &[
            "P_g0 front",
            "[kPa]",
            "V_g0 rear",
            "[L]",
            "D_dv rear",
            "[mm]",
        ],
    ),
    (
        "hypervolume",
        &["Generation [-]", "Hypervolume [-]", "Feasible [%]"],
    ),
    (
        "holdout",
        &["RMS chassis pitch", "Worst stroke excursion per road"],
    ),
    (
        "r_vs_o",
        &[
            "Time [s]",
            "Cabin acceleration [m/s²]",
            "Chassis roll [deg]",
            "Chassis pitch [deg]",
        ],
    ),
    (
        "strut_characteristics",
        &[
            "Stroke (0 = fully extended) [mm]",
            "Gas force [kN]",
            "Stroke velocity (compression > 0) [m/s]",
            "Oil force [kN]",
        ],
    ),
    (
        "exposure_map",
        &[
            "speed",
            "road level",
            "hours",
            "design R, empty",
            "design O, loaded",
            "class C",
            "class F",
            "40 km/h",
        ],
    ),
    (
        "advise_limits",
        &[
            "Speed [km/h]",
            "G_d(n0) limit [m³]",
            "empty, 8 h shift",
            "loaded, 12 h shift",
            "R floor",
            "R seat",
        ],
    ),
];

/// Decimals of Table 4's rows (as keypoints.md writes them).
const TABLE4_DECIMALS: [usize; 13] = [0, 0, 2, 2, 2, 2, 2, 2, 3, 3, 3, 0, 0];
const TABLE4_KEYS: [&str; 13] = [
    "P_g0f_kpa",
    "P_g0r_kpa",
    "V_g0f_l",
    "V_g0r_l",
    "D_ballf_mm",
    "D_ballr_mm",
    "D_dvf_mm",
    "D_dvr_mm",
    "cabin_accel_rms_mps2",
    "chassis_roll_rms_deg",
    "chassis_pitch_rms_deg",
    "stroke_max_front_mm",
    "stroke_max_rear_mm",
];

#[test]
fn quick_study_end_to_end_and_report_rebuild() {
    let dir = temp_dir("quick");
    let d = dir.to_str().unwrap();
    let (code, out, err) = haulride(&["study", "--quick", "--out", d, "--png"]);
    assert_eq!(code, 0, "{err}");
    let report_path = dir.join("report.html");
    assert!(
        out.contains(&report_path.display().to_string()),
        "the command ends by saying where the report is: {out}"
    );

    // Data files.
    for f in [
        "study.json",
        "validation.json",
        "validation_series.json",
        "road_psd.json",
        "design_series.json",
        "struts.json",
        "wbv.json",
        "optimize/pareto.csv",
        "optimize/evaluations.csv",
        "optimize/history.csv",
        "optimize/keypoints.json",
        "optimize/keypoints.md",
        "optimize/run.json",
        "optimize/checkpoint.json",
        "exposure/sweep.json",
        "exposure/sweep.csv",
    ] {
        let p = dir.join(f);
        assert!(
            p.metadata().map(|m| m.len() > 0).unwrap_or(false),
            "{f} exists"
        );
    }
    let meta = json(&dir.join("study.json"));
    assert_eq!(meta["budget"], "quick");
    assert_eq!(meta["pop"], 24);
    assert_eq!(meta["gens"], 4);
    // Quick means a small optimiser budget, not shorter runs.
    for case in meta["scenario"]["cases"].as_array().unwrap() {
        assert_eq!(case["duration_s"], 50.0);
    }
    let run = json(&dir.join("optimize/run.json"));
    assert_eq!(run["evaluations"], 96);

    // Figures: present, non-empty, with their labels; PNGs too.
    let html = read(&report_path);
    for (stem, labels) in FIGURES {
        let svg = read(&dir.join(format!("figures/{stem}.svg")));
        assert!(svg.starts_with("<svg") && svg.len() > 1000, "{stem}.svg");
        let t = texts(&svg);
        for l in labels {
            assert!(t.iter().any(|x| x == l), "{stem}.svg lacks {l:?}: {t:?}");
        }
        let png = std::fs::read(dir.join(format!("figures/{stem}.png"))).unwrap();
        assert!(
            png.starts_with(b"\x89PNG") && png.len() > 1000,
            "{stem}.png"
        );
        // Inline in the report, unchanged.
        let body = svg.trim_start();
        assert!(html.contains(body), "{stem} is inline in report.html");
    }
    assert_eq!(html.matches("<figure").count(), FIGURES.len());
    assert_eq!(html.matches("<figcaption>").count(), FIGURES.len());
    // Self-contained: no external resources; the only scripts are the
    // explorer's inline data and code.
    for bad in ["src=", "href=\"http", "<link", "<img"] {
        assert!(!html.contains(bad), "report.html contains {bad}");
    }
    assert_eq!(html.matches("<script").count(), 2);
    explorer_holds_the_front(&html, &dir);
    assert!(html.contains("haulride version") && html.contains("Wall time"));
    // A study without --control reports as it always has: no controlled
    // section, stages or files.
    assert!(!html.contains("Controlled struts"), "no controlled section");
    for d in ["control", "optimize-semi-active", "optimize-active"] {
        assert!(!dir.join(d).exists(), "{d}/ without --control");
    }

    // Table 4: every cell of ours equals keypoints.json as formatted.
    let k = json(&dir.join("optimize/keypoints.json"));
    let rows = table_rows(&html, "paper Table 4");
    assert_eq!(rows.len(), 13);
    for (i, row) in rows.iter().enumerate() {
        for (c, p) in ["R", "O", "A", "B", "C", "E"].iter().enumerate() {
            let cell = &row[2 + c];
            match k[p][TABLE4_KEYS[i]].as_f64() {
                Some(v) => assert_eq!(
                    cell,
                    &format!("{v:.*}", TABLE4_DECIMALS[i]),
                    "row {i} point {p}"
                ),
                None => assert!(cell.is_empty(), "row {i} point {p}: {cell}"),
            }
        }
    }

    // Table 3: equals validation.json.
    let v = json(&dir.join("validation.json"));
    let rows = table_rows(&html, "paper Table 3");
    assert_eq!(rows.len(), 4);
    let cases = v["cases"].as_array().unwrap();
    let (empty, loaded) = (&cases[0], &cases[1]);
    assert_eq!(empty["load"], "empty");
    assert_eq!(loaded["load"], "loaded");
    let f0 = |x: &serde_json::Value| format!("{:.0}", x.as_f64().unwrap());
    for (j, row) in rows.iter().enumerate() {
        let (e, l) = (&empty["struts"][j], &loaded["struts"][j]);
        assert_eq!(row[1], f0(&e["paper_measured_kpa"]));
        assert_eq!(row[2], f0(&e["paper_model_kpa"]));
        assert_eq!(row[3], f0(&e["gas_pressure_rms_kpa"]));
        assert_eq!(row[5], f0(&l["paper_measured_kpa"]));
        assert_eq!(row[6], f0(&l["paper_model_kpa"]));
        assert_eq!(row[7], f0(&l["gas_pressure_rms_kpa"]));
    }
    // ... and validation.json is what `haulride validate` computes.
    let (code, out, err) = haulride(&["validate", "--json"]);
    assert_eq!(code, 0, "{err}");
    let direct: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(direct["cases"], v["cases"]);

    // Whole-body vibration: R and O, empty and loaded.
    let wbv = table_rows(&html, "Whole-body vibration");
    assert_eq!(wbv.len(), 4);
    assert!(wbv
        .iter()
        .all(|r| r[7].contains("caution zone") && r[8].contains("caution zone")));
    // ... and their three seat axes, as wbv.json holds them.
    let saved = json(&dir.join("wbv.json"));
    let axes = table_rows(&html, "three seat axes");
    assert_eq!(axes.len(), 4);
    for (row, w) in axes.iter().zip(saved.as_array().unwrap()) {
        let a = &w["seat_axes"];
        assert_eq!(row[0], w["point"].as_str().unwrap());
        assert_eq!(row[5], format!("{:.3}", a["a_v_mps2"].as_f64().unwrap()));
        assert_eq!(row[6], a["dominant_axis"].as_str().unwrap());
        assert_eq!(row[8], format!("{:.2}", a["vdv_mps1_75"].as_f64().unwrap()));
        let a_w: Vec<f64> = (0..3).map(|i| a["a_w_mps2"][i].as_f64().unwrap()).collect();
        // a_v is the vector sum of the axes with k = 1.4, 1.4, 1.
        let v = ((1.4 * a_w[0]).powi(2) + (1.4 * a_w[1]).powi(2) + a_w[2].powi(2)).sqrt();
        assert!((v / a["a_v_mps2"].as_f64().unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(a_w[2], w["a_w_mps2"].as_f64().unwrap(), "z is the Wk a_w");
    }

    exposure_map_matches_its_sweep(&html, &dir);
    advise_section_matches_its_json(&html, &dir);

    // `report --from` rebuilds the same report and figures.
    let svg_before = read(&dir.join("figures/pareto_front.svg"));
    std::fs::remove_file(&report_path).unwrap();
    std::fs::remove_dir_all(dir.join("figures")).unwrap();
    let (code, out, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("report.html"), "{out}");
    assert_eq!(read(&report_path), html, "identical report.html");
    assert_eq!(read(&dir.join("figures/pareto_front.svg")), svg_before);
    for (stem, _) in FIGURES {
        assert!(dir.join(format!("figures/{stem}.svg")).exists());
    }

    // A result file that is missing or edited since the study wrote it is
    // named, and no report is built (a deleted keypoints.json is not "no
    // feasible design").
    let keypoints = read(&dir.join("optimize/keypoints.json"));
    std::fs::remove_file(dir.join("optimize/keypoints.json")).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("keypoints.json") && err.contains("is missing"),
        "{err}"
    );
    std::fs::write(dir.join("optimize/keypoints.json"), keypoints).unwrap();
    let pareto = read(&dir.join("optimize/pareto.csv"));
    let header = pareto.lines().next().unwrap();
    std::fs::write(dir.join("optimize/pareto.csv"), format!("{header}\n")).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("pareto.csv") && err.contains("was edited"),
        "{err}"
    );

    // Without a feasible design the report still builds, and says so (a
    // study folder that records no digests of its files).
    std::fs::remove_file(dir.join("optimize/keypoints.json")).unwrap();
    let meta_path = dir.join("study.json");
    let mut meta: serde_json::Value = serde_json::from_str(&read(&meta_path)).unwrap();
    assert!(meta["result_digests"]["optimize/pareto.csv"]
        .as_str()
        .unwrap()
        .starts_with("fnv1a64:"));
    meta.as_object_mut().unwrap().remove("result_digests");
    std::fs::write(&meta_path, meta.to_string()).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 0, "{err}");
    let html = read(&report_path);
    assert!(html.contains("No feasible design was found"));
    // No front figures and no held-out figure (no key points), and no
    // explorer (no front).
    assert_eq!(html.matches("<figure").count(), FIGURES.len() - 3);
    assert!(!html.contains("<script") && !html.contains("Explore the front"));

    // An edited study.json: the report never prints a budget that
    // contradicts the stored evaluations.
    let original = read(&meta_path);
    let mut meta: serde_json::Value = serde_json::from_str(&original).unwrap();
    meta["pop"] = 400.into();
    meta["gens"] = 30.into();
    meta["budget"] = "paper".into();
    std::fs::write(&meta_path, meta.to_string()).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("study.json")
            && err.contains("population 400 x 30 generations")
            && err.contains("24 x 4")
            && err.contains("contradicts itself"),
        "{err}"
    );
    let mut meta: serde_json::Value = serde_json::from_str(&original).unwrap();
    meta["budget"] = "paper".into();
    std::fs::write(&meta_path, meta.to_string()).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("budget `paper`") && err.contains("`quick`"),
        "{err}"
    );
    // A row removed from the archive is caught the same way.
    std::fs::write(&meta_path, &original).unwrap();
    let archive = dir.join("optimize/evaluations.csv");
    let rows = read(&archive);
    let cut: String = rows.lines().take(50).map(|l| format!("{l}\n")).collect();
    std::fs::write(&archive, cut).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("49 rows in evaluations.csv"), "{err}");
    std::fs::write(&archive, rows).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 0, "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The explorer's embedded data: one row per line of pareto.csv, every
/// column of it with the same value, and the key points marked on the rows
/// whose parameters they have.
fn explorer_holds_the_front(html: &str, dir: &Path) {
    let start = "<script type=\"application/json\" id=\"explorer-1-data\">";
    let data = html.split(start).nth(1).expect("explorer data block");
    let data: serde_json::Value =
        serde_json::from_str(data.split("</script>").next().unwrap()).unwrap();
    let keys: Vec<&str> = data["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["key"].as_str().unwrap())
        .collect();
    let pareto = read(&dir.join("optimize/pareto.csv"));
    let mut lines = pareto.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows = data["rows"].as_array().unwrap();
    let mut n = 0;
    for (i, line) in lines.enumerate() {
        let row = &rows[i];
        assert_eq!(row["id"], (i + 1).to_string());
        for (h, v) in header.iter().zip(line.split(',')) {
            let c = keys.iter().position(|k| k == h).expect("pareto.csv column");
            assert_eq!(row["values"][c].as_f64(), Some(v.parse::<f64>().unwrap()));
        }
        n += 1;
    }
    assert_eq!(rows.len(), n);
    let k = json(&dir.join("optimize/keypoints.json"));
    let marks = data["marks"].as_array().unwrap();
    let names: Vec<&str> = marks.iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["R", "E", "O", "A", "B", "C"]);
    for m in marks
        .iter()
        .filter(|m| m["name"] != "E" && m["name"] != "R")
    {
        let row = m["row"].as_u64().expect("a front member") as usize;
        for key in ["P_g0f_kpa", "D_dvr_mm", "cabin_accel_rms_mps2"] {
            let c = keys.iter().position(|k| *k == key).unwrap();
            assert_eq!(rows[row]["values"][c], k[m["name"].as_str().unwrap()][key]);
        }
        assert!(m["spread"].is_object() && rows[row]["spread"].is_object());
    }
}

/// The HTML text of a statement as the report escapes it.
fn html_text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&#39;")
}

/// The report's exposure map against `exposure/sweep.json`: the default
/// grid for R and the study's own O, the table cell by cell, and the 8 h
/// and 12 h statements recomputed from the cells; one cell against
/// `haulride sweep` itself.
fn exposure_map_matches_its_sweep(html: &str, dir: &Path) {
    assert!(html.contains("<h2>Exposure map</h2>"), "the section exists");
    let x = json(&dir.join("exposure/sweep.json"));
    assert_eq!(x["seeds"], serde_json::json!([1, 2, 3]));
    assert_eq!(x["duration_s"], 60.0);
    let cells = x["cells"].as_array().unwrap();
    let (classes, speeds) = (["C", "D", "E", "F"], [10.0, 20.0, 30.0, 40.0]);
    assert_eq!(cells.len(), 2 * 2 * 4 * 4, "R and O, empty and loaded");
    let cell = |d: &str, load: &str, class: &str, v: f64| {
        cells
            .iter()
            .find(|c| {
                c["design"] == d
                    && c["load"] == load
                    && c["road"] == format!("class {class}")
                    && c["speed_kmh"] == v
            })
            .unwrap_or_else(|| panic!("cell {d} {load} {class} {v}"))
    };
    let hours = |c: &serde_json::Value| c["hours_to_hgcz_lower"].as_f64().unwrap();

    // The table: one row per design, load and class, one column per speed.
    let rows = table_rows(html, "Exposure map");
    assert_eq!(rows.len(), 16);
    let mut i = 0;
    for d in ["R", "O"] {
        for load in ["empty", "loaded"] {
            for class in classes {
                let row = &rows[i];
                i += 1;
                assert_eq!(row[..3], [d, load, &format!("class {class}")]);
                for (j, v) in speeds.iter().enumerate() {
                    assert_eq!(
                        row[3 + j],
                        format!("{:.2}", hours(cell(d, load, class, *v)))
                    );
                }
            }
        }
    }

    // The statements: recomputed from the cells.
    for shift in [8.0, 12.0] {
        for d in ["R", "O"] {
            for load in ["empty", "loaded"] {
                let fits: Vec<String> = classes
                    .iter()
                    .filter_map(|class| {
                        let v: Vec<String> = speeds
                            .iter()
                            .filter(|&&v| hours(cell(d, load, class, v)) >= shift)
                            .map(|v| v.to_string())
                            .collect();
                        (!v.is_empty()).then(|| format!("class {class} at {} km/h", v.join(", ")))
                    })
                    .collect();
                let where_ = if fits.is_empty() {
                    "on no road level and speed of the map".to_string()
                } else {
                    format!("on {}", fits.join("; "))
                };
                let sentence = format!(
                    "Design {d}, {load}: an {shift} h shift stays below the caution zone {where_}."
                )
                .replace("an 12", "a 12");
                assert!(
                    html.contains(&html_text(&sentence)),
                    "the report states {sentence:?}"
                );
            }
        }
    }
    // Class C at 10 km/h holds a longer shift than class F at 40 km/h.
    assert!(hours(cell("R", "empty", "C", 10.0)) > hours(cell("R", "empty", "F", 40.0)));

    // The study's O is its own key point: `haulride sweep` with the
    // study's keypoints and the optimisation's bump stops gives the same
    // cell.
    let kp = dir.join("optimize/keypoints.json");
    let (code, out, err) = haulride(&[
        "sweep",
        "--keypoints",
        kp.to_str().unwrap(),
        "--designs",
        "O",
        "--band-stops",
        "--classes",
        "D",
        "--speeds-kmh",
        "20",
        "--loads",
        "loaded",
        "--out",
        dir.join("sweep-check").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let one: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(&one["cells"][0], cell("O", "loaded", "D", 20.0));
    std::fs::remove_dir_all(dir.join("sweep-check")).unwrap();
}

/// The report's road limits against `exposure/advise.json` (the quick
/// budget's search: seed 1 of 30 s, speed limits on classes C and D), row
/// by row; a study folder without the file still reports, saying so.
fn advise_section_matches_its_json(html: &str, dir: &Path) {
    assert!(html.contains("<h2>What keeps a shift within the limit</h2>"));
    let path = dir.join("exposure/advise.json");
    let a = json(&path);
    assert_eq!(a["seeds"], serde_json::json!([1]));
    assert_eq!(a["duration_s"], 30.0);
    let meta = json(&dir.join("study.json"));
    assert!(meta["result_digests"]["exposure/advise.json"]
        .as_str()
        .unwrap()
        .starts_with("fnv1a64:"));
    let limits = a["road_limits"].as_array().unwrap();
    // R and O, empty and loaded, 10-40 km/h, floor and seat, 8 h and 12 h.
    assert_eq!(limits.len(), 2 * 2 * 4 * 2 * 2);
    let rows = table_rows(html, "Road limits");
    assert_eq!(rows.len(), limits.len() / 2);
    for (row, pair) in rows.iter().zip(limits.chunks(2)) {
        let l = &pair[0];
        assert_eq!(row[0], l["design"].as_str().unwrap());
        assert_eq!(row[1], l["load"].as_str().unwrap());
        assert_eq!(row[2], l["position"].as_str().unwrap());
        assert_eq!(row[3], l["speed_kmh"].as_f64().unwrap().to_string());
        for (j, l) in pair.iter().enumerate() {
            assert_eq!(l["shift_h"], [8.0, 12.0][j]);
            let g = l["g_d_n0_m3"].as_f64().unwrap();
            let cell = &row[4 + 3 * j];
            if l["status"] == "found" {
                // Three significant digits of G_d(n0) in 1e-6 m^3.
                let v: f64 = cell.parse().unwrap();
                assert!((v / (g * 1e6) - 1.0).abs() <= 0.005, "{cell} vs {g}");
                assert_eq!(row[6 + 3 * j], l["class"].as_str().unwrap());
                let h = l["hours"].as_f64().unwrap();
                assert!((h / [8.0, 12.0][j] - 1.0).abs() <= 0.005, "{l}");
            } else {
                assert!(
                    cell.starts_with("&lt; ") || cell.starts_with("&gt; "),
                    "{cell}"
                );
            }
        }
        // A longer shift needs a smoother road.
        let g = |l: &serde_json::Value| l["g_d_n0_m3"].as_f64().unwrap();
        if pair.iter().all(|l| l["status"] == "found") {
            assert!(g(&pair[1]) < g(&pair[0]), "{pair:?}");
        }
    }
    assert_eq!(
        table_rows(html, "Speed limits").len(),
        a["speed_limits"].as_array().unwrap().len() / 2
    );
    // The SEAT table: one row per design, load and class of the map.
    assert_eq!(table_rows(html, "SEAT of the suspended seat").len(), 16);

    // A study folder made before the limits: no advise.json, no digest of
    // it; the report still builds and says so.
    let d = dir.to_str().unwrap();
    let saved = read(&path);
    let meta_path = dir.join("study.json");
    let meta_text = read(&meta_path);
    let mut m: serde_json::Value = serde_json::from_str(&meta_text).unwrap();
    m["result_digests"]
        .as_object_mut()
        .unwrap()
        .remove("exposure/advise.json");
    std::fs::write(&meta_path, m.to_string()).unwrap();
    std::fs::remove_file(&path).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 0, "{err}");
    let old = read(&dir.join("report.html"));
    assert!(old.contains("<h2>What keeps a shift within the limit</h2>"));
    assert!(old.contains("were not run"), "the section says why");
    assert!(!old.contains("Road limits"), "no table of limits");
    assert_eq!(
        old.matches("<figure").count(),
        FIGURES.len() - 1,
        "no figure of them"
    );
    std::fs::write(&path, saved).unwrap();
    std::fs::write(&meta_path, meta_text).unwrap();
    let (code, _, err) = haulride(&["report", "--from", d]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(read(&dir.join("report.html")), html);
}

/// `study --cabin-objective a_v`: objective 1 of the optimisation is the
/// seat's three-axis vector sum, which for R is the a_v of the study's two
/// recorded runs pooled (equal lengths), and the report says so.
#[test]
fn study_with_the_a_v_cabin_objective() {
    let dir = temp_dir("a-v");
    let d = dir.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "study",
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
    let meta = json(&dir.join("study.json"));
    assert_eq!(meta["scenario"]["cabin_objective"], "a_v");
    let k = json(&dir.join("optimize/keypoints.json"));
    let r = k["R"]["cabin_accel_rms_mps2"].as_f64().unwrap();
    let wbv = json(&dir.join("wbv.json"));
    let a_v: Vec<f64> = wbv
        .as_array()
        .unwrap()
        .iter()
        .filter(|w| w["point"] == "R")
        .map(|w| w["seat_axes"]["a_v_mps2"].as_f64().unwrap())
        .collect();
    assert_eq!(a_v.len(), 2);
    let pooled = ((a_v[0].powi(2) + a_v[1].powi(2)) / 2.0).sqrt();
    assert!((r / pooled - 1.0).abs() < 1e-9, "{r} vs {pooled}");
    let html = read(&dir.join("report.html"));
    assert!(
        html.contains("(`--cabin-objective a_v`;"),
        "the report names objective 1"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_from_a_directory_without_results_says_what_to_do() {
    let dir = temp_dir("empty");
    std::fs::create_dir_all(&dir).unwrap();
    let (code, _, err) = haulride(&["report", "--from", dir.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("haulride study"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn study_resumes_an_interrupted_optimisation() {
    let dir = temp_dir("resume");
    let d = dir.to_str().unwrap();
    let opt = dir.join("optimize");
    // An optimisation stopped after two of four generations, as Ctrl-C
    // leaves it.
    let (code, _, err) = haulride(&[
        "optimize",
        "--pop",
        "24",
        "--gens",
        "4",
        "--out",
        opt.to_str().unwrap(),
        "--quiet",
        "--stop-after-gen",
        "2",
    ]);
    assert_eq!(code, 130, "{err}");
    let (code, out, err) = haulride(&["study", "--resume", "--out", d]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("report.html"), "{out}");
    assert_eq!(read(&opt.join("history.csv")).lines().count(), 1 + 4);
    assert_eq!(json(&opt.join("run.json"))["evaluations"], 96);
    let meta = json(&dir.join("study.json"));
    assert_eq!(meta["budget"], "quick");
    assert!(dir.join("report.html").exists());
    // --resume takes the budget from the checkpoint: an option that
    // contradicts it is refused, naming the stored value.
    let (code, _, err) = haulride(&["study", "--resume", "--pop", "30", "--out", d]);
    assert_eq!(code, 2, "conflicting options are refused: {err}");
    assert!(
        err.contains("`--pop` = 30") && err.contains("has --pop 24"),
        "{err}"
    );
    let (code, _, err) = haulride(&["study", "--resume", "--seed", "5", "--out", d]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("`--seed` = 5") && err.contains("has --seed 1"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
