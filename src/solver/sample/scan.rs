//! The searches over the whole X0 range (docs/model.md §5.4): the roots of
//! `H` between scan points, the feasible one nearest X_ref kept, and the
//! brute-force solve the fast one is tested against.

use super::super::pose::Inner;
use super::super::roots::{Bracket, brackets};
use super::super::solution::{
    Equilibrium, FeasibilityCheck, Infeasibility, PatellaGap, SampleSolution,
};
use super::SampleProblem;

/// The brute-force scan's spacing (mm).
const EXHAUSTIVE_SCAN_STEP_MM: f64 = 0.25;

impl SampleProblem<'_> {
    /// Solves the sample by brute force: every root of the patella's balance and
    /// of `H` on a 0.25 mm scan of the whole X0 range, the feasible one nearest
    /// X_ref kept. The reference the fast [`solve`](Self::solve) is tested against.
    pub fn solve_exhaustive(&self, activation: f64) -> SampleSolution {
        let values = self
            .geometry
            .x0_grid(EXHAUSTIVE_SCAN_STEP_MM)
            .map(|x| (x, self.residual(x, activation, Inner::Scan)));
        match self.best_root(values, activation, Inner::Scan, None) {
            (Some(eq), _) => self.solved(eq, activation),
            (None, failure) => self.infeasible(activation, failure),
        }
    }

    /// Of the roots of `H` between consecutive scan points `(x, H(x))`, the
    /// feasible one nearest X_ref, or else the failure of the root nearest X_ref.
    /// `known` is a root already found to be infeasible: the interval holding it
    /// is not searched again.
    pub(super) fn best_root(
        &self,
        values: impl Iterator<Item = (f64, f64)>,
        activation: f64,
        inner: Inner<'_>,
        known: Option<(f64, FeasibilityCheck)>,
    ) -> (Option<Equilibrium>, Option<Infeasibility>) {
        let x_ref = self.geometry.model.params.x_ref;
        let mut best: Option<Equilibrium> = None;
        let mut failure: Option<(f64, FeasibilityCheck)> =
            known.map(|(x, c)| ((x - x_ref).abs(), c));
        let mut previous: Option<(f64, f64)> = None;
        // The last pose the patella could be placed at, and the gap nearest
        // X_ref across which `H` changes sign: the tibia's equilibrium lies
        // where the patella has none.
        let mut placed: Option<(f64, f64)> = None;
        let mut gap: Option<(f64, f64)> = None;
        for (b, h_b) in values {
            if !h_b.is_nan() {
                if let Some((a, h_a)) = placed
                    && previous.is_some_and(|(_, h)| h.is_nan())
                    && (h_a < 0.0) != (h_b < 0.0)
                    && gap.is_none_or(|(ga, gb): (f64, f64)| {
                        ((a + b) / 2.0 - x_ref).abs() < ((ga + gb) / 2.0 - x_ref).abs()
                    })
                {
                    gap = Some((a, b));
                }
                placed = Some((b, h_b));
            }
            let holds_known = |a: f64| known.is_some_and(|(x, _)| a <= x && x <= b);
            if let Some((a, h_a)) = previous
                && brackets(h_a, h_b)
                && !holds_known(a)
                && let Some((pose, x0)) = self.root_in(
                    Bracket {
                        a,
                        fa: h_a,
                        b,
                        fb: h_b,
                    },
                    activation,
                    inner,
                )
            {
                let check = self.feasibility(&pose, activation);
                let distance = (x0 - x_ref).abs();
                if check.feasible() {
                    if best.is_none_or(|b| distance < (b.x0 - x_ref).abs()) {
                        best = Some(self.equilibrium_of(&pose, x0, activation));
                    }
                } else if failure.is_none_or(|(d, _)| distance < d) {
                    failure = Some((distance, check));
                }
            }
            previous = Some((b, h_b));
        }
        let why = match (failure, gap) {
            (Some((_, check)), _) => Some(Infeasibility::Violates(check)),
            (None, Some((a, b))) => Some(Infeasibility::PatellaUnbalanced(PatellaGap {
                att_from_mm: x_ref - b,
                att_to_mm: x_ref - a,
            })),
            (None, None) => None,
        };
        (best, why)
    }
}
