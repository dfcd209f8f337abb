//! What a figure shows, in data: its curves (each condition's values where
//! its samples solved, gaps where they did not), the phases and window, and
//! the look and size it is drawn at; made from a study by [`cycle`].

use crate::outputs::Output;
use crate::scenario::Scenario;
use crate::solver::Status;
use crate::study::{ActivationRule, StudyResult};

/// What a figure shows, in data: drawn by `figure::svg`, rasterised by
/// `figure::png`.
#[derive(Debug, Clone)]
pub struct Figure {
    /// The y axis' title, with its unit: `anterior tibial translation (mm)`.
    pub y_title: String,
    /// A line at 1 × MIF on activation plots.
    pub reference: Option<f64>,
    /// % of cycle at toe-off, where the gait data mark it.
    pub toe_off_pct: Option<f64>,
    /// The compensation window of the first compensated condition shown.
    pub window_pct: Option<(f64, f64)>,
    pub curves: Vec<Curve>,
}

/// One condition's curve: its samples' values where they solved, and why not
/// where they did not.
#[derive(Debug, Clone)]
pub struct Curve {
    /// `comp50`; with a second knee, each knee's named: `comp50 (paper)`,
    /// `comp50 (paper-gastrocnemius)`.
    pub name: String,
    /// Which look it takes (colour, mark, line style), by the condition's
    /// place in the first scenario: the same condition of two knees looks
    /// alike.
    pub look: usize,
    /// A second knee's curve: drawn thinner, its marks hollow.
    pub compared: bool,
    pub pct: Vec<f64>,
    pub values: Vec<Option<f64>>,
    pub status: Vec<Status>,
}

impl Curve {
    /// The runs of consecutive solved samples: the pieces the curve is drawn
    /// in (a sample that did not solve is a gap).
    pub fn runs(&self) -> Vec<Vec<(f64, f64)>> {
        let mut runs = Vec::new();
        let mut run = Vec::new();
        for (k, v) in self.values.iter().enumerate() {
            match v {
                Some(v) if self.status[k] == Status::Solved => run.push((self.pct[k], *v)),
                _ if !run.is_empty() => runs.push(std::mem::take(&mut run)),
                _ => {}
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
        runs
    }
}

/// The look, size and type of a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// In pixels (SVG user units); the PNG is drawn at `scale` times this.
    pub width: u32,
    pub height: u32,
    /// The font's size in pixels.
    pub font: f64,
    /// Light ink on a dark ground (slides), else dark ink on white (print).
    pub dark: bool,
    /// Pixels of PNG per pixel of SVG (2 for a sharp slide).
    pub scale: f64,
}

impl Default for Style {
    /// A one-column journal figure: 1000 × 680 pixels at scale 2, 85 mm
    /// wide at 300 dpi, its 13 px text about 6 pt printed.
    fn default() -> Self {
        Style {
            width: 500,
            height: 340,
            font: 13.0,
            dark: false,
            scale: 2.0,
        }
    }
}

/// `output` over the cycle for `conditions` of `scenario` (indices), and,
/// where given, the same-named conditions of a second knee.
pub fn cycle(
    scenario: &Scenario,
    study: &StudyResult,
    output: &Output,
    conditions: &[usize],
    compared: Option<(&Scenario, &StudyResult)>,
) -> Figure {
    let two_knees = compared.is_some();
    let curve = |s: &Scenario, r: &StudyResult, i: usize, compared: bool| {
        let samples = &r.conditions[i].samples;
        Curve {
            // Two knees: each curve says whose it is.
            name: if two_knees {
                format!("{} ({})", s.conditions[i].name, s.name)
            } else {
                s.conditions[i].name.clone()
            },
            // The condition's place in the first scenario: a condition looks
            // the same in every figure of it, and in both knees.
            look: scenario
                .conditions
                .iter()
                .position(|c| c.name == s.conditions[i].name)
                .unwrap_or(i),
            compared,
            pct: samples.iter().map(|x| x.pct).collect(),
            values: samples.iter().map(|x| output.value(x)).collect(),
            status: samples.iter().map(|x| x.status).collect(),
        }
    };
    let mut curves: Vec<Curve> = conditions
        .iter()
        .map(|&i| curve(scenario, study, i, false))
        .collect();
    if let Some((other, results)) = compared {
        for &i in conditions {
            let name = &scenario.conditions[i].name;
            if let Some(j) = other.conditions.iter().position(|c| &c.name == name) {
                curves.push(curve(other, results, j, true));
            }
        }
    }
    let window_pct = conditions
        .iter()
        .find_map(|&i| match &scenario.conditions[i].rule {
            ActivationRule::Compensate(c) => Some(c.window_pct),
            _ => None,
        });
    Figure {
        y_title: output.label_with_unit(),
        reference: (output.unit == "MIF").then_some(1.0),
        toe_off_pct: scenario.gait.toe_off_pct,
        window_pct,
        curves,
    }
}

/// Why a figure could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    #[error("cannot draw the figure: {0}")]
    Draw(String),
    #[error("nothing to draw: no condition shown has a solved sample of this output")]
    Empty,
    #[error("the figure is too small for its text and legend")]
    TooSmall,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A curve breaks at every sample that did not solve: no piece of it
    /// joins two solved samples across one that did not.
    #[test]
    fn a_curve_breaks_where_a_sample_did_not_solve() {
        use Status::*;
        let c = Curve {
            name: "x".into(),
            look: 0,
            compared: false,
            pct: vec![0.0, 1.0, 2.0, 3.0, 4.0],
            values: vec![Some(1.0), Some(2.0), None, Some(4.0), Some(5.0)],
            status: vec![Solved, Solved, Unreachable, Solved, Solved],
        };
        assert_eq!(
            c.runs(),
            vec![vec![(0.0, 1.0), (1.0, 2.0)], vec![(3.0, 4.0), (4.0, 5.0)]]
        );
    }

    #[test]
    fn the_published_study_gives_one_curve_per_condition() {
        let scenario = Scenario::embedded();
        let study = scenario.run_study();
        let att = crate::outputs::find("att_mm").unwrap();
        let f = cycle(&scenario, &study, att, &[0, 1, 2, 3], None);
        assert_eq!(f.curves.len(), 4);
        assert_eq!(f.window_pct, Some((7.0, 60.0)));
        assert!(f.reference.is_none());
        let ham = crate::outputs::find("hamstring_activation").unwrap();
        assert_eq!(
            cycle(&scenario, &study, ham, &[0], None).reference,
            Some(1.0)
        );
    }
}
