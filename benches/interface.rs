//! Interface benchmarks (README: "Speed"): the compensation trade-off's 21
//! studies, and a key handled and a frame drawn while that sweep runs on the
//! other threads, as it does in the interface.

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
    let mut app = App::new(s, None);
    let theme = Theme {
        color: true,
        ..Theme::PLAIN
    };
    let mut forward = true;
    c.bench_function("interface/key-and-frame-160x48-during-sweep", |b| {
        b.iter(|| {
            press(
                &mut app,
                if forward {
                    Action::CursorOn
                } else {
                    Action::CursorBack
                },
                None,
            );
            forward = !forward;
            black_box(render_text(&app, 160, 48, theme))
        })
    });
    stop.store(true, Ordering::Relaxed);
    background.join().unwrap();
}

criterion_group!(benches, trade_off_sweep, key_during_sweep);
criterion_main!(benches);
