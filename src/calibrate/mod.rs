//! Calibration: fitting a scenario's free parameters to published figures
//! (docs/model.md §10). The free parameters and their bounds come from the
//! scenario's `[calibration]` table, the figures from a target file
//! (`targets`); `calibration` scores a candidate, `search` runs the multi-start
//! Nelder–Mead, `basins` groups its starts into the distinct fits they found, `table` shows a fit, and `provenance` writes the fitted file's
//! account of how it was made.

mod basins;
mod calibration;
mod provenance;
mod search;
mod table;
mod target_file;
pub mod targets;

pub use crate::scenario::FreeParameter;
pub use basins::{Basin, NEAR_BEST, SAME_BASIN, basin_table, basins, distance, near_best};
pub use calibration::{Calibration, CalibrationError, CommentFn, Evaluation, REJECTED_COST};
pub use provenance::{Basins, Kept, Provenance, default_output};
pub use search::{Progress, SearchOptions, SearchResult, StartDesign, StartResult, minimise};
pub use table::{fit_table, parameter_table};
pub use targets::{Penalties, Target, TargetKind, TargetResult, TargetSet};
