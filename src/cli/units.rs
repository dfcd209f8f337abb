//! `--unit`: forces in newtons, or in the subject's body weights.

use clap::ValueEnum;
use kneesim::outputs::Units;
use kneesim::scenario::Scenario;

use super::Failure;

#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub struct UnitArgs {
    /// The unit of every force: N, or bw for body weights of the scenario's
    /// subject (`[subject] mass-kg` × 9.81 m/s²), in `…_bw` columns.
    #[arg(long, value_enum, default_value_t = ForceUnit::N)]
    pub unit: ForceUnit,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum ForceUnit {
    /// Newtons.
    #[default]
    #[value(name = "N", alias = "n")]
    N,
    /// Body weights.
    #[value(name = "bw", alias = "BW")]
    Bw,
}

impl UnitArgs {
    /// The units of results of `scenario`: body weights need its subject.
    pub fn units(&self, scenario: &Scenario) -> Result<Units, Failure> {
        match self.unit {
            ForceUnit::N => Ok(Units::Newtons),
            ForceUnit::Bw => scenario
                .body_weight_n()
                .map(Units::BodyWeights)
                .ok_or_else(|| {
                    Failure::input(format!(
                        "--unit bw: {} gives no subject mass: add `[subject] mass-kg = …` to it",
                        scenario.source
                    ))
                }),
        }
    }
}
