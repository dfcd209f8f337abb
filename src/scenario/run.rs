//! Running a scenario's study: its knee, its gait cycle's loads and its
//! normal activation, handed to the study driver (docs/model.md §4, §6).

use super::Scenario;
use super::gait_data::as_model_sees;
use crate::loads::{KneeLoads, knee_loads};
use crate::study::{self, Condition, StudyResult};

impl Scenario {
    /// The knee loads of every gait sample (docs/model.md §4), at the
    /// model's flexion: the file's knee angle plus the scenario's offset.
    pub fn loads(&self) -> Vec<KneeLoads> {
        self.gait
            .samples
            .iter()
            .map(|g| knee_loads(&as_model_sees(g, self.knee_angle_offset_deg), &self.model))
            .collect()
    }

    /// The normal hamstring activation at every gait sample.
    pub fn normal_activations(&self) -> Vec<f64> {
        self.gait
            .samples
            .iter()
            .map(|g| self.normal_activation.at(g.pct))
            .collect()
    }

    /// Runs the scenario's study: every condition.
    pub fn run_study(&self) -> StudyResult {
        self.run_conditions(&self.conditions)
    }

    /// Runs some conditions with this scenario's knee, gait and normal
    /// activation.
    pub fn run_conditions(&self, conditions: &[Condition]) -> StudyResult {
        study::run(
            &self.model,
            &self.loads(),
            &self.normal_activations(),
            conditions,
        )
    }
}
