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

/// The headline outputs the tall readout shows (the compact one, for a
/// frame under [`TALL`] rows, shows five: ATT, the muscles' activations and
/// the two contact forces).
pub fn headline_count(_height: u16) -> usize {
    6
}

/// From this height the readout has a row per output; under it, a column
/// per output (the compact form).
pub const TALL: u16 = 48;

/// The outputs of the compact form.
const COMPACT_OUTPUTS: usize = 5;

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

/// Each output's six cells for the selected condition of both knees: at
/// the cursor (the compared knee at its nearest sample) the 1st, the 2nd and
/// their difference, then the same of their peaks; `j` is the compared
/// knee's counterpart condition.
fn knee_cells(app: &App, j: usize, outputs: &[&Output], theme: &Theme) -> Vec<[String; 6]> {
    let Some(other) = app.comparison() else {
        return Vec::new();
    };
    let pct = app.scenario().gait.samples[app.cursor()].pct;
    let mine_sample = app.study().conditions[app.condition()]
        .samples
        .get(app.cursor());
    let theirs_samples = &other.study().conditions[j].samples;
    let theirs_sample = nearest(theirs_samples, pct).map(|k| &theirs_samples[k]);
    let (mine, theirs) = (
        app.summaries().get(app.condition()),
        other.summaries().get(j),
    );
    outputs
        .iter()
        .map(|o| {
            let (a, a_text) = value(o, mine_sample, theme);
            let (b, b_text) = value(o, theirs_sample, theme);
            let (pa, pb) = (peak(mine, &o.key), peak(theirs, &o.key));
            let show = |v: Option<f64>| v.map_or("—".to_string(), |v| o.format(v));
            [
                a_text,
                b_text,
                difference(o, a, b),
                show(pa),
                show(pb),
                difference(o, pa, pb),
            ]
        })
        .collect()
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
    let outputs = outputs::headlines(rows);
    // Every cell first: the cursor's three and the peaks'.
    let cells = knee_cells(app, j, &outputs, theme);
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
    let theirs_samples = &other.study().conditions[j].samples;
    let theirs_pct = nearest(theirs_samples, pct)
        .map(|k| theirs_samples[k].pct)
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

/// The compact readout for a short frame: a column per output (ATT, the
/// hamstrings' and the quadriceps' activations, TF and PF contact), a row
/// each for both knees and their difference at the cursor, then the same
/// for the peaks; the line naming the knees last. Columns that do not fit
/// are left out from the right, and returned by name for the panel to say.
pub fn compact_lines(app: &App, width: usize, theme: &Theme) -> (Vec<Line<'static>>, Vec<String>) {
    let Some(other) = app.comparison() else {
        return (Vec::new(), Vec::new());
    };
    let condition = app.condition_label(app.condition());
    let Some(j) = app.compared_condition() else {
        return (lines(app, 1, width, theme), Vec::new());
    };
    let pct = app.scenario().gait.samples[app.cursor()].pct;
    let outputs = outputs::headlines(COMPACT_OUTPUTS);
    let at = format!("at {pct:.1}%");
    let labels_col = [
        format!("1st {at}"),
        format!("2nd {at}"),
        " 2nd-1st".to_string(),
        "1st peak".to_string(),
        "2nd peak".to_string(),
        " 2nd-1st".to_string(),
    ];
    // Each output's column: its head (label and unit) and six cells.
    let columns: Vec<(String, [String; 6])> = outputs
        .iter()
        .zip(knee_cells(app, j, &outputs, theme))
        .map(|(o, cells)| {
            let head = labels::output(o)[2].clone();
            let unit = o.unit.trim();
            let head = if unit.is_empty() {
                head
            } else {
                format!("{head} {unit}")
            };
            (head, cells)
        })
        .collect();
    let widths: Vec<usize> = columns
        .iter()
        .map(|(h, cells)| {
            cells
                .iter()
                .map(|c| labels::width(c))
                .chain([labels::width(h)])
                .max()
                .unwrap_or(1)
                + 1
        })
        .collect();
    let lw = labels_col
        .iter()
        .map(|l| labels::width(l))
        .chain([labels::width(&condition)])
        .max()
        .unwrap_or(0);
    // The columns that fit, from the left.
    let mut used = lw;
    let shown = widths
        .iter()
        .take_while(|w| {
            used += **w;
            used <= width
        })
        .count();
    let hidden: Vec<String> = columns[shown..].iter().map(|(h, _)| h.clone()).collect();
    let mut head = format!("{condition:<lw$}");
    for ((h, _), w) in columns.iter().zip(&widths).take(shown) {
        head.push_str(&format!("{h:>w$}"));
    }
    let mut out = vec![Line::styled(head, theme.heading())];
    for (row, label) in labels_col.iter().enumerate() {
        let style = if row % 3 == 1 {
            theme.compared_series(app.condition())
        } else {
            theme.text()
        };
        let mut spans = vec![Span::styled(format!("{label:<lw$}"), theme.text())];
        for ((_, cells), w) in columns.iter().zip(&widths).take(shown) {
            spans.push(Span::styled(format!("{:>w$}", cells[row]), style));
        }
        out.push(Line::from(spans));
    }
    let names = format!(
        "1st {} · 2nd {} (read-only)",
        app.scenario().name,
        other.name()
    );
    if labels::width(&names) <= width {
        out.push(Line::styled(names, theme.dim()));
    }
    (out, hidden)
}

/// The rows the readout takes with its border, in a frame `height` high.
pub fn height(app: &App, height: u16) -> u16 {
    let lines = if height >= TALL {
        lines(app, headline_count(height), 200, &Theme::PLAIN).len()
    } else {
        compact_lines(app, 200, &Theme::PLAIN).0.len()
    };
    lines as u16 + 2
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
    let tall = frame.area().height >= TALL;
    let (mut lines, columns) = if tall {
        let rows = headline_count(frame.area().height);
        (lines(app, rows, inner.width as usize, theme), Vec::new())
    } else {
        compact_lines(app, inner.width as usize, theme)
    };
    // Where rows are short, the line naming the knees goes first (the title
    // names them); then, in the compact form, the peaks' rows, or, in the
    // peaks panel (Shift-Tab), the cursor's.
    let room = inner.height as usize;
    let mut marks = Vec::new();
    if !columns.is_empty() {
        marks.push(format!("{} hidden: wider terminal", columns.join(", ")));
    }
    let peaks_panel = app.panel() == crate::tui::app::Panel::Peaks;
    if !tall && lines.len() > room {
        if peaks_panel {
            lines.drain(1..4.min(lines.len()));
            marks.push(format!("{} at the cursor: v", theme.more_above()));
        } else {
            // The line naming the knees stays, where it was there.
            let names = (lines.len() == 8).then(|| lines.pop()).flatten();
            lines.truncate(4);
            lines.extend(names);
            marks.push(format!("{} peaks: Shift-Tab", theme.more_below()));
        }
    }
    if lines.len() > room && lines.len() > 3 {
        lines.pop();
    }
    let hidden = lines.len().saturating_sub(room);
    lines.truncate(room);
    if hidden > 0 {
        marks.push(format!("{} {hidden} more", theme.more_below()));
    }
    let mark = (!marks.is_empty()).then(|| marks.join(" · "));
    frame.render_widget(Paragraph::new(lines).block(with_mark(block, mark)), area);
}
