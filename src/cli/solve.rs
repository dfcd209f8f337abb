//! `kneesim solve`: one condition over the gait cycle, every sample's outputs.

use clap::ValueEnum;
use kneesim::report;
use kneesim::study::{ActivationRule, Condition};

use super::units::UnitArgs;
use super::{
    Failure, OutArgs, Outcome, ScenarioArg, SetArgs, open_for_results, print_warnings, say,
    summary_line,
};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    #[command(flatten)]
    pub set: SetArgs,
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
    #[command(flatten)]
    pub unit: UnitArgs,
    #[command(flatten)]
    pub out: OutArgs,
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
    let (scenario, provenance, inputs) = open_for_results(&args.scenario, &args.set)?;
    args.out.check(&inputs)?;
    let units = args.unit.units(&scenario)?;
    let index = scenario
        .condition_index(&args.condition)
        .map_err(|e| Failure::input(format!("{}: {e}", scenario.source)))?;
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
    match args.format {
        Format::Csv => args.out.text(&provenance, |w| {
            report::write_csv_in(w, &result.samples, units)
        }),
        Format::Json => args
            .out
            .json(&provenance, report::to_json_in(&result.samples, units)),
    }?;
    print_warnings(&study);
    say(&summary_line(&scenario, result));
    Ok(())
}
