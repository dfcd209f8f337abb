//! Comparing with a second knee: what the view asks of it, leaving compare
//! mode, and the compared knee's trade-off.

use super::Session;
use super::work::TradeOffState;
use super::{App, Knee};

impl App {
    /// The knee compared with the edited one, if there is one.
    pub fn comparison(&self) -> Option<&Session> {
        self.compare.as_ref()
    }

    /// Whether the plot shows the compared knee's curves for every shown
    /// condition, or for the selected condition only (`b`).
    pub fn compare_all(&self) -> bool {
        self.view.compare_all
    }

    /// The compared knee's condition drawn with the edited knee's condition
    /// `i` (its counterpart), if comparing and the plot shows it.
    pub fn compared_shown(&self, i: usize) -> Option<usize> {
        if !self.view.compare_all && i != self.view.condition {
            return None;
        }
        self.compare
            .as_ref()?
            .counterpart(self.edited.scenario.conditions.get(i)?)
    }

    /// `b`: the compared knee's curves for every shown condition, or for
    /// the selected one only.
    pub(super) fn toggle_compare_scope(&mut self) {
        if self.compare.is_none() {
            self.message = Some("b is for comparing: O then C picks a knee to compare".into());
            return;
        }
        // The legend says which.
        self.view.compare_all = !self.view.compare_all;
    }

    /// The compared knee's counterpart of the selected condition, if
    /// comparing and it has one.
    pub fn compared_condition(&self) -> Option<usize> {
        self.compare
            .as_ref()?
            .counterpart(&self.edited.scenario.conditions[self.view.condition])
    }

    /// What a title says when comparing: `comparing paper with
    /// paper-gastrocnemius`, each knee's file named where it is not a
    /// built-in one's (`comparing kneesim-edited (kneesim-edited.toml) with
    /// paper`), and the edited knee marked so while it has edits (`comparing
    /// paper, edited, with paper-gastrocnemius`: its conditions are then not
    /// the file's).
    pub fn comparison_title(&self) -> Option<String> {
        let named = |s: &crate::scenario::Scenario| {
            if s.source.ends_with("(built in)") {
                return s.name.clone();
            }
            let file = std::path::Path::new(&s.source)
                .file_name()
                .map_or(s.source.clone(), |f| f.to_string_lossy().into_owned());
            format!("{} ({file})", s.name)
        };
        let edited = if self.edited() { ", edited," } else { "" };
        self.compare.as_ref().map(|c| {
            format!(
                "comparing {}{edited} with {}",
                named(&self.edited.scenario),
                named(c.scenario())
            )
        })
    }

    /// Whether a scenario asked for as the comparison has not arrived yet.
    pub fn comparison_pending(&self) -> bool {
        self.opening.iter().any(|o| o.knee == Knee::Compared)
    }

    /// Esc or `C` while comparing: the edited knee alone again. Work still
    /// coming for the compared knee is dropped when it arrives (it has no
    /// session to go to, nor an opening to answer).
    pub(super) fn stop_comparing(&mut self) {
        self.opening.retain(|o| o.knee != Knee::Compared);
        let name = self.compare.take().map(|c| c.name().to_string());
        if let Some(name) = name {
            self.message = Some(format!(
                "stopped comparing with {name}: {} alone",
                self.edited.scenario.name
            ));
        }
    }

    /// Asks for the compared knee's trade-off, for the condition of the
    /// edited knee's trade-off (by name), while comparing.
    pub(super) fn request_compared_tradeoff(&mut self) {
        let mine = self
            .compensated_condition()
            .map(|i| self.edited.scenario.conditions[i].clone());
        if self.compare.is_none() {
            return;
        }
        let id = self.next_request();
        let Some(c) = &mut self.compare else {
            return;
        };
        c.asked_tradeoff = id;
        match c.compensated_counterpart(mine.as_ref()) {
            Some(condition) => {
                c.tradeoff = TradeOffState::Computing { condition };
                self.effects.push(super::Effect::Run(super::Job::TradeOff {
                    knee: Knee::Compared,
                    generation: id,
                    scenario: Box::new(c.scenario.clone()),
                    condition,
                }));
            }
            None => {
                c.tradeoff =
                    TradeOffState::Failed(format!("{} has no compensated condition", c.name()));
            }
        }
    }
}
