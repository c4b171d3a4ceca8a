//! Heat maps: panels of coloured cells with their values printed, and one
//! colour bar, as SVG.

use std::fmt::Write as _;

use crate::error::ReportError;
use crate::html::escape;

/// One panel: a grid of values with row and column labels. Row 0 is drawn
/// at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatPanel {
    /// Title above the panel.
    pub title: String,
    /// Labels of the rows (left).
    pub rows: Vec<String>,
    /// Labels of the columns (below).
    pub columns: Vec<String>,
    /// `values[row][column]`; `f64::INFINITY` is drawn as "never" at the
    /// top of the scale. NaN is an error.
    pub values: Vec<Vec<f64>>,
}

/// A figure of heat-map panels sharing one colour scale.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatMap {
    /// Figure title.
    pub title: String,
    /// Axis title of the columns.
    pub x_title: String,
    /// Axis title of the rows.
    pub y_title: String,
    /// Colour-bar title (with the unit).
    pub value_title: String,
    /// Panels, laid out `panels_per_row` to a row.
    pub panels: Vec<HeatPanel>,
    /// Panels per row (at least 1).
    pub panels_per_row: usize,
    /// Scale ends; values outside are clipped to the end colours.
    pub range: (f64, f64),
    /// Logarithmic colour scale (needs `range.0 > 0`).
    pub log: bool,
    /// Decimals of the printed values.
    pub decimals: usize,
}

const CELL_W: f64 = 64.0;
const CELL_H: f64 = 30.0;
const LEFT: f64 = 70.0;
const TOP: f64 = 60.0;
const PANEL_GAP: f64 = 50.0;
const BAR_W: f64 = 18.0;

/// Red (low) to yellow to green (high), `t` in [0, 1].
fn colour(t: f64) -> (u8, u8, u8) {
    let t = t.clamp(0.0, 1.0);
    let (r, g, b) = if t < 0.5 {
        let u = t / 0.5;
        (215.0 + 40.0 * u, 48.0 + 176.0 * u, 39.0 + 100.0 * u)
    } else {
        let u = (t - 0.5) / 0.5;
        (255.0 - 229.0 * u, 224.0 - 72.0 * u, 139.0 - 59.0 * u)
    };
    (r as u8, g as u8, b as u8)
}

impl HeatMap {
    fn position(&self, v: f64) -> f64 {
        let (lo, hi) = self.range;
        if v.is_infinite() && v > 0.0 {
            return 1.0;
        }
        if self.log {
            (v.max(lo * 1e-9).ln() - lo.ln()) / (hi.ln() - lo.ln())
        } else {
            (v - lo) / (hi - lo)
        }
    }

    /// The figure as an SVG document.
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let (lo, hi) = self.range;
        if !(lo.is_finite() && hi.is_finite() && hi > lo && (!self.log || lo > 0.0)) {
            return Err(ReportError::NonFinite {
                what: format!("heat-map range ({lo}, {hi})"),
                index: 0,
                value: if lo.is_finite() { hi } else { lo },
            });
        }
        for p in &self.panels {
            for (i, v) in p.values.iter().flatten().enumerate() {
                if v.is_nan() {
                    return Err(ReportError::NonFinite {
                        what: format!("heat-map panel '{}'", p.title),
                        index: i,
                        value: *v,
                    });
                }
            }
        }
        let per_row = self.panels_per_row.max(1);
        let cols = self
            .panels
            .iter()
            .map(|p| p.columns.len())
            .max()
            .unwrap_or(1);
        let rows = self.panels.iter().map(|p| p.rows.len()).max().unwrap_or(1);
        let panel_w = LEFT + cols as f64 * CELL_W + PANEL_GAP;
        let panel_h = TOP + rows as f64 * CELL_H + 45.0;
        let grid_rows = self.panels.len().div_ceil(per_row).max(1);
        let width = per_row.min(self.panels.len().max(1)) as f64 * panel_w + 110.0;
        let height = grid_rows as f64 * panel_h + 50.0;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif">"#
        );
        let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="24" font-size="16" text-anchor="middle">{}</text>"#,
            width / 2.0,
            escape(&self.title)
        );
        for (k, p) in self.panels.iter().enumerate() {
            let ox = (k % per_row) as f64 * panel_w;
            let oy = 20.0 + (k / per_row) as f64 * panel_h;
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="13" text-anchor="middle">{}</text>"#,
                ox + LEFT + p.columns.len() as f64 * CELL_W / 2.0,
                oy + TOP - 12.0,
                escape(&p.title)
            );
            for (r, label) in p.rows.iter().enumerate() {
                let y = oy + TOP + r as f64 * CELL_H;
                let _ = writeln!(
                    s,
                    r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{}</text>"#,
                    ox + LEFT - 6.0,
                    y + CELL_H / 2.0 + 4.0,
                    escape(label)
                );
                for (c, v) in p.values[r].iter().enumerate() {
                    let x = ox + LEFT + c as f64 * CELL_W;
                    let (cr, cg, cb) = colour(self.position(*v));
                    let text = if v.is_infinite() {
                        "never".to_string()
                    } else if *v > hi {
                        format!(">{hi:.0}")
                    } else {
                        format!("{v:.*}", self.decimals)
                    };
                    let _ = writeln!(
                        s,
                        r#"<rect x="{x:.1}" y="{y:.1}" width="{CELL_W}" height="{CELL_H}" fill="rgb({cr},{cg},{cb})" stroke="white"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
                        x + CELL_W / 2.0,
                        y + CELL_H / 2.0 + 4.0,
                        escape(&text)
                    );
                }
            }
            let base = oy + TOP + p.rows.len() as f64 * CELL_H;
            for (c, label) in p.columns.iter().enumerate() {
                let _ = writeln!(
                    s,
                    r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
                    ox + LEFT + (c as f64 + 0.5) * CELL_W,
                    base + 15.0,
                    escape(label)
                );
            }
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
                ox + LEFT + p.columns.len() as f64 * CELL_W / 2.0,
                base + 32.0,
                escape(&self.x_title)
            );
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle" transform="rotate(-90 {:.1} {:.1})">{}</text>"#,
                ox + 14.0,
                oy + TOP + p.rows.len() as f64 * CELL_H / 2.0,
                ox + 14.0,
                oy + TOP + p.rows.len() as f64 * CELL_H / 2.0,
                escape(&self.y_title)
            );
        }
        // Colour bar.
        let bx = width - 80.0;
        let (by, bh) = (TOP + 20.0, 200.0);
        let steps = 40;
        for i in 0..steps {
            let t = 1.0 - (i as f64 + 0.5) / steps as f64;
            let (cr, cg, cb) = colour(t);
            let _ = writeln!(
                s,
                r#"<rect x="{bx:.1}" y="{:.2}" width="{BAR_W}" height="{:.2}" fill="rgb({cr},{cg},{cb})"/>"#,
                by + i as f64 * bh / steps as f64,
                bh / steps as f64 + 0.3
            );
        }
        for j in 0..=4 {
            let t = j as f64 / 4.0;
            let v = if self.log {
                (lo.ln() + t * (hi.ln() - lo.ln())).exp()
            } else {
                lo + t * (hi - lo)
            };
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="10">{}</text>"#,
                bx + BAR_W + 4.0,
                by + (1.0 - t) * bh + 3.0,
                if v >= 10.0 {
                    format!("{v:.0}")
                } else {
                    format!("{v:.2}")
                }
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
            bx + BAR_W / 2.0,
            by - 10.0,
            escape(&self.value_title)
        );
        s.push_str("</svg>\n");
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(v: f64) -> HeatMap {
        HeatMap {
            title: "t".into(),
            x_title: "speed".into(),
            y_title: "road".into(),
            value_title: "h".into(),
            panels: vec![HeatPanel {
                title: "p".into(),
                rows: vec!["C".into(), "D".into()],
                columns: vec!["10".into()],
                values: vec![vec![v], vec![f64::INFINITY]],
            }],
            panels_per_row: 2,
            range: (0.1, 24.0),
            log: true,
            decimals: 2,
        }
    }

    #[test]
    fn cells_values_and_bar_are_drawn() {
        let svg = map(3.25).to_svg().unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains(">3.25<") && svg.contains(">never<"));
        assert!(svg.matches("<rect").count() > 40);
        assert!(map(f64::NAN).to_svg().is_err());
        assert!(colour(0.0).0 > colour(1.0).0);
    }
}
