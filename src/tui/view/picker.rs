//! The scenario picker, over the frame: the built-in scenarios and the files
//! named on the command line, the picked one marked `▶` (and reversed), the
//! edited and the compared one named so.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

use super::frame::pane;
use crate::tui::app::{App, Knee};
use crate::tui::theme::Theme;

/// Draws the picker, when it is open.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(selected) = app.picker() else {
        return;
    };
    let choices = app.choices();
    let width = 76.min(area.width);
    let inner = width.saturating_sub(2) as usize;
    let name_width = choices
        .iter()
        .map(|c| c.name().chars().count())
        .max()
        .unwrap_or(0)
        .min(inner / 2);
    let (edited, compared) = (
        app.choice_shown(Knee::Edited),
        app.choice_shown(Knee::Compared),
    );
    // Each choice's line: its name and tag, then its description wrapped
    // whole under the description's column (every one where the frame has
    // the rows, else the picked one, the others cut after a word).
    let indent = 2 + name_width + 1 + 10 + 1;
    let text_room = inner.saturating_sub(indent + 1).max(10);
    let rows_of = |i: usize, whole: bool| -> Vec<String> {
        let c = &choices[i];
        let mark = if i == selected { "▶" } else { " " };
        let tag = if Some(i) == edited {
            "(shown)"
        } else if Some(i) == compared {
            "(compared)"
        } else {
            ""
        };
        let head = format!("{mark} {:<name_width$} {tag:<10} ", c.name());
        if !whole {
            return vec![within(&format!("{head}{}", c.summary()), inner)];
        }
        let wrapped = super::status::message_lines(c.summary(), text_room);
        wrapped
            .iter()
            .enumerate()
            .map(|(k, l)| {
                if k == 0 {
                    within(&format!("{head}{l}"), inner)
                } else {
                    within(&format!("{:indent$}{l}", ""), inner)
                }
            })
            .collect()
    };
    // Two lines of keys under the list; the list scrolls to the one picked.
    let room = area.height.saturating_sub(4) as usize;
    let all_whole: usize = (0..choices.len()).map(|i| rows_of(i, true).len()).sum();
    let whole_all = all_whole <= room;
    let rows: Vec<Vec<String>> = (0..choices.len())
        .map(|i| rows_of(i, whole_all || i == selected))
        .collect();
    // The first choice shown: as early as lets the picked one show whole.
    let mut first = 0;
    while first < selected && rows[first..=selected].iter().map(Vec::len).sum::<usize>() > room {
        first += 1;
    }
    let mut lines: Vec<Line> = Vec::new();
    let mut last = first;
    for (i, choice_rows) in rows.iter().enumerate().skip(first) {
        if lines.len() + choice_rows.len() > room.max(1) {
            break;
        }
        last = i;
        let style = if i == selected {
            theme.cursor()
        } else {
            theme.text()
        };
        lines.extend(
            choice_rows
                .iter()
                .map(|r| Line::from(Span::styled(r.clone(), style))),
        );
    }
    let height = (lines.len() as u16 + 4).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    lines.push(Line::from(""));
    lines.push(Line::from(Span::styled(
        "↑↓ choose · Enter opens it here · C compares it with this one",
        theme.dim(),
    )));
    let titles = [
        "open a scenario (Esc or q closes)",
        "open a scenario",
        "open",
    ];
    // The choices above and below the ones shown, counted.
    let (above, below) = (first, choices.len() - 1 - last);
    let mark = match (above, below) {
        (0, 0) => None,
        (0, b) => Some(format!("{} {b} more", theme.more_below())),
        (a, 0) => Some(format!("{} {a} more", theme.more_above())),
        (a, b) => Some(format!(
            "{} {a} · {} {b} more",
            theme.more_above(),
            theme.more_below()
        )),
    };
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines)
            .style(theme.base())
            .block(super::frame::with_mark(
                pane(&titles, popup.width, true, theme),
                mark,
            )),
        popup,
    );
}

/// `text` in at most `width` characters, cut after a whole word with `…`
/// where it is longer: a description never ends mid-word.
fn within(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        return text.to_string();
    }
    let head: String = text.chars().take(width.saturating_sub(1)).collect();
    let cut = head.trim_end().rfind(' ').unwrap_or(head.len());
    format!("{}…", head[..cut].trim_end())
}

#[cfg(test)]
mod tests {
    use super::within;

    #[test]
    fn a_long_description_ends_after_a_whole_word() {
        assert_eq!(within("short", 10), "short");
        assert_eq!(
            within("the uncalibrated substitute knee", 20),
            "the uncalibrated…"
        );
        assert!(
            within("the uncalibrated substitute knee", 20)
                .chars()
                .count()
                <= 20
        );
    }
}
