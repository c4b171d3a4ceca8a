//! The generated road's spectrum and coherence against their ISO 8608 targets
//! (docs/model.md Section 7, paper Eqs. (13)-(14)).

use haulride::road::{
    fit_roughness, generate, welch_cross_spectrum, welch_psd, Iso8608Class, RoadProfile, RoadSpec,
    WelchOptions,
};

const SEEDS: [u64; 3] = [11, 12, 13];

fn long_road(gd0_m3: f64, seed: u64) -> (RoadSpec, RoadProfile) {
    let mut spec = RoadSpec::new(gd0_m3, 3.6, seed);
    spec.length_m = 20_000.0;
    let profile = generate(&spec).unwrap();
    (spec, profile)
}

#[test]
fn fitted_level_and_shape_match_the_target_psd() {
    let opts = WelchOptions::default();
    for seed in SEEDS {
        let (spec, p) = long_road(2000e-6, seed);
        for (side, track) in [("left", p.left()), ("right", p.right())] {
            let psd = welch_psd(track, p.dx(), &opts).unwrap();
            let fit = fit_roughness(&psd, spec.n_min, spec.n_max, 2.0).unwrap();
            let rel = fit.gd0_m3 / spec.gd0_m3 - 1.0;
            assert!(rel.abs() < 0.03, "seed {seed} {side}: level off by {rel}");
            assert_eq!(fit.class, Iso8608Class::D);
            assert!(
                (fit.waviness_free - 2.0).abs() < 0.05,
                "seed {seed} {side}: free waviness {}",
                fit.waviness_free
            );
            // Every bin away from the band edges within a factor band of the target.
            for (&n, &g) in psd.n.iter().zip(&psd.gd) {
                if (0.03..=2.5).contains(&n) {
                    let ratio = g / spec.psd(n);
                    assert!(
                        (0.7..1.4).contains(&ratio),
                        "seed {seed} {side}: PSD/target = {ratio} at n = {n}"
                    );
                }
            }
            // Octave-band power against the target's integral.
            let mut lo = 0.02;
            while lo * 2.0 <= 2.5 {
                let hi = lo * 2.0;
                let dn = psd.n[1];
                let power: f64 = psd
                    .n
                    .iter()
                    .zip(&psd.gd)
                    .filter(|(n, _)| **n >= lo && **n < hi)
                    .map(|(n, g)| g * dn / spec.psd(*n))
                    .sum::<f64>();
                let bins = psd.n.iter().filter(|n| **n >= lo && **n < hi).count() as f64;
                let mean_ratio = power / (bins * dn);
                assert!(
                    (mean_ratio - 1.0).abs() < 0.08,
                    "seed {seed} {side}: octave {lo}..{hi} mean PSD ratio {mean_ratio}"
                );
                lo = hi;
            }
        }
        // Outside the generated band the road has (almost) no power.
        let psd = welch_psd(p.left(), p.dx(), &opts).unwrap();
        for (&n, &g) in psd.n.iter().zip(&psd.gd) {
            if n > 3.2 {
                assert!(g < 1e-3 * spec.psd(2.83), "power {g} at n = {n}");
            }
        }
    }
}

#[test]
fn fitted_class_follows_the_input_class() {
    for class in [Iso8608Class::B, Iso8608Class::E, Iso8608Class::G] {
        let (spec, p) = long_road(class.gd0_m3(), 5);
        let psd = welch_psd(p.right(), p.dx(), &WelchOptions::default()).unwrap();
        let fit = fit_roughness(&psd, spec.n_min, spec.n_max, 2.0).unwrap();
        assert_eq!(fit.class, class);
        assert!((fit.gd0_m3 / class.gd0_m3() - 1.0).abs() < 0.03);
    }
}

/// Mean of `values` over the bins within 10 % (at least one resolution step)
/// of `n0`.
fn band_mean(n: &[f64], values: impl Fn(usize) -> f64, n0: f64) -> f64 {
    let half = (0.1 * n0).max(n[1]);
    let idx: Vec<usize> = (0..n.len())
        .filter(|&i| (n[i] - n0).abs() <= half)
        .collect();
    idx.iter().map(|&i| values(i)).sum::<f64>() / idx.len() as f64
}

#[test]
fn left_right_coherence_follows_gamma_squared() {
    let opts = WelchOptions::default();
    for seed in SEEDS {
        let (spec, p) = long_road(2000e-6, seed);
        let cross = welch_cross_spectrum(p.left(), p.right(), p.dx(), &opts).unwrap();
        let coh = cross.coherence();
        // Welch estimate with ~190 segments: standard deviation of a band mean
        // about 0.01-0.015, bias about (1 - gamma^2)^2 / segments.
        for n0 in [0.02, 0.05, 0.1, 0.2, 0.4] {
            let est = band_mean(&cross.n, |i| coh[i], n0);
            let target = band_mean(&cross.n, |i| spec.gamma(cross.n[i]).powi(2), n0);
            assert!(
                (est - target).abs() < 0.06,
                "seed {seed}: coherence {est} vs gamma^2 = {target} at n = {n0}"
            );
        }
        // Far up the band the tracks are practically independent.
        let est = band_mean(&cross.n, |i| coh[i], 1.0);
        assert!(est < 0.03, "seed {seed}: coherence {est} at n = 1");
    }
}

#[test]
fn zero_kappa_gives_identical_tracks() {
    let mut spec = RoadSpec::new(2000e-6, 3.6, 4);
    spec.kappa = 0.0;
    let p = generate(&spec).unwrap();
    let scale = p.left().iter().fold(0.0f64, |m, q| m.max(q.abs()));
    for (l, r) in p.left().iter().zip(p.right()) {
        assert!((l - r).abs() <= 1e-12 * scale);
    }
}

/// The rational coherence model `[1 + (n B^a / n_a)^w]^(-p)`: the generated
/// tracks follow it as they follow the exponential one.
#[test]
fn left_right_coherence_follows_the_rational_model() {
    use haulride::road::Coherence;
    let opts = WelchOptions::default();
    for seed in SEEDS {
        let mut spec = RoadSpec::new(2000e-6, 3.6, seed);
        spec.length_m = 20_000.0;
        spec.coherence = Coherence::Rational {
            a: 0.5,
            n_a: 0.6,
            w: 2.0,
            p: 1.0,
        };
        let p = generate(&spec).unwrap();
        let cross = welch_cross_spectrum(p.left(), p.right(), p.dx(), &opts).unwrap();
        let coh = cross.coherence();
        for n0 in [0.02, 0.05, 0.1, 0.2, 0.4, 1.0] {
            let est = band_mean(&cross.n, |i| coh[i], n0);
            let target = band_mean(&cross.n, |i| spec.gamma(cross.n[i]).powi(2), n0);
            assert!(
                (est - target).abs() < 0.06,
                "seed {seed}: coherence {est} vs gamma^2 = {target} at n = {n0}"
            );
        }
        // The two models differ where it matters: at n = 0.1 (10 m waves)
        // this rational one keeps 0.83 against exp(-1.5 n B)'s 0.34.
        let exp = RoadSpec::new(2000e-6, 3.6, seed);
        assert!(spec.gamma(0.1).powi(2) - exp.gamma(0.1).powi(2) > 0.3);
        // The PSD of each track is unchanged by the coherence model.
        for track in [p.left(), p.right()] {
            let fit = fit_roughness(
                &welch_psd(track, p.dx(), &opts).unwrap(),
                spec.n_min,
                spec.n_max,
                2.0,
            )
            .unwrap();
            assert!((fit.gd0_m3 / spec.gd0_m3 - 1.0).abs() < 0.03);
        }
    }
    let bad = RoadSpec {
        coherence: Coherence::Rational {
            a: 0.5,
            n_a: 0.0,
            w: 2.0,
            p: 1.0,
        },
        ..RoadSpec::new(2000e-6, 3.6, 1)
    };
    assert!(bad
        .validate()
        .unwrap_err()
        .to_string()
        .contains("coherence.n_a"));
    let s: RoadSpec = serde_json::from_str(
        r#"{"gd0_m3": 0.002, "track_width_m": 3.6, "seed": 7,
            "coherence": {"model": "rational", "a": 0.5, "n_a": 0.3, "w": 2, "p": 1}}"#,
    )
    .unwrap();
    assert!(matches!(s.coherence, Coherence::Rational { .. }));
}

/// `coherence = "rational"` alone: the rational model with the defaults of
/// the road's ISO 8608 class (Project Chrono's `RandomSurfaceTerrain`
/// values, `omega = 2 pi n`), checked by hand, generated faithfully, and
/// refused where no default is published (classes F to H).
#[test]
fn rational_coherence_defaults_follow_the_road_class() {
    use haulride::road::{rational_defaults, Coherence, Iso8608Class, RATIONAL_DEFAULTS_OMEGA_P};
    use std::f64::consts::PI;
    // The file forms: a bare name, or the table without parameters.
    #[derive(serde::Deserialize)]
    struct Doc {
        road: RoadSpec,
    }
    let toml_doc: Doc = toml::from_str(
        "[road]\ngd0_m3 = 0.002\ntrack_width_m = 3.6\nseed = 3\ncoherence = \"rational\"\n",
    )
    .unwrap();
    assert_eq!(toml_doc.road.coherence, Coherence::RationalDefault);
    for json in [r#""rational""#, r#"{"model": "rational"}"#] {
        let c: Coherence = serde_json::from_str(json).unwrap();
        assert_eq!(c, Coherence::RationalDefault, "{json}");
    }
    let c: Coherence = serde_json::from_str(r#""exponential""#).unwrap();
    assert_eq!(c, Coherence::Exponential);
    assert_eq!(
        serde_json::to_string(&Coherence::RationalDefault).unwrap(),
        r#"{"model":"rational"}"#
    );
    let partial = serde_json::from_str::<Coherence>(r#"{"model": "rational", "p": 1}"#);
    assert!(partial
        .unwrap_err()
        .to_string()
        .contains("all of a, n_a, w and p"));
    assert!(serde_json::from_str::<Coherence>(r#""ammon""#).is_err());

    // The defaults: a = 1, w = 2, n_a = omega_p / (2 pi), p per class.
    assert_eq!(RATIONAL_DEFAULTS_OMEGA_P.len(), 5);
    let d = rational_defaults(Iso8608Class::D.gd0_m3()).unwrap();
    assert_eq!(d, (1.0, 1.6 / (2.0 * PI), 2.0, 0.8));
    assert_eq!(rational_defaults(Iso8608Class::C.gd0_m3()).unwrap().3, 1.3);
    assert_eq!(rational_defaults(Iso8608Class::A.gd0_m3()).unwrap().3, 3.5);
    // Chrono's form [1 + (omega B / omega_p)^2]^(-p) at n = 0.1 cycles/m,
    // B = 3.6 m, class D: omega B / omega_p = 0.6283 * 3.6 / 1.6 = 1.4137,
    // gamma = (1 + 1.9986)^(-0.8) = 0.41539.
    let mut spec = RoadSpec::new(2000e-6, 3.6, 21);
    spec.coherence = Coherence::RationalDefault;
    spec.validate().unwrap();
    assert!(
        (spec.gamma(0.1) - 0.41539).abs() < 1e-5,
        "{}",
        spec.gamma(0.1)
    );
    for n in [0.02, 0.3, 1.5] {
        let omega = 2.0 * PI * n;
        let chrono = (1.0 + (omega * 3.6 / 1.6).powi(2)).powf(-0.8);
        assert!((spec.gamma(n) - chrono).abs() < 1e-14);
    }
    // The class follows the level: class E at 4000e-6.
    let mut e = spec.clone();
    e.gd0_m3 = 4000e-6;
    let omega = 2.0 * PI * 0.1;
    assert!((e.gamma(0.1) - (1.0 + (omega * 3.6 / 0.8).powi(2)).powf(-0.5)).abs() < 1e-14);

    // The generated tracks follow the default model.
    spec.length_m = 20_000.0;
    let p = generate(&spec).unwrap();
    let cross =
        welch_cross_spectrum(p.left(), p.right(), p.dx(), &WelchOptions::default()).unwrap();
    let coh = cross.coherence();
    for n0 in [0.02, 0.05, 0.1, 0.2, 0.4, 1.0] {
        let est = band_mean(&cross.n, |i| coh[i], n0);
        let target = band_mean(&cross.n, |i| spec.gamma(cross.n[i]).powi(2), n0);
        assert!(
            (est - target).abs() < 0.06,
            "coherence {est} vs gamma^2 = {target} at n = {n0}"
        );
    }

    // Class F has no published default: refused, naming the level.
    let mut f = RoadSpec::new(Iso8608Class::F.gd0_m3(), 3.6, 1);
    f.coherence = Coherence::RationalDefault;
    let err = f.validate().unwrap_err().to_string();
    assert!(err.contains("gd0_m3") && err.contains("class F"), "{err}");
    assert!(f.gamma(0.1).is_nan());
    assert!(generate(&f).is_err());
}
