//! SVG output of the chart functions, checked as text.

use haulride_plot::*;

/// The text content of every `<text>` element, unescaped and trimmed.
fn texts(svg: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text") {
        rest = &rest[i..];
        let open_end = rest.find('>').expect("unterminated <text> tag");
        let close = rest.find("</text>").expect("<text> without </text>");
        let body = rest[open_end + 1..close].trim();
        out.push(
            body.replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&#39;", "'")
                .replace("&amp;", "&"),
        );
        rest = &rest[close + 7..];
    }
    out
}

fn has(svg: &str, text: &str) -> bool {
    texts(svg).iter().any(|t| t == text)
}

fn count(svg: &str, text: &str) -> usize {
    texts(svg).iter().filter(|t| *t == text).count()
}

/// Every coordinate of every `<polyline>` and `<polygon>`.
fn shape_points(svg: &str) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for chunk in svg.split("points=\"").skip(1) {
        let list = &chunk[..chunk.find('"').unwrap()];
        for pair in list.split_whitespace() {
            let (x, y) = pair.split_once(',').unwrap();
            out.push((x.parse().unwrap(), y.parse().unwrap()));
        }
    }
    out
}

fn pressure_chart() -> LineChart {
    let t: Vec<f64> = (0..500).map(|i| i as f64 * 0.02).collect();
    let meas: Vec<f64> = t.iter().map(|t| 4700.0 + 800.0 * (2.0 * t).sin()).collect();
    let model: Vec<f64> = t
        .iter()
        .map(|t| 4600.0 + 750.0 * (2.0 * t + 0.1).sin())
        .collect();
    LineChart::new("Front-left gas pressure")
        .x_axis("Time", "s")
        .y_axis("Gas pressure", "kPa")
        .series(Series::new("Measured", &t, &meas).unwrap())
        .series(Series::new("Model", &t, &model).unwrap().dashed())
}

#[test]
fn line_chart_has_title_axis_titles_and_legend() {
    let svg = line_chart(&pressure_chart()).unwrap();
    assert!(svg.starts_with("<svg"));
    assert!(svg.contains("width=\"800\" height=\"500\""));
    assert!(has(&svg, "Front-left gas pressure"));
    assert!(has(&svg, "Time [s]"));
    assert!(has(&svg, "Gas pressure [kPa]"));
    assert_eq!(count(&svg, "Measured"), 1);
    assert_eq!(count(&svg, "Model"), 1);
    // Linear ticks with clean labels.
    assert!(has(&svg, "5000"), "{:?}", texts(&svg));
}

#[test]
fn log_log_chart_has_power_of_ten_ticks_and_band_labels() {
    let n: Vec<f64> = (0..100).map(|i| 0.01 * 1.07f64.powi(i)).collect();
    let gd: Vec<f64> = n.iter().map(|n| 2000e-6 * (n / 0.1).powi(-2)).collect();
    let mut chart = LineChart::new("Road PSD")
        .x_axis("Spatial frequency", "cycles/m")
        .y_axis("Displacement PSD", "m³")
        .log_log()
        .series(Series::new("Road", &n, &gd).unwrap())
        .y_range(1e-7, 1.0);
    let bounds = [
        1e-6, 32e-6, 128e-6, 512e-6, 2048e-6, 8192e-6, 32768e-6, 131072e-6, 524288e-6,
    ];
    for (k, c) in ["A", "B", "C", "D", "E", "F", "G", "H"].iter().enumerate() {
        chart = chart.band(Band::power_law(
            c,
            0.01,
            8.0,
            0.1,
            bounds[k],
            bounds[k + 1],
            2.0,
        ));
    }
    let svg = line_chart(&chart).unwrap();
    for tick in ["10⁻⁶", "10⁻⁴", "10⁻²", "10⁰"] {
        assert!(has(&svg, tick), "missing tick {tick}: {:?}", texts(&svg));
    }
    for c in ["A", "B", "C", "D", "E"] {
        assert!(has(&svg, c), "missing band label {c}");
    }
    assert!(has(&svg, "Road"));
}

#[test]
fn curves_are_clipped_to_the_plot() {
    let t: Vec<f64> = (0..200).map(|i| i as f64).collect();
    let y: Vec<f64> = t.iter().map(|t| 1e4 * (t * 0.1).sin()).collect();
    let chart = LineChart::new("Clipped")
        .x_axis("Time", "s")
        .y_axis("Value", "")
        .series(Series::new("", &t, &y).unwrap())
        .band(Band::horizontal("Z", -1e6, 1e6))
        .y_range(-1.0, 1.0)
        .x_range(50.0, 150.0);
    let svg = line_chart(&chart).unwrap();
    for (x, y) in shape_points(&svg) {
        assert!(
            (0.0..=800.0).contains(&x) && (0.0..=500.0).contains(&y),
            "({x}, {y}) outside"
        );
    }
}

#[test]
fn long_series_are_decimated() {
    let t: Vec<f64> = (0..200_000).map(|i| i as f64 * 1e-3).collect();
    let y: Vec<f64> = t
        .iter()
        .map(|t| (13.0 * t).sin() * (0.7 * t).cos())
        .collect();
    let chart = LineChart::new("Long").series(Series::new("a", &t, &y).unwrap());
    let svg = line_chart(&chart).unwrap();
    assert!(svg.len() < 200_000, "SVG is {} bytes", svg.len());
}

#[test]
fn bad_data_gives_errors_that_name_the_input() {
    let e = line_chart(
        &LineChart::new("n").series(Series::new("p", &[0.0, 1.0], &[1.0, f64::NAN]).unwrap()),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("\"p\"") && e.to_string().contains("NaN"),
        "{e}"
    );
    let e = line_chart(
        &LineChart::new("l")
            .log_log()
            .series(Series::new("psd", &[0.0, 1.0], &[1.0, 2.0]).unwrap()),
    )
    .unwrap_err();
    assert!(
        matches!(e, ReportError::NonPositiveOnLogAxis { index: 0, .. }),
        "{e}"
    );
    assert!(matches!(
        line_chart(&LineChart::new("empty")),
        Err(ReportError::NoData { .. })
    ));
    assert!(matches!(
        line_chart(&pressure_chart().size(20, 20)),
        Err(ReportError::BadSize { .. })
    ));
}

#[test]
fn titles_with_markup_are_escaped() {
    let svg = line_chart(&pressure_chart().x_axis("a<b & c>d", "")).unwrap();
    assert!(svg.contains("a&lt;b &amp; c&gt;d"));
    assert!(has(&svg, "a<b & c>d"));
}

#[test]
fn output_is_deterministic() {
    assert_eq!(
        line_chart(&pressure_chart()).unwrap(),
        line_chart(&pressure_chart()).unwrap()
    );
}

fn pareto() -> ScatterChart {
    let x: Vec<f64> = (0..300).map(|i| 1.8 + 0.6 * (i as f64 / 299.0)).collect();
    let y: Vec<f64> = x.iter().map(|x| 0.55 + 0.3 * (2.4 - x) / 0.6).collect();
    ScatterChart::new("Pareto front")
        .x_axis("Cabin acceleration RMS", "m/s²")
        .y_axis("Roll angle RMS", "deg")
        .cloud(PointCloud::new("Pareto set", &x, &y).unwrap())
        .highlight(Highlight::new("R", "reference", 1.97, 0.75))
        .highlight(Highlight::new("E", "equilibrium", 1.82, 0.55).marker(Marker::Star))
        .highlight(Highlight::new("O", "optimum", 1.89, 0.61))
        .highlight(Highlight::new("A", "", 1.82, 0.87))
        .highlight(Highlight::new("B", "", 2.37, 0.55))
        .highlight(Highlight::new("C", "", 2.25, 0.55))
}

#[test]
fn scatter_chart_labels_highlighted_points() {
    let svg = scatter_chart(&pareto()).unwrap();
    assert!(has(&svg, "Pareto front"));
    assert!(has(&svg, "Cabin acceleration RMS [m/s²]"));
    assert!(has(&svg, "Roll angle RMS [deg]"));
    for l in ["R", "E", "O", "A", "B", "C"] {
        assert!(has(&svg, l), "point label {l} missing");
    }
    for l in ["Pareto set", "R: reference", "E: equilibrium", "O: optimum"] {
        assert!(has(&svg, l), "legend entry {l} missing");
    }
}

#[test]
fn scatter_rejects_nan_highlight() {
    let e = scatter_chart(&pareto().highlight(Highlight::new("X", "", f64::INFINITY, 0.0)))
        .unwrap_err();
    assert!(e.to_string().contains("\"X\""), "{e}");
}

fn parallel() -> ParallelChart {
    let axes = vec![
        ParallelAxis::new("P_g0 f", "kPa").range(1000.0, 3000.0),
        ParallelAxis::new("V_g0 f", "L").range(2.5, 6.0),
        ParallelAxis::new("D_dv f", "mm").range(3.0, 9.0),
    ];
    let bg: Vec<Vec<f64>> = (0..50)
        .map(|i| {
            let u = i as f64 / 49.0;
            vec![1000.0 + 2000.0 * u, 6.0 - 3.5 * u, 3.0 + 6.0 * u * u]
        })
        .collect();
    ParallelChart::new("Decision variables", axes)
        .background("Pareto set", bg)
        .highlight(ParallelLine::new("R", &[2600.0, 5.18, 4.5]))
        .highlight(ParallelLine::new("O", &[2739.0, 5.95, 4.2]))
}

#[test]
fn parallel_coordinates_have_axes_units_and_legend() {
    let svg = parallel_coordinates(&parallel()).unwrap();
    assert!(has(&svg, "Decision variables"));
    for t in [
        "P_g0 f",
        "V_g0 f",
        "D_dv f",
        "[kPa]",
        "[L]",
        "[mm]",
        "R",
        "O",
        "Pareto set",
    ] {
        assert!(has(&svg, t), "missing {t}");
    }
    assert!(has(&svg, "3000") && has(&svg, "2.5"), "{:?}", texts(&svg));
}

#[test]
fn parallel_coordinates_reject_wrong_arity() {
    let e =
        parallel_coordinates(&parallel().highlight(ParallelLine::new("bad", &[1.0]))).unwrap_err();
    assert!(
        matches!(
            e,
            ReportError::LineArity {
                got: 1,
                axes: 3,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn figure_grid_holds_all_panels() {
    let mut fig = Figure::new("Gas pressures", 2);
    for name in ["Front-left", "Front-right", "Rear-left", "Rear-right"] {
        let mut c = pressure_chart();
        c.title = name.to_string();
        fig = fig.panel(c);
    }
    let svg = fig.to_svg().unwrap();
    assert!(svg.contains("width=\"1600\""));
    assert!(has(&svg, "Gas pressures"));
    for name in ["Front-left", "Front-right", "Rear-left", "Rear-right"] {
        assert!(has(&svg, name));
    }
    assert_eq!(count(&svg, "Time [s]"), 4);
    assert_eq!(count(&svg, "Measured"), 4);
}

#[test]
fn stacked_figure_shares_x_axis() {
    let t: Vec<f64> = (0..300).map(|i| i as f64 * 0.1).collect();
    let panel = |title: &str, unit: &str, t_end: usize| {
        LineChart::new(title)
            .x_axis("Time", "s")
            .y_axis(title, unit)
            .series(Series::new("Point R", &t[..t_end], &t[..t_end]).unwrap())
            .series(Series::new("Point O", &t[..t_end], &t[..t_end]).unwrap())
    };
    let fig = Figure::new("R vs O", 1)
        .panel_size(800, 260)
        .share_x()
        .panel(panel("Cabin acceleration", "m/s²", 300))
        .panel(panel("Roll", "deg", 150))
        .panel(panel("Pitch", "deg", 100));
    let svg = fig.to_svg().unwrap();
    assert_eq!(
        count(&svg, "Time [s]"),
        1,
        "x title only on the bottom panel"
    );
    // The shared range comes from the longest panel (0..29.9 s), even on
    // the bottom panel whose own data stop at 9.9 s.
    assert_eq!(count(&svg, "25"), 1);
    for t in ["Cabin acceleration [m/s²]", "Roll [deg]", "Pitch [deg]"] {
        assert!(has(&svg, t));
    }
}

#[test]
fn bad_grids_are_rejected() {
    assert!(matches!(
        Figure::new("f", 2).to_svg(),
        Err(ReportError::BadGrid { .. })
    ));
    assert!(matches!(
        Figure::new("f", 0).panel(pressure_chart()).to_svg(),
        Err(ReportError::BadGrid { .. })
    ));
}
