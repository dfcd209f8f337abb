//! The output catalogue is the one home of every output's name: each entry
//! appears in `kneesim solve`'s CSV header and JSON, in the study summary and
//! in the interface's readout, under its catalogue key or label, and nothing
//! appears there under another name.

use std::collections::BTreeSet;
use std::process::Command;

use kneesim::outputs::{self, catalogue};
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

#[test]
fn solve_writes_exactly_the_catalogue() {
    let csv = kneesim(&["solve"]);
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let mut expected = keys();
    expected.push("status".into());
    assert_eq!(header, expected);

    let json: serde_json::Value =
        serde_json::from_str(&kneesim(&["solve", "--format", "json"])).unwrap();
    for sample in json["samples"].as_array().unwrap() {
        let fields: Vec<&String> = sample.as_object().unwrap().keys().collect();
        let expected: Vec<&String> = expected.iter().collect();
        assert_eq!(fields, expected);
    }
}

#[test]
fn the_summary_reports_every_summarised_output_by_its_label() {
    let summarised = outputs::summarised();
    assert_eq!(
        summarised.len(),
        catalogue()
            .iter()
            .filter(|o| o.key != "pct" && o.key != "residual")
            .count()
    );
    let json: serde_json::Value =
        serde_json::from_str(&kneesim(&["study", "--format", "json"])).unwrap();
    for condition in json["conditions"].as_array().unwrap() {
        let peaks: Vec<&String> = condition["peaks"].as_object().unwrap().keys().collect();
        let expected: Vec<&String> = summarised.iter().map(|o| &o.key).collect();
        assert_eq!(peaks, expected);
    }
    // The table's rows: the sample counts, then each output's label and unit,
    // headline quantities first.
    let study = Scenario::embedded().run_study();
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
    let mut app = App::new(Scenario::embedded(), None);
    app.cursor = 19;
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
