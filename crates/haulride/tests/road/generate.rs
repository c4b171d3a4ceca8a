//! Generation of a random road: FFT against the direct sum of paper Eq. (13),
//! fade-in, reproducibility (docs/model.md Section 7).

use haulride::road::{fade_in_factor, generate, harmonics, RoadError, RoadSpec};
use haulride_optim::rng::Rng;

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|q| q * q).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn fft_grid_equals_the_direct_harmonic_sum() {
    let spec = RoadSpec::new(2000e-6, 3.6, 21);
    let h = harmonics(&spec).unwrap();
    let p = generate(&spec).unwrap();
    let (scale_l, scale_r) = (rms(p.left()), rms(p.right()));
    assert!(scale_l > 0.0 && scale_r > 0.0);
    let mut pick = Rng::new(99);
    let mut indices: Vec<usize> = (0..12).map(|_| pick.below(p.n_points())).collect();
    indices.extend([0, 1, 150, p.n_points() - 1]);
    for j in indices {
        let s = j as f64 * p.dx();
        let (l, r) = h.evaluate(s);
        let f = fade_in_factor(s, spec.fade_in_m);
        assert!(
            (p.left()[j] - f * l).abs() <= 1e-9 * scale_l,
            "left at S = {s}: {} vs {}",
            p.left()[j],
            f * l
        );
        assert!(
            (p.right()[j] - f * r).abs() <= 1e-9 * scale_r,
            "right at S = {s}: {} vs {}",
            p.right()[j],
            f * r
        );
    }
}

#[test]
fn amplitudes_follow_eq_14() {
    let spec = RoadSpec::new(1024e-6, 3.6, 1);
    let h = harmonics(&spec).unwrap();
    for (n, a) in h.n.iter().zip(&h.amplitude) {
        let g = 1024e-6 * (n / 0.1f64).powi(-2);
        assert!((a / (2.0 * g * h.dn).sqrt() - 1.0).abs() < 1e-12);
    }
    // variance of the sum = sum a^2/2 = integral of G_d over the band
    let var: f64 = h.amplitude.iter().map(|a| a * a / 2.0).sum();
    let exact = 1024e-6 * 0.01 * (1.0 / spec.n_min - 1.0 / spec.n_max);
    assert!((var / exact - 1.0).abs() < 0.03, "{var} vs {exact}");
}

#[test]
fn fade_in_starts_flat_and_ends_after_ten_metres() {
    let spec = RoadSpec::new(2000e-6, 3.6, 8);
    let mut unfaded = spec.clone();
    unfaded.fade_in_m = 0.0;
    let p = generate(&spec).unwrap();
    let raw = generate(&unfaded).unwrap();
    assert_eq!(p.left()[0], 0.0);
    assert_eq!(p.right()[0], 0.0);
    assert!(
        raw.left()[0].abs() > 0.0,
        "the unfaded road starts at a height"
    );
    let zero = p.sample(-0.5);
    assert_eq!((zero.left, zero.right, zero.dleft_ds), (0.0, 0.0, 0.0));
    // slope near the start is small: the fade is C1 at S = 0
    assert!(p.sample(0.0).dleft_ds.abs() < 0.05 * raw.sample(0.0).dleft_ds.abs().max(1e-3));
    for j in 0..p.n_points() {
        let s = j as f64 * p.dx();
        let f = fade_in_factor(s, 10.0);
        if s >= 10.0 {
            assert_eq!(p.left()[j], raw.left()[j], "S = {s}");
            assert_eq!(p.right()[j], raw.right()[j], "S = {s}");
        } else {
            assert!((p.left()[j] - f * raw.left()[j]).abs() < 1e-15, "S = {s}");
            assert!((p.right()[j] - f * raw.right()[j]).abs() < 1e-15, "S = {s}");
        }
    }
}

#[test]
fn same_seed_same_road_other_seed_other_road() {
    let a = generate(&RoadSpec::new(2000e-6, 3.6, 42)).unwrap();
    let b = generate(&RoadSpec::new(2000e-6, 3.6, 42)).unwrap();
    let c = generate(&RoadSpec::new(2000e-6, 3.6, 43)).unwrap();
    assert_eq!(a, b);
    let scale = rms(a.left());
    let diff = a
        .left()
        .iter()
        .zip(c.left())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(
        diff > 0.5 * scale,
        "seeds 42 and 43 give nearly the same road"
    );
    // the right track is not a copy of the left one
    let lr = a
        .left()
        .iter()
        .zip(a.right())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(lr > 0.5 * scale);
}

#[test]
fn invalid_spec_is_rejected_with_the_field_named() {
    let mut spec = RoadSpec::new(2000e-6, 3.6, 1);
    spec.dx_m = 0.2;
    let err = generate(&spec).unwrap_err();
    assert!(matches!(
        err,
        RoadError::InvalidParameter { field: "dx_m", .. }
    ));
    assert!(err.to_string().contains("0.2"), "{err}");
}
