//! Every screen fits and hides nothing: every built-in scenario, at 80×24,
//! 120×40, 140×40 and 160×48, in every view (the plot overlaid, in strips
//! and as differences; the trade-off; the detail, the knee and the peaks;
//! the presentation layout; the help), with and without `--ascii`. In every
//! frame no title, header or legend word is cut, no two numbers touch, the
//! cycle plot's graph keeps 8 rows, and an ASCII frame is ASCII.

use std::collections::BTreeSet;

use super::*;
use kneesim::scenario::BUILTINS;
use kneesim::tui::view::plot_graph_rows;

const SIZES: [(u16, u16); 4] = [(80, 24), (120, 40), (140, 40), (160, 48)];

/// The views, each as the keys that open it from the opening frame and the
/// keys that go back there.
const VIEWS: [(&str, &str, &str); 9] = [
    ("plain", "", ""),
    ("strips", "m", "mm"),
    ("difference", "mm", "m"),
    ("trade-off", "3t", "t1"),
    ("detail", "v", "vvv"),
    ("knee", "vv", "vv"),
    ("peaks", "vvv", "v"),
    ("presentation", "f", "f"),
    ("help", "?", "<Esc>"),
];

/// Every word the interface writes: the catalogue's labels, the keys'
/// help, the controls, the conditions, the warnings and the view's own.
fn vocabulary(app: &App) -> BTreeSet<String> {
    let mut text = String::new();
    for o in outputs::catalogue() {
        text.push_str(&format!(" {} {} {}", o.label, o.short, o.unit));
    }
    for (keys, what) in kneesim::tui::keymap::help_lines() {
        text.push_str(&format!(" {keys} {what}"));
    }
    for c in Control::all() {
        text.push_str(&format!(" {} {}", c.label(), c.group().title()));
    }
    for l in Ligament::ALL {
        text.push_str(&format!(" {} {}", l.label(), l.short_label()));
    }
    for c in &app.scenario().conditions {
        text.push_str(&format!(" {}", c.name));
    }
    // Comparing: both knees' names, their conditions, the readout's words.
    if let Some(other) = app.comparison() {
        text.push_str(&format!(" {} {}", app.scenario().name, other.name()));
        for c in &other.scenario().conditions {
            text.push_str(&format!(" {}", c.name));
        }
        text.push_str(" comparing with 1st 2nd 2nd-1st read-only edited all selected shown");
    }
    for w in app.scenario().warnings.iter().chain(&app.study().warnings) {
        text.push_str(&format!(" {w}"));
    }
    text.push_str(
        " controls Tab compensation none fraction window start end cut knee every condition
        on was solved solving infeasible unreachable warning warnings read help
        of cycle sample stance swing toe-off at flexion target minimum
        difference from minus strip strips one per
        peak peaks over samples each with its change under vs healthy
        trade-off share extra taken back aims take it missed targets closes
        keys closes more message
        femur tibia patella anterior quadriceps hamstrings contact most loaded
        ligament ligaments solid dotted slack no equilibrium feasible meets conditions model's reached this nothing draw
        marks isometric force maximal the muscle's unit activations
        labels short stance before after cursor axis plot and trade-off
        scenario warnings help end deg
        enlarge terminal see not top plots above against than cap reaches unused here value edited room where its before
        need rows fewer aimed every one shown under misses leaves only that",
    );
    text.split(|c: char| !c.is_alphanumeric() && c != '-')
        .flat_map(|w| w.split('-').chain([w]))
        .map(str::to_lowercase)
        .filter(|w| !w.is_empty())
        .collect()
}

/// The words of a text: runs of letters and digits with a letter, three
/// characters or more (shorter ones are glyphs, units and tags).
fn words(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_alphanumeric())
        .filter(|w| w.chars().count() >= 3 && w.chars().any(char::is_alphabetic))
        .map(str::to_lowercase)
        .collect()
}

/// The titles on a line's borders (top and bottom), in either font.
fn titles(line: &str) -> Vec<String> {
    let chars: Vec<char> = line.chars().collect();
    let corner = |c: char| "┌╔└╚┐╗┘╝+".contains(c);
    let border = |c: char| "─═-=".contains(c);
    let mut out = Vec::new();
    let mut k = 0;
    while k + 1 < chars.len() {
        // A title starts after a corner or a border run, with a space.
        if (corner(chars[k]) || border(chars[k])) && chars[k + 1] == ' ' {
            let start = k + 2;
            let mut end = start;
            // It ends at a space followed by a border run or a corner.
            while end + 1 < chars.len()
                && !(chars[end] == ' ' && (border(chars[end + 1]) || corner(chars[end + 1])))
            {
                if corner(chars[end]) || "│║|#".contains(chars[end]) {
                    break;
                }
                end += 1;
            }
            if end + 1 < chars.len() && chars[end] == ' ' {
                out.push(chars[start..end].iter().collect());
            }
            k = end.max(k + 1);
        } else {
            k += 1;
        }
    }
    out
}

/// Whether a line is a border (the top or bottom of a pane).
fn is_border(line: &str) -> bool {
    let t = line.trim();
    t.chars().filter(|c| "─═".contains(*c)).count() >= 4
        || (t.starts_with('+') && t.contains("--"))
        || (t.starts_with('+') && t.contains("=="))
}

/// Two numbers written with nothing between them (`5.541.608*`,
/// `+32%+16%`, `1.608*0.951`, `3137614`).
fn touching(line: &str, ascii: bool) -> Option<String> {
    let c: Vec<char> = line.chars().collect();
    let digit = |k: usize| c.get(k).is_some_and(char::is_ascii_digit);
    for k in 0..c.len() {
        // `d.ddd.d`: a second decimal point in one run of digits.
        if digit(k) && c.get(k + 1) == Some(&'.') && digit(k + 2) {
            let mut j = k + 2;
            while digit(j) {
                j += 1;
            }
            if c.get(j) == Some(&'.') && digit(j + 1) {
                return Some(c[k..=j + 1].iter().collect());
            }
        }
        // A percentage or a star straight before a number.
        if matches!(c[k], '%' | '*')
            && (digit(k + 1) || (matches!(c.get(k + 1), Some('+' | '-')) && digit(k + 2)))
        {
            return Some(
                c[k.saturating_sub(3)..(k + 3).min(c.len())]
                    .iter()
                    .collect(),
            );
        }
        // A digit straight before a signed number (not a range in ASCII).
        if digit(k) && c.get(k + 1) == Some(&'+') && digit(k + 2) {
            return Some(c[k..k + 3].iter().collect());
        }
        if !ascii && digit(k) && c.get(k + 1) == Some(&'-') && digit(k + 2) {
            return Some(c[k..k + 3].iter().collect());
        }
        // Six digits in a row: two forces or counts run together.
        if (k..k + 6).all(digit) && !(k > 0 && c[k - 1] == '.') {
            return Some(c[k..k + 6].iter().collect());
        }
    }
    None
}

/// The columns of a `width`-wide frame the help covers (the panels behind
/// it are cut by it, as a sheet on a desk).
fn help_columns(width: u16) -> std::ops::Range<usize> {
    let w = 72.min(width) as usize;
    let x = (width as usize - w) / 2;
    x..x + w
}

/// Everything that must hold of one frame; `only` the columns to read.
fn check_frame(
    text: &str,
    vocabulary: &BTreeSet<String>,
    ascii: bool,
    only: Option<std::ops::Range<usize>>,
    what: &str,
) -> Result<(), String> {
    let fail = |why: String| Err(format!("{what}: {why}\n{text}"));
    if ascii && !text.is_ascii() {
        return fail("an ASCII frame holds other characters".into());
    }
    let last = text.lines().count().saturating_sub(1);
    for (k, line) in text.lines().enumerate() {
        // The status line is never under the help: it is read whole.
        let line: String = match &only {
            Some(r) if k < last => line.chars().skip(r.start).take(r.len()).collect(),
            _ => line.to_string(),
        };
        let line = line.as_str();
        if let Some(t) = touching(line, ascii) {
            return fail(format!("numbers touch: {t:?} in {line:?}"));
        }
        if line.contains('…') && !line.contains("solving…") && !line.contains("studies)…") {
            return fail(format!("a cut word: {line:?}"));
        }
        // Every word of a title or mark is whole; so is every word of a
        // Unicode frame (in ASCII, the plots are drawn in letters).
        let checked: Vec<String> = if is_border(line) {
            titles(line)
        } else if ascii {
            Vec::new()
        } else {
            vec![line.to_string()]
        };
        for part in checked {
            for w in words(&part) {
                if !vocabulary.contains(&w) {
                    return fail(format!("{w:?} is no word of the interface: {part:?}"));
                }
            }
        }
    }
    Ok(())
}

#[test]
fn every_builtin_fits_every_size_and_view() {
    let mut failures = Vec::new();
    for builtin in BUILTINS {
        let mut a = App::new(Scenario::from_builtin(builtin));
        check_views(&mut a, builtin.name, &VIEWS, &mut failures);
    }
    report(failures);
}

/// Compare mode fits too: the published knee against the knee with a
/// gastrocnemius and against the physiological knee, in every view, the
/// compared knee's curves for the selected condition and for every one.
#[test]
fn compare_mode_fits_every_size_and_view() {
    let mut failures = Vec::new();
    let mut views = VIEWS.to_vec();
    views.push(("every condition", "b", "b"));
    views.push(("strips, every condition", "bm", "mmb"));
    views.push(("comp100, every condition", "4b", "b1"));
    for other in ["paper-gastrocnemius", "physiological"] {
        let mut a = App::new(Scenario::embedded()).with_comparison(Scenario::open(other).unwrap());
        check_views(&mut a, &format!("paper vs {other}"), &views, &mut failures);
        assert!(a.comparison().is_some(), "the views keep comparing");
    }
    report(failures);
}

fn report(failures: Vec<String>) {
    let headlines: Vec<&str> = failures.iter().filter_map(|f| f.lines().next()).collect();
    assert!(
        failures.is_empty(),
        "{} frames fail:\n{}\nthe first:\n{}",
        failures.len(),
        headlines.join("\n"),
        failures.first().map_or("", String::as_str)
    );
}

/// Every view of `a` at every size, with and without `--ascii`.
fn check_views(a: &mut App, name: &str, views: &[(&str, &str, &str)], failures: &mut Vec<String>) {
    let themes = [PLAIN, ASCII];
    let a = &mut *a;
    {
        let vocabulary = vocabulary(a);
        let builtin_name = name;
        for &(view, open, close) in views {
            keys(a, open);
            for (w, h) in SIZES {
                for theme in themes {
                    let what = format!(
                        "{} {view} {w}x{h}{}",
                        builtin_name,
                        if theme.ascii { " ascii" } else { "" }
                    );
                    if view == "help" {
                        kneesim::tui::fit(a, w, h, theme);
                    }
                    let text = render_text(a, w, h, theme);
                    let only = (view == "help").then(|| help_columns(w));
                    if let Err(e) = check_frame(&text, &vocabulary, theme.ascii, only, &what) {
                        failures.push(e);
                    }
                    if let Some(rows) = plot_graph_rows(a, w, h, &theme)
                        && rows < 8
                    {
                        failures.push(format!("{what}: the plot has {rows} rows\n{text}"));
                    }
                    if view == "help" && !theme.ascii {
                        // The end is reachable, whole and marked.
                        keys(a, &"<Down>".repeat(200));
                        let end = render_text(a, w, h, theme);
                        if !end.contains(kneesim::tui::view::HELP_END) {
                            failures.push(format!("{what}: the help's end not reached\n{end}"));
                        }
                        let only = Some(help_columns(w));
                        if let Err(e) = check_frame(&end, &vocabulary, false, only, &what) {
                            failures.push(e);
                        }
                        keys(a, &"<Up>".repeat(200));
                    }
                }
            }
            keys(a, close);
            assert!(
                !a.help() && !a.tradeoff_open() && !a.presentation(),
                "{view}"
            );
        }
    }
}

/// The checks themselves fail where they should.
#[test]
fn the_frame_checks_can_fail() {
    assert!(touching("│▲ comp100   5.541.608*  0.951", false).is_some());
    assert!(touching("  vs ●  +32%+16%", false).is_some());
    assert!(touching("1.608*0.951", false).is_some());
    assert!(touching("3137614", false).is_some());
    assert!(touching("10┤ 0-100 % (keys 1-4)", true).is_none());
    assert!(touching("5.54  1.608*  0.951  6825  1427", false).is_none());
    assert_eq!(
        titles("┌ peaks (solved samples) vs health ──┐╔ ▶ ATT (mm) ══╗"),
        ["peaks (solved samples) vs health", "▶ ATT (mm)"]
    );
    assert_eq!(
        titles("+ controls (Tab) ---++ > ATT (mm) ==+"),
        ["controls (Tab)", "> ATT (mm)"]
    );
    let v = vocabulary(&app());
    for cut in ["● health", "▲ comp10", "toe-off · swi", "(flexi"] {
        assert!(
            words(cut).iter().any(|w| !v.contains(w)),
            "{cut:?} passes for whole"
        );
    }
    assert!(
        words("● healthy  ▲ comp100  toe-off · swing")
            .iter()
            .all(|w| v.contains(w))
    );
}

/// The presentation view gives the plot the screen: at 80×24 every plot of
/// every built-in has at least 16 rows of graph, its legend and its axis.
#[test]
fn the_presentation_plot_has_sixteen_rows_at_80x24() {
    for builtin in BUILTINS {
        let mut a = App::new(Scenario::from_builtin(builtin));
        keys(&mut a, "f");
        for _ in kneesim::tui::app::PlotKind::ALL {
            let text = render_text(&a, 80, 24, PLAIN);
            let rows = plot_graph_rows(&a, 80, 24, &PLAIN).unwrap_or(0);
            assert!(rows >= 16, "{}: {rows} rows\n{text}", builtin.name);
            assert!(
                text.contains("toe-off"),
                "{}: no axis\n{text}",
                builtin.name
            );
            assert!(!text.contains("controls (Tab)"), "{}\n{text}", builtin.name);
            keys(&mut a, "p");
        }
    }
}

/// Comparing, the readout at 80×24 holds TF and PF for every built-in
/// against the published knee, at the cursor and, after Shift-Tab, at the
/// peaks; each way says how to see the other.
#[test]
fn the_comparison_readout_holds_tf_and_pf_at_80x24() {
    for builtin in BUILTINS {
        let other = Scenario::from_builtin(builtin);
        let mut a = App::new(Scenario::embedded()).with_comparison(other);
        let text = render_text(&a, 80, 24, PLAIN);
        for word in ["ATT mm", "TF N", "PF N", "1st at", "2nd at", "2nd-1st"] {
            assert!(text.contains(word), "{}: no {word:?}\n{text}", builtin.name);
        }
        assert!(
            text.contains("peaks: Shift-Tab"),
            "{}\n{text}",
            builtin.name
        );
        keys(&mut a, "<S-Tab>");
        let text = render_text(&a, 80, 24, PLAIN);
        for word in ["TF N", "PF N", "1st peak", "2nd peak"] {
            assert!(text.contains(word), "{}: no {word:?}\n{text}", builtin.name);
        }
        assert!(
            text.contains("at the cursor: v"),
            "{}\n{text}",
            builtin.name
        );
    }
}
