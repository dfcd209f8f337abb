//! Axes a room can read: bounds and ticks on round values (1, 2 or 5 × 10ⁿ),
//! always including zero, and tick labels without a `-0`.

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
        crate::outputs::fixed(v, decimals)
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
    crate::report::round_significant(v, 11)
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
