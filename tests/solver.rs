//! Physical invariants of the solver on every sample of both knees, the fast
//! solve against a brute-force one, and the loads of docs/model.md §4.

mod common;

use common::substitute;
use kneesim::geometry::{Vec2, cross};
use kneesim::ligament::{Ligament, LigamentSet};
use kneesim::loads::knee_resultant;
use kneesim::solver::{SampleProblem, Status, solve_cycle};

const KNEES: [(&str, LigamentSet); 2] =
    [("healthy", LigamentSet::EMPTY), ("acld", LigamentSet::ACL)];

#[test]
fn every_solved_sample_is_a_physical_equilibrium() {
    let scenario = substitute();
    let model = &scenario.model;
    let loads = scenario.loads();
    for activations in [
        scenario.normal_activations(),
        vec![0.0; loads.len()],
        vec![1.0; loads.len()],
    ] {
        for (knee, cut) in KNEES {
            let cycle = solve_cycle(model, &loads, &activations, cut);
            for s in &cycle.samples {
                let at = format!("{knee} at {}% (a_H = {})", s.pct, s.activation);
                let Some(eq) = s.equilibrium else {
                    assert_eq!(s.status, Status::Infeasible, "{at}");
                    assert!(
                        s.infeasibility.is_some(),
                        "{at}: an infeasible sample says why"
                    );
                    continue;
                };
                assert_eq!(s.status, Status::Solved, "{at}");
                for (i, r) in eq.residuals.iter().enumerate() {
                    assert!(r.abs() < 1e-6, "{at}: residual {i} is {r}");
                }
                // The feasibility conditions of §5.
                assert!(
                    eq.tf_contact_force >= 0.0,
                    "{at}: N_TF {}",
                    eq.tf_contact_force
                );
                assert!(eq.tendon_tension > 0.0, "{at}: T {}", eq.tendon_tension);
                assert!(
                    eq.patella.tendon_dir.y > 0.0,
                    "{at}: the tendon pulls the tibia proximally"
                );
                assert!(
                    eq.pf_contact_force >= 0.0,
                    "{at}: N_PF {}",
                    eq.pf_contact_force
                );
                assert!(
                    eq.quadriceps_force >= 0.0,
                    "{at}: F_Q {}",
                    eq.quadriceps_force
                );
                assert!(
                    (0.0..=model.params.patella_height).contains(&eq.patella.s),
                    "{at}: s {}",
                    eq.patella.s
                );
                // Ligaments pull, along their line, and are exactly zero when slack or cut.
                let origin = Vec2::new(eq.x0, eq.y0);
                let rot = kneesim::geometry::Rotation::new(s.flexion_deg.to_radians());
                for l in Ligament::ALL {
                    let lp = &model.params.ligaments[l.index()];
                    let (tension, force) = (
                        eq.ligament_tensions[l.index()],
                        eq.ligament_forces[l.index()],
                    );
                    assert!(tension >= 0.0, "{at}: {} tension {tension}", l.label());
                    let span = rot.apply(lp.femoral) + origin - lp.tibial;
                    let slack = span.norm() <= model.laws[l.index()].zero_load_length;
                    if cut.contains(l) || slack {
                        assert_eq!(tension, 0.0, "{at}: {} must carry nothing", l.label());
                        assert_eq!(force, Vec2::zeros(), "{at}: {}", l.label());
                    } else {
                        assert!(
                            cross(force, span).abs() <= 1e-9 * tension.max(1.0),
                            "{at}: {} along its line",
                            l.label()
                        );
                        assert!(force.dot(&span) >= 0.0, "{at}: {} pulls", l.label());
                    }
                }
                if cut == LigamentSet::ACL {
                    assert_eq!(eq.ligament_tensions[Ligament::Aacl.index()], 0.0);
                    assert_eq!(eq.ligament_tensions[Ligament::Pacl.index()], 0.0);
                }
            }
        }
    }
}

#[test]
fn nearly_every_sample_solves_with_the_normal_activation() {
    let scenario = substitute();
    let loads = scenario.loads();
    for (knee, cut) in KNEES {
        let cycle = solve_cycle(&scenario.model, &loads, &scenario.normal_activations(), cut);
        let infeasible: Vec<f64> = cycle
            .samples
            .iter()
            .filter(|s| s.status == Status::Infeasible)
            .map(|s| s.pct)
            .collect();
        // Only heel strike, where the normal activation is below the minimum
        // (README: "Samples that do not solve").
        assert!(
            infeasible.iter().all(|p| *p < 2.0),
            "{knee}: infeasible at {infeasible:?}"
        );
        assert!(
            infeasible.len() <= 2,
            "{knee}: infeasible at {infeasible:?}"
        );
    }
}

/// The fast warm-started solve finds the same solution as a brute-force scan of
/// every root, on every sample of both knees at five activation levels.
#[test]
fn fast_solve_finds_the_same_solutions_as_brute_force() {
    let scenario = substitute();
    let model = &scenario.model;
    let loads = scenario.loads();
    let mut solved = 0;
    for activation in [0.0, 0.25, 0.5, 1.0, 2.0] {
        for (knee, cut) in KNEES {
            let fast = solve_cycle(model, &loads, &vec![activation; loads.len()], cut);
            for (l, f) in loads.iter().zip(&fast.samples) {
                let slow = SampleProblem::new(model, *l, cut).solve_exhaustive(activation);
                let at = format!("{knee} at {}% (a_H = {activation})", l.pct);
                assert_eq!(f.status, slow.status, "{at}");
                if let (Some(a), Some(b)) = (f.equilibrium, slow.equilibrium) {
                    assert!((a.x0 - b.x0).abs() < 1e-9, "{at}: X0 {} vs {}", a.x0, b.x0);
                    assert!(
                        (a.patella.s - b.patella.s).abs() < 1e-9,
                        "{at}: s {} vs {}",
                        a.patella.s,
                        b.patella.s
                    );
                    solved += 1;
                }
            }
        }
    }
    assert!(solved > 400, "only {solved} solved samples compared");
}

/// docs/model.md §4: with P at the knee marker, the shank's Newton–Euler loads
/// are the data set's own knee reaction force and moment.
#[test]
fn shank_loads_reproduce_the_data_sets_knee_reaction() {
    let scenario = substitute();
    assert_eq!(scenario.gait.len(), 70);
    for g in &scenario.gait.samples {
        let (force, moment) = g
            .knee_reaction
            .expect("the default gait file carries the knee reaction");
        let r = knee_resultant(g, &scenario.model.params.shank, 0.0);
        assert!(
            (r.force - force).norm() < 0.5,
            "{}%: force {:?} vs {:?}",
            g.pct,
            r.force,
            force
        );
        assert!(
            (r.moment - moment).abs() < 0.1,
            "{}%: moment {} vs {}",
            g.pct,
            r.moment,
            moment
        );
    }
}
