//! `kneesim scenarios`: the scenarios built into the binary, a line each.

use kneesim::scenario::BUILTINS;

use super::{Outcome, emit};

#[derive(clap::Args)]
pub struct Args {}

pub fn run(_: &Args) -> Outcome {
    let width = BUILTINS.iter().map(|b| b.name.len()).max().unwrap_or(0);
    emit(None, |w| {
        writeln!(
            w,
            "Built-in scenarios (`--scenario NAME`; the first is the default):"
        )?;
        for b in BUILTINS {
            writeln!(w, "  {:width$}  {} ({})", b.name, b.summary, b.file)?;
        }
        Ok(())
    })
}
