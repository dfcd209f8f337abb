//! The compensation trade-off: for one compensated condition, its fraction
//! from 0 to 100 % against what it costs (the peak hamstring and quadriceps
//! activations, the peak TF and PF contact forces) and what it buys (the
//! share of the extra ATT taken back), in strips on a shared axis, with the
//! current fraction marked.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::widgets::Paragraph;

use super::axes::Scale;
use super::frame::pane;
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
    let long = format!(
        "trade-off of {name}: the share of the extra ATT it aims to take back, 0 to 100 % (← → change it, t closes)"
    );
    let title = if long.chars().count() + 6 <= area.width as usize {
        long
    } else {
        format!("trade-off of {name}, 0–100 % (← → t)")
    };
    let block = pane(title, app.focus() == crate::tui::app::Focus::Plot, theme);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let points = match body {
        Ok(p) => p,
        Err(text) => {
            frame.render_widget(Paragraph::new(text).style(theme.dim()), inner);
            return;
        }
    };
    let current = condition.and_then(|c| match &app.scenario().conditions[c].rule {
        ActivationRule::Compensate(comp) => Some(comp.fraction),
        _ => None,
    });
    let strips: Vec<(String, Vec<Option<f64>>)> = COSTS
        .iter()
        .enumerate()
        .map(|(k, key)| {
            let o = outputs::find(key).expect("a catalogue output");
            (
                format!("peak {}", o.label_with_unit()),
                points.iter().map(|p| p.peaks[k].map(|p| p.value)).collect(),
            )
        })
        .chain([
            (
                "extra ATT taken back (%)".to_string(),
                points.iter().map(|p| p.att_reduction_pct).collect(),
            ),
            // Why the peaks above jump: they leave out the samples that do
            // not reach their target, and these change with the fraction.
            (
                format!(
                    "targets missed (of {})",
                    points.first().map_or(0, |p| p.targets)
                ),
                points.iter().map(|p| Some(p.unreachable as f64)).collect(),
            ),
        ])
        .collect();
    let rows = inner.height.saturating_sub(1);
    let strip = rows / strips.len() as u16;
    if strip < 2 || inner.width < 30 {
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
        ..inner
    };
    let buf = frame.buffer_mut();
    let glyph = condition.map_or('*', |c| theme.glyph(c));
    let style = condition.map_or(theme.text(), |c| theme.series(c));
    let mut raster = Raster::new(plot.width, strip, !theme.ascii);
    for (k, (label, values)) in strips.iter().enumerate() {
        let rect = Rect {
            y: inner.y + k as u16 * strip,
            height: strip,
            ..plot
        };
        let scale = Scale::nice(values.iter().flatten().copied(), 5);
        raster = Raster::new(rect.width, rect.height, !theme.ascii);
        let at = |p: &TradeOffPoint, v: f64| (p.fraction, scale.fraction(v));
        for (i, p) in points.iter().enumerate() {
            let Some(v) = values[i] else { continue };
            let prev = i.checked_sub(1).and_then(|k| values[k]);
            match values.get(i + 1).copied().flatten() {
                Some(next) => raster.line(at(p, v), at(&points[i + 1], next), glyph, style),
                // A lone point between gaps is a dot of its own.
                None if prev.is_none() => raster.mark(at(p, v), glyph, style),
                None => {}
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
        let here = current
            .and_then(|f| points.iter().position(|p| (p.fraction - f).abs() < 1e-9))
            .and_then(|i| values[i]);
        let reading = here.map_or(String::new(), |v| {
            format!(
                ": {}",
                // Counts and large values whole, small ones to two decimals.
                crate::outputs::fixed(
                    v,
                    if v.fract() == 0.0 || v.abs() >= 10.0 {
                        0
                    } else {
                        2
                    }
                )
            )
        });
        buf.set_string(
            rect.x + 1,
            rect.y,
            format!("{label}{reading}"),
            theme.bold(),
        );
    }
    let axis = Rect {
        y: inner.y + strips.len() as u16 * strip,
        height: 1,
        ..plot
    };
    let mut text = vec![' '; axis.width as usize];
    for pct in (0..=100).step_by(20) {
        let label = pct.to_string();
        let (c, _) = raster.cell(pct as f64 / 100.0, 0.0);
        let x = (c as usize)
            .saturating_sub(label.len() / 2)
            .min(text.len().saturating_sub(label.len()));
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
        let mark = if theme.ascii { "^" } else { "↑" };
        buf.set_string(axis.x + c, axis.y, mark, theme.cursor());
    }
}
