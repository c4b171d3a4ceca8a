//! Digital second-order sections and their design from analog sections.
//!
//! Two designs are used (see the module docs of `comfort` for the error
//! they achieve):
//!
//! * [`Biquad::bilinear_highpass`]: the band-limiting Butterworth high-pass
//!   by the bilinear transform pre-warped at its corner. Its corner is far
//!   below any sampling rate used here and above the corner its magnitude is
//!   flat, so the frequency warping of the bilinear transform costs nothing.
//! * [`Biquad::matched`]: every other section. The poles are mapped exactly,
//!   `z = exp(p T)` (matched z-transform), and the three numerator
//!   coefficients are chosen so that the digital magnitude equals the analog
//!   one at three frequencies: 0 Hz and two chosen ones. This generalises
//!   the magnitude-matched second-order design of M. Vicanek, "Matched
//!   Second Order Digital Filters" (2016), which matches at 0, the pole
//!   frequency and the Nyquist frequency, to any analog biquad and any
//!   matching points. Unlike the bilinear transform it does not squeeze the
//!   frequency axis, so the 1/f and 1/f^2 tails of the a-v transition and
//!   the low-pass stay right; with both matching points inside the band of
//!   interest (see `filter.rs`) the error there is a few hundredths of a
//!   percent.
//!
//! All quantities of the design are computed in forms that avoid
//! cancellation (`expm1`, half-angle sines), so sections whose corner is
//! thousands of times below the sampling rate (the 0.0625 Hz step of `Wf` at
//! 2 kHz) are designed to full precision.

use std::f64::consts::PI;

use super::weighting::AnalogSection;

/// A digital biquad `H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2)`,
/// run in transposed direct form II.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    /// Numerator coefficients `b0, b1, b2`.
    pub b: [f64; 3],
    /// Denominator coefficients `a1, a2` (`a0 = 1`).
    pub a: [f64; 2],
    s1: f64,
    s2: f64,
}

impl Biquad {
    /// A section with the given coefficients and zero state.
    pub fn new(b: [f64; 3], a: [f64; 2]) -> Self {
        Biquad {
            b,
            a,
            s1: 0.0,
            s2: 0.0,
        }
    }

    /// One output sample for one input sample (transposed direct form II).
    #[inline]
    pub fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s1;
        self.s1 = self.b[1] * x - self.a[0] * y + self.s2;
        self.s2 = self.b[2] * x - self.a[1] * y;
        y
    }

    /// Clears the state (the section is at rest again).
    pub fn reset(&mut self) {
        self.s1 = 0.0;
        self.s2 = 0.0;
    }

    /// Magnitude `|H(e^{j omega})|` at the normalised angular frequency
    /// `omega = 2 pi f / fs` (rad/sample).
    pub fn magnitude(&self, omega: f64) -> f64 {
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let num = quadratic_magnitude_sq(b0 + b1 + b2, b0 + b2, b0 - b2, omega);
        let den = quadratic_magnitude_sq(1.0 + a1 + a2, 1.0 + a2, 1.0 - a2, omega);
        (num / den).sqrt()
    }

    /// 2nd-order Butterworth-type high-pass `s^2 / (s^2 + w s / q + w^2)` by
    /// the bilinear transform, pre-warped so that the corner `f_c` is exact.
    pub fn bilinear_highpass(f_c: f64, q: f64, fs: f64) -> Self {
        let k = (PI * f_c / fs).tan();
        let norm = 1.0 / (1.0 + k / q + k * k);
        Biquad::new(
            [norm, -2.0 * norm, norm],
            [2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm],
        )
    }

    /// Magnitude-matched design of an analog section at rate `fs`: exact
    /// poles `z = exp(p/fs)`, and a numerator whose magnitude makes the
    /// digital response equal the analog one at 0 Hz, at `f_b` and at `f_c`
    /// (`0 < f_b < f_c <= fs/2`).
    ///
    /// Returns `None` when no real numerator reaches those three
    /// magnitudes (see [`Biquad::matched_closest`]). The section's poles
    /// must lie below the Nyquist frequency (the caller checks
    /// `pole frequency < 0.45 fs`).
    pub fn matched(section: &AnalogSection, fs: f64, f_b: f64, f_c: f64) -> Option<Self> {
        let (bq, exact) = Self::matched_design(section, fs, f_b, f_c);
        exact.then_some(bq)
    }

    /// Like [`Biquad::matched`], but where no real numerator fits it takes
    /// the closest realisable one (`B(-1) = 0` or `b0 = b2`) instead of
    /// failing; the magnitude is then exact at 0 Hz only.
    pub fn matched_closest(section: &AnalogSection, fs: f64, f_b: f64, f_c: f64) -> Self {
        Self::matched_design(section, fs, f_b, f_c).0
    }

    /// The design of [`Biquad::matched`] and whether it is exact.
    fn matched_design(section: &AnalogSection, fs: f64, f_b: f64, f_c: f64) -> (Self, bool) {
        let t = 1.0 / fs;
        let w0 = 2.0 * PI * section.pole_frequency_hz();
        let poles = MatchedPoles::new(w0, section.pole_damping(), t);

        // Target |B|^2 = |H|^2 |A|^2 as a quadratic in phi = sin^2(w/2):
        // P(phi) = p0 + p1 phi + p2 phi^2, with p0 = (|H(0)| A(1))^2.
        let b_sum = section.magnitude(0.0) * poles.sum;
        let p0 = b_sum * b_sum;
        let point = |f: f64| {
            let w = 2.0 * PI * f * t;
            let target = section.magnitude(f).powi(2)
                * quadratic_magnitude_sq(poles.sum, poles.one_plus_a2, poles.one_minus_a2, w);
            ((0.5 * w).sin().powi(2), target - p0)
        };
        let (phi_b, r_b) = point(f_b);
        let (phi_c, r_c) = point(f_c);
        // r = p1 phi + p2 phi^2 at both points.
        let p2 = (r_c / phi_c - r_b / phi_b) / (phi_c - phi_b);
        let p1 = r_b / phi_b - p2 * phi_b;

        // Factor P into b0 + b1 z^-1 + b2 z^-2 with b0 + b1 + b2 = b_sum,
        // s = b0 + b2, d = b0 - b2 >= 0 (minimum phase):
        // P(phi) = (b_sum - 2 s phi)^2 + 4 d^2 phi (1 - phi).
        let b_alt_sq = p0 + p1 + p2; // P(1) = B(-1)^2
        let s = 0.5 * (b_sum + b_alt_sq.max(0.0).sqrt());
        let d_sq = s * s - 0.25 * p2;
        let exact = b_alt_sq >= 0.0 && d_sq >= 0.0 && d_sq.is_finite();
        let d = d_sq.max(0.0).sqrt();
        let bq = Biquad::new(
            [0.5 * (s + d), b_sum - s, 0.5 * (s - d)],
            [poles.a1, poles.a2],
        );
        (bq, exact)
    }
}

/// `|q(e^{j w})|^2` of `q(z) = c0 + c1 z^-1 + c2 z^-2` given as its sum
/// `c0 + c1 + c2`, `c0 + c2` and `c0 - c2`:
/// `q e^{jw} = (c0+c1+c2) - 2 (c0+c2) sin^2(w/2) + j (c0-c2) sin w`.
fn quadratic_magnitude_sq(sum: f64, outer_sum: f64, outer_diff: f64, omega: f64) -> f64 {
    let re = sum - 2.0 * outer_sum * (0.5 * omega).sin().powi(2);
    let im = outer_diff * omega.sin();
    re * re + im * im
}

/// Denominator `1 + a1 z^-1 + a2 z^-2` with poles `exp(p T)`, with the
/// cancellation-prone combinations computed directly.
struct MatchedPoles {
    a1: f64,
    a2: f64,
    /// `1 + a1 + a2 = A(1)`.
    sum: f64,
    one_plus_a2: f64,
    one_minus_a2: f64,
}

impl MatchedPoles {
    fn new(w0: f64, zeta: f64, t: f64) -> Self {
        if zeta < 1.0 {
            let x = zeta * w0 * t;
            let r = (-x).exp();
            let theta = w0 * t * (1.0 - zeta * zeta).sqrt();
            let one_minus_r = -(-x).exp_m1();
            let sh2 = (0.5 * theta).sin().powi(2);
            let one_minus_a2 = -(-2.0 * x).exp_m1();
            MatchedPoles {
                a1: -2.0 * r * theta.cos(),
                a2: r * r,
                sum: one_minus_r * one_minus_r + 4.0 * r * sh2,
                one_plus_a2: 2.0 - one_minus_a2,
                one_minus_a2,
            }
        } else {
            let root = (zeta * zeta - 1.0).sqrt();
            let (p1, p2) = (-w0 * (zeta - root) * t, -w0 * (zeta + root) * t);
            let (z1, z2) = (p1.exp(), p2.exp());
            let one_minus_a2 = -(p1 + p2).exp_m1();
            MatchedPoles {
                a1: -(z1 + z2),
                a2: z1 * z2,
                sum: p1.exp_m1() * p2.exp_m1(),
                one_plus_a2: 2.0 - one_minus_a2,
                one_minus_a2,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::weighting::{SectionRole, Weighting};

    #[test]
    fn process_matches_magnitude_for_a_sine() {
        // Steady-state amplitude of a sine through one section equals the
        // computed magnitude.
        let fs = 1000.0;
        let lp = Weighting::Wk.analog_sections()[1];
        assert_eq!(lp.role, SectionRole::LowPass);
        let mut bq = Biquad::matched(&lp, fs, 100.0, 500.0).unwrap();
        let f = 63.0;
        let w = 2.0 * PI * f / fs;
        let mut peak: f64 = 0.0;
        for n in 0..20_000 {
            let y = bq.process((w * n as f64).sin());
            if n > 10_000 {
                peak = peak.max(y.abs());
            }
        }
        assert!((peak / bq.magnitude(w) - 1.0).abs() < 2e-3, "{peak}");
    }

    #[test]
    fn matched_section_is_exact_at_its_three_points() {
        let fs = 1000.0;
        for s in Weighting::Wk.analog_sections().iter().skip(1) {
            let fm = s.pole_frequency_hz();
            for fc in [fs / 6.0, 0.5 * fs] {
                let bq = Biquad::matched(s, fs, fm, fc).unwrap();
                for f in [0.0, fm, fc] {
                    let d = bq.magnitude(2.0 * PI * f / fs);
                    let a = s.magnitude(f);
                    assert!(
                        (d / a - 1.0).abs() < 1e-9,
                        "{:?} at {f}: {d} vs {a}",
                        s.role
                    );
                }
            }
        }
    }

    #[test]
    fn matched_numerator_is_minimum_phase() {
        let fs = 1000.0;
        for w in [Weighting::Wk, Weighting::Wd, Weighting::Wf] {
            for s in w.analog_sections().iter().skip(1) {
                let bq =
                    Biquad::matched(s, fs, s.pole_frequency_hz().min(fs / 12.0), fs / 6.0).unwrap();
                assert!(
                    bq.b[0] > 0.0 && bq.b[2].abs() <= bq.b[0],
                    "{w} {:?}",
                    s.role
                );
            }
        }
    }

    #[test]
    fn very_low_corner_sections_keep_full_precision() {
        // Wf's 0.0625 Hz upward step at 2 kHz: ratio of rate to corner 32000.
        let fs = 2000.0;
        let step = Weighting::Wf.analog_sections()[3];
        assert_eq!(step.role, SectionRole::UpwardStep);
        let bq = Biquad::matched(&step, fs, step.pole_frequency_hz(), fs / 6.0).unwrap();
        for f in [0.02, 0.05, 0.08, 0.2, 1.0] {
            let d = bq.magnitude(2.0 * PI * f / fs);
            assert!((d / step.magnitude(f) - 1.0).abs() < 1e-6, "{f}: {d}");
        }
    }

    #[test]
    fn bilinear_highpass_is_exact_at_corner_and_flat_above() {
        let fs = 1000.0;
        let hp = Biquad::bilinear_highpass(0.4, std::f64::consts::FRAC_1_SQRT_2, fs);
        let at = |f: f64| hp.magnitude(2.0 * PI * f / fs);
        assert!((at(0.4) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-9);
        assert!((at(80.0) - 1.0).abs() < 1e-6);
        assert!(at(0.0) < 1e-12);
    }
}
