//! Hypervolume against an exact grid (coordinate-compression) computation,
//! IGD of a front against itself, and hypervolumes of analytic fronts.

use haulride_optim::indicators::{hypervolume, igd, ObjectiveFrame};
use haulride_optim::problems::by_name;
use haulride_optim::rng::Rng;

/// Exact hypervolume by coordinate compression: the distinct coordinates of
/// the points (and of the reference) cut the box below the reference into
/// cells; a cell is dominated iff some point is `<=` its lower corner.
/// `O(n^d)` cells times `n` points: only for small sets.
fn grid_hypervolume(points: &[Vec<f64>], reference: &[f64]) -> f64 {
    let d = reference.len();
    let axes: Vec<Vec<f64>> = (0..d)
        .map(|k| {
            let mut v: Vec<f64> = points
                .iter()
                .map(|p| p[k])
                .filter(|&x| x < reference[k])
                .chain([reference[k]])
                .collect();
            v.sort_by(f64::total_cmp);
            v.dedup();
            v
        })
        .collect();
    let mut total = 0.0;
    let mut index = vec![0usize; d];
    'cells: loop {
        let lower: Vec<f64> = (0..d).map(|k| axes[k][index[k]]).collect();
        let covered = points.iter().any(|p| {
            p.iter().zip(&lower).all(|(a, l)| a <= l) && p.iter().zip(reference).all(|(a, r)| a < r)
        });
        if covered {
            total += (0..d)
                .map(|k| axes[k][index[k] + 1] - axes[k][index[k]])
                .product::<f64>();
        }
        // Next cell (odometer over the cell indices).
        for k in 0..d {
            index[k] += 1;
            if index[k] + 1 < axes[k].len() {
                continue 'cells;
            }
            index[k] = 0;
        }
        break;
    }
    total
}

fn random_set(rng: &mut Rng, n: usize, d: usize, quantised: bool) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| {
            (0..d)
                .map(|_| {
                    if quantised {
                        // Multiples of 1/8 in [0, 1]: many ties, exact arithmetic.
                        rng.below(9) as f64 / 8.0
                    } else {
                        rng.next_f64()
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn grid_check_itself_on_hand_cases() {
    let axes = vec![
        vec![1.0, 0.0, 0.0],
        vec![0.0, 1.0, 0.0],
        vec![0.0, 0.0, 1.0],
    ];
    assert_eq!(grid_hypervolume(&axes, &[2.0, 2.0, 2.0]), 7.0);
    assert_eq!(
        grid_hypervolume(
            &[vec![1.0, 3.0], vec![2.0, 2.0], vec![3.0, 1.0]],
            &[4.0, 4.0]
        ),
        6.0
    );
}

#[test]
fn three_d_hypervolume_equals_grid_on_random_sets() {
    let mut rng = Rng::new(31);
    let reference = [1.125, 1.125, 1.125];
    for trial in 0..300 {
        let n = 1 + trial % 12;
        let quantised = trial % 2 == 0;
        let pts = random_set(&mut rng, n, 3, quantised);
        let fast = hypervolume(&pts, &reference).unwrap();
        let grid = grid_hypervolume(&pts, &reference);
        if quantised {
            assert_eq!(fast, grid, "trial {trial}: {pts:?}");
        } else {
            assert!(
                (fast - grid).abs() <= 1e-12 * grid.max(1.0),
                "trial {trial}: {fast} vs {grid}"
            );
        }
    }
    // Points outside the reference box are ignored by both.
    let pts = vec![
        vec![0.5, 0.5, 1.5],
        vec![0.25, 0.75, 0.5],
        vec![1.125, 0.0, 0.0],
    ];
    assert_eq!(
        hypervolume(&pts, &reference).unwrap(),
        grid_hypervolume(&pts, &reference)
    );
}

#[test]
fn two_d_hypervolume_equals_grid_on_random_sets() {
    let mut rng = Rng::new(32);
    let reference = [1.125, 1.125];
    for trial in 0..300 {
        let n = 1 + trial % 20;
        let pts = random_set(&mut rng, n, 2, trial % 2 == 0);
        let fast = hypervolume(&pts, &reference).unwrap();
        let grid = grid_hypervolume(&pts, &reference);
        assert!(
            (fast - grid).abs() <= 1e-12,
            "trial {trial}: {fast} vs {grid}"
        );
    }
}

#[test]
fn igd_of_every_true_front_to_itself_is_zero() {
    for name in ["zdt1", "zdt3", "dtlz2", "tnk", "osy"] {
        let front = by_name(name).unwrap().true_front(200);
        assert_eq!(igd(&front, &front).unwrap(), 0.0, "{name}");
        // A shifted copy is exactly the shift away.
        let shifted: Vec<Vec<f64>> = front
            .iter()
            .map(|p| p.iter().map(|v| v + 0.01).collect())
            .collect();
        let d = igd(&shifted, &front).unwrap();
        let expected = 0.01 * (front[0].len() as f64).sqrt();
        assert!(d <= expected + 1e-12, "{name}: {d}");
    }
}

#[test]
fn hypervolume_of_analytic_fronts() {
    // ZDT1 w.r.t. (1, 1): integral of sqrt(f1) over [0, 1] = 2/3, approached
    // from below by a dense sample.
    let zdt1 = by_name("zdt1").unwrap().true_front(2000);
    let hv = hypervolume(&zdt1, &[1.0, 1.0]).unwrap();
    assert!(hv < 2.0 / 3.0 && hv > 2.0 / 3.0 - 1e-3, "{hv}");
    // DTLZ2 w.r.t. (1, 1, 1): unit cube minus the sphere octant, 1 - pi/6.
    let dtlz2 = by_name("dtlz2").unwrap().true_front(5000);
    let hv = hypervolume(&dtlz2, &[1.0, 1.0, 1.0]).unwrap();
    let exact = 1.0 - std::f64::consts::PI / 6.0;
    assert!(hv < exact && hv > exact - 0.02, "{hv} vs {exact}");
    // DTLZ1 w.r.t. (0.5, 0.5, 0.5): cube 1/8 minus simplex 1/48.
    let dtlz1 = by_name("dtlz1").unwrap().true_front(5000);
    let hv = hypervolume(&dtlz1, &[0.5, 0.5, 0.5]).unwrap();
    let exact = 0.125 - 0.125 / 6.0;
    assert!(hv < exact && hv > exact - 0.005, "{hv} vs {exact}");
}

#[test]
fn normalised_frame_hypervolume_is_scale_free() {
    let front = by_name("zdt1").unwrap().true_front(500);
    let scaled: Vec<Vec<f64>> = front
        .iter()
        .map(|p| vec![100.0 * p[0] - 5.0, 0.01 * p[1] + 3.0])
        .collect();
    let frame = ObjectiveFrame::new(vec![-5.0, 3.0], vec![95.0, 3.01]).unwrap();
    let direct = hypervolume(&front, &[1.1, 1.1]).unwrap();
    let through_frame = frame.hypervolume(&scaled, &[1.1, 1.1]).unwrap();
    assert!(
        (direct - through_frame).abs() < 1e-9,
        "{direct} vs {through_frame}"
    );
}

/// Random three-objective sets: points near the simplex `f1 + f2 + f3 = 1`
/// (mostly mutually non-dominated), some dominated, some duplicated, some
/// sharing coordinates; and integer grids with many ties.
fn random_3d_set(n: usize, rng: &mut Rng, integer: bool) -> Vec<Vec<f64>> {
    let mut pts: Vec<Vec<f64>> = (0..n)
        .map(|_| {
            if integer {
                (0..3).map(|_| rng.below(6) as f64).collect()
            } else {
                let a = rng.next_f64();
                let b = rng.next_f64() * (1.0 - a);
                let lift = rng.next_f64() * 0.2;
                vec![a + lift, b + lift, 1.0 - a - b + lift]
            }
        })
        .collect();
    if n > 3 {
        let copy = pts[1].clone();
        pts.push(copy);
        let mut shared = pts[2].clone();
        shared[0] = pts[0][0];
        pts.push(shared);
    }
    pts
}

#[test]
fn sweep_3d_equals_the_quadratic_sweep_and_the_grid() {
    use haulride_optim::indicators::hypervolume::{sweep_3d, sweep_3d_quadratic};
    let mut rng = Rng::new(99);
    for trial in 0..300 {
        let integer = trial % 3 == 0;
        let n = 1 + rng.below(if trial < 100 { 12 } else { 300 });
        let pts = random_3d_set(n, &mut rng, integer);
        let reference = if integer {
            vec![6.0; 3]
        } else {
            vec![1.5, 1.4, 1.3]
        };
        let inside: Vec<&[f64]> = pts
            .iter()
            .map(|p| p.as_slice())
            .filter(|p| p.iter().zip(&reference).all(|(a, r)| a < r))
            .collect();
        let fast = sweep_3d(inside.clone(), &reference);
        let slow = sweep_3d_quadratic(inside, &reference);
        assert!(
            (fast - slow).abs() <= 1e-12 * slow.abs().max(1.0),
            "trial {trial}: {fast} vs {slow}"
        );
        assert_eq!(hypervolume(&pts, &reference).unwrap(), fast);
        if n <= 12 {
            let grid = grid_hypervolume(&pts, &reference);
            assert!(
                (fast - grid).abs() <= 1e-12 * grid.max(1.0),
                "trial {trial}: {fast} vs grid {grid}"
            );
        }
    }
}

#[test]
fn sweep_3d_hand_made_fronts() {
    use haulride_optim::indicators::hypervolume::sweep_3d;
    // A staircase of three points seen in f3 order, one of which removes
    // two earlier steps at once: at f3 = 0..1 only (1, 3) and (3, 1)
    // (area 4*1 ... in [.., 4]^2: 3*1 + 1*3 - 1*1 = 5, hand-computed),
    // from f3 = 1 the point (0.5, 0.5) dominates both (area 3.5^2 = 12.25).
    let pts: Vec<&[f64]> = vec![&[1.0, 3.0, 0.0], &[3.0, 1.0, 0.0], &[0.5, 0.5, 1.0]];
    let v = sweep_3d(pts, &[4.0, 4.0, 3.0]);
    assert_eq!(v, 5.0 * 1.0 + 12.25 * 2.0);
    // Equal f1: the lower f2 replaces the higher step.
    let pts: Vec<&[f64]> = vec![&[1.0, 2.0, 0.0], &[1.0, 1.0, 1.0]];
    assert_eq!(sweep_3d(pts, &[2.0, 3.0, 2.0]), 1.0 * 1.0 + 2.0 * 1.0);
}
