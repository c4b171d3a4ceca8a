//! The two searches of `advise`: the road limit at a speed (in
//! `ln G_d(n0)`) and the speed limit on a road class (in `ln v`), each for
//! every position and shift, through [`find_root`] on the cells of the
//! [`RunCache`].

use super::{
    find_root, AdviseSpec, RoadLimit, RunCache, SpeedLimit, GD0_START_M3, SPEED_START_KMH,
};
use crate::error::Result;
use crate::road::{iri_for_gd0, Iso8608Class};

/// The value of the search variable at `x`: exactly the given value at
/// the start and the range ends (`known`: `(ln value, value)`; searches
/// starting there share its cell), `exp(x)` elsewhere.
fn at(x: f64, known: &[(f64, f64); 3]) -> f64 {
    known
        .iter()
        .find(|k| k.0 == x)
        .map_or_else(|| x.exp(), |k| k.1)
}

/// The start and the range ends of a search, as `(ln value, value)`.
fn known(start: f64, range: [f64; 2]) -> [(f64, f64); 3] {
    [start, range[0], range[1]].map(|v| (v.ln(), v))
}

/// `ln(hours / shift)` at a cell and position.
fn misfit(hours: Option<f64>, shift_h: f64) -> f64 {
    // A position a cell lacks is never searched ([`AdviseSpec::positions`]).
    (hours.unwrap_or(f64::NAN) / shift_h).ln()
}

/// The road limits of design `d`, load `l` at `speed_kmh`: per position
/// and shift (shift fastest).
pub fn road_limits(
    spec: &AdviseSpec,
    cache: &RunCache,
    d: usize,
    l: usize,
    speed_kmh: f64,
) -> Result<Vec<RoadLimit>> {
    let k = known(GD0_START_M3, spec.gd0_range_m3);
    let (x0, lo, hi) = (k[0].0, k[1].0, k[2].0);
    let mut out = vec![];
    for position in spec.positions(d) {
        for &shift_h in &spec.shifts_h {
            let hours = |x: f64| cache.hours(spec, d, l, speed_kmh, at(x, &k));
            let r = find_root(
                |x| Ok(misfit(position.hours(&hours(x)?), shift_h)),
                lo,
                hi,
                x0,
                spec.tolerance,
            )?;
            let g = at(r.x, &k);
            out.push(RoadLimit {
                design: spec.designs[d].name.clone(),
                load: spec.loads[l].to_string(),
                speed_kmh,
                position,
                shift_h,
                status: r.bracket,
                g_d_n0_m3: g,
                iri_m_per_km: iri_for_gd0(g),
                class: Iso8608Class::classify(g)?,
                hours: position.hours(&hours(r.x)?).unwrap_or(f64::NAN),
                evaluations: r.evaluations,
            });
        }
    }
    Ok(out)
}

/// The speed limits of design `d`, load `l` on `class` (its geometric
/// mean): per position and shift (shift fastest).
pub fn speed_limits(
    spec: &AdviseSpec,
    cache: &RunCache,
    d: usize,
    l: usize,
    class: Iso8608Class,
) -> Result<Vec<SpeedLimit>> {
    let g = class.gd0_m3();
    let k = known(SPEED_START_KMH, spec.speed_range_kmh);
    let (x0, lo, hi) = (k[0].0, k[1].0, k[2].0);
    let mut out = vec![];
    for position in spec.positions(d) {
        for &shift_h in &spec.shifts_h {
            let hours = |x: f64| cache.hours(spec, d, l, at(x, &k), g);
            let r = find_root(
                |x| Ok(misfit(position.hours(&hours(x)?), shift_h)),
                lo,
                hi,
                x0,
                spec.tolerance,
            )?;
            out.push(SpeedLimit {
                design: spec.designs[d].name.clone(),
                load: spec.loads[l].to_string(),
                class,
                g_d_n0_m3: g,
                iri_m_per_km: iri_for_gd0(g),
                position,
                shift_h,
                status: r.bracket,
                speed_kmh: at(r.x, &k),
                hours: position.hours(&hours(r.x)?).unwrap_or(f64::NAN),
                evaluations: r.evaluations,
            });
        }
    }
    Ok(out)
}
