//! Typing a line: a control's value (Enter on a focused control), and the
//! name a save or an export is written under (`s`, `e`, with a free name
//! offered). Refusals say why and keep the line open; Esc keeps everything.

use super::*;

/// As `snapshot!`, from this folder.
macro_rules! snapshot {
    ($name:expr, $text:expr) => {
        insta::with_settings!({ snapshot_path => "../../snapshots", prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// Keys pressed as the interface does, files written in `dir`.
fn keys_in(app: &mut App, keys: &str, dir: &std::path::Path) -> bool {
    app.set_out_dir(dir);
    let keys = parse_keys(keys).unwrap();
    kneesim::tui::replay(app, &keys, (80, 24), PLAIN, Some(dir), true)
}

fn fraction(a: &App, name: &str) -> f64 {
    let i = a.scenario().condition_index(name).unwrap();
    match &a.scenario().conditions[i].rule {
        kneesim::study::ActivationRule::Compensate(c) => c.fraction,
        other => panic!("{name} is not compensated: {other:?}"),
    }
}

/// Enter on the fraction offers its value; the first key typed replaces it,
/// Enter applies it (one undo entry), and the frame shows the line typed.
#[test]
fn a_typed_value_is_applied() {
    let mut a = app().with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Enter>");
    assert_eq!(a.prompt().unwrap().text, "50");
    keys(&mut a, "75");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("75"), "{text}");
    assert!(
        text.contains("fraction, 0 % to 100 %"),
        "the range is said\n{text}"
    );
    snapshot!("prompt-value-80x24", text);
    keys(&mut a, "<Enter>");
    assert!(a.prompt().is_none());
    assert!((fraction(&a, "comp50") - 0.75).abs() < 1e-12);
    keys(&mut a, "u");
    assert!((fraction(&a, "comp50") - 0.5).abs() < 1e-12);
}

/// Out of range, not a number: refused with the reason, the line kept open;
/// Esc then keeps the value as it was, and Backspace edits the line.
#[test]
fn a_value_out_of_range_is_refused() {
    let mut a = app().with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Enter>150<Enter>");
    assert!(a.prompt().is_some(), "the line stays open");
    let said = a.message().unwrap();
    assert!(said.contains("must be 0 % to 100 %"), "{said}");
    keys(&mut a, "<BS><BS><BS>x<Enter>");
    assert!(
        a.message().unwrap().contains("is not a number"),
        "{:?}",
        a.message()
    );
    keys(&mut a, "<Esc>");
    assert!(a.prompt().is_none());
    assert_eq!(fraction(&a, "comp50"), 0.5);
    assert!(!a.unsaved());
    // Typing the value it has changes nothing and makes no undo entry; nor
    // does a value the control would show as the same (50.4 % is 50 %).
    keys(&mut a, "<Enter>50<Enter>");
    assert!(
        a.message().unwrap().contains("already 50 %"),
        "{:?}",
        a.message()
    );
    keys(&mut a, "<Enter>50.4<Enter>");
    assert!(
        a.message().unwrap().contains("already 50 %"),
        "{:?}",
        a.message()
    );
    assert!(!a.unsaved());
    keys(&mut a, "u");
    assert!(
        a.message().unwrap().contains("nothing to undo"),
        "{:?}",
        a.message()
    );
}

/// `s` offers a free name; q and the other command keys are typed into the
/// line, not obeyed; Enter writes under the name typed, the extension added.
#[test]
fn a_save_is_written_under_the_name_typed() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app();
    keys_in(&mut a, "<Tab><Down><Right>s", dir.path());
    assert_eq!(a.prompt().unwrap().text, "kneesim-edited.toml");
    let quit = keys_in(&mut a, "quiz<Enter>", dir.path());
    assert!(!quit, "q typed into a name quits nothing");
    let saved = dir.path().join("quiz.toml");
    assert!(saved.exists(), "{:?}", a.message());
    assert!(!a.unsaved());
    // The default is still free; once taken, the next number is offered,
    // and a dangling link takes a name too.
    keys_in(&mut a, "<Right>s", dir.path());
    assert_eq!(a.prompt().unwrap().text, "kneesim-edited.toml");
    keys_in(&mut a, "<Enter>", dir.path());
    #[cfg(unix)]
    std::os::unix::fs::symlink("/nowhere", dir.path().join("kneesim-edited-2.toml")).unwrap();
    keys_in(&mut a, "<Right>s", dir.path());
    #[cfg(unix)]
    assert_eq!(a.prompt().unwrap().text, "kneesim-edited-3.toml");
    keys_in(&mut a, "<Esc>", dir.path());
    assert!(a.message().unwrap().contains("nothing written"));
    assert!(a.unsaved(), "Esc keeps the edits unsaved");
}

/// A name that exists is refused (no file is written over another), a path
/// too; the file there is untouched.
#[test]
fn a_name_that_exists_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let taken = dir.path().join("taken.toml");
    std::fs::write(&taken, "not a scenario").unwrap();
    let mut a = app();
    keys_in(&mut a, "<Tab><Down><Right>staken<Enter>", dir.path());
    assert!(a.prompt().is_some());
    assert!(
        a.message().unwrap().contains("taken.toml exists"),
        "{:?}",
        a.message()
    );
    keys_in(&mut a, "<BS><BS><BS><BS><BS>../up<Enter>", dir.path());
    assert!(
        a.message().unwrap().contains("a file name only"),
        "{:?}",
        a.message()
    );
    assert_eq!(std::fs::read_to_string(&taken).unwrap(), "not a scenario");
    assert!(!dir.path().parent().unwrap().join("up.toml").exists());
    // The default offered is a name that is free.
    keys_in(&mut a, "<Esc>s", dir.path());
    assert!(!dir.path().join(&a.prompt().unwrap().text).exists());
}

/// `e` in the trade-off exports its sweep: one row per fraction, the
/// quantities the strips draw.
#[test]
fn the_trade_off_is_exported() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app();
    keys_in(&mut a, "3te", dir.path());
    assert_eq!(a.prompt().unwrap().text, "kneesim-tradeoff.csv");
    keys_in(&mut a, "<Enter>", dir.path());
    let csv = std::fs::read_to_string(dir.path().join("kneesim-tradeoff.csv")).unwrap();
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap();
    assert!(header.starts_with("fraction"), "{header}");
    assert!(header.contains("ham"), "{header}");
    assert_eq!(lines.count(), 21, "{csv}");
    assert!(
        a.message().unwrap().contains("kneesim-tradeoff.csv"),
        "{:?}",
        a.message()
    );
}

/// The saved file says what was edited: a fraction and a window that share
/// a line get one comment naming both.
#[test]
fn a_saved_edit_names_every_change() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app().with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys_in(&mut a, "<Right>", dir.path());
    a.select_control(Control::WindowStart);
    keys_in(&mut a, "<Right>s<Enter>", dir.path());
    let saved = std::fs::read_to_string(dir.path().join("kneesim-edited.toml")).unwrap();
    let line = saved
        .lines()
        .find(|l| l.contains("compensate = {") && l.contains("edited in kneesim"))
        .unwrap_or_else(|| panic!("{saved}"));
    assert!(line.contains("fraction was 0.5"), "{line}");
    assert!(line.contains("window-pct[0] was 7"), "{line}");
}

/// While a line is typed at 80×24 the readout keeps the selected condition
/// in view, cut to the rows it has, never empty.
#[test]
fn the_readout_keeps_the_selected_condition_under_a_prompt() {
    let mut a = app();
    keys(&mut a, "2s");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("│◆ acld"), "{text}");
}

/// The presentation view draws the plot alone: Tab focuses nothing else,
/// and says how to get the panels back.
#[test]
fn tab_in_the_presentation_view_says_f() {
    let mut a = app();
    keys(&mut a, "f<Tab>");
    assert_eq!(a.focus(), Focus::Plot);
    assert!(
        a.message().unwrap().contains("f shows the panels"),
        "{:?}",
        a.message()
    );
}
