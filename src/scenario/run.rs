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

/// How a scenario's intact knee (its first condition with no ligament cut)
/// fares on its gait data: which samples it leaves unsolved, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct IntactFit {
    /// The condition's name.
    pub condition: String,
    /// How its hamstring activation is chosen, in words.
    pub rule: String,
    pub samples: usize,
    /// The unsolved samples' % of cycle.
    pub unsolved_pct: Vec<f64>,
    /// Why, each reason with the number of samples it holds at, most first.
    pub reasons: Vec<(String, usize)>,
}

impl IntactFit {
    pub fn solves_every_sample(&self) -> bool {
        self.unsolved_pct.is_empty()
    }
}

impl Scenario {
    /// Solves the intact knee's condition alone over the gait cycle; `None`
    /// where every condition cuts a ligament.
    pub fn intact_fit(&self) -> Option<IntactFit> {
        let condition = self
            .conditions
            .iter()
            .find(|c| c.cut == crate::ligament::LigamentSet::EMPTY)?;
        let result = self.run_conditions(std::slice::from_ref(condition));
        let samples = &result.conditions[0].samples;
        let mut reasons: Vec<(String, usize)> = Vec::new();
        let mut unsolved_pct = Vec::new();
        for s in samples
            .iter()
            .filter(|s| s.status != crate::solver::Status::Solved)
        {
            unsolved_pct.push(s.pct);
            let why = s
                .infeasibility
                .map_or_else(|| s.status.name().to_string(), |i| i.to_string());
            for reason in why.split("; ") {
                match reasons.iter_mut().find(|(r, _)| r == reason) {
                    Some((_, n)) => *n += 1,
                    None => reasons.push((reason.to_string(), 1)),
                }
            }
        }
        reasons.sort_by_key(|r| std::cmp::Reverse(r.1));
        let rule = match &condition.rule {
            study::ActivationRule::Normal => {
                "follow the scenario's normal activation curve".to_string()
            }
            study::ActivationRule::Minimum => "are the least walking needs".to_string(),
            study::ActivationRule::Floor(f) => {
                format!("are the least walking needs, at least {f} MIF")
            }
            study::ActivationRule::Constant(a) => format!("are held at {a} MIF"),
            study::ActivationRule::Compensate(_) => "compensate another knee".to_string(),
        };
        Some(IntactFit {
            condition: condition.name.clone(),
            rule,
            samples: samples.len(),
            unsolved_pct,
            reasons,
        })
    }
}
