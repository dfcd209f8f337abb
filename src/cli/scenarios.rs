//! `kneesim scenarios`: the scenarios built into the binary, a line each, and
//! how to start from your own walking data; with `--copy`, a built-in
//! scenario written to a file of your own, pointed at your gait file.

use std::path::{Path, PathBuf};

use kneesim::output::Destination;
use kneesim::provenance;
use kneesim::scenario::{BUILTINS, Scenario, builtin};

use super::{Failure, Outcome, command_line, emit, say};

#[derive(clap::Args)]
pub struct Args {
    /// Write this built-in scenario to --out, to edit or to point at your own
    /// gait data (with --gait).
    #[arg(long, value_name = "NAME", requires = "out")]
    pub copy: Option<String>,
    /// With --copy: the copy's gait file (a path; written relative to the
    /// copy's folder).
    #[arg(long, value_name = "FILE", requires = "copy")]
    pub gait: Option<PathBuf>,
    /// With --copy: the walking subject's mass (`[subject] mass-kg`), for
    /// forces in body weights.
    #[arg(long, value_name = "KG", requires = "copy")]
    pub mass_kg: Option<f64>,
    /// With --copy: the copy's name (`[scenario] name`, which results and
    /// the interface show); by default the --out file's name without `.toml`
    /// (the built-in's name where that leaves nothing).
    #[arg(long, value_name = "NAME", requires = "copy")]
    pub name: Option<String>,
    /// With --copy: where to write the scenario.
    #[arg(long, value_name = "FILE", requires = "copy")]
    pub out: Option<PathBuf>,
    /// Replace the --out file if it exists.
    #[arg(long, requires = "out")]
    pub force: bool,
}

/// The built-in knee to start your own subject's from: its healthy knee's
/// hamstrings give the least activation the subject's loads need (with a
/// floor), where the published study's follow Winter's subject.
pub const RECOMMENDED: &str = "physiological";

/// How to start from your own walking data, as `kneesim scenarios` ends.
pub const OWN_DATA: &str = "\
Your own walking data, from OpenSim's results in four commands (docs/own-data.md):
  kneesim opensim --model subject.osim --ik ik.mot --external-loads grf.xml --out tables/
  kneesim import --mapping rajagopal2015 --table ik=ik.mot --table grf=grf.mot --table id=tables/id.sto --table jr=tables/jr.sto --table knee=tables/knee.sto --table ankle=tables/ankle.sto --table heel=tables/heel.sto --out my-gait.csv
  kneesim scenarios --copy physiological --gait my-gait.csv --mass-kg 72 --out my-knee.toml
  kneesim study --scenario my-knee.toml
(the first prints the second for your files; physiological's healthy knee asks the hamstrings
for the least activation the subject's own loads need, where paper's follows the published
activation of Winter's subject and may not solve another's stride)";

pub fn run(args: &Args) -> Outcome {
    if let (Some(name), Some(out)) = (&args.copy, &args.out) {
        return copy(name, args, out);
    }
    let width = BUILTINS.iter().map(|b| b.name.len()).max().unwrap_or(0);
    emit(None, |w| {
        writeln!(
            w,
            "Built-in scenarios (`--scenario NAME`; the first is the default):"
        )?;
        for b in BUILTINS {
            writeln!(w, "  {:width$}  {} ({})", b.name, b.summary, b.file)?;
        }
        writeln!(w)?;
        writeln!(w, "{OWN_DATA}")
    })
}

fn copy(name: &str, args: &Args, out: &Path) -> Outcome {
    let b = builtin::builtin(name).ok_or_else(|| {
        Failure::input(format!(
            "--copy {name:?}: no built-in scenario of that name (the built-in ones: {})",
            builtin::names()
        ))
    })?;
    let destination = Destination::new(out, args.force);
    let mut inputs = Vec::new();
    let folder = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let mut doc = Scenario::from_builtin(b).document();
    let copy_name = match &args.name {
        Some(given) if given.trim().is_empty() => {
            return Err(Failure::input("--name: the copy's name must not be empty"));
        }
        Some(given) => given.trim().to_string(),
        None => copy_name_of(out).unwrap_or_else(|| b.name.to_string()),
    };
    // A name is shown on one line, in results and the interface.
    if let Some(c) = copy_name.chars().find(|c| c.is_control()) {
        let from = if args.name.is_some() {
            "--name"
        } else {
            "--out (the copy is named after its file; --name gives another name)"
        };
        return Err(Failure::input(format!(
            "{from}: the copy's name {} holds a control character ({}); a name is one line of text",
            kneesim::error::quoted(&copy_name),
            c.escape_default()
        )));
    }
    doc.set_string("scenario.name", &copy_name)?;
    doc.set_comment("scenario.name", &format!("a copy of {}", b.name))?;
    if let Some(gait) = &args.gait {
        inputs.push(gait.clone());
        doc.set_string("scenario.gait", &relative_to(gait, &folder))?;
        doc.set_comment("scenario.gait", "your gait data (kneesim import)")?;
    }
    if let Some(kg) = args.mass_kg {
        doc.set_number(
            "subject.mass-kg",
            kg,
            Some("the walking subject's mass (kg)"),
        )?;
    }
    destination.check(&inputs)?;
    doc.prepend_comment(&[
        format!("Copied from {} by {}:", b.source(), provenance::version()),
        command_line(),
    ]);
    let text = doc.to_string();
    // The copy must load where it is written: its gait file read, every check made.
    let shown = out.display().to_string();
    let scenario = Scenario::parse(&shown, &text, Some(&folder))?;
    emit(Some(&destination), |w| write!(w, "{text}"))?;
    for w in &scenario.warnings {
        say(&format!("warning: {w}"));
    }
    if args.mass_kg.is_none() && args.gait.is_some() {
        say(&format!(
            "the copy keeps the built-in subject's mass, {} kg: give --mass-kg for your subject's",
            scenario.subject_mass_kg.unwrap_or_default()
        ));
    }
    say(&format!(
        "wrote {shown}: {copy_name}, a copy of {}, with the gait data {} ({} samples, {})",
        b.name,
        scenario.gait_path,
        scenario.gait.len(),
        scenario.gait.format.name()
    ));
    if args.gait.is_some() {
        tell_fit(&scenario, b, &doc, &folder, args);
    }
    Ok(())
}

/// Whether the copy's intact knee solves the new gait; where it does not,
/// how many samples, why, and which built-in knees do.
fn tell_fit(
    scenario: &Scenario,
    copied: &builtin::Builtin,
    doc: &kneesim::scenario::ScenarioDocument,
    folder: &Path,
    args: &Args,
) {
    let Some(fit) = scenario.intact_fit() else {
        return;
    };
    if fit.solves_every_sample() {
        return;
    }
    let reasons: Vec<String> = fit
        .reasons
        .iter()
        .map(|(r, n)| format!("{r} at {n}"))
        .collect();
    let (first, last) = (
        fit.unsolved_pct.first().copied().unwrap_or_default(),
        fit.unsolved_pct.last().copied().unwrap_or_default(),
    );
    // The other built-in knees, on the same gait data and subject.
    let mut doc = doc.clone();
    let values: Vec<(&str, String)> = ["scenario.gait", "subject.mass-kg"]
        .into_iter()
        .filter_map(|path| doc.value_text(path).ok().map(|v| (path, v)))
        .collect();
    let mut solving: Vec<&str> = BUILTINS
        .iter()
        .filter(|other| other.name != copied.name)
        .filter(|other| {
            let mut other_doc = Scenario::from_builtin(other).document();
            for (path, value) in &values {
                let _ = other_doc.set_value(path, value);
            }
            Scenario::parse(other.file, &other_doc.to_string(), Some(folder))
                .ok()
                .and_then(|s| s.intact_fit())
                .is_some_and(|f| f.solves_every_sample())
        })
        .map(|other| other.name)
        .collect();
    // The knee whose activation follows the subject first.
    solving.sort_by_key(|name| *name != RECOMMENDED);
    let instead = match solving.first() {
        Some(name) => format!(
            "; {} solve{} every sample of it: kneesim scenarios --copy {name} --gait {}{} --out …",
            solving.join(", "),
            if solving.len() == 1 { "s" } else { "" },
            args.gait
                .as_ref()
                .map(|g| g.display().to_string())
                .unwrap_or_default(),
            args.mass_kg
                .map(|m| format!(" --mass-kg {m}"))
                .unwrap_or_default()
        ),
        None => "; no built-in knee solves every sample of it".to_string(),
    };
    say(&format!(
        "warning: the {} knee of {} solves {} of {} samples of {}: unsolved from {}% to {}% ({}); \
         its hamstring activations {}, which need not suit this subject{instead}",
        fit.condition,
        scenario.name,
        fit.samples - fit.unsolved_pct.len(),
        fit.samples,
        scenario.gait_path,
        kneesim::format::format_number(first),
        kneesim::format::format_number(last),
        reasons.join(", "),
        fit.rule
    ));
}

/// A copy's name from the file it is written to: the file's name without
/// `.toml`; `None` where that leaves nothing.
fn copy_name_of(out: &Path) -> Option<String> {
    let file = out.file_name()?.to_string_lossy();
    let name = file.strip_suffix(".toml").unwrap_or(&file).trim();
    (!name.is_empty()).then(|| name.to_string())
}

/// `path` as the scenario in `folder` names it: relative to that folder
/// where it lies under it, else absolute.
fn relative_to(path: &Path, folder: &Path) -> String {
    let absolute = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    let (file, dir) = (absolute(path), absolute(folder));
    match file.strip_prefix(&dir) {
        Ok(inside) => inside.display().to_string(),
        Err(_) => file.display().to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::copy_name_of;
    use std::path::Path;

    #[test]
    fn a_copy_is_named_after_its_file_without_toml() {
        let name = |p: &str| copy_name_of(Path::new(p));
        assert_eq!(name("my-knee.toml").as_deref(), Some("my-knee"));
        assert_eq!(name("/data/s7/knee.v2.toml").as_deref(), Some("knee.v2"));
        assert_eq!(name("subject.knee").as_deref(), Some("subject.knee"));
        assert_eq!(name(".toml"), None);
        assert_eq!(name("/"), None);
    }
}
