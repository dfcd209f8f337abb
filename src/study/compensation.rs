//! Compensation of a deficient knee (docs/model.md §6): in a window of the
//! cycle, the smallest hamstring activation at or above the deficient knee's
//! own (the normal activation, in the published study) that brings ATT down
//! by a fraction of its excess over the healthy knee.

use super::condition::{Compensation, ConditionResult};
use super::minimum::bisect;
use crate::solver::{SampleProblem, SampleSolution, Status, WarmStart};

/// The deficient ATT must exceed the healthy one by more than this (mm) for a
/// sample to get a target.
pub const WINDOW_EXCESS_MM: f64 = 1e-9;
/// A solution reaches its target when its ATT is at most target + this (mm):
/// the solver's own precision, so that a fraction of 0 reproduces the deficient
/// knee exactly.
pub const REACH_TOLERANCE_MM: f64 = 1e-9;
/// The upward scan's step in activation.
pub const SCAN_STEP: f64 = 0.25;

/// Every sample of a compensated condition. Each starts from the deficient
/// condition's activation at that sample; where that condition has none (no
/// feasible activation), neither has this one.
pub fn compensate(
    problems: &[SampleProblem<'_>],
    comp: &Compensation,
    healthy: &ConditionResult,
    deficient: &ConditionResult,
) -> Vec<SampleSolution> {
    problems
        .iter()
        .enumerate()
        .map(|(i, problem)| {
            let d = &deficient.samples[i];
            let base = d.activation;
            if !base.is_finite() {
                return problem.without_activation();
            }
            let warm = WarmStart::from_solution(d).unwrap_or_default();
            let target = target_att(comp, problem.loads().pct, d, &healthy.samples[i]);
            match target {
                Some(target) => compensate_sample(problem, base, target, comp.cap, warm),
                None => problem.solve(base, warm),
            }
        })
        .collect()
}

/// The ATT target of a sample, where it has one: in the window, both knees
/// solved, and the deficient ATT above the healthy one.
fn target_att(
    comp: &Compensation,
    pct: f64,
    deficient: &SampleSolution,
    healthy: &SampleSolution,
) -> Option<f64> {
    if !comp.in_window(pct) {
        return None;
    }
    let (d, h) = (deficient.equilibrium?, healthy.equilibrium?);
    if deficient.status != Status::Solved
        || healthy.status != Status::Solved
        || d.att - h.att <= WINDOW_EXCESS_MM
    {
        return None;
    }
    Some(d.att - comp.fraction * (d.att - h.att))
}

/// Tries the normal activation, then scans upward in steps of [`SCAN_STEP`]
/// to the cap, and refines the first step that reaches the target by
/// bisection. If none does, the sample is unreachable and reports the lowest-ATT
/// feasible solution among the scan's steps above the normal activation (the
/// normal one only where no step above it is feasible): a decision, see the
/// README.
fn compensate_sample(
    problem: &SampleProblem<'_>,
    normal: f64,
    target: f64,
    cap: f64,
    mut warm: WarmStart,
) -> SampleSolution {
    let reaches = |s: &SampleSolution| {
        s.equilibrium
            .is_some_and(|eq| eq.att <= target + REACH_TOLERANCE_MM)
    };
    let mut solve = |a: f64| {
        let s = problem.solve(a, warm);
        if let Some(w) = WarmStart::from_solution(&s) {
            warm = w;
        }
        s
    };
    let at_normal = solve(normal);
    let mut solution = if reaches(&at_normal) {
        at_normal
    } else {
        let mut lowest: Option<SampleSolution> = None;
        let mut reached: Option<(f64, SampleSolution)> = None;
        let mut below = normal;
        while below < cap {
            let a = (below + SCAN_STEP).min(cap);
            let s = solve(a);
            if reaches(&s) {
                reached = Some((below, s));
                break;
            }
            if let Some(eq) = &s.equilibrium
                && lowest.is_none_or(|l| l.equilibrium.is_none_or(|le| eq.att < le.att))
            {
                lowest = Some(s);
            }
            below = a;
        }
        match reached {
            Some((lo, first)) => {
                // Refine between the last step that missed and the first that reached.
                let mut best = first;
                let mut test = |x: f64| {
                    let s = solve(x);
                    let ok = reaches(&s);
                    if ok {
                        best = s;
                    }
                    ok
                };
                bisect(lo, first.activation, &mut test);
                best
            }
            None => match lowest.or(at_normal.equilibrium.map(|_| at_normal)) {
                Some(mut s) => {
                    s.status = Status::Unreachable;
                    s
                }
                None => at_normal,
            },
        }
    };
    solution.att_target = Some(target);
    solution
}
