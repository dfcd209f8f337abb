//! Calibration targets: published figures a fitted scenario should reproduce,
//! read from TOML (docs/model.md §10.1).
//!
//! A target names a condition of the study and an output column of `kneesim
//! solve`, and is one of:
//! - `peak`: the largest magnitude of the output over the solved samples of a
//!   window of the cycle;
//! - `peak-pct`: the % of cycle where that peak occurs;
//! - `at`: the output at a % of the cycle (the nearest sample);
//! - `range`: the output stays within `[min, max]` on every sample of a window.
//!
//! Its error is `(fitted − value) / scale` (scale defaults to `|value|`), or,
//! for a range, the fraction of the window's samples outside it.

use crate::error::Location;
use crate::outputs;
use crate::solver::{SampleSolution, Status};
use crate::study::StudyResult;
use crate::summary::{in_window, peak};

/// A set of targets, with the weights of the penalties a fit pays for
/// infeasible and unreachable samples.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetSet {
    pub name: String,
    pub description: String,
    /// Where the figures come from.
    pub source: String,
    /// Where the set was read from, for messages and comments.
    pub file: String,
    /// A target is met when `|error| ≤ tolerance`.
    pub tolerance: f64,
    pub penalties: Penalties,
    pub targets: Vec<Target>,
}

/// What a fit pays, per unit fraction, for samples that do not solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Penalties {
    /// Times the fraction of all samples of all conditions that are infeasible.
    pub infeasible: f64,
    /// Times the fraction of the compensation windows' samples that are
    /// unreachable.
    pub unreachable: f64,
}

/// One published figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    pub name: String,
    pub condition: String,
    /// An output column of `kneesim solve`.
    pub output: String,
    pub kind: TargetKind,
    pub unit: String,
    /// Newtons per unit of the target's figures: one body weight for a
    /// target in `BW` (set from the scenario's subject, see
    /// [`TargetSet::resolve_units`]), else 1.
    pub per_unit: f64,
    pub weight: f64,
    /// Where its `condition` is written, for the error when the scenario has
    /// no such condition.
    pub condition_location: Location,
    /// Where its `unit` is written (or its kind, where it has none).
    pub unit_location: Location,
}

/// A force target's unit that scales with the subject: body weights.
pub const BODY_WEIGHT_UNIT: &str = "BW";

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TargetKind {
    Peak {
        value: f64,
        scale: f64,
        window: (f64, f64),
    },
    PeakPct {
        value: f64,
        scale: f64,
        window: (f64, f64),
    },
    At {
        value: f64,
        scale: f64,
        pct: f64,
    },
    Range {
        min: f64,
        max: f64,
        window: (f64, f64),
    },
}

impl TargetKind {
    pub fn name(&self) -> &'static str {
        match self {
            Self::Peak { .. } => "peak",
            Self::PeakPct { .. } => "peak-pct",
            Self::At { .. } => "at",
            Self::Range { .. } => "range",
        }
    }
}

/// How a target fares on a study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetResult {
    /// The model's value (for a range, the sample value furthest outside it,
    /// or inside it if none is outside); `None` where no solved sample defines
    /// it.
    pub fitted: Option<f64>,
    /// For a range: how many of the window's samples are outside it, of how
    /// many.
    pub outside: Option<(usize, usize)>,
    /// The signed error (see the module's account); 1 where undefined.
    pub error: f64,
}

/// The error counted for a target the model cannot evaluate (no solved sample).
pub const UNDEFINED_ERROR: f64 = 1.0;

impl TargetSet {
    /// Whether a target's result meets it: within the set's tolerance (and
    /// a round-off's 1e-12 above it, so that an error printed at the
    /// tolerance counts as met).
    pub fn met(&self, result: &TargetResult) -> bool {
        result.error.abs() <= self.tolerance + 1e-12
    }
}

impl Target {
    /// The published figure, as shown in a fit table.
    pub fn published(&self) -> String {
        match self.kind {
            TargetKind::Peak { value, .. }
            | TargetKind::PeakPct { value, .. }
            | TargetKind::At { value, .. } => crate::format::format_number(value),
            TargetKind::Range { min, max, .. } if min == max => {
                format!("= {}", crate::format::format_number(min))
            }
            TargetKind::Range { min, max, .. } => format!(
                "{}…{}",
                crate::format::format_number(min),
                crate::format::format_number(max)
            ),
        }
    }

    /// Where in the cycle the target applies, as shown in a fit table.
    pub fn span(&self) -> String {
        match self.kind {
            TargetKind::At { pct, .. } => format!("at {pct}%"),
            TargetKind::Peak { window, .. }
            | TargetKind::PeakPct { window, .. }
            | TargetKind::Range { window, .. } => {
                if window == (0.0, 100.0) {
                    "cycle".to_string()
                } else {
                    format!("{}–{}%", window.0, window.1)
                }
            }
        }
    }

    /// Evaluates the target on a study that has its condition.
    pub fn evaluate(&self, study: &StudyResult) -> TargetResult {
        let undefined = TargetResult {
            fitted: None,
            outside: None,
            error: UNDEFINED_ERROR,
        };
        let (Some(condition), Some(column)) = (
            study.condition(&self.condition),
            outputs::find(&self.output),
        ) else {
            return undefined;
        };
        let samples = &condition.samples;
        // The model's values in the target's unit (a force in BW).
        let per_unit = self.per_unit;
        let within = |w: (f64, f64)| move |s: &&SampleSolution| in_window(s.pct, w);
        let relative = |fitted: f64, value: f64, scale: f64| TargetResult {
            fitted: Some(fitted),
            outside: None,
            error: (fitted - value) / scale,
        };
        match self.kind {
            TargetKind::Peak {
                value,
                scale,
                window,
            } => match peak(column, samples.iter().filter(within(window))) {
                Some(p) => relative(p.value.abs() / per_unit, value, scale),
                None => undefined,
            },
            TargetKind::PeakPct {
                value,
                scale,
                window,
            } => match peak(column, samples.iter().filter(within(window))) {
                Some(p) => relative(p.pct, value, scale),
                None => undefined,
            },
            TargetKind::At { value, scale, pct } => {
                let nearest = samples
                    .iter()
                    .min_by(|a, b| (a.pct - pct).abs().total_cmp(&(b.pct - pct).abs()));
                match nearest
                    .filter(|s| s.status == Status::Solved)
                    .and_then(|s| column.value(s))
                {
                    Some(v) => relative(v / per_unit, value, scale),
                    None => undefined,
                }
            }
            TargetKind::Range { min, max, window } => {
                let in_window: Vec<&SampleSolution> =
                    samples.iter().filter(within(window)).collect();
                let mut outside = 0;
                // The value furthest outside the range, or nearest its edge.
                let mut worst: Option<(f64, f64)> = None;
                for s in &in_window {
                    // An output a solved sample leaves undefined (no minimum
                    // activation where none is needed) counts as 0.
                    let value = (s.status == Status::Solved)
                        .then(|| column.value(s).unwrap_or(0.0) / per_unit);
                    match value {
                        Some(v) => {
                            let excess = (min - v).max(v - max);
                            if excess > 1e-9 {
                                outside += 1;
                            }
                            if worst.is_none_or(|(e, _)| excess > e) {
                                worst = Some((excess, v));
                            }
                        }
                        None => outside += 1,
                    }
                }
                TargetResult {
                    fitted: worst.map(|(_, v)| v),
                    outside: Some((outside, in_window.len())),
                    error: if in_window.is_empty() {
                        UNDEFINED_ERROR
                    } else {
                        outside as f64 / in_window.len() as f64
                    },
                }
            }
        }
    }

    /// The same target with its published figure replaced by the model's value
    /// on `study` (for generating targets from a known scenario).
    pub fn measured_on(&self, study: &StudyResult) -> Option<Target> {
        let fitted = self.evaluate(study).fitted?;
        let kind = match self.kind {
            TargetKind::Peak { window, .. } => TargetKind::Peak {
                value: fitted,
                scale: fitted.abs(),
                window,
            },
            TargetKind::PeakPct { window, scale, .. } => TargetKind::PeakPct {
                value: fitted,
                scale,
                window,
            },
            TargetKind::At { pct, .. } => TargetKind::At {
                value: fitted,
                scale: fitted.abs(),
                pct,
            },
            range @ TargetKind::Range { .. } => range,
        };
        (kind_scale_ok(&kind)).then(|| Target {
            kind,
            ..self.clone()
        })
    }
}

fn kind_scale_ok(kind: &TargetKind) -> bool {
    match *kind {
        TargetKind::Peak { scale, .. }
        | TargetKind::PeakPct { scale, .. }
        | TargetKind::At { scale, .. } => scale > 0.0 && scale.is_finite(),
        TargetKind::Range { .. } => true,
    }
}

/// The default tolerance: a target is met within 15 %.
pub const DEFAULT_TOLERANCE: f64 = 0.15;
