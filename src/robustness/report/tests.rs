//! The report's tests on knees built by hand.

use super::*;
use crate::robustness::expression::Tolerance;
use crate::robustness::record::{ClaimText, ConditionRecord};
use crate::scenario::FreeParameter;

fn knee(knee: usize, values: [f64; 2], att: Option<f64>, claim: ClaimOutcome) -> KneeRecord {
    KneeRecord {
        knee,
        values: values.to_vec(),
        result: KneeResult::Studied(KneeStudy {
            conditions: vec![ConditionRecord {
                solved: 69,
                infeasible: 1,
                unreachable: 0,
                peaks: vec![att],
                excess_att_mm: None,
            }],
            claims: vec![claim],
            margins: vec![None],
        }),
    }
}

#[test]
fn spreads_fractions_and_sensitivities_of_known_knees() {
    let parameter = |path: &str| FreeParameter {
        path: path.into(),
        min: 0.0,
        max: 10.0,
        value: 5.0,
    };
    let plan = Plan {
        scenario: "s".into(),
        source: "s.toml".into(),
        scenario_sha256: String::new(),
        edits: Vec::new(),
        table: "robustness".into(),
        samples: 6,
        seed: 1,
        parameters: vec![parameter("a"), parameter("b")],
        conditions: vec!["healthy".into()],
        compensated: Vec::new(),
        outputs: vec!["att_mm".into()],
        claims_file: "c.toml".into(),
        claims: vec![ClaimText {
            name: "c".into(),
            sentence: "".into(),
            holds: "healthy.att_mm > 2".into(),
        }],
        tolerance: Tolerance::DEFAULT,
        min_excess_att_mm: 1.0,
        knees: Vec::new(),
        other_differences: Vec::new(),
        reference: KneeStudy {
            conditions: vec![ConditionRecord {
                solved: 70,
                infeasible: 0,
                unreachable: 0,
                peaks: vec![Some(2.5)],
                excess_att_mm: None,
            }],
            claims: vec![ClaimOutcome::Holds],
            margins: vec![Some(0.2)],
        },
    };
    use ClaimOutcome::{Fails, Holds, Tie, Undefined as U};
    // ATT rises with `a` and mostly falls with `b` (ρ = 1 − 6·18/(4·15) = −0.8);
    // the claim holds where a > 1.5.
    let mut records = vec![
        knee(0, [1.0, 9.0], Some(1.0), Fails),
        knee(1, [2.0, 4.0], Some(2.0), Holds),
        knee(2, [3.0, 7.0], Some(3.0), Holds),
        knee(3, [4.0, 1.0], Some(4.0), Holds),
        knee(4, [5.0, 5.0], None, U(Undefined::Infeasible)),
        KneeRecord {
            knee: 5,
            values: vec![11.0, 0.0],
            result: KneeResult::Rejected("too big".into()),
        },
    ];
    let a = analyse(&plan, &records);
    assert_eq!((a.studied, a.rejected), (5, 1));
    // A tie is its own outcome, and does not hold.
    records[0] = knee(0, [1.0, 9.0], Some(1.0), Tie);
    let tied = analyse(&plan, &records);
    let t = &tied.claims[0];
    assert_eq!((t.holds, t.fails, t.ties, t.defined()), (3, 0, 1, 4));
    assert_eq!(t.fraction(), Some(0.75));
    assert_eq!(
        t.deciders[0].0, 0,
        "a tie counts as not holding: {:?}",
        t.deciders
    );
    let json = to_json(&tied);
    assert_eq!(json["claims"][0]["knees_tied"], 1);
    assert_eq!(json["claims"][0]["knees_failing"], 0);
    assert_eq!(json["tolerance"]["relative"], 1e-6);
    let text = table(&tied);
    assert!(
        text.contains("|a − b| ≤ max(1e-6, 1e-6 · max(|a|, |b|))"),
        "{text}"
    );
    let row = text.lines().find(|l| l.starts_with("c ")).unwrap();
    assert_eq!(
        row.split_whitespace().collect::<Vec<_>>(),
        [
            "c",
            "3",
            "0",
            "1",
            "1",
            "infeasible",
            "samples",
            "75.0%",
            "holds"
        ],
        "{text}"
    );
    assert_eq!(a.first_rejection, Some((5, "too big".to_string())));
    let s = &a.spreads[0];
    assert_eq!(s.knees, 4);
    assert_eq!(s.median, Some(2.5));
    assert!((s.p5.unwrap() - 1.15).abs() < 1e-12);
    assert_eq!(s.percentile, Some(50.0));
    let rho = &a.sensitivities[0].rho;
    assert!((rho[0].unwrap() - 1.0).abs() < 1e-12, "{rho:?}");
    assert!((rho[1].unwrap() + 0.8).abs() < 1e-12, "{rho:?}");
    let t = &a.claims[0];
    assert_eq!((t.holds, t.fails, t.defined()), (3, 1, 4));
    assert_eq!(t.fraction(), Some(0.75));
    assert_eq!(t.undefined[0], (Undefined::Infeasible, 1));
    assert_eq!(t.deciders[0].0, 0, "`a` decides it: {:?}", t.deciders);
    let f = &a.failures[0];
    assert_eq!((f.samples, f.infeasible, f.infeasible_knees), (350, 5, 5));
    let text = table(&a);
    assert!(text.contains("5 knees studied, 1 rejected"), "{text}");
    assert!(text.contains("75.0%"), "{text}");
    assert!(text.contains("1 infeasible samples"), "{text}");
    assert_eq!(to_json(&a)["claims"][0]["fraction"], 0.75);
}
