//! Robustness (docs/model.md §11): which of a study's conclusions hold for
//! every plausible knee, and which parameters decide the rest. Knees are
//! sampled within the scenario's bounds (`sampling`), each one's whole study
//! is solved and kept as a small record (`run`, `record`), the study's
//! conclusions are claims tested on every knee (`expression`, `claims`), and
//! the report gives the spread of the headline peaks, each claim's fraction
//! of knees and each peak's sensitivity to each parameter (`stats`,
//! `report`). A run can be cut into shards for many machines and merged back
//! (`shard`). Named knees — a cohort of scenario files — are studied the
//! same way, each knee its own scenario (`cohort`).

pub mod claims;
pub mod cohort;
pub mod cohort_report;
pub mod expression;
pub mod record;
pub mod report;
pub mod run;
pub mod sampling;
pub mod shard;
pub mod stats;

pub use claims::{Claim, ClaimSet};
pub use expression::{ClaimOutcome, Undefined};
pub use record::{KneeFile, KneeRecord, KneeResult, KneeStudy, Plan};
pub use report::{Analysis, analyse};
pub use run::{DEFAULT_SAMPLES, NamedKnee, Robustness, RobustnessError};
pub use shard::{MergeError, Shard, ShardFile};
