//! The `kneesim` command line: arguments and dispatch. Each command lives in
//! its own module under `cli/`.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "kneesim",
    version,
    about = "A 2D knee model of ACL deficiency and hamstring compensation over a walking cycle",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    /// With no command: the interface, with these options.
    #[command(flatten)]
    interface: cli::interactive::Args,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Explore the study in the terminal (the default).
    Tui(cli::interactive::Args),
    /// Draw the interface into a text buffer and print it, after an optional
    /// key sequence (headless).
    Render(cli::render::Args),
    /// Draw a figure: an output over the gait cycle, a published figure
    /// redrawn, the trade-off, a sweep or a tornado; SVG for a paper, PNG
    /// for a slide, its provenance inside it.
    Plot(cli::plot::Args),
    /// Solve one condition over the gait cycle and print every sample's results.
    Solve(cli::solve::Args),
    /// Run every condition of the study and print the peaks of every output.
    Study(cli::study::Args),
    /// Fit the scenario's free parameters (its [calibration] table) to target
    /// figures, and write the fitted scenario.
    Calibrate(cli::calibrate::Args),
    /// Make a gait file from an inverse-dynamics pipeline's tables (OpenSim
    /// .mot/.sto, or CSV) and a mapping of their columns.
    Import(cli::import::Args),
    /// Write the tables `import` reads with OpenSim's own tools (Inverse
    /// Dynamics, JointReaction, PointKinematics), from a model, an IK motion
    /// and a trial's ExternalLoads, through OpenSim's Python package.
    Opensim(cli::opensim::Args),
    /// List the scenarios built into the binary.
    Scenarios(cli::scenarios::Args),
    /// Run the study at every point of a grid of scenario numbers.
    Sweep(cli::sweep::Args),
    /// Run the study on many knees sampled within the scenario's bounds, and
    /// report which of its conclusions hold for them.
    Robustness(cli::robustness::Args),
}

fn main() -> ExitCode {
    cli::signals::file_size_limit_is_an_error();
    let args = Cli::parse();
    let outcome = match args.command {
        None => cli::interactive::run(&args.interface),
        Some(Command::Tui(args)) => cli::interactive::run(&args),
        Some(Command::Render(args)) => cli::render::run(&args),
        Some(Command::Plot(args)) => cli::plot::run(&args),
        Some(Command::Solve(args)) => cli::solve::run(&args),
        Some(Command::Study(args)) => cli::study::run(&args),
        Some(Command::Calibrate(args)) => cli::calibrate::run(&args),
        Some(Command::Import(args)) => cli::import::run(&args),
        Some(Command::Opensim(args)) => cli::opensim::run(&args),
        Some(Command::Scenarios(args)) => cli::scenarios::run(&args),
        Some(Command::Sweep(args)) => cli::sweep::run(&args),
        Some(Command::Robustness(args)) => cli::robustness::run(&args),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that stopped early (`| head`) took what it wanted.
        Err(failure) if failure.is_closed_pipe() => ExitCode::SUCCESS,
        Err(failure) => {
            cli::say(&failure.to_string());
            ExitCode::from(failure.status())
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// clap's own checks of every command and argument (no two arguments of
    /// a command share a name, …), which otherwise only fire when run.
    #[test]
    fn the_command_line_is_well_formed() {
        super::Cli::command().debug_assert();
    }
}
