//! Surrogate-assisted NSGA-II: bitwise reproducible (thread count, seed,
//! resumption through JSON), only simulated designs counted and kept, and
//! on ZDT1 a better front than plain NSGA-II for the same number of
//! evaluations.

use std::ops::ControlFlow;

use haulride_optim::problems::by_name;
use haulride_optim::{
    hypervolume, minimize, Algorithm, Nsga2, Nsga2Config, OptimError, PopulationState,
    SurrogateConfig, SurrogateNsga2, SurrogateState, Termination, TestProblem,
};

fn surrogate(pop_size: usize, batch: usize, seed: u64) -> SurrogateNsga2 {
    SurrogateNsga2::new(SurrogateConfig {
        nsga2: Nsga2Config {
            pop_size,
            seed,
            ..Default::default()
        },
        batch: Some(batch),
        ..Default::default()
    })
    .unwrap()
}

fn run(
    problem: &dyn TestProblem,
    algorithm: &SurrogateNsga2,
    gens: usize,
) -> Result<SurrogateState, OptimError> {
    minimize(
        algorithm,
        problem,
        &Termination::generations(gens),
        |_, _| ControlFlow::Continue(()),
    )
}

#[test]
fn same_seed_same_run_on_one_and_two_threads() -> Result<(), Box<dyn std::error::Error>> {
    for name in ["zdt1", "zdt2"] {
        let problem = by_name(name).unwrap();
        let algorithm = surrogate(20, 5, 7);
        let on = |threads: usize| -> Result<String, Box<dyn std::error::Error>> {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()?;
            let state = pool.install(|| run(&*problem, &algorithm, 12))?;
            // 20 initial designs, then 5 simulated per generation; 8 x 20
            // candidates predicted per generation.
            assert_eq!(state.n_evaluations(), 20 + 11 * 5, "{name}");
            assert_eq!(state.n_predicted, 11 * 8 * 20, "{name}");
            assert_eq!(state.samples.len(), 75, "{name}");
            // serde_json with float_roundtrip writes every bit.
            Ok(serde_json::to_string(&state)?)
        };
        let one = on(1)?;
        assert_eq!(one, on(2)?, "{name}: 1 vs 2 threads");
        assert_eq!(one, on(1)?, "{name}: the same seed again");
        let other = run(&*problem, &surrogate(20, 5, 8), 12)?;
        assert_ne!(one, serde_json::to_string(&other)?, "{name}: another seed");
    }
    Ok(())
}

#[test]
fn a_resumed_run_continues_exactly() -> Result<(), Box<dyn std::error::Error>> {
    let problem = by_name("zdt1").unwrap();
    let algorithm = surrogate(16, 4, 3);
    let straight = run(&*problem, &algorithm, 10)?;
    let mut state = run(&*problem, &algorithm, 5)?;
    let text = serde_json::to_string(&state)?;
    state = serde_json::from_str(&text)?;
    while state.generation() < 10 {
        algorithm.step(&*problem, &mut state)?;
    }
    assert_eq!(
        serde_json::to_string(&state)?,
        serde_json::to_string(&straight)?
    );
    Ok(())
}

#[test]
fn every_member_and_sample_was_simulated() -> Result<(), Box<dyn std::error::Error>> {
    let problem = by_name("tnk").unwrap();
    let algorithm = surrogate(20, 6, 2);
    let mut simulated = Vec::new();
    let state = minimize(
        &algorithm,
        &*problem,
        &Termination::generations(8),
        |_, record| {
            simulated.extend(record.offspring.iter().cloned());
            ControlFlow::Continue(())
        },
    )?;
    assert_eq!(simulated.len(), state.n_evaluations());
    for ind in state.population().iter().chain(&state.samples) {
        // Its evaluation is the problem's, not a prediction.
        let again = problem.evaluate_batch(std::slice::from_ref(&ind.x));
        assert_eq!(again[0], ind.evaluation);
        assert!(simulated.contains(ind));
    }
    Ok(())
}

/// ZDT1 with 30 variables, population 40: the surrogate run with 400
/// simulations (40 initial, then 10 per generation for 36 generations)
/// against plain NSGA-II with the same 400 evaluations (10 generations of
/// 40) and with twice as many (20 generations), for three seeds. The
/// hypervolume is against ZDT1's reference point (1.1, 1.1), largest
/// possible about 0.87. Measured: the plain runs reach 0 at 400
/// evaluations (their fronts are still beyond the reference point) and at
/// most 0.05 at 800; the surrogate runs 0.17 to 0.31.
#[test]
fn zdt1_surrogate_beats_plain_nsga2_at_the_same_budget() -> Result<(), Box<dyn std::error::Error>> {
    let problem = by_name("zdt1").unwrap();
    let reference = problem.hv_reference();
    let hv = |front: Vec<Vec<f64>>| hypervolume(&front, &reference).unwrap();
    for seed in 1..=3 {
        let plain = |gens: usize| -> Result<f64, Box<dyn std::error::Error>> {
            let nsga2 = Nsga2::new(Nsga2Config {
                pop_size: 40,
                seed,
                ..Default::default()
            })?;
            let state = minimize(
                &nsga2,
                &*problem,
                &Termination::generations(gens),
                |_, _| ControlFlow::Continue(()),
            )?;
            Ok(hv(state.pareto_front().objectives()))
        };
        let state = run(&*problem, &surrogate(40, 10, seed), 37)?;
        assert_eq!(state.n_evaluations(), 400);
        let with_surrogate = hv(state.pareto_front().objectives());
        let (same, twice) = (plain(10)?, plain(20)?);
        assert!(
            with_surrogate > same + 0.1 && with_surrogate > twice + 0.05,
            "seed {seed}: surrogate {with_surrogate:.4} with 400 simulations, plain {same:.4} \
             with 400 and {twice:.4} with 800"
        );
    }
    Ok(())
}
