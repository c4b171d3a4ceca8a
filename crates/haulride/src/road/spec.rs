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
/// In JSON/TOML: `{"model": "exponential"}` (the default; uses the spec's
/// `kappa`) or `{"model": "rational", "a": .., "n_a": .., "w": .., "p": ..}`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase", deny_unknown_fields)]
pub enum Coherence {
    /// `gamma(n) = exp(-kappa n B)` with the spec's `kappa` (docs/model.md
    /// Section 7).
    #[default]
    Exponential,
    /// The rational model compared by Kropáč and Múčka (after Ammon):
    /// `gamma(n) = [1 + (n B^a / n_a)^w]^(-p)`, with the track distance `B`
    /// in m and `n` in cycles/m. The parameters are fitted to measured road
    /// pairs in the literature; haulride has no default for them (we could
    /// not check the published values here), so the spec must give all four.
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
    pub fn gamma(&self, n: f64) -> f64 {
        match self.coherence {
            Coherence::Exponential => (-self.kappa * n * self.track_width_m).exp(),
            Coherence::Rational { a, n_a, w, p } => {
                (1.0 + (n * self.track_width_m.powf(a) / n_a).powf(w)).powf(-p)
            }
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
