//! `kneesim plot`: an output over the gait cycle as a figure for a paper
//! (SVG) or a slide (PNG), the chosen conditions of a scenario and, with
//! `--compare`, a second knee's; written atomically with its provenance
//! inside it, never over an input (`kneesim::figure`).

use std::path::{Path, PathBuf};

use clap::ValueEnum;
use kneesim::figure::{self, Style};
use kneesim::outputs;
use kneesim::scenario::Scenario;

use super::units::UnitArgs;
use super::{Failure, Outcome, ScenarioArg, SetArgs, emit, open_for_results, print_warnings, say};
use kneesim::output::Destination;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenario: ScenarioArg,
    #[command(flatten)]
    pub set: SetArgs,
    /// A second knee drawn beside the first (the conditions of the same
    /// names): a TOML file, or a built-in scenario's name.
    #[arg(long, value_name = "FILE|NAME")]
    pub compare: Option<String>,
    /// The output drawn: a column of `kneesim solve` (att_mm,
    /// hamstring_activation, quadriceps_activation, tf_contact_n,
    /// pf_contact_n, …).
    #[arg(long, value_name = "KEY", default_value = "att_mm")]
    pub output: String,
    /// A condition to draw (again for more); default: every one.
    #[arg(long, value_name = "NAME")]
    pub condition: Vec<String>,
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
    // A `…_bw` column is asked for in body weights, --unit bw or not.
    let units = if args.output.ends_with("_bw") {
        UnitArgs {
            unit: super::units::ForceUnit::Bw,
        }
        .units(&scenario)?
    } else {
        args.unit.units(&scenario)?
    };
    let output = outputs::find_in(&args.output, units).ok_or_else(|| {
        let some: Vec<String> = outputs::headlines(6)
            .iter()
            .map(|o| o.key.clone())
            .collect();
        Failure::input(format!(
            "--output {:?}: no such output; try one of {} (every column of `kneesim solve`)",
            args.output,
            some.join(", ")
        ))
    })?;
    let conditions: Vec<usize> = if args.condition.is_empty() {
        (0..scenario.conditions.len()).collect()
    } else {
        args.condition
            .iter()
            .map(|c| {
                scenario
                    .condition_index(c)
                    .map_err(|e| Failure::input(format!("--condition: {}: {e}", scenario.source)))
            })
            .collect::<Result<_, _>>()?
    };
    // A folder that is not there is said before any work.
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
    if let Some(other) = &compared {
        for &i in &conditions {
            let name = &scenario.conditions[i].name;
            if !other.conditions.iter().any(|c| &c.name == name) {
                say(&format!(
                    "warning: --compare: {} has no condition {name}: only {}'s is drawn",
                    other.name, scenario.name
                ));
            }
        }
        for w in &other.warnings {
            say(&format!("warning: {}: {w}", other.name));
        }
    }
    let destination = Destination::new(&args.out, args.force);
    destination.check(&inputs)?;
    let study = scenario.run_study();
    print_warnings(&study);
    let other = compared.as_ref().map(|s| (s, s.run_study()));
    let figure = figure::cycle(
        &scenario,
        &study,
        &output,
        &conditions,
        other.as_ref().map(|(s, r)| (*s, r)),
    );
    let style = Style {
        width: args.size.0,
        height: args.size.1,
        font: args.font_size,
        dark: matches!(args.style, Look::Dark),
        scale: args.scale,
    };
    let mut record = provenance;
    if let Some(s) = &compared {
        record = record.with_input("compared scenario", &s.source, s.text.as_bytes());
        // Its gait data, by the hash it was read with.
        record.inputs.push((
            "compared gait data".to_string(),
            kneesim::provenance::Source {
                source: s.gait.file.clone(),
                sha256: s.gait.sha256.clone(),
            },
        ));
    }
    let metadata = serde_json::to_string_pretty(&record.to_json())
        .map_err(|e| Failure::work(format!("cannot record the provenance: {e}")))?;
    let names: Vec<&str> = conditions
        .iter()
        .map(|&i| scenario.conditions[i].name.as_str())
        .collect();
    let svg = figure::svg(&figure, &style, &metadata).map_err(|e| match e {
        figure::FigureError::Empty => Failure::input(format!(
            "--output {}: no sample of {} solved with a value of it: nothing to draw",
            args.output,
            names.join(", ")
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
        "{} written: {} of {} ({})",
        args.out.display(),
        output.label_with_unit(),
        conditions
            .iter()
            .map(|&i| scenario.conditions[i].name.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        scenario.name
    ));
    Ok(())
}
