//! `kneesim robustness --knees`, end to end: a manifest of three knees gives
//! each knee the peaks `kneesim study` gives it and the claims' outcomes and
//! margins evaluated by hand from those peaks; shards of a named-knee run
//! merge to the unsharded report byte for byte; the provenance names every
//! knee's file by its SHA-256; and a bad cohort (a missing file, a label
//! twice, knees whose conditions differ or do not fit the claims) is refused
//! with a located error, exit 2 and nothing written.

mod common;

use std::path::{Path, PathBuf};

use common::{kneesim, stderr};
use serde_json::Value;

const THREE: &str = "tests/fixtures/cohort/three.toml";

fn ok(args: &[&str]) -> Vec<u8> {
    let out = kneesim(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    out.stdout
}

fn json(args: &[&str]) -> Value {
    serde_json::from_slice(&ok(args)).unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kneesim-cohort-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The claims' tolerance (scenarios/claims/paper.toml): tied within 1e-6,
/// relative or absolute.
fn tied(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6_f64.max(1e-6 * a.abs().max(b.abs()))
}

/// `a > b` within the tolerance: 1 holds, 0 tie, -1 fails; with its margin.
fn greater(a: f64, b: f64) -> (i32, f64) {
    let verdict = if tied(a, b) {
        0
    } else if a > b {
        1
    } else {
        -1
    };
    (verdict, (a - b) / a.abs().max(b.abs()))
}

/// Comparisons joined by `and`: fails where one fails, a tie where one ties
/// and none fails; the margin the least.
fn all(comparisons: &[(i32, f64)]) -> (&'static str, f64) {
    let verdict = comparisons.iter().map(|c| c.0).min().unwrap();
    let margin = comparisons
        .iter()
        .map(|c| c.1)
        .fold(f64::INFINITY, f64::min);
    let outcome = match verdict {
        1 => "holds",
        0 => "tie",
        _ => "fails",
    };
    (outcome, margin)
}

#[test]
fn each_named_knee_is_its_own_study_and_its_claims_are_its_peaks_compared() {
    let report = json(&["robustness", "--knees", THREE, "--format", "json"]);
    assert_eq!(report["samples"], 3);
    assert_eq!(report["knees_studied"], 3);
    // Every knee has excess ATT to compensate: every claim is defined on it.
    assert_eq!(report["knees_to_compensate"]["comp50"], 3);
    assert_eq!(report["knees_to_compensate"]["comp100"], 3);
    let knees = report["knees"].as_array().unwrap();
    let scenarios = ["paper", "substitute", "scenarios/paper-gastrocnemius.toml"];
    assert_eq!(knees.len(), scenarios.len());
    let mut holding = [0; 7];
    for (knee, scenario) in knees.iter().zip(scenarios) {
        let label = knee["label"].as_str().unwrap();
        let study = json(&["study", "--scenario", scenario, "--format", "json"]);
        let conditions = study["conditions"].as_array().unwrap();
        let peak = |condition: &str, output: &str| -> f64 {
            let c = conditions.iter().find(|c| c["name"] == condition).unwrap();
            c["peaks"][output]["value"].as_f64().unwrap()
        };
        // The knee's peaks are its own study's, to the bit.
        for c in conditions {
            let name = c["name"].as_str().unwrap();
            for (output, value) in knee["peaks"][name].as_object().unwrap() {
                assert_eq!(
                    value.as_f64(),
                    c["peaks"][output]["value"].as_f64(),
                    "{label}: {name}.{output}"
                );
            }
        }
        let unreachable = conditions.iter().find(|c| c["name"] == "comp100").unwrap()["unreachable"]
            .as_u64()
            .unwrap() as f64;
        let lt = |a: f64, b: f64| greater(b, a);
        // The most anterior ATT (`max(…)`), from every solved sample.
        let highest_att = |condition: &str| -> f64 {
            let csv = ok(&[
                "solve",
                "--scenario",
                scenario,
                "--condition",
                condition,
                "--format",
                "csv",
            ]);
            let csv = String::from_utf8(csv).unwrap();
            let mut rows = csv.lines().filter(|l| !l.starts_with('#'));
            let head: Vec<&str> = rows.next().unwrap().split(',').collect();
            let column = head.iter().position(|h| *h == "att_mm").unwrap();
            rows.filter_map(|r| r.split(',').nth(column)?.parse::<f64>().ok())
                .fold(f64::NEG_INFINITY, f64::max)
        };
        // The claims of scenarios/claims/paper.toml, by hand (claim 5 takes a
        // peak over a window, which `kneesim study` does not report; claim 1
        // the highest ATT, from `kneesim solve`).
        let by_hand = [
            Some(all(&[greater(highest_att("acld"), highest_att("healthy"))])),
            Some(all(&[
                greater(peak("comp100", "hamstring_activation"), 1.0),
                greater(peak("comp100", "quadriceps_activation"), 1.0),
            ])),
            Some(all(&[
                greater(
                    peak("comp100", "tf_contact_n"),
                    peak("comp50", "tf_contact_n"),
                ),
                greater(
                    peak("comp50", "tf_contact_n"),
                    peak("healthy", "tf_contact_n"),
                ),
            ])),
            Some(all(&[
                lt(
                    peak("comp50", "pf_contact_n"),
                    peak("healthy", "pf_contact_n"),
                ),
                greater(
                    peak("comp100", "pf_contact_n"),
                    peak("healthy", "pf_contact_n"),
                ),
            ])),
            None,
            Some(all(&[
                lt(peak("comp50", "hamstring_activation"), 0.85),
                lt(peak("comp50", "quadriceps_activation"), 0.85),
            ])),
            // `comp100.unreachable = 0`: an equality, its margin −|a − b| / max.
            Some(if unreachable == 0.0 {
                ("holds", 0.0)
            } else {
                ("fails", -1.0)
            }),
        ];
        let claims = knee["claims"].as_array().unwrap();
        assert_eq!(claims.len(), by_hand.len());
        for (i, (claim, expected)) in claims.iter().zip(by_hand).enumerate() {
            if claim["outcome"] == "holds" {
                holding[i] += 1;
            }
            let Some((outcome, margin)) = expected else {
                continue;
            };
            assert_eq!(claim["outcome"], outcome, "{label}: {}", claim["name"]);
            let kept = claim["margin"].as_f64().unwrap();
            assert!(
                (kept - margin).abs() <= 1e-12,
                "{label}: {}: margin {kept}, by hand {margin}",
                claim["name"]
            );
        }
    }
    // Over three knees no rank correlation is told, in the JSON as in the
    // text, and nothing is said of a scenario or a seed the run has not.
    assert_eq!(report["sensitivity"], Value::Array(Vec::new()));
    assert!(report.get("seed").is_none());
    assert!(report["peaks"][0].get("scenario").is_none());
    // What differs but is not a number every knee has is named.
    let others = report["other_differences"].as_array().unwrap();
    assert!(
        others
            .iter()
            .any(|o| o == "gastrocnemius (in 1 of 3 knees)"),
        "{others:?}"
    );
    // The tally counts the knees' own outcomes.
    for (i, claim) in report["claims"].as_array().unwrap().iter().enumerate() {
        assert_eq!(claim["knees_holding"], holding[i], "{}", claim["name"]);
    }
    // The knees differ in their calibrated numbers, and each knee's values
    // are its file's.
    let values = &knees[1]["values"];
    assert_eq!(values["hamstrings.long-head.mif-n"], 2170.0, "{values}");
    assert!(
        report["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["path"] != "plateau.slope-deg"),
        "the plateau slope is the same in every knee"
    );
}

#[test]
fn the_provenance_names_every_knee_by_its_file_and_sha256() {
    let report = json(&["robustness", "--knees", THREE, "--format", "json"]);
    let inputs = report["provenance"]["inputs"].as_array().unwrap();
    let input = |what: &str| -> &Value {
        &inputs
            .iter()
            .find(|i| i[0] == what)
            .unwrap_or_else(|| panic!("{what}"))[1]
    };
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper-gastrocnemius.toml");
    let bytes = std::fs::read(file).unwrap();
    assert_eq!(
        input("knee gastrocnemius")["sha256"],
        kneesim::fingerprint::sha256_hex(&bytes)
    );
    let manifest = std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join(THREE)).unwrap();
    assert_eq!(
        input("manifest")["sha256"],
        kneesim::fingerprint::sha256_hex(&manifest)
    );
    for label in ["published", "uncalibrated", "gastrocnemius"] {
        assert!(input(&format!("gait of knee {label}"))["sha256"].is_string());
    }
    assert_eq!(report["provenance"]["scenario_name"], "three-knees");
}

fn without_provenance(json: &[u8]) -> String {
    let mut value: Value = serde_json::from_slice(json).unwrap();
    value.as_object_mut().unwrap().remove("provenance");
    serde_json::to_string_pretty(&value).unwrap()
}

#[test]
fn shards_of_named_knees_merge_to_the_unsharded_report_byte_for_byte() {
    let dir = scratch("shards");
    let base = ["robustness", "--knees", THREE];
    let table = ok(&base);
    let whole = ok(&[&base[..], &["--format", "json"]].concat());
    for count in [2, 3] {
        let mut files = Vec::new();
        for k in 1..=count {
            let file = dir.join(format!("{k}-of-{count}.jsonl"));
            let out = file.to_str().unwrap().to_string();
            ok(&[
                &base[..],
                &["--shard", &format!("{k}/{count}"), "--out", &out],
            ]
            .concat());
            files.push(out);
        }
        let files: Vec<&str> = files.iter().map(String::as_str).collect();
        assert_eq!(ok(&[&["robustness", "merge"][..], &files].concat()), table);
        let merged = ok(&[&["robustness", "merge", "--format", "json"][..], &files].concat());
        assert_eq!(without_provenance(&merged), without_provenance(&whole));
        // The merged report's provenance still names every knee's file.
        let merged: Value = serde_json::from_slice(&merged).unwrap();
        let inputs = merged["provenance"]["inputs"].as_array().unwrap();
        assert!(inputs.iter().any(|i| i[0] == "knee gastrocnemius"));
    }
    // A knee's record changed after the run is refused, located.
    let shard = dir.join("2-of-2.jsonl");
    let text = std::fs::read_to_string(&shard).unwrap();
    // Its first record (line 2) is the uncalibrated knee's.
    let (header, records) = text.split_once('\n').unwrap();
    let edited = format!("{header}\n{}", records.replacen("2170.0", "2000.0", 1));
    assert_ne!(edited, text, "the uncalibrated knee's MIF is in its record");
    let changed = dir.join("changed.jsonl");
    std::fs::write(&changed, edited).unwrap();
    let first = dir.join("1-of-2.jsonl");
    let out = kneesim(&[
        "robustness",
        "merge",
        first.to_str().unwrap(),
        changed.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("changed.jsonl:2") && stderr(&out).contains("read from its file"),
        "{}",
        stderr(&out)
    );
    // A header whose knee has fewer values than the plan's parameters is
    // refused at its line, not read.
    let header: Value = serde_json::from_str(header).unwrap();
    let mut short = header.clone();
    short["plan"]["knees"][1]["values"] = Value::Array(Vec::new());
    let cut = dir.join("short.jsonl");
    std::fs::write(&cut, format!("{short}\n{records}")).unwrap();
    let out = kneesim(&["robustness", "merge", cut.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("short.jsonl:1") && stderr(&out).contains("plan.knees[1].values"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_bad_cohort_is_refused_located_and_nothing_is_written() {
    let dir = scratch("bad");
    let cases: [(&[&str], &str); 5] = [
        (
            &["tests/fixtures/cohort/missing-file.toml"],
            "tests/fixtures/cohort/missing-file.toml:10:12: knee[1].scenario: knee \"lost\": tests/fixtures/cohort/no-such-knee.toml: cannot read",
        ),
        (
            &["tests/fixtures/cohort/duplicate-label.toml"],
            "tests/fixtures/cohort/duplicate-label.toml:9:9: `knee[1].label`: label \"knee\" again",
        ),
        (
            &["scenarios/paper.toml", "paper"],
            "paper: the label \"paper\" again (first for scenarios/paper.toml)",
        ),
        (
            &["tests/fixtures/cohort/other-conditions.toml"],
            "knee \"two-conditions\" (tests/fixtures/cohort/two-conditions.toml): its conditions are healthy, acld, the first knee's (\"published\") healthy, acld, comp50, comp100",
        ),
        (
            &["tests/fixtures/cohort/two-conditions.toml"],
            "knee \"two-conditions\" (tests/fixtures/cohort/two-conditions.toml): scenarios/claims/paper.toml (built in):",
        ),
    ];
    for (i, (knees, expected)) in cases.iter().enumerate() {
        let out_file = dir.join(format!("report-{i}.txt"));
        let out_arg = out_file.to_str().unwrap();
        let args = [&["robustness", "--knees"][..], knees, &["--out", out_arg]].concat();
        let out = kneesim(&args);
        assert_eq!(out.status.code(), Some(2), "{knees:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(expected),
            "{knees:?}: {}",
            stderr(&out)
        );
        assert!(!out_file.exists(), "{knees:?}: nothing written");
    }
    // A manifest in a folder of knees is not read as a knee: the folder's
    // scenarios are.
    let out = kneesim(&[
        "robustness",
        "--knees",
        "scenarios/cohort",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("a manifest in the folder"),
        "{}",
        stderr(&out)
    );
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["samples"], 2);
    // Knees are named, not sampled: no sampling options beside them.
    let out = kneesim(&["robustness", "--knees", THREE, "--samples", "5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--samples"), "{}", stderr(&out));
}

/// The shipped cohort (scenarios/cohort/) is what its commands write: each
/// gait file is `kneesim import` of the OpenSim trial as its header's
/// command gives it (written elsewhere: all but the command line alike), and
/// each scenario the copy its header's command writes.
#[test]
fn the_shipped_cohort_is_what_its_commands_write() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cohort = root.join("scenarios/cohort");
    let dir = scratch("shipped");
    for gait in ["subject01-gait.csv", "subject01-35-gait.csv"] {
        let shipped = std::fs::read_to_string(cohort.join(gait)).unwrap();
        let command = shipped
            .lines()
            .find_map(|l| l.strip_prefix("# command: kneesim "))
            .unwrap();
        let out = dir.join(gait);
        let mut args: Vec<String> = command.split_whitespace().map(String::from).collect();
        let at = args.iter().position(|a| a == "--out").unwrap();
        args[at + 1] = out.to_str().unwrap().to_string();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        ok(&args);
        let again = std::fs::read_to_string(&out).unwrap();
        let body = |t: &str| -> Vec<String> {
            t.lines()
                .filter(|l| !l.starts_with("# command: "))
                .map(String::from)
                .collect()
        };
        assert_eq!(body(&again), body(&shipped), "{gait}");
    }
    for scenario in ["subject01.toml", "subject01-35.toml"] {
        let shipped = std::fs::read_to_string(cohort.join(scenario)).unwrap();
        let command = shipped
            .lines()
            .find_map(|l| l.strip_prefix("# kneesim scenarios "))
            .unwrap();
        // The copy reads its gait file beside it.
        let gait = command
            .split_whitespace()
            .skip_while(|w| *w != "--gait")
            .nth(1)
            .unwrap();
        std::fs::copy(cohort.join(gait), dir.join(gait)).unwrap();
        let _ = std::fs::remove_file(dir.join(scenario));
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_kneesim"))
            .arg("scenarios")
            .args(command.split_whitespace())
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(out.status.success(), "{scenario}: {}", stderr(&out));
        assert_eq!(
            std::fs::read_to_string(dir.join(scenario)).unwrap(),
            shipped,
            "{scenario}"
        );
    }
}
