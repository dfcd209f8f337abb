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
    let mut previous_x0 = None;
    let mut previous_s = None;
    let samples = loads
        .iter()
        .zip(activation)
        .map(|(l, &a)| {
            let solution = SampleProblem::new(model, *l, a, cut)
                .with_patella_hint(previous_s)
                .solve(previous_x0);
            if let Some(eq) = &solution.equilibrium {
                previous_x0 = Some(eq.x0);
                previous_s = Some(eq.patella.s);
            }
            solution
        })
        .collect();
    CycleSolution { samples }
}
