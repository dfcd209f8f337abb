//! `update`: what each action does to the model, by what is open (a
//! question, the help, the picker, the trade-off) and what has the keys.

use std::time::Duration;

use super::choices::{Focus, PLAY_SPEEDS_MS, Panel, PlotKind, PlotMode};
use super::controls::Control;
use super::{Action, App, Effect, FileKind, compensation};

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
        if !matches!(action, Action::Quit | Action::Escape) {
            self.quit_warned = false;
        }
        let escape_armed = std::mem::take(&mut self.escape_armed);
        if std::mem::take(&mut self.reset_pending) {
            match action {
                Action::Reset | Action::Confirm => self.reset(),
                Action::ForceQuit => self.effects.push(Effect::Quit),
                _ => self.message = Some("reset cancelled: the edits are kept".into()),
            }
            return;
        }
        if self.help && matches!(action, Action::Up | Action::Down | Action::TogglePlay) {
            // Space pages down, as in a pager.
            self.help_scroll = match action {
                Action::Down => (self.help_scroll + 1).min(self.help_limit),
                Action::TogglePlay => (self.help_scroll + HELP_PAGE).min(self.help_limit),
                _ => self.help_scroll.saturating_sub(1),
            };
            return;
        }
        if self.help && action != Action::ForceQuit {
            // Any other key closes the help; only the keys that close it
            // (? Esc q, as in a pager) stop there.
            self.help = false;
            if matches!(action, Action::ToggleHelp | Action::Escape | Action::Quit) {
                return;
            }
        }
        if self.picker.is_some() && self.in_picker(action) {
            return;
        }
        // One rule for q and Esc: each closes the innermost of what is open
        // (the help and the picker above; the trade-off, presentation, the
        // comparison, the focus on a panel here), so that neither ends a
        // lecture from a mode; only from the plain view does q quit (asking
        // once over unsaved edits) and Esc ask first. A message goes with any
        // key; Esc spends itself on it, q does not.
        let closes = matches!(action, Action::Escape | Action::Quit);
        match action {
            // A second Esc in a row, or q, after the first Esc said so, quits.
            Action::Escape | Action::Quit if escape_armed => self.effects.push(Effect::Quit),
            // q again, after the warning about unsaved edits, quits.
            Action::Quit if self.quit_warned => self.effects.push(Effect::Quit),
            // Esc closes a message, the warning about unsaved edits too: the
            // next Esc warns again, so Esc alone never loses edits.
            Action::Escape if had_message => self.quit_warned = false,
            _ if closes && self.tradeoff_open => self.tradeoff_open = false,
            _ if closes && self.presentation => self.presentation = false,
            _ if closes && self.compare.is_some() => self.stop_comparing(),
            // The focus comes back from the controls or the peaks.
            _ if closes && self.focus != Focus::Plot => self.focus = Focus::Plot,
            // In the plain view Esc asks once: a stray Esc (or the first byte
            // of a key split on a slow link) never ends a lecture.
            Action::Escape if !self.unsaved() => {
                self.escape_armed = true;
                self.message = Some("Esc again quits (q quits at once)".into());
            }
            Action::Quit | Action::Escape if self.unsaved() && !self.quit_warned => {
                self.quit_warned = true;
                self.message =
                    Some("unsaved edits: s saves them; q again quits without saving".into());
            }
            Action::Quit | Action::Escape | Action::ForceQuit => self.effects.push(Effect::Quit),
            Action::ToggleHelp => {
                self.help = true;
                self.help_scroll = 0;
            }
            Action::FocusNext => self.cycle_focus(true),
            Action::FocusPrevious => self.cycle_focus(false),
            Action::Up | Action::Down => self.up_down(action == Action::Down),
            Action::Decrease | Action::Increase | Action::DecreaseMore | Action::IncreaseMore => {
                let up = matches!(action, Action::Increase | Action::IncreaseMore);
                let big = matches!(action, Action::DecreaseMore | Action::IncreaseMore);
                if self.tradeoff_open && self.focus != Focus::Controls {
                    // In the trade-off, ← and → move along its axis: the
                    // compensation itself.
                    self.adjust(Control::Compensation, up, big);
                } else if self.focus == Focus::Controls && !self.presentation {
                    self.adjust(Control::all()[self.control], up, big);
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
                let i = self.condition;
                self.shown[i] = !self.shown[i];
                if self.shown_conditions().is_empty() {
                    self.shown[i] = true;
                    self.message = Some("the plot shows at least one condition".into());
                }
            }
            Action::ShowAll => self.shown.iter_mut().for_each(|s| *s = true),
            Action::ShowOnly => {
                let i = self.condition;
                for (k, s) in self.shown.iter_mut().enumerate() {
                    *s = k == i;
                }
            }
            Action::NextPlot | Action::PreviousPlot => self.next_plot(action == Action::NextPlot),
            Action::NextMode => {
                self.mode = match self.mode {
                    PlotMode::Overlay => PlotMode::Strips,
                    PlotMode::Strips => PlotMode::Difference,
                    PlotMode::Difference => PlotMode::Overlay,
                }
            }
            Action::ToggleTradeOff => self.toggle_tradeoff(),
            Action::NextPanel => {
                // A large frame shows the knee and the peaks at all times:
                // there `v` swaps only the readouts.
                let panels: &[Panel] = if self.large {
                    &[Panel::Compare, Panel::Detail]
                } else {
                    &Panel::ALL
                };
                let i = panels.iter().position(|p| *p == self.panel).unwrap_or(0);
                self.panel = panels[(i + 1) % panels.len()];
            }
            Action::TogglePresentation => {
                self.presentation = !self.presentation;
                if self.presentation && self.focus == Focus::Controls {
                    self.focus = Focus::Plot;
                }
            }
            Action::TogglePlay => self.playing = !self.playing,
            Action::Slower => self.speed = self.speed.saturating_sub(1),
            Action::Faster => self.speed = (self.speed + 1).min(PLAY_SPEEDS_MS.len() - 1),
            Action::Reset => self.ask_reset(),
            Action::Confirm => self.message = Some("nothing to confirm".into()),
            Action::Undo => self.undo(),
            Action::Redo => self.redo(),
            // Files are written by the runtime, when they would say
            // something new.
            Action::Export => self.ask_write(FileKind::Results),
            Action::Save => self.ask_write(FileKind::Scenario),
            Action::CompareScope => self.toggle_compare_scope(),
            Action::OpenPicker => self.open_picker(),
            Action::Choose => {
                self.message = Some("Enter picks a scenario in the picker (O opens it)".into());
            }
            Action::Compare if self.compare.is_some() => self.stop_comparing(),
            Action::Compare => self.open_picker(),
        }
        self.note_hidden_plot(action);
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
        if self.tradeoff_open && hidden && self.message.is_none() {
            self.message = Some("the trade-off hides the cycle plot: t closes it".into());
        }
    }

    /// One animation step.
    pub fn tick(&mut self) {
        if self.playing {
            self.cursor = (self.cursor + 1) % self.samples();
        }
    }

    /// The time between animation steps.
    pub fn play_interval(&self) -> Duration {
        Duration::from_millis(PLAY_SPEEDS_MS[self.speed])
    }

    fn cycle_focus(&mut self, forward: bool) {
        let mut order = vec![Focus::Plot];
        if !self.presentation {
            order.push(Focus::Controls);
        }
        order.push(Focus::Peaks);
        let i = order.iter().position(|f| *f == self.focus).unwrap_or(0);
        let n = order.len();
        self.focus = order[if forward {
            (i + 1) % n
        } else {
            (i + n - 1) % n
        }];
        if self.focus == Focus::Peaks && self.panel != Panel::Peaks {
            self.panel = Panel::Peaks;
        }
    }

    fn up_down(&mut self, down: bool) {
        match self.focus {
            Focus::Controls => {
                let n = Control::all().len();
                self.control = if down {
                    (self.control + 1) % n
                } else {
                    (self.control + n - 1) % n
                };
            }
            Focus::Peaks => {
                self.peaks_scroll = if down {
                    (self.peaks_scroll + 1).min(self.peaks_limit)
                } else {
                    self.peaks_scroll.saturating_sub(1)
                };
            }
            Focus::Plot => self.next_plot(down),
        }
    }

    fn next_plot(&mut self, forward: bool) {
        let n = PlotKind::ALL.len();
        let i = PlotKind::ALL
            .iter()
            .position(|p| *p == self.plot)
            .unwrap_or(0);
        self.plot = PlotKind::ALL[if forward {
            (i + 1) % n
        } else {
            (i + n - 1) % n
        }];
    }

    fn move_cursor(&mut self, by: i64) {
        let n = self.samples() as i64;
        self.cursor = (self.cursor as i64 + by).clamp(0, n - 1) as usize;
    }

    pub(super) fn select_condition(&mut self, i: usize) {
        let n = self.scenario.conditions.len();
        if i >= n {
            self.message = Some(format!(
                "no condition {}: this scenario has {n} (keys 1–{n})",
                i + 1
            ));
            return;
        }
        self.condition = i;
        self.shown[i] = true;
        if self.tradeoff_open && compensation(&self.scenario, i).is_some() {
            self.request_tradeoff();
            self.request_compared_tradeoff();
        }
    }

    fn toggle_tradeoff(&mut self) {
        if self.tradeoff_open {
            self.tradeoff_open = false;
            return;
        }
        if self.compensated_condition().is_none() {
            self.message = Some("the trade-off needs a compensated condition".into());
            return;
        }
        self.tradeoff_open = true;
        self.request_tradeoff();
        self.request_compared_tradeoff();
    }
}
