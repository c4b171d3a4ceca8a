//! `study` stopped in every stage (SIGINT, SIGKILL, `--stop-at`) and
//! resumed: the files of an uninterrupted study, except the wall times.

use crate::common::{fresh_dir, haulride, read};
use std::collections::BTreeMap;
use std::io::BufRead;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

/// An uninterrupted `study --quick`, run once for the tests of this file.
pub fn reference() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = fresh_dir("int-reference");
        let (code, _, err) = haulride(&[
            "study",
            "--quick",
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        dir
    })
}

/// Every file under `dir` by its relative path, with what depends on the
/// wall clock or on the folder's name taken out: the folder's path, the
/// JSON keys `wall_s` and `wall` (`run.json`, `study.json`, the
/// checkpoint's history), the checkpoint's state digest (over its
/// history's wall times), the digests in `study.json` of the files that
/// hold wall times (`optimize/history.csv`, `optimize/run.json`), the
/// `wall_s` column of `history.csv` and the line of `report.html` that
/// gives the stages' times.
fn normalised_files(dir: &Path) -> BTreeMap<String, String> {
    fn walk(dir: &Path, root: &Path, out: &mut BTreeMap<String, String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
                continue;
            }
            let rel = p.strip_prefix(root).unwrap().to_str().unwrap().to_string();
            let text = read(&p).replace(root.to_str().unwrap(), "DIR");
            out.insert(rel.clone(), normalise(&rel, &text));
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn normalise(rel: &str, text: &str) -> String {
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                for (k, x) in m.iter_mut() {
                    if k == "wall_s" || k == "wall" {
                        *x = serde_json::Value::Null;
                    } else {
                        strip(x);
                    }
                }
                if let Some(d) = m.get_mut("result_digests") {
                    for f in ["optimize/history.csv", "optimize/run.json"] {
                        assert!(d.get(f).is_some(), "result_digests names {f}");
                        d[f] = serde_json::Value::Null;
                    }
                }
                if let Some(s) = m.get_mut("digests").and_then(|d| d.get_mut("state")) {
                    *s = serde_json::Value::Null;
                }
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    if rel.ends_with(".json") {
        let mut v: serde_json::Value =
            serde_json::from_str(text).unwrap_or_else(|e| panic!("{rel}: {e}"));
        strip(&mut v);
        return serde_json::to_string_pretty(&v).unwrap();
    }
    if rel == "optimize/history.csv" {
        assert!(
            text.starts_with("generation,") && text.lines().next().unwrap().ends_with(",wall_s")
        );
        return text
            .lines()
            .map(|l| l.rsplit_once(',').unwrap().0)
            .collect::<Vec<_>>()
            .join("\n");
    }
    if rel == "report.html" {
        let stage_times = text
            .lines()
            .filter(|l| l.contains(" threads: validation "))
            .count();
        assert_eq!(stage_times, 1, "report.html gives the stages' times once");
        return text
            .lines()
            .map(|l| {
                if l.contains(" threads: validation ") {
                    "STAGE TIMES"
                } else {
                    l
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
    }
    text.to_string()
}

/// Asserts that `dir` holds the files of the reference study, no more, no
/// fewer, equal but for the wall times.
fn assert_same_files_as_the_reference(dir: &Path) {
    let want = normalised_files(reference());
    let got = normalised_files(dir);
    assert_eq!(
        got.keys().collect::<Vec<_>>(),
        want.keys().collect::<Vec<_>>(),
        "the same files"
    );
    assert!(want.len() >= 25, "{} files", want.len());
    for (f, text) in &want {
        assert!(
            got[f] == *text,
            "{f} differs from the uninterrupted study's"
        );
    }
}

/// A `study` running as a child process, its standard error read line by
/// line (the stage lines it prints when standard error is not a terminal).
struct Running {
    child: Child,
    lines: Receiver<String>,
    log: Arc<Mutex<String>>,
}

impl Running {
    fn start(args: &[&str]) -> Running {
        let mut child = Command::new(env!("CARGO_BIN_EXE_haulride"))
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let stderr = child.stderr.take().unwrap();
        let (tx, lines) = std::sync::mpsc::channel();
        let log = Arc::new(Mutex::new(String::new()));
        let keep = log.clone();
        std::thread::spawn(move || {
            for line in std::io::BufReader::new(stderr).lines() {
                let Ok(line) = line else { break };
                keep.lock().unwrap().push_str(&format!("{line}\n"));
                let _ = tx.send(line);
            }
        });
        Running { child, lines, log }
    }

    /// Waits for a line of standard error that starts with `marker`.
    fn wait_for(&self, marker: &str) {
        let until = Instant::now() + Duration::from_secs(300);
        loop {
            match self
                .lines
                .recv_timeout(until.saturating_duration_since(Instant::now()))
            {
                Ok(line) if line.starts_with(marker) => return,
                Ok(_) => {}
                Err(RecvTimeoutError::Timeout | RecvTimeoutError::Disconnected) => {
                    panic!("no `{marker}` line: {}", self.log.lock().unwrap())
                }
            }
        }
    }

    fn signal(&self, signal: i32) {
        let pid = i32::try_from(self.child.id()).unwrap();
        // SAFETY: kill(2) on our own child's pid has no memory effects.
        assert_eq!(unsafe { libc::kill(pid, signal) }, 0);
    }

    /// Waits for the end: the exit status and standard error.
    fn finish(mut self) -> (std::process::ExitStatus, String) {
        let status = self.child.wait().unwrap();
        // The reader thread ends with the pipe.
        while self.lines.recv_timeout(Duration::from_secs(10)).is_ok() {}
        let log = self.log.lock().unwrap().clone();
        (status, log)
    }
}

const VALIDATION: &str = "study stage: validation";
const EXPOSURE: &str = "study stage: exposure map";

/// SIGINT and SIGKILL sent to a running `study --quick` in the validation
/// (before the first checkpoint), the optimisation and the exposure map;
/// `--resume` after each gives, in the end, the uninterrupted study's files.
#[test]
fn sigint_and_sigkill_in_three_stages_resume_to_the_uninterrupted_files() {
    reference();
    let dir = fresh_dir("int-signals");
    let d = dir.to_str().unwrap();
    let checkpoint = dir.join("optimize/checkpoint.json");

    // SIGKILL in the validation: no checkpoint yet, so --resume starts the
    // study again from the settings it was started with (--quick).
    let run = Running::start(&["study", "--quick", "--out", d]);
    run.wait_for(VALIDATION);
    run.signal(libc::SIGKILL);
    let (status, log) = run.finish();
    assert_eq!(status.signal(), Some(libc::SIGKILL), "{log}");
    assert!(
        !checkpoint.exists(),
        "killed before the first checkpoint: {log}"
    );
    assert!(dir.join("optimize/start.json").exists(), "{log}");

    // SIGINT in the validation of that resumed start: exit 130 at its end,
    // saying that --resume starts it again.
    let run = Running::start(&["study", "--resume", "--out", d]);
    run.wait_for(VALIDATION);
    run.signal(libc::SIGINT);
    let (status, log) = run.finish();
    assert_eq!(status.code(), Some(130), "{log}");
    assert!(
        log.contains("stopped before its first checkpoint")
            && log.contains("interrupted during validation")
            && log.contains("--resume"),
        "{log}"
    );
    assert!(!checkpoint.exists(), "{log}");

    // SIGINT in the first generation: it ends with a checkpoint.
    let run = Running::start(&["study", "--resume", "--out", d]);
    run.wait_for("study stage: optimisation");
    run.signal(libc::SIGINT);
    let (status, log) = run.finish();
    assert_eq!(status.code(), Some(130), "{log}");
    assert!(log.contains("stopped during the optimisation"), "{log}");
    assert!(checkpoint.exists(), "{log}");

    // SIGKILL in the optimisation, after its second generation.
    let run = Running::start(&["study", "--resume", "--out", d]);
    run.wait_for("study generation: 2/4");
    run.signal(libc::SIGKILL);
    let (status, log) = run.finish();
    assert_eq!(status.signal(), Some(libc::SIGKILL), "{log}");
    assert!(
        !log.contains("study stage: R and O"),
        "killed in the optimisation: {log}"
    );

    // SIGINT in the exposure map, some cells into it: exit 130 between
    // cells, no map and no study.json written.
    let run = Running::start(&["study", "--resume", "--out", d]);
    run.wait_for(EXPOSURE);
    std::thread::sleep(Duration::from_secs(2));
    run.signal(libc::SIGINT);
    let sent = Instant::now();
    let (status, log) = run.finish();
    eprintln!(
        "SIGINT in the exposure map: exit {:?} {:.2} s after the signal",
        status.code(),
        sent.elapsed().as_secs_f64()
    );
    assert_eq!(status.code(), Some(130), "{log}");
    assert!(log.contains("interrupted during the exposure map"), "{log}");
    assert!(!dir.join("study.json").exists());
    assert!(!dir.join("exposure/sweep.json").exists());

    // SIGKILL in the exposure map.
    let run = Running::start(&["study", "--resume", "--out", d]);
    run.wait_for(EXPOSURE);
    std::thread::sleep(Duration::from_secs(2));
    run.signal(libc::SIGKILL);
    let (status, log) = run.finish();
    assert_eq!(status.signal(), Some(libc::SIGKILL), "{log}");
    assert!(!dir.join("study.json").exists(), "{log}");

    let (code, _, err) = haulride(&["study", "--resume", "--quiet", "--out", d]);
    assert_eq!(code, 0, "{err}");
    assert_same_files_as_the_reference(&dir);
    let _ = std::fs::remove_dir_all(dir);
}

/// `study --stop-at` in every stage, one after another in one folder:
/// exit 130 each time with the stage named, nothing of a finished study
/// left (no `study.json`), and the last `--resume` gives the uninterrupted
/// study's files.
#[test]
fn a_study_stopped_in_every_stage_resumes_to_the_uninterrupted_files() {
    reference();
    let dir = fresh_dir("int-stop-at");
    let d = dir.to_str().unwrap();
    // In the validation, before any checkpoint: --resume starts again.
    let (code, _, err) = haulride(&["study", "--quick", "--out", d, "--stop-at", "validation"]);
    assert_eq!(code, 130, "{err}");
    assert!(
        err.contains("interrupted during validation") && err.contains("--resume"),
        "{err}"
    );
    // A --resume contradicting the settings it started with is refused.
    let (code, _, err) = haulride(&["study", "--resume", "--out", d, "--seed", "7"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--seed") && err.contains('7') && err.contains('1'),
        "{err}"
    );
    // A folder with no study in it has nothing to continue.
    let empty = fresh_dir("int-empty");
    std::fs::create_dir_all(&empty).unwrap();
    let (code, _, err) = haulride(&["study", "--resume", "--out", empty.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("nothing to continue"), "{err}");
    let _ = std::fs::remove_dir_all(empty);
    let stops = [
        (
            "optimisation",
            "--resume",
            "stopped during the optimisation",
        ),
        (
            "holdout",
            "--resume",
            "interrupted during the held-out validation",
        ),
        ("designs", "--resume", "interrupted during R and O runs"),
        ("exposure", "--resume", "interrupted during exposure map"),
        (
            "advise",
            "--resume",
            "interrupted during road and speed limits of a shift",
        ),
        (
            "report",
            "--resume",
            "interrupted during figures and report",
        ),
    ];
    for (stage, first, said) in stops {
        let (code, _, err) = haulride(&["study", first, "--out", d, "--stop-at", stage]);
        assert_eq!(code, 130, "{stage}: {err}");
        assert!(err.contains(said), "{stage}: {err}");
        assert!(err.contains("--resume"), "{stage}: {err}");
        assert!(dir.join("optimize/checkpoint.json").exists(), "{stage}");
        if stage != "report" {
            assert!(!dir.join("study.json").exists(), "{stage}: no study.json");
        }
        if stage != "report" && stage != "advise" {
            assert!(!dir.join("exposure/sweep.json").exists(), "{stage}");
        }
        if stage != "report" {
            assert!(!dir.join("exposure/advise.json").exists(), "{stage}");
        }
    }
    let (code, _, err) = haulride(&["study", "--resume", "--quiet", "--out", d]);
    assert_eq!(code, 0, "{err}");
    assert_same_files_as_the_reference(&dir);
    let _ = std::fs::remove_dir_all(dir);
}
