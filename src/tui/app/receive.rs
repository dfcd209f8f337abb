//! What comes back from the runtime: studies, opened scenarios, trade-offs
//! and files written. Each result names its knee and the request it answers;
//! one older than that knee's newest request of its kind is dropped, so a
//! result is never shown for the wrong knee or after a newer one.

use std::time::Duration;

use super::changes::Values;
use super::work::{Effect, Finished, Job, Knee, Opened, TradeOffState, Written};
use super::{App, FileKind, telling_sample};
use crate::summary;

impl App {
    /// Takes a finished piece of work, and returns what it asks the runtime
    /// to do next.
    #[must_use = "the effects are for the runtime to perform"]
    pub fn receive(&mut self, finished: Finished) -> Vec<Effect> {
        self.take(finished);
        std::mem::take(&mut self.effects)
    }

    fn take(&mut self, finished: Finished) {
        match finished {
            Finished::Solved {
                knee,
                generation,
                study,
                time,
            } => {
                if !self.is_newest_study(knee, generation) {
                    return;
                }
                match knee {
                    Knee::Edited => {
                        self.solve_time = time;
                        self.summaries = summary::summarise(&study);
                        self.study = study;
                    }
                    Knee::Compared => {
                        if let Some(c) = &mut self.compare {
                            c.set_study(study);
                        }
                    }
                }
            }
            Finished::Opened {
                knee,
                generation,
                name,
                result,
                time,
            } => {
                if !self.is_newest_study(knee, generation) {
                    return;
                }
                if knee == Knee::Edited {
                    self.opening = None;
                }
                match (result, knee) {
                    (Err(e), _) => self.message = Some(format!("cannot open {name}: {e}")),
                    (Ok(opened), Knee::Edited) => self.replace(*opened, time),
                    (Ok(opened), Knee::Compared) => self.compare_with(*opened),
                }
            }
            Finished::TradeOff {
                knee,
                generation,
                condition,
                result,
                time,
            } => {
                if generation != self.latest_tradeoff[knee.index()] {
                    return;
                }
                let state = match result {
                    Ok(points) => TradeOffState::Ready {
                        condition,
                        points,
                        time,
                    },
                    Err(e) => TradeOffState::Failed(e.to_string()),
                };
                match knee {
                    Knee::Edited => self.tradeoff = state,
                    Knee::Compared => {
                        if let Some(c) = &mut self.compare {
                            c.set_tradeoff(state);
                        }
                    }
                }
            }
            Finished::Wrote { kind, result } => {
                self.message = Some(match result {
                    Written::To(path) => {
                        let text = format!("{} written to {}", kind.what(), path.display());
                        self.written(kind, path);
                        text
                    }
                    Written::Failed(e) => match kind {
                        FileKind::Results => format!("export failed: {e}"),
                        FileKind::Scenario => format!("save failed: {e}"),
                    },
                    Written::NotHere => {
                        "export and save write files only in the interactive interface".into()
                    }
                });
            }
        }
    }

    /// Whether a study (or an open) is the newest asked for its knee; if
    /// so, it is the one shown from now on.
    fn is_newest_study(&mut self, knee: Knee, generation: u64) -> bool {
        let k = knee.index();
        let newest = generation == self.latest_study[k];
        if newest {
            self.shown_study[k] = generation;
        }
        newest
    }

    /// A scenario opened in place of the edited one: everything about the
    /// old one goes (its edits, its undo history, the files written from
    /// it), the views stay as they were.
    fn replace(&mut self, opened: Opened, time: Duration) {
        let Opened {
            scenario,
            dir,
            study,
        } = opened;
        self.doc = scenario.document();
        self.saved = Values {
            doc: self.doc.clone(),
        };
        self.saved_file = None;
        self.exported = None;
        self.history = Default::default();
        self.reset_pending = false;
        self.quit_warned = false;
        self.original = scenario.clone();
        self.dir = dir;
        self.summaries = summary::summarise(&study);
        self.cursor = telling_sample(&scenario, &study);
        self.condition = 0;
        self.shown = vec![true; scenario.conditions.len()];
        self.peaks_scroll = 0;
        self.solve_time = time;
        self.study = study;
        self.scenario = scenario;
        let warnings = self.scenario.warnings.len();
        self.message = Some(if warnings == 0 {
            format!("opened {}", self.scenario.name)
        } else {
            format!(
                "opened {} ({warnings} warning(s): {})",
                self.scenario.name,
                self.scenario.warnings.join("; ")
            )
        });
        // A trade-off under way was for the scenario that went.
        self.latest_tradeoff[Knee::Edited.index()] += 1;
        self.tradeoff = TradeOffState::Idle;
        if self.tradeoff_open {
            if self.compensated_condition().is_some() {
                self.request_tradeoff();
                self.request_compared_tradeoff();
            } else {
                self.tradeoff_open = false;
            }
        }
    }

    /// A scenario opened to compare with the edited one.
    fn compare_with(&mut self, opened: Opened) {
        self.latest_tradeoff[Knee::Compared.index()] += 1;
        self.compare = Some(super::comparison::Comparison::new(
            opened.scenario,
            opened.study,
        ));
        if self.tradeoff_open {
            self.request_compared_tradeoff();
        }
        self.message = self.compare.as_ref().map(|c| {
            format!(
                "comparing with {} (read-only): edits apply to {}",
                c.name(),
                self.scenario.name
            )
        });
    }

    /// Asks for the edited knee's trade-off of its compensated condition.
    pub(super) fn request_tradeoff(&mut self) {
        let Some(condition) = self.compensated_condition() else {
            return;
        };
        let k = Knee::Edited.index();
        self.latest_tradeoff[k] += 1;
        self.tradeoff = TradeOffState::Computing { condition };
        self.effects.push(Effect::Run(Job::TradeOff {
            knee: Knee::Edited,
            generation: self.latest_tradeoff[k],
            scenario: Box::new(self.scenario.clone()),
            condition,
        }));
    }
}
