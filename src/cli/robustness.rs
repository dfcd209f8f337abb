//! `kneesim robustness`: the study on many sampled knees, and which of its
//! conclusions hold for them; `kneesim robustness merge` combines shards.

use std::path::PathBuf;
use std::sync::atomic::AtomicUsize;

use clap::{Subcommand, ValueEnum};
use kneesim::robustness::{
    self, ClaimSet, DEFAULT_SAMPLES, KneeRecord, Plan, Robustness, Shard, shard,
};

use super::progress::counting;
use super::{Outcome, ScenarioArg, emit, open_scenario, write_json};

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// How many knees to sample (a Latin hypercube in the bounds).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SAMPLES as u64, value_parser = clap::value_parser!(u64).range(1..=100_000_000))]
    pub samples: u64,
    /// Seeds the sampling: the same seed gives the same knees and report.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Claims file (TOML); default: the published study's conclusions,
    /// scenarios/claims/paper.toml (built in).
    #[arg(long, value_name = "FILE")]
    pub claims: Option<PathBuf>,
    /// Report format.
    #[arg(long, value_enum, default_value_t = Format::Table, conflicts_with = "shard")]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Run only the K-th of N disjoint slices of the sampled knees (K from 1)
    /// and write its raw per-knee results (JSON lines) for `kneesim
    /// robustness merge`.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    pub shard: Option<Shard>,
}

#[derive(Subcommand)]
pub enum Command {
    /// Combine the raw results of shards (`--shard K/N`) into the report of
    /// one unsharded run.
    Merge(MergeArgs),
}

#[derive(clap::Args)]
pub struct MergeArgs {
    /// The shards' files, one for each K of N, in any order.
    #[arg(value_name = "FILES", required = true)]
    pub files: Vec<PathBuf>,
    /// Report format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
    /// Text for a terminal: tables and tornado charts.
    Table,
    Json,
}

pub fn run(args: &Args) -> Outcome {
    if let Some(Command::Merge(merge)) = &args.command {
        return run_merge(merge);
    }
    let (scenario, _) = open_scenario(&args.scenario)?;
    let claims = match &args.claims {
        Some(path) => ClaimSet::load(path).map_err(|e| e.to_string())?,
        None => ClaimSet::paper(),
    };
    let study = Robustness::new(scenario, claims, args.samples as usize, args.seed)
        .map_err(|e| match (&args.claims, e) {
            (None, robustness::RobustnessError::Input(e)) => format!(
                "{e}\n(the built-in claims are the published study's: give --claims FILE for a scenario with other conditions)"
            ),
            (_, e) => e.to_string(),
        })?;
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let knees = shard.knees(study.plan().samples);
    let done = AtomicUsize::new(0);
    let records = counting("knees", knees.len(), &done, || study.run(knees, &done));
    match args.shard {
        Some(shard) => emit(args.out.as_deref(), |w| {
            shard::write(w, shard, study.plan(), &records)
        }),
        None => report(study.plan(), &records, args.format, args.out.as_ref()),
    }
}

fn run_merge(args: &MergeArgs) -> Outcome {
    let shards = args
        .files
        .iter()
        .map(|path| {
            let file = path.display().to_string();
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("{file}: cannot read the shard: {e}"))?;
            shard::read(&file, &text).map_err(|e| e.to_string())
        })
        .collect::<Result<Vec<_>, String>>()?;
    let (plan, records) = shard::merge(shards).map_err(|e| e.to_string())?;
    report(&plan, &records, args.format, args.out.as_ref())
}

fn report(plan: &Plan, records: &[KneeRecord], format: Format, out: Option<&PathBuf>) -> Outcome {
    let analysis = robustness::analyse(plan, records);
    emit(out.map(PathBuf::as_path), |w| match format {
        Format::Table => write!(w, "{}", robustness::report::table(&analysis)),
        Format::Json => write_json(w, &robustness::report::to_json(&analysis)),
    })
}
