//! Solving off the input thread: edits are sent to a worker, which solves only
//! the newest it has; results of older edits are dropped.

use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread;
use std::time::{Duration, Instant};

use crate::scenario::Scenario;
use crate::study::StudyResult;

/// A finished solve: which edit it answers, the results, and how long it took.
pub struct Solved {
    pub generation: u64,
    pub study: StudyResult,
    pub time: Duration,
}

/// The worker thread and its two channels.
pub struct Worker {
    jobs: Sender<(u64, Scenario)>,
    results: Receiver<Solved>,
    latest: u64,
}

impl Worker {
    pub fn start() -> Self {
        let (jobs, job_rx) = channel::<(u64, Scenario)>();
        let (result_tx, results) = channel();
        thread::spawn(move || {
            while let Ok(mut job) = job_rx.recv() {
                // Skip to the newest edit waiting.
                while let Ok(newer) = job_rx.try_recv() {
                    job = newer;
                }
                let (generation, scenario) = job;
                let started = Instant::now();
                let study = scenario.run_study();
                let solved = Solved {
                    generation,
                    time: started.elapsed(),
                    study,
                };
                if result_tx.send(solved).is_err() {
                    return;
                }
            }
        });
        Self {
            jobs,
            results,
            latest: 0,
        }
    }

    /// Asks for a solve of `scenario`; earlier requests still running are
    /// superseded.
    pub fn submit(&mut self, scenario: Scenario) {
        self.latest += 1;
        // A worker that has died leaves the old results on screen; the
        // interface says it is still solving.
        let _ = self.jobs.send((self.latest, scenario));
    }

    /// The newest edit's results if they have arrived; older ones are dropped.
    pub fn poll(&mut self) -> Option<Solved> {
        let mut newest = None;
        while let Ok(solved) = self.results.try_recv() {
            if solved.generation == self.latest {
                newest = Some(solved);
            }
        }
        newest
    }

    /// Whether an edit is still being solved.
    pub fn busy(&self, shown: u64) -> bool {
        shown != self.latest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_newest_result_is_kept() {
        let mut worker = Worker::start();
        let scenario = Scenario::embedded();
        for _ in 0..3 {
            worker.submit(scenario.clone());
        }
        let started = Instant::now();
        let solved = loop {
            if let Some(s) = worker.poll() {
                break s;
            }
            assert!(started.elapsed() < Duration::from_secs(30), "no result");
            thread::sleep(Duration::from_millis(5));
        };
        assert_eq!(solved.generation, 3);
        assert_eq!(solved.study.conditions.len(), scenario.conditions.len());
        assert!(!worker.busy(3));
    }
}
