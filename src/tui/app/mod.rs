//! The interface's model: the scenario being edited (its document is the one
//! source of every value), what is selected and shown, the latest results,
//! an optional second knee to compare with, and `update`, which applies an
//! action and returns the [`Effect`]s it wants: work that takes time (a
//! study, a scenario to open, a trade-off sweep) as a [`Job`], files to
//! write, the end. The runtime performs them and hands back a
//! [`Finished`]; results older than the newest request for their knee are
//! dropped.

mod action;
mod changes;
mod choices;
mod compare;
mod comparison;
mod controls;
mod editing;
mod history;
mod picker;
mod receive;
mod update;
mod work;

use std::path::{Path, PathBuf};
use std::time::Duration;

pub use action::Action;
pub use changes::FileKind;
use choices::Picker;
pub use choices::{Focus, PLAY_SPEEDS_MS, Panel, PlotKind, PlotMode};
pub use comparison::Comparison;
pub use controls::{Control, Group, NumberSpec};
pub use work::{Choice, Effect, Finished, Job, Knee, Opened, Slot, TradeOffState, Written};

use crate::ligament::{Ligament, LigamentSet};
use crate::scenario::{BUILTINS, Scenario, ScenarioDocument};
use crate::study::{ActivationRule, Compensation, StudyResult};
use crate::summary::{self, ConditionSummary};

/// The interface's whole state.
pub struct App {
    /// The scenario as loaded, for `r` and to tell edited values.
    original: Scenario,
    dir: Option<PathBuf>,
    /// The edited file: the source of truth for every value the controls
    /// edit, numbers and ligament cuts alike.
    doc: ScenarioDocument,
    /// The edited scenario, as read from `doc` (kept, not re-read per frame).
    scenario: Scenario,
    study: StudyResult,
    summaries: Vec<ConditionSummary>,
    solve_time: Duration,
    /// Whether the status line says how long the last solve took: in the
    /// live interface; not in headless frames, which must be the same on
    /// every run.
    timings: bool,
    /// The selected condition (the readout's detail, the ligament plot, the
    /// conditions the compensation controls edit).
    condition: usize,
    /// Which conditions the plot shows.
    shown: Vec<bool>,
    plot: PlotKind,
    mode: PlotMode,
    panel: Panel,
    cursor: usize,
    focus: Focus,
    control: usize,
    playing: bool,
    /// An index into [`PLAY_SPEEDS_MS`].
    speed: usize,
    help: bool,
    /// How far the help is scrolled, and how far it can be (the view says,
    /// for the terminal's size: see [`App::set_scroll_limits`]).
    help_scroll: u16,
    help_limit: u16,
    /// The plot large and the controls hidden, for a room.
    presentation: bool,
    /// The compensation trade-off in place of the cycle plot.
    tradeoff_open: bool,
    tradeoff: TradeOffState,
    peaks_scroll: usize,
    peaks_limit: usize,
    /// Whether the frame is large enough to show every panel at once.
    large: bool,
    /// The last thing to tell the user (a file written, a key that does
    /// nothing here).
    message: Option<String>,
    /// Whether the user was told of unsaved edits on a quit.
    quit_warned: bool,
    /// Whether the last key was an Esc that said the next one quits.
    escape_armed: bool,
    /// The edits, to undo and redo.
    history: changes::History,
    /// The values as last saved (as loaded, before a save), and the values
    /// and file of the last save and of the last export.
    saved: changes::Values,
    saved_file: Option<(changes::Values, PathBuf)>,
    exported: Option<(changes::Values, PathBuf)>,
    /// `r` asked whether to reset; the next key answers.
    reset_pending: bool,
    /// What the current action or result asks the runtime to do.
    effects: Vec<Effect>,
    /// Per knee ([`Knee::index`]): the newest study asked for (a solve or
    /// an open), the one shown, and the newest trade-off asked for.
    latest_study: [u64; 2],
    shown_study: [u64; 2],
    latest_tradeoff: [u64; 2],
    /// The scenario asked for in place of the edited one, until it arrives
    /// (edits wait for it).
    opening: Option<String>,
    /// The knee compared with the edited one (read-only).
    compare: Option<Comparison>,
    /// Whether the plot shows the compared knee's curves for every shown
    /// condition (else for the selected one only).
    compare_all: bool,
    /// What the scenario picker offers, and where it stands when open.
    choices: Vec<Choice>,
    picker: Option<Picker>,
}

impl App {
    /// An interface on a scenario; `dir` is where relative gait paths
    /// resolve. The study is solved here, before the first frame.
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
            quit_warned: false,
            escape_armed: false,
            history: changes::History::default(),
            saved: changes::Values { doc: saved_doc },
            saved_file: None,
            exported: None,
            reset_pending: false,
            effects: Vec::new(),
            latest_study: [0; 2],
            shown_study: [0; 2],
            latest_tradeoff: [0; 2],
            opening: None,
            compare: None,
            compare_all: false,
            choices: BUILTINS.iter().map(Choice::Builtin).collect(),
            picker: None,
        }
    }

    /// Opens on condition `i` (the first if there is no such condition).
    pub fn with_condition(mut self, i: usize) -> Self {
        if i < self.scenario.conditions.len() {
            self.condition = i;
        }
        self
    }

    pub fn with_plot(mut self, plot: PlotKind) -> Self {
        self.plot = plot;
        self
    }

    /// Opens with the cursor at sample `i` (0-based; the last past the end).
    pub fn with_cursor(mut self, i: usize) -> Self {
        self.cursor = i.min(self.samples() - 1);
        self
    }

    pub fn with_panel(mut self, panel: Panel) -> Self {
        self.panel = panel;
        self
    }

    pub fn with_focus(mut self, focus: Focus) -> Self {
        self.focus = focus;
        self
    }

    /// Whether the status line says how long the last solve took (the live
    /// interface; a headless frame must be the same on every run).
    pub fn with_timings(mut self, on: bool) -> Self {
        self.timings = on;
        self
    }

    /// Offers these scenario files in the picker too, after the built-in
    /// scenarios (those given on the command line).
    pub fn with_files(mut self, files: impl IntoIterator<Item = PathBuf>) -> Self {
        for file in files {
            let choice = Choice::File(file);
            if !self.choices.contains(&choice) {
                self.choices.push(choice);
            }
        }
        self
    }

    /// Opens comparing with `scenario` (solved here, as the first is).
    pub fn with_comparison(mut self, scenario: Scenario) -> Self {
        let study = scenario.run_study();
        self.compare = Some(Comparison::new(scenario, study));
        self
    }

    /// The edited scenario file.
    pub fn document(&self) -> ScenarioDocument {
        self.doc.clone()
    }

    /// The scenario as loaded, before any edit.
    pub fn original(&self) -> &Scenario {
        &self.original
    }

    /// The edited scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The study shown: the newest that has arrived.
    pub fn study(&self) -> &StudyResult {
        &self.study
    }

    pub fn summaries(&self) -> &[ConditionSummary] {
        &self.summaries
    }

    /// How long the study shown took.
    pub fn solve_time(&self) -> Duration {
        self.solve_time
    }

    pub fn timings(&self) -> bool {
        self.timings
    }

    /// The selected condition.
    pub fn condition(&self) -> usize {
        self.condition
    }

    pub fn plot(&self) -> PlotKind {
        self.plot
    }

    pub fn mode(&self) -> PlotMode {
        self.mode
    }

    pub fn panel(&self) -> Panel {
        self.panel
    }

    /// The cursor's sample (0-based).
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    pub fn focus(&self) -> Focus {
        self.focus
    }

    /// The selected control, an index into [`Control::all`].
    pub fn control(&self) -> usize {
        self.control
    }

    pub fn playing(&self) -> bool {
        self.playing
    }

    /// The play speed, an index into [`PLAY_SPEEDS_MS`].
    pub fn speed(&self) -> usize {
        self.speed
    }

    /// Whether the help is open.
    pub fn help(&self) -> bool {
        self.help
    }

    pub fn help_scroll(&self) -> u16 {
        self.help_scroll
    }

    pub fn presentation(&self) -> bool {
        self.presentation
    }

    /// Whether the trade-off shows in place of the cycle plot.
    pub fn tradeoff_open(&self) -> bool {
        self.tradeoff_open
    }

    /// The edited knee's trade-off.
    pub fn tradeoff(&self) -> &TradeOffState {
        &self.tradeoff
    }

    pub fn peaks_scroll(&self) -> usize {
        self.peaks_scroll
    }

    /// What to tell the user, if anything.
    pub fn message(&self) -> Option<&str> {
        self.message.as_deref()
    }

    /// The ligaments cut in every condition on top of each condition's own
    /// cuts (read from the document: the cuts are written there).
    pub fn extra_cuts(&self) -> LigamentSet {
        Ligament::ALL
            .into_iter()
            .filter(|l| {
                self.scenario.conditions.iter().all(|c| c.cut.contains(*l))
                    && self.original.conditions.iter().any(|c| !c.cut.contains(*l))
            })
            .collect()
    }

    /// The ligaments the scenario's file cuts in every condition that the
    /// edits have restored in every condition.
    pub fn lifted_cuts(&self) -> LigamentSet {
        Ligament::ALL
            .into_iter()
            .filter(|l| {
                self.original.conditions.iter().all(|c| c.cut.contains(*l))
                    && self.scenario.conditions.iter().all(|c| !c.cut.contains(*l))
            })
            .collect()
    }

    pub fn samples(&self) -> usize {
        self.scenario.gait.len()
    }

    /// Whether a study asked for the edited knee has not arrived yet.
    pub fn solving(&self) -> bool {
        self.latest_study[0] != self.shown_study[0]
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
        self.value_in(&self.scenario, self.extra_cuts(), control, false)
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
                let own = s.conditions[self.condition].cut.contains(l);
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
