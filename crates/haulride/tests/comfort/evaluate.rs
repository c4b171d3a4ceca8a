//! The whole chain: weighting, ISO 2631-1 Section 6 magnitudes, Annex B
//! health guidance, EU A(8), summary and table.

use std::f64::consts::PI;

use haulride::comfort::health::{CautionZone, EuAssessment, HealthAssessment};
use haulride::comfort::metrics::{mtvv, vdv, VibrationMetrics};
use haulride::comfort::{evaluate, ComfortError, ExposureSettings, Weighting};

fn sine(amplitude: f64, f_hz: f64, fs: f64, seconds: f64) -> Vec<f64> {
    let n = (seconds * fs).round() as usize;
    (0..n)
        .map(|i| amplitude * (2.0 * PI * f_hz * i as f64 / fs).sin())
        .collect()
}

/// A sine whose unweighted r.m.s. is exactly `a_w` (whole periods).
fn sine_with_rms(a_w: f64) -> Vec<f64> {
    sine(a_w * 2f64.sqrt(), 5.0, 1000.0, 10.0)
}

fn summary_of(a_w: f64, settings: &ExposureSettings) -> haulride::comfort::WbvSummary {
    evaluate(&sine_with_rms(a_w), 1000.0, Weighting::None, settings).unwrap()
}

#[test]
fn a_sine_through_the_whole_chain_gives_amplitude_over_root_two_times_w() {
    let cases = [
        (Weighting::Wk, 1000.0, 1.0),
        (Weighting::Wk, 1000.0, 5.0),
        (Weighting::Wk, 1000.0, 16.0),
        (Weighting::Wk, 1000.0, 63.0),
        (Weighting::Wd, 1000.0, 2.0),
        (Weighting::We, 500.0, 0.8),
        (Weighting::Wk, 200.0, 8.0),
        (Weighting::Wf, 100.0, 0.2),
    ];
    let amplitude = 1.7;
    for (w, fs, f) in cases {
        let seconds = if w == Weighting::Wf { 300.0 } else { 100.0 };
        let s = evaluate(
            &sine(amplitude, f, fs, seconds),
            fs,
            w,
            &ExposureSettings::default(),
        )
        .unwrap();
        let expected = amplitude / 2f64.sqrt() * w.analog_magnitude(f);
        let err = s.a_w_mps2 / expected - 1.0;
        assert!(
            err.abs() < 0.01,
            "{w} {f} Hz at {fs}: a_w {} vs {expected}",
            s.a_w_mps2
        );
    }
}

#[test]
fn vdv_of_a_constant_amplitude_sine_is_a_times_three_t_over_eight_to_the_quarter() {
    let (a, t): (f64, f64) = (2.5, 10.0);
    let s = summary_of(a / 2f64.sqrt(), &ExposureSettings::default());
    let expected = a * (3.0 * t / 8.0).powf(0.25);
    assert!(
        (s.vdv_mps175 / expected - 1.0).abs() < 1e-9,
        "{} vs {expected}",
        s.vdv_mps175
    );
    // Ratio of 6.3.3 for a sine: (3/8)^(1/4) sqrt(2) = 1.107.
    assert!((s.vdv_ratio - (0.375f64).powf(0.25) * 2f64.sqrt()).abs() < 1e-9);
    assert!((s.crest_factor - 2f64.sqrt()).abs() < 1e-3);
    assert!(s.basic_method_sufficient);
    // The function alone, on a weighted record.
    let x = sine(a, 5.0, 1000.0, t);
    assert!((vdv(&x, 1000.0) / expected - 1.0).abs() < 1e-9);
}

#[test]
fn mtvv_of_a_burst_is_the_burst_rms_over_one_second() {
    // 0.5 s of a 10 Hz sine of amplitude 3 in 20 s of silence.
    let fs = 1000.0;
    let mut x = vec![0.0; 20_000];
    for (i, v) in sine(3.0, 10.0, fs, 0.5).into_iter().enumerate() {
        x[8_000 + i] = v;
    }
    // Best 1 s window holds the whole burst: sqrt(4.5 * 0.5 / 1) = 1.5.
    assert!((mtvv(&x, fs) - 1.5).abs() < 1e-9, "{}", mtvv(&x, fs));
    let m = VibrationMetrics::from_weighted(&x, fs);
    assert!((m.mtvv_ratio - 20f64.sqrt()).abs() < 1e-6);
    assert!(!m.basic_method_sufficient());
    let w = m.basic_method_warnings();
    assert!(
        w.iter()
            .any(|t| t.contains("MTVV/a_w") && t.contains("1.5")),
        "{w:?}"
    );
    assert!(w.iter().any(|t| t.contains("VDV/(a_w T^(1/4))")), "{w:?}");
}

#[test]
fn a_shock_trips_the_crest_factor_check() {
    let mut x = sine(0.1, 5.0, 1000.0, 30.0);
    x[15_000] = 5.0;
    let m = VibrationMetrics::from_weighted(&x, 1000.0);
    assert!(m.crest_factor > 9.0);
    assert!(m
        .basic_method_warnings()
        .iter()
        .any(|t| t.contains("crest factor")));
}

#[test]
fn rms_zone_boundaries_at_eight_hours() {
    let s = ExposureSettings::default();
    assert_eq!(summary_of(0.4699, &s).zone, "below the caution zone");
    assert_eq!(summary_of(0.4701, &s).zone, "inside the caution zone");
    assert_eq!(summary_of(0.9299, &s).zone, "inside the caution zone");
    assert_eq!(summary_of(0.9301, &s).zone, "above the caution zone");
}

#[test]
fn rms_zone_scales_with_the_square_root_of_exposure() {
    // At 2 h the limits are 0.94 and 1.86 m/s^2 (Eq. (B.1)).
    let two_hours = ExposureSettings {
        daily_exposure_h: 2.0,
        ..Default::default()
    };
    let s = summary_of(0.9, &two_hours);
    assert_eq!(s.zone, "below the caution zone");
    assert!((s.zone_lower_mps2 - 0.94).abs() < 1e-12);
    assert!((s.zone_upper_mps2 - 1.86).abs() < 1e-12);
    assert_eq!(
        summary_of(0.9, &ExposureSettings::default()).zone,
        "inside the caution zone"
    );
    assert_eq!(
        summary_of(1.8599, &two_hours).zone,
        "inside the caution zone"
    );
    assert_eq!(
        summary_of(1.8601, &two_hours).zone,
        "above the caution zone"
    );
    assert!(s.warnings.iter().any(|w| w.contains("4 h to 8 h")));
}

#[test]
fn exposure_before_entering_and_leaving_the_zone() {
    let s = summary_of(0.94, &ExposureSettings::default());
    assert!((s.hours_to_enter_zone.unwrap() - 2.0).abs() < 1e-9);
    let leave = 8.0 * (0.93f64 / 0.94).powi(2);
    assert!((s.hours_to_leave_zone.unwrap() - leave).abs() < 1e-9);
    // A zero record never enters.
    let z = evaluate(&[0.0; 5000], 1000.0, Weighting::Wk, &Default::default()).unwrap();
    assert_eq!(z.hours_to_enter_zone, None);
    assert_eq!(z.zone, "below the caution zone");
}

#[test]
fn vdv_zone_extrapolates_with_the_fourth_root_of_time() {
    // 10 s measured, 8 h daily: VDV_day = VDV (28800/10)^(1/4).
    let s = summary_of(0.5, &ExposureSettings::default());
    let expected = s.vdv_mps175 * (28_800.0f64 / 10.0).powf(0.25);
    assert!((s.vdv_exposure_mps175 / expected - 1.0).abs() < 1e-12);
    // Direct classification at the limits (inclusive).
    let settings = ExposureSettings::default();
    let at = |vdv_day: f64| {
        // Choose the measured VDV so that 1 h extrapolates to vdv_day.
        let h = HealthAssessment::new(
            0.1,
            vdv_day,
            3600.0,
            &ExposureSettings {
                daily_exposure_h: 1.0,
                ..settings
            },
        );
        h.vdv_zone
    };
    assert_eq!(at(8.49), CautionZone::Below);
    assert_eq!(at(8.51), CautionZone::Inside);
    assert_eq!(at(16.99), CautionZone::Inside);
    assert_eq!(at(17.01), CautionZone::Above);
}

#[test]
fn a8_and_the_eu_directive_values() {
    let four_hours = ExposureSettings {
        daily_exposure_h: 4.0,
        ..Default::default()
    };
    let s = summary_of(1.0, &four_hours);
    assert!((s.a8_mps2 - 0.5f64.sqrt()).abs() < 1e-9);
    assert_eq!(s.eu_assessment, EuAssessment::AboveActionValue.to_string());
    assert_eq!(
        EuAssessment::classify(0.4999),
        EuAssessment::BelowActionValue
    );
    assert_eq!(EuAssessment::classify(0.5), EuAssessment::AboveActionValue);
    assert_eq!(EuAssessment::classify(1.15), EuAssessment::AboveActionValue);
    assert_eq!(
        EuAssessment::classify(1.1501),
        EuAssessment::AboveLimitValue
    );
    let high = summary_of(1.2, &ExposureSettings::default());
    assert!(high
        .eu_assessment
        .contains("above the EU exposure limit value"));
    assert!(summary_of(0.3, &Default::default())
        .eu_assessment
        .starts_with("below"));
}

#[test]
fn k_factor_scales_the_health_values() {
    let k = ExposureSettings {
        k_factor: 1.4,
        ..Default::default()
    };
    let s = summary_of(0.5, &k);
    assert!((s.a8_mps2 - 0.7).abs() < 1e-9);
    assert!((s.a_w_mps2 - 0.5).abs() < 1e-9, "a_w itself is not scaled");
}

#[test]
fn gravity_offset_is_removed_before_weighting() {
    let clean = sine(1.0, 4.0, 1000.0, 30.0);
    let offset: Vec<f64> = clean.iter().map(|x| x + 9.81).collect();
    let a = evaluate(&clean, 1000.0, Weighting::Wk, &Default::default()).unwrap();
    let b = evaluate(&offset, 1000.0, Weighting::Wk, &Default::default()).unwrap();
    assert!((a.a_w_mps2 / b.a_w_mps2 - 1.0).abs() < 1e-6);
    assert!(b.warnings.iter().any(|w| w.contains("mean")));
}

#[test]
fn bad_inputs_give_clear_errors() {
    let s = ExposureSettings::default();
    let short = evaluate(&vec![0.1; 1500], 1000.0, Weighting::Wk, &s).unwrap_err();
    assert!(matches!(short, ComfortError::SignalTooShort { .. }));
    assert!(short.to_string().contains("1.500 s"), "{short}");
    let few = evaluate(&[0.1; 50], 10.0, Weighting::Wd, &s).unwrap_err();
    assert!(few.to_string().contains("50 samples"), "{few}");
    let mut x = vec![0.0; 5000];
    x[1234] = f64::NAN;
    let nan = evaluate(&x, 1000.0, Weighting::Wk, &s).unwrap_err();
    assert_eq!(
        nan.to_string(),
        "signal sample 1234 is NaN: every sample must be a finite number"
    );
    let rate = evaluate(&[0.0; 5000], 0.0, Weighting::Wk, &s).unwrap_err();
    assert!(matches!(rate, ComfortError::InvalidSampleRate { .. }));
    let bad = ExposureSettings {
        vdv_lower_mps175: 20.0,
        ..s
    };
    assert!(evaluate(&[0.0; 5000], 1000.0, Weighting::Wk, &bad).is_err());
}

#[test]
fn warnings_for_low_rates_and_non_seat_weightings() {
    let s = evaluate(
        &sine(1.0, 2.0, 200.0, 20.0),
        200.0,
        Weighting::Wk,
        &Default::default(),
    )
    .unwrap();
    assert!(s
        .warnings
        .iter()
        .any(|w| w.contains("below 20.0 Hz") && w.contains("left out")));
    let e = evaluate(
        &sine(1.0, 2.0, 1000.0, 20.0),
        1000.0,
        Weighting::We,
        &Default::default(),
    )
    .unwrap();
    assert!(e.warnings.iter().any(|w| w.contains("Annex B")));
    assert!(e.to_table().contains("rad/s^2"));
}

#[test]
fn summary_serialises_and_tabulates_with_units() {
    let s = evaluate(
        &sine(0.8, 4.0, 1000.0, 60.0),
        1000.0,
        Weighting::Wk,
        &Default::default(),
    )
    .unwrap();
    let json = serde_json::to_value(&s).unwrap();
    for key in [
        "weighting",
        "a_w_mps2",
        "vdv_mps175",
        "mtvv_mps2",
        "crest_factor",
        "zone",
        "exposure_h",
        "a8_mps2",
        "duration_s",
        "hours_to_enter_zone",
        "hours_to_leave_zone",
        "vdv_zone",
        "eu_assessment",
        "warnings",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["weighting"], "Wk");
    let table = s.to_table();
    for needle in [
        "a_w",
        "m/s^2",
        "m/s^1.75",
        "MTVV",
        "A(8)",
        "inside the caution zone",
        " h",
    ] {
        assert!(table.contains(needle), "{needle} missing in\n{table}");
    }
}
