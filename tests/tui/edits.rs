//! Edits and what they do: each changes exactly what its control names,
//! is undone and redone, resets only when asked twice, and is written once
//! per change; Esc leaves a view before it quits; the light theme's ground
//! under every panel, and ASCII frames that hold only ASCII.

use super::*;

/// As `snapshot!`, from this folder.
macro_rules! snapshot {
    ($name:expr, $text:expr) => {
        insta::with_settings!({ snapshot_path => "../../snapshots", prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// A condition's compensated window, as a scenario has it.
fn window_of(s: &Scenario, name: &str) -> (f64, f64) {
    let i = s.condition_index(name).unwrap();
    match &s.conditions[i].rule {
        kneesim::study::ActivationRule::Compensate(c) => c.window_pct,
        other => panic!("{name} is not compensated: {other:?}"),
    }
}

/// Under "compensation: comp100" the window controls move comp100's window
/// and no other, in the interface and in the saved file.
#[test]
fn a_window_edit_changes_only_the_condition_it_names() {
    let dir = std::env::temp_dir().join(format!("kneesim-tui-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut a = app();
    keys(&mut a, "4");
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::WindowEnd);
    keys(&mut a, "<Right>");
    a.select_control(Control::WindowStart);
    keys(&mut a, "<Left>");
    assert_eq!(window_of(a.scenario(), "comp100"), (6.0, 61.0));
    assert_eq!(window_of(a.scenario(), "comp50"), (7.0, 60.0));
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("compensation: comp100"), "{text}");
    assert!(text.contains("knee (every condition)"), "{text}");
    write_file(&mut a, Action::Save, &dir);
    let saved = Scenario::load(&dir.join("kneesim-edited.toml")).unwrap();
    let original = Scenario::embedded();
    for (was, now) in original.conditions.iter().zip(&saved.conditions) {
        if was.name == "comp100" {
            assert_eq!(window_of(&saved, "comp100-edited"), (6.0, 61.0));
        } else {
            assert_eq!(was.rule, now.rule, "{} changed", was.name);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every edit can be undone (`u`) and redone (`Ctrl-R`), the status line
/// saying what; a value moved up and back is no edit, and quitting does not
/// warn of one.
#[test]
fn undo_and_redo_every_edit() {
    let mut a = app();
    keys(&mut a, "4");
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::WindowEnd);
    keys(&mut a, "<Right>");
    assert_eq!(window_of(a.scenario(), "comp100"), (7.0, 61.0));
    assert!(a.unsaved());
    keys(&mut a, "u");
    assert_eq!(a.message(), Some("undid: comp100 window end 61 → 60 %"));
    assert_eq!(window_of(a.scenario(), "comp100"), (7.0, 60.0));
    assert!(!a.unsaved(), "undone: nothing differs");
    keys(&mut a, "<C-r>");
    assert_eq!(a.message(), Some("redid: comp100 window end 60 → 61 %"));
    assert_eq!(window_of(a.scenario(), "comp100"), (7.0, 61.0));
    // A cut, then a number, undone newest first.
    a.select_control(Control::Ligament(Ligament::Mcl));
    keys(&mut a, "<Right>");
    a.select_control(Control::Slope);
    keys(&mut a, "<S-Right>");
    keys(&mut a, "u");
    assert_eq!(a.message(), Some("undid: plateau slope 10.0 → 8.0°"));
    keys(&mut a, "u");
    assert_eq!(a.message(), Some("undid: MCL (every condition) cut → on"));
    assert!(!a.scenario().conditions[0].cut.contains(Ligament::Mcl));
    // A reset, undone, brings the edits back.
    keys(&mut a, "rr");
    assert!(!a.unsaved());
    keys(&mut a, "u");
    assert_eq!(window_of(a.scenario(), "comp100"), (7.0, 61.0));
    assert!(a.message().unwrap().starts_with("undid: reset"));
    keys(&mut a, "uu");
    assert_eq!(a.message(), Some("nothing to undo"));
    // Up and back down: no edit, and `q` quits without asking, once it has
    // closed what is open (a message, the controls' focus).
    a.select_control(Control::Peak);
    keys(&mut a, "<Right><Left>");
    assert!(!a.unsaved(), "a value moved up and back is unchanged");
    let presses = (1..=3).find(|_| keys(&mut a, "q"));
    assert!(presses.is_some(), "{:?}", a.message());
    assert!(
        a.message().is_none_or(|m| !m.contains("unsaved")),
        "{:?}",
        a.message()
    );
}

/// An edited control says what it was (or is marked `*` where that does not
/// fit), in the controls as drawn.
#[test]
fn edited_controls_show_what_they_were() {
    let mut a = app();
    keys(&mut a, "4");
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Left>");
    a.select_control(Control::Slope);
    keys(&mut a, "<S-Right>");
    a.select_control(Control::Ligament(Ligament::Mcl));
    keys(&mut a, "<Right>");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("fraction 95 % (was 100)"), "{text}");
    assert!(text.contains("plateau slope    10.0°•"), "{text}");
    assert!(
        !text.contains("10.0°*"),
        "* marks an activation above 1 × MIF only"
    );
    assert!(text.contains("MCL        cut (was on)"), "{text}");
    assert!(text.contains("pACL"), "{text}");
    snapshot!("edited-controls-80x24", text);
}

/// `r` with edits asks first: a second `r` or `y` resets, any other key
/// keeps them, and says so.
#[test]
fn reset_asks_first() {
    let mut a = app();
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Slope);
    keys(&mut a, "<Right>");
    keys(&mut a, "r");
    assert!(a.message().unwrap().contains("r or y resets"));
    keys(&mut a, "p");
    assert_eq!(a.message(), Some("reset cancelled: the edits are kept"));
    assert!(
        a.unsaved() && a.plot() == PlotKind::Att,
        "the key only cancels"
    );
    keys(&mut a, "r");
    a.unbound_key();
    assert_eq!(a.message(), Some("reset cancelled: the edits are kept"));
    keys(&mut a, "ry");
    assert!(!a.unsaved());
    keys(&mut a, "r");
    assert_eq!(
        a.message(),
        Some("nothing to reset: every value is the scenario's")
    );
}

/// Holding `e` or `s` writes one file per change, not one per key repeat.
#[test]
fn repeated_export_and_save_write_once_per_change() {
    let dir = std::env::temp_dir().join(format!("kneesim-tui-repeat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let count = |ext: &str| {
        std::fs::read_dir(&dir)
            .unwrap()
            .filter(|e| e.as_ref().unwrap().path().extension().unwrap() == ext)
            .count()
    };
    let mut a = app();
    for _ in 0..20 {
        write_file(&mut a, Action::Export, &dir);
        write_file(&mut a, Action::Save, &dir);
    }
    assert_eq!((count("csv"), count("toml")), (1, 1));
    assert_eq!(
        a.message(),
        Some("scenario already written to {}/kneesim-edited.toml (nothing changed since)")
            .map(|m| m.replace("{}", &dir.display().to_string()))
            .as_deref()
    );
    write_file(&mut a, Action::Export, &dir);
    assert!(
        a.message()
            .unwrap()
            .starts_with("results already written to"),
        "{:?}",
        a.message()
    );
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Slope);
    keys(&mut a, "<Right>");
    for _ in 0..5 {
        write_file(&mut a, Action::Export, &dir);
        write_file(&mut a, Action::Save, &dir);
    }
    assert_eq!((count("csv"), count("toml")), (2, 2));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Esc leaves presentation, the trade-off and the help before it quits;
/// only from the plain view does it quit, with a second Esc in a row.
#[test]
fn escape_leaves_a_view_before_it_quits() {
    for (open, left) in [
        ("f", "presentation"),
        ("t", "trade-off"),
        ("?", "help"),
        ("ft", "trade-off in presentation"),
        ("f?", "help in presentation"),
    ] {
        let mut a = app();
        keys(&mut a, open);
        let (mut presses, mut quit) = (0, false);
        while !quit && presses < 5 {
            quit = keys(&mut a, "<Esc>");
            presses += 1;
        }
        assert_eq!(
            presses,
            open.len() + 2,
            "{left}: Esc once per view, then twice to quit"
        );
        assert!(
            !a.presentation() && !a.tradeoff_open() && !a.help(),
            "{left}"
        );
    }
    // With edits, Esc from the plain view asks as q does.
    let mut a = app();
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Slope);
    let quit = keys(&mut a, "<Right>f<Esc><Esc>");
    assert!(!quit && a.message().unwrap().contains("unsaved edits"));
}

/// The views a frame can show, by the keys that open them.
const VIEWS: [&str; 8] = ["", "v", "vv", "vvv", "t", "?", "f", "m"];

/// The light theme paints its white ground in every panel: no cell is left
/// on the terminal's own background, the knee's picture included.
#[test]
fn the_light_theme_paints_every_panel() {
    for view in VIEWS {
        for (w, h) in [(80, 24), (160, 48)] {
            let mut a = app();
            keys(&mut a, view);
            let buffer = render_buffer(&a, w, h, LIGHT);
            for y in 0..h {
                for x in 0..w {
                    assert_ne!(
                        buffer[(x, y)].bg,
                        Color::Reset,
                        "keys {view:?} at {w}x{h}: cell ({x}, {y}) on the terminal's background\n{}",
                        kneesim::tui::buffer_text(&buffer)
                    );
                }
            }
        }
    }
}

/// With `--ascii` every frame is plain ASCII: every view, at two sizes,
/// after an edit and its undo (whose message names a change).
#[test]
fn ascii_frames_are_ascii() {
    let mut leaks = std::collections::BTreeMap::<char, String>::new();
    for view in VIEWS {
        for (w, h) in [(80, 24), (160, 48)] {
            let mut a = app();
            keys(
                &mut a,
                &format!("4<Tab><Down><Down><Down><Right>u<Tab>{view}"),
            );
            let text = frame(&mut a, w, h, ASCII);
            for c in text.chars().filter(|c| !c.is_ascii()) {
                leaks
                    .entry(c)
                    .or_insert_with(|| format!("keys {view:?} at {w}x{h}\n{text}"));
            }
        }
    }
    let mut a = app();
    keys(&mut a, "4<Tab><Down><Down><Down><Right>u");
    let text = frame(&mut a, 80, 24, ASCII);
    assert!(
        text.contains("undid: comp100 window end 61 -> 60 %"),
        "{text}"
    );
    let chars: String = leaks.keys().collect();
    assert!(
        leaks.is_empty(),
        "not ASCII: {chars}\n{}",
        leaks.values().next().unwrap()
    );
}

/// In ASCII no glyph means two things: a condition's glyph is no border,
/// sign, mark or other condition's glyph.
#[test]
fn ascii_glyphs_mean_one_thing() {
    let marks = [
        ASCII.infeasible_glyph(),
        ASCII.unreachable_glyph(),
        ASCII.target_glyph(),
        ASCII.dashed_vertical(),
        ASCII.dashed_horizontal(),
    ];
    // Borders (`+ - |`, focused `= #`), the `*` above 1 × MIF, signs and
    // units, the cursor's `^` and the knee's dots.
    let others = "+-|=#*%^<>v.:";
    // The compared knee's glyphs are neither, nor a ligament's, nor the
    // knee drawing's letters, nor `x` (a `×` in ASCII).
    let glyphs: Vec<char> = (0..8)
        .map(|i| ASCII.glyph(i))
        .chain((0..8).map(|i| ASCII.compared_glyph(i)))
        .collect();
    let letters: Vec<char> = Ligament::ALL
        .into_iter()
        .map(|l| ASCII.ligament_glyph(l))
        .chain("QHTPx".chars())
        .collect();
    for (i, &g) in glyphs.iter().enumerate() {
        assert!(g.is_ascii(), "{g}");
        assert!(
            !others.contains(g) && !marks.contains(&g) && !letters.contains(&g),
            "{g} means two things"
        );
        assert!(!glyphs[..i].contains(&g), "{g} is two conditions'");
    }
    // In Unicode too, the compared knee's are its conditions' hollow.
    let unicode: Vec<char> = (0..8)
        .map(|i| PLAIN.glyph(i))
        .chain((0..8).map(|i| PLAIN.compared_glyph(i)))
        .collect();
    for (i, g) in unicode.iter().enumerate() {
        assert!(!unicode[..i].contains(g), "{g} is two conditions'");
    }
}

/// A saved, edited knee is named after its file and stays comparable with
/// the knee it was made from: its renamed condition records the condition it
/// was edited from, the comparison pairs them and its title names the files;
/// a cut saved in every condition comes back as each knee's own cut and can
/// be lifted in every condition, and pressed again, cut back.
#[test]
fn a_saved_edit_stays_comparable_and_its_cuts_can_be_lifted() {
    let dir = std::env::temp_dir().join(format!("kneesim-tui-origin-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut a = app().with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Right><Right><Right><Right>");
    a.select_control(Control::Ligament(Ligament::Apcl));
    keys(&mut a, "<Right>");
    write_file(&mut a, Action::Save, &dir);
    let path = dir.join("kneesim-edited.toml");
    let saved = Scenario::load(&path).unwrap();
    assert_eq!(saved.name, "kneesim-edited");
    let comp = saved.condition_index("comp70").unwrap();
    assert_eq!(
        saved.conditions[comp].edited_from.as_deref(),
        Some("comp50")
    );
    assert!(
        saved
            .conditions
            .iter()
            .all(|c| c.cut.contains(Ligament::Apcl))
    );
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("(was paper)"), "{text}");

    // Compared with the published knee, comp70 is drawn with its comp50.
    let paper = Scenario::embedded();
    let b = App::new(saved)
        .with_comparison(paper.clone())
        .with_condition(comp);
    assert_eq!(b.compared_condition(), paper.condition_index("comp50").ok());
    assert_eq!(
        b.comparison_title().as_deref(),
        Some("comparing kneesim-edited (kneesim-edited.toml) with paper")
    );

    // The cut is every knee's own now, and can be lifted in all of them.
    let mut b = b.with_focus(Focus::Controls);
    b.select_control(Control::Ligament(Ligament::Apcl));
    assert_eq!(
        b.control_value(Control::Ligament(Ligament::Apcl)),
        "cut (knee)"
    );
    keys(&mut b, "<Right>");
    assert_eq!(b.control_value(Control::Ligament(Ligament::Apcl)), "on");
    assert!(
        b.scenario()
            .conditions
            .iter()
            .all(|c| !c.cut.contains(Ligament::Apcl))
    );
    assert!(
        b.message()
            .is_some_and(|m| m.contains("restored in every condition"))
    );
    assert!(b.unsaved());
    keys(&mut b, "<Right>");
    assert_eq!(
        b.control_value(Control::Ligament(Ligament::Apcl)),
        "cut (knee)"
    );
    assert!(
        !b.unsaved(),
        "cut again, the knees are as the file has them"
    );
    keys(&mut b, "u");
    assert_eq!(b.control_value(Control::Ligament(Ligament::Apcl)), "on");
    write_file(&mut b, Action::Save, &dir);
    let again = Scenario::load(&dir.join("kneesim-edited-2.toml")).unwrap();
    assert_eq!(again.name, "kneesim-edited-2");
    assert!(
        again
            .conditions
            .iter()
            .all(|c| !c.cut.contains(Ligament::Apcl))
    );
    let again_comp = again.condition_index("comp70").unwrap();
    assert_eq!(
        again.conditions[again_comp].edited_from.as_deref(),
        Some("comp50")
    );

    // Edited again (70 → 80 %) and saved, it keeps its first origin, and is
    // drawn with the file it was made from as with the published knee.
    let first = Scenario::load(&path).unwrap();
    let mut c = App::new(first.clone())
        .with_condition(comp)
        .with_focus(Focus::Controls);
    c.select_control(Control::Compensation);
    keys(&mut c, "<Right><Right>");
    write_file(&mut c, Action::Save, &dir);
    let third = Scenario::load(&dir.join("kneesim-edited-3.toml")).unwrap();
    let comp80 = third.condition_index("comp80").unwrap();
    assert_eq!(
        third.conditions[comp80].edited_from.as_deref(),
        Some("comp50")
    );
    for (with, expected) in [(first, "comp70"), (paper, "comp50")] {
        let d = App::new(third.clone())
            .with_comparison(with.clone())
            .with_condition(comp80);
        assert_eq!(d.compared_condition(), with.condition_index(expected).ok());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A control step re-reads the scenario in memory: with the scenario and its
/// gait file gone from the disk after the scenario opened, steps, a typed
/// value and undo still apply and solve (a read per step would fail here,
/// naming the file).
#[test]
fn a_control_step_reads_no_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("gait")).unwrap();
    let gait = dir.path().join("gait/winter-normal.csv");
    std::fs::copy("scenarios/gait/winter-normal.csv", &gait).unwrap();
    let file = dir.path().join("paper.toml");
    std::fs::copy("scenarios/paper.toml", &file).unwrap();
    let mut a = App::new(Scenario::load(&file).unwrap());
    // Neither the scenario nor its gait data is on the disk any more.
    std::fs::remove_file(&gait).unwrap();
    std::fs::remove_file(&file).unwrap();
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Right><Right>");
    a.select_control(Control::Slope);
    keys(&mut a, "<Left><Enter>9<Enter>");
    let c = a.scenario().condition_index("comp50").unwrap();
    let fraction = match &a.scenario().conditions[c].rule {
        kneesim::study::ActivationRule::Compensate(c) => c.fraction,
        other => panic!("{other:?}"),
    };
    assert!((fraction - 0.6).abs() < 1e-9, "{fraction}");
    let slope = a.scenario().model.params.slope_rad.to_degrees();
    assert!((slope - 9.0).abs() < 1e-9, "{slope}");
    assert!(
        a.message().is_none_or(|m| !m.contains("winter-normal")),
        "{:?}",
        a.message()
    );
    keys(&mut a, "u");
    assert!(
        a.message().unwrap().starts_with("undid"),
        "{:?}",
        a.message()
    );
    assert!(a.study().conditions.iter().all(|c| c.samples.len() == 70));
}
