//! The built binary, end to end: `solve` output, and one fixture file per kind
//! of bad input under tests/fixtures/, each naming the message users must read
//! in `# expect:` lines.

mod common;

use std::process::Command;

use common::{Table, assert_fixture_refused, fixtures, kneesim, kneesim_ok, stderr, stdout};
use kneesim::outputs::{Presence, catalogue};

#[test]
fn solve_prints_seventy_rows_with_every_column() {
    let out = kneesim(&["solve", "--scenario", "scenarios/substitute.toml"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = Table::parse(&stdout(&out));
    assert_eq!(table.rows.len(), 70);
    let expected = [
        "pct",
        "knee_angle_deg",
        "x0_mm",
        "y0_mm",
        "att_mm",
        "hamstring_activation",
        "hamstring_force_n",
        "quadriceps_activation",
        "quadriceps_force_n",
        "patellar_tendon_n",
        "tf_contact_n",
        "pf_contact_n",
        "status",
        "residual",
    ];
    let mut names: Vec<String> = expected.iter().map(|s| s.to_string()).collect();
    for lig in ["aacl", "pacl", "apcl", "ppcl", "mcl", "lcl", "capsule"] {
        names.push(format!("{lig}_n"));
        names.push(format!("{lig}_ap_n"));
    }
    for name in &names {
        assert!(table.rows[0].contains_key(name), "no column {name}");
    }
    // Infeasible rows leave undefined cells empty, never NaN.
    assert!(!stdout(&out).to_lowercase().contains("nan"));
    for row in 0..70 {
        let status = table.text(row, "status");
        assert!(status == "solved" || status == "infeasible", "{status}");
        assert_eq!(table.number(row, "x0_mm").is_some(), status == "solved");
    }
    let summary = stderr(&out);
    assert!(summary.contains("69 solved, 1 infeasible"), "{summary}");
}

#[test]
fn solve_json_carries_the_same_fields() {
    let out = kneesim(&[
        "solve",
        "--scenario",
        "scenarios/substitute.toml",
        "--condition",
        "acld",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 70);
    for c in catalogue()
        .iter()
        .filter(|c| c.presence == Presence::Always)
    {
        assert!(samples[10].get(&c.key).is_some(), "no field {}", c.key);
    }
    assert!(
        samples[10].get("gastrocnemius_force_n").is_none(),
        "no gastrocnemius, no gastrocnemius force"
    );
    assert_eq!(samples[0]["status"], "infeasible");
    assert!(samples[0]["x0_mm"].is_null());
    assert_eq!(samples[10]["aacl_n"], 0.0);
}

#[test]
fn constant_activation_and_output_file() {
    let dir = std::env::temp_dir().join(format!("kneesim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("out.csv");
    let out = kneesim(&[
        "solve",
        "--activation",
        "0.5",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stdout(&out).is_empty());
    let table = Table::read(&path);
    assert_eq!(table.rows.len(), 70);
    for row in 0..70 {
        assert_eq!(table.number(row, "hamstring_activation"), Some(0.5));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_arguments_are_refused() {
    for args in [
        &["solve", "--activation", "-1"][..],
        &["solve", "--activation", "nan"],
        &["solve", "--condition", "pcld"],
        &["solve", "--format", "xml"],
    ] {
        let out = kneesim(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(!stderr(&out).contains("panicked"), "{args:?}");
    }
    let out = kneesim(&["solve", "--scenario", "no/such/scenario.toml"]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("no/such/scenario.toml"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn every_bad_scenario_is_reported_with_file_line_and_field() {
    let files = fixtures("scenarios");
    assert!(files.len() >= 49, "{} fixtures", files.len());
    for path in files {
        assert_fixture_refused(&path, &["solve", "--scenario"]);
    }
}

/// A reader that stops early ends the program quietly, whichever stream it
/// closes: no panic, no "Broken pipe" line, exit status 0.
#[test]
fn a_closed_pipe_ends_quietly() {
    use std::process::Stdio;
    for command in ["solve", "study"] {
        let spawn = || {
            Command::new(env!("CARGO_BIN_EXE_kneesim"))
                .arg(command)
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        };
        // Standard output closed before anything is written.
        let mut child = spawn();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = stderr(&out);
        assert!(out.status.success(), "{command}: {:?} {err}", out.status);
        assert!(
            !err.contains("panicked") && !err.contains("Broken pipe"),
            "{err}"
        );
        // Both closed.
        let mut child = spawn();
        drop(child.stdout.take());
        drop(child.stderr.take());
        assert!(
            child.wait().unwrap().success(),
            "{command} with both closed"
        );
    }
    // As a shell user writes it.
    let bin = env!("CARGO_BIN_EXE_kneesim");
    for pipe in ["| head -1", "2>&1 | head -1"] {
        let out = Command::new("bash")
            .arg("-c")
            .arg(format!(
                "'{bin}' solve {pipe}; echo \"status=${{PIPESTATUS[0]}}\""
            ))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        let text = stdout(&out) + &stderr(&out);
        assert!(text.starts_with("pct,"), "{pipe}: {text}");
        assert!(text.contains("status=0"), "{pipe}: {text}");
        assert!(
            !text.contains("panicked") && !text.contains("Broken pipe"),
            "{text}"
        );
    }
}

/// Without a terminal the interface says so in one line, points at the
/// headless commands, and exits with status 3.
#[test]
fn without_a_terminal_the_interface_says_what_to_run_instead() {
    for args in [&[][..], &["tui"][..]] {
        let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
            .args(args)
            .stdin(std::process::Stdio::null())
            .output()
            .unwrap();
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(3), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains("needs a terminal")
                && err.contains("kneesim render")
                && err.contains("kneesim study"),
            "{err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// `kneesim scenarios` lists every built-in scenario, and each runs by its
/// name from a folder that has no scenario files.
#[test]
fn built_in_scenarios_are_listed_and_run_by_name_from_anywhere() {
    let listed = stdout(&kneesim(&["scenarios"]));
    let elsewhere = std::env::temp_dir();
    for b in kneesim::scenario::BUILTINS {
        assert!(
            listed.contains(&format!("  {} ", b.name)) && listed.contains(b.file),
            "{} is not listed:\n{listed}",
            b.name
        );
        let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
            .args(["study", "--scenario", b.name, "--format", "json"])
            .current_dir(&elsewhere)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}: {}", b.name, stderr(&out));
        let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
        assert_eq!(
            json["conditions"].as_array().unwrap().len(),
            4,
            "{}",
            b.name
        );
    }
    let out = kneesim(&["study", "--scenario", "no-such-knee"]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("kneesim scenarios"),
        "{}",
        stderr(&out)
    );
}

/// `kneesim render --keys` answers a pending reset as the live interface
/// does: a key bound to nothing keeps the edits.
#[test]
fn render_answers_a_reset_as_the_interface_does() {
    let frame = kneesim_ok(&["render", "--keys", "<Tab><Down><Right>rx"]);
    assert!(
        frame.contains("reset cancelled: the edits are kept"),
        "{frame}"
    );
    let frame = kneesim_ok(&["render", "--keys", "<Tab><Down><Right>rr"]);
    assert!(
        !frame.contains("(was 50)"),
        "the reset was not made: {frame}"
    );
}
