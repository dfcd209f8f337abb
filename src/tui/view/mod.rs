//! The pure view: draws the model into a frame, and nothing else; one file
//! per panel (controls, plot, trade-off, readouts, knee, peaks, status,
//! help), in the theme's styles. The same drawing serves the terminal and
//! `kneesim render`.

mod axes;
mod controls;
mod frame;
mod help;
mod knee;
mod peaks;
pub mod plot;
mod raster;
pub mod readout;
mod status;
mod tradeoff;

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::{Paragraph, Wrap};

pub use help::glossary;
pub use readout::readout_lines;

use super::app::{App, Panel};
use super::theme::Theme;

/// The smallest terminal the interface draws in.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Draws the whole interface.
pub fn draw(frame: &mut Frame, app: &App, theme: Theme) {
    let area = frame.area();
    frame.buffer_mut().set_style(area, theme.base());
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area, &theme);
        return;
    }
    let message_rows = status::message_height(app, area.width);
    let [main, message, status_line] = Layout::vertical([
        Constraint::Fill(1),
        Constraint::Length(message_rows),
        Constraint::Length(1),
    ])
    .areas(area);
    let right = if app.presentation {
        main
    } else {
        let width = if area.width >= 120 { 32 } else { 26 };
        let [controls, right] =
            Layout::horizontal([Constraint::Length(width), Constraint::Fill(1)]).areas(main);
        controls::draw(frame, controls, app, &theme);
        right
    };
    let large = area.width >= 140 && area.height >= 40;
    if large {
        // The plot beside the knee; under them, the readout beside the peaks.
        let [top, lower] =
            Layout::vertical([Constraint::Percentage(58), Constraint::Fill(1)]).areas(right);
        let [plot_area, knee_area] =
            Layout::horizontal([Constraint::Percentage(64), Constraint::Fill(1)]).areas(top);
        plot_or_tradeoff(frame, plot_area, app, &theme);
        knee::draw(frame, knee_area, app, &theme);
        let [left, peaks_area] =
            Layout::horizontal([Constraint::Length(58), Constraint::Fill(1)]).areas(lower);
        match app.panel {
            Panel::Detail => readout::draw_detail(frame, left, app, &theme),
            _ => readout::draw_compare(frame, left, app, &theme),
        }
        peaks::draw(frame, peaks_area, app, &theme);
    } else if app.tradeoff_open && !app.presentation {
        tradeoff::draw(frame, right, app, &theme);
    } else {
        match app.panel {
            // The detail and the knee need the room: they take the whole side.
            Panel::Detail => readout::draw_detail(frame, right, app, &theme),
            Panel::Knee => knee::draw(frame, right, app, &theme),
            Panel::Compare | Panel::Peaks => {
                // The readout takes the rows it needs, the plot the rest.
                let lower_rows = match app.panel {
                    Panel::Peaks => right.height * 45 / 100,
                    _ => readout::compare_height(app).min(right.height / 2),
                };
                let [top, lower] =
                    Layout::vertical([Constraint::Fill(1), Constraint::Length(lower_rows)])
                        .areas(right);
                plot_or_tradeoff(frame, top, app, &theme);
                match app.panel {
                    Panel::Peaks => peaks::draw(frame, lower, app, &theme),
                    _ => readout::draw_compare(frame, lower, app, &theme),
                }
            }
        }
    }
    let message = (message_rows > 0).then_some(message);
    status::draw(frame, status_line, message, app, &theme);
    if app.help {
        help::draw(frame, area, app.help_scroll, &theme);
    }
}

fn plot_or_tradeoff(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    if app.tradeoff_open {
        tradeoff::draw(frame, area, app, theme);
    } else {
        plot::draw(frame, area, app, theme);
    }
}

fn too_small(frame: &mut Frame, area: Rect, theme: &Theme) {
    let text = format!(
        "kneesim needs a terminal of at least {MIN_WIDTH}×{MIN_HEIGHT}; this one is {}×{}. Enlarge it, or use `kneesim render` or `kneesim study`.",
        area.width, area.height
    );
    frame.render_widget(
        Paragraph::new(text)
            .style(theme.base())
            .wrap(Wrap { trim: true }),
        area,
    );
}
