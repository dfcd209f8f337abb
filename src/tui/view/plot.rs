//! The cycle plot: one output over the gait cycle for every shown condition,
//! told apart by colour and by glyph, with a gap and a mark at every sample
//! that did not solve, round ticks, a zero line, stance and swing, the
//! compensation window and targets, and the cursor. Overlaid, in strips on
//! shared axes, or as each condition's difference from the healthy knee.

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::axes::Scale;
use super::frame::pane;
use super::raster::Raster;
use crate::ligament::Ligament;
use crate::solver::Status;
use crate::tui::app::{App, Focus, PlotKind, PlotMode};
use crate::tui::theme::Theme;

/// Each ligament's glyph on the ligament plot: letters, so that none is
/// mistaken for a condition's (aACL, pACL, aPCL, pPCL, MCL, LCL, capsule).
const LIGAMENT_GLYPHS: [char; 7] = ['a', 'p', 'A', 'P', 'M', 'L', 'C'];

/// What a series is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    Condition(usize),
    Ligament(Ligament),
    /// A condition's minimum hamstring activation.
    Minimum(usize),
}

/// One curve over the cycle.
#[derive(Debug, Clone)]
pub struct Series {
    pub kind: SeriesKind,
    pub label: String,
    pub glyph: char,
    pub style: Style,
    /// % of cycle of each sample.
    pub pct: Vec<f64>,
    /// The value drawn at each sample: only where the sample solved.
    pub values: Vec<Option<f64>>,
    /// Why a sample is not drawn, where it did not solve.
    pub unsolved: Vec<Option<Status>>,
    /// The compensation target at each sample, where it has one (ATT).
    pub targets: Vec<Option<f64>>,
}

impl Series {
    pub fn count(&self, status: Status) -> usize {
        self.unsolved.iter().filter(|s| **s == Some(status)).count()
    }
}

/// The series the plot draws, in drawing order (the selected condition last,
/// on top).
pub fn series(app: &App, theme: &Theme) -> Vec<Series> {
    let study = &app.study();
    if app.plot() == PlotKind::Ligaments {
        let c = &study.conditions[app.condition()];
        return Ligament::ALL
            .into_iter()
            .filter(|l| !c.cut.contains(*l))
            .map(|l| Series {
                kind: SeriesKind::Ligament(l),
                label: l.short_label().to_string(),
                glyph: LIGAMENT_GLYPHS[l.index()],
                style: theme.series(l.index()),
                pct: c.samples.iter().map(|s| s.pct).collect(),
                values: c
                    .samples
                    .iter()
                    .map(|s| {
                        (s.status == Status::Solved)
                            .then(|| s.equilibrium.map(|e| e.ligament_forces[l.index()].x))
                            .flatten()
                    })
                    .collect(),
                unsolved: unsolved(&c.samples),
                targets: vec![None; c.samples.len()],
            })
            .collect();
    }
    let output = app.plot().output().expect("a condition plot has an output");
    let baseline = match app.mode() {
        PlotMode::Difference => app.baseline(),
        _ => None,
    };
    let value_of = |i: usize, k: usize| -> Option<f64> {
        let s = &study.conditions[i].samples[k];
        (s.status == Status::Solved)
            .then(|| output.value(s))
            .flatten()
    };
    let mut shown = app.shown_conditions();
    // The selected condition is drawn last, on top of the others.
    if let Some(p) = shown.iter().position(|&i| i == app.condition()) {
        let selected = shown.remove(p);
        shown.push(selected);
    }
    let mut out = Vec::new();
    for i in shown {
        if baseline == Some(i) {
            continue;
        }
        let c = &study.conditions[i];
        let n = c.samples.len();
        let values = (0..n)
            .map(|k| match baseline {
                Some(b) => Some(value_of(i, k)? - value_of(b, k)?),
                None => value_of(i, k),
            })
            .collect();
        let targets = match (app.plot(), baseline) {
            (PlotKind::Att, None) => c.samples.iter().map(|s| s.att_target).collect(),
            _ => vec![None; n],
        };
        out.push(Series {
            kind: SeriesKind::Condition(i),
            label: app.condition_label(i),
            glyph: theme.glyph(i),
            style: theme.series(i),
            pct: c.samples.iter().map(|s| s.pct).collect(),
            values,
            unsolved: unsolved(&c.samples),
            targets,
        });
    }
    if app.plot() == PlotKind::Hamstring && baseline.is_none() {
        let c = &study.conditions[app.condition()];
        out.insert(
            0,
            Series {
                kind: SeriesKind::Minimum(app.condition()),
                label: format!("minimum ({})", app.condition_label(app.condition())),
                glyph: if theme.ascii { '.' } else { '·' },
                style: theme.dim(),
                pct: c.samples.iter().map(|s| s.pct).collect(),
                values: c.samples.iter().map(|s| s.min_activation).collect(),
                unsolved: vec![None; c.samples.len()],
                targets: vec![None; c.samples.len()],
            },
        );
    }
    out
}

fn unsolved(samples: &[crate::solver::SampleSolution]) -> Vec<Option<Status>> {
    samples
        .iter()
        .map(|s| (s.status != Status::Solved).then_some(s.status))
        .collect()
}

/// The plot's title, with the output's short label where the long one does
/// not fit in `width`.
fn title(app: &App, width: u16) -> String {
    let long = title_with(app, app.plot().title());
    if long.chars().count() + 6 <= width as usize {
        return long;
    }
    match app.plot().output() {
        Some(o) => title_with(app, o.short_with_unit()),
        None => long,
    }
}

fn title_with(app: &App, what: String) -> String {
    match (app.mode(), app.plot()) {
        (_, PlotKind::Ligaments) => {
            format!("{what} — {}", app.condition_label(app.condition()))
        }
        (PlotMode::Difference, _) => {
            let base = app
                .baseline()
                .map_or("healthy".to_string(), |b| app.condition_label(b));
            format!("{what}: difference from {base}")
        }
        (PlotMode::Strips, _) => format!("{what}, one strip per condition"),
        (PlotMode::Overlay, _) => what,
    }
}

/// The legend's entries, glyph and name, with the samples not drawn; then
/// the keys that are not conditions (the minimum activation, the target).
fn legend_entries(
    series: &[Series],
    theme: &Theme,
    long: bool,
) -> (Vec<Span<'static>>, Vec<Span<'static>>) {
    let mut out = Vec::new();
    let mut extras = Vec::new();
    let mut ordered: Vec<&Series> = series.iter().collect();
    ordered.sort_by_key(|s| match s.kind {
        SeriesKind::Condition(i) => (0, i),
        SeriesKind::Ligament(l) => (0, l.index()),
        SeriesKind::Minimum(_) => (1, 0),
    });
    for s in ordered {
        let mut text = format!("{} {}", s.glyph, s.label);
        let marks: Vec<String> = [
            (
                Status::Unreachable,
                "unreachable",
                theme.unreachable_glyph(),
            ),
            (Status::Infeasible, "infeasible", theme.infeasible_glyph()),
        ]
        .into_iter()
        .filter(|(status, ..)| s.count(*status) > 0)
        .map(|(status, word, glyph)| {
            if long {
                format!("{} {word} {glyph}", s.count(status))
            } else {
                format!("{}{glyph}", s.count(status))
            }
        })
        .collect();
        if !marks.is_empty() {
            text.push_str(&format!(" ({})", marks.join(", ")));
        }
        let span = Span::styled(text, s.style);
        match s.kind {
            SeriesKind::Minimum(_) => extras.push(span),
            _ => out.push(span),
        }
    }
    if series.iter().any(|s| s.targets.iter().any(Option::is_some)) {
        extras.push(Span::styled(
            format!("{} target", theme.target_glyph()),
            theme.dim(),
        ));
    }
    (out, extras)
}

/// The legend as lines of `width`: every condition, in the long form if it
/// fits in `max_lines`, else the short one on as many lines as it needs;
/// the other keys (explained in the help too) only where they fit.
fn legend(series: &[Series], theme: &Theme, width: u16, max_lines: usize) -> Vec<Line<'static>> {
    let wrap = |entries: Vec<Span<'static>>, lines: &mut Vec<Vec<Span<'static>>>, grow: bool| {
        for e in entries {
            let w = e.content.chars().count();
            let used: usize = lines
                .last()
                .map_or(0, |l| l.iter().map(|s| s.content.chars().count()).sum());
            if used > 0 && used + 2 + w > width as usize {
                if !grow {
                    continue;
                }
                lines.push(Vec::new());
            }
            let line = lines.last_mut().expect("one line at least");
            if !line.is_empty() {
                line.push(Span::raw("  "));
            }
            line.push(e);
        }
    };
    let mut lines = vec![Vec::new()];
    let (conditions, extras) = legend_entries(series, theme, true);
    wrap(conditions, &mut lines, true);
    if lines.len() > max_lines {
        lines = vec![Vec::new()];
        wrap(legend_entries(series, theme, false).0, &mut lines, true);
    }
    let room = lines.len() < max_lines;
    wrap(extras, &mut lines, room);
    lines.into_iter().map(Line::from).collect()
}

/// Draws the plot into `area`.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let block = pane(title(app, area.width), app.focus() == Focus::Plot, theme);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let series = series(app, theme);
    // A second legend line only where the graph keeps room enough.
    let legend = legend(
        &series,
        theme,
        inner.width,
        if inner.height >= 16 { 2 } else { 1 },
    );
    let phase_row = inner.height >= 9;
    let strips = app.mode() == PlotMode::Strips && series.len() > 1;
    // A row under the graph for each series with samples not drawn, marked
    // where they are: the rug.
    let rugs: Vec<&Series> = if strips {
        Vec::new()
    } else {
        let mut rugs: Vec<&Series> = series
            .iter()
            .filter(|s| s.unsolved.iter().any(Option::is_some))
            .collect();
        rugs.sort_by_key(|s| match s.kind {
            SeriesKind::Condition(i) => i,
            _ => usize::MAX,
        });
        rugs
    };
    let fixed = legend.len() as u16 + 1 + u16::from(phase_row) + rugs.len() as u16;
    if inner.height < fixed + 3 || inner.width < 20 {
        frame.render_widget(
            Paragraph::new("(enlarge the terminal to see the plot)").style(theme.dim()),
            inner,
        );
        return;
    }
    let legend_rect = Rect {
        height: legend.len() as u16,
        ..inner
    };
    frame.render_widget(Paragraph::new(legend), legend_rect);
    let graph = Rect {
        y: inner.y + legend_rect.height,
        height: inner.height - fixed,
        ..inner
    };
    let mut values: Vec<f64> = series
        .iter()
        .flat_map(|s| s.values.iter().chain(&s.targets).flatten().copied())
        .collect();
    if matches!(app.plot(), PlotKind::Hamstring | PlotKind::Quadriceps)
        && app.mode() != PlotMode::Difference
    {
        values.push(1.0);
    }
    let strip_height = if strips {
        graph.height / series.len() as u16
    } else {
        graph.height
    };
    // A tick every row or two: round steps, but no coarser than the rows allow.
    let scale = Scale::nice(values, (strip_height as usize).clamp(3, 7));
    let gutter = scale
        .ticks
        .iter()
        .map(|t| scale.label(*t).chars().count())
        .max()
        .unwrap_or(1) as u16
        + 1;
    let plot_rect = Rect {
        x: graph.x + gutter,
        width: graph.width.saturating_sub(gutter),
        ..graph
    };
    let buf = frame.buffer_mut();
    if strips && strip_height >= 1 {
        for (k, s) in series.iter().enumerate() {
            let rect = Rect {
                y: plot_rect.y + k as u16 * strip_height,
                height: strip_height,
                ..plot_rect
            };
            let raster = graph_raster(buf, rect, std::slice::from_ref(s), &scale, app, theme);
            // The scale where a strip has room for it; the strip's glyph in
            // the gutter of its middle row (the legend names it).
            if strip_height >= 4 {
                y_labels(buf, rect, gutter, &scale, &raster, theme, false);
            }
            let label = format!("{:>w$}", s.glyph, w = gutter as usize - 1);
            buf.set_string(rect.x - gutter, rect.y + strip_height / 2, label, s.style);
        }
    } else {
        let raster = graph_raster(buf, plot_rect, &series, &scale, app, theme);
        y_labels(buf, plot_rect, gutter, &scale, &raster, theme, true);
    }
    let mut below = plot_rect.y + plot_rect.height;
    let raster = Raster::new(plot_rect.width, 1, !theme.ascii);
    for s in rugs {
        let row = Rect {
            y: below,
            height: 1,
            ..plot_rect
        };
        rug(buf, row, gutter, s, &raster, app, theme);
        below += 1;
    }
    x_labels(
        buf,
        Rect {
            y: below,
            height: 1,
            ..plot_rect
        },
        &raster,
        theme,
    );
    // The cursor's place on the axis, for a frame read without its styles.
    let cursor_pct = app.scenario().gait.samples[app.cursor()].pct;
    buf.set_string(
        plot_rect.x + column(&raster, cursor_pct),
        below,
        if theme.ascii { "^" } else { "↑" },
        theme.cursor(),
    );
    if phase_row {
        phases(
            buf,
            Rect {
                y: below + 1,
                height: 1,
                ..plot_rect
            },
            &raster,
            app,
            theme,
        );
    }
}

/// The column of a % of cycle on a surface.
fn column(raster: &Raster, pct: f64) -> u16 {
    raster.cell(pct / 100.0, 0.0).0
}

/// Draws `series` on one surface in `rect`: reference lines under the data,
/// the lines with their glyphs, the marks of unsolved samples, the window's
/// ground and the cursor's column.
fn graph_raster(
    buf: &mut Buffer,
    rect: Rect,
    series: &[Series],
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
        for k in 0..n {
            let Some(v) = s.values[k] else { continue };
            let next = (k + 1 < n).then(|| s.values[k + 1]).flatten();
            let prev = (k > 0).then(|| s.values[k - 1]).flatten();
            match next {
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
    // A strip marks its series' unsolved samples on its bottom row.
    if let [s] = series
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
            let label = if theme.ascii { "1 x MIF" } else { "1 × MIF" };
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
    if let Some((start, end)) = window(app) {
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
fn rug(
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
    for (k, u) in s.unsolved.iter().enumerate() {
        if let Some(glyph) = unsolved_glyph(*u, theme) {
            let c = column(raster, s.pct[k]);
            buf.set_string(row.x + c, row.y, glyph.to_string(), s.style);
        }
    }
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

/// The compensation window of the shown compensated conditions, if any.
fn window(app: &App) -> Option<(f64, f64)> {
    app.shown_conditions()
        .into_iter()
        .filter_map(|i| match &app.scenario().conditions[i].rule {
            crate::study::ActivationRule::Compensate(c) => Some(c.window_pct),
            _ => None,
        })
        .next()
}

/// Tick labels left of the surface, on the rows where the ticks fall.
fn y_labels(
    buf: &mut Buffer,
    rect: Rect,
    gutter: u16,
    scale: &Scale,
    raster: &Raster,
    theme: &Theme,
    every: bool,
) {
    let ticks: Vec<f64> = if every {
        scale.ticks.clone()
    } else {
        vec![scale.min, scale.max]
    };
    let mut used = Vec::new();
    for t in ticks {
        let row = raster.cell(0.0, scale.fraction(t)).1;
        if row >= rect.height || used.contains(&row) {
            continue;
        }
        used.push(row);
        let label = format!("{:>w$}", scale.label(t), w = gutter as usize - 1);
        let tick = if theme.ascii { '|' } else { '┤' };
        buf.set_string(
            rect.x - gutter,
            rect.y + row,
            format!("{label}{tick}"),
            theme.axis(),
        );
    }
}

/// % of cycle every 10 (or 20 where narrow), each under its column.
fn x_labels(buf: &mut Buffer, rect: Rect, raster: &Raster, theme: &Theme) {
    let every = if rect.width >= 50 { 10 } else { 20 };
    for pct in (0..=100).step_by(every) {
        let label = pct.to_string();
        let col = column(raster, pct as f64) as i32;
        let w = label.len() as i32;
        let x = (col - w / 2).clamp(0, rect.width as i32 - w);
        buf.set_string(rect.x + x as u16, rect.y, &label, theme.axis());
    }
}

/// Stance and swing, toe-off, and the compensation window, under the axis.
fn phases(buf: &mut Buffer, rect: Rect, raster: &Raster, app: &App, theme: &Theme) {
    let w = rect.width as usize;
    let mut row: Vec<char> = vec!['─'; w];
    let toe_off = app
        .scenario()
        .gait
        .toe_off_pct
        .map(|t| column(raster, t) as usize);
    if let Some((start, end)) = window(app) {
        let (a, b) = (column(raster, start) as usize, column(raster, end) as usize);
        for c in row.iter_mut().take(b.min(w - 1) + 1).skip(a) {
            *c = '═';
        }
    }
    if let Some(t) = toe_off.filter(|t| *t < w) {
        row[t] = theme.dashed_vertical();
    }
    if theme.ascii {
        for c in &mut row {
            *c = match *c {
                '─' => '-',
                '═' => '=',
                other => other,
            };
        }
    }
    let mut put = |at: usize, text: &str| {
        for (k, ch) in text.chars().enumerate() {
            if at + k < w {
                row[at + k] = ch;
            }
        }
    };
    put(0, " stance ");
    if let Some(t) = toe_off {
        put(t + 1, " toe-off · swing ");
    }
    if window(app).is_some() {
        let label = if theme.ascii {
            " = window "
        } else {
            " ═ window "
        };
        put(w.saturating_sub(label.chars().count()), label);
    }
    let text: String = row.into_iter().collect();
    buf.set_string(rect.x, rect.y, text, theme.axis());
}
