//! No input makes a reader panic: the texts of every built-in scenario, the
//! project's targets and claims files, the built-in gait data, a knee-loads
//! gait file imported from real OpenSim output, the shipped import mappings
//! and a valid shard, mutated at random
//! (a byte range deleted, a line duplicated or swapped with another, a number
//! replaced with an extreme value, the text cut short), are read, and where
//! they read, used as the program uses them (a scenario's document, claims
//! and targets checked against the scenario, shards merged and reported); each
//! step gives a value or an error, never a panic.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::OnceLock;

use proptest::prelude::*;

use kneesim::calibrate::TargetSet;
use kneesim::gait::GaitCycle;
use kneesim::robustness::{self, ClaimSet, report, shard};
use kneesim::scenario::{BUILTINS, Scenario};

/// What may replace a number.
const EXTREMES: [&str; 12] = [
    "1e300",
    "-1e300",
    "-0",
    "nan",
    "inf",
    "-inf",
    "99999999999999999999999",
    "18446744073709551616",
    "\"x\"",
    "0",
    "[1, 2, 3]",
    "{}",
];

#[derive(Debug, Clone)]
enum Mutation {
    /// Deletes up to `len` bytes from `at`.
    Delete {
        at: usize,
        len: usize,
    },
    DuplicateLine(usize),
    SwapLines(usize, usize),
    /// Replaces the `number`-th number with an extreme value.
    ReplaceNumber {
        number: usize,
        with: usize,
    },
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1..80usize).prop_map(|(at, len)| Mutation::Delete { at, len }),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        (any::<usize>(), 0..EXTREMES.len())
            .prop_map(|(number, with)| Mutation::ReplaceNumber { number, with }),
        any::<usize>().prop_map(Mutation::Truncate),
    ]
}

/// The largest char boundary of `text` at or before `at`.
fn boundary(text: &str, at: usize) -> usize {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// The byte ranges of the number tokens of a text.
fn numbers(text: &str) -> Vec<std::ops::Range<usize>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        let inside_word = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts && !inside_word {
            let start = i;
            i += 1;
            while i < bytes.len()
                && (bytes[i].is_ascii_digit()
                    || matches!(bytes[i], b'.' | b'e' | b'E' | b'+' | b'-'))
            {
                i += 1;
            }
            out.push(start..i);
        } else {
            i += 1;
        }
    }
    out
}

fn apply(text: &str, m: &Mutation) -> String {
    let lines: Vec<&str> = text.split('\n').collect();
    match *m {
        Mutation::Delete { at, len } => {
            let start = boundary(text, at % (text.len() + 1));
            let end = boundary(text, start + len);
            format!("{}{}", &text[..start], &text[end..])
        }
        Mutation::DuplicateLine(k) => {
            let k = k % lines.len();
            let mut out = lines.clone();
            out.insert(k, lines[k]);
            out.join("\n")
        }
        Mutation::SwapLines(a, b) => {
            let mut out = lines.clone();
            out.swap(a % lines.len(), b % lines.len());
            out.join("\n")
        }
        Mutation::ReplaceNumber { number, with } => {
            let found = numbers(text);
            if found.is_empty() {
                return text.to_string();
            }
            let r = found[number % found.len()].clone();
            format!("{}{}{}", &text[..r.start], EXTREMES[with], &text[r.end..])
        }
        Mutation::Truncate(at) => text[..boundary(text, at % (text.len() + 1))].to_string(),
    }
}

fn mutated(text: &str, ms: &[Mutation]) -> String {
    ms.iter().fold(text.to_string(), |t, m| apply(&t, m))
}

fn read(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

fn files(folder: &str) -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(folder);
    let mut out: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    out.sort();
    out
}

/// The committed tables of OpenSim's gait2392 trial, by the shipped
/// mappings' names, read once.
fn opensim_tables() -> &'static BTreeMap<String, kneesim::import::Table> {
    static TABLES: OnceLock<BTreeMap<String, kneesim::import::Table>> = OnceLock::new();
    TABLES.get_or_init(|| {
        let dir = "tests/fixtures/opensim/gait2392-subject01";
        [
            "ik.mot",
            "grf.mot",
            "id.sto",
            "jr.sto",
            "knee.sto",
            "ankle.sto",
            "heel.sto",
        ]
        .iter()
        .map(|file| {
            let name = file.split('.').next().unwrap().to_string();
            let text = read(&format!("{dir}/{file}"));
            (name, kneesim::import::Table::parse(file, &text).unwrap())
        })
        .collect()
    })
}

/// The gait2392 trial imported with its shipped mapping: a knee-loads gait
/// file with markers.
fn knee_loads_text() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        let (file, text) = kneesim::import::mapping::builtin_mapping("gait2392").unwrap();
        let mapping =
            kneesim::import::Mapping::parse(&file, text, opensim_tables(), Default::default())
                .unwrap();
        kneesim::import::import(&mapping, opensim_tables(), &Default::default(), "g.csv")
            .unwrap()
            .text
    })
}

/// `cases` cases, or `PROPTEST_CASES` where it is set (for a longer search).
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(cases),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config(160))]

    #[test]
    fn mutated_scenarios_read_or_are_refused(
        which in 0..BUILTINS.len(),
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let text = mutated(BUILTINS[which].text, &ms);
        if let Ok(s) = Scenario::parse("s.toml", &text, None) {
            let mut doc = s.document();
            for p in &s.calibration {
                prop_assert!(doc.number(&p.path).is_ok(), "{}", p.path);
            }
            let _ = s.reparse(&text);
        }
    }

    #[test]
    fn mutated_claims_read_or_are_refused(
        which in any::<prop::sample::Index>(),
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let texts = files("scenarios/claims");
        let text = mutated(which.get::<String>(&texts), &ms);
        if let Ok(claims) = ClaimSet::parse("c.toml", &text) {
            let _ = claims.check(&Scenario::embedded());
        }
    }

    #[test]
    fn mutated_targets_read_or_are_refused(
        which in any::<prop::sample::Index>(),
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let texts = files("scenarios/targets");
        let text = mutated(which.get::<String>(&texts), &ms);
        if let Ok(targets) = TargetSet::parse("t.toml", &text) {
            let _ = targets.check_conditions(&Scenario::embedded().conditions);
        }
    }

    #[test]
    fn mutated_gait_files_read_or_are_refused(
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let text = mutated(kneesim::scenario::builtin::GAIT, &ms);
        if let Ok(cycle) = GaitCycle::parse("g.csv", &text) {
            prop_assert!(cycle.len() >= kneesim::gait::MIN_SAMPLES);
            let _ = cycle.require_heel_marker();
        }
    }

    #[test]
    fn mutated_knee_loads_gait_files_read_or_are_refused(
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let text = mutated(knee_loads_text(), &ms);
        if let Ok(cycle) = GaitCycle::parse("g.csv", &text) {
            prop_assert!(cycle.len() >= kneesim::gait::MIN_SAMPLES);
            let _ = cycle.require_heel_marker();
        }
    }

    #[test]
    fn mutated_mappings_read_and_import_or_are_refused(
        which in 0..kneesim::import::mapping::BUILTIN_MAPPINGS.len(),
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let (_, file, shipped) = kneesim::import::mapping::BUILTIN_MAPPINGS[which];
        let text = mutated(shipped, &ms);
        let tables = opensim_tables();
        let imported = kneesim::import::Mapping::parse(file, &text, tables, Default::default())
            .and_then(|m| kneesim::import::import(&m, tables, &Default::default(), "g.csv"));
        if let Ok(imported) = imported {
            prop_assert!(imported.cycle.len() >= kneesim::gait::MIN_SAMPLES);
        }
    }

    #[test]
    fn mutated_shards_read_merge_and_report_or_are_refused(
        second in any::<bool>(),
        ms in prop::collection::vec(mutation(), 1..4),
    ) {
        let texts = [
            read("tests/fixtures/shards/valid/1-of-2.jsonl"),
            read("tests/fixtures/shards/valid/2-of-2.jsonl"),
        ];
        let (bad, good) = if second { (1, 0) } else { (0, 1) };
        let text = mutated(&texts[bad], &ms);
        let Ok(bad) = shard::read("bad.jsonl", &text) else {
            return Ok(());
        };
        let good = shard::read("good.jsonl", &texts[good]).unwrap();
        for shards in [vec![bad.clone(), good], vec![bad]] {
            if let Ok((plan, records)) = shard::merge(shards) {
                let analysis = robustness::analyse(&plan, &records);
                prop_assert!(!report::table(&analysis).is_empty());
                let _ = report::to_json(&analysis);
            }
        }
    }
}

#[test]
fn the_mutations_change_the_texts() {
    let text = "a = 1.5\nb = [2, -3e4]\n";
    assert_eq!(numbers(text), [4..7, 13..14, 16..20]);
    let replaced = apply(text, &Mutation::ReplaceNumber { number: 2, with: 3 });
    assert_eq!(replaced, "a = 1.5\nb = [2, nan]\n");
    assert_eq!(apply(text, &Mutation::Truncate(3)), "a =");
    assert_eq!(
        apply(text, &Mutation::SwapLines(0, 1)),
        "b = [2, -3e4]\na = 1.5\n"
    );
    // The valid texts read.
    for b in BUILTINS {
        Scenario::parse("s.toml", b.text, None).unwrap();
    }
    let texts = [
        read("tests/fixtures/shards/valid/1-of-2.jsonl"),
        read("tests/fixtures/shards/valid/2-of-2.jsonl"),
    ];
    let shards = texts
        .iter()
        .map(|t| shard::read("s.jsonl", t).unwrap())
        .collect();
    shard::merge(shards).unwrap();
}
