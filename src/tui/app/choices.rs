//! What the interface can show: the plots, how conditions share a plot, the
//! panels, which pane has the keys, the play speeds, and where the scenario
//! picker stands.

use crate::outputs::{self, Output};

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
    /// force of the selected condition).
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

/// How the shown conditions share the plot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotMode {
    /// Every condition a line on one plot.
    Overlay,
    /// One strip per condition, on shared axes.
    Strips,
    /// Each condition minus the healthy knee.
    Difference,
}

/// The lower panel, where there is room for one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// The shown conditions side by side at the cursor.
    Compare,
    /// Every output of the selected condition at the cursor.
    Detail,
    /// The knee drawn at the cursor.
    Knee,
    /// Every condition's peaks.
    Peaks,
}

impl Panel {
    pub const ALL: [Panel; 4] = [Panel::Compare, Panel::Detail, Panel::Knee, Panel::Peaks];
}

/// The pane that has the keyboard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    Plot,
    Controls,
    Peaks,
}

/// Play speeds: the time between samples.
pub const PLAY_SPEEDS_MS: [u64; 5] = [320, 160, 80, 40, 20];

/// Where the open scenario picker stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Picker {
    /// An index into the choices.
    pub selected: usize,
    /// Enter was told of unsaved edits; a second Enter opens anyway.
    pub asked: bool,
}

/// What is selected and shown: the parts of the interface's state that a
/// key moves and that outlive the scenario shown (but for the condition,
/// the shown conditions and the cursor, set again when a scenario opens).
#[derive(Debug, Clone)]
pub(super) struct Selection {
    /// The selected condition (the readout's detail, the ligament plot, the
    /// conditions the compensation controls edit).
    pub condition: usize,
    /// Which conditions the plot shows.
    pub shown: Vec<bool>,
    pub plot: PlotKind,
    pub mode: PlotMode,
    pub panel: Panel,
    /// The cursor's sample.
    pub cursor: usize,
    pub focus: Focus,
    /// The selected control, an index into `Control::all`.
    pub control: usize,
    pub playing: bool,
    /// An index into [`PLAY_SPEEDS_MS`].
    pub speed: usize,
    pub peaks_scroll: usize,
    /// Whether the plot shows the compared knee's curves for every shown
    /// condition (else for the selected one only).
    pub compare_all: bool,
}

impl Selection {
    /// The selection a scenario of `conditions` conditions opens with, the
    /// cursor at `cursor`.
    pub fn new(conditions: usize, cursor: usize) -> Self {
        Self {
            condition: 0,
            shown: vec![true; conditions],
            plot: PlotKind::Att,
            mode: PlotMode::Overlay,
            panel: Panel::Compare,
            cursor,
            focus: Focus::Plot,
            control: 0,
            playing: false,
            speed: 2,
            peaks_scroll: 0,
            compare_all: false,
        }
    }

    /// The same views on another scenario: what was selected in the one
    /// that went goes with it.
    pub fn on_another(&self, conditions: usize, cursor: usize) -> Self {
        Self {
            condition: 0,
            shown: vec![true; conditions],
            cursor,
            peaks_scroll: 0,
            ..self.clone()
        }
    }
}

/// What the terminal's size allows, as the view says before each frame.
#[derive(Debug, Clone, Copy)]
pub(super) struct Limits {
    /// How far the help and the peaks can scroll.
    pub help: u16,
    pub peaks: usize,
    /// Whether the frame is large enough to show every panel at once.
    pub large: bool,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            help: u16::MAX,
            peaks: usize::MAX,
            large: false,
        }
    }
}
