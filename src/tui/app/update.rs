//! `update`: what each action does to the model, by what is open (a
//! question, the help, the picker, the trade-off) and what has the keys.

use std::time::Duration;

use super::choices::{Focus, PLAY_SPEEDS_MS, Panel, PlotKind, PlotMode};
use super::controls::Control;
use super::{Action, App, Effect, FileKind, Layer, Leaving, compensation};

/// Lines Space moves the help by.
const HELP_PAGE: u16 = 10;

impl App {
    /// Applies one action, and returns what it asks the runtime to do.
    #[must_use = "the effects are for the runtime to perform"]
    pub fn update(&mut self, action: Action) -> Vec<Effect> {
        self.act(action);
        std::mem::take(&mut self.effects)
    }

    fn act(&mut self, action: Action) {
        let had_message = self.message.take().is_some();
        let leaving = std::mem::take(&mut self.leaving);
        // The innermost layer that takes keys of its own has them first.
        match self.layers.top().cloned() {
            Some(Layer::ResetQuestion) => {
                self.layers.pop();
                match action {
                    Action::Reset | Action::Confirm => self.reset(),
                    Action::ForceQuit => self.effects.push(Effect::Quit),
                    _ => self.message = Some("reset cancelled: the edits are kept".into()),
                }
                return;
            }
            Some(Layer::Help { .. }) if self.in_help(action) => return,
            Some(Layer::Picker(_)) if self.in_picker(action) => return,
            Some(Layer::Prompt(_)) if self.in_prompt(action) => return,
            _ => {}
        }
        // One rule for q and Esc: each closes the innermost of what is open
        // (the help, the picker and a prompt above; the trade-off and
        // presentation, newest first, the focus on a panel, the comparison
        // here), so that neither ends a lecture from a mode; only from the
        // plain view does q quit (asking once over unsaved edits) and Esc
        // ask first. A message goes with any key, and the key does what it
        // does: a lecturer's Esc after "undid …" closes the trade-off.
        let closes = matches!(action, Action::Escape | Action::Quit);
        match action {
            // A second Esc in a row, or q, after the first Esc said so, quits.
            Action::Escape | Action::Quit if leaving == Leaving::EscapeArmed => {
                self.effects.push(Effect::Quit)
            }
            // q again, after the warning about unsaved edits, quits.
            Action::Quit if leaving == Leaving::Warned => self.effects.push(Effect::Quit),
            // Esc closes the warning about unsaved edits: the next Esc warns
            // again, so Esc alone never loses edits.
            Action::Escape if had_message && leaving == Leaving::Warned => {}
            _ if closes && self.layers.top().is_some() => {
                self.layers.pop();
            }
            // The focus comes back from the controls or the peaks.
            _ if closes && self.view.focus != Focus::Plot => self.view.focus = Focus::Plot,
            _ if closes && self.compare.is_some() => self.stop_comparing(),
            // In the plain view Esc asks once: a stray Esc (or the first byte
            // of a key split on a slow link) never ends a lecture.
            Action::Escape if !self.unsaved() => {
                self.leaving = Leaving::EscapeArmed;
                self.message = Some("Esc again quits (q quits at once)".into());
            }
            Action::Quit | Action::Escape if self.unsaved() => {
                self.leaving = Leaving::Warned;
                self.message =
                    Some("unsaved edits: s saves them; q again quits without saving".into());
            }
            Action::Quit | Action::Escape | Action::ForceQuit => self.effects.push(Effect::Quit),
            Action::ToggleHelp => self.layers.open(Layer::Help { scroll: 0 }),
            Action::FocusNext => self.cycle_focus(true),
            Action::FocusPrevious => self.cycle_focus(false),
            Action::Up | Action::Down => self.up_down(action == Action::Down),
            Action::Decrease | Action::Increase | Action::DecreaseMore | Action::IncreaseMore => {
                let up = matches!(action, Action::Increase | Action::IncreaseMore);
                let big = matches!(action, Action::DecreaseMore | Action::IncreaseMore);
                if self.tradeoff_open() && self.view.focus != Focus::Controls {
                    // In the trade-off, ← and → move along its axis: the
                    // compensation itself.
                    self.adjust(Control::Compensation, up, big);
                } else if self.view.focus == Focus::Controls && !self.presentation() {
                    self.adjust(Control::all()[self.view.control], up, big);
                } else {
                    self.move_cursor(if up { 1 } else { -1 } * if big { 10 } else { 1 });
                }
            }
            Action::CursorBack => self.move_cursor(-1),
            Action::CursorOn => self.move_cursor(1),
            Action::CursorBackMore => self.move_cursor(-10),
            Action::CursorOnMore => self.move_cursor(10),
            Action::SelectCondition(i) => self.select_condition(i),
            Action::ToggleShown => {
                let i = self.view.condition;
                self.view.shown[i] = !self.view.shown[i];
                if self.shown_conditions().is_empty() {
                    self.view.shown[i] = true;
                    self.message = Some("the plot shows at least one condition".into());
                }
            }
            Action::ShowAll => self.view.shown.iter_mut().for_each(|s| *s = true),
            Action::ShowOnly => {
                let i = self.view.condition;
                for (k, s) in self.view.shown.iter_mut().enumerate() {
                    *s = k == i;
                }
            }
            Action::NextPlot | Action::PreviousPlot => self.next_plot(action == Action::NextPlot),
            Action::NextMode => {
                self.view.mode = match self.view.mode {
                    PlotMode::Overlay => PlotMode::Strips,
                    PlotMode::Strips => PlotMode::Difference,
                    PlotMode::Difference => PlotMode::Overlay,
                }
            }
            Action::ToggleTradeOff => self.toggle_tradeoff(),
            Action::NextPanel => {
                // A large frame shows the knee and the peaks at all times:
                // there `v` swaps only the readouts.
                let panels: &[Panel] = if self.limits.large {
                    &[Panel::Compare, Panel::Detail]
                } else {
                    &Panel::ALL
                };
                let i = panels
                    .iter()
                    .position(|p| *p == self.view.panel)
                    .unwrap_or(0);
                self.view.panel = panels[(i + 1) % panels.len()];
            }
            Action::TogglePresentation => {
                if !self.layers.close(&Layer::Presentation) {
                    self.layers.open(Layer::Presentation);
                    if self.view.focus == Focus::Controls {
                        self.view.focus = Focus::Plot;
                    }
                }
            }
            Action::TogglePlay => self.view.playing = !self.view.playing,
            Action::Slower => self.view.speed = self.view.speed.saturating_sub(1),
            Action::Faster => self.view.speed = (self.view.speed + 1).min(PLAY_SPEEDS_MS.len() - 1),
            Action::Reset => self.ask_reset(),
            Action::Confirm => self.message = Some("nothing to confirm".into()),
            Action::Undo => self.undo(),
            Action::Redo => self.redo(),
            // Files are written by the runtime, when they would say
            // something new.
            Action::Export if self.tradeoff_open() => self.ask_write(FileKind::TradeOff),
            Action::Export => self.ask_write(FileKind::Results),
            Action::Save => self.ask_write(FileKind::Scenario),
            Action::WriteFigure => self.ask_write(FileKind::Figure),
            Action::CompareScope => self.toggle_compare_scope(),
            Action::OpenPicker => self.open_picker(),
            Action::Choose => self.enter(),
            Action::Type(_) | Action::Erase => {}
            Action::Compare if self.compare.is_some() => self.stop_comparing(),
            Action::Compare => self.open_picker(),
        }
        self.note_hidden_plot(action);
    }

    /// An action while the help is open: ↑ ↓ and Space scroll it (Space
    /// pages down, as in a pager); any other key closes it, and only the
    /// keys that close it (? Esc q) stop there. `false` where the action
    /// goes on to act (Ctrl-C, and the keys that close it and do more).
    fn in_help(&mut self, action: Action) -> bool {
        if action == Action::ForceQuit {
            return false;
        }
        let limit = self.limits.help;
        if let Some(Layer::Help { scroll }) = self.layers.top_mut()
            && matches!(action, Action::Up | Action::Down | Action::TogglePlay)
        {
            *scroll = match action {
                Action::Down => (*scroll + 1).min(limit),
                Action::TogglePlay => (*scroll + HELP_PAGE).min(limit),
                _ => scroll.saturating_sub(1),
            };
            return true;
        }
        self.layers.pop();
        matches!(action, Action::ToggleHelp | Action::Escape | Action::Quit)
    }

    /// What a key does while the trade-off hides the cycle plot: it acts,
    /// and says how to see it.
    fn note_hidden_plot(&mut self, action: Action) {
        let hidden = matches!(
            action,
            Action::NextPlot
                | Action::PreviousPlot
                | Action::NextMode
                | Action::ToggleShown
                | Action::ShowAll
                | Action::ShowOnly
                | Action::CursorBack
                | Action::CursorOn
                | Action::CursorBackMore
                | Action::CursorOnMore
                | Action::TogglePlay
        );
        if self.tradeoff_open() && hidden && self.message.is_none() {
            self.message = Some("the trade-off hides the cycle plot: t closes it".into());
        }
    }

    /// One animation step.
    pub fn tick(&mut self) {
        if self.view.playing {
            self.view.cursor = (self.view.cursor + 1) % self.samples();
        }
    }

    /// The time between animation steps.
    pub fn play_interval(&self) -> Duration {
        Duration::from_millis(PLAY_SPEEDS_MS[self.view.speed])
    }

    fn cycle_focus(&mut self, forward: bool) {
        // The presentation view draws the plot alone: nothing else to focus.
        if self.presentation() {
            self.message = Some("the plot alone: f shows the panels again".into());
            return;
        }
        let order = [Focus::Plot, Focus::Controls, Focus::Peaks];
        let i = order
            .iter()
            .position(|f| *f == self.view.focus)
            .unwrap_or(0);
        let n = order.len();
        self.view.focus = order[if forward {
            (i + 1) % n
        } else {
            (i + n - 1) % n
        }];
        if self.view.focus == Focus::Peaks && self.view.panel != Panel::Peaks {
            self.view.panel = Panel::Peaks;
        }
    }

    fn up_down(&mut self, down: bool) {
        match self.view.focus {
            Focus::Controls => {
                let all = Control::all();
                let n = all.len();
                let was = self.view.control;
                self.view.control = if down {
                    (was + 1) % n
                } else {
                    (was + n - 1) % n
                };
                // The list wraps round, and says so: the next ← → edits what
                // the selection landed on.
                if down && self.view.control < was {
                    self.message = Some(format!(
                        "↓ back to the first control, {}",
                        all[self.view.control].label()
                    ));
                } else if !down && self.view.control > was {
                    self.message = Some(format!(
                        "↑ round to the last control, {}",
                        all[self.view.control].label()
                    ));
                }
            }
            Focus::Peaks => {
                self.view.peaks_scroll = if down {
                    (self.view.peaks_scroll + 1).min(self.limits.peaks)
                } else {
                    self.view.peaks_scroll.saturating_sub(1)
                };
            }
            Focus::Plot => self.next_plot(down),
        }
    }

    fn next_plot(&mut self, forward: bool) {
        let n = PlotKind::ALL.len();
        let i = PlotKind::ALL
            .iter()
            .position(|p| *p == self.view.plot)
            .unwrap_or(0);
        self.view.plot = PlotKind::ALL[if forward {
            (i + 1) % n
        } else {
            (i + n - 1) % n
        }];
    }

    fn move_cursor(&mut self, by: i64) {
        let n = self.samples() as i64;
        self.view.cursor = (self.view.cursor as i64 + by).clamp(0, n - 1) as usize;
    }

    pub(super) fn select_condition(&mut self, i: usize) {
        let n = self.edited.scenario.conditions.len();
        if i >= n {
            self.message = Some(format!(
                "no condition {}: this scenario has {n} (keys 1–{n})",
                i + 1
            ));
            return;
        }
        self.view.condition = i;
        self.view.shown[i] = true;
        if self.tradeoff_open() && compensation(&self.edited.scenario, i).is_some() {
            self.request_tradeoff();
            self.request_compared_tradeoff();
        }
    }

    fn toggle_tradeoff(&mut self) {
        if self.layers.close(&Layer::TradeOff) {
            return;
        }
        if self.compensated_condition().is_none() {
            self.message = Some("the trade-off needs a compensated condition".into());
            return;
        }
        self.layers.open(Layer::TradeOff);
        self.request_tradeoff();
        self.request_compared_tradeoff();
    }
}
