//! The equilibrium solve: one sample (docs/model.md §5) and one gait cycle.

pub mod cycle;
pub mod patella;
mod pose;
pub mod roots;
pub mod sample;
pub mod solution;

pub use cycle::{
    CycleSolution, CycleWarmStart, geometries, problems, problems_sharing, solve_cycle,
    solve_problems, solve_problems_where,
};
pub use pose::SampleGeometry;
pub use sample::SampleProblem;
pub use solution::{
    Equilibrium, FeasibilityCheck, Infeasibility, PatellaGap, SampleSolution, Status, Unaided,
    WarmStart, count_status,
};
