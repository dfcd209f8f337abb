//! `kneesim import`: a gait file made from the tables an inverse-dynamics
//! pipeline wrote (OpenSim `.mot`/`.sto`, or CSV) and a mapping that says
//! which columns make what (docs/own-data.md).

use std::collections::BTreeMap;
use std::path::PathBuf;

use kneesim::checks::read_input;
use kneesim::import::{self, Mapping, Options, Table};
use kneesim::output::Destination;
use kneesim::provenance::{self, sha256_hex};

use super::{Failure, Outcome, command_line, emit, say};

const EXAMPLE: &str = "\
Example: OpenSim's gait2392 example trial (subject01 walk1, on a treadmill), its tables
written by `kneesim opensim`, into a knee-loads gait file; then a scenario that uses it and
the study (docs/own-data.md walks through it):

  kneesim opensim --model subject01_simbody.osim --ik subject01_walk1_ik.mot \\
      --external-loads subject01_walk1_grf.xml --out tables/
  kneesim import --mapping gait2392 \\
      --table ik=subject01_walk1_ik.mot --table grf=subject01_walk1_grf.mot \\
      --table id=tables/id.sto --table jr=tables/jr.sto \\
      --table knee=tables/knee.sto --table ankle=tables/ankle.sto --table heel=tables/heel.sto \\
      --treadmill --out my-gait.csv
  kneesim scenarios --copy physiological --gait my-gait.csv --mass-kg 72.6 --out my-knee.toml
  kneesim study --scenario my-knee.toml

The shipped mappings (scenarios/mappings/): rajagopal2015, gait2392; each takes the knee's
load from the JointReaction table, its moment moved to the knee joint centre, and compares
it with the Inverse Dynamics moment. Your own is a TOML file of [tables] (what, optional),
[columns.GAIT_COLUMN] (table, sum = { COLUMN = WEIGHT, … }, offset, unit, about-mm or
about-columns and knee-centre-mm), [compare.GAIT_COLUMN] (the same, and a note) and [cycle]
(heel-strikes-s = [START, END], or contact = { table, column, threshold }). Warnings report
what the self-checks found, with their numbers; notes what the comparisons found.";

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
    /// Toe-off's time (s), instead of where the contact column falls back.
    #[arg(long, value_name = "SECONDS")]
    pub toe_off: Option<f64>,
    /// With a contact column: the cycle that starts first at or after this time (s).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub after: Option<f64>,
    /// The contact column's label (the right foot's vertical ground force),
    /// instead of the mapping's.
    #[arg(long, value_name = "LABEL")]
    pub contact_column: Option<String>,
    /// The trial is on a treadmill: the self-checks expect the flat foot to
    /// move steadily with the belt (at SPEED m/s, or at the speed the ankle
    /// shows), not to stand still in the lab.
    #[arg(long, value_name = "SPEED")]
    #[allow(clippy::option_option)]
    pub treadmill: Option<Option<f64>>,
    /// Write the gait file here (atomically), instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Replace the --out file if it exists.
    #[arg(long, requires = "out")]
    pub force: bool,
}

pub fn run(args: &Args) -> Outcome {
    let mut inputs = Vec::new();
    let builtin = import::mapping::builtin_mapping(&args.mapping);
    let (mapping_file, mapping_text) = match builtin {
        Some((file, text)) if !std::path::Path::new(&args.mapping).exists() => {
            (file, text.to_string())
        }
        _ if !std::path::Path::new(&args.mapping).exists() => {
            return Err(Failure::input(format!(
                "--mapping {}: no such file, nor the name of a shipped mapping ({})",
                args.mapping,
                import::mapping::BUILTIN_MAPPINGS
                    .iter()
                    .map(|(n, _, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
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
    let heel_strikes = args
        .heel_strikes
        .as_deref()
        .map(parse_heel_strikes)
        .transpose()?;
    for (flag, value) in [("--after", args.after), ("--toe-off", args.toe_off)] {
        if let Some(v) = value
            && !v.is_finite()
        {
            return Err(Failure::input(format!(
                "{flag} {v}: expected a time in seconds"
            )));
        }
    }
    if heel_strikes.is_some() && args.after.is_some() {
        return Err(Failure::input(
            "--after picks the cycle where the contact column finds it; with --heel-strikes the \
             cycle is given: leave one out",
        ));
    }
    if let (Some([start, end]), Some(toe_off)) = (heel_strikes, args.toe_off)
        && !(start < toe_off && toe_off < end)
    {
        return Err(Failure::input(format!(
            "--toe-off {toe_off}: expected a time between the heel strikes, {start} s and {end} s"
        )));
    }
    if let Some(Some(speed)) = args.treadmill
        && !(speed.is_finite() && (0.1..=10.0).contains(&speed))
    {
        return Err(Failure::input(format!(
            "--treadmill {speed}: expected the belt's speed in m/s, from 0.1 to 10"
        )));
    }
    let given = import::mapping::CycleGiven {
        contact_column: args.contact_column.as_deref(),
        heel_strikes: heel_strikes.is_some(),
    };
    let mapping = Mapping::parse(&mapping_file, &mapping_text, &tables, given)?;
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
    let options = Options {
        samples: Some(args.samples as usize),
        cycle: import::cycle::Given {
            heel_strikes,
            toe_off: args.toe_off,
            after: args.after,
        },
        ground: match args.treadmill {
            None => import::checks::Ground::Still,
            Some(belt_m_s) => import::checks::Ground::Treadmill { belt_m_s },
        },
        comments: Vec::new(),
    };
    let output = args.out.as_ref().map_or_else(
        || "the imported gait data".to_string(),
        |p| p.display().to_string(),
    );
    let imported = import::import(&mapping, &tables, &options, &output)?;
    let events = imported.events;
    comments.push(format!(
        "# one cycle: heel strikes at {} s and {} s ({}), toe-off {}; {} samples, linearly interpolated",
        seconds(events.heel_strikes[0]),
        seconds(events.heel_strikes[1]),
        imported.cut_by,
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
            writeln!(w, "{}", kneesim::format::one_line(line))?;
        }
        write!(w, "{}", imported.text)
    })?;
    for n in &imported.notes {
        say(&format!("note: {n}"));
    }
    for w in &imported.warnings {
        say(&format!("warning: {w}"));
    }
    say(&format!(
        "imported {} samples in the {} to {}",
        imported.cycle.len(),
        imported.cycle.format.name(),
        args.out.as_ref().map_or_else(
            || "standard output".to_string(),
            |p| p.display().to_string()
        )
    ));
    Ok(())
}

/// A time (s) as a person reads it: to 6 significant digits.
fn seconds(t: f64) -> String {
    kneesim::format::format_number(kneesim::format::round_significant(t, 6))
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
