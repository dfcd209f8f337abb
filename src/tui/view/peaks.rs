//! The peaks panel: every condition's column at every size, the headline
//! quantities first; each cell the peak over the solved samples and its change
//! against the healthy knee (on a second line where the panel is narrow).
//! The rest scrolls when the panel has focus.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::frame::pane;
use crate::outputs;
use crate::summary::signed_percent;
use crate::summary::{BASELINE, Peak};
use crate::tui::app::{App, Focus};
use crate::tui::theme::Theme;

/// The widest short label: longer ones drop their unit.
const SHORT_LABEL: usize = 12;

/// How much a cell holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Form {
    /// `6.35 (13%) +26%`
    Full,
    /// `6.35 +26%`
    Change,
    /// `6.35`, the change on a line below.
    TwoLines,
}

/// One quantity's row(s): its label and, per condition, the value and change.
struct Row {
    label: String,
    cells: Vec<(String, Option<String>, Option<f64>)>,
}

fn rows(app: &App, long_labels: bool) -> Vec<Row> {
    let s = &app.summaries();
    let mut out: Vec<Row> = [("solved", 0usize), ("infeasible", 1), ("unreachable", 2)]
        .into_iter()
        .map(|(label, k)| Row {
            label: label.to_string(),
            cells: s
                .iter()
                .map(|c| {
                    let n = [c.solved, c.infeasible, c.unreachable][k];
                    (n.to_string(), None, None)
                })
                .collect(),
        })
        .collect();
    let Some(first) = s.first() else {
        return out;
    };
    for (k, (key, _)) in first.peaks.iter().enumerate() {
        let output = outputs::find(key).expect("summaries hold catalogue outputs");
        out.push(Row {
            label: if long_labels {
                output.label_with_unit()
            } else if output.short_with_unit().chars().count() <= SHORT_LABEL {
                output.short_with_unit()
            } else {
                output.short.clone()
            },
            cells: s
                .iter()
                .map(|c| {
                    let peak: Option<Peak> = c.peaks[k].1;
                    // Activations above 1 × MIF are flagged `*`.
                    let value = peak.map_or("—".to_string(), |p| {
                        if output.unit == "MIF" && p.value > 1.0 {
                            format!("{}*", output.format(p.value))
                        } else {
                            output.format(p.value)
                        }
                    });
                    // No change where there is nothing to compare.
                    let change = (c.name != BASELINE)
                        .then(|| c.change_pct[k].1.map(signed_percent))
                        .flatten();
                    (value, change, peak.map(|p| p.pct))
                })
                .collect(),
        });
    }
    out
}

/// The panel's header and its quantities' lines (one or two each) for
/// `area`.
fn content(app: &App, area: Rect, theme: &Theme) -> (Line<'static>, Vec<Vec<Line<'static>>>) {
    let n = app.summaries().len().max(1);
    let inner_width = area.width.saturating_sub(2) as usize;
    let long = inner_width >= 30 + 18 * n;
    let all = rows(app, long);
    let label_width = all
        .iter()
        .map(|r| r.label.chars().count())
        .max()
        .unwrap_or(0)
        .min(inner_width / 3);
    let cell = (inner_width.saturating_sub(label_width)) / n;
    let form = if cell >= 19 {
        Form::Full
    } else if cell >= 11 {
        Form::Change
    } else {
        Form::TwoLines
    };
    let mut header = vec![Span::raw(format!("{:label_width$}", ""))];
    for i in 0..app.summaries().len() {
        let name: String = format!("{} {}", theme.glyph(i), app.condition_label(i))
            .chars()
            .take(cell.saturating_sub(1))
            .collect();
        header.push(Span::styled(format!("{name:>cell$}"), theme.series(i)));
    }
    let mut body: Vec<Vec<Line>> = Vec::new();
    for row in &all {
        let label: String = row.label.chars().take(label_width).collect();
        let mut first = format!("{label:label_width$}");
        let mut second = format!("{:label_width$}", "");
        for (value, change, pct) in &row.cells {
            let text = match (form, change, pct) {
                (Form::Full, Some(c), Some(p)) => format!("{value} ({p:.0}%) {c}"),
                (Form::Full, None, Some(p)) => format!("{value} ({p:.0}%)"),
                (Form::Change, Some(c), _) => format!("{value} {c}"),
                _ => value.clone(),
            };
            first.push_str(&format!("{text:>cell$}"));
            second.push_str(&format!("{:>cell$}", change.clone().unwrap_or_default()));
        }
        let mut lines = vec![Line::raw(first)];
        if form == Form::TwoLines && row.cells.iter().any(|c| c.1.is_some()) {
            lines.push(Line::styled(second, theme.dim()));
        }
        body.push(lines);
    }
    (Line::from(header), body)
}

/// The rows of quantities under the header.
fn room(area: Rect) -> usize {
    area.height.saturating_sub(3) as usize
}

/// The first quantity of the last screenful: scrolling stops there.
fn last_start(body: &[Vec<Line<'static>>], room: usize) -> usize {
    let mut start = body.len();
    let mut used = 0;
    while start > 0 && used + body[start - 1].len() <= room {
        used += body[start - 1].len();
        start -= 1;
    }
    start
}

/// How far the panel in `area` can scroll.
pub fn max_scroll(app: &App, area: Rect) -> usize {
    let (_, body) = content(app, area, &Theme::PLAIN);
    last_start(&body, room(area))
}

/// Draws the panel; `app.peaks_scroll()` quantities are scrolled past.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let inner_width = area.width.saturating_sub(2) as usize;
    let (header, body) = content(app, area, theme);
    let focused = app.focus() == Focus::Peaks;
    let room = room(area);
    // Scroll by whole quantities, never past the last screenful.
    let start = app.peaks_scroll().min(last_start(&body, room));
    let mut lines = vec![header];
    let mut shown = 0;
    for group in &body[start..] {
        if lines.len() - 1 + group.len() > room {
            break;
        }
        lines.extend(group.iter().cloned());
        shown += 1;
    }
    let more = if start + shown < body.len() || start > 0 {
        format!(
            " · {}–{} of {} ({})",
            start + 1,
            start + shown,
            body.len(),
            if focused { "↑↓" } else { "Tab, ↑↓" }
        )
    } else {
        String::new()
    };
    let what = if inner_width >= 70 {
        "peaks over solved samples · change vs healthy"
    } else {
        "peaks (solved samples) vs healthy"
    };
    let title = format!("{what}{more}");
    frame.render_widget(
        Paragraph::new(lines).block(pane(title, focused, theme)),
        area,
    );
}
