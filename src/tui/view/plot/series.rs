//! The plot's series: one curve over the cycle per shown condition (or per
//! ligament, or the minimum activation), with its glyph and colour, the
//! values drawn (solved samples only), why the others are not drawn, and the
//! compensation targets; and the compensation window they share. While
//! comparing, the compared knee's curve of a condition (by name) is drawn
//! with it, in the condition's colour dimmed, its glyph hollow, its line
//! dashed; its own samples' % of cycle place it, whatever their number.

use ratatui::style::Style;

use crate::ligament::Ligament;
use crate::solver::Status;
use crate::tui::app::{App, PlotKind, PlotMode};
use crate::tui::theme::Theme;

/// What a series is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    Condition(usize),
    Ligament(Ligament),
    /// A condition's minimum hamstring activation.
    Minimum(usize),
    /// The compared knee's curve drawn with the edited knee's condition
    /// `condition`: its own condition `theirs`.
    Compared {
        condition: usize,
        theirs: usize,
    },
}

impl SeriesKind {
    /// The edited knee's condition a series belongs with, if any.
    pub fn condition(self) -> Option<usize> {
        match self {
            SeriesKind::Condition(i)
            | SeriesKind::Minimum(i)
            | SeriesKind::Compared { condition: i, .. } => Some(i),
            SeriesKind::Ligament(_) => None,
        }
    }

    pub fn is_compared(self) -> bool {
        matches!(self, SeriesKind::Compared { .. })
    }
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
                glyph: theme.ligament_glyph(l),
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
    // The compared knee's curves first, under the edited knee's.
    if let Some(other) = app.comparison() {
        let theirs_baseline =
            baseline.and_then(|b| other.condition_named(&app.scenario().conditions[b].name));
        for &i in &shown {
            if baseline == Some(i) {
                continue;
            }
            let Some(j) = app.compared_shown(i) else {
                continue;
            };
            let study = other.study();
            let c = &study.conditions[j];
            let value_of = |j: usize, k: usize| -> Option<f64> {
                let s = study.conditions[j].samples.get(k)?;
                (s.status == Status::Solved)
                    .then(|| output.value(s))
                    .flatten()
            };
            // A difference needs the compared knee's own baseline.
            if baseline.is_some() && theirs_baseline.is_none() {
                continue;
            }
            let values = (0..c.samples.len())
                .map(|k| match theirs_baseline {
                    Some(b) => Some(value_of(j, k)? - value_of(b, k)?),
                    None => value_of(j, k),
                })
                .collect();
            out.push(Series {
                kind: SeriesKind::Compared {
                    condition: i,
                    theirs: j,
                },
                label: other.scenario().conditions[j].name.clone(),
                glyph: theme.compared_glyph(i),
                style: theme.compared_series(i),
                pct: c.samples.iter().map(|s| s.pct).collect(),
                values,
                unsolved: unsolved(&c.samples),
                targets: vec![None; c.samples.len()],
            });
        }
    }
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
                glyph: theme.minimum_glyph(),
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

/// The series in strips: one strip per series, the compared knee's curve
/// in the strip of its condition.
pub fn strips(series: &[Series]) -> Vec<Vec<&Series>> {
    let mut out: Vec<Vec<&Series>> = Vec::new();
    let mut keys: Vec<SeriesKind> = Vec::new();
    for s in series.iter().filter(|s| !s.kind.is_compared()) {
        out.push(vec![s]);
        keys.push(s.kind);
    }
    for s in series.iter().filter(|s| s.kind.is_compared()) {
        let home = keys.iter().position(|k| {
            matches!(k, SeriesKind::Condition(_)) && k.condition() == s.kind.condition()
        });
        match home {
            // Under the edited knee's curve, which is drawn last.
            Some(k) => out[k].insert(0, s),
            None => out.push(vec![s]),
        }
    }
    out
}

pub fn unsolved(samples: &[crate::solver::SampleSolution]) -> Vec<Option<Status>> {
    samples
        .iter()
        .map(|s| (s.status != Status::Solved).then_some(s.status))
        .collect()
}

/// The compensation window of the shown compensated conditions, if any.
pub fn window(app: &App) -> Option<(f64, f64)> {
    app.shown_conditions()
        .into_iter()
        .filter_map(|i| match &app.scenario().conditions[i].rule {
            crate::study::ActivationRule::Compensate(c) => Some(c.window_pct),
            _ => None,
        })
        .next()
}
