//! PNG output: the SVG of a chart rendered with `resvg` (pure Rust,
//! anti-aliased) using only the fonts embedded in this crate, so it works the
//! same on a machine without any system font.

use super::error::ReportError;
use super::figure::{self, Figure};
use super::line::LineChart;
use super::parallel::ParallelChart;
use super::scatter::ScatterChart;
use super::style::{FONT_BOLD, FONT_FAMILY_NAME, FONT_REGULAR};
use resvg::{tiny_skia, usvg};
use std::sync::{Arc, OnceLock};

/// The font database: the two embedded DejaVu Sans faces, answering for the
/// generic `sans-serif` family and as the default family.
fn fonts() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT_REGULAR.to_vec());
        db.load_font_data(FONT_BOLD.to_vec());
        db.set_sans_serif_family(FONT_FAMILY_NAME);
        Arc::new(db)
    })
    .clone()
}

/// Renders an SVG document to PNG bytes at its own pixel size.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, ReportError> {
    svg_to_png_scaled(svg, 1.0)
}

/// Renders an SVG document to PNG bytes, `scale` times its own pixel size
/// (e.g. 2 for high-density screens or print); `scale` in `[0.1, 8]`.
pub fn svg_to_png_scaled(svg: &str, scale: f32) -> Result<Vec<u8>, ReportError> {
    if !(scale.is_finite() && (0.1..=8.0).contains(&scale)) {
        return Err(ReportError::BadScale { scale });
    }
    let opt = usvg::Options {
        font_family: FONT_FAMILY_NAME.to_string(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| ReportError::Png {
        message: format!("the SVG could not be parsed: {e}"),
    })?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).round().max(1.0) as u32,
        (size.height() * scale).round().max(1.0) as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(w, h).ok_or_else(|| ReportError::Png {
        message: format!("a {w}x{h} px canvas could not be allocated"),
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| ReportError::Png {
        message: format!("PNG encoding failed: {e}"),
    })
}

/// A line chart as PNG bytes.
pub fn line_chart_png(chart: &LineChart) -> Result<Vec<u8>, ReportError> {
    svg_to_png(&figure::line_chart(chart)?)
}

/// A scatter chart as PNG bytes.
pub fn scatter_chart_png(chart: &ScatterChart) -> Result<Vec<u8>, ReportError> {
    svg_to_png(&figure::scatter_chart(chart)?)
}

/// A parallel-coordinates chart as PNG bytes.
pub fn parallel_coordinates_png(chart: &ParallelChart) -> Result<Vec<u8>, ReportError> {
    svg_to_png(&figure::parallel_coordinates(chart)?)
}

/// A figure as PNG bytes.
pub fn figure_png(fig: &Figure) -> Result<Vec<u8>, ReportError> {
    svg_to_png(&fig.to_svg()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_renders_with_embedded_font_only() {
        let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="60" viewBox="0 0 200 60">
            <text x="10" y="40" font-family="sans-serif" font-size="30" fill="#000">Hg 10⁻⁶</text></svg>"##;
        let png = svg_to_png(svg).unwrap();
        let img = tiny_skia::Pixmap::decode_png(&png).unwrap();
        let dark = img.pixels().iter().filter(|p| p.red() < 100).count();
        assert!(dark > 200, "text left only {dark} dark pixels");
    }

    #[test]
    fn bad_scale_and_bad_svg_are_errors() {
        assert!(matches!(
            svg_to_png_scaled("<svg/>", 0.0),
            Err(ReportError::BadScale { .. })
        ));
        assert!(matches!(
            svg_to_png("not svg"),
            Err(ReportError::Png { .. })
        ));
    }
}
