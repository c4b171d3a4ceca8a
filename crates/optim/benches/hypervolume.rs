//! Exact three-objective hypervolume: the `O(n log n)` dimension sweep
//! against the former `O(n^2)` sweep, on mutually non-dominated points of
//! the positive octant of the unit sphere (DTLZ2's front) and on a front
//! whose 2-D staircase holds every point (the quadratic sweep's worst case).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use haulride_optim::indicators::hypervolume::{sweep_3d, sweep_3d_quadratic};
use haulride_optim::rng::Rng;
use std::hint::black_box;

fn sphere_front(n: usize) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(7);
    (0..n)
        .map(|_| {
            let v: Vec<f64> = (0..3).map(|_| rng.next_f64() + 1e-9).collect();
            let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            v.iter().map(|x| x / norm).collect()
        })
        .collect()
}

/// The worst case of the quadratic sweep: every point stays on the 2-D
/// staircase (`f2 = 1 - f1`, `f3` random), so it grows to `n` steps.
fn staircase_front(n: usize) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(8);
    (0..n)
        .map(|_| {
            let t = rng.next_f64();
            vec![t, 1.0 - t, rng.next_f64()]
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let reference = [1.1, 1.1, 1.1];
    let mut group = c.benchmark_group("hypervolume_3d");
    group.sample_size(10);
    for (shape, n) in [
        ("sphere", 1_000usize),
        ("sphere", 10_000),
        ("staircase", 1_000),
        ("staircase", 10_000),
    ] {
        let front = if shape == "sphere" {
            sphere_front(n)
        } else {
            staircase_front(n)
        };
        let points: Vec<&[f64]> = front.iter().map(|p| p.as_slice()).collect();
        group.bench_with_input(
            BenchmarkId::new(format!("sweep_n_log_n/{shape}"), n),
            &points,
            |b, p| b.iter(|| sweep_3d(black_box(p.clone()), &reference)),
        );
        group.bench_with_input(
            BenchmarkId::new(format!("sweep_quadratic/{shape}"), n),
            &points,
            |b, p| b.iter(|| sweep_3d_quadratic(black_box(p.clone()), &reference)),
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
