//! The knee compared with the edited one: a scenario of its own, read-only,
//! with its study, summaries and trade-off; its conditions are matched to
//! the edited knee's by name, or by the condition a saved edit was made from
//! (`edited-from`).

use super::work::TradeOffState;
use crate::scenario::Scenario;
use crate::study::{ActivationRule, Condition, StudyResult};
use crate::summary::{self, ConditionSummary};

/// A second knee, shown beside the edited one and never edited.
#[derive(Debug, Clone)]
pub struct Comparison {
    pub(super) scenario: Scenario,
    study: StudyResult,
    summaries: Vec<ConditionSummary>,
    pub(super) tradeoff: TradeOffState,
}

impl Comparison {
    pub(super) fn new(scenario: Scenario, study: StudyResult) -> Self {
        let summaries = summary::summarise(&study);
        Self {
            scenario,
            study,
            summaries,
            tradeoff: TradeOffState::Idle,
        }
    }

    /// The scenario's name (`paper-gastrocnemius`).
    pub fn name(&self) -> &str {
        &self.scenario.name
    }

    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    pub fn study(&self) -> &StudyResult {
        &self.study
    }

    /// Every condition's peaks, as [`App::summaries`] has the edited knee's.
    pub fn summaries(&self) -> &[ConditionSummary] {
        &self.summaries
    }

    /// Its trade-off, computed while the edited knee's is open.
    pub fn tradeoff(&self) -> &TradeOffState {
        &self.tradeoff
    }

    /// Its condition named `name`, if it has one.
    pub fn condition_named(&self, name: &str) -> Option<usize> {
        self.scenario.conditions.iter().position(|c| c.name == name)
    }

    /// Its condition to compare with `c`: the one of the same name, else the
    /// one `c` was edited from, else one edited from the same condition,
    /// else one edited from `c` (`edited-from` names the first scenario's
    /// condition through later saves); the first in the file where several.
    pub fn counterpart(&self, c: &Condition) -> Option<usize> {
        let conditions = &self.scenario.conditions;
        let origin = c.edited_from.as_deref();
        self.condition_named(&c.name)
            .or_else(|| origin.and_then(|n| self.condition_named(n)))
            .or_else(|| {
                origin.and_then(|n| {
                    conditions
                        .iter()
                        .position(|o| o.edited_from.as_deref() == Some(n))
                })
            })
            .or_else(|| {
                conditions
                    .iter()
                    .position(|o| o.edited_from.as_deref() == Some(c.name.as_str()))
            })
    }

    /// The compensated condition its trade-off is for: the counterpart of
    /// `c` if that is compensated, else its first compensated one.
    pub(super) fn compensated_condition(&self, c: Option<&Condition>) -> Option<usize> {
        let is_comp = |i: &usize| {
            matches!(
                self.scenario.conditions[*i].rule,
                ActivationRule::Compensate(_)
            )
        };
        c.and_then(|c| self.counterpart(c))
            .filter(is_comp)
            .or_else(|| (0..self.scenario.conditions.len()).find(is_comp))
    }

    pub(super) fn set_study(&mut self, study: StudyResult) {
        self.summaries = summary::summarise(&study);
        self.study = study;
    }

    pub(super) fn set_tradeoff(&mut self, state: TradeOffState) {
        self.tradeoff = state;
    }
}
