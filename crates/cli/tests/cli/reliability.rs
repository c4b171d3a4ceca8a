//! The one run-output discipline of every command that writes results
//! (`eval-batch`, `calibrate`, `sweep`), failures that stay failures, values
//! checked as values, and eval-batch's streamed, resumable rows.

use crate::common::{empty_dir, fresh_dir, haulride, read};
use std::path::Path;

const HEADER: &str = "P_g0f_kpa,P_g0r_kpa,V_g0f_l,V_g0r_l,D_ballf_mm,D_ballr_mm,D_dvf_mm,D_dvr_mm";

/// A scenario file of one short road, so a design takes milliseconds.
fn short_scenarios(dir: &Path) -> String {
    let p = dir.join("short.toml");
    std::fs::write(
        &p,
        "seeds = [1]\nduration_s = 4.0\nmanoeuvres = \"none\"\n[[runs]]\nload = \"empty\"\nspeed_kmh = 30\n",
    )
    .unwrap();
    p.to_str().unwrap().to_string()
}

/// `n` designs inside the preset's bounds, all different.
fn designs(dir: &Path, n: usize) -> String {
    let mut s = format!("{HEADER}\n");
    for i in 0..n {
        let f = i as f64 / n as f64;
        s.push_str(&format!(
            "{},{},{},{},15.9,15.9,4.5,7.3\n",
            2400.0 + 400.0 * f,
            1700.0 + 200.0 * f,
            5.0 + f,
            3.0 + f
        ));
    }
    let p = dir.join("designs.csv");
    std::fs::write(&p, s).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn eval_batch_claims_its_output_before_computing() {
    let dir = empty_dir("rel-claim");
    let d = designs(&dir, 2);
    let sc = short_scenarios(&dir);
    // The output is never an input.
    let (code, _, err) = haulride(&["eval-batch", "--designs", &d, "--out", &d]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--designs") && err.contains("never replaces an input"),
        "{err}"
    );
    assert_eq!(
        read(Path::new(&d)).lines().count(),
        3,
        "the input is untouched"
    );
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        &sc,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--scenarios"), "{err}");
    // An unwritable output is found before any design runs.
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--out",
        "/proc/haulride-cannot/r.csv",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("/proc/haulride-cannot") && err.contains("writable"),
        "{err}"
    );
    assert!(!err.contains("designs on"), "nothing was computed: {err}");
    // A finished table is another run's: refused unless --force.
    let out = dir.join("r.csv");
    let o = out.to_str().unwrap();
    let args = [
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        o,
    ];
    let (code, _, err) = haulride(&args);
    assert_eq!(code, 0, "{err}");
    let first = read(&out);
    let (code, _, err) = haulride(&args);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--force"), "{err}");
    let mut forced = args.to_vec();
    forced.push("--force");
    let (code, _, err) = haulride(&forced);
    assert_eq!(code, 0, "{err}");
    assert_eq!(read(&out), first);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn eval_batch_streams_its_rows_and_resumes_to_the_uninterrupted_table() {
    let dir = empty_dir("rel-stream");
    let d = designs(&dir, 40);
    let sc = short_scenarios(&dir);
    let whole = dir.join("whole.csv");
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        whole.to_str().unwrap(),
        "--threads",
        "1",
    ]);
    assert_eq!(code, 0, "{err}");
    let parted = dir.join("parted.csv");
    let p = parted.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        p,
        "--stop-after-rows",
        "17",
    ]);
    assert_eq!(code, 130, "{err}");
    assert!(
        err.contains("stopped after 17 of 40") && err.contains("--resume"),
        "{err}"
    );
    assert!(!parted.exists(), "an unfinished table is not in place");
    let partial = dir.join(".parted.csv.partial");
    assert_eq!(
        read(&partial).lines().count(),
        2 + 17,
        "the rows computed are kept"
    );
    // Re-running without --resume would lose them: refused.
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        p,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--resume"), "{err}");
    // Other inputs do not continue these rows.
    let (code, _, err) = haulride(&["eval-batch", "--designs", &d, "--out", p, "--resume"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("other inputs"), "{err}");
    // A row cut by a kill is dropped and computed again.
    let text = read(&partial);
    std::fs::write(&partial, &text[..text.len() - 7]).unwrap();
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        p,
        "--resume",
        "--threads",
        "2",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("the first 16 from the interrupted run"),
        "{err}"
    );
    assert_eq!(
        read(&parted),
        read(&whole),
        "identical to the uninterrupted table"
    );
    assert!(!partial.exists());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn eval_batch_rows_are_checked_as_values() {
    let dir = empty_dir("rel-rows");
    let out = fresh_dir("rel-rows-out").join("r.csv");
    let o = out.to_str().unwrap();
    let file = dir.join("d.csv");
    let f = file.to_str().unwrap();
    let run = |text: &str, extra: &[&str]| {
        std::fs::write(&file, text).unwrap();
        let mut args = vec!["eval-batch", "--designs", f, "--out", o, "--force"];
        args.extend_from_slice(extra);
        haulride(&args)
    };
    // Outside the truck's design bounds: refused naming file, line, key,
    // value and the bounds; evaluated and marked with the flag.
    let outside = format!(
        "{HEADER}\n2600,1800,5.18,3.11,15.9,15.9,4.5,7.3\n9000,1800,5.18,3.11,15.9,15.9,4.5,7.3\n"
    );
    let (code, _, err) = run(&outside, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("d.csv, line 3")
            && err.contains("P_g0f_kpa")
            && err.contains("9000")
            && err.contains("design bounds")
            && err.contains("--allow-outside-bounds"),
        "{err}"
    );
    let (code, _, err) = run(&outside, &["--allow-outside-bounds"]);
    // The design outside has no equilibrium: a failed row with its reason.
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("1 failed") && err.contains("1 outside the design bounds"),
        "{err}"
    );
    let table = read(&out);
    let rows: Vec<&str> = table.lines().collect();
    assert!(rows[1].ends_with(",,"), "{}", rows[1]);
    assert!(rows[2].contains("P_g0f_kpa=9000"), "{}", rows[2]);
    assert!(
        rows[2].contains("equilibrium"),
        "the failure's reason: {}",
        rows[2]
    );
    // A duplicated column.
    let (code, _, err) = run(
        &format!("{HEADER},P_g0f_kpa\n2600,1800,5.18,3.11,15.9,15.9,4.5,7.3,2600\n"),
        &[],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("`P_g0f_kpa` appears twice"), "{err}");
    // Decimal commas, quoted or splitting the row, and a semicolon file.
    let (code, _, err) = run(
        &format!("{HEADER}\n2600,1800,\"5,18\",3.11,15.9,15.9,4.5,7.3\n"),
        &[],
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("decimal comma") && err.contains("line 2"),
        "{err}"
    );
    let (code, _, err) = run(
        &format!("{HEADER}\n2600,1800,5,18,3.11,15.9,15.9,4.5,7.3\n"),
        &[],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("decimal point"), "{err}");
    let (code, _, err) = run(
        &format!(
            "{}\n2600;1800;5,18;3,11;15,9;15,9;4,5;7,3\n",
            HEADER.replace(',', ";")
        ),
        &[],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("semicolons"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn evaluate_on_several_roads_fails_when_a_road_fails() {
    let dir = empty_dir("rel-evaluate");
    let design = dir.join("bad.json");
    std::fs::write(&design, r#"{"P_g0f_kpa": 9000}"#).unwrap();
    let p = design.to_str().unwrap();
    let (code, out, err) = haulride(&["evaluate", "--design", p, "--road-seeds", "2"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("cannot be evaluated on every scenario"),
        "{err}"
    );
    assert!(!out.contains("mean ± sd") && !out.contains("-inf"), "{out}");
    let (code, out, _) = haulride(&["evaluate", "--design", p, "--road-seeds", "2", "--json"]);
    assert_eq!(code, 1);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        v["failure"].as_str().unwrap().contains("equilibrium"),
        "{out}"
    );
    assert!(v["summary"].is_null());
    assert!(v["rows"][0]["cabin_accel_rms_mps2"].is_null());
    assert!(!out.contains("inf") && !out.contains("NaN"), "{out}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn scenario_files_are_checked_as_values() {
    let dir = empty_dir("rel-scenarios");
    let p = dir.join("s.toml");
    let s = p.to_str().unwrap();
    for (text, needle) in [
        ("seeds = [1]\ndt_s = 1e-7\n", "dt_s"),
        ("seeds = [1]\nroad = [\"D\", \"D\"]\n", "only once"),
        (
            "seeds = [1]\nloads = [\"empty\", \"empty\"]\nspeeds_kmh = [20]\n",
            "only once",
        ),
    ] {
        std::fs::write(&p, text).unwrap();
        let (code, _, err) = haulride(&["evaluate", "--scenarios", s]);
        assert_eq!(code, 2, "{text}: {err}");
        assert!(
            err.contains("s.toml") && err.contains(needle),
            "{text}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}

const TARGETS: &str = r#"
seeds = [1]
[scenario.tuning]
duration_s = 18.0
[search]
global_samples = 1
local_iterations = 2

[[parameter]]
key = "cabin.c_c_ns_per_m"
min = 4.0e3
max = 1.6e4

[[target]]
scenario = "tuning"
quantity = "cabin_accel_rms_mps2"
value = 1.5
"#;

#[test]
fn calibrate_claims_its_folder_and_refuses_edited_checkpoints() {
    let dir = empty_dir("rel-calib");
    let targets = dir.join("t.toml");
    std::fs::write(&targets, TARGETS).unwrap();
    let t = targets.to_str().unwrap();
    let out = fresh_dir("rel-calib-out");
    let o = out.to_str().unwrap();
    let (code, _, err) = haulride(&[
        "calibrate",
        "--targets",
        t,
        "--out",
        o,
        "--quiet",
        "--stop-after",
        "1",
    ]);
    assert_eq!(code, 130, "{err}");
    // The same command again would replace the checkpoint: refused.
    let (code, _, err) = haulride(&["calibrate", "--targets", t, "--out", o, "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--resume") && err.contains("--force"), "{err}");
    // --out beside --resume must be the folder resumed.
    let (code, _, err) = haulride(&["calibrate", "--resume", o, "--out", "elsewhere"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--out") && err.contains("elsewhere"), "{err}");
    // The target file as an output folder's content to replace.
    let (code, _, err) = haulride(&[
        "calibrate",
        "--targets",
        t,
        "--out",
        dir.to_str().unwrap(),
        "--force",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--targets") && err.contains("holds"), "{err}");
    assert!(targets.exists());
    // An edited checkpoint is refused.
    let cp_path = out.join("checkpoint.json");
    let cp = read(&cp_path);
    std::fs::write(&cp_path, cp.replace("value = 1.5", "value = 2.5")).unwrap();
    let (code, _, err) = haulride(&["calibrate", "--resume", o, "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("edited or corrupted") && err.contains("inputs"),
        "{err}"
    );
    std::fs::write(&cp_path, &cp).unwrap();
    let (code, _, err) = haulride(&["calibrate", "--resume", o, "--quiet"]);
    assert_eq!(code, 0, "{err}");
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(out);
}

#[test]
fn target_files_are_checked_as_values() {
    let dir = empty_dir("rel-targets");
    let targets = dir.join("t.toml");
    let t = targets.to_str().unwrap();
    let out = fresh_dir("rel-targets-out");
    let o = out.to_str().unwrap();
    for (text, needles) in [
        (TARGETS.replace("value = 1.5", "value = -1.5"), vec!["target[0]", "-1.5", "at least 0"]),
        (
            TARGETS.replace("min = 4.0e3", "min = -4.0e3"),
            vec!["parameter[0]", ".min", "-4000", "the truck does not allow it"],
        ),
        (
            TARGETS.replace("cabin.c_c_ns_per_m", "road.waviness").replace("min = 4.0e3", "min = 0").replace("max = 1.6e4", "max = 100"),
            vec!["road.waviness", "[0, 100]", "[1, 4]"],
        ),
        (
            format!(
                "{TARGETS}\n[[target]]\nscenario = \"validation\"\nquantity = \"gas_pressure_rms_kpa\"\nstrut = \"FL\"\nload = \"empty\"\nvalue = -300\n"
            ),
            vec!["target[1]", "-300", "greater than 0 kPa"],
        ),
    ] {
        std::fs::write(&targets, &text).unwrap();
        let (code, _, err) = haulride(&["calibrate", "--targets", t, "--out", o, "--force", "--quiet"]);
        assert_eq!(code, 2, "{err}");
        for n in needles {
            assert!(err.contains(n) && err.contains("t.toml"), "{n}: {err}");
        }
    }
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(out);
}

#[test]
fn sweep_claims_its_folder() {
    let dir = empty_dir("rel-sweep");
    std::fs::write(dir.join("sweep.csv"), "another run\n").unwrap();
    let d = dir.to_str().unwrap();
    let (code, _, err) = haulride(&["sweep", "--out", d, "--quiet"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("already holds") && err.contains("--force"),
        "{err}"
    );
    assert!(!err.contains("--resume"), "sweep has no --resume: {err}");
    let design = dir.join("o.json");
    std::fs::write(&design, "{}").unwrap();
    let (code, _, err) = haulride(&[
        "sweep",
        "--out",
        d,
        "--force",
        "--designs",
        design.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--designs") && err.contains("holds"), "{err}");
    assert_eq!(read(&dir.join("sweep.csv")), "another run\n");
    let (code, _, err) = haulride(&["sweep", "--out", "/proc/haulride-cannot", "--quiet"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("writable"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn sigint_stops_eval_batch_with_its_rows_kept_and_resume_finishes_it_identically() {
    use std::process::{Command, Stdio};
    let dir = empty_dir("rel-sigint");
    let d = designs(&dir, 600);
    let sc = short_scenarios(&dir);
    let parted = dir.join("parted.csv");
    let p = parted.to_str().unwrap();
    let partial = dir.join(".parted.csv.partial");
    let log = std::fs::File::create(dir.join("stderr.txt")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_haulride"))
        .args([
            "eval-batch",
            "--designs",
            &d,
            "--scenarios",
            &sc,
            "--out",
            p,
            "--threads",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .unwrap();
    // Signal once the first batch is on disk.
    let rows = |path: &Path| {
        std::fs::read_to_string(path).map_or(0, |t| t.lines().count().saturating_sub(2))
    };
    let start = std::time::Instant::now();
    while rows(&partial) == 0 && start.elapsed() < std::time::Duration::from_secs(120) {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let pid = i32::try_from(child.id()).unwrap();
    // SAFETY: kill(2) on our own child's pid has no memory effects.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGINT) }, 0);
    let status = child.wait().unwrap();
    let err = read(&dir.join("stderr.txt"));
    assert_eq!(status.code(), Some(130), "{err}");
    let kept = rows(&partial);
    assert!(kept > 0 && kept < 600, "{kept} rows kept: {err}");
    assert!(!parted.exists());
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        p,
        "--resume",
    ]);
    assert_eq!(code, 0, "{err}");
    let whole = dir.join("whole.csv");
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        whole.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(read(&parted), read(&whole));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn long_commands_print_their_estimate_and_refuse_past_the_limit_unless_yes() {
    let dir = empty_dir("rel-budget");
    // A sweep of 64 cells x 100 seeds of 10^4 s each (a grid of days):
    // refused before any run.
    let out = dir.join("sweep");
    let o = out.to_str().unwrap();
    let seeds: Vec<String> = (1..=100).map(|s| s.to_string()).collect();
    let seeds = seeds.join(",");
    let (code, _, err) = haulride(&[
        "sweep",
        "--duration-s",
        "10000",
        "--seeds",
        &seeds,
        "--out",
        o,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("about 6400 truck runs") && err.contains("6.400e7 s") && err.contains("--yes"),
        "{err}"
    );
    // 10 000 held-out roads with a thousand front designs re-run on them:
    // past the driving limit (the roads are streamed, so not their memory).
    let (code, _, err) = haulride(&[
        "optimize",
        "--holdout-seeds",
        "10000",
        "--holdout-front",
        "1000",
        "--out",
        dir.join("opt").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("`--holdout-seeds` = 10000")
            && err.contains("about 20100000 truck runs")
            && err.contains("--yes"),
        "{err}"
    );
    assert!(
        !dir.join("opt").exists(),
        "refused before the folder is claimed"
    );
    // eval-batch prints its estimate.
    let d = designs(&dir, 3);
    let sc = short_scenarios(&dir);
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        &d,
        "--scenarios",
        &sc,
        "--out",
        dir.join("r.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("estimate of eval-batch: about 3 truck runs, 1.200e1 s"),
        "{err}"
    );
    // A calibration of many samples over long runs.
    let targets = dir.join("t.toml");
    std::fs::write(
        &targets,
        TARGETS
            .replace("global_samples = 1", "global_samples = 90000")
            .replace("duration_s = 18.0", "duration_s = 3600.0"),
    )
    .unwrap();
    let (code, _, err) = haulride(&[
        "calibrate",
        "--targets",
        targets.to_str().unwrap(),
        "--out",
        dir.join("cal").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("calibrate: about") && err.contains("--yes"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

/// Values that cannot be, refused before any run: a payload beyond what
/// the truck carries, a level, speed, load, seed or design given twice in
/// a sweep, key points of another truck, a repeated eval-batch row; and a
/// road level far below class A named so, not "class A".
#[test]
fn payloads_sweep_grids_keypoints_and_road_levels_are_checked_as_values() {
    let dir = empty_dir("rel-values");
    let o = dir.join("sweep");
    let o = o.to_str().unwrap();
    // 1.2 times the preset's 64 t.
    for args in [
        vec!["simulate", "--load", "999", "--duration-s", "10"],
        vec!["sweep", "--loads", "999", "--out", o],
    ] {
        let (code, _, err) = haulride(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains("999 t")
                && err.contains("from 0 to 76.8 t")
                && err.contains("payload.m_p_kg` = 64 t")
                && err.contains("--load"),
            "{err}"
        );
        assert!(!err.contains("equilibrium"), "{err}");
    }
    let (code, _, err) = haulride(&["simulate", "--load", "76.8", "--duration-s", "10"]);
    assert_eq!(code, 0, "the ceiling itself is allowed: {err}");
    for (flag, value, named) in [
        ("--classes", "C,D,C", "class C"),
        ("--gd0", "0.001,0.001", "G_d 1000e-6"),
        ("--speeds-kmh", "10,20,10", "10"),
        ("--loads", "loaded,64", "64 t"),
        ("--seeds", "1,2,1", "1"),
        ("--designs", "R,R", "R"),
    ] {
        let (code, _, err) = haulride(&["sweep", flag, value, "--out", o]);
        assert_eq!(code, 2, "{flag} {value}: {err}");
        assert!(
            err.contains(&format!("= {named} is not allowed")) && err.contains("given twice"),
            "{flag} {value}: {err}"
        );
        assert!(
            !err.contains("estimate of"),
            "refused before the estimate: {err}"
        );
    }
    // Design files called O.json in two folders beside the key point O get
    // names of their own; the same file twice is refused.
    let (a_dir, b_dir) = (dir.join("semi"), dir.join("active"));
    for d in [&a_dir, &b_dir] {
        std::fs::create_dir_all(d).unwrap();
        std::fs::write(d.join("O.json"), r#"{"D_dvf_mm": 4.0}"#).unwrap();
    }
    let (fa, fb) = (a_dir.join("O.json"), b_dir.join("O.json"));
    let files = format!("O,{},{}", fa.display(), fb.display());
    let (code, out, err) = haulride(&[
        "sweep",
        "--designs",
        &files,
        "--classes",
        "D",
        "--speeds-kmh",
        "20",
        "--loads",
        "empty",
        "--seeds",
        "1",
        "--duration-s",
        "10",
        "--out",
        o,
        "--force",
        "--quiet",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let mut names: Vec<String> = v["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["design"].as_str().unwrap().to_string())
        .collect();
    names.dedup();
    assert_eq!(names.len(), 3, "{names:?}");
    assert!(names.contains(&"active/O".to_string()), "{names:?}");
    let twice = format!("{},{}", fa.display(), fa.display());
    let (code, _, err) = haulride(&["sweep", "--designs", &twice, "--out", o, "--force"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("given twice"), "{err}");
    // Key points of another truck: named from the run's checkpoint beside
    // them, or from their design R without one.
    let study = crate::interrupts::reference();
    let preset = read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/cat775.toml"));
    let heavier = dir.join("heavier.toml");
    std::fs::write(
        &heavier,
        preset
            .replace("m_b0_kg = 29700.0", "m_b0_kg = 31000.0")
            .replace(
                "name = \"CAT 775 (haulride calibrated preset)\"",
                "name = \"Heavier 775\"",
            ),
    )
    .unwrap();
    let kp = study.join("optimize/keypoints.json");
    let (code, _, err) = haulride(&[
        "sweep",
        "--keypoints",
        kp.to_str().unwrap(),
        "--truck",
        heavier.to_str().unwrap(),
        "--out",
        o,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("key points of the truck `CAT 775 (haulride calibrated preset)`")
            && err.contains("`Heavier 775`"),
        "{err}"
    );
    let alone = dir.join("keypoints.json");
    std::fs::copy(&kp, &alone).unwrap();
    let stiffer = dir.join("stiffer.toml");
    std::fs::write(
        &stiffer,
        preset.replacen("P_g0_kpa = 2600.0", "P_g0_kpa = 2900.0", 1),
    )
    .unwrap();
    let (code, _, err) = haulride(&[
        "sweep",
        "--keypoints",
        alone.to_str().unwrap(),
        "--truck",
        stiffer.to_str().unwrap(),
        "--out",
        o,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("another truck")
            && err.contains("P_g0f 2600 kPa")
            && err.contains("P_g0f 2900 kPa"),
        "{err}"
    );
    // A repeated design row.
    let d = dir.join("repeated.csv");
    std::fs::write(
        &d,
        format!("{HEADER}\n2600,1800,5.18,3.11,15.9,15.9,4.5,7.3\n2500,1800,5.18,3.11,15.9,15.9,4.5,7.3\n2600,1800,5.18,3.11,15.9,15.9,4.5,7.3\n"),
    )
    .unwrap();
    let (code, _, err) = haulride(&[
        "eval-batch",
        "--designs",
        d.to_str().unwrap(),
        "--out",
        dir.join("r.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("line 4 repeats the design of line 2"), "{err}");
    // A level far below class A.
    let r = dir.join("smooth.csv");
    let (code, out, err) = haulride(&["road", "--gd0", "1e-9", "--out", r.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("below class A") && !out.contains("class A)"),
        "{out}"
    );
    assert!(out.contains("1.00e-9"), "the level keeps its digits: {out}");
    let (code, out, _) = haulride(&["road", "--gd0", "1e-5", "--out", r.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(out.contains("(class A)"), "{out}");
    let _ = std::fs::remove_dir_all(dir);
}
