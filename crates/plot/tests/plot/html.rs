//! The HTML report builder.

use haulride_plot::*;

fn small_svg() -> String {
    line_chart(
        &LineChart::new("Pitch angle")
            .x_axis("Time", "s")
            .y_axis("Pitch", "deg")
            .series(Series::new("Point O", &[0.0, 1.0, 2.0], &[0.1, -0.2, 0.3]).unwrap()),
    )
    .unwrap()
}

fn report() -> HtmlReport {
    let mut r = HtmlReport::new("Study <one> & two");
    r.meta("Truck", "CAT 775 <loaded>").meta("Seed", "42");
    let s = r.section("Validation & checks");
    s.paragraph("RMS < 2 m/s² & roll > 0.5 deg");
    let mut t = Table::new(&["Suspension", "Measure", "Model"]).caption("RMS gas pressure <empty>");
    t.row(&["Front-Left", "4767 kPa", "4644 kPa"]).unwrap();
    t.row(&["Rear <R>", "2514 kPa", "2658 kPa"]).unwrap();
    s.table(t);
    s.figure(&small_svg(), "Pitch of point O <demo>").unwrap();
    let s = r.section("Optimisation");
    s.subheading("Key points");
    s.list(&["R: reference", "O: optimum & best"]);
    s.code("haulride optimise --pop 400 --gen 30");
    s.figure(&small_svg(), "Second figure").unwrap();
    r
}

#[test]
fn text_is_escaped_everywhere() {
    let h = report().to_html();
    for raw in [
        "<one>", "<loaded>", "RMS < 2", "<empty>", "<R>", "<demo>", "& two", "& best",
    ] {
        assert!(!h.contains(raw), "unescaped {raw:?}");
    }
    for esc in [
        "Study &lt;one&gt; &amp; two",
        "CAT 775 &lt;loaded&gt;",
        "RMS &lt; 2 m/s² &amp; roll &gt; 0.5 deg",
        "Rear &lt;R&gt;",
        "Pitch of point O &lt;demo&gt;",
        "Validation &amp; checks",
    ] {
        assert!(h.contains(esc), "missing {esc:?}");
    }
}

#[test]
fn report_holds_figures_tables_and_structure() {
    let h = report().to_html();
    assert!(h.starts_with("<!DOCTYPE html>"));
    assert!(h.contains("<meta charset=\"utf-8\">"));
    assert_eq!(h.matches("<figure").count(), 2);
    assert_eq!(h.matches("<svg").count(), 2);
    assert!(h.contains(&small_svg()), "figure SVG not embedded verbatim");
    assert!(h.contains("Figure 1.</strong> Pitch of point O"));
    assert!(h.contains("Figure 2.</strong> Second figure"));
    assert!(h.contains("<caption>Table 1. RMS gas pressure &lt;empty&gt;</caption>"));
    assert!(h.contains("<td class=\"num\">4767 kPa</td>"));
    assert!(h.contains("<th scope=\"col\">Suspension</th>"));
    assert!(h.contains("<th scope=\"row\">Seed</th><td>42</td>"));
    assert!(h.contains("<a href=\"#sec-2\">Optimisation</a>"));
    assert!(h.contains("<h3>Key points</h3>"));
    assert!(h.contains("<li>O: optimum &amp; best</li>"));
    assert!(h.contains("<pre>haulride optimise --pop 400 --gen 30</pre>"));
}

#[test]
fn report_is_self_contained() {
    let h = report().to_html();
    assert!(!h.contains("<script"));
    assert!(!h.contains("<link"));
    assert!(!h.contains("src="));
    assert!(!h.contains("url("));
    // The only URL is the SVG namespace name, which is never fetched.
    let urls = h.matches("http").count();
    assert_eq!(
        urls,
        h.matches("xmlns=\"http://www.w3.org/2000/svg\"").count()
    );
}

#[test]
fn ragged_rows_and_non_svg_figures_are_errors() {
    let mut t = Table::new(&["a", "b"]).caption("T");
    let e = t.row(&["only one"]).unwrap_err();
    assert!(
        e.to_string().contains("has 1 cells but the header has 2"),
        "{e}"
    );
    let mut r = HtmlReport::new("x");
    let e = r.section("s").figure("<img src=x>", "bad").unwrap_err();
    assert!(matches!(e, ReportError::NotSvg { .. }));
}
