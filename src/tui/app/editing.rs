//! Editing from the controls: a step of a number on its grid, or a ligament
//! cut for every condition, written into the scenario's document, from
//! which the scenario is read again; and the study (and trade-off) the edit
//! asks for. An edit the document refuses, or that does not load, is undone
//! and said.

use super::App;
use super::controls::{Control, NumberSpec};
use super::session::compensation;
use super::work::{Effect, Job, Knee};
use crate::ligament::LigamentSet;
use crate::scenario::{EditError, Scenario, ScenarioDocument};

/// What a number control edits.
#[derive(Debug, Clone)]
pub(super) struct NumberEdit {
    /// How the edit is named (`comp50 fraction`).
    pub subject: String,
    pub spec: NumberSpec,
    /// Its value's dotted path in the document.
    pub path: String,
    /// Bounds on top of the spec's.
    pub limits: (f64, f64),
}

impl App {
    pub(super) fn adjust(&mut self, control: Control, up: bool, big: bool) {
        if control != Control::Condition && self.edits_wait() {
            return;
        }
        if let Control::Condition = control {
            let n = self.edited.scenario.conditions.len();
            self.select_condition((self.view.condition + if up { 1 } else { n - 1 }) % n);
            return;
        }
        if let Some(edit) = self.number_edit(control) {
            let Ok(current) = self.edited.doc.number(&edit.path) else {
                return;
            };
            let next = edit
                .spec
                .step(current, up, big, edit.limits.0, edit.limits.1);
            if next == current {
                self.message = Some(format!(
                    "{} is at its {}, {}",
                    control.label(),
                    if up { "largest" } else { "smallest" },
                    edit.spec.show(current)
                ));
                return;
            }
            self.apply_number(&edit, current, next);
            return;
        }
        let Control::Ligament(l) = control else {
            return;
        };
        let before = self.values();
        let was = self.control_value(control);
        let (extra, lifted) = (self.extra_cuts(), self.lifted_cuts());
        let one = LigamentSet::EMPTY.with(l);
        let everywhere = self
            .edited
            .original
            .conditions
            .iter()
            .all(|c| c.cut.contains(l));
        // Cut where the file has it, or in every condition; a ligament
        // the file cuts in every condition is restored in every one.
        let (extra, lifted, said) = if extra.contains(l) {
            let said = format!("{} restored where its knee has it", l.label());
            (extra.difference(one), lifted, said)
        } else if lifted.contains(l) {
            let said = format!(
                "{} cut again in every condition, as the file has it",
                l.label()
            );
            (extra, lifted.difference(one), said)
        } else if everywhere {
            let said = format!(
                "{} restored in every condition (the file cuts it in each)",
                l.label()
            );
            (extra, lifted.with(l), said)
        } else {
            (
                extra.with(l),
                lifted,
                format!("{} cut in every condition", l.label()),
            )
        };
        match self.with_cuts(extra, lifted) {
            // Nothing would change: no step to undo, nothing to solve.
            Ok(doc) if doc.to_string() == before.doc.to_string() => {
                self.message = Some(format!("{} is as it was", l.label()));
                return;
            }
            Ok(doc) => self.edited.doc = doc,
            Err(e) => {
                self.message = Some(format!("not applied: {e}"));
                return;
            }
        }
        if !self.reload() {
            self.edited.doc = before.doc;
            return;
        }
        self.message = Some(said);
        let now = self.control_value(control);
        let subject = format!("{} (every condition)", l.label());
        self.record(
            before,
            format!("{subject} {was} → {now}"),
            format!("{subject} {now} → {was}"),
        );
    }

    /// What a number control edits now: the path of its value in the
    /// document, how the edit is named, its grid and bounds, and the limits
    /// on top of them (a window's ends do not cross). `None` for a control
    /// that is not a number, or a compensation control without a
    /// compensated condition (said).
    pub(super) fn number_edit(&mut self, control: Control) -> Option<NumberEdit> {
        let spec = control.number()?;
        if let Some(path) = control.scenario_path() {
            return Some(NumberEdit {
                subject: control.label(),
                spec,
                path: path.to_string(),
                limits: (f64::MIN, f64::MAX),
            });
        }
        // The compensation of the condition the compensation group names,
        // and no other.
        let Some((i, comp)) = self
            .compensated_condition()
            .and_then(|i| Some((i, compensation(&self.edited.scenario, i)?)))
        else {
            self.message = Some("the scenario has no compensated condition".into());
            return None;
        };
        let (start_pct, end_pct) = comp.window_pct;
        let key = match control {
            Control::Compensation => "fraction".to_string(),
            Control::WindowStart => "window-pct[0]".to_string(),
            _ => "window-pct[1]".to_string(),
        };
        let limits = match control {
            Control::WindowStart => (f64::MIN, end_pct),
            Control::WindowEnd => (start_pct, f64::MAX),
            _ => (f64::MIN, f64::MAX),
        };
        Some(NumberEdit {
            subject: format!(
                "{} {}",
                self.edited.scenario.conditions[i].name,
                control.label()
            ),
            spec,
            path: format!("conditions[{i}].activation.compensate.{key}"),
            limits,
        })
    }

    /// Writes `next` in place of `current` and asks for the study; where
    /// the document or the scenario refuses it, nothing changes and the
    /// reason is said. The edited document is read again in memory, with
    /// the gait cycle already read (no file is read per edit).
    pub(super) fn apply_number(&mut self, edit: &NumberEdit, current: f64, next: f64) {
        let before = self.values();
        if let Err(e) = self.edited.doc.set_number(&edit.path, next, None) {
            self.edited.doc = before.doc;
            self.message = Some(e.to_string());
            return;
        }
        if !self.reload() {
            self.edited.doc = before.doc;
            return;
        }
        let spec = edit.spec;
        self.record(
            before,
            format!("{} {}", edit.subject, spec.show_change(current, next)),
            format!("{} {}", edit.subject, spec.show_change(next, current)),
        );
    }

    /// The document with `extra` cut in every condition on top of each
    /// condition's own cuts and `lifted` restored in every one, and the
    /// numbers as edited: a condition whose cuts are its own keeps its knee
    /// as the file wrote it.
    fn with_cuts(
        &self,
        extra: LigamentSet,
        lifted: LigamentSet,
    ) -> Result<ScenarioDocument, EditError> {
        let mut doc = self.edited.original.document();
        let mut now = self.edited.doc.clone();
        for path in self.editable_paths() {
            if let (Ok(was), Ok(value)) = (doc.number(&path), now.number(&path))
                && was != value
            {
                doc.set_number(&path, value, None)?;
            }
        }
        for (i, c) in self.edited.original.conditions.iter().enumerate() {
            let cut = c.cut.union(extra).difference(lifted);
            if cut != c.cut {
                doc.set_knee_cut(i, cut)?;
            }
        }
        Ok(doc)
    }

    /// Re-reads the edited document and re-solves the whole study; where
    /// it does not load, says why and returns `false`. The document is read
    /// in memory: the controls never edit the gait file's name, so the gait
    /// cycle read when the scenario was loaded serves (no file is read).
    pub(super) fn reload(&mut self) -> bool {
        match self.edited.original.reparse_document(&mut self.edited.doc) {
            Ok(scenario) => {
                self.solve(scenario);
                true
            }
            Err(e) => {
                self.message = Some(format!("not applied: {}", e.message));
                false
            }
        }
    }

    /// Asks for the study of the scenario read from the edited document;
    /// the controls show the edit at once.
    fn solve(&mut self, scenario: Scenario) {
        self.edited.scenario = scenario;
        let id = self.next_request();
        self.edited.asked_study = id;
        self.effects.push(Effect::Run(Job::Solve {
            knee: Knee::Edited,
            generation: id,
            scenario: Box::new(self.edited.scenario.clone()),
        }));
        if self.tradeoff_open() {
            self.request_tradeoff();
        }
    }
}
