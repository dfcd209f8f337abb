//! The cycle plot: one output over the gait cycle for every shown condition,
//! told apart by colour and by glyph, with a gap and a mark at every sample
//! that did not solve, round ticks, a zero line, stance and swing, the
//! compensation window and targets, and the cursor. Overlaid, in strips on
//! shared axes, or as each condition's difference from the healthy knee.
//! The series (`series`), the legend (`legend`) and the surface (`graph`)
//! are modules of their own; the axes' labels are `view::axes`'.
//!
//! The graph keeps at least [`MIN_GRAPH_ROWS`] rows: where the rows are
//! short, the legend shortens and the rugs share one row before it loses any.

mod graph;
mod legend;
mod series;

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

pub use series::{Series, SeriesKind, series, strips};

use super::axes::{self, Scale};
use super::frame::{pane, with_mark};
use super::labels;
use super::raster::Raster;
use crate::tui::app::{App, Focus, PlotKind, PlotMode};
use crate::tui::theme::Theme;

/// The fewest rows the graph itself (the surface, without legend and axis)
/// is given at any size the interface draws.
pub const MIN_GRAPH_ROWS: u16 = 8;

/// The rows the graph keeps in the presentation layout (`f`), for a room:
/// at the smallest size too, the rugs share a row and the legend keeps to
/// one line before the graph has fewer.
pub const PRESENTATION_GRAPH_ROWS: u16 = 16;

/// The plot's title forms, longest first (see `labels`): the output's
/// label, then its short label, with what the mode does in words, then in
/// a word.
fn titles(app: &App, strips: bool) -> Vec<String> {
    let what: Vec<String> = match app.plot().output() {
        Some(o) => vec![app.plot().title(), o.short_with_unit()],
        None => vec![app.plot().title(), "ligament AP (N)".to_string()],
    };
    let phrase = |short: bool| match (app.mode(), app.plot()) {
        (_, PlotKind::Ligaments) => format!(" — {}", app.condition_label(app.condition())),
        (PlotMode::Difference, _) => {
            let base = app
                .baseline()
                .map_or("healthy".to_string(), |b| app.condition_label(b));
            if short {
                format!(" minus {base}")
            } else {
                format!(": difference from {base}")
            }
        }
        (PlotMode::Strips, _) if !strips => String::new(),
        (PlotMode::Strips, _) if short => ", strips".to_string(),
        (PlotMode::Strips, _) => ", one strip per condition".to_string(),
        (PlotMode::Overlay, _) => String::new(),
    };
    let mut out = Vec::new();
    for short in [false, true] {
        for w in &what {
            let title = format!("{w}{}", phrase(short));
            if !out.contains(&title) {
                out.push(title);
            }
        }
    }
    out
}

/// Where the plot's parts go inside its border.
struct Parts {
    legend: Vec<Line<'static>>,
    /// Whether the conditions have a strip each: in strips mode, where
    /// each strip has the rows for its scale.
    strips: bool,
    /// The surface with its gutter.
    graph: Rect,
    /// Each series' rug a row of its own, or all in one.
    rugs: Rugs,
    phase_row: bool,
}

enum Rugs {
    None,
    Own(Vec<usize>),
    Merged(Vec<usize>),
}

impl Rugs {
    fn rows(&self) -> u16 {
        match self {
            Rugs::None => 0,
            Rugs::Own(s) => s.len() as u16,
            Rugs::Merged(_) => 1,
        }
    }
}

/// The layout inside `inner`: the legend in its longest forms, a rug per
/// series and the phases' row where the graph keeps its rows; else the
/// rugs merged into one, then the phases' row left out.
fn parts(app: &App, series: &[Series], theme: &Theme, inner: Rect) -> Parts {
    // Strips only where each has rows for its scale (its top, a middle and
    // its bottom labelled): else the curves share one graph, and the title
    // says why.
    let strips = in_strips(app, series)
        && inner.height.saturating_sub(4) / series::strips(series).len() as u16 >= STRIP_ROWS;
    let mut with_rugs: Vec<usize> = if strips {
        Vec::new()
    } else {
        with_rugs(series)
    };
    with_rugs.sort_by_key(|&k| match series[k].kind {
        SeriesKind::Condition(i) => i,
        _ => usize::MAX,
    });
    // A second legend line only where the graph keeps room enough.
    let want = if app.presentation() {
        PRESENTATION_GRAPH_ROWS
    } else {
        MIN_GRAPH_ROWS
    };
    let max_lines = if inner.height >= want + 8 { 2 } else { 1 };
    let legend = legend::legend(app, series, theme, inner.width, max_lines, strips);
    let room = |rugs: &Rugs, phase: bool| {
        inner
            .height
            .saturating_sub(legend.len() as u16 + rugs.rows() + 1 + u16::from(phase))
    };
    let mut choices = Vec::new();
    if with_rugs.is_empty() {
        choices.push(Rugs::None);
    } else {
        choices.push(Rugs::Own(with_rugs.clone()));
        choices.push(Rugs::Merged(with_rugs));
    }
    // The first layout that keeps the rows wanted, else the first that
    // keeps the fewest any plot has.
    let mut chosen = None;
    'wanted: for rows in [want, MIN_GRAPH_ROWS] {
        for phase in [true, false] {
            for (k, rugs) in choices.iter().enumerate() {
                if room(rugs, phase) >= rows {
                    chosen = Some((k, phase));
                    break 'wanted;
                }
            }
        }
    }
    let (k, phase_row) = chosen.unwrap_or((choices.len() - 1, false));
    let rugs = choices.swap_remove(k);
    let graph = Rect {
        y: inner.y + legend.len() as u16,
        height: room(&rugs, phase_row),
        ..inner
    };
    Parts {
        legend,
        strips,
        graph,
        rugs,
        phase_row,
    }
}

/// The fewest rows a strip is drawn in: its scale's top and bottom and a
/// row between.
pub const STRIP_ROWS: u16 = 3;

/// Whether the plot draws in strips: in strips mode, with more than one.
fn in_strips(app: &App, series: &[Series]) -> bool {
    app.mode() == PlotMode::Strips && strips(series).len() > 1
}

/// The series with a rug: the edited knee's, where a sample is not drawn
/// (the compared knee's are counted in the legend, their gaps unmarked).
fn with_rugs(series: &[Series]) -> Vec<usize> {
    (0..series.len())
        .filter(|&k| !series[k].kind.is_compared())
        .filter(|&k| series[k].unsolved.iter().any(Option::is_some))
        .collect()
}

/// The rows the plot in `area` gives its graph (the surface, over every
/// strip).
pub fn graph_rows(app: &App, area: Rect, theme: &Theme) -> u16 {
    let inner = pane(&[""], area.width, false, theme).inner(area);
    parts(app, &series(app, theme), theme, inner).graph.height
}

/// The most rugs a plot keeps a row each for at the smallest size: more
/// share one row.
pub const OWN_RUGS: usize = 2;

/// The fewest rows a plot `width` wide needs to keep [`MIN_GRAPH_ROWS`]
/// rows of graph (and up to [`OWN_RUGS`] rugs a row each, one row while
/// comparing), its border included.
pub fn min_height(app: &App, width: u16, theme: &Theme) -> u16 {
    let series = series(app, theme);
    let rugs = if in_strips(app, &series) {
        0
    } else {
        match with_rugs(&series).len() {
            // While comparing, the knees' readout needs the rows: the rugs
            // share one.
            n if app.comparison().is_some() => n.min(1),
            n if n <= OWN_RUGS => n,
            _ => 1,
        }
    };
    // The overlay's legend (with its "under" marks) is the longer: strips
    // fall back to it where rows are short.
    let legend =
        legend::legend(app, &series, theme, width.saturating_sub(2), 1, false).len() as u16;
    2 + legend + MIN_GRAPH_ROWS + rugs as u16 + 2
}

/// In the presentation layout, the values at the cursor for the bottom
/// border: each drawn curve's glyph and value (its unsolved mark where it has
/// none), the longest form that fits `width`.
fn cursor_values(app: &App, series: &[Series], theme: &Theme, width: usize) -> Option<String> {
    if !app.presentation() {
        return None;
    }
    let k = app.cursor();
    let pct = app.scenario().gait.samples[k].pct;
    // A value that rounds to zero reads 0, not -0 (`format::fixed`).
    let format = |v: f64| match app.plot().output() {
        Some(o) => o.format(v),
        None => crate::format::fixed(v, 0),
    };
    let unit = app.plot().output().map_or("N", |o| o.unit.trim());
    // In the conditions' (or the ligaments') order, not the drawing order,
    // each compared knee's value after the edited knee's; a compared knee
    // whose cycle has no sample at this one's is left out.
    let mut listed: Vec<&Series> = series
        .iter()
        .filter(|s| !matches!(s.kind, SeriesKind::Minimum(_)))
        .filter(|s| !s.kind.is_compared() || s.pct.get(k).is_some_and(|p| (p - pct).abs() < 1e-9))
        .collect();
    listed.sort_by_key(|s| (s.kind.condition(), s.kind.is_compared()));
    let entries: Vec<String> = listed
        .into_iter()
        .map(|s| {
            let value = match (s.values.get(k).copied().flatten(), s.unsolved.get(k)) {
                (Some(v), _) => format(v),
                (None, Some(Some(crate::solver::Status::Unreachable))) => {
                    theme.unreachable_glyph().to_string()
                }
                (None, Some(Some(_))) => theme.infeasible_glyph().to_string(),
                (None, _) => "—".to_string(),
            };
            format!("{} {value}", s.glyph)
        })
        .collect();
    let values = entries.join("  ");
    [
        format!("at {pct:.1}% (sample {}): {values} {unit}", k + 1),
        format!("at {pct:.1}%: {values} {unit}"),
        format!("{pct:.0}%: {values}"),
    ]
    .into_iter()
    .find(|f| labels::width(f) + 4 <= width)
}

/// Draws the plot into `area`.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let series = series(app, theme);
    let inner = pane(&[""], area.width, false, theme).inner(area);
    let groups = series::strips(&series);
    let parts = parts(app, &series, theme, inner);
    let strips = parts.strips;
    let block = pane(
        &titles(app, strips),
        area.width,
        app.focus() == Focus::Plot,
        theme,
    );
    // In the bottom border: why the strips are not drawn, where they are
    // asked for; in presentation, the values at the cursor.
    let mut marks: Vec<String> = Vec::new();
    if in_strips(app, &series) && !strips {
        marks.push(format!(
            "strips need {} rows: f, or fewer conditions",
            groups.len() as u16 * STRIP_ROWS
        ));
    }
    let room =
        (area.width as usize).saturating_sub(marks.iter().map(|m| labels::width(m) + 3).sum());
    marks.extend(cursor_values(app, &series, theme, room));
    let mark = (!marks.is_empty()).then(|| marks.join(" · "));
    frame.render_widget(with_mark(block, mark), area);
    if parts.graph.height < 3 || inner.width < 20 {
        frame.render_widget(
            Paragraph::new("(enlarge the terminal to see the plot)").style(theme.dim()),
            inner,
        );
        return;
    }
    frame.render_widget(
        Paragraph::new(parts.legend.clone()),
        Rect {
            height: parts.legend.len() as u16,
            ..inner
        },
    );
    let graph = parts.graph;
    let mut values: Vec<f64> = series
        .iter()
        .flat_map(|s| s.values.iter().chain(&s.targets).flatten().copied())
        .collect();
    if matches!(app.plot(), PlotKind::Hamstring | PlotKind::Quadriceps)
        && app.mode() != PlotMode::Difference
    {
        values.push(1.0);
    }
    // The strips share the graph's rows: the first ones a row more where
    // they do not divide evenly.
    let heights: Vec<u16> = if strips {
        let n = groups.len() as u16;
        (0..n)
            .map(|k| graph.height / n + u16::from(k < graph.height % n))
            .collect()
    } else {
        vec![graph.height]
    };
    let strip_height = heights.iter().copied().min().unwrap_or(1);
    // A tick every row or two: round steps, but no coarser than the rows allow.
    let scale = Scale::nice(values, (strip_height as usize).clamp(3, 7));
    // Wide enough for the tick labels, and for the glyphs of every series
    // a merged rug marks (each row of marks says whose they are).
    let merged_glyphs = match &parts.rugs {
        Rugs::Merged(all) => all.len(),
        _ => 1,
    };
    let gutter = scale
        .ticks
        .iter()
        .map(|t| scale.label(*t).chars().count())
        .max()
        .unwrap_or(1)
        .max(merged_glyphs) as u16
        + 1;
    let plot_rect = Rect {
        x: graph.x + gutter,
        width: graph.width.saturating_sub(gutter),
        ..graph
    };
    let buf = frame.buffer_mut();
    if strips && strip_height >= 1 {
        let mut y = plot_rect.y;
        for (group, &h) in groups.iter().zip(&heights) {
            let rect = Rect {
                y,
                height: h,
                ..plot_rect
            };
            y += h;
            let raster = graph::graph_raster(buf, rect, group, &scale, app, theme);
            // The strip's own (the edited knee's) curve names it.
            let s = group.last().expect("a strip has a series");
            // The scale (every strip has the rows for it); the strip's
            // glyph in the gutter of its middle row (the legend names it).
            axes::y_labels(buf, rect, gutter, &scale, &raster, theme, false);
            let label = format!("{:>w$}", s.glyph, w = gutter as usize - 1);
            buf.set_string(rect.x - gutter, rect.y + h / 2, label, s.style);
        }
    } else {
        let all: Vec<&Series> = series.iter().collect();
        let raster = graph::graph_raster(buf, plot_rect, &all, &scale, app, theme);
        axes::y_labels(buf, plot_rect, gutter, &scale, &raster, theme, true);
    }
    let mut below = plot_rect.y + plot_rect.height;
    let raster = Raster::new(plot_rect.width, 1, !theme.ascii);
    let row_at = |y: u16| Rect {
        y,
        height: 1,
        ..plot_rect
    };
    match &parts.rugs {
        Rugs::None => {}
        Rugs::Own(own) => {
            for &k in own {
                graph::rug(buf, row_at(below), gutter, &series[k], &raster, app, theme);
                below += 1;
            }
        }
        Rugs::Merged(all) => {
            let all: Vec<&Series> = all.iter().map(|&k| &series[k]).collect();
            graph::merged_rug(buf, row_at(below), &all, &raster, app, theme);
            below += 1;
        }
    }
    let cursor_pct = app.scenario().gait.samples[app.cursor()].pct;
    axes::x_labels(buf, row_at(below), &raster, Some(cursor_pct), theme);
    if parts.phase_row {
        axes::phases(
            buf,
            row_at(below + 1),
            &raster,
            app.scenario().gait.toe_off_pct,
            series::window(app),
            theme,
        );
    }
}
