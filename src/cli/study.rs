//! `kneesim study`: every condition of the study, the peaks of every output.

use clap::ValueEnum;
use kneesim::outputs::Units;
use kneesim::summary;

use super::units::UnitArgs;
use super::{
    OutArgs, Outcome, ScenarioArg, SetArgs, open_for_results, print_warnings, say, summary_line,
};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    #[command(flatten)]
    pub set: SetArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub unit: UnitArgs,
    #[command(flatten)]
    pub out: OutArgs,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
    /// Aligned text for a terminal.
    Table,
    Csv,
    Json,
}

pub fn run(args: &Args) -> Outcome {
    let (scenario, provenance, inputs) = open_for_results(&args.scenario, &args.set)?;
    args.out.check(&inputs)?;
    let units = args.unit.units(&scenario)?;
    let study = scenario.run_study();
    let summaries = summary::summarise_in(&study, units);
    match args.format {
        Format::Table => args.out.text(&provenance, |w| {
            writeln!(w, "kneesim study: {} ({})", scenario.name, scenario.source)?;
            if let Units::BodyWeights(bw) = units {
                writeln!(w, "forces in body weights: 1 BW = {bw:.1} N")?;
            }
            writeln!(w)?;
            write!(w, "{}", summary::table(&summaries))
        }),
        Format::Csv => args
            .out
            .text(&provenance, |w| summary::write_csv(w, &summaries)),
        Format::Json => args.out.json(&provenance, summary::to_json(&summaries)),
    }?;
    print_warnings(&study);
    for c in &study.conditions {
        say(&summary_line(&scenario, c));
    }
    Ok(())
}
