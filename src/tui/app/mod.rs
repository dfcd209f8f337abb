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
mod controls;
mod editing;
mod history;
mod layers;
mod picker;
mod prompt;
mod receive;
mod session;
mod update;
mod work;

use std::path::{Path, PathBuf};
use std::time::Duration;

pub use action::Action;
use changes::Edits;
pub use changes::FileKind;
pub use choices::{Focus, PLAY_SPEEDS_MS, Panel, PlotKind, PlotMode};
use choices::{Limits, Selection};
pub use controls::{Control, Group, NumberSpec};
use layers::Layers;
pub use layers::{Layer, Prompt, Purpose};
pub use session::Session;
use session::compensation;
pub use work::{Choice, Effect, Finished, Job, Knee, Opened, Slot, TradeOffState, Written};

use crate::ligament::{Ligament, LigamentSet};
use crate::scenario::{BUILTINS, Scenario, ScenarioDocument};
use crate::study::StudyResult;
use crate::summary::{self, ConditionSummary};

/// The interface's whole state, readable in one screen: the architecture
/// test (`tests/architecture.rs`) keeps it to at most 14 fields, so that a
/// new part of the state goes into the part it belongs to (a knee's
/// [`Session`], the selection, the layers).
pub struct App {
    /// The knee explored and edited.
    edited: Session,
    /// Its edits: what undo and redo take back, what was written.
    edits: Edits,
    /// The knee compared with it (read-only).
    compare: Option<Session>,
    /// What is selected and shown.
    view: Selection,
    /// What the terminal's size allows.
    limits: Limits,
    /// What is open over the plain view, innermost last.
    layers: Layers,
    /// The last thing to tell the user (a file written, a key that does
    /// nothing here).
    message: Option<String>,
    /// Where a quit stands: warned of unsaved edits, or armed by an Esc.
    leaving: Leaving,
    /// What the current action or result asks the runtime to do.
    effects: Vec<Effect>,
    /// The id of the newest request for work (each one a new id), and the
    /// scenarios asked for that have not arrived: edits wait for one in
    /// place of the edited knee.
    requests: u64,
    opening: Vec<Opening>,
    /// What the scenario picker offers.
    choices: Vec<Choice>,
    /// The folder files are written in (none headless: then a name is
    /// not checked against the files there).
    out_dir: Option<PathBuf>,
    /// Whether the status line says how long the last solve took: in the
    /// live interface; not in headless frames, which must be the same on
    /// every run.
    timings: bool,
}

/// Where a quit stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Leaving {
    #[default]
    No,
    /// The user was told of unsaved edits on a quit: q again quits.
    Warned,
    /// The last key was an Esc that said the next one quits.
    EscapeArmed,
}

/// A scenario asked for, for a knee, not yet arrived.
#[derive(Debug, Clone)]
struct Opening {
    knee: Knee,
    id: u64,
    name: String,
}

impl App {
    /// An interface on a scenario. The study is solved here, before the
    /// first frame.
    pub fn new(scenario: Scenario) -> Self {
        let edited = Session::solved(scenario);
        let cursor = telling_sample(edited.scenario(), edited.study());
        Self {
            edits: Edits::new(&edited.doc),
            view: Selection::new(edited.scenario().conditions.len(), cursor),
            edited,
            compare: None,
            limits: Limits::default(),
            layers: Layers::default(),
            message: None,
            leaving: Leaving::No,
            effects: Vec::new(),
            requests: 0,
            opening: Vec::new(),
            choices: BUILTINS.iter().map(Choice::Builtin).collect(),
            out_dir: None,
            timings: false,
        }
    }

    /// A new id for a request for work.
    fn next_request(&mut self) -> u64 {
        self.requests += 1;
        self.requests
    }

    /// Opens on condition `i` (the first if there is no such condition).
    pub fn with_condition(mut self, i: usize) -> Self {
        if i < self.edited.scenario.conditions.len() {
            self.view.condition = i;
        }
        self
    }

    pub fn with_plot(mut self, plot: PlotKind) -> Self {
        self.view.plot = plot;
        self
    }

    /// Opens with the cursor at sample `i` (0-based; the last past the end).
    pub fn with_cursor(mut self, i: usize) -> Self {
        self.view.cursor = i.min(self.samples() - 1);
        self
    }

    pub fn with_panel(mut self, panel: Panel) -> Self {
        self.view.panel = panel;
        self
    }

    pub fn with_focus(mut self, focus: Focus) -> Self {
        self.view.focus = focus;
        self
    }

    /// Whether the status line says how long the last solve took (the live
    /// interface; a headless frame must be the same on every run).
    pub fn with_timings(mut self, on: bool) -> Self {
        self.timings = on;
        self
    }

    /// Writes files in `dir` (the names a save or export offers are free
    /// there).
    pub fn with_out_dir(mut self, dir: &Path) -> Self {
        self.set_out_dir(dir);
        self
    }

    /// The folder files are written in, where the interface has one.
    pub fn out_dir(&self) -> Option<&Path> {
        self.out_dir.as_deref()
    }

    /// As [`App::with_out_dir`], on the interface as it stands.
    pub fn set_out_dir(&mut self, dir: &Path) {
        self.out_dir = Some(dir.to_path_buf());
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

    /// With a cohort's knees in the picker (`--knees`): each knee's file,
    /// label and what the picker says of it. A knee whose file is already
    /// offered takes its place.
    pub fn with_knees(
        mut self,
        knees: impl IntoIterator<Item = (PathBuf, String, String)>,
    ) -> Self {
        for (path, label, summary) in knees {
            self.choices.retain(|c| c != &Choice::File(path.clone()));
            let taken = self
                .choices
                .iter()
                .any(|c| matches!(c, Choice::Knee { path: p, .. } if p == &path));
            if !taken {
                self.choices.push(Choice::Knee {
                    path,
                    label,
                    summary,
                });
            }
        }
        self
    }

    /// Opens comparing with `scenario` (solved here, as the first is).
    pub fn with_comparison(mut self, scenario: Scenario) -> Self {
        self.compare = Some(Session::solved(scenario));
        self
    }

    /// The edited scenario file.
    pub fn document(&self) -> ScenarioDocument {
        self.edited.doc.clone()
    }

    /// The scenario as loaded, before any edit.
    pub fn original(&self) -> &Scenario {
        &self.edited.original
    }

    /// The edited scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.edited.scenario
    }

    /// The study shown: the newest that has arrived.
    pub fn study(&self) -> &StudyResult {
        self.edited.study()
    }

    pub fn summaries(&self) -> &[ConditionSummary] {
        self.edited.summaries()
    }

    /// How long the study shown took.
    pub fn solve_time(&self) -> Duration {
        self.edited.solve_time()
    }

    pub fn timings(&self) -> bool {
        self.timings
    }

    /// The selected condition.
    pub fn condition(&self) -> usize {
        self.view.condition
    }

    pub fn plot(&self) -> PlotKind {
        self.view.plot
    }

    pub fn mode(&self) -> PlotMode {
        self.view.mode
    }

    pub fn panel(&self) -> Panel {
        self.view.panel
    }

    /// The cursor's sample (0-based).
    pub fn cursor(&self) -> usize {
        self.view.cursor
    }

    pub fn focus(&self) -> Focus {
        self.view.focus
    }

    /// The selected control, an index into [`Control::all`].
    pub fn control(&self) -> usize {
        self.view.control
    }

    pub fn playing(&self) -> bool {
        self.view.playing
    }

    /// The play speed, an index into [`PLAY_SPEEDS_MS`].
    pub fn speed(&self) -> usize {
        self.view.speed
    }

    /// Whether the help is open.
    pub fn help(&self) -> bool {
        self.layers.has(&Layer::Help { scroll: 0 })
    }

    pub fn help_scroll(&self) -> u16 {
        self.layers
            .iter()
            .find_map(|l| match l {
                Layer::Help { scroll } => Some(*scroll),
                _ => None,
            })
            .unwrap_or(0)
    }

    pub fn presentation(&self) -> bool {
        self.layers.has(&Layer::Presentation)
    }

    /// Whether the trade-off shows in place of the cycle plot.
    pub fn tradeoff_open(&self) -> bool {
        self.layers.has(&Layer::TradeOff)
    }

    /// What is open over the plain view, innermost last.
    pub fn layers(&self) -> impl Iterator<Item = &Layer> {
        self.layers.iter()
    }

    /// The line being typed, if one is.
    pub fn prompt(&self) -> Option<&Prompt> {
        match self.layers.top() {
            Some(Layer::Prompt(p)) => Some(p),
            _ => None,
        }
    }

    /// The edited knee.
    pub fn edited_knee(&self) -> &Session {
        &self.edited
    }

    /// The edited knee's trade-off.
    pub fn tradeoff(&self) -> &TradeOffState {
        self.edited.tradeoff()
    }

    pub fn peaks_scroll(&self) -> usize {
        self.view.peaks_scroll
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
                self.edited
                    .scenario
                    .conditions
                    .iter()
                    .all(|c| c.cut.contains(*l))
                    && self
                        .edited
                        .original
                        .conditions
                        .iter()
                        .any(|c| !c.cut.contains(*l))
            })
            .collect()
    }

    /// The ligaments the scenario's file cuts in every condition that the
    /// edits have restored in every condition.
    pub fn lifted_cuts(&self) -> LigamentSet {
        Ligament::ALL
            .into_iter()
            .filter(|l| {
                self.edited
                    .original
                    .conditions
                    .iter()
                    .all(|c| c.cut.contains(*l))
                    && self
                        .edited
                        .scenario
                        .conditions
                        .iter()
                        .all(|c| !c.cut.contains(*l))
            })
            .collect()
    }

    pub fn samples(&self) -> usize {
        self.edited.scenario.gait.len()
    }

    /// Whether a study asked for the edited knee (a solve, or a scenario
    /// to open in its place) has not arrived yet.
    pub fn solving(&self) -> bool {
        self.edited.solving() || self.opening.iter().any(|o| o.knee == Knee::Edited)
    }

    /// How far the help and the peaks can scroll at the terminal's size, so
    /// that a key past the end does nothing and the way back is immediate.
    pub fn set_scroll_limits(&mut self, help: u16, peaks: usize, large: bool) {
        self.limits.large = large;
        self.limits.help = help;
        self.limits.peaks = peaks;
        for layer in self.layers.iter_mut() {
            if let Layer::Help { scroll } = layer {
                *scroll = (*scroll).min(help);
            }
        }
        self.view.peaks_scroll = self.view.peaks_scroll.min(peaks);
    }
    /// A condition's name as shown: with its current fraction where it was
    /// edited (`comp100 [50%]`), so a name never says what it no longer is.
    pub fn condition_label(&self, i: usize) -> String {
        let name = &self.edited.scenario.conditions[i].name;
        let now = compensation(&self.edited.scenario, i).map(|c| c.fraction);
        let was = compensation(&self.edited.original, i).map(|c| c.fraction);
        match now {
            Some(f) if now != was => format!("{name} [{:.0}%]", f * 100.0),
            _ => name.clone(),
        }
    }

    /// The conditions the plot shows, in order.
    pub fn shown_conditions(&self) -> Vec<usize> {
        (0..self.edited.scenario.conditions.len())
            .filter(|&i| self.view.shown.get(i).copied().unwrap_or(false))
            .collect()
    }

    /// The compensated condition the compensation controls edit: the selected
    /// one if it is compensated, else the first compensated one.
    pub fn compensated_condition(&self) -> Option<usize> {
        let is_comp = |i: &usize| compensation(&self.edited.scenario, *i).is_some();
        Some(self.view.condition)
            .filter(is_comp)
            .or_else(|| (0..self.edited.scenario.conditions.len()).find(is_comp))
    }

    /// The healthy reference of the selected compensated condition, or the
    /// scenario's `healthy` condition.
    pub fn baseline(&self) -> Option<usize> {
        let name = self
            .compensated_condition()
            .and_then(|i| compensation(&self.edited.scenario, i))
            .map_or(summary::BASELINE.to_string(), |c| c.healthy.clone());
        self.edited.scenario.condition_index(&name).ok()
    }

    /// Moves the controls' selection to `control`.
    pub fn select_control(&mut self, control: Control) {
        if let Some(i) = Control::all().iter().position(|c| *c == control) {
            self.view.control = i;
        }
    }

    /// A control's value, as shown.
    pub fn control_value(&self, control: Control) -> String {
        self.value_in(&self.edited.scenario, self.extra_cuts(), control, false)
    }

    /// A control's value as the scenario was loaded, where it is edited
    /// (numbers without their unit: `60` for `61 % (was 60)`).
    pub fn control_was(&self, control: Control) -> Option<String> {
        if control == Control::Condition {
            return None;
        }
        let was = self.value_in(&self.edited.original, LigamentSet::EMPTY, control, false);
        (was != self.control_value(control))
            .then(|| self.value_in(&self.edited.original, LigamentSet::EMPTY, control, true))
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
            Control::Condition => self.condition_label(self.view.condition),
            Control::Compensation => comp.map_or("—".into(), |c| number(c.fraction)),
            Control::WindowStart => comp.map_or("—".into(), |c| number(c.window_pct.0)),
            Control::WindowEnd => comp.map_or("—".into(), |c| number(c.window_pct.1)),
            Control::Peak => number(n.peak),
            Control::PeakPct => number(n.peak_pct),
            Control::Width => number(n.width_pct),
            Control::Slope => number(s.model.params.slope_rad.to_degrees()),
            Control::Ligament(l) => {
                let own = s.conditions[self.view.condition].cut.contains(l);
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

#[cfg(test)]
mod tests;
