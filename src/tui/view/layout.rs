//! Where each panel goes in a frame, and the sizes that decide it: the
//! controls' widths, the widths and heights from which more is shown, and
//! what each panel keeps at the smallest size (the plot its graph's rows).
//! Drawing and the scroll limits read the same layout.

use ratatui::layout::{Constraint, Layout, Rect};

use super::compare;
use super::plot;
use super::readout;
use super::status;
use crate::tui::app::{App, Panel};
use crate::tui::theme::Theme;

/// The smallest terminal the interface draws in.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// From this width the controls are wider.
pub const WIDE: u16 = 120;
pub const CONTROLS_WIDTH: u16 = 26;
pub const CONTROLS_WIDTH_WIDE: u16 = 32;

/// From this size every panel is shown at once.
pub const LARGE_WIDTH: u16 = 140;
pub const LARGE_HEIGHT: u16 = 40;

/// In a large frame: the share of the rows the plot and the knee take, the
/// share of their width the plot takes, and the readout's width beside the
/// peaks.
pub const LARGE_TOP_PERCENT: u16 = 58;
pub const LARGE_PLOT_PERCENT: u16 = 64;
pub const LARGE_READOUT_WIDTH: u16 = 54;

/// The fewest rows a readout under the plot keeps: its border, its header
/// and one row.
pub const MIN_LOWER_ROWS: u16 = 5;

/// The peaks' share of the rows under a plot, where the plot keeps its own.
pub const PEAKS_PERCENT: u16 = 45;

/// The help's width.
pub const HELP_WIDTH: u16 = 72;

/// Where each panel goes in a frame of `area` (none where a panel is not
/// shown).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Areas {
    pub controls: Option<Rect>,
    /// The cycle plot or, when open, the trade-off.
    pub plot: Option<Rect>,
    pub compare: Option<Rect>,
    /// While comparing two knees: both knees' values and peaks.
    pub knees: Option<Rect>,
    pub detail: Option<Rect>,
    pub knee: Option<Rect>,
    pub peaks: Option<Rect>,
    pub message: Option<Rect>,
    pub status: Rect,
}

/// Whether a frame shows every panel at once.
pub fn is_large(width: u16, height: u16) -> bool {
    width >= LARGE_WIDTH && height >= LARGE_HEIGHT
}

/// The layout of the interface in `area` (at least the smallest size).
pub fn areas(app: &App, area: Rect, theme: &Theme) -> Areas {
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
    if app.presentation() {
        // The plot (or the trade-off) has the screen: the values at the
        // cursor go in its bottom border.
        out.plot = Some(main);
        return out;
    }
    let right = {
        let width = if area.width >= WIDE {
            CONTROLS_WIDTH_WIDE
        } else {
            CONTROLS_WIDTH
        };
        let [controls, right] =
            Layout::horizontal([Constraint::Length(width), Constraint::Fill(1)]).areas(main);
        out.controls = Some(controls);
        right
    };
    if is_large(area.width, area.height) {
        // The plot beside the knee; under them, the readout beside the peaks.
        let [top, lower] = Layout::vertical([
            Constraint::Percentage(LARGE_TOP_PERCENT),
            Constraint::Fill(1),
        ])
        .areas(right);
        let [plot, knee] = Layout::horizontal([
            Constraint::Percentage(LARGE_PLOT_PERCENT),
            Constraint::Fill(1),
        ])
        .areas(top);
        let [left, peaks] =
            Layout::horizontal([Constraint::Length(LARGE_READOUT_WIDTH), Constraint::Fill(1)])
                .areas(lower);
        out.plot = Some(plot);
        out.knee = Some(knee);
        if app.comparison().is_some() {
            // The two knees above the peaks, which scroll.
            let rows = compare::height(app, area.height).min(peaks.height.saturating_sub(5));
            let [knees, peaks] =
                Layout::vertical([Constraint::Length(rows), Constraint::Fill(1)]).areas(peaks);
            out.knees = Some(knees);
            out.peaks = Some(peaks);
        } else {
            out.peaks = Some(peaks);
        }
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
            // The plot keeps its graph's rows; the readout takes the rows it
            // needs of the rest (and scrolls where they are fewer).
            let spare = right
                .height
                .saturating_sub(plot::min_height(app, right.width, theme))
                .max(MIN_LOWER_ROWS);
            let comparing = app.comparison().is_some();
            let lower_rows = match app.panel() {
                Panel::Peaks => right.height * PEAKS_PERCENT / 100,
                _ if comparing => compare::height(app, area.height),
                _ => readout::compare_height(app),
            }
            .min(spare)
            .min(right.height);
            let [top, lower] =
                Layout::vertical([Constraint::Fill(1), Constraint::Length(lower_rows)])
                    .areas(right);
            out.plot = Some(top);
            match app.panel() {
                // While comparing knees, the lower panel compares them; the
                // peaks panel is that readout with room for the peaks (both
                // knees' of the selected condition).
                _ if comparing => out.knees = Some(lower),
                Panel::Peaks => out.peaks = Some(lower),
                _ => out.compare = Some(lower),
            }
        }
    }
    out
}
