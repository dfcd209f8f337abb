//! `kneesim study`: every condition of the study, the peaks of every output.

use std::path::PathBuf;

use clap::ValueEnum;
use kneesim::summary;

use super::{
    Outcome, ScenarioArg, emit, open_scenario, print_warnings, say, summary_line, write_json,
};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
    /// Aligned text for a terminal.
    Table,
    Csv,
    Json,
}

pub fn run(args: &Args) -> Outcome {
    let (scenario, _) = open_scenario(&args.scenario)?;
    let study = scenario.run_study();
    let summaries = summary::summarise(&study);
    emit(args.out.as_deref(), |w| match args.format {
        Format::Table => {
            writeln!(w, "kneesim study: {} ({})", scenario.name, scenario.source)?;
            writeln!(w)?;
            write!(w, "{}", summary::table(&summaries))
        }
        Format::Csv => summary::write_csv(w, &summaries),
        Format::Json => write_json(w, &summary::to_json(&summaries)),
    })?;
    print_warnings(&study);
    for c in &study.conditions {
        say(&summary_line(&scenario, c));
    }
    Ok(())
}
