//! Atomic file writing.

use haulride_io::replace_atomic as write_atomic;
use std::fs;
use std::path::PathBuf;

/// A fresh empty directory under the target dir for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("report_atomic_{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn entries(dir: &PathBuf) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn writes_and_replaces_without_leftovers() {
    let dir = scratch("replace");
    let path = dir.join("report.html");
    write_atomic(&path, b"first version, rather long").unwrap();
    assert_eq!(fs::read(&path).unwrap(), b"first version, rather long");
    write_atomic(&path, b"second").unwrap();
    assert_eq!(fs::read(&path).unwrap(), b"second");
    assert_eq!(entries(&dir), vec!["report.html".to_string()]);
}

#[test]
fn failure_leaves_target_and_directory_clean() {
    let dir = scratch("failure");
    // Renaming a file over a non-empty directory fails.
    let target = dir.join("occupied");
    fs::create_dir(&target).unwrap();
    fs::write(target.join("keep"), b"x").unwrap();
    assert!(write_atomic(&target, b"data").is_err());
    assert_eq!(entries(&dir), vec!["occupied".to_string()]);
    assert_eq!(fs::read(target.join("keep")).unwrap(), b"x");
    // A missing parent directory is an error, not a panic.
    assert!(write_atomic(dir.join("missing/sub/file.txt"), b"data").is_err());
    // A path without a file name is rejected.
    assert!(write_atomic("/", b"data").is_err());
}

#[test]
fn write_atomic_creates_parents_replaces_content_and_leaves_no_temporary() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("io_write_atomic_parents");
    let _ = std::fs::remove_dir_all(&dir);
    let path = dir.join("a/b.txt");
    haulride_io::write_atomic(&path, b"one").unwrap();
    haulride_io::write_atomic(&path, b"two").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"two");
    let names: Vec<String> = std::fs::read_dir(path.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["b.txt".to_string()]);
    haulride_io::write_json(dir.join("v.json"), &[1.5, 2.0]).unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.join("v.json")).unwrap(),
        "[\n  1.5,\n  2.0\n]\n"
    );
    let err = haulride_io::write_atomic(dir.join("a/b.txt/c"), b"x").unwrap_err();
    assert!(err.to_string().contains("b.txt"), "{err}");
}
