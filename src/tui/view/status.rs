//! The status line: what is happening (solving, playing), how the last solve
//! went (and, in the live interface, how long it took), and a message; a message too long for the line gets lines of its
//! own above it (`message_height`).

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

use super::frame::pane;
use crate::solver::Status;
use crate::tui::app::{App, FileKind, PLAY_SPEEDS_MS, Prompt, Purpose};
use crate::tui::theme::Theme;

const HELP: &str = " │ ? help";

/// The status line's text for `room` columns, the message aside: each
/// part's longest form while the whole fits (the counts of unsolved samples
/// shorten to their totals first).
fn state(app: &App, room: usize) -> String {
    let parts = state_parts(app);
    let level = |k: usize| -> String {
        parts
            .iter()
            .map(|forms| forms[k.min(forms.len() - 1)].clone())
            .collect::<Vec<_>>()
            .join(" │ ")
    };
    (0..2)
        .map(level)
        .find(|t| t.chars().count() <= room)
        .unwrap_or_else(|| level(1))
}

/// The status line's parts, each with its forms, longest first.
fn state_parts(app: &App) -> Vec<Vec<String>> {
    let mut parts: Vec<Vec<String>> = Vec::new();
    if app.solving() {
        parts.push(vec!["solving…".to_string()]);
    } else if app.timings() {
        parts.push(vec![format!(
            "solved in {:.1} ms",
            app.solve_time().as_secs_f64() * 1000.0
        )]);
    } else {
        parts.push(vec!["solved".to_string()]);
    }
    if app.playing() {
        // Where the cursor is, for panels that do not show it.
        let pct = app.scenario().gait.samples[app.cursor()].pct;
        parts.push(vec![format!(
            "▶ {pct:.0}% speed {}/{}",
            app.speed() + 1,
            PLAY_SPEEDS_MS.len()
        )]);
    }
    for status in [Status::Infeasible, Status::Unreachable] {
        let counts: Vec<String> = app
            .study()
            .conditions
            .iter()
            .enumerate()
            .filter(|(_, c)| c.count(status) > 0)
            .map(|(i, c)| format!("{} {}", app.condition_label(i), c.count(status)))
            .collect();
        if !counts.is_empty() {
            let total: usize = app.study().conditions.iter().map(|c| c.count(status)).sum();
            parts.push(vec![
                format!("{}: {}", status.name(), counts.join(", ")),
                format!("{} {total}", status.name()),
            ]);
        }
    }
    match warnings(app).len() {
        0 => {}
        1 => parts.push(vec!["1 warning (? to read)".to_string()]),
        n => parts.push(vec![format!("{n} warnings (? to read)")]),
    }
    parts
}

/// The scenario's warnings: those found when it was read and those of its
/// study.
pub fn warnings(app: &App) -> Vec<String> {
    app.scenario()
        .warnings
        .iter()
        .chain(&app.study().warnings)
        .cloned()
        .collect()
}

/// The rows a message needs above the status line (0 when it fits on it);
/// while a line is typed, the prompt's box, with the message in it.
pub fn message_height(app: &App, width: u16) -> u16 {
    if app.prompt().is_some() {
        let inner = width.saturating_sub(2).max(1) as usize;
        let said = app.message().map_or(0, |m| message_lines(m, inner).len());
        return (3 + said as u16).min(6);
    }
    match &app.message() {
        Some(m) if m.chars().count() + HELP.len() > width as usize => {
            let inner = width.saturating_sub(2).max(1) as usize;
            (message_lines(m, inner).len() as u16 + 2).min(6)
        }
        _ => 0,
    }
}

/// A message in lines of at most `width` characters, broken between words;
/// a word longer than a line (a path) is broken where the line ends, so that
/// it still shows whole.
pub(super) fn message_lines(message: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in message.split(' ') {
        let (used, w) = (line.chars().count(), word.chars().count());
        if used > 0 && used + 1 + w <= width {
            line.push(' ');
            line.push_str(word);
            continue;
        }
        if used > 0 {
            lines.push(std::mem::take(&mut line));
        }
        let chars: Vec<char> = word.chars().collect();
        let mut pieces = chars.chunks(width.max(1)).peekable();
        while let Some(piece) = pieces.next() {
            let piece: String = piece.iter().collect();
            if pieces.peek().is_some() {
                lines.push(piece);
            } else {
                line = piece;
            }
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

pub fn draw(frame: &mut Frame, area: Rect, message_area: Option<Rect>, app: &App, theme: &Theme) {
    let width = area.width as usize;
    let mut left = state(app, width.saturating_sub(HELP.chars().count()));
    let mut style = theme.text();
    // In ASCII a change reads `61 -> 60 %`, not `61 > 60 %`.
    let message = app.message().map(|m| {
        if theme.ascii {
            m.replace('→', "->")
        } else {
            m.to_string()
        }
    });
    if let (Some(prompt), Some(rect)) = (app.prompt(), message_area) {
        draw_prompt(frame, rect, app, prompt, message.as_deref(), theme);
        let line = Line::styled(prompt_keys(prompt), theme.text());
        frame.render_widget(Paragraph::new(line).style(theme.base()), area);
        return;
    }
    match (&message, message_area) {
        (Some(m), Some(rect)) => {
            let inner = rect.width.saturating_sub(2).max(1) as usize;
            let lines: Vec<Line> = message_lines(m, inner)
                .into_iter()
                .map(Line::from)
                .collect();
            frame.render_widget(Clear, rect);
            frame.render_widget(
                Paragraph::new(lines).style(theme.warning()).block(pane(
                    &["message (any key closes)", "message"],
                    rect.width,
                    false,
                    theme,
                )),
                rect,
            );
        }
        (Some(m), None) => {
            left = m.clone();
            style = theme.warning();
        }
        _ => {}
    }
    let room = width.saturating_sub(HELP.chars().count());
    if left.chars().count() > room {
        left = left
            .chars()
            .take(room.saturating_sub(1))
            .collect::<String>()
            + "…";
    }
    let line = Line::from(vec![
        Span::styled(left, style),
        Span::styled(HELP, theme.dim()),
    ]);
    frame.render_widget(Paragraph::new(line).style(theme.base()), area);
}

/// What the keys do while a line is typed.
fn prompt_keys(prompt: &Prompt) -> String {
    match prompt.purpose {
        Purpose::Value(_) => "typing a value: Enter sets it │ Esc keeps the old one".into(),
        Purpose::FileName(_) => "typing a name: Enter writes │ Esc writes nothing".into(),
    }
}

/// The line being typed, in a box titled with what it is for; under it,
/// why a line was refused, if it was.
fn draw_prompt(
    frame: &mut Frame,
    rect: Rect,
    app: &App,
    prompt: &Prompt,
    message: Option<&str>,
    theme: &Theme,
) {
    let titles: Vec<String> = match prompt.purpose {
        Purpose::Value(control) => {
            let range = control.range().map_or(String::new(), |r| format!(", {r}"));
            vec![format!("{}{range}", control.label()), control.label()]
        }
        Purpose::FileName(kind) => {
            let what = match kind {
                FileKind::Scenario => "save the scenario as",
                FileKind::Results => "export the results as",
                FileKind::TradeOff => "export the trade-off as",
                FileKind::Figure => "write the figure (SVG and PNG) as",
            };
            let folder = app
                .out_dir()
                .map(|d| format!("{what} (in {})", d.display()));
            folder.into_iter().chain([what.to_string()]).collect()
        }
    };
    let titles: Vec<&str> = titles.iter().map(String::as_str).collect();
    let inner = rect.width.saturating_sub(2).max(1) as usize;
    // The end of a long line shows, where it is typed.
    let text: String = {
        let chars: Vec<char> = prompt.text.chars().collect();
        let keep = inner.saturating_sub(2);
        chars[chars.len().saturating_sub(keep)..].iter().collect()
    };
    let mut lines = vec![Line::from(vec![
        Span::styled(text, theme.text()),
        Span::styled("▏", theme.cursor()),
    ])];
    if let Some(m) = message {
        lines.extend(
            message_lines(m, inner)
                .into_iter()
                .map(|l| Line::styled(l, theme.warning())),
        );
    }
    frame.render_widget(Clear, rect);
    frame.render_widget(
        Paragraph::new(lines).block(pane(&titles, rect.width, true, theme)),
        rect,
    );
}

#[cfg(test)]
mod tests {
    use super::message_lines;

    #[test]
    fn a_message_breaks_between_words_and_a_path_shows_whole() {
        assert_eq!(
            message_lines("nothing changed since", 10),
            ["nothing", "changed", "since"]
        );
        let lines = message_lines("written to /tmp/a/very/long/path.toml now", 12);
        assert_eq!(
            lines.concat().replace(' ', ""),
            "writtento/tmp/a/very/long/path.tomlnow"
        );
        assert!(lines.iter().all(|l| l.chars().count() <= 12), "{lines:?}");
        assert_eq!(message_lines("", 5), [""]);
    }
}
