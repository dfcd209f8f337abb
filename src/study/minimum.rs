//! The minimum hamstring activation (docs/model.md §6): the smallest `a_H ≥ 0`,
//! to 1e-3, at which a sample has a feasible equilibrium.

use std::cell::Cell;

use crate::solver::{SampleProblem, Status, WarmStart};

/// The scan's step: feasibility need not be monotone in `a_H`, so it is
/// scanned upward and the first feasible step refined.
pub const MIN_ACTIVATION_STEP: f64 = 0.05;
/// The highest activation tried; above it a sample has no minimum.
pub const MIN_ACTIVATION_LIMIT: f64 = 3.0;
/// The bisection's resolution.
pub const ACTIVATION_TOLERANCE: f64 = 1e-3;
/// A minimum whose tendon carries at most this (N) is bound by the tendon:
/// the extensors are slack there to the activation's resolution.
const TENDON_BOUND_N: f64 = 1.0;

/// The minimum activation of every sample: 0 where the sample is feasible with
/// no hamstring force, `None` where no activation up to the limit is feasible.
pub fn minimum_activations(problems: &[SampleProblem<'_>]) -> Vec<Option<f64>> {
    let warm = Cell::new(WarmStart::default());
    problems
        .iter()
        .map(|problem| {
            let loaded = minimum_with_extensors_loaded(problem, &warm);
            if !problem.extensors_may_go_slack() || loaded == Some(0.0) {
                return loaded;
            }
            // The equilibrium with the extensors slack is another branch: the
            // minimum is the lower of the two (docs/model.md §5.5). Where the
            // loaded branch's minimum is bound by the tendon it is that
            // branch's equilibrium already, and the loaded one is kept.
            if let Some(a) = loaded
                && problem
                    .solve(a, warm.get())
                    .equilibrium
                    .is_some_and(|eq| eq.tendon_tension <= TENDON_BOUND_N)
            {
                return loaded;
            }
            match problem.slack_extensors(MIN_ACTIVATION_LIMIT) {
                Some(slack)
                    if loaded.is_none_or(|a| slack.activation < a - ACTIVATION_TOLERANCE) =>
                {
                    problem.keep(slack);
                    Some(slack.activation)
                }
                _ => loaded,
            }
        })
        .collect()
}

/// The minimum activation with the extensor mechanism loaded (`T > 0`).
fn minimum_with_extensors_loaded(
    problem: &SampleProblem<'_>,
    warm: &Cell<WarmStart>,
) -> Option<f64> {
    // Each feasible solution is the next search's warm start.
    let solve = |a: f64| {
        let s = problem.solve(a, warm.get());
        if s.status == Status::Solved
            && let Some(w) = WarmStart::from_solution(&s)
        {
            warm.set(w);
        }
        s
    };
    let mut feasible = |a: f64| solve(a).status == Status::Solved;
    if feasible(0.0) {
        return Some(0.0);
    }
    let steps = (MIN_ACTIVATION_LIMIT / MIN_ACTIVATION_STEP).round() as usize;
    let mut below = 0.0;
    for k in 1..=steps {
        let a = MIN_ACTIVATION_STEP * k as f64;
        let s = solve(a);
        if let (Status::Solved, Some(eq)) = (s.status, s.equilibrium) {
            return Some(refine(problem, below, a, &eq, &mut feasible));
        }
        below = a;
    }
    None
}

/// The feasibility threshold in `(lo, hi]`, where `lo` is infeasible and `hi`
/// feasible with the equilibrium `at_hi`: found along the branch of equilibria
/// through `at_hi` where that works and the result checks out (feasible at it,
/// infeasible just below by more than the tolerance), by bisection otherwise.
fn refine(
    problem: &SampleProblem<'_>,
    lo: f64,
    hi: f64,
    at_hi: &crate::solver::Equilibrium,
    feasible: &mut impl FnMut(f64) -> bool,
) -> f64 {
    if let Some(threshold) = problem.feasibility_threshold(at_hi, lo) {
        // Just above the threshold, where the margin is positive.
        let a = (threshold + THRESHOLD_OFFSET).min(hi);
        if feasible(a) && (a - ACTIVATION_TOLERANCE <= lo || !feasible(a - ACTIVATION_TOLERANCE)) {
            return a;
        }
    }
    bisect(lo, hi, feasible)
}

/// How far above the branch's exact threshold the minimum is reported.
const THRESHOLD_OFFSET: f64 = 1e-6;

/// The smallest activation in `(lo, hi]` that passes `test`, to
/// [`ACTIVATION_TOLERANCE`], given that `hi` passes and `lo` does not.
pub fn bisect(mut lo: f64, mut hi: f64, test: &mut impl FnMut(f64) -> bool) -> f64 {
    while hi - lo > ACTIVATION_TOLERANCE {
        let mid = 0.5 * (lo + hi);
        if test(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}
