//! The interface's one event loop: keys from the terminal and finished work
//! from the worker threads arrive as events on one channel (bottom's
//! pattern), so input never waits for a solve.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::thread::JoinHandle;
use std::time::Duration;

use ratatui::crossterm::event::{self, KeyEvent, KeyEventKind};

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
}

/// Reads the terminal on its own thread until stopped.
pub struct Input {
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Input {
    pub fn start(events: Sender<Event>) -> Self {
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        let thread = std::thread::spawn(move || {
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
        Self {
            stop,
            thread: Some(thread),
        }
    }
}

impl Drop for Input {
    /// Stops reading before the terminal is handed back.
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}
