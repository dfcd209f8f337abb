//! Studies (docs/model.md §6): conditions — a knee and a hamstring activation
//! rule — solved over the whole gait cycle, with the minimum activation of each
//! knee and the compensation of a deficient knee toward a healthy one.

mod compensation;
mod condition;
mod minimum;
mod run;

pub use compensation::{REACH_TOLERANCE_MM, WINDOW_EXCESS_MM};
pub use condition::{
    ActivationRule, Compensation, Condition, ConditionResult, DEFAULT_CAP, StudyResult,
    UnknownCondition, condition_index,
};
pub use minimum::{MIN_ACTIVATION_LIMIT, MIN_ACTIVATION_STEP, minimum_activations};
pub use run::run;
