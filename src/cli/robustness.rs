//! `kneesim robustness`: the study on many sampled knees, and which of its
//! conclusions hold for them; `kneesim robustness merge` combines shards.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use clap::{Subcommand, ValueEnum};
use kneesim::provenance::{self, Provenance, Source};
use kneesim::robustness::{
    self, ClaimSet, DEFAULT_SAMPLES, KneeRecord, Plan, Robustness, Shard, shard,
};

use super::progress::counting;
use super::{Failure, OutArgs, Outcome, ScenarioArg, SetArgs, command_line, open_for_results};

/// The most knees one run (or one shard) studies unless asked for more: each
/// knee is a study (a few milliseconds) and its record is kept in memory
/// for the report (under a kilobyte), so 100 000 knees are some minutes'
/// work on two cores.
pub const MAX_KNEES: u64 = 100_000;

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// Study these knees instead of sampled ones: scenario files (or built-in
    /// scenarios' names, or folders of scenario files), each labelled by its
    /// file name, or a manifest TOML that lists them with labels ([cohort]
    /// name = "…", then [[knee]] label = "…", scenario = "FILE" for each).
    #[arg(long, value_name = "FILE", num_args = 1.., conflicts_with_all = ["scenario", "samples", "seed"])]
    pub knees: Vec<String>,
    #[command(flatten)]
    pub set: SetArgs,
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
    #[command(flatten)]
    pub out: OutArgs,
    /// The most knees this run studies (with --shard, this shard's share of
    /// --samples): each is a study, and without --shard its record is kept
    /// for the report.
    #[arg(long, value_name = "N", default_value_t = MAX_KNEES, value_parser = clap::value_parser!(u64).range(1..))]
    pub max_knees: u64,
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
    #[command(flatten)]
    pub out: OutArgs,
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
    let (study, provenance) = if args.knees.is_empty() {
        let (scenario, provenance, mut inputs) = open_for_results(&args.scenario, &args.set)?;
        let (claims, provenance) = claims(args.claims.as_ref(), provenance, &mut inputs)?;
        args.out.check(&inputs)?;
        let mut study = sampled(
            scenario,
            claims,
            args.samples as usize,
            args.seed,
            args.claims.is_some(),
        )?;
        study.record_origin(&provenance.scenario.sha256, &provenance.edits);
        (study, provenance)
    } else {
        named(args)?
    };
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let knees = shard.knees(study.plan().samples);
    if knees.len() as u64 > args.max_knees {
        return Err(Failure::input(format!(
            "{} knees to study in this run, more than the {} allowed (a study each{}); give --max-knees {}, or split the run with --shard K/N",
            knees.len(),
            args.max_knees,
            if args.shard.is_some() {
                ""
            } else {
                ", every record kept in memory for the report"
            },
            knees.len()
        )));
    }
    let done = AtomicUsize::new(0);
    let total = knees.len();
    match args.shard {
        // A shard's records are written as its knees are studied, so its
        // memory does not grow with its knees.
        Some(shard) => {
            let destination = args.out.destination();
            // What becomes of the records an interrupt stops: a file is put
            // back as it was; standard output (or a pipe) already has them.
            let kept = match &destination {
                Some(d) if !d.is_special() => format!("{} is left as it was", d.path.display()),
                _ => "the records before it were written".to_string(),
            };
            // What is counted is the records written, so that a write that
            // fails or is interrupted says how far it got.
            let studied = AtomicUsize::new(0);
            counting("knees", total, &done, || {
                super::emit(destination.as_ref(), |w| {
                    shard::write_header(w, shard, study.plan())?;
                    study.each(knees, &studied, |record| {
                        if super::signals::interrupt_pending() {
                            // The interrupt ends the process as the write
                            // is undone: say now how far it got.
                            super::say(&format!(
                                "interrupted after {} of {total} knees' records; {kept}",
                                done.load(Ordering::Relaxed)
                            ));
                            return Err(std::io::Error::new(
                                std::io::ErrorKind::Interrupted,
                                "interrupted",
                            ));
                        }
                        shard::write_record(w, &record)?;
                        done.fetch_add(1, Ordering::Relaxed);
                        Ok(())
                    })?;
                    w.flush()
                })
            })
        }
        // The report's spreads and sensitivities need every knee's peaks.
        None => {
            let records = counting("knees", total, &done, || study.run(knees, &done));
            report(study.plan(), &records, args.format, &args.out, &provenance)
        }
    }
}

/// The study of the knees `--knees` names, and its provenance (every knee's
/// file and gait data).
fn named(args: &Args) -> Result<(Robustness, Provenance), Failure> {
    let cohort = super::cohort::read(&args.knees, &args.set)?;
    let mut inputs = cohort.files.clone();
    let (claims, provenance) = claims(args.claims.as_ref(), cohort.provenance, &mut inputs)?;
    args.out.check(&inputs)?;
    let edits = provenance.edits.clone();
    let mut study = Robustness::named(
        (&cohort.name, &cohort.source, &cohort.sha256),
        cohort.knees,
        claims,
    )
    .map_err(|e| match (args.claims.is_some(), e) {
        (false, e @ robustness::RobustnessError::Knee { .. }) => Failure::input(format!(
            "{e}\n(the built-in claims are the published study's: give --claims FILE for knees with other conditions)"
        )),
        (_, e) => Failure::from(e),
    })?;
    let sha256 = study.plan().scenario_sha256.clone();
    study.record_origin(&sha256, &edits);
    Ok((study, provenance))
}

/// The claims `--claims` names (an input of the run), or the published
/// study's, built in; the provenance with them.
pub fn claims(
    path: Option<&PathBuf>,
    provenance: Provenance,
    inputs: &mut Vec<PathBuf>,
) -> Result<(ClaimSet, Provenance), Failure> {
    Ok(match path {
        Some(path) => {
            inputs.push(path.clone());
            let text = read(path, "the claims")?;
            let claims = ClaimSet::load(path)?;
            (
                claims,
                provenance.with_input("claims", &path.display().to_string(), &text),
            )
        }
        None => {
            let claims = ClaimSet::paper();
            let source = claims.file.clone();
            let text = robustness::claims::PAPER_TEXT.as_bytes();
            (claims, provenance.with_input("claims", &source, text))
        }
    })
}

/// The knees sampled about `scenario`; where the built-in claims do not
/// fit its conditions, the error says to give `--claims`.
pub fn sampled(
    scenario: kneesim::scenario::Scenario,
    claims: ClaimSet,
    samples: usize,
    seed: u64,
    own_claims: bool,
) -> Result<Robustness, Failure> {
    Robustness::new(scenario, claims, samples, seed).map_err(|e| match (own_claims, e) {
        (false, robustness::RobustnessError::Input(e)) => Failure::input(format!(
            "{e}\n(the built-in claims are the published study's: give --claims FILE for a scenario with other conditions)"
        )),
        (_, e) => Failure::from(e),
    })
}

/// A file's bytes, for its fingerprint.
fn read(path: &PathBuf, what: &str) -> Result<Vec<u8>, Failure> {
    std::fs::read(path)
        .map_err(|e| Failure::input(format!("{}: cannot read {what}: {e}", path.display())))
}

fn run_merge(args: &MergeArgs) -> Outcome {
    args.out.check(&args.files)?;
    let mut texts = Vec::new();
    let mut shards = Vec::new();
    for path in &args.files {
        let file = path.display().to_string();
        let bytes = read(path, "the shard")?;
        let text = String::from_utf8(bytes)
            .map_err(|_| Failure::input(format!("{file}: not a shard (not UTF-8 text)")))?;
        shards.push(shard::read(&file, &text)?);
        texts.push((file, text));
    }
    let (plan, records) = shard::merge(shards)?;
    let mut provenance = Provenance {
        kneesim: provenance::version(),
        command: command_line(),
        scenario_name: plan.scenario.clone(),
        scenario: Source {
            source: plan.source.clone(),
            sha256: plan.scenario_sha256.clone(),
        },
        gait: None,
        edits: plan.edits.clone(),
        inputs: Vec::new(),
    };
    for (file, text) in &texts {
        provenance = provenance.with_input("shard", file, text.as_bytes());
    }
    // Named knees: each knee's file and gait data, by the hashes its shard
    // recorded.
    for knee in &plan.knees {
        provenance.inputs.push((
            format!("knee {}", knee.label),
            Source {
                source: knee.file.clone(),
                sha256: knee.sha256.clone(),
            },
        ));
        provenance.inputs.push((
            format!("gait of knee {}", knee.label),
            Source {
                source: knee.gait.clone(),
                sha256: knee.gait_sha256.clone(),
            },
        ));
    }
    report(&plan, &records, args.format, &args.out, &provenance)
}

fn report(
    plan: &Plan,
    records: &[KneeRecord],
    format: Format,
    out: &OutArgs,
    provenance: &Provenance,
) -> Outcome {
    let analysis = robustness::analyse(plan, records);
    let named = plan.is_named();
    match format {
        Format::Table => out.text(provenance, |w| {
            let text = if named {
                robustness::cohort_report::table(&analysis)
            } else {
                robustness::report::table(&analysis)
            };
            write!(w, "{text}")
        }),
        Format::Json => out.json(
            provenance,
            if named {
                robustness::cohort_report::to_json(&analysis)
            } else {
                robustness::report::to_json(&analysis)
            },
        ),
    }
}
