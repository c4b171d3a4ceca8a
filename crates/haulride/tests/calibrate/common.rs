//! Shared helpers: short scenarios keep every test fast.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// A scratch folder under Cargo's test space, emptied first.
pub fn fresh_dir(name: &str) -> PathBuf {
    let d =
        Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("calib-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A minimal valid target file with `body` appended (short runs, one seed).
pub fn file_with(body: &str) -> String {
    format!(
        r#"seeds = [1]
[scenario.validation]
duration_s = 4.0
[scenario.tuning]
duration_s = 18.0
{body}
"#
    )
}

/// One valid target.
pub const ONE_TARGET: &str = r#"
[[target]]
scenario = "tuning"
quantity = "cabin_accel_rms_mps2"
value = 1.5
"#;
