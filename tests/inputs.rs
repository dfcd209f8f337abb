//! Bad input files the scenarios' and claims' tests do not cover, each
//! refused with the message users must read: targets files under
//! tests/fixtures/targets/ (read as `kneesim calibrate` reads them, `# expect:`
//! lines in each), gait files under tests/fixtures/gait/ (each named by a
//! scenario fixture that says what is expected), and shards under
//! tests/fixtures/shards/ (each `NAME.jsonl` with its `NAME.expect`), which
//! `kneesim robustness merge` refuses without a panic; the valid shards there
//! merge.

mod common;

use std::path::{Path, PathBuf};

use common::{assert_refused_as_bad_input, kneesim, stderr, stdout};
use kneesim::calibrate::TargetSet;
use kneesim::gait::GaitCycle;

fn fixture_dir(folder: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(folder)
}

/// The files of a fixture folder with extension `ext`, in order.
fn files(folder: &str, ext: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(fixture_dir(folder))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    files.sort();
    files
}

/// A path relative to the checkout, as the binary (run there) is given it.
fn relative(path: &Path) -> String {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR"))
        .unwrap()
        .display()
        .to_string()
}

/// The `# expect: ` lines of a text.
fn expectations(text: &str) -> Vec<&str> {
    text.lines()
        .filter_map(|l| l.strip_prefix("# expect: "))
        .collect()
}

#[test]
fn every_bad_targets_file_is_reported_with_file_line_and_field() {
    let files = files("targets", "toml");
    assert!(files.len() >= 8, "{} fixtures", files.len());
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let expected = expectations(&text);
        let name = path.display();
        assert!(!expected.is_empty(), "{name}: no `# expect:` lines");
        let e = match TargetSet::load(&path) {
            Ok(_) => panic!("{name}: accepted"),
            Err(e) => e.to_string(),
        };
        for x in expected {
            assert!(e.contains(x), "{name}: expected {x:?} in\n{e}");
        }
    }
}

#[test]
fn the_targets_files_of_the_project_load() {
    for path in files("../../scenarios/targets", "toml") {
        TargetSet::load(&path).unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Each bad gait file is refused when read on its own, and a scenario
/// fixture names it (tests/cli.rs checks what that scenario's error says).
#[test]
fn every_bad_gait_file_is_refused_and_named_by_a_scenario_fixture() {
    let files = files("gait", "csv");
    assert!(files.len() >= 10, "{} fixtures", files.len());
    let scenarios = common::fixtures("scenarios");
    // tests/cli.rs runs each; none may be lost.
    assert!(
        scenarios.len() >= 49,
        "{} scenario fixtures",
        scenarios.len()
    );
    let scenarios: Vec<String> = scenarios
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    for path in files {
        let file = path.file_name().unwrap().to_str().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let refused = GaitCycle::parse(file, &text).is_err();
        // Without a heel marker a gait file is valid; a gastrocnemius refuses it.
        assert_eq!(refused, file != "no-heel.csv", "{file}");
        let named = format!("gait = \"../gait/{file}\"");
        assert!(
            scenarios.iter().any(|s| s.contains(&named)),
            "no scenario fixture names {file}"
        );
    }
}

/// The valid shards of the fixtures, 1/2 and 2/2 of one small run.
fn valid_shards() -> [String; 2] {
    ["1-of-2", "2-of-2"].map(|k| format!("tests/fixtures/shards/valid/{k}.jsonl"))
}

#[test]
fn the_valid_shards_merge() {
    let [a, b] = valid_shards();
    let out = kneesim(&["robustness", "merge", &a, &b]);
    assert!(
        out.status.success(),
        "the valid shards no longer read (after a change of the shard format, write them again \
         with `kneesim robustness --samples 4 --shard K/2`): {}",
        stderr(&out)
    );
    assert!(stdout(&out).contains("4 knees studied"), "{}", stdout(&out));
}

/// Every corrupted shard is refused by `kneesim robustness merge` (with the
/// valid 2/2, so that only the fixture is at fault), without a panic, with
/// every line of its `.expect` file in the message.
#[test]
fn every_bad_shard_is_refused_with_file_line_and_field() {
    let files = files("shards", "jsonl");
    assert!(files.len() >= 12, "{} fixtures", files.len());
    let [_, second] = valid_shards();
    for path in files {
        let name = relative(&path);
        let expect = std::fs::read_to_string(path.with_extension("expect"))
            .unwrap_or_else(|e| panic!("{name}: no .expect file: {e}"));
        let expected: Vec<&str> = expect.lines().filter(|l| !l.is_empty()).collect();
        assert!(!expected.is_empty(), "{name}: nothing expected");
        let out = kneesim(&["robustness", "merge", &name, &second]);
        assert_refused_as_bad_input(&out, &name, &expected);
    }
}
