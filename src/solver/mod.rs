//! The equilibrium solve: one sample (docs/model.md §5) and one gait cycle.

pub mod cycle;
pub mod patella;
pub mod roots;
pub mod sample;

pub use cycle::{
    CycleSolution, CycleWarmStart, geometries, problems, problems_sharing, solve_cycle,
    solve_problems, solve_problems_where,
};
pub use sample::{
    Equilibrium, Infeasibility, SampleGeometry, SampleProblem, SampleSolution, Status, WarmStart,
};
