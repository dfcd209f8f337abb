//! The controls: grouped, each with its value; the group of the compensation
//! controls names the condition they edit, and a ligament cut in the
//! selected knee says so.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

use super::frame::pane;
use crate::tui::app::{App, Control, Focus, Group};
use crate::tui::theme::Theme;

pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let focused = app.focus() == Focus::Controls;
    let width = area.width.saturating_sub(2) as usize;
    let mut lines: Vec<Line> = Vec::new();
    let mut group: Option<Group> = None;
    for (i, c) in Control::all().into_iter().enumerate() {
        if group != Some(c.group()) && c.group() != Group::Study {
            let title = match c.group() {
                Group::Compensation => match app.compensated_condition() {
                    Some(k) => format!("compensation: {}", app.scenario().conditions[k].name),
                    None => "compensation (none)".to_string(),
                },
                // The normal curve's controls, where no condition uses it,
                // say so: they change nothing there.
                Group::NormalActivation if !uses_normal_activation(app) => super::labels::fit(
                    &[
                        "normal activation (unused here)",
                        "normal activation (unused)",
                        "normal (unused here)",
                    ],
                    width,
                ),
                g => g.title().to_string(),
            };
            lines.push(Line::styled(truncate(&title, width), theme.heading()));
        }
        group = Some(c.group());
        let selected = i == app.control();
        let pointer = if selected && focused { "▶" } else { " " };
        let mut value = app.control_value(c).replace('°', theme.degrees());
        // An edited value says what it was where the label still fits whole,
        // and carries the theme's edited mark where not.
        if let Some(was) = app.control_was(c) {
            let long = format!("{value} (was {was})");
            value = if c.label().chars().count() + long.chars().count() + 2 <= width {
                long
            } else {
                format!("{value}{}", theme.edited_mark())
            };
        }
        let label_width = width.saturating_sub(value.chars().count() + 2);
        let label = truncate(&c.label(), label_width);
        let text = format!("{pointer}{label:<label_width$} {value}");
        let style = if selected && focused {
            theme.cursor()
        } else if selected {
            theme.text().add_modifier(Modifier::UNDERLINED)
        } else if value.starts_with("cut") {
            theme.dim()
        } else {
            theme.text()
        };
        lines.push(Line::styled(text, style));
    }
    let forms: &[&str] = if focused {
        &["controls"]
    } else {
        &["controls (Tab)", "controls"]
    };
    frame.render_widget(
        Paragraph::new(lines).block(pane(forms, area.width, focused, theme)),
        area,
    );
}

/// Whether a condition takes the normal activation curve (a compensation
/// starts from its deficient condition's activation, so it counts only
/// through that condition).
fn uses_normal_activation(app: &App) -> bool {
    app.scenario()
        .conditions
        .iter()
        .any(|c| c.rule == crate::study::ActivationRule::Normal)
}

fn truncate(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        text.to_string()
    } else {
        let mut t: String = text.chars().take(width.saturating_sub(1)).collect();
        t.push('…');
        t
    }
}
