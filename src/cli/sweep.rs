//! `kneesim sweep`: the study at every point of a grid of scenario numbers.

use std::sync::atomic::AtomicUsize;

use clap::ValueEnum;
use kneesim::summary;
use kneesim::sweep::{self, Axis, MAX_GRID_POINTS, table::SweepRow};

use super::progress::counting;
use super::{OutArgs, Outcome, ScenarioArg, SetArgs, open_for_results};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    #[command(flatten)]
    pub set: SetArgs,
    /// A number of the scenario by its dotted path and the values it takes,
    /// such as `plateau.slope-deg=4:12:1` or
    /// `conditions[2].activation.compensate.fraction=0:1:0.1` (STOP is
    /// included where it falls on the grid); repeat for a grid of several.
    #[arg(long = "vary", value_name = "PATH=START:STOP:STEP", required = true)]
    pub vary: Vec<String>,
    /// The most grid points to run (the product of the axes' sizes): each
    /// is a study, and every point's scenario is held in memory.
    #[arg(long, value_name = "N", default_value_t = MAX_GRID_POINTS as u64, value_parser = clap::value_parser!(u64).range(1..))]
    pub max_points: u64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub out: OutArgs,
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
    let (scenario, provenance, inputs) = open_for_results(&args.scenario, &args.set)?;
    args.out.check(&inputs)?;
    let axes: Vec<Axis> = args
        .vary
        .iter()
        .map(|a| Axis::parse(a))
        .collect::<Result<_, _>>()?;
    let max = usize::try_from(args.max_points).unwrap_or(usize::MAX);
    let points = sweep::points_within(&scenario, &axes, max)?;
    let done = AtomicUsize::new(0);
    let rows: Vec<SweepRow> = counting("studies", points.len(), &done, || {
        sweep::run(&points, &done, |point, study| SweepRow {
            values: point.values.clone(),
            conditions: summary::summarise(&study),
        })
    });
    match args.format {
        Format::Table => args.out.text(&provenance, |w| {
            writeln!(
                w,
                "kneesim sweep: {} ({}), {} points\n",
                scenario.name,
                scenario.source,
                rows.len()
            )?;
            write!(w, "{}", sweep::table::table(&axes, &rows))
        }),
        Format::Csv => args
            .out
            .text(&provenance, |w| sweep::table::write_csv(w, &axes, &rows)),
        Format::Json => args
            .out
            .json(&provenance, sweep::table::to_json(&axes, &rows)),
    }
}
