//! The pure view: draws the model into a frame, and nothing else; one file
//! per panel (controls, plot, trade-off, readouts, knee, peaks, status,
//! help), in the theme's styles, placed by `layout`, every title and header
//! shortened by one rule (`labels`). The same drawing serves the terminal
//! and `kneesim render`.

mod axes;
mod compare;
mod controls;
mod frame;
mod help;
mod knee;
mod labels;
mod layout;
mod peaks;
mod picker;
pub mod plot;
mod raster;
pub mod readout;
mod status;
mod tradeoff;

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::widgets::{Paragraph, Wrap};

pub use help::{END as HELP_END, glossary};
pub use readout::readout_lines;

use super::app::App;
use super::theme::Theme;

pub use layout::{Areas, MIN_HEIGHT, MIN_WIDTH, areas, is_large};

/// The rows the cycle plot's graph gets in a `width × height` frame, if
/// the frame shows the cycle plot.
pub fn plot_graph_rows(app: &App, width: u16, height: u16, theme: &Theme) -> Option<u16> {
    if width < MIN_WIDTH || height < MIN_HEIGHT || app.tradeoff_open() || app.help() {
        return None;
    }
    let area = Rect::new(0, 0, width, height);
    areas(app, area, theme)
        .plot
        .map(|rect| plot::graph_rows(app, rect, theme))
}

/// How far the help and the peaks can scroll in a frame of `width ×
/// height`: the runtime tells the model before each frame.
pub fn scroll_limits(app: &App, width: u16, height: u16, theme: &Theme) -> (u16, usize) {
    let area = Rect::new(0, 0, width, height);
    if width < MIN_WIDTH || height < MIN_HEIGHT {
        return (help::max_scroll(app, area, theme), 0);
    }
    let a = areas(app, area, theme);
    let help = help::max_scroll(app, overlay_area(&a, area), theme);
    let peaks = a.peaks.map_or(0, |rect| peaks::max_scroll(app, rect));
    (help, peaks)
}

/// Where the picker and the help lie: over the panels, never over a message
/// or the status line, so that what a key in them answered stays in view.
fn overlay_area(a: &Areas, area: Rect) -> Rect {
    let top = a.message.map_or(a.status.y, |m| m.y);
    Rect {
        height: top.saturating_sub(area.y),
        ..area
    }
}

/// Draws the whole interface.
pub fn draw(frame: &mut Frame, app: &App, theme: Theme) {
    draw_views(frame, app, theme);
    if theme.ascii {
        // Whatever text a panel was given, an ASCII frame holds only ASCII.
        let buffer = frame.buffer_mut();
        let area = buffer.area;
        for y in area.top()..area.bottom() {
            for x in area.left()..area.right() {
                let cell = &mut buffer[(x, y)];
                if !cell.symbol().is_ascii() {
                    let plain: String = cell.symbol().chars().map(Theme::ascii_for).collect();
                    cell.set_symbol(&plain);
                }
            }
        }
    }
}

fn draw_views(frame: &mut Frame, app: &App, theme: Theme) {
    let area = frame.area();
    frame.buffer_mut().set_style(area, theme.base());
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area, &theme);
        return;
    }
    let a = areas(app, area, &theme);
    if let Some(r) = a.controls {
        controls::draw(frame, r, app, &theme);
    }
    if let Some(r) = a.plot {
        if app.tradeoff_open() {
            tradeoff::draw(frame, r, app, &theme);
        } else {
            plot::draw(frame, r, app, &theme);
        }
    }
    if let Some(r) = a.compare {
        readout::draw_compare(frame, r, app, &theme);
    }
    if let Some(r) = a.knees {
        compare::draw(frame, r, app, &theme);
    }
    if let Some(r) = a.detail {
        readout::draw_detail(frame, r, app, &theme);
    }
    if let Some(r) = a.knee {
        knee::draw(frame, r, app, &theme);
    }
    if let Some(r) = a.peaks {
        peaks::draw(frame, r, app, &theme);
    }
    status::draw(frame, a.status, a.message, app, &theme);
    let above = overlay_area(&a, area);
    picker::draw(frame, above, app, &theme);
    if app.help() {
        help::draw(frame, above, app, &theme);
    }
}

fn too_small(frame: &mut Frame, area: Rect, theme: &Theme) {
    let text = format!(
        // The same words serve the live interface and `kneesim render`.
        "kneesim needs at least {MIN_WIDTH}×{MIN_HEIGHT}; this is {}×{}. Enlarge the terminal (for `kneesim render`, a --size of {MIN_WIDTH}x{MIN_HEIGHT} or more), or see the results with `kneesim study`.",
        area.width, area.height
    );
    frame.render_widget(
        Paragraph::new(text)
            .style(theme.base())
            .wrap(Wrap { trim: true }),
        area,
    );
}
