//! The interface's slow work, as data: what is asked for (a study, a
//! trade-off sweep) and what comes back, tagged with the request it answers.

use std::time::{Duration, Instant};

use crate::scenario::Scenario;
use crate::study::StudyResult;
use crate::tradeoff::{TradeOffPoint, trade_off};

/// Work the interface asks for.
#[derive(Debug, Clone)]
pub enum Job {
    /// The whole study of an edited scenario.
    Solve {
        generation: u64,
        scenario: Box<Scenario>,
    },
    /// The compensation trade-off of one compensated condition.
    TradeOff {
        generation: u64,
        scenario: Box<Scenario>,
        condition: usize,
    },
}

/// Work done.
#[derive(Debug, Clone)]
pub enum Finished {
    Solved {
        generation: u64,
        study: StudyResult,
        time: Duration,
    },
    TradeOff {
        generation: u64,
        condition: usize,
        result: Result<Vec<TradeOffPoint>, String>,
        time: Duration,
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

impl Job {
    /// Whether it is a study (the newest of which supersedes the others).
    pub fn is_solve(&self) -> bool {
        matches!(self, Job::Solve { .. })
    }

    /// Does the work.
    pub fn run(self) -> Finished {
        let started = Instant::now();
        match self {
            Job::Solve {
                generation,
                scenario,
            } => Finished::Solved {
                generation,
                study: scenario.run_study(),
                time: started.elapsed(),
            },
            Job::TradeOff {
                generation,
                scenario,
                condition,
            } => Finished::TradeOff {
                generation,
                condition,
                result: trade_off(&scenario, condition).map_err(|e| e.to_string()),
                time: started.elapsed(),
            },
        }
    }
}
