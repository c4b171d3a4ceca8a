//! Spectral estimates of road tracks: Welch PSD, cross-spectrum, coherence
//! and the ISO 8608 roughness fit.
//!
//! Welch's method: segments of `segment_len` samples with 50 % overlap, each
//! detrended by its mean and multiplied by a periodic Hann window
//! `w_j = 0.5 (1 - cos(2 pi j / M))`; one-sided estimates
//! `G(n_k) = c_k dx |X_k|^2 / sum w_j^2` (`c_k = 2`, except 1 at `k = 0` and
//! at Nyquist) averaged over segments, at `n_k = k / (M dx)` cycles/m, so
//! that `sum_k G(n_k) dn = variance` (displacement PSD in m^3 for heights in m,
//! the convention of ISO 8608 and paper Eq. (13)).

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::{Iso8608Class, Result, RoadError, N0_CYCLES_PER_M};

/// Default Welch segment length (samples): 2^12, 204.8 m at dx = 0.05 m,
/// a resolution of 0.0049 cycles/m.
pub const DEFAULT_SEGMENT_LEN: usize = 4096;

/// Options of the Welch estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct WelchOptions {
    /// Samples per segment (even, at least 8). Overlap is fixed at 50 %.
    pub segment_len: usize,
}

impl Default for WelchOptions {
    fn default() -> Self {
        WelchOptions {
            segment_len: DEFAULT_SEGMENT_LEN,
        }
    }
}

/// A one-sided displacement PSD estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Spatial frequencies `n_k = k/(M dx)`, `k = 0..=M/2` (cycles/m).
    pub n: Vec<f64>,
    /// PSD `G_d(n_k)` (m^3 for heights in m).
    pub gd: Vec<f64>,
    /// Number of segments averaged.
    pub segments: usize,
}

/// One-sided auto- and cross-spectra of two tracks `a`, `b`.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossSpectrum {
    /// Spatial frequencies (cycles/m), as in [`Spectrum`].
    pub n: Vec<f64>,
    /// PSD of `a` (m^3).
    pub g_aa: Vec<f64>,
    /// PSD of `b` (m^3).
    pub g_bb: Vec<f64>,
    /// Cross-spectrum `G_ab = c dx <conj(A) B> / sum w^2` (m^3).
    pub g_ab: Vec<Complex<f64>>,
    /// Number of segments averaged.
    pub segments: usize,
}

impl CrossSpectrum {
    /// Magnitude-squared coherence `|G_ab|^2 / (G_aa G_bb)` per bin, in
    /// `[0, 1]`; 0 where either PSD is zero (e.g. the mean bin). For the
    /// generated road its expectation is `gamma(n)^2` (docs/model.md Section 7),
    /// with a bias of about `(1 - gamma^2)^2 / segments`.
    pub fn coherence(&self) -> Vec<f64> {
        self.g_aa
            .iter()
            .zip(&self.g_bb)
            .zip(&self.g_ab)
            .map(|((&aa, &bb), ab)| {
                let d = aa * bb;
                if d > 0.0 {
                    (ab.norm_sqr() / d).min(1.0)
                } else {
                    0.0
                }
            })
            .collect()
    }
}

/// Result of [`fit_roughness`].
#[derive(Clone, Debug, PartialEq)]
pub struct RoughnessFit {
    /// Level `G_d(n0)` (m^3) for the given waviness: the least-squares fit of
    /// `ln G_d(n) = ln G_d(n0) - w ln(n/n0)` over the band with `w` fixed, i.e.
    /// the geometric mean of `G_d(n_k) (n_k/n0)^w`.
    pub gd0_m3: f64,
    /// ISO 8608 class of `gd0_m3`.
    pub class: Iso8608Class,
    /// Waviness of a free least-squares line in log-log space (slope and level both fitted).
    pub waviness_free: f64,
    /// Level at `n0` of that free line (m^3).
    pub gd0_free_m3: f64,
    /// Number of PSD bins used.
    pub bins: usize,
}

fn spectrum_err(detail: String) -> RoadError {
    RoadError::Spectrum { detail }
}

fn check_input(name: &str, x: &[f64], dx: f64, seg: usize) -> Result<()> {
    if !(dx.is_finite() && dx > 0.0) {
        return Err(RoadError::InvalidParameter {
            field: "dx",
            value: dx,
            allowed: "finite and greater than 0 m".into(),
        });
    }
    if seg < 8 || !seg.is_multiple_of(2) {
        return Err(spectrum_err(format!(
            "the segment length {seg} must be even and at least 8 samples"
        )));
    }
    if x.len() < seg {
        return Err(spectrum_err(format!(
            "track {name} has {} samples, fewer than the segment length {seg}",
            x.len()
        )));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(spectrum_err(format!(
            "track {name} has the non-finite value {} at sample {i}",
            x[i]
        )));
    }
    Ok(())
}

/// Welch core for one track (`b = None`) or two. Two real tracks share one
/// complex FFT: `Z = FFT(a + i b)`, `A_k = (Z_k + conj Z_{M-k})/2`,
/// `B_k = (Z_k - conj Z_{M-k})/(2i)`.
fn welch(a: &[f64], b: Option<&[f64]>, dx: f64, opts: &WelchOptions) -> Result<CrossSpectrum> {
    let m = opts.segment_len;
    check_input("a", a, dx, m)?;
    if let Some(b) = b {
        check_input("b", b, dx, m)?;
        if b.len() != a.len() {
            return Err(spectrum_err(format!(
                "the tracks have different lengths, {} and {} samples",
                a.len(),
                b.len()
            )));
        }
    }
    let window: Vec<f64> = (0..m)
        .map(|j| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * j as f64 / m as f64).cos()))
        .collect();
    let w2: f64 = window.iter().map(|w| w * w).sum();
    let step = m / 2;
    let segments = (a.len() - m) / step + 1;
    let bins = m / 2 + 1;
    let fft = FftPlanner::new().plan_fft_forward(m);
    let mut buf = vec![Complex::new(0.0, 0.0); m];
    let mut scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
    let mut g_aa = vec![0.0; bins];
    let mut g_bb = vec![0.0; bins];
    let mut g_ab = vec![Complex::new(0.0, 0.0); bins];

    for seg in 0..segments {
        let start = seg * step;
        let sa = &a[start..start + m];
        let mean_a = sa.iter().sum::<f64>() / m as f64;
        let sb = b.map(|b| &b[start..start + m]);
        let mean_b = sb.map_or(0.0, |s| s.iter().sum::<f64>() / m as f64);
        for j in 0..m {
            let im = sb.map_or(0.0, |s| (s[j] - mean_b) * window[j]);
            buf[j] = Complex::new((sa[j] - mean_a) * window[j], im);
        }
        fft.process_with_scratch(&mut buf, &mut scratch);
        for k in 0..bins {
            let zk = buf[k];
            let zr = buf[(m - k) % m].conj();
            let (ak, bk) = if b.is_some() {
                (0.5 * (zk + zr), Complex::new(0.0, -0.5) * (zk - zr))
            } else {
                (zk, Complex::new(0.0, 0.0))
            };
            g_aa[k] += ak.norm_sqr();
            g_bb[k] += bk.norm_sqr();
            g_ab[k] += ak.conj() * bk;
        }
    }
    let n: Vec<f64> = (0..bins).map(|k| k as f64 / (m as f64 * dx)).collect();
    for k in 0..bins {
        let one_sided = if k == 0 || k == m / 2 { 1.0 } else { 2.0 };
        let scale = one_sided * dx / (w2 * segments as f64);
        g_aa[k] *= scale;
        g_bb[k] *= scale;
        g_ab[k] *= scale;
    }
    Ok(CrossSpectrum {
        n,
        g_aa,
        g_bb,
        g_ab,
        segments,
    })
}

/// Welch estimate of the one-sided displacement PSD of `track` sampled at
/// spacing `dx` (m), in m^3 over cycles/m (see the module docs).
pub fn welch_psd(track: &[f64], dx: f64, opts: &WelchOptions) -> Result<Spectrum> {
    let c = welch(track, None, dx, opts)?;
    Ok(Spectrum {
        n: c.n,
        gd: c.g_aa,
        segments: c.segments,
    })
}

/// Welch estimate of the auto- and cross-spectra of two equally long tracks
/// sampled at spacing `dx` (m); [`CrossSpectrum::coherence`] gives the
/// magnitude-squared coherence.
pub fn welch_cross_spectrum(
    a: &[f64],
    b: &[f64],
    dx: f64,
    opts: &WelchOptions,
) -> Result<CrossSpectrum> {
    welch(a, Some(b), dx, opts)
}

/// Fits the ISO 8608 level `G_d(n0)` (`n0 = 0.1 cycles/m`, paper Eq. (14))
/// with waviness `waviness` to the bins of `spectrum` with `n` in
/// `[n_min, n_max]`, by least squares in log space (the geometric mean of
/// `G_d(n_k) (n_k/n0)^w`), plus a free log-log line for the shape. Needs at
/// least 2 bins in the band, all with positive PSD.
pub fn fit_roughness(
    spectrum: &Spectrum,
    n_min: f64,
    n_max: f64,
    waviness: f64,
) -> Result<RoughnessFit> {
    if !(waviness.is_finite() && waviness > 0.0) {
        return Err(RoadError::InvalidParameter {
            field: "waviness",
            value: waviness,
            allowed: "finite and greater than 0".into(),
        });
    }
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for (&n, &g) in spectrum.n.iter().zip(&spectrum.gd) {
        if n > 0.0 && n >= n_min && n <= n_max {
            if !(g > 0.0 && g.is_finite()) {
                return Err(spectrum_err(format!(
                    "the PSD is {g} at n = {n} cycles/m; a roughness fit needs positive values \
                     (is the track flat?)"
                )));
            }
            xs.push((n / N0_CYCLES_PER_M).ln());
            ys.push(g.ln());
        }
    }
    let bins = xs.len();
    if bins < 2 {
        return Err(spectrum_err(format!(
            "only {bins} PSD bin(s) lie in the band {n_min} .. {n_max} cycles/m; at least 2 \
             are needed: use a longer segment or a wider band"
        )));
    }
    let count = bins as f64;
    let x_mean = xs.iter().sum::<f64>() / count;
    let y_mean = ys.iter().sum::<f64>() / count;
    let gd0_m3 = (y_mean + waviness * x_mean).exp();
    let sxx: f64 = xs.iter().map(|x| (x - x_mean).powi(2)).sum();
    let sxy: f64 = xs
        .iter()
        .zip(&ys)
        .map(|(x, y)| (x - x_mean) * (y - y_mean))
        .sum();
    let slope = sxy / sxx;
    Ok(RoughnessFit {
        gd0_m3,
        class: Iso8608Class::classify(gd0_m3)?,
        waviness_free: -slope,
        gd0_free_m3: (y_mean - slope * x_mean).exp(),
        bins,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use haulride_optim::rng::Rng;

    #[test]
    fn white_noise_level_and_parseval() {
        // Uniform noise on [-0.5, 0.5): variance 1/12, one-sided PSD 2*dx/12.
        let dx = 0.05;
        let mut rng = Rng::new(3);
        let x: Vec<f64> = (0..(1 << 16)).map(|_| rng.uniform(-0.5, 0.5)).collect();
        let s = welch_psd(&x, dx, &WelchOptions { segment_len: 512 }).unwrap();
        assert_eq!(s.segments, 255);
        let level = 2.0 * dx / 12.0;
        let inner = &s.gd[1..s.gd.len() - 1];
        let mean = inner.iter().sum::<f64>() / inner.len() as f64;
        assert!((mean / level - 1.0).abs() < 0.02, "{mean} vs {level}");
    }

    #[test]
    fn sinusoid_power_and_cross_phase() {
        // a = A cos, b = A sin of the same wave at a bin centre: total power
        // A^2/2 each, coherence 1, b lags a by a quarter period.
        let (dx, m) = (0.05, 1024);
        let n_sig = 40.0 / (m as f64 * dx);
        let amp = 0.3;
        let a: Vec<f64> = (0..16 * m)
            .map(|j| amp * (2.0 * std::f64::consts::PI * n_sig * j as f64 * dx).cos())
            .collect();
        let b: Vec<f64> = (0..16 * m)
            .map(|j| amp * (2.0 * std::f64::consts::PI * n_sig * j as f64 * dx).sin())
            .collect();
        let c = welch_cross_spectrum(&a, &b, dx, &WelchOptions { segment_len: m }).unwrap();
        let dn = c.n[1];
        let power_a: f64 = c.g_aa.iter().sum::<f64>() * dn;
        let power_b: f64 = c.g_bb.iter().sum::<f64>() * dn;
        assert!(
            (power_a / (amp * amp / 2.0) - 1.0).abs() < 1e-3,
            "{power_a}"
        );
        assert!(
            (power_b / (amp * amp / 2.0) - 1.0).abs() < 1e-3,
            "{power_b}"
        );
        assert!((c.coherence()[40] - 1.0).abs() < 1e-9);
        // conj(A) B with B = -i A for a sine: phase -pi/2.
        assert!((c.g_ab[40].arg() + std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        let single = welch_psd(&a, dx, &WelchOptions { segment_len: m }).unwrap();
        let peak = single.gd[40];
        for (x, y) in single.gd.iter().zip(&c.g_aa) {
            assert!((x - y).abs() <= 1e-12 * peak);
        }
    }

    #[test]
    fn fit_recovers_an_exact_power_law() {
        let n: Vec<f64> = (0..200).map(|k| k as f64 * 0.01).collect();
        let gd: Vec<f64> = n.iter().map(|&n| 1e-3 * (n / 0.1f64).powf(-2.0)).collect();
        let s = Spectrum { n, gd, segments: 1 };
        let f = fit_roughness(&s, 0.011, 1.5, 2.0).unwrap();
        assert!((f.gd0_m3 / 1e-3 - 1.0).abs() < 1e-12);
        assert!((f.waviness_free - 2.0).abs() < 1e-12);
        assert!((f.gd0_free_m3 / 1e-3 - 1.0).abs() < 1e-12);
        assert_eq!(f.class, Iso8608Class::D);
        assert_eq!(f.bins, 149);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let opts = WelchOptions::default();
        assert!(welch_psd(&[0.0; 100], 0.05, &opts).is_err());
        assert!(welch_psd(&[0.0; 100], 0.05, &WelchOptions { segment_len: 7 }).is_err());
        assert!(welch_psd(&[0.0; 100], -1.0, &WelchOptions { segment_len: 8 }).is_err());
        let mut x = vec![0.0; 100];
        x[5] = f64::NAN;
        assert!(welch_psd(&x, 0.05, &WelchOptions { segment_len: 8 }).is_err());
        assert!(welch_cross_spectrum(
            &[0.0; 16],
            &[0.0; 17],
            0.05,
            &WelchOptions { segment_len: 8 }
        )
        .is_err());
        let flat = welch_psd(&[1.0; 64], 0.05, &WelchOptions { segment_len: 8 }).unwrap();
        assert!(fit_roughness(&flat, 0.1, 10.0, 2.0).is_err());
        assert!(flat.gd.iter().all(|g| *g == 0.0));
    }
}
