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
    /// The open trade-off's points (`e` while it shows).
    TradeOff,
    /// The plot on screen as a figure, SVG and PNG (`w`).
    Figure,
}

impl FileKind {
    pub fn what(self) -> &'static str {
        match self {
            FileKind::Results => "results",
            FileKind::Scenario => "scenario",
            FileKind::TradeOff => "trade-off",
            FileKind::Figure => "figure",
        }
    }

    /// The stem and extension of the name it is written under by default.
    pub fn default_name(self) -> (&'static str, &'static str) {
        match self {
            FileKind::Results => ("kneesim-results", "csv"),
            FileKind::Scenario => ("kneesim-edited", "toml"),
            FileKind::TradeOff => ("kneesim-tradeoff", "csv"),
            FileKind::Figure => ("kneesim-figure", "svg"),
        }
    }
}

/// The edited knee's edits: what can be undone and redone, and the values
/// as last saved (as loaded, before a save) and of the last save and the
/// last export, with their files.
#[derive(Debug, Clone)]
pub(super) struct Edits {
    pub history: History,
    pub saved: Values,
    pub saved_file: Option<(Values, std::path::PathBuf)>,
    pub exported: Option<(Values, std::path::PathBuf)>,
}

impl Edits {
    /// None yet, on a document as loaded.
    pub fn new(doc: &ScenarioDocument) -> Self {
        Self {
            history: History::default(),
            saved: Values { doc: doc.clone() },
            saved_file: None,
            exported: None,
        }
    }
}
