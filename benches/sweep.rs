//! Benchmarks of many studies (docs/speed.md): a 21-point sweep of the
//! 50 % compensation's fraction, and a robustness study of 20 knees, on every
//! core; and the unit of batch work on one core: a robustness knee (its
//! scenario built, studied and its claims judged) and one calibration
//! evaluation (the fitted scenario built, studied and scored).

use std::sync::atomic::AtomicUsize;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kneesim::calibrate::{Calibration, TargetSet};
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

fn one_core() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
}

/// Knees differ in cost (a knee with infeasible samples costs several
/// times one without), so a robustness knee is timed as the ten knees of a
/// 10-knee run (seed 1), one after another on one core: criterion reports
/// their time and their rate, a knee a tenth of it.
fn robustness_knee(c: &mut Criterion) {
    let study = Robustness::new(Scenario::embedded(), ClaimSet::paper(), 10, 1).unwrap();
    let one = one_core();
    let mut group = c.benchmark_group("robustness");
    group.sample_size(10);
    group.throughput(Throughput::Elements(10));
    group.bench_function("knee-one-core", |b| {
        b.iter(|| one.install(|| (0..10).map(|k| study.knee(k)).collect::<Vec<_>>()))
    });
    group.finish();
}

/// One evaluation of the default's calibration against the published
/// healthy-knee figures, at its starting values.
fn calibration_evaluation(c: &mut Criterion) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let targets = TargetSet::load(&root.join("scenarios/targets/paper-healthy.toml")).unwrap();
    let calibration = Calibration::new(Scenario::embedded(), targets).unwrap();
    let values = calibration.initial_values();
    let one = one_core();
    c.bench_function("calibration/evaluation-one-core", |b| {
        b.iter(|| one.install(|| calibration.cost(&values)))
    });
}

criterion_group!(
    benches,
    sweep_21_points,
    robustness_20_knees,
    robustness_knee,
    calibration_evaluation
);
criterion_main!(benches);
