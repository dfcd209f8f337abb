//! The plot's legend: every series' glyph and name, with the samples it does
//! not draw, then the keys that are not conditions (the minimum activation,
//! the target); while comparing, each knee's name before its curves, and
//! whether the compared knee shows the selected condition or every one
//! (`b`). No entry is ever left out: each shortens by the labels' rule
//! (`4 unreachable !` → `4!`, `minimum (healthy)` → `minimum` → `min ham`),
//! the whole legend at once, and takes a second line where it must.

use ratatui::text::{Line, Span};

use super::series::{Series, SeriesKind};
use crate::outputs;
use crate::solver::Status;
use crate::tui::app::{App, PlotKind};
use crate::tui::theme::Theme;
use crate::tui::view::labels;

/// One entry: its forms, longest first, and its style.
struct Entry {
    forms: Vec<String>,
    style: ratatui::style::Style,
    /// Kept on the line of the next entry, a space before it (a knee's name
    /// and its first curve).
    glued: bool,
}

/// A knee's name before its curves: whole until every other entry is
/// short, then `1st:` or `2nd:` (the comparison's readout says which).
fn knee(name: &str, short: &str, theme: &Theme) -> Entry {
    Entry {
        forms: vec![
            format!("{name}:"),
            format!("{name}:"),
            format!("{name}:"),
            format!("{short}:"),
        ],
        style: theme.heading(),
        glued: true,
    }
}

fn entries(app: &App, series: &[Series], theme: &Theme) -> Vec<Entry> {
    let mut conditions = Vec::new();
    let mut extras = Vec::new();
    let mut compared = Vec::new();
    let mut ordered: Vec<&Series> = series.iter().collect();
    ordered.sort_by_key(|s| match s.kind {
        SeriesKind::Condition(i) => (0, i),
        SeriesKind::Ligament(l) => (0, l.index()),
        SeriesKind::Compared { condition, .. } => (1, condition),
        SeriesKind::Minimum(_) => (2, 0),
    });
    for s in ordered {
        let marks = |long: bool| -> String {
            let marks: Vec<String> = [
                (
                    Status::Unreachable,
                    "unreachable",
                    theme.unreachable_glyph(),
                ),
                (Status::Infeasible, "infeasible", theme.infeasible_glyph()),
            ]
            .into_iter()
            .filter(|(status, ..)| s.count(*status) > 0)
            .map(|(status, word, glyph)| {
                if long {
                    format!("{} {word} {glyph}", s.count(status))
                } else {
                    format!("{}{glyph}", s.count(status))
                }
            })
            .collect();
            if marks.is_empty() {
                String::new()
            } else {
                format!(" ({})", marks.join(", "))
            }
        };
        match s.kind {
            SeriesKind::Minimum(_) => {
                let short = outputs::find("min_hamstring_activation")
                    .map_or("minimum".to_string(), |o| o.short.clone());
                extras.push(Entry {
                    forms: vec![
                        format!("{} {}", s.glyph, s.label),
                        format!("{} minimum", s.glyph),
                        format!("{} {short}", s.glyph),
                    ],
                    style: s.style,
                    glued: false,
                });
            }
            kind => {
                let entry = Entry {
                    forms: vec![
                        format!("{} {}{}", s.glyph, s.label, marks(true)),
                        format!("{} {}{}", s.glyph, s.label, marks(false)),
                    ],
                    style: s.style,
                    glued: false,
                };
                if kind.is_compared() {
                    compared.push(entry);
                } else {
                    conditions.push(entry);
                }
            }
        }
    }
    if let Some(other) = app.comparison() {
        conditions.insert(0, knee(&app.scenario().name, "1st", theme));
        conditions.push(knee(other.name(), "2nd", theme));
        if app.plot() == PlotKind::Ligaments {
            compared.push(Entry {
                forms: vec![
                    "not on the ligament plot".to_string(),
                    "not here".to_string(),
                ],
                style: theme.dim(),
                glued: false,
            });
        } else if compared.is_empty() {
            let name = app.condition_label(app.condition());
            compared.push(Entry {
                forms: vec![format!("no {name} shown"), format!("no {name}")],
                style: theme.dim(),
                glued: false,
            });
        }
        conditions.extend(compared);
        if app.plot() != PlotKind::Ligaments {
            conditions.push(Entry {
                // Long while the conditions' marks shorten; short before
                // the knees' names are.
                forms: if app.compare_all() {
                    vec!["(b: selected only)", "(b: selected only)", "(b: one)"]
                } else {
                    vec!["(b: every condition)", "(b: every condition)", "(b: all)"]
                }
                .into_iter()
                .map(String::from)
                .collect(),
                style: theme.dim(),
                glued: false,
            });
        }
    }
    if series.iter().any(|s| s.targets.iter().any(Option::is_some)) {
        extras.push(Entry {
            forms: vec![format!("{} target", theme.target_glyph())],
            style: theme.dim(),
            glued: false,
        });
    }
    conditions.extend(extras);
    conditions
}

/// Entries on lines of `width`, two spaces apart (one after a glued
/// entry, which shares its line with the next).
fn wrap(entries: &[(String, ratatui::style::Style, bool)], width: usize) -> Vec<Line<'static>> {
    let mut lines: Vec<Vec<Span<'static>>> = vec![Vec::new()];
    let mut used = 0;
    let mut after_glued = false;
    for (k, (text, style, glued)) in entries.iter().enumerate() {
        let mut w = labels::width(text);
        let gap = if after_glued { 1 } else { 2 };
        if *glued && let Some(next) = entries.get(k + 1) {
            w += 1 + labels::width(&next.0);
        }
        if used > 0 && !after_glued && used + gap + w > width {
            lines.push(Vec::new());
            used = 0;
        }
        let line = lines.last_mut().expect("one line at least");
        if used > 0 {
            line.push(Span::raw(" ".repeat(gap)));
            used += gap;
        }
        line.push(Span::styled(text.clone(), *style));
        used += labels::width(text);
        after_glued = *glued;
    }
    lines.into_iter().map(Line::from).collect()
}

/// The legend as lines of `width`: every entry, in the longest forms that
/// fit in `max_lines`, else in the longest that take the fewest lines.
pub fn legend(
    app: &App,
    series: &[Series],
    theme: &Theme,
    width: u16,
    max_lines: usize,
) -> Vec<Line<'static>> {
    let all = entries(app, series, theme);
    let levels = all.iter().map(|e| e.forms.len()).max().unwrap_or(1);
    let at = |level: usize| -> Vec<(String, ratatui::style::Style, bool)> {
        all.iter()
            .map(|e| {
                (
                    e.forms[level.min(e.forms.len() - 1)].clone(),
                    e.style,
                    e.glued,
                )
            })
            .collect()
    };
    let all_levels: Vec<Vec<Line<'static>>> =
        (0..levels).map(|l| wrap(&at(l), width as usize)).collect();
    let fewest = all_levels.iter().map(Vec::len).min().unwrap_or(1);
    let lines = max_lines.max(fewest);
    all_levels
        .into_iter()
        .find(|l| l.len() <= lines)
        .unwrap_or_default()
}
