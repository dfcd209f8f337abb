//! What a figure shows, in data: its curves (each a series of points, gaps
//! where a point has no value, marks where a sample or point did not solve),
//! the x axis, the phases and window, the published figures marked beside
//! the model's, and the look and size it is drawn at. Made from a study by
//! [`cycle`] and [`series`] (over the gait cycle), and by `figure::sweeps`
//! (over a compensation fraction or a swept parameter).

use crate::outputs::Output;
use crate::scenario::Scenario;
use crate::solver::Status;
use crate::study::{ActivationRule, StudyResult};

/// What a figure shows, in data: drawn by `figure::svg`, rasterised by
/// `figure::png`.
#[derive(Debug, Clone)]
pub struct Figure {
    /// The x axis: its title with its unit, and its range.
    pub x_title: String,
    pub x_range: (f64, f64),
    /// The y axis' title, with its unit: `anterior tibial translation (mm)`.
    pub y_title: String,
    /// A line at 1 × MIF on activation plots.
    pub reference: Option<f64>,
    /// % of cycle at toe-off, where the gait data mark it (cycle figures).
    pub toe_off_pct: Option<f64>,
    /// The compensation window of the first compensated condition shown.
    pub window_pct: Option<(f64, f64)>,
    pub curves: Vec<Curve>,
    /// Published figures drawn beside the model's curves.
    pub published: Vec<Published>,
    /// What the marks under the curves mean, for the legend
    /// (`! unreachable`), where they are not a cycle's samples'.
    pub mark_note: Option<String>,
}

/// One curve: its points' values where they have one, and a mark under
/// the axis where a point did not solve.
#[derive(Debug, Clone)]
pub struct Curve {
    /// `comp50`; with a second knee, each knee's named: `comp50 (paper)`,
    /// `comp50 (paper-gastrocnemius)`.
    pub name: String,
    /// Which look it takes (colour, mark, line style): by the condition's
    /// place in the first scenario, so that the same condition of two knees
    /// looks alike.
    pub look: usize,
    /// A second knee's curve: drawn thinner, its marks hollow.
    pub compared: bool,
    pub x: Vec<f64>,
    /// The value drawn at each point; `None` is a gap.
    pub values: Vec<Option<f64>>,
    /// A point's mark under the axis: `!` unreachable, `×` infeasible.
    pub marks: Vec<Option<char>>,
}

/// A published figure, drawn in its curve's colour with a mark of its own
/// (a diamond), labelled with its value.
#[derive(Debug, Clone, PartialEq)]
pub struct Published {
    /// The curve it belongs to (its index in [`Figure::curves`]).
    pub curve: usize,
    /// Its value as the label gives it (`12 mm`).
    pub label: String,
    pub kind: PublishedKind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PublishedKind {
    /// A value at a point of the cycle (a peak with its timing).
    Point { x: f64, y: f64 },
    /// A peak whose timing is not published: a dotted level over the
    /// window it is the peak of.
    Level { y: f64, window: (f64, f64) },
    /// Bounds the curve keeps on a window (`none needed 8–73 %`).
    Range {
        min: f64,
        max: f64,
        window: (f64, f64),
    },
}

impl Curve {
    /// The runs of consecutive points with a value: the pieces the curve is
    /// drawn in (a point without one is a gap).
    pub fn runs(&self) -> Vec<Vec<(f64, f64)>> {
        let mut runs = Vec::new();
        let mut run = Vec::new();
        for (x, v) in self.x.iter().zip(&self.values) {
            match v {
                Some(v) => run.push((*x, *v)),
                None if !run.is_empty() => runs.push(std::mem::take(&mut run)),
                None => {}
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
        runs
    }
}

/// A sample's mark where it did not solve.
pub fn status_mark(status: Status) -> Option<char> {
    match status {
        Status::Solved => None,
        Status::Unreachable => Some('!'),
        Status::Infeasible => Some('×'),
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

/// One curve of a cycle figure: an output of a condition (its index).
#[derive(Debug, Clone)]
pub struct Series {
    pub condition: usize,
    pub output: Output,
    /// Its name in the legend; `None` names it after its condition. Where
    /// every curve is one output of a condition, the second knee's curve is
    /// named after its own condition (it may be another: `comp50` drawn
    /// with an edited `comp70`).
    pub name: Option<String>,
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
    let series: Vec<Series> = conditions
        .iter()
        .map(|&condition| Series {
            condition,
            output: output.clone(),
            name: None,
        })
        .collect();
    let mut figure = self::series(scenario, study, &series, compared);
    figure.y_title = output.label_with_unit();
    figure
}

/// Curves over the cycle, each an output of a condition, in the y title of
/// the first (a figure of several outputs names its own); a second knee's
/// curves of the paired conditions after them (the same name, else the
/// condition it was edited from: `Condition::counterpart_in`). Each curve's look is its
/// condition's place in the first scenario where every curve is one output
/// of a condition, else its place in `series`.
pub fn series(
    scenario: &Scenario,
    study: &StudyResult,
    series: &[Series],
    compared: Option<(&Scenario, &StudyResult)>,
) -> Figure {
    // As the interface pairs them: by name, else by `edited-from`.
    let by_name = |i: usize| {
        let (other, _) = compared?;
        scenario.conditions[i].counterpart_in(&other.conditions)
    };
    paired(
        scenario,
        study,
        series,
        compared.map(|(s, r)| (s, r, &by_name as _)),
    )
}

/// A second knee's condition drawn with the first knee's condition `i`,
/// if it has one.
pub type Pairing<'a> = &'a dyn Fn(usize) -> Option<usize>;

/// As [`series`], the second knee's curves paired with the first's by
/// `pairing` (the interface pairs an edited condition with the one it was
/// edited from), and only where it gives one.
pub fn paired(
    scenario: &Scenario,
    study: &StudyResult,
    series: &[Series],
    compared: Option<(&Scenario, &StudyResult, Pairing<'_>)>,
) -> Figure {
    let two_knees = compared.is_some();
    let by_condition = series
        .windows(2)
        .all(|w| w[0].output.key == w[1].output.key);
    let curve = |s: &Scenario, r: &StudyResult, k: usize, i: usize, compared: bool| {
        let one = &series[k];
        let samples = &r.conditions[i].samples;
        let own = match &one.name {
            Some(name) if !(compared && by_condition) => name.clone(),
            _ => s.conditions[i].name.clone(),
        };
        Curve {
            // Two knees: each curve says whose it is.
            name: if two_knees {
                format!("{own} ({})", s.name)
            } else {
                own
            },
            // The same look as the first knee's curve it is drawn with.
            look: if by_condition { one.condition } else { k },
            compared,
            x: samples.iter().map(|x| x.pct).collect(),
            // Drawn only where the sample solved: an unreachable sample's
            // values are its lowest-ATT solution, not the condition's.
            values: samples
                .iter()
                .map(|x| {
                    (x.status == Status::Solved)
                        .then(|| one.output.value(x))
                        .flatten()
                })
                .collect(),
            marks: samples.iter().map(|x| status_mark(x.status)).collect(),
        }
    };
    let mut curves: Vec<Curve> = series
        .iter()
        .enumerate()
        .map(|(k, s)| curve(scenario, study, k, s.condition, false))
        .collect();
    if let Some((other, results, pairing)) = compared {
        for (k, s) in series.iter().enumerate() {
            if let Some(j) = pairing(s.condition) {
                curves.push(curve(other, results, k, j, true));
            }
        }
    }
    let window_pct = series
        .iter()
        .find_map(|s| match &scenario.conditions[s.condition].rule {
            ActivationRule::Compensate(c) => Some(c.window_pct),
            _ => None,
        });
    let first = series.first().map(|s| &s.output);
    Figure {
        x_title: "gait cycle (%)".into(),
        x_range: (0.0, 100.0),
        y_title: first.map(Output::label_with_unit).unwrap_or_default(),
        reference: first.and_then(|o| (o.unit == "MIF").then_some(1.0)),
        toe_off_pct: scenario.gait.toe_off_pct,
        window_pct,
        curves,
        published: Vec::new(),
        mark_note: None,
    }
}

/// Why a figure could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    #[error("cannot draw the figure: {0}")]
    Draw(String),
    #[error("nothing to draw: no curve shown has a solved point of this output")]
    Empty,
    #[error("the figure is too small for its text and legend")]
    TooSmall,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A curve breaks at every point without a value: no piece of it joins
    /// two points across one that has none.
    #[test]
    fn a_curve_breaks_where_a_point_has_no_value() {
        let c = Curve {
            name: "x".into(),
            look: 0,
            compared: false,
            x: vec![0.0, 1.0, 2.0, 3.0, 4.0],
            values: vec![Some(1.0), Some(2.0), None, Some(4.0), Some(5.0)],
            marks: vec![None, None, Some('!'), None, None],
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
        // An unsolved sample has no value drawn and its mark.
        for c in &f.curves {
            for (v, m) in c.values.iter().zip(&c.marks) {
                assert!(m.is_none() || v.is_none());
            }
        }
        let ham = crate::outputs::find("hamstring_activation").unwrap();
        assert_eq!(
            cycle(&scenario, &study, ham, &[0], None).reference,
            Some(1.0)
        );
    }
}
