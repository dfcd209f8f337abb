//! The readouts at the cursor: the shown conditions side by side (the study's
//! headline quantities, each with its change against the healthy knee), and
//! every output of the selected condition.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::frame::pane;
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

/// Where the cursor is, in words: `29.0% of cycle (sample 21) · stance`.
pub fn cursor_words(app: &App) -> String {
    let pct = app.scenario().gait.samples[app.cursor()].pct;
    let phase = match app.scenario().gait.toe_off_pct {
        Some(t) if pct >= t => " · swing",
        Some(_) => " · stance",
        None => "",
    };
    format!("{pct:.1}% of cycle (sample {}){phase}", app.cursor() + 1)
}

/// The comparison readout's lines for `width` columns.
pub fn compare_lines(app: &App, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let outputs: Vec<&Output> = COMPARED.iter().filter_map(|k| outputs::find(k)).collect();
    // The names as wide as the longest needs (`▲ comp100 [50%]`), the values
    // in what is left, at least 6 columns each.
    let longest = app
        .shown_conditions()
        .iter()
        .map(|&i| app.condition_label(i).chars().count() + 3)
        .max()
        .unwrap_or(8);
    let name_width = longest.min(width.saturating_sub(6 * outputs.len())).max(6);
    let cell = ((width.saturating_sub(name_width)) / outputs.len()).clamp(6, 9);
    let head = |f: &dyn Fn(&Output) -> String| {
        let mut text = format!("{:name_width$}", "");
        for o in &outputs {
            text.push_str(&format!("{:>cell$}", f(o)));
        }
        Line::styled(text, theme.heading())
    };
    let mut lines = vec![head(&|o| o.short.clone()), head(&|o| o.unit.to_string())];
    let baseline = app.baseline();
    let sample = |i: usize| &app.study().conditions[i].samples[app.cursor()];
    let value =
        |s: &SampleSolution, o: &Output| (s.status == Status::Solved).then(|| o.value(s)).flatten();
    for i in app.shown_conditions() {
        let s = sample(i);
        let name: String = format!("{} {}", theme.glyph(i), app.condition_label(i))
            .chars()
            .take(name_width.saturating_sub(1))
            .collect();
        let mut spans = vec![Span::styled(format!("{name:name_width$}"), theme.series(i))];
        match s.status {
            Status::Solved => {
                for o in &outputs {
                    let (text, style) = match value(s, o) {
                        Some(v) => beyond_strength(o, v, theme),
                        None => ("—".to_string(), theme.text()),
                    };
                    spans.push(Span::styled(format!("{text:>cell$}"), style));
                }
            }
            Status::Unreachable => spans.push(Span::styled(
                format!("{} target not reached", theme.unreachable_glyph()),
                theme.dim(),
            )),
            Status::Infeasible => spans.push(Span::styled(
                format!("{} no equilibrium", theme.infeasible_glyph()),
                theme.dim(),
            )),
        }
        lines.push(Line::from(spans));
        // The change against the healthy knee, under every other condition.
        if let Some(b) = baseline.filter(|b| *b != i && s.status == Status::Solved) {
            let base = sample(b);
            let mut text = format!("{:name_width$}", format!("  vs {}", theme.glyph(b)));
            for o in &outputs {
                let change = match (value(s, o), value(base, o)) {
                    (Some(v), Some(w)) if w != 0.0 => signed_percent((v - w) / w.abs() * 100.0),
                    (Some(0.0), Some(_)) => "+0%".to_string(),
                    _ => "—".to_string(),
                };
                text.push_str(&format!("{change:>cell$}"));
            }
            lines.push(Line::styled(text, theme.text()));
        }
    }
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
    let shown = app.shown_conditions();
    let baseline_shown = app.baseline().is_some_and(|b| shown.contains(&b));
    let changes = if baseline_shown { shown.len() - 1 } else { 0 };
    (2 + shown.len() + changes + 2) as u16
}

pub fn draw_compare(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let block = pane(format!("at {}", cursor_words(app)), false, theme);
    let inner = block.inner(area);
    let lines = compare_lines(app, theme, inner.width as usize);
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

pub fn draw_detail(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let title = format!(
        "{} at {}",
        app.condition_label(app.condition()),
        cursor_words(app)
    );
    let block = pane(title, false, theme);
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
    // A solved sample needs no word; the others say what they are.
    let status = match s.status {
        Status::Solved => None,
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
    let mut lines: Vec<String> = status.into_iter().collect();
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
