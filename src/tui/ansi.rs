//! A drawn frame as text with ANSI colour (SGR sequences), for
//! `kneesim render --color`: the same characters as the plain text, each run
//! of equally styled cells written with its style, one line per row. The
//! sequences are crossterm's, from the styles ratatui drew.

use ratatui::backend::IntoCrossterm;
use ratatui::buffer::Buffer;
use ratatui::crossterm::Command;
use ratatui::crossterm::style::{ContentStyle, PrintStyledContent, StyledContent};
use ratatui::style::{Color, Style};

/// The buffer's rows, each run of cells sharing a style written with that
/// style and reset after it. Trailing unstyled blanks are trimmed, as in the
/// plain text.
pub fn buffer_ansi(buffer: &Buffer) -> String {
    // Colour written here is colour asked for (`--color`): crossterm's own
    // NO_COLOR check would drop it.
    ratatui::crossterm::style::force_color_output(true);
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let cells: Vec<(&str, Style)> = (area.left()..area.right())
            .map(|x| {
                let cell = &buffer[(x, y)];
                (cell.symbol(), cell.style())
            })
            .collect();
        let end = cells
            .iter()
            .rposition(|(symbol, style)| !(symbol.trim().is_empty() && is_plain(*style)))
            .map_or(0, |i| i + 1);
        let mut run = String::new();
        let mut run_style = None;
        for (symbol, style) in &cells[..end] {
            if run_style.is_some_and(|s| s != *style) {
                write_run(&mut out, &run, run_style.unwrap_or_default());
                run.clear();
            }
            run_style = Some(*style);
            run.push_str(symbol);
        }
        if let Some(style) = run_style {
            write_run(&mut out, &run, style);
        }
        out.push('\n');
    }
    out
}

/// A style that draws nothing visible on a blank: the terminal's own colours.
fn is_plain(style: Style) -> bool {
    matches!(style.bg, None | Some(Color::Reset)) && style.add_modifier.is_empty()
}

fn write_run(out: &mut String, text: &str, style: Style) {
    let mut content: ContentStyle = style.into_crossterm();
    // The terminal's own colour needs no sequence.
    if content.foreground_color == Some(ratatui::crossterm::style::Color::Reset) {
        content.foreground_color = None;
    }
    if content.background_color == Some(ratatui::crossterm::style::Color::Reset) {
        content.background_color = None;
    }
    if content.underline_color == Some(ratatui::crossterm::style::Color::Reset) {
        content.underline_color = None;
    }
    let styled = StyledContent::new(content, text);
    // Writing into a String cannot fail.
    let _ = PrintStyledContent(styled).write_ansi(out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::layout::Rect;

    fn buffer(lines: &[&str]) -> Buffer {
        Buffer::with_lines(lines.iter().copied())
    }

    #[test]
    fn unstyled_text_is_written_as_it_is() {
        let b = buffer(&["ab  ", "    "]);
        assert_eq!(buffer_ansi(&b), "ab\n\n");
    }

    #[test]
    fn a_styled_run_carries_its_colour_and_a_reset() {
        let mut b = Buffer::empty(Rect::new(0, 0, 4, 1));
        b.set_string(0, 0, "ab", Style::new().fg(Color::Red));
        b.set_string(2, 0, "c", Style::new());
        let text = buffer_ansi(&b);
        // Dark red is SGR 31; the run ends with a reset before the plain "c".
        assert!(text.starts_with("\u{1b}[38;5;1mab\u{1b}[39m"), "{text:?}");
        assert!(text.ends_with("c\n"), "{text:?}");
        let plain: String = strip(&text);
        assert_eq!(plain, "abc\n");
    }

    #[test]
    fn a_coloured_background_keeps_its_trailing_blanks() {
        let mut b = Buffer::empty(Rect::new(0, 0, 3, 1));
        b.set_style(Rect::new(0, 0, 3, 1), Style::new().bg(Color::White));
        assert_eq!(strip(&buffer_ansi(&b)), "   \n");
    }

    /// The text without its escape sequences.
    fn strip(text: &str) -> String {
        let mut out = String::new();
        let mut chars = text.chars();
        while let Some(c) = chars.next() {
            if c == '\u{1b}' {
                for c in chars.by_ref() {
                    if c == 'm' {
                        break;
                    }
                }
            } else {
                out.push(c);
            }
        }
        out
    }
}
