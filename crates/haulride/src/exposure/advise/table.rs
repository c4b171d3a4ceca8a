//! `advise`'s results as text: the cells of a limit as tables print them
//! (a limit outside the searched range as `< lo` or `> hi`), and the two
//! tables of `haulride advise`, units in every header.

use super::{AdviseReport, Bracket, RoadLimit, SpeedLimit};
use std::fmt::Write;

/// A number with three significant digits (no exponent).
fn sig3(v: f64) -> String {
    let digits = (2 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

impl RoadLimit {
    /// `G_d(n0)` in 1e-6 m^3.
    pub fn gd0_text(&self) -> String {
        let v = sig3(self.g_d_n0_m3 * 1e6);
        match self.status {
            Bracket::Found => v,
            Bracket::Below => format!("< {v}"),
            Bracket::Above => format!("> {v}"),
        }
    }

    /// IRI in m/km.
    pub fn iri_text(&self) -> String {
        let v = sig3(self.iri_m_per_km);
        match self.status {
            Bracket::Found => v,
            Bracket::Below => format!("< {v}"),
            Bracket::Above => format!("> {v}"),
        }
    }

    /// The ISO 8608 class of the limit; `none` when no road of the range
    /// keeps the shift, `any` when every one does.
    pub fn class_text(&self) -> String {
        match self.status {
            Bracket::Found => self.class.letter().to_string(),
            Bracket::Below => "none".into(),
            Bracket::Above => "any".into(),
        }
    }
}

impl SpeedLimit {
    /// The speed limit in km/h.
    pub fn speed_text(&self) -> String {
        let v = sig3(self.speed_kmh);
        match self.status {
            Bracket::Found => v,
            Bracket::Below => format!("< {v}"),
            Bracket::Above => format!("> {v}"),
        }
    }
}

fn shift_label(h: f64) -> String {
    format!("{h} h")
}

/// The road limits: one row per design, load, position and speed; per
/// shift `G_d(n0)` (1e-6 m^3), IRI (m/km) and class.
pub fn road_table(r: &AdviseReport) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "{:<8} {:<8} {:<6} {:>12}",
        "design", "load", "where", "speed [km/h]"
    );
    for &t in &r.shifts_h {
        let l = shift_label(t);
        let _ = write!(
            s,
            " | {:>18} {:>14} {:>8}",
            format!("{l} G_d [1e-6 m^3]"),
            "IRI [m/km]",
            "class"
        );
    }
    s.push('\n');
    let n = r.shifts_h.len().max(1);
    for row in r.road_limits.chunks(n) {
        let f = &row[0];
        let _ = write!(
            s,
            "{:<8} {:<8} {:<6} {:>12}",
            f.design,
            f.load,
            f.position.name(),
            f.speed_kmh
        );
        for l in row {
            let _ = write!(
                s,
                " | {:>18} {:>14} {:>8}",
                l.gd0_text(),
                l.iri_text(),
                l.class_text()
            );
        }
        s.push('\n');
    }
    s
}

/// The speed limits: one row per design, load, position and class; per
/// shift the highest speed (km/h).
pub fn speed_table(r: &AdviseReport) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "{:<8} {:<8} {:<6} {:>6} {:>16}",
        "design", "load", "where", "class", "G_d [1e-6 m^3]"
    );
    for &t in &r.shifts_h {
        let _ = write!(s, " | {:>20}", format!("{} v max [km/h]", shift_label(t)));
    }
    s.push('\n');
    let n = r.shifts_h.len().max(1);
    for row in r.speed_limits.chunks(n) {
        let f = &row[0];
        let _ = write!(
            s,
            "{:<8} {:<8} {:<6} {:>6} {:>16}",
            f.design,
            f.load,
            f.position.name(),
            f.class.letter(),
            sig3(f.g_d_n0_m3 * 1e6)
        );
        for l in row {
            let _ = write!(s, " | {:>20}", l.speed_text());
        }
        s.push('\n');
    }
    s
}
