//! The interface, headless: frames drawn into ratatui's `TestBackend` and
//! snapshotted with insta under snapshots/ (text, and for colour frames the
//! colour of every run of cells), every terminal size, random key sequences,
//! and what the plots promise: no unsolved sample drawn as solved, the same
//! maxima as the peaks, controls on their grid.

use std::fmt::Write as _;
use std::time::Duration;

use kneesim::ligament::Ligament;
use kneesim::outputs;
use kneesim::scenario::Scenario;
use kneesim::solver::Status;
use kneesim::summary;
use kneesim::tui::app::{
    App, Control, FileKind, Finished, Focus, Knee, Panel, PlotKind, PlotMode, Written,
};
use kneesim::tui::keymap::{Action, parse_keys};
use kneesim::tui::theme::{Palette, Theme};
use kneesim::tui::view::plot::{SeriesKind, series};
use kneesim::tui::{press, render_buffer, render_text};
use proptest::prelude::*;
use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier};

const PLAIN: Theme = Theme::PLAIN;
const COLOUR: Theme = Theme {
    color: true,
    ascii: false,
    palette: Palette::Dark,
};
const LIGHT: Theme = Theme {
    color: true,
    ascii: false,
    palette: Palette::Light,
};
const ASCII: Theme = Theme {
    color: false,
    ascii: true,
    palette: Palette::Dark,
};

fn app() -> App {
    App::new(Scenario::embedded())
}

/// Presses keys as `kneesim render --keys` does at its default size, 80×24
/// (the same replay: each key fitted to the frame first); says whether one
/// quit.
fn keys(app: &mut App, keys: &str) -> bool {
    keys_at(app, keys, (80, 24))
}

/// Presses keys as `kneesim render --size W×H --keys` does.
fn keys_at(app: &mut App, keys: &str, size: (u16, u16)) -> bool {
    let keys = parse_keys(keys).unwrap();
    kneesim::tui::replay(app, &keys, size, PLAIN, None, true)
}

/// `s` or `e`, and Enter on the name offered: the file written in `dir`, as
/// the interface writes it.
fn write_file(app: &mut App, action: Action, dir: &std::path::Path) -> bool {
    app.set_out_dir(dir);
    press(app, action, Some(dir))
        || (app.prompt().is_some() && press(app, Action::Choose, Some(dir)))
}

/// A frame's text (headless: no solve time, which varies from run to run).
fn frame(app: &mut App, width: u16, height: u16, theme: Theme) -> String {
    render_text(app, width, height, theme)
}

/// A frame's text and, under it, each row's runs of styled cells: `row 3:
/// 5–12 fg cyan; 20 reversed`. What a colour frame shows, in text.
fn coloured(app: &mut App, width: u16, height: u16, theme: Theme) -> String {
    let buffer = render_buffer(app, width, height, theme);
    let mut out = kneesim::tui::buffer_text(&buffer);
    out.push_str("── styles ──\n");
    out.push_str(&style_runs(&buffer));
    out
}

fn style_runs(buffer: &Buffer) -> String {
    let name = |c: Color| format!("{c:?}").to_lowercase();
    let describe = |x: u16, y: u16| {
        let cell = &buffer[(x, y)];
        let mut parts = Vec::new();
        if cell.fg != Color::Reset {
            parts.push(format!("fg {}", name(cell.fg)));
        }
        if cell.bg != Color::Reset {
            parts.push(format!("bg {}", name(cell.bg)));
        }
        for (m, word) in [
            (Modifier::BOLD, "bold"),
            (Modifier::DIM, "dim"),
            (Modifier::REVERSED, "reversed"),
            (Modifier::UNDERLINED, "underlined"),
        ] {
            if cell.modifier.contains(m) {
                parts.push(word.to_string());
            }
        }
        parts.join(" ")
    };
    let mut out = String::new();
    for y in 0..buffer.area.height {
        let mut runs: Vec<(u16, u16, String)> = Vec::new();
        for x in 0..buffer.area.width {
            let d = describe(x, y);
            match runs.last_mut() {
                Some((_, end, style)) if *style == d && *end + 1 == x => *end = x,
                _ => runs.push((x, x, d)),
            }
        }
        let runs: Vec<String> = runs
            .into_iter()
            .filter(|(_, _, s)| !s.is_empty())
            .map(|(a, b, s)| {
                if a == b {
                    format!("{a} {s}")
                } else {
                    format!("{a}–{b} {s}")
                }
            })
            .collect();
        if !runs.is_empty() {
            let _ = writeln!(out, "row {y}: {}", runs.join("; "));
        }
    }
    out
}

macro_rules! snapshot {
    ($name:expr, $text:expr) => {
        insta::with_settings!({ snapshot_path => "../snapshots", prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// Edits and their undoing, Esc, repeated writes, the light ground and
/// ASCII frames.
#[path = "tui/edits.rs"]
mod edits;

/// Two knees compared, and the scenario picker.
#[path = "tui/compare.rs"]
mod compare;

/// Every built-in scenario at every size and in every view: nothing cut,
/// nothing touching, nothing hidden.
#[path = "tui/fit.rs"]
mod fit;
#[path = "tui/hidden.rs"]
mod hidden;

/// Typing a value or a file's name.
#[path = "tui/prompt.rs"]
mod prompt;

/// `kneesim render --color`.
#[path = "tui/colour.rs"]
mod colour;
#[path = "tui/figure.rs"]
mod figure;

/// Every plot with the four conditions on it, at 80×24 and 160×48, without
/// colour and with it; each condition's glyph stands in its legend entry.
#[test]
fn every_plot_with_the_four_conditions() {
    for plot in PlotKind::ALL {
        let mut a = app();
        a = a.with_plot(plot);
        a = a.with_cursor(20);
        for (w, h) in [(80, 24), (160, 48)] {
            let text = frame(&mut a, w, h, PLAIN);
            if plot != PlotKind::Ligaments {
                for (i, c) in a.scenario().conditions.iter().enumerate() {
                    let entry = format!("{} {}", PLAIN.glyph(i), c.name);
                    assert!(text.contains(&entry), "{entry:?} not in the legend\n{text}");
                }
            }
            snapshot!(format!("plot-{}-{w}x{h}", plot.key()), text);
            snapshot!(
                format!("plot-{}-{w}x{h}-colour", plot.key()),
                coloured(&mut a, w, h, COLOUR)
            );
        }
    }
}

/// comp50's TF contact at 80×24: its unreachable samples are marked under
/// the plot and not drawn as solved.
#[test]
fn unreachable_samples_are_marked_not_drawn() {
    let mut a = app();
    keys(&mut a, "3ppp");
    a = a.with_cursor(21);
    assert_eq!(a.plot(), PlotKind::TfContact);
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("■ comp50 (4!)"), "{text}");
    // The rug of comp50: its glyph in the gutter, a mark under each sample
    // (at 80×24 two samples can share a column; the legend counts them all).
    let rug = |text: &str| -> usize {
        text.lines()
            .find(|l| {
                l.split(['║', '│'])
                    .any(|inside| inside.trim_start().starts_with('■') && inside.contains('!'))
            })
            .unwrap_or_else(|| panic!("no marks for comp50:\n{text}"))
            .matches('!')
            .count()
    };
    assert!((3..=4).contains(&rug(&text)), "{text}");
    let wide = frame(&mut a, 160, 48, PLAIN);
    assert_eq!(rug(&wide), 4, "{wide}");
    snapshot!("tf-comp50-unreachable-80x24", text);
}

/// A sample that has equilibria, none of them feasible, is called
/// infeasible in the readout (not "no equilibrium", which is one reason of
/// several); the knee panel says there is nothing to draw.
#[test]
fn infeasible_samples_are_called_so() {
    let mut a = App::new(Scenario::open("substitute").unwrap()).with_cursor(0);
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("● healthy ✕ infeasible"), "{text}");
    assert!(!text.contains("no equilibrium"), "{text}");
    let wide = frame(&mut a, 160, 48, PLAIN);
    assert!(
        wide.contains("no feasible equilibrium at this sample:")
            && wide.contains("nothing to draw"),
        "{wide}"
    );
    // The peaks' count of solved samples, and under it those not solved,
    // as in the legend, in columns that do not touch.
    keys(&mut a, "vvv");
    let peaks = frame(&mut a, 80, 24, PLAIN);
    let solved = peaks.lines().position(|l| l.contains("││solved "));
    let solved = solved.unwrap_or_else(|| panic!("no peaks:\n{peaks}"));
    let under: Vec<&str> = peaks.lines().skip(solved).take(2).collect();
    assert!(
        under[0].ends_with("69        68        34        34 │"),
        "{peaks}"
    );
    assert!(
        under[1].ends_with("(1✕)      (2✕) (34!, 2✕) (34!, 2✕) │"),
        "{peaks}"
    );
}

/// For every plot and condition: a sample that did not solve has no value
/// drawn, and is marked; the plot's largest magnitude is the peak the peaks
/// table reports.
#[test]
fn plots_draw_only_solved_samples_and_agree_with_the_peaks() {
    let mut a = app();
    for plot in PlotKind::ALL {
        a = a.with_plot(plot);
        let study = a.study().clone();
        for (k, condition) in study.conditions.iter().enumerate() {
            a = a.with_condition(k);
            for s in series(&a, &PLAIN) {
                for (i, v) in s.values.iter().enumerate() {
                    let sample = match s.kind {
                        SeriesKind::Condition(c) | SeriesKind::Minimum(c) => {
                            &a.study().conditions[c].samples[i]
                        }
                        SeriesKind::Ligament(_) => &condition.samples[i],
                        SeriesKind::Compared { .. } => unreachable!("one knee here"),
                    };
                    if sample.status != Status::Solved && !matches!(s.kind, SeriesKind::Minimum(_))
                    {
                        assert!(
                            v.is_none(),
                            "{} {plot:?} {i}: an unsolved sample drawn",
                            s.label
                        );
                        assert_eq!(s.unsolved[i], Some(sample.status));
                    }
                }
                let (SeriesKind::Condition(c), Some(output)) = (s.kind, plot.output()) else {
                    continue;
                };
                let largest = s
                    .values
                    .iter()
                    .flatten()
                    .copied()
                    .fold(None, |m: Option<f64>, v| match m {
                        Some(m) if m.abs() >= v.abs() => Some(m),
                        _ => Some(v),
                    });
                let peak = summary::peak(output, &a.study().conditions[c].samples).map(|p| p.value);
                assert_eq!(largest, peak, "{plot:?} {}", s.label);
            }
        }
    }
}

#[test]
fn small_multiples_and_differences() {
    let mut a = app();
    a = a.with_cursor(20);
    keys(&mut a, "m");
    assert_eq!(a.mode(), PlotMode::Strips);
    snapshot!("plot-att-strips-160x48", frame(&mut a, 160, 48, PLAIN));
    keys(&mut a, "m");
    assert_eq!(a.mode(), PlotMode::Difference);
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("difference from healthy"), "{text}");
    let legend = text.lines().nth(1).unwrap();
    assert!(
        legend.contains("◆ acld") && !legend.contains("● healthy"),
        "the healthy knee is the baseline, not a line: {legend}"
    );
    snapshot!("plot-att-difference-80x24", text);
}

#[test]
fn the_comparison_readout() {
    let mut a = app();
    a = a.with_cursor(14);
    let text = frame(&mut a, 80, 24, PLAIN);
    for c in ["● healthy", "◆ acld", "■ comp50", "▲ comp100", "vs ●"] {
        assert!(text.contains(c), "{c:?}\n{text}");
    }
    for o in kneesim::tui::view::readout::COMPARED {
        assert!(
            text.contains(&outputs::find(o).unwrap().short),
            "{o}\n{text}"
        );
    }
    snapshot!("readout-compare-80x24", text);
    keys(&mut a, "v");
    assert_eq!(a.panel(), Panel::Detail);
    snapshot!("readout-detail-80x24", frame(&mut a, 80, 24, PLAIN));
}

#[test]
fn the_peaks_show_every_condition() {
    let mut a = app();
    a = a.with_panel(Panel::Peaks);
    for (w, h) in [(80, 24), (120, 36)] {
        let text = frame(&mut a, w, h, PLAIN);
        for (i, c) in a.scenario().conditions.iter().enumerate() {
            let header = format!("{} {}", PLAIN.glyph(i), c.name);
            assert!(text.contains(&header), "{w}x{h}: {header:?}\n{text}");
        }
        snapshot!(format!("peaks-{w}x{h}"), text);
    }
    // Focused, the peaks scroll past the headline rows.
    let before = frame(&mut a, 80, 24, PLAIN);
    a = a.with_focus(Focus::Peaks);
    for _ in 0..5 {
        press(&mut a, Action::Down, None);
    }
    let after = frame(&mut a, 80, 24, PLAIN);
    assert_ne!(before, after);
    assert!(after.contains("6–"), "{after}");
}

#[test]
fn the_trade_off() {
    let mut a = app();
    keys(&mut a, "3t");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("trade-off of comp50"), "{text}");
    for label in [
        "peak hamstring activation",
        "peak tibiofemoral contact force",
        "extra ATT taken back",
    ] {
        assert!(text.contains(label), "{label}\n{text}");
    }
    snapshot!("tradeoff-comp50-80x24", text);
    snapshot!("tradeoff-comp50-160x48", frame(&mut a, 160, 48, PLAIN));
}

#[test]
fn knee_schematic_at_three_samples() {
    for sample in [2usize, 30, 55] {
        let mut a = app();
        a = a.with_cursor(sample - 1);
        a = a.with_panel(Panel::Knee);
        let text = frame(&mut a, 80, 24, PLAIN);
        for word in [
            "femur",
            "tibia",
            "patella",
            "anterior",
            "quadriceps",
            "TF contact",
        ] {
            assert!(text.contains(word), "{word}\n{text}");
        }
        snapshot!(format!("knee-sample-{sample}-80x24"), text);
        snapshot!(
            format!("knee-sample-{sample}-160x48"),
            frame(&mut a, 160, 48, PLAIN)
        );
    }
    let mut a = app();
    a = a.with_panel(Panel::Knee);
    a = a.with_cursor(19);
    snapshot!("knee-sample-20-ascii", frame(&mut a, 80, 24, ASCII));
}

#[test]
fn the_light_theme() {
    let mut a = app();
    a = a.with_cursor(20);
    let text = coloured(&mut a, 80, 24, LIGHT);
    assert!(
        text.contains("bg white"),
        "the light theme paints a white ground"
    );
    snapshot!("theme-light-80x24", text);
}

#[test]
fn presentation_layout() {
    let mut a = app();
    a = a.with_cursor(20);
    keys(&mut a, "fp");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(!text.contains("controls"), "{text}");
    snapshot!("presentation-hamstring-80x24", text);
}

#[test]
fn help_overlay() {
    let mut a = app();
    keys(&mut a, "?");
    snapshot!("help-80x24", frame(&mut a, 80, 24, PLAIN));
    keys(&mut a, &"<Down>".repeat(45));
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(
        text.contains("toe-off"),
        "the help scrolls to its glossary\n{text}"
    );
    assert!(a.help());
    let quit = keys(&mut a, "<Esc>");
    assert!(
        !a.help() && !quit,
        "Esc closes the help and the program goes on"
    );
}

#[test]
fn too_small_terminal_says_what_it_needs() {
    let text = frame(&mut app(), 60, 20, PLAIN);
    assert!(text.contains("at least 80×24"), "{text}");
    // Right for `kneesim render` too: a size to give it, not itself.
    assert!(text.contains("a --size of 80x24 or more"), "{text}");
    snapshot!("too-small-60x20", text);
}

#[test]
fn compensation_raised_from_50_to_75_percent() {
    let mut a = app();
    // comp50, the hamstring plot, the compensation control, and the cursor in
    // the compensation window (27.5% of the cycle).
    keys(&mut a, "3p");
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    a = a.with_cursor(19);
    let at_50 = frame(&mut a, 80, 24, PLAIN);
    keys(&mut a, "<Right><Right><Right><Right><Right>");
    let at_75 = frame(&mut a, 80, 24, PLAIN);
    assert!(at_50.contains("fraction           50 %"), "{at_50}");
    assert!(at_75.contains("fraction  75 % (was 50)"), "{at_75}");
    assert!(
        at_75.contains("comp50 [75%]"),
        "an edited condition says its value\n{at_75}"
    );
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
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Ligament(Ligament::Mcl));
    keys(&mut a, "<Right>");
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("MCL        cut (was on)"), "{text}");
    snapshot!("keys-cut-mcl", text);
}

/// Every control, after any number of big steps either way, is on its
/// grid and within its bounds, and nothing reports a refused value.
#[test]
fn big_steps_land_on_the_grid_and_clamp() {
    let mut a = app();
    a = a.with_focus(Focus::Controls);
    for control in Control::all() {
        let Some(spec) = control.number() else {
            continue;
        };
        a.select_control(control);
        for action in [Action::IncreaseMore, Action::DecreaseMore] {
            for _ in 0..60 {
                press(&mut a, action, None);
                let m = a.message().unwrap_or_default();
                assert!(
                    !m.contains("not applied") && !m.contains("expected"),
                    "{control:?}: {m}"
                );
                let v = number_of(&a, control);
                let steps = v / spec.small;
                assert!(
                    (steps - steps.round()).abs() < 1e-9,
                    "{control:?} off its grid: {v}"
                );
                assert!(
                    (spec.min..=spec.max).contains(&v),
                    "{control:?} out of bounds: {v}"
                );
            }
        }
    }
}

/// A control's number, from the edited scenario.
fn number_of(a: &App, control: Control) -> f64 {
    let mut doc = a.document();
    let path = match control {
        Control::Compensation => "conditions[2].activation.compensate.fraction".to_string(),
        Control::WindowStart => "conditions[2].activation.compensate.window-pct[0]".to_string(),
        Control::WindowEnd => "conditions[2].activation.compensate.window-pct[1]".to_string(),
        other => other.scenario_path().unwrap().to_string(),
    };
    doc.number(&path).unwrap()
}

#[test]
fn control_c_quits_at_once_even_with_unsaved_edits() {
    let mut a = app();
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Slope);
    keys(&mut a, "<Right>");
    assert!(a.unsaved());
    assert!(keys(&mut a, "<C-c>"));
}

/// Every size from 1×1 to 300×100 draws without panicking.
#[test]
fn no_size_panics() {
    use rayon::prelude::*;
    (1..=300u16).into_par_iter().for_each_init(app, |a, width| {
        for height in 1..=100u16 {
            let text = render_text(a, width, height, PLAIN);
            assert_eq!(text.lines().count(), height as usize);
        }
    });
    // The other panels too, at the sizes around the smallest.
    for panel in Panel::ALL {
        let mut a = app();
        a = a.with_panel(panel);
        for (w, h) in [(80, 24), (81, 25), (139, 39), (140, 40), (300, 100)] {
            render_text(&a, w, h, ASCII);
        }
        keys(&mut a, "3t");
        render_text(&a, 80, 24, ASCII);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// Random key sequences never panic and never put a NaN on screen.
    #[test]
    fn random_keys_are_safe(keys_pressed in proptest::collection::vec(prop_oneof![
        Just("<Left>"), Just("<Right>"), Just("<Up>"), Just("<Down>"), Just("<S-Left>"), Just("<S-Right>"),
        Just("<Tab>"), Just("<S-Tab>"), Just("<Space>"), Just("1"), Just("2"), Just("3"), Just("4"), Just("9"),
        Just("a"), Just("c"), Just("o"), Just("m"), Just("t"), Just("f"), Just("p"), Just("P"), Just("v"),
        Just("r"), Just("?"), Just("e"), Just("s"), Just("H"), Just("L"), Just(","), Just("."), Just("["), Just("]"),
    ], 0..40)) {
        let mut a = app();
        keys(&mut a, &keys_pressed.concat());
        for (w, h) in [(80, 24), (160, 48)] {
            let text = frame(&mut a, w, h, PLAIN);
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
    keys(&mut a, "3");
    a = a.with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Right><Right><Right><Right><Right>");
    a.select_control(Control::Ligament(Ligament::Mcl));
    keys(&mut a, "<Right>");
    let mut edited = a.study().clone();
    // The saved file names the edited condition for what it now is.
    edited.conditions[2].name = "comp75".into();
    for action in [Action::Save, Action::Export] {
        write_file(&mut a, action, &dir);
        assert!(
            a.message().is_some_and(|m| m.contains("written to")),
            "{:?}",
            a.message()
        );
    }
    // Saving after an edit writes a second file: nothing is overwritten.
    a.select_control(Control::Slope);
    keys(&mut a, "<Right><Left>");
    write_file(&mut a, Action::Save, &dir);
    assert!(a.message().unwrap().contains("nothing changed"));
    keys(&mut a, "<Right>");
    write_file(&mut a, Action::Save, &dir);
    assert!(dir.join("kneesim-edited.toml").exists() && dir.join("kneesim-edited-2.toml").exists());
    let reloaded = Scenario::load(&dir.join("kneesim-edited.toml")).unwrap();
    assert_eq!(
        reloaded.run_study(),
        edited,
        "the saved scenario loads back to the edited study"
    );
    let csv = std::fs::read_to_string(dir.join("kneesim-results.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows.len(), 1 + 4 * 70);
    assert!(rows[0].starts_with("condition,pct,"));
    assert!(
        csv.starts_with("# kneesim "),
        "the export starts with its provenance"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A message too long for the status line opens lines of its own.
#[test]
fn long_messages_wrap() {
    let mut a = app();
    let path = format!("/{}/kneesim-edited.toml", "a-long-folder".repeat(8));
    let _ = a.receive(Finished::Wrote {
        kind: FileKind::Scenario,
        result: Written::To(path.into()),
    });
    let text = frame(&mut a, 80, 24, PLAIN);
    assert!(text.contains("message (any key closes)"), "{text}");
    assert!(text.contains("kneesim-edited.toml"), "{text}");
}

/// The guide's keys table (docs/interface.md) is the key map's help, line
/// for line.
#[test]
fn the_guide_lists_every_key() {
    let page =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/interface.md")).unwrap();
    for (keys, what) in kneesim::tui::keymap::help_lines() {
        let row = format!("| {keys} | {what} |");
        assert!(page.contains(&row), "docs/interface.md lacks the row {row}");
    }
}

/// `kneesim render` prints the same bytes on every run: no wall-clock figure
/// in the frame and all the work it asked for done before it is drawn, so a
/// frame can be pinned in a snapshot. The opening frame, edits, the
/// trade-off, the knee and the help, at two sizes, three runs each.
#[test]
fn headless_frames_are_the_same_on_every_run() {
    let render = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_kneesim"))
            .arg("render")
            .args(args)
            .output()
            .expect("kneesim runs");
        let text = String::from_utf8_lossy(&out.stdout).into_owned();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        (out.stdout, text)
    };
    for (keys, shows) in [
        ("", "anterior tibial translation (mm)"),
        ("<Tab><Down><Right><Right>", "comp50 [60%]"),
        ("t", "peak hamstring activation"),
        ("vv", "knee at "),
        ("?", "keys (? Esc q close)"),
    ] {
        for size in ["80x24", "160x48"] {
            let args = ["--size", size, "--keys", keys];
            let (first, text) = render(&args);
            assert!(text.contains(shows), "{args:?}: no {shows:?}\n{text}");
            assert!(!text.contains(" ms"), "{args:?}: a timing\n{text}");
            for _ in 0..2 {
                let (again, other) = render(&args);
                assert!(again == first, "{args:?}: two runs differ\n{text}\n{other}");
            }
        }
    }
    // On request, the timings are shown.
    let (_, timed) = render(&["--timings"]);
    assert!(timed.contains("solved in "), "{timed}");
}

/// The live interface says how long the last solve took; a headless frame
/// says only that it is solved.
#[test]
fn only_the_live_status_line_has_timings() {
    let mut a = app();
    // The study shown, as if it had taken 4.9 ms.
    let _ = a.receive(Finished::Solved {
        knee: Knee::Edited,
        generation: 0,
        study: a.study().clone(),
        time: Duration::from_micros(4900),
    });
    let last = |text: String| text.lines().last().unwrap_or_default().to_string();
    let headless = last(frame(&mut a, 80, 24, PLAIN));
    assert!(headless.starts_with("solved │"), "{headless}");
    a = a.with_timings(true);
    let live = last(frame(&mut a, 80, 24, PLAIN));
    assert!(live.starts_with("solved in 4.9 ms │"), "{live}");
}
