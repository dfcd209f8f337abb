//! kneesim: a 2D knee model solved in dynamic equilibrium over a walking cycle,
//! for the healthy and the ACL-deficient knee (docs/model.md).
//!
//! The science is here, with no I/O beyond reading input text: geometry and laws,
//! the loads from gait data, the per-sample solver and the cycle driver. The
//! binary adds the command line and the report writers.

pub mod activation;
pub mod calibrate;
pub mod edit;
pub mod error;
pub mod gait;
pub mod geometry;
pub mod ligament;
pub mod loads;
pub mod params;
pub mod report;
pub mod scenario;
pub mod solver;
pub mod study;
pub mod summary;
pub mod tui;
