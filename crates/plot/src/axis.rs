//! Axis scales, ranges, tick positions and tick labels.
//!
//! Charts are drawn in *axis space*: the value itself on a linear axis and
//! `log10(value)` on a logarithmic one, so that straight segments in the
//! drawing are straight on the chart (a power law such as an ISO 8608 class
//! bound is a straight line in log-log). Tick labels on log axes are powers of
//! ten written with Unicode superscripts (`10⁻⁶`).

use super::error::ReportError;

/// How an axis maps values to positions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// Equal distances for equal differences.
    #[default]
    Linear,
    /// Equal distances for equal ratios (base 10); values must be > 0.
    Log,
}

impl Scale {
    /// Maps a data value to axis space.
    pub(crate) fn fwd(self, v: f64) -> f64 {
        match self {
            Scale::Linear => v,
            Scale::Log => v.log10(),
        }
    }

    /// Maps an axis-space value back to data space.
    pub(crate) fn inv(self, t: f64) -> f64 {
        match self {
            Scale::Linear => t,
            Scale::Log => 10f64.powf(t),
        }
    }
}

/// A resolved axis: range and ticks in axis space.
#[derive(Debug, Clone)]
pub(crate) struct AxisPlan {
    pub scale: Scale,
    pub lo: f64,
    pub hi: f64,
    pub major: Vec<f64>,
    pub minor: Vec<f64>,
    /// Decimal places for linear labels; `None` means scientific notation.
    decimals: Option<usize>,
    /// Log labels: all majors are whole decades (write `10ᵏ`).
    decades_only: bool,
}

/// Checks that a data value can go on an axis of this scale.
pub(crate) fn check_value(
    scale: Scale,
    axis: &'static str,
    what: &str,
    index: usize,
    v: f64,
) -> Result<f64, ReportError> {
    if !v.is_finite() {
        return Err(ReportError::NonFinite {
            what: what.to_string(),
            index,
            value: v,
        });
    }
    if scale == Scale::Log && v <= 0.0 {
        return Err(ReportError::NonPositiveOnLogAxis {
            what: what.to_string(),
            axis,
            index,
            value: v,
        });
    }
    Ok(scale.fwd(v))
}

/// Resolves the range and ticks of one axis.
///
/// `data` is the (min, max) of the data in axis space, if there is data;
/// `explicit` an optional range in data space that wins over the data;
/// `pad` the fraction of the span added on each side of a data range;
/// `target` the wanted number of major ticks.
pub(crate) fn plan(
    scale: Scale,
    data: Option<(f64, f64)>,
    explicit: Option<(f64, f64)>,
    pad: f64,
    target: usize,
    chart: &str,
    axis: &str,
) -> Result<AxisPlan, ReportError> {
    let (lo, hi) = match (explicit, data) {
        (Some((a, b)), _) => {
            let ok = a.is_finite() && b.is_finite() && a < b && (scale == Scale::Linear || a > 0.0);
            if !ok {
                return Err(ReportError::BadRange {
                    chart: chart.to_string(),
                    axis: axis.to_string(),
                    lo: a,
                    hi: b,
                });
            }
            (scale.fwd(a), scale.fwd(b))
        }
        (None, Some((a, b))) => padded(scale, a, b, pad),
        (None, None) => {
            return Err(ReportError::NoData {
                chart: chart.to_string(),
            })
        }
    };
    Ok(match scale {
        Scale::Linear => linear_ticks(lo, hi, target.max(2)),
        Scale::Log => log_ticks(lo, hi, target.max(2)),
    })
}

/// Adds `pad` of the span on each side; widens a zero-width range.
fn padded(scale: Scale, a: f64, b: f64, pad: f64) -> (f64, f64) {
    let span = b - a;
    if span > 0.0 {
        return (a - pad * span, b + pad * span);
    }
    match scale {
        Scale::Log => (a - 0.5, b + 0.5),
        Scale::Linear if a == 0.0 => (-1.0, 1.0),
        Scale::Linear => (a - 0.1 * a.abs(), b + 0.1 * b.abs()),
    }
}

/// A "nice" step (1, 2 or 5 times a power of ten) near `raw`.
pub(crate) fn nice_step(raw: f64) -> f64 {
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let m = if f < 1.5 {
        1.0
    } else if f < 3.0 {
        2.0
    } else if f < 7.0 {
        5.0
    } else {
        10.0
    };
    m * mag
}

/// Multiples of a nice step inside `[lo, hi]`.
pub(crate) fn nice_ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, f64) {
    let step = nice_step((hi - lo) / target as f64);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    let ticks = (first..=last)
        .map(|k| {
            let t = k as f64 * step;
            if t.abs() < step * 1e-9 {
                0.0
            } else {
                t
            }
        })
        .collect();
    (ticks, step)
}

fn linear_ticks(lo: f64, hi: f64, target: usize) -> AxisPlan {
    let (major, step) = nice_ticks(lo, hi, target);
    let big = lo.abs().max(hi.abs());
    let decimals = if big >= 1e5 || (big < 1e-3 && big > 0.0) {
        None
    } else {
        Some((-step.log10().floor()).max(0.0) as usize)
    };
    AxisPlan {
        scale: Scale::Linear,
        lo,
        hi,
        major,
        minor: Vec::new(),
        decimals,
        decades_only: false,
    }
}

fn log_ticks(lo: f64, hi: f64, target: usize) -> AxisPlan {
    let k0 = (lo - 1e-9).ceil() as i64;
    let k1 = (hi + 1e-9).floor() as i64;
    let count = (k1 - k0 + 1).max(0) as usize;
    let inside = |t: &f64| *t >= lo - 1e-9 && *t <= hi + 1e-9;
    let mantissa_ticks = |ms: &[f64]| -> Vec<f64> {
        let (a, b) = (lo.floor() as i64, hi.ceil() as i64);
        (a..=b)
            .flat_map(|k| ms.iter().map(move |m| k as f64 + m.log10()))
            .filter(inside)
            .collect()
    };
    if count >= 3 {
        let step = count.div_ceil(target).max(1) as i64;
        let major: Vec<f64> = (k0..=k1)
            .filter(|k| (k - k0) % step == 0)
            .map(|k| k as f64)
            .collect();
        let minor = if step == 1 && count <= 10 {
            mantissa_ticks(&[2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
        } else {
            (k0..=k1).map(|k| k as f64).collect()
        };
        return AxisPlan {
            scale: Scale::Log,
            lo,
            hi,
            major,
            minor,
            decimals: None,
            decades_only: true,
        };
    }
    // Less than two decades visible: label 1-2-5 (or every digit).
    let mut major = mantissa_ticks(&[1.0, 2.0, 5.0]);
    if major.len() < 3 {
        major = mantissa_ticks(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    }
    if major.len() < 2 {
        // Very narrow range: fall back to linear ticks in data space.
        let (ticks, _) = nice_ticks(10f64.powf(lo), 10f64.powf(hi), target);
        major = ticks
            .into_iter()
            .filter(|t| *t > 0.0)
            .map(f64::log10)
            .collect();
    }
    AxisPlan {
        scale: Scale::Log,
        lo,
        hi,
        major,
        minor: mantissa_ticks(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]),
        decimals: None,
        decades_only: false,
    }
}

impl AxisPlan {
    /// The tick label for an axis-space value.
    pub fn label(&self, t: f64) -> String {
        match self.scale {
            Scale::Linear => match self.decimals {
                Some(d) => format!("{t:.d$}"),
                None => sci(t),
            },
            Scale::Log => {
                let v = 10f64.powf(t);
                let k = t.round();
                if self.decades_only || ((t - k).abs() < 1e-6 && !(-2.0..=3.0).contains(&k)) {
                    return format!("10{}", superscript(k as i64));
                }
                let e = v.log10().floor();
                if (-3.0..=4.0).contains(&e) {
                    trim_decimal(v, (-e).max(0.0) as usize + 1)
                } else {
                    let m = v / 10f64.powf(e);
                    format!("{}×10{}", trim_decimal(m, 1), superscript(e as i64))
                }
            }
        }
    }
}

/// Scientific notation with a short mantissa: `1.5e-4`, `2e5`, `0`.
fn sci(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let s = format!("{v:.3e}");
    // Trim trailing zeros of the mantissa: 1.500e-4 -> 1.5e-4.
    match s.split_once('e') {
        Some((m, e)) => {
            let m = m.trim_end_matches('0').trim_end_matches('.');
            format!("{m}e{e}")
        }
        None => s,
    }
}

/// Fixed decimals with trailing zeros removed.
fn trim_decimal(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// An integer written in Unicode superscript digits: `-6` -> `⁻⁶`.
pub(crate) fn superscript(k: i64) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if k < 0 {
        s.push('⁻');
    }
    for c in k.unsigned_abs().to_string().chars() {
        s.push(DIGITS[c as usize - '0' as usize]);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_1_2_5() {
        assert_eq!(nice_step(0.9), 1.0);
        assert_eq!(nice_step(2.4), 2.0);
        assert_eq!(nice_step(4.0), 5.0);
        assert_eq!(nice_step(800.0), 1000.0);
        assert!((nice_step(0.023) - 0.02).abs() < 1e-15);
    }

    #[test]
    fn linear_ticks_cover_range_with_clean_labels() {
        let p = plan(Scale::Linear, Some((0.0, 50.0)), None, 0.0, 6, "t", "x").unwrap();
        assert_eq!(p.major, vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0]);
        assert_eq!(p.label(20.0), "20");
        let p = plan(Scale::Linear, Some((-0.9, 0.9)), None, 0.0, 6, "t", "x").unwrap();
        let labels: Vec<_> = p.major.iter().map(|t| p.label(*t)).collect();
        assert!(labels.contains(&"0.0".to_string()), "{labels:?}");
        assert!(!labels.iter().any(|l| l == "-0.0"), "{labels:?}");
    }

    #[test]
    fn large_values_use_scientific_labels() {
        let p = plan(Scale::Linear, Some((0.0, 4e5)), None, 0.0, 5, "t", "y").unwrap();
        assert_eq!(p.label(2e5), "2e5");
    }

    #[test]
    fn log_axis_labels_are_powers_of_ten() {
        let p = plan(Scale::Log, Some((-7.0, -2.0)), None, 0.0, 8, "t", "y").unwrap();
        let labels: Vec<_> = p.major.iter().map(|t| p.label(*t)).collect();
        assert_eq!(labels, vec!["10⁻⁷", "10⁻⁶", "10⁻⁵", "10⁻⁴", "10⁻³", "10⁻²"]);
        assert_eq!(p.minor.len(), 5 * 8);
    }

    #[test]
    fn many_decades_thin_out_labels() {
        let p = plan(Scale::Log, Some((-12.0, 4.0)), None, 0.0, 6, "t", "y").unwrap();
        assert!(p.major.len() <= 6, "{:?}", p.major);
        assert!(p.major.len() >= 4);
    }

    #[test]
    fn narrow_log_range_gets_mantissa_ticks() {
        let p = plan(
            Scale::Log,
            Some((2f64.log10(), 40f64.log10())),
            None,
            0.0,
            6,
            "t",
            "x",
        )
        .unwrap();
        let labels: Vec<_> = p.major.iter().map(|t| p.label(*t)).collect();
        assert!(labels.contains(&"10".to_string()), "{labels:?}");
        assert!(labels.contains(&"5".to_string()), "{labels:?}");
    }

    #[test]
    fn bad_explicit_ranges_are_rejected() {
        assert!(plan(Scale::Log, None, Some((0.0, 1.0)), 0.0, 5, "c", "x").is_err());
        assert!(plan(Scale::Linear, None, Some((2.0, 1.0)), 0.0, 5, "c", "x").is_err());
        assert!(plan(Scale::Linear, None, Some((f64::NAN, 1.0)), 0.0, 5, "c", "x").is_err());
        assert!(plan(Scale::Linear, None, None, 0.0, 5, "c", "x").is_err());
    }

    #[test]
    fn check_value_rejects_nan_and_nonpositive_on_log() {
        assert!(check_value(Scale::Linear, "x", "s", 0, f64::NAN).is_err());
        assert!(check_value(Scale::Log, "y", "s", 3, 0.0).is_err());
        assert_eq!(check_value(Scale::Log, "y", "s", 3, 100.0).unwrap(), 2.0);
    }

    #[test]
    fn superscripts() {
        assert_eq!(superscript(-6), "⁻⁶");
        assert_eq!(superscript(12), "¹²");
        assert_eq!(superscript(0), "⁰");
    }
}
