//! The interface's model: the scenario being edited, what is selected and
//! shown, the latest results, and `update`, which applies an action. Work that
//! takes time (a study, a trade-off sweep) is asked for as a [`Job`]; the
//! runtime does it off the input thread and hands back a [`Finished`], and
//! results older than the newest request are dropped.

mod changes;
mod choices;
mod controls;
mod editing;
mod history;
mod work;

use std::path::{Path, PathBuf};
use std::time::Duration;

pub use changes::FileKind;
pub use choices::{Focus, PLAY_SPEEDS_MS, Panel, PlotKind, PlotMode};
pub use controls::{Control, Group, NumberSpec};
pub use work::{Finished, Job, TradeOffState};

use crate::ligament::LigamentSet;
use crate::scenario::{Scenario, ScenarioDocument};
use crate::study::{ActivationRule, Compensation, StudyResult};
use crate::summary::{self, ConditionSummary};

use super::keymap::Action;

/// The interface's whole state.
pub struct App {
    /// The scenario as loaded, for `r` and to tell edited conditions.
    original: Scenario,
    dir: Option<PathBuf>,
    /// The edited file: the source of truth for every number.
    doc: ScenarioDocument,
    /// The edited scenario, with the cut ligaments applied to every condition.
    pub scenario: Scenario,
    /// Ligaments cut in every condition, on top of each condition's own cuts.
    pub extra_cuts: LigamentSet,
    pub study: StudyResult,
    pub summaries: Vec<ConditionSummary>,
    pub solve_time: Duration,
    /// Whether the status line says how long the last solve took: in the
    /// live interface; not in headless frames, which must be the same on
    /// every run.
    pub timings: bool,
    /// The selected condition (the readout's detail, the ligament plot, the
    /// conditions the compensation controls edit).
    pub condition: usize,
    /// Which conditions the plot shows.
    pub shown: Vec<bool>,
    pub plot: PlotKind,
    pub mode: PlotMode,
    pub panel: Panel,
    pub cursor: usize,
    pub focus: Focus,
    pub control: usize,
    pub playing: bool,
    /// An index into [`PLAY_SPEEDS_MS`].
    pub speed: usize,
    pub help: bool,
    /// How far the help is scrolled, and how far it can be (the view says,
    /// for the terminal's size: see [`App::set_scroll_limits`]).
    pub help_scroll: u16,
    help_limit: u16,
    /// The plot large and the controls hidden, for a room.
    pub presentation: bool,
    /// The compensation trade-off in place of the cycle plot.
    pub tradeoff_open: bool,
    pub tradeoff: TradeOffState,
    pub peaks_scroll: usize,
    peaks_limit: usize,
    /// Whether the frame is large enough to show every panel at once.
    large: bool,
    /// The last thing to tell the user (a file written, a key that does
    /// nothing here).
    pub message: Option<String>,
    pub quit: bool,
    /// Whether the user was told of unsaved edits on a quit.
    quit_warned: bool,
    /// The edits, to undo and redo.
    history: changes::History,
    /// The values as last saved (as loaded, before a save), and the values
    /// and file of the last save and of the last export.
    saved: changes::Values,
    saved_file: Option<(changes::Values, PathBuf)>,
    exported: Option<(changes::Values, PathBuf)>,
    /// A file the last key asked the runtime to write.
    write: Option<FileKind>,
    /// `r` asked whether to reset; the next key answers.
    reset_pending: bool,
    /// Work asked for and not yet handed to the runtime.
    jobs: Vec<Job>,
    /// The newest study asked for, and the one shown.
    latest_solve: u64,
    shown_solve: u64,
    latest_tradeoff: u64,
}

impl App {
    /// An interface on a scenario; `dir` is where relative gait paths resolve.
    pub fn new(scenario: Scenario, dir: Option<&Path>) -> Self {
        let doc = scenario.document();
        let saved_doc = doc.clone();
        let started = std::time::Instant::now();
        let study = scenario.run_study();
        let solve_time = started.elapsed();
        let summaries = summary::summarise(&study);
        let n = scenario.conditions.len();
        let cursor = telling_sample(&scenario, &study);
        Self {
            original: scenario.clone(),
            dir: dir.map(Path::to_path_buf),
            doc,
            scenario,
            extra_cuts: LigamentSet::EMPTY,
            study,
            summaries,
            solve_time,
            timings: false,
            condition: 0,
            shown: vec![true; n],
            plot: PlotKind::Att,
            mode: PlotMode::Overlay,
            panel: Panel::Compare,
            cursor,
            focus: Focus::Plot,
            control: 0,
            playing: false,
            speed: 2,
            help: false,
            help_scroll: 0,
            help_limit: u16::MAX,
            presentation: false,
            tradeoff_open: false,
            tradeoff: TradeOffState::Idle,
            peaks_scroll: 0,
            peaks_limit: usize::MAX,
            large: false,
            message: None,
            quit: false,
            quit_warned: false,
            history: changes::History::default(),
            saved: changes::Values {
                doc: saved_doc,
                cuts: LigamentSet::EMPTY,
            },
            saved_file: None,
            exported: None,
            write: None,
            reset_pending: false,
            jobs: Vec::new(),
            latest_solve: 0,
            shown_solve: 0,
            latest_tradeoff: 0,
        }
    }

    /// The edited scenario file.
    pub fn document(&self) -> ScenarioDocument {
        self.doc.clone()
    }

    /// The scenario as loaded, before any edit.
    pub fn original(&self) -> &Scenario {
        &self.original
    }

    pub fn samples(&self) -> usize {
        self.scenario.gait.len()
    }

    /// Whether a study asked for has not arrived yet.
    pub fn solving(&self) -> bool {
        self.latest_solve != self.shown_solve
    }

    /// How far the help and the peaks can scroll at the terminal's size, so
    /// that a key past the end does nothing and the way back is immediate.
    pub fn set_scroll_limits(&mut self, help: u16, peaks: usize, large: bool) {
        self.large = large;
        self.help_limit = help;
        self.peaks_limit = peaks;
        self.help_scroll = self.help_scroll.min(help);
        self.peaks_scroll = self.peaks_scroll.min(peaks);
    }

    /// The work asked for since the last call, for the runtime to do.
    pub fn take_jobs(&mut self) -> Vec<Job> {
        std::mem::take(&mut self.jobs)
    }

    /// Does the work asked for here and now (headless rendering and tests).
    pub fn run_jobs_now(&mut self) {
        for job in self.take_jobs() {
            let finished = job.run();
            self.receive(finished);
        }
    }

    /// Takes a finished piece of work; one older than the newest request of
    /// its kind is dropped.
    pub fn receive(&mut self, finished: Finished) {
        match finished {
            Finished::Solved {
                generation,
                study,
                time,
            } => {
                if generation == self.latest_solve {
                    self.shown_solve = generation;
                    self.solve_time = time;
                    self.summaries = summary::summarise(&study);
                    self.study = study;
                }
            }
            Finished::TradeOff {
                generation,
                condition,
                result,
                time,
            } => {
                if generation == self.latest_tradeoff {
                    self.tradeoff = match result {
                        Ok(points) => TradeOffState::Ready {
                            condition,
                            points,
                            time,
                        },
                        Err(message) => TradeOffState::Failed(message),
                    };
                }
            }
        }
    }

    /// A condition's name as shown: with its current fraction where it was
    /// edited (`comp100 [50%]`), so a name never says what it no longer is.
    pub fn condition_label(&self, i: usize) -> String {
        let name = &self.scenario.conditions[i].name;
        let now = compensation(&self.scenario, i).map(|c| c.fraction);
        let was = compensation(&self.original, i).map(|c| c.fraction);
        match now {
            Some(f) if now != was => format!("{name} [{:.0}%]", f * 100.0),
            _ => name.clone(),
        }
    }

    /// The conditions the plot shows, in order.
    pub fn shown_conditions(&self) -> Vec<usize> {
        (0..self.scenario.conditions.len())
            .filter(|&i| self.shown.get(i).copied().unwrap_or(false))
            .collect()
    }

    /// The compensated condition the compensation controls edit: the selected
    /// one if it is compensated, else the first compensated one.
    pub fn compensated_condition(&self) -> Option<usize> {
        let is_comp = |i: &usize| compensation(&self.scenario, *i).is_some();
        Some(self.condition)
            .filter(is_comp)
            .or_else(|| (0..self.scenario.conditions.len()).find(is_comp))
    }

    /// The healthy reference of the selected compensated condition, or the
    /// scenario's `healthy` condition.
    pub fn baseline(&self) -> Option<usize> {
        let name = self
            .compensated_condition()
            .and_then(|i| compensation(&self.scenario, i))
            .map_or(summary::BASELINE.to_string(), |c| c.healthy.clone());
        self.scenario.condition_index(&name).ok()
    }

    /// Moves the controls' selection to `control`.
    pub fn select_control(&mut self, control: Control) {
        if let Some(i) = Control::all().iter().position(|c| *c == control) {
            self.control = i;
        }
    }

    /// A control's value, as shown.
    pub fn control_value(&self, control: Control) -> String {
        self.value_in(&self.scenario, self.extra_cuts, control, false)
    }

    /// A control's value as the scenario was loaded, where it is edited
    /// (numbers without their unit: `60` for `61 % (was 60)`).
    pub fn control_was(&self, control: Control) -> Option<String> {
        if control == Control::Condition {
            return None;
        }
        let was = self.value_in(&self.original, LigamentSet::EMPTY, control, false);
        (was != self.control_value(control))
            .then(|| self.value_in(&self.original, LigamentSet::EMPTY, control, true))
    }

    fn value_in(&self, s: &Scenario, cuts: LigamentSet, control: Control, bare: bool) -> String {
        let n = &s.normal_activation;
        let comp = self
            .compensated_condition()
            .and_then(|i| compensation(s, i));
        let number =
            |v: f64| {
                control.number().map_or(String::new(), |s| {
                    if bare { s.show_bare(v) } else { s.show(v) }
                })
            };
        match control {
            Control::Condition => self.condition_label(self.condition),
            Control::Compensation => comp.map_or("—".into(), |c| number(c.fraction)),
            Control::WindowStart => comp.map_or("—".into(), |c| number(c.window_pct.0)),
            Control::WindowEnd => comp.map_or("—".into(), |c| number(c.window_pct.1)),
            Control::Peak => number(n.peak),
            Control::PeakPct => number(n.peak_pct),
            Control::Width => number(n.width_pct),
            Control::Slope => number(s.model.params.slope_rad.to_degrees()),
            Control::Ligament(l) => {
                let own = self.original.conditions[self.condition].cut.contains(l);
                if cuts.contains(l) {
                    "cut".into()
                } else if own {
                    "cut (knee)".into()
                } else {
                    "on".into()
                }
            }
        }
    }

    /// Applies one action.
    pub fn update(&mut self, action: Action) {
        let had_message = self.message.take().is_some();
        if !matches!(action, Action::Quit | Action::Escape) {
            self.quit_warned = false;
        }
        if std::mem::take(&mut self.reset_pending) {
            match action {
                Action::Reset | Action::Confirm => self.reset(),
                Action::ForceQuit => self.quit = true,
                _ => self.message = Some("reset cancelled: the edits are kept".into()),
            }
            return;
        }
        if self.help && matches!(action, Action::Up | Action::Down) {
            self.help_scroll = if action == Action::Down {
                (self.help_scroll + 1).min(self.help_limit)
            } else {
                self.help_scroll.saturating_sub(1)
            };
            return;
        }
        if self.help && !matches!(action, Action::Quit | Action::ForceQuit) {
            // Any other key closes the help; only the keys that close it stop
            // there.
            self.help = false;
            if matches!(action, Action::ToggleHelp | Action::Escape) {
                return;
            }
        }
        match action {
            // Esc closes a message, the warning about unsaved edits too: the
            // next Esc warns again, so Esc alone never loses edits.
            Action::Escape if had_message => self.quit_warned = false,
            // Esc leaves a view before it can quit.
            Action::Escape if self.tradeoff_open => self.tradeoff_open = false,
            Action::Escape if self.presentation => self.presentation = false,
            Action::Quit | Action::Escape if self.unsaved() && !self.quit_warned => {
                self.quit_warned = true;
                self.message =
                    Some("unsaved edits: s saves them; q again quits without saving".into());
            }
            Action::Quit | Action::Escape | Action::ForceQuit => self.quit = true,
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
            // Files are written by the runtime (`tui::apply`), when they
            // would say something new.
            Action::Export => self.ask_write(FileKind::Results),
            Action::Save => self.ask_write(FileKind::Scenario),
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

    fn select_condition(&mut self, i: usize) {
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
    }

    fn request_tradeoff(&mut self) {
        let Some(condition) = self.compensated_condition() else {
            return;
        };
        self.latest_tradeoff += 1;
        self.tradeoff = TradeOffState::Computing { condition };
        self.jobs.push(Job::TradeOff {
            generation: self.latest_tradeoff,
            scenario: Box::new(self.scenario.clone()),
            condition,
        });
    }
}

/// Where the torn ACL matters most: of the samples at which the first
/// compensated condition reaches its target, the one where its deficient
/// knee slides furthest beyond the healthy one (the first sample where there
/// is none). The interface opens there.
fn telling_sample(scenario: &Scenario, study: &StudyResult) -> usize {
    let Some((i, comp)) =
        (0..scenario.conditions.len()).find_map(|i| compensation(scenario, i).map(|c| (i, c)))
    else {
        return 0;
    };
    let (Some(h), Some(d)) = (
        study.condition(&comp.healthy),
        study.condition(&comp.deficient),
    ) else {
        return 0;
    };
    let att = |s: &crate::solver::SampleSolution| s.equilibrium.map(|e| e.att);
    study.conditions[i]
        .samples
        .iter()
        .zip(h.samples.iter().zip(&d.samples))
        .enumerate()
        .filter(|(_, (c, _))| c.att_target.is_some() && c.status == crate::solver::Status::Solved)
        .filter_map(|(k, (_, (h, d)))| Some((k, att(d)? - att(h)?)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |(k, _)| k)
}

/// Condition `i`'s compensation, if it is compensated.
fn compensation(scenario: &Scenario, i: usize) -> Option<&Compensation> {
    match &scenario.conditions.get(i)?.rule {
        ActivationRule::Compensate(c) => Some(c),
        _ => None,
    }
}

#[cfg(test)]
mod tests;
