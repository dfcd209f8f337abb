//! The `kneesim` command line.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use kneesim::report;
use kneesim::scenario::Scenario;
use kneesim::solver::Status;
use kneesim::study::{ActivationRule, Condition, ConditionResult, StudyResult};
use kneesim::summary;

#[derive(Parser)]
#[command(
    name = "kneesim",
    version,
    about = "A 2D knee model of ACL deficiency and hamstring compensation over a walking cycle"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Solve one condition over the gait cycle and print every sample's results.
    Solve(SolveArgs),
    /// Run every condition of the study and print the peaks of every output.
    Study(StudyArgs),
}

#[derive(clap::Args)]
struct SolveArgs {
    /// Scenario file (TOML); default: the embedded published study.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Which of the scenario's conditions to solve.
    #[arg(long, value_name = "NAME", default_value = "healthy")]
    condition: String,
    /// A constant hamstring activation on every sample (fraction of MIF),
    /// instead of the condition's activation rule.
    #[arg(long, value_name = "A", value_parser = parse_activation)]
    activation: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SampleFormat::Csv)]
    format: SampleFormat,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(clap::Args)]
struct StudyArgs {
    /// Scenario file (TOML); default: the embedded published study.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = StudyFormat::Table)]
    format: StudyFormat,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum SampleFormat {
    Csv,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum StudyFormat {
    /// Aligned text for a terminal.
    Table,
    Csv,
    Json,
}

fn parse_activation(s: &str) -> Result<f64, String> {
    let a: f64 = s
        .parse()
        .map_err(|_| format!("expected a number, found {s:?}"))?;
    if a.is_finite() && (0.0..=10.0).contains(&a) {
        Ok(a)
    } else {
        Err(format!(
            "expected an activation from 0 to 10 (fraction of MIF), found {s}"
        ))
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Solve(args)) => solve(&args),
        Some(Command::Study(args)) => study(&args),
        None => {
            use clap::CommandFactory;
            let _ = Cli::command().print_help();
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("kneesim: {message}");
            ExitCode::FAILURE
        }
    }
}

fn load_scenario(path: Option<&PathBuf>) -> Result<Scenario, String> {
    let scenario = match path {
        Some(p) => Scenario::load(p).map_err(|e| e.to_string())?,
        None => Scenario::embedded(),
    };
    for w in &scenario.warnings {
        eprintln!("kneesim: warning: {w}");
    }
    Ok(scenario)
}

/// Writes to the file, or to standard output; a reader that stops early
/// (`| head`) is not an error.
fn emit(
    out: Option<&PathBuf>,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), String> {
    let result = match out {
        Some(path) => std::fs::File::create(path).and_then(|f| {
            let mut w = std::io::BufWriter::new(f);
            write(&mut w)?;
            w.flush()
        }),
        None => {
            let mut w = std::io::stdout().lock();
            write(&mut w).and_then(|()| w.flush())
        }
    };
    match result {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(match out {
            Some(path) => format!("{}: cannot write: {e}", path.display()),
            None => format!("cannot write the results: {e}"),
        }),
    }
}

fn write_json(w: &mut dyn Write, value: &serde_json::Value) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(value).expect("JSON values always serialise");
    writeln!(w, "{text}")
}

fn print_warnings(study: &StudyResult) {
    for w in &study.warnings {
        eprintln!("kneesim: warning: {w}");
    }
}

fn solve(args: &SolveArgs) -> Result<(), String> {
    let scenario = load_scenario(args.scenario.as_ref())?;
    let Some(condition) = scenario.condition(&args.condition) else {
        let names: Vec<&str> = scenario
            .conditions
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        return Err(format!(
            "{}: no condition named {:?}: expected one of {}",
            scenario.source,
            args.condition,
            names.join(", ")
        ));
    };
    let study = match args.activation {
        // The condition's knee at a constant activation: no references needed.
        Some(a) => scenario.run_conditions(&[Condition {
            rule: ActivationRule::Constant(a),
            ..condition.clone()
        }]),
        None => scenario.run_study(),
    };
    let result = study
        .condition(&condition.name)
        .expect("the condition was run");
    emit(args.out.as_ref(), |w| match args.format {
        SampleFormat::Csv => report::write_csv(w, &result.samples),
        SampleFormat::Json => write_json(w, &report::to_json(&result.samples)),
    })?;
    print_warnings(&study);
    eprintln!("{}", summary_line(&scenario, result));
    Ok(())
}

fn study(args: &StudyArgs) -> Result<(), String> {
    let scenario = load_scenario(args.scenario.as_ref())?;
    let study = scenario.run_study();
    let summaries = summary::summarise(&study);
    emit(args.out.as_ref(), |w| match args.format {
        StudyFormat::Table => {
            writeln!(w, "kneesim study: {} ({})", scenario.name, scenario.source)?;
            writeln!(w)?;
            write!(w, "{}", summary::table(&summaries))
        }
        StudyFormat::Csv => summary::write_csv(w, &summaries),
        StudyFormat::Json => write_json(w, &summary::to_json(&summaries)),
    })?;
    print_warnings(&study);
    for c in &study.conditions {
        eprintln!("{}", summary_line(&scenario, c));
    }
    Ok(())
}

/// One line for the terminal: counts, and each infeasible sample with why.
fn summary_line(scenario: &Scenario, result: &ConditionResult) -> String {
    let mut line = format!(
        "kneesim: {} / {}: {} solved, {} infeasible, {} unreachable",
        scenario.name,
        result.name,
        result.count(Status::Solved),
        result.count(Status::Infeasible),
        result.count(Status::Unreachable),
    );
    let infeasible: Vec<String> = result
        .samples
        .iter()
        .filter(|s| s.status == Status::Infeasible)
        .map(|s| match s.infeasibility {
            Some(why) => format!("{}% ({why})", s.pct),
            None => format!("{}%", s.pct),
        })
        .collect();
    if !infeasible.is_empty() {
        line += &format!(" — infeasible at {}", infeasible.join(", "));
    }
    line
}
