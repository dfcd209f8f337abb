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
    // Two lines of keys under the list; the list scrolls to the one picked.
    let room = area.height.saturating_sub(4) as usize;
    let shown = choices.len().min(room.max(1));
    let first = selected.saturating_sub(shown.saturating_sub(1));
    let height = (shown as u16 + 4).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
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
    let mut lines: Vec<Line> = choices
        .iter()
        .enumerate()
        .skip(first)
        .take(shown)
        .map(|(i, c)| {
            let mark = if i == selected { "▶" } else { " " };
            let tag = if Some(i) == edited {
                "(shown)"
            } else if Some(i) == compared {
                "(compared)"
            } else {
                ""
            };
            let text = within(
                &format!("{mark} {:<name_width$} {tag:<10} {}", c.name(), c.summary()),
                inner,
            );
            let style = if i == selected {
                theme.cursor()
            } else {
                theme.text()
            };
            Line::from(Span::styled(text, style))
        })
        .collect();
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
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines)
            .style(theme.base())
            .block(pane(&titles, popup.width, true, theme)),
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
