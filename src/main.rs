//! The `kneesim` command line.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use kneesim::ligament::LigamentSet;
use kneesim::report;
use kneesim::scenario::Scenario;
use kneesim::solver::{CycleSolution, Status, solve_cycle};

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
    /// Solve one gait cycle of one knee and print every sample's results.
    Solve(SolveArgs),
}

#[derive(clap::Args)]
struct SolveArgs {
    /// Scenario file (TOML); default: the embedded published study.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Which knee to solve.
    #[arg(long, value_enum, default_value_t = Condition::Healthy)]
    condition: Condition,
    /// A constant hamstring activation on every sample (fraction of MIF),
    /// instead of the scenario's normal activation.
    #[arg(long, value_name = "A", value_parser = parse_activation)]
    activation: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    format: Format,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Condition {
    /// The intact knee.
    Healthy,
    /// The ACL-deficient knee (both ACL bundles removed).
    Acld,
}

impl Condition {
    fn name(self) -> &'static str {
        match self {
            Condition::Healthy => "healthy",
            Condition::Acld => "acld",
        }
    }

    fn cut(self) -> LigamentSet {
        match self {
            Condition::Healthy => LigamentSet::EMPTY,
            Condition::Acld => LigamentSet::ACL,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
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

fn solve(args: &SolveArgs) -> Result<(), String> {
    let scenario = load_scenario(args.scenario.as_ref())?;
    let loads = scenario.loads();
    let activations = match args.activation {
        Some(a) => vec![a; loads.len()],
        None => scenario.normal_activations(),
    };
    let cycle = solve_cycle(&scenario.model, &loads, &activations, args.condition.cut());

    let mut out: Box<dyn Write> = match &args.out {
        Some(path) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(path)
                .map_err(|e| format!("{}: cannot write: {e}", path.display()))?,
        )),
        None => Box::new(std::io::stdout().lock()),
    };
    let written = match args.format {
        Format::Csv => report::write_csv(&mut out, &cycle.samples),
        Format::Json => {
            let text = serde_json::to_string_pretty(&report::to_json(&cycle.samples))
                .expect("JSON values always serialise");
            writeln!(out, "{text}")
        }
    };
    match written.and_then(|()| out.flush()) {
        Ok(()) => {}
        // A reader that stops early (`| head`) is not an error.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => return Ok(()),
        Err(e) => {
            return Err(match &args.out {
                Some(path) => format!("{}: cannot write: {e}", path.display()),
                None => format!("cannot write the results: {e}"),
            });
        }
    }
    eprintln!("{}", summary(args.condition.name(), &scenario, &cycle));
    Ok(())
}

/// One line for the terminal: counts, and each infeasible sample with why.
fn summary(condition: &str, scenario: &Scenario, cycle: &CycleSolution) -> String {
    let mut line = format!(
        "kneesim: {} / {condition}: {} solved, {} infeasible",
        scenario.name,
        cycle.count(Status::Solved),
        cycle.count(Status::Infeasible),
    );
    let infeasible: Vec<String> = cycle
        .samples
        .iter()
        .filter_map(|s| s.infeasibility.map(|why| format!("{}% ({why})", s.pct)))
        .collect();
    if !infeasible.is_empty() {
        line += &format!(" — infeasible at {}", infeasible.join(", "));
    }
    let inside: Vec<String> = cycle
        .samples
        .iter()
        .filter(|s| s.insertion_inside_circle)
        .map(|s| format!("{}%", s.pct))
        .collect();
    if !inside.is_empty() {
        line += &format!(
            "\nkneesim: warning: a hamstring insertion lies inside the action circle at {} (its line of action is not physical there)",
            inside.join(", ")
        );
    }
    line
}
