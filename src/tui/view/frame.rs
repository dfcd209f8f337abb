//! A panel's frame, the same for every panel, with a title that shortens by
//! the labels' rule and, where rows are hidden, a mark on its bottom border.

use ratatui::style::Modifier;
use ratatui::symbols::border;
use ratatui::text::Line;
use ratatui::widgets::{Block, BorderType};

use super::labels;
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

/// The columns a pane `width` wide leaves its title: the corners, a space
/// each side and, focused, the `▶ `.
pub fn title_room(width: u16, focused: bool) -> usize {
    (width as usize).saturating_sub(if focused { 6 } else { 4 })
}

/// A panel's frame, titled by the first of `forms` (longest first) that fits
/// its `width` whole (see `labels`): the focused one has a double border and
/// a `▶` in its title, which read without colour.
pub fn pane<S: AsRef<str>>(
    forms: &[S],
    width: u16,
    focused: bool,
    theme: &Theme,
) -> Block<'static> {
    let title = labels::fit(forms, title_room(width, focused));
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

/// A mark on a pane's bottom border, right-aligned: what it does not show
/// (`↓ 3 more`).
pub fn with_mark(block: Block<'static>, mark: Option<String>) -> Block<'static> {
    match mark {
        Some(m) => block.title_bottom(Line::from(format!(" {m} ")).right_aligned()),
        None => block,
    }
}
