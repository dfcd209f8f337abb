//! The pure view: draws the model into a frame, and nothing else. The same
//! drawing serves the terminal and `kneesim render`.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Circle, Line as CanvasLine};
use ratatui::widgets::{Axis, Block, Chart, Clear, Dataset, GraphType, Paragraph, Wrap};

use crate::geometry::Vec2;
use crate::ligament::Ligament;
use crate::outputs::{Output, present};
use crate::schematic::{ForceKind, schematic};
use crate::solver::{SampleSolution, Status};
use crate::summary;

use super::app::{App, Control, Focus, Panel, PlotKind};
use super::keymap::help_lines;

/// The smallest terminal the interface draws in.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// How to draw: colours (off with `NO_COLOR`) and markers (plain characters
/// for fonts without Braille).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    pub color: bool,
    pub ascii: bool,
}

impl Theme {
    fn fg(&self, c: Color) -> Style {
        if self.color {
            Style::default().fg(c)
        } else {
            Style::default()
        }
    }

    /// The n-th series' marker: series differ by marker as well as colour.
    fn marker(&self, n: usize) -> Marker {
        const ASCII: [char; 7] = ['*', '+', 'o', 'x', '#', '%', '@'];
        const UNICODE: [char; 6] = ['•', '×', '◦', '▪', '+', '*'];
        match (self.ascii, n) {
            (true, n) => Marker::Custom(ASCII[n % ASCII.len()]),
            (false, 0) => Marker::Braille,
            (false, n) => Marker::Custom(UNICODE[(n - 1) % UNICODE.len()]),
        }
    }
}

const SERIES_COLORS: [Color; 7] = [
    Color::Cyan,
    Color::Yellow,
    Color::Magenta,
    Color::Green,
    Color::Red,
    Color::Blue,
    Color::White,
];

/// Draws the whole interface.
pub fn draw(frame: &mut Frame, app: &App, theme: Theme) {
    let area = frame.area();
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area);
        return;
    }
    let [main, status] = Layout::vertical([Constraint::Fill(1), Constraint::Length(1)]).areas(area);
    let [controls, right] =
        Layout::horizontal([Constraint::Length(30), Constraint::Fill(1)]).areas(main);
    draw_controls(frame, controls, app, theme);
    let large = area.width >= 140 && area.height >= 40;
    let [plot, lower] = Layout::vertical([
        Constraint::Percentage(if large { 55 } else { 52 }),
        Constraint::Fill(1),
    ])
    .areas(right);
    draw_plot(frame, plot, app, theme);
    if large {
        let [readout, knee, peaks] = Layout::horizontal([
            Constraint::Percentage(30),
            Constraint::Percentage(25),
            Constraint::Fill(1),
        ])
        .areas(lower);
        draw_readout(frame, readout, app);
        draw_knee(frame, knee, app, theme);
        draw_peaks(frame, peaks, app);
    } else {
        match app.panel {
            Panel::Readout => draw_readout(frame, lower, app),
            Panel::Knee => draw_knee(frame, lower, app, theme),
            Panel::Peaks => draw_peaks(frame, lower, app),
        }
    }
    draw_status(frame, status, app, theme);
    if app.help {
        draw_help(frame, area);
    }
}

fn too_small(frame: &mut Frame, area: Rect) {
    let text = format!(
        "kneesim needs a terminal of at least {MIN_WIDTH}×{MIN_HEIGHT}; this one is {}×{}. Enlarge it, or use `kneesim study`.",
        area.width, area.height
    );
    frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), area);
}

fn pane(title: String, focused: bool) -> Block<'static> {
    let block = Block::bordered().title(title);
    if focused {
        block.border_style(Style::default().add_modifier(Modifier::BOLD))
    } else {
        block
    }
}

fn draw_controls(frame: &mut Frame, area: Rect, app: &App, theme: Theme) {
    let focused = app.focus == Focus::Controls;
    let lines: Vec<Line> = Control::all()
        .into_iter()
        .enumerate()
        .map(|(i, c)| {
            let selected = i == app.control;
            let pointer = if selected && focused { "▶ " } else { "  " };
            let text = format!("{pointer}{:<15}{:>10}", c.label(), app.control_value(c));
            let style = if selected && focused {
                Style::default().add_modifier(Modifier::REVERSED)
            } else if selected {
                Style::default().add_modifier(Modifier::UNDERLINED)
            } else if matches!(c, Control::Ligament(l) if app.extra_cuts.contains(l)) {
                theme.fg(Color::DarkGray)
            } else {
                Style::default()
            };
            Line::styled(text, style)
        })
        .collect();
    frame.render_widget(
        Paragraph::new(lines).block(pane(" controls ".into(), focused)),
        area,
    );
}

/// One plotted curve.
struct Series {
    name: String,
    points: Vec<(f64, f64)>,
}

/// The value a plot shows for a sample, where it is defined (a solved or
/// unreachable sample).
fn plot_value(plot: PlotKind, s: &SampleSolution) -> Option<f64> {
    s.equilibrium?;
    plot.output()?.value(s)
}

fn series(app: &App) -> Vec<Series> {
    let shown: Vec<usize> = if app.overlay {
        (0..app.study.conditions.len()).collect()
    } else {
        vec![app.condition]
    };
    let curve = |samples: &[SampleSolution],
                 f: &dyn Fn(&SampleSolution) -> Option<f64>|
     -> Vec<(f64, f64)> {
        samples
            .iter()
            .filter_map(|s| f(s).filter(|v| v.is_finite()).map(|v| (s.pct, v)))
            .collect()
    };
    let mut out = Vec::new();
    if app.plot == PlotKind::Ligaments {
        let c = &app.study.conditions[app.condition];
        for l in Ligament::ALL.into_iter().filter(|l| !c.cut.contains(*l)) {
            out.push(Series {
                name: l.short_label().to_string(),
                points: curve(&c.samples, &|s| {
                    s.equilibrium.map(|e| e.ligament_forces[l.index()].x)
                }),
            });
        }
        return out;
    }
    for &i in &shown {
        let c = &app.study.conditions[i];
        out.push(Series {
            name: c.name.clone(),
            points: curve(&c.samples, &|s| plot_value(app.plot, s)),
        });
    }
    if app.plot == PlotKind::Hamstring {
        let c = &app.study.conditions[app.condition];
        out.push(Series {
            name: format!("minimum ({})", c.name),
            points: curve(&c.samples, &|s| s.min_activation),
        });
    }
    out
}

/// Axis bounds from the data, padded, never empty.
fn bounds(values: impl Iterator<Item = f64>) -> [f64; 2] {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() || !hi.is_finite() {
        return [0.0, 1.0];
    }
    let pad = ((hi - lo) * 0.08).max(1e-3 * hi.abs().max(1.0));
    [lo - pad, hi + pad]
}

fn axis_number(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else if v.abs() >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

fn draw_plot(frame: &mut Frame, area: Rect, app: &App, theme: Theme) {
    let series = series(app);
    let mut y_values: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .collect();
    let activation_plot = matches!(app.plot, PlotKind::Hamstring | PlotKind::Quadriceps);
    if activation_plot {
        y_values.extend([0.0, 1.0]);
    }
    let y = bounds(y_values.into_iter());
    let cursor_pct = app.scenario.gait.samples[app.cursor].pct;
    // Reference lines: toe-off, the cursor and, for activations, 1 × MIF.
    let toe_off: Vec<(f64, f64)> = app
        .scenario
        .gait
        .toe_off_pct
        .map(|t| vec![(t, y[0]), (t, y[1])])
        .unwrap_or_default();
    let cursor = vec![(cursor_pct, y[0]), (cursor_pct, y[1])];
    let full = vec![(0.0, 1.0), (100.0, 1.0)];
    let mut datasets: Vec<Dataset> = Vec::new();
    let line_marker = if theme.ascii {
        Marker::Custom('|')
    } else {
        Marker::Braille
    };
    if !toe_off.is_empty() {
        datasets.push(reference_line(
            Some("toe-off"),
            line_marker,
            theme.fg(Color::DarkGray),
            &toe_off,
        ));
    }
    datasets.push(reference_line(
        None,
        line_marker,
        theme.fg(Color::Gray),
        &cursor,
    ));
    if activation_plot {
        let dash = if theme.ascii {
            Marker::Custom('-')
        } else {
            Marker::Braille
        };
        datasets.push(reference_line(
            Some("1 × MIF"),
            dash,
            theme.fg(Color::DarkGray),
            &full,
        ));
    }
    // The selected (or first) series last, so it is drawn on top.
    for (n, s) in series.iter().enumerate().rev() {
        datasets.push(
            Dataset::default()
                .name(s.name.clone())
                .marker(theme.marker(n))
                .graph_type(GraphType::Line)
                .style(theme.fg(SERIES_COLORS[n % SERIES_COLORS.len()]))
                .data(&s.points),
        );
    }
    let title = format!(
        " {} — {} ",
        app.plot.title(),
        if app.overlay {
            "all conditions".to_string()
        } else {
            app.study.conditions[app.condition].name.clone()
        }
    );
    // A key of markers in the lower border, for when the legend has no room.
    let glyph = |n: usize| match theme.marker(n) {
        Marker::Custom(c) => c,
        _ => '⠿',
    };
    let mut block = pane(title, app.focus == Focus::Plot);
    if series.len() > 1 {
        let key: Vec<String> = series
            .iter()
            .enumerate()
            .map(|(n, s)| format!("{} {}", glyph(n), s.name))
            .collect();
        block = block.title_bottom(format!(" {} ", key.join(" ")));
    }
    let chart = Chart::new(datasets)
        .block(block)
        .x_axis(
            Axis::default()
                .title("% of gait cycle")
                .bounds([0.0, 100.0])
                .labels(["0", "50", "100"]),
        )
        .y_axis(Axis::default().bounds(y).labels([
            axis_number(y[0]),
            axis_number(0.5 * (y[0] + y[1])),
            axis_number(y[1]),
        ]))
        .hidden_legend_constraints((Constraint::Percentage(60), Constraint::Percentage(95)));
    frame.render_widget(chart, area);
}

/// A straight reference line on the plot (toe-off, the cursor, 1 × MIF).
fn reference_line<'a>(
    name: Option<&'static str>,
    marker: Marker,
    style: Style,
    data: &'a [(f64, f64)],
) -> Dataset<'a> {
    let line = Dataset::default()
        .marker(marker)
        .graph_type(GraphType::Line)
        .style(style)
        .data(data);
    match name {
        Some(n) => line.name(n),
        None => line,
    }
}

fn selected_sample(app: &App) -> &SampleSolution {
    &app.study.conditions[app.condition].samples[app.cursor]
}

fn draw_readout(frame: &mut Frame, area: Rect, app: &App) {
    let s = selected_sample(app);
    let title = format!(
        " {} at {:.1}% of cycle (sample {}) ",
        app.study.conditions[app.condition].name,
        s.pct,
        app.cursor + 1
    );
    let lines: Vec<Line> = readout_lines(
        app,
        area.width.saturating_sub(2) as usize,
        area.height.saturating_sub(2) as usize,
    )
    .into_iter()
    .map(Line::from)
    .collect();
    frame.render_widget(Paragraph::new(lines).block(pane(title, false)), area);
}

/// The readout's text for a panel `width × height` inside its border: every
/// output at the cursor's sample, labelled (label and unit, or the short
/// label where the label does not fit) one to a cell where there is room, else
/// in short form, several to a line, so that nothing is left out at 80×24.
pub fn readout_lines(app: &App, width: usize, height: usize) -> Vec<String> {
    let s = selected_sample(app);
    // A solved sample needs no word; the others say what they are.
    let status = match s.status {
        Status::Solved => None,
        Status::Unreachable => Some("unreachable: the lowest-ATT solution found".to_string()),
        Status::Infeasible => Some(match s.infeasibility {
            Some(why) => format!("infeasible: {why}"),
            None => "infeasible".to_string(),
        }),
    };
    let shown: Vec<&Output> = present(&app.study.conditions[app.condition].samples)
        .into_iter()
        .filter(|o| o.key != "pct")
        .collect();
    let value = |o: &Output| o.value(s).map_or("—".to_string(), |v| o.format(v));
    let mut lines: Vec<String> = status.into_iter().collect();
    let label_width = width.saturating_sub(11).min(34);
    let per_line = (width / (label_width + 13)).max(1);
    if shown.len().div_ceil(per_line) + lines.len() <= height {
        let cells: Vec<String> = shown
            .iter()
            .map(|o| {
                let long = o.label_with_unit();
                let label = if long.chars().count() <= label_width {
                    long
                } else {
                    o.short_with_unit()
                };
                format!("{label:<label_width$} {:>10}", value(o))
            })
            .collect();
        lines.extend(cells.chunks(per_line).map(|chunk| chunk.join("  ")));
    } else {
        let mut line = String::new();
        for o in &shown {
            let cell = format!("{} {}", o.short, value(o));
            if !line.is_empty() && line.chars().count() + 2 + cell.chars().count() > width {
                lines.push(std::mem::take(&mut line));
            }
            if !line.is_empty() {
                line.push_str("  ");
            }
            line.push_str(&cell);
        }
        lines.push(line);
    }
    lines
}

fn draw_peaks(frame: &mut Frame, area: Rect, app: &App) {
    let text = summary::table(&app.summaries);
    frame.render_widget(
        Paragraph::new(text).block(pane(" peaks (change vs healthy) ".into(), false)),
        area,
    );
}

/// The knee at the cursor's sample, in the tibial frame (mm), as the library
/// draws it (`schematic`).
fn draw_knee(frame: &mut Frame, area: Rect, app: &App, theme: Theme) {
    let s = selected_sample(app);
    let title = format!(" knee at {}% ", s.pct);
    let Some(eq) = s.equilibrium else {
        let text = "no equilibrium at this sample";
        frame.render_widget(Paragraph::new(text).block(pane(title, false)), area);
        return;
    };
    let cut = app.study.conditions[app.condition].cut;
    let knee = schematic(&app.scenario.model, cut, s.flexion_deg.to_radians(), &eq);
    let marker = if theme.ascii {
        Marker::Custom('.')
    } else {
        Marker::Braille
    };
    // Keep millimetres square: a cell is about twice as tall as it is wide.
    let (y_lo, y_hi) = (-45.0, 75.0);
    let cells = (
        area.width.saturating_sub(2).max(1) as f64,
        area.height.saturating_sub(2).max(1) as f64,
    );
    let half_x = 0.5 * (y_hi - y_lo) * cells.0 / (2.0 * cells.1);
    let canvas = Canvas::default()
        .block(pane(title, false))
        .marker(marker)
        .x_bounds([10.0 - half_x, 10.0 + half_x])
        .y_bounds([y_lo, y_hi])
        .paint(move |ctx| {
            let line = |a: Vec2, b: Vec2, color: Color| CanvasLine::new(a.x, a.y, b.x, b.y, color);
            ctx.draw(&line(knee.plateau.from, knee.plateau.to, Color::White));
            for pair in knee.condyle.windows(2) {
                ctx.draw(&line(pair[0], pair[1], Color::White));
            }
            let (g, r) = knee.groove;
            ctx.draw(&Circle {
                x: g.x,
                y: g.y,
                radius: r,
                color: Color::DarkGray,
            });
            for k in 0..4 {
                ctx.draw(&line(
                    knee.patella[k],
                    knee.patella[(k + 1) % 4],
                    Color::Yellow,
                ));
            }
            ctx.draw(&line(knee.tendon.from, knee.tendon.to, Color::Yellow));
            for arrow in &knee.arrows {
                let (length, color) = match arrow.force {
                    ForceKind::Quadriceps => (40.0, Color::Red),
                    ForceKind::Hamstrings => (45.0, Color::Magenta),
                    _ => continue,
                };
                ctx.draw(&line(arrow.at, arrow.at + length * arrow.direction, color));
            }
            // Ligaments: loaded ones bright, slack ones dim, cut ones absent.
            ctx.layer();
            for l in &knee.ligaments {
                let color = if l.tension > 0.0 {
                    Color::Cyan
                } else {
                    Color::DarkGray
                };
                ctx.draw(&line(l.segment.from, l.segment.to, color));
            }
            if let Some(l) = knee.most_loaded() {
                let mid = 0.5 * (l.segment.from + l.segment.to);
                ctx.print(
                    mid.x + 4.0,
                    mid.y,
                    Span::raw(format!("{} {:.0} N", l.ligament.label(), l.tension)),
                );
            }
        });
    frame.render_widget(canvas, area);
}

fn draw_status(frame: &mut Frame, area: Rect, app: &App, theme: Theme) {
    let list = |status: Status| -> Option<String> {
        let counts: Vec<String> = app
            .study
            .conditions
            .iter()
            .filter(|c| c.count(status) > 0)
            .map(|c| format!("{} {}", c.name, c.count(status)))
            .collect();
        (!counts.is_empty()).then(|| format!("{}: {}", status.name(), counts.join(", ")))
    };
    let mut parts = vec![format!(
        "solved in {:.1} ms",
        app.solve_time.as_secs_f64() * 1000.0
    )];
    parts.extend(list(Status::Infeasible));
    parts.extend(list(Status::Unreachable));
    if !app.study.warnings.is_empty() {
        parts.push(format!(
            "{} warning(s): activation below minimum",
            app.study.warnings.len()
        ));
    }
    // The message first, then the counts, cut to fit; `? help` always shows.
    let help = " │ ? help";
    let width = (area.width as usize).saturating_sub(help.chars().count());
    let mut left = parts.join(" │ ");
    if let Some(m) = &app.message {
        left = format!("{m} │ {left}");
    }
    let shown: String = if left.chars().count() > width {
        left.chars()
            .take(width.saturating_sub(1))
            .chain(std::iter::once('…'))
            .collect()
    } else {
        left
    };
    let style = if app.message.is_some() {
        theme.fg(Color::Yellow)
    } else {
        Style::default()
    };
    let line = Line::from(vec![Span::styled(shown, style), Span::raw(help)]);
    frame.render_widget(Paragraph::new(line), area);
}

fn draw_help(frame: &mut Frame, area: Rect) {
    let lines: Vec<Line> = help_lines()
        .into_iter()
        .map(|(keys, what)| Line::from(format!("{keys:<18} {what}")))
        .collect();
    let height = (lines.len() as u16 + 2).min(area.height);
    let width = 70.min(area.width);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines).block(Block::bordered().title(" keys (? to close) ")),
        popup,
    );
}
