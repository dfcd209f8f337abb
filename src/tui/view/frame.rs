//! A panel's frame, the same for every panel.

use ratatui::style::Modifier;
use ratatui::symbols::border;
use ratatui::widgets::{Block, BorderType};

use crate::tui::theme::Theme;

/// Plain-character borders, for `--ascii`; the focused pane's are `=` and `#`.
const ASCII: border::Set = border::Set {
    top_left: "+",
    top_right: "+",
    bottom_left: "+",
    bottom_right: "+",
    vertical_left: "|",
    vertical_right: "|",
    horizontal_top: "-",
    horizontal_bottom: "-",
};
const ASCII_FOCUSED: border::Set = border::Set {
    vertical_left: "#",
    vertical_right: "#",
    horizontal_top: "=",
    horizontal_bottom: "=",
    ..ASCII
};

/// A panel's frame: the focused one has a double border and a `▶` in its
/// title, which read without colour.
pub fn pane(title: String, focused: bool, theme: &Theme) -> Block<'static> {
    let block = Block::bordered()
        .border_style(theme.axis())
        .style(theme.base());
    match (focused, theme.ascii) {
        (true, false) => block
            .border_type(BorderType::Double)
            .border_style(theme.text().add_modifier(Modifier::BOLD))
            .title(format!(" ▶ {title} ")),
        (true, true) => block
            .border_set(ASCII_FOCUSED)
            .border_style(theme.text().add_modifier(Modifier::BOLD))
            .title(format!(" > {title} ")),
        (false, false) => block.title(format!(" {title} ")),
        (false, true) => block.border_set(ASCII).title(format!(" {title} ")),
    }
}
