//! Reading a target file (TOML) into a [`TargetSet`], every error located at
//! its line with its dotted field (docs/model.md §10.1).

use serde::Deserialize;
use toml::Spanned;

use super::targets::{
    BODY_WEIGHT_UNIT, DEFAULT_TOLERANCE, Penalties, Target, TargetKind, TargetSet,
};
use crate::checks::{Checker, Num, Rule, Window, parse_toml, read_input};
use crate::error::InputError;
use crate::format::shown;
use crate::outputs::catalogue;
use crate::study::{Condition, UnknownCondition};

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
    window_pct: Option<Window>,
    #[serde(default)]
    at_pct: Option<Num>,
    #[serde(default)]
    min: Option<Num>,
    #[serde(default)]
    max: Option<Num>,
    #[serde(default)]
    unit: Option<Spanned<String>>,
    weight: Num,
}

impl TargetSet {
    /// Loads a target file.
    pub fn load(path: &std::path::Path) -> Result<Self, InputError> {
        let (file, text) = read_input(path, "the targets")?;
        Self::parse(&file, &text)
    }

    /// Parses target text (conditions are checked against a scenario by
    /// [`TargetSet::check_conditions`]).
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let raw: RawTargetSet = parse_toml(file, text)?;
        let ck = Checker::new(file, text);
        let tolerance = match &raw.targets.tolerance {
            Some(t) => ck.num(t, "targets.tolerance", Rule::Positive)?,
            None => DEFAULT_TOLERANCE,
        };
        let penalties = match &raw.penalties {
            Some(p) => Penalties {
                infeasible: ck.num(&p.infeasible, "penalties.infeasible", Rule::NonNegative)?,
                unreachable: ck.num(&p.unreachable, "penalties.unreachable", Rule::NonNegative)?,
            },
            None => Penalties {
                infeasible: 1.0,
                unreachable: 1.0,
            },
        };
        if raw.target.is_empty() {
            return Err(ck.file_error(
                Some("target"),
                "a target file needs at least one [[target]] entry",
            ));
        }
        let targets = raw
            .target
            .iter()
            .enumerate()
            .map(|(i, t)| target(&ck, i, t))
            .collect::<Result<_, _>>()?;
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
    pub fn check_conditions(&self, conditions: &[Condition]) -> Result<(), InputError> {
        for (i, t) in self.targets.iter().enumerate() {
            if !conditions.iter().any(|c| c.name == t.condition) {
                let unknown =
                    UnknownCondition::new(&t.condition, conditions.iter().map(|c| c.name.as_str()));
                return Err(InputError::new(
                    t.condition_location.clone(),
                    Some(&format!("target[{i}].condition")),
                    unknown.to_string(),
                ));
            }
        }
        Ok(())
    }

    /// Sets what one unit of each target in body weights is in N, from the
    /// scenario's subject (`body_weight_n`); an error at the first such
    /// target where the scenario gives no subject mass.
    pub fn resolve_units(
        &mut self,
        body_weight_n: Option<f64>,
        scenario: &str,
    ) -> Result<(), InputError> {
        for (i, t) in self.targets.iter_mut().enumerate() {
            if t.unit != BODY_WEIGHT_UNIT {
                continue;
            }
            let Some(bw) = body_weight_n else {
                return Err(InputError::new(
                    t.unit_location.clone(),
                    Some(&format!("target[{i}].unit")),
                    format!(
                        "a target in body weights needs the subject's mass, and {scenario} gives none: add `[subject] mass-kg = …` to it"
                    ),
                ));
            };
            t.per_unit = bw;
        }
        Ok(())
    }
}

/// The `i`-th `[[target]]`: an output of the catalogue, a kind with the
/// fields it needs (and none it does not), values in range.
fn target(ck: &Checker<'_>, i: usize, t: &RawTarget) -> Result<Target, InputError> {
    let field = |key: &str| format!("target[{i}].{key}");
    let kind_name = t.kind.get_ref().as_str();
    if !catalogue().iter().any(|c| c.key == *t.output.get_ref()) {
        let keys: Vec<&str> = catalogue().iter().map(|c| c.key.as_str()).collect();
        return Err(ck.error(
            t.output.span(),
            &field("output"),
            format!(
                "unknown output {:?}: expected a column of `kneesim solve`, one of {}",
                t.output.get_ref(),
                keys.join(", ")
            ),
        ));
    }
    let window = match &t.window_pct {
        Some(w) => {
            let [a, b] = w.get_ref().get();
            if !(a.is_finite() && b.is_finite() && 0.0 <= a && a < b && b <= 100.0) {
                return Err(ck.error(
                    w.span(),
                    &field("window-pct"),
                    format!("expected [start, end] with 0 ≤ start < end ≤ 100, found [{a}, {b}]"),
                ));
            }
            (a, b)
        }
        None => (0.0, 100.0),
    };
    // A field the kind needs, and one it takes not.
    let needs = |v: &Option<Num>, key: &str| -> Result<f64, InputError> {
        match v {
            Some(v) => ck.num(v, &field(key), Rule::Finite),
            None => Err(ck.error(
                t.kind.span(),
                &field(key),
                format!("{} `{kind_name}` target needs `{key}`", article(kind_name)),
            )),
        }
    };
    let refuses = |given: bool, key: &str| -> Result<(), InputError> {
        if given {
            Err(ck.error(
                t.kind.span(),
                &field(key),
                format!(
                    "{} `{kind_name}` target takes no `{key}`",
                    article(kind_name)
                ),
            ))
        } else {
            Ok(())
        }
    };
    let scale_for = |value: f64| -> Result<f64, InputError> {
        let scale = match &t.scale {
            Some(s) => ck.num(s, &field("scale"), Rule::Finite)?,
            None => value.abs(),
        };
        match &t.scale {
            _ if scale > 0.0 => Ok(scale),
            Some(s) => Err(ck.error(
                s.span(),
                &field("scale"),
                format!("expected a scale > 0, found {}", shown(scale)),
            )),
            None => Err(ck.error(
                t.kind.span(),
                &field("scale"),
                "expected a scale > 0 (give one where the value is 0)",
            )),
        }
    };
    let kind = match kind_name {
        "peak" | "peak-pct" => {
            refuses(t.at_pct.is_some(), "at-pct")?;
            refuses(t.min.is_some() || t.max.is_some(), "min")?;
            let value = needs(&t.value, "value")?;
            let scale = scale_for(value)?;
            if kind_name == "peak" {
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
            refuses(t.window_pct.is_some(), "window-pct")?;
            refuses(t.min.is_some() || t.max.is_some(), "min")?;
            let value = needs(&t.value, "value")?;
            let pct = match &t.at_pct {
                Some(p) => ck.num(p, &field("at-pct"), Rule::Within(0.0, 100.0))?,
                None => needs(&None, "at-pct")?,
            };
            TargetKind::At {
                value,
                scale: scale_for(value)?,
                pct,
            }
        }
        "range" => {
            refuses(t.value.is_some(), "value")?;
            refuses(t.scale.is_some(), "scale")?;
            refuses(t.at_pct.is_some(), "at-pct")?;
            let min = needs(&t.min, "min")?;
            let max = needs(&t.max, "max")?;
            if min > max {
                let span = t.max.as_ref().map_or(t.kind.span(), |s| s.span());
                return Err(ck.error(
                    span,
                    &field("max"),
                    format!("expected max ≥ min ({min}), found {max}"),
                ));
            }
            TargetKind::Range { min, max, window }
        }
        other => {
            return Err(ck.error(
                t.kind.span(),
                &field("kind"),
                format!("unknown kind {other:?}: expected peak, peak-pct, at or range"),
            ));
        }
    };
    let unit = t.unit.as_ref().map_or("", |u| u.get_ref().as_str());
    let unit_span = t.unit.as_ref().map_or(t.kind.span(), |u| u.span());
    check_unit(
        ck,
        &field("unit"),
        unit_span.clone(),
        unit,
        t.output.get_ref(),
        &kind,
    )?;
    Ok(Target {
        name: t.name.get_ref().clone(),
        condition: t.condition.get_ref().clone(),
        output: t.output.get_ref().clone(),
        kind,
        unit: unit.to_string(),
        per_unit: 1.0,
        unit_location: ck.location(unit_span),
        weight: ck.num(&t.weight, &field("weight"), Rule::NonNegative)?,
        condition_location: ck.location(t.condition.span()),
    })
}

/// A target's unit is its output's (`%` for a peak's timing), `BW` for a
/// force in body weights, or not given.
fn check_unit(
    ck: &Checker<'_>,
    field: &str,
    span: std::ops::Range<usize>,
    unit: &str,
    output: &str,
    kind: &TargetKind,
) -> Result<(), InputError> {
    let Some(column) = crate::outputs::find(output) else {
        return Ok(());
    };
    let own = match kind {
        TargetKind::PeakPct { .. } => "%",
        _ => column.unit,
    };
    let force = column.unit == "N" && !matches!(kind, TargetKind::PeakPct { .. });
    if unit.is_empty() || unit == own || (force && unit == BODY_WEIGHT_UNIT) {
        return Ok(());
    }
    let expected = if force {
        format!("{own:?} or {BODY_WEIGHT_UNIT:?} (body weights)")
    } else {
        format!("{own:?}")
    };
    Err(ck.error(
        span,
        field,
        format!("unit {unit:?} does not fit {output} here: expected {expected}, or no unit"),
    ))
}

/// `a` or `an`, as a kind's name is read aloud (`an at target`).
fn article(kind: &str) -> &'static str {
    if kind.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}
