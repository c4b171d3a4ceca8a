//! CSV import and export of two-track profiles (docs/model.md Section 7).
//!
//! Format: a header line `distance_m,left_m,right_m`, then one row per sample
//! with the distance along the road (m) and both track heights (m). Blank
//! lines and lines starting with `#` are ignored; fields may be quoted and
//! separated by commas, semicolons or tabs (detected from the header), see
//! [`crate::input::table`].

use std::io::{BufWriter, Write};
use std::path::Path;

use crate::input::table::{decimal_comma_hint, Delimiter, Table};

use super::{fade_in_factor, Result, RoadError, RoadProfile, MAX_DX_M, MAX_GRID_POINTS};

/// The required header line of a profile CSV.
pub const CSV_HEADER: &str = "distance_m,left_m,right_m";

/// Column names, in order.
const COLUMNS: [&str; 3] = ["distance_m", "left_m", "right_m"];

/// How a measured profile is brought onto the simulator's grid.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvImportOptions {
    /// Length (m) over which the first sample's height is faded in from the
    /// flat ground at `S < 0` (see the module docs of [`crate::road`]); 0
    /// keeps the data untouched, with a step at `S = 0` if the first height
    /// is not zero. Default 10 m, as for generated roads.
    pub fade_in_m: f64,
}

impl Default for CsvImportOptions {
    fn default() -> Self {
        CsvImportOptions { fade_in_m: 10.0 }
    }
}

/// Writes `profile` as CSV (header, then `S_i,left_i,right_i` with Rust's
/// shortest round-trip float format, so reading it back is exact).
pub fn write_csv_to<W: Write>(profile: &RoadProfile, out: W) -> std::io::Result<()> {
    let mut w = BufWriter::new(out);
    writeln!(w, "{CSV_HEADER}")?;
    let dx = profile.dx();
    for (j, (l, r)) in profile.left().iter().zip(profile.right()).enumerate() {
        writeln!(w, "{},{},{}", j as f64 * dx, l, r)?;
    }
    w.flush()
}

/// Writes `profile` to the file `path` as CSV, see [`write_csv_to`],
/// atomically (`haulride_io::write_atomic`: a temporary file named after
/// the writer's process, renamed into place, so concurrent writers never
/// collide and a failed write leaves neither a partial file nor a
/// temporary behind).
pub fn write_csv(profile: &RoadProfile, path: impl AsRef<Path>) -> Result<()> {
    let path = path.as_ref();
    let mut bytes = Vec::new();
    write_csv_to(profile, &mut bytes).map_err(|source| RoadError::Io {
        file: path.display().to_string(),
        source,
    })?;
    haulride_io::write_atomic(path, &bytes).map_err(|e| RoadError::Io {
        file: path.display().to_string(),
        source: e.source,
    })
}

/// Largest height (m) of a plausible haul-road profile in metres: a
/// larger one suggests another unit (or a spike).
pub const MAX_PLAUSIBLE_HEIGHT_M: f64 = 1.0;
/// Largest RMS height (m) of a plausible profile in metres; ISO 8608
/// class H realisations over a few hundred metres have an RMS of the order
/// of 0.1 m.
pub const MAX_PLAUSIBLE_RMS_M: f64 = 0.3;

/// Warnings about the unit of a profile read from a file (`source` names
/// it): heights beyond [`MAX_PLAUSIBLE_HEIGHT_M`] or an RMS beyond
/// [`MAX_PLAUSIBLE_RMS_M`] are implausible in metres, and the warning says
/// what the numbers look like: millimetres (or centimetres) when the fitted
/// ISO 8608 level in metres would exceed
/// [`super::source::MAX_ROAD_GD0_M3`], a spike when (first) the largest
/// height is more than 10 times the RMS, else a very rough road or another
/// unit.
/// Empty for a plausible profile. The heights are not changed: the file's
/// numbers are used as metres.
pub fn unit_warnings(profile: &RoadProfile, source: &str) -> Vec<String> {
    let mut max_abs = 0.0f64;
    let mut sum_sq = 0.0;
    let mut n = 0usize;
    for &h in profile.left().iter().chain(profile.right()) {
        max_abs = max_abs.max(h.abs());
        sum_sq += h * h;
        n += 1;
    }
    if n == 0 {
        return vec![];
    }
    let rms = (sum_sq / n as f64).sqrt();
    if max_abs <= MAX_PLAUSIBLE_HEIGHT_M && rms <= MAX_PLAUSIBLE_RMS_M {
        return vec![];
    }
    // The fitted level tells a road in another unit (10^6 times the level
    // for millimetres, 10^4 for centimetres) from a very rough one.
    let level = super::source::analyse(profile).ok().map(|r| r.gd0_m3);
    let suspect = match level {
        _ if max_abs > 10.0 * rms.max(1e-12) => {
            "a few heights are far above the rest: a spike, a wrong row or a value in another unit"
                .to_string()
        }
        Some(g) if g > super::source::MAX_ROAD_GD0_M3 => format!(
            "no road in metres is this rough (fitted G_d(n0) = {} m^3, beyond ISO 8608 class H): \
             the numbers look like millimetres{}; convert the heights to metres",
            fmt_value(g),
            if g < 1e4 { " or centimetres" } else { "" }
        ),
        _ => "if the file is in millimetres or centimetres, convert it to metres; if the heights \
              are real, the road is far beyond what a haul truck drives on"
            .to_string(),
    };
    vec![format!(
        "{source}: heights up to {} with an RMS of {} are implausible in metres for a haul road \
         (|height| above {MAX_PLAUSIBLE_HEIGHT_M} m or RMS above {MAX_PLAUSIBLE_RMS_M} m); {suspect}; \
         the file's numbers are used as metres as given",
        fmt_value(max_abs),
        fmt_value(rms)
    )]
}

/// A value with 4 significant digits, without exponent for ordinary sizes.
fn fmt_value(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:.3e}")
    } else {
        let digits = (3 - v.abs().log10().floor().max(-3.0) as i32).max(0) as usize;
        format!("{v:.digits$}")
    }
}

/// Reads a measured profile from the CSV file `path`, see [`read_csv_str`].
pub fn read_csv(path: impl AsRef<Path>, options: &CsvImportOptions) -> Result<RoadProfile> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|source| RoadError::Io {
        file: path.display().to_string(),
        source,
    })?;
    read_csv_str(&text, &path.display().to_string(), options)
}

/// Parses a measured profile from CSV `text` (`source` names it in errors)
/// and resamples it onto the simulator's grid.
///
/// Rules: the header is `distance_m,left_m,right_m` (or the same names
/// separated by `;` or tabs, possibly quoted); every row has three
/// finite numbers; distances are `>= 0` and strictly increasing; at least 2
/// rows. The grid spacing is `min(0.05 m, input spacing)` (for uniform input
/// the mean spacing, otherwise the median), the grid runs from `S = 0` to the
/// last grid point not beyond the last sample, and heights are linearly
/// interpolated. Before the first sample the road is flat at the first
/// sample's height `q_first`, and `(1 - f(S))*q_first` is subtracted with the
/// fade `f` over `options.fade_in_m`, so the road rises continuously from the
/// flat ground at `S < 0` (a profile starting at zero height is unchanged).
pub fn read_csv_str(text: &str, source: &str, options: &CsvImportOptions) -> Result<RoadProfile> {
    if !(options.fade_in_m.is_finite() && options.fade_in_m >= 0.0) {
        return Err(RoadError::InvalidParameter {
            field: "fade_in_m",
            value: options.fade_in_m,
            allowed: "finite and at least 0 m".into(),
        });
    }
    let csv_err = |line: usize, column: Option<usize>, message: String| RoadError::Csv {
        file: source.to_string(),
        line,
        column,
        message,
    };
    let table = Table::parse(text, source).map_err(|e| RoadError::Csv {
        file: e.file,
        line: e.line,
        column: e.column.map(|c| c.number),
        message: e.message,
    })?;
    let sep = match table.delimiter {
        Delimiter::Tab => "\t",
        Delimiter::Semicolon => ";",
        Delimiter::Comma => ",",
    };
    if table.header.is_empty() {
        return Err(csv_err(
            1,
            None,
            format!("the file is empty: expected the header `{CSV_HEADER}`"),
        ));
    }
    let header_line = table.header_line;
    if !table.header.iter().map(String::as_str).eq(COLUMNS) {
        return Err(csv_err(
            header_line,
            None,
            format!(
                "expected the header `{CSV_HEADER}`, found `{}`",
                table.header.join(sep)
            ),
        ));
    }

    let mut dist: Vec<f64> = Vec::new();
    let mut left: Vec<f64> = Vec::new();
    let mut right: Vec<f64> = Vec::new();
    let mut last_line = header_line;
    for row in &table.rows {
        let line_no = row.line;
        let fields = &row.fields;
        if fields.len() != 3 {
            return Err(csv_err(
                line_no,
                None,
                format!(
                    "expected 3 values ({CSV_HEADER}), found {} in `{}`",
                    fields.len(),
                    fields.join(sep)
                ),
            ));
        }
        let mut row = [0.0; 3];
        for (c, (field, column)) in fields.iter().zip(COLUMNS).enumerate() {
            let v: f64 = field.parse().map_err(|_| {
                csv_err(
                    line_no,
                    Some(c + 1),
                    format!(
                        "`{field}` in column {column} (column {}) is not a number{}",
                        c + 1,
                        decimal_comma_hint(field)
                    ),
                )
            })?;
            if !v.is_finite() {
                return Err(csv_err(
                    line_no,
                    Some(c + 1),
                    format!("{column} = {field} is not finite"),
                ));
            }
            row[c] = v;
        }
        let [d, l, r] = row;
        if d < 0.0 {
            return Err(csv_err(
                line_no,
                Some(1),
                format!("distance_m = {d} is negative: distances must be 0 m or more"),
            ));
        }
        if let Some(&prev) = dist.last() {
            if d <= prev {
                return Err(csv_err(
                    line_no,
                    Some(1),
                    format!(
                        "distance_m = {d} is not greater than the previous distance {prev} \
                         (line {last_line}): distances must increase strictly"
                    ),
                ));
            }
        }
        dist.push(d);
        left.push(l);
        right.push(r);
        last_line = line_no;
    }
    if dist.len() < 2 {
        return Err(csv_err(
            last_line,
            None,
            format!(
                "the profile has {} data row(s): at least 2 are needed",
                dist.len()
            ),
        ));
    }
    resample(&dist, &left, &right, options.fade_in_m)
}

/// Grid spacing for samples at `dist`: the input spacing (mean if uniform to
/// 1e-6, else median), capped at [`MAX_DX_M`] (snapped to it within 1e-9).
fn grid_spacing(dist: &[f64]) -> f64 {
    let mut spacing: Vec<f64> = dist.windows(2).map(|w| w[1] - w[0]).collect();
    let mean = (dist[dist.len() - 1] - dist[0]) / spacing.len() as f64;
    let uniform = spacing.iter().all(|s| (s - mean).abs() <= 1e-6 * mean);
    let input = if uniform {
        mean
    } else {
        let mid = spacing.len() / 2;
        *spacing.select_nth_unstable_by(mid, f64::total_cmp).1
    };
    if input >= MAX_DX_M * (1.0 - 1e-9) {
        MAX_DX_M
    } else {
        input
    }
}

/// Linear resampling onto `S_j = j*dx` from 0, with the start rule of
/// [`read_csv_str`].
fn resample(dist: &[f64], left: &[f64], right: &[f64], fade_in_m: f64) -> Result<RoadProfile> {
    let dx = grid_spacing(dist);
    let last = dist.len() - 1;
    let cells = (dist[last] / dx + 1e-9).floor().max(1.0);
    if cells + 1.0 > MAX_GRID_POINTS as f64 {
        return Err(RoadError::GridTooLarge {
            length_m: dist[last],
            dx_m: dx,
            points: (cells + 1.0) as u64,
            limit: MAX_GRID_POINTS,
        });
    }
    let n_points = cells as usize + 1;
    let (l0, r0) = (left[0], right[0]);
    let mut out_l = Vec::with_capacity(n_points);
    let mut out_r = Vec::with_capacity(n_points);
    let mut i = 0;
    for j in 0..n_points {
        let s = j as f64 * dx;
        let (l, r) = if s <= dist[0] {
            (l0, r0)
        } else if s >= dist[last] {
            (left[last], right[last])
        } else {
            while dist[i + 1] <= s {
                i += 1;
            }
            let t = (s - dist[i]) / (dist[i + 1] - dist[i]);
            (
                left[i] + t * (left[i + 1] - left[i]),
                right[i] + t * (right[i + 1] - right[i]),
            )
        };
        let lift = 1.0 - fade_in_factor(s, fade_in_m);
        out_l.push(l - lift * l0);
        out_r.push(r - lift * r0);
    }
    RoadProfile::new(dx, out_l, out_r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_implausible_in_metres_are_warned_about_with_the_suspected_unit() {
        let spec = crate::road::RoadSpec {
            length_m: 400.0,
            ..crate::road::RoadSpec::new(64e-6, 3.6, 1)
        };
        let road = crate::road::generate(&spec).unwrap();
        assert!(unit_warnings(&road, "r.csv").is_empty());
        let scale = |k: f64| {
            RoadProfile::new(
                road.dx(),
                road.left().iter().map(|h| h * k).collect(),
                road.right().iter().map(|h| h * k).collect(),
            )
            .unwrap()
        };
        let w = unit_warnings(&scale(1000.0), "r.csv");
        assert_eq!(w.len(), 1);
        assert!(
            w[0].starts_with("r.csv: ") && w[0].contains("millimetres"),
            "{w:?}"
        );
        // One spike of 5 m in a plausible road.
        let mut left = road.left().to_vec();
        left[3000] = 5.0;
        let spiky = RoadProfile::new(road.dx(), left, road.right().to_vec()).unwrap();
        let w = unit_warnings(&spiky, "s.csv");
        assert!(w[0].contains("spike"), "{w:?}");
    }

    #[test]
    fn coarse_profile_not_at_zero_is_resampled_and_faded() {
        let text = "distance_m,left_m,right_m\n20,0.1,-0.2\n20.1,0.2,-0.2\n20.3,0.0,0.0\n";
        let opts = CsvImportOptions::default();
        let p = read_csv_str(text, "mem", &opts).unwrap();
        // spacings 0.1, 0.2 -> median 0.2 -> capped at 0.05
        assert_eq!(p.dx(), 0.05);
        assert_eq!(p.n_points(), 407); // 0 .. 20.3 m
        assert_eq!(p.left()[0], 0.0);
        assert_eq!(p.right()[0], 0.0);
        // flat at the first sample's height after the 10 m fade
        assert!((p.sample(5.0).left - 0.05).abs() < 1e-15);
        assert!((p.sample(15.0).left - 0.1).abs() < 1e-15);
        assert!((p.sample(15.0).right + 0.2).abs() < 1e-15);
        assert!((p.sample(20.05).left - 0.15).abs() < 1e-12);
        assert!((p.sample(20.2).left - 0.1).abs() < 1e-12);
        assert!((p.sample(20.2).right + 0.1).abs() < 1e-12);
    }

    #[test]
    fn fine_profile_keeps_its_spacing() {
        let mut text = String::from(CSV_HEADER);
        for j in 0..=100 {
            let s = j as f64 * 0.01;
            text.push_str(&format!("\n{s},{},{}", 2.0 * s, -s));
        }
        let opts = CsvImportOptions { fade_in_m: 0.0 };
        let p = read_csv_str(&text, "mem", &opts).unwrap();
        assert!((p.dx() - 0.01).abs() < 1e-15);
        assert_eq!(p.n_points(), 101);
        let s = p.sample(0.555);
        assert!((s.left - 1.11).abs() < 1e-12 && (s.dleft_ds - 2.0).abs() < 1e-9);
    }
}
