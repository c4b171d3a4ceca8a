//! Output folders: claim, lock, replace, resume and stale temporaries.

use haulride_io::{Claim, FolderError, OutputLock, LOCK_FILE};
use std::fs;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("io_folder_{name}"));
    let _ = fs::remove_dir_all(&d);
    d
}

#[test]
fn a_fresh_claim_creates_the_folder_and_locks_it_until_dropped() {
    let d = scratch("fresh");
    let lock = OutputLock::claim(&d, Claim::Fresh).unwrap();
    assert!(d.join(LOCK_FILE).exists());
    drop(lock);
    assert!(!d.join(LOCK_FILE).exists());
    // Empty again: a second fresh claim is fine.
    OutputLock::claim(&d, Claim::Fresh).unwrap();
}

#[test]
fn a_folder_with_files_is_refused_unless_resumed_or_replaced() {
    let d = scratch("nonempty");
    fs::create_dir_all(d.join("figures")).unwrap();
    fs::write(d.join("pareto.csv"), "x\n").unwrap();
    let err = OutputLock::claim(&d, Claim::Fresh).unwrap_err();
    match &err {
        FolderError::NotEmpty { count, example, .. } => {
            assert_eq!(*count, 2);
            assert_eq!(example, "figures");
        }
        other => panic!("{other}"),
    }
    assert!(err.to_string().contains("already holds 2 file(s)"), "{err}");
    // The refused claim released its lock.
    assert!(!d.join(LOCK_FILE).exists());
    drop(OutputLock::claim(&d, Claim::Resume).unwrap());
    assert!(d.join("pareto.csv").exists());
    drop(OutputLock::claim(&d, Claim::Replace).unwrap());
    assert_eq!(fs::read_dir(&d).unwrap().count(), 0);
}

#[test]
fn a_live_lock_is_refused_and_a_stale_one_taken_over() {
    let d = scratch("locked");
    fs::create_dir_all(&d).unwrap();
    // PID 1 always exists on Linux: a live lock.
    fs::write(d.join(LOCK_FILE), "1\n").unwrap();
    let err = OutputLock::claim(&d, Claim::Resume).unwrap_err();
    if cfg!(target_os = "linux") {
        assert!(matches!(err, FolderError::Locked { pid: 1, .. }), "{err}");
        assert!(err.to_string().contains("process 1"), "{err}");
    }
    // A process id that cannot exist: a stale lock from a killed run.
    fs::write(d.join(LOCK_FILE), "4294967294\n").unwrap();
    let lock = OutputLock::claim(&d, Claim::Resume).unwrap();
    let text = fs::read_to_string(d.join(LOCK_FILE)).unwrap();
    assert_eq!(text.trim(), std::process::id().to_string());
    drop(lock);
}

#[test]
fn temporaries_of_killed_writers_are_removed_on_claim() {
    let d = scratch("temporaries");
    fs::create_dir_all(&d).unwrap();
    fs::write(d.join("checkpoint.json"), "{}").unwrap();
    fs::write(d.join(".checkpoint.json.tmp-4294967294-0"), "half").unwrap();
    fs::write(d.join(".notes.tmp-but-not-ours"), "keep").unwrap();
    drop(OutputLock::claim(&d, Claim::Resume).unwrap());
    let mut names: Vec<String> = fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, vec![".notes.tmp-but-not-ours", "checkpoint.json"]);
}

#[test]
fn an_unwritable_folder_is_reported_before_any_work() {
    // A path below a regular file cannot be created.
    let d = scratch("unwritable");
    fs::create_dir_all(&d).unwrap();
    fs::write(d.join("file"), "x").unwrap();
    let err = OutputLock::claim(&d.join("file/sub"), Claim::Fresh).unwrap_err();
    assert!(matches!(err, FolderError::File(_)), "{err}");
    assert!(err.to_string().contains("must be writable"), "{err}");
}
