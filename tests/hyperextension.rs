//! The knee at and beyond full extension (docs/model.md §2.1, §4.2, §5.5):
//! the range of every built-in over Winter's stride lowered or raised by a
//! constant, the solution's continuity in the knee angle under fixed loads,
//! and a stride with −6° in stance solved from the command line.

mod common;

use kneesim::ligament::LigamentSet;
use kneesim::scenario::Scenario;
use kneesim::scenario::builtin::BUILTINS;
use kneesim::solver::{Infeasibility, SampleProblem, Status};
use kneesim::study::minimum_activations;

/// A built-in with its knee angles moved by `offset_deg`
/// (`[scenario] knee-angle-offset-deg`), and any other changes of `edits`.
fn shifted(name: &str, offset_deg: f64, edits: &[(&str, &str)]) -> Scenario {
    let base = Scenario::open(name).unwrap();
    let mut doc = base.document();
    doc.insert_value("scenario.knee-angle-offset-deg", &offset_deg.to_string())
        .unwrap();
    for (path, value) in edits {
        doc.set_value(path, value).unwrap();
    }
    base.reparse(&doc.to_string())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The samples at −10° or above that do not solve, over every condition:
/// (condition, % of the cycle, knee angle, why).
fn unsolved(scenario: &Scenario) -> Vec<(String, f64, f64, Infeasibility)> {
    let study = scenario.run_study();
    study
        .conditions
        .iter()
        .flat_map(|c| c.samples.iter().map(move |s| (c, s)))
        .filter(|(_, s)| s.status == Status::Infeasible && s.flexion_deg >= -10.0)
        .map(|(c, s)| {
            let why = s
                .infeasibility
                .unwrap_or_else(|| panic!("{} {}%: infeasible without a reason", c.name, s.pct));
            (c.name.clone(), s.pct, s.flexion_deg, why)
        })
        .collect()
}

const OFFSETS: [f64; 6] = [-11.0, -7.0, -5.0, -3.0, 0.0, 5.0];

/// docs/model.md §4.2's table: how many samples at −10° or above each
/// built-in leaves unsolved at each offset, and that each says why in the
/// words the table gives.
#[test]
fn every_builtin_solves_the_range_or_says_why() {
    let table: [(&str, [usize; 6]); 5] = [
        ("paper", [0, 0, 0, 0, 0, 0]),
        ("substitute", [13, 25, 22, 10, 7, 7]),
        ("paper-gastrocnemius", [0, 0, 0, 0, 0, 0]),
        ("substitute-gastrocnemius", [0, 7, 7, 7, 7, 7]),
        ("physiological", [1, 9, 9, 8, 0, 0]),
    ];
    assert_eq!(
        table.len(),
        BUILTINS.len(),
        "every built-in is in the table"
    );
    for (name, counts) in table {
        for (offset, expected) in OFFSETS.into_iter().zip(counts) {
            let failing = unsolved(&shifted(name, offset, &[]));
            assert_eq!(
                failing.len(),
                expected,
                "{name} at {offset}°: {:?}",
                failing
                    .iter()
                    .map(|(c, p, a, w)| format!("{c} {p}% {a}°: {w}"))
                    .collect::<Vec<_>>()
            );
            for (condition, pct, angle, why) in &failing {
                let what = format!("{name} {offset}° {condition} {pct}% at {angle}°: {why}");
                let text = why.to_string();
                match name {
                    // At the floor the quadriceps must pull, against a patella
                    // the groove cannot hold (§4.2).
                    "physiological" => assert!(
                        matches!(why, Infeasibility::PatellaUnbalanced { .. }),
                        "{what}"
                    ),
                    // At the normal activation the tendon would push (heel
                    // strike), or, in the published structure, the contact
                    // runs off the patella's face.
                    "substitute-gastrocnemius" => assert!(
                        *pct <= 1.5 && text.contains("patellar tendon would push"),
                        "{what}"
                    ),
                    _ => assert!(
                        text.contains("patellar tendon would push")
                            || text.contains("PF contact off the patella's face"),
                        "{what}"
                    ),
                }
            }
        }
    }
}

/// Without its floor, `physiological` solves every sample to −10° (§4.2).
#[test]
fn physiological_without_its_floor_solves_to_minus_ten_degrees() {
    for offset in OFFSETS {
        let scenario = shifted(
            "physiological",
            offset,
            &[
                ("conditions[0].activation.floor", "0.0"),
                ("conditions[1].activation.floor", "0.0"),
            ],
        );
        let failing = unsolved(&scenario);
        assert!(failing.is_empty(), "at {offset}°: {failing:?}");
    }
}

/// The largest change per 0.25° step that counts as continuous: TF in body
/// weights, the hamstrings' and the quadriceps' activations. A walking knee's
/// forces move by a few hundredths of a body weight per degree here (the
/// largest step seen is 0.19 BW); the published structure's spikes were 15 BW
/// and 1.6 MIF in one step (§4.2).
const TF_STEP_BW: f64 = 0.25;
const HAMSTRING_STEP: f64 = 0.02;
const QUADRICEPS_STEP: f64 = 0.03;

/// Terminal stance, loading response, mid-swing and late swing.
const SAMPLES: [usize; 5] = [5, 24, 28, 34, 67];

/// Under a sample's walking loads, the knee angle stepped from +5° to −10°:
/// the minimum activation's equilibrium moves by no more than the bounds per
/// step, for every built-in with a gastrocnemius, healthy and ACL-deficient;
/// every step solves down to −10° (`physiological`: −7.25°, docs/model.md
/// §4.2), every equilibrium balances, and where the mechanics change, the
/// solution says so.
#[test]
fn the_solution_is_continuous_through_full_extension() {
    for (name, solves_to) in [
        ("paper-gastrocnemius", -10.0),
        ("substitute-gastrocnemius", -10.0),
        ("physiological", -7.25),
    ] {
        let scenario = Scenario::open(name).unwrap();
        assert!(scenario.model.params.gastrocnemius.is_some(), "{name}");
        let bw = 9.81 * scenario.subject_mass_kg.unwrap();
        let loads = scenario.loads();
        let mut changes = [false; 3];
        for cut in [LigamentSet::EMPTY, LigamentSet::ACL] {
            for &i in &SAMPLES {
                let mut previous: Option<(f64, f64, f64)> = None;
                for step in 0..=60 {
                    let angle = 5.0 - 0.25 * step as f64;
                    let mut at = loads[i];
                    at.flexion_deg = angle;
                    at.flexion_rad = angle.to_radians();
                    let problems = [SampleProblem::new(&scenario.model, at, cut)];
                    let what = format!("{name} {cut:?} {}% at {angle}°", at.pct);
                    let solved = minimum_activations(&problems)[0].and_then(|a| {
                        problems[0]
                            .solve(a, Default::default())
                            .equilibrium
                            .map(|eq| (a, eq))
                    });
                    let Some((a, eq)) = solved else {
                        assert!(angle < solves_to, "{what}: unsolved");
                        previous = None;
                        continue;
                    };
                    assert!(eq.residual() < 1e-9, "{what}: residuals {:?}", eq.residuals);
                    let height = scenario.model.params.patella_height;
                    changes[0] |= eq.patella.on_corner(height) && !eq.patella.lifted;
                    changes[1] |= eq.patella.lifted;
                    changes[2] |= eq.extensors_slack;
                    let now = (eq.tf_contact_force / bw, a, eq.quadriceps_activation);
                    if let Some(before) = previous {
                        assert!(
                            (now.0 - before.0).abs() <= TF_STEP_BW,
                            "{what}: TF {before:?} → {now:?}"
                        );
                        assert!(
                            (now.1 - before.1).abs() <= HAMSTRING_STEP,
                            "{what}: a_H {before:?} → {now:?}"
                        );
                        assert!(
                            (now.2 - before.2).abs() <= QUADRICEPS_STEP,
                            "{what}: a_Q {before:?} → {now:?}"
                        );
                    }
                    previous = Some(now);
                }
            }
        }
        // Each knee meets the corner contact; the lifted patella and the
        // slack extensors are where the loads ask for them.
        assert!(changes[0], "{name}: no corner contact in the range");
        if name == "paper-gastrocnemius" {
            assert!(changes[1], "{name}: the patella never lifted");
        }
        if name == "physiological" {
            assert!(changes[2], "{name}: the extensors never went slack");
        }
    }
}

/// The published structure (`paper-gastrocnemius` without the extended
/// contact and the slack extensors) under the same loads: the spike the
/// extended contact removes, so that the bound above can fail.
#[test]
fn without_the_extended_contact_the_solution_jumps() {
    let scenario = shifted(
        "paper-gastrocnemius",
        0.0,
        &[
            ("patella.extended-contact", "false"),
            ("patellar-tendon.may-go-slack", "false"),
        ],
    );
    let bw = 9.81 * scenario.subject_mass_kg.unwrap();
    let at = scenario.loads()[24];
    let tf = |angle: f64| {
        let mut l = at;
        l.flexion_deg = angle;
        l.flexion_rad = angle.to_radians();
        let problems = [SampleProblem::new(&scenario.model, l, LigamentSet::EMPTY)];
        minimum_activations(&problems)[0]
            .and_then(|a| problems[0].solve(a, Default::default()).equilibrium)
            .map(|eq| eq.tf_contact_force / bw)
    };
    let jump = (0..24)
        .filter_map(|k| {
            let angle = 2.0 - 0.25 * k as f64;
            Some((tf(angle - 0.25)? - tf(angle)?).abs())
        })
        .fold(0.0, f64::max);
    assert!(jump > 10.0 * TF_STEP_BW, "largest step {jump} BW");
}

/// `kneesim solve` on a stride whose stance dips to −5.9° (Winter's lowered by
/// 11°): every sample of every condition solves, and no sample's TF force is
/// above twice its neighbours' mean.
#[test]
fn a_stride_with_minus_six_degrees_in_stance_solves_without_spikes() {
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("recurvatum.toml");
    let copy = copy.to_str().unwrap();
    common::kneesim_ok(&["scenarios", "--copy", "paper-gastrocnemius", "--out", copy]);
    for condition in ["healthy", "acld", "comp50", "comp100"] {
        let out = common::kneesim_ok(&[
            "solve",
            "--scenario",
            copy,
            "--set",
            "scenario.knee-angle-offset-deg=-11",
            "--condition",
            condition,
        ]);
        let table = common::Table::parse(&out);
        let n = table.rows.len();
        assert_eq!(n, 70);
        let stance_min = (0..n)
            .filter(|&r| (20.0..60.0).contains(&table.number(r, "pct").unwrap()))
            .map(|r| table.number(r, "knee_angle_deg").unwrap())
            .fold(f64::INFINITY, f64::min);
        assert!(
            (stance_min + 5.9).abs() < 0.05,
            "stance reaches {stance_min}°"
        );
        let tf: Vec<f64> = (0..n)
            .map(|r| {
                assert_ne!(table.text(r, "status"), "infeasible", "{condition} row {r}");
                table.number(r, "tf_contact_n").unwrap()
            })
            .collect();
        for r in 1..n - 1 {
            let neighbours = 0.5 * (tf[r - 1] + tf[r + 1]);
            assert!(
                tf[r] <= 2.0 * neighbours,
                "{condition} row {r}: {} against {neighbours}",
                tf[r]
            );
        }
    }
}
