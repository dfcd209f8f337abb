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

/// For each series, the glyph of the curve drawn over most of it, if one is: a
/// condition's series drawn after it (on top) within a hundredth of the plot's range at
/// half or more of its drawn samples. There the one under cannot be seen,
/// in colour or without, and the legend says so (`◆ acld (under ●)`).
pub fn under(series: &[Series]) -> Vec<Option<char>> {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.values.iter().flatten().copied())
        .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
    let tolerance = ((hi - lo) / 100.0).max(f64::EPSILON);
    (0..series.len())
        .map(|k| under_one(series, k, tolerance))
        .collect()
}

/// [`under`] for `series[k]`, within `tolerance`.
fn under_one(series: &[Series], k: usize, tolerance: f64) -> Option<char> {
    let s = &series[k];
    let drawn = s.values.iter().flatten().count();
    // Conditions only: slack ligaments all lie at zero, which says nothing.
    let condition = |kind: &SeriesKind| matches!(kind, SeriesKind::Condition(_));
    if drawn == 0 || !condition(&s.kind) {
        return None;
    }
    series[k + 1..]
        .iter()
        .filter(|t| condition(&t.kind) && t.values.len() == s.values.len())
        .find(|t| {
            let close = s
                .values
                .iter()
                .zip(&t.values)
                .filter(|(a, b)| matches!((a, b), (Some(a), Some(b)) if (a - b).abs() <= tolerance))
                .count();
            2 * close >= drawn
        })
        .map(|t| t.glyph)
}

fn entries(app: &App, series: &[Series], theme: &Theme, strips: bool) -> Vec<Entry> {
    let mut conditions = Vec::new();
    let mut extras = Vec::new();
    let mut compared = Vec::new();
    // In strips each condition has its own graph: nothing lies under another.
    let hidden: Vec<Option<char>> = if strips {
        vec![None; series.len()]
    } else {
        under(series)
    };
    let mut ordered: Vec<(&Series, Option<char>)> = series.iter().zip(hidden).collect();
    ordered.sort_by_key(|(s, _)| match s.kind {
        SeriesKind::Condition(i) => (0, i),
        SeriesKind::Ligament(l) => (0, l.index()),
        SeriesKind::Compared { condition, .. } => (1, condition),
        SeriesKind::Minimum(_) => (2, 0),
    });
    for (s, under) in ordered {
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
            let marks = if marks.is_empty() {
                String::new()
            } else {
                format!(" ({})", marks.join(", "))
            };
            match under {
                Some(g) if long => format!("{marks} (under {g})"),
                Some(g) => format!("{marks} ={g}"),
                None => marks,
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
                // What the compared knee shows, then the key that changes it.
                forms: if app.compare_all() {
                    vec![
                        "(every shown condition; b: selected only)",
                        "(every condition; b: one)",
                        "(all; b: one)",
                    ]
                } else {
                    vec![
                        "(selected condition only; b: every one)",
                        "(selected only; b: all)",
                        "(one; b: all)",
                    ]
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
/// fit in `max_lines`, else in the longest that take the fewest lines;
/// `strips` where each condition is drawn in a strip of its own.
pub fn legend(
    app: &App,
    series: &[Series],
    theme: &Theme,
    width: u16,
    max_lines: usize,
    strips: bool,
) -> Vec<Line<'static>> {
    let all = entries(app, series, theme, strips);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ligament::Ligament;
    use ratatui::style::Style;

    fn series(kind: SeriesKind, glyph: char, values: &[f64]) -> Series {
        let n = values.len();
        Series {
            kind,
            label: String::new(),
            glyph,
            style: Style::new(),
            pct: (0..n).map(|i| i as f64).collect(),
            values: values.iter().map(|v| Some(*v)).collect(),
            unsolved: vec![None; n],
            targets: vec![None; n],
        }
    }

    /// A condition's curve under a later one at half its samples or more
    /// is named; one that parts from it sooner, or a ligament's, is not.
    #[test]
    fn a_curve_under_another_is_named() {
        let low = series(SeriesKind::Condition(0), '●', &[0.0, 1.0, 2.0, 3.0]);
        let same_half = series(SeriesKind::Condition(1), '◆', &[0.0, 1.0, 9.0, 9.0]);
        let apart = series(SeriesKind::Condition(2), '■', &[5.0, 6.0, 7.0, 2.0]);
        assert_eq!(under(&[low.clone(), same_half.clone()])[0], Some('◆'));
        assert_eq!(under(&[low.clone(), apart.clone()])[0], None);
        assert_eq!(
            under(&[same_half, low.clone()])[1],
            None,
            "drawn last: on top"
        );
        let a = series(SeriesKind::Ligament(Ligament::ALL[0]), 'a', &[0.0; 4]);
        let p = series(SeriesKind::Ligament(Ligament::ALL[1]), 'p', &[0.0; 4]);
        assert_eq!(under(&[a, p])[0], None, "slack ligaments say nothing");
    }
}
