//! A calibration: a scenario, its free parameters and the targets they are
//! fitted to; the cost of a candidate (docs/model.md §10.2). A candidate is
//! scored by solving the whole study with the candidate values written into
//! the scenario's text, so every value passes the scenario's own validation
//! and the fitted file loads back to exactly what was scored.

use super::search::{Progress, SearchOptions, SearchResult, minimise};
use super::targets::{TargetResult, TargetSet};
use crate::scenario::{FreeParameter, Scenario, ScenarioDocument};
use crate::solver::Status;
use crate::study::{ActivationRule, StudyResult};

/// Writes the comment for a parameter's line.
pub type CommentFn<'a> = dyn Fn(&FreeParameter) -> String + 'a;

/// The cost of a candidate the scenario rejects (a value its validation
/// refuses): far above any cost a valid candidate can have.
pub const REJECTED_COST: f64 = 1e6;

/// A scenario, its free parameters and the targets they are fitted to.
pub struct Calibration {
    base: Scenario,
    document: ScenarioDocument,
    pub parameters: Vec<FreeParameter>,
    pub targets: TargetSet,
}

/// Why a calibration cannot start.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CalibrationError {
    #[error(
        "{0}: the scenario declares no free parameters: add a [calibration] table of \"dotted.path\" = [min, max]"
    )]
    NoFreeParameters(String),
    #[error("{0}")]
    Input(#[from] crate::error::InputError),
}

/// How a candidate fares: every target, the penalties and the total cost.
#[derive(Debug, Clone)]
pub struct Evaluation {
    pub values: Vec<f64>,
    pub results: Vec<TargetResult>,
    /// Fraction of all samples of all conditions that are infeasible.
    pub infeasible_fraction: f64,
    /// Fraction of the compensation windows' samples that are unreachable.
    pub unreachable_fraction: f64,
    pub cost: f64,
    pub scenario: Scenario,
    pub study: StudyResult,
}

impl Calibration {
    /// How many of the targets an evaluation meets ([`TargetSet::met`]).
    pub fn targets_met(&self, evaluation: &Evaluation) -> usize {
        evaluation
            .results
            .iter()
            .filter(|r| self.targets.met(r))
            .count()
    }

    pub fn new(base: Scenario, mut targets: TargetSet) -> Result<Self, CalibrationError> {
        if base.calibration.is_empty() {
            return Err(CalibrationError::NoFreeParameters(base.source.clone()));
        }
        targets.check_conditions(&base.conditions)?;
        targets.resolve_units(base.body_weight_n(), &base.source)?;
        Ok(Self {
            document: base.document(),
            parameters: base.calibration.clone(),
            base,
            targets,
        })
    }

    pub fn scenario(&self) -> &Scenario {
        &self.base
    }

    /// The scenario's own values, brought inside the bounds.
    pub fn initial_values(&self) -> Vec<f64> {
        self.parameters
            .iter()
            .map(|p| p.value.clamp(p.min, p.max))
            .collect()
    }

    pub fn bounds(&self) -> Vec<(f64, f64)> {
        self.parameters.iter().map(|p| (p.min, p.max)).collect()
    }

    /// The scenario document with `values` written in, each with `comment`
    /// (given its parameter) when one is wanted.
    pub fn document_with(
        &self,
        values: &[f64],
        comment: Option<&CommentFn<'_>>,
    ) -> ScenarioDocument {
        let mut doc = self.document.clone();
        for (p, &v) in self.parameters.iter().zip(values) {
            let note = comment.map(|c| c(p));
            doc.set_number(p.path.as_str(), v, note.as_deref())
                .expect("free parameters are numbers of the scenario (checked at load)");
        }
        doc
    }

    /// `values` rounded to a step of 1e-4 of each parameter's range (a power of
    /// ten), so that the fitted file reads well; the rounded point is what a
    /// fit reports and writes.
    pub fn rounded(&self, values: &[f64]) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(values)
            .map(|(p, &v)| {
                let step = 10f64.powf(((p.max - p.min) * 1e-4).log10().floor());
                ((v / step).round() * step).clamp(p.min, p.max)
            })
            .map(|v| format!("{v:.10}").parse().unwrap_or(v))
            .collect()
    }

    /// The fitted scenario: `values` written in, each commented with its
    /// bounds and the value it replaced (`source` says what it was fitted to).
    pub fn fitted_document(&self, values: &[f64], source: &str) -> ScenarioDocument {
        // Coordinates of one point share a line and so a comment.
        let line_of = |path: &str| match path.rsplit_once('[') {
            Some((head, tail)) if tail.ends_with(']') && !tail.contains('.') => head.to_string(),
            _ => path.to_string(),
        };
        let note = |p: &FreeParameter| {
            let index = p.path.strip_prefix(&line_of(&p.path)).unwrap_or("");
            format!(
                "{index}{}calibrated within [{}, {}], was {}",
                if index.is_empty() { "" } else { " " },
                crate::format::format_number(p.min),
                crate::format::format_number(p.max),
                crate::format::format_number(p.value)
            )
        };
        let comment = |p: &FreeParameter| {
            let line = line_of(&p.path);
            let notes: Vec<String> = self
                .parameters
                .iter()
                .filter(|q| line_of(&q.path) == line)
                .map(note)
                .collect();
            format!("{}; fitted to {source}", notes.join("; "))
        };
        self.document_with(values, Some(&comment))
    }

    /// Solves the study with `values` and scores it; `None` where the scenario
    /// rejects the values.
    pub fn evaluate(&self, values: &[f64]) -> Option<Evaluation> {
        let scenario = self
            .base
            .reparse_document(&mut self.document_with(values, None))
            .ok()?;
        let study = scenario.run_study();
        let results: Vec<TargetResult> = self
            .targets
            .targets
            .iter()
            .map(|t| t.evaluate(&study))
            .collect();
        let (infeasible_fraction, unreachable_fraction) = failure_fractions(&scenario, &study);
        let penalties = self.targets.penalties;
        let cost = self
            .targets
            .targets
            .iter()
            .zip(&results)
            .map(|(t, r)| t.weight * r.error * r.error)
            .sum::<f64>()
            + penalties.infeasible * infeasible_fraction
            + penalties.unreachable * unreachable_fraction;
        Some(Evaluation {
            values: values.to_vec(),
            results,
            infeasible_fraction,
            unreachable_fraction,
            cost,
            scenario,
            study,
        })
    }

    /// The cost of `values` ([`REJECTED_COST`] where the scenario rejects
    /// them).
    pub fn cost(&self, values: &[f64]) -> f64 {
        self.evaluate(values).map_or(REJECTED_COST, |e| e.cost)
    }

    /// Runs the search.
    pub fn run(&self, options: &SearchOptions, progress: &Progress) -> SearchResult {
        minimise(
            &|x: &[f64]| self.cost(x),
            &self.bounds(),
            &self.initial_values(),
            options,
            progress,
        )
    }
}

/// The fraction of samples that are infeasible over every condition, and of
/// compensation-window samples that are unreachable over the compensated
/// conditions.
fn failure_fractions(scenario: &Scenario, study: &StudyResult) -> (f64, f64) {
    let total: usize = study.conditions.iter().map(|c| c.samples.len()).sum();
    // A hamstring insertion inside the action circle is a geometry error
    // (docs/model.md §3): such a sample counts as infeasible too.
    let infeasible: usize = study
        .conditions
        .iter()
        .flat_map(|c| &c.samples)
        .filter(|s| s.status == Status::Infeasible || s.insertion_inside_circle)
        .count();
    let (mut window, mut unreachable) = (0usize, 0usize);
    for (condition, result) in scenario.conditions.iter().zip(&study.conditions) {
        if let ActivationRule::Compensate(comp) = &condition.rule {
            for s in &result.samples {
                if comp.in_window(s.pct) {
                    window += 1;
                    unreachable += usize::from(s.status == Status::Unreachable);
                }
            }
        }
    }
    let fraction = |n: usize, of: usize| if of == 0 { 0.0 } else { n as f64 / of as f64 };
    (fraction(infeasible, total), fraction(unreachable, window))
}
