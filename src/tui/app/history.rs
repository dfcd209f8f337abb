//! What the edits did, so they can be taken back: every change of a value
//! (a number's step, a ligament cut, a reset) as the values before and after
//! it, undone with `u` and redone with `Ctrl-R`; whether anything differs
//! from the scenario as loaded or as last written, by comparing values (a
//! number moved up and back down is unchanged); and the reset that asks
//! first when there are edits to lose.

use std::path::PathBuf;

use super::changes::{Change, FileKind, Values};
use super::controls::Control;
use super::{App, Layer, Leaving};

impl App {
    /// The dotted paths of every number the controls can edit.
    pub fn editable_paths(&self) -> Vec<String> {
        let mut paths: Vec<String> = Control::all()
            .into_iter()
            .filter_map(Control::scenario_path)
            .map(str::to_string)
            .collect();
        for i in 0..self.edited.scenario.conditions.len() {
            for key in ["fraction", "window-pct[0]", "window-pct[1]"] {
                paths.push(format!("conditions[{i}].activation.compensate.{key}"));
            }
        }
        paths
    }

    pub(super) fn values(&self) -> Values {
        Values {
            doc: self.edited.doc.clone(),
        }
    }

    /// Whether two sets of values hold the same numbers and each condition
    /// the same knee (the same cuts).
    pub(super) fn same(&self, a: &Values, b: &Values) -> bool {
        let (mut a_doc, mut b_doc) = (a.doc.clone(), b.doc.clone());
        self.editable_paths()
            .iter()
            .all(|p| a_doc.number(p).ok() == b_doc.number(p).ok())
            && (0..self.edited.original.conditions.len()).all(|i| {
                let knee = format!("conditions[{i}].knee");
                a_doc.value_text(&knee).ok() == b_doc.value_text(&knee).ok()
            })
    }

    /// Whether any value differs from the scenario as loaded.
    pub fn edited(&self) -> bool {
        !self.same(&self.values(), &self.original_values())
    }

    /// Whether any value differs from the scenario as last saved (as
    /// loaded, before a save).
    pub fn unsaved(&self) -> bool {
        !self.same(&self.values(), &self.edits.saved)
    }

    pub(super) fn original_values(&self) -> Values {
        Values {
            doc: self.edited.original.document(),
        }
    }

    /// Records a change just made (from `before` to the values now).
    pub(super) fn record(&mut self, before: Values, forward: String, backward: String) {
        self.edits.history.undo.push(Change {
            before,
            after: self.values(),
            forward,
            backward,
        });
        self.edits.history.redo.clear();
    }

    /// Puts back values recorded before or after a change; `false` where
    /// they no longer load (said).
    fn restore(&mut self, values: Values) -> bool {
        let now = std::mem::replace(&mut self.edited.doc, values.doc);
        let loaded = self.reload();
        if !loaded {
            self.edited.doc = now;
        }
        loaded
    }

    pub(super) fn undo(&mut self) {
        if self.edits_wait() {
            return;
        }
        let Some(change) = self.edits.history.undo.pop() else {
            self.message = Some("nothing to undo".into());
            return;
        };
        if !self.restore(change.before.clone()) {
            self.edits.history.undo.push(change);
            return;
        }
        self.message = Some(format!("undid: {}", change.backward));
        self.edits.history.redo.push(change);
    }

    pub(super) fn redo(&mut self) {
        if self.edits_wait() {
            return;
        }
        let Some(change) = self.edits.history.redo.pop() else {
            self.message = Some("nothing to redo".into());
            return;
        };
        if !self.restore(change.after.clone()) {
            self.edits.history.redo.push(change);
            return;
        }
        self.message = Some(format!("redid: {}", change.forward));
        self.edits.history.undo.push(change);
    }

    /// `r`: with edits, asks first; a second `r` (or `y`) resets.
    pub(super) fn ask_reset(&mut self) {
        if self.edits_wait() {
            return;
        }
        if !self.edited() {
            self.message = Some("nothing to reset: every value is the scenario's".into());
        } else {
            self.layers.open(Layer::ResetQuestion);
            self.message = Some(
                "reset every edit? r or y resets (u undoes it); any other key keeps them".into(),
            );
        }
    }

    /// A key bound to nothing: it answers a reset's question with no.
    pub fn unbound_key(&mut self) {
        if self.layers.top() == Some(&Layer::ResetQuestion) {
            self.layers.pop();
            self.message = Some("reset cancelled: the edits are kept".into());
        } else if self.leaving != Leaving::No {
            // "Esc again quits" or "q again quits" is answered no.
            self.leaving = Leaving::No;
            self.message = None;
        }
    }

    pub(super) fn reset(&mut self) {
        let before = self.values();
        let count = self
            .editable_paths()
            .iter()
            .filter(|p| {
                let (mut a, mut b) = (self.edited.doc.clone(), self.edited.original.document());
                a.number(p).ok() != b.number(p).ok()
            })
            .count()
            + self.extra_cuts().iter().count()
            + self.lifted_cuts().iter().count();
        if !self.restore(self.original_values()) {
            return;
        }
        self.record(
            before,
            format!("reset of {count} edited value(s)"),
            format!("reset of {count} edited value(s)"),
        );
        self.message = Some(format!(
            "reset {count} edited value(s) to the scenario's (u undoes it)"
        ));
    }

    /// `e`, `s`: asks for the name to write the file under, unless the
    /// values are those it last wrote, which it says instead. `e` while the
    /// trade-off shows writes the trade-off, once it is computed.
    pub(super) fn ask_write(&mut self, kind: FileKind) {
        // The results and the plot on screen are of the last study: while
        // an edit's study is on its way they are not yet the edit's, and a
        // file of them would record the edit beside the results before it.
        if self.solving() && matches!(kind, FileKind::Results | FileKind::Figure) {
            let key = if kind == FileKind::Results { 'e' } else { 'w' };
            self.message = Some(format!(
                "the edit is still solving: {key} writes its {} once it is solved (press {key} again)",
                kind.what()
            ));
            return;
        }
        let last = match kind {
            FileKind::Results => &self.edits.exported,
            FileKind::Scenario => &self.edits.saved_file,
            FileKind::TradeOff => {
                if matches!(self.edited.tradeoff, super::TradeOffState::Ready { .. }) {
                    self.ask_file_name(kind);
                } else {
                    self.message = Some("the trade-off is not computed yet: e waits for it".into());
                }
                return;
            }
            // A figure is of the plot as it is now (what shows, not only the
            // values): asked each time.
            FileKind::Figure => {
                if self.tradeoff_open()
                    && !matches!(self.edited.tradeoff, super::TradeOffState::Ready { .. })
                {
                    self.message = Some("the trade-off is not computed yet: w waits for it".into());
                } else {
                    self.ask_file_name(kind);
                }
                return;
            }
        };
        if let Some((values, path)) = last
            && self.same(values, &self.values())
        {
            self.message = Some(format!(
                "{} already written to {} (nothing changed since)",
                kind.what(),
                path.display()
            ));
            return;
        }
        self.ask_file_name(kind);
    }

    /// Notes a file written with the values now.
    pub(super) fn written(&mut self, kind: FileKind, path: PathBuf) {
        let values = self.values();
        match kind {
            FileKind::Results => self.edits.exported = Some((values, path)),
            FileKind::TradeOff | FileKind::Figure => {}
            FileKind::Scenario => {
                self.edits.saved = values.clone();
                self.edits.saved_file = Some((values, path));
            }
        }
    }
}
