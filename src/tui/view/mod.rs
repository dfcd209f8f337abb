//! The pure view: draws the model into a frame, and nothing else; one file
//! per panel (controls, plot, trade-off, readouts, knee, peaks, status,
//! help), in the theme's styles. The same drawing serves the terminal and
//! `kneesim render`.

mod axes;
mod compare;
mod controls;
mod frame;
mod help;
mod knee;
mod peaks;
mod picker;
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

/// Where each panel goes in a frame of `area` (none where a panel is not
/// shown): drawing and the scroll limits read the same layout.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Areas {
    pub controls: Option<Rect>,
    /// The cycle plot or, when open, the trade-off.
    pub plot: Option<Rect>,
    pub compare: Option<Rect>,
    pub detail: Option<Rect>,
    pub knee: Option<Rect>,
    pub peaks: Option<Rect>,
    pub message: Option<Rect>,
    pub status: Rect,
}

/// The layout of the interface in `area` (at least the smallest size).
pub fn areas(app: &App, area: Rect) -> Areas {
    let message_rows = status::message_height(app, area.width);
    let [main, message, status_line] = Layout::vertical([
        Constraint::Fill(1),
        Constraint::Length(message_rows),
        Constraint::Length(1),
    ])
    .areas(area);
    let mut out = Areas {
        message: (message_rows > 0).then_some(message),
        status: status_line,
        ..Areas::default()
    };
    let right = if app.presentation() {
        main
    } else {
        let width = if area.width >= 120 { 32 } else { 26 };
        let [controls, right] =
            Layout::horizontal([Constraint::Length(width), Constraint::Fill(1)]).areas(main);
        out.controls = Some(controls);
        right
    };
    if is_large(area.width, area.height) {
        // The plot beside the knee; under them, the readout beside the peaks.
        let [top, lower] =
            Layout::vertical([Constraint::Percentage(58), Constraint::Fill(1)]).areas(right);
        let [plot, knee] =
            Layout::horizontal([Constraint::Percentage(64), Constraint::Fill(1)]).areas(top);
        let [left, peaks] =
            Layout::horizontal([Constraint::Length(58), Constraint::Fill(1)]).areas(lower);
        out.plot = Some(plot);
        out.knee = Some(knee);
        out.peaks = Some(peaks);
        match app.panel() {
            Panel::Detail => out.detail = Some(left),
            _ => out.compare = Some(left),
        }
        return out;
    }
    if app.tradeoff_open() {
        // The trade-off needs the height: it takes the whole side.
        out.plot = Some(right);
        return out;
    }
    match app.panel() {
        // The detail and the knee need the room: they take the whole side.
        Panel::Detail => out.detail = Some(right),
        Panel::Knee => out.knee = Some(right),
        Panel::Compare | Panel::Peaks => {
            // The readout takes the rows it needs, the plot the rest.
            let lower_rows = match app.panel() {
                Panel::Peaks => right.height * 45 / 100,
                _ => readout::compare_height(app).min(right.height / 2),
            };
            let [top, lower] =
                Layout::vertical([Constraint::Fill(1), Constraint::Length(lower_rows)])
                    .areas(right);
            out.plot = Some(top);
            match app.panel() {
                Panel::Peaks => out.peaks = Some(lower),
                _ => out.compare = Some(lower),
            }
        }
    }
    out
}

/// Whether a frame shows every panel at once.
pub fn is_large(width: u16, height: u16) -> bool {
    width >= 140 && height >= 40
}

/// How far the help and the peaks can scroll in a frame of `width ×
/// height`: the runtime tells the model before each frame.
pub fn scroll_limits(app: &App, width: u16, height: u16, theme: &Theme) -> (u16, usize) {
    let area = Rect::new(0, 0, width, height);
    let help = help::max_scroll(area, theme);
    let peaks = if width < MIN_WIDTH || height < MIN_HEIGHT {
        0
    } else {
        areas(app, area)
            .peaks
            .map_or(0, |rect| peaks::max_scroll(app, rect))
    };
    (help, peaks)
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
    let a = areas(app, area);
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
    let below = a.message.unwrap_or(a.status);
    compare::draw(frame, a.controls, below, app, &theme);
    picker::draw(frame, area, app, &theme);
    if app.help() {
        help::draw(frame, area, app.help_scroll(), &theme);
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
