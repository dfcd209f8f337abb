//! Running a study: every condition over every sample, the knees' minimum
//! activations shared by the conditions on each knee, the compensated
//! conditions after the ones they refer to (docs/model.md §6).

use rayon::prelude::*;

use super::compensation;
use super::condition::{ActivationRule, Condition, ConditionResult, StudyResult};
use super::minimum::minimum_activations;
use crate::ligament::LigamentSet;
use crate::loads::KneeLoads;
use crate::params::KneeModel;
use crate::solver::{
    SampleProblem, SampleSolution, geometries, problems_sharing, solve_problems_where,
};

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
            ActivationRule::Floor(floor) => {
                k.minimum.iter().map(|m| m.map(|m| m.max(*floor))).collect()
            }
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
