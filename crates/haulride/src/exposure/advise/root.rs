//! The safeguarded root search of `advise`: where a falling function of
//! one variable crosses zero inside a range, with few evaluations.
//!
//! `advise` searches in `x = ln G_d(n0)` or `x = ln v` for the zero of
//! `f(x) = ln(T_h(x) / T_shift)`, `T_h` the hours to the caution zone.
//! For a linear truck on an ISO 8608 road (waviness 2) `a_w^2` is
//! proportional to `G_d(n0) v`, so `T_h` to `1 / (G_d v)` and `f` is close to
//! a straight line of slope -1 in either variable: a secant step lands
//! near the root at once. The search
//!
//! 1. evaluates the start `x0`;
//! 2. until the root is bracketed, takes secant steps (the slope of the last
//!    two points, or -1 before there are two or when the points rise),
//!    the slope held to `[-4, -1/4]` and a step to at most `ln 16`, clipped
//!    to the range; a range end that keeps the sign ends the search as
//!    [`Bracket::Below`] or [`Bracket::Above`];
//! 3. inside the bracket, Illinois steps (regula falsi that halves the
//!    kept end's value when the same end is kept twice).
//!
//! It stops at the first evaluated point with `|T_h / T_shift - 1| <= tol`
//! (so the point reported is one that was run, and re-running it gives the
//! same hours), or when the bracket is narrower than `tol / 4` in `x`,
//! reporting the end nearer zero.

use crate::error::Result;

/// Where the zero lies against the search range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Bracket {
    /// Found inside the range (`found`).
    #[serde(rename = "found")]
    Found,
    /// `f` is negative already at the range's low end: the root lies below
    /// (`below_range`).
    #[serde(rename = "below_range")]
    Below,
    /// `f` is positive still at the range's high end: the root lies above
    /// (`above_range`).
    #[serde(rename = "above_range")]
    Above,
}

/// The result of one search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// The point reported: the root, or the range end for [`Bracket::Below`]
    /// and [`Bracket::Above`].
    pub x: f64,
    /// `f(x)`.
    pub f: f64,
    /// Where the root lies.
    pub bracket: Bracket,
    /// Evaluations of `f` this search asked for (runs shared through a
    /// cache are counted by each search that asks).
    pub evaluations: usize,
}

/// A point `(x, f(x))` of a search.
type Point = (f64, f64);

/// Most evaluations of one search before it reports its best point.
pub const MAX_EVALUATIONS: usize = 40;

/// Searches `[lo, hi]` for the zero of the falling `f`, starting at `x0`
/// (clipped into the range), stopping when `|exp(f) - 1| <= tol` (see the
/// module docs).
pub fn find_root(
    mut f: impl FnMut(f64) -> Result<f64>,
    lo: f64,
    hi: f64,
    x0: f64,
    tol: f64,
) -> Result<Root> {
    let done = |fx: f64| (fx.exp() - 1.0).abs() <= tol;
    let mut evaluations = 0;
    let mut eval = |x: f64, n: &mut usize| -> Result<f64> {
        *n += 1;
        f(x)
    };
    let x0 = x0.clamp(lo, hi);
    let f0 = eval(x0, &mut evaluations)?;
    let root = |x, f, bracket, evaluations| Root {
        x,
        f,
        bracket,
        evaluations,
    };
    if done(f0) {
        return Ok(root(x0, f0, Bracket::Found, evaluations));
    }
    // Points with f > 0 (left of the root) and f < 0 (right of it).
    let (mut left, mut right): (Option<Point>, Option<Point>) = if f0 > 0.0 {
        (Some((x0, f0)), None)
    } else {
        (None, Some((x0, f0)))
    };
    let mut last = (x0, f0);
    let mut before: Option<Point> = None;
    // Bracketing.
    while left.is_none() || right.is_none() {
        if evaluations >= MAX_EVALUATIONS {
            return Ok(root(last.0, last.1, Bracket::Found, evaluations));
        }
        let (x, fx) = last;
        if fx > 0.0 && x >= hi {
            return Ok(root(x, fx, Bracket::Above, evaluations));
        }
        if fx < 0.0 && x <= lo {
            return Ok(root(x, fx, Bracket::Below, evaluations));
        }
        let slope = match before {
            Some((xb, fb)) if xb != x && (fx - fb) / (x - xb) < 0.0 => (fx - fb) / (x - xb),
            _ => -1.0,
        }
        .clamp(-4.0, -0.25);
        let step = (-fx / slope).clamp(-16f64.ln(), 16f64.ln());
        let xn = (x + step).clamp(lo, hi);
        let fxn = eval(xn, &mut evaluations)?;
        if done(fxn) {
            return Ok(root(xn, fxn, Bracket::Found, evaluations));
        }
        if fxn > 0.0 {
            left = Some((xn, fxn));
        } else {
            right = Some((xn, fxn));
        }
        before = Some(last);
        last = (xn, fxn);
    }
    // Illinois inside the bracket.
    let (mut a, mut fa) = left.expect("bracketed");
    let (mut b, mut fb) = right.expect("bracketed");
    let mut kept = 0i8; // +1: `a` kept last time, -1: `b`.
    loop {
        if (b - a).abs() <= tol / 4.0 || evaluations >= MAX_EVALUATIONS {
            let (x, fx) = if fa.abs() <= fb.abs() {
                (a, fa)
            } else {
                (b, fb)
            };
            return Ok(root(x, fx, Bracket::Found, evaluations));
        }
        let mut x = (a * fb - b * fa) / (fb - fa);
        if !(x.is_finite() && x > a.min(b) && x < a.max(b)) {
            x = 0.5 * (a + b);
        }
        let fx = eval(x, &mut evaluations)?;
        if done(fx) {
            return Ok(root(x, fx, Bracket::Found, evaluations));
        }
        if fx > 0.0 {
            (a, fa) = (x, fx);
            if kept == -1 {
                fb *= 0.5;
            }
            kept = -1;
        } else {
            (b, fb) = (x, fx);
            if kept == 1 {
                fa *= 0.5;
            }
            kept = 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_log_line_is_found_in_two_steps() {
        // T = 5e-3 / g: ln(T / 8) in x = ln g has slope -1; the root is
        // g = 5e-3 / 8.
        let f = |x: f64| Ok((5e-3 / x.exp() / 8.0).ln());
        let r = find_root(f, (1e-6f64).ln(), (0.25f64).ln(), (1e-3f64).ln(), 0.005).unwrap();
        assert_eq!(r.bracket, Bracket::Found);
        assert!(r.evaluations <= 2, "{r:?}");
        assert!((r.x.exp() / (5e-3 / 8.0) - 1.0).abs() < 0.005, "{r:?}");
    }

    #[test]
    fn a_curved_falling_function_converges_within_tol() {
        // Curved: ln T = 3 - 1.2 x - 0.1 x^2, started far from the root.
        let g = |x: f64| 3.0 - 1.2 * x - 0.1 * x * x;
        let f = |x: f64| Ok(g(x) - (12f64).ln());
        let r = find_root(f, -5.0, 5.0, -4.0, 0.005).unwrap();
        assert_eq!(r.bracket, Bracket::Found);
        assert!((r.f.exp() - 1.0).abs() <= 0.005, "{r:?}");
    }

    #[test]
    fn roots_outside_the_range_are_reported_at_its_ends() {
        let above = find_root(|x| Ok(10.0 - x), 0.0, 3.0, 1.0, 0.005).unwrap();
        assert_eq!((above.bracket, above.x), (Bracket::Above, 3.0));
        assert_eq!(above.f, 7.0);
        let below = find_root(|x| Ok(-10.0 - x), 0.0, 3.0, 1.0, 0.005).unwrap();
        assert_eq!((below.bracket, below.x), (Bracket::Below, 0.0));
        assert!(below.f.is_finite());
    }

    #[test]
    fn a_step_function_ends_on_the_bracket_width() {
        let f = |x: f64| Ok(if x < 0.3 { 1.0 } else { -1.0 });
        let r = find_root(f, -2.0, 2.0, -1.0, 0.005).unwrap();
        assert_eq!(r.bracket, Bracket::Found);
        assert!((r.x - 0.3).abs() < 0.01, "{r:?}");
    }
}
