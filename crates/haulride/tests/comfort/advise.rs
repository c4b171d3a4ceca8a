//! `exposure::advise`: the road and speed limits of a shift against the
//! exposure map's own cells (`run_cell` at the level or speed found, and
//! the class grid around it), monotonic in the shift, limits outside the
//! searched range reported as such, the same for any thread count.

use haulride::exposure::advise::{advise, AdviseReport, AdviseSpec, Bracket, Position};
use haulride::exposure::{run_cell, Cell, CellSpec, RoadLevel, SweepDesign, SweepSpec};
use haulride::input::load::LoadCase;
use haulride::input::truck::TruckSpec;
use haulride::road::Iso8608Class;

/// A small search: the preset R (with its seat), empty, seeds 1-2 of 30 s.
fn spec(speeds: &[f64], classes: &[Iso8608Class]) -> AdviseSpec {
    let mut s = AdviseSpec::new(vec![SweepDesign::new("R", TruckSpec::cat775())]);
    s.loads = vec![LoadCase::Empty];
    s.speeds_kmh = speeds.to_vec();
    s.classes = classes.to_vec();
    s.seeds = vec![1, 2];
    s.duration_s = 30.0;
    s
}

/// The exposure-map cell of `a`'s settings at a level and speed.
fn cell(a: &AdviseSpec, gd0: f64, speed_kmh: f64) -> Cell {
    let mut s = SweepSpec::default_grid(a.designs.clone());
    s.seeds = a.seeds.clone();
    s.duration_s = a.duration_s;
    s.loads = a.loads.clone();
    let c = CellSpec {
        design: 0,
        load: a.loads[0],
        level: RoadLevel::Gd0(gd0),
        speed_kmh,
    };
    run_cell(&s, &c).unwrap()
}

fn hours(c: &Cell, p: Position) -> f64 {
    match p {
        Position::Floor => c.hours_to_hgcz_lower,
        Position::Seat => c.seat_pan.as_ref().unwrap().hours_to_hgcz_lower,
    }
}

#[test]
fn road_limits_are_exposure_map_cells_at_the_shift() {
    let a = spec(&[20.0], &[]);
    let r = advise(&a, "preset", &|| {}).unwrap();
    // Floor and seat, 8 h and 12 h.
    assert_eq!(r.road_limits.len(), 4);
    let grid: Vec<(f64, Cell)> = [
        Iso8608Class::A,
        Iso8608Class::B,
        Iso8608Class::C,
        Iso8608Class::D,
        Iso8608Class::E,
    ]
    .iter()
    .map(|c| (c.gd0_m3(), cell(&a, c.gd0_m3(), 20.0)))
    .collect();
    for l in &r.road_limits {
        assert_eq!(l.status, Bracket::Found, "{l:?}");
        // Re-run as a sweep cell at exactly that level: the same hours,
        // within the tolerance of the shift.
        let c = cell(&a, l.g_d_n0_m3, 20.0);
        let h = hours(&c, l.position);
        assert_eq!(h, l.hours, "{l:?}");
        assert!((h / l.shift_h - 1.0).abs() <= a.tolerance, "{l:?}: {h} h");
        assert!((l.iri_m_per_km - 539.0 * l.g_d_n0_m3.sqrt()).abs() < 1e-9);
        assert_eq!(l.class, Iso8608Class::classify(l.g_d_n0_m3).unwrap());
        // Between the two class levels whose hours bracket the shift.
        let i = grid
            .iter()
            .position(|(_, c)| hours(c, l.position) < l.shift_h)
            .unwrap_or_else(|| panic!("{l:?}: every class keeps the shift"));
        assert!(i > 0, "{l:?}: no class keeps the shift");
        assert!(hours(&grid[i - 1].1, l.position) >= l.shift_h);
        assert!(
            grid[i - 1].0 < l.g_d_n0_m3 && l.g_d_n0_m3 < grid[i].0,
            "{l:?} between {} and {}",
            grid[i - 1].0,
            grid[i].0
        );
    }
    // A longer shift needs a smoother road.
    for p in [Position::Floor, Position::Seat] {
        let at = |t: f64| {
            r.road_limits
                .iter()
                .find(|l| l.position == p && l.shift_h == t)
                .unwrap()
                .g_d_n0_m3
        };
        assert!(at(12.0) < at(8.0), "{p:?}: {} vs {}", at(12.0), at(8.0));
    }
    assert_eq!(r.runs, r.cells * a.seeds.len());
}

#[test]
fn limits_outside_the_range_are_reported_at_its_ends() {
    // A speed search on a very smooth and a very rough class.
    let mut a = spec(&[], &[Iso8608Class::A, Iso8608Class::E]);
    a.shifts_h = vec![8.0];
    let r = advise(&a, "preset", &|| {}).unwrap();
    let [lo, hi] = a.speed_range_kmh;
    for l in &r.speed_limits {
        assert!(l.hours.is_finite() && l.hours > 0.0, "{l:?}");
        let h = hours(&cell(&a, l.g_d_n0_m3, l.speed_kmh), l.position);
        assert_eq!(h, l.hours);
        match l.class {
            Iso8608Class::A => {
                assert_eq!((l.status, l.speed_kmh), (Bracket::Above, hi), "{l:?}");
                assert!(l.hours >= l.shift_h);
                assert_eq!(l.speed_text(), "> 60.0");
            }
            _ => {
                assert_eq!((l.status, l.speed_kmh), (Bracket::Below, lo), "{l:?}");
                assert!(l.hours < l.shift_h);
                assert_eq!(l.speed_text(), "< 5.00");
            }
        }
    }
    // A road search whose range holds no limit: too rough a range, too
    // smooth a range.
    for (range, status) in [
        ([2048e-6, 4096e-6], Bracket::Below),
        ([4e-6, 16e-6], Bracket::Above),
    ] {
        let mut a = spec(&[20.0], &[]);
        a.shifts_h = vec![8.0];
        a.gd0_range_m3 = range;
        let r = advise(&a, "preset", &|| {}).unwrap();
        for l in &r.road_limits {
            assert_eq!(l.status, status, "{l:?}");
            let end = if status == Bracket::Below {
                range[0]
            } else {
                range[1]
            };
            assert_eq!(l.g_d_n0_m3, end);
            assert!(l.hours.is_finite());
            assert_eq!(l.hours >= 8.0, status == Bracket::Above, "{l:?}");
        }
    }
}

#[test]
fn a_speed_limit_is_a_cell_at_the_shift_and_any_thread_count_agrees() {
    let mut a = spec(&[30.0], &[Iso8608Class::C]);
    a.seeds = vec![1];
    a.shifts_h = vec![8.0];
    let run = |threads: usize| -> AdviseReport {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| advise(&a, "preset", &|| {}).unwrap())
    };
    let one = run(1);
    assert_eq!(one, run(3));
    for l in &one.speed_limits {
        assert_eq!(l.status, Bracket::Found, "{l:?}");
        let h = hours(&cell(&a, l.g_d_n0_m3, l.speed_kmh), l.position);
        assert!((h / 8.0 - 1.0).abs() <= a.tolerance, "{l:?}: {h}");
        // Slower than the limit keeps the shift, faster does not.
        assert!(hours(&cell(&a, l.g_d_n0_m3, 0.8 * l.speed_kmh), l.position) > 8.0);
        assert!(hours(&cell(&a, l.g_d_n0_m3, 1.25 * l.speed_kmh), l.position) < 8.0);
    }
}
