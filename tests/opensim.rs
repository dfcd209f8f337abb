//! Real OpenSim output to a study of the subject's knee: OpenSim's gait2392
//! example trial (tests/fixtures/opensim/gait2392-subject01/, with the
//! tables `kneesim opensim` wrote from it by OpenSim 4.6) imported with the
//! shipped mapping gives the knee's load of an independent Newton–Euler
//! balance of shank and foot, and studies with every healthy sample solved.
//! Where OpenSim's Python package is importable, the OpenSim step runs again
//! on the trial, and on the Rajagopal 2015 walking pipeline of
//! opensim-org/opensim-models where `KNEESIM_OPENSIM_MODELS` names a checkout
//! of it; each says plainly when it is skipped.

mod common;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{Table, stderr};
use kneesim::scenario::Scenario;
use kneesim::solver::Status;

const TRIAL: &str = "tests/fixtures/opensim/gait2392-subject01";
/// subject01's mass, as its model has it (kg).
const SUBJECT01_KG: f64 = 72.6;
const GRAVITY: f64 = 9.81;

/// The knee's load must match the balance within these (docs/own-data.md):
/// force as a share of body weight and moment (N·m), RMS over the stride
/// and at worst.
const FORCE_RMS_SHARE: f64 = 0.01;
const FORCE_WORST_SHARE: f64 = 0.03;
const MOMENT_RMS_NM: f64 = 1.0;
const MOMENT_WORST_NM: f64 = 3.0;

const KNEE_LOAD_COLUMNS: [&str; 3] = [
    "knee_force_anterior_n",
    "knee_force_proximal_n",
    "knee_moment_nm",
];

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn trial(file: &str) -> String {
    manifest().join(TRIAL).join(file).display().to_string()
}

/// A skipped part says so where `cargo test` shows it, past the harness'
/// capture.
fn skipped(why: &str) {
    let _ = writeln!(std::io::stderr(), "tests/opensim.rs: skipped: {why}");
}

/// The Python that has OpenSim: `KNEESIM_PYTHON`, else `python3`, if it
/// imports `opensim`.
fn python_with_opensim() -> Option<String> {
    let python = std::env::var("KNEESIM_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let imports = Command::new(&python)
        .args(["-c", "import opensim"])
        .output()
        .is_ok_and(|o| o.status.success());
    imports.then_some(python)
}

/// `kneesim` run in `dir`.
fn kneesim_in(dir: &Path, args: &[String]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("kneesim runs")
}

/// The import arguments of the seven tables of an OpenSim step's folder.
fn import_args(mapping: &str, ik: &str, grf: &str, tables: &dyn Fn(&str) -> String) -> Vec<String> {
    let mut args = vec![
        "import".to_string(),
        "--mapping".to_string(),
        mapping.to_string(),
    ];
    args.extend(["--table".to_string(), format!("ik={ik}")]);
    args.extend(["--table".to_string(), format!("grf={grf}")]);
    for name in ["id", "jr", "knee", "ankle", "heel"] {
        args.extend(["--table".to_string(), format!("{name}={}", tables(name))]);
    }
    args
}

/// A mapping that takes the knee's load from the step's `balance.sto`
/// (about tibia_r's origin, K, in the tibia's frame) instead of the
/// JointReaction: the shipped one, its three jr sections turned to the
/// balance's columns.
fn balance_mapping(shipped: &str, joint: &str) -> String {
    let mut text = shipped.replace(
        "[tables]\n",
        "[tables]\nbalance = { what = \"the OpenSim step's Newton–Euler balance (.sto)\" }\n",
    );
    for (component, column) in [("fx", "fx"), ("fy", "fy"), ("mz", "mz")] {
        let jr =
            format!("table = \"jr\"\nsum = {{ {joint}_on_tibia_r_in_tibia_r_{component} = 1 }}");
        assert!(text.contains(&jr), "{jr}");
        text = text.replace(
            &jr,
            &format!("table = \"balance\"\nsum = {{ {column} = 1 }}"),
        );
    }
    let text: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with("about-columns") && !l.starts_with("knee-centre-mm"))
        .collect();
    text.join("\n")
}

/// RMS and largest difference of each knee-load column of two gait files.
fn knee_load_differences(ours: &Table, theirs: &Table) -> Vec<(f64, f64)> {
    assert_eq!(ours.rows.len(), theirs.rows.len());
    KNEE_LOAD_COLUMNS
        .iter()
        .map(|column| {
            let d: Vec<f64> = (0..ours.rows.len())
                .map(|k| ours.number(k, column).unwrap() - theirs.number(k, column).unwrap())
                .collect();
            let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
            (rms, d.iter().fold(0.0_f64, |m, x| m.max(x.abs())))
        })
        .collect()
}

/// The knee's load of the JointReaction import against the balance's.
fn assert_matches_the_balance(imported: &Path, balance: &Path, mass_kg: f64, what: &str) {
    let weight = mass_kg * GRAVITY;
    let d = knee_load_differences(&Table::read(imported), &Table::read(balance));
    eprintln!("{what}: JointReaction against the balance (RMS, worst): {d:?}");
    for (column, (rms, worst)) in KNEE_LOAD_COLUMNS.iter().zip(&d) {
        let (rms_limit, worst_limit) = if column.ends_with("_n") {
            (FORCE_RMS_SHARE * weight, FORCE_WORST_SHARE * weight)
        } else {
            (MOMENT_RMS_NM, MOMENT_WORST_NM)
        };
        assert!(
            *rms <= rms_limit && *worst <= worst_limit,
            "{what}: {column} differs from the balance by {rms} RMS, {worst} at worst"
        );
    }
}

/// Every sample of the scenario's healthy condition solved.
fn assert_healthy_solves(scenario: &Path, samples: usize) {
    let study = Scenario::load(scenario)
        .unwrap_or_else(|e| panic!("{e}"))
        .run_study();
    let healthy = study.condition("healthy").expect("a healthy condition");
    assert_eq!(
        healthy.count(Status::Solved),
        samples,
        "{}: healthy samples solved",
        scenario.display()
    );
}

/// The import's note on the Inverse Dynamics moment: its RMS difference (N·m).
fn id_difference_nm(stderr: &str) -> f64 {
    let note = stderr
        .lines()
        .find(|l| l.contains("note: knee_moment_nm: id's"))
        .unwrap_or_else(|| panic!("no note on the ID moment: {stderr}"));
    let (_, after) = note.split_once("differs from it by ").expect(note);
    after.split(' ').next().unwrap().parse().expect(note)
}

#[test]
fn the_committed_gait2392_output_imports_to_the_shank_s_balance_and_its_study_solves() {
    let dir = tempfile::tempdir().unwrap();
    let tables = |name: &str| trial(&format!("{name}.sto"));
    let mut args = import_args("gait2392", &trial("ik.mot"), &trial("grf.mot"), &tables);
    let gait = dir.path().join("my-gait.csv");
    args.extend([
        "--treadmill".into(),
        "--out".into(),
        gait.display().to_string(),
    ]);
    let run = kneesim_in(dir.path(), &args);
    let err = stderr(&run);
    assert!(run.status.success(), "{err}");
    // The stride is whole, its ground force and the belt as walking has them.
    assert!(!err.contains("warning"), "{err}");
    assert!(
        err.contains("imported 70 samples in the knee-loads format"),
        "{err}"
    );
    // The ID force is the moment about the knee's moving centre, off by
    // some 2.8 N·m RMS on this trial (a 50 N·m peak).
    let id = id_difference_nm(&err);
    assert!((2.0..4.0).contains(&id), "{err}");
    assert!(
        err.contains("gait2392's tibia translates with the knee angle"),
        "{err}"
    );

    // The same import with the knee's load from the balance.
    let shipped =
        std::fs::read_to_string(manifest().join("scenarios/mappings/gait2392.toml")).unwrap();
    let mapping = dir.path().join("balance.toml");
    std::fs::write(&mapping, balance_mapping(&shipped, "knee_r")).unwrap();
    let balance = dir.path().join("balance.csv");
    let mut args = import_args(
        &mapping.display().to_string(),
        &trial("ik.mot"),
        &trial("grf.mot"),
        &tables,
    );
    args.extend(["--table".into(), format!("balance={}", tables("balance"))]);
    args.extend([
        "--treadmill".into(),
        "--out".into(),
        balance.display().to_string(),
    ]);
    let run = kneesim_in(dir.path(), &args);
    assert!(run.status.success(), "{}", stderr(&run));
    let method = std::fs::read_to_string(tables("balance")).unwrap();
    assert!(method.contains("Newton-Euler balance of tibia_r, talus_r, calcn_r, toes_r"));
    assert_matches_the_balance(&gait, &balance, SUBJECT01_KG, "gait2392 subject01");

    // The recommended knee solves the subject's whole stride.
    let copy = kneesim_in(
        dir.path(),
        &[
            "scenarios",
            "--copy",
            "physiological",
            "--gait",
            "my-gait.csv",
            "--mass-kg",
            "72.6",
            "--out",
            "my-knee.toml",
        ]
        .map(String::from),
    );
    let err = stderr(&copy);
    assert!(copy.status.success(), "{err}");
    assert!(!err.contains("warning"), "{err}");
    assert_healthy_solves(&dir.path().join("my-knee.toml"), 70);
}

/// `paper`'s healthy knee follows Winter's subject's normal activation and
/// does not solve this subject's mid-stance; its copy says so and names the
/// knees that do.
#[test]
fn a_copy_whose_healthy_knee_does_not_solve_the_subject_says_what_to_choose() {
    let dir = tempfile::tempdir().unwrap();
    let tables = |name: &str| trial(&format!("{name}.sto"));
    let mut args = import_args("gait2392", &trial("ik.mot"), &trial("grf.mot"), &tables);
    args.extend(["--treadmill".into(), "--out".into(), "my-gait.csv".into()]);
    assert!(kneesim_in(dir.path(), &args).status.success());
    let copy = kneesim_in(
        dir.path(),
        &[
            "scenarios",
            "--copy",
            "paper",
            "--gait",
            "my-gait.csv",
            "--out",
            "paper-knee.toml",
        ]
        .map(String::from),
    );
    let err = stderr(&copy);
    assert!(copy.status.success(), "{err}");
    let study = Scenario::load(&dir.path().join("paper-knee.toml"))
        .unwrap()
        .run_study();
    let solved = study.condition("healthy").unwrap().count(Status::Solved);
    assert!(
        solved < 70,
        "paper's healthy knee now solves the subject: {err}"
    );
    assert!(
        err.contains(&format!(
            "warning: the healthy knee of paper-knee solves {solved} of 70 samples of my-gait.csv: unsolved from"
        )),
        "{err}"
    );
    assert!(err.contains("normal activation curve"), "{err}");
    assert!(
        err.contains("kneesim scenarios --copy physiological --gait my-gait.csv"),
        "{err}"
    );
}

/// The numbers of an OpenSim table, row by row.
fn numbers(path: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (_, body) = text.split_once("endheader").expect("an OpenSim table");
    body.lines()
        .skip(2)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|c| c.parse().unwrap()).collect())
        .collect()
}

/// What the step prints after `prefix` on a line of its own.
fn printed_after<'a>(err: &'a str, prefix: &str) -> &'a str {
    err.lines()
        .find_map(|l| l.strip_prefix(prefix))
        .unwrap_or_else(|| panic!("no {prefix:?} in {err}"))
}

/// A printed command line as arguments (its paths hold no spaces here).
fn command_args(line: &str) -> Vec<String> {
    let line = line.strip_prefix("kneesim ").expect(line);
    line.split(' ')
        .map(|a| a.trim_matches('\'').to_string())
        .collect()
}

/// The README's four commands from the step's own output: `kneesim
/// opensim`, the import it prints (with the markers' tables it names and,
/// for a treadmill trial, `--treadmill`), the copy it prints, the study.
/// Returns the step's output folder.
fn four_commands(
    dir: &Path,
    model: &str,
    ik: &str,
    loads: &str,
    treadmill: bool,
    python: &str,
) -> (PathBuf, Output) {
    let out = dir.join("tables");
    let step = kneesim_in(
        dir,
        &[
            "opensim",
            "--model",
            model,
            "--ik",
            ik,
            "--external-loads",
            loads,
            "--out",
            &out.display().to_string(),
            "--python",
            python,
        ]
        .map(String::from),
    );
    let err = stderr(&step);
    assert!(step.status.success(), "{err}");
    assert!(!err.contains("warning"), "{err}");
    // OpenSim's own messages go to the output folder, not the working one.
    assert!(out.join("opensim.log").is_file());
    assert!(!dir.join("opensim.log").exists());
    let mut import = command_args(printed_after(&err, "kneesim: next: "));
    assert!(
        err.contains("(add --treadmill for a trial on a treadmill"),
        "{err}"
    );
    if treadmill {
        import.push("--treadmill".into());
    }
    let run = kneesim_in(dir, &import);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(!stderr(&run).contains("warning"), "{}", stderr(&run));
    let copy = command_args(printed_after(&err, "kneesim: then: "));
    let run = kneesim_in(dir, &copy);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(!stderr(&run).contains("warning"), "{}", stderr(&run));
    let study = kneesim_in(
        dir,
        &["study", "--scenario", "my-knee.toml"].map(String::from),
    );
    assert!(study.status.success(), "{}", stderr(&study));
    assert_healthy_solves(&dir.join("my-knee.toml"), 70);
    (out, step)
}

#[test]
fn the_opensim_step_on_the_gait2392_trial_writes_the_committed_tables_and_its_commands_study_it() {
    let Some(python) = python_with_opensim() else {
        skipped(
            "the OpenSim step on gait2392 subject01: no Python here imports opensim (pip install opensim)",
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let (out, _) = four_commands(
        dir.path(),
        &trial("model.osim"),
        &trial("ik.mot"),
        &trial("grf.xml"),
        true,
        &python,
    );
    // OpenSim writes the committed tables again, to its printed precision.
    for name in ["id", "jr", "knee", "ankle", "heel", "balance"] {
        let file = format!("{name}.sto");
        let (ours, committed) = (numbers(&out.join(&file)), numbers(Path::new(&trial(&file))));
        assert_eq!(ours.len(), committed.len(), "{file}");
        for (a, b) in ours.iter().flatten().zip(committed.iter().flatten()) {
            assert!(
                (a - b).abs() <= 1e-6 * b.abs().max(1.0),
                "{file}: {a} against {b}"
            );
        }
    }
    let summary = std::fs::read_to_string(out.join("tables.json")).unwrap();
    assert!(summary.contains("\"knee_joint\": \"knee_r\""), "{summary}");
}

/// The Rajagopal 2015 walking pipeline of opensim-org/opensim-models:
/// Scale and IK by OpenSim (tests/opensim/rajagopal_scale_ik.py), then the
/// four commands with the shipped `rajagopal2015` mapping, and the knee's
/// load against the balance.
#[test]
fn the_rajagopal_walking_pipeline_through_scale_ik_and_the_four_commands() {
    let Some(python) = python_with_opensim() else {
        skipped(
            "the Rajagopal 2015 pipeline: no Python here imports opensim (pip install opensim)",
        );
        return;
    };
    let Some(models) = std::env::var_os("KNEESIM_OPENSIM_MODELS").map(PathBuf::from) else {
        skipped(
            "the Rajagopal 2015 pipeline: KNEESIM_OPENSIM_MODELS does not name a checkout of opensim-org/opensim-models",
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let pipeline = dir.path().join("Rajagopal");
    copy_tree(&models.join("Pipelines/Rajagopal"), &pipeline);
    std::fs::copy(
        models.join("Models/Rajagopal/Rajagopal2016.osim"),
        pipeline.join("generic_unscaled.osim"),
    )
    .unwrap();
    let scale_ik = Command::new(&python)
        .arg(manifest().join("tests/opensim/rajagopal_scale_ik.py"))
        .arg(&pipeline)
        .output()
        .unwrap();
    assert!(scale_ik.status.success(), "{}", stderr(&scale_ik));
    let at = |p: &str| pipeline.join(p).display().to_string();
    let (out, step) = four_commands(
        dir.path(),
        &at("Scale/subject_scaled_walk.osim"),
        &at("IK/results_walk/ik_output_walk.mot"),
        &at("ID/grf_walk.xml"),
        false,
        &python,
    );
    let err = stderr(&step);
    assert!(err.contains("--mapping rajagopal2015"), "{err}");
    assert!(err.contains("walker_knee_r"), "{err}");
    // The knee's load against the step's balance, through the shipped mapping.
    let shipped =
        std::fs::read_to_string(manifest().join("scenarios/mappings/rajagopal2015.toml")).unwrap();
    let mapping = dir.path().join("balance.toml");
    std::fs::write(&mapping, balance_mapping(&shipped, "walker_knee_r")).unwrap();
    let tables = |name: &str| out.join(format!("{name}.sto")).display().to_string();
    let mut args = import_args(
        &mapping.display().to_string(),
        &at("IK/results_walk/ik_output_walk.mot"),
        &at("ExpData/grf_walk.mot"),
        &tables,
    );
    args.extend(["--table".into(), format!("balance={}", tables("balance"))]);
    args.extend(["--out".into(), "balance.csv".into()]);
    let run = kneesim_in(dir.path(), &args);
    assert!(run.status.success(), "{}", stderr(&run));
    let summary = std::fs::read_to_string(out.join("tables.json")).unwrap();
    let mass: f64 = summary
        .split_once("\"mass_kg\": ")
        .and_then(|(_, r)| r.split([',', '\n']).next())
        .and_then(|m| m.trim().parse().ok())
        .expect("tables.json names the mass");
    assert_matches_the_balance(
        &dir.path().join("my-gait.csv"),
        &dir.path().join("balance.csv"),
        mass,
        "Rajagopal 2015 walk",
    );
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).unwrap();
        }
    }
}

/// A treadmill trial warns that the flat foot moves until `--treadmill`
/// says so; `--heel-strikes` cuts the stride without the ground forces'
/// table, and `--toe-off` then marks toe-off.
#[test]
fn the_belt_and_the_heel_strikes_can_be_given() {
    let dir = tempfile::tempdir().unwrap();
    let tables = |name: &str| trial(&format!("{name}.sto"));
    let run = |extra: &[&str], grf: bool| {
        let mut args = import_args("gait2392", &trial("ik.mot"), &trial("grf.mot"), &tables);
        if !grf {
            let at = args.iter().position(|a| a.starts_with("grf=")).unwrap();
            args.drain(at - 1..=at);
        }
        args.extend(extra.iter().map(|a| a.to_string()));
        kneesim_in(dir.path(), &args)
    };
    let on_the_lab_floor = run(&["--out", "floor.csv"], true);
    let err = stderr(&on_the_lab_floor);
    assert!(on_the_lab_floor.status.success(), "{err}");
    assert!(err.contains("warning: the ankle moves at"), "{err}");
    assert!(err.contains("say so with --treadmill"), "{err}");

    // The belt's speed, given: near the ankle's own (about 1.1 m/s) quiet,
    // far from it a warning that names it.
    let at_speed = run(&["--treadmill", "1.2", "--out", "belt.csv"], true);
    assert!(
        !stderr(&at_speed).contains("warning"),
        "{}",
        stderr(&at_speed)
    );
    let too_slow = run(&["--treadmill", "0.5", "--out", "slow.csv"], true);
    assert!(
        stderr(&too_slow).contains("against the belt (0.50 m/s)"),
        "{}",
        stderr(&too_slow)
    );
    // Another contact column, named: here the left foot's, a stride later.
    let left = run(
        &[
            "--treadmill",
            "--contact-column",
            "1_ground_force_vy",
            "--out",
            "left.csv",
        ],
        true,
    );
    assert!(left.status.success(), "{}", stderr(&left));
    let text = std::fs::read_to_string(dir.path().join("left.csv")).unwrap();
    assert!(text.contains("(where 1_ground_force_vy of "), "{text}");

    let by_contact = run(&["--treadmill", "--out", "contact.csv"], true);
    assert!(by_contact.status.success(), "{}", stderr(&by_contact));
    let cycle = std::fs::read_to_string(dir.path().join("contact.csv")).unwrap();
    // "heel strikes at A s and B s (…), toe-off at C s"
    let times = |after: &str| -> String {
        let (_, rest) = cycle.split_once(after).unwrap();
        rest.split(' ').next().unwrap().to_string()
    };
    let (first, second, toe_off) = (
        times("heel strikes at "),
        times(" s and "),
        times("toe-off at "),
    );
    let strikes = format!("{first},{second}");
    let without_toe_off = run(
        &[
            "--treadmill",
            "--heel-strikes",
            &strikes,
            "--out",
            "by-hand.csv",
        ],
        false,
    );
    let err = stderr(&without_toe_off);
    assert!(without_toe_off.status.success(), "{err}");
    assert!(err.contains("warning: no toe-off"), "{err}");
    let by_hand = run(
        &[
            "--treadmill",
            "--heel-strikes",
            &strikes,
            "--toe-off",
            &toe_off,
            "--out",
            "by-hand.csv",
            "--force",
        ],
        false,
    );
    let err = stderr(&by_hand);
    assert!(by_hand.status.success(), "{err}");
    assert!(!err.contains("warning"), "{err}");
    let (a, b) = (
        Table::read(&dir.path().join("contact.csv")),
        Table::read(&dir.path().join("by-hand.csv")),
    );
    // The same stride, its heel strikes given to 6 digits.
    for (rms, worst) in knee_load_differences(&a, &b) {
        assert!(rms < 0.5 && worst < 2.0, "{rms} {worst}");
    }
    // Toe-off at 63.8% of the stride: sample 44 of 0–69.
    assert_eq!(a.text(44, "event"), "TOR");
    assert_eq!(b.text(44, "event"), "TOR");
}

/// Where the ExternalLoads apply to the right foot a column the mapping does
/// not look for, the step names it in the import command it prints, and that
/// command imports the right foot's stride.
#[test]
fn the_opensim_step_names_a_right_foot_column_the_mapping_does_not_know() {
    let Some(python) = python_with_opensim() else {
        skipped(
            "the OpenSim step's --contact-column: no Python here imports opensim (pip install opensim)",
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let rename = |text: &str| {
        text.replace("\tground_force_", "\tR_ground_force_")
            .replace("\tground_torque_", "\tR_ground_torque_")
            .replace("> ground_force_", "> R_ground_force_")
            .replace("> ground_torque_", "> R_ground_torque_")
    };
    for file in ["model.osim", "ik.mot"] {
        std::fs::copy(trial(file), dir.path().join(file)).unwrap();
    }
    for file in ["grf.mot", "grf.xml"] {
        let text = std::fs::read_to_string(trial(file)).unwrap();
        let renamed = rename(&text);
        assert_ne!(renamed, text, "{file}");
        std::fs::write(dir.path().join(file), renamed).unwrap();
    }
    let at = |f: &str| dir.path().join(f).display().to_string();
    let step = kneesim_in(
        dir.path(),
        &[
            "opensim",
            "--model",
            &at("model.osim"),
            "--ik",
            &at("ik.mot"),
            "--external-loads",
            &at("grf.xml"),
            "--out",
            "tables",
            "--python",
            &python,
        ]
        .map(String::from),
    );
    let err = stderr(&step);
    assert!(step.status.success(), "{err}");
    let next = printed_after(&err, "kneesim: next: ");
    assert!(
        next.contains("--contact-column R_ground_force_vy"),
        "{next}"
    );
    let mut import = command_args(next);
    import.push("--treadmill".into());
    let run = kneesim_in(dir.path(), &import);
    assert!(run.status.success(), "{}", stderr(&run));
    let text = std::fs::read_to_string(dir.path().join("my-gait.csv")).unwrap();
    assert!(
        text.contains("heel strikes at 0.618178 s and 1.85222 s"),
        "{text}"
    );
}
