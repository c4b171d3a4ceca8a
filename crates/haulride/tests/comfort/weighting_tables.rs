//! Analog weighting magnitudes against the one-third-octave weighting
//! factors tabulated in ISO 2631-1:1997 (Table 3: Wk, Wd, Wf; Table 4: We),
//! given there as factor x 1000 to about three significant figures.
//!
//! The table values are the standard's; the transcription used here was
//! cross-checked between two independent public copies. Each tabulated
//! value is compared with the analog magnitude at the nominal band centre
//! (the table was computed at the nominal frequencies: at 0.125 Hz the
//! exact centre 0.1259 Hz would be 1.4 % off for Wk), allowing half a unit
//! in the last printed digit plus 0.05 % of the value.

use haulride::comfort::weighting::Weighting;

/// (band number n, tabulated factor x 1000 as printed).
type Table = &'static [(i32, &'static str)];

const WK: Table = &[
    (-10, "31.2"),
    (-9, "48.6"),
    (-8, "79.0"),
    (-7, "121"),
    (-6, "182"),
    (-5, "263"),
    (-4, "352"),
    (-3, "418"),
    (-2, "459"),
    (-1, "477"),
    (0, "482"),
    (1, "484"),
    (2, "494"),
    (3, "531"),
    (4, "631"),
    (5, "804"),
    (6, "967"),
    (7, "1039"),
    (8, "1054"),
    (9, "1036"),
    (10, "988"),
    (11, "902"),
    (12, "768"),
    (13, "636"),
    (14, "513"),
    (15, "405"),
    (16, "314"),
    (17, "246"),
    (18, "186"),
    (19, "132"),
    (20, "88.7"),
    (21, "54.0"),
    (22, "28.5"),
    (23, "15.2"),
    (24, "7.90"),
    (25, "3.98"),
    (26, "1.95"),
];

const WD: Table = &[
    (-10, "62.4"),
    (-9, "97.3"),
    (-8, "158"),
    (-7, "243"),
    (-6, "365"),
    (-5, "530"),
    (-4, "713"),
    (-3, "853"),
    (-2, "944"),
    (-1, "992"),
    (0, "1011"),
    (1, "1008"),
    (2, "968"),
    (3, "890"),
    (4, "776"),
    (5, "642"),
    (6, "512"),
    (7, "409"),
    (8, "323"),
    (9, "253"),
    (10, MISPRINT),
    (11, "161"),
    (12, "125"),
    (13, "100"),
    (14, "80.0"),
    (15, "63.2"),
    (16, "49.4"),
    (17, "38.8"),
    (18, "29.5"),
    (19, "21.1"),
    (20, "14.1"),
    (21, "8.63"),
    (22, "4.55"),
    (23, "2.43"),
    (24, "1.26"),
    (25, "0.64"),
    (26, "0.31"),
];

const WE: Table = &[
    (-10, "62.5"),
    (-9, "97.5"),
    (-8, "159"),
    (-7, "245"),
    (-6, "368"),
    (-5, "536"),
    (-4, "723"),
    (-3, "862"),
    (-2, "939"),
    (-1, "941"),
    (0, "880"),
    (1, "772"),
    (2, "632"),
    (3, "512"),
    (4, "409"),
    (5, "323"),
    (6, "253"),
    (7, "202"),
    (8, "160"),
    (9, "125"),
    (10, "100"),
    (11, "80.1"),
    (12, "62.5"),
    (13, "50.0"),
    (14, "39.9"),
    (15, "31.6"),
    (16, "24.7"),
    (17, "19.4"),
    (18, "14.8"),
    (19, "10.5"),
];

const WF: Table = &[
    (-17, "24.2"),
    (-16, "37.7"),
    (-15, "59.7"),
    (-14, "97.1"),
    (-13, "157"),
    (-12, "267"),
    (-11, "461"),
    (-10, "695"),
    (-9, "895"),
    (-8, "1006"),
    (-7, "992"),
    (-6, "854"),
    (-5, "619"),
    (-4, "384"),
    (-3, "224"),
    (-2, "116"),
    (-1, "53.0"),
    (0, "23.5"),
    (1, "9.98"),
    (2, "3.77"),
    (3, "1.55"),
    (4, "0.64"),
    (5, "0.25"),
    (6, "0.097"),
];

/// Wd at 10 Hz is printed as 212 in both copies of Table 3, but the
/// standard's own analog definition gives 201.7, and so does the geometric
/// mean of its neighbours (253 at 8 Hz, 161 at 12.5 Hz: 201.8), which on
/// this 1/f slope is accurate to 0.1 %. The entry is treated as a misprint
/// and checked against its neighbours in `wd_10_hz_entry_is_a_misprint`.
const MISPRINT: &str = "misprint";

/// Half a unit in the last printed digit of `text`.
fn half_unit(text: &str) -> f64 {
    let decimals = text.split('.').nth(1).map_or(0, str::len) as i32;
    0.5 * 10f64.powi(-decimals)
}

/// Nominal one-third-octave centre of band `n` (`10^(n/10)` Hz rounded to
/// the preferred numbers of ISO 266, as the table prints them).
fn nominal_centre(n: i32) -> f64 {
    const MANTISSA: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];
    let decade = n.div_euclid(10);
    MANTISSA[n.rem_euclid(10) as usize] * 10f64.powi(decade)
}

fn check(weighting: Weighting, table: Table) {
    let mut worst = 0.0_f64;
    for &(n, text) in table {
        if text == MISPRINT {
            continue;
        }
        let f = nominal_centre(n);
        let tabulated: f64 = text.parse().unwrap();
        let computed = 1000.0 * weighting.analog_magnitude(f);
        let allowed = half_unit(text) + 5e-4 * tabulated;
        let dev = (computed - tabulated).abs();
        assert!(
            dev <= allowed,
            "{weighting} band {n} ({f:.4} Hz): computed {computed:.4}, table {text}, \
             allowed +-{allowed:.4}"
        );
        worst = worst.max(dev / allowed);
    }
    println!("{weighting}: worst deviation {:.2} of the allowance", worst);
}

#[test]
fn wk_matches_table_3() {
    check(Weighting::Wk, WK);
}

#[test]
fn wd_matches_table_3() {
    check(Weighting::Wd, WD);
}

#[test]
fn wd_10_hz_entry_is_a_misprint() {
    let computed = 1000.0 * Weighting::Wd.analog_magnitude(10.0);
    let neighbours = (253.0_f64 * 161.0).sqrt();
    assert!((computed / neighbours - 1.0).abs() < 2e-3, "{computed}");
    assert!((computed - 212.0).abs() > 9.0);
}

#[test]
fn wf_matches_table_3() {
    check(Weighting::Wf, WF);
}

#[test]
fn we_matches_table_4() {
    check(Weighting::We, WE);
}
