//! Random two-track ISO 8608 road by harmonic superposition, paper Eq. (13).

use std::f64::consts::PI;

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::{Result, RoadError, RoadProfile, RoadSpec, MAX_GRID_POINTS};
use haulride_optim::rng::Rng;

/// Stream label of the left-track phases `alpha_k`.
const ALPHA_STREAM: u64 = 1;
/// Stream label of the independent right-track phases `beta_k`.
const BETA_STREAM: u64 = 2;

/// The harmonics of one road realisation (paper Eq. (13), docs/model.md Section 7):
/// `n_k = k*dn` for every integer `k` with `n_k` in `[n_min, n_max]`.
///
/// Left:  `q_L(S) = sum_k a_k cos(2 pi n_k S + alpha_k)`,
/// right: `q_R(S) = sum_k a_k [gamma_k cos(2 pi n_k S + alpha_k)
///                   + sqrt(1 - gamma_k^2) cos(2 pi n_k S + beta_k)]`,
/// with `a_k = sqrt(2 G_d(n_k) dn)` and `gamma_k` the coherence of the spec's model ([`RoadSpec::gamma`]).
/// Neither includes the fade-in.
#[derive(Clone, Debug, PartialEq)]
pub struct Harmonics {
    /// Harmonic spacing `dn = 1/(N*dx)` (cycles/m), `N` the FFT length.
    pub dn: f64,
    /// FFT length `N` (a power of two, `N*dx > length`).
    pub fft_len: usize,
    /// Index `k` of the first harmonic (`n_0 = k_first*dn`).
    pub k_first: usize,
    /// Spatial frequencies `n_k` (cycles/m).
    pub n: Vec<f64>,
    /// Amplitudes `a_k = sqrt(2 G_d(n_k) dn)` (m), paper Eqs. (13)-(14).
    pub amplitude: Vec<f64>,
    /// Left-track phases `alpha_k` in `[0, 2 pi)`.
    pub alpha: Vec<f64>,
    /// Independent right-track phases `beta_k` in `[0, 2 pi)`.
    pub beta: Vec<f64>,
    /// Left/right coherence `gamma_k` the coherence of the spec's model ([`RoadSpec::gamma`]).
    pub gamma: Vec<f64>,
}

impl Harmonics {
    /// Direct evaluation of the sums above at distance `s` (m), without the
    /// fade-in: `(left, right)` in m. O(number of harmonics); for checks, the
    /// grid is built by [`generate`] with an FFT.
    pub fn evaluate(&self, s: f64) -> (f64, f64) {
        let mut left = 0.0;
        let mut right = 0.0;
        for i in 0..self.n.len() {
            let phase = 2.0 * PI * self.n[i] * s;
            let a = self.amplitude[i];
            let g = self.gamma[i];
            let cl = (phase + self.alpha[i]).cos();
            left += a * cl;
            right += a * (g * cl + (1.0 - g * g).sqrt() * (phase + self.beta[i]).cos());
        }
        (left, right)
    }
}

/// Fade-in factor `0.5*(1 - cos(pi*S/fade_in))` for `0 <= S < fade_in`, 0 for
/// `S < 0` and 1 beyond (docs/model.md Section 7). `fade_in_m = 0` gives a step at 0.
pub fn fade_in_factor(s: f64, fade_in_m: f64) -> f64 {
    if s < 0.0 {
        0.0
    } else if s >= fade_in_m {
        1.0
    } else {
        0.5 * (1.0 - (PI * s / fade_in_m).cos())
    }
}

/// Number of grid points covering `[0, length]` at spacing `dx`, checked
/// against [`MAX_GRID_POINTS`].
fn grid_points(length_m: f64, dx_m: f64) -> Result<usize> {
    let cells = (length_m / dx_m - 1e-9).ceil().max(1.0);
    if cells + 1.0 > MAX_GRID_POINTS as f64 {
        return Err(RoadError::GridTooLarge {
            length_m,
            dx_m,
            points: (cells + 1.0).min(u64::MAX as f64) as u64,
            limit: MAX_GRID_POINTS,
        });
    }
    Ok(cells as usize + 1)
}

/// The harmonics of the realisation `spec` describes (validated first).
/// Phases are drawn in increasing `k`: `alpha_k` from
/// `Rng::with_stream(seed, 1)`, `beta_k` from `Rng::with_stream(seed, 2)`.
pub fn harmonics(spec: &RoadSpec) -> Result<Harmonics> {
    spec.validate()?;
    let n_points = grid_points(spec.length_m, spec.dx_m)?;
    let fft_len = n_points.next_power_of_two();
    let dn = 1.0 / (fft_len as f64 * spec.dx_m);
    let k_first = (spec.n_min / dn).ceil() as usize;
    // n_max is below Nyquist (validated), so k < N/2 and the Hermitian packing
    // in `generate` never folds a harmonic onto itself.
    let k_last = ((spec.n_max / dn).floor() as usize).min(fft_len / 2 - 1);
    if k_last < k_first {
        return Err(RoadError::NoHarmonics {
            n_min: spec.n_min,
            n_max: spec.n_max,
            dn,
        });
    }
    let mut alpha_rng = Rng::with_stream(spec.seed, ALPHA_STREAM);
    let mut beta_rng = Rng::with_stream(spec.seed, BETA_STREAM);
    let count = k_last - k_first + 1;
    let mut h = Harmonics {
        dn,
        fft_len,
        k_first,
        n: Vec::with_capacity(count),
        amplitude: Vec::with_capacity(count),
        alpha: Vec::with_capacity(count),
        beta: Vec::with_capacity(count),
        gamma: Vec::with_capacity(count),
    };
    for k in k_first..=k_last {
        let n = k as f64 * dn;
        h.n.push(n);
        h.amplitude.push((2.0 * spec.psd(n) * dn).sqrt());
        h.alpha.push(alpha_rng.uniform(0.0, 2.0 * PI));
        h.beta.push(beta_rng.uniform(0.0, 2.0 * PI));
        h.gamma.push(spec.gamma(n));
    }
    Ok(h)
}

/// Generates the two-track road of `spec` on the grid `S_i = i*dx_m`,
/// `0 <= S_i`, covering `length_m`, with the fade-in applied (docs/model.md
/// Section 7, paper Eq. (13)).
///
/// The sum is evaluated exactly on the grid with one inverse FFT of length
/// `N`: since `n_k S_j = k j / N`, track `q_j = Re sum_k c_k e^(2 pi i k j/N)`
/// with `c_k = a_k e^(i alpha_k)` (left) or
/// `a_k (gamma_k e^(i alpha_k) + sqrt(1 - gamma_k^2) e^(i beta_k))` (right).
/// Packing `(c_L + i c_R)/2` at `k` and `(conj c_L + i conj c_R)/2` at `N-k`
/// makes the transform's real part the left track and its imaginary part the
/// right track.
pub fn generate(spec: &RoadSpec) -> Result<RoadProfile> {
    let h = harmonics(spec)?;
    let n_points = grid_points(spec.length_m, spec.dx_m)?;
    let fft_len = h.fft_len;
    let mut buf = vec![Complex::new(0.0, 0.0); fft_len];
    for i in 0..h.n.len() {
        let k = h.k_first + i;
        let a = h.amplitude[i];
        let g = h.gamma[i];
        let left = Complex::from_polar(a, h.alpha[i]);
        let right = Complex::from_polar(a * g, h.alpha[i])
            + Complex::from_polar(a * (1.0 - g * g).sqrt(), h.beta[i]);
        let i_unit = Complex::new(0.0, 1.0);
        buf[k] += 0.5 * (left + i_unit * right);
        buf[fft_len - k] += 0.5 * (left.conj() + i_unit * right.conj());
    }
    FftPlanner::new()
        .plan_fft_inverse(fft_len)
        .process(&mut buf);

    let mut left = Vec::with_capacity(n_points);
    let mut right = Vec::with_capacity(n_points);
    for (j, z) in buf.iter().take(n_points).enumerate() {
        let f = fade_in_factor(j as f64 * spec.dx_m, spec.fade_in_m);
        left.push(f * z.re);
        right.push(f * z.im);
    }
    RoadProfile::new(spec.dx_m, left, right)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_and_harmonic_layout() {
        let spec = RoadSpec::new(2000e-6, 3.6, 1);
        let h = harmonics(&spec).unwrap();
        // 1000 m / 0.05 m = 20000 cells -> 20001 points -> N = 32768.
        assert_eq!(h.fft_len, 32768);
        assert!(h.dn <= 1.0 / spec.length_m);
        assert!(h.n[0] >= spec.n_min && h.n[0] - h.dn < spec.n_min);
        let last = *h.n.last().unwrap();
        assert!(last <= spec.n_max && last + h.dn > spec.n_max);
        assert!(h
            .alpha
            .iter()
            .chain(&h.beta)
            .all(|p| (0.0..2.0 * PI).contains(p)));
        let p = generate(&spec).unwrap();
        assert_eq!(p.n_points(), 20001);
        assert!((p.length() - 1000.0).abs() < 1e-9);
    }

    #[test]
    fn fade_in_shape() {
        assert_eq!(fade_in_factor(-1.0, 10.0), 0.0);
        assert_eq!(fade_in_factor(0.0, 10.0), 0.0);
        assert!((fade_in_factor(5.0, 10.0) - 0.5).abs() < 1e-15);
        assert_eq!(fade_in_factor(10.0, 10.0), 1.0);
        assert_eq!(fade_in_factor(0.0, 0.0), 1.0);
    }

    #[test]
    fn empty_band_and_huge_grid_are_errors() {
        let mut spec = RoadSpec::new(2000e-6, 3.6, 1);
        spec.n_min = 0.0101;
        spec.n_max = 0.0102;
        assert!(matches!(
            generate(&spec),
            Err(RoadError::NoHarmonics { .. })
        ));
        let mut spec = RoadSpec::new(2000e-6, 3.6, 1);
        spec.length_m = 1e9;
        assert!(matches!(
            generate(&spec),
            Err(RoadError::GridTooLarge { .. })
        ));
    }
}
