//! kneesim: a 2D knee model solved in dynamic equilibrium over a walking cycle,
//! for the healthy and the ACL-deficient knee (docs/model.md).
//!
//! The science is a library of plain data in, plain data out, with no
//! terminal and no output files: it reads scenario, gait and target files and
//! writes results only into the writers it is given. In the order data flows:
//! geometry and laws (`geometry`, `ligament`, `params`, `activation`), the
//! loads from gait data (`gait`, `loads`), gait data made from an
//! inverse-dynamics pipeline's tables (`import`), scenario files (`scenario`), the
//! per-sample solver and the cycle (`solver`), studies (`study`), the output
//! catalogue and what reads it (`outputs`, `report`, `summary`), the knee
//! drawn at a solved pose (`schematic`), studies over a grid of parameters
//! (`sweep`), the study's conclusions tested over sampled knees
//! (`robustness`), and fitting parameters to published figures (`calibrate`).
//!
//! The terminal interface (`tui`, the `tui` feature, on by default) is a
//! front end built on the science; nothing in the science depends on it, and
//! `cargo build --no-default-features` builds the science alone.

pub mod activation;
pub mod calibrate;
pub mod checks;
pub mod error;
#[cfg(feature = "tui")]
pub mod figure;
pub mod fingerprint;
pub mod format;
pub mod gait;
pub mod geometry;
pub mod import;
pub mod ligament;
pub mod loads;
#[cfg(feature = "tui")]
pub mod output;
pub mod outputs;
pub mod params;
pub mod provenance;
pub mod report;
pub mod robustness;
pub mod scenario;
pub mod schematic;
pub mod solver;
pub mod study;
pub mod summary;
pub mod sweep;
pub mod tradeoff;
#[cfg(feature = "tui")]
pub mod tui;
