//! What a robustness study keeps: the plan every shard of a run shares, and
//! per knee only what the report needs (its sampled values, each condition's
//! sample counts and headline peaks, each claim's outcome), so that many
//! knees fit in memory and shard files stay small.

use serde::{Deserialize, Serialize};

use super::claims::{ClaimSet, excess_att_mm};
use super::expression::{ClaimOutcome, Tolerance};
use crate::outputs::{self, Output};
use crate::scenario::{FreeParameter, Scenario, ScenarioDocument};
use crate::solver::Status;
use crate::study::{ActivationRule, StudyResult};
use crate::summary::peak;

/// How many of the catalogue's headline outputs a robustness study follows:
/// ATT, the hamstring and quadriceps activations, TF and PF contact and the
/// two ACL bundles' AP forces (the published figures are AP).
pub const HEADLINE_COUNT: usize = 7;

/// The outputs a robustness study follows, in their headline order.
pub fn headline_outputs() -> Vec<&'static Output> {
    outputs::headlines(HEADLINE_COUNT)
}

/// A claim as the report shows it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClaimText {
    pub name: String,
    pub sentence: String,
    pub holds: String,
}

/// What every shard of a run shares: the scenario, the sampling, what is
/// followed, and the scenario's own study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The scenario's name and where it was read from.
    pub scenario: String,
    pub source: String,
    /// The SHA-256 of the scenario's text as read (before `edits`): shards of
    /// different texts do not merge, whatever their names.
    pub scenario_sha256: String,
    /// The values changed from that text for the run (`--set`), so that a
    /// merged report says what its knees were sampled around.
    #[serde(default)]
    pub edits: Vec<crate::provenance::Edit>,
    /// The table the bounds come from (`calibration` or `robustness`).
    pub table: String,
    pub samples: usize,
    pub seed: u64,
    pub parameters: Vec<FreeParameter>,
    pub conditions: Vec<String>,
    /// The compensated conditions among them.
    pub compensated: Vec<String>,
    /// The outputs followed (catalogue keys).
    pub outputs: Vec<String>,
    /// The claims file, its claims, the tolerance of their comparisons and
    /// the excess ATT (mm) a compensated condition needs to be compared.
    pub claims_file: String,
    pub claims: Vec<ClaimText>,
    pub tolerance: Tolerance,
    pub min_excess_att_mm: f64,
    /// The scenario's own study; for named knees, the first knee's.
    pub reference: KneeStudy,
    /// Named knees (`--knees`), in order: then `samples` is their number, the
    /// parameters are the values in which their scenarios differ and the
    /// seed is unused. Empty for sampled knees.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub knees: Vec<KneeFile>,
    /// For named knees, what else their scenarios differ in, by path (a
    /// switch, a table only some have), named but not compared.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub other_differences: Vec<String>,
}

/// One named knee: its label, the file it was read from (and its SHA-256),
/// its gait data, and its values of the plan's parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KneeFile {
    pub label: String,
    pub file: String,
    pub sha256: String,
    pub gait: String,
    /// The SHA-256 of the gait data as read.
    pub gait_sha256: String,
    pub values: Vec<f64>,
}

/// One condition of one knee.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConditionRecord {
    pub solved: usize,
    pub infeasible: usize,
    pub unreachable: usize,
    /// The peak of each followed output (in the plan's order), `None` where no
    /// solved sample has it.
    pub peaks: Vec<Option<f64>>,
    /// For a compensated condition, the excess ATT it has to remove (mm: the
    /// largest excess of its deficient knee's ATT over its healthy knee's in
    /// its window); `None` for another condition, or where no sample of the
    /// window has both knees solved.
    pub excess_att_mm: Option<f64>,
}

/// One knee's study, as kept.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KneeStudy {
    /// In the plan's order of conditions.
    pub conditions: Vec<ConditionRecord>,
    /// In the plan's order of claims.
    pub claims: Vec<ClaimOutcome>,
    /// Each claim's margin (in the plan's order of claims): the smallest of
    /// its comparisons' differences relative to the larger value, 0 where
    /// the two are tied within the tolerance (docs/model.md §11.6); `None`
    /// where the claim is not defined. Records written before margins were
    /// kept have none.
    #[serde(default)]
    pub margins: Vec<Option<f64>>,
}

/// A knee's outcome: its study, or why the scenario refused its values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum KneeResult {
    Studied(KneeStudy),
    Rejected(String),
}

/// One sampled knee.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KneeRecord {
    /// Its place among the run's samples, from 0.
    pub knee: usize,
    /// Its values, in the plan's order of parameters.
    pub values: Vec<f64>,
    pub result: KneeResult,
}

impl KneeStudy {
    /// What is kept of a study of `scenario`: counts and peaks of every
    /// condition, and every claim's outcome on it (`document` is the knee's
    /// scenario).
    pub fn of(
        study: &StudyResult,
        scenario: &Scenario,
        claims: &ClaimSet,
        document: &mut ScenarioDocument,
    ) -> Self {
        let outputs = headline_outputs();
        let conditions = study
            .conditions
            .iter()
            .map(|c| ConditionRecord {
                excess_att_mm: match scenario.condition(&c.name).map(|c| &c.rule) {
                    Some(ActivationRule::Compensate(comp)) => excess_att_mm(study, comp),
                    _ => None,
                },
                solved: c.count(Status::Solved),
                infeasible: c.count(Status::Infeasible),
                unreachable: c.count(Status::Unreachable),
                peaks: outputs
                    .iter()
                    .map(|o| peak(o, &c.samples).map(|p| p.value))
                    .collect(),
            })
            .collect();
        let (claims, margins) = claims
            .evaluate_with_margins(study, scenario, document)
            .into_iter()
            .unzip();
        Self {
            conditions,
            claims,
            margins,
        }
    }
}

impl Plan {
    /// Whether its knees are named (`--knees`) rather than sampled.
    pub fn is_named(&self) -> bool {
        !self.knees.is_empty()
    }

    /// The plan of a run on `scenario` (its study already solved as
    /// `reference`).
    pub fn new(
        scenario: &Scenario,
        claims: &ClaimSet,
        samples: usize,
        seed: u64,
        reference: KneeStudy,
    ) -> Self {
        let (table, parameters) = scenario.robustness_bounds();
        Self {
            scenario: scenario.name.clone(),
            source: scenario.source.clone(),
            scenario_sha256: scenario.sha256(),
            edits: Vec::new(),
            table: table.name().to_string(),
            samples,
            seed,
            parameters: parameters.to_vec(),
            conditions: scenario.conditions.iter().map(|c| c.name.clone()).collect(),
            compensated: scenario
                .conditions
                .iter()
                .filter(|c| matches!(c.rule, ActivationRule::Compensate(_)))
                .map(|c| c.name.clone())
                .collect(),
            outputs: headline_outputs().iter().map(|o| o.key.clone()).collect(),
            claims_file: claims.file.clone(),
            claims: claims
                .claims
                .iter()
                .map(|c| ClaimText {
                    name: c.name.clone(),
                    sentence: c.sentence.clone(),
                    holds: c.holds.clone(),
                })
                .collect(),
            tolerance: claims.tolerance,
            min_excess_att_mm: claims.min_excess_att_mm,
            reference,
            knees: Vec::new(),
            other_differences: Vec::new(),
        }
    }
}
