//! Agreement with an independent implementation of the model
//! (tests/data/reference/README.md). At a given activation: the same status on
//! every sample, X0 within 1e-6 mm, and every force and activation within 1e-6
//! relative where both solved. For the activation searches, which both
//! implementations resolve to 1e-3 by bisection: the same status on every sample,
//! activations within 2e-3 and the ATT of compensated samples within 2e-2 mm.

mod common;

use common::{Table, substitute};
use kneesim::ligament::LigamentSet;
use kneesim::outputs::catalogue;
use kneesim::report;
use kneesim::solver::solve_cycle;
use kneesim::study::StudyResult;

/// Lengths compared absolutely (mm).
const LENGTH_COLUMNS: [&str; 7] = [
    "x0_mm",
    "y0_mm",
    "att_mm",
    "tf_contact_x_mm",
    "tf_contact_y_mm",
    "pf_contact_x_mm",
    "pf_contact_y_mm",
];

/// The same number of samples, and the same status on every one.
fn assert_same_statuses(ours: &Table, reference: &Table, what: &str) {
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

fn compare(reference_file: &str, cut: LigamentSet) {
    let scenario = substitute();
    let cycle = solve_cycle(
        &scenario.model,
        &scenario.loads(),
        &scenario.normal_activations(),
        cut,
    );
    let mut ours = Vec::new();
    report::write_csv(&mut ours, &cycle.samples).unwrap();
    let ours = Table::parse(std::str::from_utf8(&ours).unwrap());
    let reference = Table::reference(reference_file);
    assert_same_statuses(&ours, &reference, reference_file);
    let mut compared = 0;
    for row in 0..reference.rows.len() {
        for column in catalogue().iter().map(|c| c.key.as_str()) {
            // The activation searches' columns are compared below.
            // The diagnostics (docs/model.md §7) are kneesim's own, not the
            // reference's.
            if [
                "residual",
                "min_hamstring_activation",
                "att_target_mm",
                "hamstring_angle_deg",
                "tendon_angle_deg",
            ]
            .contains(&column)
            {
                continue;
            }
            let (a, b) = (ours.number(row, column), reference.number(row, column));
            let (Some(a), Some(b)) = (a, b) else {
                assert_eq!(
                    a.is_some(),
                    b.is_some(),
                    "{reference_file} row {row} {column}: {a:?} vs {b:?}"
                );
                continue;
            };
            let ok = if LENGTH_COLUMNS.contains(&column)
                || column == "knee_angle_deg"
                || column == "pct"
            {
                (a - b).abs() <= 1e-6
            } else {
                (a - b).abs() <= 1e-6 * a.abs().max(b.abs()) + 1e-9
            };
            assert!(
                ok,
                "{reference_file} row {row} {column}: ours {a}, reference {b}"
            );
            compared += 1;
        }
    }
    assert!(
        compared > 60 * 25,
        "{reference_file}: only {compared} values compared"
    );
}

#[test]
fn healthy_knee_matches_the_reference() {
    compare("healthy.csv", LigamentSet::EMPTY);
}

#[test]
fn acl_deficient_knee_matches_the_reference() {
    compare("acld.csv", LigamentSet::ACL);
}

fn study() -> StudyResult {
    substitute().run_study()
}

fn rows_of(study: &StudyResult, condition: &str) -> Table {
    let mut out = Vec::new();
    report::write_csv(&mut out, &study.condition(condition).unwrap().samples).unwrap();
    Table::parse(std::str::from_utf8(&out).unwrap())
}

#[test]
fn minimum_activation_matches_the_reference() {
    let study = study();
    let ours = rows_of(&study, "healthy");
    let reference = Table::reference("healthy.csv");
    let mut positive = 0;
    for row in 0..reference.rows.len() {
        let (a, b) = (
            ours.number(row, "min_hamstring_activation"),
            reference.number(row, "min_hamstring_activation"),
        );
        let (Some(a), Some(b)) = (a, b) else {
            assert_eq!(a, b, "row {row}");
            continue;
        };
        assert!(
            (a - b).abs() <= 2e-3,
            "row {row}: minimum activation {a} vs {b}"
        );
        assert_eq!(a == 0.0, b == 0.0, "row {row}: {a} vs {b}");
        positive += usize::from(b > 0.0);
    }
    assert!(
        positive > 20,
        "only {positive} samples need hamstring force"
    );
}

fn compare_compensation(condition: &str) {
    let study = study();
    let ours = rows_of(&study, condition);
    let reference = Table::reference(&format!("{condition}.csv"));
    assert_same_statuses(&ours, &reference, condition);
    let mut targets = 0;
    for row in 0..reference.rows.len() {
        let status = reference.text(row, "status");
        let activation = |t: &Table| t.number(row, "hamstring_activation").unwrap();
        let (a, b) = (activation(&ours), activation(&reference));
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
    assert!(targets > 30, "{condition}: only {targets} targets");
}

#[test]
fn half_compensation_matches_the_reference() {
    compare_compensation("comp50");
}

#[test]
fn full_compensation_matches_the_reference() {
    compare_compensation("comp100");
}
