//! A panel's frame, the same for every panel.

use ratatui::style::Modifier;
use ratatui::widgets::{Block, BorderType};

use crate::tui::theme::Theme;

/// A panel's frame: the focused one has a double border and a `▶` in its
/// title, which read without colour.
pub fn pane(title: String, focused: bool, theme: &Theme) -> Block<'static> {
    let block = Block::bordered()
        .border_style(theme.axis())
        .style(theme.base());
    if focused {
        block
            .border_type(BorderType::Double)
            .border_style(theme.text().add_modifier(Modifier::BOLD))
            .title(format!(" ▶ {title} "))
    } else {
        block.title(format!(" {title} "))
    }
}
