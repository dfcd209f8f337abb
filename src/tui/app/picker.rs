//! The scenario picker: the built-in scenarios and the files named on the
//! command line, one picked with ↑/↓; Enter opens it in place of the edited
//! one (asking first where that would drop unsaved edits), `C` compares it
//! with the edited one, Esc closes. What is picked is read and studied on
//! the worker, as edits are, and shown when it arrives.

use super::choices::Picker;
use super::work::{Choice, Effect, Job, Knee};
use super::{Action, App, Layer, Opening};

/// What the picker says it does, when a key does something else.
const PICKER_KEYS: &str = "in the picker: ↑↓ choose, Enter opens, C compares, Esc or q closes";

impl App {
    /// What the picker offers, in order.
    pub fn choices(&self) -> &[Choice] {
        &self.choices
    }

    /// The picked choice (an index into [`App::choices`]), while the
    /// picker is open.
    pub fn picker(&self) -> Option<usize> {
        self.layers.iter().find_map(|l| match l {
            Layer::Picker(p) => Some(p.selected),
            _ => None,
        })
    }

    /// The choice a knee's scenario was read from, where it is one of them.
    pub fn choice_shown(&self, knee: Knee) -> Option<usize> {
        let source = match knee {
            Knee::Edited => &self.edited.original.source,
            Knee::Compared => &self.compare.as_ref()?.scenario().source,
        };
        self.choices.iter().position(|c| c.source() == *source)
    }

    pub(super) fn open_picker(&mut self) {
        let selected = self.choice_shown(Knee::Edited).unwrap_or(0);
        self.layers.open(Layer::Picker(Picker {
            selected,
            asked: false,
        }));
    }

    /// An action while the picker is open; `false` where it acts as
    /// anywhere (quitting, the help).
    pub(super) fn in_picker(&mut self, action: Action) -> bool {
        let unsaved = self.unsaved();
        let Some(Layer::Picker(picker)) = self.layers.top_mut() else {
            return false;
        };
        let n = self.choices.len();
        match action {
            Action::Up | Action::Down => {
                picker.selected = if action == Action::Down {
                    (picker.selected + 1) % n
                } else {
                    (picker.selected + n - 1) % n
                };
                picker.asked = false;
            }
            // q closes the picker as Esc does: it never quits from here.
            Action::Escape | Action::Quit => {
                self.layers.pop();
            }
            Action::Choose => {
                let choice = self.choices[picker.selected].clone();
                if unsaved && !picker.asked {
                    picker.asked = true;
                    self.message = Some(format!(
                        "unsaved edits: Enter again opens {} without them; Esc keeps them (s then saves)",
                        choice.name()
                    ));
                } else {
                    self.layers.pop();
                    self.request_open(Knee::Edited, choice);
                }
            }
            Action::Compare => {
                let choice = self.choices[picker.selected].clone();
                self.layers.pop();
                self.request_open(Knee::Compared, choice);
            }
            Action::ForceQuit | Action::ToggleHelp => return false,
            _ => self.message = Some(PICKER_KEYS.into()),
        }
        true
    }

    /// Asks for a scenario to be read and studied for a knee (in place of
    /// any asked for it before).
    fn request_open(&mut self, knee: Knee, choice: Choice) {
        let id = self.next_request();
        let name = choice.name();
        self.message = Some(match knee {
            Knee::Edited => format!("opening {name}…"),
            Knee::Compared => format!("opening {name} to compare…"),
        });
        self.opening.retain(|o| o.knee != knee);
        self.opening.push(Opening { knee, id, name });
        self.effects.push(Effect::Run(Job::Open {
            knee,
            generation: id,
            choice,
        }));
    }

    /// While a scenario opens in place of the edited one, an edit would be
    /// lost when it arrives: it waits, and says so.
    pub(super) fn edits_wait(&mut self) -> bool {
        match self.opening.iter().find(|o| o.knee == Knee::Edited) {
            Some(Opening { name, .. }) => {
                self.message = Some(format!("{name} is opening: edits wait until it is shown"));
                true
            }
            None => false,
        }
    }
}
