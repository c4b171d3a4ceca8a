//! NSGA-II as a state machine: checkpoint/resume through JSON, bitwise
//! independence of the thread count, observer protocol, and input checks.

use std::ops::ControlFlow;

use haulride_optim::problems::{by_name, Osy, Zdt, ZdtKind};
use haulride_optim::{
    minimize, Algorithm, Evaluation, GenerationRecord, Nsga2, Nsga2Config, Nsga2State, OptimError,
    PopulationState, Problem, Termination,
};

/// Every float of the population (x, objectives, violation, extras, crowding)
/// as raw bits, plus ranks, for bitwise comparison.
fn bits(state: &Nsga2State) -> Vec<u64> {
    let mut out = Vec::new();
    for ind in &state.population {
        out.extend(ind.x.iter().map(|v| v.to_bits()));
        out.extend(ind.evaluation.objectives.iter().map(|v| v.to_bits()));
        out.push(ind.evaluation.violation.to_bits());
        out.extend(ind.evaluation.extras.iter().map(|v| v.to_bits()));
    }
    out.extend(state.crowding.iter().map(|v| v.to_bits()));
    out.extend(state.rank.iter().map(|&r| r as u64));
    out
}

/// Asserts bitwise equality, reporting only the first difference.
fn assert_same_bits(a: &Nsga2State, b: &Nsga2State, what: &str) {
    let (x, y) = (bits(a), bits(b));
    assert_eq!(x.len(), y.len(), "{what}: different population layout");
    if let Some(i) = (0..x.len()).find(|&i| x[i] != y[i]) {
        panic!(
            "{what}: first difference at word {i}: {} vs {}",
            f64::from_bits(x[i]),
            f64::from_bits(y[i])
        );
    }
}

fn config(pop_size: usize, seed: u64) -> Nsga2Config {
    Nsga2Config {
        pop_size,
        seed,
        ..Default::default()
    }
}

/// NSGA-II for `gens` generations (the initial population counted).
fn run<P, F>(
    problem: &P,
    pop_size: usize,
    gens: usize,
    seed: u64,
    observer: F,
) -> Result<Nsga2State, OptimError>
where
    P: Problem + ?Sized,
    F: FnMut(&Nsga2State, &GenerationRecord) -> ControlFlow<()>,
{
    minimize(
        &Nsga2::new(config(pop_size, seed))?,
        problem,
        &Termination::generations(gens),
        observer,
    )
}

#[test]
fn resume_from_json_continues_bitwise() -> Result<(), Box<dyn std::error::Error>> {
    // OSY has constraints and extras; ZDT1 is unconstrained.
    let problems: [&dyn Problem; 2] = [&Osy, &Zdt::new(ZdtKind::Zdt1)];
    for problem in problems {
        let algorithm = Nsga2::new(config(40, 17))?;
        let mut straight = algorithm.init(problem)?;
        for _ in 0..10 {
            algorithm.step(problem, &mut straight)?;
        }

        let mut first_half = algorithm.init(problem)?;
        for _ in 0..5 {
            algorithm.step(problem, &mut first_half)?;
        }
        let json = serde_json::to_string(&first_half)?;
        assert!(
            json.contains("null"),
            "boundary crowding distances are written as null"
        );
        let mut resumed: Nsga2State = serde_json::from_str(&json)?;
        assert_same_bits(&resumed, &first_half, "JSON round trip");
        for _ in 0..5 {
            algorithm.step(problem, &mut resumed)?;
        }

        assert_eq!(resumed.generation, 11);
        assert_eq!(resumed.n_evaluations, 40 * 11);
        assert_eq!(resumed.rng, straight.rng);
        assert_same_bits(&resumed, &straight, "resumed vs straight");
        assert_eq!(
            serde_json::to_string(&resumed)?,
            serde_json::to_string(&straight)?
        );
    }
    Ok(())
}

#[test]
fn thread_count_does_not_change_the_result() -> Result<(), Box<dyn std::error::Error>> {
    for name in ["zdt1", "tnk", "dtlz2"] {
        let problem = by_name(name).unwrap();
        let run_on = |threads: usize| -> Result<Nsga2State, Box<dyn std::error::Error>> {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()?;
            Ok(pool.install(|| run(&*problem, 60, 31, 5, |_, _| ControlFlow::Continue(())))?)
        };
        let one = run_on(1)?;
        let two = run_on(2)?;
        assert_same_bits(&one, &two, name);
        assert_eq!(one.rng, two.rng);
        let (f1, f2) = (one.pareto_front(), two.pareto_front());
        assert!(!f1.is_empty());
        assert_eq!(f1, f2);
        // A different seed gives a different run (the comparison can fail).
        let other = run(&*problem, 60, 31, 6, |_, _| ControlFlow::Continue(()))?;
        assert_ne!(bits(&one), bits(&other));
    }
    Ok(())
}

#[test]
fn observer_sees_every_evaluation_and_can_stop() -> Result<(), Box<dyn std::error::Error>> {
    let problem = by_name("osy").unwrap();
    let mut generations = Vec::new();
    let mut logged = 0;
    let state = run(&*problem, 7, 7, 3, |state, record| {
        generations.push(record.generation);
        logged += record.offspring.len();
        assert_eq!(record.n_evaluations, 7 * record.generation);
        assert_eq!(record.n_evaluations, state.n_evaluations);
        assert!(record.first_front_size >= 1 && record.first_front_size <= 7);
        assert!((0.0..=1.0).contains(&record.feasible_fraction));
        // Extras (the six constraint values) travel with each evaluation.
        assert!(record
            .offspring
            .iter()
            .all(|i| i.evaluation.extras.len() == 6));
        ControlFlow::Continue(())
    })?;
    assert_eq!(generations, (1..=7).collect::<Vec<_>>());
    assert_eq!(logged, state.n_evaluations);
    assert_eq!(state.population.len(), 7); // odd population size works

    let mut calls = 0;
    let stopped = run(&*problem, 8, 51, 3, |_, record| {
        calls += 1;
        if record.generation == 3 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    })?;
    assert_eq!((calls, stopped.generation), (3, 3));
    // The stopped run continues to the end of a termination criterion.
    let algorithm = Nsga2::new(config(8, 3))?;
    let termination = Termination::generations(4);
    let mut finished = stopped;
    while !termination.is_met(finished.generation(), finished.n_evaluations(), 0.0) {
        algorithm.step(&*problem, &mut finished)?;
    }
    assert_eq!(finished.generation, 4);
    assert_eq!(finished.n_evaluations, 8 * 4);
    Ok(())
}

/// A problem whose bounds or evaluations can be made invalid.
struct Faulty {
    bounds: Vec<(f64, f64)>,
    nan_after: usize,
}

impl Problem for Faulty {
    fn n_var(&self) -> usize {
        self.bounds.len()
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.clone()
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        xs.iter()
            .map(|x| {
                let f = if x[0] > 0.5 && self.nan_after == 0 {
                    f64::NAN
                } else {
                    x[0]
                };
                Evaluation::new(vec![f, 1.0 - x[0]])
            })
            .collect()
    }
}

#[test]
fn bad_configuration_problem_and_state_are_reported() -> Result<(), Box<dyn std::error::Error>> {
    let err = Nsga2::new(config(2, 1)).unwrap_err();
    assert!(matches!(
        err,
        OptimError::InvalidConfig {
            field: "pop_size",
            ..
        }
    ));
    assert!(
        err.to_string()
            .contains("`pop_size` is 2, but it must be at least 4"),
        "{err}"
    );

    let algorithm = Nsga2::new(config(10, 1))?;
    let inverted = Faulty {
        bounds: vec![(0.0, 1.0), (2.0, 1.0)],
        nan_after: 1,
    };
    let err = algorithm.init(&inverted).unwrap_err();
    assert!(err.to_string().contains("variable 1"), "{err}");
    let infinite = Faulty {
        bounds: vec![(0.0, f64::INFINITY)],
        nan_after: 1,
    };
    assert!(algorithm.init(&infinite).is_err());

    let nan = Faulty {
        bounds: vec![(0.0, 1.0)],
        nan_after: 0,
    };
    let err = algorithm.init(&nan).unwrap_err();
    assert!(matches!(err, OptimError::InvalidEvaluation { .. }), "{err}");
    assert!(err.to_string().contains("NaN"), "{err}");

    // A step that fails leaves the state untouched.
    let good = Faulty {
        bounds: vec![(0.0, 1.0)],
        nan_after: 1,
    };
    let mut state = algorithm.init(&good)?;
    let before = state.clone();
    assert!(algorithm.step(&nan, &mut state).is_err());
    assert_eq!(state, before);

    // A state from another configuration or problem is rejected.
    let other = Nsga2::new(config(12, 1))?;
    let err = other.step(&good, &mut state).unwrap_err();
    assert!(matches!(err, OptimError::StateMismatch { .. }), "{err}");
    let wider = Faulty {
        bounds: vec![(0.0, 1.0), (0.0, 1.0)],
        nan_after: 1,
    };
    assert!(matches!(
        algorithm.step(&wider, &mut state),
        Err(OptimError::StateMismatch { .. })
    ));
    Ok(())
}
