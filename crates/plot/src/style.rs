//! Shared look: embedded fonts, colour palette, font sizes and markers.
//!
//! Colours follow the Okabe–Ito palette (Okabe & Ito, "Color Universal
//! Design", 2008), which stays distinguishable for the common forms of colour
//! blindness; highlighted points also differ by marker shape so that the
//! figures survive greyscale printing.

use plotters::style::{FontStyle, RGBColor};
use std::sync::Once;

/// DejaVu Sans (subset), regular. License: Bitstream Vera / public domain,
/// see `fonts/LICENSE-DejaVu.txt`.
pub(crate) const FONT_REGULAR: &[u8] = include_bytes!("fonts/DejaVuSans-subset.ttf");
/// DejaVu Sans (subset), bold.
pub(crate) const FONT_BOLD: &[u8] = include_bytes!("fonts/DejaVuSans-Bold-subset.ttf");
/// Family name of the embedded font (as written in its `name` table).
pub(crate) const FONT_FAMILY_NAME: &str = "DejaVu Sans";
/// Family the charts ask for; SVG viewers map it to their own sans-serif face.
pub(crate) const FAMILY: &str = "sans-serif";

/// Default width of one chart or figure panel in pixels.
pub const DEFAULT_WIDTH: u32 = 800;
/// Default height of one chart or figure panel in pixels.
pub const DEFAULT_HEIGHT: u32 = 500;

/// Font sizes in plotters units (plotters writes `size / 1.24` px into the SVG).
pub(crate) const TITLE_SIZE: f64 = 24.0;
pub(crate) const FIGURE_TITLE_SIZE: f64 = 28.0;
pub(crate) const AXIS_DESC_SIZE: f64 = 19.0;
pub(crate) const TICK_SIZE: f64 = 17.0;
pub(crate) const LEGEND_SIZE: f64 = 17.0;
pub(crate) const ANNOTATION_SIZE: f64 = 18.0;

/// Text colour for titles, labels and ticks.
pub(crate) const TEXT: RGBColor = RGBColor(33, 33, 33);
/// Axis line colour.
pub(crate) const AXIS: RGBColor = RGBColor(90, 90, 90);
/// Major grid line colour.
pub(crate) const GRID_MAJOR: RGBColor = RGBColor(222, 222, 222);
/// Minor grid line colour.
pub(crate) const GRID_MINOR: RGBColor = RGBColor(240, 240, 240);
/// Colour of faint background data (point clouds' default, context lines).
pub(crate) const FAINT: RGBColor = RGBColor(140, 140, 140);

/// Okabe–Ito colours in the order series get them: blue, vermillion, bluish
/// green, reddish purple, orange, sky blue, black, yellow.
pub const PALETTE: [(u8, u8, u8); 8] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (204, 121, 167),
    (230, 159, 0),
    (86, 180, 233),
    (0, 0, 0),
    (240, 228, 66),
];

/// The palette colour for series number `i` (wrapping around).
pub(crate) fn palette(i: usize) -> RGBColor {
    let (r, g, b) = PALETTE[i % PALETTE.len()];
    RGBColor(r, g, b)
}

/// Colour of a series: its own if set, else the palette entry for its index.
pub(crate) fn pick(colour: Option<(u8, u8, u8)>, i: usize) -> RGBColor {
    colour.map_or_else(|| palette(i), |(r, g, b)| RGBColor(r, g, b))
}

/// Marker shapes for highlighted points (distinct in greyscale too).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// Filled circle.
    Circle,
    /// Filled square.
    Square,
    /// Filled upward triangle.
    TriangleUp,
    /// Filled downward triangle.
    TriangleDown,
    /// Filled diamond.
    Diamond,
    /// Filled five-pointed star (e.g. the ideal/equilibrium point, marked
    /// with an asterisk in the paper's Figure 4).
    Star,
    /// Plus-shaped cross.
    Plus,
}

impl Marker {
    /// Markers in the order highlighted points get them by default.
    pub const CYCLE: [Marker; 7] = [
        Marker::Square,
        Marker::Star,
        Marker::Circle,
        Marker::TriangleUp,
        Marker::Diamond,
        Marker::TriangleDown,
        Marker::Plus,
    ];

    /// Outline of the marker as a polygon in pixel offsets around its centre,
    /// for a marker of nominal radius `r` pixels.
    pub(crate) fn outline(self, r: f64) -> Vec<(i32, i32)> {
        let pts: Vec<(f64, f64)> = match self {
            Marker::Circle => (0..20)
                .map(|k| {
                    let a = k as f64 * std::f64::consts::TAU / 20.0;
                    (r * a.cos(), r * a.sin())
                })
                .collect(),
            Marker::Square => {
                let s = r * 0.85;
                vec![(-s, -s), (s, -s), (s, s), (-s, s)]
            }
            Marker::TriangleUp => vec![(0.0, -1.2 * r), (1.1 * r, 0.8 * r), (-1.1 * r, 0.8 * r)],
            Marker::TriangleDown => vec![(0.0, 1.2 * r), (1.1 * r, -0.8 * r), (-1.1 * r, -0.8 * r)],
            Marker::Diamond => vec![(0.0, -1.25 * r), (r, 0.0), (0.0, 1.25 * r), (-r, 0.0)],
            Marker::Star => (0..10)
                .map(|k| {
                    let a = -std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::PI / 5.0;
                    let rr = if k % 2 == 0 { 1.35 * r } else { 0.55 * r };
                    (rr * a.cos(), rr * a.sin())
                })
                .collect(),
            Marker::Plus => {
                let (a, b) = (r * 1.1, r * 0.35);
                vec![
                    (-b, -a),
                    (b, -a),
                    (b, -b),
                    (a, -b),
                    (a, b),
                    (b, b),
                    (b, a),
                    (-b, a),
                    (-b, b),
                    (-a, b),
                    (-a, -b),
                    (-b, -b),
                ]
            }
        };
        pts.into_iter()
            .map(|(x, y)| (x.round() as i32, y.round() as i32))
            .collect()
    }
}

/// Registers the embedded fonts with plotters once per process. Plotters uses
/// them only to measure text (for layout); SVG output then names the generic
/// `sans-serif` family, so viewing an SVG needs no particular font.
pub(crate) fn ensure_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // Both byte strings are valid TrueType files compiled into the
        // binary; a failure here would be caught by every chart test.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT_REGULAR);
        let _ = plotters::style::register_font(FAMILY, FontStyle::Bold, FONT_BOLD);
    });
}

/// Formats an axis title from a quantity name and its unit: `"Time [s]"`,
/// or just the name when the unit is empty.
pub fn axis_title(name: &str, unit: &str) -> String {
    if unit.trim().is_empty() {
        name.to_string()
    } else {
        format!("{name} [{unit}]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_title_adds_unit_in_brackets() {
        assert_eq!(axis_title("Time", "s"), "Time [s]");
        assert_eq!(axis_title("Normalised value", ""), "Normalised value");
    }

    #[test]
    fn embedded_fonts_are_truetype() {
        for f in [FONT_REGULAR, FONT_BOLD] {
            assert_eq!(&f[..4], &[0, 1, 0, 0]);
            assert!(f.len() > 10_000 && f.len() < 100_000);
        }
    }

    #[test]
    fn markers_have_distinct_outlines() {
        let outlines: Vec<_> = Marker::CYCLE.iter().map(|m| m.outline(6.0)).collect();
        for i in 0..outlines.len() {
            assert!(outlines[i].len() >= 3);
            for j in 0..i {
                assert_ne!(outlines[i], outlines[j]);
            }
        }
    }
}
