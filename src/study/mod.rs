//! Studies (docs/model.md §6): conditions — a knee and a hamstring activation
//! rule — solved over the whole gait cycle, with the minimum activation of each
//! knee and the compensation of a deficient knee toward a healthy one.

mod compensation;
mod minimum;

use rayon::prelude::*;

use crate::ligament::LigamentSet;
use crate::loads::KneeLoads;
use crate::params::KneeModel;
use crate::solver::{
    SampleProblem, SampleSolution, Status, geometries, problems_sharing, solve_problems_where,
};

pub use compensation::{REACH_TOLERANCE_MM, WINDOW_EXCESS_MM};
pub use minimum::{MIN_ACTIVATION_LIMIT, MIN_ACTIVATION_STEP, minimum_activations};

/// How the hamstring activation of a condition is chosen at each sample.
#[derive(Debug, Clone, PartialEq)]
pub enum ActivationRule {
    /// The scenario's normal activation curve.
    Normal,
    /// The knee's minimum activation (docs/model.md §6).
    Minimum,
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
        self.samples.iter().filter(|s| s.status == status).count()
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

/// A knee's per-sample problems and minimum activations, shared by every
/// condition on that knee.
struct KneeCache<'a> {
    cut: LigamentSet,
    problems: Vec<SampleProblem<'a>>,
    minimum: Vec<Option<f64>>,
}

/// Runs a study: every condition over every sample of `loads`, with `normal`
/// the normal activation at each sample. Conditions must be valid (references
/// exist and are not themselves compensated), as a loaded scenario's are.
pub fn run(
    model: &KneeModel,
    loads: &[KneeLoads],
    normal: &[f64],
    conditions: &[Condition],
) -> StudyResult {
    assert_eq!(
        loads.len(),
        normal.len(),
        "one normal activation per sample"
    );
    let mut cuts: Vec<LigamentSet> = Vec::new();
    for c in conditions {
        if !cuts.contains(&c.cut) {
            cuts.push(c.cut);
        }
    }
    let geometries = geometries(model, loads);
    let knees: Vec<KneeCache<'_>> = cuts
        .par_iter()
        .map(|&cut| {
            let problems = problems_sharing(&geometries, cut);
            let minimum = minimum_activations(&problems);
            KneeCache {
                cut,
                problems,
                minimum,
            }
        })
        .collect();
    let knee = |cut: LigamentSet| {
        knees
            .iter()
            .find(|k| k.cut == cut)
            .expect("every knee is cached")
    };

    // Conditions that depend on no other first, then the compensated ones.
    let solve_base = |c: &Condition| -> Option<ConditionResult> {
        let k = knee(c.cut);
        let activation: Vec<Option<f64>> = match &c.rule {
            ActivationRule::Normal => normal.iter().copied().map(Some).collect(),
            ActivationRule::Minimum => k.minimum.clone(),
            ActivationRule::Constant(a) => vec![Some(*a); loads.len()],
            ActivationRule::Compensate(_) => return None,
        };
        let samples = solve_problems_where(&k.problems, &activation).samples;
        Some(ConditionResult {
            name: c.name.clone(),
            cut: c.cut,
            samples,
        })
    };
    let base: Vec<Option<ConditionResult>> = conditions.par_iter().map(solve_base).collect();
    let find = |name: &str| base.iter().flatten().find(|r| r.name == name);
    let compensated: Vec<Option<ConditionResult>> = conditions
        .par_iter()
        .map(|c| match &c.rule {
            ActivationRule::Compensate(comp) => {
                let healthy = find(&comp.healthy).expect("validated reference");
                let deficient = find(&comp.deficient).expect("validated reference");
                Some(ConditionResult {
                    name: c.name.clone(),
                    cut: c.cut,
                    samples: compensation::compensate(
                        &knee(c.cut).problems,
                        normal,
                        comp,
                        healthy,
                        deficient,
                    ),
                })
            }
            _ => None,
        })
        .collect();
    let mut results: Vec<ConditionResult> = base
        .into_iter()
        .zip(compensated)
        .map(|(b, c)| b.or(c).expect("every condition is solved once"))
        .collect();

    let mut warnings = Vec::new();
    for (c, r) in conditions.iter().zip(&mut results) {
        let minimum = &knee(c.cut).minimum;
        for (s, m) in r.samples.iter_mut().zip(minimum) {
            s.min_activation = *m;
        }
        if c.rule == ActivationRule::Normal
            && let Some(at) = pct_list(&r.samples, |s| {
                s.min_activation.is_none_or(|m| s.activation < m)
            })
        {
            warnings.push(format!(
                "condition `{}`: the normal hamstring activation is below the minimum activation at {at}",
                c.name
            ));
        }
        if let Some(at) = pct_list(&r.samples, |s| s.insertion_inside_circle) {
            warnings.push(format!(
                "condition `{}`: a hamstring insertion lies inside the action circle at {at} (its line of action is not physical there)",
                c.name
            ));
        }
    }
    StudyResult {
        conditions: results,
        warnings,
    }
}

/// The % of cycle of the samples `pick` picks, as a list (`None` when none is).
fn pct_list(samples: &[SampleSolution], pick: impl Fn(&SampleSolution) -> bool) -> Option<String> {
    let picked: Vec<String> = samples
        .iter()
        .filter(|s| pick(s))
        .map(|s| format!("{}%", s.pct))
        .collect();
    (!picked.is_empty()).then(|| picked.join(", "))
}
