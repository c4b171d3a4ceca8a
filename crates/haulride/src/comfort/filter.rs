//! Digital realisation of the ISO 2631-1 weightings: a cascade of biquads.

use std::f64::consts::PI;

use super::biquad::Biquad;
use super::error::ComfortError;
use super::weighting::{AnalogSection, SectionRole, Weighting, BUTTERWORTH_Q};

/// Highest section frequency, as a fraction of the sampling rate, that is
/// realised digitally. A band-limiting low-pass above it is dropped (its
/// effect below `fs/10` is then under 0.2 %); any other section above it is
/// an error.
pub const MAX_SECTION_FRACTION: f64 = 0.45;

/// Sampling rate from which the weighting is claimed within 0.1 % of the
/// analog magnitude at every one-third-octave centre 0.5-80 Hz (tested at
/// 500, 1000 and 2000 Hz).
pub const FULL_ACCURACY_FS_HZ: f64 = 500.0;

/// Relative accuracy claimed for the digital magnitude inside
/// [`WeightingFilter::accurate_up_to_hz`] (achieved: below 0.07 % at every
/// rate tested).
pub const CLAIMED_ACCURACY: f64 = 1e-3;

/// Frequency-weighting filter of ISO 2631-1:1997 Annex A at one sampling
/// rate, realised as cascaded biquads (see the `comfort` module docs for
/// the design and its accuracy).
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    fs_hz: f64,
    sections: Vec<Biquad>,
    gain: f64,
    low_pass_dropped: bool,
}

impl WeightingFilter {
    /// Designs the digital weighting for sampling rate `fs_hz`.
    ///
    /// The band-limiting low-pass is left out when its corner `f2` is at or
    /// above `0.45 fs` (e.g. `f2 = 100 Hz` for `fs <= 222 Hz`); see
    /// [`WeightingFilter::low_pass_dropped`]. Any other section at or above
    /// `0.45 fs` is an error, since the weighting would then be wrong well
    /// inside the band.
    pub fn new(weighting: Weighting, fs_hz: f64) -> Result<Self, ComfortError> {
        if !(fs_hz.is_finite() && fs_hz > 0.0) {
            return Err(ComfortError::InvalidSampleRate { fs_hz });
        }
        let limit = MAX_SECTION_FRACTION * fs_hz;
        let mut sections = Vec::new();
        let mut low_pass_dropped = false;
        for s in weighting.analog_sections() {
            let f0 = s.pole_frequency_hz();
            if f0 >= limit {
                if s.role == SectionRole::LowPass {
                    low_pass_dropped = true;
                    continue;
                }
                return Err(ComfortError::SampleRateTooLow {
                    weighting: weighting.name().to_string(),
                    section: s.role.to_string(),
                    section_hz: f0,
                    fs_hz,
                    min_fs_hz: f0 / MAX_SECTION_FRACTION,
                });
            }
            sections.push(match s.role {
                SectionRole::HighPass => Biquad::bilinear_highpass(f0, BUTTERWORTH_Q, fs_hz),
                _ => matched_section(&s, fs_hz),
            });
        }
        Ok(WeightingFilter {
            weighting,
            fs_hz,
            sections,
            gain: weighting.gain(),
            low_pass_dropped,
        })
    }

    /// The weighting realised.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The sampling rate (Hz).
    pub fn fs_hz(&self) -> f64 {
        self.fs_hz
    }

    /// True when the band-limiting low-pass was left out because its corner
    /// is too close to (or above) the Nyquist frequency.
    pub fn low_pass_dropped(&self) -> bool {
        self.low_pass_dropped
    }

    /// The digital sections in cascade order.
    pub fn sections(&self) -> &[Biquad] {
        &self.sections
    }

    /// The overall gain applied to the input before the sections.
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// Highest frequency (Hz) up to which the digital magnitude is claimed
    /// within [`CLAIMED_ACCURACY`] of the analog one: 80 Hz for
    /// `fs >= 500 Hz`, `fs/10` below (tested at 100 and 200 Hz).
    pub fn accurate_up_to_hz(&self) -> f64 {
        if self.fs_hz >= FULL_ACCURACY_FS_HZ {
            80.0
        } else {
            self.fs_hz / 10.0
        }
    }

    /// Filters one sample, keeping the state for the next call (streaming).
    #[inline]
    pub fn process(&mut self, x: f64) -> f64 {
        let mut y = x * self.gain;
        for s in &mut self.sections {
            y = s.process(y);
        }
        y
    }

    /// Returns the filter to rest.
    pub fn reset(&mut self) {
        for s in &mut self.sections {
            s.reset();
        }
    }

    /// Weights a whole record, starting from rest (independent of any
    /// streaming state of `self`).
    pub fn filter(&self, signal: &[f64]) -> Vec<f64> {
        let mut f = self.clone();
        f.reset();
        signal.iter().map(|&x| f.process(x)).collect()
    }

    /// Magnitude of the digital filter at `f_hz`, `|H(e^{j 2 pi f / fs})|`
    /// (periodic in `fs`, like any digital response).
    pub fn digital_magnitude(&self, f_hz: f64) -> f64 {
        let omega = 2.0 * PI * f_hz / self.fs_hz;
        self.sections
            .iter()
            .map(|s| s.magnitude(omega))
            .product::<f64>()
            * self.gain
    }
}

/// Upper matching frequency of the magnitude-matched sections, as a
/// fraction of the sampling rate.
pub const MATCH_FRACTION: f64 = 1.0 / 6.0;

/// Digital version of a shaping section (a-v transition, upward step,
/// low-pass): magnitude matched at 0 Hz, at `f_b = min(f0, fs/12)` (`f0` the
/// pole frequency) and at `f_c = fs/6`. Falls back to a match at 0 Hz,
/// `min(f0, fs/4)` and `fs/2` if no real numerator fits those points (never
/// the case for the ISO sections at the rates tested).
fn matched_section(s: &AnalogSection, fs: f64) -> Biquad {
    let f0 = s.pole_frequency_hz();
    let f_c = MATCH_FRACTION * fs;
    Biquad::matched(s, fs, f0.min(0.5 * f_c), f_c)
        .or_else(|| Biquad::matched(s, fs, f0.min(0.25 * fs), 0.5 * fs))
        .expect("a match at the Nyquist frequency always exists")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_rates() {
        for fs in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                WeightingFilter::new(Weighting::Wk, fs),
                Err(ComfortError::InvalidSampleRate { .. })
            ));
        }
        // Wk's a-v transition at 12.5 Hz needs fs > 27.8 Hz.
        let err = WeightingFilter::new(Weighting::Wk, 20.0).unwrap_err();
        assert!(err.to_string().contains("a-v transition"), "{err}");
        assert!(WeightingFilter::new(Weighting::Wk, 30.0).is_ok());
    }

    #[test]
    fn low_pass_is_dropped_only_near_nyquist() {
        assert!(!WeightingFilter::new(Weighting::Wk, 250.0)
            .unwrap()
            .low_pass_dropped());
        let f = WeightingFilter::new(Weighting::Wk, 200.0).unwrap();
        assert!(f.low_pass_dropped());
        assert_eq!(f.sections().len(), 3);
    }

    #[test]
    fn streaming_and_block_filtering_agree() {
        let mut f = WeightingFilter::new(Weighting::Wd, 500.0).unwrap();
        let x: Vec<f64> = (0..2000)
            .map(|n| ((n * 7919) % 101) as f64 - 50.0)
            .collect();
        let block = f.filter(&x);
        let stream: Vec<f64> = x.iter().map(|&v| f.process(v)).collect();
        assert_eq!(block, stream);
        // filter() ignores the streaming state.
        assert_eq!(f.filter(&x), block);
    }

    #[test]
    fn in_band_matching_never_needs_the_fallback() {
        for fs in [
            30.0, 50.0, 100.0, 200.0, 250.0, 333.0, 500.0, 1000.0, 2000.0, 20_000.0,
        ] {
            for w in [Weighting::Wk, Weighting::Wd, Weighting::We, Weighting::Wf] {
                for s in w.analog_sections() {
                    let f0 = s.pole_frequency_hz();
                    if s.role == SectionRole::HighPass || f0 >= MAX_SECTION_FRACTION * fs {
                        continue;
                    }
                    let f_c = MATCH_FRACTION * fs;
                    assert!(
                        Biquad::matched(&s, fs, f0.min(0.5 * f_c), f_c).is_some(),
                        "{w} {} at {fs} Hz",
                        s.role
                    );
                }
            }
        }
    }

    #[test]
    fn none_is_identity() {
        let f = WeightingFilter::new(Weighting::None, 100.0).unwrap();
        assert_eq!(f.filter(&[1.0, -2.0, 3.5]), vec![1.0, -2.0, 3.5]);
        assert_eq!(f.digital_magnitude(7.0), 1.0);
    }
}
