//! The help: every key (from the key map, so it never lies), then what the
//! short labels and the marks mean.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Clear, Paragraph};

use super::frame::pane;
use crate::tui::keymap::help_lines;
use crate::tui::theme::Theme;

/// What the readouts' short labels and the plot's marks mean.
pub fn glossary(theme: &Theme) -> Vec<String> {
    vec![
        "ATT  anterior tibial translation (mm): the tibia's slide forward".to_string(),
        "ham, quad  hamstring, quadriceps activation (fraction of the".to_string(),
        "     muscle's maximal isometric force, MIF; above 1 is more than it)".to_string(),
        "TF, PF  tibiofemoral, patellofemoral contact force (N)".to_string(),
        "ACL  the ACL's tension, both bundles (N); AP: a ligament's force along".to_string(),
        "     the tibia's anterior-posterior axis (negative pulls it back)".to_string(),
        "*    an activation above 1: more than the muscle's maximal force".to_string(),
        "vs   the change against the healthy knee".to_string(),
        format!(
            "{} infeasible (no equilibrium)   {} unreachable (no activation",
            theme.infeasible_glyph(),
            theme.unreachable_glyph()
        ),
        "     up to the cap reaches the target)".to_string(),
        format!(
            "{} compensation target   ═ compensation window   {} toe-off",
            theme.target_glyph(),
            theme.dashed_vertical()
        ),
        "↑ (under the axis) the cursor; ligaments on the ligament plot: a p A P M L C".to_string(),
    ]
}

/// The help's lines.
pub fn lines(theme: &Theme) -> Vec<String> {
    let mut out: Vec<String> = help_lines()
        .into_iter()
        .map(|(keys, what)| format!("{keys:<16} {what}"))
        .collect();
    out.push(String::new());
    out.extend(glossary(theme));
    out
}

/// The help's height in `area`, and how far it can scroll there.
fn fit(area: Rect, theme: &Theme) -> (u16, u16) {
    let n = lines(theme).len() as u16;
    let height = (n + 2).min(area.height);
    (height, n.saturating_sub(height.saturating_sub(2)))
}

pub fn max_scroll(area: Rect, theme: &Theme) -> u16 {
    fit(area, theme).1
}

pub fn draw(frame: &mut Frame, area: Rect, scroll: u16, theme: &Theme) {
    let lines = lines(theme);
    let (height, last) = fit(area, theme);
    let width = 72.min(area.width);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    let scroll = scroll.min(last);
    let more = match (scroll < last, scroll > 0) {
        (true, _) => " · ↓ more below",
        (false, true) => " · ↑ back to the top",
        _ => "",
    };
    let title = format!("keys (? or Esc closes){more}");
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines.into_iter().map(Line::from).collect::<Vec<_>>())
            .style(theme.base())
            .scroll((scroll, 0))
            .block(pane(title, true, theme)),
        popup,
    );
}
