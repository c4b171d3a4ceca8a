//! Exact three-objective hypervolume: the `O(n log n)` dimension sweep
//! against the former `O(n^2)` sweep, on mutually non-dominated points of
//! the positive octant of the unit sphere (DTLZ2's front).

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

fn bench(c: &mut Criterion) {
    let reference = [1.1, 1.1, 1.1];
    let mut group = c.benchmark_group("hypervolume_3d");
    group.sample_size(10);
    for n in [1_000usize, 10_000] {
        let front = sphere_front(n);
        let points: Vec<&[f64]> = front.iter().map(|p| p.as_slice()).collect();
        group.bench_with_input(BenchmarkId::new("sweep_n_log_n", n), &points, |b, p| {
            b.iter(|| sweep_3d(black_box(p.clone()), &reference))
        });
        group.bench_with_input(BenchmarkId::new("sweep_quadratic", n), &points, |b, p| {
            b.iter(|| sweep_3d_quadratic(black_box(p.clone()), &reference))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
