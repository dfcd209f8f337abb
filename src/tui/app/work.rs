//! The interface's effects and slow work, as data: what `update` asks the
//! runtime to do ([`Effect`]: work, a file to write, the end), the work
//! itself (a study, a scenario to open, a trade-off sweep), and what comes
//! back ([`Finished`]), tagged with the knee and the request it answers.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::scenario::{Builtin, Scenario, ScenarioError};
use crate::study::StudyResult;
use crate::sweep::SweepError;
use crate::tradeoff::{TradeOffPoint, trade_off_unless};

use super::changes::FileKind;

/// Which knee a piece of work is for: the one explored and edited, or the
/// one it is compared with (read-only).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Knee {
    Edited,
    Compared,
}

impl Knee {
    pub fn index(self) -> usize {
        match self {
            Knee::Edited => 0,
            Knee::Compared => 1,
        }
    }
}

/// What `update` asks the runtime to do; the runtime's one executor does it
/// and hands what comes of it back to the model ([`Finished`]).
#[derive(Debug, Clone)]
pub enum Effect {
    /// Work that takes time, off the input thread.
    Run(Job),
    /// Write a file under this name, in the folder files are written in
    /// (the model asks only when it would hold something new, under a name
    /// no file has).
    Write(FileKind, String),
    /// End the interface.
    Quit,
}

/// A scenario the picker offers: a built-in one, or a file named on the
/// command line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Choice {
    Builtin(&'static Builtin),
    File(PathBuf),
    /// A knee of a cohort (`--knees`): its file, with its label and what
    /// the picker says of it.
    Knee {
        path: PathBuf,
        label: String,
        summary: String,
    },
}

impl Choice {
    /// How the picker names it.
    pub fn name(&self) -> String {
        match self {
            Choice::Builtin(b) => b.name.to_string(),
            Choice::File(path) => path.display().to_string(),
            Choice::Knee { label, .. } => label.clone(),
        }
    }

    /// What it is, in a line.
    pub fn summary(&self) -> &str {
        match self {
            Choice::Builtin(b) => b.summary,
            Choice::File(_) => "a scenario file named on the command line",
            Choice::Knee { summary, .. } => summary,
        }
    }

    /// The `source` of the scenario it reads, to tell which choice a
    /// scenario came from.
    pub fn source(&self) -> String {
        match self {
            Choice::Builtin(b) => b.source(),
            Choice::File(path) | Choice::Knee { path, .. } => path.display().to_string(),
        }
    }

    /// Reads it: the scenario and the folder its relative paths resolve in
    /// (none for a built-in one).
    pub fn load(&self) -> Result<(Scenario, Option<PathBuf>), ScenarioError> {
        match self {
            Choice::Builtin(b) => Ok((Scenario::from_builtin(b), None)),
            Choice::File(path) | Choice::Knee { path, .. } => {
                let scenario = Scenario::load(path)?;
                let dir = path.parent().map(PathBuf::from).unwrap_or_default();
                Ok((scenario, Some(dir)))
            }
        }
    }
}

/// Work the interface asks for.
#[derive(Debug, Clone)]
pub enum Job {
    /// The whole study of an edited scenario.
    Solve {
        knee: Knee,
        generation: u64,
        scenario: Box<Scenario>,
    },
    /// A scenario to read and study, for a knee.
    Open {
        knee: Knee,
        generation: u64,
        choice: Choice,
    },
    /// The compensation trade-off of one compensated condition.
    TradeOff {
        knee: Knee,
        generation: u64,
        scenario: Box<Scenario>,
        condition: usize,
    },
}

/// A scenario read and studied.
#[derive(Debug, Clone)]
pub struct Opened {
    pub scenario: Scenario,
    pub dir: Option<PathBuf>,
    pub study: StudyResult,
}

/// How a file the model asked for went.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Written {
    To(PathBuf),
    Failed(String),
    /// Headless use (`kneesim render`) writes no file.
    NotHere,
}

/// Work done.
#[derive(Debug, Clone)]
pub enum Finished {
    Solved {
        knee: Knee,
        generation: u64,
        study: StudyResult,
        time: Duration,
    },
    Opened {
        knee: Knee,
        generation: u64,
        name: String,
        /// Why it did not open: the scenario's own error, shared (a
        /// result is cloned with the message that carries it).
        result: Result<Box<Opened>, Arc<ScenarioError>>,
        time: Duration,
    },
    TradeOff {
        knee: Knee,
        generation: u64,
        condition: usize,
        result: Result<Vec<TradeOffPoint>, SweepError>,
        time: Duration,
    },
    Wrote {
        kind: FileKind,
        result: Written,
    },
}

/// Where the trade-off view stands.
#[derive(Debug, Clone, PartialEq)]
pub enum TradeOffState {
    Idle,
    Computing {
        condition: usize,
    },
    Ready {
        condition: usize,
        points: Vec<TradeOffPoint>,
        time: Duration,
    },
    Failed(String),
}

/// The kinds of work that supersede one another: the newest of a slot is
/// the only one worth doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// A knee's study (a solve or an open: both replace what it shows).
    Study(Knee),
    TradeOff(Knee),
}

impl Slot {
    /// The four slots, for a table indexed by [`Slot::index`].
    pub const COUNT: usize = 4;

    pub fn index(self) -> usize {
        match self {
            Slot::Study(k) => k.index(),
            Slot::TradeOff(k) => 2 + k.index(),
        }
    }
}

impl Job {
    /// The slot it competes in.
    pub fn slot(&self) -> Slot {
        match self {
            Job::Solve { knee, .. } | Job::Open { knee, .. } => Slot::Study(*knee),
            Job::TradeOff { knee, .. } => Slot::TradeOff(*knee),
        }
    }

    /// Whether it is a study (a solve or an open), not a sweep.
    pub fn is_study(&self) -> bool {
        matches!(self.slot(), Slot::Study(_))
    }

    /// The request it answers.
    pub fn generation(&self) -> u64 {
        match self {
            Job::Solve { generation, .. }
            | Job::Open { generation, .. }
            | Job::TradeOff { generation, .. } => *generation,
        }
    }

    /// Does the work.
    pub fn run(self) -> Finished {
        self.run_unless(&|| false)
            .expect("work that is never stale is always done")
    }

    /// Does the work, given up (`None`) where `stale` says a newer request
    /// has made it worthless before it is done (a trade-off's sweep asks
    /// before each fraction's study).
    pub fn run_unless(self, stale: &(dyn Fn() -> bool + Sync)) -> Option<Finished> {
        let started = Instant::now();
        match self {
            Job::Solve {
                knee,
                generation,
                scenario,
            } => Some(Finished::Solved {
                knee,
                generation,
                study: scenario.run_study(),
                time: started.elapsed(),
            }),
            Job::Open {
                knee,
                generation,
                choice,
            } => Some(Finished::Opened {
                knee,
                generation,
                name: choice.name(),
                result: choice
                    .load()
                    .map(|(scenario, dir)| {
                        let study = scenario.run_study();
                        Box::new(Opened {
                            scenario,
                            dir,
                            study,
                        })
                    })
                    .map_err(Arc::new),
                time: started.elapsed(),
            }),
            Job::TradeOff {
                knee,
                generation,
                scenario,
                condition,
            } => {
                let result = match trade_off_unless(&scenario, condition, stale) {
                    Ok(None) => return None,
                    Ok(Some(points)) => Ok(points),
                    Err(e) => Err(e),
                };
                Some(Finished::TradeOff {
                    knee,
                    generation,
                    condition,
                    result,
                    time: started.elapsed(),
                })
            }
        }
    }
}
