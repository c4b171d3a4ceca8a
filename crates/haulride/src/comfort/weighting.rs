//! The analog frequency weightings of ISO 2631-1:1997, Annex A.
//!
//! Each weighting is a cascade of second-order analog sections (Annex A,
//! Table A.2; the same parameters appear in ISO 8041):
//!
//! * band limiting: a 2nd-order Butterworth high-pass at `f1` and low-pass
//!   at `f2` (`Q1 = Q2 = 1/sqrt(2)`),
//! * acceleration-velocity transition
//!   `Ht(s) = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)`,
//! * upward step
//!   `Hs(s) = (s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2)`
//!   (`(f5/f6)^2` at low frequency, unity at high frequency; this is the
//!   normalisation that reproduces the tabulated factors, e.g. `Wk` = 0.482
//!   at 1 Hz, and the form used in ISO 8041),
//! * gain `K`,
//!
//! with `w_i = 2 pi f_i`. A parameter given as infinity in the table drops
//! the corresponding factor (for example `Wd` has no upward step, `Wf` no
//! numerator in its a-v transition).

use std::fmt;
use std::str::FromStr;

use super::error::ComfortError;

/// Quality factor of the Butterworth band-limiting filters, `Q1 = Q2`.
pub const BUTTERWORTH_Q: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// A frequency weighting of ISO 2631-1:1997 (Table A.2), or none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// Vertical (z) seat acceleration, health, comfort and perception.
    Wk,
    /// Horizontal (x, y) seat acceleration.
    Wd,
    /// Rotational acceleration (roll, pitch, yaw), in rad/s^2.
    We,
    /// Vertical acceleration for motion sickness.
    Wf,
    /// No weighting: the signal passes unchanged.
    None,
}

/// Parameters of one weighting as in ISO 2631-1:1997, Table A.2.
///
/// `None` stands for the table's infinity: the factor is left out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    /// High-pass band limit `f1` (Hz).
    pub f1: f64,
    /// Low-pass band limit `f2` (Hz).
    pub f2: f64,
    /// a-v transition numerator corner `f3` (Hz).
    pub f3: Option<f64>,
    /// a-v transition denominator corner `f4` (Hz).
    pub f4: Option<f64>,
    /// a-v transition quality factor `Q4`.
    pub q4: f64,
    /// Upward step numerator corner `f5` (Hz).
    pub f5: Option<f64>,
    /// Upward step numerator quality factor `Q5`.
    pub q5: f64,
    /// Upward step denominator corner `f6` (Hz).
    pub f6: Option<f64>,
    /// Upward step denominator quality factor `Q6`.
    pub q6: f64,
    /// Gain `K`.
    pub k: f64,
}

/// What a second-order analog section does in the weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SectionRole {
    /// Band-limiting 2nd-order Butterworth high-pass at `f1`.
    HighPass,
    /// Band-limiting 2nd-order Butterworth low-pass at `f2`.
    LowPass,
    /// Acceleration-velocity transition (`f3`, `f4`, `Q4`).
    AvTransition,
    /// Upward step (`f5`, `Q5`, `f6`, `Q6`).
    UpwardStep,
}

impl fmt::Display for SectionRole {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SectionRole::HighPass => "band-limiting high-pass",
            SectionRole::LowPass => "band-limiting low-pass",
            SectionRole::AvTransition => "a-v transition",
            SectionRole::UpwardStep => "upward step",
        })
    }
}

/// One analog section `H(s) = (n0 + n1 s + n2 s^2) / (d0 + d1 s + d2 s^2)`,
/// `s` in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalogSection {
    /// Role of the section in the cascade.
    pub role: SectionRole,
    /// Numerator coefficients, ascending powers of `s`.
    pub num: [f64; 3],
    /// Denominator coefficients, ascending powers of `s`.
    pub den: [f64; 3],
}

impl AnalogSection {
    /// Complex response `H(j 2 pi f)` as (real, imaginary).
    pub fn response(&self, f_hz: f64) -> (f64, f64) {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let (nr, ni) = (self.num[0] - self.num[2] * w * w, self.num[1] * w);
        let (dr, di) = (self.den[0] - self.den[2] * w * w, self.den[1] * w);
        let d2 = dr * dr + di * di;
        ((nr * dr + ni * di) / d2, (ni * dr - nr * di) / d2)
    }

    /// Magnitude `|H(j 2 pi f)|`.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        let (re, im) = self.response(f_hz);
        re.hypot(im)
    }

    /// Undamped natural frequency of the section's poles (Hz).
    pub fn pole_frequency_hz(&self) -> f64 {
        (self.den[0] / self.den[2]).sqrt() / (2.0 * std::f64::consts::PI)
    }

    /// Damping ratio of the section's poles.
    pub fn pole_damping(&self) -> f64 {
        self.den[1] / (2.0 * (self.den[0] * self.den[2]).sqrt())
    }
}

impl Weighting {
    /// All weightings, in the order of the parse list.
    pub const ALL: [Weighting; 5] = [
        Weighting::Wk,
        Weighting::Wd,
        Weighting::We,
        Weighting::Wf,
        Weighting::None,
    ];

    /// The standard's name ("Wk", ..., "none").
    pub fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::We => "We",
            Weighting::Wf => "Wf",
            Weighting::None => "none",
        }
    }

    /// Parameters from ISO 2631-1:1997 Table A.2 (`None` for no weighting).
    pub fn parameters(self) -> Option<WeightingParameters> {
        let band = |f1: f64, f2: f64| WeightingParameters {
            f1,
            f2,
            f3: None,
            f4: None,
            q4: 1.0,
            f5: None,
            q5: 1.0,
            f6: None,
            q6: 1.0,
            k: 1.0,
        };
        match self {
            Weighting::Wk => Some(WeightingParameters {
                f3: Some(12.5),
                f4: Some(12.5),
                q4: 0.63,
                f5: Some(2.37),
                q5: 0.91,
                f6: Some(3.35),
                q6: 0.91,
                ..band(0.4, 100.0)
            }),
            Weighting::Wd => Some(WeightingParameters {
                f3: Some(2.0),
                f4: Some(2.0),
                q4: 0.63,
                ..band(0.4, 100.0)
            }),
            Weighting::We => Some(WeightingParameters {
                f3: Some(1.0),
                f4: Some(1.0),
                q4: 0.63,
                ..band(0.4, 100.0)
            }),
            Weighting::Wf => Some(WeightingParameters {
                f4: Some(0.25),
                q4: 0.86,
                f5: Some(0.0625),
                q5: 0.80,
                f6: Some(0.10),
                q6: 0.80,
                ..band(0.08, 0.63)
            }),
            Weighting::None => None,
        }
    }

    /// Gain `K` of Table A.2 (1 for every weighting here).
    pub fn gain(self) -> f64 {
        self.parameters().map_or(1.0, |p| p.k)
    }

    /// The analog second-order sections of Annex A, in cascade order
    /// (high-pass, low-pass, a-v transition, upward step); empty for `None`.
    pub fn analog_sections(self) -> Vec<AnalogSection> {
        let Some(p) = self.parameters() else {
            return Vec::new();
        };
        let w = |f: f64| 2.0 * std::f64::consts::PI * f;
        let (w1, w2) = (w(p.f1), w(p.f2));
        let q = BUTTERWORTH_Q;
        let mut sections = vec![
            AnalogSection {
                role: SectionRole::HighPass,
                num: [0.0, 0.0, 1.0],
                den: [w1 * w1, w1 / q, 1.0],
            },
            AnalogSection {
                role: SectionRole::LowPass,
                num: [w2 * w2, 0.0, 0.0],
                den: [w2 * w2, w2 / q, 1.0],
            },
        ];
        if let Some(f4) = p.f4 {
            let w4 = w(f4);
            let n1 = p.f3.map_or(0.0, |f3| 1.0 / w(f3));
            sections.push(AnalogSection {
                role: SectionRole::AvTransition,
                num: [1.0, n1, 0.0],
                den: [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)],
            });
        }
        if let (Some(f5), Some(f6)) = (p.f5, p.f6) {
            let (w5, w6) = (w(f5), w(f6));
            sections.push(AnalogSection {
                role: SectionRole::UpwardStep,
                num: [w5 * w5, w5 / p.q5, 1.0],
                den: [w6 * w6, w6 / p.q6, 1.0],
            });
        }
        sections
    }

    /// Analog magnitude `|H(j 2 pi f)|` of the whole weighting: the product
    /// of band limiting, a-v transition and upward step, times `K`
    /// (ISO 2631-1:1997, Annex A). Equals 1 for `None`.
    pub fn analog_magnitude(self, f_hz: f64) -> f64 {
        self.analog_sections()
            .iter()
            .map(|s| s.magnitude(f_hz))
            .product::<f64>()
            * self.gain()
    }
}

impl fmt::Display for Weighting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Weighting {
    type Err = ComfortError;

    /// Parses "wk", "wd", "we", "wf" or "none", ignoring case and
    /// surrounding whitespace.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "wk" => Ok(Weighting::Wk),
            "wd" => Ok(Weighting::Wd),
            "we" => Ok(Weighting::We),
            "wf" => Ok(Weighting::Wf),
            "none" => Ok(Weighting::None),
            _ => Err(ComfortError::UnknownWeighting {
                name: s.to_string(),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_names_case_insensitively() {
        assert_eq!("WK".parse::<Weighting>().unwrap(), Weighting::Wk);
        assert_eq!(" wd ".parse::<Weighting>().unwrap(), Weighting::Wd);
        assert_eq!("We".parse::<Weighting>().unwrap(), Weighting::We);
        assert_eq!("wF".parse::<Weighting>().unwrap(), Weighting::Wf);
        assert_eq!("None".parse::<Weighting>().unwrap(), Weighting::None);
        let err = "wx".parse::<Weighting>().unwrap_err().to_string();
        assert!(err.contains("'wx'") && err.contains("wk, wd, we, wf and none"));
    }

    #[test]
    fn display_round_trips() {
        for w in Weighting::ALL {
            assert_eq!(w.to_string().parse::<Weighting>().unwrap(), w);
        }
    }

    #[test]
    fn wd_has_no_upward_step_and_wf_no_av_numerator() {
        let wd = Weighting::Wd.analog_sections();
        assert_eq!(wd.len(), 3);
        assert!(wd.iter().all(|s| s.role != SectionRole::UpwardStep));
        let wf = Weighting::Wf.analog_sections();
        let av = wf
            .iter()
            .find(|s| s.role == SectionRole::AvTransition)
            .unwrap();
        assert_eq!(av.num, [1.0, 0.0, 0.0]);
        assert!(Weighting::None.analog_sections().is_empty());
        assert_eq!(Weighting::None.analog_magnitude(3.0), 1.0);
    }

    #[test]
    fn upward_step_rises_from_f5_over_f6_squared_to_one() {
        let step = Weighting::Wk.analog_sections()[3];
        assert_eq!(step.role, SectionRole::UpwardStep);
        let low = (2.37_f64 / 3.35).powi(2);
        assert!((step.magnitude(1e-3) / low - 1.0).abs() < 1e-6);
        assert!((step.magnitude(1e4) - 1.0).abs() < 1e-4);
    }

    #[test]
    fn butterworth_band_limits_are_3db_down_at_their_corners() {
        let s = Weighting::Wk.analog_sections();
        assert!((s[0].magnitude(0.4) - BUTTERWORTH_Q).abs() < 1e-12);
        assert!((s[1].magnitude(100.0) - BUTTERWORTH_Q).abs() < 1e-12);
        assert!((s[1].pole_frequency_hz() - 100.0).abs() < 1e-9);
        assert!((s[1].pole_damping() - BUTTERWORTH_Q).abs() < 1e-12);
    }
}
