//! What comes back from the runtime: studies, opened scenarios, trade-offs
//! and files written. Each result names its knee and the request it answers;
//! one older than that knee's newest request of its kind is dropped, so a
//! result is never shown for the wrong knee or after a newer one.

use std::time::Duration;

use super::changes::Edits;
use super::work::{Effect, Finished, Job, Knee, Opened, TradeOffState, Written};
use super::{App, FileKind, Layer, Leaving, Session, telling_sample};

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
                if let Some(session) = self.session_mut(knee) {
                    session.take_study(generation, study, time);
                }
            }
            Finished::Opened {
                knee,
                generation,
                name,
                result,
                time,
            } => {
                // Only the newest scenario asked for a knee is shown.
                let Some(at) = self
                    .opening
                    .iter()
                    .position(|o| o.knee == knee && o.id == generation)
                else {
                    return;
                };
                self.opening.remove(at);
                match (result, knee) {
                    (Err(e), _) => self.message = Some(format!("cannot open {name}: {e}")),
                    (Ok(opened), Knee::Edited) => self.replace(*opened, time, generation),
                    (Ok(opened), Knee::Compared) => self.compare_with(*opened, time, generation),
                }
            }
            Finished::TradeOff {
                knee,
                generation,
                condition,
                result,
                time,
            } => {
                let Some(session) = self.session_mut(knee) else {
                    return;
                };
                if generation != session.asked_tradeoff {
                    return;
                }
                session.tradeoff = match result {
                    Ok(points) => TradeOffState::Ready {
                        condition,
                        points,
                        time,
                    },
                    Err(e) => TradeOffState::Failed(e.to_string()),
                };
            }
            Finished::Wrote { kind, result } => {
                self.message = Some(match result {
                    Written::To(path) => {
                        let mut text = format!("{} written to {}", kind.what(), path.display());
                        // A figure is two files: the SVG named, and its PNG.
                        if kind == FileKind::Figure {
                            text.push_str(&format!(
                                " and {}",
                                path.with_extension("png").display()
                            ));
                        }
                        self.written(kind, path);
                        text
                    }
                    Written::Failed(e) => match kind {
                        FileKind::Results | FileKind::TradeOff => format!("export failed: {e}"),
                        FileKind::Scenario => format!("save failed: {e}"),
                        FileKind::Figure => format!("figure not written: {e}"),
                    },
                    Written::NotHere => {
                        "export and save write files only in the interactive interface".into()
                    }
                });
            }
        }
    }

    /// A knee's session, if it is on screen.
    fn session_mut(&mut self, knee: Knee) -> Option<&mut super::Session> {
        match knee {
            Knee::Edited => Some(&mut self.edited),
            Knee::Compared => self.compare.as_mut(),
        }
    }

    /// A scenario opened in place of the edited one: the session is rebuilt
    /// whole (its edits, its undo history, the files written from it go),
    /// the views stay as they were but for what was the old scenario's.
    fn replace(&mut self, opened: Opened, time: Duration, id: u64) {
        let Opened {
            scenario, study, ..
        } = opened;
        let cursor = telling_sample(&scenario, &study);
        self.view = self.view.on_another(scenario.conditions.len(), cursor);
        self.edited = Session::new(scenario, study, time, id);
        self.edits = Edits::new(&self.edited.doc);
        self.layers.close(&Layer::ResetQuestion);
        self.leaving = Leaving::No;
        let scenario = &self.edited.scenario;
        let warnings = scenario.warnings.len();
        self.message = Some(if warnings == 0 {
            format!("opened {}", scenario.name)
        } else {
            format!(
                "opened {} ({warnings} warning(s): {})",
                scenario.name,
                scenario.warnings.join("; ")
            )
        });
        if self.tradeoff_open() {
            if self.compensated_condition().is_some() {
                self.request_tradeoff();
                self.request_compared_tradeoff();
            } else {
                self.layers.close(&Layer::TradeOff);
            }
        }
    }

    /// A scenario opened to compare with the edited one.
    fn compare_with(&mut self, opened: Opened, time: Duration, id: u64) {
        self.compare = Some(Session::new(opened.scenario, opened.study, time, id));
        if self.tradeoff_open() {
            self.request_compared_tradeoff();
        }
        self.message = self.compare.as_ref().map(|c| {
            format!(
                "comparing with {} (read-only): edits apply to {}",
                c.name(),
                self.edited.scenario.name
            )
        });
    }

    /// Asks for the edited knee's trade-off of its compensated condition.
    pub(super) fn request_tradeoff(&mut self) {
        let Some(condition) = self.compensated_condition() else {
            return;
        };
        let id = self.next_request();
        self.edited.asked_tradeoff = id;
        self.edited.tradeoff = TradeOffState::Computing { condition };
        self.effects.push(Effect::Run(Job::TradeOff {
            knee: Knee::Edited,
            generation: id,
            scenario: Box::new(self.edited.scenario.clone()),
            condition,
        }));
    }
}
