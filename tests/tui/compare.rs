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
        "at 7.2%",
        "peaks",
        "2nd-1st",
        "1st paper · 2nd paper-gastrocnemius (read-only)",
        "anterior tibial translation (mm)",
        "paper: ● healthy",
        "paper-gastrocnemius: ○ healthy",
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
    // The selected condition's values and peaks, for both knees.
    let comp50 = text(&render(&[
        "--compare",
        "paper-gastrocnemius",
        "--condition",
        "comp50",
    ]));
    assert!(
        comp50
            .lines()
            .any(|l| l.contains("comp50") && l.contains("ATT mm") && l.contains("PF N")),
        "{comp50}"
    );
    assert!(comp50.contains("1st at 7.2%"), "{comp50}");
    // At 80×24 the peaks are a key away, and said so.
    assert!(comp50.contains("peaks: Shift-Tab"), "{comp50}");
    let peaks = text(&render(&[
        "--compare",
        "paper-gastrocnemius",
        "--condition",
        "comp50",
        "--keys",
        "<S-Tab>",
    ]));
    assert!(
        peaks.contains("1st peak") && peaks.contains("2nd peak"),
        "{peaks}"
    );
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
    assert!(
        picker.contains("open a scenario (Esc or q closes)"),
        "{picker}"
    );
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

/// `--knees`: a cohort's knees are offered in the picker by their labels,
/// said to be knees of the cohort; the first knee opens where no
/// `--scenario` is given; Enter opens a knee and C compares with one.
#[test]
fn a_cohorts_knees_are_in_the_picker() {
    let cohort = ["--knees", "scenarios/cohort/cohort.toml"];
    let with = |keys: &str| text(&render(&[&cohort[..], &["--keys", keys]].concat()));
    let picker = with("O");
    // The manifest's first knee is the built-in physiological knee.
    assert!(
        picker.contains("physiological            (shown)"),
        "{picker}"
    );
    for label in ["subject01 ", "subject01-35 "] {
        assert!(picker.contains(label), "{label} missing\n{picker}");
    }
    let at_knee = with("O<Down><Down><Down>");
    assert!(
        at_knee.contains("knee \"subject01-35\" of the cohort"),
        "{at_knee}"
    );
    assert!(at_knee.contains("winter-and-subject01"), "{at_knee}");
    let opened = with("O<Down><Down><Down><Enter>");
    assert!(opened.contains("opened subject01-35"), "{opened}");
    let compared = with("O<Down><Down>C");
    assert!(
        compared.contains("comparing with subject01 (read-only)"),
        "{compared}"
    );
    // A knee whose file is missing is refused where the manifest names it.
    let out = render(&["--knees", "tests/fixtures/cohort/missing-file.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains("missing-file.toml:10:12"), "{said}");
    // A manifest that cannot be read is refused, naming it.
    let out = render(&["--knees", "tests/fixtures/cohort/duplicate-label.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(
        said.contains("--knees: ") && said.contains("again"),
        "{said}"
    );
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
    // Both sweeps, named; each strip reads both at the current fraction.
    assert!(frame.contains("& paper  S paper-gastrocnemius"), "{frame}");
    assert!(
        frame.contains("peak hamstring activation (MIF): 1.44 vs 0.68"),
        "{frame}"
    );
    keys(&mut a, "t");
    let frame = render_text(&a, 80, 24, ASCII);
    assert!(frame.contains("comparing paper with paper-gastrocnemius"));
}

fn compared(name: &str) -> App {
    app().with_comparison(Scenario::open(name).unwrap())
}

/// Compare mode's frames: the cycle plot with both knees overlaid (the
/// selected condition's, then every shown one's with `b`), in strips, and
/// the trade-off, at 80×24 and 160×48, without colour, in ASCII, and in
/// colour (the compared knee's curves dimmed).
#[test]
fn compare_mode_frames() {
    let views = [
        ("overlay", ""),
        ("overlay-all", "b"),
        ("strips", "bm"),
        ("tradeoff", "3t"),
    ];
    for (view, k) in views {
        for (w, h) in [(80, 24), (160, 48)] {
            let mut a = compared("paper-gastrocnemius");
            keys(&mut a, k);
            snapshot!(
                format!("compare-{view}-{w}x{h}"),
                render_text(&a, w, h, PLAIN)
            );
            snapshot!(
                format!("compare-{view}-{w}x{h}-ascii"),
                render_text(&a, w, h, ASCII)
            );
        }
    }
    let mut a = compared("paper-gastrocnemius");
    keys(&mut a, "4");
    snapshot!(
        "compare-comp100-80x24-colour",
        coloured(&mut a, 80, 24, COLOUR)
    );
}

/// The compared knee's curve is its own samples at their own % of cycle,
/// whatever their number: a knee of half the samples overlays the same
/// cycle, and the readout reads its sample nearest the cursor.
#[test]
fn a_knee_with_other_samples_overlays_by_percent_of_cycle() {
    let mut half = Scenario::open("paper-gastrocnemius").unwrap();
    half.name = "half".into();
    half.gait.samples = half.gait.samples.into_iter().step_by(2).collect();
    let n = half.gait.samples.len();
    let pct: Vec<f64> = half.gait.samples.iter().map(|s| s.pct).collect();
    let mut a = app().with_comparison(half);
    assert!(n < a.samples());
    keys(&mut a, "b");
    let all = series(&a, &PLAIN);
    let theirs: Vec<_> = all.iter().filter(|s| s.kind.is_compared()).collect();
    assert_eq!(theirs.len(), a.scenario().conditions.len());
    for s in theirs {
        assert_eq!(s.values.len(), n);
        assert_eq!(s.pct, pct);
    }
    // Past the compared knee's last sample, the readout reads its last,
    // and says where it is.
    keys(&mut a, &">".repeat(10));
    let last = pct.last().unwrap();
    let text = render_text(&a, 160, 48, PLAIN);
    let said = format!("1st paper · 2nd half (read-only) at {last:.1}%");
    assert!(text.contains(&said), "{said}\n{text}");
}

/// Where the compared knee has no condition of the selected one's name,
/// the plot and the readout say so; a difference plot draws the compared
/// knee's difference from its own healthy knee.
#[test]
fn a_missing_condition_and_differences() {
    let mut other = Scenario::open("paper-gastrocnemius").unwrap();
    other.conditions.truncate(2);
    let mut a = app().with_comparison(other);
    keys(&mut a, "4");
    let text = render_text(&a, 80, 24, PLAIN);
    assert!(text.contains("no comp100"), "{text}");
    assert!(text.contains("has no condition comp100"), "{text}");
    let mut a = compared("paper-gastrocnemius");
    keys(&mut a, "2mm");
    let s = series(&a, &PLAIN);
    let theirs = s.iter().find(|s| s.kind.is_compared()).expect("acld's");
    let c = a.comparison().unwrap().study();
    let o = outputs::find("att_mm").unwrap();
    let att = |i: usize, k: usize| o.value(&c.conditions[i].samples[k]).unwrap();
    let k = 10;
    let want = att(1, k) - att(0, k);
    assert!((theirs.values[k].unwrap() - want).abs() < 1e-9);
}

/// `b` says what it is for when there is nothing compared; while
/// comparing, the legend says which conditions the compared knee shows.
#[test]
fn b_chooses_the_selected_condition_or_every_one() {
    let mut a = app();
    keys(&mut a, "b");
    assert!(a.message().unwrap().contains("comparing"));
    let mut a = compared("paper-gastrocnemius");
    let count = |a: &App| {
        series(a, &PLAIN)
            .iter()
            .filter(|s| s.kind.is_compared())
            .count()
    };
    assert_eq!(count(&a), 1);
    // The legend says what is shown, then what b shows instead.
    let text = render_text(&a, 160, 48, PLAIN);
    assert!(
        text.contains("(selected condition only; b: every one)")
            || text.contains("(selected only; b: all)")
            || text.contains("(one; b: all)"),
        "{text}"
    );
    keys(&mut a, "b");
    assert_eq!(count(&a), 4);
    let text = render_text(&a, 160, 48, PLAIN);
    assert!(
        text.contains("(every shown condition; b: selected only)")
            || text.contains("(every condition; b: one)")
            || text.contains("(all; b: one)"),
        "{text}"
    );
    // Hiding a condition hides both knees' curves of it.
    keys(&mut a, "2c");
    assert_eq!(count(&a), 3);
}
