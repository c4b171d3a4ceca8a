//! Specification of a random ISO 8608 road (docs/model.md Section 7).

use serde::{Deserialize, Serialize};

use super::{Iso8608Class, Result, RoadError};

/// Reference spatial frequency `n0` of ISO 8608 (cycles/m), paper Eq. (14).
pub const N0_CYCLES_PER_M: f64 = 0.1;
/// Default waviness `w` (ISO 8608 Section 5.2 / paper Eq. (14)).
pub const DEFAULT_WAVINESS: f64 = 2.0;
/// Default lower edge of the generated band (cycles/m), docs/model.md Section 7.
pub const DEFAULT_N_MIN: f64 = 0.011;
/// Default upper edge of the generated band (cycles/m), docs/model.md Section 7.
pub const DEFAULT_N_MAX: f64 = 2.83;
/// Default road length (m): enough for every standard run (docs/model.md Section 7).
pub const DEFAULT_LENGTH_M: f64 = 1000.0;
/// Default grid spacing (m).
pub const DEFAULT_DX_M: f64 = 0.05;
/// Largest grid spacing allowed for a stored profile (m), docs/model.md Section 7.
pub const MAX_DX_M: f64 = 0.05;
/// Default coherence decay `kappa` in `gamma(n) = exp(-kappa*n*B)`.
pub const DEFAULT_KAPPA: f64 = 1.5;
/// Default fade-in length at the start of the road (m).
pub const DEFAULT_FADE_IN_M: f64 = 10.0;

fn default_waviness() -> f64 {
    DEFAULT_WAVINESS
}
fn default_n_min() -> f64 {
    DEFAULT_N_MIN
}
fn default_n_max() -> f64 {
    DEFAULT_N_MAX
}
fn default_length() -> f64 {
    DEFAULT_LENGTH_M
}
fn default_dx() -> f64 {
    DEFAULT_DX_M
}
fn default_kappa() -> f64 {
    DEFAULT_KAPPA
}
fn default_fade_in() -> f64 {
    DEFAULT_FADE_IN_M
}

/// The left/right coherence model of a generated road.
///
/// In JSON/TOML: `"exponential"` or `{"model": "exponential"}` (the default;
/// uses the spec's `kappa`), `"rational"` or `{"model": "rational"}` (the
/// rational model with the published defaults of the road's ISO 8608 class,
/// [`rational_defaults`]), or `{"model": "rational", "a": .., "n_a": ..,
/// "w": .., "p": ..}` with all four parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Coherence {
    /// `gamma(n) = exp(-kappa n B)` with the spec's `kappa` (docs/model.md
    /// Section 7).
    #[default]
    Exponential,
    /// The rational model compared by Kropáč and Múčka (after Ammon):
    /// `gamma(n) = [1 + (n B^a / n_a)^w]^(-p)`, with the track distance `B`
    /// in m and `n` in cycles/m, with the given parameters.
    Rational {
        /// Exponent of the track distance, `a` (dimensionless).
        a: f64,
        /// Reference frequency `n_a` (cycles/m times m^a).
        n_a: f64,
        /// Shape exponent `w`.
        w: f64,
        /// Decay exponent `p`.
        p: f64,
    },
    /// The rational model with the defaults of the road's ISO 8608 class
    /// ([`rational_defaults`]; classes A to E).
    RationalDefault,
}

/// Parameters `(a, n_a, w, p)` of the rational coherence model.
pub type RationalParameters = (f64, f64, f64, f64);

/// Default rational-coherence parameters per ISO 8608 class, as Project
/// Chrono's `RandomSurfaceTerrain` (Chrono::Vehicle, after Löhe and
/// Zehelein 2005 and Mitschke and Wallentowitz) gives them: its coherence
/// `[1 + (omega B^a / omega_p)^w]^(-p)` with the angular spatial frequency
/// `omega = 2 pi n` (rad/m), `a = 1`, `w` = the road's waviness (2 for ISO
/// 8608), and `(omega_p, p)` = A (8.5, 3.5), B (5.3, 2.2), C (3.0, 1.3),
/// D (1.6, 0.8), E (0.8, 0.5) rad/m. In cycles/m, `n_a = omega_p / (2 pi)`.
/// Chrono has no correlated variant of classes F to H ("due to the lack of
/// test results with real road surfaces"), so neither does haulride.
pub const RATIONAL_DEFAULTS_OMEGA_P: [(Iso8608Class, f64, f64); 5] = [
    (Iso8608Class::A, 8.5, 3.5),
    (Iso8608Class::B, 5.3, 2.2),
    (Iso8608Class::C, 3.0, 1.3),
    (Iso8608Class::D, 1.6, 0.8),
    (Iso8608Class::E, 0.8, 0.5),
];

/// The default `(a, n_a, w, p)` of the rational coherence model for a road
/// of level `gd0_m3` (see [`RATIONAL_DEFAULTS_OMEGA_P`]); an error for
/// classes F to H, which have no published default.
pub fn rational_defaults(gd0_m3: f64) -> Result<RationalParameters> {
    let class = Iso8608Class::classify(gd0_m3)?;
    RATIONAL_DEFAULTS_OMEGA_P
        .iter()
        .find(|d| d.0 == class)
        .map(|&(_, omega_p, p)| {
            (
                1.0,
                omega_p / (2.0 * std::f64::consts::PI),
                DEFAULT_WAVINESS,
                p,
            )
        })
        .ok_or_else(|| {
            invalid(
                "gd0_m3",
                gd0_m3,
                format!(
                    "of ISO 8608 class A to E for the rational coherence model's default \
                     parameters (this level is class {class}, for which none is published): \
                     give coherence a, n_a, w and p, or use the exponential model"
                ),
            )
        })
}

/// The tagged form of [`Coherence`] in files.
#[derive(Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase", deny_unknown_fields)]
enum TaggedCoherence {
    Exponential,
    Rational {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        a: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        n_a: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        w: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        p: Option<f64>,
    },
}

impl Serialize for Coherence {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match *self {
            Coherence::Exponential => TaggedCoherence::Exponential,
            Coherence::Rational { a, n_a, w, p } => TaggedCoherence::Rational {
                a: Some(a),
                n_a: Some(n_a),
                w: Some(w),
                p: Some(p),
            },
            Coherence::RationalDefault => TaggedCoherence::Rational {
                a: None,
                n_a: None,
                w: None,
                p: None,
            },
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Coherence {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Coherence;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "\"exponential\", \"rational\" or a table with `model` and, for the \
                     rational model, all of a, n_a, w and p or none",
                )
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> std::result::Result<Coherence, E> {
                match v {
                    "exponential" => Ok(Coherence::Exponential),
                    "rational" => Ok(Coherence::RationalDefault),
                    other => Err(E::invalid_value(serde::de::Unexpected::Str(other), &self)),
                }
            }
            fn visit_map<M: serde::de::MapAccess<'de>>(
                self,
                m: M,
            ) -> std::result::Result<Coherence, M::Error> {
                let t =
                    TaggedCoherence::deserialize(serde::de::value::MapAccessDeserializer::new(m))?;
                Ok(match t {
                    TaggedCoherence::Exponential => Coherence::Exponential,
                    TaggedCoherence::Rational {
                        a: None,
                        n_a: None,
                        w: None,
                        p: None,
                    } => Coherence::RationalDefault,
                    TaggedCoherence::Rational {
                        a: Some(a),
                        n_a: Some(n_a),
                        w: Some(w),
                        p: Some(p),
                    } => Coherence::Rational { a, n_a, w, p },
                    TaggedCoherence::Rational { .. } => {
                        return Err(serde::de::Error::custom(
                            "the rational coherence model takes all of a, n_a, w and p, or none \
                             (then the defaults of the road's ISO 8608 class)",
                        ))
                    }
                })
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// Everything that determines one random two-track road realisation.
///
/// Only `gd0_m3`, `track_width_m` and `seed` are required when deserialising;
/// the rest take the defaults above. [`RoadSpec::validate`] checks the ranges
/// and [`crate::road::generate`] builds the profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadSpec {
    /// Roughness level `G_d(n0)` at `n0 = 0.1 cycles/m` (m^3), paper Eq. (14).
    pub gd0_m3: f64,
    /// Waviness `w` of `G_d(n) = G_d(n0) (n/n0)^-w` (ISO 8608; 2 by default).
    #[serde(default = "default_waviness")]
    pub waviness: f64,
    /// Lower edge of the generated band (cycles/m).
    #[serde(default = "default_n_min")]
    pub n_min: f64,
    /// Upper edge of the generated band (cycles/m).
    #[serde(default = "default_n_max")]
    pub n_max: f64,
    /// Length of the road from `S = 0` (m).
    #[serde(default = "default_length")]
    pub length_m: f64,
    /// Grid spacing (m), at most [`MAX_DX_M`].
    #[serde(default = "default_dx")]
    pub dx_m: f64,
    /// Coherence decay `kappa` of `gamma(n) = exp(-kappa*n*B)` (dimensionless).
    #[serde(default = "default_kappa")]
    pub kappa: f64,
    /// Distance `B` between the two tracks (m): `2*b_tf` of the truck.
    pub track_width_m: f64,
    /// Seed of the phase generator: one realisation per seed.
    pub seed: u64,
    /// Length of the cosine fade-in at the start (m); 0 disables it.
    #[serde(default = "default_fade_in")]
    pub fade_in_m: f64,
    /// Left/right coherence model (default: exponential with `kappa`).
    #[serde(default)]
    pub coherence: Coherence,
}

impl RoadSpec {
    /// A spec with roughness `gd0_m3` (m^3), track width `track_width_m` (m)
    /// and `seed`, everything else at its default.
    pub fn new(gd0_m3: f64, track_width_m: f64, seed: u64) -> Self {
        RoadSpec {
            gd0_m3,
            waviness: DEFAULT_WAVINESS,
            n_min: DEFAULT_N_MIN,
            n_max: DEFAULT_N_MAX,
            length_m: DEFAULT_LENGTH_M,
            dx_m: DEFAULT_DX_M,
            kappa: DEFAULT_KAPPA,
            track_width_m,
            seed,
            fade_in_m: DEFAULT_FADE_IN_M,
            coherence: Coherence::Exponential,
        }
    }

    /// A spec at the geometric mean of ISO 8608 class `class`, see [`RoadSpec::new`].
    pub fn for_class(class: Iso8608Class, track_width_m: f64, seed: u64) -> Self {
        Self::new(class.gd0_m3(), track_width_m, seed)
    }

    /// Target displacement PSD `G_d(n) = G_d(n0) (n/n0)^-w` (m^3), paper Eq. (14).
    pub fn psd(&self, n: f64) -> f64 {
        self.gd0_m3 * (n / N0_CYCLES_PER_M).powf(-self.waviness)
    }

    /// Target left/right coherence function of the spec's model:
    /// `gamma(n) = exp(-kappa*n*B)` (docs/model.md Section 7) or the rational
    /// `[1 + (n B^a / n_a)^w]^(-p)`; the magnitude-squared coherence is
    /// `gamma^2`.
    ///
    /// With [`Coherence::RationalDefault`] on a level without defaults
    /// (class F to H; [`RoadSpec::validate`] refuses it) the value is NaN.
    pub fn gamma(&self, n: f64) -> f64 {
        let rational = |(a, n_a, w, p): RationalParameters| {
            (1.0 + (n * self.track_width_m.powf(a) / n_a).powf(w)).powf(-p)
        };
        match self.coherence {
            Coherence::Exponential => (-self.kappa * n * self.track_width_m).exp(),
            Coherence::Rational { a, n_a, w, p } => rational((a, n_a, w, p)),
            Coherence::RationalDefault => rational_defaults(self.gd0_m3).map_or(f64::NAN, rational),
        }
    }

    /// Checks every field; the error names the first bad field and its value.
    pub fn validate(&self) -> Result<()> {
        positive("gd0_m3", self.gd0_m3, "m^3")?;
        positive("waviness", self.waviness, "")?;
        positive("n_min", self.n_min, "cycles/m")?;
        if !(self.n_max.is_finite() && self.n_max > self.n_min) {
            return Err(invalid(
                "n_max",
                self.n_max,
                format!("finite and greater than n_min = {} cycles/m", self.n_min),
            ));
        }
        positive("length_m", self.length_m, "m")?;
        if !(self.dx_m.is_finite() && self.dx_m > 0.0 && self.dx_m <= MAX_DX_M) {
            return Err(invalid(
                "dx_m",
                self.dx_m,
                format!("greater than 0 and at most {MAX_DX_M} m"),
            ));
        }
        let nyquist = 0.5 / self.dx_m;
        if self.n_max >= nyquist {
            return Err(invalid(
                "n_max",
                self.n_max,
                format!(
                    "below the grid's Nyquist frequency 1/(2*dx_m) = {nyquist} cycles/m; \
                     use a finer dx_m"
                ),
            ));
        }
        if !(self.kappa.is_finite() && self.kappa >= 0.0) {
            return Err(invalid("kappa", self.kappa, "finite and at least 0".into()));
        }
        positive("track_width_m", self.track_width_m, "m")?;
        if let Coherence::Rational { a, n_a, w, p } = self.coherence {
            if !(a.is_finite() && a >= 0.0) {
                return Err(invalid("coherence.a", a, "finite and at least 0".into()));
            }
            positive("coherence.n_a", n_a, "")?;
            positive("coherence.w", w, "")?;
            positive("coherence.p", p, "")?;
        }
        if self.coherence == Coherence::RationalDefault {
            rational_defaults(self.gd0_m3)?;
        }
        if !(self.fade_in_m.is_finite() && self.fade_in_m >= 0.0) {
            return Err(invalid(
                "fade_in_m",
                self.fade_in_m,
                "finite and at least 0 m".into(),
            ));
        }
        Ok(())
    }
}

fn invalid(field: &'static str, value: f64, allowed: String) -> RoadError {
    RoadError::InvalidParameter {
        field,
        value,
        allowed,
    }
}

fn positive(field: &'static str, value: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        Err(invalid(
            field,
            value,
            format!("finite and greater than 0{unit}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> RoadSpec {
        RoadSpec::new(2000e-6, 3.6, 7)
    }

    #[test]
    fn defaults_and_targets() {
        let s = spec();
        s.validate().unwrap();
        assert_eq!(s.psd(N0_CYCLES_PER_M), 2000e-6);
        assert!((s.psd(0.2) - 500e-6).abs() < 1e-18);
        assert!((s.gamma(0.1) - (-0.54f64).exp()).abs() < 1e-15);
        assert_eq!(RoadSpec::for_class(Iso8608Class::C, 3.6, 1).gd0_m3, 256e-6);
    }

    /// A change that makes a spec invalid, and the field it breaks.
    type BadCase = (fn(&mut RoadSpec), &'static str);

    #[test]
    fn bad_fields_are_named() {
        let cases: [BadCase; 12] = [
            (|s| s.gd0_m3 = 0.0, "gd0_m3"),
            (|s| s.gd0_m3 = f64::NAN, "gd0_m3"),
            (|s| s.waviness = -2.0, "waviness"),
            (|s| s.n_min = 0.0, "n_min"),
            (|s| s.n_max = 0.01, "n_max"),
            (|s| s.n_max = 12.0, "n_max"),
            (|s| s.length_m = -5.0, "length_m"),
            (|s| s.dx_m = 0.1, "dx_m"),
            (|s| s.dx_m = 0.0, "dx_m"),
            (|s| s.kappa = -1.0, "kappa"),
            (|s| s.track_width_m = 0.0, "track_width_m"),
            (|s| s.fade_in_m = f64::INFINITY, "fade_in_m"),
        ];
        for (change, field) in cases {
            let mut s = spec();
            change(&mut s);
            let msg = s.validate().unwrap_err().to_string();
            assert!(msg.contains(&format!("`{field}`")), "{msg}");
        }
    }

    #[test]
    fn deserialises_with_defaults() {
        let s: RoadSpec =
            serde_json::from_str(r#"{"gd0_m3": 0.002, "track_width_m": 3.6, "seed": 7}"#).unwrap();
        assert_eq!(s, spec());
        assert!(serde_json::from_str::<RoadSpec>(
            r#"{"gd0_m3": 0.002, "track_width_m": 3.6, "seed": 7, "dx": 0.01}"#
        )
        .is_err());
    }
}
