//! One gait cycle: every sample solved in order, each warm-started from the
//! solved samples before it.

use crate::ligament::LigamentSet;
use crate::loads::KneeLoads;
use crate::params::KneeModel;

use std::sync::Arc;

use super::pose::SampleGeometry;
use super::sample::SampleProblem;
use super::solution::{SampleSolution, WarmStart};

/// The solutions of every sample of one cycle for one knee and activation.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleSolution {
    pub samples: Vec<SampleSolution>,
}

/// Warm starts along a cycle: each sample starts where the last two solved
/// samples point (a linear extrapolation of X0), or at the last one.
#[derive(Debug, Clone, Copy, Default)]
pub struct CycleWarmStart {
    /// The last two solved samples' X0, newest first.
    recent_x0: [Option<f64>; 2],
    last: WarmStart,
}

impl CycleWarmStart {
    pub fn next(&self) -> WarmStart {
        let x0 = match self.recent_x0 {
            [Some(x1), Some(x2)] => Some(2.0 * x1 - x2),
            [x1, _] => x1,
        };
        WarmStart { x0, ..self.last }
    }

    /// Takes note of a sample's solution.
    pub fn record(&mut self, solution: &SampleSolution) {
        match WarmStart::from_solution(solution) {
            Some(warm) => {
                self.recent_x0 = [warm.x0, self.recent_x0[0]];
                self.last = warm;
            }
            // A gap breaks the trend: start the next from the last solution.
            None => self.recent_x0[1] = None,
        }
    }
}

/// The knee-independent geometry of every sample of a cycle, to share
/// between knees.
pub fn geometries<'a>(model: &'a KneeModel, loads: &[KneeLoads]) -> Vec<Arc<SampleGeometry<'a>>> {
    loads
        .iter()
        .map(|l| Arc::new(SampleGeometry::new(model, *l)))
        .collect()
}

/// The per-sample problems of one knee over a cycle, sharing the samples'
/// geometry.
pub fn problems_sharing<'a>(
    geometries: &[Arc<SampleGeometry<'a>>],
    cut: LigamentSet,
) -> Vec<SampleProblem<'a>> {
    geometries
        .iter()
        .map(|g| SampleProblem::sharing(Arc::clone(g), cut))
        .collect()
}

/// The per-sample problems of one knee over a cycle.
pub fn problems<'a>(
    model: &'a KneeModel,
    loads: &[KneeLoads],
    cut: LigamentSet,
) -> Vec<SampleProblem<'a>> {
    problems_sharing(&geometries(model, loads), cut)
}

/// Solves every sample with the hamstring activation `activation[i]`.
pub fn solve_problems(problems: &[SampleProblem<'_>], activation: &[f64]) -> CycleSolution {
    let activation: Vec<Option<f64>> = activation.iter().copied().map(Some).collect();
    solve_problems_where(problems, &activation)
}

/// Solves every sample that has an activation; a sample without one is
/// infeasible (no activation is).
pub fn solve_problems_where(
    problems: &[SampleProblem<'_>],
    activation: &[Option<f64>],
) -> CycleSolution {
    assert_eq!(
        problems.len(),
        activation.len(),
        "one activation per sample"
    );
    let mut warm = CycleWarmStart::default();
    let samples = problems
        .iter()
        .zip(activation)
        .map(|(problem, a)| {
            let solution = match a {
                Some(a) => problem.solve(*a, warm.next()),
                None => problem.without_activation(),
            };
            warm.record(&solution);
            solution
        })
        .collect();
    CycleSolution { samples }
}

/// Solves every sample of `loads` with the hamstring activation `activation[i]`
/// and the ligaments in `cut` removed.
pub fn solve_cycle(
    model: &KneeModel,
    loads: &[KneeLoads],
    activation: &[f64],
    cut: LigamentSet,
) -> CycleSolution {
    solve_problems(&problems(model, loads, cut), activation)
}
