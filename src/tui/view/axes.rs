//! Axes a room can read: bounds and ticks on round values (1, 2 or 5 × 10ⁿ),
//! always including zero, and tick labels without a `-0`; the labels drawn
//! beside a surface and under it, with the cursor's mark and the gait's
//! phases.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use super::raster::Raster;
use crate::tui::theme::Theme;

/// An axis: its bounds and its ticks, all on multiples of `step`.
#[derive(Debug, Clone, PartialEq)]
pub struct Scale {
    pub min: f64,
    pub max: f64,
    pub step: f64,
    pub ticks: Vec<f64>,
}

impl Scale {
    /// Round bounds around `values` and zero, with at most `max_ticks`
    /// ticks (at least 3: an axis through zero has a tick on each side).
    pub fn nice(values: impl IntoIterator<Item = f64>, max_ticks: usize) -> Self {
        let (mut lo, mut hi) = values
            .into_iter()
            .filter(|v| v.is_finite())
            .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if hi - lo < 1e-12 {
            hi = lo + 1.0;
        }
        let max_ticks = max_ticks.max(3);
        let mut step = nice_step((hi - lo) / (max_ticks - 1) as f64);
        loop {
            let (min, max) = ((lo / step).floor() * step, (hi / step).ceil() * step);
            let n = ((max - min) / step).round() as usize + 1;
            if n <= max_ticks {
                let ticks = (0..n).map(|k| tidy(min + k as f64 * step)).collect();
                lo = tidy(min);
                hi = tidy(max);
                return Self {
                    min: lo,
                    max: hi,
                    step,
                    ticks,
                };
            }
            step = nice_step(step * 1.01);
        }
    }

    /// A value's place along the axis, 0 at `min` and 1 at `max`.
    pub fn fraction(&self, v: f64) -> f64 {
        (v - self.min) / (self.max - self.min)
    }

    /// A tick's label, with as many decimals as the step needs.
    pub fn label(&self, v: f64) -> String {
        let decimals = if self.step >= 1.0 {
            0
        } else {
            (-self.step.log10()).ceil() as usize
        };
        crate::format::fixed(v, decimals)
    }
}

/// The smallest of 1, 2, 5 × 10ⁿ at or above `raw`.
fn nice_step(raw: f64) -> f64 {
    let raw = raw.max(1e-12);
    let magnitude = 10f64.powf(raw.log10().floor());
    let m = raw / magnitude;
    let nice = if m <= 1.0 + 1e-9 {
        1.0
    } else if m <= 2.0 + 1e-9 {
        2.0
    } else if m <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    tidy(nice * magnitude)
}

/// `v` without the last-bit noise of a multiple of a step.
fn tidy(v: f64) -> f64 {
    crate::format::round_significant(v, 11)
}

/// Tick labels left of the surface, on the rows where the ticks fall.
pub fn y_labels(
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
        let tick = theme.tick();
        buf.set_string(
            rect.x - gutter,
            rect.y + row,
            format!("{label}{tick}"),
            theme.axis(),
        );
    }
}

/// % of cycle every 10 (or 20 where narrow), each under its column, and
/// the cursor's `↑` in its own column: a label it would touch is left out
/// rather than overwritten (`2↑`).
pub fn x_labels(buf: &mut Buffer, rect: Rect, raster: &Raster, cursor: Option<f64>, theme: &Theme) {
    let every = if rect.width >= 50 { 10 } else { 20 };
    let cursor = cursor.map(|pct| column(raster, pct) as i32);
    for pct in (0..=100).step_by(every) {
        let label = pct.to_string();
        let col = column(raster, pct as f64) as i32;
        let w = label.len() as i32;
        let x = (col - w / 2).clamp(0, rect.width as i32 - w);
        if cursor.is_some_and(|c| x - 1 <= c && c <= x + w) {
            continue;
        }
        buf.set_string(rect.x + x as u16, rect.y, &label, theme.axis());
    }
    if let Some(c) = cursor {
        buf.set_string(
            rect.x + c as u16,
            rect.y,
            theme.cursor_mark(),
            theme.cursor(),
        );
    }
}

/// The column of a % of cycle on a surface.
fn column(raster: &Raster, pct: f64) -> u16 {
    raster.cell(pct / 100.0, 0.0).0
}

/// Stance and swing, toe-off, and the compensation window (`window`, in %
/// of cycle), under the axis; each word whole where it fits, the longest
/// form first (`toe-off · swing`, `swing`), never over another.
pub fn phases(
    buf: &mut Buffer,
    rect: Rect,
    raster: &Raster,
    toe_off: Option<f64>,
    window: Option<(f64, f64)>,
    theme: &Theme,
) {
    let w = rect.width as usize;
    let mut row: Vec<char> = vec![theme.axis_line(); w];
    let toe_off = toe_off.map(|t| column(raster, t) as usize);
    if let Some((start, end)) = window {
        let (a, b) = (column(raster, start) as usize, column(raster, end) as usize);
        for c in row.iter_mut().take(b.min(w - 1) + 1).skip(a) {
            *c = theme.window_line();
        }
    }
    if let Some(t) = toe_off.filter(|t| *t < w) {
        row[t] = theme.dashed_vertical();
    }
    let mut put = |at: usize, text: &str| {
        for (k, ch) in text.chars().enumerate() {
            if at + k < w {
                row[at + k] = ch;
            }
        }
    };
    // From the right: the window's key, then toe-off, then stance, each
    // ending before the next begins.
    let mut free_until = w;
    if window.is_some() {
        let label = format!(" {} window ", theme.window_line());
        let forms = [label.as_str(), " window "];
        if let Some(f) = forms.iter().find(|f| f.chars().count() + 8 <= w) {
            let at = w - f.chars().count();
            put(at, f);
            free_until = at;
        }
    }
    if let Some(t) = toe_off {
        let swing = if theme.ascii {
            " toe-off . swing "
        } else {
            " toe-off · swing "
        };
        if let Some(f) = [swing, " swing "]
            .into_iter()
            .find(|f| t + 1 + f.chars().count() <= free_until)
        {
            put(t + 1, f);
        }
        free_until = free_until.min(t);
    }
    if " stance ".len() <= free_until {
        put(0, " stance ");
    }
    let text: String = row.into_iter().collect();
    buf.set_string(rect.x, rect.y, text, theme.axis());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_and_ticks_are_round() {
        let s = Scale::nice([1.7, 8.64], 6);
        assert_eq!((s.min, s.max, s.step), (0.0, 10.0, 2.0));
        assert_eq!(s.ticks, [0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let s = Scale::nice([-3.79, 8.64], 5);
        assert_eq!((s.min, s.max, s.step), (-5.0, 10.0, 5.0));
        assert!(s.ticks.contains(&0.0));
        let s = Scale::nice([0.0, 11_600.0], 4);
        assert_eq!((s.min, s.max), (0.0, 15_000.0));
        assert_eq!(s.label(5000.0), "5000");
        // Through zero with the fewest ticks: one each side.
        let s = Scale::nice([-23.8, 100.0], 2);
        assert_eq!(s.ticks, [-100.0, 0.0, 100.0]);
        let s = Scale::nice([0.1, 0.62], 5);
        assert_eq!(s.ticks, [0.0, 0.2, 0.4, 0.6, 0.8]);
        assert_eq!(s.label(0.2), "0.2");
        assert!(!Scale::nice([-0.0001, 0.0], 3).label(-0.0).starts_with('-'));
        // Forces and activations never go below zero.
        assert_eq!(Scale::nice([1500.0, 4000.0], 5).min, 0.0);
    }
}
