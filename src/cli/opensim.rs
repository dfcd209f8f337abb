//! `kneesim opensim`: the tables `kneesim import` reads, written by OpenSim's
//! own tools through its Python API (docs/own-data.md): Inverse Dynamics and
//! a JointReaction of the knee on a force-free copy of the model, the knee,
//! ankle and heel by PointKinematics, and a Newton–Euler balance of shank
//! and foot to check them by. kneesim runs its script (`--script` prints
//! it) with the Python that has OpenSim, and names the import command.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use super::{Failure, Outcome, emit, say};

/// The script: run by the Python `--python` names.
pub const SCRIPT: &str = include_str!("opensim_tables.py");

/// What the script writes into `--out`.
pub const OUTPUTS: [&str; 8] = [
    "id.sto",
    "jr.sto",
    "knee.sto",
    "ankle.sto",
    "heel.sto",
    "balance.sto",
    "tables.json",
    "opensim.log",
];

/// The lowest low-pass cut-off taken (Hz): below it the filter removes
/// walking's own motion (a stride lasts about 1 s).
const MIN_LOWPASS_HZ: f64 = 1.0;

/// The script's exit statuses (its own, documented at its top).
const SCRIPT_BAD_INPUT: i32 = 2;
const SCRIPT_NO_OPENSIM: i32 = 3;

/// How far the JointReaction load may miss the shank and foot's balance
/// before a warning: 1% of body weight, 1 N·m (RMS over the motion). Both
/// come from the same kinematics and ground reaction, so they agree to
/// rounding where the JointReaction run is right.
const AGREE_FORCE_SHARE_OF_WEIGHT: f64 = 0.01;
const AGREE_MOMENT_NM: f64 = 1.0;

const EXAMPLE: &str = "\
Example: OpenSim's gait2392 example trial (subject01 walk1), then the import, a scenario and
the study (docs/own-data.md walks through it):

  kneesim opensim --model subject01_simbody.osim --ik subject01_walk1_ik.mot \\
      --external-loads subject01_walk1_grf.xml --out subject01/
  kneesim import --mapping gait2392 --table ik=subject01_walk1_ik.mot \\
      --table grf=subject01_walk1_grf.mot --table id=subject01/id.sto \\
      --table jr=subject01/jr.sto --table knee=subject01/knee.sto \\
      --table ankle=subject01/ankle.sto --table heel=subject01/heel.sto \\
      --treadmill --out my-gait.csv
  kneesim scenarios --copy physiological --gait my-gait.csv --mass-kg 72.6 --out my-knee.toml
  kneesim study --scenario my-knee.toml

It needs OpenSim 4's Python package (pip install opensim, or conda install -c opensim-org
opensim). The folder gets id.sto (Inverse Dynamics on the model without any force),
jr.sto (the knee's JointReaction on the tibia, in the tibia, replaying those forces),
knee.sto, ankle.sto, heel.sto (PointKinematics positions), balance.sto (the shank and
foot's Newton–Euler balance, a check), tables.json (what was written) and opensim.log
(OpenSim's own messages). The command prints the import command to run next.";

#[derive(clap::Args)]
#[command(after_long_help = EXAMPLE)]
pub struct Args {
    /// The subject's model (.osim), scaled.
    #[arg(long, value_name = "FILE", required_unless_present = "script")]
    pub model: Option<PathBuf>,
    /// The trial's Inverse Kinematics motion (.mot).
    #[arg(long, value_name = "FILE", required_unless_present = "script")]
    pub ik: Option<PathBuf>,
    /// The trial's ExternalLoads (.xml), which names the ground reaction
    /// forces' file and the bodies they act on.
    #[arg(long, value_name = "FILE", required_unless_present = "script")]
    pub external_loads: Option<PathBuf>,
    /// The folder the tables are written to (made if it does not exist).
    #[arg(long, value_name = "DIR", required_unless_present = "script")]
    pub out: Option<PathBuf>,
    /// First time (s); default: where the motion and the ground reaction
    /// both start.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub start: Option<f64>,
    /// Last time (s); default: where the motion or the ground reaction ends.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub end: Option<f64>,
    /// The low-pass cut-off for the coordinates (Hz), as OpenSim's tools
    /// take it; negative for none.
    #[arg(
        long,
        value_name = "HZ",
        default_value_t = 6.0,
        allow_negative_numbers = true
    )]
    pub lowpass_hz: f64,
    /// The Python that has OpenSim 4's package.
    #[arg(long, value_name = "PYTHON", default_value = "python3")]
    pub python: String,
    /// Replace the tables of an earlier run in the folder.
    #[arg(long)]
    pub force: bool,
    /// Print the script instead, to run it with a Python of your own.
    #[arg(long, conflicts_with_all = ["model", "ik", "external_loads", "out", "force"])]
    pub script: bool,
}

pub fn run(args: &Args) -> Outcome {
    if args.script {
        return emit(None, |w| w.write_all(SCRIPT.as_bytes()));
    }
    let given = |p: &Option<PathBuf>| p.clone().expect("clap requires it without --script");
    let (model, ik, loads, out) = (
        given(&args.model),
        given(&args.ik),
        given(&args.external_loads),
        given(&args.out),
    );
    for (flag, path) in [
        ("--model", &model),
        ("--ik", &ik),
        ("--external-loads", &loads),
    ] {
        if !path.is_file() {
            return Err(Failure::input(format!(
                "{flag} {}: no such file",
                path.display()
            )));
        }
    }
    for (flag, value) in [("--start", args.start), ("--end", args.end)] {
        if value.is_some_and(|v| !v.is_finite()) {
            return Err(Failure::input(format!(
                "{flag}: expected a time in seconds"
            )));
        }
    }
    // OpenSim filters above 0 Hz and skips the filter below; 0 Hz would
    // flatten the motion.
    if !args.lowpass_hz.is_finite() || (0.0..MIN_LOWPASS_HZ).contains(&args.lowpass_hz) {
        return Err(Failure::input(format!(
            "--lowpass-hz {}: expected a cut-off of at least {MIN_LOWPASS_HZ} Hz (6 Hz is usual for walking), or a negative value for none",
            args.lowpass_hz
        )));
    }
    check_folder(&out, &[&model, &ik, &loads], args.force)?;
    let summary = run_script(args, &model, &ik, &loads, &out)?;
    report(&summary, &out);
    Ok(())
}

/// The output folder: a folder (or nothing yet), holding none of the
/// script's outputs unless `--force`, and never one of the inputs.
fn check_folder(out: &Path, inputs: &[&Path], force: bool) -> Outcome {
    if out.exists() && !out.is_dir() {
        return Err(Failure::input(format!(
            "--out {}: not a folder",
            out.display()
        )));
    }
    // OpenSim's log of an earlier run (which may have failed) is no table.
    let existing: Vec<&str> = OUTPUTS
        .iter()
        .copied()
        .filter(|f| *f != "opensim.log" && out.join(f).exists())
        .collect();
    for f in &existing {
        for input in inputs {
            if same_file::is_same_file(out.join(f), input).unwrap_or(false) {
                return Err(Failure::input(format!(
                    "--out {}: {f} there is the input {}; write the tables to another folder",
                    out.display(),
                    input.display()
                )));
            }
        }
    }
    if !existing.is_empty() && !force {
        return Err(Failure::input(format!(
            "--out {} already holds {}: --force replaces them",
            out.display(),
            existing.join(", ")
        )));
    }
    Ok(())
}

/// Runs the script with the chosen Python; its summary (tables.json's
/// content) on success.
fn run_script(
    args: &Args,
    model: &Path,
    ik: &Path,
    loads: &Path,
    out: &Path,
) -> Result<serde_json::Value, Failure> {
    let mut script = tempfile::Builder::new()
        .prefix("kneesim-opensim-")
        .suffix(".py")
        .tempfile()
        .map_err(|e| Failure::work(format!("cannot write the OpenSim script: {e}")))?;
    script
        .write_all(SCRIPT.as_bytes())
        .and_then(|()| script.flush())
        .map_err(|e| Failure::work(format!("cannot write the OpenSim script: {e}")))?;
    let mut command = Command::new(&args.python);
    command
        .arg(script.path())
        .arg("--model")
        .arg(model)
        .arg("--ik")
        .arg(ik)
        .arg("--external-loads")
        .arg(loads)
        .arg("--out")
        .arg(out)
        .arg("--lowpass-hz")
        .arg(args.lowpass_hz.to_string());
    for (flag, value) in [("--start", args.start), ("--end", args.end)] {
        if let Some(v) = value {
            command.arg(flag).arg(v.to_string());
        }
    }
    let output = command
        .stdin(Stdio::null())
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| {
            Failure::work(format!(
                "cannot run {}: {e}; name the Python that has OpenSim 4 with --python",
                args.python
            ))
        })?;
    match output.status.code() {
        Some(0) => {}
        Some(SCRIPT_BAD_INPUT) => {
            return Err(Failure::input(
                "the OpenSim step refused its input (said above)",
            ));
        }
        Some(SCRIPT_NO_OPENSIM) => {
            return Err(Failure::work(format!(
                "{} cannot import OpenSim (said above)",
                args.python
            )));
        }
        code => {
            return Err(Failure::work(format!(
                "the OpenSim step failed ({}){}",
                code.map_or_else(
                    || "ended by a signal".to_string(),
                    |c| format!("status {c}")
                ),
                if out.join("opensim.log").is_file() {
                    format!(
                        "; OpenSim's messages are in {}",
                        out.join("opensim.log").display()
                    )
                } else {
                    String::new()
                }
            )));
        }
    }
    let text = String::from_utf8_lossy(&output.stdout);
    serde_json::from_str(text.trim()).map_err(|e| {
        Failure::work(format!(
            "the OpenSim step wrote no summary kneesim can read ({e})"
        ))
    })
}

/// What was written, how well the JointReaction agrees with the balance,
/// and the import command to run next.
fn report(summary: &serde_json::Value, out: &Path) {
    let text = |key: &str| summary[key].as_str().unwrap_or("?").to_string();
    let number = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let mass = number(&summary["mass_kg"]);
    say(&format!(
        "wrote {} in {} (OpenSim {}; {} of {:.1} kg, {}, {} s to {} s)",
        OUTPUTS[..6].join(", "),
        out.display(),
        text("opensim"),
        text("model_name"),
        mass,
        text("knee_joint"),
        number(&summary["start_s"]),
        number(&summary["end_s"])
    ));
    let agree = &summary["jr_against_balance"];
    let (force, moment) = (
        number(&agree["force_rms_n"]),
        number(&agree["moment_rms_nm"]),
    );
    let line = format!(
        "the JointReaction load on the tibia, its moment moved to the knee joint centre, and \
         the shank and foot's Newton–Euler balance differ by {} N and {} N·m RMS ({} N and {} \
         N·m at most)",
        shown(force),
        shown(moment),
        shown(number(&agree["force_max_n"])),
        shown(number(&agree["moment_max_nm"]))
    );
    let weight = mass * kneesim::loads::GRAVITY;
    if force <= AGREE_FORCE_SHARE_OF_WEIGHT * weight && moment <= AGREE_MOMENT_NM {
        say(&line);
    } else {
        say(&format!(
            "warning: {line}: more than 1% of body weight or 1 N·m, where both come from the \
             same motion and ground reaction; is a force of the model left in the JointReaction \
             run, or a constraint acting across the knee?"
        ));
    }
    let tables = &summary["tables"];
    let table = |name: &str| tables[name].as_str().unwrap_or("?").to_string();
    let Some(mapping) = shipped_mapping(&text("knee_joint")) else {
        say(&format!(
            "no shipped mapping reads the knee joint {}: start from a copy of \
             scenarios/mappings/gait2392.toml with its column names (docs/own-data.md)",
            text("knee_joint")
        ));
        return;
    };
    let mut next = format!(
        "kneesim import --mapping {mapping} --table ik={} --table id={} --table jr={} --table grf={}",
        quoted(&text("ik")),
        quoted(&table("id")),
        quoted(&table("jr")),
        quoted(&text("grf"))
    );
    // The recommended knee has a gastrocnemius, which needs the markers.
    next += &format!(
        " --table knee={} --table ankle={} --table heel={}",
        quoted(&table("knee")),
        quoted(&table("ankle")),
        quoted(&table("heel"))
    );
    if contact_label_of(mapping, summary) != Some(text("contact_column")) {
        next += &format!(" --contact-column {}", quoted(&text("contact_column")));
    }
    next += " --out my-gait.csv";
    say(&format!("next: {next}"));
    say(
        "(add --treadmill for a trial on a treadmill: the foot's self-check then follows the belt)",
    );
    say(&format!(
        "then: kneesim scenarios --copy physiological --gait my-gait.csv --mass-kg {mass:.1} --out my-knee.toml"
    ));
}

/// The shipped mapping for a model's knee joint.
fn shipped_mapping(knee_joint: &str) -> Option<&'static str> {
    match knee_joint {
        "walker_knee_r" => Some("rajagopal2015"),
        "knee_r" => Some("gait2392"),
        _ => None,
    }
}

/// The contact column a shipped mapping would take from the ground
/// reaction's labels (the first of its labels the table has).
fn contact_label_of(mapping: &str, summary: &serde_json::Value) -> Option<String> {
    let (file, text) = kneesim::import::mapping::builtin_mapping(mapping)?;
    let labels = kneesim::import::mapping::contact_labels(&file, text).ok()?;
    let present: Vec<&str> = summary["grf_labels"]
        .as_array()?
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    labels.into_iter().find(|l| present.contains(&l.as_str()))
}

/// A path as a shell reads it: quoted where a shell would need it.
fn quoted(path: &str) -> String {
    kneesim::provenance::command_line([path.to_string()])
}

/// A number as the report shows it: to 2 significant digits.
fn shown(v: f64) -> String {
    kneesim::format::round_significant(v, 2).to_string()
}
