//! Calibration end to end: the fit recovers parameters it generated its own
//! targets from, the command is reproducible, its errors are located, and the
//! embedded default is exactly what the documented calibration writes.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use kneesim::calibrate::{Calibration, Penalties, Progress, SearchOptions, TargetKind, TargetSet};
use kneesim::scenario::Scenario;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn kneesim<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("kneesim runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The substitute scenario with `table` as its `[calibration]` table.
fn substitute_with_calibration(table: &str) -> String {
    let text = std::fs::read_to_string(root().join("scenarios/substitute.toml")).unwrap();
    let head = text
        .split("\n[calibration]")
        .next()
        .unwrap()
        .trim_end_matches(|c| c != '\n');
    // Drop the comment block that introduces the table.
    let head = head
        .rsplit_once("\n# The parameters a calibration may fit")
        .map_or(head, |(h, _)| h);
    format!("{head}\n[calibration]\n{table}")
}

fn published_targets() -> TargetSet {
    TargetSet::load(&root().join("scenarios/targets/paper-healthy.toml")).unwrap()
}

#[test]
fn the_fit_recovers_the_parameters_its_targets_came_from() {
    let table = "\"condyle.centre-mm[0]\" = [0.0, 20.0]\n\
                 \"ligaments.mcl.reference-strain\" = [-0.05, 0.08]\n\
                 \"quadriceps.vasti.mif-n\" = [3000.0, 6000.0]\n";
    let text = substitute_with_calibration(table);
    let dir = root().join("scenarios");
    let start = Scenario::parse("generated.toml", &text, Some(&dir)).unwrap();
    assert_eq!(start.calibration.len(), 3);

    // The "true" knee, and the targets it produces.
    let truth = [11.0, 0.04, 4000.0];
    let published = published_targets();
    let generator = Calibration::new(start.clone(), published.clone()).unwrap();
    let true_study = generator.evaluate(&truth).expect("valid values").study;
    let mut targets = published.clone();
    targets.targets = published
        .targets
        .iter()
        .filter(|t| matches!(t.kind, TargetKind::Peak { .. }))
        .filter_map(|t| t.measured_on(&true_study))
        .collect();
    assert!(
        targets.targets.len() >= 6,
        "{} targets",
        targets.targets.len()
    );
    // Only the targets: the true knee's own infeasible samples are not errors.
    targets.penalties = Penalties {
        infeasible: 0.0,
        unreachable: 0.0,
    };

    let calibration = Calibration::new(start, targets).unwrap();
    let initial = calibration.initial_values();
    assert_eq!(
        initial,
        vec![5.6, 0.0, 4723.0],
        "starts from the substitute values"
    );
    assert!(calibration.cost(&initial) > 1e-2);
    let options = SearchOptions {
        starts: 2,
        iterations: 300,
        cost_tolerance: 1e-12,
        ..SearchOptions::default()
    };
    let result = calibration.run(&options, &Progress::default());
    assert!(result.cost < 1e-6, "cost {}", result.cost);
    let tolerance = [0.05, 1e-3, 5.0];
    for ((got, want), tol) in result.best.iter().zip(truth).zip(tolerance) {
        assert!(
            (got - want).abs() < tol,
            "fitted {:?}, true {truth:?}",
            result.best
        );
    }
}

/// A scenario's text naming the gait data by absolute path, so that it loads
/// from a temporary folder.
fn with_absolute_gait(text: &str) -> String {
    let gait = root().join("scenarios/gait/winter-normal.csv");
    text.replace(
        "gait = \"gait/winter-normal.csv\"",
        &format!("gait = {:?}", gait.display().to_string()),
    )
}

/// A small calibration for the command-line tests: two free parameters, a
/// short search.
fn small_scenario(dir: &Path) -> PathBuf {
    let text = with_absolute_gait(&substitute_with_calibration(
        "\"condyle.centre-mm[0]\" = [0.0, 20.0]\n\"quadriceps.vasti.mif-n\" = [3000.0, 6000.0]\n",
    ));
    let path = dir.join("small.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kneesim-calibrate-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn calibrate_small(scenario: &Path, out: &Path, seed: &str) -> Output {
    calibrate_small_with(scenario, out, seed, &[])
}

fn calibrate_small_with(scenario: &Path, out: &Path, seed: &str, more: &[&str]) -> Output {
    calibrate_search(scenario, out, seed, ("3", "25"), more)
}

/// `kneesim calibrate` of `scenario` to the published targets with this
/// many starts and iterations.
fn calibrate_search(
    scenario: &Path,
    out: &Path,
    seed: &str,
    (starts, iterations): (&str, &str),
    more: &[&str],
) -> Output {
    let mut args = vec![
        "calibrate",
        "--scenario",
        scenario.to_str().unwrap(),
        "--targets",
        "scenarios/targets/paper-healthy.toml",
        "--out",
        out.to_str().unwrap(),
        "--seed",
        seed,
        "--starts",
        starts,
        "--iterations",
        iterations,
    ];
    args.extend(more);
    kneesim(&args)
}

/// The starts' design is the fitted file's to record: the header's command
/// names it, and each design writes the same file again from its seed.
#[test]
fn the_start_design_is_recorded_and_each_writes_the_same_fit_again() {
    let dir = temp_dir("design");
    let scenario = small_scenario(&dir);
    let read = |p: &Path| std::fs::read_to_string(p).unwrap();
    let run = |name: &str, more: &[&str]| {
        let out = dir.join(name);
        let o = calibrate_small_with(&scenario, &out, "5", more);
        assert!(o.status.success(), "{}", stderr(&o));
        read(&out)
    };
    let latin = run("latin.toml", &[]);
    assert!(
        latin.contains("--starts 3 --start-design latin-hypercube"),
        "{latin}"
    );
    assert_eq!(
        run("latin-again.toml", &["--start-design", "latin-hypercube"]),
        latin
    );
    let uniform = run("uniform.toml", &["--start-design", "uniform"]);
    assert!(
        uniform.contains("--starts 3 --start-design uniform"),
        "{uniform}"
    );
    assert_eq!(
        run("uniform-again.toml", &["--start-design", "uniform"]),
        uniform
    );
    let o = calibrate_small_with(
        &scenario,
        &dir.join("x.toml"),
        "5",
        &["--start-design", "sobol"],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("latin-hypercube"), "{}", stderr(&o));
}

#[test]
fn the_same_seed_writes_the_same_fit() {
    let dir = temp_dir("seed");
    let scenario = small_scenario(&dir);
    let (a, b, c) = (dir.join("a.toml"), dir.join("b.toml"), dir.join("c.toml"));
    for (out, seed) in [(&a, "5"), (&b, "5"), (&c, "6")] {
        let o = calibrate_small(&scenario, out, seed);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let read = |p: &Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(read(&a), read(&b));
    // The fitted file loads, holds the fitted values with their comments and
    // keeps the calibration table.
    let fitted = Scenario::load(&a).unwrap();
    assert_eq!(fitted.calibration.len(), 2);
    assert!(read(&a).contains("calibrated within [0.0, 20.0], was 5.6"));
    assert!(read(&a).contains("--seed 5"));
    // Another seed starts elsewhere (its file's header says so at least).
    assert_ne!(read(&a), read(&c));
}

#[test]
fn the_command_prints_the_fit_table_and_keeps_existing_files() {
    let dir = temp_dir("table");
    let scenario = small_scenario(&dir);
    let out = dir.join("fit.toml");
    let o = calibrate_small_with(&scenario, &out, "1", &["--name", "my-fit"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // The fitted knee's statuses, under the name it is written with.
    assert!(
        stderr(&o).contains("\nkneesim: my-fit / healthy: "),
        "{}",
        stderr(&o)
    );
    let text = String::from_utf8(o.stdout.clone()).unwrap();
    for target in published_targets().targets {
        assert!(
            text.contains(&target.name),
            "no row for {}:\n{text}",
            target.name
        );
    }
    for needle in [
        "published",
        "fitted",
        "error",
        "condyle.centre-mm[0]",
        "targets met within 15%",
    ] {
        assert!(text.contains(needle), "no {needle:?}:\n{text}");
    }
    assert!(
        stderr(&o).contains("evaluations, best cost"),
        "{}",
        stderr(&o)
    );
    // A second run does not replace the file without --force.
    let before = std::fs::read_to_string(&out).unwrap();
    let again = calibrate_small(&scenario, &out, "2");
    assert!(!again.status.success());
    assert!(
        stderr(&again).contains("exists; give --force"),
        "{}",
        stderr(&again)
    );
    assert_eq!(std::fs::read_to_string(&out).unwrap(), before);
}

#[test]
fn calibration_errors_name_the_file_and_field() {
    let dir = temp_dir("errors");
    // No [calibration] table.
    let plain = dir.join("plain.toml");
    let text =
        with_absolute_gait(&substitute_with_calibration("").replace("\n[calibration]\n", "\n"));
    std::fs::write(&plain, text).unwrap();
    let o = kneesim(&[
        "calibrate",
        "--scenario",
        plain.to_str().unwrap(),
        "--targets",
        "scenarios/targets/paper-healthy.toml",
        "--out",
        dir.join("x.toml").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("declares no free parameters"),
        "{}",
        stderr(&o)
    );

    // Targets naming a condition the scenario does not have, or an unknown
    // output: the file, line and field.
    let scenario = small_scenario(&dir);
    let targets =
        std::fs::read_to_string(root().join("scenarios/targets/paper-healthy.toml")).unwrap();
    for (old, new, expect) in [
        (
            "condition = \"healthy\"\noutput = \"tf_contact_n\"",
            "condition = \"intact\"\noutput = \"tf_contact_n\"",
            ":76:13: `target[5].condition`: no condition named \"intact\": expected one of healthy, acld, comp50, comp100",
        ),
        (
            "output = \"pf_contact_n\"",
            "output = \"pf_force\"",
            ":86:10: `target[6].output`: unknown output \"pf_force\"",
        ),
        (
            "kind = \"range\"\nwindow-pct",
            "kind = \"between\"\nwindow-pct",
            "`target[10].kind`: unknown kind \"between\"",
        ),
    ] {
        let bad = dir.join("bad-targets.toml");
        let changed = targets.replacen(old, new, 1);
        assert_ne!(changed, targets, "{old}");
        std::fs::write(&bad, changed).unwrap();
        let o = kneesim(&[
            "calibrate",
            "--scenario",
            scenario.to_str().unwrap(),
            "--targets",
            bad.to_str().unwrap(),
            "--out",
            dir.join("y.toml").to_str().unwrap(),
        ]);
        assert!(!o.status.success());
        assert!(
            stderr(&o).contains("bad-targets.toml") && stderr(&o).contains(expect),
            "expected {expect:?} in {}",
            stderr(&o)
        );
    }
}

/// The calibrated built-ins (`scenarios/paper.toml`, the default;
/// `scenarios/paper-gastrocnemius.toml`; `scenarios/physiological.toml`) are
/// fits of the quality their headers record: the calibration a header names,
/// run again, meets as many targets and reaches a cost within
/// [`SAME_FIT`] of the recorded one. Not the same bytes: a change to the
/// solver's last digits may move a fit within its basin, and the file is
/// data, not a cache of the command.
#[test]
fn the_published_study_is_the_documented_calibration() {
    assert_written_by_its_header("scenarios/paper.toml");
}

#[test]
fn the_calibrated_knee_with_a_gastrocnemius_is_the_documented_calibration() {
    assert_written_by_its_header("scenarios/paper-gastrocnemius.toml");
}

#[test]
fn the_physiological_knee_is_the_documented_calibration() {
    assert_written_by_its_header("scenarios/physiological.toml");
}

/// The built-in physiological knee meets every in-vivo target within the
/// targets' tolerance, its forces read in the subject's body weights.
#[test]
fn the_physiological_knee_carries_what_a_living_knee_carries() {
    let scenario =
        Scenario::from_builtin(kneesim::scenario::builtin::builtin("physiological").unwrap());
    let mut targets =
        TargetSet::load(&root().join("scenarios/targets/in-vivo-walking.toml")).unwrap();
    let body_weight = scenario.body_weight_n().expect("a subject mass");
    assert!((body_weight - 56.7 * 9.81).abs() < 1e-9);
    targets
        .resolve_units(Some(body_weight), &scenario.source)
        .unwrap();
    let study = scenario.run_study();
    for t in &targets.targets {
        let r = t.evaluate(&study);
        assert!(
            r.error.abs() <= targets.tolerance,
            "{}: fitted {:?} ({}), error {:+.1}%",
            t.name,
            r.fitted,
            t.published(),
            r.error * 100.0
        );
    }
    // The forces are compared in body weights: the late-stance peak is
    // 2.1-2.9 BW, not 2.1-2.9 N.
    let late = targets
        .targets
        .iter()
        .find(|t| t.name == "TF peak, late stance")
        .unwrap();
    let fitted = late.evaluate(&study).fitted.unwrap();
    assert!((2.1..=2.9).contains(&fitted), "{fitted}");
}

/// A target in body weights needs the scenario's subject: without one the
/// calibration is refused before it starts, naming the target.
#[test]
fn targets_in_body_weights_need_the_subject_mass() {
    let dir = temp_dir("no-subject");
    let text =
        std::fs::read_to_string(root().join("scenarios/substitute-physiological.toml")).unwrap();
    let start = text.find("[subject]").unwrap();
    let end = start + text[start..].find("[plateau]").unwrap();
    let scenario = dir.join("no-subject.toml");
    std::fs::write(
        &scenario,
        with_absolute_gait(&format!("{}{}", &text[..start], &text[end..])),
    )
    .unwrap();
    let o = kneesim(&[
        "calibrate",
        "--scenario",
        scenario.to_str().unwrap(),
        "--targets",
        "scenarios/targets/in-vivo-walking.toml",
        "--out",
        dir.join("fit.toml").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("in-vivo-walking.toml:"), "{e}");
    assert!(e.contains("`target[0].unit`"), "{e}");
    assert!(e.contains("add `[subject] mass-kg"), "{e}");
    assert!(!dir.join("fit.toml").exists());
}

fn assert_written_by_its_header(file: &str) {
    let paper = std::fs::read_to_string(root().join(file)).unwrap();
    let command = paper
        .lines()
        .find_map(|l| l.strip_prefix("# Written by `kneesim calibrate "))
        .and_then(|l| l.split('`').next())
        .unwrap_or_else(|| panic!("{file} names the calibration that wrote it"));
    let dir = temp_dir(
        file.trim_start_matches("scenarios/")
            .trim_end_matches(".toml"),
    );
    let out = dir.join("paper.toml");
    let mut args: Vec<String> = vec!["calibrate".into()];
    args.extend(command.split_whitespace().map(str::to_string));
    // The description holds spaces: it is passed as written in the file.
    let description = paper
        .lines()
        .find_map(|l| l.strip_prefix("description = "))
        .and_then(|d| d.split("  #").next())
        .map(|d| d.trim().trim_matches('"').to_string())
        .unwrap();
    args.extend([
        "--description".into(),
        description,
        "--out".into(),
        out.display().to_string(),
    ]);
    let o = kneesim(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let written = std::fs::read_to_string(&out).unwrap();
    let (cost, met) = recorded_fit(&paper);
    let (again, met_again) = recorded_fit(&written);
    assert_eq!(met_again, met, "{file}: targets met, run again");
    assert!(
        (again - cost).abs() <= SAME_FIT * cost.abs(),
        "{file}: cost {cost}, run again {again}"
    );
}

/// How close a calibration run again must come to the recorded cost: 1 %
/// (a chosen value, the same as a start counted as reaching the best).
const SAME_FIT: f64 = 0.01;

/// The cost and the targets met a fitted file's header records.
fn recorded_fit(text: &str) -> (f64, String) {
    let line = text
        .lines()
        .find_map(|l| l.strip_prefix("# Fit: cost "))
        .expect("a fitted file records its fit");
    let cost = line.split_whitespace().next().unwrap().parse().unwrap();
    let met = line
        .split(", ")
        .find(|part| part.ends_with("targets met"))
        .expect("the targets met")
        .to_string();
    (cost, met)
}

/// `--keep-fits DIR`: every distinct fit the starts found is written as a
/// scenario whose header gives its cost and the targets it meets; each,
/// studied again against the same targets, gives its header's figures; the
/// first is the fit written to `--out`; `--keep-within` keeps the fits near
/// the best; a folder that cannot be one is refused before the fit.
#[test]
fn every_fit_kept_gives_its_headers_figures_again() {
    let dir = temp_dir("keep");
    let scenario = small_scenario(&dir);
    // Short searches from several starts: they end in distinct fits.
    let calibrate_small_with = |scenario: &Path, out: &Path, seed: &str, more: &[&str]| {
        calibrate_search(scenario, out, seed, ("4", "4"), more)
    };
    let fits = dir.join("fits");
    let out = dir.join("fit.toml");
    let o = calibrate_small_with(
        &scenario,
        &out,
        "2",
        &["--keep-fits", fits.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let said = stderr(&o);
    // "kept N of N distinct fits in …": every one, and more than one here.
    let counted: Vec<usize> = said
        .split("kept ")
        .nth(1)
        .unwrap()
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .take(2)
        .collect();
    assert_eq!(counted[0], counted[1], "{said}");
    assert!(counted[0] > 1, "{said}");
    let mut kept: Vec<PathBuf> = std::fs::read_dir(&fits)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    kept.sort();
    assert!(!kept.is_empty());
    let targets = TargetSet::load(&root().join("scenarios/targets/paper-healthy.toml")).unwrap();
    for (k, file) in kept.iter().enumerate() {
        let text = std::fs::read_to_string(file).unwrap();
        let header = text.lines().next().unwrap();
        assert!(
            header.starts_with(&format!("# Kept fit {} of {}", k + 1, kept.len())),
            "{header}"
        );
        let (cost, met, _) = kept_header(&text);
        let knee = Scenario::load(file).unwrap();
        assert_eq!(knee.name, format!("substitute-fit-{}", k + 1));
        let again = Calibration::new(knee, targets.clone()).unwrap();
        let evaluation = again.evaluate(&again.initial_values()).unwrap();
        assert!(
            (evaluation.cost - cost).abs() <= 1e-5,
            "{header}: {}",
            evaluation.cost
        );
        let tolerance = targets.tolerance;
        let met_again = evaluation
            .results
            .iter()
            .filter(|r| r.error.abs() <= tolerance + 1e-12)
            .count();
        assert_eq!(met_again, met, "{header}");
    }
    // The best kept fit is the fit written to --out (but for its name and
    // the line saying which fit it is).
    let body = |t: &str| {
        t.lines()
            .filter(|l| !l.starts_with("# Kept fit") && !l.starts_with("name = "))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(
        body(&std::fs::read_to_string(&kept[0]).unwrap()),
        body(&std::fs::read_to_string(&out).unwrap())
    );
    // Within 0 % of the best: the best alone.
    let near = dir.join("near");
    let o = calibrate_small_with(
        &scenario,
        &dir.join("fit2.toml"),
        "2",
        &["--keep-fits", near.to_str().unwrap(), "--keep-within", "0"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_dir(&near).unwrap().count(), 1);
    // A file where the folder would be: refused, nothing written.
    let o = calibrate_small_with(
        &scenario,
        &dir.join("fit3.toml"),
        "2",
        &["--keep-fits", out.to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not a folder"), "{}", stderr(&o));
    assert!(!dir.join("fit3.toml").exists());
    // Kept fits already there are kept, and nothing is written.
    let o = calibrate_small_with(
        &scenario,
        &dir.join("fit4.toml"),
        "2",
        &["--keep-fits", fits.to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!dir.join("fit4.toml").exists());
}

/// How near the best cost the shipped kept fits are (`--keep-within 200`:
/// at most three times the best's), as docs/calibration.md says.
const SHIPPED_WITHIN: &str = "200";

/// The cost, the targets met and the "of N" of a kept fit's first line.
fn kept_header(text: &str) -> (f64, usize, usize) {
    let header = text.lines().next().unwrap();
    let number = |after: &str| -> &str {
        header
            .split(after)
            .nth(1)
            .and_then(|c| c.split([' ', ',', ')']).next())
            .unwrap_or_else(|| panic!("{header}: no {after:?}"))
    };
    let met = header
        .split(", ")
        .find(|p| p.ends_with("targets met"))
        .and_then(|p| p.split(' ').next())
        .unwrap()
        .parse()
        .unwrap();
    (
        number("cost ").parse().unwrap(),
        met,
        number(" of ").parse().unwrap(),
    )
}

/// The kept fits shipped under scenarios/fits/ are what their command keeps:
/// each file's header figures are its own (studied again against the
/// targets), and the calibration its header names, run again with
/// `--keep-fits`, keeps as many fits, each meeting as many targets at a cost
/// within [`SAME_FIT`] of the shipped one.
#[test]
fn the_shipped_kept_fits_are_what_their_calibration_keeps() {
    for folder in ["paper", "paper-gastrocnemius"] {
        let dir = root().join("scenarios/fits").join(folder);
        let mut shipped: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        shipped.sort();
        assert!(!shipped.is_empty(), "{folder}");
        let first = std::fs::read_to_string(&shipped[0]).unwrap();
        let command = first
            .lines()
            .find_map(|l| l.strip_prefix("# Written by `kneesim calibrate "))
            .and_then(|l| l.split('`').next())
            .unwrap();
        let targets = command
            .split_whitespace()
            .skip_while(|w| *w != "--targets")
            .nth(1)
            .unwrap();
        let targets = TargetSet::load(&root().join(targets)).unwrap();
        for file in &shipped {
            let text = std::fs::read_to_string(file).unwrap();
            let (cost, met, _) = kept_header(&text);
            let knee = Scenario::load(file).unwrap();
            let again = Calibration::new(knee, targets.clone()).unwrap();
            let evaluation = again.evaluate(&again.initial_values()).unwrap();
            assert!(
                (evaluation.cost - cost).abs() <= 1e-5,
                "{}: cost {cost}, studied again {}",
                file.display(),
                evaluation.cost
            );
            assert_eq!(again.targets_met(&evaluation), met, "{}", file.display());
        }
        let out = temp_dir(&format!("shipped-{folder}"));
        let kept = out.join("fits");
        let mut args: Vec<String> = vec!["calibrate".into()];
        args.extend(command.split_whitespace().map(str::to_string));
        args.extend(
            [
                "--keep-fits",
                kept.to_str().unwrap(),
                "--keep-within",
                SHIPPED_WITHIN,
                "--out",
                out.join("fit.toml").to_str().unwrap(),
            ]
            .map(str::to_string),
        );
        let o = kneesim(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let mut written: Vec<PathBuf> = std::fs::read_dir(&kept)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        written.sort();
        let names = |files: &[PathBuf]| -> Vec<String> {
            files
                .iter()
                .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
                .collect()
        };
        assert_eq!(names(&written), names(&shipped), "{folder}: the fits kept");
        for (shipped, again) in shipped.iter().zip(&written) {
            let (cost, met, of) = kept_header(&std::fs::read_to_string(shipped).unwrap());
            let (cost_again, met_again, of_again) =
                kept_header(&std::fs::read_to_string(again).unwrap());
            let file = shipped.display();
            assert_eq!(
                (met_again, of_again),
                (met, of),
                "{file}: targets met, of N"
            );
            assert!(
                (cost_again - cost).abs() <= SAME_FIT * cost.abs(),
                "{file}: cost {cost}, run again {cost_again}"
            );
        }
    }
}
