//! Two knees: `kneesim render` (and the interface) open a second scenario
//! with `--compare` or a second `--scenario`, read-only beside the edited
//! one; the scenario picker (`O`) opens another scenario or compares with
//! one; a scenario that cannot be read is refused, naming it.

use super::*;

/// As `snapshot!`, from this folder.
macro_rules! snapshot {
    ($name:expr, $text:expr) => {
        insta::with_settings!({ snapshot_path => "../../snapshots", prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// `kneesim render ARGS`, from the checkout.
fn render(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .arg("render")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("kneesim runs")
}

fn text(out: &std::process::Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

#[test]
fn render_compares_two_knees() {
    let args = [
        "--scenario",
        "paper",
        "--compare",
        "paper-gastrocnemius",
        "--size",
        "160x48",
    ];
    let first = text(&render(&args));
    for shows in [
        "comparing paper with paper-gastrocnemius",
        "healthy peaks",
        "difference",
        "read-only",
        "ATT (mm)",
    ] {
        assert!(first.contains(shows), "no {shows:?}\n{first}");
    }
    snapshot!("compare-160x48", first.clone());
    assert_eq!(text(&render(&args)), first, "the same bytes on every run");
    // A second --scenario is --compare.
    let twice = [
        "--scenario",
        "paper",
        "--scenario",
        "paper-gastrocnemius",
        "--size",
        "160x48",
    ];
    assert_eq!(text(&render(&twice)), first);
    // The selected condition's peaks, for both knees.
    let comp50 = text(&render(&[
        "--compare",
        "paper-gastrocnemius",
        "--condition",
        "comp50",
    ]));
    assert!(comp50.contains("comp50 peaks"), "{comp50}");
}

#[test]
fn a_compared_scenario_that_cannot_be_read_is_refused() {
    let out = render(&["--compare", "no-such-knee.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--compare") && err.contains("no-such-knee.toml"),
        "{err}"
    );
    let out = render(&["--scenario", "paper", "--scenario", "no-such-knee.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-knee.toml"));
    let out = render(&[
        "--scenario",
        "paper",
        "--scenario",
        "substitute",
        "--compare",
        "physiological",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("at most two scenarios"));
}

#[test]
fn the_picker_opens_a_scenario_or_compares_with_one() {
    let picker = text(&render(&["--keys", "O"]));
    assert!(picker.contains("open a scenario (Esc closes)"), "{picker}");
    for b in kneesim::scenario::BUILTINS {
        assert!(picker.contains(b.name), "{} missing\n{picker}", b.name);
    }
    assert!(picker.contains("(shown)"), "{picker}");
    let opened = text(&render(&["--keys", "O<Down><Down><Enter>"]));
    assert!(opened.contains("opened paper-gastrocnemius"), "{opened}");
    let compared = text(&render(&["--keys", "O<Down><Down>C"]));
    assert!(
        compared.contains("comparing paper with paper-gastrocnemius"),
        "{compared}"
    );
    let closed = text(&render(&["--keys", "O<Down><Down>C<Esc><Esc>"]));
    assert!(!closed.contains("comparing paper with"), "{closed}");
    // A file named on the command line is offered too.
    let file = text(&render(&[
        "--scenario",
        "scenarios/substitute.toml",
        "--keys",
        "O",
    ]));
    assert!(file.contains("scenarios/substitute.toml"), "{file}");
    // With unsaved edits, Enter asks first.
    let asked = text(&render(&["--keys", "<Tab><Down><Right>O<Down><Enter>"]));
    assert!(asked.contains("unsaved edits"), "{asked}");
    assert!(asked.contains("open a scenario"), "still picking\n{asked}");
}

/// In a model, in the same process: the picker's choice, then `t` sweeps
/// both knees, and `--ascii` frames stay ASCII while comparing.
#[test]
fn comparing_in_ascii_and_in_the_trade_off() {
    let other = Scenario::open("paper-gastrocnemius").unwrap();
    let mut a = app().with_comparison(other);
    keys(&mut a, "t");
    let c = a.comparison().unwrap();
    assert!(matches!(
        c.tradeoff(),
        kneesim::tui::app::TradeOffState::Ready { .. }
    ));
    let frame = render_text(&a, 80, 24, ASCII);
    assert!(frame.is_ascii(), "{frame}");
    assert!(frame.contains("comparing paper with paper-gastrocnemius"));
}
