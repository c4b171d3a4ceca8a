//! Health guidance of ISO 2631-1:1997 Annex B and the daily exposure
//! `A(8)` of EU Directive 2002/44/EC.
//!
//! The health guidance caution zone is bounded by two limits given for a
//! reference daily exposure (the paper, Section 2.2: 0.47 and 0.93 m/s^2
//! r.m.s., 8.5 and 17 m/s^1.75 VDV, for 8 h). For another daily exposure
//! `T` the r.m.s. limits follow the square-root time dependence of Annex B,
//! Eq. (B.1), `a_w1 T1^(1/2) = a_w2 T2^(1/2)`; a measured VDV is carried to
//! the daily exposure with the fourth-power dependence of Eq. (B.2),
//! `VDV_day = VDV_meas (T / T_meas)^(1/4)`, and compared with the VDV
//! limits directly. Annex B says the caution zone is established mainly for
//! exposures of 4 h to 8 h; both rules are applied at any duration here.
//!
//! Seat acceleration is multiplied by the axis factor `k` first
//! (ISO 2631-1, 7.2.3: 1.4 for x and y, 1.0 for z; the EU Directive uses
//! the same factors for `A(8)`).

use std::fmt;

use serde::{Deserialize, Serialize};

use super::error::ComfortError;

/// EU Directive 2002/44/EC daily exposure action value, `A(8)` in m/s^2.
pub const EU_ACTION_VALUE_MPS2: f64 = 0.5;

/// EU Directive 2002/44/EC daily exposure limit value, `A(8)` in m/s^2.
pub const EU_LIMIT_VALUE_MPS2: f64 = 1.15;

/// Reference duration of `A(8)`, 8 h.
pub const A8_REFERENCE_H: f64 = 8.0;

/// Daily exposure and caution-zone limits for the health evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ExposureSettings {
    /// Daily exposure time `T` (h), default 8.
    pub daily_exposure_h: f64,
    /// Exposure for which the limits below are given (h), default 8.
    pub reference_exposure_h: f64,
    /// Lower r.m.s. limit of the caution zone at the reference exposure
    /// (m/s^2), default 0.47 (paper, Section 2.2).
    pub rms_lower_mps2: f64,
    /// Upper r.m.s. limit of the caution zone at the reference exposure
    /// (m/s^2), default 0.93.
    pub rms_upper_mps2: f64,
    /// Lower VDV limit of the caution zone (m/s^1.75), default 8.5.
    pub vdv_lower_mps175: f64,
    /// Upper VDV limit of the caution zone (m/s^1.75), default 17.
    pub vdv_upper_mps175: f64,
    /// Axis multiplying factor `k` (ISO 2631-1, 7.2.3), default 1.0 (z axis;
    /// use 1.4 for a horizontal `Wd` seat evaluation).
    pub k_factor: f64,
}

impl Default for ExposureSettings {
    fn default() -> Self {
        ExposureSettings {
            daily_exposure_h: 8.0,
            reference_exposure_h: 8.0,
            rms_lower_mps2: 0.47,
            rms_upper_mps2: 0.93,
            vdv_lower_mps175: 8.5,
            vdv_upper_mps175: 17.0,
            k_factor: 1.0,
        }
    }
}

impl ExposureSettings {
    /// Checks every field: all finite and above zero, each lower limit
    /// below its upper limit, daily exposure at most 24 h.
    pub fn validate(&self) -> Result<(), ComfortError> {
        let positive = [
            ("daily_exposure_h", self.daily_exposure_h),
            ("reference_exposure_h", self.reference_exposure_h),
            ("rms_lower_mps2", self.rms_lower_mps2),
            ("rms_upper_mps2", self.rms_upper_mps2),
            ("vdv_lower_mps175", self.vdv_lower_mps175),
            ("vdv_upper_mps175", self.vdv_upper_mps175),
            ("k_factor", self.k_factor),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ComfortError::InvalidSetting {
                    name,
                    value,
                    requirement: "a finite number above zero",
                });
            }
        }
        if self.daily_exposure_h > 24.0 {
            return Err(ComfortError::InvalidSetting {
                name: "daily_exposure_h",
                value: self.daily_exposure_h,
                requirement: "at most 24 hours",
            });
        }
        if self.rms_upper_mps2 <= self.rms_lower_mps2 {
            return Err(ComfortError::InvalidSetting {
                name: "rms_upper_mps2",
                value: self.rms_upper_mps2,
                requirement: "above rms_lower_mps2",
            });
        }
        if self.vdv_upper_mps175 <= self.vdv_lower_mps175 {
            return Err(ComfortError::InvalidSetting {
                name: "vdv_upper_mps175",
                value: self.vdv_upper_mps175,
                requirement: "above vdv_lower_mps175",
            });
        }
        Ok(())
    }

    /// R.m.s. caution-zone limits `(lower, upper)` for a daily exposure of
    /// `exposure_h` hours, scaled from the reference exposure by
    /// `sqrt(T_ref / T)` (Annex B, Eq. (B.1)).
    pub fn rms_limits_at(&self, exposure_h: f64) -> (f64, f64) {
        let scale = (self.reference_exposure_h / exposure_h).sqrt();
        (self.rms_lower_mps2 * scale, self.rms_upper_mps2 * scale)
    }
}

/// Where a value lies relative to the health guidance caution zone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum CautionZone {
    /// Below the lower limit: health effects not clearly documented.
    Below,
    /// Between the limits (inclusive): caution, potential health risks.
    Inside,
    /// Above the upper limit: health risks are likely.
    Above,
}

impl CautionZone {
    /// Classifies `value` against `[lower, upper]` (limits inclusive).
    pub fn classify(value: f64, lower: f64, upper: f64) -> Self {
        if value < lower {
            CautionZone::Below
        } else if value <= upper {
            CautionZone::Inside
        } else {
            CautionZone::Above
        }
    }
}

impl fmt::Display for CautionZone {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            CautionZone::Below => "below the caution zone",
            CautionZone::Inside => "inside the caution zone",
            CautionZone::Above => "above the caution zone",
        })
    }
}

/// `A(8)` against the values of EU Directive 2002/44/EC, Article 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum EuAssessment {
    /// `A(8) < 0.5 m/s^2`.
    BelowActionValue,
    /// `0.5 <= A(8) <= 1.15 m/s^2`.
    AboveActionValue,
    /// `A(8) > 1.15 m/s^2`.
    AboveLimitValue,
}

impl EuAssessment {
    /// Classifies an `A(8)` value (m/s^2).
    pub fn classify(a8_mps2: f64) -> Self {
        if a8_mps2 < EU_ACTION_VALUE_MPS2 {
            EuAssessment::BelowActionValue
        } else if a8_mps2 <= EU_LIMIT_VALUE_MPS2 {
            EuAssessment::AboveActionValue
        } else {
            EuAssessment::AboveLimitValue
        }
    }
}

impl fmt::Display for EuAssessment {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            EuAssessment::BelowActionValue => {
                "below the EU exposure action value (A(8) = 0.5 m/s^2)"
            }
            EuAssessment::AboveActionValue => {
                "at or above the EU exposure action value (0.5 m/s^2), \
                 within the limit value (1.15 m/s^2)"
            }
            EuAssessment::AboveLimitValue => {
                "above the EU exposure limit value (A(8) = 1.15 m/s^2)"
            }
        })
    }
}

/// The health evaluation of one record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HealthAssessment {
    /// Daily exposure `T` (h).
    pub exposure_h: f64,
    /// Axis factor applied.
    pub k_factor: f64,
    /// Lower r.m.s. limit at the daily exposure (m/s^2), Eq. (B.1).
    pub rms_lower_mps2: f64,
    /// Upper r.m.s. limit at the daily exposure (m/s^2), Eq. (B.1).
    pub rms_upper_mps2: f64,
    /// Zone of `k a_w` (r.m.s. method).
    pub rms_zone: CautionZone,
    /// Daily exposure after which `k a_w` enters the zone (h); `None` if
    /// never (`a_w = 0`).
    pub hours_to_enter_zone: Option<f64>,
    /// Daily exposure after which `k a_w` leaves the zone upwards (h);
    /// `None` if never.
    pub hours_to_leave_zone: Option<f64>,
    /// `k VDV` carried to the daily exposure (m/s^1.75), Eq. (B.2).
    pub vdv_exposure_mps175: f64,
    /// Zone of that VDV (VDV method).
    pub vdv_zone: CautionZone,
    /// `A(8) = k a_w sqrt(T / 8 h)` (m/s^2).
    pub a8_mps2: f64,
    /// `A(8)` against the EU Directive values.
    pub eu: EuAssessment,
}

impl HealthAssessment {
    /// Evaluates a weighted r.m.s. `a_w` (m/s^2) and VDV (m/s^1.75)
    /// measured over `duration_s` seconds. `settings` must be valid
    /// ([`ExposureSettings::validate`]) and `duration_s > 0`.
    pub fn new(a_w: f64, vdv: f64, duration_s: f64, settings: &ExposureSettings) -> Self {
        let k = settings.k_factor;
        let a = k * a_w;
        let t = settings.daily_exposure_h;
        let (lower, upper) = settings.rms_limits_at(t);
        // Eq. (B.1) solved for the exposure at which k a_w meets each limit.
        let hours_at =
            |limit: f64| (a > 0.0).then(|| settings.reference_exposure_h * (limit / a).powi(2));
        let vdv_day = k * vdv * (t * 3600.0 / duration_s).powf(0.25);
        let a8 = a * (t / A8_REFERENCE_H).sqrt();
        HealthAssessment {
            exposure_h: t,
            k_factor: k,
            rms_lower_mps2: lower,
            rms_upper_mps2: upper,
            rms_zone: CautionZone::classify(a, lower, upper),
            hours_to_enter_zone: hours_at(settings.rms_lower_mps2),
            hours_to_leave_zone: hours_at(settings.rms_upper_mps2),
            vdv_exposure_mps175: vdv_day,
            vdv_zone: CautionZone::classify(
                vdv_day,
                settings.vdv_lower_mps175,
                settings.vdv_upper_mps175,
            ),
            a8_mps2: a8,
            eu: EuAssessment::classify(a8),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers_limits_and_valid() {
        let s = ExposureSettings::default();
        assert_eq!((s.rms_lower_mps2, s.rms_upper_mps2), (0.47, 0.93));
        assert_eq!((s.vdv_lower_mps175, s.vdv_upper_mps175), (8.5, 17.0));
        assert!(s.validate().is_ok());
    }

    #[test]
    fn invalid_settings_name_the_field() {
        let s = ExposureSettings {
            daily_exposure_h: -1.0,
            ..Default::default()
        };
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("daily_exposure_h") && e.contains("-1"), "{e}");
        let s = ExposureSettings {
            rms_upper_mps2: 0.4,
            ..Default::default()
        };
        assert!(s
            .validate()
            .unwrap_err()
            .to_string()
            .contains("rms_upper_mps2"));
        let s = ExposureSettings {
            k_factor: f64::NAN,
            ..Default::default()
        };
        assert!(s.validate().is_err());
    }

    #[test]
    fn limits_scale_with_square_root_of_time() {
        let s = ExposureSettings::default();
        let (lo, hi) = s.rms_limits_at(2.0);
        assert!((lo - 0.94).abs() < 1e-12 && (hi - 1.86).abs() < 1e-12);
    }

    #[test]
    fn zero_vibration_never_enters_the_zone() {
        let h = HealthAssessment::new(0.0, 0.0, 10.0, &ExposureSettings::default());
        assert_eq!(h.rms_zone, CautionZone::Below);
        assert_eq!(h.hours_to_enter_zone, None);
        assert_eq!(h.eu, EuAssessment::BelowActionValue);
    }
}
