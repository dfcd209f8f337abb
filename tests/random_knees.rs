//! Random but plausible knees: the solver never panics, never reports a NaN,
//! and every sample it calls solved is a physical equilibrium.

mod common;

use common::substitute;
use kneesim::geometry::Vec2;
use kneesim::ligament::{Ligament, LigamentSet};
use kneesim::outputs::catalogue;
use kneesim::params::KneeModel;
use kneesim::solver::{Status, solve_cycle};
use proptest::prelude::*;

fn nudge() -> impl Strategy<Value = Vec2> {
    (-4.0..4.0f64, -4.0..4.0f64).prop_map(|(x, y)| Vec2::new(x, y))
}

#[derive(Debug, Clone)]
struct Perturbation {
    slope_deg: f64,
    condyle: Vec2,
    groove: Vec2,
    groove_radius: f64,
    patella: (f64, f64),
    tendon: f64,
    tuberosity: Vec2,
    mif_scale: f64,
    strains: Vec<f64>,
    activation: f64,
    cut: u8,
}

fn perturbation() -> impl Strategy<Value = Perturbation> {
    (
        (-10.0..10.0f64, nudge(), nudge(), -3.0..3.0f64),
        (
            (-4.0..4.0f64, -4.0..4.0f64),
            -4.0..4.0f64,
            nudge(),
            0.5..2.0f64,
        ),
        (
            proptest::collection::vec(-0.05..0.05f64, 7),
            0.0..2.0f64,
            0u8..128,
        ),
    )
        .prop_map(
            |(
                (slope_deg, condyle, groove, groove_radius),
                (patella, tendon, tuberosity, mif_scale),
                (strains, activation, cut),
            )| {
                Perturbation {
                    slope_deg,
                    condyle,
                    groove,
                    groove_radius,
                    patella,
                    tendon,
                    tuberosity,
                    mif_scale,
                    strains,
                    activation,
                    cut,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_knees_solve_soundly(p in perturbation()) {
        let scenario = substitute();
        let mut params = scenario.model.params.clone();
        params.slope_rad = p.slope_deg.to_radians();
        params.condyle.centre += p.condyle;
        params.groove.centre += p.groove;
        params.groove.radius += p.groove_radius;
        params.patella_height += p.patella.0;
        params.patella_thickness += p.patella.1;
        params.tendon_length += p.tendon;
        params.tuberosity += p.tuberosity;
        for h in &mut params.hamstrings {
            h.mif *= p.mif_scale;
        }
        for (l, e) in params.ligaments.iter_mut().zip(&p.strains) {
            l.reference_strain = *e;
        }
        let cut: LigamentSet = Ligament::ALL.into_iter().filter(|l| p.cut & (1 << l.index()) != 0).collect();
        let model = KneeModel::new(params).unwrap();
        let loads = scenario.loads();
        let cycle = solve_cycle(&model, &loads, &vec![p.activation; loads.len()], cut);
        prop_assert_eq!(cycle.samples.len(), loads.len());
        for s in &cycle.samples {
            for c in catalogue() {
                if let Some(v) = c.value(s) {
                    prop_assert!(v.is_finite(), "{} at {}%", c.key, s.pct);
                }
            }
            match (s.status, s.equilibrium) {
                (Status::Solved, Some(eq)) => {
                    prop_assert!(eq.residual() < 1e-6, "residual {} at {}%", eq.residual(), s.pct);
                    prop_assert!(eq.tf_contact_force >= 0.0 && eq.pf_contact_force >= 0.0);
                    prop_assert!(eq.tendon_tension > 0.0 && eq.quadriceps_force >= 0.0);
                    prop_assert!((0.0..=model.params.patella_height).contains(&eq.patella.s));
                    for l in cut.iter() {
                        prop_assert_eq!(eq.ligament_tensions[l.index()], 0.0);
                    }
                }
                (Status::Infeasible, None) => prop_assert!(s.infeasibility.is_some()),
                other => prop_assert!(false, "inconsistent sample {:?}", other),
            }
        }
    }
}
