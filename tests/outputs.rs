//! The output catalogue is the one home of every output's name: each entry
//! appears in `kneesim solve`'s CSV header and JSON, in the study summary and
//! in the interface's readout, under its catalogue key or label, and nothing
//! appears there under another name.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

use kneesim::outputs::{self, Presence, catalogue};
use kneesim::scenario::Scenario;
use kneesim::summary;
use kneesim::tui::app::App;
use kneesim::tui::view::readout_lines;

fn kneesim(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args(args)
        .output()
        .expect("kneesim runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn keys() -> Vec<String> {
    catalogue().iter().map(|o| o.key.clone()).collect()
}

/// The catalogue's keys, without those of a gastrocnemius where the knee has
/// none.
fn keys_for(gastrocnemius: bool) -> Vec<String> {
    catalogue()
        .iter()
        .filter(|o| gastrocnemius || o.presence == Presence::Always)
        .map(|o| o.key.clone())
        .collect()
}

const GASTROCNEMIUS: &str = "scenarios/substitute-gastrocnemius.toml";

fn gastrocnemius_scenario() -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(GASTROCNEMIUS)).unwrap()
}

#[test]
fn solve_writes_exactly_the_catalogue() {
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join(GASTROCNEMIUS);
    for (args, gastrocnemius) in [
        (vec!["solve"], false),
        (
            vec!["solve", "--scenario", scenario.to_str().unwrap()],
            true,
        ),
    ] {
        let csv = kneesim(&args);
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let mut expected = keys_for(gastrocnemius);
        expected.push("status".into());
        assert_eq!(header, expected);

        let json_args: Vec<&str> = args.iter().copied().chain(["--format", "json"]).collect();
        let json: serde_json::Value = serde_json::from_str(&kneesim(&json_args)).unwrap();
        for sample in json["samples"].as_array().unwrap() {
            let fields: Vec<&String> = sample.as_object().unwrap().keys().collect();
            let expected: Vec<&String> = expected.iter().collect();
            assert_eq!(fields, expected);
        }
    }
    assert_eq!(keys_for(true), keys(), "every output is in one of the two");
}

#[test]
fn the_summary_reports_every_summarised_output_by_its_label() {
    let study = gastrocnemius_scenario().run_study();
    let summarised = outputs::summarised(study.conditions.iter().flat_map(|c| &c.samples));
    assert_eq!(
        summarised.len(),
        catalogue()
            .iter()
            .filter(|o| o.key != "pct" && o.key != "residual")
            .count()
    );
    let json = summary::to_json(&summary::summarise(&study));
    for condition in json["conditions"].as_array().unwrap() {
        let peaks: Vec<&String> = condition["peaks"].as_object().unwrap().keys().collect();
        let expected: Vec<&String> = summarised.iter().map(|o| &o.key).collect();
        assert_eq!(peaks, expected);
    }
    // The table's rows: the sample counts, then each output's label and unit,
    // headline quantities first.
    let table = summary::table(&summary::summarise(&study));
    let rows: Vec<String> = table
        .lines()
        .skip(1)
        .filter(|l| !l.starts_with('─'))
        .map(|l| l.split("  ").next().unwrap().trim().to_string())
        .collect();
    let mut expected = vec![
        "solved samples".to_string(),
        "infeasible samples".to_string(),
        "unreachable samples".to_string(),
    ];
    expected.extend(summarised.iter().map(|o| o.label_with_unit()));
    assert_eq!(rows, expected);
    // `kneesim study` prints the same table.
    let printed = kneesim(&["study", "--scenario", GASTROCNEMIUS]);
    assert!(printed.contains(&table), "{printed}");
}

/// A readout's lines as `(label, value)` cells. Cells are two or more spaces
/// apart; a cell is `label value` (the compact form), or a label padded apart
/// from its value (the labelled form).
fn cells(lines: &[String]) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for line in lines {
        let mut pending: Option<&str> = None;
        for part in line.split("  ").map(str::trim).filter(|p| !p.is_empty()) {
            if let Some(label) = pending.take() {
                out.push((label.to_string(), part.to_string()));
            } else if let Some((label, value)) =
                part.rsplit_once(' ').filter(|(_, v)| looks_like_value(v))
            {
                out.push((label.to_string(), value.to_string()));
            } else {
                pending = Some(part);
            }
        }
        assert!(pending.is_none(), "a label without a value in {line:?}");
    }
    out
}

fn looks_like_value(v: &str) -> bool {
    v == "—" || v.parse::<f64>().is_ok()
}

#[test]
fn the_readout_names_every_output_by_its_catalogue_label_and_no_other() {
    let app = App::new(gastrocnemius_scenario()).with_cursor(19);
    let shown: Vec<_> = catalogue().iter().filter(|o| o.key != "pct").collect();
    // The 80×24 readout (48 × 9 inside its border) and a roomy one.
    for (width, height, names) in [
        (
            48,
            9,
            shown
                .iter()
                .map(|o| o.short.clone())
                .collect::<BTreeSet<_>>(),
        ),
        (
            78,
            40,
            shown
                .iter()
                .flat_map(|o| [o.label_with_unit(), o.short_with_unit()])
                .collect::<BTreeSet<_>>(),
        ),
    ] {
        let lines = readout_lines(&app, width, height);
        assert!(lines.len() <= height, "{lines:#?}");
        let found = cells(&lines);
        for (label, value) in &found {
            assert!(
                names.contains(label),
                "{width}×{height}: {label:?} is no catalogue label\n{lines:#?}"
            );
            assert!(looks_like_value(value), "{label}: {value:?}");
        }
        assert_eq!(found.len(), shown.len(), "{lines:#?}");
        for o in &shown {
            assert!(
                found.iter().any(|(l, _)| *l == o.short
                    || *l == o.label_with_unit()
                    || *l == o.short_with_unit()),
                "{width}×{height}: {} is missing\n{lines:#?}",
                o.key
            );
        }
    }
}
