//! The interface, headless: frames drawn into ratatui's `TestBackend` and
//! snapshotted with insta under snapshots/, every terminal size, and random
//! key sequences.

use std::time::Duration;

use kneesim::ligament::Ligament;
use kneesim::scenario::Scenario;
use kneesim::tui::app::{App, Control, PlotKind};
use kneesim::tui::keymap::{action_for, parse_keys};
use kneesim::tui::view::Theme;
use kneesim::tui::{apply, render_text};
use proptest::prelude::*;

const THEME: Theme = Theme {
    color: false,
    ascii: false,
};

fn app() -> App {
    App::new(Scenario::embedded(), None)
}

/// Presses keys as `kneesim render --keys` does.
fn press(app: &mut App, keys: &str) {
    for key in parse_keys(keys).unwrap() {
        if let Some(action) = action_for(key) {
            apply(app, action, None);
        }
    }
}

/// A frame, with the solve time (which varies from run to run) fixed.
fn frame(app: &mut App, width: u16, height: u16) -> String {
    app.solve_time = Duration::from_micros(4900);
    render_text(app, width, height, THEME)
}

macro_rules! snapshot {
    ($name:expr, $text:expr) => {
        insta::with_settings!({ snapshot_path => "../snapshots", prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

#[test]
fn every_plot_at_80x24_and_160x48() {
    for plot in PlotKind::ALL {
        let mut a = app();
        a.plot = plot;
        a.cursor = 20;
        snapshot!(format!("plot-{}-80x24", plot.key()), frame(&mut a, 80, 24));
        snapshot!(
            format!("plot-{}-160x48", plot.key()),
            frame(&mut a, 160, 48)
        );
    }
}

#[test]
fn help_overlay() {
    let mut a = app();
    press(&mut a, "?");
    snapshot!("help-80x24", frame(&mut a, 80, 24));
}

#[test]
fn knee_schematic_at_three_samples() {
    for sample in [2usize, 30, 55] {
        let mut a = app();
        a.cursor = sample - 1;
        // At 160×48 the knee has a panel of its own.
        snapshot!(format!("knee-sample-{sample}"), frame(&mut a, 160, 48));
    }
}

#[test]
fn too_small_terminal_says_what_it_needs() {
    let text = frame(&mut app(), 60, 20);
    assert!(text.contains("at least 80×24"), "{text}");
    snapshot!("too-small-60x20", text);
}

#[test]
fn condition_change() {
    let mut a = app();
    press(&mut a, "2");
    snapshot!("keys-condition-acld", frame(&mut a, 80, 24));
}

#[test]
fn compensation_raised_from_50_to_75_percent() {
    let mut a = app();
    // comp50, the hamstring plot, the compensation control, and the cursor in
    // the compensation window (27.5% of the cycle).
    press(&mut a, "3p");
    a.select_control(Control::Compensation);
    a.cursor = 19;
    let at_50 = frame(&mut a, 80, 24);
    press(&mut a, "<Right><Right><Right><Right><Right>");
    let at_75 = frame(&mut a, 80, 24);
    assert!(at_50.contains("compensation         50 %"), "{at_50}");
    assert!(at_75.contains("compensation         75 %"), "{at_75}");
    assert_ne!(
        at_50.replace("50 %", "75 %"),
        at_75,
        "the plot must change, not only the control"
    );
    snapshot!("keys-compensation-50", at_50);
    snapshot!("keys-compensation-75", at_75);
}

#[test]
fn ligament_cut() {
    let mut a = app();
    a.select_control(Control::Ligament(Ligament::Mcl));
    press(&mut a, "<Right>");
    let text = frame(&mut a, 80, 24);
    assert!(text.contains("MCL                   cut"), "{text}");
    snapshot!("keys-cut-mcl", text);
}

/// Every size from 1×1 to 300×100 draws without panicking.
#[test]
fn no_size_panics() {
    use rayon::prelude::*;
    (1..=300u16).into_par_iter().for_each_init(app, |a, width| {
        for height in 1..=100u16 {
            let text = render_text(a, width, height, THEME);
            assert_eq!(text.lines().count(), height as usize);
        }
    });
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// Random key sequences never panic and never put a NaN on screen.
    #[test]
    fn random_keys_are_safe(keys in proptest::collection::vec(prop_oneof![
        Just("<Left>"), Just("<Right>"), Just("<Up>"), Just("<Down>"), Just("<S-Left>"), Just("<S-Right>"),
        Just("<Tab>"), Just("<S-Tab>"), Just("<Space>"), Just("1"), Just("2"), Just("3"), Just("4"), Just("9"),
        Just("a"), Just("p"), Just("P"), Just("v"), Just("r"), Just("?"), Just("e"), Just("s"), Just("H"), Just("L"),
    ], 0..40)) {
        let mut a = app();
        press(&mut a, &keys.concat());
        for (w, h) in [(80, 24), (160, 48)] {
            let text = frame(&mut a, w, h);
            let bad = text.split(|c: char| c.is_whitespace() || c == '│').any(|t| matches!(t, "NaN" | "inf" | "-inf"));
            prop_assert!(!bad, "{}", text);
        }
    }
}

#[test]
fn export_and_save_write_new_files_that_load_back() {
    let dir = std::env::temp_dir().join(format!("kneesim-tui-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut a = app();
    // Edit: comp50 at 75%, and cut the MCL everywhere.
    press(&mut a, "3");
    a.select_control(Control::Compensation);
    press(&mut a, "<Right><Right><Right><Right><Right>");
    a.select_control(Control::Ligament(Ligament::Mcl));
    press(&mut a, "<Right>");
    let edited = a.study.clone();
    for action in [
        kneesim::tui::keymap::Action::Save,
        kneesim::tui::keymap::Action::Save,
        kneesim::tui::keymap::Action::Export,
    ] {
        apply(&mut a, action, Some(&dir));
        assert!(
            a.message
                .as_deref()
                .is_some_and(|m| m.contains("written to")),
            "{:?}",
            a.message
        );
    }
    // Saving twice writes a second file: nothing is overwritten.
    assert!(dir.join("kneesim-edited.toml").exists() && dir.join("kneesim-edited-2.toml").exists());
    let reloaded = Scenario::load(&dir.join("kneesim-edited.toml")).unwrap();
    assert_eq!(
        reloaded.run_study(),
        edited,
        "the saved scenario loads back to the edited study"
    );
    let csv = std::fs::read_to_string(dir.join("kneesim-results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 4 * 70);
    assert!(csv.starts_with("condition,pct,"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The README's keys table is the key map's help, line for line.
#[test]
fn readme_lists_every_key() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    for (keys, what) in kneesim::tui::keymap::help_lines() {
        let row = format!("| {keys} | {what} |");
        assert!(readme.contains(&row), "README lacks the row {row}");
    }
}
