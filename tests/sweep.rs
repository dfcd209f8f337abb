//! `kneesim sweep`, end to end: a compensation fraction of 0 is the
//! deficient knee, the scenario's own value is `kneesim study`, a grid of two
//! paths has the product of their counts, and a bad `--vary` is refused by
//! name before any work.

mod common;

use std::collections::BTreeSet;

use common::{Table, kneesim, kneesim_ok, stderr};

const FRACTION: &str = "conditions[2].activation.compensate.fraction";

/// The row of a sweep's CSV whose first column has `value` and whose
/// condition is `condition`.
fn row(table: &Table, value: &str, condition: &str) -> usize {
    (0..table.rows.len())
        .find(|&r| table.text(r, FRACTION) == value && table.text(r, "condition") == condition)
        .unwrap_or_else(|| panic!("no row {value} / {condition}"))
}

#[test]
fn comp50_at_zero_is_acld_and_at_its_own_value_is_the_study() {
    let fraction = format!("{FRACTION}=0:1:0.5");
    let table = Table::parse(&kneesim_ok(&[
        "sweep", "--vary", &fraction, "--format", "csv",
    ]));
    assert_eq!(table.rows.len(), 3 * 4, "3 points of 4 conditions");
    let columns: Vec<String> = table.rows[0]
        .keys()
        .filter(|k| k.starts_with("peak_"))
        .cloned()
        .collect();
    assert!(columns.len() > 60, "{columns:?}");
    for key in ["peak_att_mm", "peak_att_mm_pct", "peak_tf_contact_n"] {
        assert!(columns.iter().any(|c| c == key), "no {key}");
    }

    // At 0 the compensated knee is the deficient one (docs/model.md §6): every
    // peak but its target's, which acld has not.
    let (comp, acld) = (row(&table, "0.0", "comp50"), row(&table, "0.0", "acld"));
    for c in columns.iter().filter(|c| !c.starts_with("peak_att_target")) {
        assert_eq!(table.text(comp, c), table.text(acld, c), "{c}");
    }
    assert_eq!(table.text(comp, "unreachable"), "0");
    assert_ne!(
        table.text(row(&table, "1.0", "comp50"), "peak_hamstring_activation"),
        table.text(acld, "peak_hamstring_activation"),
        "the sweep changes comp50"
    );

    // At 0.5, the scenario's own value, the peaks are `kneesim study`'s.
    let study = Table::parse(&kneesim_ok(&["study", "--format", "csv"]));
    let at = row(&table, "0.5", "comp50");
    let mut compared = 0;
    for r in (0..study.rows.len()).filter(|&r| study.text(r, "condition") == "comp50") {
        let column = study.text(r, "column");
        assert_eq!(
            table.text(at, &format!("peak_{column}")),
            study.text(r, "peak"),
            "{column}"
        );
        assert_eq!(
            table.text(at, &format!("peak_{column}_pct")),
            study.text(r, "peak_pct"),
            "{column}"
        );
        compared += 1;
    }
    assert_eq!(compared, columns.len() / 2, "every column of the study");
    for count in ["solved", "infeasible", "unreachable"] {
        let r = (0..study.rows.len())
            .find(|&r| study.text(r, "condition") == "comp50")
            .unwrap();
        assert_eq!(table.text(at, count), study.text(r, count), "{count}");
    }
}

#[test]
fn a_grid_of_two_paths_has_the_product_of_their_counts() {
    let fraction = format!("{FRACTION}=0:1:0.5");
    let grid = [
        "sweep",
        "--vary",
        "plateau.slope-deg=6:8:1",
        "--vary",
        &fraction,
    ];
    let table = Table::parse(&kneesim_ok(&[&grid[..], &["--format", "csv"]].concat()));
    assert_eq!(table.rows.len(), 3 * 3 * 4);
    let points: BTreeSet<(String, String)> = (0..table.rows.len())
        .map(|r| {
            (
                table.text(r, "plateau.slope-deg").to_string(),
                table.text(r, FRACTION).to_string(),
            )
        })
        .collect();
    assert_eq!(points.len(), 9, "{points:?}");
    // The first path varies slowest.
    assert_eq!(table.text(0, "plateau.slope-deg"), "6.0");
    assert_eq!(table.text(4, FRACTION), "0.5");

    // The table shows the headline peaks against both values.
    let text = kneesim_ok(&grid);
    assert!(text.contains("9 points"), "{text}");
    let header = text.lines().nth(2).unwrap();
    for column in [
        "plateau.slope-deg",
        FRACTION,
        "condition",
        "ATT (mm)",
        "TF (N)",
    ] {
        assert!(header.contains(column), "{header}");
    }
    assert_eq!(text.lines().count(), 3 + 36, "{text}");

    let json = kneesim_ok(&[
        "sweep",
        "--vary",
        "plateau.slope-deg=6:8:2",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 2);
    assert_eq!(v["points"][1]["values"]["plateau.slope-deg"], 8.0);
    assert_eq!(v["points"][1]["conditions"][3]["name"], "comp100");
}

#[test]
fn a_bad_vary_is_refused_by_name_before_any_work() {
    for (vary, expected) in [
        ("plateau.width=1:2:1", "no such field"),
        ("plateau.slope-deg=8:4:1", "the range is empty"),
        ("plateau.slope-deg=20:40:10", "at plateau.slope-deg = 40"),
        ("plateau.slope-deg=1:2", "expected START:STOP:STEP"),
        (
            &format!("{FRACTION}=0:2:1"),
            "= 2: expected a number from 0 to 1",
        ),
        ("patella.thickness-mm=18:19:1", "varied twice"),
    ] {
        let out = kneesim(&[
            "sweep",
            "--vary",
            "patella.thickness-mm=20:22:2",
            "--vary",
            vary,
        ]);
        let err = stderr(&out);
        assert!(!out.status.success(), "{vary}: accepted");
        assert!(out.stdout.is_empty(), "{vary}: printed results");
        assert!(err.contains(&format!("--vary {vary:?}")), "{vary}: {err}");
        assert!(err.contains(expected), "{vary}: {err}");
        assert!(!err.contains("done"), "{vary}: work began: {err}");
    }
}
