//! IRI by the golden quarter-car (ASTM E1926) against closed forms, its
//! E1926 initialisation, and the IRI <-> G_d(n0) relation of generated
//! roads.

use std::f64::consts::PI;

use haulride::road::{
    gd0_for_iri, generate, iri, iri_for_gd0, iri_of_track, RoadProfile, RoadSpec, GOLDEN_C,
    GOLDEN_K1, GOLDEN_K2, GOLDEN_MU, GOLDEN_SPEED_MPS, IRI_PER_SQRT_GD0, IRI_SPREAD_PER_KM,
};

/// `(re, im)` complex helpers.
type C = (f64, f64);
fn cmul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn cdiv(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}
fn csub(a: C, b: C) -> C {
    (a.0 - b.0, a.1 - b.1)
}

/// Steady-state `|Z_s - Z_u| / |Y|` of the linear golden car at angular
/// frequency `w`, by Cramer's rule on
/// `(-w^2 + i w c + k2) Zs - (i w c + k2) Zu = 0`,
/// `-(i w c + k2) Zs + (-mu w^2 + i w c + k2 + k1) Zu = k1 Y`.
fn suspension_gain(w: f64) -> f64 {
    let e = (GOLDEN_K2, w * GOLDEN_C);
    let a11 = (GOLDEN_K2 - w * w, w * GOLDEN_C);
    let a22 = (GOLDEN_K2 + GOLDEN_K1 - GOLDEN_MU * w * w, w * GOLDEN_C);
    let det = csub(cmul(a11, a22), cmul(e, e));
    let zs = cdiv(cmul(e, (GOLDEN_K1, 0.0)), det);
    let zu = cdiv(cmul(a11, (GOLDEN_K1, 0.0)), det);
    let d = csub(zs, zu);
    d.0.hypot(d.1)
}

/// Closed-form IRI (m/km) of a sine of amplitude `amp` (m) and wavelength
/// `lambda` (m) sampled at `dx`: the `k`-point moving average scales the
/// amplitude by `sin(pi k dx / lambda) / (k sin(pi dx / lambda))`, the
/// constant slope per step (linear interpolation of the samples) scales the
/// fundamental by `(sin(x)/x)^2`, `x = pi dx / lambda`; the rectified slope
/// `|z_s' - z_u'| / V` of a sine has mean `2/pi` times its amplitude
/// `amp_eff w gain / V`. (The interpolation's images near `1/dx` are
/// neglected: they are what the tolerance covers.)
fn sine_iri(amp: f64, lambda: f64, dx: f64) -> f64 {
    let k = ((0.25 / dx).round() as usize).max(1) as f64;
    let x = PI * dx / lambda;
    let avg = (k * x).sin() / (k * x.sin()) * (x.sin() / x).powi(2);
    let w = 2.0 * PI * GOLDEN_SPEED_MPS / lambda;
    1000.0 * 2.0 / PI * amp * avg * w * suspension_gain(w) / GOLDEN_SPEED_MPS
}

fn sine_track(amp: f64, lambda: f64, dx: f64, length: f64) -> Vec<f64> {
    let n = (length / dx).round() as usize + 1;
    (0..n)
        .map(|i| amp * (2.0 * PI * i as f64 * dx / lambda).sin())
        .collect()
}

#[test]
fn a_flat_road_a_step_free_offset_and_a_constant_grade_read_zero() {
    let dx = 0.05;
    let n = 2001;
    assert_eq!(iri_of_track(&vec![0.0; n], dx).unwrap(), 0.0);
    assert_eq!(iri_of_track(&vec![0.37; n], dx).unwrap(), 0.0);
    // A level road with a step at 50 m is rough, not zero.
    let step: Vec<f64> = (0..n).map(|i| if i < 1000 { 0.0 } else { 0.01 }).collect();
    assert!(iri_of_track(&step, dx).unwrap() > 0.1);
    // E1926 starts both masses moving with the first 11 m's slope, so a
    // constant grade has no start-up transient at all.
    let grade: Vec<f64> = (0..n).map(|i| 0.03 * i as f64 * dx - 1.0).collect();
    let g = iri_of_track(&grade, dx).unwrap();
    assert!(g.abs() < 1e-9, "{g}");
    let p = RoadProfile::new(dx, vec![0.0; n], grade).unwrap();
    let both = iri(&p).unwrap();
    assert_eq!(both.iri_left_m_per_km, 0.0);
    assert!(both.iri_right_m_per_km.abs() < 1e-9);
}

#[test]
fn the_initial_slope_is_the_first_11_m() {
    // A grade that changes after 11 m: started with the 11 m slope, the car
    // sees one kink; started at rest it would also see the start.
    let dx = 0.05;
    let n = 4001;
    let y: Vec<f64> = (0..n)
        .map(|i| {
            let x = i as f64 * dx;
            0.02 * x.min(50.0)
        })
        .collect();
    let one_kink = iri_of_track(&y, dx).unwrap();
    // The same kink later on a road that is flat at the start.
    let z: Vec<f64> = (0..n)
        .map(|i| {
            let x = i as f64 * dx;
            -0.02 * (x - 50.0).min(0.0)
        })
        .collect();
    let kink_only = iri_of_track(&z, dx).unwrap();
    assert!(one_kink > 0.0);
    assert!(
        (one_kink / kink_only - 1.0).abs() < 1e-6,
        "{one_kink} {kink_only}"
    );
    let err = iri_of_track(&vec![0.0; 100], dx).unwrap_err().to_string();
    assert!(err.contains("11 m"), "{err}");
}

#[test]
fn sines_match_the_closed_form_steady_state_response() {
    let amp = 0.005;
    let mut worst = 0.0_f64;
    for (dx, lambdas) in [
        (0.05, &[1.0, 2.5, 5.0, 10.0, 20.0, 40.0][..]),
        (0.25, &[5.0, 10.0, 20.0][..]),
    ] {
        for &lambda in lambdas {
            let y = sine_track(amp, lambda, dx, 10_000.0);
            let got = iri_of_track(&y, dx).unwrap();
            let want = sine_iri(amp, lambda, dx);
            let err = got / want - 1.0;
            worst = worst.max(err.abs());
            assert!(
                err.abs() < 3e-3,
                "dx {dx}, wavelength {lambda} m: {got} vs closed form {want}"
            );
        }
    }
    println!(
        "IRI of sines against the closed form: worst {:.3} %",
        worst * 100.0
    );
}

#[test]
fn iri_scales_with_the_root_of_the_roughness() {
    let spec = RoadSpec::new(100e-6, 3.6, 3);
    let a = iri(&generate(&spec).unwrap()).unwrap();
    let b = iri(&generate(&RoadSpec {
        gd0_m3: 400e-6,
        ..spec
    })
    .unwrap())
    .unwrap();
    assert!((b.mean() / a.mean() - 2.0).abs() < 1e-9);
}

/// The seeds over which `IRI_PER_SQRT_GD0` was fitted.
const CALIBRATION_SEEDS: std::ops::RangeInclusive<u64> = 1..=16;

/// `IRI / sqrt(G_d(n0))` of both tracks of default 1 km roads (w = 2,
/// 0.011-2.83 cycles/m, track distance 3.6 m) over the calibration seeds.
fn calibration_ratios() -> Vec<f64> {
    let gd0 = 1e-4;
    let mut v = Vec::new();
    for seed in CALIBRATION_SEEDS {
        let i = iri(&generate(&RoadSpec::new(gd0, 3.6, seed)).unwrap()).unwrap();
        v.push(i.iri_left_m_per_km / gd0.sqrt());
        v.push(i.iri_right_m_per_km / gd0.sqrt());
    }
    v
}

#[test]
fn the_iri_to_roughness_constant_is_the_mean_over_generated_roads() {
    let v = calibration_ratios();
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
    // The constant is the mean rounded to three figures; the documented
    // spread is 1.3 % of it per 1 km track.
    assert!((mean / IRI_PER_SQRT_GD0 - 1.0).abs() < 1e-3, "mean {mean}");
    assert!((sd / mean - IRI_SPREAD_PER_KM).abs() < 2e-3, "sd {sd}");
    // Asked for by IRI, a road on another seed lands within 3 sd.
    for target in [2.0, 6.0, 12.0] {
        let gd0 = gd0_for_iri(target).unwrap();
        assert!((iri_for_gd0(gd0) - target).abs() < 1e-12);
        let got = iri(&generate(&RoadSpec::new(gd0, 3.6, 1234)).unwrap()).unwrap();
        for t in [got.iri_left_m_per_km, got.iri_right_m_per_km] {
            assert!(
                (t / target - 1.0).abs() < 3.0 * IRI_SPREAD_PER_KM,
                "{target}: {t}"
            );
        }
    }
    assert!(gd0_for_iri(-1.0).is_err() && gd0_for_iri(f64::NAN).is_err());
}
