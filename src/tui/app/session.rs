//! A knee on screen: the scenario as loaded and as edited (its document is
//! the one source of every value), the study shown, its peaks and its
//! trade-off, and which requests for it are the newest. The edited knee and
//! the knee compared with it are both one; the compared one is never
//! edited. A compared knee's conditions are matched to the edited knee's by
//! name, or by the condition a saved edit was made from (`edited-from`).

use std::time::Duration;

use super::work::TradeOffState;
use crate::scenario::{Scenario, ScenarioDocument};
use crate::study::{ActivationRule, Compensation, Condition, StudyResult};
use crate::summary::{self, ConditionSummary};

/// One knee's scenario, document, results and requests.
#[derive(Debug, Clone)]
pub struct Session {
    /// The scenario as loaded, for `r` and to tell edited values.
    pub(super) original: Scenario,
    /// The edited file: every value the controls edit is written here.
    pub(super) doc: ScenarioDocument,
    /// The scenario as read from `doc` (kept, not re-read per frame).
    pub(super) scenario: Scenario,
    study: StudyResult,
    summaries: Vec<ConditionSummary>,
    solve_time: Duration,
    pub(super) tradeoff: TradeOffState,
    /// The ids of the newest study asked for (a solve or an open), of the
    /// study shown, and of the newest trade-off asked for: a result with
    /// another id is stale and dropped.
    pub(super) asked_study: u64,
    pub(super) shown_study: u64,
    pub(super) asked_tradeoff: u64,
}

impl Session {
    /// A knee whose study is done; `id` is the request it answers (0 for
    /// one solved before the first frame).
    pub(super) fn new(
        scenario: Scenario,
        study: StudyResult,
        solve_time: Duration,
        id: u64,
    ) -> Self {
        Self {
            original: scenario.clone(),
            doc: scenario.document(),
            summaries: summary::summarise(&study),
            scenario,
            study,
            solve_time,
            tradeoff: TradeOffState::Idle,
            asked_study: id,
            shown_study: id,
            asked_tradeoff: 0,
        }
    }

    /// A scenario solved here and now.
    pub(super) fn solved(scenario: Scenario) -> Self {
        let started = std::time::Instant::now();
        let study = scenario.run_study();
        Self::new(scenario, study, started.elapsed(), 0)
    }

    /// The scenario's name (`paper-gastrocnemius`).
    pub fn name(&self) -> &str {
        &self.scenario.name
    }

    /// The scenario as edited (as loaded, for a compared knee).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The study shown: the newest that has arrived.
    pub fn study(&self) -> &StudyResult {
        &self.study
    }

    /// Every condition's peaks.
    pub fn summaries(&self) -> &[ConditionSummary] {
        &self.summaries
    }

    /// How long the study shown took.
    pub fn solve_time(&self) -> Duration {
        self.solve_time
    }

    /// Its trade-off, computed while the trade-off is open.
    pub fn tradeoff(&self) -> &TradeOffState {
        &self.tradeoff
    }

    /// Whether a study asked for has not arrived yet.
    pub fn solving(&self) -> bool {
        self.asked_study != self.shown_study
    }

    /// Takes the study that answers request `id`, if that is the newest
    /// asked for; says whether it did.
    pub(super) fn take_study(&mut self, id: u64, study: StudyResult, time: Duration) -> bool {
        if id != self.asked_study {
            return false;
        }
        self.shown_study = id;
        self.summaries = summary::summarise(&study);
        self.study = study;
        self.solve_time = time;
        true
    }

    /// Its condition named `name`, if it has one.
    pub fn condition_named(&self, name: &str) -> Option<usize> {
        self.scenario.conditions.iter().position(|c| c.name == name)
    }

    /// Condition `i`'s compensation, if it is compensated.
    pub fn compensation(&self, i: usize) -> Option<&Compensation> {
        compensation(&self.scenario, i)
    }

    /// Its condition to compare with `c` (`Condition::counterpart_in`).
    pub fn counterpart(&self, c: &Condition) -> Option<usize> {
        c.counterpart_in(&self.scenario.conditions)
    }

    /// The compensated condition a compared knee's trade-off is for: the
    /// counterpart of `c` if that is compensated, else its first
    /// compensated one.
    pub(super) fn compensated_counterpart(&self, c: Option<&Condition>) -> Option<usize> {
        let is_comp = |i: &usize| self.compensation(*i).is_some();
        c.and_then(|c| self.counterpart(c))
            .filter(is_comp)
            .or_else(|| (0..self.scenario.conditions.len()).find(is_comp))
    }
}

/// Condition `i`'s compensation, if it is compensated.
pub(super) fn compensation(scenario: &Scenario, i: usize) -> Option<&Compensation> {
    match &scenario.conditions.get(i)?.rule {
        ActivationRule::Compensate(c) => Some(c),
        _ => None,
    }
}
