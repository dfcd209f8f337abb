//! What a frame cannot show is marked and can be reached: the readout's
//! rows beyond its height, the scenario's warnings, the help's end; and
//! what it shows reads right: numbers apart, the cursor beside the ticks,
//! the peaks' cells explained, 1 × MIF on the trade-off, no "most loaded"
//! ligament that carries nothing.

use super::*;
use kneesim::scenario::BUILTINS;

/// As `snapshot!`, from this folder.
macro_rules! snapshot {
    ($name:expr, $text:expr) => {
        insta::with_settings!({ snapshot_path => "../../snapshots", prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

fn builtin(name: &str) -> App {
    let b = BUILTINS.iter().find(|b| b.name == name).unwrap();
    App::new(Scenario::from_builtin(b))
}

/// Every built-in at 80×24 draws its plot (no "enlarge the terminal").
#[test]
fn every_builtin_draws_its_plot_at_80x24() {
    for b in BUILTINS {
        let mut a = App::new(Scenario::from_builtin(b));
        for mode in ["", "m", "m"] {
            keys(&mut a, mode);
            let text = frame(&mut a, 80, 24, PLAIN);
            assert!(!text.contains("enlarge"), "{}:\n{text}", b.name);
        }
    }
    let mut a = builtin("substitute");
    snapshot!("fit-substitute-80x24", frame(&mut a, 80, 24, PLAIN));
}

/// In strips every condition has rows of its own, and no row of the graph
/// is left over.
#[test]
fn strips_share_the_rows() {
    let mut a = app();
    keys(&mut a, "m");
    // At 80×24 four strips would have two rows each, too few for a scale:
    // the overlay is drawn, and the frame says what strips need.
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("strips need 12 rows: f"), "{text}");
    assert!(!text.contains("one strip per condition"), "{text}");
    // The presentation view has the rows.
    keys(&mut a, "f");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("one strip per condition"), "{text}");
    let rows = kneesim::tui::view::plot_graph_rows(&a, 80, 24, &PLAIN).unwrap();
    assert!(rows >= 16, "{rows}\n{text}");
    // Each condition's glyph in the gutter of its strip, on its own row.
    let gutter_rows = text
        .lines()
        .filter(|l| {
            l.split('║').nth(1).is_some_and(|inside| {
                ["●", "◆", "■", "▲"].iter().any(|g| {
                    inside.starts_with(&format!("  {g}")) || inside.starts_with(&format!(" {g}"))
                })
            })
        })
        .count();
    assert_eq!(gutter_rows, 4, "{text}");
    snapshot!("fit-strips-80x24", text);
}

/// `1 c` hides the healthy knee: every other condition's rows are in the
/// readout, those that do not fit marked, and the condition keys show them.
#[test]
fn the_readout_marks_and_reaches_what_does_not_fit() {
    let mut a = app();
    keys(&mut a, "1c");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains(" more (keys 1–4) "), "{text}");
    assert!(text.contains("↓ "), "{text}");
    assert!(!text.contains("│▲ comp100"), "{text}");
    keys(&mut a, "4");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("│▲ comp100"), "{text}");
    assert!(text.contains("↑ 2 more (keys 1–4)"), "{text}");
    let ascii = frame(&mut a, 80, 24, ASCII);
    assert!(ascii.contains("^ 2 more (keys 1-4)"), "{ascii}");
    snapshot!("fit-readout-scrolled-80x24", text);
}

/// A value above 1 × MIF keeps a space from its neighbour, however long
/// the names (`comp100 [95%]`).
#[test]
fn starred_values_do_not_touch() {
    for (keys_pressed, name) in [
        ("3<Tab><Down><S-Right><S-Right>", "comp50 [100%]"),
        ("4<Tab><Down><S-Left>", "comp100 [75%]"),
        ("4<Tab><Down><Left>", "comp100 [95%]"),
    ] {
        let mut a = app();
        keys(&mut a, keys_pressed);
        for (w, h) in [(80, 24), (120, 40), (160, 48)] {
            let text = frame(&mut a, w, h, PLAIN);
            assert!(text.contains(name), "{keys_pressed} {w}x{h}\n{text}");
            for token in text.split(|c: char| c.is_whitespace() || "│║".contains(c)) {
                let digits = token.chars().any(|c| c.is_ascii_digit());
                let star_inside = token.trim_end_matches('*').contains('*');
                assert!(
                    !(digits && (token.matches('.').count() > 1 || star_inside)),
                    "{keys_pressed} {w}x{h}: {token}\n{text}"
                );
            }
        }
    }
}

/// The cursor's `↑` stands in its own column, next to no tick label.
#[test]
fn the_cursor_mark_leaves_the_ticks_whole() {
    let mut a = app();
    let n = a.samples();
    keys(&mut a, &"<lt>".repeat(10));
    for _ in 0..n {
        for (w, h) in [(80, 24), (140, 40)] {
            let text = frame(&mut a, w, h, PLAIN);
            let lines: Vec<&str> = text.lines().collect();
            let axis = lines
                .windows(2)
                .find(|l| l[0].contains('↑') && l[1].contains("stance"))
                .unwrap_or_else(|| panic!("no axis with the cursor\n{text}"))[0];
            let c: Vec<char> = axis.chars().collect();
            let at = c.iter().position(|&ch| ch == '↑').unwrap();
            assert!(
                !c[at - 1].is_ascii_digit() && !c[at + 1].is_ascii_digit(),
                "{axis}"
            );
        }
        keys(&mut a, ".");
    }
}

/// A scenario's warnings are counted on the status line, with the key that
/// reads them, and read first in the help.
#[test]
fn warnings_are_readable() {
    let mut a = builtin("substitute");
    let text = frame(&mut a, 80, 24, PLAIN);
    let status = text.lines().last().unwrap();
    assert!(status.contains("2 warnings (? to read)"), "{status}");
    keys(&mut a, "?");
    let help = frame(&mut a, 80, 24, PLAIN);
    assert!(help.contains("Warnings of this scenario"), "{help}");
    assert!(
        help.contains("- condition `healthy`: the normal hamstring activation is below"),
        "{help}"
    );
    snapshot!("fit-warnings-help-80x24", help);
    // The paper's study has none: the help starts with the keys.
    let mut a = app();
    assert!(!frame(&mut a, 80, 24, PLAIN).contains("warning"));
    keys(&mut a, "?");
    assert!(!frame(&mut a, 80, 24, PLAIN).contains("Warnings"));
}

/// The help scrolls to its last line, marked, at the smallest size.
#[test]
fn the_help_ends_in_view() {
    let mut a = app();
    keys(&mut a, "?");
    kneesim::tui::fit(&mut a, 80, 24, PLAIN);
    let first = frame(&mut a, 80, 24, PLAIN);
    assert!(first.contains(" more (↑↓ Space) "), "{first}");
    // Space pages down, as in a pager, and keeps the help open.
    keys(&mut a, "<Space>");
    let paged = frame(&mut a, 80, 24, PLAIN);
    assert!(paged.contains("help and keys") && paged != first, "{paged}");
    keys(&mut a, &"<Down>".repeat(300));
    kneesim::tui::fit(&mut a, 80, 24, PLAIN);
    let end = frame(&mut a, 80, 24, PLAIN);
    assert!(end.contains(kneesim::tui::view::HELP_END), "{end}");
    assert!(end.contains("back to the top"), "{end}");
    // The glossary is the catalogue's: every short label with its label.
    for o in outputs::catalogue().iter().filter(|o| o.key != "pct") {
        if o.presence == outputs::Presence::Always {
            let help = kneesim::tui::view::glossary(&a, &PLAIN).join("\n");
            assert!(
                help.contains(&format!("{}  ", o.short_with_unit())) && help.contains(&o.label),
                "{}",
                o.key
            );
        }
    }
}

/// The trade-off's activations are drawn against 1 × MIF.
#[test]
fn the_trade_off_marks_one_mif() {
    let mut a = app();
    keys(&mut a, "3t");
    let text = frame(&mut a, 160, 48, PLAIN);
    assert!(text.contains("1 × MIF"), "{text}");
    let ascii = frame(&mut a, 160, 48, ASCII);
    assert!(ascii.contains("1 x MIF"), "{ascii}");
}

/// The peaks say what a cell holds.
#[test]
fn the_peaks_explain_their_cells() {
    let mut a = app();
    keys(&mut a, "vvv");
    for (w, h) in [(80, 24), (140, 40), (160, 48), (200, 60)] {
        let text = frame(&mut a, w, h, PLAIN);
        assert!(text.contains("change vs healthy"), "{w}x{h}\n{text}");
    }
    let wide = frame(&mut a, 240, 60, PLAIN);
    assert!(
        wide.contains("peak (% of cycle at it) change vs healthy"),
        "{wide}"
    );
}

/// The knee names the most loaded ligament only where one carries load.
#[test]
fn no_ligament_is_most_loaded_with_nothing() {
    let mut said_none = false;
    for b in BUILTINS {
        let mut a = App::new(Scenario::from_builtin(b));
        keys(&mut a, "vv");
        for c in 1..=a.scenario().conditions.len() {
            keys(&mut a, &format!("{c}{}", "<lt>".repeat(10)));
            for _ in 0..a.samples() {
                let text = frame(&mut a, 80, 24, PLAIN);
                said_none |= text.contains("no ligament loaded");
                if let Some(at) = text.find("most loaded: ") {
                    let line = text[at..].lines().next().unwrap();
                    assert!(!line.contains(" 0 N"), "{} {c}: {line}\n{text}", b.name);
                }
                keys(&mut a, ".");
            }
        }
    }
    assert!(said_none, "no sample without a loaded ligament");
}
