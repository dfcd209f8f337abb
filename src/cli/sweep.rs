//! `kneesim sweep`: the study at every point of a grid of scenario numbers.

use std::path::PathBuf;
use std::sync::atomic::AtomicUsize;

use clap::ValueEnum;
use kneesim::summary;
use kneesim::sweep::{self, Axis, table::SweepRow};

use super::progress::counting;
use super::{Outcome, ScenarioArg, emit, open_scenario, write_json};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// A number of the scenario by its dotted path and the values it takes,
    /// such as `plateau.slope-deg=4:12:1` or
    /// `conditions[2].activation.compensate.fraction=0:1:0.1` (STOP is
    /// included where it falls on the grid); repeat for a grid of several.
    #[arg(long = "vary", value_name = "PATH=START:STOP:STEP", required = true)]
    pub vary: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
    /// The headline peaks against the varied values, for a terminal.
    Table,
    /// One row per grid point and condition, every output's peak.
    Csv,
    Json,
}

pub fn run(args: &Args) -> Outcome {
    let (scenario, _) = open_scenario(&args.scenario)?;
    let axes: Vec<Axis> = args
        .vary
        .iter()
        .map(|a| Axis::parse(a))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let points = sweep::points(&scenario, &axes).map_err(|e| e.to_string())?;
    let done = AtomicUsize::new(0);
    let rows: Vec<SweepRow> = counting("studies", points.len(), &done, || {
        sweep::run(&points, &done, |point, study| SweepRow {
            values: point.values.clone(),
            conditions: summary::summarise(&study),
        })
    });
    emit(args.out.as_deref(), |w| match args.format {
        Format::Table => {
            writeln!(
                w,
                "kneesim sweep: {} ({}), {} points\n",
                scenario.name,
                scenario.source,
                rows.len()
            )?;
            write!(w, "{}", sweep::table::table(&axes, &rows))
        }
        Format::Csv => sweep::table::write_csv(w, &axes, &rows),
        Format::Json => write_json(w, &sweep::table::to_json(&axes, &rows)),
    })
}
