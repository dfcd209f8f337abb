//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use kneesim::outputs::catalogue;
use kneesim::report;
use kneesim::scenario::Scenario;
use kneesim::solver::SampleSolution;

pub fn substitute() -> Scenario {
    Scenario::load(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios/substitute.toml")
            .as_path(),
    )
    .expect("scenarios/substitute.toml loads")
}

/// A CSV file as rows of column name → cell text.
pub struct Table {
    pub rows: Vec<HashMap<String, String>>,
}

impl Table {
    pub fn read(path: &Path) -> Self {
        let text =
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self::parse(&text)
    }

    /// A CSV's rows; `#` lines (a file's provenance) are not rows.
    pub fn parse(text: &str) -> Self {
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .from_reader(text.as_bytes());
        let headers = reader.headers().unwrap().clone();
        let rows = reader
            .records()
            .map(|r| {
                let r = r.unwrap();
                headers
                    .iter()
                    .map(str::to_string)
                    .zip(r.iter().map(str::to_string))
                    .collect()
            })
            .collect();
        Self { rows }
    }

    pub fn reference(name: &str) -> Self {
        Self::read(
            &Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/data/reference")
                .join(name),
        )
    }

    /// The number in a cell; `None` for an empty one.
    pub fn number(&self, row: usize, column: &str) -> Option<f64> {
        let cell = self.rows[row]
            .get(column)
            .unwrap_or_else(|| panic!("no column {column}"));
        if cell.is_empty() {
            None
        } else {
            Some(
                cell.parse()
                    .unwrap_or_else(|_| panic!("{column} row {row}: {cell:?} is not a number")),
            )
        }
    }

    pub fn text(&self, row: usize, column: &str) -> &str {
        &self.rows[row][column]
    }
}

/// Samples as the table of their CSV output.
pub fn table_of(samples: &[SampleSolution]) -> Table {
    let mut out = Vec::new();
    report::write_csv(&mut out, samples).unwrap();
    Table::parse(std::str::from_utf8(&out).unwrap())
}

/// Lengths compared absolutely (mm) with a reference.
pub const LENGTH_COLUMNS: [&str; 7] = [
    "x0_mm",
    "y0_mm",
    "att_mm",
    "tf_contact_x_mm",
    "tf_contact_y_mm",
    "pf_contact_x_mm",
    "pf_contact_y_mm",
];

/// Output columns a reference comparison at a given activation skips: the
/// activation searches' columns (compared by [`assert_minimum_activation_matches`]
/// and [`assert_compensation_matches`]) and kneesim's own diagnostics
/// (docs/model.md §7), which the reference does not have.
pub const NOT_COMPARED_AT_AN_ACTIVATION: [&str; 6] = [
    // The sum of the two ACL bundles' tensions, which are compared.
    "acl_n",
    "residual",
    "min_hamstring_activation",
    "att_target_mm",
    "hamstring_angle_deg",
    "tendon_angle_deg",
];

/// The same number of samples, and the same status on every one.
pub fn assert_same_statuses(ours: &Table, reference: &Table, what: &str) {
    assert_eq!(
        ours.rows.len(),
        reference.rows.len(),
        "{what}: sample count"
    );
    for row in 0..reference.rows.len() {
        assert_eq!(
            ours.text(row, "status"),
            reference.text(row, "status"),
            "{what} row {row}: status"
        );
    }
}

/// Agreement with a reference at a given activation: the same status on every
/// sample; where both solved, the lengths within 1e-6 mm and every force and
/// activation within 1e-6 relative. Returns the number of values compared and
/// the largest deviation found of each kind: (absolute, mm or °; relative).
pub fn assert_matches_reference(ours: &Table, reference: &Table, what: &str) -> (usize, f64, f64) {
    assert_same_statuses(ours, reference, what);
    let (mut compared, mut max_abs, mut max_rel) = (0, 0f64, 0f64);
    for row in 0..reference.rows.len() {
        // Every output we wrote (the catalogue's, as the model has them).
        let written = catalogue()
            .iter()
            .map(|c| c.key.as_str())
            .filter(|c| ours.rows[0].contains_key(*c));
        for column in written {
            if NOT_COMPARED_AT_AN_ACTIVATION.contains(&column) {
                continue;
            }
            let (a, b) = (ours.number(row, column), reference.number(row, column));
            let (Some(a), Some(b)) = (a, b) else {
                assert_eq!(
                    a.is_some(),
                    b.is_some(),
                    "{what} row {row} {column}: {a:?} vs {b:?}"
                );
                continue;
            };
            let ok = if LENGTH_COLUMNS.contains(&column)
                || column == "knee_angle_deg"
                || column == "pct"
            {
                max_abs = max_abs.max((a - b).abs());
                (a - b).abs() <= 1e-6
            } else {
                max_rel = max_rel.max((a - b).abs() / a.abs().max(b.abs()).max(1e-300));
                (a - b).abs() <= 1e-6 * a.abs().max(b.abs()) + 1e-9
            };
            assert!(ok, "{what} row {row} {column}: ours {a}, reference {b}");
            compared += 1;
        }
    }
    (compared, max_abs, max_rel)
}

/// The minimum activation of the healthy knee against a reference: within
/// 2e-3 (both resolve it to 1e-3), and 0 on the same samples. Returns how
/// many samples need hamstring force.
pub fn assert_minimum_activation_matches(ours: &Table, reference: &Table, what: &str) -> usize {
    let mut positive = 0;
    for row in 0..reference.rows.len() {
        let (a, b) = (
            ours.number(row, "min_hamstring_activation"),
            reference.number(row, "min_hamstring_activation"),
        );
        let (Some(a), Some(b)) = (a, b) else {
            assert_eq!(a, b, "{what} row {row}");
            continue;
        };
        assert!(
            (a - b).abs() <= 2e-3,
            "{what} row {row}: minimum activation {a} vs {b}"
        );
        assert_eq!(a == 0.0, b == 0.0, "{what} row {row}: {a} vs {b}");
        positive += usize::from(b > 0.0);
    }
    positive
}

/// A compensated condition against a reference: the same status on every
/// sample, activations within 2e-3, the same targets within 1e-6 mm and the
/// ATT of every sample that holds a solution within 2e-2 mm. Returns the
/// number of targets.
pub fn assert_compensation_matches(ours: &Table, reference: &Table, condition: &str) -> usize {
    assert_same_statuses(ours, reference, condition);
    let mut targets = 0;
    for row in 0..reference.rows.len() {
        let status = reference.text(row, "status");
        let activation = |t: &Table| t.number(row, "hamstring_activation").unwrap();
        let (a, b) = (activation(ours), activation(reference));
        assert!(
            (a - b).abs() <= 2e-3,
            "{condition} row {row}: activation {a} vs {b}"
        );
        let (ta, tb) = (
            ours.number(row, "att_target_mm"),
            reference.number(row, "att_target_mm"),
        );
        assert_eq!(
            ta.is_some(),
            tb.is_some(),
            "{condition} row {row}: target {ta:?} vs {tb:?}"
        );
        if let (Some(ta), Some(tb)) = (ta, tb) {
            assert!(
                (ta - tb).abs() <= 1e-6,
                "{condition} row {row}: target {ta} vs {tb}"
            );
            targets += 1;
        }
        if status != "infeasible" {
            let (x, y) = (
                ours.number(row, "att_mm").unwrap(),
                reference.number(row, "att_mm").unwrap(),
            );
            assert!(
                (x - y).abs() <= 2e-2,
                "{condition} row {row}: ATT {x} vs {y}"
            );
        }
    }
    targets
}

/// Runs the built `kneesim` in the checkout.
pub fn kneesim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("kneesim runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// Standard output of a `kneesim` run that must succeed.
pub fn kneesim_ok(args: &[&str]) -> String {
    let out = kneesim(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    stdout(&out)
}

/// The TOML files of a folder under tests/fixtures/, in order.
pub fn fixtures(folder: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(folder);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// `kneesim ARGS FIXTURE` fails, prints nothing on standard output, does not
/// panic, and says every one of the fixture's `# expect:` lines.
pub fn assert_fixture_refused(fixture: &Path, args: &[&str]) {
    let text = std::fs::read_to_string(fixture).unwrap();
    let expected: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("# expect: "))
        .collect();
    let name = fixture.display();
    assert!(!expected.is_empty(), "{name}: no `# expect:` lines");
    let out = kneesim(&[args, &[fixture.to_str().unwrap()]].concat());
    assert_refused_as_bad_input(&out, &name.to_string(), &expected);
}

/// A run refused as bad input: status 2, nothing on standard output, no
/// panic, and every one of `expected` in its message.
pub fn assert_refused_as_bad_input(out: &Output, name: &str, expected: &[&str]) {
    let err = stderr(out);
    assert!(!out.status.success(), "{name}: accepted");
    assert_eq!(
        out.status.code(),
        Some(2),
        "{name}: bad input is status 2: {err}"
    );
    assert!(out.stdout.is_empty(), "{name}: printed results");
    assert!(!err.contains("panicked"), "{name}: {err}");
    for e in expected {
        assert!(err.contains(e), "{name}: expected {e:?} in\n{err}");
    }
}
