//! The readouts at the cursor: the shown conditions side by side (the study's
//! headline quantities, each with its change against the healthy knee), and
//! every output of the selected condition.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::frame::{pane, with_mark};
use super::labels;
use crate::outputs::{self, Output, present};
use crate::solver::{SampleSolution, Status};
use crate::summary::signed_percent;
use crate::tui::app::App;
use crate::tui::theme::Theme;

/// The quantities compared, in order.
pub const COMPARED: [&str; 6] = [
    "att_mm",
    "hamstring_activation",
    "quadriceps_activation",
    "tf_contact_n",
    "pf_contact_n",
    "acl_n",
];

/// Where the cursor is, in words, longest first: `29.0% of cycle (sample
/// 21) · stance`, `29.0% of cycle`, `29.0%`.
pub fn cursor_forms(app: &App) -> [String; 3] {
    let pct = app.scenario().gait.samples[app.cursor()].pct;
    let phase = match app.scenario().gait.toe_off_pct {
        Some(t) if pct >= t => " · swing",
        Some(_) => " · stance",
        None => "",
    };
    [
        format!("{pct:.1}% of cycle (sample {}){phase}", app.cursor() + 1),
        format!("{pct:.1}% of cycle"),
        format!("{pct:.1}%"),
    ]
}

/// One shown condition's rows in the comparison: its values and, under
/// it, its change against the healthy knee.
struct Group {
    condition: usize,
    lines: Vec<Line<'static>>,
}

/// The comparison readout for `width` columns: its two header lines and a
/// group of lines per shown condition. Each column is as wide as its widest
/// entry and a space, so that no two numbers touch; the names take what is
/// left, glyph alone where the name does not fit (the legend names it).
fn compare_table(app: &App, theme: &Theme, width: usize) -> (Vec<Line<'static>>, Vec<Group>) {
    let outputs: Vec<&Output> = COMPARED.iter().filter_map(|k| outputs::find(k)).collect();
    let baseline = app.baseline();
    let sample = |i: usize| &app.study().conditions[i].samples[app.cursor()];
    let value =
        |s: &SampleSolution, o: &Output| (s.status == Status::Solved).then(|| o.value(s)).flatten();
    // Every cell's text first, to size the columns.
    enum Row {
        Values(usize, Vec<(String, ratatui::style::Style)>),
        Message(usize, String),
        Change(usize, Vec<String>),
    }
    let mut rows = Vec::new();
    for i in app.shown_conditions() {
        let s = sample(i);
        match s.status {
            Status::Solved => rows.push(Row::Values(
                i,
                outputs
                    .iter()
                    .map(|o| match value(s, o) {
                        Some(v) => beyond_strength(o, v, theme),
                        None => ("—".to_string(), theme.text()),
                    })
                    .collect(),
            )),
            Status::Unreachable => rows.push(Row::Message(
                i,
                format!("{} target not reached", theme.unreachable_glyph()),
            )),
            Status::Infeasible => rows.push(Row::Message(
                i,
                format!("{} infeasible", theme.infeasible_glyph()),
            )),
        }
        if let Some(b) = baseline.filter(|b| *b != i && s.status == Status::Solved) {
            let base = sample(b);
            rows.push(Row::Change(
                b,
                outputs
                    .iter()
                    .map(|o| match (value(s, o), value(base, o)) {
                        (Some(v), Some(w)) if w != 0.0 => signed_percent((v - w) / w.abs() * 100.0),
                        (Some(0.0), Some(_)) => "+0%".to_string(),
                        _ => "—".to_string(),
                    })
                    .collect(),
            ));
        }
    }
    let mut columns: Vec<usize> = outputs
        .iter()
        .map(|o| labels::width(&o.short).max(labels::width(o.unit)) + 1)
        .collect();
    for row in &rows {
        let texts: Vec<usize> = match row {
            Row::Values(_, cells) => cells.iter().map(|c| labels::width(&c.0)).collect(),
            Row::Change(_, cells) => cells.iter().map(|c| labels::width(c)).collect(),
            Row::Message(..) => continue,
        };
        for (c, w) in columns.iter_mut().zip(texts) {
            *c = (*c).max(w + 1);
        }
    }
    let values: usize = columns.iter().sum();
    let shown = app.shown_conditions();
    let full_names = shown
        .iter()
        .map(|&i| labels::width(&labels::condition(theme.glyph(i), &app.condition_label(i))[0]))
        .max()
        .unwrap_or(0);
    // `  vs ●` under each: the names' column is never narrower.
    let short_names = 6;
    let (full, name_width) = if values + full_names.max(short_names) < width {
        (true, full_names.max(short_names) + 1)
    } else {
        (false, short_names + 1)
    };
    // What is left widens the narrowest columns, up to 9, as far as it goes.
    let mut spare = width.saturating_sub(name_width + values);
    while spare > 0 {
        let Some(c) = columns.iter_mut().filter(|c| **c < 9).min_by_key(|c| **c) else {
            break;
        };
        *c += 1;
        spare -= 1;
    }
    let head = |f: &dyn Fn(&Output) -> String| {
        let mut text = format!("{:name_width$}", "");
        for (o, w) in outputs.iter().zip(&columns) {
            text.push_str(&format!("{:>w$}", f(o)));
        }
        Line::styled(text, theme.heading())
    };
    let header = vec![head(&|o| o.short.clone()), head(&|o| o.unit.to_string())];
    let mut groups: Vec<Group> = Vec::new();
    for row in rows {
        match row {
            Row::Values(i, cells) => {
                let mut spans = vec![name_span(app, theme, i, full, name_width)];
                for ((text, style), w) in cells.into_iter().zip(&columns) {
                    spans.push(Span::styled(format!("{text:>w$}"), style));
                }
                groups.push(Group {
                    condition: i,
                    lines: vec![Line::from(spans)],
                });
            }
            Row::Message(i, text) => groups.push(Group {
                condition: i,
                lines: vec![Line::from(vec![
                    name_span(app, theme, i, full, name_width),
                    Span::styled(text, theme.dim()),
                ])],
            }),
            Row::Change(b, cells) => {
                let mut text = format!("{:name_width$}", format!("  vs {}", theme.glyph(b)));
                for (c, w) in cells.iter().zip(&columns) {
                    text.push_str(&format!("{c:>w$}"));
                }
                if let Some(g) = groups.last_mut() {
                    g.lines.push(Line::styled(text, theme.text()));
                }
            }
        }
    }
    (header, groups)
}

fn name_span(app: &App, theme: &Theme, i: usize, full: bool, width: usize) -> Span<'static> {
    let forms = labels::condition(theme.glyph(i), &app.condition_label(i));
    let name = if full { &forms[0] } else { &forms[1] };
    Span::styled(format!("{name:width$}"), theme.series(i))
}

/// The comparison readout's lines for `width` columns, all of them.
pub fn compare_lines(app: &App, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let (mut lines, groups) = compare_table(app, theme, width);
    lines.extend(groups.into_iter().flat_map(|g| g.lines));
    lines
}

/// A value as shown, flagged `*` in the warning style where it is an
/// activation above 1: more than the muscle's maximal isometric force.
pub fn beyond_strength(o: &Output, v: f64, theme: &Theme) -> (String, ratatui::style::Style) {
    if o.unit == "MIF" && v > 1.0 {
        (format!("{}*", o.format(v)), theme.warning())
    } else {
        (o.format(v), theme.text())
    }
}

/// The rows the comparison readout needs with its border: two of headers,
/// one per shown condition and one per change line.
pub fn compare_height(app: &App) -> u16 {
    (compare_lines(app, &Theme::PLAIN, 200).len() + 2) as u16
}

/// The first group shown where `room` rows hold the groups from there: the
/// first, unless the selected condition's rows would not show.
fn first_shown(groups: &[Group], selected: usize, room: usize) -> usize {
    let Some(target) = groups.iter().position(|g| g.condition == selected) else {
        return 0;
    };
    let rows_to =
        |from: usize, to: usize| -> usize { groups[from..=to].iter().map(|g| g.lines.len()).sum() };
    (0..=target)
        .find(|&start| rows_to(start, target) <= room)
        .unwrap_or(target)
}

/// Draws the comparison: the conditions whose rows fit, the selected one
/// among them, and on the bottom border how many more conditions there are
/// above and below and the keys that show them (the condition keys).
pub fn draw_compare(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let forms: Vec<String> = cursor_forms(app)
        .iter()
        .map(|w| format!("at {w}"))
        .collect();
    let block = pane(&forms, area.width, false, theme);
    let inner = block.inner(area);
    let (mut lines, groups) = compare_table(app, theme, inner.width as usize);
    let room = (inner.height as usize).saturating_sub(lines.len());
    let start = first_shown(&groups, app.condition(), room);
    // Whole conditions only (a row and its change), counted as conditions.
    let above = start;
    let mut used = 0;
    let mut shown = 0;
    for g in &groups[start..] {
        if used + g.lines.len() > room {
            break;
        }
        lines.extend(g.lines.iter().cloned());
        used += g.lines.len();
        shown += 1;
    }
    // Too few rows for one whole condition: the selected one's first rows.
    if shown == 0
        && let Some(g) = groups.get(start)
    {
        lines.extend(g.lines.iter().take(room).cloned());
        shown = 1;
    }
    let below = groups.len() - above - shown;
    let mut marks = Vec::new();
    if above > 0 {
        marks.push(format!("{} {above} more", theme.more_above()));
    }
    if below > 0 {
        marks.push(format!("{} {below} more", theme.more_below()));
    }
    let mark = (!marks.is_empty()).then(|| {
        let n = app.scenario().conditions.len();
        format!("{} (keys 1–{n})", marks.join(" · "))
    });
    frame.render_widget(Paragraph::new(lines).block(with_mark(block, mark)), area);
}

pub fn draw_detail(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let name = app.condition_label(app.condition());
    let forms: Vec<String> = cursor_forms(app)
        .iter()
        .map(|w| format!("{name} at {w}"))
        .collect();
    let block = pane(&forms, area.width, false, theme);
    let inner = block.inner(area);
    let lines: Vec<Line> = readout_lines(app, inner.width as usize, inner.height as usize)
        .into_iter()
        .map(Line::from)
        .collect();
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// The detail readout's text for a panel `width × height` inside its
/// border: every output of the selected condition at the cursor, labelled
/// (label and unit) where there is room, else by short label and unit, else
/// in compact form (short labels, several to a line), so that nothing is left
/// out at 80×24.
pub fn readout_lines(app: &App, width: usize, height: usize) -> Vec<String> {
    let samples = &app.study().conditions[app.condition()].samples;
    let s = &samples[app.cursor()];
    // A solved sample needs no word but where the knee is in a state the
    // published model does not have; the others say what they are.
    let height_mm = app.scenario().model.params.patella_height;
    let status = match s.status {
        Status::Solved => s
            .equilibrium
            .and_then(|eq| eq.extended_state(height_mm))
            .map(str::to_string),
        Status::Unreachable => Some("unreachable: the lowest-ATT solution found".to_string()),
        Status::Infeasible => Some(match s.infeasibility {
            Some(why) => format!("infeasible: {why}"),
            None => "infeasible".to_string(),
        }),
    };
    let shown: Vec<&Output> = present(samples)
        .into_iter()
        .filter(|o| o.key != "pct")
        .collect();
    let value = |o: &Output| o.value(s).map_or("—".to_string(), |v| o.format(v));
    // A long reason (every condition an infeasible sample fails) is wrapped
    // between words, not cut at the panel's edge.
    let mut lines: Vec<String> = status
        .map(|s| super::status::message_lines(&s, width))
        .unwrap_or_default();
    let room = height.saturating_sub(lines.len());
    let value_width = shown
        .iter()
        .map(|o| value(o).chars().count())
        .max()
        .unwrap_or(1);
    for label in [
        Output::label_with_unit as fn(&Output) -> String,
        Output::short_with_unit,
    ] {
        let labels: Vec<String> = shown.iter().map(|o| label(o)).collect();
        let label_width = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
        let cell = label_width + 1 + value_width;
        let columns = ((width + 2) / (cell + 2)).max(1);
        if cell <= width && shown.len().div_ceil(columns) <= room {
            let cells: Vec<String> = labels
                .iter()
                .zip(&shown)
                .map(|(l, o)| format!("{l:<label_width$} {:>value_width$}", value(o)))
                .collect();
            // Column by column, so that related outputs stay together.
            let rows = shown.len().div_ceil(columns);
            for r in 0..rows {
                let row: Vec<&str> = (0..columns)
                    .filter_map(|c| cells.get(c * rows + r).map(String::as_str))
                    .collect();
                lines.push(row.join("  "));
            }
            return lines;
        }
    }
    let mut line = String::new();
    for o in &shown {
        let cell = format!("{} {}", o.short, value(o));
        if !line.is_empty() && line.chars().count() + 2 + cell.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push_str("  ");
        }
        line.push_str(&cell);
    }
    lines.push(line);
    lines
}
