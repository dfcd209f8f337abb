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
    /// Also write each distinct fit the starts found (the basin table's
    /// rows) into this folder, as NAME-fit-K.toml, its header giving its
    /// cost, the targets it meets and its distance from the best fit (the
    /// folder is made if it is not there; an existing file is kept unless
    /// --force).
    #[arg(long, value_name = "DIR")]
    pub keep_fits: Option<PathBuf>,
    /// With --keep-fits: only the fits whose cost is within this many per
    /// cent of the best's.
    #[arg(long, value_name = "PCT", requires = "keep_fits", value_parser = parse_percent)]
    pub keep_within: Option<f64>,
}

fn parse_percent(s: &str) -> Result<f64, String> {
    match s.trim().trim_end_matches('%').parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!(
            "expected a percentage of 0 or more, such as 5, found {s:?}"
        )),
    }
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
    // Before the fit: the output can be written, and replaces no input; the
    // folder for the kept fits is one, or can be made.
    let destination = Destination::new(&out, args.force);
    destination.check(&inputs)?;
    if let Some(dir) = &args.keep_fits {
        let parent = dir.parent().filter(|p| !p.as_os_str().is_empty());
        if dir.exists() && !dir.is_dir() {
            return Err(Failure::input(format!(
                "--keep-fits {}: not a folder",
                dir.display()
            )));
        }
        if !dir.exists() && parent.is_some_and(|p| !p.is_dir()) {
            return Err(Failure::input(format!(
                "--keep-fits {}: no folder {} to make it in",
                dir.display(),
                parent.map_or(String::new(), |p| p.display().to_string())
            )));
        }
    }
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
    // The kept fits' files are checked before any file is written.
    let kept = match &args.keep_fits {
        Some(dir) => Some(kept_fits(
            args,
            dir,
            &inputs,
            (&provenance, &calibration),
            (&basins, &recorded),
            (start.cost, result.evaluations),
        )?),
        None => None,
    };
    // The fitted file first: a reader that stops early loses no work.
    emit(Some(&destination), |w| write!(w, "{doc}"))?;
    if let (Some(dir), Some(files)) = (&args.keep_fits, kept) {
        for (_, destination, doc) in &files {
            emit(Some(destination), |w| write!(w, "{doc}"))?;
        }
        let kept: Vec<String> = files
            .iter()
            .map(|(p, ..)| p.display().to_string())
            .collect();
        say(&format!(
            "kept {} of {} distinct fits in {}: {}",
            kept.len(),
            basins.len(),
            dir.display(),
            kept.join(", ")
        ));
    }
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

/// A kept fit's file, where it goes and what it holds.
type KeptFile = (PathBuf, Destination, kneesim::scenario::ScenarioDocument);

/// `--keep-fits DIR`: each distinct fit (within `--keep-within` of the best
/// cost) as a scenario, its destination checked (the folder made).
fn kept_fits(
    args: &Args,
    dir: &std::path::Path,
    inputs: &[PathBuf],
    (provenance, calibration): (&Provenance, &Calibration),
    (basins, recorded): (&[calibrate::Basin], &Basins),
    (start_cost, evaluations): (f64, usize),
) -> Result<Vec<KeptFile>, Failure> {
    let best = basins.first().map_or(0.0, |b| b.cost);
    let within = |b: &&calibrate::Basin| match args.keep_within {
        Some(pct) => b.cost <= best + best.abs() * pct / 100.0,
        None => true,
    };
    let name = provenance.fitted_name(calibration);
    let mut files = Vec::new();
    for (k, basin) in basins.iter().enumerate().filter(|(_, b)| within(b)) {
        let rank = k + 1;
        let values = calibration.rounded(&basin.point);
        let Some(evaluation) = calibration.evaluate(&values) else {
            say(&format!(
                "warning: --keep-fits: fit {rank} is rejected by the scenario once rounded: not kept"
            ));
            continue;
        };
        let kept = calibrate::Kept {
            rank,
            of: basins.len(),
            basin,
            best_cost: best,
        };
        let doc = provenance
            .kept_scenario(
                calibration,
                &evaluation,
                start_cost,
                evaluations,
                recorded,
                kept,
            )
            .map_err(Failure::work)?;
        let path = dir.join(format!("{name}-fit-{rank}.toml"));
        let destination = Destination::new(&path, args.force);
        files.push((path, destination, doc));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::input(format!(
            "--keep-fits {}: cannot make the folder: {e}",
            dir.display()
        ))
    })?;
    for (_, destination, _) in &files {
        destination.check(inputs)?;
    }
    Ok(files)
}
