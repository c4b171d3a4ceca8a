//! ISO 8608 road roughness classes A..H.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::{Result, RoadError};

/// Geometric mean `G_d(n0)` of class A (m^3), ISO 8608 Table 1 / paper Table 1.
const CLASS_A_GD0_M3: f64 = 16e-6;

/// A road roughness class of ISO 8608 (2016), Table 1 (paper Table 1).
///
/// Class `k` (A = 0) has the geometric-mean level `G_d(n0) = 16e-6 * 4^k m^3`
/// at `n0 = 0.1 cycles/m` and covers `[gm/2, 2*gm)`; A extends down to zero
/// and H up without bound. Serialised as its letter; parsed case-insensitively.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Iso8608Class {
    /// Very good (G_d(n0) = 16e-6 m^3).
    A,
    /// Good (64e-6 m^3).
    B,
    /// Average (256e-6 m^3).
    C,
    /// Poor (1024e-6 m^3).
    D,
    /// Very poor (4096e-6 m^3).
    E,
    /// 16384e-6 m^3.
    F,
    /// 65536e-6 m^3.
    G,
    /// 262144e-6 m^3.
    H,
}

impl Iso8608Class {
    /// All classes, smoothest first.
    pub const ALL: [Iso8608Class; 8] = [
        Iso8608Class::A,
        Iso8608Class::B,
        Iso8608Class::C,
        Iso8608Class::D,
        Iso8608Class::E,
        Iso8608Class::F,
        Iso8608Class::G,
        Iso8608Class::H,
    ];

    /// Position in [`Self::ALL`] (A = 0).
    fn index(self) -> i32 {
        self as i32
    }

    /// Geometric-mean displacement PSD `G_d(n0)` of the class (m^3),
    /// ISO 8608 Table 1: `16e-6 * 4^k`.
    pub fn gd0_m3(self) -> f64 {
        CLASS_A_GD0_M3 * 4f64.powi(self.index())
    }

    /// Lower class bound of `G_d(n0)` (m^3): half the geometric mean; `None`
    /// for A, which extends down to zero.
    pub fn lower_bound_m3(self) -> Option<f64> {
        (self != Iso8608Class::A).then(|| 0.5 * self.gd0_m3())
    }

    /// Upper class bound of `G_d(n0)` (m^3): double the geometric mean; `None`
    /// for H, which has no upper bound.
    pub fn upper_bound_m3(self) -> Option<f64> {
        (self != Iso8608Class::H).then(|| 2.0 * self.gd0_m3())
    }

    /// The class whose range `[gm/2, 2*gm)` holds `gd0_m3` (m^3). A level on a
    /// bound belongs to the rougher class; below B's lower bound is A, at or
    /// above H's lower bound is H. Fails for a level that is not finite and
    /// positive.
    pub fn classify(gd0_m3: f64) -> Result<Iso8608Class> {
        if !(gd0_m3.is_finite() && gd0_m3 > 0.0) {
            return Err(RoadError::InvalidParameter {
                field: "gd0_m3",
                value: gd0_m3,
                allowed: "finite and greater than 0 m^3".into(),
            });
        }
        Ok(Self::ALL
            .iter()
            .rev()
            .copied()
            .find(|c| c.lower_bound_m3().is_none_or(|lo| gd0_m3 >= lo))
            .unwrap_or(Iso8608Class::A))
    }

    /// Lowest level (m^3) labelled class A: half its geometric mean, the
    /// bound the classes' factor-of-4 series gives it (ISO 8608 leaves
    /// class A open towards zero; a level far below it is not "very good"
    /// but smoother than any road the classes describe).
    pub const CLASS_A_FLOOR_M3: f64 = 0.5 * CLASS_A_GD0_M3;

    /// How a level is named in reports: `class C`, or `below class A` under
    /// [`Self::CLASS_A_FLOOR_M3`]; `?` for a level that is not finite and
    /// positive.
    pub fn level_label(gd0_m3: f64) -> String {
        match Self::classify(gd0_m3) {
            Ok(_) if gd0_m3 < Self::CLASS_A_FLOOR_M3 => format!(
                "below class A, under {:.0}e-6 m^3",
                Self::CLASS_A_FLOOR_M3 * 1e6
            ),
            Ok(c) => format!("class {c}"),
            Err(_) => "?".into(),
        }
    }

    /// `G_d(n0)` (m^3) as reports print it: `256e-6`, keeping three digits
    /// of a level under 1e-6 m^3 (`1.00e-9`).
    pub fn level_text(gd0_m3: f64) -> String {
        if gd0_m3.abs() >= 1e-6 || gd0_m3 == 0.0 {
            format!("{:.0}e-6", gd0_m3 * 1e6)
        } else {
            format!("{gd0_m3:.2e}")
        }
    }

    /// The class letter.
    pub fn letter(self) -> &'static str {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
    }
}

impl fmt::Display for Iso8608Class {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.letter())
    }
}

impl FromStr for Iso8608Class {
    type Err = RoadError;

    /// Parses "A".."H", case-insensitive, surrounding whitespace ignored.
    fn from_str(s: &str) -> Result<Self> {
        let t = s.trim();
        Self::ALL
            .iter()
            .copied()
            .find(|c| c.letter().eq_ignore_ascii_case(t))
            .ok_or_else(|| RoadError::UnknownClass {
                input: s.to_string(),
            })
    }
}

impl TryFrom<String> for Iso8608Class {
    type Error = RoadError;

    fn try_from(s: String) -> Result<Self> {
        s.parse()
    }
}

impl From<Iso8608Class> for String {
    fn from(c: Iso8608Class) -> String {
        c.letter().to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_means_follow_table_1() {
        let expected = [
            16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0,
        ];
        for (c, e) in Iso8608Class::ALL.iter().zip(expected) {
            assert_eq!(c.gd0_m3(), e * 1e-6, "class {c}");
        }
    }

    #[test]
    fn classification_at_and_near_bounds() {
        use Iso8608Class::*;
        assert_eq!(Iso8608Class::classify(1e-9).unwrap(), A);
        assert_eq!(Iso8608Class::classify(31.999e-6).unwrap(), A);
        assert_eq!(Iso8608Class::classify(32e-6).unwrap(), B);
        assert_eq!(Iso8608Class::classify(2000e-6).unwrap(), D);
        assert_eq!(Iso8608Class::classify(2048e-6).unwrap(), E);
        assert_eq!(Iso8608Class::classify(131071e-6).unwrap(), G);
        assert_eq!(Iso8608Class::classify(131072e-6).unwrap(), H);
        assert_eq!(Iso8608Class::classify(1.0).unwrap(), H);
        for c in Iso8608Class::ALL {
            assert_eq!(Iso8608Class::classify(c.gd0_m3()).unwrap(), c);
            if let Some(lo) = c.lower_bound_m3() {
                assert_eq!(Iso8608Class::classify(lo).unwrap(), c);
            }
            if let Some(hi) = c.upper_bound_m3() {
                assert_eq!(Iso8608Class::classify(hi * (1.0 - 1e-12)).unwrap(), c);
            }
        }
        for bad in [0.0, -1e-6, f64::NAN, f64::INFINITY] {
            assert!(Iso8608Class::classify(bad).is_err());
        }
    }

    #[test]
    fn parse_and_display() {
        assert_eq!("d".parse::<Iso8608Class>().unwrap(), Iso8608Class::D);
        assert_eq!(" H ".parse::<Iso8608Class>().unwrap(), Iso8608Class::H);
        let err = "I".parse::<Iso8608Class>().unwrap_err().to_string();
        assert!(err.contains("`I`") && err.contains("A, B, C"), "{err}");
        assert!("".parse::<Iso8608Class>().is_err());
        assert!("AB".parse::<Iso8608Class>().is_err());
        assert_eq!(Iso8608Class::E.to_string(), "E");
        let json = serde_json::to_string(&Iso8608Class::C).unwrap();
        assert_eq!(json, "\"C\"");
        let back: Iso8608Class = serde_json::from_str("\"c\"").unwrap();
        assert_eq!(back, Iso8608Class::C);
        assert!(serde_json::from_str::<Iso8608Class>("\"Z\"").is_err());
    }
}
