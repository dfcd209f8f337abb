//! The plot's surface: the series' lines with their glyphs, reference lines
//! (zero, 1 × MIF, toe-off), the compensation window's ground and targets,
//! the cursor's column; and the rugs under it that mark the samples not drawn.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Modifier;

use super::series::{Series, SeriesKind};
use crate::solver::Status;
use crate::tui::app::{App, PlotKind, PlotMode};
use crate::tui::theme::Theme;
use crate::tui::view::axes::Scale;
use crate::tui::view::raster::Raster;

/// The column of a % of cycle on a surface.
pub fn column(raster: &Raster, pct: f64) -> u16 {
    raster.cell(pct / 100.0, 0.0).0
}

/// Draws `series` on one surface in `rect`: reference lines under the data,
/// the lines with their glyphs, the marks of unsolved samples, the window's
/// ground and the cursor's column.
pub fn graph_raster(
    buf: &mut Buffer,
    rect: Rect,
    series: &[&Series],
    scale: &Scale,
    app: &App,
    theme: &Theme,
) -> Raster {
    let mut r = Raster::new(rect.width, rect.height, !theme.ascii);
    let at = |pct: f64, v: f64| (pct / 100.0, scale.fraction(v));
    // Every line first, then the glyphs on them, so that a glyph keeps its
    // own series' colour whatever line crosses its cell.
    for s in series {
        let n = s.values.len();
        // The compared knee's line is dashed.
        let mut step = 0;
        for k in 0..n {
            let Some(v) = s.values[k] else { continue };
            let next = (k + 1 < n).then(|| s.values[k + 1]).flatten();
            let prev = (k > 0).then(|| s.values[k - 1]).flatten();
            match next {
                Some(w) if s.kind.is_compared() => r.dashed_line(
                    at(s.pct[k], v),
                    at(s.pct[k + 1], w),
                    s.glyph,
                    s.style,
                    &mut step,
                ),
                Some(w) => r.line(at(s.pct[k], v), at(s.pct[k + 1], w), s.glyph, s.style),
                // A lone solved sample between gaps is a dot of its own.
                None if prev.is_none() => r.mark(at(s.pct[k], v), s.glyph, s.style),
                None => {}
            }
        }
    }
    if !theme.ascii {
        for (order, s) in series.iter().enumerate() {
            // Staggered so that series do not share them; the selected
            // condition (drawn last) twice as often, in bold.
            let selected = matches!(s.kind, SeriesKind::Condition(i) if i == app.condition());
            let (every, style) = if selected {
                (7, s.style.add_modifier(Modifier::BOLD))
            } else {
                (14, s.style)
            };
            for k in (order * 3 + 2..s.values.len()).step_by(every) {
                if let Some(v) = s.values[k] {
                    r.mark(at(s.pct[k], v), s.glyph, style);
                }
            }
        }
    }
    // Targets, then unsolved samples' marks along the bottom, a row per series.
    for s in series {
        for (k, t) in s.targets.iter().enumerate() {
            if let Some(t) = t {
                let (c, row) = r.cell(s.pct[k] / 100.0, scale.fraction(*t));
                r.underlay_cell(c, row, theme.target_glyph(), s.style);
            }
        }
    }
    // A strip marks its (edited knee's) series' unsolved samples on its
    // bottom row.
    let own: Vec<&&Series> = series.iter().filter(|s| !s.kind.is_compared()).collect();
    if let [s] = own.as_slice()
        && app.mode() == PlotMode::Strips
    {
        let bottom = rect.height.saturating_sub(1);
        for (k, u) in s.unsolved.iter().enumerate() {
            if let Some(glyph) = unsolved_glyph(*u, theme) {
                r.mark_cell(column(&r, s.pct[k]), bottom, glyph, s.style);
            }
        }
    }
    // Reference lines where nothing else is drawn: zero, 1 × MIF, toe-off.
    let horizontal = |v: f64, r: &mut Raster| {
        if scale.min < v && v < scale.max {
            let row = r.cell(0.0, scale.fraction(v)).1;
            for c in 0..rect.width {
                r.underlay_cell(c, row, theme.dashed_horizontal(), theme.axis());
            }
        }
    };
    horizontal(0.0, &mut r);
    if matches!(app.plot(), PlotKind::Hamstring | PlotKind::Quadriceps)
        && app.mode() != PlotMode::Difference
    {
        // Named at its right end, where the cells are free.
        if scale.min < 1.0 && 1.0 < scale.max {
            let row = r.cell(0.0, scale.fraction(1.0)).1;
            let label = theme.mif_label();
            let start = rect.width.saturating_sub(label.chars().count() as u16 + 1);
            // Whole or not at all: where data crosses, the tick label says it.
            let cells = start..start + label.chars().count() as u16;
            if cells.clone().all(|c| r.is_empty_cell(c, row)) {
                for (c, ch) in cells.zip(label.chars()) {
                    r.underlay_cell(c, row, ch, theme.axis());
                }
            }
        }
        horizontal(1.0, &mut r);
    }
    if let Some(t) = app.scenario().gait.toe_off_pct {
        let c = column(&r, t);
        for row in 0..rect.height {
            r.underlay_cell(c, row, theme.dashed_vertical(), theme.axis());
        }
    }
    // The compensation window's ground, under everything.
    if let Some((start, end)) = super::series::window(app) {
        let ground = Rect {
            x: rect.x + column(&r, start),
            width: column(&r, end) - column(&r, start) + 1,
            ..rect
        };
        buf.set_style(ground, theme.window());
    }
    r.render(buf, rect);
    let cursor_pct = app.scenario().gait.samples[app.cursor()].pct;
    let cursor = Rect {
        x: rect.x + column(&r, cursor_pct),
        width: 1,
        ..rect
    };
    buf.set_style(cursor, theme.cursor());
    r
}

/// The mark of a sample not drawn.
fn unsolved_glyph(status: Option<Status>, theme: &Theme) -> Option<char> {
    match status {
        Some(Status::Unreachable) => Some(theme.unreachable_glyph()),
        Some(Status::Infeasible) => Some(theme.infeasible_glyph()),
        _ => None,
    }
}

/// A series' rug: its glyph in the gutter, and a mark under every sample it
/// does not draw.
pub fn rug(
    buf: &mut Buffer,
    row: Rect,
    gutter: u16,
    s: &Series,
    raster: &Raster,
    app: &App,
    theme: &Theme,
) {
    let label = format!("{:>w$}", s.glyph, w = gutter as usize - 1);
    buf.set_string(row.x - gutter, row.y, label, s.style);
    unsolved_marks(buf, row, s, raster, theme);
    cursor_column(buf, row, raster, app, theme);
}

/// A mark under every sample of `s` not drawn, in `row`.
fn unsolved_marks(buf: &mut Buffer, row: Rect, s: &Series, raster: &Raster, theme: &Theme) {
    for (k, u) in s.unsolved.iter().enumerate() {
        if let Some(glyph) = unsolved_glyph(*u, theme) {
            let c = column(raster, s.pct[k]);
            buf.set_string(row.x + c, row.y, glyph.to_string(), s.style);
        }
    }
}

/// The cursor's column of `row`, in the cursor's style.
fn cursor_column(buf: &mut Buffer, row: Rect, raster: &Raster, app: &App, theme: &Theme) {
    let cursor_pct = app.scenario().gait.samples[app.cursor()].pct;
    let c = column(raster, cursor_pct);
    buf.set_style(
        Rect {
            x: row.x + c,
            width: 1,
            ..row
        },
        theme.cursor(),
    );
}

/// The rugs of several series in one row, where the plot has no rows to
/// spare: under every sample one of them does not draw, the mark of the
/// first (the legend counts each series' own).
pub fn merged_rug(
    buf: &mut Buffer,
    row: Rect,
    series: &[&Series],
    raster: &Raster,
    app: &App,
    theme: &Theme,
) {
    // Whose marks the row holds: every series' glyph, in its style.
    let first = row.x.saturating_sub(series.len() as u16 + 1);
    for (x, s) in (first..).zip(series) {
        buf.set_string(x, row.y, s.glyph.to_string(), s.style);
    }
    for s in series.iter().rev() {
        unsolved_marks(buf, row, s, raster, theme);
    }
    cursor_column(buf, row, raster, app, theme);
}
