//! One gait cycle: every sample solved in order, each warm-started from the
//! previous solved sample.

use crate::ligament::LigamentSet;
use crate::loads::KneeLoads;
use crate::params::KneeModel;

use super::sample::{SampleProblem, SampleSolution, Status};

/// The solutions of every sample of one cycle for one knee and activation.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleSolution {
    pub samples: Vec<SampleSolution>,
}

impl CycleSolution {
    pub fn count(&self, status: Status) -> usize {
        self.samples.iter().filter(|s| s.status == status).count()
    }
}

/// Solves every sample of `loads` with the hamstring activation `activation[i]`
/// and the ligaments in `cut` removed.
pub fn solve_cycle(
    model: &KneeModel,
    loads: &[KneeLoads],
    activation: &[f64],
    cut: LigamentSet,
) -> CycleSolution {
    assert_eq!(loads.len(), activation.len(), "one activation per sample");
    // The last two solved samples' X0 (newest first) and the last patella root.
    let mut recent_x0: [Option<f64>; 2] = [None, None];
    let mut previous_s = None;
    let samples = loads
        .iter()
        .zip(activation)
        .map(|(l, &a)| {
            // Start where the last two solutions point (a linear extrapolation),
            // or at the last one.
            let start = match recent_x0 {
                [Some(x1), Some(x2)] => Some(2.0 * x1 - x2),
                [x1, _] => x1,
            };
            let solution = SampleProblem::new(model, *l, a, cut)
                .with_patella_hint(previous_s)
                .solve(start);
            match &solution.equilibrium {
                Some(eq) => {
                    recent_x0 = [Some(eq.x0), recent_x0[0]];
                    previous_s = Some(eq.patella.s);
                }
                // A gap breaks the trend: start the next from the last solution.
                None => recent_x0[1] = None,
            }
            solution
        })
        .collect();
    CycleSolution { samples }
}
