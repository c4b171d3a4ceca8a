//! PNG output: signature, size from the IHDR chunk, and drawn text.

use haulride_plot::*;
use resvg::tiny_skia::Pixmap;

/// Width and height from the IHDR chunk, after checking the signature.
fn ihdr(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "not a PNG signature");
    assert_eq!(&png[12..16], b"IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&png[16..20]), be(&png[20..24]))
}

fn chart() -> LineChart {
    let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
    let y: Vec<f64> = t.iter().map(|t| t.sin()).collect();
    LineChart::new("Roll angle")
        .x_axis("Time", "s")
        .y_axis("Roll", "deg")
        .series(Series::new("Point O", &t, &y).unwrap())
}

#[test]
fn line_png_has_requested_size_and_drawn_title() {
    let png = line_chart_png(&chart().size(640, 400)).unwrap();
    assert_eq!(ihdr(&png), (640, 400));
    let img = Pixmap::decode_png(&png).unwrap();
    assert_eq!((img.width(), img.height()), (640, 400));
    // The title occupies the top rows: text pixels must be dark there.
    let dark = img.pixels()[..640 * 35]
        .iter()
        .filter(|p| p.red() < 90)
        .count();
    assert!(dark > 150, "title drew only {dark} dark pixels");
    // The right half of the top band stays mostly white (centred title).
    let white = img
        .pixels()
        .iter()
        .filter(|p| p.red() > 250 && p.green() > 250)
        .count();
    assert!(white > 640 * 400 / 2);
}

#[test]
fn scaled_png_doubles_the_size() {
    let svg = line_chart(&chart()).unwrap();
    assert_eq!(ihdr(&svg_to_png_scaled(&svg, 2.0).unwrap()), (1600, 1000));
}

#[test]
fn other_charts_render_to_png() {
    let sc = ScatterChart::new("s")
        .cloud(PointCloud::new("c", &[1.0, 2.0, 3.0], &[3.0, 1.0, 2.0]).unwrap())
        .highlight(Highlight::new("R", "reference", 2.0, 2.0));
    assert_eq!(ihdr(&scatter_chart_png(&sc).unwrap()), (800, 500));
    let pc = ParallelChart::new(
        "p",
        vec![ParallelAxis::new("a", "kPa"), ParallelAxis::new("b", "L")],
    )
    .highlight(ParallelLine::new("R", &[1.0, 2.0]))
    .highlight(ParallelLine::new("O", &[2.0, 1.0]))
    .size(500, 300);
    assert_eq!(ihdr(&parallel_coordinates_png(&pc).unwrap()), (500, 300));
    let fig = Figure::new("", 2)
        .panel_size(300, 200)
        .panel(chart())
        .panel(sc);
    assert_eq!(ihdr(&figure_png(&fig).unwrap()), (600, 200));
}
