//! The terminal interface (Elm-style): a model of what is being explored
//! (`app`), the keys and the actions they ask for (`keymap`), a pure view that
//! draws the model (`view`, in the styles of `theme`), and a runtime whose one
//! event loop takes keys, finished work and the signals that end it (`event`,
//! `worker`), so that studies and sweeps run off the input thread. The same view draws into the
//! terminal and, for `kneesim render`, into a text buffer.

pub mod ansi;
pub mod app;
mod event;
mod figure;
mod files;
pub mod keymap;
pub mod theme;
pub mod view;
mod worker;

use std::collections::VecDeque;
use std::io;
use std::path::Path;
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel};
use std::time::{Duration, Instant};

use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{LeaveAlternateScreen, disable_raw_mode};
use ratatui::{DefaultTerminal, Terminal};

use app::{Action, App, Effect, FileKind, Finished, Written};
use event::{Event, Input, Interrupts};
use keymap::action_in;
use theme::Theme;
use worker::Worker;

/// Draws the interface into a `width × height` text buffer.
pub fn render_text(app: &App, width: u16, height: u16, theme: Theme) -> String {
    buffer_text(&render_buffer(app, width, height, theme))
}

/// Draws the interface into a buffer (its text and styles).
pub fn render_buffer(app: &App, width: u16, height: u16, theme: Theme) -> Buffer {
    let mut terminal =
        Terminal::new(TestBackend::new(width, height)).expect("a test backend always opens");
    terminal
        .draw(|frame| view::draw(frame, app, theme))
        .expect("drawing into a buffer cannot fail");
    terminal.backend().buffer().clone()
}

/// A buffer's text, one line per row, trailing spaces trimmed.
pub fn buffer_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let row: String = (area.left()..area.right())
            .map(|x| buffer[(x, y)].symbol())
            .collect();
        out.push_str(row.trim_end());
        out.push('\n');
    }
    out
}

/// How the interface was left.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Left {
    /// Edits were not saved (quit at once, with Ctrl-C, or a second `q`, or
    /// ended by a signal).
    pub unsaved: bool,
    /// The signal that ended the interface (its number), if one did.
    pub signal: Option<i32>,
}

pub use event::signal_name;

/// Runs the interface in the terminal until the user quits or a signal
/// (SIGHUP, SIGINT, SIGTERM) ends it; the terminal is restored on every exit,
/// signals and panics included (ratatui's hook).
pub fn run(mut app: App, theme: Theme, out_dir: &Path) -> io::Result<Left> {
    let (tx, events) = channel::<Event>();
    // Signals are caught before the terminal changes: none can leave it raw.
    let _interrupts = Interrupts::start(tx.clone())?;
    let mut terminal = match ratatui::try_init() {
        Ok(t) => t,
        Err(e) => {
            let _ = leave_modes();
            return Err(e);
        }
    };
    let ended = event_loop(&mut terminal, &mut app, theme, out_dir, tx, &events);
    let restored = leave_modes().and(terminal.show_cursor());
    if restored.is_err() {
        // The terminal is gone (hung up): dropping it would try the cursor
        // again and report the failure on a standard error as gone as it.
        std::mem::forget(terminal);
    }
    let left = |signal| Left {
        unsaved: app.unsaved(),
        signal,
    };
    match ended {
        Ok(Ended::Signal(n)) => Ok(left(Some(n))),
        // A terminal that hangs up fails to be read or drawn just before its
        // SIGHUP arrives: then the signal is what ended the interface.
        Err(e) => match signal_soon(&events) {
            Some(n) => Ok(left(Some(n))),
            None => Err(e),
        },
        Ok(Ended::Quit) => restored.map(|()| left(None)),
    }
}

/// Why the event loop stopped.
enum Ended {
    Quit,
    Signal(i32),
}

/// The event loop: draw, wait for an event, act on it.
fn event_loop(
    terminal: &mut DefaultTerminal,
    app: &mut App,
    theme: Theme,
    out_dir: &Path,
    tx: Sender<Event>,
    events: &Receiver<Event>,
) -> io::Result<Ended> {
    let worker = Worker::start(tx.clone());
    let runner = Runner {
        worker: Some(&worker),
        out_dir: Some(out_dir),
    };
    let _input = Input::start(tx);
    let mut next_tick = Instant::now() + app.play_interval();
    loop {
        let size = terminal.size()?;
        fit(app, size.width, size.height, theme);
        terminal.draw(|frame| view::draw(frame, app, theme))?;
        // Nothing on screen changes by itself but playback: otherwise the
        // next frame waits for a key, a resize, finished work or a signal.
        let event = if app.playing() {
            events.recv_timeout(next_tick.saturating_duration_since(Instant::now()))
        } else {
            events.recv().map_err(|_| RecvTimeoutError::Disconnected)
        };
        let effects = match event {
            Ok(Event::Key(key)) => match action_in(app, key) {
                Some(action) => app.update(action),
                None => {
                    app.unbound_key();
                    Vec::new()
                }
            },
            Ok(Event::Resize) => Vec::new(),
            Ok(Event::Finished(done)) => app.receive(*done),
            Ok(Event::Failed(e)) => return Err(io::Error::other(e)),
            Ok(Event::Signal(n)) => return Ok(Ended::Signal(n)),
            Err(RecvTimeoutError::Timeout) => {
                if app.playing() && Instant::now() >= next_tick {
                    app.tick();
                    next_tick = Instant::now() + app.play_interval();
                }
                Vec::new()
            }
            Err(RecvTimeoutError::Disconnected) => return Ok(Ended::Quit),
        };
        if perform(app, effects, &runner) {
            return Ok(Ended::Quit);
        }
    }
}

/// Raw mode off and the main screen back, each tried even if the other
/// fails (a terminal that hung up fails both); the first failure is returned.
fn leave_modes() -> io::Result<()> {
    let raw = disable_raw_mode();
    let screen = execute!(io::stdout(), LeaveAlternateScreen);
    raw.and(screen)
}

/// A signal that arrives within a moment, if one does.
fn signal_soon(events: &Receiver<Event>) -> Option<i32> {
    let until = Instant::now() + Duration::from_millis(250);
    loop {
        match events.recv_timeout(until.saturating_duration_since(Instant::now())) {
            Ok(Event::Signal(n)) => return Some(n),
            Ok(_) => {}
            Err(_) => return None,
        }
    }
}

/// Presses `keys` in turn, as the live interface does at a `width × height`
/// terminal: the one replay of `kneesim render --keys` and `kneesim --keys`.
/// Each key is pressed at the size the frame has (`fit` first); a key bound
/// to nothing answers a pending question with no, as it does live. With
/// `after_quit`, keys after a quit are pressed too (a frame shows them:
/// `render`); without, the replay stops there. Returns whether one quit.
pub fn replay(
    app: &mut App,
    keys: &[ratatui::crossterm::event::KeyEvent],
    (width, height): (u16, u16),
    theme: Theme,
    out_dir: Option<&Path>,
    after_quit: bool,
) -> bool {
    let mut quit = false;
    for &key in keys {
        if quit && !after_quit {
            break;
        }
        match action_in(app, key) {
            Some(action) => {
                fit(app, width, height, theme);
                quit |= press(app, action, out_dir);
            }
            None => app.unbound_key(),
        }
    }
    quit
}

/// Tells the model how far its panels can scroll at a terminal's size (before
/// each frame, so that the frame drawn and the limits agree).
pub fn fit(app: &mut App, width: u16, height: u16, theme: Theme) {
    let (help, peaks) = view::scroll_limits(app, width, height, &theme);
    app.set_scroll_limits(help, peaks, view::is_large(width, height));
}

/// Where the executor does what the model asks for.
struct Runner<'w> {
    /// The worker threads that take slow work (the live interface); with
    /// none, it is done here and now (headless rendering and tests).
    worker: Option<&'w Worker>,
    /// The folder files are written in; with none, no file is written
    /// (headless rendering).
    out_dir: Option<&'w Path>,
}

/// The one executor of the model's effects: work goes to the worker (or is
/// done at once), files are written, and what comes of each is handed back
/// to the model, whose own effects are performed in turn. Returns whether
/// the interface is to end.
fn perform(app: &mut App, effects: Vec<Effect>, runner: &Runner) -> bool {
    let mut queue = VecDeque::from(effects);
    let mut quit = false;
    while let Some(effect) = queue.pop_front() {
        let finished = match effect {
            Effect::Quit => {
                quit = true;
                continue;
            }
            Effect::Run(job) => match runner.worker {
                Some(worker) => {
                    worker.submit(job);
                    continue;
                }
                None => job.run(),
            },
            Effect::Write(kind, name) => Finished::Wrote {
                kind,
                result: match runner.out_dir {
                    Some(dir) => write(app, kind, &dir.join(name)),
                    None => Written::NotHere,
                },
            },
        };
        queue.extend(app.receive(finished));
    }
    quit
}

/// Writes the file the model asked for, at `path` (never over a file:
/// the write is refused where one is).
fn write(app: &App, kind: FileKind, path: &Path) -> Written {
    let written = match kind {
        FileKind::Results => files::export(app, path),
        FileKind::Scenario => files::save(app, path),
        FileKind::TradeOff => files::export_tradeoff(app, path),
        FileKind::Figure => figure::write(app, path),
    };
    match written {
        Ok(path) => Written::To(path),
        Err(e) => Written::Failed(e.to_string()),
    }
}

/// Applies an action as headless use does (`kneesim render`, tests): the
/// model's update, then every effect it asks for, at once; export and save
/// write files in `out_dir` (none, as in headless rendering: nothing is
/// written). Returns whether the action ends the interface.
pub fn press(app: &mut App, action: Action, out_dir: Option<&Path>) -> bool {
    // The folder names are checked in is the folder files are written in.
    if let Some(dir) = out_dir
        && app.out_dir() != Some(dir)
    {
        app.set_out_dir(dir);
    }
    let effects = app.update(action);
    perform(
        app,
        effects,
        &Runner {
            worker: None,
            out_dir,
        },
    )
}
