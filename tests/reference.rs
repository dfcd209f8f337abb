//! Agreement with an independent implementation of the model
//! (tests/data/reference/README.md). At a given activation: the same status on
//! every sample, X0 within 1e-6 mm, and every force and activation within 1e-6
//! relative where both solved. For the activation searches, which both
//! implementations resolve to 1e-3 by bisection: the same status on every sample,
//! activations within 2e-3 and the ATT of compensated samples within 2e-2 mm.

mod common;

use common::{
    Table, assert_compensation_matches, assert_matches_reference,
    assert_minimum_activation_matches, substitute, table_of,
};
use kneesim::ligament::LigamentSet;
use kneesim::solver::solve_cycle;
use kneesim::study::StudyResult;

fn compare(reference_file: &str, cut: LigamentSet) {
    let scenario = substitute();
    let cycle = solve_cycle(
        &scenario.model,
        &scenario.loads(),
        &scenario.normal_activations(),
        cut,
    );
    let ours = table_of(&cycle.samples);
    let reference = Table::reference(reference_file);
    let (compared, _, _) = assert_matches_reference(&ours, &reference, reference_file);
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
    table_of(&study.condition(condition).unwrap().samples)
}

#[test]
fn minimum_activation_matches_the_reference() {
    let study = study();
    let ours = rows_of(&study, "healthy");
    let reference = Table::reference("healthy.csv");
    let positive = assert_minimum_activation_matches(&ours, &reference, "healthy");
    assert!(
        positive > 20,
        "only {positive} samples need hamstring force"
    );
}

fn compare_compensation(condition: &str) {
    let study = study();
    let ours = rows_of(&study, condition);
    let reference = Table::reference(&format!("{condition}.csv"));
    let targets = assert_compensation_matches(&ours, &reference, condition);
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
