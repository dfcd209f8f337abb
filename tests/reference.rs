//! Agreement with an independent implementation of the model
//! (tests/data/reference/README.md): the same status on every sample, X0 within
//! 1e-6 mm, and every force and activation within 1e-6 relative where both
//! solved.

mod common;

use common::{Table, substitute};
use kneesim::ligament::LigamentSet;
use kneesim::report;
use kneesim::solver::solve_cycle;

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
    assert_eq!(
        ours.rows.len(),
        reference.rows.len(),
        "{reference_file}: sample count"
    );

    let mut compared = 0;
    for row in 0..reference.rows.len() {
        let status = reference.text(row, "status");
        assert_eq!(
            ours.text(row, "status"),
            status,
            "{reference_file} row {row}: status"
        );
        for column in report::columns().iter().map(|c| c.name.as_str()) {
            if column == "residual" {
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
