//! Claims files (TOML): the conclusions of a study as data, each a name, the
//! sentence it comes from and a comparison of peaks in the claim language
//! (`expression`, docs/model.md §11.2). Every error is located at its file,
//! line and column, with its dotted field; conditions and scenario numbers
//! are checked against the scenario the claims are run on.

use serde::Deserialize;
use toml::Spanned;

use super::expression::{self, ClaimOutcome, Expression, Facts, Term, Undefined};
use crate::error::{InputError, Location};
use crate::outputs::Output;
use crate::scenario::checks::{Checker, parse_toml, read_input};
use crate::scenario::{Scenario, ScenarioDocument};
use crate::solver::Status;
use crate::study::{ActivationRule, StudyResult};
use crate::summary::{in_window, peak};

/// The published study's conclusions, built into the binary.
pub const PAPER_FILE: &str = "scenarios/claims/paper.toml";
pub const PAPER_TEXT: &str = include_str!("../../scenarios/claims/paper.toml");

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawClaimSet {
    claims: RawMeta,
    #[serde(default)]
    claim: Vec<RawClaim>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawMeta {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawClaim {
    name: Spanned<String>,
    sentence: String,
    holds: Spanned<String>,
}

/// A set of claims.
#[derive(Debug, Clone, PartialEq)]
pub struct ClaimSet {
    pub name: String,
    pub description: String,
    /// Where the claims come from.
    pub source: String,
    /// Where the set was read from, for messages and reports.
    pub file: String,
    pub claims: Vec<Claim>,
}

/// One claim.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    pub name: String,
    /// The sentence of the study it comes from.
    pub sentence: String,
    /// The claim as written.
    pub holds: String,
    pub expression: Expression,
    /// Where each term of the expression is written, in the order of
    /// [`Expression::terms`].
    pub term_locations: Vec<Location>,
}

impl ClaimSet {
    /// The published study's conclusions (`scenarios/claims/paper.toml`).
    pub fn paper() -> Self {
        Self::parse(&format!("{PAPER_FILE} (built in)"), PAPER_TEXT)
            .expect("the built-in claims are valid (checked by tests)")
    }

    /// Loads a claims file.
    pub fn load(path: &std::path::Path) -> Result<Self, InputError> {
        let (file, text) = read_input(path, "the claims")?;
        Self::parse(&file, &text)
    }

    /// Parses claims text (conditions and scenario numbers are checked against
    /// a scenario by [`ClaimSet::check`]).
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let raw: RawClaimSet = parse_toml(file, text)?;
        let ck = Checker::new(file, text);
        if raw.claim.is_empty() {
            return Err(ck.file_error(
                Some("claim"),
                "a claims file needs at least one [[claim]] entry",
            ));
        }
        let mut claims: Vec<Claim> = Vec::new();
        for (i, c) in raw.claim.iter().enumerate() {
            let name = c.name.get_ref().trim();
            if name.is_empty() {
                return Err(ck.error(c.name.span(), &format!("claim[{i}].name"), "empty name"));
            }
            if claims.iter().any(|d| d.name == name) {
                return Err(ck.error(
                    c.name.span(),
                    &format!("claim[{i}].name"),
                    format!("a second claim named {name:?}"),
                ));
            }
            let text_at = |offset: usize| ck.location(text_offset(text, &c.holds, offset));
            let expression = expression::parse(c.holds.get_ref()).map_err(|e| {
                InputError::new(
                    text_at(e.offset),
                    Some(&format!("claim[{i}].holds")),
                    e.message,
                )
            })?;
            let term_locations = expression.terms().map(|t| text_at(t.offset)).collect();
            claims.push(Claim {
                name: name.to_string(),
                sentence: c.sentence.trim().to_string(),
                holds: c.holds.get_ref().clone(),
                expression,
                term_locations,
            });
        }
        Ok(Self {
            name: raw.claims.name,
            description: raw.claims.description,
            source: raw.claims.source,
            file: file.to_string(),
            claims,
        })
    }

    /// Checks every claim against `scenario`: its conditions exist, an
    /// unreachable count names a compensated condition, a scenario number
    /// exists. The error points at the first term that fails.
    pub fn check(&self, scenario: &Scenario) -> Result<(), InputError> {
        let mut doc = scenario.document();
        for (i, claim) in self.claims.iter().enumerate() {
            let field = format!("claim[{i}].holds");
            for (t, at) in claim.expression.terms().zip(&claim.term_locations) {
                let fail = |message: String| InputError::new(at.clone(), Some(&field), message);
                if let Some(name) = t.term.condition() {
                    let index = scenario
                        .condition_index(name)
                        .map_err(|e| fail(e.to_string()))?;
                    let compensated = matches!(
                        scenario.conditions[index].rule,
                        ActivationRule::Compensate(_)
                    );
                    if matches!(t.term, Term::Unreachable { .. }) && !compensated {
                        return Err(fail(format!(
                            "`{name}.unreachable` counts a compensated condition's unreachable samples, and {name:?} is not compensated"
                        )));
                    }
                }
                if let Term::Scenario(path) = &t.term {
                    doc.number(path)
                        .map_err(|e| fail(format!("scenario.{path}: {e}")))?;
                }
            }
        }
        Ok(())
    }

    /// Every claim on one knee's study; `document` is the knee's scenario, for
    /// its numbers.
    pub fn evaluate(
        &self,
        study: &StudyResult,
        document: &mut ScenarioDocument,
    ) -> Vec<ClaimOutcome> {
        let mut facts = StudyFacts { study, document };
        self.claims
            .iter()
            .map(|c| c.expression.evaluate(&mut facts))
            .collect()
    }
}

/// The byte offset in `text` of byte `offset` of a string value's contents.
/// Exact for a string written as it reads (no escapes); otherwise the
/// string's start.
fn text_offset(text: &str, value: &Spanned<String>, offset: usize) -> std::ops::Range<usize> {
    let span = value.span();
    let literal = &text[span.clone()];
    let plain = [
        ("\"", "\""),
        ("'", "'"),
        ("\"\"\"", "\"\"\""),
        ("'''", "'''"),
    ]
    .iter()
    .rev()
    .find_map(|(open, close)| {
        literal
            .strip_prefix(open)
            .and_then(|l| l.strip_suffix(close))
            .filter(|inner| *inner == value.get_ref())
            .map(|_| open.len())
    });
    match plain {
        Some(open) => {
            let at = span.start + open + offset;
            at..at
        }
        None => span,
    }
}

/// A knee's study, and its scenario's numbers, as a claim reads them.
struct StudyFacts<'a> {
    study: &'a StudyResult,
    document: &'a mut ScenarioDocument,
}

impl StudyFacts<'_> {
    fn samples<'s>(
        &'s self,
        condition: &str,
        window: Option<(f64, f64)>,
    ) -> impl Iterator<Item = &'s crate::solver::SampleSolution> + Clone {
        let samples = self
            .study
            .condition(condition)
            .map(|c| c.samples.as_slice())
            .unwrap_or_default();
        samples
            .iter()
            .filter(move |s| window.is_none_or(|w| in_window(s.pct, w)))
    }
}

impl Facts for StudyFacts<'_> {
    fn peak(
        &self,
        condition: &str,
        output: &Output,
        window: Option<(f64, f64)>,
    ) -> Result<f64, Undefined> {
        let samples = self.samples(condition, window);
        if let Some(p) = peak(output, samples.clone()) {
            return Ok(p.value);
        }
        let mut statuses = samples.map(|s| s.status);
        Err(if statuses.clone().any(|s| s == Status::Solved) {
            Undefined::NoValue
        } else if statuses.clone().any(|s| s == Status::Infeasible) {
            Undefined::Infeasible
        } else if statuses.any(|s| s == Status::Unreachable) {
            Undefined::Unreachable
        } else {
            Undefined::NoValue
        })
    }

    fn unreachable(&self, condition: &str, window: Option<(f64, f64)>) -> Result<f64, Undefined> {
        let samples = self.samples(condition, window);
        if !samples.clone().any(|s| s.att_target.is_some()) {
            return Err(Undefined::NoTarget);
        }
        Ok(samples.filter(|s| s.status == Status::Unreachable).count() as f64)
    }

    fn scenario(&mut self, path: &str) -> f64 {
        self.document
            .number(path)
            .expect("scenario paths are checked against the scenario")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_published_claims_load_and_fit_the_published_study() {
        let claims = ClaimSet::paper();
        assert_eq!(claims.claims.len(), 7);
        claims.check(&Scenario::embedded()).unwrap();
    }

    #[test]
    fn the_published_claims_on_the_published_study() {
        use ClaimOutcome::{Fails, Holds};
        let scenario = Scenario::embedded();
        let outcomes = ClaimSet::paper().evaluate(&scenario.run_study(), &mut scenario.document());
        // README: the default's own study (7 unreachable samples at 100%; comp50's PF peak is
        // the healthy one's, in swing; comp50 peaks at 1.44 MIF).
        assert_eq!(outcomes, [Holds, Holds, Holds, Fails, Fails, Fails, Fails]);
    }

    #[test]
    fn an_error_inside_a_claim_points_at_its_column() {
        let text = "[claims]\nname = \"t\"\n\n[[claim]]\nname = \"x\"\nsentence = \"s\"\nholds = \"acld.att_mm > healthy.atm\"\n";
        let e = ClaimSet::parse("c.toml", text).unwrap_err();
        assert_eq!(e.location.to_string(), "c.toml:7:32");
        assert_eq!(e.field.as_deref(), Some("claim[0].holds"));
        // With an escape in the string, the string's start.
        let text = text.replace("acld.", "ac\\u006cd.");
        let e = ClaimSet::parse("c.toml", &text).unwrap_err();
        assert_eq!(e.location.to_string(), "c.toml:7:9");
    }
}
