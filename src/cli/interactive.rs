//! `kneesim` and `kneesim tui`: the interactive interface, in a terminal.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use kneesim::tui::{self, app::App, keymap};

use kneesim::tui::theme::Palette;

use super::{Failure, Outcome, ScenarioArg, open_scenario, parse_palette, say, theme};

/// The scenarios the interface opens: one to explore and edit, and maybe a
/// second to compare it with.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Scenarios {
    /// Scenario: a TOML file, or a built-in scenario's name (`kneesim
    /// scenarios` lists them); default: the built-in published study. Given
    /// twice, the second is compared with the first, as --compare.
    #[arg(id = "scenario", long = "scenario", value_name = "FILE|NAME", action = clap::ArgAction::Append)]
    pub names: Vec<String>,
    /// A second scenario to compare the first with, read-only: a TOML file,
    /// or a built-in scenario's name.
    #[arg(long, value_name = "FILE|NAME")]
    pub compare: Option<String>,
    /// A cohort's knees, offered in the picker (Enter opens one, `c`
    /// compares with it): scenario files, folders of them, or a manifest
    /// with labels, as `kneesim robustness --knees` takes them. Without
    /// --scenario, the first knee opens.
    #[arg(long, value_name = "FILE", num_args = 1..)]
    pub knees: Vec<String>,
}

impl Scenarios {
    /// The interface on the first scenario, comparing with the second if
    /// there is one; every scenario file named is offered in the picker too.
    pub fn app(&self) -> Result<App, Failure> {
        let (first, second) = match (&self.names[..], &self.compare) {
            ([], compare) => (None, compare.as_ref()),
            ([one], compare) => (Some(one), compare.as_ref()),
            ([one, two], None) => (Some(one), Some(two)),
            _ => {
                return Err(Failure::input(
                    "at most two scenarios: --scenario, and --compare or a second --scenario",
                ));
            }
        };
        let arg = |name: Option<&String>| ScenarioArg {
            name: name.cloned(),
        };
        let listed = if self.knees.is_empty() {
            None
        } else {
            Some(super::cohort::list(&self.knees).map_err(|e| e.about("--knees"))?)
        };
        // Without --scenario, the cohort's first knee.
        let first_knee = listed
            .as_ref()
            .and_then(|l| l.entries.first())
            .map(|e| e.scenario.to_string_lossy().into_owned());
        let first = first.or(first_knee.as_ref());
        let (scenario, _) = open_scenario(&arg(first))?;
        let compared = match second {
            Some(name) => Some(
                open_scenario(&arg(Some(name)))
                    .map_err(|e| e.about("--compare"))?
                    .0,
            ),
            None => None,
        };
        let names = first.into_iter().chain(second);
        let files: Vec<PathBuf> = names
            .map(|n| Path::new(n.as_str()))
            .filter(|p| p.is_file())
            .map(Path::to_path_buf)
            .collect();
        let mut app = App::new(scenario).with_files(files);
        if let Some(listed) = listed {
            let cohort = match listed.manifests.as_slice() {
                [m] => format!("of the cohort {} ({})", m.name, m.file),
                _ => "named by --knees".to_string(),
            };
            // A knee the picker could not open is refused now, where it is
            // named, as `kneesim robustness --knees` refuses it.
            for e in &listed.entries {
                let name = e.scenario.to_string_lossy();
                let builtin = kneesim::scenario::builtin::builtin(&name).is_some();
                if !builtin && !e.scenario.is_file() {
                    return Err(Failure::input(format!(
                        "--knees: {}: knee {:?}: {}: no such scenario file (nor a built-in scenario's name)",
                        e.at,
                        e.label,
                        e.scenario.display()
                    )));
                }
            }
            // Built-in knees are offered already, by their names.
            let knees = listed
                .entries
                .into_iter()
                .filter(|e| e.scenario.is_file())
                .map(|e| {
                    let summary = format!("knee {:?} {cohort}: {}", e.label, e.scenario.display());
                    (e.scenario, e.label, summary)
                });
            app = app.with_knees(knees);
        }
        Ok(match compared {
            Some(c) => app.with_comparison(c),
            None => app,
        })
    }
}

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenarios: Scenarios,
    /// Plain characters only, for fonts without Braille and symbols.
    #[arg(long)]
    pub ascii: bool,
    /// The palette: dark, or light (dark ink on white, for a projector).
    #[arg(long, value_name = "dark|light", default_value = "dark", value_parser = parse_palette)]
    pub theme: Palette,
    /// Open the interface after pressing these keys, as `kneesim render
    /// --keys` does (a lecture's prepared step): characters, and <Tab>,
    /// <S-Tab>, <Left>, <Right>, <Up>, <Down>, <S-Left>, <S-Right>, <Space>,
    /// <Esc>, <Enter>, <BS>, <C-c>, <C-r>, <lt> (for <). If they quit, the
    /// interface does not open.
    #[arg(long, value_name = "KEYS", default_value = "")]
    pub keys: String,
}

pub fn run(args: &Args) -> Outcome {
    let keys =
        keymap::parse_keys(&args.keys).map_err(|e| Failure::input(format!("--keys: {e}")))?;
    if !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return Err(Failure::NoTerminal(
            "the interface needs a terminal (over SSH, `ssh -t`); without one, `kneesim render` draws it as text and `kneesim study` prints the results"
                .to_string(),
        ));
    }
    let here = std::env::current_dir()
        .map_err(|e| Failure::work(format!("cannot find the current folder: {e}")))?;
    let mut app = args.scenarios.app()?.with_timings(true).with_out_dir(&here);
    let theme = theme(args.ascii, args.theme);
    // The prepared step, at the terminal's own size (as each frame is fitted).
    let size = ratatui::crossterm::terminal::size().unwrap_or((80, 24));
    if tui::replay(&mut app, &keys, size, theme, Some(&here), false) {
        if app.unsaved() {
            say("quit with unsaved edits: they were not saved");
        }
        return Ok(());
    }
    let left = tui::run(app, theme, &here).map_err(|e| Failure::work(format!("terminal: {e}")))?;
    match left.signal {
        Some(n) => {
            let name = tui::signal_name(n);
            let message = if left.unsaved {
                format!("ended by {name}; unsaved edits were not saved")
            } else {
                format!("ended by {name}")
            };
            Err(Failure::Signal { number: n, message })
        }
        None => {
            if left.unsaved {
                say("quit with unsaved edits: they were not saved");
            }
            Ok(())
        }
    }
}
