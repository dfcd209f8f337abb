//! The study level (docs/model.md §6): minimum activation, compensation, the
//! conditions of a scenario and their summary.

mod common;

use std::path::Path;
use std::process::Command;

use common::{Table, substitute};
use kneesim::ligament::LigamentSet;
use kneesim::outputs::{self, catalogue};
use kneesim::scenario::Scenario;
use kneesim::solver::{SampleProblem, Status, WarmStart};
use kneesim::study::{ActivationRule, Compensation, Condition, REACH_TOLERANCE_MM};

fn with_conditions(extra: &str) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let text = std::fs::read_to_string(dir.join("substitute.toml")).unwrap() + extra;
    Scenario::parse("edited.toml", &text, Some(&dir)).unwrap()
}

/// A compensated condition like the published ones, with another fraction.
fn compensation(name: &str, fraction: f64) -> String {
    format!(
        r#"
[[conditions]]
name = "{name}"
knee = "acl-deficient"
activation = {{ compensate = {{ fraction = {fraction:?}, window-pct = [7.0, 60.0], healthy = "healthy", deficient = "acld" }} }}
"#
    )
}

#[test]
fn minimum_activation_is_the_feasibility_threshold() {
    let scenario = substitute();
    let study = scenario.run_study();
    let loads = scenario.loads();
    let mut positive = 0;
    for (knee, cut) in [("healthy", LigamentSet::EMPTY), ("acld", LigamentSet::ACL)] {
        let condition = study.condition(knee).unwrap();
        for (s, l) in condition.samples.iter().zip(&loads) {
            let problem = SampleProblem::new(&scenario.model, *l, cut);
            let at = |a: f64| problem.solve(a, WarmStart::default()).status;
            match s.min_activation {
                Some(0.0) => assert_eq!(at(0.0), Status::Solved, "{knee} {}%", s.pct),
                Some(m) => {
                    positive += 1;
                    assert_eq!(
                        at(0.0),
                        Status::Infeasible,
                        "{knee} {}%: feasible with no hamstring force",
                        s.pct
                    );
                    assert_eq!(at(m), Status::Solved, "{knee} {}%: minimum {m}", s.pct);
                    assert_eq!(
                        at(m - 1e-3),
                        Status::Infeasible,
                        "{knee} {}%: just below {m}",
                        s.pct
                    );
                }
                None => {
                    for k in 0..=60 {
                        assert_ne!(at(0.05 * k as f64), Status::Solved, "{knee} {}%", s.pct);
                    }
                }
            }
        }
    }
    assert!(
        positive > 40,
        "only {positive} samples with a positive minimum"
    );
}

#[test]
fn compensated_samples_meet_their_targets_from_the_normal_activation_up() {
    let scenario = substitute();
    let study = scenario.run_study();
    let normal = scenario.normal_activations();
    for name in ["comp50", "comp100"] {
        let c = study.condition(name).unwrap();
        let mut targets = 0;
        for (s, a_normal) in c.samples.iter().zip(&normal) {
            assert!(
                s.activation >= *a_normal,
                "{name} {}%: {} below normal {a_normal}",
                s.pct,
                s.activation
            );
            if let Some(target) = s.att_target {
                targets += 1;
                assert!(
                    (7.0..=60.0).contains(&s.pct),
                    "{name}: target outside the window at {}%",
                    s.pct
                );
                match s.status {
                    Status::Solved => {
                        let att = s.equilibrium.unwrap().att;
                        assert!(
                            att <= target + 1e-3,
                            "{name} {}%: ATT {att} above target {target}",
                            s.pct
                        );
                    }
                    Status::Unreachable => assert!(s.equilibrium.is_some(), "{name} {}%", s.pct),
                    Status::Infeasible => {}
                }
            } else {
                assert_ne!(s.status, Status::Unreachable, "{name} {}%", s.pct);
                assert_eq!(
                    s.activation, *a_normal,
                    "{name} {}%: no target, normal activation",
                    s.pct
                );
            }
        }
        assert!(targets > 30, "{name}: {targets} targets");
    }
}

#[test]
fn zero_compensation_is_the_deficient_knee() {
    let scenario = with_conditions(&compensation("comp0", 0.0));
    let study = scenario.run_study();
    let (acld, comp0) = (
        study.condition("acld").unwrap(),
        study.condition("comp0").unwrap(),
    );
    for (a, c) in acld.samples.iter().zip(&comp0.samples) {
        assert_eq!(a.status, c.status, "{}%", a.pct);
        assert_eq!(a.activation, c.activation, "{}%", a.pct);
        if let (Some(ea), Some(ec)) = (a.equilibrium, c.equilibrium) {
            assert!(
                (ea.x0 - ec.x0).abs() < 1e-9,
                "{}%: X0 {} vs {}",
                a.pct,
                ea.x0,
                ec.x0
            );
            assert!(ec.att <= c.att_target.unwrap_or(f64::INFINITY) + REACH_TOLERANCE_MM);
        }
    }
}

#[test]
fn more_compensation_needs_more_hamstring_force() {
    let scenario = with_conditions(&compensation("comp75", 0.75));
    let study = scenario.run_study();
    let get = |n: &str| &study.condition(n).unwrap().samples;
    let (c50, c75, c100) = (get("comp50"), get("comp75"), get("comp100"));
    let mut compared = 0;
    for i in 0..c50.len() {
        let reached = [&c50[i], &c75[i], &c100[i]]
            .iter()
            .all(|s| s.status == Status::Solved && s.att_target.is_some());
        if reached {
            compared += 1;
            let (a, b, c) = (c50[i].activation, c75[i].activation, c100[i].activation);
            assert!(a <= b && b <= c, "{}%: {a} {b} {c}", c50[i].pct);
        }
    }
    assert!(compared >= 1, "no sample reached all three targets");
}

/// Every sample of every condition that holds an equilibrium is one.
#[test]
fn every_condition_holds_physical_equilibria() {
    let scenario = substitute();
    for c in scenario.run_study().conditions {
        for s in &c.samples {
            let Some(eq) = s.equilibrium else { continue };
            assert!(
                eq.residual() < 1e-6,
                "{} {}%: residual {}",
                c.name,
                s.pct,
                eq.residual()
            );
            assert!(
                eq.tf_contact_force >= 0.0 && eq.pf_contact_force >= 0.0,
                "{} {}%",
                c.name,
                s.pct
            );
            assert!(
                eq.tendon_tension > 0.0 && eq.quadriceps_force >= 0.0,
                "{} {}%",
                c.name,
                s.pct
            );
            assert!(
                eq.ligament_tensions.iter().all(|t| *t >= 0.0),
                "{} {}%",
                c.name,
                s.pct
            );
            if c.cut.contains(kneesim::ligament::Ligament::Aacl) {
                assert_eq!(eq.ligament_tensions[0], 0.0);
            }
        }
    }
}

#[test]
fn peaks_are_the_largest_magnitudes_of_the_per_sample_results() {
    let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args([
            "study",
            "--scenario",
            "scenarios/substitute.toml",
            "--format",
            "json",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let conditions = json["conditions"].as_array().unwrap();
    assert_eq!(conditions.len(), 4);
    let csv_of = |name: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
            .args([
                "solve",
                "--scenario",
                "scenarios/substitute.toml",
                "--condition",
                name,
            ])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        Table::parse(std::str::from_utf8(&out.stdout).unwrap())
    };
    let healthy = csv_of("healthy");
    let peak_of = |t: &Table, column: &str| -> Option<(f64, f64)> {
        (0..t.rows.len())
            .filter(|&r| t.text(r, "status") == "solved")
            .filter_map(|r| {
                t.number(r, column)
                    .map(|v| (v, t.number(r, "pct").unwrap()))
            })
            .fold(None, |best, p| match best {
                Some(b) if b.0.abs() >= p.0.abs() => Some(b),
                _ => Some(p),
            })
    };
    for c in conditions {
        let name = c["name"].as_str().unwrap();
        let table = csv_of(name);
        let count = |status: &str| {
            (0..table.rows.len())
                .filter(|&r| table.text(r, "status") == status)
                .count()
        };
        assert_eq!(c["solved"], count("solved"), "{name}");
        assert_eq!(c["infeasible"], count("infeasible"), "{name}");
        assert_eq!(c["unreachable"], count("unreachable"), "{name}");
        let mut checked = 0;
        for column in outputs::summarised([]).iter().map(|c| c.key.clone()) {
            let peak = &c["peaks"][&column];
            match peak_of(&table, &column) {
                None => assert!(peak.is_null(), "{name} {column}"),
                Some((v, pct)) => {
                    assert_eq!(peak["value"].as_f64().unwrap(), v, "{name} {column}");
                    assert_eq!(peak["pct"].as_f64().unwrap(), pct, "{name} {column}");
                    let change = &c["change_pct"][&column];
                    match peak_of(&healthy, &column) {
                        Some((h, _)) if h != 0.0 => {
                            let expected = (v - h) / h.abs() * 100.0;
                            assert!(
                                (change.as_f64().unwrap() - expected).abs() < 1e-9,
                                "{name} {column}"
                            );
                        }
                        _ => assert!(change.is_null(), "{name} {column}"),
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked > 20, "{name}: {checked} peaks");
    }
}

#[test]
fn study_runs_from_anywhere_with_the_embedded_defaults() {
    let out = Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .arg("study")
        .current_dir(std::env::temp_dir())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for expected in [
        "healthy",
        "acld",
        "comp50",
        "comp100",
        "anterior tibial translation (mm)",
        "tibiofemoral contact force (N)",
        "unreachable samples",
    ] {
        assert!(text.contains(expected), "{expected} missing from\n{text}");
    }
}

#[test]
fn conditions_can_cut_any_ligament_and_hold_a_constant_activation() {
    let scenario = with_conditions(
        r#"
[[conditions]]
name = "pcld"
knee = { cut = ["apcl", "ppcl"] }
activation = { constant = 0.3 }

[[conditions]]
name = "minimum"
knee = "healthy"
activation = "minimum"
"#,
    );
    let study = scenario.run_study();
    let pcld = study.condition("pcld").unwrap();
    assert!(pcld.samples.iter().all(|s| s.activation == 0.3));
    for s in pcld.samples.iter().filter_map(|s| s.equilibrium) {
        assert_eq!(s.ligament_tensions[2], 0.0);
        assert_eq!(s.ligament_tensions[3], 0.0);
    }
    let minimum = study.condition("minimum").unwrap();
    for s in &minimum.samples {
        match s.min_activation {
            Some(m) => {
                assert_eq!(s.activation, m);
                assert_eq!(s.status, Status::Solved, "{}%", s.pct);
            }
            None => assert_eq!(s.status, Status::Infeasible),
        }
    }
    // Rules as data round-trip through the library types.
    let comp = scenario.condition("comp50").unwrap();
    assert_eq!(
        comp.rule,
        ActivationRule::Compensate(Compensation {
            fraction: 0.5,
            window_pct: (7.0, 60.0),
            healthy: "healthy".into(),
            deficient: "acld".into(),
            cap: 3.0,
        })
    );
    let _: &Condition = comp;
    assert_eq!(
        catalogue()
            .iter()
            .filter(|c| c.key == "att_target_mm")
            .count(),
        1
    );
}

/// A compensation starts from the deficient condition's own activation: in
/// the physiological knee (a floor rule, not the normal curve) its samples
/// without a target keep that activation, and those with one never go below.
#[test]
fn compensation_starts_from_the_deficient_knees_activation() {
    let s = Scenario::from_builtin(kneesim::scenario::builtin::builtin("physiological").unwrap());
    let study = s.run_study();
    let acld = &study.condition("acld").unwrap().samples;
    for name in ["comp50", "comp100"] {
        let comp = &study.condition(name).unwrap().samples;
        let mut targets = 0;
        for (c, d) in comp.iter().zip(acld) {
            match c.att_target {
                None => assert_eq!(c.activation, d.activation, "{name} at {}%", c.pct),
                Some(_) => {
                    targets += 1;
                    assert!(c.activation >= d.activation, "{name} at {}%", c.pct);
                }
            }
        }
        assert!(targets > 10, "{name}: {targets} samples with a target");
        // And not from the published curve, which is far higher.
        let normal = s.normal_activations();
        assert!(
            comp.iter()
                .zip(&normal)
                .any(|(c, n)| c.activation < n - 0.1)
        );
    }
}
