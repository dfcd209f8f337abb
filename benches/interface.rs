//! Interface benchmarks (docs/speed.md): the compensation trade-off's 21
//! studies, and a key handled and a frame drawn while that sweep runs on the
//! other threads, as it does in the interface; and compare mode: a key and
//! a frame with two knees shown, and both knees' trade-offs.

use std::hint::black_box;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use criterion::{Criterion, criterion_group, criterion_main};
use kneesim::scenario::Scenario;
use kneesim::tradeoff::trade_off;
use kneesim::tui::app::App;
use kneesim::tui::keymap::Action;
use kneesim::tui::theme::Theme;
use kneesim::tui::{press, render_text};

fn trade_off_sweep(c: &mut Criterion) {
    let s = Scenario::embedded();
    let comp50 = s.condition_index("comp50").unwrap();
    c.bench_function("interface/trade-off-sweep-21-studies", |b| {
        b.iter(|| trade_off(black_box(&s), comp50).unwrap())
    });
}

/// A key that moves the cursor, and the 160×48 frame after it, while the
/// trade-off sweep runs without pause in the background.
fn key_during_sweep(c: &mut Criterion) {
    let s = Scenario::embedded();
    let comp50 = s.condition_index("comp50").unwrap();
    let stop = Arc::new(AtomicBool::new(false));
    let background = {
        let (s, stop) = (s.clone(), Arc::clone(&stop));
        std::thread::spawn(move || {
            while !stop.load(Ordering::Relaxed) {
                black_box(trade_off(&s, comp50).unwrap());
            }
        })
    };
    let mut app = App::new(s);
    key_and_frame(c, "interface/key-and-frame-160x48-during-sweep", &mut app);
    stop.store(true, Ordering::Relaxed);
    background.join().unwrap();
}

/// Keys that move the cursor back and forth, each with the 160×48 frame after
/// it, in colour.
fn key_and_frame(c: &mut Criterion, name: &str, app: &mut App) {
    let theme = Theme {
        color: true,
        ..Theme::PLAIN
    };
    let mut forward = true;
    c.bench_function(name, |b| {
        b.iter(|| {
            press(
                app,
                if forward {
                    Action::CursorOn
                } else {
                    Action::CursorBack
                },
                None,
            );
            forward = !forward;
            black_box(render_text(app, 160, 48, theme))
        })
    });
}

/// A key that moves the cursor, and the 160×48 frame after it, with two
/// scenarios shown: the published knee and the knee with a gastrocnemius,
/// every condition's curves of both.
fn key_comparing(c: &mut Criterion) {
    let mut app = App::new(Scenario::embedded())
        .with_comparison(Scenario::open("paper-gastrocnemius").unwrap());
    press(&mut app, Action::CompareScope, None);
    key_and_frame(c, "interface/key-and-frame-160x48-two-scenarios", &mut app);
}

/// Compare mode's trade-off: both knees' comp50 swept, 2 × 21 studies.
fn compare_trade_off(c: &mut Criterion) {
    let mine = Scenario::embedded();
    let theirs = Scenario::open("paper-gastrocnemius").unwrap();
    let (a, b) = (
        mine.condition_index("comp50").unwrap(),
        theirs.condition_index("comp50").unwrap(),
    );
    let mut group = c.benchmark_group("interface");
    group.sample_size(10);
    group.bench_function("compare-trade-off-two-knees-21-studies", |bench| {
        // The interface's sweeps thread does one after the other (each
        // sweep's studies solve in parallel).
        bench.iter(|| {
            (
                trade_off(black_box(&mine), a).unwrap(),
                trade_off(black_box(&theirs), b).unwrap(),
            )
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    trade_off_sweep,
    key_during_sweep,
    key_comparing,
    compare_trade_off
);
criterion_main!(benches);
