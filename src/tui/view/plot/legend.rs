//! The plot's legend: every series' glyph and name, with the samples it does
//! not draw, then the keys that are not conditions (the minimum activation,
//! the target). No entry is ever left out: each shortens by the labels' rule
//! (`4 unreachable !` → `4!`, `minimum (healthy)` → `minimum` → `min ham`),
//! the whole legend at once, and takes a second line where it must.

use ratatui::text::{Line, Span};

use super::series::{Series, SeriesKind};
use crate::outputs;
use crate::solver::Status;
use crate::tui::theme::Theme;
use crate::tui::view::labels;

/// One entry: its forms, longest first, and its style.
struct Entry {
    forms: Vec<String>,
    style: ratatui::style::Style,
}

fn entries(series: &[Series], theme: &Theme) -> Vec<Entry> {
    let mut conditions = Vec::new();
    let mut extras = Vec::new();
    let mut ordered: Vec<&Series> = series.iter().collect();
    ordered.sort_by_key(|s| match s.kind {
        SeriesKind::Condition(i) => (0, i),
        SeriesKind::Ligament(l) => (0, l.index()),
        SeriesKind::Minimum(_) => (1, 0),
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
                });
            }
            _ => conditions.push(Entry {
                forms: vec![
                    format!("{} {}{}", s.glyph, s.label, marks(true)),
                    format!("{} {}{}", s.glyph, s.label, marks(false)),
                ],
                style: s.style,
            }),
        }
    }
    if series.iter().any(|s| s.targets.iter().any(Option::is_some)) {
        extras.push(Entry {
            forms: vec![format!("{} target", theme.target_glyph())],
            style: theme.dim(),
        });
    }
    conditions.extend(extras);
    conditions
}

/// Entries on lines of `width`, two spaces apart.
fn wrap(entries: &[(String, ratatui::style::Style)], width: usize) -> Vec<Line<'static>> {
    let mut lines: Vec<Vec<Span<'static>>> = vec![Vec::new()];
    let mut used = 0;
    for (text, style) in entries {
        let w = labels::width(text);
        if used > 0 && used + 2 + w > width {
            lines.push(Vec::new());
            used = 0;
        }
        let line = lines.last_mut().expect("one line at least");
        if used > 0 {
            line.push(Span::raw("  "));
            used += 2;
        }
        line.push(Span::styled(text.clone(), *style));
        used += w;
    }
    lines.into_iter().map(Line::from).collect()
}

/// The legend as lines of `width`: every entry, in the longest forms that
/// fit in `max_lines`, else in the longest that take the fewest lines.
pub fn legend(
    series: &[Series],
    theme: &Theme,
    width: u16,
    max_lines: usize,
) -> Vec<Line<'static>> {
    let all = entries(series, theme);
    let levels = all.iter().map(|e| e.forms.len()).max().unwrap_or(1);
    let at = |level: usize| -> Vec<(String, ratatui::style::Style)> {
        all.iter()
            .map(|e| (e.forms[level.min(e.forms.len() - 1)].clone(), e.style))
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
