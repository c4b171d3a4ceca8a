//! Line charts: several (x, y) series, optional log axes and shaded bands
//! (e.g. the ISO 8608 road classes A–H behind a displacement PSD, paper
//! Figure 2 / ISO 8608:2016 Table 2, or measured vs predicted gas pressure,
//! Figure 3, and the R-vs-O time histories of Figure 5).

use super::axis::{check_value, Scale};
use super::error::ReportError;
use super::frame::LegendPosition;
use super::style::{self, axis_title};

/// One curve of a line chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// The points in data space, drawn in order.
    pub points: Vec<(f64, f64)>,
    /// Colour override; by default series take the palette in order.
    pub colour: Option<(u8, u8, u8)>,
    /// Draw dashed instead of solid.
    pub dashed: bool,
    /// Stroke width in pixels.
    pub width: u32,
}

impl Series {
    /// A series from matching x and y slices.
    pub fn new(label: &str, x: &[f64], y: &[f64]) -> Result<Self, ReportError> {
        if x.len() != y.len() {
            return Err(ReportError::LengthMismatch {
                series: label.to_string(),
                x_len: x.len(),
                y_len: y.len(),
            });
        }
        Ok(Self::from_points(
            label,
            x.iter().copied().zip(y.iter().copied()).collect(),
        ))
    }

    /// A series from (x, y) pairs.
    pub fn from_points(label: &str, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.to_string(),
            points,
            colour: None,
            dashed: false,
            width: 2,
        }
    }

    /// Sets the colour.
    pub fn colour(mut self, rgb: (u8, u8, u8)) -> Self {
        self.colour = Some(rgb);
        self
    }

    /// Draws the series dashed.
    pub fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }

    /// Sets the stroke width in pixels (at least 1).
    pub fn width(mut self, px: u32) -> Self {
        self.width = px.max(1);
        self
    }
}

/// A shaded region between two boundary curves, with a label.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Text written inside the band (e.g. `"A"` for ISO 8608 class A).
    pub label: String,
    /// Shape of the band.
    pub shape: BandShape,
}

/// The boundaries of a band.
#[derive(Debug, Clone, PartialEq)]
pub enum BandShape {
    /// Between two constant y values across the whole x range.
    Horizontal {
        /// Lower y.
        lower: f64,
        /// Upper y.
        upper: f64,
    },
    /// Between two polylines given as (x, y) points, joined by straight
    /// segments on the chart's axes.
    Between {
        /// Lower boundary, increasing x.
        lower: Vec<(f64, f64)>,
        /// Upper boundary, increasing x.
        upper: Vec<(f64, f64)>,
    },
}

impl Band {
    /// A band between two constant y values.
    pub fn horizontal(label: &str, lower: f64, upper: f64) -> Self {
        Band {
            label: label.to_string(),
            shape: BandShape::Horizontal { lower, upper },
        }
    }

    /// A band between two polylines.
    pub fn between(label: &str, lower: Vec<(f64, f64)>, upper: Vec<(f64, f64)>) -> Self {
        Band {
            label: label.to_string(),
            shape: BandShape::Between { lower, upper },
        }
    }

    /// A band between two power laws `y = y_ref · (x / x_ref)^(−exponent)`
    /// for `x` in `[x_min, x_max]`: the ISO 8608 class bounds
    /// `G_d(n) = G_d(n0) · (n / n0)^(−w)` with `n0 = 0.1 cycle/m`, `w = 2`
    /// (ISO 8608:2016, Eq. (1) and Table 2). Sampled at 33 log-spaced points
    /// so it is exact on log-log axes and close on linear ones.
    #[allow(clippy::too_many_arguments)]
    pub fn power_law(
        label: &str,
        x_min: f64,
        x_max: f64,
        x_ref: f64,
        lower_at_ref: f64,
        upper_at_ref: f64,
        exponent: f64,
    ) -> Self {
        let n = 33;
        let (a, b) = (x_min.ln(), x_max.ln());
        let xs: Vec<f64> = (0..n)
            .map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
            .collect();
        let curve = |y_ref: f64| {
            xs.iter()
                .map(|&x| (x, y_ref * (x / x_ref).powf(-exponent)))
                .collect::<Vec<_>>()
        };
        Band::between(label, curve(lower_at_ref), curve(upper_at_ref))
    }
}

/// A line chart (also one panel of a [`super::Figure`]).
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x axis title with unit, e.g. `"Time [s]"`.
    pub x_label: String,
    /// y axis title with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// Shaded background bands.
    pub bands: Vec<Band>,
    /// Scale of the x axis.
    pub x_scale: Scale,
    /// Scale of the y axis.
    pub y_scale: Scale,
    /// Explicit x range (data space); default: the data's x range.
    pub x_range: Option<(f64, f64)>,
    /// Explicit y range (data space); default: the data's range plus 5 %.
    pub y_range: Option<(f64, f64)>,
    /// Legend placement.
    pub legend: LegendPosition,
    /// Width in pixels when drawn alone.
    pub width: u32,
    /// Height in pixels when drawn alone.
    pub height: u32,
}

impl LineChart {
    /// An empty chart with a title and the default size.
    pub fn new(title: &str) -> Self {
        LineChart {
            title: title.to_string(),
            x_label: String::new(),
            y_label: String::new(),
            series: Vec::new(),
            bands: Vec::new(),
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            legend: LegendPosition::Auto,
            width: style::DEFAULT_WIDTH,
            height: style::DEFAULT_HEIGHT,
        }
    }

    /// Sets the x axis title from a quantity name and unit.
    pub fn x_axis(mut self, name: &str, unit: &str) -> Self {
        self.x_label = axis_title(name, unit);
        self
    }

    /// Sets the y axis title from a quantity name and unit.
    pub fn y_axis(mut self, name: &str, unit: &str) -> Self {
        self.y_label = axis_title(name, unit);
        self
    }

    /// Adds a series.
    pub fn series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Adds a shaded band.
    pub fn band(mut self, b: Band) -> Self {
        self.bands.push(b);
        self
    }

    /// Logarithmic x and y axes.
    pub fn log_log(mut self) -> Self {
        self.x_scale = Scale::Log;
        self.y_scale = Scale::Log;
        self
    }

    /// Sets both axis scales.
    pub fn scales(mut self, x: Scale, y: Scale) -> Self {
        self.x_scale = x;
        self.y_scale = y;
        self
    }

    /// Fixes the x range.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixes the y range.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// Sets the legend placement.
    pub fn legend(mut self, pos: LegendPosition) -> Self {
        self.legend = pos;
        self
    }

    /// Sets the size in pixels when drawn alone.
    pub fn size(mut self, width: u32, height: u32) -> Self {
        self.width = width;
        self.height = height;
        self
    }

    /// The series in axis space, validated.
    pub(crate) fn axis_points(&self) -> Result<Vec<Vec<(f64, f64)>>, ReportError> {
        self.series
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let what = series_name(s, k);
                s.points
                    .iter()
                    .enumerate()
                    .map(|(i, &(x, y))| {
                        Ok((
                            check_value(self.x_scale, "x", &what, i, x)?,
                            check_value(self.y_scale, "y", &what, i, y)?,
                        ))
                    })
                    .collect()
            })
            .collect()
    }

    /// The (min, max) of the data's x in axis space.
    pub(crate) fn x_extent(&self) -> Result<Option<(f64, f64)>, ReportError> {
        let pts = self.axis_points()?;
        Ok(extent(pts.iter().flatten().map(|p| p.0))
            .map(|(a, b)| (self.x_scale.inv(a), self.x_scale.inv(b))))
    }
}

/// A name for a series in error messages.
fn series_name(s: &Series, k: usize) -> String {
    if s.label.is_empty() {
        format!("series number {k}")
    } else {
        format!("series {:?}", s.label)
    }
}

/// Min and max of finite values, if any.
pub(crate) fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((a, b)) => Some((a.min(v), b.max(v))),
    })
}

/// Linear interpolation of a polyline (increasing x) at `x`.
pub(crate) fn interp(curve: &[(f64, f64)], x: f64) -> Option<f64> {
    curve.windows(2).find_map(|w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if x >= x0.min(x1) && x <= x0.max(x1) && x1 != x0 {
            Some(y0 + (y1 - y0) * (x - x0) / (x1 - x0))
        } else {
            None
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_new_rejects_mismatched_lengths() {
        let e = Series::new("p", &[1.0, 2.0], &[1.0]).unwrap_err();
        assert!(e.to_string().contains("2 x values but 1 y values"), "{e}");
    }

    #[test]
    fn power_law_band_follows_exponent() {
        let b = Band::power_law("A", 0.01, 10.0, 0.1, 1e-6, 4e-6, 2.0);
        let BandShape::Between { lower, upper } = b.shape else {
            panic!("power_law makes a Between band");
        };
        assert_eq!(lower.len(), 33);
        // At n = 0.01 (a tenth of n0) the bound is 100 times larger.
        assert!((lower[0].1 / 1e-4 - 1.0).abs() < 1e-9);
        assert!((upper[32].1 / 4e-10 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn interp_on_polyline() {
        let c = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0)];
        assert_eq!(interp(&c, 0.5), Some(1.0));
        assert_eq!(interp(&c, 2.0), Some(2.0));
        assert_eq!(interp(&c, 4.0), None);
    }
}
