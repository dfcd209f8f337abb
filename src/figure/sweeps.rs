//! Figures over something else than the gait cycle: the compensation
//! trade-off (a cost's peak against the fraction compensated, 0–100 %) and
//! a sweep (an output's peak against a swept scenario value), one curve per
//! condition or knee. A point whose peak is over fewer samples than the
//! cycle's (some unreachable or infeasible) is drawn, being a peak, and
//! marked under the axis; a point where nothing solved is a gap.

use super::curves::{Curve, Figure};
use crate::outputs::Output;
use crate::scenario::Scenario;
use crate::solver::Status;
use crate::study::StudyResult;
use crate::summary::peak;
use crate::tradeoff::{COSTS, TradeOffPoint};

/// What the marks under a peak's point mean.
const PEAK_MARKS: &str = "! × under a point: some samples unreachable, infeasible";

/// What a trade-off figure draws: one of the trade-off's costs, or the
/// share of the extra ATT taken back.
#[derive(Debug, Clone)]
pub enum TradeOffOutput {
    /// The index of the cost in [`COSTS`], in the output's unit.
    Cost(usize, Output),
    AttTakenBack,
}

/// The key of the ATT taken back, for `--output`.
pub const ATT_TAKEN_BACK: &str = "att_taken_back_pct";

impl TradeOffOutput {
    /// `--output KEY` of a trade-off: a cost ([`COSTS`], in `output`'s
    /// units) or the ATT taken back.
    pub fn new(output: &Output) -> Option<Self> {
        if output.key == ATT_TAKEN_BACK {
            return Some(Self::AttTakenBack);
        }
        COSTS
            .iter()
            .position(|k| output.is(k))
            .map(|i| Self::Cost(i, output.clone()))
    }

    fn title(&self) -> String {
        match self {
            Self::Cost(_, o) => format!("peak {}", o.label_with_unit()),
            Self::AttTakenBack => "extra ATT taken back (%)".into(),
        }
    }

    fn value(&self, p: &TradeOffPoint) -> Option<f64> {
        match self {
            Self::Cost(i, o) => p.peaks[*i].map(|k| o.from_catalogue_unit(k.value)),
            Self::AttTakenBack => p.att_reduction_pct,
        }
    }
}

/// A trade-off's curve: each fraction's value, marked where some target of
/// the window was unreachable.
fn trade_off_curve(
    name: String,
    look: usize,
    compared: bool,
    points: &[TradeOffPoint],
    what: &TradeOffOutput,
) -> Curve {
    Curve {
        name,
        look,
        compared,
        x: points.iter().map(|p| p.fraction * 100.0).collect(),
        values: points.iter().map(|p| what.value(p)).collect(),
        marks: points
            .iter()
            .map(|p| (p.unreachable > 0).then_some('!'))
            .collect(),
    }
}

/// The trade-off of `condition` (its name and its place in the scenario,
/// which gives its look as in the cycle's figures) of one knee (`name` its
/// scenario's), and of a second knee's where given (the same look, drawn
/// as a second knee's is).
pub fn trade_off(
    (condition, look): (&str, usize),
    knee: (&str, &[TradeOffPoint]),
    compared: Option<(&str, &[TradeOffPoint])>,
    what: &TradeOffOutput,
) -> Figure {
    let named = |knee: &str| {
        if compared.is_some() {
            format!("{condition} ({knee})")
        } else {
            condition.to_string()
        }
    };
    let mut curves = vec![trade_off_curve(named(knee.0), look, false, knee.1, what)];
    if let Some((other, points)) = compared {
        curves.push(trade_off_curve(named(other), look, true, points, what));
    }
    Figure {
        x_title: format!("compensation of {condition} (% of the extra ATT)"),
        x_range: (0.0, 100.0),
        y_title: what.title(),
        reference: matches!(what, TradeOffOutput::Cost(_, o) if o.unit == "MIF").then_some(1.0),
        toe_off_pct: None,
        window_pct: None,
        curves,
        published: Vec::new(),
        mark_note: Some("! some targets of the window unreachable".into()),
    }
}

/// One sweep point's results for a figure: each condition's peak of
/// `output` over its solved samples, and its mark (`×` where a sample was
/// infeasible, else `!` where one was unreachable).
pub fn sweep_point(
    study: &StudyResult,
    output: &Output,
    conditions: &[usize],
) -> Vec<(Option<f64>, Option<char>)> {
    conditions
        .iter()
        .map(|&i| {
            let samples = &study.conditions[i].samples;
            let has = |s: Status| samples.iter().any(|x| x.status == s);
            let mark = if has(Status::Infeasible) {
                Some('×')
            } else if has(Status::Unreachable) {
                Some('!')
            } else {
                None
            };
            (peak(output, samples).map(|p| p.value), mark)
        })
        .collect()
}

/// A sweep's figure: for each condition of `scenario` in `conditions`, the
/// peak of `output` at each value of the swept path (`x_title`), from
/// [`sweep_point`]'s results, one per value.
pub fn sweep(
    scenario: &Scenario,
    conditions: &[usize],
    output: &Output,
    x_title: &str,
    xs: &[f64],
    results: &[Vec<(Option<f64>, Option<char>)>],
) -> Figure {
    let curves = conditions
        .iter()
        .enumerate()
        .map(|(k, &i)| Curve {
            name: scenario.conditions[i].name.clone(),
            look: i,
            compared: false,
            x: xs.to_vec(),
            values: results.iter().map(|r| r[k].0).collect(),
            marks: results.iter().map(|r| r[k].1).collect(),
        })
        .collect();
    let (lo, hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    Figure {
        x_title: x_title.to_string(),
        x_range: if hi > lo {
            (lo, hi)
        } else {
            (lo - 0.5, lo + 0.5)
        },
        y_title: format!("peak {}", output.label_with_unit()),
        reference: (output.unit == "MIF").then_some(1.0),
        toe_off_pct: None,
        window_pct: None,
        curves,
        published: Vec::new(),
        mark_note: Some(PEAK_MARKS.into()),
    }
}
