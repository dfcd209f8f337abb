//! Editing from the controls: a step of a number on its grid, written into
//! the scenario's document and loaded again; a ligament cut for every
//! condition; and the study (and trade-off) the edit asks for.

use super::controls::{Control, NumberSpec};
use super::work::Job;
use super::{App, compensation};
use crate::scenario::Scenario;

impl App {
    pub(super) fn adjust(&mut self, control: Control, up: bool, big: bool) {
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
                self.extra_cuts = if self.extra_cuts.contains(l) {
                    self.message = Some(format!("{} restored where its knee has it", l.label()));
                    self.extra_cuts.iter().filter(|x| *x != l).collect()
                } else {
                    self.message = Some(format!("{} cut in every condition", l.label()));
                    self.extra_cuts.with(l)
                };
                self.reload();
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

    /// Re-reads the edited document and re-solves the whole study.
    pub(super) fn reload(&mut self) {
        if let Ok(scenario) = Scenario::from_document(&self.doc, self.dir.as_deref()) {
            self.solve(scenario);
        }
    }

    /// Asks for the study of an edited scenario, with the ligaments cut here
    /// applied to every condition; the controls show the edit at once.
    fn solve(&mut self, mut scenario: Scenario) {
        for c in &mut scenario.conditions {
            c.cut = c.cut.union(self.extra_cuts);
        }
        self.scenario = scenario;
        self.latest_solve += 1;
        self.jobs.push(Job::Solve {
            generation: self.latest_solve,
            scenario: Box::new(self.scenario.clone()),
        });
        if self.tradeoff_open {
            self.request_tradeoff();
        }
    }
}
