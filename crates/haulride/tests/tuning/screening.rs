//! Screening at a coarser step: the range of the step and the rule that
//! confirms a front at the scenarios' own step.

use haulride::tuning::screening::{check_screen_step_ms, confirm};
use haulride_optim::{Evaluation, Individual};

fn ind(x: f64, o: [f64; 3], v: f64) -> Individual {
    Individual {
        x: vec![x],
        evaluation: Evaluation {
            objectives: o.to_vec(),
            violation: v,
            extras: vec![1.0, 2.0, 3.0, 4.0],
        },
    }
}

#[test]
fn the_step_is_from_one_to_two_and_a_half_ms() {
    for ok in [1.0, 2.0, 2.5] {
        assert!(check_screen_step_ms(ok, "command line", "--screen-step-ms").is_ok());
    }
    for bad in [0.5, 2.6, 5.0, f64::NAN, f64::INFINITY] {
        let e = check_screen_step_ms(bad, "command line", "--screen-step-ms")
            .unwrap_err()
            .to_string();
        assert!(e.contains("--screen-step-ms"), "{e}");
        assert!(e.contains("from 1 ms (no screening) to 2.5 ms"), "{e}");
    }
}

#[test]
fn a_design_feasible_only_at_the_coarse_step_leaves_the_front() {
    // Design 0 is the best cabin design at the coarse step, but its
    // stroke leaves the band at the fine step; design 2 is infeasible
    // coarse and feasible fine.
    let screened = vec![
        ind(0.0, [0.5, 1.0, 1.0], 0.0),
        ind(1.0, [1.0, 0.5, 0.5], 0.0),
        ind(2.0, [0.8, 0.8, 0.8], 0.01),
        ind(3.0, [2.0, 2.0, 2.0], 0.0),
    ];
    let confirmed = vec![
        ind(0.0, [0.5, 1.0, 1.0], 0.002),
        ind(1.0, [1.02, 0.5, 0.5], 0.0),
        ind(2.0, [0.8, 0.8, 0.8], 0.0),
        ind(3.0, [2.0, 2.0, 2.0], 0.0),
    ];
    let (front, r) = confirm(&screened, &confirmed, 2.0, 0);
    let xs: Vec<f64> = front.members.iter().map(|m| m.x[0]).collect();
    assert_eq!(xs, vec![1.0, 2.0], "the confirmed front");
    // The reported values are the fine ones.
    assert_eq!(front.members[0].evaluation.objectives[0], 1.02);
    assert_eq!(r.became_infeasible, 1);
    assert_eq!(r.became_feasible, 1);
    assert_eq!((r.screened_front, r.confirmed_front), (2, 2));
    assert_eq!((r.left_front, r.joined_front), (1, 1));
    // Designs 1 and 3 are feasible at both steps: only 1 changed.
    assert!((r.max_relative_change[0] - 0.02 / 1.02).abs() < 1e-15);
    assert_eq!(r.max_relative_change[1..], [0.0, 0.0]);
    assert_eq!(r.max_stroke_change_mm, 0.0);
    assert_eq!(r.confirmed_designs, 4);
}
