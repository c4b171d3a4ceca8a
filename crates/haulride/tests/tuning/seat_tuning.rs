//! The seat tuned with the struts (`optimize --seat`): each design's lane
//! carries its own seat and gives the pan `a_w` and the seat travel that
//! `simulate` reports for that seat; the seat-travel constraint is the
//! penetration into the end stops beyond the allowance; results do not
//! depend on the batch or the thread count; what cannot be honoured is
//! refused.

use haulride::input::design::Design;
use haulride::input::design_file::DesignFile;
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::input::truck::{SeatSetting, SeatSpec, TruckSpec};
use haulride::model::seat::SeatParams;
use haulride::sim::scenario::Prepared;
use haulride::tuning::seated::evaluate_seated_set;
use haulride::tuning::{
    CabinObjective, ControlKind, ControlTuning, Evaluator, RunCase, SeatTuning, SeatedProblem,
    TuningScenario, TuningStudy, FAILED_RUN_PENALTY,
};

fn empty_at_30() -> TuningScenario {
    TuningScenario {
        cases: vec![RunCase {
            load: LoadCase::Empty,
            speed_kmh: 30.0,
            duration_s: 30.0,
        }],
        cabin_objective: CabinObjective::SeatAw,
        ..TuningScenario::default()
    }
}

fn seat(base: &SeatSpec, f_n_hz: f64, zeta: f64) -> SeatSpec {
    SeatSetting { f_n_hz, zeta }.applied_to(base)
}

/// `simulate`'s pan `a_w`, deepest excursion (m) and the seat's free
/// travel for the struts `x` and the seat `s` on the scenario's road.
fn simulate_seat(truck: &TruckSpec, ev: &Evaluator, x: &Design, s: &SeatSpec) -> (f64, f64, f64) {
    let mut t = truck.clone();
    t.strut = x.struts(&truck.strut);
    t.seat = Some(s.clone());
    let p = Prepared::new(&t, LoadCase::Empty).unwrap();
    let profile = DrivingProfile::new(30.0 / 3.6, 30.0, Manoeuvres::STANDARD).unwrap();
    let (stats, series) = p
        .run_recorded(&ev.first().road, &profile, 1e-3, 200.0)
        .unwrap();
    let e = haulride::exposure::FloorAndPan::evaluate(
        &series,
        stats.seat_ride.as_ref(),
        truck.cabin.seat_z_m,
        &haulride::comfort::ExposureSettings::default(),
    )
    .unwrap()
    .unwrap();
    let ride = stats.seat_ride.unwrap();
    let deepest = ride.compression_max_m.max(ride.extension_max_m);
    (e.pan.a_w_mps2, deepest, SeatParams::new(s).free)
}

#[test]
fn each_lane_rides_its_own_seat_as_simulate_does() {
    let truck = TruckSpec::cat775();
    let base = truck.seat.clone().unwrap();
    let ev = Evaluator::single(&truck, &empty_at_30()).unwrap();
    let r = Design::of_truck(&truck);
    let mut softer = r;
    softer[0] = 0.8 * r[0];
    let seats = [
        base.clone(),
        seat(&base, 0.8, 0.1),
        seat(&base, 2.0, 0.6),
        seat(&base, 1.6, 0.45),
    ];
    // Nine designs: two passes of the widest kernel and a padded group,
    // each seat beside others.
    let designs: Vec<(Design, SeatSpec)> = (0..9)
        .map(|i| (if i % 2 == 0 { r } else { softer }, seats[i % 4].clone()))
        .collect();
    let none = 0.0;
    let batch = evaluate_seated_set(&ev, &designs, none, false, false);
    for (d, o) in designs.iter().zip(&batch) {
        // Alone, the same bits: lanes do not see each other.
        let alone = evaluate_seated_set(&ev, std::slice::from_ref(d), none, false, false);
        assert_eq!(format!("{:?}", alone[0]), format!("{o:?}"));
        let (pan, deepest, free) = simulate_seat(&truck, &ev, &d.0, &d.1);
        let got = o.outcome.objectives[0];
        assert!((got / pan - 1.0).abs() < 1e-9, "{got} vs simulate's {pan}");
        let pen = (deepest - free).max(0.0) * 1e3;
        assert!(
            (o.stop_penetration_mm - pen).abs() < 1e-6,
            "{} vs {pen}",
            o.stop_penetration_mm
        );
        // The violation is the strokes' plus the penetration.
        let band = o.outcome.scenarios[0].as_ref().unwrap().band_violation_m;
        assert!(
            (o.outcome.violation - band - pen * 1e-3).abs() < 1e-12,
            "{} vs {band} + {pen} mm",
            o.outcome.violation
        );
    }
    // The truck's own seat gives the fixed-seat objective.
    let fixed = ev.evaluate_one(&r).objectives[0];
    assert!((batch[0].outcome.objectives[0] / fixed - 1.0).abs() < 1e-9);
    // A soft, lightly damped seat runs into its stops on this road and
    // shakes the pan more; a firm, well damped one stays off them.
    assert!(batch[1].stop_penetration_mm > 5.0, "{:?}", batch[1]);
    assert_eq!(batch[2].stop_penetration_mm, 0.0, "{:?}", batch[2]);
    assert!(batch[1].outcome.objectives[0] > 1.5 * batch[2].outcome.objectives[0]);
    // Objectives 2 and 3 and the strokes are the struts' alone.
    assert_eq!(
        batch[0].outcome.objectives[1..],
        batch[2].outcome.objectives[1..]
    );
    assert_eq!(batch[0].outcome.strokes_mm, batch[2].outcome.strokes_mm);
}

#[test]
fn the_allowance_forgives_the_first_millimetres_into_the_stops() {
    let truck = TruckSpec::cat775();
    let base = truck.seat.clone().unwrap();
    let ev = Evaluator::single(&truck, &empty_at_30()).unwrap();
    let r = Design::of_truck(&truck);
    let d = [(r, seat(&base, 1.4, 0.45))];
    let strict = evaluate_seated_set(&ev, &d, 0.0, false, false).remove(0);
    let pen = strict.stop_penetration_mm;
    assert!(pen > 2.0 && pen < base.bumper_mm, "{pen}");
    let band = strict.outcome.scenarios[0]
        .as_ref()
        .unwrap()
        .band_violation_m;
    for allowance in [1.0, pen + 1.0] {
        let o = evaluate_seated_set(&ev, &d, allowance, false, false).remove(0);
        let expect = band + (pen - allowance).max(0.0) * 1e-3;
        assert!((o.outcome.violation - expect).abs() < 1e-12, "{allowance}");
        assert_eq!(o.outcome.objectives, strict.outcome.objectives);
    }
}

#[test]
fn seated_outcomes_do_not_depend_on_the_thread_count() {
    let truck = TruckSpec::cat775();
    let base = truck.seat.clone().unwrap();
    let ev = Evaluator::single(&truck, &empty_at_30()).unwrap();
    let r = Design::of_truck(&truck);
    let designs: Vec<(Design, SeatSpec)> = (0..11)
        .map(|i| {
            let mut x = r;
            x[6] = r[6] * (0.8 + 0.04 * i as f64);
            (x, seat(&base, 0.9 + 0.1 * i as f64, 0.15 + 0.04 * i as f64))
        })
        .collect();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| format!("{:?}", evaluate_seated_set(&ev, &designs, 0.0, true, false)))
    };
    assert_eq!(run(1), run(3));
}

#[test]
fn a_seat_the_truck_checks_refuse_fails_its_design_with_the_reason() {
    let truck = TruckSpec::cat775();
    let base = truck.seat.clone().unwrap();
    let ev = Evaluator::single(&truck, &empty_at_30()).unwrap();
    // A 2 Hz air spring's column is too short for 200 mm of travel.
    let long = SeatSpec {
        travel_mm: 200.0,
        ..seat(&base, 2.0, 0.3)
    };
    let o =
        evaluate_seated_set(&ev, &[(Design::of_truck(&truck), long)], 0.0, false, false).remove(0);
    assert_eq!(o.outcome.violation, FAILED_RUN_PENALTY);
    let why = o.outcome.failure.unwrap();
    assert!(why.contains("seat.travel_mm"), "{why}");
}

#[test]
fn seat_tuning_refuses_what_it_cannot_honour() {
    let truck = TruckSpec::cat775();
    let ev = Evaluator::single(&truck, &empty_at_30()).unwrap();
    // The seat is tuned on the pan's a_w.
    let floor = TuningScenario {
        cabin_objective: CabinObjective::Weighted,
        ..empty_at_30()
    };
    let e = SeatedProblem::new(
        Evaluator::single(&truck, &floor).unwrap(),
        SeatTuning::default(),
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        e.contains("--cabin-objective") && e.contains("seat-aw"),
        "{e}"
    );
    // The allowance lies within the bumper.
    for bad in [-1.0, 10.5, f64::NAN] {
        let e = SeatedProblem::new(
            ev.clone(),
            SeatTuning {
                stop_allowance_mm: Some(bad),
            },
        )
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("--seat-stop-mm") && e.contains("10 mm"), "{e}");
    }
    let p = SeatedProblem::new(ev, SeatTuning::default()).unwrap();
    // By default the seat may compress its bumpers, not bottom through them.
    assert_eq!(
        p.stop_allowance_mm(),
        truck.seat.as_ref().unwrap().bumper_mm
    );
    assert_eq!(haulride_optim::Problem::n_var(&p), 10);
    assert_eq!(SeatedProblem::columns().x[8..], ["seat_fn_hz", "seat_zeta"]);
    // Not with controlled struts or screening.
    let study = || TuningStudy::new(&truck, &empty_at_30()).unwrap();
    let e = study()
        .with_seat(SeatTuning::default())
        .unwrap()
        .with_screening(2.0)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("--screen-step-ms") && e.contains("--seat"),
        "{e}"
    );
    let unweighted = TuningScenario {
        cabin_objective: CabinObjective::Unweighted,
        ..empty_at_30()
    };
    let controlled = TuningStudy::new(&truck, &unweighted)
        .unwrap()
        .with_control(ControlTuning {
            kind: ControlKind::SemiActive,
            max_power_kw: None,
            power_objective: false,
            liftoff_reference: Design::of_truck(&truck),
            liftoff_reference_source: "R".into(),
        })
        .unwrap();
    let e = controlled
        .with_seat(SeatTuning::default())
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("--seat") && e.contains("--control"), "{e}");
    // The checkpoint's context carries the seat tuning.
    let s = study()
        .with_seat(SeatTuning {
            stop_allowance_mm: Some(2.5),
        })
        .unwrap();
    let again = TuningStudy::from_context(&s.context()).unwrap();
    assert_eq!(again.seat().unwrap().stop_allowance_mm(), 2.5);
    assert_eq!(again.study_context(), s.study_context());
}

#[test]
fn a_design_file_sets_the_seat() {
    let dir = std::env::temp_dir().join(format!("haulride-seat-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("d.json");
    let write = |text: &str| std::fs::write(&path, text).unwrap();
    let truck = TruckSpec::cat775();
    write(r#"{"D_dvf_mm": 4.0, "seat": {"f_n_hz": 1.9, "zeta": 0.55}}"#);
    let t = DesignFile::apply_file(&truck, &path).unwrap();
    let s = t.seat.clone().unwrap();
    assert_eq!((s.f_n_hz, s.zeta), (1.9, 0.55));
    assert_eq!(s.travel_mm, truck.seat.as_ref().unwrap().travel_mm);
    assert_eq!(Design::of_truck(&t)[6], 4.0);
    // Both keys, no others.
    write(r#"{"seat": {"f_n_hz": 1.9}}"#);
    let e = DesignFile::read(&path).unwrap_err().to_string();
    assert!(e.contains("d.json") && e.contains("zeta"), "{e}");
    write(r#"{"seat": {"f_n_hz": 1.9, "zeta": 0.5, "mass": 3}}"#);
    let e = DesignFile::read(&path).unwrap_err().to_string();
    assert!(e.contains("mass"), "{e}");
    // The truck file's own limits, named.
    write(r#"{"seat": {"f_n_hz": 9.0, "zeta": 0.5}}"#);
    let e = DesignFile::apply_file(&truck, &path)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("d.json") && e.contains("seat.f_n_hz") && e.contains('9'),
        "{e}"
    );
    // A truck without a seat has nothing to set.
    write(r#"{"seat": {"f_n_hz": 1.2, "zeta": 0.5}}"#);
    let mut bare = truck.clone();
    bare.seat = None;
    let e = DesignFile::apply_file(&bare, &path)
        .unwrap_err()
        .to_string();
    assert!(e.contains("d.json") && e.contains("[seat]"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
