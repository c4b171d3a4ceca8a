//! Helpers shared by the command-line tests: run the binary, scratch
//! directories, file reading.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs `haulride ARGS`; returns (exit code, stdout, stderr).
pub fn haulride(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_haulride"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A path under Cargo's scratch space for integration tests, removed if it
/// existed and not created (for commands that create their output folder).
pub fn fresh_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Like [`fresh_dir`], but created and empty.
pub fn empty_dir(name: &str) -> PathBuf {
    let d = fresh_dir(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A file's text, or a panic naming the file.
pub fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The JSON of a command's output, or a panic showing the text.
pub fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("{e}: {text}"))
}

/// A scenario file in `dir` of two roads (seeds 1-2) with the paper's runs
/// cut to 4 s and no manoeuvres, so an optimisation takes seconds; its path.
pub fn two_short_roads(dir: &Path) -> String {
    let p = dir.join("short.toml");
    std::fs::write(
        &p,
        "seeds = \"1-2\"\nduration_s = 4\nmanoeuvres = \"none\"\n",
    )
    .unwrap();
    p.display().to_string()
}
