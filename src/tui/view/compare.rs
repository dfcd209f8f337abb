//! While comparing two knees: a small readout over the foot of the frame's
//! right side, titled with what is compared, that gives for the selected
//! condition both knees' peaks of the headline outputs and their difference.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Clear, Paragraph};

use super::frame::pane;
use crate::outputs;
use crate::summary::ConditionSummary;
use crate::tui::app::App;
use crate::tui::theme::Theme;

/// The peak of output `key` in a condition's summary.
fn peak(summary: Option<&ConditionSummary>, key: &str) -> Option<f64> {
    summary?
        .peaks
        .iter()
        .find(|(k, _)| k == key)
        .and_then(|(_, p)| p.map(|p| p.value))
}

/// The readout's lines, for `width` columns inside its border.
pub fn lines(app: &App, rows: usize, width: usize) -> Vec<String> {
    let Some(other) = app.comparison() else {
        return Vec::new();
    };
    let condition = &app.scenario().conditions[app.condition()].name;
    let Some(j) = app.compared_condition() else {
        return vec![format!("{} has no condition {condition}", other.name())];
    };
    let mine = app.summaries().get(app.condition());
    let theirs = other.summaries().get(j);
    let cut = |s: &str, n: usize| {
        if s.chars().count() <= n {
            s.to_string()
        } else {
            let mut t: String = s.chars().take(n.saturating_sub(1)).collect();
            t.push('…');
            t
        }
    };
    const LABEL: usize = 16;
    let col = (width.saturating_sub(LABEL) / 3).clamp(8, 22);
    let mut out = vec![format!(
        "{:<LABEL$}{:>col$}{:>col$}{:>col$}",
        cut(&format!("{condition} peaks"), LABEL - 1),
        cut(&app.scenario().name, col - 1),
        cut(other.name(), col - 1),
        "difference"
    )];
    for o in outputs::headlines(rows) {
        let (a, b) = (peak(mine, &o.key), peak(theirs, &o.key));
        let show = |v: Option<f64>| v.map_or("—".to_string(), |v| o.format(v));
        let diff = match (a, b) {
            (Some(a), Some(b)) => {
                let d = o.format(b - a);
                if b > a && !d.trim_start_matches(['0', '.']).is_empty() {
                    format!("+{d}")
                } else {
                    d
                }
            }
            _ => "—".to_string(),
        };
        out.push(format!(
            "{:<LABEL$}{:>col$}{:>col$}{:>col$}",
            cut(&o.short_with_unit(), LABEL - 1),
            show(a),
            show(b),
            diff
        ));
    }
    out.push("difference: 2nd - 1st · the 2nd is read-only".to_string());
    out
}

/// Draws the readout while comparing, right of the `controls` and above
/// `below` (the message or the status line).
pub fn draw(frame: &mut Frame, controls: Option<Rect>, below: Rect, app: &App, theme: &Theme) {
    let Some(title) = app.comparison_title() else {
        return;
    };
    let area = frame.area();
    let left = controls.map_or(area.x, |c| c.right());
    let bottom = below.y;
    let rows = if area.height >= 40 { 6 } else { 3 };
    let width = area.right().saturating_sub(left);
    let lines = lines(app, rows, width.saturating_sub(2) as usize);
    let height = (lines.len() as u16 + 2).min(bottom.saturating_sub(area.y));
    let rect = Rect::new(left, bottom.saturating_sub(height), width, height);
    frame.render_widget(Clear, rect);
    frame.render_widget(
        Paragraph::new(lines.into_iter().map(Line::from).collect::<Vec<_>>())
            .style(theme.base())
            .block(pane(
                &[title.as_str(), "comparing"],
                rect.width,
                false,
                theme,
            )),
        rect,
    );
}
