//! Convergence of NSGA-II to analytic Pareto fronts.
//!
//! Budget: pop_size 100, default operators (SBX eta_c 15 / p_c 0.9,
//! polynomial mutation eta_m 20 / p_m 1/n_var on 90 % of the children,
//! pymoo's tournament and random tie order), seeds 1-5. IGD is measured
//! from `true_front(1000)` (990 Das–Dennis points for DTLZ2) to the
//! feasible non-dominated set of the final population.
//!
//! Thresholds are 1.5 x the worst IGD observed over seeds 1-30 (release
//! build, x86-64 Linux; `igd_table --seeds 30 --gens 201`, resp. `--gens
//! 101`), so that a different platform's libm, which changes the
//! trajectory like a change of seed would, still passes:
//!
//! | problem | gens | IGD seeds 1..5                              | worst of 30 | threshold |
//! |---------|------|---------------------------------------------|-------------|-----------|
//! | zdt1    | 200  | 0.00529 0.00535 0.00494 0.00521 0.00510     | 0.00557     | 0.0084    |
//! | zdt2    | 200  | 0.00517 0.00547 0.00518 0.00533 0.00566     | 0.00597     | 0.0090    |
//! | zdt3    | 200  | 0.00549 0.00550 0.00531 0.00644 0.00556     | 0.00644     | 0.0097    |
//! | dtlz2   | 200  | 0.07059 0.07252 0.06844 0.06792 0.07003     | 0.07694     | 0.115     |
//! | tnk     | 100  | 0.00616 0.00764 0.00580 0.00551 0.00596     | 0.00764     | 0.0115    |
//! | bnh     | 100  | 0.55209 0.63528 0.60980 0.61376 0.58712     | 0.67199     | 1.0       |
//!
//! ZDT3: a run that loses one of the five disconnected pieces of the front
//! costs IGD ~0.035 (with Deb's rank-first tournament 3 of 30 seeds did);
//! with the current defaults none of 30 does, so the per-seed bound
//! catches a lost piece. DTLZ2's IGD is limited mostly by NSGA-II's
//! crowding-based spread in three objectives (and a few non-dominated
//! members up to ~0.13 off the sphere near the front's edges, a known
//! NSGA-II weakness). BNH's objectives span ~136 x 50 units, hence its
//! larger IGD.
//! Constrained runs (TNK, BNH) also bound the generational distance (mean
//! distance of the obtained points to the true front): observed worst of 30
//! 0.00255 (TNK) and 0.135 (BNH) with Deb's rank-first tournament,
//! thresholds 0.0038 and 0.2 (not re-derived for the current defaults).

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

#[test]
fn zdt1_converges() {
    check("zdt1", 200, 0.0084);
}

#[test]
fn zdt2_converges() {
    check("zdt2", 200, 0.0090);
}

#[test]
fn zdt3_converges_to_the_disconnected_front() {
    check("zdt3", 200, 0.0097);
}

#[test]
fn dtlz2_converges() {
    check("dtlz2", 200, 0.115);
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
    check_constrained("tnk", 100, 0.0115, 0.0038);
}

#[test]
fn bnh_front_is_feasible_and_near_the_true_front() {
    check_constrained("bnh", 100, 1.0, 0.2);
}
