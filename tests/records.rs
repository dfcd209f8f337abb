//! Results as faithful records: no output lands on an input, every write is
//! atomic, existing outputs are replaced only when asked, a long run's
//! output is checked before the work, big runs are capped, the exit status
//! says what went wrong, and every result names what produced it — well
//! enough to run it again and get the same numbers.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{Table, kneesim, stderr, stdout};
use kneesim::provenance::Provenance;
use kneesim::scenario::Scenario;
use kneesim::tui::app::{App, Control, Focus};
use kneesim::tui::keymap::{Action, action_for, parse_keys};
use kneesim::tui::press;

const BAD_INPUT: i32 = 2;
const WORK_FAILED: i32 = 1;

/// A fresh folder holding copies of the project's scenarios (so that they can
/// be named as files, and written over if something went wrong).
fn workspace(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kneesim-records-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("gait")).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    for file in ["paper.toml", "substitute.toml"] {
        std::fs::copy(root.join(file), dir.join(file)).unwrap();
    }
    std::fs::copy(
        root.join("gait/winter-normal.csv"),
        dir.join("gait/winter-normal.csv"),
    )
    .unwrap();
    std::fs::copy(root.join("claims/paper.toml"), dir.join("claims.toml")).unwrap();
    std::fs::copy(
        root.join("targets/paper-healthy.toml"),
        dir.join("targets.toml"),
    )
    .unwrap();
    dir
}

/// `kneesim ARGS` run in `dir`.
fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// The names in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn assert_refused(out: &Output, status: i32, says: &[&str]) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(status), "{err}");
    for s in says {
        assert!(err.contains(s), "expected {s:?} in: {err}");
    }
}

#[test]
fn no_command_writes_over_one_of_its_inputs() {
    let dir = workspace("inputs");
    let before: Vec<(String, Vec<u8>)> = [
        "paper.toml",
        "gait/winter-normal.csv",
        "claims.toml",
        "targets.toml",
    ]
    .iter()
    .map(|f| (f.to_string(), std::fs::read(dir.join(f)).unwrap()))
    .collect();
    std::os::unix::fs::symlink(dir.join("paper.toml"), dir.join("link.toml")).unwrap();
    let cases: Vec<Vec<&str>> = vec![
        vec!["study", "--scenario", "paper.toml", "--out", "paper.toml"],
        vec![
            "study",
            "--scenario",
            "paper.toml",
            "--out",
            "./gait/../paper.toml",
            "--force",
        ],
        vec![
            "study",
            "--scenario",
            "paper.toml",
            "--out",
            "link.toml",
            "--force",
        ],
        vec![
            "study",
            "--scenario",
            "paper.toml",
            "--out",
            "gait/winter-normal.csv",
            "--force",
        ],
        vec![
            "solve",
            "--scenario",
            "paper.toml",
            "--out",
            "paper.toml",
            "--force",
        ],
        vec![
            "sweep",
            "--scenario",
            "paper.toml",
            "--vary",
            "plateau.slope-deg=7:8:1",
            "--out",
            "paper.toml",
            "--force",
        ],
        vec![
            "robustness",
            "--claims",
            "claims.toml",
            "--samples",
            "2",
            "--out",
            "claims.toml",
            "--force",
        ],
        vec![
            "calibrate",
            "--scenario",
            "substitute.toml",
            "--targets",
            "targets.toml",
            "--out",
            "targets.toml",
            "--force",
        ],
    ];
    for args in &cases {
        let out = run_in(&dir, args);
        assert_refused(&out, BAD_INPUT, &["this is the input", "the same file"]);
        assert!(stdout(&out).is_empty(), "{args:?}");
    }
    for (file, bytes) in &before {
        assert_eq!(
            &std::fs::read(dir.join(file)).unwrap(),
            bytes,
            "{file} was changed"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn merge_writes_over_none_of_its_shards() {
    let dir = workspace("merge");
    for k in ["1", "2"] {
        let out = run_in(
            &dir,
            &[
                "robustness",
                "--samples",
                "4",
                "--shard",
                &format!("{k}/2"),
                "--out",
                &format!("s{k}.jsonl"),
            ],
        );
        assert!(out.status.success(), "{}", stderr(&out));
    }
    let shard = std::fs::read(dir.join("s1.jsonl")).unwrap();
    let out = run_in(
        &dir,
        &[
            "robustness",
            "merge",
            "s1.jsonl",
            "s2.jsonl",
            "--out",
            "s1.jsonl",
            "--force",
        ],
    );
    assert_refused(&out, BAD_INPUT, &["s1.jsonl: this is the input s1.jsonl"]);
    assert_eq!(std::fs::read(dir.join("s1.jsonl")).unwrap(), shard);
    // Written elsewhere, the merged report names both shards.
    let out = run_in(
        &dir,
        &[
            "robustness",
            "merge",
            "s1.jsonl",
            "s2.jsonl",
            "--out",
            "report.txt",
        ],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let report = std::fs::read_to_string(dir.join("report.txt")).unwrap();
    assert!(
        report.contains("# shard: s1.jsonl (sha256 ") && report.contains("# shard: s2.jsonl"),
        "{report}"
    );
    // Shards run with an edit: the merged report names the scenario as read
    // and the edit, as the unsharded run's would.
    let set = "conditions[3].activation.compensate.fraction=0.7";
    for k in ["1", "2"] {
        let out = run_in(
            &dir,
            &[
                "robustness",
                "--samples",
                "4",
                "--set",
                set,
                "--shard",
                &format!("{k}/2"),
                "--out",
                &format!("e{k}.jsonl"),
            ],
        );
        assert!(out.status.success(), "{}", stderr(&out));
    }
    let out = run_in(
        &dir,
        &[
            "robustness",
            "merge",
            "e1.jsonl",
            "e2.jsonl",
            "--out",
            "edited.txt",
        ],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let report = std::fs::read_to_string(dir.join("edited.txt")).unwrap();
    let sha = Scenario::embedded().sha256();
    assert!(report.contains(&format!("(sha256 {sha})")), "{report}");
    assert!(
        report.contains("# edit: conditions[3].activation.compensate.fraction = 0.7 (was 1.0)"),
        "{report}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_existing_output_is_replaced_only_with_force() {
    let dir = workspace("force");
    std::fs::write(dir.join("out.csv"), "keep me").unwrap();
    let out = run_in(&dir, &["study", "--format", "csv", "--out", "out.csv"]);
    assert_refused(&out, BAD_INPUT, &["out.csv: exists; give --force"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("out.csv")).unwrap(),
        "keep me"
    );
    let out = run_in(
        &dir,
        &["study", "--format", "csv", "--out", "out.csv", "--force"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(Table::read(&dir.join("out.csv")).rows.len() > 10);
    // --force names an output: alone it is a usage error.
    let out = run_in(&dir, &["study", "--force"]);
    assert_eq!(out.status.code(), Some(BAD_INPUT));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A write that fails half-way (a file-size limit, as a full disk would)
/// leaves the previous file as it was and no partial file beside it.
#[test]
fn a_failed_write_keeps_the_previous_file_whole() {
    let dir = workspace("ulimit");
    let commands = [
        "study --format json",
        "solve --format csv",
        "sweep --vary plateau.slope-deg=7:8:1 --format csv",
        "robustness --samples 2 --format json",
        "robustness --samples 2 --shard 1/1",
    ];
    for command in commands {
        std::fs::write(dir.join("out.txt"), "the previous results\n").unwrap();
        let before = listing(&dir);
        // 1 block of 512 bytes: every one of these results is larger.
        let out = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "ulimit -f 1; exec \"$0\" {command} --out out.txt --force"
            ))
            .arg(env!("CARGO_BIN_EXE_kneesim"))
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_refused(&out, WORK_FAILED, &["out.txt: cannot write", "unchanged"]);
        assert_eq!(
            std::fs::read_to_string(dir.join("out.txt")).unwrap(),
            "the previous results\n",
            "{command}"
        );
        assert_eq!(listing(&dir), before, "{command}: a partial file is left");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An output that cannot be written is found before the work, not after a
/// fit of many seconds.
#[test]
fn calibrate_checks_its_output_before_it_fits() {
    let dir = workspace("calibrate");
    let out = run_in(
        &dir,
        &[
            "calibrate",
            "--scenario",
            "substitute.toml",
            "--targets",
            "targets.toml",
            "--out",
            "no-such-folder/fit.toml",
        ],
    );
    assert_refused(
        &out,
        WORK_FAILED,
        &["no-such-folder/fit.toml: cannot write here"],
    );
    assert!(
        !stderr(&out).contains("calibrating"),
        "the fit began: {}",
        stderr(&out)
    );
    std::fs::write(dir.join("fit.toml"), "mine").unwrap();
    let out = run_in(
        &dir,
        &[
            "calibrate",
            "--scenario",
            "substitute.toml",
            "--targets",
            "targets.toml",
            "--out",
            "fit.toml",
        ],
    );
    assert_refused(&out, BAD_INPUT, &["fit.toml: exists"]);
    assert!(!stderr(&out).contains("calibrating"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn big_runs_are_capped_with_a_way_to_allow_them() {
    let out = kneesim(&[
        "sweep",
        "--vary",
        "plateau.slope-deg=0:9.999:0.001",
        "--vary",
        "condyle.tilt-deg=-5:4.999:0.001",
    ]);
    assert_refused(
        &out,
        BAD_INPUT,
        &["100000000 points (10000 × 10000)", "--max-points 100000000"],
    );
    let out = kneesim(&[
        "sweep",
        "--vary",
        "plateau.slope-deg=7:9:1",
        "--max-points",
        "2",
    ]);
    assert_refused(&out, BAD_INPUT, &["the grid has 3 points"]);
    let out = kneesim(&["robustness", "--samples", "100000000", "--shard", "1/100"]);
    assert_refused(
        &out,
        BAD_INPUT,
        &[
            "1000000 knees to study in this run",
            "--max-knees 1000000",
            "--shard",
        ],
    );
    // A shard of a huge run draws its own few knees only: it runs at once.
    let out = kneesim(&[
        "robustness",
        "--samples",
        "100000000",
        "--shard",
        "49999998/50000000",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert_eq!(
        text.lines().count(),
        1 + 2,
        "a header and two knees: {text}"
    );
    assert!(text.contains("\"knee\":99999994"), "{text}");
}

#[test]
fn results_name_the_version_and_the_scenario_they_came_from() {
    let dir = workspace("provenance");
    let sha = Scenario::load(&dir.join("paper.toml")).unwrap().sha256();
    let version = format!("# kneesim {}", env!("CARGO_PKG_VERSION"));
    for format in ["csv", "table"] {
        let out = run_in(
            &dir,
            &[
                "study",
                "--scenario",
                "paper.toml",
                "--format",
                format,
                "--out",
                "r.txt",
                "--force",
            ],
        );
        assert!(out.status.success(), "{}", stderr(&out));
        let text = std::fs::read_to_string(dir.join("r.txt")).unwrap();
        assert!(text.starts_with(&version), "{text}");
        assert!(
            text.contains(&format!("# scenario: paper from paper.toml (sha256 {sha})")),
            "{text}"
        );
        assert!(
            text.contains("# gait: gait/winter-normal.csv (sha256 "),
            "{text}"
        );
        assert!(
            text.contains("# command: kneesim study --scenario paper.toml"),
            "{text}"
        );
    }
    // Standard output stays plain CSV unless asked.
    let plain = stdout(&run_in(&dir, &["solve", "--format", "csv"]));
    assert!(plain.starts_with("pct,"), "{plain}");
    let asked = stdout(&run_in(&dir, &["solve", "--format", "csv", "--provenance"]));
    assert!(asked.starts_with(&version), "{asked}");
    // JSON always carries it, first.
    let json: serde_json::Value = serde_json::from_str(&stdout(&run_in(
        &dir,
        &["study", "--scenario", "paper.toml", "--format", "json"],
    )))
    .unwrap();
    assert_eq!(
        json["provenance"]["kneesim"],
        format!("kneesim {}", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(json["provenance"]["scenario"]["sha256"], sha);
    assert_eq!(
        json.as_object().unwrap().keys().next().unwrap(),
        "provenance"
    );
    let robustness: serde_json::Value = serde_json::from_str(&stdout(&run_in(
        &dir,
        &[
            "robustness",
            "--samples",
            "2",
            "--claims",
            "claims.toml",
            "--format",
            "json",
        ],
    )))
    .unwrap();
    assert_eq!(robustness["provenance"]["inputs"][0][0], "claims");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Presses keys as `kneesim render --keys` does.
fn keys(app: &mut App, keys: &str) {
    for key in parse_keys(keys).unwrap() {
        if let Some(action) = action_for(key) {
            press(app, action, None);
        }
    }
}

/// The interface's export after comp100 is set to 70 %: the file says so,
/// names the condition for what it is, and re-running its recorded scenario
/// and edits from the command line gives the same numbers.
#[test]
fn an_exported_result_runs_again_from_its_provenance() {
    let dir = workspace("export");
    let mut app = App::new(Scenario::embedded()).with_focus(Focus::Controls);
    keys(&mut app, "4");
    app.select_control(Control::Compensation);
    keys(&mut app, "<Left><Left><Left><Left><Left><Left>");
    // Each asks for a name; Enter takes the one offered.
    for action in [Action::Export, Action::Save] {
        press(&mut app, action, Some(&dir));
        press(&mut app, Action::Choose, Some(&dir));
    }
    let csv = std::fs::read_to_string(dir.join("kneesim-results.csv")).unwrap();
    let (source, edits) = Provenance::read_comment_lines(&csv).expect("provenance lines");
    assert_eq!(source.sha256, Scenario::embedded().sha256());
    assert_eq!(edits.len(), 1, "{edits:?}");
    assert_eq!(
        edits[0].path,
        "conditions[3].activation.compensate.fraction"
    );
    assert_eq!((edits[0].old.as_str(), edits[0].new.as_str()), ("1", "0.7"));
    let exported = Table::parse(&csv);
    let comp70: Vec<_> = exported
        .rows
        .iter()
        .filter(|r| r["condition"] == "comp70")
        .collect();
    assert_eq!(
        comp70.len(),
        70,
        "the edited condition is named for its 70 %"
    );
    assert!(!exported.rows.iter().any(|r| r["condition"] == "comp100"));

    // Again from the command line: the recorded scenario with the recorded edits.
    let set = format!("{}={}", edits[0].path, edits[0].new);
    let again = stdout(&run_in(
        &dir,
        &["solve", "--condition", "comp100", "--set", &set],
    ));
    let again = Table::parse(&again);
    assert_eq!(again.rows.len(), 70);
    for (a, b) in comp70.iter().zip(&again.rows) {
        for (column, value) in b.iter() {
            assert_eq!(&a[column], value, "{column} at {}", b["pct"]);
        }
    }

    // The saved scenario calls it comp70 too, and says what it was.
    let saved = std::fs::read_to_string(dir.join("kneesim-edited.toml")).unwrap();
    assert!(
        saved.contains("name = \"comp70\"") && saved.contains("edited in kneesim (was comp100)"),
        "{saved}"
    );
    let reopened = Scenario::load(&dir.join("kneesim-edited.toml")).unwrap();
    let names: Vec<&str> = reopened
        .conditions
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(names, ["healthy", "acld", "comp50", "comp70"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An output named by bytes that are not Unicode is written, and its
/// provenance shows the name; a newline in a value stays in its comment.
#[test]
fn odd_names_and_values_keep_the_provenance_whole() {
    use std::os::unix::ffi::OsStrExt;
    let dir = workspace("odd");
    let name = std::ffi::OsStr::from_bytes(b"r\xff.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args(["study", "--format", "csv", "--set"])
        .arg("scenario.description=\"\"\"two\nlines\"\"\"")
        .arg("--out")
        .arg(name)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&std::fs::read(dir.join(name)).unwrap()).into_owned();
    let comments: Vec<&str> = text.lines().take_while(|l| l.starts_with('#')).collect();
    assert!(
        comments.iter().any(|l| l.contains("r\u{fffd}.csv")),
        "{comments:?}"
    );
    assert!(
        comments.iter().any(|l| l.contains(r"two\nlines")),
        "{comments:?}"
    );
    let rows = Table::parse(&text).rows;
    assert!(
        rows.iter().all(|r| !r["condition"].starts_with("lines")),
        "a comment broke"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn exit_statuses_say_what_went_wrong() {
    let dir = workspace("status");
    // Bad input: a scenario that is not there, a malformed --set.
    assert_eq!(
        run_in(&dir, &["study", "--scenario", "nope"]).status.code(),
        Some(BAD_INPUT)
    );
    assert_eq!(
        run_in(&dir, &["study", "--set", "plateau.slope-deg"])
            .status
            .code(),
        Some(BAD_INPUT)
    );
    assert_eq!(
        run_in(&dir, &["study", "--set", "plateau.slope-deg=\"x\""])
            .status
            .code(),
        Some(BAD_INPUT)
    );
    // Usage, as clap reports it.
    assert_eq!(
        run_in(&dir, &["study", "--no-such-option"]).status.code(),
        Some(BAD_INPUT)
    );
    // Failed work: the output's folder cannot take the file.
    assert_eq!(
        run_in(&dir, &["study", "--out", "no-such-folder/r.txt"])
            .status
            .code(),
        Some(WORK_FAILED)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The guide's table of exit statuses (docs/scenarios.md) is the one the
/// program uses.
#[test]
fn the_guide_lists_the_exit_statuses() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/scenarios.md")).unwrap();
    for row in [
        format!("| {WORK_FAILED} | the work failed"),
        format!("| {BAD_INPUT} | the command line or an input file is wrong"),
        "| 3 | the interface was asked for without a terminal |".to_string(),
        "| 128 + N | ended by signal N: 129 SIGHUP, 130 SIGINT, 143 SIGTERM |".to_string(),
    ] {
        assert!(readme.contains(&row), "docs/scenarios.md lacks {row:?}");
    }
}
