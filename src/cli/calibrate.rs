//! `kneesim calibrate`: fit a scenario's free parameters (its `[calibration]`
//! table) to target figures, and write the fitted scenario.

use std::path::PathBuf;
use std::time::Instant;

use kneesim::calibrate::{
    self, Basins, Calibration, Progress, Provenance, SearchOptions, StartDesign, TargetSet,
    default_output,
};

use super::progress::while_working;
use kneesim::output::Destination;

use super::{
    Failure, Outcome, ScenarioArg, emit, open_scenario, say, scenario_files, summary_line,
};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    /// Target file (TOML), such as scenarios/targets/paper-healthy.toml.
    #[arg(long, value_name = "FILE")]
    pub targets: PathBuf,
    /// Where to write the fitted scenario; default: beside the scenario, named
    /// NAME-calibrated.toml. An existing file is kept unless --force is given.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
    /// Change a value of the scenario before fitting, such as
    /// `activation.normal.periodic=true` (repeatable; recorded in the output).
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// Seeds the random starting points: the same seed gives the same fit.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Independent starts of the search (the first is the scenario's values).
    #[arg(long, value_name = "N", default_value_t = SearchOptions::default().starts as u64, value_parser = clap::value_parser!(u64).range(1..=1000))]
    pub starts: u64,
    /// How the starts after the first are placed in the box: a Latin
    /// hypercube (every parameter's range cut into one stratum per start, each
    /// used once) or uniformly at random.
    #[arg(long, value_name = "DESIGN", value_enum, default_value_t = Design::LatinHypercube)]
    pub start_design: Design,
    /// Nelder–Mead iterations per start (each start runs twice).
    #[arg(long, value_name = "N", default_value_t = SearchOptions::default().iterations, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    pub iterations: u64,
    /// The fitted scenario's `scenario.name`; default: the scenario's.
    #[arg(long, value_name = "NAME")]
    pub name: Option<String>,
    /// The fitted scenario's `scenario.description`; default: the scenario's,
    /// with what it was fitted to.
    #[arg(long, value_name = "TEXT")]
    pub description: Option<String>,
}

/// The command line's names of [`StartDesign`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Design {
    LatinHypercube,
    Uniform,
}

impl From<Design> for StartDesign {
    fn from(design: Design) -> Self {
        match design {
            Design::LatinHypercube => Self::LatinHypercube,
            Design::Uniform => Self::Uniform,
        }
    }
}

pub fn run(args: &Args) -> Outcome {
    let provenance = Provenance {
        sets: args.set.clone(),
        targets: args.targets.display().to_string(),
        name: args.name.clone(),
        description: args.description.clone(),
        seed: args.seed,
        starts: args.starts as usize,
        design: args.start_design.into(),
        iterations: args.iterations,
    };
    let (scenario, _) = open_scenario(&args.scenario)?;
    let mut inputs = scenario_files(&args.scenario, &scenario);
    inputs.push(args.targets.clone());
    let scenario = provenance.apply_sets(scenario).map_err(Failure::input)?;
    let targets = TargetSet::load(&args.targets)?;
    let out = match &args.out {
        Some(path) => path.clone(),
        None => default_output(
            args.scenario.name.as_deref().map(std::path::Path::new),
            &scenario.name,
        ),
    };
    // Before the fit: the output can be written, and replaces no input.
    let destination = Destination::new(&out, args.force);
    destination.check(&inputs)?;
    let calibration = Calibration::new(scenario, targets)?;
    let options = SearchOptions {
        starts: provenance.starts,
        design: provenance.design,
        iterations: args.iterations,
        seed: args.seed,
        ..SearchOptions::default()
    };
    let start = calibration
        .evaluate(&calibration.initial_values())
        .ok_or_else(|| {
            Failure::input("the scenario's own values are rejected: see the warnings")
        })?;
    say(&format!(
        "calibrating {} free parameters of {} to {} targets of {} ({} starts, seed {})",
        calibration.parameters.len(),
        calibration.scenario().source,
        calibration.targets.targets.len(),
        calibration.targets.file,
        options.starts,
        options.seed
    ));
    say(&format!("starting cost {:.5}", start.cost));

    let progress = Progress::default();
    let began = Instant::now();
    let line = || {
        format!(
            "{} evaluations, best cost {}, {}/{} starts done, {:.1} s",
            progress.evaluations(),
            progress
                .best()
                .map_or("-".to_string(), |b| format!("{b:.5}")),
            progress.starts_done(),
            options.starts,
            began.elapsed().as_secs_f64()
        )
    };
    let result = while_working(line, || calibration.run(&options, &progress));
    let elapsed = began.elapsed().as_secs_f64();

    let fitted = calibration.rounded(&result.best);
    let evaluation = calibration.evaluate(&fitted).ok_or_else(|| {
        Failure::input(
            "the fitted values are rejected by the scenario (a bound outside its valid range?)",
        )
    })?;
    let basins = calibrate::basins(&calibration, &result);
    let recorded = Basins {
        near_best: calibrate::near_best(&result),
        starts: result.starts.len(),
        distinct: basins.len(),
    };
    let doc = provenance
        .fitted_scenario(
            &calibration,
            &evaluation,
            start.cost,
            result.evaluations,
            &recorded,
        )
        .map_err(Failure::work)?;
    // The fitted file first: a reader that stops early loses no work.
    emit(Some(&destination), |w| write!(w, "{doc}"))?;
    emit(None, |w| {
        writeln!(
            w,
            "kneesim calibrate: {} → {} ({} evaluations, {elapsed:.1} s)\n",
            calibration.scenario().source,
            out.display(),
            result.evaluations
        )?;
        writeln!(w, "{}", calibrate::fit_table(&calibration, &evaluation))?;
        writeln!(w, "{}", calibrate::parameter_table(&calibration, &fitted))?;
        write!(
            w,
            "{}",
            calibrate::basin_table(&basins, &result, calibration.targets.targets.len())
        )
    })?;
    // The statuses of the fitted knee, under the name it is written with.
    let mut fitted_knee = evaluation.scenario.clone();
    if let Some(name) = &args.name {
        fitted_knee.name.clone_from(name);
    }
    for c in &evaluation.study.conditions {
        say(&summary_line(&fitted_knee, c));
    }
    Ok(())
}
