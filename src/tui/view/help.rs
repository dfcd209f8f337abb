//! The help: the scenario's warnings first, where it has any; every key (from
//! the key map, so it never lies); what the marks mean; and what every short
//! label stands for (from the output catalogue, so it never lies either).
//! It scrolls, says on its bottom border how much is below, and ends with a
//! line that says so.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Clear, Paragraph};

use super::frame::{pane, with_mark};
use super::layout::HELP_WIDTH;
use super::status::warnings;
use crate::outputs;
use crate::tui::app::App;
use crate::tui::keymap::help_lines;
use crate::tui::theme::Theme;

/// The last line, so that the end reads as the end.
pub const END: &str = "(end of the help)";

/// What the marks mean, and what each short label stands for: every output
/// of the study, from the catalogue (`ATT (mm)  anterior tibial
/// translation`).
pub fn glossary(app: &App, theme: &Theme) -> Vec<String> {
    let mut out = vec![
        "Marks".to_string(),
        format!(
            "{}    an activation above 1: more than the muscle's maximal",
            '*'
        ),
        "     isometric force (MIF), the unit of the activations".to_string(),
        format!(
            "{}    after a control's value: edited (its value before, where room)",
            theme.edited_mark()
        ),
        format!(
            "{}    infeasible: no equilibrium here meets the model's conditions",
            theme.infeasible_glyph()
        ),
        format!(
            "{}    unreachable: no activation up to the cap reaches the target",
            theme.unreachable_glyph()
        ),
        format!(
            "(4{})  in the legend: 4 samples of the condition unreachable",
            theme.unreachable_glyph()
        ),
        format!(
            "={}   in the legend: the curve lies under {}'s (drawn over it) at",
            theme.glyph(1),
            theme.glyph(1)
        ),
        "     half or more of its samples, so look for it there".to_string(),
        format!("{}    compensation target", theme.target_glyph()),
        format!(
            "{}    compensation window (under the axis)",
            theme.window_line()
        ),
        format!(
            "{}    toe-off: stance before, swing after",
            theme.dashed_vertical()
        ),
        format!("{}    the cursor (under the axis)", theme.cursor_mark()),
        format!(
            "{}    1 × MIF on the activation plots and the trade-off",
            theme.dashed_horizontal()
        ),
        "vs   the change against the healthy knee".to_string(),
        format!(
            "ligament plot: {}",
            crate::ligament::Ligament::ALL
                .into_iter()
                .map(|l| format!("{} {}", theme.ligament_glyph(l), l.short_label()))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        String::new(),
        "Short labels".to_string(),
    ];
    let samples = app.study().conditions.iter().flat_map(|c| &c.samples);
    let shown: Vec<&outputs::Output> = outputs::present(samples)
        .into_iter()
        .filter(|o| o.key != "pct")
        .collect();
    let width = shown
        .iter()
        .map(|o| o.short_with_unit().chars().count())
        .max()
        .unwrap_or(0);
    for o in shown {
        out.push(format!("{:<width$}  {}", o.short_with_unit(), o.label));
    }
    out
}

/// `text` in lines of `width`, words whole, the lines after the first
/// indented by `indent`.
fn wrap(text: &str, width: usize, indent: usize) -> Vec<String> {
    let mut out = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let used = line.chars().count();
        if used > indent && used + 1 + word.chars().count() > width {
            out.push(std::mem::take(&mut line));
            line = " ".repeat(indent);
        }
        if !line.trim().is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    out.push(line);
    out
}

/// The help's lines for `width` columns inside its border.
pub fn lines(app: &App, theme: &Theme, width: usize) -> Vec<String> {
    let mut out = Vec::new();
    let warnings = warnings(app);
    if !warnings.is_empty() {
        out.push("Warnings of this scenario".to_string());
        for w in &warnings {
            out.extend(wrap(&format!("- {w}"), width, 2));
        }
        out.push(String::new());
    }
    out.push("Keys".to_string());
    for (keys, what) in help_lines() {
        out.extend(wrap(&format!("{keys:<16} {what}"), width, 17));
    }
    out.push(String::new());
    for line in glossary(app, theme) {
        out.extend(wrap(&line, width, 5));
    }
    out.push(String::new());
    out.push(END.to_string());
    out
}

/// The help's place in `area`, its lines, and how far it can scroll there.
fn fit(app: &App, area: Rect, theme: &Theme) -> (Rect, Vec<String>, u16) {
    let width = HELP_WIDTH.min(area.width);
    let lines = lines(app, theme, width.saturating_sub(2) as usize);
    let n = lines.len() as u16;
    let height = (n + 2).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    (popup, lines, n.saturating_sub(height.saturating_sub(2)))
}

pub fn max_scroll(app: &App, area: Rect, theme: &Theme) -> u16 {
    fit(app, area, theme).2
}

pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let (popup, lines, last) = fit(app, area, theme);
    let scroll = app.help_scroll().min(last);
    let below = last - scroll;
    let mark = match (below > 0, scroll > 0) {
        (true, _) => Some(format!("{} {below} more (↑↓ Space)", theme.more_below())),
        (false, true) => Some(format!("{} back to the top", theme.more_above())),
        _ => None,
    };
    let forms = ["help and keys (? Esc q close)", "help (? Esc q)"];
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines.into_iter().map(Line::from).collect::<Vec<_>>())
            .style(theme.base())
            .scroll((scroll, 0))
            .block(with_mark(pane(&forms, popup.width, true, theme), mark)),
        popup,
    );
}
