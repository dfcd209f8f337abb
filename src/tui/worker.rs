//! Doing the interface's slow work off the input thread: one thread for
//! studies (solves and scenarios to open) and one for trade-off sweeps, each
//! doing only the newest request waiting for each knee, and sending what it
//! finishes into the interface's event loop. Work a newer request of its
//! slot has made stale is dropped before it starts, and a sweep under way
//! stops at its next fraction.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread;

use super::app::{Finished, Job, Slot};
use super::event::Event;

/// The newest request handed over for each slot.
type Newest = Arc<[AtomicU64; Slot::COUNT]>;

/// The two work threads' inboxes.
pub struct Worker {
    solves: Sender<Job>,
    sweeps: Sender<Job>,
    newest: Newest,
}

impl Worker {
    /// Starts the threads; finished work arrives on `events`.
    pub fn start(events: Sender<Event>) -> Self {
        let newest: Newest = Arc::new(std::array::from_fn(|_| AtomicU64::new(0)));
        Self {
            solves: spawn(events.clone(), newest.clone()),
            sweeps: spawn(events, newest.clone()),
            newest,
        }
    }

    /// Hands a job to its thread; any older one of its slot is stale from
    /// now on.
    pub fn submit(&self, job: Job) {
        self.newest[job.slot().index()].fetch_max(job.generation(), Ordering::SeqCst);
        let inbox = if job.is_study() {
            &self.solves
        } else {
            &self.sweeps
        };
        // A thread that has stopped (the interface is closing) drops the job.
        let _ = inbox.send(job);
    }
}

fn spawn(events: Sender<Event>, newest: Newest) -> Sender<Job> {
    let (tx, rx) = channel::<Job>();
    thread::spawn(move || work(&rx, &events, &newest));
    tx
}

/// Takes jobs until the interface goes; of several waiting for one slot (a
/// knee's study, a knee's trade-off), only the newest is done (the others'
/// results would be dropped anyway), and every slot's newest is done; one
/// made stale while it runs stops where it can and sends nothing.
fn work(jobs: &Receiver<Job>, events: &Sender<Event>, newest: &Newest) {
    let mut pending: Vec<Job> = Vec::new();
    loop {
        if pending.is_empty() {
            match jobs.recv() {
                Ok(job) => pending.push(job),
                Err(_) => return,
            }
        }
        while let Ok(newer) = jobs.try_recv() {
            pending.retain(|j| j.slot() != newer.slot());
            pending.push(newer);
        }
        let job = pending.remove(0);
        let (slot, generation) = (job.slot().index(), job.generation());
        let stale = || newest[slot].load(Ordering::SeqCst) != generation;
        let Some(finished): Option<Finished> = job.run_unless(&stale) else {
            continue;
        };
        if events.send(Event::Finished(Box::new(finished))).is_err() {
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{BUILTINS, Scenario};
    use crate::tui::app::{Choice, Knee};
    use std::time::Duration;

    #[test]
    fn only_the_newest_result_matters() {
        let (tx, rx) = channel();
        let worker = Worker::start(tx);
        let scenario = Scenario::embedded();
        for generation in 1..=3 {
            worker.submit(Job::Solve {
                knee: Knee::Edited,
                generation,
                scenario: Box::new(scenario.clone()),
            });
        }
        // The last request is always answered; earlier ones may be skipped.
        let mut last = 0;
        while last != 3 {
            match rx.recv_timeout(Duration::from_secs(30)).expect("a result") {
                Event::Finished(f) => match *f {
                    Finished::Solved { generation, .. } => last = generation,
                    other => panic!("{other:?}"),
                },
                other => panic!("{other:?}"),
            }
        }
    }

    /// A newer study of one knee does not drop the other knee's: each
    /// knee's newest request is answered.
    #[test]
    fn each_knees_newest_is_done() {
        let (tx, rx) = channel();
        let worker = Worker::start(tx);
        worker.submit(Job::Open {
            knee: Knee::Compared,
            generation: 1,
            choice: Choice::Builtin(&BUILTINS[0]),
        });
        for generation in 1..=2 {
            worker.submit(Job::Solve {
                knee: Knee::Edited,
                generation,
                scenario: Box::new(Scenario::embedded()),
            });
        }
        let (mut compared, mut edited) = (false, 0);
        while !(compared && edited == 2) {
            match rx.recv_timeout(Duration::from_secs(30)).expect("a result") {
                Event::Finished(f) => match *f {
                    Finished::Opened {
                        knee: Knee::Compared,
                        generation: 1,
                        ..
                    } => compared = true,
                    Finished::Solved {
                        knee: Knee::Edited,
                        generation,
                        ..
                    } => edited = generation,
                    other => panic!("{other:?}"),
                },
                other => panic!("{other:?}"),
            }
        }
    }
}
