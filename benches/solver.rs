//! Solver benchmarks: one sample, one whole 70-sample cycle of each knee with the
//! normal activation, and the whole study (docs/speed.md).

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use kneesim::ligament::LigamentSet;
use kneesim::scenario::Scenario;
use kneesim::solver::{SampleProblem, WarmStart, solve_cycle};

fn scenario() -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/substitute.toml"))
        .unwrap()
}

fn one_sample(c: &mut Criterion) {
    let s = scenario();
    let loads = s.loads();
    let activations = s.normal_activations();
    // Mid-stance (20 % of the cycle), started cold from X_ref as the first sample is.
    let i = 14;
    c.bench_function("sample/healthy-20pct-cold", |b| {
        b.iter(|| {
            SampleProblem::new(&s.model, black_box(loads[i]), LigamentSet::EMPTY)
                .solve(activations[i], WarmStart::default())
        })
    });
}

fn one_cycle(c: &mut Criterion) {
    let s = scenario();
    let loads = s.loads();
    let activations = s.normal_activations();
    for (name, cut) in [("healthy", LigamentSet::EMPTY), ("acld", LigamentSet::ACL)] {
        c.bench_function(&format!("cycle/{name}"), |b| {
            b.iter(|| solve_cycle(&s.model, black_box(&loads), &activations, cut))
        });
    }
}

/// The whole four-condition study (minimum activation of both knees and both
/// compensation searches included), on one core and on every core.
fn whole_study(c: &mut Criterion) {
    let s = scenario();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    c.bench_function("study/one-core", |b| {
        b.iter(|| one.install(|| s.run_study()))
    });
    c.bench_function("study/all-cores", |b| b.iter(|| s.run_study()));
}

/// What the interface does on a keypress: re-solve the whole study and draw a
/// 160×48 frame.
fn resolve_and_frame(c: &mut Criterion) {
    use kneesim::tui::app::{App, Control, Focus};
    use kneesim::tui::keymap::Action;
    use kneesim::tui::render_text;
    use kneesim::tui::theme::Theme;
    let mut app = App::new(Scenario::embedded()).with_focus(Focus::Controls);
    app.select_control(Control::Slope);
    let theme = Theme {
        color: true,
        ..Theme::PLAIN
    };
    let mut up = true;
    c.bench_function("interface/re-solve-and-frame-160x48", |b| {
        b.iter(|| {
            kneesim::tui::press(
                &mut app,
                if up {
                    Action::Increase
                } else {
                    Action::Decrease
                },
                None,
            );
            up = !up;
            black_box(render_text(&app, 160, 48, theme))
        })
    });
}

criterion_group!(
    benches,
    one_sample,
    one_cycle,
    whole_study,
    resolve_and_frame
);
criterion_main!(benches);
