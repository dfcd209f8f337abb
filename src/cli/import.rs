//! `kneesim import`: a gait file made from the tables an inverse-dynamics
//! pipeline wrote (OpenSim `.mot`/`.sto`, or CSV) and a mapping that says
//! which columns make what (docs/own-data.md).

use std::collections::BTreeMap;
use std::path::PathBuf;

use kneesim::import::{self, Mapping, Options, Table};
use kneesim::output::Destination;
use kneesim::provenance::{self, sha256_hex};
use kneesim::scenario::checks::read_input;

use super::{Failure, Outcome, command_line, emit, say};

const EXAMPLE: &str = "\
Example: one stride of OpenSim results, with the shipped Rajagopal 2015 mapping, into a
knee-loads gait file; then a scenario that uses it (docs/own-data.md walks through it):

  kneesim import --mapping rajagopal2015 \\
      --table ik=subject01_ik.mot --table id=subject01_id.sto \\
      --table jr=subject01_JointReaction_ReactionLoads.sto --table grf=subject01_grf.mot \\
      --out my-gait.csv
  kneesim scenarios --copy paper --gait my-gait.csv --mass-kg 72 --out my-knee.toml
  kneesim study --scenario my-knee.toml

The shipped mappings (scenarios/mappings/): rajagopal2015, gait2392. Your own is a TOML file
of [tables], [columns.GAIT_COLUMN] (table, sum = { COLUMN = WEIGHT, … }, offset, unit,
about-mm) and [cycle] (heel-strikes-s = [START, END], or contact = { table, column,
threshold }). Warnings report what the self-checks found, with their numbers.";

#[derive(clap::Args)]
#[command(after_long_help = EXAMPLE)]
pub struct Args {
    /// The mapping: a TOML file, or a shipped mapping's name (rajagopal2015, gait2392).
    #[arg(long, value_name = "FILE|NAME")]
    pub mapping: String,
    /// A table the mapping reads, by the name the mapping gives it
    /// (repeatable): an OpenSim .mot or .sto file, or CSV.
    #[arg(long = "table", value_name = "NAME=FILE", required = true)]
    pub tables: Vec<String>,
    /// Samples in the cycle, from one heel strike to the next (both included).
    #[arg(long, value_name = "N", default_value_t = import::DEFAULT_SAMPLES as u64,
          value_parser = clap::value_parser!(u64).range(3..=100_000))]
    pub samples: u64,
    /// The heel strikes' times (s), instead of the mapping's [cycle].
    #[arg(long, value_name = "START,END")]
    pub heel_strikes: Option<String>,
    /// With a contact column: the cycle that starts first at or after this time (s).
    #[arg(long, value_name = "SECONDS")]
    pub after: Option<f64>,
    /// Write the gait file here (atomically), instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Replace the --out file if it exists.
    #[arg(long, requires = "out")]
    pub force: bool,
}

pub fn run(args: &Args) -> Outcome {
    let mut inputs = Vec::new();
    let (mapping_file, mapping_text) = match import::mapping::builtin_mapping(&args.mapping) {
        Some((file, text)) if !std::path::Path::new(&args.mapping).exists() => {
            (file, text.to_string())
        }
        _ => {
            let path = PathBuf::from(&args.mapping);
            let read = read_input(&path, "the mapping")?;
            inputs.push(path);
            read
        }
    };
    let mut tables = BTreeMap::new();
    let mut shown = Vec::new();
    for given in &args.tables {
        let (name, file) = given
            .split_once('=')
            .ok_or_else(|| Failure::input(format!("--table {given:?}: expected NAME=FILE")))?;
        let path = PathBuf::from(file);
        let (file, text) = read_input(&path, &format!("the table {name}"))?;
        let table = Table::parse(&file, &text)?;
        shown.push((name.to_string(), file, table.sha256.clone()));
        if tables.insert(name.to_string(), table).is_some() {
            return Err(Failure::input(format!("--table {name}=…: given twice")));
        }
        inputs.push(path);
    }
    let mapping = Mapping::parse(&mapping_file, &mapping_text, &tables)?;
    for name in tables.keys() {
        if !mapping.tables.iter().any(|t| &t.name == name) {
            return Err(Failure::input(format!(
                "--table {name}=…: the mapping {mapping_file} reads no table {name:?} (it reads: {})",
                mapping
                    .tables
                    .iter()
                    .map(|t| t.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
    }
    let destination = args.out.as_ref().map(|p| Destination::new(p, args.force));
    if let Some(d) = &destination {
        d.check(&inputs)?;
    }
    let mut comments = vec![
        format!("# {}", provenance::version()),
        format!("# command: {}", command_line()),
        format!(
            "# mapping: {mapping_file} (sha256 {})",
            sha256_hex(mapping_text.as_bytes())
        ),
    ];
    for (name, file, sha) in &shown {
        comments.push(format!("# table {name}: {file} (sha256 {sha})"));
    }
    let heel_strikes = args
        .heel_strikes
        .as_deref()
        .map(parse_heel_strikes)
        .transpose()?;
    if let Some(after) = args.after
        && !after.is_finite()
    {
        return Err(Failure::input(format!(
            "--after {after}: expected a time in seconds"
        )));
    }
    let options = Options {
        samples: Some(args.samples as usize),
        heel_strikes,
        after: args.after,
        comments: Vec::new(),
    };
    let output = args.out.as_ref().map_or_else(
        || "the imported gait data".to_string(),
        |p| p.display().to_string(),
    );
    let imported = import::import(&mapping, &tables, &options, &output)?;
    let events = imported.events;
    comments.push(format!(
        "# one cycle: heel strikes at {} s and {} s, toe-off {}; {} samples, linearly interpolated",
        seconds(events.heel_strikes[0]),
        seconds(events.heel_strikes[1]),
        match (events.toe_off, imported.cycle.toe_off_pct) {
            (Some(t), Some(pct)) => format!("at {} s (marked TOR at {pct}%)", seconds(t)),
            _ => "not found".to_string(),
        },
        args.samples
    ));
    comments.push(format!(
        "# {}: SI units (deg, N, N·m, m); event HCR = heel contact, TOR = toe-off",
        imported.cycle.format.name()
    ));
    emit(destination.as_ref(), |w| {
        for line in &comments {
            writeln!(w, "{}", kneesim::provenance::one_line(line))?;
        }
        write!(w, "{}", imported.text)
    })?;
    for w in &imported.warnings {
        say(&format!("warning: {w}"));
    }
    say(&format!(
        "imported {} samples in the {} to {output}",
        imported.cycle.len(),
        imported.cycle.format.name()
    ));
    Ok(())
}

/// A time (s) as a person reads it: to 6 significant digits.
fn seconds(t: f64) -> String {
    kneesim::report::format_number(kneesim::report::round_significant(t, 6))
}

fn parse_heel_strikes(text: &str) -> Result<[f64; 2], Failure> {
    let bad = || {
        Failure::input(format!(
            "--heel-strikes {text:?}: expected START,END in s, START before END"
        ))
    };
    let (a, b) = text.split_once(',').ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if a.is_finite() && b.is_finite() && a < b {
        Ok([a, b])
    } else {
        Err(bad())
    }
}
