//! The interface's one event loop: keys from the terminal, finished work
//! from the worker threads and the signals that end the interface arrive as
//! events on one channel (bottom's pattern), so input never waits for a
//! solve, and a signal wakes a loop waiting for a key.

use std::io;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread::JoinHandle;
use std::time::Duration;

use ratatui::crossterm::event::{self, KeyEvent, KeyEventKind};
use signal_hook::consts::signal::{SIGHUP, SIGINT, SIGTERM};
use signal_hook::iterator::{Handle, Signals};

use super::app::Finished;

/// Something the interface must react to.
#[derive(Debug)]
pub enum Event {
    Key(KeyEvent),
    /// The terminal changed size: draw again.
    Resize,
    /// Work finished off the input thread.
    Finished(Box<Finished>),
    /// The terminal could not be read.
    Failed(String),
    /// A signal asks the interface to end (its number).
    Signal(i32),
}

/// The signals that end the interface: the terminal hung up (a closed
/// connection), an interrupt and a request to terminate, from outside (in raw
/// mode Ctrl-C is a key).
pub const ENDING_SIGNALS: [i32; 3] = [SIGHUP, SIGINT, SIGTERM];

/// A signal's name, as `kill -l` spells it with `SIG` first.
pub fn signal_name(signal: i32) -> String {
    match signal {
        SIGHUP => "SIGHUP".into(),
        SIGINT => "SIGINT".into(),
        SIGTERM => "SIGTERM".into(),
        n => format!("signal {n}"),
    }
}

/// Turns the ending signals into events, on its own thread, until dropped:
/// while it lives they no longer end the process at once.
pub struct Interrupts {
    handle: Handle,
    thread: Option<JoinHandle<()>>,
}

impl Interrupts {
    pub fn start(events: Sender<Event>) -> io::Result<Self> {
        let mut signals = Signals::new(ENDING_SIGNALS)?;
        let handle = signals.handle();
        let thread = std::thread::spawn(move || {
            for signal in signals.forever() {
                if events.send(Event::Signal(signal)).is_err() {
                    return;
                }
            }
        });
        Ok(Self {
            handle,
            thread: Some(thread),
        })
    }
}

impl Drop for Interrupts {
    fn drop(&mut self) {
        self.handle.close();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// Reads the terminal on its own thread until stopped.
pub struct Input {
    stop: Arc<AtomicBool>,
    /// Closed when the thread ends.
    ended: Receiver<()>,
}

impl Input {
    pub fn start(events: Sender<Event>) -> Self {
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        let (ending, ended) = channel::<()>();
        std::thread::spawn(move || {
            let _ending = ending;
            while !flag.load(Ordering::Relaxed) {
                let event = match event::poll(Duration::from_millis(50)) {
                    Ok(false) => continue,
                    Ok(true) => match event::read() {
                        Ok(event::Event::Key(key)) if key.kind == KeyEventKind::Press => {
                            Event::Key(key)
                        }
                        Ok(event::Event::Resize(..)) => Event::Resize,
                        Ok(_) => continue,
                        Err(e) => Event::Failed(e.to_string()),
                    },
                    Err(e) => Event::Failed(e.to_string()),
                };
                let failed = matches!(event, Event::Failed(_));
                if events.send(event).is_err() || failed {
                    return;
                }
            }
        });
        Self { stop, ended }
    }
}

impl Drop for Input {
    /// Stops reading before the terminal is handed back. A terminal that hung
    /// up can hold the reader inside crossterm for good (it reads the dead
    /// terminal again and again): after a moment it is left behind, to end
    /// with the process, so that the interface can still exit.
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        let _ = self.ended.recv_timeout(Duration::from_millis(500));
    }
}
