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

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use crate::error::{InputError, Location};
use crate::report::{self, Column};
use crate::solver::{SampleSolution, Status};
use crate::study::StudyResult;
use crate::summary::peak;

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
    pub weight: f64,
    /// Where its `condition` is written, for the error when the scenario has
    /// no such condition.
    pub condition_location: Location,
}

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

impl Target {
    /// The published figure, as shown in a fit table.
    pub fn published(&self) -> String {
        match self.kind {
            TargetKind::Peak { value, .. }
            | TargetKind::PeakPct { value, .. }
            | TargetKind::At { value, .. } => crate::report::format_number(value),
            TargetKind::Range { min, max, .. } if min == max => {
                format!("= {}", crate::report::format_number(min))
            }
            TargetKind::Range { min, max, .. } => format!(
                "{}…{}",
                crate::report::format_number(min),
                crate::report::format_number(max)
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
        let (Some(condition), Some(column)) =
            (study.condition(&self.condition), column(&self.output))
        else {
            return undefined;
        };
        let samples = &condition.samples;
        let within =
            |w: (f64, f64)| move |s: &&SampleSolution| s.pct >= w.0 - 1e-9 && s.pct <= w.1 + 1e-9;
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
            } => match peak(&column, samples.iter().filter(within(window))) {
                Some(p) => relative(p.value.abs(), value, scale),
                None => undefined,
            },
            TargetKind::PeakPct {
                value,
                scale,
                window,
            } => match peak(&column, samples.iter().filter(within(window))) {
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
                    Some(v) => relative(v, value, scale),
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
                    let value =
                        (s.status == Status::Solved).then(|| column.value(s).unwrap_or(0.0));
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

fn column(name: &str) -> Option<Column> {
    report::columns().into_iter().find(|c| c.name == name)
}

type Num = Spanned<f64>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawTargetSet {
    targets: RawMeta,
    #[serde(default)]
    penalties: Option<RawPenalties>,
    target: Vec<RawTarget>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawMeta {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    source: String,
    #[serde(default)]
    tolerance: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPenalties {
    infeasible: Num,
    unreachable: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawTarget {
    name: Spanned<String>,
    condition: Spanned<String>,
    output: Spanned<String>,
    kind: Spanned<String>,
    #[serde(default)]
    value: Option<Num>,
    #[serde(default)]
    scale: Option<Num>,
    #[serde(default)]
    window_pct: Option<Spanned<[f64; 2]>>,
    #[serde(default)]
    at_pct: Option<Num>,
    #[serde(default)]
    min: Option<Num>,
    #[serde(default)]
    max: Option<Num>,
    #[serde(default)]
    unit: String,
    weight: Num,
}

/// The default tolerance: a target is met within 15 %.
pub const DEFAULT_TOLERANCE: f64 = 0.15;

impl TargetSet {
    /// Loads a target file.
    pub fn load(path: &std::path::Path) -> Result<Self, InputError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| {
            InputError::new(
                Location::file(&file),
                None,
                format!("cannot read the targets: {e}"),
            )
        })?;
        Self::parse(&file, &text)
    }

    /// Parses target text (conditions are checked against a scenario by
    /// [`TargetSet::check_conditions`]).
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let raw: RawTargetSet = toml::from_str(text).map_err(|e| {
            let message = e.message().trim_end().to_string();
            let location = e.span().map_or_else(
                || Location::file(file),
                |s| Location::at_offset(file, text, s.start),
            );
            InputError::new(location, None, message)
        })?;
        let at = |span: Range<usize>, field: &str, message: String| {
            InputError::new(
                Location::at_offset(file, text, span.start),
                Some(field),
                message,
            )
        };
        let finite = |v: &Num, field: &str| -> Result<f64, InputError> {
            let x = *v.get_ref();
            if x.is_finite() {
                Ok(x)
            } else {
                Err(at(
                    v.span(),
                    field,
                    format!("expected a finite number, found {x}"),
                ))
            }
        };
        let non_negative = |v: &Num, field: &str| -> Result<f64, InputError> {
            let x = finite(v, field)?;
            if x >= 0.0 {
                Ok(x)
            } else {
                Err(at(
                    v.span(),
                    field,
                    format!("expected a number ≥ 0, found {x}"),
                ))
            }
        };
        let tolerance = match &raw.targets.tolerance {
            Some(t) => {
                let x = finite(t, "targets.tolerance")?;
                if x <= 0.0 {
                    return Err(at(
                        t.span(),
                        "targets.tolerance",
                        format!("expected a number > 0, found {x}"),
                    ));
                }
                x
            }
            None => DEFAULT_TOLERANCE,
        };
        let penalties = match &raw.penalties {
            Some(p) => Penalties {
                infeasible: non_negative(&p.infeasible, "penalties.infeasible")?,
                unreachable: non_negative(&p.unreachable, "penalties.unreachable")?,
            },
            None => Penalties {
                infeasible: 1.0,
                unreachable: 1.0,
            },
        };
        if raw.target.is_empty() {
            return Err(InputError::new(
                Location::file(file),
                Some("target"),
                "a target file needs at least one [[target]] entry",
            ));
        }
        let columns: Vec<String> = report::columns().into_iter().map(|c| c.name).collect();
        let mut targets = Vec::new();
        for (i, t) in raw.target.iter().enumerate() {
            let field = |key: &str| format!("target[{i}].{key}");
            if !columns.iter().any(|c| c == t.output.get_ref()) {
                return Err(at(
                    t.output.span(),
                    &field("output"),
                    format!(
                        "unknown output {:?}: expected a column of `kneesim solve`, one of {}",
                        t.output.get_ref(),
                        columns.join(", ")
                    ),
                ));
            }
            let window = match &t.window_pct {
                Some(w) => {
                    let [a, b] = *w.get_ref();
                    if !(a.is_finite() && b.is_finite() && 0.0 <= a && a < b && b <= 100.0) {
                        return Err(at(
                            w.span(),
                            &field("window-pct"),
                            format!(
                                "expected [start, end] with 0 ≤ start < end ≤ 100, found [{a}, {b}]"
                            ),
                        ));
                    }
                    (a, b)
                }
                None => (0.0, 100.0),
            };
            let needs = |v: &Option<Num>, key: &str| -> Result<f64, InputError> {
                match v {
                    Some(v) => finite(v, &field(key)),
                    None => Err(at(
                        t.kind.span(),
                        &field(key),
                        format!("a `{}` target needs `{key}`", t.kind.get_ref()),
                    )),
                }
            };
            let not_allowed = |v: bool, key: &str| -> Result<(), InputError> {
                if v {
                    Err(at(
                        t.kind.span(),
                        &field(key),
                        format!("a `{}` target takes no `{key}`", t.kind.get_ref()),
                    ))
                } else {
                    Ok(())
                }
            };
            let scale_for = |value: f64| -> Result<f64, InputError> {
                let scale = match &t.scale {
                    Some(s) => finite(s, &field("scale"))?,
                    None => value.abs(),
                };
                if scale > 0.0 {
                    Ok(scale)
                } else {
                    let span = t.scale.as_ref().map_or(t.kind.span(), |s| s.span());
                    Err(at(
                        span,
                        &field("scale"),
                        "expected a scale > 0 (give one where the value is 0)".into(),
                    ))
                }
            };
            let kind = match t.kind.get_ref().as_str() {
                "peak" | "peak-pct" => {
                    not_allowed(t.at_pct.is_some(), "at-pct")?;
                    not_allowed(t.min.is_some() || t.max.is_some(), "min")?;
                    let value = needs(&t.value, "value")?;
                    let scale = scale_for(value)?;
                    if t.kind.get_ref() == "peak" {
                        TargetKind::Peak {
                            value,
                            scale,
                            window,
                        }
                    } else {
                        TargetKind::PeakPct {
                            value,
                            scale,
                            window,
                        }
                    }
                }
                "at" => {
                    not_allowed(t.window_pct.is_some(), "window-pct")?;
                    not_allowed(t.min.is_some() || t.max.is_some(), "min")?;
                    let value = needs(&t.value, "value")?;
                    let pct = needs(&t.at_pct, "at-pct")?;
                    if !(0.0..=100.0).contains(&pct) {
                        let span = t.at_pct.as_ref().map_or(t.kind.span(), |s| s.span());
                        return Err(at(
                            span,
                            &field("at-pct"),
                            format!("expected a number from 0 to 100, found {pct}"),
                        ));
                    }
                    TargetKind::At {
                        value,
                        scale: scale_for(value)?,
                        pct,
                    }
                }
                "range" => {
                    not_allowed(t.value.is_some(), "value")?;
                    not_allowed(t.scale.is_some(), "scale")?;
                    not_allowed(t.at_pct.is_some(), "at-pct")?;
                    let min = needs(&t.min, "min")?;
                    let max = needs(&t.max, "max")?;
                    if min > max {
                        let span = t.max.as_ref().map_or(t.kind.span(), |s| s.span());
                        return Err(at(
                            span,
                            &field("max"),
                            format!("expected max ≥ min ({min}), found {max}"),
                        ));
                    }
                    TargetKind::Range { min, max, window }
                }
                other => {
                    return Err(at(
                        t.kind.span(),
                        &field("kind"),
                        format!("unknown kind {other:?}: expected peak, peak-pct, at or range"),
                    ));
                }
            };
            targets.push(Target {
                name: t.name.get_ref().clone(),
                condition: t.condition.get_ref().clone(),
                output: t.output.get_ref().clone(),
                kind,
                unit: t.unit.clone(),
                weight: non_negative(&t.weight, &field("weight"))?,
                condition_location: Location::at_offset(file, text, t.condition.span().start),
            });
        }
        Ok(Self {
            name: raw.targets.name,
            description: raw.targets.description,
            source: raw.targets.source,
            file: file.to_string(),
            tolerance,
            penalties,
            targets,
        })
    }

    /// Checks every target names one of `conditions`; the error points at the
    /// first that does not.
    pub fn check_conditions(&self, conditions: &[&str]) -> Result<(), InputError> {
        for (i, t) in self.targets.iter().enumerate() {
            if !conditions.contains(&t.condition.as_str()) {
                return Err(InputError::new(
                    t.condition_location.clone(),
                    Some(&format!("target[{i}].condition")),
                    format!(
                        "the scenario has no condition `{}` (it has {})",
                        t.condition,
                        conditions.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }
}
