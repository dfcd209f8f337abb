//! The compensation trade-off: for one compensated condition, its fraction
//! from 0 to 100 % against what it costs (the peak hamstring and quadriceps
//! activations, the peak TF and PF contact forces) and what it buys (the
//! share of the extra ATT taken back), in strips on a shared axis, with the
//! current fraction marked. While comparing, the compared knee's sweep of
//! the same condition (by name) is drawn with it, hollow and dashed, and
//! read beside it.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::axes::Scale;
use super::frame::{pane, with_mark};
use super::raster::Raster;
use crate::outputs;
use crate::study::ActivationRule;
use crate::tradeoff::{COSTS, TradeOffPoint};
use crate::tui::app::{App, TradeOffState};
use crate::tui::theme::Theme;

pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let (condition, body) = match &app.tradeoff() {
        TradeOffState::Ready {
            condition, points, ..
        } => (Some(*condition), Ok(points)),
        TradeOffState::Computing { condition } => (
            Some(*condition),
            Err("computing the trade-off (21 studies)…".to_string()),
        ),
        TradeOffState::Failed(m) => (None, Err(format!("the trade-off failed: {m}"))),
        TradeOffState::Idle => (None, Err("t opens the trade-off".to_string())),
    };
    let name = condition.map_or("—".to_string(), |c| app.condition_label(c));
    let forms = [
        format!(
            "trade-off of {name}: the share of the extra ATT it aims to take back, 0 to 100 % (← → change it, t closes)"
        ),
        format!("trade-off of {name}, 0–100 % (← → t)"),
        format!("trade-off of {name}"),
        "trade-off".to_string(),
    ];
    // Why a peak can fall as the fraction rises: it is taken over the
    // solved samples, and a sample that misses its target leaves it.
    let why = [
        "each peak over the solved samples: a sample that misses its target leaves it",
        "peaks over solved samples only (see targets missed)",
        "peaks: solved samples only",
    ]
    .into_iter()
    .find(|m| super::labels::width(m) + 4 <= area.width as usize)
    .map(String::from);
    let block = with_mark(
        pane(
            &forms,
            area.width,
            app.focus() == crate::tui::app::Focus::Plot,
            theme,
        ),
        why,
    );
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let points = match body {
        Ok(p) => p,
        Err(text) => {
            frame.render_widget(Paragraph::new(text).style(theme.dim()), inner);
            return;
        }
    };
    // The compared knee's sweep, when it has one; else what it is doing.
    let (theirs, theirs_note): (Option<&Vec<TradeOffPoint>>, Option<String>) =
        match app.comparison().map(|c| (c.name(), c.tradeoff())) {
            None => (None, None),
            Some((_, TradeOffState::Ready { points, .. })) => (Some(points), None),
            Some((name, TradeOffState::Computing { .. })) => {
                (None, Some(format!("{name}: computing…")))
            }
            Some((_, TradeOffState::Failed(m))) => (None, Some(m.clone())),
            Some((name, TradeOffState::Idle)) => (None, Some(format!("{name}: not swept"))),
        };
    let current = condition.and_then(|c| match &app.scenario().conditions[c].rule {
        ActivationRule::Compensate(comp) => Some(comp.fraction),
        _ => None,
    });
    let strips = strips_of(points);
    let their_strips = theirs.map(|p| strips_of(p));
    // While comparing, a row that names the knees.
    let legend_rows = u16::from(app.comparison().is_some());
    // Under the strips, the axis and its title.
    let rows = inner.height.saturating_sub(2 + legend_rows);
    let n = strips.len() as u16;
    let strip = rows / n;
    // The strips share the rows: the first ones a row more where they do
    // not divide evenly.
    let heights: Vec<u16> = (0..n).map(|k| strip + u16::from(k < rows % n)).collect();
    // Each strip: its label's row, then at least two rows of graph, the
    // first and last labelled with its scale.
    if strip < 3 || inner.width < 30 {
        frame.render_widget(
            Paragraph::new("(enlarge the terminal to see the trade-off)").style(theme.dim()),
            inner,
        );
        return;
    }
    let gutter = 7u16;
    let plot = Rect {
        x: inner.x + gutter,
        width: inner.width - gutter,
        y: inner.y + legend_rows,
        ..inner
    };
    let buf = frame.buffer_mut();
    let glyph = condition.map_or('*', |c| theme.glyph(c));
    let style = condition.map_or(theme.text(), |c| theme.series(c));
    if let Some(other) = app.comparison() {
        let c = condition.unwrap_or(0);
        let mut spans = vec![
            Span::styled(format!("{glyph} {}", app.scenario().name), style),
            Span::raw("  "),
            Span::styled(
                format!("{} {}", theme.compared_glyph(c), other.name()),
                theme.compared_series(c),
            ),
        ];
        if let Some(note) = &theirs_note {
            spans.push(Span::styled(format!("  ({note})"), theme.dim()));
        }
        frame_line(buf, inner, spans);
    }
    let their_glyph = condition.map_or('*', |c| theme.compared_glyph(c));
    let their_style = condition.map_or(theme.dim(), |c| theme.compared_series(c));
    let mut raster = Raster::new(plot.width, strip, !theme.ascii);
    let mut y = plot.y;
    for (k, ((label, values, activation), &h)) in strips.iter().zip(&heights).enumerate() {
        // The label's row above the graph: no label touches a curve.
        let title_y = y;
        let rect = Rect {
            y: y + 1,
            height: h - 1,
            ..plot
        };
        y += h;
        let reference = activation.then_some(1.0);
        let their_values = their_strips.as_ref().map(|s| &s[k].1);
        let scale = Scale::nice(
            values
                .iter()
                .chain(their_values.into_iter().flatten())
                .flatten()
                .copied()
                .chain(reference),
            5,
        );
        raster = Raster::new(rect.width, rect.height, !theme.ascii);
        if let (Some(points), Some(values)) = (theirs, their_values) {
            draw_sweep(
                &mut raster,
                points,
                values,
                &scale,
                their_glyph,
                their_style,
                true,
            );
        }
        draw_sweep(&mut raster, points, values, &scale, glyph, style, false);
        // 1 × MIF as a dashed line under the curves, named on the label's
        // row (never among the curves).
        let one_mif = reference.filter(|v| scale.min < *v && *v < scale.max);
        if let Some(v) = one_mif {
            let row = raster.cell(0.0, scale.fraction(v)).1;
            for c in 0..rect.width {
                raster.underlay_cell(c, row, theme.dashed_horizontal(), theme.axis());
            }
        }
        raster.render(buf, rect);
        if let Some(f) = current {
            let (c, _) = raster.cell(f, 0.0);
            buf.set_style(
                Rect {
                    x: rect.x + c,
                    width: 1,
                    ..rect
                },
                theme.cursor(),
            );
        }
        for (v, row) in [(scale.max, 0), (scale.min, rect.height - 1)] {
            let text = format!("{:>w$}", scale.label(v), w = gutter as usize - 1);
            buf.set_string(inner.x, rect.y + row, text, theme.axis());
        }
        let at_current = |points: &[TradeOffPoint], values: &[Option<f64>]| {
            current
                .and_then(|f| points.iter().position(|p| (p.fraction - f).abs() < 1e-9))
                .and_then(|i| values.get(i).copied().flatten())
        };
        let show = crate::format::compact;
        let here = at_current(points, values);
        let there = theirs.zip(their_values).and_then(|(p, v)| at_current(p, v));
        let reading = match (here, there) {
            (Some(v), Some(w)) => format!(": {} vs {}", show(v), show(w)),
            (Some(v), None) => format!(": {}", show(v)),
            (None, Some(w)) => format!(": — vs {}", show(w)),
            (None, None) => String::new(),
        };
        // The longest label that fits with its reading (see `labels`).
        let forms: Vec<String> = label.iter().map(|l| format!("{l}{reading}")).collect();
        let room = inner.width.saturating_sub(1) as usize;
        let text = super::labels::fit(&forms, room);
        let used = super::labels::width(&text);
        buf.set_stringn(inner.x + 1, title_y, &text, room, theme.bold());
        if one_mif.is_some() {
            let key = format!("{} {}", theme.dashed_horizontal(), theme.mif_label());
            let n = super::labels::width(&key);
            if used + 2 + n <= room {
                let x = inner.x + inner.width - n as u16 - 1;
                buf.set_string(x, title_y, key, theme.axis());
            }
        }
    }
    let axis = Rect {
        y: plot.y + heights.iter().sum::<u16>(),
        height: 1,
        ..plot
    };
    let mut text = vec![' '; axis.width as usize];
    // The current fraction's column: a label it would touch is left out.
    let marked = current.map(|f| raster.cell(f, 0.0).0 as usize);
    for pct in (0..=100).step_by(20) {
        let label = pct.to_string();
        let (c, _) = raster.cell(pct as f64 / 100.0, 0.0);
        let x = (c as usize)
            .saturating_sub(label.len() / 2)
            .min(text.len().saturating_sub(label.len()));
        if marked.is_some_and(|m| m + 1 >= x && m <= x + label.len()) {
            continue;
        }
        for (k, ch) in label.chars().enumerate() {
            text[x + k] = ch;
        }
    }
    buf.set_string(
        axis.x,
        axis.y,
        text.into_iter().collect::<String>(),
        theme.axis(),
    );
    // The current fraction's place on the axis, for a frame read without its
    // styles.
    if let Some(f) = current {
        let (c, _) = raster.cell(f, 0.0);
        buf.set_string(axis.x + c, axis.y, theme.cursor_mark(), theme.cursor());
    }
    // The axis' title: what the fraction is.
    let forms = [
        format!("{name}'s fraction: the share of the extra ATT it aims to take back (%)"),
        "fraction of the extra ATT aimed at (%)".to_string(),
        "fraction (%)".to_string(),
    ];
    let title = super::labels::fit(&forms, plot.width as usize);
    let x = plot.x
        + (plot
            .width
            .saturating_sub(super::labels::width(&title) as u16))
            / 2;
    buf.set_string(x, axis.y + 1, title, theme.axis());
}

/// A sweep's strips: each one's label, its values, and whether it is an
/// activation (its axis then reaches 1 × MIF, drawn as a reference line).
fn strips_of(points: &[TradeOffPoint]) -> Vec<(Vec<String>, Vec<Option<f64>>, bool)> {
    COSTS
        .iter()
        .enumerate()
        .map(|(k, key)| {
            let o = outputs::find(key).expect("a catalogue output");
            (
                vec![
                    format!("peak {}", o.label_with_unit()),
                    format!("peak {}", o.short_with_unit()),
                ],
                points.iter().map(|p| p.peaks[k].map(|p| p.value)).collect(),
                o.unit == "MIF",
            )
        })
        .chain([
            (
                vec!["extra ATT taken back (%)".to_string()],
                points.iter().map(|p| p.att_reduction_pct).collect(),
                false,
            ),
            // Why the peaks above jump: they leave out the samples that do
            // not reach their target, and these change with the fraction.
            (
                vec![
                    format!(
                        "targets missed (of {})",
                        points.first().map_or(0, |p| p.targets)
                    ),
                    "targets missed".to_string(),
                ],
                points.iter().map(|p| Some(p.unreachable as f64)).collect(),
                false,
            ),
        ])
        .collect()
}

/// One sweep's line in a strip (dashed for the compared knee's).
fn draw_sweep(
    raster: &mut Raster,
    points: &[TradeOffPoint],
    values: &[Option<f64>],
    scale: &Scale,
    glyph: char,
    style: Style,
    dashed: bool,
) {
    let at = |p: &TradeOffPoint, v: f64| (p.fraction, scale.fraction(v));
    let mut step = 0;
    for (i, p) in points.iter().enumerate() {
        let Some(v) = values.get(i).copied().flatten() else {
            continue;
        };
        let prev = i.checked_sub(1).and_then(|k| values[k]);
        match (values.get(i + 1).copied().flatten(), points.get(i + 1)) {
            (Some(next), Some(q)) if dashed => {
                raster.dashed_line(at(p, v), at(q, next), glyph, style, &mut step)
            }
            (Some(next), Some(q)) => raster.line(at(p, v), at(q, next), glyph, style),
            // A lone point between gaps is a dot of its own.
            _ if prev.is_none() => raster.mark(at(p, v), glyph, style),
            _ => {}
        }
    }
}

/// A line of spans at the top of `area`.
fn frame_line(buf: &mut ratatui::buffer::Buffer, area: Rect, spans: Vec<Span<'static>>) {
    use ratatui::widgets::Widget;
    Paragraph::new(Line::from(spans)).render(Rect { height: 1, ..area }, buf);
}
