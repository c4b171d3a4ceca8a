//! Plane geometry in axis space: clipping to the plot rectangle (plotters
//! does not clip) and min/max decimation of long series.

/// An axis-aligned rectangle in axis space.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rect {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

impl Rect {
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
}

/// The visible part of a segment and whether each end was moved.
type Clipped = ((f64, f64), (f64, f64), bool, bool);

/// Liang–Barsky clipping of the segment `a`-`b`.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: &Rect) -> Option<Clipped> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    Some((at(t0), at(t1), t0 > 0.0, t1 < 1.0))
}

/// Splits a polyline into the runs that lie inside `r`.
pub(crate) fn clip_polyline(pts: &[(f64, f64)], r: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if pts.len() == 1 {
        if r.contains(pts[0]) {
            out.push(vec![pts[0]]);
        }
        return out;
    }
    let mut cur: Vec<(f64, f64)> = Vec::new();
    for w in pts.windows(2) {
        match clip_segment(w[0], w[1], r) {
            Some((a, b, a_moved, b_moved)) => {
                if cur.is_empty() || a_moved {
                    if !cur.is_empty() {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.push(a);
                }
                cur.push(b);
                if b_moved {
                    out.push(std::mem::take(&mut cur));
                }
            }
            None => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Sutherland–Hodgman clipping of a polygon to `r`.
pub(crate) fn clip_polygon(poly: &[(f64, f64)], r: &Rect) -> Vec<(f64, f64)> {
    type Edge = (
        fn(&Rect, (f64, f64)) -> bool,
        fn(&Rect, (f64, f64), (f64, f64)) -> (f64, f64),
    );
    fn cross_x(x: f64, a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let t = (x - a.0) / (b.0 - a.0);
        (x, a.1 + t * (b.1 - a.1))
    }
    fn cross_y(y: f64, a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let t = (y - a.1) / (b.1 - a.1);
        (a.0 + t * (b.0 - a.0), y)
    }
    let edges: [Edge; 4] = [
        (|r, p| p.0 >= r.x0, |r, a, b| cross_x(r.x0, a, b)),
        (|r, p| p.0 <= r.x1, |r, a, b| cross_x(r.x1, a, b)),
        (|r, p| p.1 >= r.y0, |r, a, b| cross_y(r.y0, a, b)),
        (|r, p| p.1 <= r.y1, |r, a, b| cross_y(r.y1, a, b)),
    ];
    let mut cur = poly.to_vec();
    for (inside, cross) in edges {
        if cur.is_empty() {
            break;
        }
        let input = std::mem::take(&mut cur);
        let mut prev = input[input.len() - 1];
        for &p in &input {
            match (inside(r, p), inside(r, prev)) {
                (true, true) => cur.push(p),
                (true, false) => {
                    cur.push(cross(r, prev, p));
                    cur.push(p);
                }
                (false, true) => cur.push(cross(r, prev, p)),
                (false, false) => {}
            }
            prev = p;
        }
    }
    cur
}

/// Reduces a series whose x is non-decreasing to at most about four points
/// per pixel column (first, min, max, last of each column), which keeps
/// every visible extreme while bounding the SVG size. Series with fewer than
/// `4 * columns` points, or with x not sorted, are returned unchanged.
pub(crate) fn decimate(pts: &[(f64, f64)], x0: f64, x1: f64, columns: usize) -> Vec<(f64, f64)> {
    let sorted = pts.windows(2).all(|w| w[0].0 <= w[1].0);
    if columns == 0 || pts.len() <= 4 * columns || !sorted || x1 <= x0 {
        return pts.to_vec();
    }
    let scale = columns as f64 / (x1 - x0);
    let col = |x: f64| ((x - x0) * scale).floor() as i64;
    let mut out = Vec::with_capacity(4 * columns + 8);
    let mut i = 0;
    while i < pts.len() {
        let c = col(pts[i].0);
        let start = i;
        let (mut lo, mut hi) = (i, i);
        while i < pts.len() && col(pts[i].0) == c {
            if pts[i].1 < pts[lo].1 {
                lo = i;
            }
            if pts[i].1 > pts[hi].1 {
                hi = i;
            }
            i += 1;
        }
        let end = i - 1;
        let mut keep = [start, lo, hi, end];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(pts[k]);
                last = k;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: Rect = Rect {
        x0: 0.0,
        x1: 10.0,
        y0: 0.0,
        y1: 10.0,
    };

    #[test]
    fn polyline_leaving_and_reentering_splits_in_two() {
        let runs = clip_polyline(&[(1.0, 5.0), (5.0, 15.0), (9.0, 5.0)], &R);
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0][0], (1.0, 5.0));
        assert!((runs[0][1].1 - 10.0).abs() < 1e-12);
        assert!((runs[1][0].1 - 10.0).abs() < 1e-12);
        assert_eq!(runs[1][1], (9.0, 5.0));
    }

    #[test]
    fn polyline_inside_is_unchanged() {
        let pts = vec![(1.0, 1.0), (2.0, 3.0), (4.0, 2.0)];
        assert_eq!(clip_polyline(&pts, &R), vec![pts]);
    }

    #[test]
    fn polyline_outside_vanishes() {
        assert!(clip_polyline(&[(11.0, 1.0), (12.0, 3.0)], &R).is_empty());
    }

    #[test]
    fn polygon_is_clipped_to_rectangle() {
        let big = [(-5.0, -5.0), (15.0, -5.0), (15.0, 15.0), (-5.0, 15.0)];
        let c = clip_polygon(&big, &R);
        assert_eq!(c.len(), 4);
        for p in c {
            assert!(R.contains(p));
        }
        assert!(clip_polygon(&[(20.0, 20.0), (30.0, 20.0), (30.0, 30.0)], &R).is_empty());
    }

    #[test]
    fn decimation_keeps_extremes_and_bounds_size() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                let x = i as f64 * 1e-3;
                (x, (x * 7.0).sin() + if i == 54_321 { 5.0 } else { 0.0 })
            })
            .collect();
        let d = decimate(&pts, 0.0, 100.0, 700);
        assert!(d.len() <= 4 * 700 + 8, "{}", d.len());
        assert!(d.iter().any(|p| p.1 > 4.5), "spike lost");
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    #[test]
    fn unsorted_series_is_not_decimated() {
        let pts: Vec<(f64, f64)> = (0..10_000)
            .map(|i| (((i * 37) % 101) as f64, 0.0))
            .collect();
        assert_eq!(decimate(&pts, 0.0, 100.0, 10).len(), pts.len());
    }
}
