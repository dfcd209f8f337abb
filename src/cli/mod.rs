//! The command line's shared pieces: opening a scenario by file or built-in
//! name, writing results to a file or to standard output, and telling the
//! user things on standard error, all without a panic or a "Broken pipe"
//! line when a reader stops early (`| head`). One module per command.

pub mod calibrate;
pub mod interactive;
pub mod progress;
pub mod render;
pub mod robustness;
pub mod scenarios;
pub mod solve;
pub mod study;
pub mod sweep;

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use kneesim::scenario::Scenario;
use kneesim::solver::Status;
use kneesim::study::{ConditionResult, StudyResult};
use kneesim::tui::theme::{Palette, Theme};

/// Why a command stopped: what to tell the user, and the exit status.
#[derive(Debug)]
pub struct Failure {
    pub message: String,
    pub status: u8,
}

impl Failure {
    /// A failure with its own exit status.
    pub fn with_status(status: u8, message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            status,
        }
    }
}

impl<T: Into<String>> From<T> for Failure {
    fn from(message: T) -> Self {
        Self::with_status(1, message)
    }
}

pub type Outcome = Result<(), Failure>;

/// Writes a line to standard error, `kneesim: ` first. A closed standard
/// error is not worth a panic: the line is dropped.
pub fn say(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "kneesim: {line}");
}

/// `--scenario`, as every command that reads a scenario takes it.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ScenarioArg {
    /// Scenario: a TOML file, or a built-in scenario's name (`kneesim
    /// scenarios` lists them); default: the built-in published study.
    #[arg(id = "scenario", long = "scenario", value_name = "FILE|NAME")]
    pub name: Option<String>,
}

/// A scenario from `--scenario` (a file, or a built-in scenario's name;
/// default: the published study), its warnings told, and the folder its
/// relative paths resolve in (none for a built-in one).
pub fn open_scenario(arg: &ScenarioArg) -> Result<(Scenario, Option<PathBuf>), Failure> {
    let arg = arg.name.as_deref();
    let scenario = match arg {
        Some(a) => Scenario::open(a).map_err(|e| e.to_string())?,
        None => Scenario::embedded(),
    };
    for w in &scenario.warnings {
        say(&format!("warning: {w}"));
    }
    let dir = arg
        .map(Path::new)
        .filter(|p| p.is_file())
        .map(|p| p.parent().map(Path::to_path_buf).unwrap_or_default());
    Ok((scenario, dir))
}

/// Writes to the file, or to standard output; a reader that stops early
/// (`| head`) ends the output quietly.
pub fn emit(
    out: Option<&Path>,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Outcome {
    let result = match out {
        Some(path) => std::fs::File::create(path).and_then(|f| {
            let mut w = std::io::BufWriter::new(f);
            write(&mut w)?;
            w.flush()
        }),
        None => {
            let mut w = std::io::stdout().lock();
            write(&mut w).and_then(|()| w.flush())
        }
    };
    match result {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(match out {
            Some(path) => format!("{}: cannot write: {e}", path.display()),
            None => format!("cannot write the results: {e}"),
        }
        .into()),
    }
}

pub fn write_json(w: &mut dyn Write, value: &serde_json::Value) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(value).expect("JSON values always serialise");
    writeln!(w, "{text}")
}

pub fn print_warnings(study: &StudyResult) {
    for w in &study.warnings {
        say(&format!("warning: {w}"));
    }
}

/// Colours unless `NO_COLOR` is set; ASCII marks on request; the palette by
/// name.
pub fn theme(ascii: bool, palette: Palette) -> Theme {
    Theme {
        color: std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty()),
        ascii,
        palette,
    }
}

/// `--theme`'s value.
pub fn parse_palette(s: &str) -> Result<Palette, String> {
    Palette::from_name(s).ok_or_else(|| format!("expected dark or light, found {s:?}"))
}

/// Whether standard error is a terminal (progress is drawn in place there).
pub fn stderr_is_terminal() -> bool {
    std::io::stderr().is_terminal()
}

/// One line for the terminal: counts, and each infeasible sample with why.
pub fn summary_line(scenario: &Scenario, result: &ConditionResult) -> String {
    let mut line = format!(
        "{} / {}: {} solved, {} infeasible, {} unreachable",
        scenario.name,
        result.name,
        result.count(Status::Solved),
        result.count(Status::Infeasible),
        result.count(Status::Unreachable),
    );
    let infeasible: Vec<String> = result
        .samples
        .iter()
        .filter(|s| s.status == Status::Infeasible)
        .map(|s| match s.infeasibility {
            Some(why) => format!("{}% ({why})", s.pct),
            None => format!("{}%", s.pct),
        })
        .collect();
    if !infeasible.is_empty() {
        line += &format!(" — infeasible at {}", infeasible.join(", "));
    }
    line
}
