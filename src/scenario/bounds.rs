//! Bounds of free parameters: the `[calibration]` table of a scenario names
//! the numbers a calibration may fit, and the `[robustness]` table the numbers
//! a robustness study samples, each by dotted path with `[min, max]`
//! (docs/model.md §10.2, §11).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::document::ScenarioDocument;
use crate::checks::{Bounds, Checker};
use crate::error::InputError;

/// A free parameter: a number of the scenario, by its dotted path, with its
/// bounds and the scenario's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FreeParameter {
    pub path: String,
    pub min: f64,
    pub max: f64,
    /// The value the scenario holds.
    pub value: f64,
}

/// The tables of bounds a scenario may hold, and what each allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundsTable {
    /// `[calibration]`: a fit needs room, so `min < max`.
    Calibration,
    /// `[robustness]`: `min ≤ max`; a collapsed pair holds a parameter fixed.
    Robustness,
}

impl BoundsTable {
    /// The table's name in the file.
    pub fn name(self) -> &'static str {
        match self {
            Self::Calibration => "calibration",
            Self::Robustness => "robustness",
        }
    }

    fn bounds_ok(self, min: f64, max: f64) -> bool {
        min.is_finite()
            && max.is_finite()
            && match self {
                Self::Calibration => min < max,
                Self::Robustness => min <= max,
            }
    }

    fn expected(self) -> &'static str {
        match self {
            Self::Calibration => "expected [min, max] with min < max",
            Self::Robustness => "expected [min, max] with min ≤ max",
        }
    }

    /// Paths a table may not name: the tables of bounds themselves.
    fn forbidden_prefixes(self) -> &'static [&'static str] {
        match self {
            Self::Calibration => &["calibration"],
            Self::Robustness => &["calibration", "robustness"],
        }
    }

    fn own_table(self) -> &'static str {
        match self {
            Self::Calibration => "a calibration cannot fit its own bounds",
            Self::Robustness => "a robustness study cannot sample a table of bounds",
        }
    }

    fn outside(self) -> &'static str {
        match self {
            Self::Calibration => "a calibration starts from the nearest bound",
            Self::Robustness => "no sampled knee has the scenario's own value",
        }
    }
}

/// Checks the `[calibration]` table: every key a number of the scenario, every
/// value `[min, max]` with `min < max`; in the file's order. A value outside
/// its bounds is a warning (a calibration starts from the nearest bound).
pub fn calibration(
    ck: &Checker<'_>,
    doc: &mut LazyDocument<'_>,
    raw: &BTreeMap<String, Bounds>,
    warnings: &mut Vec<String>,
) -> Result<Vec<FreeParameter>, InputError> {
    free_parameters(ck, doc, BoundsTable::Calibration, raw, warnings)
}

/// The scenario's text as a document, to look its numbers up by path: the
/// one an edit was made in where there is one, else parsed on first need and
/// then shared by both tables of bounds.
pub struct LazyDocument<'a> {
    given: Option<&'a mut ScenarioDocument>,
    parsed: Option<ScenarioDocument>,
}

impl<'a> LazyDocument<'a> {
    /// `given`, where there is one, holds the text being parsed.
    pub fn new(given: Option<&'a mut ScenarioDocument>) -> Self {
        Self {
            given,
            parsed: None,
        }
    }

    fn get(&mut self, ck: &Checker<'_>) -> Result<&mut ScenarioDocument, InputError> {
        if let Some(doc) = self.given.as_deref_mut() {
            return Ok(doc);
        }
        let doc = match self.parsed.take() {
            Some(doc) => doc,
            None => ScenarioDocument::parse(ck.file, ck.text)?,
        };
        Ok(self.parsed.insert(doc))
    }
}

/// Checks a table of bounds (see [`BoundsTable`] for what each allows):
/// every key a number of the scenario outside the tables of bounds, every
/// value a valid `[min, max]`; in the file's order. A value outside its
/// bounds is a warning.
pub fn free_parameters(
    ck: &Checker<'_>,
    doc: &mut LazyDocument<'_>,
    table: BoundsTable,
    raw: &BTreeMap<String, Bounds>,
    warnings: &mut Vec<String>,
) -> Result<Vec<FreeParameter>, InputError> {
    if raw.is_empty() {
        return Ok(Vec::new());
    }
    let doc = doc.get(ck)?;
    let mut out = Vec::new();
    for (path, bounds) in raw {
        let field = format!("{}.\"{path}\"", table.name());
        let current = doc
            .number(path)
            .map_err(|e| ck.error(bounds.span(), &field, e.to_string()))?;
        if table
            .forbidden_prefixes()
            .iter()
            .any(|t| path.starts_with(t))
        {
            return Err(ck.error(bounds.span(), &field, table.own_table()));
        }
        let [min, max] = bounds.get_ref().get();
        if !table.bounds_ok(min, max) {
            return Err(ck.error(
                bounds.span(),
                &field,
                format!("{}, found [{min}, {max}]", table.expected()),
            ));
        }
        if !(min..=max).contains(&current) {
            warnings.push(format!(
                "{}: `{path}` = {current} is outside its {} bounds [{min}, {max}]; {}",
                ck.location(bounds.span()),
                table.name(),
                table.outside()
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
