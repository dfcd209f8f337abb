//! `kneesim plot`: an output over the gait cycle as a figure for a paper
//! (SVG) or a slide (PNG), the chosen conditions of a scenario and, with
//! `--compare`, a second knee's; written atomically with its provenance
//! inside it, never over an input (`kneesim::figure`).

use std::path::{Path, PathBuf};

use clap::ValueEnum;
use kneesim::figure::sweeps::{self, TradeOffOutput};
use kneesim::figure::{self, Style};
use kneesim::outputs;
use kneesim::scenario::Scenario;
use kneesim::tradeoff::COSTS;

use super::units::UnitArgs;
use super::{Failure, Outcome, ScenarioArg, SetArgs, emit, open_for_results, print_warnings, say};
use kneesim::output::Destination;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    #[command(flatten)]
    pub set: SetArgs,
    /// A second knee drawn beside the first (each condition with the one of
    /// its name, or the one it was edited from): a TOML file, or a built-in
    /// scenario's name.
    #[arg(long, value_name = "FILE|NAME")]
    pub compare: Option<String>,
    /// The output drawn: a column of `kneesim solve` (att_mm, the default,
    /// hamstring_activation, quadriceps_activation, tf_contact_n,
    /// pf_contact_n, …); with --trade-off, one of its costs
    /// (hamstring_activation, the default, …) or att_taken_back_pct.
    #[arg(long, value_name = "KEY")]
    pub output: Option<String>,
    /// A condition to draw (again for more); default: every one.
    #[arg(long, value_name = "NAME", conflicts_with = "trade_off")]
    pub condition: Vec<String>,
    /// One of the published study's figures, redrawn with the published
    /// healthy-knee values marked: 3 activation, 4 ligaments, 5 att,
    /// 6 hamstrings, 7 tf, 8 pf, 9 quadriceps (by number or name).
    #[arg(long, value_name = "N|NAME", conflicts_with_all = ["output", "trade_off", "sweep"])]
    pub figure: Option<String>,
    /// The published values --figure marks (a calibration target file);
    /// default: the published healthy-knee figures, built in.
    #[arg(long, value_name = "FILE", requires = "figure")]
    pub targets: Option<PathBuf>,
    /// The trade-off of a compensated condition: the peak of --output
    /// against the fraction compensated, 0 to 100 %.
    #[arg(long, value_name = "CONDITION", conflicts_with = "sweep")]
    pub trade_off: Option<String>,
    /// A sweep: the peak of --output of each condition against a scenario
    /// value, PATH=START:STOP:STEP as `kneesim sweep --vary` takes it.
    #[arg(long, value_name = "PATH=START:STOP:STEP", conflicts_with_all = ["compare", "tornado"])]
    pub sweep: Option<String>,
    /// A tornado of a robustness run: Spearman's ρ of one peak
    /// (CONDITION.OUTPUT, such as acld.att_mm) with each parameter, over
    /// knees sampled as `kneesim robustness` samples them.
    #[arg(long, value_name = "CONDITION.OUTPUT", conflicts_with_all = ["compare", "figure", "trade_off", "condition", "output", "unit"])]
    pub tornado: Option<String>,
    /// With --tornado: how many knees (as `kneesim robustness --samples`).
    #[arg(long, value_name = "N", default_value_t = kneesim::robustness::DEFAULT_SAMPLES as u64, value_parser = clap::value_parser!(u64).range(10..=100_000), requires = "tornado")]
    pub samples: u64,
    /// With --tornado: the sampling's seed.
    #[arg(long, value_name = "S", default_value_t = 1, requires = "tornado")]
    pub seed: u64,
    /// With --tornado: the claims file (as `kneesim robustness --claims`).
    #[arg(long, value_name = "FILE", requires = "tornado")]
    pub claims: Option<PathBuf>,
    #[command(flatten)]
    pub unit: UnitArgs,
    /// The figure's size in pixels (SVG units; the PNG has --scale times as
    /// many); the default suits a one-column journal figure.
    #[arg(long, value_name = "WxH", default_value = "500x340", value_parser = parse_size)]
    pub size: (u32, u32),
    /// The text's size in pixels.
    #[arg(long, value_name = "PX", default_value_t = 13.0, value_parser = parse_font)]
    pub font_size: f64,
    /// Dark ink on white (light, for print) or light ink on a dark ground
    /// (dark, for slides).
    #[arg(long, value_enum, default_value_t = Look::Light)]
    pub style: Look,
    /// PNG pixels per figure pixel.
    #[arg(long, value_name = "N", default_value_t = 2.0, value_parser = parse_scale)]
    pub scale: f64,
    /// The file written: its extension, .svg or .png, says which (atomically,
    /// never over one of the run's inputs).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Replace the --out file if it exists.
    #[arg(long)]
    pub force: bool,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Look {
    Light,
    Dark,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || {
        format!(
            "expected a width and height from 100 to 10000 pixels, such as 500x340, found {s:?}"
        )
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let n = |v: &str| {
        v.trim()
            .parse::<u32>()
            .ok()
            .filter(|n| (100..=10_000).contains(n))
    };
    match (n(w), n(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(bad()),
    }
}

fn parse_font(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (4.0..=100.0).contains(&v) => Ok(v),
        _ => Err(format!("expected a size from 4 to 100 pixels, found {s:?}")),
    }
}

fn parse_scale(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.25..=8.0).contains(&v) => Ok(v),
        _ => Err(format!("expected a scale from 0.25 to 8, found {s:?}")),
    }
}

/// Which file a path asks for.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Svg,
    Png,
}

fn kind(path: &Path) -> Result<Kind, Failure> {
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Ok(Kind::Svg),
        Some(e) if e.eq_ignore_ascii_case("png") => Ok(Kind::Png),
        _ => Err(Failure::input(format!(
            "--out {}: name a .svg file (for a paper) or a .png file (for a slide)",
            path.display()
        ))),
    }
}

pub fn run(args: &Args) -> Outcome {
    let kind = kind(&args.out)?;
    let (scenario, provenance, mut inputs) = open_for_results(&args.scenario, &args.set)?;
    let compared = match &args.compare {
        Some(name) => {
            let other = Scenario::open(name).map_err(|e| Failure::About {
                about: "--compare".into(),
                source: Box::new(e.into()),
            })?;
            if Path::new(name).is_file() {
                inputs.push(PathBuf::from(name));
            }
            Some(other)
        }
        None => None,
    };
    let conditions: Vec<usize> = args
        .condition
        .iter()
        .map(|c| {
            scenario
                .condition_index(c)
                .map_err(|e| Failure::input(format!("--condition: {}: {e}", scenario.source)))
        })
        .collect::<Result<_, _>>()?;
    let style = Style {
        width: args.size.0,
        height: args.size.1,
        font: args.font_size,
        dark: matches!(args.style, Look::Dark),
        scale: args.scale,
    };
    check_destination(args, kind)?;
    let mut record = provenance;
    let what = match (&args.figure, &args.trade_off, &args.sweep) {
        _ if args.tornado.is_some() => {
            let (claims, with_claims) =
                super::robustness::claims(args.claims.as_ref(), record, &mut inputs)?;
            record = with_claims;
            Plan::Tornado {
                peak: args.tornado.clone().unwrap_or_default(),
                claims,
            }
        }
        (Some(name), ..) => {
            let (what, targets) = published_figure(args, &scenario, &conditions, name)?;
            // The published values marked are an input like the scenario.
            record = match targets {
                Some((file, text)) => {
                    let named = file.display().to_string();
                    inputs.push(file);
                    record.with_input("targets", &named, text.as_bytes())
                }
                None => record.with_input(
                    "targets",
                    &format!("{} (built in)", figure::published::PAPER_TARGETS_FILE),
                    figure::published::PAPER_TARGETS_TEXT.as_bytes(),
                ),
            };
            what
        }
        (_, Some(condition), _) => Plan::TradeOff {
            condition: compensated(&scenario, condition)?,
            what: trade_off_output(args, &scenario)?,
        },
        (_, _, Some(sweep)) => Plan::Sweep {
            axis: kneesim::sweep::Axis::parse(sweep).map_err(sweep_failure)?,
            output: output(args, &scenario)?,
            conditions: every_if_none(&scenario, conditions),
        },
        _ => Plan::Cycle {
            output: output(args, &scenario)?,
            conditions: every_if_none(&scenario, conditions),
        },
    };
    if let Some(other) = &compared {
        for name in what.condition_names(&scenario) {
            let ours = scenario.condition(&name);
            if ours
                .and_then(|c| c.counterpart_in(&other.conditions))
                .is_none()
            {
                say(&format!(
                    "warning: --compare: {} has no condition {name}: only {}'s is drawn",
                    other.name, scenario.name
                ));
            }
        }
        for w in &other.warnings {
            say(&format!("warning: {}: {w}", other.name));
        }
        record = record.with_compared(other);
    }
    let destination = Destination::new(&args.out, args.force);
    destination.check(&inputs)?;
    let (drawn, shows) = what.draw(args, &scenario, compared.as_ref())?;
    let metadata = serde_json::to_string_pretty(&record.to_json())
        .map_err(|e| Failure::work(format!("cannot record the provenance: {e}")))?;
    let svg = match &drawn {
        Drawn::Figure(f) => figure::svg(f, &style, &metadata),
        Drawn::Tornado(t) => figure::tornado::svg(t, &style, &metadata),
    };
    let svg = svg.map_err(|e| match e {
        figure::FigureError::Empty => Failure::input(format!(
            "{shows}: no point solved with a value of it: nothing to draw"
        )),
        figure::FigureError::TooSmall => Failure::input(format!(
            "--size {}x{} with --font-size {}: {e}; enlarge --size or lower --font-size",
            args.size.0, args.size.1, args.font_size
        )),
        e => Failure::work(e.to_string()),
    })?;
    let bytes = match kind {
        Kind::Svg => svg.into_bytes(),
        Kind::Png => {
            figure::png(&svg, &style, &metadata).map_err(|e| Failure::work(e.to_string()))?
        }
    };
    emit(Some(&destination), |w| w.write_all(&bytes))?;
    say(&format!(
        "{} written: {shows} ({})",
        args.out.display(),
        scenario.name
    ));
    Ok(())
}

/// A sweep's error in the words of `--sweep` (a sweep's say `--vary`).
fn sweep_failure(e: kneesim::sweep::SweepError) -> Failure {
    Failure::input(e.to_string().replacen("--vary", "--sweep", 1))
}

/// Every condition where none is chosen.
fn every_if_none(scenario: &Scenario, chosen: Vec<usize>) -> Vec<usize> {
    if chosen.is_empty() {
        (0..scenario.conditions.len()).collect()
    } else {
        chosen
    }
}

/// A folder that is not there, and a PNG too large to hold, are said
/// before any work.
fn check_destination(args: &Args, kind: Kind) -> Result<(), Failure> {
    if let Some(folder) = args.out.parent().filter(|f| !f.as_os_str().is_empty())
        && !folder.is_dir()
    {
        return Err(Failure::input(format!(
            "--out {}: no folder {} to write in",
            args.out.display(),
            folder.display()
        )));
    }
    // A PNG of more than 64 million pixels is refused before it is drawn
    // (its memory, not a limit of the format).
    let pixels = (args.size.0 as f64 * args.scale) * (args.size.1 as f64 * args.scale);
    if kind == Kind::Png && pixels > 64e6 {
        return Err(Failure::input(format!(
            "--size {}x{} at --scale {}: a PNG of {:.0} million pixels; at most 64 million (lower --size or --scale)",
            args.size.0,
            args.size.1,
            args.scale,
            pixels / 1e6
        )));
    }
    Ok(())
}

/// The units of `--unit`: a `…_bw` column is in body weights, --unit bw or
/// not.
fn units(args: &Args, scenario: &Scenario) -> Result<kneesim::outputs::Units, Failure> {
    if args.output.as_deref().is_some_and(|o| o.ends_with("_bw")) {
        UnitArgs {
            unit: super::units::ForceUnit::Bw,
        }
        .units(scenario)
    } else {
        args.unit.units(scenario)
    }
}

/// `--output`, a column of the catalogue in the units asked.
fn output(args: &Args, scenario: &Scenario) -> Result<outputs::Output, Failure> {
    let key = args.output.as_deref().unwrap_or("att_mm");
    outputs::find_in(key, units(args, scenario)?).ok_or_else(|| {
        let some: Vec<String> = outputs::headlines(6)
            .iter()
            .map(|o| o.key.clone())
            .collect();
        Failure::input(format!(
            "--output {:?}: no such output; try one of {} (every column of `kneesim solve`)",
            key,
            some.join(", ")
        ))
    })
}

/// `--trade-off`'s condition: a compensated one of `scenario`.
fn compensated(scenario: &Scenario, name: &str) -> Result<usize, Failure> {
    let index = scenario
        .condition_index(name)
        .map_err(|e| Failure::input(format!("--trade-off: {}: {e}", scenario.source)))?;
    let is_compensated = |c: &kneesim::study::Condition| {
        matches!(c.rule, kneesim::study::ActivationRule::Compensate(_))
    };
    if is_compensated(&scenario.conditions[index]) {
        return Ok(index);
    }
    let some: Vec<&str> = scenario
        .conditions
        .iter()
        .filter(|c| is_compensated(c))
        .map(|c| c.name.as_str())
        .collect();
    Err(Failure::input(format!(
        "--trade-off {name}: not a compensated condition; the trade-off sweeps a compensated condition's fraction ({})",
        if some.is_empty() {
            format!("{} has none", scenario.name)
        } else {
            some.join(", ")
        }
    )))
}

/// `--output` of a trade-off: one of its costs, or the ATT taken back.
fn trade_off_output(args: &Args, scenario: &Scenario) -> Result<TradeOffOutput, Failure> {
    // A trade-off's default is its first cost, the peak hamstring activation.
    let key = args.output.as_deref().unwrap_or(COSTS[0]);
    let refused = || {
        Failure::input(format!(
            "--output {key:?} with --trade-off: one of {}, {} (what compensation costs and buys)",
            COSTS.join(", "),
            sweeps::ATT_TAKEN_BACK
        ))
    };
    if key == sweeps::ATT_TAKEN_BACK {
        return Ok(TradeOffOutput::AttTakenBack);
    }
    let output = outputs::find_in(key, units(args, scenario)?).ok_or_else(refused)?;
    TradeOffOutput::new(&output).ok_or_else(refused)
}

/// `--figure`: the published figure's plan, and the targets file it reads
/// (with its text, for the provenance), where it is not the built-in one.
fn published_figure(
    args: &Args,
    scenario: &Scenario,
    conditions: &[usize],
    name: &str,
) -> Result<(Plan, Option<(PathBuf, String)>), Failure> {
    let published = figure::published::find(name).ok_or_else(|| {
        let all: Vec<String> = figure::published::FIGURES
            .iter()
            .map(|f| format!("{} {}", f.number, f.name))
            .collect();
        Failure::input(format!(
            "--figure {name:?}: the published figures are {}",
            all.join(", ")
        ))
    })?;
    if matches!(published.content, figure::published::Content::Outputs(_)) && conditions.len() > 1 {
        return Err(Failure::input(format!(
            "--figure {name}: draws one knee's {}; give one --condition",
            published.what
        )));
    }
    let (mut targets, file) = match &args.targets {
        Some(path) => {
            let (file, text) = kneesim::checks::read_input(path, "the targets")?;
            (
                kneesim::calibrate::TargetSet::parse(&file, &text)?,
                Some((path.clone(), text)),
            )
        }
        None => (figure::published::paper_targets(), None),
    };
    targets.resolve_units(scenario.body_weight_n(), &scenario.source)?;
    // The targets of a condition the scenario does not have are not
    // marked: said once for each such condition, at its first target.
    let mut missing: Vec<(&str, usize, &kneesim::error::Location)> = Vec::new();
    for t in &targets.targets {
        if scenario.condition_index(&t.condition).is_ok() {
            continue;
        }
        match missing.iter_mut().find(|(c, ..)| *c == t.condition) {
            Some((_, count, _)) => *count += 1,
            None => missing.push((&t.condition, 1, &t.condition_location)),
        }
    }
    for (condition, count, first) in missing {
        say(&format!(
            "warning: {first}: {count} target(s) of condition {condition}, which {} does not have ({}): not marked",
            scenario.name,
            scenario
                .conditions
                .iter()
                .map(|c| c.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    let series = published.series(scenario, conditions, units(args, scenario)?);
    Ok((
        Plan::Published {
            figure: published,
            series,
            targets,
        },
        file,
    ))
}

/// What a run draws.
enum Plan {
    Cycle {
        output: outputs::Output,
        conditions: Vec<usize>,
    },
    Published {
        figure: &'static figure::published::PublishedFigure,
        series: Vec<figure::Series>,
        targets: kneesim::calibrate::TargetSet,
    },
    TradeOff {
        condition: usize,
        what: TradeOffOutput,
    },
    Sweep {
        axis: kneesim::sweep::Axis,
        output: outputs::Output,
        conditions: Vec<usize>,
    },
    Tornado {
        /// `CONDITION.OUTPUT`.
        peak: String,
        claims: kneesim::robustness::ClaimSet,
    },
}

/// What a plan draws: a chart over the cycle, a fraction or a value, or a
/// tornado.
enum Drawn {
    Figure(figure::Figure),
    Tornado(figure::tornado::Tornado),
}

impl Plan {
    /// The conditions it draws, by name (for a second knee to have).
    fn condition_names(&self, scenario: &Scenario) -> Vec<String> {
        let name = |i: &usize| scenario.conditions[*i].name.clone();
        match self {
            Plan::Cycle { conditions, .. } | Plan::Sweep { conditions, .. } => {
                conditions.iter().map(name).collect()
            }
            Plan::Published { series, .. } => {
                let mut names: Vec<String> = Vec::new();
                for s in series {
                    let n = name(&s.condition);
                    if !names.contains(&n) {
                        names.push(n);
                    }
                }
                names
            }
            Plan::TradeOff { condition, .. } => vec![name(condition)],
            Plan::Tornado { .. } => Vec::new(),
        }
    }

    /// The figure, with what it shows in words (`ATT of healthy, acld`).
    fn draw(
        self,
        args: &Args,
        scenario: &Scenario,
        compared: Option<&Scenario>,
    ) -> Result<(Drawn, String), Failure> {
        let names = |conditions: &[usize]| {
            conditions
                .iter()
                .map(|&i| scenario.conditions[i].name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let studied = |s: &Scenario| {
            let study = s.run_study();
            print_warnings(&study);
            study
        };
        match self {
            Plan::Cycle { output, conditions } => {
                let study = studied(scenario);
                let other = compared.map(|s| (s, s.run_study()));
                let figure = figure::cycle(
                    scenario,
                    &study,
                    &output,
                    &conditions,
                    other.as_ref().map(|(s, r)| (*s, r)),
                );
                let shows = format!("{} of {}", output.label_with_unit(), names(&conditions));
                Ok((Drawn::Figure(figure), shows))
            }
            Plan::Published {
                figure: published,
                series,
                targets,
            } => {
                let study = studied(scenario);
                let other = compared.map(|s| (s, s.run_study()));
                let mut figure = figure::series(
                    scenario,
                    &study,
                    &series,
                    other.as_ref().map(|(s, r)| (*s, r)),
                );
                if let Some(title) = published.y_title(scenario, &series) {
                    figure.y_title = title;
                }
                figure.published =
                    figure::published::marks(&targets, scenario, &series, &figure.curves);
                let shows = format!(
                    "Figure {} redrawn, {} ({} published values marked)",
                    published.number,
                    published.what,
                    figure.published.len()
                );
                Ok((Drawn::Figure(figure), shows))
            }
            Plan::TradeOff { condition, what } => {
                let name = &scenario.conditions[condition].name;
                let points = kneesim::tradeoff::trade_off(scenario, condition)
                    .map_err(|e| Failure::input(format!("--trade-off {name}: {e}")))?;
                let other = match compared {
                    Some(s) => match s.condition_index(name) {
                        Ok(j) => Some((
                            s.name.as_str(),
                            kneesim::tradeoff::trade_off(s, j).map_err(|e| {
                                Failure::input(format!("--compare {}: {name}: {e}", s.name))
                            })?,
                        )),
                        Err(_) => None,
                    },
                    None => None,
                };
                let figure = sweeps::trade_off(
                    (name, condition),
                    (&scenario.name, &points),
                    other.as_ref().map(|(n, p)| (*n, p.as_slice())),
                    &what,
                );
                let shows = format!("the trade-off of {name}, {}", figure.y_title);
                Ok((Drawn::Figure(figure), shows))
            }
            // The knees are sampled about their own copy of the scenario.
            Plan::Tornado { peak, claims } => tornado(args, scenario.clone(), claims, &peak),
            Plan::Sweep {
                axis,
                output,
                conditions,
            } => {
                let points = kneesim::sweep::points(scenario, std::slice::from_ref(&axis))
                    .map_err(sweep_failure)?;
                let done = std::sync::atomic::AtomicUsize::new(0);
                let results = kneesim::sweep::run(&points, &done, |_, study| {
                    sweeps::sweep_point(&study, &output, &conditions)
                });
                let xs: Vec<f64> = points.iter().map(|p| p.values[0]).collect();
                let figure =
                    sweeps::sweep(scenario, &conditions, &output, &axis.path, &xs, &results);
                let shows = format!(
                    "peak {} of {} over {}",
                    output.label_with_unit(),
                    names(&conditions),
                    axis.argument
                );
                Ok((Drawn::Figure(figure), shows))
            }
        }
    }
}

/// `--tornado CONDITION.OUTPUT`: the knees sampled and studied as `kneesim
/// robustness` does, and the sensitivity of that peak.
fn tornado(
    args: &Args,
    scenario: Scenario,
    claims: kneesim::robustness::ClaimSet,
    peak: &str,
) -> Result<(Drawn, String), Failure> {
    let samples = args.samples as usize;
    let study =
        super::robustness::sampled(scenario, claims, samples, args.seed, args.claims.is_some())?;
    let plan = study.plan();
    let peaks = || {
        plan.conditions
            .iter()
            .flat_map(|c| plan.outputs.iter().map(move |o| format!("{c}.{o}")))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let refused = || {
        Failure::input(format!(
            "--tornado {peak:?}: not a peak the run follows; one of {}",
            peaks()
        ))
    };
    let (condition, output) = peak.split_once('.').ok_or_else(refused)?;
    if !plan.conditions.iter().any(|c| c == condition) || !plan.outputs.iter().any(|o| o == output)
    {
        return Err(refused());
    }
    let done = std::sync::atomic::AtomicUsize::new(0);
    let records =
        super::progress::counting("knees", samples, &done, || study.run(0..samples, &done));
    let analysis = kneesim::robustness::analyse(plan, &records);
    let sensitivity = analysis
        .sensitivity(condition, output)
        .ok_or_else(refused)?;
    let ranked = sensitivity.ranked();
    if ranked.is_empty() {
        return Err(Failure::input(format!(
            "--tornado {peak}: the peak does not vary over the {} knees (or no knee has it): no sensitivity to draw",
            analysis.studied
        )));
    }
    let shown = kneesim::robustness::report::TORNADO_ROWS;
    let label = outputs::find(output).map_or(output.to_string(), |o| o.short_with_unit());
    let title = format!(
        "peak {label} of {condition}: {} knees about {}",
        analysis.studied, plan.scenario
    );
    let tornado = figure::tornado::Tornado {
        title,
        bars: ranked
            .iter()
            .take(shown)
            .map(|&(p, r)| (plan.parameters[p].path.clone(), r))
            .collect(),
        more: (ranked.len() > shown).then(|| (ranked.len() - shown, ranked[shown].1.abs())),
    };
    let shows = format!(
        "the sensitivity of {condition}'s peak {label} over {} knees",
        analysis.studied
    );
    Ok((Drawn::Tornado(tornado), shows))
}
