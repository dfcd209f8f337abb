//! `kneesim solve`: one condition over the gait cycle, every sample's outputs.

use std::path::PathBuf;

use clap::ValueEnum;
use kneesim::report;
use kneesim::study::{ActivationRule, Condition};

use super::{
    Outcome, ScenarioArg, emit, open_scenario, print_warnings, say, summary_line, write_json,
};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// Which of the scenario's conditions to solve.
    #[arg(long, value_name = "NAME", default_value = "healthy")]
    pub condition: String,
    /// A constant hamstring activation on every sample (fraction of MIF),
    /// instead of the condition's activation rule.
    #[arg(long, value_name = "A", value_parser = parse_activation)]
    pub activation: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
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

pub fn run(args: &Args) -> Outcome {
    let (scenario, _) = open_scenario(&args.scenario)?;
    let index = scenario
        .condition_index(&args.condition)
        .map_err(|e| format!("{}: {e}", scenario.source))?;
    let condition = &scenario.conditions[index];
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
    emit(args.out.as_deref(), |w| match args.format {
        Format::Csv => report::write_csv(w, &result.samples),
        Format::Json => write_json(w, &report::to_json(&result.samples)),
    })?;
    print_warnings(&study);
    say(&summary_line(&scenario, result));
    Ok(())
}
