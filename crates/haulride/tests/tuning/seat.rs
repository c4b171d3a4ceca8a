//! Objective 1 at the seat pan (`--cabin-objective seat-aw`): the batched
//! evaluation with the truck's suspended seat riding on each lane's cab
//! floor gives the pan's `a_w` that `simulate` reports for the same run,
//! through every lane kernel and on any number of threads; a truck without
//! a seat is refused.

use haulride::comfort::ExposureSettings;
use haulride::exposure::FloorAndPan;
use haulride::input::design::Design;
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::input::truck::TruckSpec;
use haulride::lanes::Kernel;
use haulride::sim::scenario::Prepared;
use haulride::tuning::{CabinObjective, EvalMode, Evaluator, RunCase, TuningScenario};

fn case(load: LoadCase, speed_kmh: f64) -> RunCase {
    RunCase {
        load,
        speed_kmh,
        duration_s: 30.0,
    }
}

/// The pan's `a_w` and number of samples of `x` on the scenario's road,
/// the run recorded and evaluated as `simulate` does.
fn simulate_pan(truck: &TruckSpec, ev: &Evaluator, x: &Design, c: &RunCase) -> (f64, f64, usize) {
    let mut t = truck.clone();
    t.strut = x.struts(&truck.strut);
    let p = Prepared::new(&t, c.load).unwrap();
    let profile =
        DrivingProfile::new(c.speed_kmh / 3.6, c.duration_s, Manoeuvres::STANDARD).unwrap();
    let (stats, series) = p
        .run_recorded(&ev.first().road, &profile, 1e-3, 200.0)
        .unwrap();
    let e = FloorAndPan::evaluate(
        &series,
        stats.seat_ride.as_ref(),
        truck.cabin.seat_z_m,
        &ExposureSettings::default(),
    )
    .unwrap()
    .expect("the preset has a seat");
    let n = series.seat.as_ref().unwrap().pan_accel.len();
    (e.pan.a_w_mps2, e.floor.a_w_mps2, n)
}

#[test]
fn the_seat_pan_objective_is_the_pan_a_w_of_simulate() {
    let truck = TruckSpec::cat775();
    let r = Design::of_truck(&truck);
    let mut softer = r;
    softer[0] = 0.8 * r[0];
    softer[4] = 0.9 * r[4];
    let cases = [case(LoadCase::Empty, 30.0), case(LoadCase::Loaded, 20.0)];
    let mut pooled = vec![];
    for c in &cases {
        let scenario = TuningScenario {
            cases: vec![*c],
            cabin_objective: CabinObjective::SeatAw,
            ..TuningScenario::default()
        };
        let ev = Evaluator::single(&truck, &scenario).unwrap();
        for x in [r, softer] {
            let on_the_fly = ev.evaluate_one(&x).objectives[0];
            let (pan, floor, n) = simulate_pan(&truck, &ev, &x, c);
            assert!(
                (on_the_fly / pan - 1.0).abs() < 1e-9,
                "{}: {on_the_fly} vs simulate's {pan}",
                c.load
            );
            // The seat changes the figure: it is not the floor's a_w.
            assert!((pan / floor - 1.0).abs() > 0.02, "{pan} vs floor {floor}");
            if x == r {
                pooled.push((pan, n));
            }
            // Every kernel: the unfused ones give its bits, the fused ones
            // agree to rounding; a batch of nine designs needs two passes
            // of the widest kernel and a padded group.
            for kernel in [Kernel::Scalar, Kernel::Portable, Kernel::detect()] {
                let mode = EvalMode {
                    kernel,
                    racing: false,
                };
                let batch = ev.evaluate_with(&[x; 9], mode);
                let tol = if kernel.fused() { 1e-9 } else { 0.0 };
                assert!(
                    batch
                        .iter()
                        .all(|o| (o.objectives[0] - on_the_fly).abs() <= tol * on_the_fly),
                    "{kernel:?}"
                );
            }
        }
    }
    // Both runs: a_w^2 averaged over the samples of both records.
    let both = Evaluator::single(
        &truck,
        &TuningScenario {
            cases: cases.to_vec(),
            cabin_objective: CabinObjective::SeatAw,
            ..TuningScenario::default()
        },
    )
    .unwrap()
    .evaluate_one(&r)
    .objectives[0];
    let n: usize = pooled.iter().map(|p| p.1).sum();
    let expect = (pooled.iter().map(|(a, k)| a * a * *k as f64).sum::<f64>() / n as f64).sqrt();
    assert!((both / expect - 1.0).abs() < 1e-9, "{both} vs {expect}");
    assert_eq!(
        "seat-aw".parse::<CabinObjective>(),
        Ok(CabinObjective::SeatAw)
    );
    assert_eq!(
        serde_json::to_string(&CabinObjective::SeatAw).unwrap(),
        "\"seat-aw\""
    );
}

#[test]
fn the_seat_pan_objective_is_the_same_on_one_and_two_threads() {
    let truck = TruckSpec::cat775();
    let scenario = TuningScenario {
        cases: vec![case(LoadCase::Empty, 30.0), case(LoadCase::Loaded, 20.0)],
        cabin_objective: CabinObjective::SeatAw,
        ..TuningScenario::default()
    };
    let ev = Evaluator::single(&truck, &scenario).unwrap();
    let r = Design::of_truck(&truck);
    let xs: Vec<Design> = (0..11)
        .map(|i| {
            let mut x = r;
            x[0] = r[0] * (0.7 + 0.05 * i as f64);
            x[6] = r[6] * (0.8 + 0.04 * i as f64);
            x
        })
        .collect();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| ev.evaluate(&xs))
    };
    let one = format!("{:?}", run(1));
    assert_eq!(one, format!("{:?}", run(2)));
    let objectives: Vec<f64> = run(1).iter().map(|o| o.objectives[0]).collect();
    assert!(objectives.iter().all(|v| v.is_finite() && *v > 0.0));
    // The designs differ at the pan.
    assert!(
        objectives.windows(2).any(|w| w[0] != w[1]),
        "{objectives:?}"
    );
}

#[test]
fn a_truck_without_a_seat_is_refused_for_the_seat_pan_objective() {
    let mut truck = TruckSpec::cat775();
    truck.seat = None;
    let scenario = TuningScenario {
        cabin_objective: CabinObjective::SeatAw,
        ..TuningScenario::default()
    };
    let e = Evaluator::single(&truck, &scenario)
        .unwrap_err()
        .to_string();
    assert!(e.contains("[seat]") && e.contains("seat-aw"), "{e}");
    // The floor's objectives need no seat.
    let floor = TuningScenario {
        cabin_objective: CabinObjective::Weighted,
        ..scenario
    };
    assert!(Evaluator::single(&truck, &floor).is_ok());
}
