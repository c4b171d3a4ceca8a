//! The optimisation's fast path (`Evaluator::evaluate_batch`: designs
//! integrated side by side in lanes) against the scalar reference
//! (`Evaluator::evaluate`, the RK4 of `simulation::integrate`): objectives,
//! strokes and violation to 1e-9 relative, the same penalties and failure
//! texts for infeasible designs, and bitwise the same results on one and
//! two threads.

use haulride::input::design::Design;
use haulride::input::truck::TruckSpec;
use haulride::suspension::{DesignOutcome, Evaluator, TuningScenario};
use haulride_optim::rng::Rng;

fn evaluator() -> (TruckSpec, Evaluator) {
    let truck = TruckSpec::cat775();
    let ev = Evaluator::new(&truck, &TuningScenario::default()).expect("paper scenario");
    (truck, ev)
}

/// Thirteen designs (not a multiple of the four or eight lanes): the
/// reference design R, two corners of the bounds, eight random designs
/// inside the bounds, one without static equilibrium in the loaded case and
/// one the truck validation rejects.
fn designs(truck: &TruckSpec, ev: &Evaluator) -> Vec<[f64; 8]> {
    let r = Design::of_truck(truck);
    let bounds = ev.bounds();
    let mut xs = vec![r];
    xs.push(std::array::from_fn(|i| bounds[i].0));
    xs.push(std::array::from_fn(|i| bounds[i].1));
    let mut rng = Rng::new(2024);
    for _ in 0..8 {
        xs.push(std::array::from_fn(|i| {
            rng.uniform(bounds[i].0, bounds[i].1)
        }));
    }
    // Rear gas far too thin for the payload: no loaded equilibrium.
    let mut thin = r;
    thin[1] = 150.0;
    xs.push(thin);
    // A check-valve ball larger than its orifice: not a valid strut.
    let mut ball = r;
    ball[4] = 20.0;
    xs.push(ball);
    xs
}

fn close(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

fn check(scalar: &DesignOutcome, batch: &DesignOutcome) {
    let x = scalar.x;
    assert_eq!(scalar.x, batch.x);
    assert_eq!(scalar.failure, batch.failure, "failure of {x:?}");
    for i in 0..3 {
        assert!(
            close(scalar.objectives[i], batch.objectives[i]),
            "objective {i} of {x:?}: {} vs {}",
            scalar.objectives[i],
            batch.objectives[i]
        );
    }
    for i in 0..4 {
        assert!(
            close(scalar.strokes_mm[i], batch.strokes_mm[i]),
            "stroke {i} of {x:?}: {} vs {}",
            scalar.strokes_mm[i],
            batch.strokes_mm[i]
        );
    }
    assert!(
        close(scalar.violation, batch.violation),
        "violation of {x:?}: {} vs {}",
        scalar.violation,
        batch.violation
    );
}

fn bits(outcomes: &[DesignOutcome]) -> Vec<u64> {
    outcomes
        .iter()
        .flat_map(|o| {
            o.objectives
                .iter()
                .chain(&o.strokes_mm)
                .chain(std::iter::once(&o.violation))
                .map(|v| v.to_bits())
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn batch_agrees_with_the_scalar_reference_and_ignores_the_thread_count() {
    let (truck, ev) = evaluator();
    let xs = designs(&truck, &ev);
    assert!(!xs.len().is_multiple_of(4) && !xs.len().is_multiple_of(8));
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("thread pool")
    };
    let one = pool(1).install(|| ev.evaluate_batch(&xs));
    let two = pool(2).install(|| ev.evaluate_batch(&xs));
    assert_eq!(one.len(), xs.len());
    assert_eq!(bits(&one), bits(&two), "1 and 2 threads differ");
    for (o1, o2) in one.iter().zip(&two) {
        assert_eq!(o1.failure, o2.failure);
    }
    let scalar: Vec<DesignOutcome> = xs.iter().map(|x| ev.evaluate(x)).collect();
    for (s, b) in scalar.iter().zip(&one) {
        check(s, b);
    }
    // The infeasible designs kept their penalties and reasons.
    let thin = &one[xs.len() - 2];
    assert!(thin.violation >= 1.0, "{thin:?}");
    assert!(thin.failure.as_deref().unwrap().contains("equilibrium"));
    let ball = &one[xs.len() - 1];
    assert_eq!(ball.violation, haulride::suspension::FAILED_RUN_PENALTY);
    // R is feasible in neither path (its rear strut tops out), the others
    // are a mixture: the comparison above covered both kinds.
    assert!(one.iter().any(|o| o.feasible()));
    assert!(one.iter().any(|o| !o.feasible() && o.failure.is_none()));
}

#[test]
fn empty_and_single_batches() {
    let (truck, ev) = evaluator();
    assert!(ev.evaluate_batch(&[]).is_empty());
    let r = Design::of_truck(&truck);
    let one = ev.evaluate_batch(&[r]);
    check(&ev.evaluate(&r), &one[0]);
}

#[test]
fn weighted_cabin_objective_agrees_too() {
    use haulride::suspension::CabinObjective;
    let truck = TruckSpec::cat775();
    let scenario = TuningScenario {
        cabin_objective: CabinObjective::Weighted,
        ..TuningScenario::default()
    };
    let ev = Evaluator::new(&truck, &scenario).expect("weighted scenario");
    let plain = evaluator().1;
    let xs = designs(&truck, &ev);
    let xs = &xs[..5];
    let batch = ev.evaluate_batch(xs);
    for (x, b) in xs.iter().zip(&batch) {
        let s = ev.evaluate(x);
        check(&s, b);
        // The weighting changed objective 1 and nothing else.
        let u = plain.evaluate(x);
        if u.failure.is_none() {
            assert!((u.objectives[0] - b.objectives[0]).abs() > 1e-6 * u.objectives[0]);
            assert_eq!(u.objectives[1..], s.objectives[1..]);
        }
    }
}
