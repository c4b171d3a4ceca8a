//! Convergence of NSGA-II to analytic Pareto fronts.
//!
//! Budget: pop_size 100, default operators (SBX eta_c 15 / p_c 0.9,
//! polynomial mutation eta_m 20 / p_m 1/n_var), seeds 1-5. IGD is measured
//! from `true_front(1000)` (990 Das–Dennis points for DTLZ2) to the
//! feasible non-dominated set of the final population.
//!
//! Thresholds are 1.5 x the worst IGD observed over seeds 1-30 (release
//! build, x86-64 Linux), so that a different platform's libm, which changes
//! the trajectory like a change of seed would, still passes:
//!
//! | problem | gens | IGD seeds 1..5                              | worst of 30 | threshold |
//! |---------|------|---------------------------------------------|-------------|-----------|
//! | zdt1    | 200  | 0.00526 0.00551 0.00537 0.00513 0.00516     | 0.00569     | 0.0085    |
//! | zdt2    | 200  | 0.00541 0.00509 0.00545 0.00560 0.00575     | 0.00587     | 0.0088    |
//! | zdt3    | 200  | 0.03494 0.00557 0.00544 0.00577 0.00533     | 0.03494     | 0.052     |
//! | dtlz2   | 200  | 0.07135 0.07230 0.07082 0.07048 0.06974     | 0.07547     | 0.113     |
//! | tnk     | 100  | 0.00793 0.00666 0.00699 0.00661 0.00675     | 0.00920     | 0.0138    |
//! | bnh     | 100  | 0.57473 0.61973 0.60841 0.61232 0.60129     | 0.65110     | 0.98      |
//!
//! ZDT3: in 3 of 30 runs (seeds 1, 13, 19) NSGA-II loses one of the five
//! disconnected pieces of the front, which costs IGD ~0.035; the other 27
//! runs reach at most 0.00598. So besides the per-seed bound (covering a
//! lost piece) the median over the five seeds must stay below
//! 1.5 x 0.00598 = 0.009, which a run missing pieces in most seeds fails.
//! DTLZ2's IGD is limited mostly by NSGA-II's crowding-based spread in
//! three objectives (and a few non-dominated members up to ~0.13 off the
//! sphere near the front's edges, a known NSGA-II weakness). BNH's objectives span ~136 x 50 units, hence its larger IGD.
//! Constrained runs (TNK, BNH) also bound the generational distance (mean
//! distance of the obtained points to the true front): observed worst of 30
//! 0.00255 (TNK) and 0.135 (BNH), thresholds 0.0038 and 0.2.

use std::ops::ControlFlow;

use haulride_optim::problems::by_name;
use haulride_optim::{igd, minimize, Nsga2, Nsga2Config, Nsga2State, PopulationState, Termination};

struct Outcome {
    initial_igd: f64,
    final_igd: f64,
    state: Nsga2State,
}

fn runs(name: &str, n_gen: usize) -> (Vec<Vec<f64>>, Vec<Outcome>) {
    let problem = by_name(name).unwrap();
    let front = problem.true_front(1000);
    let outcomes = (1..=5)
        .map(|seed| {
            let config = Nsga2Config {
                pop_size: 100,
                seed,
                ..Default::default()
            };
            let algorithm = Nsga2::new(config).unwrap();
            let mut initial_igd = f64::NAN;
            let termination = Termination::generations(n_gen + 1);
            let state = minimize(&algorithm, &*problem, &termination, |state, record| {
                if record.generation == 1 {
                    let pf = state.pareto_front();
                    initial_igd = if pf.is_empty() {
                        f64::INFINITY
                    } else {
                        igd(&pf.objectives(), &front).unwrap()
                    };
                }
                ControlFlow::Continue(())
            })
            .unwrap();
            let final_igd = igd(&state.pareto_front().objectives(), &front).unwrap();
            Outcome {
                initial_igd,
                final_igd,
                state,
            }
        })
        .collect();
    (front, outcomes)
}

/// Runs seeds 1-5 and checks every final IGD against `threshold`; also that
/// the random initial population was far worse (so the check discriminates).
fn check(name: &str, n_gen: usize, threshold: f64) -> (Vec<Vec<f64>>, Vec<Outcome>) {
    let (front, outcomes) = runs(name, n_gen);
    let values: Vec<f64> = outcomes.iter().map(|o| o.final_igd).collect();
    eprintln!("{name}: IGD after {n_gen} generations, seeds 1-5: {values:.5?}");
    for (seed, o) in (1..).zip(&outcomes) {
        assert!(
            o.final_igd <= threshold,
            "{name} seed {seed}: IGD {} above threshold {threshold}",
            o.final_igd
        );
        assert!(
            o.initial_igd > 3.0 * threshold,
            "{name} seed {seed}: initial IGD {} already close to the threshold",
            o.initial_igd
        );
    }
    (front, outcomes)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn zdt1_converges() {
    check("zdt1", 200, 0.0085);
}

#[test]
fn zdt2_converges() {
    check("zdt2", 200, 0.0088);
}

#[test]
fn zdt3_converges_to_the_disconnected_front() {
    let (_, outcomes) = check("zdt3", 200, 0.052);
    let m = median(outcomes.iter().map(|o| o.final_igd).collect());
    assert!(m <= 0.009, "zdt3: median IGD {m} above 0.009");
}

#[test]
fn dtlz2_converges() {
    check("dtlz2", 200, 0.113);
}

/// Constrained problems: the final first front is entirely feasible, large,
/// and near the true front in both directions (IGD and GD).
fn check_constrained(name: &str, n_gen: usize, igd_threshold: f64, gd_threshold: f64) {
    let (front, outcomes) = check(name, n_gen, igd_threshold);
    for (seed, o) in (1..).zip(&outcomes) {
        let state = &o.state;
        for (ind, &rank) in state.population.iter().zip(&state.rank) {
            if rank == 0 {
                assert!(
                    ind.is_feasible(),
                    "{name} seed {seed}: infeasible member in the first front"
                );
            }
        }
        let pf = state.pareto_front();
        assert!(pf.len() <= state.first_front_size());
        assert!(
            pf.len() >= 50,
            "{name} seed {seed}: only {} front members",
            pf.len()
        );
        let gd = igd(&front, &pf.objectives()).unwrap();
        assert!(
            gd <= gd_threshold,
            "{name} seed {seed}: GD {gd} above {gd_threshold}"
        );
    }
}

#[test]
fn tnk_front_is_feasible_and_near_the_true_front() {
    check_constrained("tnk", 100, 0.0138, 0.0038);
}

#[test]
fn bnh_front_is_feasible_and_near_the_true_front() {
    check_constrained("bnh", 100, 0.98, 0.2);
}
