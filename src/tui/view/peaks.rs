//! The peaks panel: every condition's column at every size, the headline
//! quantities first; each cell the peak over the solved samples and its change
//! against the healthy knee (on a second line where the panel is narrow).
//! The rest scrolls when the panel has focus.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::frame::{pane, with_mark};
use super::labels;
use crate::outputs;
use crate::summary::signed_percent;
use crate::summary::{BASELINE, Peak};
use crate::tui::app::{App, Focus};
use crate::tui::theme::Theme;

/// The widest short label: longer ones drop their unit.
const SHORT_LABEL: usize = 12;

/// The blanks at least between two cells of several parts (`6.35 (13%) +26%`):
/// one blank would read as a gap inside a cell.
const CELL_GAP: usize = 3;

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

/// One quantity's row(s): its label's forms and, per condition, the value
/// and change.
struct Row {
    labels: Vec<String>,
    cells: Vec<(String, Option<String>, Option<f64>)>,
}

/// The samples each condition solved, then those it did not, marked as in
/// the plot's legend: `66 (4!)`, `68 (1!, 1✕)`; the count of those it did not
/// solve stands where a peak's change does (under it where room is short).
fn rows(app: &App, long_labels: bool, theme: &Theme) -> Vec<Row> {
    let s = &app.summaries();
    let mut out = vec![Row {
        labels: vec!["solved".to_string()],
        cells: s
            .iter()
            .map(|c| {
                let unsolved: Vec<String> = [
                    (c.unreachable, theme.unreachable_glyph()),
                    (c.infeasible, theme.infeasible_glyph()),
                ]
                .into_iter()
                .filter(|(n, _)| *n > 0)
                .map(|(n, glyph)| format!("{n}{glyph}"))
                .collect();
                let unsolved = (!unsolved.is_empty()).then(|| format!("({})", unsolved.join(", ")));
                (c.solved.to_string(), unsolved, None)
            })
            .collect(),
    }];
    let Some(first) = s.first() else {
        return out;
    };
    for (k, (key, _)) in first.peaks.iter().enumerate() {
        let output = outputs::find(key).expect("summaries hold catalogue outputs");
        let [long, short_with_unit, short] = labels::output(output);
        out.push(Row {
            labels: if long_labels {
                vec![long, short_with_unit, short]
            } else if labels::width(&short_with_unit) <= SHORT_LABEL {
                vec![short_with_unit, short]
            } else {
                vec![short]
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

/// A cell's text in a form.
fn cell_text(form: Form, value: &str, change: &Option<String>, pct: &Option<f64>) -> String {
    match (form, change, pct) {
        (Form::Full, Some(c), Some(p)) => format!("{value} ({p:.0}%) {c}"),
        (Form::Full, None, Some(p)) => format!("{value} ({p:.0}%)"),
        (Form::Full | Form::Change, Some(c), _) => format!("{value} {c}"),
        _ => value.to_string(),
    }
}

/// The panel's titles, longest first, each saying what a cell holds.
fn titles(form: Form) -> [&'static str; 3] {
    match form {
        Form::Full => [
            "peaks over solved samples: peak (% of cycle at it) change vs healthy",
            "peak (% of cycle at it) change vs healthy",
            "peak (% cycle) change vs healthy",
        ],
        Form::Change => [
            "peaks over solved samples, each with its change vs healthy",
            "peaks, each with its change vs healthy",
            "peak and change vs healthy",
        ],
        Form::TwoLines => [
            "peaks over solved samples; under each, its change vs healthy",
            "peaks; under each, its change vs healthy",
            "peaks; under each, change vs healthy",
        ],
    }
}

/// The panel's header (the conditions, and what a cell holds) and its
/// quantities' lines (one or two each) for `area`. Every column is wider
/// than its widest cell, by `CELL_GAP` where a cell has several parts: no two
/// cells run together.
fn content(app: &App, area: Rect, theme: &Theme) -> (Form, Line<'static>, Vec<Vec<Line<'static>>>) {
    let n = app.summaries().len().max(1);
    let inner_width = area.width.saturating_sub(2) as usize;
    let long = inner_width >= 30 + 18 * n;
    let all = rows(app, long, theme);
    let label_width = all
        .iter()
        .map(|r| labels::width(&labels::fit(&r.labels, inner_width / 3)))
        .max()
        .unwrap_or(0);
    let cell = (inner_width.saturating_sub(label_width)) / n;
    let widest = |form: Form| {
        all.iter()
            .flat_map(|r| &r.cells)
            .map(|(v, c, p)| labels::width(&cell_text(form, v, c, p)))
            .max()
            .unwrap_or(0)
    };
    let form = [Form::Full, Form::Change]
        .into_iter()
        .find(|f| widest(*f) + CELL_GAP <= cell)
        .unwrap_or(Form::TwoLines);
    let names: Vec<[String; 2]> = (0..app.summaries().len())
        .map(|i| labels::condition(theme.glyph(i), &app.condition_label(i)))
        .collect();
    let full = names.iter().all(|f| labels::width(&f[0]) < cell);
    let mut header = vec![Span::raw(format!("{:label_width$}", ""))];
    for (i, forms) in names.iter().enumerate() {
        let name = if full { &forms[0] } else { &forms[1] };
        header.push(Span::styled(format!("{name:>cell$}"), theme.series(i)));
    }
    let mut body: Vec<Vec<Line>> = Vec::new();
    for row in &all {
        let label = labels::fit(&row.labels, label_width);
        let mut first = format!("{label:label_width$}");
        let mut second = format!("{:label_width$}", "");
        for (value, change, pct) in &row.cells {
            let text = cell_text(form, value, change, pct);
            first.push_str(&format!("{text:>cell$}"));
            second.push_str(&format!("{:>cell$}", change.clone().unwrap_or_default()));
        }
        let mut lines = vec![Line::raw(first)];
        if form == Form::TwoLines && row.cells.iter().any(|c| c.1.is_some()) {
            lines.push(Line::styled(second, theme.dim()));
        }
        body.push(lines);
    }
    (form, Line::from(header), body)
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
    let (_, _, body) = content(app, area, &Theme::PLAIN);
    last_start(&body, room(area))
}

/// Draws the panel; `app.peaks_scroll()` quantities are scrolled past, and
/// the bottom border says which are shown and how to see the others.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let (form, header, body) = content(app, area, theme);
    let focused = app.focus() == Focus::Peaks;
    let room = room(area);
    // Scroll by whole quantities, never past the last screenful.
    let start = app.peaks_scroll().min(last_start(&body, room));
    let mut lines = vec![header];
    let mut used = 0;
    let mut shown = 0;
    for group in &body[start..] {
        if used + group.len() > room {
            break;
        }
        lines.extend(group.iter().cloned());
        used += group.len();
        shown += 1;
    }
    let mark = (start + shown < body.len() || start > 0).then(|| {
        let arrows = match (start > 0, start + shown < body.len()) {
            (true, true) => format!("{}{}", theme.more_above(), theme.more_below()),
            (true, false) => theme.more_above().to_string(),
            _ => theme.more_below().to_string(),
        };
        format!(
            "{}–{} of {} ({}{arrows})",
            start + 1,
            start + shown,
            body.len(),
            if focused { "" } else { "Tab, " }
        )
    });
    let forms = titles(form);
    frame.render_widget(
        Paragraph::new(lines).block(with_mark(pane(&forms, area.width, focused, theme), mark)),
        area,
    );
}
