//! `kneesim robustness`, end to end, on few knees: the seed decides the
//! output byte for byte; with every bound collapsed every knee is the
//! scenario's own study; merged shards are the unsharded run; a claim false
//! by construction holds for no knee; peaks equal by construction but solved
//! along different paths are ties; a compensated condition with too little
//! excess ATT is not compared; knees the scenario refuses are counted;
//! and every malformed claims file under tests/fixtures/claims/ is reported
//! with its file, line and field (`# expect:` lines).

mod common;

use std::path::{Path, PathBuf};

use common::{assert_fixture_refused, fixtures, kneesim, stderr};
use kneesim::format::format_number;
use kneesim::scenario::Scenario;
use serde_json::Value;

fn ok(args: &[&str]) -> Vec<u8> {
    let out = kneesim(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn json(args: &[&str]) -> Value {
    serde_json::from_slice(&ok(args)).unwrap()
}

/// A folder of its own for a test's files.
fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("kneesim-robustness-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The published study with a `[robustness]` table appended (its gait data
/// are the built-in copy, wherever the file is).
fn with_robustness(dir: &Path, table: &str) -> String {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml"))
            .unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, format!("{text}\n[robustness]\n{table}")).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn the_seed_decides_the_output_byte_for_byte() {
    let run = |seed: &str, format: &str| {
        ok(&[
            "robustness",
            "--samples",
            "12",
            "--seed",
            seed,
            "--format",
            format,
        ])
    };
    let first = run("7", "table");
    assert_eq!(first, run("7", "table"));
    assert_ne!(first, run("8", "table"));
    assert_eq!(run("7", "json"), run("7", "json"));
    let text = String::from_utf8(first).unwrap();
    for part in [
        "12 knees, a Latin hypercube (seed 7) within the 26 bounds of the scenario's [calibration] table",
        "Claims: the knees for which each holds, fails, ties",
        "its fraction is holds / (holds + fails + ties)",
        "|a − b| ≤ max(1e-6, 1e-6 · max(|a|, |b|))",
        "is at least 1.0 mm: comp50 in ",
        "total-compensation-possible",
        "tibiofemoral contact force (N), comp100 (Spearman's ρ",
        "Samples that do not solve",
    ] {
        assert!(text.contains(part), "no {part:?} in\n{text}");
    }
}

#[test]
fn with_every_bound_collapsed_every_knee_is_the_scenario_itself() {
    let dir = scratch("collapsed");
    let scenario = with_robustness(&dir, &collapsed_bounds());
    let report = json(&[
        "robustness",
        "--scenario",
        &scenario,
        "--samples",
        "6",
        "--format",
        "json",
    ]);
    assert_eq!(report["bounds_table"], "robustness");
    assert_eq!(report["knees_studied"], 6);
    for p in report["peaks"].as_array().unwrap() {
        for q in ["median", "p5", "p95"] {
            assert_eq!(p[q], p["scenario"], "{q} of {p}");
        }
    }
    let claims = report["claims"].as_array().unwrap();
    assert_eq!(claims.len(), 7);
    for c in claims {
        let expected = match c["scenario"].as_str() {
            Some("holds") => 1.0,
            Some("fails" | "tie") => 0.0,
            _ => panic!("the published study defines every claim: {c}"),
        };
        assert_eq!(c["fraction"], expected, "{c}");
    }
    // The raw records: every knee's study is the scenario's own.
    let raw = String::from_utf8(ok(&[
        "robustness",
        "--scenario",
        &scenario,
        "--samples",
        "6",
        "--shard",
        "1/1",
    ]))
    .unwrap();
    let mut lines = raw
        .lines()
        .map(|l| serde_json::from_str::<Value>(l).unwrap());
    let header = lines.next().unwrap();
    let reference = &header["plan"]["reference"];
    let knees: Vec<Value> = lines.collect();
    assert_eq!(knees.len(), 6);
    for k in &knees {
        assert_eq!(&k["result"]["studied"], reference, "knee {}", k["knee"]);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A JSON report's text without its `provenance` object.
fn without_provenance(json: &[u8]) -> String {
    let mut value: serde_json::Value = serde_json::from_slice(json).unwrap();
    assert!(value["provenance"]["kneesim"].is_string());
    value.as_object_mut().unwrap().remove("provenance");
    serde_json::to_string_pretty(&value).unwrap()
}

#[test]
fn merged_shards_are_the_unsharded_run_byte_for_byte() {
    let dir = scratch("shards");
    let base = ["robustness", "--samples", "14", "--seed", "3"];
    let whole_table = ok(&base);
    let whole_json = ok(&[&base[..], &["--format", "json"]].concat());
    for count in [1, 3, 7] {
        let mut files = Vec::new();
        // Written in reverse: merge takes them in any order.
        for k in (1..=count).rev() {
            let file = dir.join(format!("shard-{k}-of-{count}.jsonl"));
            let shard = format!("{k}/{count}");
            let out = file.to_str().unwrap().to_string();
            ok(&[&base[..], &["--shard", &shard, "--out", &out]].concat());
            files.push(out);
        }
        let files: Vec<&str> = files.iter().map(String::as_str).collect();
        let merged = ok(&[&["robustness", "merge"][..], &files].concat());
        assert_eq!(merged, whole_table, "{count} shards, table");
        let merged = ok(&[&["robustness", "merge", "--format", "json"][..], &files].concat());
        // The same report; only its provenance (the command, the files read) differs.
        assert_eq!(
            without_provenance(&merged),
            without_provenance(&whole_json),
            "{count} shards, JSON"
        );
        if count == 3 {
            // A shard missing, or given twice, is refused by name.
            let out = kneesim(&["robustness", "merge", files[0], files[1]]);
            assert!(!out.status.success());
            assert!(stderr(&out).contains("is missing"), "{}", stderr(&out));
            let out = kneesim(&["robustness", "merge", files[0], files[1], files[1]]);
            assert!(stderr(&out).contains("again"), "{}", stderr(&out));
        }
    }
    // A shard of another run does not merge with these.
    let other = dir.join("other.jsonl");
    let other = other.to_str().unwrap();
    ok(&[
        "robustness",
        "--samples",
        "14",
        "--seed",
        "4",
        "--shard",
        "1/1",
        "--out",
        other,
    ]);
    let first = dir.join("shard-1-of-3.jsonl");
    let out = kneesim(&["robustness", "merge", first.to_str().unwrap(), other]);
    assert!(stderr(&out).contains("another run"), "{}", stderr(&out));
    let out = kneesim(&["robustness", "merge", "Cargo.toml"]);
    assert!(
        stderr(&out).contains("Cargo.toml:1: not a shard"),
        "{}",
        stderr(&out)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_claim_false_by_construction_holds_for_no_knee() {
    let dir = scratch("false");
    let claims = dir.join("claims.toml");
    std::fs::write(
        &claims,
        r#"[claims]
name = "by construction"

[[claim]]
name = "acl-deficient-acl-carries-force"
sentence = "The ACL-deficient knee's ACL carries force (it has none)."
holds = "acld.aacl_n > 0"

[[claim]]
name = "healthy-att-exceeds-itself"
sentence = "A peak exceeds itself."
holds = "healthy.att_mm > healthy.att_mm"

[[claim]]
name = "healthy-att-equals-itself"
sentence = "A peak equals itself."
holds = "healthy.att_mm = healthy.att_mm"
"#,
    )
    .unwrap();
    let report = json(&[
        "robustness",
        "--samples",
        "10",
        "--claims",
        claims.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let claims = report["claims"].as_array().unwrap();
    let studied = report["knees_studied"].as_u64().unwrap();
    let count = |c: &Value, what: &str| c[what].as_u64().unwrap();
    let defined =
        |c: &Value| count(c, "knees_holding") + count(c, "knees_failing") + count(c, "knees_tied");
    assert_eq!(claims[0]["fraction"], 0.0, "{}", claims[0]);
    assert_eq!(
        defined(&claims[0]),
        studied,
        "the acld knee solves somewhere in every knee"
    );
    // Its force is 0, and 0 > 0 is a tie.
    assert_eq!(count(&claims[0], "knees_tied"), studied, "{}", claims[0]);
    assert_eq!(claims[0]["scenario"], "tie");
    assert_eq!(claims[1]["fraction"], 0.0, "{}", claims[1]);
    assert_eq!(count(&claims[1], "knees_failing"), 0, "{}", claims[1]);
    // Where healthy solves nowhere the claim is undefined, not true.
    assert_eq!(claims[2]["fraction"], 1.0, "{}", claims[2]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Claims on `scenario`, as a JSON report of `samples` knees.
fn claims_report(dir: &Path, scenario: &str, samples: &str, claims: &str) -> Value {
    let file = dir.join("claims.toml");
    std::fs::write(&file, claims).unwrap();
    json(&[
        "robustness",
        "--scenario",
        scenario,
        "--samples",
        samples,
        "--claims",
        file.to_str().unwrap(),
        "--format",
        "json",
    ])
}

/// Every bound of the published study collapsed to its value: every knee is the
/// scenario's own.
fn collapsed_bounds() -> String {
    Scenario::embedded()
        .calibration
        .iter()
        .map(|p| {
            let v = format_number(p.value);
            format!("\"{}\" = [{v}, {v}]\n", p.path)
        })
        .collect()
}

#[test]
fn peaks_equal_by_construction_along_different_paths_are_ties() {
    let dir = scratch("ties");
    // Every knee is the published study, whose comp50 PF peak falls in swing, where
    // compensation leaves the ACL-deficient knee at the normal activation and the ACL is
    // slack: it is the healthy knee's peak, solved as another knee (2e-12 N apart).
    // comp0 compensates nothing: the ACL-deficient knee solved again from its solution.
    let scenario = with_robustness(
        &dir,
        &format!(
            "{}\n[[conditions]]\nname = \"comp0\"\nknee = \"acl-deficient\"\nactivation = {{ compensate = {{ fraction = 0.0, window-pct = [7.0, 60.0], healthy = \"healthy\", deficient = \"acld\" }} }}\n",
            collapsed_bounds()
        ),
    );
    let claim = |name: &str, holds: &str| {
        format!("[[claim]]\nname = \"{name}\"\nsentence = \"s\"\nholds = \"{holds}\"\n\n")
    };
    let claims = |meta: &str| {
        format!(
            "[claims]\nname = \"by construction\"\n{meta}\n\n{}{}{}{}",
            claim("lt", "comp50.pf_contact_n < healthy.pf_contact_n"),
            claim("gt", "comp50.pf_contact_n > healthy.pf_contact_n"),
            claim("eq", "comp50.pf_contact_n = healthy.pf_contact_n"),
            claim("again", "comp0.att_mm > acld.att_mm"),
        )
    };
    let outcomes = |c: &Value| {
        ["knees_holding", "knees_failing", "knees_tied"].map(|k| c[k].as_u64().unwrap())
    };
    let report = claims_report(&dir, &scenario, "3", &claims(""));
    let c = report["claims"].as_array().unwrap();
    assert_eq!(outcomes(&c[0]), [0, 0, 3], "{}", c[0]);
    assert_eq!(c[0]["scenario"], "tie");
    assert_eq!(c[0]["fraction"], 0.0, "a tie does not hold");
    assert_eq!(outcomes(&c[1]), [0, 0, 3], "{}", c[1]);
    assert_eq!(outcomes(&c[2]), [3, 0, 0], "{}", c[2]);
    assert_eq!(outcomes(&c[3]), [0, 0, 3], "{}", c[3]);
    // Compared exactly, the round-off decides: one of < and > holds, = fails.
    let exact = claims_report(
        &dir,
        &scenario,
        "3",
        &claims("tolerance = { relative = 0, absolute = 0 }"),
    );
    let c = exact["claims"].as_array().unwrap();
    assert_eq!(exact["tolerance"]["absolute"], 0.0);
    let (lt, gt) = (outcomes(&c[0]), outcomes(&c[1]));
    assert!(
        (lt, gt) == ([3, 0, 0], [0, 3, 0]) || (lt, gt) == ([0, 3, 0], [3, 0, 0]),
        "{lt:?} {gt:?}"
    );
    assert_eq!(outcomes(&c[2]), [0, 3, 0], "{}", c[2]);
    // Within a tolerance just below their difference, it decides again; within one
    // just above, a tie.
    let h = &exact["peaks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["condition"] == "healthy" && p["output"] == "pf_contact_n")
        .unwrap()["scenario"];
    let c50 = &exact["peaks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["condition"] == "comp50" && p["output"] == "pf_contact_n")
        .unwrap()["scenario"];
    let gap = (h.as_f64().unwrap() - c50.as_f64().unwrap()).abs();
    assert!(gap > 0.0 && gap < 1e-9, "{gap}");
    for (absolute, tied) in [(gap * 0.99, 0), (gap * 1.01, 3)] {
        let meta = format!("tolerance = {{ relative = 0, absolute = {absolute:e} }}");
        let report = claims_report(&dir, &scenario, "3", &claims(&meta));
        assert_eq!(outcomes(&report["claims"][0])[2], tied, "{meta}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_compensated_condition_with_too_little_excess_att_is_not_compared() {
    let dir = scratch("excess");
    let scenario = with_robustness(&dir, "\"hamstrings.long-head.mif-n\" = [1500.0, 2500.0]\n");
    let claims = |threshold: &str| {
        format!(
            "[claims]\nname = \"excess\"\n{threshold}\n\n[[claim]]\nname = \"total\"\nsentence = \"s\"\nholds = \"comp100.unreachable = 0\"\n\n[[claim]]\nname = \"att\"\nsentence = \"s\"\nholds = \"acld.att_mm > healthy.att_mm\"\n"
        )
    };
    // No knee's ACL-deficient ATT exceeds the healthy one's by 100 mm.
    let report = claims_report(&dir, &scenario, "4", &claims("min-excess-att-mm = 100"));
    assert_eq!(report["min_excess_att_mm"], 100.0);
    assert_eq!(report["knees_to_compensate"]["comp100"], 0);
    let total = &report["claims"][0];
    assert_eq!(total["undefined"]["too_little_excess_att"], 4, "{total}");
    assert_eq!(total["fraction"], Value::Null, "{total}");
    assert_eq!(total["scenario"]["undefined"], "little-excess", "{total}");
    // The claim that names no compensated condition is compared.
    assert_eq!(report["claims"][1]["undefined"]["too_little_excess_att"], 0);
    // At the default, 1 mm, these knees all have enough to compensate.
    let report = claims_report(&dir, &scenario, "4", &claims(""));
    assert_eq!(report["min_excess_att_mm"], 1.0);
    assert_eq!(report["knees_to_compensate"]["comp100"], 4);
    assert_eq!(report["claims"][0]["undefined"]["too_little_excess_att"], 0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn knees_the_scenario_refuses_are_counted_not_fatal() {
    let dir = scratch("refused");
    // The plateau slope is valid up to 30°: about half of these knees are not.
    let scenario = with_robustness(&dir, "\"plateau.slope-deg\" = [26.0, 34.0]\n");
    let out = kneesim(&[
        "robustness",
        "--scenario",
        &scenario,
        "--samples",
        "8",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("outside its robustness bounds"),
        "the scenario's own 8° is outside them: {}",
        stderr(&out)
    );
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["knees_rejected"], 4, "{}", report["first_rejection"]);
    assert_eq!(report["knees_studied"], 4);
    let why = report["first_rejection"]["why"].as_str().unwrap();
    assert!(
        why.contains("`plateau.slope-deg`: expected a number from -30 to 30"),
        "{why}"
    );
    let table = String::from_utf8(ok(&[
        "robustness",
        "--scenario",
        &scenario,
        "--samples",
        "8",
    ]))
    .unwrap();
    assert!(
        table.contains("4 knees studied, 4 rejected by the scenario's checks"),
        "{table}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_arguments_are_refused() {
    for (args, expected) in [
        (&["robustness", "--samples", "0"][..], "--samples"),
        (&["robustness", "--shard", "4/3"], "expected K/N"),
        (
            &["robustness", "--shard", "1/2", "--format", "json"],
            "--format",
        ),
        (
            &["robustness", "--claims", "no/such/claims.toml"],
            "no/such/claims.toml",
        ),
        (
            &[
                "robustness",
                "--scenario",
                "tests/fixtures/scenarios/unknown-key.toml",
            ],
            "unknown-key.toml",
        ),
        (&["robustness", "merge"], "FILES"),
    ] {
        let out = kneesim(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert!(
            stderr(&out).contains(expected),
            "{args:?}: {}",
            stderr(&out)
        );
        assert!(!stderr(&out).contains("panicked"), "{args:?}");
    }
}

#[test]
fn every_bad_claims_file_is_reported_with_file_line_and_field() {
    let files = fixtures("claims");
    assert!(files.len() >= 25, "{} fixtures", files.len());
    for path in files {
        assert_fixture_refused(&path, &["robustness", "--samples", "1", "--claims"]);
    }
}

/// A shard writes its knees as they are studied; interrupted, it stops, ends
/// with 128 + SIGINT, and leaves the previous file as it was and no
/// temporary file beside it.
#[test]
fn an_interrupted_shard_leaves_the_previous_file() {
    let dir = scratch("interrupted-shard");
    let out = dir.join("shard.jsonl");
    std::fs::write(&out, "the previous shard\n").unwrap();
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args([
            "robustness",
            "--samples",
            "100000",
            "--shard",
            "1/1",
            "--force",
        ])
        .arg("--out")
        .arg(&out)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let temporary = || {
        std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.to_string_lossy().ends_with(".tmp"))
            .map(|p| std::fs::metadata(p).map_or(0, |m| m.len()))
            .collect::<Vec<u64>>()
    };
    // The first knees' records reach the temporary file while the rest are
    // studied (100 000 knees take minutes).
    let began = std::time::Instant::now();
    while !temporary().iter().any(|&len| len > 0) {
        assert!(
            began.elapsed().as_secs() < 60,
            "no record written in a minute"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let ended = child.wait_with_output().unwrap();
    let status = ended.status;
    // It says how far it got, not that every knee was done.
    let said = String::from_utf8_lossy(&ended.stderr);
    assert!(said.contains("kneesim: interrupted after "), "{said}");
    let kept = format!(
        " of 100000 knees' records; {} is left as it was",
        out.display()
    );
    assert!(said.contains(&kept), "{said}");
    assert!(!said.contains("100000 done"), "{said}");
    // 128 + SIGINT, as an exit status or (the signal raised again once the
    // write is undone) as the signal itself, which a shell reports as 130.
    use std::os::unix::process::ExitStatusExt;
    assert!(
        status.code() == Some(130) || status.signal() == Some(2),
        "{status:?}"
    );
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "the previous shard\n"
    );
    assert!(temporary().is_empty(), "no temporary file is left");
}
