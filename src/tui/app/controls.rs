//! The editable controls: what each changes (a number of the scenario by its
//! dotted path, or a ligament cut), its steps and bounds, and where a step
//! lands: on the step's grid, within the bounds, never a refused value.

use crate::ligament::Ligament;

/// An editable control.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Which condition is selected.
    Condition,
    /// The compensated condition's fraction.
    Compensation,
    WindowStart,
    WindowEnd,
    /// The normal activation's peak A0, where it peaks t0, its width w.
    Peak,
    PeakPct,
    Width,
    Slope,
    /// A cut applied to every condition.
    Ligament(Ligament),
}

/// The groups the controls are shown in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    Study,
    Compensation,
    NormalActivation,
    Knee,
}

impl Group {
    pub fn title(self) -> &'static str {
        match self {
            Group::Study => "study",
            Group::Compensation => "compensation",
            Group::NormalActivation => "normal activation",
            Group::Knee => "knee (every condition)",
        }
    }
}

/// A number a control edits: small and big steps, bounds, and how it shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumberSpec {
    pub small: f64,
    pub big: f64,
    pub min: f64,
    pub max: f64,
    /// Shown as value × `scale` with `decimals` and `unit` (a fraction as %).
    pub scale: f64,
    pub decimals: usize,
    pub unit: &'static str,
}

impl NumberSpec {
    /// The value one step from `v`, on the small step's grid and within the
    /// bounds (`lo`, `hi` narrow them, for a window's ends).
    pub fn step(&self, v: f64, up: bool, big: bool, lo: f64, hi: f64) -> f64 {
        let step = if big { self.big } else { self.small };
        let moved = v + if up { step } else { -step };
        let on_grid = (moved / self.small).round() * self.small;
        let clamped = on_grid.clamp(self.min.max(lo), self.max.min(hi));
        // Written with the grid's digits: 3, not 3.0000000000000013.
        let digits = decimals_of(self.small);
        format!("{clamped:.digits$}").parse().unwrap_or(clamped)
    }

    /// A value without its unit, as `(was 60)` shows it.
    pub fn show_bare(&self, v: f64) -> String {
        crate::format::fixed(v * self.scale, self.decimals)
    }

    /// A change from `a` to `b`: `60 → 61 %`, `8.0 → 10.0°`.
    pub fn show_change(&self, a: f64, b: f64) -> String {
        let to = self.show(b);
        let unit = to.strip_prefix(&self.show_bare(b)).unwrap_or("");
        format!("{} → {}{unit}", self.show_bare(a), self.show_bare(b))
    }

    pub fn show(&self, v: f64) -> String {
        let text = crate::format::fixed(v * self.scale, self.decimals);
        match self.unit {
            "°" => format!("{text}°"),
            unit => format!("{text} {unit}"),
        }
    }
}

/// The decimals a step needs (0.05 → 2, 0.5 → 1, 10 → 0).
fn decimals_of(step: f64) -> usize {
    (0..10)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-9
        })
        .unwrap_or(10)
}

impl Control {
    /// Every control, in the order shown.
    pub fn all() -> Vec<Control> {
        let mut all = vec![
            Control::Condition,
            Control::Compensation,
            Control::WindowStart,
            Control::WindowEnd,
            Control::Peak,
            Control::PeakPct,
            Control::Width,
            Control::Slope,
        ];
        all.extend(Ligament::ALL.map(Control::Ligament));
        all
    }

    pub fn group(self) -> Group {
        match self {
            Control::Condition => Group::Study,
            Control::Compensation | Control::WindowStart | Control::WindowEnd => {
                Group::Compensation
            }
            Control::Peak | Control::PeakPct | Control::Width => Group::NormalActivation,
            Control::Slope | Control::Ligament(_) => Group::Knee,
        }
    }

    pub fn label(self) -> String {
        match self {
            Control::Condition => "condition".into(),
            Control::Compensation => "fraction".into(),
            Control::WindowStart => "window start".into(),
            Control::WindowEnd => "window end".into(),
            Control::Peak => "peak A0".into(),
            Control::PeakPct => "at t0".into(),
            Control::Width => "width w".into(),
            Control::Slope => "plateau slope".into(),
            Control::Ligament(l) => l.label().into(),
        }
    }

    /// The range of the number it edits, in words: `0 % to 100 %`.
    pub fn range(self) -> Option<String> {
        self.number()
            .map(|s| format!("{} to {}", s.show(s.min), s.show(s.max)))
    }

    /// The number this control edits, where it edits one.
    pub fn number(self) -> Option<NumberSpec> {
        let spec = |small, big, min, max, scale, decimals, unit| NumberSpec {
            small,
            big,
            min,
            max,
            scale,
            decimals,
            unit,
        };
        Some(match self {
            Control::Compensation => spec(0.05, 0.25, 0.0, 1.0, 100.0, 0, "%"),
            Control::WindowStart | Control::WindowEnd => spec(1.0, 10.0, 0.0, 100.0, 1.0, 0, "%"),
            Control::Peak => spec(0.05, 0.25, 0.0, 3.0, 1.0, 2, "MIF"),
            Control::PeakPct => spec(1.0, 10.0, 0.0, 100.0, 1.0, 0, "%"),
            Control::Width => spec(1.0, 10.0, 1.0, 500.0, 1.0, 0, "%"),
            Control::Slope => spec(0.5, 2.0, -30.0, 30.0, 1.0, 1, "°"),
            Control::Condition | Control::Ligament(_) => return None,
        })
    }

    /// The dotted path of a number the whole scenario shares.
    pub fn scenario_path(self) -> Option<&'static str> {
        Some(match self {
            Control::Peak => "activation.normal.peak",
            Control::PeakPct => "activation.normal.peak-pct",
            Control::Width => "activation.normal.width-pct",
            Control::Slope => "plateau.slope-deg",
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_land_on_the_grid_and_clamp() {
        let a0 = Control::Peak.number().unwrap();
        assert_eq!(a0.step(2.9, true, true, f64::MIN, f64::MAX), 3.0);
        assert_eq!(a0.step(3.0, true, true, f64::MIN, f64::MAX), 3.0);
        assert_eq!(a0.step(0.6, true, false, f64::MIN, f64::MAX), 0.65);
        let w = Control::Width.number().unwrap();
        assert_eq!(w.step(33.834, true, false, f64::MIN, f64::MAX), 35.0);
        let t0 = Control::PeakPct.number().unwrap();
        assert_eq!(t0.step(96.0, true, true, f64::MIN, f64::MAX), 100.0);
        let start = Control::WindowStart.number().unwrap();
        assert_eq!(
            start.step(57.0, true, true, 0.0, 60.0),
            60.0,
            "not past the end"
        );
        assert_eq!(a0.show(0.6), "0.60 MIF");
        assert_eq!(Control::Compensation.number().unwrap().show(0.5), "50 %");
        assert_eq!(Control::Slope.number().unwrap().show(8.0), "8.0°");
        assert_eq!(start.show_change(60.0, 61.0), "60 → 61 %");
        assert_eq!(
            Control::Slope.number().unwrap().show_change(8.0, 10.0),
            "8.0 → 10.0°"
        );
    }
}
