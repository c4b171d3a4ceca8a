//! The profile reader used in the simulator's hot loop (docs/model.md Section 7).

use haulride::road::{generate, RoadError, RoadProfile, RoadSpec, TrackSample};

#[test]
fn hand_made_profile_interpolation_and_slope() {
    // S = 0, 0.05, 0.10, 0.15, 0.20
    let left = vec![0.0, 0.01, 0.03, 0.03, -0.01];
    let right = vec![0.0, -0.005, 0.0, 0.02, 0.02];
    let p = RoadProfile::new(0.05, left, right).unwrap();
    assert!((p.length() - 0.2).abs() < 1e-15);
    let cases = [
        // s, left, right, dleft, dright
        (0.0, 0.0, 0.0, 0.2, -0.1),
        (0.025, 0.005, -0.0025, 0.2, -0.1),
        (0.06, 0.014, -0.004, 0.4, 0.1),
        (0.125, 0.03, 0.01, 0.0, 0.4),
        (0.19, -0.002, 0.02, -0.8, 0.0),
    ];
    for (s, l, r, dl, dr) in cases {
        let q = p.sample(s);
        assert!((q.left - l).abs() < 1e-14, "left at {s}: {}", q.left);
        assert!((q.right - r).abs() < 1e-14, "right at {s}: {}", q.right);
        assert!(
            (q.dleft_ds - dl).abs() < 1e-12,
            "dleft at {s}: {}",
            q.dleft_ds
        );
        assert!(
            (q.dright_ds - dr).abs() < 1e-12,
            "dright at {s}: {}",
            q.dright_ds
        );
    }
    assert_eq!(p.sample(-0.01), TrackSample::default());
    let end = p.sample(0.3);
    assert_eq!((end.left, end.right, end.dleft_ds), (-0.01, 0.02, 0.0));
}

#[test]
fn generated_profile_reader_is_consistent_with_its_grid() {
    let p = generate(&RoadSpec::new(2000e-6, 3.6, 3)).unwrap();
    let dx = p.dx();
    for j in [0, 7, 1234, 19_999] {
        let s = j as f64 * dx;
        let q = p.sample(s);
        assert!((q.left - p.left()[j]).abs() < 1e-15);
        assert!((q.right - p.right()[j]).abs() < 1e-15);
        let mid = p.sample(s + 0.5 * dx);
        let slope = (p.left()[j + 1] - p.left()[j]) / dx;
        assert!((mid.dleft_ds - slope).abs() < 1e-12 * slope.abs().max(1e-3));
        assert!((mid.left - 0.5 * (p.left()[j] + p.left()[j + 1])).abs() < 1e-15);
    }
}

#[test]
fn running_past_the_end_is_an_error() {
    let p = generate(&RoadSpec::new(2000e-6, 3.6, 3)).unwrap();
    p.check_covers(1000.0).unwrap();
    p.check_covers(417.0).unwrap();
    let err = p.check_covers(1000.5).unwrap_err();
    assert!(matches!(err, RoadError::ProfileTooShort { .. }));
    assert!(err.to_string().contains("1000.5"), "{err}");
}
