//! The terminal interface (Elm-style): a model of what is being explored
//! (`app`), the keys and the actions they ask for (`keymap`), and a pure view
//! that draws the model (`view`). The same view draws into the terminal and,
//! for `kneesim render`, into a text buffer.

pub mod app;
pub mod keymap;
pub mod view;
pub mod worker;

use std::io;
use std::path::{Path, PathBuf};
use std::time::Duration;

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{self, Event, KeyEventKind};

use crate::ligament::LigamentSet;

use app::App;
use keymap::{Action, action_for};
use view::Theme;

/// Draws the interface into a `width × height` text buffer.
pub fn render_text(app: &App, width: u16, height: u16, theme: Theme) -> String {
    let mut terminal =
        Terminal::new(TestBackend::new(width, height)).expect("a test backend always opens");
    terminal
        .draw(|frame| view::draw(frame, app, theme))
        .expect("drawing into a buffer cannot fail");
    buffer_text(terminal.backend().buffer())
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

/// Runs the interface in the terminal until the user quits; the terminal is
/// restored on every exit, panics included (`ratatui::run`).
pub fn run(mut app: App, theme: Theme, out_dir: &Path) -> io::Result<()> {
    ratatui::run(|terminal| {
        loop {
            terminal.draw(|frame| view::draw(frame, &app, theme))?;
            let wait = if app.playing {
                Duration::from_millis(80)
            } else {
                Duration::from_millis(500)
            };
            if event::poll(wait)? {
                if let Event::Key(key) = event::read()?
                    && key.kind == KeyEventKind::Press
                    && let Some(action) = action_for(key)
                {
                    apply(&mut app, action, Some(out_dir));
                }
            } else {
                app.tick();
            }
            if app.quit {
                return Ok(());
            }
        }
    })
}

/// Applies an action; export and save write files in `out_dir` (none in
/// headless rendering, which writes nothing).
pub fn apply(app: &mut App, action: Action, out_dir: Option<&Path>) {
    match (action, out_dir) {
        (Action::Export | Action::Save, None) => {
            app.update(action);
            app.message =
                Some("export and save write files only in the interactive interface".into());
        }
        (Action::Export, Some(dir)) => {
            app.update(action);
            app.message = Some(match export(app, dir) {
                Ok(path) => format!("results written to {}", path.display()),
                Err(e) => format!("export failed: {e}"),
            });
        }
        (Action::Save, Some(dir)) => {
            app.update(action);
            app.message = Some(match save(app, dir) {
                Ok(path) => {
                    app.unsaved = false;
                    format!("scenario written to {}", path.display())
                }
                Err(e) => format!("save failed: {e}"),
            });
        }
        (action, _) => app.update(action),
    }
}

/// A path in `dir` named `stem.ext`, or `stem-2.ext`, … if that exists:
/// nothing is overwritten.
fn fresh_path(dir: &Path, stem: &str, ext: &str) -> PathBuf {
    let first = dir.join(format!("{stem}.{ext}"));
    if !first.exists() {
        return first;
    }
    (2..)
        .map(|n| dir.join(format!("{stem}-{n}.{ext}")))
        .find(|p| !p.exists())
        .expect("some numbered name is free")
}

/// Every condition's per-sample results, one CSV with a `condition` column.
fn export(app: &App, dir: &Path) -> io::Result<PathBuf> {
    let path = fresh_path(dir, "kneesim-results", "csv");
    let groups: Vec<(&str, &[crate::solver::SampleSolution])> = app
        .study
        .conditions
        .iter()
        .map(|c| (c.name.as_str(), c.samples.as_slice()))
        .collect();
    let mut out = Vec::new();
    crate::report::write_conditions_csv(&mut out, &groups)?;
    std::fs::write(&path, out)?;
    Ok(path)
}

/// The edited scenario, written so that kneesim loads it back unchanged.
fn save(app: &App, dir: &Path) -> io::Result<PathBuf> {
    let path = fresh_path(dir, "kneesim-edited", "toml");
    let mut doc = app.document();
    if app.extra_cuts != LigamentSet::EMPTY {
        for (i, c) in app.scenario.conditions.iter().enumerate() {
            doc.set_knee_cut(i, c.cut).map_err(io::Error::other)?;
        }
    }
    std::fs::write(&path, doc.to_string())?;
    Ok(path)
}
