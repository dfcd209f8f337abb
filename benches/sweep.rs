//! Benchmarks of many studies (README: "Speed"): a 21-point sweep of the
//! 50 % compensation's fraction, and a robustness study of 20 knees, on every
//! core.

use std::sync::atomic::AtomicUsize;

use criterion::{Criterion, criterion_group, criterion_main};
use kneesim::robustness::{ClaimSet, Robustness};
use kneesim::scenario::Scenario;
use kneesim::sweep::{self, Axis};

fn sweep_21_points(c: &mut Criterion) {
    let s = Scenario::embedded();
    let axes = [Axis::parse("conditions[2].activation.compensate.fraction=0:1:0.05").unwrap()];
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.bench_function("21-points", |b| {
        b.iter(|| {
            let points = sweep::points(&s, &axes).unwrap();
            assert_eq!(points.len(), 21);
            sweep::run(&points, &AtomicUsize::new(0), |_, study| {
                study.conditions.len()
            })
        })
    });
    group.finish();
}

fn robustness_20_knees(c: &mut Criterion) {
    let study = Robustness::new(Scenario::embedded(), ClaimSet::paper(), 20, 1).unwrap();
    let mut group = c.benchmark_group("robustness");
    group.sample_size(10);
    group.bench_function("20-knees", |b| {
        b.iter(|| study.run(0..20, &AtomicUsize::new(0)))
    });
    group.finish();
}

criterion_group!(benches, sweep_21_points, robustness_20_knees);
criterion_main!(benches);
