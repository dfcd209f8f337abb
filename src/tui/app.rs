//! The interface's model: the scenario being edited, what is selected, and the
//! latest results; and `update`, which applies an action and re-solves the
//! study when a parameter changed.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::ligament::{Ligament, LigamentSet};
use crate::outputs::{self, Output};
use crate::scenario::{Scenario, ScenarioDocument};
use crate::study::{ActivationRule, StudyResult};
use crate::summary::{self, ConditionSummary};

use super::keymap::Action;
use super::worker::Worker;

/// What the plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    Att,
    Hamstring,
    Quadriceps,
    TfContact,
    PfContact,
    Ligaments,
}

impl PlotKind {
    pub const ALL: [PlotKind; 6] = [
        PlotKind::Att,
        PlotKind::Hamstring,
        PlotKind::Quadriceps,
        PlotKind::TfContact,
        PlotKind::PfContact,
        PlotKind::Ligaments,
    ];

    /// The output it plots (the ligament plot shows every ligament's AP
    /// force).
    pub fn output(self) -> Option<&'static Output> {
        let key = match self {
            PlotKind::Att => "att_mm",
            PlotKind::Hamstring => "hamstring_activation",
            PlotKind::Quadriceps => "quadriceps_activation",
            PlotKind::TfContact => "tf_contact_n",
            PlotKind::PfContact => "pf_contact_n",
            PlotKind::Ligaments => return None,
        };
        outputs::find(key)
    }

    pub fn title(self) -> String {
        match self.output() {
            Some(o) => o.label_with_unit(),
            None => "ligament AP forces (N)".to_string(),
        }
    }

    /// The name `kneesim render --plot` takes.
    pub fn key(self) -> &'static str {
        match self {
            PlotKind::Att => "att",
            PlotKind::Hamstring => "hamstring",
            PlotKind::Quadriceps => "quadriceps",
            PlotKind::TfContact => "tf",
            PlotKind::PfContact => "pf",
            PlotKind::Ligaments => "ligaments",
        }
    }

    pub fn from_key(key: &str) -> Option<PlotKind> {
        PlotKind::ALL.into_iter().find(|p| p.key() == key)
    }
}

/// The pane that has the keyboard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    Controls,
    Plot,
}

/// The lower panel's view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    Readout,
    Knee,
    Peaks,
}

/// An editable control.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    Condition,
    Compensation,
    Peak,
    PeakPct,
    Width,
    WindowStart,
    WindowEnd,
    Slope,
    Ligament(Ligament),
}

impl Control {
    pub fn all() -> Vec<Control> {
        let mut all = vec![
            Control::Condition,
            Control::Compensation,
            Control::Peak,
            Control::PeakPct,
            Control::Width,
            Control::WindowStart,
            Control::WindowEnd,
            Control::Slope,
        ];
        all.extend(Ligament::ALL.map(Control::Ligament));
        all
    }

    pub fn label(self) -> String {
        match self {
            Control::Condition => "condition".into(),
            Control::Compensation => "compensation".into(),
            Control::Peak => "activation A0".into(),
            Control::PeakPct => "activation t0".into(),
            Control::Width => "activation w".into(),
            Control::WindowStart => "window start".into(),
            Control::WindowEnd => "window end".into(),
            Control::Slope => "plateau slope".into(),
            Control::Ligament(l) => l.label().into(),
        }
    }

    /// The dotted path of the number a scenario-wide control edits, with its
    /// small and big steps.
    fn number(self) -> Option<(&'static str, f64, f64)> {
        Some(match self {
            Control::Peak => ("activation.normal.peak", 0.01, 0.1),
            Control::PeakPct => ("activation.normal.peak-pct", 1.0, 10.0),
            Control::Width => ("activation.normal.width-pct", 1.0, 10.0),
            Control::Slope => ("plateau.slope-deg", 0.5, 2.0),
            _ => return None,
        })
    }
}

/// The interface's whole state.
pub struct App {
    /// The scenario as loaded, for `r`.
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
    pub condition: usize,
    pub overlay: bool,
    pub plot: PlotKind,
    pub panel: Panel,
    pub cursor: usize,
    pub focus: Focus,
    pub control: usize,
    pub playing: bool,
    pub help: bool,
    /// The last thing to tell the user (a file written, an edit refused).
    pub message: Option<String>,
    pub quit: bool,
    /// Edits not yet saved, and whether the user was told so on a quit.
    pub unsaved: bool,
    quit_warned: bool,
    /// Solving off the input thread, in the interactive interface.
    worker: Option<Worker>,
    /// Which edit the shown results answer.
    shown: u64,
}

impl App {
    /// An interface on a scenario; `dir` is where relative gait paths resolve.
    pub fn new(scenario: Scenario, dir: Option<&Path>) -> Self {
        let doc = scenario.document();
        let started = Instant::now();
        let study = scenario.run_study();
        let solve_time = started.elapsed();
        let summaries = summary::summarise(&study);
        Self {
            original: scenario.clone(),
            dir: dir.map(Path::to_path_buf),
            doc,
            scenario,
            extra_cuts: LigamentSet::EMPTY,
            study,
            summaries,
            solve_time,
            condition: 0,
            overlay: false,
            plot: PlotKind::Att,
            panel: Panel::Readout,
            cursor: 0,
            focus: Focus::Controls,
            control: 0,
            playing: false,
            help: false,
            message: None,
            quit: false,
            unsaved: false,
            quit_warned: false,
            worker: None,
            shown: 0,
        }
    }

    /// From now on, edits are solved on a worker thread and the results shown
    /// when they arrive (see [`receive_results`](Self::receive_results)).
    pub fn solve_in_background(&mut self) {
        self.worker = Some(Worker::start());
    }

    /// Takes the newest results from the worker, if any have arrived.
    pub fn receive_results(&mut self) {
        if let Some(solved) = self.worker.as_mut().and_then(Worker::poll) {
            self.shown = solved.generation;
            self.solve_time = solved.time;
            self.summaries = summary::summarise(&solved.study);
            self.study = solved.study;
        }
    }

    /// Whether the shown results are older than the last edit.
    pub fn solving(&self) -> bool {
        self.worker.as_ref().is_some_and(|w| w.busy(self.shown))
    }

    /// The edited scenario file.
    pub fn document(&self) -> ScenarioDocument {
        self.doc.clone()
    }

    pub fn samples(&self) -> usize {
        self.scenario.gait.len()
    }

    /// The compensated condition the compensation controls edit: the selected
    /// one if it is compensated, else the first compensated one.
    pub fn compensated_condition(&self) -> Option<usize> {
        let is_comp = |i: &usize| {
            matches!(
                self.scenario.conditions[*i].rule,
                ActivationRule::Compensate(_)
            )
        };
        Some(self.condition)
            .filter(is_comp)
            .or_else(|| (0..self.scenario.conditions.len()).find(is_comp))
    }

    /// Moves the controls' selection to `control`.
    pub fn select_control(&mut self, control: Control) {
        if let Some(i) = Control::all().iter().position(|c| *c == control) {
            self.control = i;
        }
    }

    /// The focused control's value, as shown.
    pub fn control_value(&self, control: Control) -> String {
        let n = &self.scenario.normal_activation;
        let comp =
            self.compensated_condition()
                .and_then(|i| match &self.scenario.conditions[i].rule {
                    ActivationRule::Compensate(c) => Some(c.clone()),
                    _ => None,
                });
        match control {
            Control::Condition => self.scenario.conditions[self.condition].name.clone(),
            Control::Compensation => {
                comp.map_or("—".into(), |c| format!("{:.0} %", c.fraction * 100.0))
            }
            Control::Peak => format!("{:.2} MIF", n.peak),
            Control::PeakPct => format!("{:.0} %", n.peak_pct),
            Control::Width => format!("{:.0} %", n.width_pct),
            Control::WindowStart => {
                comp.map_or("—".into(), |c| format!("{:.0} %", c.window_pct.0))
            }
            Control::WindowEnd => comp.map_or("—".into(), |c| format!("{:.0} %", c.window_pct.1)),
            Control::Slope => format!("{:.1}°", self.scenario.model.params.slope_rad.to_degrees()),
            Control::Ligament(l) => if self.extra_cuts.contains(l) {
                "cut"
            } else {
                "on"
            }
            .into(),
        }
    }

    /// Applies one action.
    pub fn update(&mut self, action: Action) {
        self.message = None;
        if action != Action::Quit {
            self.quit_warned = false;
        }
        let controls = Control::all();
        match action {
            Action::Quit if self.unsaved && !self.quit_warned => {
                self.quit_warned = true;
                self.message =
                    Some("unsaved edits: s saves them, q again quits without saving".into());
            }
            Action::Quit | Action::ForceQuit => self.quit = true,
            Action::ToggleHelp => self.help = !self.help,
            Action::FocusNext | Action::FocusPrevious => {
                self.focus = match self.focus {
                    Focus::Controls => Focus::Plot,
                    Focus::Plot => Focus::Controls,
                }
            }
            Action::Up => self.control = (self.control + controls.len() - 1) % controls.len(),
            Action::Down => self.control = (self.control + 1) % controls.len(),
            Action::Decrease | Action::Increase | Action::DecreaseMore | Action::IncreaseMore => {
                let sign = if matches!(action, Action::Decrease | Action::DecreaseMore) {
                    -1.0
                } else {
                    1.0
                };
                let big = matches!(action, Action::DecreaseMore | Action::IncreaseMore);
                match self.focus {
                    Focus::Plot => self.move_cursor(sign as i64 * if big { 10 } else { 1 }),
                    Focus::Controls => self.adjust(controls[self.control], sign, big),
                }
            }
            Action::SelectCondition(i) => {
                if i < self.scenario.conditions.len() {
                    self.condition = i;
                }
            }
            Action::ToggleOverlay => self.overlay = !self.overlay,
            Action::NextPlot | Action::PreviousPlot => {
                let n = PlotKind::ALL.len();
                let i = PlotKind::ALL
                    .iter()
                    .position(|p| *p == self.plot)
                    .unwrap_or(0);
                let next = if action == Action::NextPlot {
                    (i + 1) % n
                } else {
                    (i + n - 1) % n
                };
                self.plot = PlotKind::ALL[next];
            }
            Action::NextPanel => {
                self.panel = match self.panel {
                    Panel::Readout => Panel::Knee,
                    Panel::Knee => Panel::Peaks,
                    Panel::Peaks => Panel::Readout,
                }
            }
            Action::TogglePlay => self.playing = !self.playing,
            Action::Reset => {
                self.doc = self.original.document();
                self.extra_cuts = LigamentSet::EMPTY;
                self.unsaved = false;
                self.reload();
                self.message = Some("reset to the scenario's values".into());
            }
            Action::Export | Action::Save => {}
        }
    }

    /// One animation step.
    pub fn tick(&mut self) {
        if self.playing {
            self.cursor = (self.cursor + 1) % self.samples();
        }
    }

    fn move_cursor(&mut self, by: i64) {
        let n = self.samples() as i64;
        self.cursor = (self.cursor as i64 + by).clamp(0, n - 1) as usize;
    }

    fn adjust(&mut self, control: Control, sign: f64, big: bool) {
        if let Some((path, small, large)) = control.number() {
            let step = if big { large } else { small };
            self.edit(&[path.to_string()], |v| v + sign * step);
            return;
        }
        match control {
            Control::Condition => {
                let n = self.scenario.conditions.len();
                self.condition = (self.condition + if sign > 0.0 { 1 } else { n - 1 }) % n;
            }
            Control::Compensation => {
                let Some(i) = self.compensated_condition() else {
                    self.message = Some("the scenario has no compensated condition".into());
                    return;
                };
                let step = if big { 0.25 } else { 0.05 };
                let path = format!("conditions[{i}].activation.compensate.fraction");
                self.edit(&[path], |v| ((v + sign * step) * 100.0).round() / 100.0);
            }
            Control::WindowStart | Control::WindowEnd => {
                let end = usize::from(control == Control::WindowEnd);
                let step = if big { 10.0 } else { 1.0 };
                let paths: Vec<String> = self
                    .scenario
                    .conditions
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| matches!(c.rule, ActivationRule::Compensate(_)))
                    .map(|(i, _)| {
                        format!("conditions[{i}].activation.compensate.window-pct[{end}]")
                    })
                    .collect();
                if paths.is_empty() {
                    self.message = Some("the scenario has no compensated condition".into());
                    return;
                }
                self.edit(&paths, |v| v + sign * step);
            }
            Control::Ligament(l) => {
                self.extra_cuts = if self.extra_cuts.contains(l) {
                    self.extra_cuts.iter().filter(|x| *x != l).collect()
                } else {
                    self.extra_cuts.with(l)
                };
                self.unsaved = true;
                self.reload();
            }
            _ => {}
        }
    }

    /// Applies `change` to the numbers at `paths`; an edit the scenario would
    /// refuse (out of range) is undone and said why.
    fn edit(&mut self, paths: &[String], change: impl Fn(f64) -> f64) {
        let before = self.doc.clone();
        for path in paths {
            let result = self
                .doc
                .number(path)
                .and_then(|v| self.doc.set_number(path, change(v), None));
            if let Err(e) = result {
                self.doc = before;
                self.message = Some(e.to_string());
                return;
            }
        }
        match Scenario::from_document(&self.doc, self.dir.as_deref()) {
            Ok(scenario) => {
                self.unsaved = true;
                self.solve(scenario);
            }
            Err(e) => {
                self.doc = before;
                self.message = Some(format!("not applied: {}", e.message));
            }
        }
    }

    /// Re-reads the edited document and re-solves the whole study.
    fn reload(&mut self) {
        if let Ok(scenario) = Scenario::from_document(&self.doc, self.dir.as_deref()) {
            self.solve(scenario);
        }
    }

    /// Solves the study of an edited scenario (on the worker, if there is one),
    /// with the ligaments cut here applied to every condition.
    fn solve(&mut self, mut scenario: Scenario) {
        for c in &mut scenario.conditions {
            c.cut = c.cut.union(self.extra_cuts);
        }
        if let Some(worker) = &mut self.worker {
            // The controls show the edit at once; its results follow.
            worker.submit(scenario.clone());
            self.scenario = scenario;
            return;
        }
        let started = Instant::now();
        self.study = scenario.run_study();
        self.solve_time = started.elapsed();
        self.summaries = summary::summarise(&self.study);
        self.scenario = scenario;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn app() -> App {
        App::new(Scenario::embedded(), None)
    }

    #[test]
    fn adjusting_a_control_re_solves() {
        let mut app = app();
        let att = |a: &App| a.study.conditions[1].samples[10].equilibrium.unwrap().att;
        let before = att(&app);
        // Focus the plateau slope and raise it.
        app.select_control(Control::Slope);
        app.update(Action::IncreaseMore);
        assert_eq!(app.control_value(Control::Slope), "10.0°");
        assert_ne!(att(&app), before);
        app.update(Action::Reset);
        assert_eq!(att(&app), before);
    }

    #[test]
    fn compensation_steps_and_limits() {
        let mut app = app();
        app.update(Action::SelectCondition(2));
        app.select_control(Control::Compensation);
        app.update(Action::Increase);
        assert_eq!(app.control_value(Control::Compensation), "55 %");
        for _ in 0..20 {
            app.update(Action::Increase);
        }
        // The loader refuses a fraction above 1: the edit stops there.
        assert_eq!(app.control_value(Control::Compensation), "100 %");
        assert!(app.message.is_some());
    }

    #[test]
    fn cutting_a_ligament_applies_to_every_condition() {
        let mut app = app();
        app.select_control(Control::Ligament(Ligament::Mcl));
        app.update(Action::Increase);
        assert_eq!(app.control_value(Control::Ligament(Ligament::Mcl)), "cut");
        for c in &app.study.conditions {
            assert!(c.cut.contains(Ligament::Mcl));
            assert!(
                c.samples
                    .iter()
                    .filter_map(|s| s.equilibrium)
                    .all(|e| e.ligament_tensions[Ligament::Mcl.index()] == 0.0)
            );
        }
    }

    #[test]
    fn background_solves_arrive_and_match_the_foreground() {
        let mut fg = app();
        let mut bg = app();
        bg.solve_in_background();
        for a in [&mut fg, &mut bg] {
            a.select_control(Control::Slope);
            a.update(Action::Increase);
            a.update(Action::Increase);
        }
        assert_eq!(
            bg.control_value(Control::Slope),
            "9.0°",
            "controls show the edit at once"
        );
        let started = Instant::now();
        while bg.solving() {
            assert!(started.elapsed() < Duration::from_secs(30), "no result");
            std::thread::sleep(Duration::from_millis(2));
            bg.receive_results();
        }
        assert_eq!(bg.study, fg.study);
    }

    #[test]
    fn quitting_with_unsaved_edits_asks_once() {
        let mut a = app();
        a.update(Action::Quit);
        assert!(a.quit, "nothing to lose: quits at once");
        let mut a = app();
        a.select_control(Control::Slope);
        a.update(Action::Increase);
        a.update(Action::Quit);
        assert!(!a.quit && a.message.as_deref().is_some_and(|m| m.contains("unsaved")));
        a.update(Action::Quit);
        assert!(a.quit);
        let mut a = app();
        a.select_control(Control::Slope);
        a.update(Action::Increase);
        a.update(Action::ForceQuit);
        assert!(a.quit, "Ctrl-C quits at once");
    }

    #[test]
    fn cursor_stays_in_the_cycle() {
        let mut app = app();
        app.focus = Focus::Plot;
        app.update(Action::Decrease);
        assert_eq!(app.cursor, 0);
        for _ in 0..10 {
            app.update(Action::IncreaseMore);
        }
        assert_eq!(app.cursor, 69);
    }
}
