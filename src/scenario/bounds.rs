//! Calibration bounds: the `[calibration]` table of a scenario names the
//! numbers a calibration may fit, by dotted path, each with `[min, max]`
//! (docs/model.md §10.2).

use std::collections::BTreeMap;

use super::checks::{Checker, Point};
use super::document::ScenarioDocument;
use crate::error::InputError;

/// A parameter a calibration may fit: a number of the scenario, by its dotted
/// path, with its bounds and the scenario's value.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeParameter {
    pub path: String,
    pub min: f64,
    pub max: f64,
    /// The value the scenario holds.
    pub value: f64,
}

/// Checks the `[calibration]` table: every key a number of the scenario, every
/// value `[min, max]` with `min < max`; in the file's order. A value outside
/// its bounds is a warning (a calibration starts from the nearest bound).
pub fn calibration(
    ck: &Checker<'_>,
    raw: &BTreeMap<String, Point>,
    warnings: &mut Vec<String>,
) -> Result<Vec<FreeParameter>, InputError> {
    if raw.is_empty() {
        return Ok(Vec::new());
    }
    let mut doc = ScenarioDocument::parse(ck.file, ck.text)?;
    let mut out = Vec::new();
    for (path, bounds) in raw {
        let field = format!("calibration.\"{path}\"");
        let current = doc
            .number(path)
            .map_err(|e| ck.error(bounds.span(), &field, e.to_string()))?;
        if path.starts_with("calibration") {
            return Err(ck.error(
                bounds.span(),
                &field,
                "a calibration cannot fit its own bounds",
            ));
        }
        let [min, max] = *bounds.get_ref();
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(ck.error(
                bounds.span(),
                &field,
                format!("expected [min, max] with min < max, found [{min}, {max}]"),
            ));
        }
        if !(min..=max).contains(&current) {
            warnings.push(format!(
                "{}: `{path}` = {current} is outside its calibration bounds [{min}, {max}]; a calibration starts from the nearest bound",
                ck.location(bounds.span())
            ));
        }
        out.push((
            bounds.span().start,
            FreeParameter {
                path: path.clone(),
                min,
                max,
                value: current,
            },
        ));
    }
    out.sort_by_key(|(offset, _)| *offset);
    Ok(out.into_iter().map(|(_, p)| p).collect())
}
