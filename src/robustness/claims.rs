//! Claims files (TOML): the conclusions of a study as data, each a name, the
//! sentence it comes from and a comparison of peaks in the claim language
//! (`expression`, docs/model.md §11.2). Every error is located at its file,
//! line and column, with its dotted field; conditions and scenario numbers
//! are checked against the scenario the claims are run on. The `[claims]`
//! table sets the tolerance of the comparisons and the excess ATT a
//! compensated condition needs for a claim to compare it (docs/model.md
//! §11.2), each with a default.

use serde::Deserialize;
use toml::Spanned;

use super::expression::{
    self, ClaimOutcome, Expression, Extreme, Facts, Term, Tolerance, Undefined,
};
use crate::checks::{Checker, parse_toml, read_input};
use crate::error::{InputError, Location};
use crate::format::format_number;
use crate::outputs::Output;
use crate::scenario::{Scenario, ScenarioDocument};
use crate::solver::Status;
use crate::study::{ActivationRule, Compensation, StudyResult};
use crate::summary::{in_window, peak};

/// The published study's conclusions, built into the binary.
pub const PAPER_FILE: &str = "scenarios/claims/paper.toml";
pub const PAPER_TEXT: &str = include_str!("../../scenarios/claims/paper.toml");

/// The default of `min-excess-att-mm` (mm): a claim compares a compensated
/// condition only where its deficient knee's ATT exceeds the healthy knee's
/// by at least this at the peak over the compensation window. 1 mm is the
/// resolution of clinical ATT measurement (side-to-side differences on a
/// KT-1000 arthrometer are read to about 1 mm): below it there is no excess
/// a clinician would compensate, and a compensation target 0.001 mm away is
/// met by round-off rather than by the hamstrings.
pub const DEFAULT_MIN_EXCESS_ATT_MM: f64 = 1.0;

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
    tolerance: Option<Spanned<RawTolerance>>,
    min_excess_att_mm: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTolerance {
    relative: Option<Spanned<f64>>,
    absolute: Option<Spanned<f64>>,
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
    /// Within which two compared values are tied (`[claims] tolerance`,
    /// [`Tolerance::DEFAULT`] where absent).
    pub tolerance: Tolerance,
    /// The excess ATT (mm) below which a compensated condition is not
    /// compared (`[claims] min-excess-att-mm`, [`DEFAULT_MIN_EXCESS_ATT_MM`]
    /// where absent).
    pub min_excess_att_mm: f64,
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
        let number = |value: &Spanned<f64>, field: &str, expected: &str, ok: bool| {
            let v = *value.get_ref();
            if ok && v.is_finite() {
                Ok(v)
            } else {
                Err(ck.error(
                    value.span(),
                    field,
                    format!("expected {expected}, found {}", format_number(v)),
                ))
            }
        };
        let mut tolerance = Tolerance::DEFAULT;
        if let Some(t) = &raw.claims.tolerance {
            if let Some(r) = &t.get_ref().relative {
                let v = *r.get_ref();
                tolerance.relative = number(
                    r,
                    "claims.tolerance.relative",
                    "a relative tolerance from 0 to below 1",
                    (0.0..1.0).contains(&v),
                )?;
            }
            if let Some(a) = &t.get_ref().absolute {
                tolerance.absolute = number(
                    a,
                    "claims.tolerance.absolute",
                    "an absolute tolerance of 0 or more",
                    *a.get_ref() >= 0.0,
                )?;
            }
        }
        let min_excess_att_mm = match &raw.claims.min_excess_att_mm {
            Some(m) => number(
                m,
                "claims.min-excess-att-mm",
                "an excess ATT of 0 mm or more",
                *m.get_ref() >= 0.0,
            )?,
            None => DEFAULT_MIN_EXCESS_ATT_MM,
        };
        Ok(Self {
            name: raw.claims.name,
            description: raw.claims.description,
            source: raw.claims.source,
            file: file.to_string(),
            tolerance,
            min_excess_att_mm,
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

    /// Every claim on one knee's study of `scenario`; `document` is the knee's
    /// scenario, for its numbers.
    pub fn evaluate(
        &self,
        study: &StudyResult,
        scenario: &Scenario,
        document: &mut ScenarioDocument,
    ) -> Vec<ClaimOutcome> {
        self.evaluate_with_margins(study, scenario, document)
            .into_iter()
            .map(|(outcome, _)| outcome)
            .collect()
    }

    /// Every claim's outcome and margin
    /// ([`Expression::evaluate_with_margin`]) on one knee's study.
    pub fn evaluate_with_margins(
        &self,
        study: &StudyResult,
        scenario: &Scenario,
        document: &mut ScenarioDocument,
    ) -> Vec<(ClaimOutcome, Option<f64>)> {
        let mut facts = StudyFacts {
            study,
            scenario,
            min_excess_att_mm: self.min_excess_att_mm,
            document,
        };
        self.claims
            .iter()
            .map(|c| {
                c.expression
                    .evaluate_with_margin(&mut facts, self.tolerance)
            })
            .collect()
    }
}

/// The excess ATT a compensated condition has to remove (mm): the largest
/// amount by which its deficient knee's ATT exceeds its healthy knee's over
/// the window's samples where both solve; `None` where no sample of the
/// window has both solved.
pub fn excess_att_mm(study: &StudyResult, comp: &Compensation) -> Option<f64> {
    let (healthy, deficient) = (
        study.condition(&comp.healthy)?,
        study.condition(&comp.deficient)?,
    );
    let att = |s: &crate::solver::SampleSolution| {
        s.equilibrium
            .filter(|_| s.status == Status::Solved)
            .map(|e| e.att)
    };
    healthy
        .samples
        .iter()
        .zip(&deficient.samples)
        .filter(|(h, _)| comp.in_window(h.pct))
        .filter_map(|(h, d)| Some(att(d)? - att(h)?))
        .max_by(f64::total_cmp)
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
    scenario: &'a Scenario,
    min_excess_att_mm: f64,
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
        extreme: Extreme,
    ) -> Result<f64, Undefined> {
        let samples = self.samples(condition, window);
        let solved = samples
            .clone()
            .filter(|s| s.status == Status::Solved)
            .filter_map(|s| output.value(s));
        let value = match extreme {
            Extreme::Magnitude => peak(output, samples.clone()).map(|p| p.value),
            Extreme::Highest => solved.max_by(f64::total_cmp),
            Extreme::Lowest => solved.min_by(f64::total_cmp),
        };
        if let Some(v) = value {
            return Ok(v);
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

    fn to_compensate(&self, condition: &str) -> Result<(), Undefined> {
        match self.scenario.condition(condition).map(|c| &c.rule) {
            Some(ActivationRule::Compensate(comp)) => excess_att_mm(self.study, comp)
                .filter(|&e| e >= self.min_excess_att_mm)
                .map(|_| ())
                .ok_or(Undefined::LittleExcess),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::ActivationRule as ScenarioRule;

    /// A claims file saved with a byte-order mark: an error in an expression
    /// (here after a character of two bytes) is located as without it.
    #[test]
    fn a_byte_order_mark_does_not_move_an_expression_error() {
        let text = PAPER_TEXT.replacen(
            "holds = \"max(acld.att_mm) > max(healthy.att_mm)\"",
            "holds = \"max(acld.att_mm) > max(healthy.att_mm) µx\"",
            1,
        );
        assert_ne!(
            text, PAPER_TEXT,
            "the ACL claim is where the test breaks it"
        );
        let plain = ClaimSet::parse("c.toml", &text).unwrap_err().to_string();
        let marked = ClaimSet::parse("c.toml", &format!("\u{feff}{text}"))
            .unwrap_err()
            .to_string();
        assert!(plain.starts_with("c.toml:62:"), "{plain}");
        assert_eq!(marked, plain);
    }

    #[test]
    fn the_published_claims_load_and_fit_the_published_study() {
        let claims = ClaimSet::paper();
        assert_eq!(claims.claims.len(), 7);
        claims.check(&Scenario::embedded()).unwrap();
    }

    #[test]
    fn the_published_claims_on_the_published_study() {
        use ClaimOutcome::{Fails, Holds, Tie};
        let scenario = Scenario::embedded();
        let outcomes =
            ClaimSet::paper().evaluate(&scenario.run_study(), &scenario, &mut scenario.document());
        // docs/study.md and docs/sweeps.md: the default's own study (7 unreachable samples at 100%; comp50's PF peak is
        // the healthy one's, in swing, but for round-off: a tie; comp50 peaks at 1.44 MIF).
        assert_eq!(outcomes, [Holds, Holds, Holds, Tie, Fails, Fails, Fails]);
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

    /// The published study with its ACL-deficient knee's ATT set to the
    /// healthy knee's plus `excess` on every sample where both solve.
    fn with_excess(scenario: &Scenario, excess: f64) -> StudyResult {
        let mut study = scenario.run_study();
        let healthy = study.condition("healthy").unwrap().samples.clone();
        let acld = study.conditions.iter_mut().find(|c| c.name == "acld");
        for (d, h) in acld.unwrap().samples.iter_mut().zip(&healthy) {
            if let (Some(d), Some(h)) = (&mut d.equilibrium, h.equilibrium) {
                d.att = h.att + excess;
            }
        }
        study
    }

    #[test]
    fn a_compensated_condition_with_too_little_excess_att_is_not_compared() {
        let text = "[claims]\nname = \"t\"\n\n[[claim]]\nname = \"total\"\nsentence = \"s\"\nholds = \"comp100.unreachable = 0\"\n\n[[claim]]\nname = \"att\"\nsentence = \"s\"\nholds = \"acld.att_mm > healthy.att_mm\"\n";
        let claims = ClaimSet::parse("c.toml", text).unwrap();
        assert_eq!(claims.min_excess_att_mm, DEFAULT_MIN_EXCESS_ATT_MM);
        let scenario = Scenario::embedded();
        let ScenarioRule::Compensate(comp) = &scenario.condition("comp100").unwrap().rule else {
            panic!("comp100 is compensated");
        };
        let outcomes =
            |study: &StudyResult| claims.evaluate(study, &scenario, &mut scenario.document());
        // 0.4 mm to remove: below the 1 mm threshold, the compensation claim is undefined;
        // the claim that names no compensated condition is compared.
        let tiny = with_excess(&scenario, 0.4);
        assert!((excess_att_mm(&tiny, comp).unwrap() - 0.4).abs() < 1e-9);
        assert_eq!(
            outcomes(&tiny),
            [
                ClaimOutcome::Undefined(Undefined::LittleExcess),
                ClaimOutcome::Holds
            ]
        );
        // 1.5 mm: compared.
        let enough = with_excess(&scenario, 1.5);
        assert!(!matches!(outcomes(&enough)[0], ClaimOutcome::Undefined(_)));
        // With the threshold at 0.25 mm, 0.4 mm is enough.
        let low = ClaimSet::parse(
            "c.toml",
            &text.replace("name = \"t\"", "name = \"t\"\nmin-excess-att-mm = 0.25"),
        )
        .unwrap();
        assert_eq!(low.min_excess_att_mm, 0.25);
        let outcome = low.evaluate(&tiny, &scenario, &mut scenario.document())[0];
        assert!(
            !matches!(outcome, ClaimOutcome::Undefined(_)),
            "{outcome:?}"
        );
    }

    #[test]
    fn the_tolerance_and_threshold_are_read_with_defaults_and_checked() {
        let text = |meta: &str| {
            format!(
                "[claims]\nname = \"t\"\n{meta}\n\n[[claim]]\nname = \"x\"\nsentence = \"s\"\nholds = \"acld.att_mm > healthy.att_mm\"\n"
            )
        };
        let read = |meta: &str| ClaimSet::parse("c.toml", &text(meta));
        let plain = read("").unwrap();
        assert_eq!(plain.tolerance, Tolerance::DEFAULT);
        let set = read("tolerance = { relative = 1e-3, absolute = 0 }").unwrap();
        assert_eq!(
            set.tolerance,
            Tolerance {
                relative: 1e-3,
                absolute: 0.0
            }
        );
        // One of the two given: the other keeps its default.
        let one = read("tolerance = { absolute = 0.01 }").unwrap();
        assert_eq!(
            (one.tolerance.relative, one.tolerance.absolute),
            (1e-6, 0.01)
        );
        for (meta, at, field, message) in [
            (
                "tolerance = { relative = -1e-6 }",
                "c.toml:3:26",
                "claims.tolerance.relative",
                "expected a relative tolerance from 0 to below 1, found -",
            ),
            (
                "tolerance = { absolute = nan }",
                "c.toml:3:26",
                "claims.tolerance.absolute",
                "expected an absolute tolerance of 0 or more, found NaN",
            ),
            (
                "min-excess-att-mm = -1.0",
                "c.toml:3:21",
                "claims.min-excess-att-mm",
                "expected an excess ATT of 0 mm or more, found -1.0",
            ),
        ] {
            let e = read(meta).unwrap_err();
            assert_eq!(e.location.to_string(), at, "{meta}");
            assert_eq!(e.field.as_deref(), Some(field), "{meta}");
            assert!(e.message.contains(message), "{meta}: {}", e.message);
        }
        assert!(read("tolerance = { relativ = 1e-6 }").is_err());
    }
}
