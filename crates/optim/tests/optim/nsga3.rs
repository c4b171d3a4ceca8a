//! NSGA-III: Das-Dennis reference directions, niching on a hand-made case,
//! DTLZ2 convergence against NSGA-II at the same budget, JSON resume and
//! thread-count independence.
//!
//! DTLZ2 thresholds from 11 seeds at population 100, 150 generations
//! (`igd_table --problems dtlz2 --gens 150`, release build, x86-64 Linux):
//! NSGA-III's IGD 0.05259-0.05338 (91 directions), NSGA-II's 0.06496-0.07447.
//! The test runs seeds 1-5 and asserts every NSGA-III run below 0.056
//! (5 % above the worst observed) and every NSGA-II run above 0.062, so
//! NSGA-III's better spread in three objectives must show.

use std::ops::ControlFlow;

use haulride_optim::nsga3::{associate, niching};
use haulride_optim::problems::by_name;
use haulride_optim::reference_directions::{das_dennis, das_dennis_count};
use haulride_optim::rng::Rng;
use haulride_optim::{
    igd, minimize, Algorithm, AlgorithmConfig, Nsga3, Nsga3Config, Nsga3State, PopulationState,
    Termination,
};

#[test]
fn das_dennis_count_and_simplex() {
    for (m, p, count) in [
        (3, 12, 91),
        (2, 99, 100),
        (3, 26, 378),
        (5, 4, 70),
        (1, 3, 1),
    ] {
        let dirs = das_dennis(m, p);
        assert_eq!(dirs.len(), count, "M = {m}, p = {p}");
        assert_eq!(das_dennis_count(m, p), count);
        for d in &dirs {
            assert_eq!(d.len(), m);
            assert!((d.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            assert!(d.iter().all(|&v| (0.0..=1.0).contains(&v)));
            // Coordinates on the lattice k / p.
            assert!(d
                .iter()
                .all(|&v| ((v * p as f64).round() - v * p as f64).abs() < 1e-9));
        }
        let mut sorted = dirs.clone();
        sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
        sorted.dedup();
        assert_eq!(sorted.len(), count, "directions are distinct");
    }
    // Default partitions: the largest lattice that fits the population.
    let c = Nsga3Config::default();
    assert_eq!(c.reference_directions(3).unwrap().len(), 91);
    let big = Nsga3Config {
        partitions: Some(13),
        ..Default::default()
    };
    assert!(big
        .reference_directions(3)
        .unwrap_err()
        .to_string()
        .contains("partitions"));
}

#[test]
fn association_and_niching_hand_made() {
    let refs = vec![vec![1.0, 0.0], vec![0.5, 0.5], vec![0.0, 1.0]];
    let (ideal, nadir) = ([0.0, 0.0], [2.0, 2.0]);
    // (2, 0) normalises to (1, 0): on the first direction.
    assert_eq!(associate(&[2.0, 0.0], &refs, &ideal, &nadir), (0, 0.0));
    // (1, 1) -> (0.5, 0.5): on the diagonal.
    assert_eq!(associate(&[1.0, 1.0], &refs, &ideal, &nadir).0, 1);
    // (0.2, 1.8) -> (0.1, 0.9): nearest the f2 axis at distance 0.1.
    let (niche, d) = associate(&[0.2, 1.8], &refs, &ideal, &nadir);
    assert_eq!(niche, 2);
    assert!((d - 0.1).abs() < 1e-12);

    // Last front of five members: two in niche 0 (distances 0.3, 0.1), two
    // in niche 1 (0.2, 0.4), one in niche 2 (0.5). Niche 0 already holds
    // one survivor, niches 1 and 2 none.
    let niche = [0, 0, 1, 1, 2];
    let distance = [0.3, 0.1, 0.2, 0.4, 0.5];
    for seed in 0..20 {
        let mut rng = Rng::new(seed);
        let mut count = vec![1, 0, 0];
        let two = niching(2, &mut count, &niche, &distance, &mut rng);
        // The empty niches 1 and 2 each take their nearest member.
        let mut sorted = two.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, vec![2, 4], "seed {seed}");
        assert_eq!(count, vec![1, 1, 1]);
        // A third pick: all niches hold one; niche 2 has no member left,
        // so niche 0 or 1 gives a random remaining member.
        let mut count = vec![1, 0, 0];
        let three = niching(3, &mut count, &niche, &distance, &mut rng);
        assert_eq!(
            &three[..2]
                .iter()
                .copied()
                .collect::<std::collections::BTreeSet<_>>(),
            &[2, 4].into()
        );
        assert!([0, 1, 3].contains(&three[2]));
    }
    // With niche 0 empty too, its nearest member (1, distance 0.1) is taken.
    let mut count = vec![0, 1, 1];
    let one = niching(1, &mut count, &niche, &distance, &mut Rng::new(3));
    assert_eq!(one, vec![1]);
}

fn dtlz2_igd(config: AlgorithmConfig, gens: usize) -> f64 {
    let problem = by_name("dtlz2").unwrap();
    let algorithm = config.build().unwrap();
    let state = minimize(
        &algorithm,
        &*problem,
        &Termination::generations(gens),
        |_, _| ControlFlow::Continue(()),
    )
    .unwrap();
    igd(
        &state.pareto_front().objectives(),
        &problem.true_front(1000),
    )
    .unwrap()
}

#[test]
fn nsga3_spreads_dtlz2_better_than_nsga2() {
    for seed in 1..=5 {
        let n3 = dtlz2_igd(AlgorithmConfig::by_name("nsga3", 100, seed).unwrap(), 150);
        let n2 = dtlz2_igd(AlgorithmConfig::by_name("nsga2", 100, seed).unwrap(), 150);
        eprintln!("dtlz2 seed {seed}: NSGA-III {n3:.5}, NSGA-II {n2:.5}");
        assert!(n3 < 0.056, "seed {seed}: NSGA-III IGD {n3}");
        assert!(n2 > 0.062, "seed {seed}: NSGA-II IGD {n2}");
    }
}

#[test]
fn nsga3_resumes_from_json_and_ignores_thread_count() -> Result<(), Box<dyn std::error::Error>> {
    for name in ["dtlz2", "tnk"] {
        let problem = by_name(name).unwrap();
        let algorithm = Nsga3::new(Nsga3Config {
            pop_size: 40,
            seed: 9,
            ..Default::default()
        })?;
        let mut straight = algorithm.init(&*problem)?;
        for _ in 0..8 {
            algorithm.step(&*problem, &mut straight)?;
        }
        let mut half = algorithm.init(&*problem)?;
        for _ in 0..4 {
            algorithm.step(&*problem, &mut half)?;
        }
        let mut resumed: Nsga3State = serde_json::from_str(&serde_json::to_string(&half)?)?;
        assert_eq!(resumed, half);
        for _ in 0..4 {
            algorithm.step(&*problem, &mut resumed)?;
        }
        assert_eq!(resumed.generation, 9);
        assert_eq!(
            serde_json::to_string(&resumed)?,
            serde_json::to_string(&straight)?
        );

        let on = |threads: usize| -> Result<Nsga3State, Box<dyn std::error::Error>> {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()?;
            Ok(pool.install(|| {
                minimize(
                    &algorithm,
                    &*problem,
                    &Termination::generations(9),
                    |_, _| ControlFlow::Continue(()),
                )
            })?)
        };
        let (one, two) = (on(1)?, on(2)?);
        assert_eq!(serde_json::to_string(&one)?, serde_json::to_string(&two)?);
        assert_eq!(
            serde_json::to_string(&one)?,
            serde_json::to_string(&straight)?
        );
        assert!(!one.pareto_front().is_empty());
    }
    Ok(())
}
