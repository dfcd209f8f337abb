//! Editing from the controls: a step of a number on its grid, or a ligament
//! cut for every condition, written into the scenario's document, from
//! which the scenario is read again; and the study (and trade-off) the edit
//! asks for. An edit the document refuses, or that does not load, is undone
//! and said.

use super::controls::{Control, NumberSpec};
use super::work::{Effect, Job, Knee};
use super::{App, compensation};
use crate::ligament::LigamentSet;
use crate::scenario::{EditError, Scenario, ScenarioDocument};

impl App {
    pub(super) fn adjust(&mut self, control: Control, up: bool, big: bool) {
        if control != Control::Condition && self.edits_wait() {
            return;
        }
        if let (Some(path), Some(spec)) = (control.scenario_path(), control.number()) {
            self.edit_numbers(
                (control, control.label()),
                spec,
                &[path.to_string()],
                up,
                big,
                (f64::MIN, f64::MAX),
            );
            return;
        }
        match control {
            Control::Condition => {
                let n = self.scenario.conditions.len();
                self.select_condition((self.condition + if up { 1 } else { n - 1 }) % n);
            }
            Control::Compensation => {
                let Some(i) = self.compensated_condition() else {
                    self.message = Some("the scenario has no compensated condition".into());
                    return;
                };
                let path = format!("conditions[{i}].activation.compensate.fraction");
                let spec = control.number().expect("a number");
                let subject = format!("{} {}", self.scenario.conditions[i].name, control.label());
                self.edit_numbers(
                    (control, subject),
                    spec,
                    &[path],
                    up,
                    big,
                    (f64::MIN, f64::MAX),
                );
            }
            Control::WindowStart | Control::WindowEnd => {
                // The window of the condition the compensation group names,
                // and no other.
                let Some((i, comp)) = self
                    .compensated_condition()
                    .and_then(|i| Some((i, compensation(&self.scenario, i)?)))
                else {
                    self.message = Some("the scenario has no compensated condition".into());
                    return;
                };
                let end = usize::from(control == Control::WindowEnd);
                let (start_pct, end_pct) = comp.window_pct;
                // A window's ends do not cross.
                let limits = if end == 1 {
                    (start_pct, f64::MAX)
                } else {
                    (f64::MIN, end_pct)
                };
                let path = format!("conditions[{i}].activation.compensate.window-pct[{end}]");
                let spec = control.number().expect("a number");
                let subject = format!("{} {}", self.scenario.conditions[i].name, control.label());
                self.edit_numbers((control, subject), spec, &[path], up, big, limits);
            }
            Control::Ligament(l) => {
                let before = self.values();
                let was = self.control_value(control);
                let (extra, lifted) = (self.extra_cuts(), self.lifted_cuts());
                let one = LigamentSet::EMPTY.with(l);
                let everywhere = self.original.conditions.iter().all(|c| c.cut.contains(l));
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
                    Ok(doc) => self.doc = doc,
                    Err(e) => {
                        self.message = Some(format!("not applied: {e}"));
                        return;
                    }
                }
                if !self.reload() {
                    self.doc = before.doc;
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
            _ => {}
        }
    }

    /// Steps the numbers at `paths` (which hold one value) on the control's
    /// grid, within its bounds and `limits`.
    fn edit_numbers(
        &mut self,
        (control, subject): (Control, String),
        spec: NumberSpec,
        paths: &[String],
        up: bool,
        big: bool,
        limits: (f64, f64),
    ) {
        let Some(first) = paths.first() else {
            return;
        };
        let Ok(current) = self.doc.number(first) else {
            return;
        };
        let next = spec.step(current, up, big, limits.0, limits.1);
        if next == current {
            self.message = Some(format!(
                "{} is at its {}, {}",
                control.label(),
                if up { "largest" } else { "smallest" },
                spec.show(current)
            ));
            return;
        }
        let before = self.values();
        for path in paths {
            if let Err(e) = self.doc.set_number(path, next, None) {
                self.doc = before.doc;
                self.message = Some(e.to_string());
                return;
            }
        }
        match Scenario::from_document(&self.doc, self.dir.as_deref()) {
            Ok(scenario) => {
                self.solve(scenario);
                self.record(
                    before,
                    format!("{subject} {}", spec.show_change(current, next)),
                    format!("{subject} {}", spec.show_change(next, current)),
                );
            }
            Err(e) => {
                self.doc = before.doc;
                self.message = Some(format!("not applied: {}", e.message));
            }
        }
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
        let mut doc = self.original.document();
        let mut now = self.doc.clone();
        for path in self.editable_paths() {
            if let (Ok(was), Ok(value)) = (doc.number(&path), now.number(&path))
                && was != value
            {
                doc.set_number(&path, value, None)?;
            }
        }
        for (i, c) in self.original.conditions.iter().enumerate() {
            let cut = c.cut.union(extra).difference(lifted);
            if cut != c.cut {
                doc.set_knee_cut(i, cut)?;
            }
        }
        Ok(doc)
    }

    /// Re-reads the edited document and re-solves the whole study; where
    /// it does not load, says why and returns `false`.
    pub(super) fn reload(&mut self) -> bool {
        match Scenario::from_document(&self.doc, self.dir.as_deref()) {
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
        self.scenario = scenario;
        let k = Knee::Edited.index();
        self.latest_study[k] += 1;
        self.effects.push(Effect::Run(Job::Solve {
            knee: Knee::Edited,
            generation: self.latest_study[k],
            scenario: Box::new(self.scenario.clone()),
        }));
        if self.tradeoff_open {
            self.request_tradeoff();
        }
    }
}
