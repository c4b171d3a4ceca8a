//! The IGD table of `docs/optimiser.md`: median IGD over seeds of NSGA-II
//! and NSGA-III on the standard test problems at pymoo's reference budget.
//!
//! ```text
//! cargo run --release -p haulride-optim --example igd_table -- \
//!     [--algorithm nsga2|nsga3|both] [--seeds 11] [--pop 100] [--gens 250] \
//!     [--problems zdt1,zdt2,...] [--runs runs.csv] [--fronts DIR] \
//!     [--keep-duplicates] [--p-mutate-child 0.9] [--tournament rank] \
//!     [--stable-ties] [--reference-fronts DIR]
//! ```
//!
//! Generations count the initial population (250 x 100 = 25,000
//! evaluations, as pymoo's `("n_gen", 250)`). IGD is measured from
//! `true_front(1000)` to the feasible non-dominated members of the final
//! population. `--runs` writes every (algorithm, problem, seed, IGD) row;
//! `--fronts DIR` writes each problem's reference front as `DIR/<name>.csv`
//! (for measuring another optimiser against the same fronts);
//! `--reference-fronts DIR` scores against `DIR/<name>.csv` instead, where
//! that file exists (for example pymoo's own `pareto_front()`);
//! `--keep-duplicates` turns duplicate elimination off; `--tournament rank`
//! uses Deb's crowded comparison (rank before crowding) instead of pymoo's
//! dominance-then-crowding tournament; `--stable-ties` cuts the last front
//! with ties in index order instead of random order (the last three are
//! NSGA-II settings, for the ablation table of `docs/optimiser.md`).

use haulride_optim::selection::TournamentRule;
use haulride_optim::{by_name, igd, minimize, AlgorithmConfig, PopulationState, Termination};
use rayon::prelude::*;
use std::fmt::Write;
use std::ops::ControlFlow;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let keep_duplicates = args.iter().any(|a| a == "--keep-duplicates");
    let p_child: Option<f64> =
        get("--p-mutate-child").map(|v| v.parse().expect("--p-mutate-child"));
    let rank_tournament = match get("--tournament").as_deref() {
        None | Some("dominance") => false,
        Some("rank") => true,
        Some(other) => panic!("--tournament {other}: expected rank or dominance"),
    };
    let stable_ties = args.iter().any(|a| a == "--stable-ties");
    let seeds: u64 = get("--seeds").map_or(11, |v| v.parse().expect("--seeds"));
    let pop: usize = get("--pop").map_or(100, |v| v.parse().expect("--pop"));
    let gens: usize = get("--gens").map_or(250, |v| v.parse().expect("--gens"));
    let algorithms: Vec<String> = match get("--algorithm").as_deref() {
        None | Some("both") => vec!["nsga2".into(), "nsga3".into()],
        Some(a) => vec![a.to_string()],
    };
    let problems: Vec<String> = get("--problems")
        .unwrap_or_else(|| "zdt1,zdt2,zdt3,zdt4,zdt6,dtlz2,bnh,tnk,osy".into())
        .split(',')
        .map(str::to_string)
        .collect();
    if let Some(dir) = get("--fronts") {
        std::fs::create_dir_all(&dir).expect("fronts dir");
        for name in &problems {
            let p = by_name(name).expect("problem name");
            let mut s = String::new();
            for point in p.true_front(1000) {
                let row: Vec<String> = point.iter().map(|v| format!("{v}")).collect();
                let _ = writeln!(s, "{}", row.join(","));
            }
            std::fs::write(format!("{dir}/{name}.csv"), s).expect("write front");
        }
    }
    let reference_dir = get("--reference-fronts");
    let reference_front = |name: &str, problem: &dyn haulride_optim::TestProblem| {
        let file = reference_dir
            .as_ref()
            .map(|dir| format!("{dir}/{name}.csv"))
            .filter(|f| std::path::Path::new(f).exists());
        match file {
            None => problem.true_front(1000),
            Some(f) => std::fs::read_to_string(&f)
                .expect("read reference front")
                .lines()
                .filter(|l| !l.trim().is_empty())
                .map(|l| {
                    l.split(',')
                        .map(|v| v.trim().parse().expect("number"))
                        .collect()
                })
                .collect(),
        }
    };
    let jobs: Vec<(String, String, u64)> = algorithms
        .iter()
        .flat_map(|a| {
            problems
                .iter()
                .flat_map(move |p| (1..=seeds).map(move |s| (a.clone(), p.clone(), s)))
        })
        .collect();
    let results: Vec<(String, String, u64, f64, usize)> = jobs
        .par_iter()
        .map(|(a, p, seed)| {
            let problem = by_name(p).expect("problem name");
            let mut config = AlgorithmConfig::by_name(a, pop, *seed).expect("algorithm name");
            if let AlgorithmConfig::Nsga2(c) = &mut config {
                if let Some(p) = p_child {
                    c.p_mutate_child = p;
                }
                if rank_tournament {
                    c.tournament = TournamentRule::RankThenCrowding;
                }
                c.random_ties = !stable_ties;
            }
            if keep_duplicates {
                match &mut config {
                    AlgorithmConfig::Nsga2(c) => c.eliminate_duplicates = false,
                    AlgorithmConfig::Nsga3(c) => c.eliminate_duplicates = false,
                    AlgorithmConfig::Nsga2Surrogate(c) => c.nsga2.eliminate_duplicates = false,
                }
            }
            let algorithm = config.build().expect("valid settings");
            let state = minimize(
                &algorithm,
                &*problem,
                &Termination::generations(gens),
                |_, _| ControlFlow::Continue(()),
            )
            .expect("run");
            let front = state.pareto_front();
            let value =
                igd(&front.objectives(), &reference_front(p, &*problem)).unwrap_or(f64::NAN);
            (a.clone(), p.clone(), *seed, value, front.len())
        })
        .collect();
    if let Some(path) = get("--runs") {
        let mut s = String::from("algorithm,problem,seed,igd,front_size\n");
        for (a, p, seed, v, n) in &results {
            let _ = writeln!(s, "{a},{p},{seed},{v},{n}");
        }
        std::fs::write(path, s).expect("write runs");
    }
    println!(
        "median IGD over {seeds} seeds, population {pop}, {gens} generations\n\n| problem | {} |\n|---|{}",
        algorithms.join(" | "),
        "---:|".repeat(algorithms.len())
    );
    for p in &problems {
        let cells: Vec<String> = algorithms
            .iter()
            .map(|a| {
                let mut v: Vec<f64> = results
                    .iter()
                    .filter(|r| &r.0 == a && &r.1 == p)
                    .map(|r| r.3)
                    .collect();
                v.sort_by(f64::total_cmp);
                let (lo, hi) = (v[0], v[v.len() - 1]);
                format!("{:.5} ({lo:.5}-{hi:.5})", v[v.len() / 2])
            })
            .collect();
        println!("| {p} | {} |", cells.join(" | "));
    }
}
