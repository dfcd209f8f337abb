//! The `kneesim` command line.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use kneesim::calibrate::{self, Calibration, Progress, SearchOptions, TargetSet};
use kneesim::report;
use kneesim::scenario::Scenario;
use kneesim::solver::Status;
use kneesim::study::{ActivationRule, Condition, ConditionResult, StudyResult};
use kneesim::summary;
use kneesim::tui::app::{App, PlotKind};
use kneesim::tui::view::Theme;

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
    /// Explore the study in the terminal (the default).
    Tui(TuiArgs),
    /// Draw the interface into a text buffer and print it, after an optional
    /// key sequence (headless).
    Render(RenderArgs),
    /// Solve one condition over the gait cycle and print every sample's results.
    Solve(SolveArgs),
    /// Run every condition of the study and print the peaks of every output.
    Study(StudyArgs),
    /// Fit the scenario's free parameters (its [calibration] table) to target
    /// figures, and write the fitted scenario.
    Calibrate(CalibrateArgs),
}

#[derive(clap::Args, Default)]
struct TuiArgs {
    /// Scenario file (TOML); default: the embedded published study.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Plain-character plot markers, for fonts without Braille.
    #[arg(long)]
    ascii: bool,
}

#[derive(clap::Args)]
struct RenderArgs {
    /// Scenario file (TOML); default: the embedded published study.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// The condition to select.
    #[arg(long, value_name = "NAME")]
    condition: Option<String>,
    /// The plot: att, hamstring, quadriceps, tf, pf or ligaments.
    #[arg(long, value_name = "NAME", default_value = "att")]
    plot: String,
    /// The cursor's sample (1-based).
    #[arg(long, value_name = "N", default_value_t = 1)]
    sample: usize,
    /// The buffer's size.
    #[arg(long, value_name = "WxH", default_value = "80x24", value_parser = parse_size)]
    size: (u16, u16),
    /// Keys to press first: characters, and <Tab>, <S-Tab>, <Left>, <Right>,
    /// <Up>, <Down>, <S-Left>, <S-Right>, <Space>, <Esc>, <C-c>.
    #[arg(long, value_name = "KEYS", default_value = "")]
    keys: String,
    /// Plain-character plot markers.
    #[arg(long)]
    ascii: bool,
}

fn parse_size(s: &str) -> Result<(u16, u16), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WxH, such as 80x24, found {s:?}"))?;
    let parse = |v: &str| {
        v.trim()
            .parse::<u16>()
            .ok()
            .filter(|n| (1..=1000).contains(n))
    };
    match (parse(w), parse(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(format!(
            "expected a width and height from 1 to 1000, such as 80x24, found {s:?}"
        )),
    }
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

#[derive(clap::Args)]
struct CalibrateArgs {
    /// Scenario file (TOML) with a [calibration] table; default: the embedded
    /// published study.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Target file (TOML), such as scenarios/targets/paper-healthy.toml.
    #[arg(long, value_name = "FILE")]
    targets: PathBuf,
    /// Where to write the fitted scenario; default: beside the scenario, named
    /// NAME-calibrated.toml. An existing file is kept unless --force is given.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Replace the output file if it exists.
    #[arg(long)]
    force: bool,
    /// Change a value of the scenario before fitting, such as
    /// `activation.normal.periodic=true` (repeatable; recorded in the output).
    #[arg(long = "set", value_name = "PATH=VALUE")]
    set: Vec<String>,
    /// Seeds the random starting points: the same seed gives the same fit.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Independent starts of the search (the first is the scenario's values).
    #[arg(long, value_name = "N", default_value_t = SearchOptions::default().starts as u64, value_parser = clap::value_parser!(u64).range(1..=1000))]
    starts: u64,
    /// Nelder–Mead iterations per start (each start runs twice).
    #[arg(long, value_name = "N", default_value_t = SearchOptions::default().iterations, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    iterations: u64,
    /// The fitted scenario's `scenario.name`; default: the scenario's.
    #[arg(long, value_name = "NAME")]
    name: Option<String>,
    /// The fitted scenario's `scenario.description`; default: the scenario's,
    /// with what it was fitted to.
    #[arg(long, value_name = "TEXT")]
    description: Option<String>,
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
        Some(Command::Calibrate(args)) => calibrate(&args),
        Some(Command::Render(args)) => render(&args),
        Some(Command::Tui(args)) => tui(&args),
        None => tui(&TuiArgs::default()),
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

fn theme(ascii: bool) -> Theme {
    Theme {
        color: std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty()),
        ascii,
    }
}

fn scenario_dir(path: Option<&PathBuf>) -> Option<PathBuf> {
    path.map(|p| p.parent().map(Path::to_path_buf).unwrap_or_default())
}

fn tui(args: &TuiArgs) -> Result<(), String> {
    let scenario = load_scenario(args.scenario.as_ref())?;
    let app = App::new(scenario, scenario_dir(args.scenario.as_ref()).as_deref());
    let here =
        std::env::current_dir().map_err(|e| format!("cannot find the current folder: {e}"))?;
    kneesim::tui::run(app, theme(args.ascii), &here).map_err(|e| format!("terminal: {e}"))
}

fn render(args: &RenderArgs) -> Result<(), String> {
    let scenario = load_scenario(args.scenario.as_ref())?;
    let plot = PlotKind::from_key(&args.plot).ok_or_else(|| {
        let names: Vec<&str> = PlotKind::ALL.iter().map(|p| p.key()).collect();
        format!(
            "no plot named {:?}: expected one of {}",
            args.plot,
            names.join(", ")
        )
    })?;
    let samples = scenario.gait.len();
    if !(1..=samples).contains(&args.sample) {
        return Err(format!(
            "--sample {}: expected a sample from 1 to {samples}",
            args.sample
        ));
    }
    let condition = match &args.condition {
        None => 0,
        Some(name) => scenario
            .conditions
            .iter()
            .position(|c| &c.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = scenario
                    .conditions
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect();
                format!(
                    "no condition named {name:?}: expected one of {}",
                    names.join(", ")
                )
            })?,
    };
    let keys = kneesim::tui::keymap::parse_keys(&args.keys).map_err(|e| format!("--keys: {e}"))?;
    let mut app = App::new(scenario, scenario_dir(args.scenario.as_ref()).as_deref());
    app.condition = condition;
    app.plot = plot;
    app.cursor = args.sample - 1;
    for key in keys {
        if let Some(action) = kneesim::tui::keymap::action_for(key) {
            kneesim::tui::apply(&mut app, action, None);
        }
    }
    let (w, h) = args.size;
    print!(
        "{}",
        kneesim::tui::render_text(&app, w, h, theme(args.ascii))
    );
    Ok(())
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

fn calibrate(args: &CalibrateArgs) -> Result<(), String> {
    let mut scenario = load_scenario(args.scenario.as_ref())?;
    if !args.set.is_empty() {
        let mut doc = scenario.document();
        for change in &args.set {
            let (path, value) = change
                .split_once('=')
                .ok_or_else(|| format!("--set {change:?}: expected PATH=VALUE"))?;
            let path = path.trim();
            doc.set_value(path, value)
                .and_then(|()| {
                    doc.set_comment(
                        path,
                        &format!("set for this calibration (--set {path}={})", value.trim()),
                    )
                })
                .map_err(|e| format!("--set: {e}"))?;
        }
        scenario = scenario
            .reparse(&doc.to_string())
            .map_err(|e| format!("after --set: {e}"))?;
    }
    let targets = TargetSet::load(&args.targets).map_err(|e| e.to_string())?;
    let out = match &args.out {
        Some(path) => path.clone(),
        None => scenario_dir(args.scenario.as_ref())
            .unwrap_or_default()
            .join(format!("{}-calibrated.toml", scenario.name)),
    };
    if out.exists() && !args.force {
        return Err(format!(
            "{}: exists; give --force to replace it, or --out another file",
            out.display()
        ));
    }
    let calibration = Calibration::new(scenario, targets).map_err(|e| e.to_string())?;
    let options = SearchOptions {
        starts: args.starts as usize,
        iterations: args.iterations,
        seed: args.seed,
        ..SearchOptions::default()
    };
    let start = calibration
        .evaluate(&calibration.initial_values())
        .ok_or("the scenario's own values are rejected: see the warnings")?;
    eprintln!(
        "kneesim: calibrating {} free parameters of {} to {} targets of {} ({} starts, seed {})",
        calibration.parameters.len(),
        calibration.scenario().source,
        calibration.targets.targets.len(),
        calibration.targets.file,
        options.starts,
        options.seed
    );
    eprintln!("kneesim: starting cost {:.5}", start.cost);

    let progress = Progress::default();
    let began = std::time::Instant::now();
    let done = std::sync::atomic::AtomicBool::new(false);
    let result = std::thread::scope(|scope| {
        let reporter = scope.spawn(|| report_progress(&progress, &done, began, options.starts));
        let result = calibration.run(&options, &progress);
        done.store(true, std::sync::atomic::Ordering::Relaxed);
        let _ = reporter.join();
        result
    });
    let elapsed = began.elapsed().as_secs_f64();

    let fitted = calibration.rounded(&result.best);
    let evaluation = calibration.evaluate(&fitted).ok_or(
        "the fitted values are rejected by the scenario (a bound outside its valid range?)",
    )?;
    let source = args.targets.display().to_string();
    let mut doc = calibration.fitted_document(&fitted, &source);
    let base = calibration.scenario();
    let name = args.name.clone().unwrap_or_else(|| base.name.clone());
    let description = args.description.clone().unwrap_or_else(|| {
        format!(
            "{}; calibrated to {}",
            base.description, calibration.targets.name
        )
    });
    doc.set_string("scenario.name", &name)
        .map_err(|e| e.to_string())?;
    doc.set_string("scenario.description", &description)
        .map_err(|e| e.to_string())?;
    doc.prepend_comment(&[
        format!(
            "Written by `kneesim calibrate --scenario {}{} --targets {}{} --seed {} --starts {} --iterations {}`:",
            base.source,
            args.set.iter().map(|s| format!(" --set {s}")).collect::<String>(),
            source,
            args.name.as_ref().map(|n| format!(" --name {n}")).unwrap_or_default(),
            options.seed,
            options.starts,
            options.iterations
        ),
        format!(
            "the values commented `calibrated` were fitted to {}; everything else is as in {}.",
            calibration.targets.name, base.source
        ),
        format!(
            "Fit: cost {:.5} (started at {:.5}), {} evaluations.",
            evaluation.cost, start.cost, result.evaluations
        ),
        String::new(),
    ]);

    println!(
        "kneesim calibrate: {} → {} ({} evaluations, {elapsed:.1} s)",
        base.source,
        out.display(),
        result.evaluations
    );
    println!();
    print!("{}", calibrate::fit_table(&calibration, &evaluation));
    println!();
    print!("{}", calibrate::parameter_table(&calibration, &fitted));
    std::fs::write(&out, doc.to_string())
        .map_err(|e| format!("{}: cannot write: {e}", out.display()))?;
    for c in &evaluation.study.conditions {
        eprintln!("{}", summary_line(&evaluation.scenario, c));
    }
    Ok(())
}

/// Prints a progress line to standard error until `done`: every half second
/// on a terminal (rewritten in place), every five seconds otherwise.
fn report_progress(
    progress: &Progress,
    done: &std::sync::atomic::AtomicBool,
    began: std::time::Instant,
    starts: usize,
) {
    use std::io::IsTerminal;
    let terminal = std::io::stderr().is_terminal();
    let every = std::time::Duration::from_millis(if terminal { 500 } else { 5000 });
    let tick = std::time::Duration::from_millis(50);
    let mut last = std::time::Instant::now();
    let line = || {
        format!(
            "kneesim: {} evaluations, best cost {}, {}/{starts} starts done, {:.1} s",
            progress.evaluations(),
            progress
                .best()
                .map_or("-".to_string(), |b| format!("{b:.5}")),
            progress.starts_done(),
            began.elapsed().as_secs_f64()
        )
    };
    while !done.load(std::sync::atomic::Ordering::Relaxed) {
        std::thread::sleep(tick);
        if last.elapsed() >= every {
            last = std::time::Instant::now();
            if terminal {
                eprint!("\r\x1b[2K{}", line());
            } else {
                eprintln!("{}", line());
            }
        }
    }
    if terminal {
        eprintln!("\r\x1b[2K{}", line());
    } else {
        eprintln!("{}", line());
    }
}
