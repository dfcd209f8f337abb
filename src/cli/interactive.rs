//! `kneesim` and `kneesim tui`: the interactive interface, in a terminal.

use std::io::IsTerminal;

use kneesim::tui::{self, app::App};

use kneesim::tui::theme::Palette;

use super::{Failure, Outcome, ScenarioArg, open_scenario, parse_palette, say, status, theme};

/// The exit status of an interface ended by signal `n`: 128 + n, as a shell
/// reports a command a signal ended.
pub fn signal_status(n: i32) -> u8 {
    u8::try_from(i32::from(status::SIGNAL_BASE) + n).unwrap_or(u8::MAX)
}

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// Plain characters only, for fonts without Braille and symbols.
    #[arg(long)]
    pub ascii: bool,
    /// The palette: dark, or light (dark ink on white, for a projector).
    #[arg(long, value_name = "dark|light", default_value = "dark", value_parser = parse_palette)]
    pub theme: Palette,
}

pub fn run(args: &Args) -> Outcome {
    if !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return Err(Failure::with_status(
            status::NO_TERMINAL,
            "the interface needs a terminal (over SSH, `ssh -t`); without one, `kneesim render` draws it as text and `kneesim study` prints the results",
        ));
    }
    let (scenario, dir) = open_scenario(&args.scenario)?;
    let app = App::new(scenario, dir.as_deref());
    let here = std::env::current_dir()
        .map_err(|e| Failure::work(format!("cannot find the current folder: {e}")))?;
    let left = tui::run(app, theme(args.ascii, args.theme), &here)
        .map_err(|e| Failure::work(format!("terminal: {e}")))?;
    match left.signal {
        Some(n) => {
            let name = tui::signal_name(n);
            let message = if left.unsaved {
                format!("ended by {name}; unsaved edits were not saved")
            } else {
                format!("ended by {name}")
            };
            Err(Failure::with_status(signal_status(n), message))
        }
        None => {
            if left.unsaved {
                say("quit with unsaved edits: they were not saved");
            }
            Ok(())
        }
    }
}
