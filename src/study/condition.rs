//! What a study is made of: conditions (a knee and a hamstring activation
//! rule) and their results (docs/model.md §6).

use crate::ligament::LigamentSet;
use crate::solver::{SampleSolution, Status, count_status};

/// How the hamstring activation of a condition is chosen at each sample.
#[derive(Debug, Clone, PartialEq)]
pub enum ActivationRule {
    /// The scenario's normal activation curve.
    Normal,
    /// The knee's minimum activation (docs/model.md §6).
    Minimum,
    /// The knee's minimum activation, raised to a floor where it is lower:
    /// as little hamstring force as walking needs, but never less than the
    /// floor (docs/model.md §6).
    Floor(f64),
    /// The same activation on every sample.
    Constant(f64),
    /// Compensation of a deficient knee toward a healthy one.
    Compensate(Compensation),
}

/// Compensation by a fraction of the extra ATT, in a window of the cycle
/// (docs/model.md §6).
#[derive(Debug, Clone, PartialEq)]
pub struct Compensation {
    /// `c`: 0 leaves the deficient ATT, 1 brings it back to the healthy one.
    pub fraction: f64,
    /// Start and end of the window (% of cycle), inclusive.
    pub window_pct: (f64, f64),
    /// The condition whose ATT is the goal.
    pub healthy: String,
    /// The uncompensated condition whose ATT is to be reduced.
    pub deficient: String,
    /// The highest activation tried.
    pub cap: f64,
}

/// The default activation cap of a compensation search.
pub const DEFAULT_CAP: f64 = 3.0;

/// One condition of a study: a named knee and activation rule.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    pub name: String,
    /// The ligaments cut in this knee.
    pub cut: LigamentSet,
    pub rule: ActivationRule,
    /// The condition of another scenario it was edited from, where a saved
    /// edit says so (`edited-from`): the one it is compared with.
    pub edited_from: Option<String>,
}

impl Condition {
    /// The condition of `conditions` (another knee's) this one is compared
    /// with: the one of its name, else the one it was edited from, else one
    /// edited from the same condition, else one edited from it
    /// (`edited-from` names the first scenario's condition through later
    /// saves); the first in the file where several.
    pub fn counterpart_in(&self, conditions: &[Condition]) -> Option<usize> {
        let named = |n: &str| conditions.iter().position(|o| o.name == n);
        let origin = self.edited_from.as_deref();
        named(&self.name)
            .or_else(|| origin.and_then(named))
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
                    .position(|o| o.edited_from.as_deref() == Some(self.name.as_str()))
            })
    }
}

/// One condition's results over the cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionResult {
    pub name: String,
    pub cut: LigamentSet,
    pub samples: Vec<SampleSolution>,
}

impl ConditionResult {
    pub fn count(&self, status: Status) -> usize {
        count_status(&self.samples, status)
    }
}

impl Compensation {
    /// Whether a sample at `pct` of the cycle lies in the window (inclusive):
    /// the one test of "in the window" for the search and for whatever counts
    /// its samples.
    pub fn in_window(&self, pct: f64) -> bool {
        (self.window_pct.0..=self.window_pct.1).contains(&pct)
    }
}

/// A study's results, in the order of its conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyResult {
    pub conditions: Vec<ConditionResult>,
    /// What a user should know: samples where the normal activation is below
    /// the minimum, geometry errors.
    pub warnings: Vec<String>,
}

impl StudyResult {
    pub fn condition(&self, name: &str) -> Option<&ConditionResult> {
        self.conditions.iter().find(|c| c.name == name)
    }
}

/// A name that is none of a study's conditions.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("no condition named {name:?}: expected one of {}", known.join(", "))]
pub struct UnknownCondition {
    pub name: String,
    pub known: Vec<String>,
}

impl UnknownCondition {
    pub fn new<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Self {
        Self {
            name: name.to_string(),
            known: known.into_iter().map(str::to_string).collect(),
        }
    }
}

/// The position of the condition named `name` among `conditions`.
pub fn condition_index(conditions: &[Condition], name: &str) -> Result<usize, UnknownCondition> {
    conditions
        .iter()
        .position(|c| c.name == name)
        .ok_or_else(|| UnknownCondition::new(name, conditions.iter().map(|c| c.name.as_str())))
}
