//! While comparing two knees: a readout titled with what is compared that
//! gives, for the selected condition, both knees' values of the headline
//! outputs at the cursor (the compared knee's sample nearest the cursor's
//! % of cycle: the knees may have different samples), their peaks, and each
//! difference (the 2nd minus the 1st). Each column is as wide as its widest
//! entry and a space, so that no two numbers touch; the labels shorten by
//! the labels' rule, and where the columns still do not fit, the cursor's
//! go first (the peaks stay).

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::frame::{pane, with_mark};
use super::labels;
use crate::outputs::{self, Output};
use crate::solver::{SampleSolution, Status};
use crate::summary::ConditionSummary;
use crate::tui::app::App;
use crate::tui::theme::Theme;

/// The headline outputs shown: three where the frame is short.
pub fn headline_count(height: u16) -> usize {
    if height >= 48 { 6 } else { 3 }
}

/// The peak of output `key` in a condition's summary.
fn peak(summary: Option<&ConditionSummary>, key: &str) -> Option<f64> {
    summary?
        .peaks
        .iter()
        .find(|(k, _)| k == key)
        .and_then(|(_, p)| p.map(|p| p.value))
}

/// Of a condition's samples, the one nearest `pct` % of cycle.
pub fn nearest(samples: &[SampleSolution], pct: f64) -> Option<usize> {
    (0..samples.len()).min_by(|&a, &b| {
        (samples[a].pct - pct)
            .abs()
            .total_cmp(&(samples[b].pct - pct).abs())
    })
}

/// A value as the readout writes it: the unsolved sample's mark where it
/// has none.
fn value(o: &Output, s: Option<&SampleSolution>, theme: &Theme) -> (Option<f64>, String) {
    let Some(s) = s else {
        return (None, "—".to_string());
    };
    match s.status {
        Status::Solved => match o.value(s) {
            Some(v) => (Some(v), o.format(v)),
            None => (None, "—".to_string()),
        },
        Status::Unreachable => (None, theme.unreachable_glyph().to_string()),
        Status::Infeasible => (None, theme.infeasible_glyph().to_string()),
    }
}

/// The 2nd minus the 1st, signed.
fn difference(o: &Output, a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) => {
            let d = o.format(b - a);
            if b > a && !d.trim_start_matches(['0', '.']).is_empty() {
                format!("+{d}")
            } else {
                d
            }
        }
        _ => "—".to_string(),
    }
}

/// The readout's lines for `width` columns inside its border, at most
/// `rows` headline outputs: two header lines, a line per output, and a
/// line that names the knees.
pub fn lines(app: &App, rows: usize, width: usize, theme: &Theme) -> Vec<Line<'static>> {
    let Some(other) = app.comparison() else {
        return Vec::new();
    };
    let condition = app.condition_label(app.condition());
    let Some(j) = app.compared_condition() else {
        return vec![Line::styled(
            format!(
                "{} has no condition {}",
                other.name(),
                app.scenario().conditions[app.condition()].name
            ),
            theme.dim(),
        )];
    };
    let pct = app.scenario().gait.samples[app.cursor()].pct;
    let mine_sample = app.study().conditions[app.condition()]
        .samples
        .get(app.cursor());
    let theirs_samples = &other.study().conditions[j].samples;
    let theirs_at = nearest(theirs_samples, pct);
    let theirs_sample = theirs_at.map(|k| &theirs_samples[k]);
    let mine = app.summaries().get(app.condition());
    let theirs = other.summaries().get(j);
    let outputs = outputs::headlines(rows);
    // Every cell first: label forms, then the cursor's three and the peaks'.
    let mut cells: Vec<[String; 6]> = Vec::new();
    for o in &outputs {
        let (a, a_text) = value(o, mine_sample, theme);
        let (b, b_text) = value(o, theirs_sample, theme);
        let (pa, pb) = (peak(mine, &o.key), peak(theirs, &o.key));
        let show = |v: Option<f64>| v.map_or("—".to_string(), |v| o.format(v));
        cells.push([
            a_text,
            b_text,
            difference(o, a, b),
            show(pa),
            show(pb),
            difference(o, pa, pb),
        ]);
    }
    let heads = ["1st", "2nd", "2nd-1st", "1st", "2nd", "2nd-1st"];
    let columns: Vec<usize> = (0..6)
        .map(|c| {
            cells
                .iter()
                .map(|r| labels::width(&r[c]))
                .chain([labels::width(heads[c])])
                .max()
                .unwrap_or(1)
                + 1
        })
        .collect();
    let at = format!("at {pct:.1}%");
    let group = |range: std::ops::Range<usize>, title: &str| {
        columns[range]
            .iter()
            .sum::<usize>()
            .max(labels::width(title) + 1)
    };
    // The widest labels that fit with both groups, else with the peaks only.
    let forms: Vec<[String; 3]> = outputs.iter().map(|o| labels::output(o)).collect();
    let label_width = |level: usize| {
        forms
            .iter()
            .map(|f| labels::width(&f[level]))
            .chain([labels::width(&condition)])
            .max()
            .unwrap_or(0)
    };
    let (cursor_group, peaks_group) = (group(0..3, &at), group(3..6, "peaks"));
    let fits = |level: usize, both: bool| {
        label_width(level) + peaks_group + if both { cursor_group } else { 0 } <= width
    };
    let (level, both) = [(0, true), (1, true), (2, true), (1, false), (2, false)]
        .into_iter()
        .find(|&(l, b)| fits(l, b))
        .unwrap_or((2, false));
    let lw = label_width(level);
    let shown: Vec<usize> = if both {
        (0..6).collect()
    } else {
        (3..6).collect()
    };
    // Widens a group's last column to the group's width.
    let widths: Vec<usize> = shown
        .iter()
        .map(|&c| {
            let (range, g) = if c < 3 {
                (0..3, cursor_group)
            } else {
                (3..6, peaks_group)
            };
            let sum: usize = columns[range.clone()].iter().sum();
            columns[c] + if c == range.end - 1 { g - sum } else { 0 }
        })
        .collect();
    let mut top = format!("{condition:<lw$}");
    if both {
        top.push_str(&format!("{at:>cursor_group$}"));
    }
    top.push_str(&format!("{:>peaks_group$}", "peaks"));
    let mut second = format!("{:lw$}", "");
    for (&c, w) in shown.iter().zip(&widths) {
        second.push_str(&format!("{:>w$}", heads[c]));
    }
    let mut out = vec![
        Line::styled(top, theme.heading()),
        Line::styled(second, theme.heading()),
    ];
    for (row, f) in cells.iter().zip(&forms) {
        let mut spans = vec![Span::styled(format!("{:<lw$}", f[level]), theme.text())];
        for (&c, w) in shown.iter().zip(&widths) {
            let style = if c % 3 == 1 {
                theme.compared_series(app.condition())
            } else {
                theme.text()
            };
            spans.push(Span::styled(format!("{:>w$}", row[c]), style));
        }
        out.push(Line::from(spans));
    }
    // The knees by name; where the compared knee's nearest sample is not at
    // the cursor's %, where it is.
    let theirs_pct = theirs_sample
        .map(|s| s.pct)
        .filter(|p| (p - pct).abs() >= 0.05);
    let mut names = format!(
        "1st {} · 2nd {} (read-only)",
        app.scenario().name,
        other.name()
    );
    if both && let Some(p) = theirs_pct {
        names.push_str(&format!(" at {p:.1}%"));
    }
    if labels::width(&names) > width {
        names = "1st edited · 2nd read-only".to_string();
    }
    out.push(Line::styled(names, theme.dim()));
    out
}

/// The rows the readout takes with its border, in a frame `height` high.
pub fn height(app: &App, height: u16) -> u16 {
    lines(app, headline_count(height), 200, &Theme::PLAIN).len() as u16 + 2
}

/// Draws the readout into `area` (while comparing): the lines that fit.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(title) = app.comparison_title() else {
        return;
    };
    let short = app
        .comparison()
        .map(|c| format!("{} vs {}", app.scenario().name, c.name()))
        .unwrap_or_default();
    let block = pane(
        &[title.as_str(), short.as_str(), "comparing"],
        area.width,
        false,
        theme,
    );
    let inner = block.inner(area);
    let rows = headline_count(frame.area().height);
    let mut lines = lines(app, rows, inner.width as usize, theme);
    // Where rows are short, the line naming the knees goes first (the title
    // names them), then the last outputs.
    if lines.len() > inner.height as usize && lines.len() > 3 {
        lines.pop();
    }
    let hidden = lines.len().saturating_sub(inner.height as usize);
    lines.truncate(inner.height as usize);
    let mark = (hidden > 0).then(|| format!("{} {hidden} more", theme.more_below()));
    frame.render_widget(Paragraph::new(lines).block(with_mark(block, mark)), area);
}
