//! The command line's shared pieces: opening a scenario by file or built-in
//! name, writing results to a file or to standard output, and telling the
//! user things on standard error, all without a panic or a "Broken pipe"
//! line when a reader stops early (`| head`). One module per command.

pub mod calibrate;
pub mod cohort;
pub mod import;
pub mod interactive;
pub mod opensim;
pub mod plot;
pub mod progress;
pub mod render;
pub mod robustness;
pub mod scenarios;
pub mod signals;
pub mod solve;
pub mod study;
pub mod sweep;
pub mod units;

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use kneesim::output::{Destination, OutputError};
use kneesim::provenance::{Edit, Provenance};
use kneesim::scenario::Scenario;
use kneesim::solver::Status;
use kneesim::study::{ConditionResult, StudyResult};
use kneesim::tui::theme::{Palette, Theme};

/// The exit statuses, as the README's *Files and safety* lists them.
pub mod status {
    /// The work failed: a file could not be written, a computation could not
    /// be done.
    pub const WORK_FAILED: u8 = 1;
    /// The command line or an input file is wrong (clap's own usage errors
    /// exit with 2 too).
    pub const BAD_INPUT: u8 = 2;
    /// The interface was asked for without a terminal to draw in.
    pub const NO_TERMINAL: u8 = 3;
    /// Ended by signal N: 128 + N (SIGHUP 129, SIGINT 130, SIGTERM 143).
    pub const SIGNAL_BASE: u8 = 128;
}

/// Why a command stopped. Each kind keeps what caused it (the located input
/// error, the I/O error) for its message, and [`Failure::status`] is the one
/// place an exit status is chosen.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Failure {
    /// The command line asks for what cannot be done as asked (in the
    /// command's own words).
    #[error("{0}")]
    Usage(String),
    /// An input file is wrong: its located error, kept whole.
    #[error(transparent)]
    Input(Box<dyn std::error::Error + Send + Sync>),
    /// An output that may not or cannot be written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// Writing or reading failed: what was being done, and the I/O error.
    #[error("{doing}: {source}")]
    Io {
        doing: String,
        source: std::io::Error,
    },
    /// The work itself failed (in the command's own words).
    #[error("{0}")]
    Work(String),
    /// The interface was asked for without a terminal to draw in.
    #[error("{0}")]
    NoTerminal(String),
    /// The interface was ended by signal `number`.
    #[error("{message}")]
    Signal { number: i32, message: String },
    /// Another failure, with what it was about said first (`--compare: …`).
    #[error("{about}: {source}")]
    About { about: String, source: Box<Failure> },
    /// Another failure, with a note on a line of its own after it.
    #[error("{source}\n({note})")]
    Noted { source: Box<Failure>, note: String },
}

impl Failure {
    /// The command line or an input is wrong, in the command's own words.
    pub fn input(message: impl Into<String>) -> Self {
        Self::Usage(message.into())
    }

    /// The work itself failed.
    pub fn work(message: impl Into<String>) -> Self {
        Self::Work(message.into())
    }

    /// An input file's error, kept whole.
    pub fn in_input(error: impl std::error::Error + Send + Sync + 'static) -> Self {
        Self::Input(Box::new(error))
    }

    /// This failure, said to be about `about`.
    pub fn about(self, about: impl Into<String>) -> Self {
        Self::About {
            about: about.into(),
            source: Box::new(self),
        }
    }

    /// The exit status, as the README's *Files and safety* lists them: the
    /// one place it is chosen.
    pub fn status(&self) -> u8 {
        match self {
            Self::Usage(_) | Self::Input(_) => status::BAD_INPUT,
            Self::Output(e) if e.is_usage() => status::BAD_INPUT,
            Self::Output(_) | Self::Io { .. } | Self::Work(_) => status::WORK_FAILED,
            Self::NoTerminal(_) => status::NO_TERMINAL,
            Self::Signal { number, .. } => {
                u8::try_from(i32::from(status::SIGNAL_BASE) + number).unwrap_or(u8::MAX)
            }
            Self::About { source, .. } | Self::Noted { source, .. } => source.status(),
        }
    }

    /// Whether a reader that stopped early (a closed pipe) is what ended the
    /// command: found by walking the chain of causes, once.
    pub fn is_closed_pipe(&self) -> bool {
        is_closed_pipe(self)
    }
}

/// Whether a closed pipe is the cause of `error`, anywhere in its chain.
fn is_closed_pipe(error: &(dyn std::error::Error + 'static)) -> bool {
    let mut cause = Some(error);
    while let Some(e) = cause {
        if e.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
        {
            return true;
        }
        cause = e.source();
    }
    false
}

/// Errors in input files, each a located message kept whole.
macro_rules! input_errors {
    ($($error:ty),* $(,)?) => {
        $(impl From<$error> for Failure {
            fn from(e: $error) -> Self {
                Self::in_input(e)
            }
        })*
    };
}

input_errors!(
    kneesim::error::InputError,
    kneesim::scenario::ScenarioError,
    kneesim::scenario::EditError,
    kneesim::sweep::SweepError,
    kneesim::robustness::RobustnessError,
    kneesim::robustness::shard::MergeError,
    kneesim::calibrate::CalibrationError,
);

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
        Some(a) => Scenario::open(a)?,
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

/// The files a scenario was read from: its own file and its gait file, where
/// they are files (not built in).
pub fn scenario_files(arg: &ScenarioArg, scenario: &Scenario) -> Vec<PathBuf> {
    let Some(path) = arg.name.as_deref().map(Path::new).filter(|p| p.is_file()) else {
        return Vec::new();
    };
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let gait = dir.join(&scenario.gait_path);
    let mut files = vec![path.to_path_buf()];
    if gait.is_file() {
        files.push(gait);
    }
    files
}

/// `--set PATH=VALUE`: values of the scenario changed for this run, each
/// recorded in the result's provenance.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct SetArgs {
    /// Change a value of the scenario for this run, such as
    /// `conditions[3].activation.compensate.fraction=0.7` (repeatable; each
    /// change is recorded in the results' provenance).
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
}

impl SetArgs {
    /// The scenario with the changes made, and each change as made.
    pub fn apply(&self, scenario: Scenario) -> Result<(Scenario, Vec<Edit>), Failure> {
        if self.set.is_empty() {
            return Ok((scenario, Vec::new()));
        }
        let mut doc = scenario.document();
        let mut edits = Vec::new();
        let mut inserted = Vec::new();
        for change in &self.set {
            let (path, value) = change
                .split_once('=')
                .ok_or_else(|| Failure::input(format!("--set {change:?}: expected PATH=VALUE")))?;
            let path = path.trim();
            let old = match doc.value_text(path) {
                Ok(old) => {
                    doc.set_value(path, value)?;
                    old
                }
                // A key the file leaves out (an optional one) is written in.
                Err(kneesim::scenario::EditError::NoSuchField { .. }) => {
                    doc.insert_value(path, value)?;
                    inserted.push(path.to_string());
                    "unset".to_string()
                }
                Err(e) => return Err(e.into()),
            };
            edits.push(Edit {
                path: path.to_string(),
                old,
                new: doc.value_text(path)?,
            });
        }
        let edited = scenario.reparse_document(&mut doc).map_err(|e| {
            // A key written in that the scenario does not know is no field.
            let unknown = e
                .message
                .strip_prefix("unknown field `")
                .and_then(|rest| rest.split('`').next());
            // The name as the message quotes it, cut where it is long.
            let names = |key: &str, u: &str| match u.strip_suffix('…') {
                Some(head) => key.starts_with(head),
                None => key == u,
            };
            // Any step of the path may be the unknown one (a table written in
            // for it, too).
            let steps = |p: &str| -> Vec<String> {
                p.split('.')
                    .map(|step| step.split('[').next().unwrap_or(step).to_string())
                    .collect()
            };
            if let Some(path) = inserted
                .iter()
                .find(|p| unknown.is_some_and(|u| steps(p).iter().any(|step| names(step, u))))
            {
                let path = kneesim::error::cut(path);
                return Failure::input(format!(
                    "--set {path}: no such field in the scenario (docs/scenarios.md lists them)"
                ));
            }
            let lines = if inserted.is_empty() {
                ""
            } else {
                "; lines as the file reads with the keys it wrote in"
            };
            Failure::Noted {
                source: Box::new(Failure::in_input(e)),
                note: format!(
                    "after --set {}{lines}",
                    self.set
                        .iter()
                        .map(|c| kneesim::error::cut(c))
                        .collect::<Vec<_>>()
                        .join(" --set ")
                ),
            }
        })?;
        Ok((edited, edits))
    }
}

/// What a command that computes results opens: the scenario of `--scenario`
/// with the `--set` changes made, the provenance of results computed from
/// it, and the files it was read from (which no output may replace).
pub fn open_for_results(
    scenario: &ScenarioArg,
    set: &SetArgs,
) -> Result<(Scenario, Provenance, Vec<PathBuf>), Failure> {
    let (loaded, _) = open_scenario(scenario)?;
    let files = scenario_files(scenario, &loaded);
    let mut provenance = Provenance::of(&loaded, &command_line(), Vec::new());
    let (edited, edits) = set.apply(loaded)?;
    provenance.edits = edits;
    Ok((edited, provenance, files))
}

/// This process's command line, for provenance.
pub fn command_line() -> String {
    // `args_os`: an argument that is not Unicode is shown, not a panic.
    let args = std::env::args_os().skip(1);
    let words = std::iter::once("kneesim".to_string())
        .chain(args.map(|a| a.to_string_lossy().into_owned()));
    kneesim::provenance::command_line(words)
}

/// `--out`, `--force` and `--provenance`, as every command that writes
/// results takes them.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct OutArgs {
    /// Write to this file instead of standard output (atomically: all of
    /// it, or the previous file unchanged). Never one of the run's inputs.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Replace the --out file if it exists.
    #[arg(long, requires = "out")]
    pub force: bool,
    /// Start text and CSV on standard output with the `#` provenance lines
    /// too (a file always has them; JSON always has its `provenance`).
    #[arg(long)]
    pub provenance: bool,
}

impl OutArgs {
    pub fn destination(&self) -> Option<Destination> {
        self.out.as_ref().map(|p| Destination::new(p, self.force))
    }

    /// Before any work: the output is none of `inputs`, is not an existing
    /// file unless --force, and its folder takes a file.
    pub fn check(&self, inputs: &[PathBuf]) -> Outcome {
        match self.destination() {
            Some(d) => Ok(d.check(inputs)?),
            None => Ok(()),
        }
    }

    /// Writes text or CSV, after the provenance lines where it goes to a
    /// file or they were asked for.
    pub fn text(
        &self,
        provenance: &Provenance,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Outcome {
        let lines = (self.out.is_some() || self.provenance).then(|| provenance.comment_lines());
        emit(self.destination().as_ref(), |w| {
            for line in lines.iter().flatten() {
                writeln!(w, "{line}")?;
            }
            write(w)
        })
    }

    /// Writes a JSON result with its `provenance` object first.
    pub fn json(&self, provenance: &Provenance, value: serde_json::Value) -> Outcome {
        let value = provenance.into_json_result(value);
        emit(self.destination().as_ref(), |w| write_json(w, &value))
    }
}

/// Writes to the file (atomically, signals held off until it is in place),
/// or to standard output; a reader that stops early (`| head`) ends the
/// output quietly, and the command goes on.
pub fn emit(
    out: Option<&Destination>,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Outcome {
    match out {
        Some(dest) => Ok(signals::held_off(|| dest.write(write))?),
        None => {
            let mut w = std::io::stdout().lock();
            match write(&mut w).and_then(|()| w.flush()) {
                // The reader took what it wanted; the command goes on (its
                // summary on standard error still said).
                Err(e) if is_closed_pipe(&e) => Ok(()),
                result => result.map_err(|source| Failure::Io {
                    doing: "cannot write the results".to_string(),
                    source,
                }),
            }
        }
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
