//! The values the edits change and the changes made, as data: what
//! `history` undoes and redoes, and which file a key asks to write.

use crate::scenario::ScenarioDocument;

/// Every value the controls edit: the file's numbers and the conditions'
/// knees (where a ligament is cut in every condition), all in the document.
#[derive(Debug, Clone)]
pub(super) struct Values {
    pub doc: ScenarioDocument,
}

/// One change of the values, and how to say it either way.
#[derive(Debug, Clone)]
pub(super) struct Change {
    pub before: Values,
    pub after: Values,
    /// What changed, from before to after (`comp100 window end 60 → 61 %`),
    /// and back (`comp100 window end 61 → 60 %`).
    pub forward: String,
    pub backward: String,
}

/// The changes that can be undone, newest last, and those undone that can
/// be redone.
#[derive(Debug, Clone, Default)]
pub(super) struct History {
    pub undo: Vec<Change>,
    pub redo: Vec<Change>,
}

/// Which file a key asks to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// Every condition's per-sample results (`e`).
    Results,
    /// The edited scenario (`s`).
    Scenario,
}

impl FileKind {
    pub(super) fn what(self) -> &'static str {
        match self {
            FileKind::Results => "results",
            FileKind::Scenario => "scenario",
        }
    }
}
