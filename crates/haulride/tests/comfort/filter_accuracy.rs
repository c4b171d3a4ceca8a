//! Digital weighting filters against the analog definition of ISO 2631-1
//! Annex A at the one-third-octave band centres.

use std::f64::consts::PI;

use haulride::comfort::filter::{WeightingFilter, CLAIMED_ACCURACY};
use haulride::comfort::weighting::Weighting;

const WEIGHTINGS: [Weighting; 4] = [Weighting::Wk, Weighting::Wd, Weighting::We, Weighting::Wf];

/// Nominal one-third-octave centres 0.1 ... 80 Hz (bands -10 ... 19).
fn centres(from_band: i32, to_band: i32) -> Vec<f64> {
    const MANTISSA: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];
    (from_band..=to_band)
        .map(|n| MANTISSA[n.rem_euclid(10) as usize] * 10f64.powi(n.div_euclid(10)))
        .collect()
}

/// Worst relative error of the digital magnitude over `freqs`.
fn worst_error(filter: &WeightingFilter, freqs: &[f64]) -> (f64, f64) {
    freqs
        .iter()
        .map(|&f| {
            let analog = filter.weighting().analog_magnitude(f);
            ((filter.digital_magnitude(f) / analog - 1.0).abs(), f)
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn brief_requirement_one_percent_at_1000_hz_from_half_to_80_hz() {
    for w in WEIGHTINGS {
        let f = WeightingFilter::new(w, 1000.0).unwrap();
        let (err, at) = worst_error(&f, &centres(-3, 19));
        assert!(err < 0.01, "{w}: {:.4} % at {at} Hz", err * 100.0);
    }
}

#[test]
fn claimed_accuracy_at_500_1000_and_2000_hz_over_0_1_to_80_hz() {
    // Claim: 0.1 % (achieved about 0.07 % at 500 Hz, 0.05 % at 1 kHz,
    // 0.015 % at 2 kHz). Wf is checked from 0.02 Hz, its table's start.
    for fs in [500.0, 1000.0, 2000.0] {
        for w in WEIGHTINGS {
            let f = WeightingFilter::new(w, fs).unwrap();
            assert_eq!(f.accurate_up_to_hz(), 80.0);
            let first = if w == Weighting::Wf { -17 } else { -10 };
            let (err, at) = worst_error(&f, &centres(first, 19));
            assert!(
                err < CLAIMED_ACCURACY,
                "fs {fs} {w}: {:.4} % at {at}",
                err * 100.0
            );
        }
    }
}

#[test]
fn error_at_2000_hz_is_below_0_02_percent() {
    for w in WEIGHTINGS {
        let f = WeightingFilter::new(w, 2000.0).unwrap();
        let (err, at) = worst_error(&f, &centres(-10, 19));
        assert!(err < 2e-4, "{w}: {:.4} % at {at}", err * 100.0);
    }
}

#[test]
fn low_rates_are_accurate_below_a_tenth_of_the_rate() {
    for fs in [100.0, 200.0] {
        for w in WEIGHTINGS {
            let f = WeightingFilter::new(w, fs).unwrap();
            assert_eq!(f.accurate_up_to_hz(), fs / 10.0);
            assert_eq!(f.low_pass_dropped(), w != Weighting::Wf, "{w} at {fs}");
            let first = if w == Weighting::Wf { -17 } else { -10 };
            let band: Vec<f64> = centres(first, 19)
                .into_iter()
                .filter(|&c| c <= fs / 10.0 + 1e-9)
                .collect();
            let (err, at) = worst_error(&f, &band);
            assert!(
                err < CLAIMED_ACCURACY,
                "fs {fs} {w}: {:.4} % at {at}",
                err * 100.0
            );
        }
    }
}

#[test]
fn at_200_hz_the_error_grows_above_a_tenth_of_the_rate() {
    // What the claim does not cover: at 80 Hz (0.4 fs) Wk at 200 Hz is
    // about 30 % high, because the 100 Hz low-pass is gone and the response
    // near Nyquist is not the analog one.
    let f = WeightingFilter::new(Weighting::Wk, 200.0).unwrap();
    let e80 = f.digital_magnitude(80.0) / Weighting::Wk.analog_magnitude(80.0) - 1.0;
    assert!(e80 > 0.1 && e80 < 0.5, "{e80}");
}

#[test]
fn a_sine_through_the_streaming_filter_has_the_digital_magnitude() {
    let fs = 1000.0;
    for (w, f_hz) in [
        (Weighting::Wk, 6.3),
        (Weighting::Wd, 1.0),
        (Weighting::Wk, 80.0),
    ] {
        let mut filt = WeightingFilter::new(w, fs).unwrap();
        let omega = 2.0 * PI * f_hz / fs;
        let mut peak: f64 = 0.0;
        for n in 0..40_000 {
            let y = filt.process((omega * n as f64).sin());
            if n >= 30_000 {
                peak = peak.max(y.abs());
            }
        }
        let expected = w.analog_magnitude(f_hz);
        assert!(
            (peak / expected - 1.0).abs() < 2e-3,
            "{w} {f_hz}: {peak} vs {expected}"
        );
    }
}
