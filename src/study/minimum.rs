//! The minimum hamstring activation (docs/model.md §6): the smallest `a_H ≥ 0`,
//! to 1e-3, at which a sample has a feasible equilibrium.

use crate::solver::{SampleProblem, Status, WarmStart};

/// The scan's step: feasibility need not be monotone in `a_H`, so it is
/// scanned upward and the first feasible step refined.
pub const MIN_ACTIVATION_STEP: f64 = 0.05;
/// The highest activation tried; above it a sample has no minimum.
pub const MIN_ACTIVATION_LIMIT: f64 = 3.0;
/// The bisection's resolution.
pub const ACTIVATION_TOLERANCE: f64 = 1e-3;

/// The minimum activation of every sample: 0 where the sample is feasible with
/// no hamstring force, `None` where no activation up to the limit is feasible.
pub fn minimum_activations(problems: &[SampleProblem<'_>]) -> Vec<Option<f64>> {
    let mut warm = WarmStart::default();
    problems
        .iter()
        .map(|problem| {
            let mut feasible = |a: f64| {
                let s = problem.solve(a, warm);
                match WarmStart::from_solution(&s) {
                    Some(w) if s.status == Status::Solved => {
                        warm = w;
                        true
                    }
                    _ => false,
                }
            };
            if feasible(0.0) {
                return Some(0.0);
            }
            let steps = (MIN_ACTIVATION_LIMIT / MIN_ACTIVATION_STEP).round() as usize;
            let mut below = 0.0;
            for k in 1..=steps {
                let a = MIN_ACTIVATION_STEP * k as f64;
                if feasible(a) {
                    return Some(bisect(below, a, &mut feasible));
                }
                below = a;
            }
            None
        })
        .collect()
}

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
