//! Multi-scenario (robust) evaluation: aggregation, the constraint on every
//! scenario, racing, held-out seeds, thread-count independence, scenario
//! files, the report's held-out section against keypoints.json, and road
//! inputs streamed against kept.

use haulride::input::design::Design;
use haulride::input::manoeuvre::Manoeuvres;
use haulride::input::seeds::SeedList;
use haulride::input::truck::TruckSpec;
use haulride::lanes::Kernel;
use haulride::paper::{run_study, Silent, StudySettings};
use haulride::tuning::{
    check_disjoint, default_holdout_seeds, point_roads, road_summaries, Aggregate, EvalMode,
    Evaluator, RoadSummary, ScenarioSet, ScenarioSpec, TuningProblem, TuningScenario, TuningStudy,
};
use haulride_optim::Problem;

/// A single-road optimum: in band on road 1 and 3, out of it (rear strut
/// fully extended) on road 2.
const SINGLE_ROAD_O: Design = Design::new([2994.0, 1842.0, 6.00, 5.97, 17.86, 17.95, 3.00, 6.00]);

fn seeds(s: &[u64]) -> SeedList {
    SeedList::new(s.to_vec(), "test", "seeds").unwrap()
}

fn spec(set: ScenarioSet, margin: f64, racing: bool) -> ScenarioSpec {
    ScenarioSpec::new(set, Aggregate::Mean, Some(margin), racing)
}

/// The paper's runs shortened to `seconds` (no manoeuvres) on each of `seeds`.
fn short_set(seeds: SeedList, seconds: f64) -> ScenarioSet {
    let mut set = ScenarioSet::paper(seeds);
    set.manoeuvres = Manoeuvres::NONE;
    for c in set.groups.iter_mut().flatten() {
        c.duration_s = seconds;
    }
    set
}

#[test]
fn aggregation_on_hand_made_numbers() {
    let v = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0];
    assert_eq!(Aggregate::Mean.apply(&v), 3.9);
    assert_eq!(Aggregate::Worst.apply(&v), 9.0);
    // The worst 10 % of ten values is the worst one.
    assert_eq!(Aggregate::Cvar(0.9).apply(&v), 9.0);
    // The worst 20 %: (9 + 6) / 2; the worst 25 %: (9 + 6 + 0.5 * 5) / 2.5.
    assert_eq!(Aggregate::Cvar(0.8).apply(&v), 7.5);
    assert!((Aggregate::Cvar(0.75).apply(&v) - 17.5 / 2.5).abs() < 1e-12);
    // alpha = 0 is the mean; one value is itself under every aggregate.
    assert!((Aggregate::Cvar(0.0).apply(&v) - 3.9).abs() < 1e-12);
    for a in [Aggregate::Mean, Aggregate::Worst, Aggregate::Cvar(0.9)] {
        assert_eq!(a.apply(&[1.25]), 1.25);
    }
}

#[test]
fn a_design_infeasible_on_one_scenario_of_many_is_infeasible() {
    let truck = TruckSpec::cat775();
    let single = |seed: u64| {
        let sc = TuningScenario {
            road_seed: seed,
            ..TuningScenario::default()
        };
        Evaluator::single(&truck, &sc)
            .unwrap()
            .evaluate_one(&SINGLE_ROAD_O)
    };
    let (s1, s2, s3) = (single(1), single(2), single(3));
    assert!(s1.feasible() && s3.feasible() && !s2.feasible());
    for racing in [false, true] {
        let ev = Evaluator::new(
            &truck,
            &spec(ScenarioSet::paper(seeds(&[1, 3, 2])), 0.0, racing),
        )
        .unwrap();
        let o = ev.evaluate(&[SINGLE_ROAD_O]).remove(0);
        assert!(!o.feasible());
        // The violation is the worst scenario's, equal to road 2 alone (the
        // batched path agrees with the scalar one to about 1e-12).
        assert!((o.violation - s2.violation).abs() < 1e-9 * s2.violation.max(1e-3));
        assert!(o.scenarios.iter().all(|s| s.is_some()));
        let mean = (s1.objectives[0] + s3.objectives[0] + s2.objectives[0]) / 3.0;
        assert!((o.objectives[0] - mean).abs() < 1e-9);
    }
    // Racing skips what follows the first infeasible scenario; the design
    // stays infeasible.
    let ev = Evaluator::new(
        &truck,
        &spec(ScenarioSet::paper(seeds(&[2, 1, 3])), 0.0, true),
    )
    .unwrap();
    let o = ev.evaluate(&[SINGLE_ROAD_O]).remove(0);
    assert!(!o.feasible());
    assert!(o.scenarios[0].is_some() && o.scenarios[1].is_none() && o.scenarios[2].is_none());
    // With a margin, road 1 alone (in band) becomes infeasible once the
    // margin exceeds its least clearance.
    let clearance = [
        250.0 - s1.strokes_mm[0],
        250.0 - s1.strokes_mm[1],
        s1.strokes_mm[2],
        s1.strokes_mm[3],
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min);
    let with = |m: f64| {
        Evaluator::new(&truck, &spec(ScenarioSet::paper(seeds(&[1])), m, false))
            .unwrap()
            .evaluate(&[SINGLE_ROAD_O])
            .remove(0)
    };
    assert!(with(clearance - 0.1).feasible());
    let o = with(clearance + 0.5);
    assert!(!o.feasible());
    assert!((o.violation - 0.5e-3).abs() < 1e-6, "{}", o.violation);
}

#[test]
fn a_single_road_is_the_set_of_one_scenario() {
    let truck = TruckSpec::cat775();
    let mut sc = TuningScenario {
        manoeuvres: Manoeuvres::NONE,
        ..TuningScenario::default()
    };
    for c in &mut sc.cases {
        c.duration_s = 6.0;
    }
    let problem = TuningProblem {
        evaluator: Evaluator::single(&truck, &sc).unwrap(),
    };
    let xs: Vec<Vec<f64>> = vec![
        Design::of_truck(&truck).to_vec(),
        SINGLE_ROAD_O.to_vec(),
        vec![1000.0, 1000.0, 3.0, 2.5, 14.0, 14.0, 3.0, 3.0],
        vec![3000.0, 3000.0, 6.0, 6.0, 18.0, 18.0, 8.0, 8.0],
        vec![2600.0, 1800.0, 5.18, 3.11, 15.9, 15.9, 4.5, 7.3],
        // Beyond the bounds: no equilibrium, and a ball the truck refuses.
        vec![100.0, 100.0, 3.0, 2.5, 14.0, 14.0, 3.0, 3.0],
        vec![2600.0, 1800.0, 5.18, 3.11, 25.0, 15.9, 4.5, 7.3],
    ];
    let designs: Vec<Design> = xs.iter().map(|x| Design::from_slice(x).unwrap()).collect();
    // The outcome over the set of one road is the road's own value: the
    // mean of one value, the violation of one scenario, its strokes and
    // its failure, bit for bit.
    let road = problem.evaluator.first();
    let values = road.evaluate(Kernel::detect(), &designs);
    let outcomes = problem.evaluator.evaluate(&designs);
    for (v, o) in values.iter().zip(&outcomes) {
        assert_eq!(format!("{:?}", v.objectives), format!("{:?}", o.objectives));
        assert_eq!(v.band_violation_m.to_bits(), o.violation.to_bits());
        assert_eq!(format!("{:?}", v.strokes_mm), format!("{:?}", o.strokes_mm));
        assert_eq!(v.failure, o.failure);
    }
    assert!(outcomes.iter().any(|o| o.failure.is_some()));
    assert!(outcomes.iter().any(|o| o.feasible()));
    let evaluations = problem.evaluate_batch(&xs);
    for (e, o) in evaluations.iter().zip(&outcomes) {
        assert_eq!(*e, TuningProblem::to_evaluation(o));
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let truck = TruckSpec::cat775();
    let ev = Evaluator::new(&truck, &spec(short_set(seeds(&[4, 5, 6]), 5.0), 1.0, true)).unwrap();
    let xs: Vec<Design> = (0..11)
        .map(|i| {
            let t = i as f64 / 10.0;
            Design::new([
                1000.0 + 2500.0 * t,
                3500.0 - 2500.0 * t,
                3.0 + 3.0 * t,
                6.0 - 3.5 * t,
                14.0 + 4.0 * t,
                18.0 - 4.0 * t,
                3.0 + 5.0 * t,
                8.0 - 5.0 * t,
            ])
        })
        .collect();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| ev.evaluate(&xs))
    };
    // Compared as text: failed designs carry NaN strokes (NaN != NaN), and
    // the text of an f64 gives back its bits.
    let one = format!("{:?}", run(1));
    assert_eq!(one, format!("{:?}", run(2)));
    assert_eq!(one, format!("{:?}", run(3)));
    // Each design alone gives the same result as in the batch.
    let alone: Vec<_> = xs
        .iter()
        .map(|x| ev.evaluate(std::slice::from_ref(x)).remove(0))
        .collect();
    assert_eq!(one, format!("{alone:?}"));
}

#[test]
fn held_out_seeds_never_overlap_the_training_seeds() {
    let training = seeds(&[1001, 1002, 1005, 7]);
    let h = default_holdout_seeds(&training, 20);
    assert_eq!(h.len(), 20);
    assert!(h.iter().all(|s| !training.contains(s)));
    assert!(check_disjoint(&training, &h, "--holdout-seeds").is_ok());
    let err = check_disjoint(&training, &seeds(&[3, 7]), "--holdout-seeds").unwrap_err();
    assert!(err.to_string().contains("--holdout-seeds"), "{err}");
    let truck = TruckSpec::cat775();
    let sc = TuningScenario::default();
    let robust = spec(short_set(seeds(&[1, 2]), 3.0), 0.0, true);
    assert!(
        TuningStudy::with_scenarios(&truck, &sc, Some(robust.clone()), Some(seeds(&[2, 9])))
            .is_err()
    );
    assert!(TuningStudy::with_scenarios(&truck, &sc, None, Some(seeds(&[1]))).is_err());
    let study = TuningStudy::with_scenarios(&truck, &sc, Some(robust.clone()), None).unwrap();
    assert_eq!(study.holdout_seeds, default_holdout_seeds(&[1, 2], 20));
    // R (infeasible on every road) is the mean over every road, not cut
    // short by racing.
    let ev = Evaluator::new(&truck, &robust).unwrap();
    let r = [Design::of_truck(&truck)];
    let per_road: Vec<f64> = ev
        .roads()
        .iter()
        .map(|road| road.evaluate(Kernel::detect(), &r)[0].objectives[0])
        .collect();
    // R is evaluated by the optimiser's kernel, every road run.
    assert_eq!(
        study.reference,
        ev.evaluate_with(&r, EvalMode::fastest(false)).remove(0)
    );
    assert_eq!(
        study.reference.objectives[0],
        (per_road[0] + per_road[1]) / 2.0
    );
}

#[test]
fn scenario_files_are_parsed_strictly() {
    let set = ScenarioSet::from_toml_str(
        "seeds = \"1-3\"\nroad = [\"D\", 1.0e-3]\nloads = [\"empty\", \"loaded\", 32]\n\
         speeds_kmh = [20, 30]\nduration_s = 20\n",
        "s.toml",
    )
    .unwrap();
    assert_eq!(set.len(), 3 * 2 * 6);
    assert_eq!(set.groups[5][0].speed_kmh, 30.0);
    assert_eq!(set.groups[0][0].duration_s, 20.0);
    let set = ScenarioSet::from_toml_str(
        "seeds = [4, 9]\n[[runs]]\nload = \"empty\"\nspeed_kmh = 30\n[[runs]]\nload = \"loaded\"\n\
         speed_kmh = 20\nduration_s = 40\n",
        "s.toml",
    )
    .unwrap();
    assert_eq!(set.len(), 2);
    assert_eq!(set.groups[0].len(), 2);
    assert_eq!(set.groups[0][1].duration_s, 40.0);
    for (text, needle) in [
        ("seeds = 3\nspeed = 20\n", "speed"),
        ("seeds = \"3-1\"\n", "seeds"),
        ("seeds = 2\nroad = [\"Q\"]\n", "road"),
        ("seeds = 2\nloads = [\"empty\"]\n", "speeds_kmh"),
        (
            "seeds = 2\nloads = [\"heavy\"]\nspeeds_kmh = [20]\n",
            "load",
        ),
        (
            "seeds = 2\nloads = [\"empty\"]\nspeeds_kmh = [0]\n",
            "speed_kmh",
        ),
        ("seeds = [1, 1]\n", "seeds"),
    ] {
        let err = ScenarioSet::from_toml_str(text, "bad.toml")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("bad.toml") && err.contains(needle),
            "{text}: {err}"
        );
    }
}

#[test]
fn the_reports_held_out_section_equals_keypoints_json() {
    let dir = std::env::temp_dir().join(format!("haulride-robust-study-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut settings = StudySettings::new(TruckSpec::cat775(), "preset", &dir, true);
    settings.pop = 8;
    settings.gens = 2;
    settings.robust = Some(spec(short_set(seeds(&[1, 2, 3]), 5.0), 1.0, true));
    settings.holdout_seeds = Some(seeds(&[21, 22, 23, 24]));
    let outcome = run_study(&settings, &mut Silent).unwrap().unwrap();
    let html = std::fs::read_to_string(&outcome.files.report).unwrap();
    assert!(html.contains("Does the answer hold on other roads?"));
    assert!(dir.join("figures/holdout.svg").exists());
    let kp: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("optimize/keypoints.json")).unwrap(),
    )
    .unwrap();
    for p in ["R", "O"] {
        let h = point_roads(&kp, p, "holdout").expect("holdout in keypoints.json");
        assert_eq!(h.seeds.to_vec(), vec![21, 22, 23, 24]);
        assert_eq!(h.scenarios, 4);
        let t = point_roads(&kp, p, "training").expect("training in keypoints.json");
        assert_eq!(t.seeds.to_vec(), vec![1, 2, 3]);
        for i in 0..3 {
            let cell = haulride::paper::holdout_section::cell(h.objective(i));
            assert!(html.contains(&format!(">{cell}</td>")), "{p} {i}: {cell}");
            let o = h.objective(i);
            let range = format!(">{:.3} – {:.3}</td>", o.min, o.max);
            assert!(html.contains(&range), "{p} {i}: {range}");
            let train = kp[p][haulride::tuning::OBJECTIVE_NAMES[i]]
                .as_f64()
                .unwrap();
            assert!(html.contains(&format!(">{train:.3}</td>")));
            // The statistics are those of the per-road rows.
            let v: Vec<f64> = h
                .per_scenario
                .iter()
                .map(|r| r.objectives()[i].unwrap())
                .collect();
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            assert!((o.mean - mean).abs() < 1e-12);
        }
        let band = format!(
            ">{}/{} ({:.0} %)</td>",
            h.in_band,
            h.scenarios,
            100.0 * h.feasible_fraction
        );
        assert!(html.contains(&band), "{p}: {band}");
        assert_eq!(
            h.in_band,
            h.per_scenario.iter().filter(|r| r.in_band).count()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn streamed_road_inputs_give_the_kept_inputs_values() {
    let truck = TruckSpec::cat775();
    let set = short_set(seeds(&[4, 5, 6, 7, 8]), 5.0);
    let xs: Vec<Design> = (0..10)
        .map(|i| {
            let t = i as f64 / 9.0;
            Design::new([
                1200.0 + 2200.0 * t,
                3300.0 - 2000.0 * t,
                3.5 + 2.5 * t,
                6.0 - 3.0 * t,
                14.5 + 3.5 * t,
                18.0 - 3.5 * t,
                3.0 + 5.0 * t,
                8.0 - 4.5 * t,
            ])
        })
        .chain([SINGLE_ROAD_O])
        .collect();
    let pool = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
    };
    // Every design on every road, the road inputs kept by the evaluator
    // (compared as text: NaN strokes of failed designs, bits of every f64).
    let held = spec(set.clone(), 0.0, false);
    let kept = Evaluator::new(&truck, &held).unwrap();
    let eager: Vec<RoadSummary> = kept
        .evaluate_with(&xs, EvalMode::fastest(false))
        .iter()
        .map(|o| RoadSummary::of(&kept, o))
        .collect();
    // The held-out validation builds them road by road, in batches of one
    // road per thread.
    for threads in [1, 2, 3] {
        let streamed = pool(threads).install(|| road_summaries(&truck, &held, &xs).unwrap());
        assert_eq!(
            format!("{eager:?}"),
            format!("{streamed:?}"),
            "{threads} threads"
        );
    }
    // A streamed evaluator gives the kept one's outcomes, racing or not.
    for racing in [false, true] {
        let sp = spec(set.clone(), 1.0, racing);
        let kept = Evaluator::new(&truck, &sp).unwrap().evaluate(&xs);
        for threads in [1, 2] {
            let ev = Evaluator::new(&truck, &sp).unwrap().streamed();
            let streamed = pool(threads).install(|| ev.evaluate(&xs));
            assert_eq!(
                format!("{kept:?}"),
                format!("{streamed:?}"),
                "racing {racing}"
            );
        }
    }
}
