//! The gastrocnemius (docs/model.md §4.1): its force at every sample, the
//! loads it adds to the shank, and the study with it against an independent
//! implementation (tests/data/reference/gastrocnemius/README.md).

mod common;

use std::sync::OnceLock;

use common::{
    Table, assert_compensation_matches, assert_matches_reference,
    assert_minimum_activation_matches, substitute, table_of,
};
use kneesim::geometry::{Vec2, cross};
use kneesim::loads::{gastrocnemius_pull, knee_loads};
use kneesim::params::GastrocnemiusParams;
use kneesim::scenario::Scenario;
use kneesim::solver::SampleSolution;
use kneesim::study::StudyResult;

/// The defaults of docs/model.md §4.1, spelled out.
const DEFAULTS: GastrocnemiusParams = GastrocnemiusParams {
    share: 0.39,
    via_point: Vec2::new(-28.0, 5.0),
    calcaneus_mm: 25.0,
};

/// `scenarios/substitute-gastrocnemius.toml`: the substitute scenario with
/// the gastrocnemius at the defaults.
fn substitute_gastrocnemius() -> Scenario {
    Scenario::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios/substitute-gastrocnemius.toml"),
    )
    .expect("scenarios/substitute-gastrocnemius.toml loads")
}

/// That scenario with other gastrocnemius parameters, written into its file.
fn with_gastrocnemius(g: GastrocnemiusParams) -> Scenario {
    let base = substitute_gastrocnemius();
    let mut doc = base.document();
    for (path, value) in [
        ("gastrocnemius.share", g.share),
        ("gastrocnemius.via-point-mm[0]", g.via_point.x),
        ("gastrocnemius.via-point-mm[1]", g.via_point.y),
        ("gastrocnemius.calcaneus-mm", g.calcaneus_mm),
    ] {
        doc.set_number(path, value, None).unwrap();
    }
    base.reparse(&doc.to_string()).unwrap()
}

/// The study of the substitute scenario with the default gastrocnemius, run once.
fn study() -> &'static StudyResult {
    static STUDY: OnceLock<StudyResult> = OnceLock::new();
    STUDY.get_or_init(|| substitute_gastrocnemius().run_study())
}

fn reference(condition: &str) -> Table {
    Table::reference(&format!("gastrocnemius/{condition}.csv"))
}

fn samples<'a>(study: &'a StudyResult, condition: &str) -> &'a [SampleSolution] {
    &study.condition(condition).unwrap().samples
}

/// The scenario of the reference results holds the defaults, and differs
/// from the substitute scenario in nothing else but the patella's extended
/// contact and the slack extensors (docs/model.md §2.1, §5.5), which change
/// none of its results on this stride (the reference tests below).
#[test]
fn the_defaults_are_those_of_the_model() {
    assert_eq!(GastrocnemiusParams::DEFAULT, DEFAULTS);
    let with = substitute_gastrocnemius();
    assert_eq!(with.model.params.gastrocnemius, Some(DEFAULTS));
    let mut params = with.model.params.clone();
    params.gastrocnemius = None;
    assert!(params.patella_extended_contact && params.extensors_may_go_slack);
    params.patella_extended_contact = false;
    params.extensors_may_go_slack = false;
    assert_eq!(params, substitute().model.params);
    assert_eq!(with.conditions, substitute().conditions);
}

/// The gastrocnemius force of every sample against the reference's, within
/// 1e-6 relative; returns the largest relative deviation.
fn assert_force_matches(samples: &[SampleSolution], reference: &Table, what: &str) -> f64 {
    assert_eq!(samples.len(), reference.rows.len(), "{what}: sample count");
    let mut max_rel = 0f64;
    for (row, s) in samples.iter().enumerate() {
        let ours = s
            .gastrocnemius_force
            .unwrap_or_else(|| panic!("{what} row {row}: no gastrocnemius force"));
        let theirs = reference.number(row, "gastrocnemius_force_n").unwrap();
        let deviation = (ours - theirs).abs();
        assert!(
            deviation <= 1e-6 * ours.abs().max(theirs.abs()) + 1e-9,
            "{what} row {row}: gastrocnemius force {ours} vs {theirs}"
        );
        if theirs != 0.0 {
            max_rel = max_rel.max(deviation / theirs.abs());
        }
    }
    max_rel
}

fn compare_at_normal_activation(condition: &str) {
    let samples = samples(study(), condition);
    let reference = reference(condition);
    let (compared, max_abs, max_rel) =
        assert_matches_reference(&table_of(samples), &reference, condition);
    assert!(
        compared > 60 * 25,
        "{condition}: only {compared} values compared"
    );
    let force_rel = assert_force_matches(samples, &reference, condition);
    println!(
        "{condition}: {compared} values, largest deviations {max_abs:e} mm, {max_rel:e} relative; gastrocnemius force {force_rel:e} relative"
    );
}

#[test]
fn healthy_knee_matches_the_reference() {
    compare_at_normal_activation("healthy");
}

#[test]
fn acl_deficient_knee_matches_the_reference() {
    compare_at_normal_activation("acld");
}

#[test]
fn minimum_activation_matches_the_reference() {
    let ours = table_of(samples(study(), "healthy"));
    let positive = assert_minimum_activation_matches(&ours, &reference("healthy"), "healthy");
    // Heel strike and loading response, and late swing, still need them.
    assert!(
        positive > 15,
        "only {positive} samples need hamstring force"
    );
}

fn compare_compensation(condition: &str) {
    let study = study();
    let ours = table_of(samples(study, condition));
    let reference = reference(condition);
    let targets = assert_compensation_matches(&ours, &reference, condition);
    assert!(targets > 10, "{condition}: only {targets} targets");
    assert_force_matches(samples(study, condition), &reference, condition);
}

#[test]
fn half_compensation_matches_the_reference() {
    compare_compensation("comp50");
}

#[test]
fn full_compensation_matches_the_reference() {
    compare_compensation("comp100");
}

/// The published figure (docs/model.md §8): no hamstring force needed from 8%
/// to 73% of the cycle. Without the gastrocnemius terminal stance needs it.
#[test]
fn no_hamstring_force_is_needed_from_8_to_73_percent() {
    let mut in_window = 0;
    for s in samples(study(), "healthy") {
        if (8.0..=73.0).contains(&s.pct) {
            assert_eq!(
                s.min_activation,
                Some(0.0),
                "{}% of the cycle: minimum activation",
                s.pct
            );
            in_window += 1;
        }
    }
    assert_eq!(in_window, 45);

    let without = substitute().run_study();
    assert!(
        samples(&without, "healthy")
            .iter()
            .any(|s| (8.0..=73.0).contains(&s.pct) && s.min_activation.is_some_and(|a| a > 0.0)),
        "without the gastrocnemius some of 8–73% needs hamstring force"
    );
}

/// With a share of 0 (and the published patella and tendon) the
/// gastrocnemius carries nothing, and every result is that of the published
/// model.
#[test]
fn share_zero_is_the_published_model() {
    let published = substitute();
    let silent = with_gastrocnemius(GastrocnemiusParams {
        share: 0.0,
        ..DEFAULTS
    });
    let mut doc = silent.document();
    doc.set_value("patella.extended-contact", "false").unwrap();
    doc.set_value("patellar-tendon.may-go-slack", "false")
        .unwrap();
    let silent = silent.reparse(&doc.to_string()).unwrap();
    let loads = silent.loads();
    assert!(
        loads.iter().all(|l| l.gastrocnemius_force_n == Some(0.0)),
        "a share of 0 gives no force"
    );
    let cleared: Vec<_> = loads
        .into_iter()
        .map(|l| kneesim::loads::KneeLoads {
            gastrocnemius_force_n: None,
            ..l
        })
        .collect();
    assert_eq!(cleared, published.loads());

    let mut ours = silent.run_study();
    for condition in &mut ours.conditions {
        for s in &mut condition.samples {
            assert_eq!(s.gastrocnemius_force, Some(0.0));
            s.gastrocnemius_force = None;
        }
    }
    let theirs = published.run_study();
    assert_eq!(ours.conditions.len(), 4);
    for (a, b) in ours.conditions.iter().zip(&theirs.conditions) {
        assert_eq!(a.name, b.name);
        for (row, (x, y)) in a.samples.iter().zip(&b.samples).enumerate() {
            assert_eq!(x, y, "{} row {row}", a.name);
            assert_eq!(y.gastrocnemius_force, None);
        }
    }
    assert_eq!(ours, theirs);
}

/// F_G is never negative, exactly 0 where the ankle moment is dorsiflexor and
/// positive where it is plantarflexor; every solution carries its sample's.
#[test]
fn force_is_zero_where_the_ankle_moment_is_dorsiflexor() {
    let scenario = substitute_gastrocnemius();
    let loads = scenario.loads();
    let (mut plantar, mut dorsi) = (0, 0);
    for (g, l) in scenario.gait.samples.iter().zip(&loads) {
        let f = l.gastrocnemius_force_n.unwrap();
        // The line of pull passes behind the ankle, so the force takes the
        // share s of a plantarflexor moment off the shank, and runs within 4°
        // of the tibial axis (docs/model.md §4.1).
        let pull = gastrocnemius_pull(g, &scenario.model, &DEFAULTS);
        let arm = cross(pull.insertion - g.ankle_marker().unwrap(), pull.direction);
        assert!(
            arm < 0.0 && (arm + pull.moment_arm_m).abs() < 1e-15,
            "{}%",
            g.pct
        );
        let shank = Vec2::new(
            g.leg_angle_deg.to_radians().cos(),
            g.leg_angle_deg.to_radians().sin(),
        );
        assert!(
            pull.direction.dot(&shank) > 4f64.to_radians().cos(),
            "{}%",
            g.pct
        );
        assert!(f >= 0.0 && f.is_finite(), "{}%: F_G = {f}", g.pct);
        if g.ankle_moment().unwrap() <= 0.0 {
            assert_eq!(f, 0.0, "{}%: dorsiflexor moment, F_G = {f}", g.pct);
            dorsi += 1;
        } else {
            assert!(f > 0.0, "{}%: plantarflexor moment, F_G = {f}", g.pct);
            plantar += 1;
        }
    }
    // Winter's stride: plantarflexor through most of stance, not in swing.
    assert!(plantar > 30 && dorsi > 20, "{plantar} / {dorsi}");
    for condition in &study().conditions {
        for (s, l) in condition.samples.iter().zip(&loads) {
            assert_eq!(s.gastrocnemius_force, l.gastrocnemius_force_n);
        }
    }
}

/// One sample worked by hand: 44.928% of the cycle (Winter's frame 59, heel
/// off, ankle moment clearly plantarflexor).
#[test]
fn a_sample_by_hand() {
    // The gait data of frame 59 (scenarios/gait/winter-normal.csv), G, SI.
    let pct = 44.928;
    let heel = Vec2::new(1.2585, 0.0794); // H, Table A.2
    let ankle = Vec2::new(1.3196, 0.1205); // A
    let knee = Vec2::new(1.4969, 0.5048);
    let leg_deg: f64 = 65.2; // θ_leg
    let flexion_deg: f64 = 7.3; // α
    let ankle_moment = 87.0; // N·m on the shank, > 0: plantarflexor
    let scenario = substitute_gastrocnemius();
    let index = 31;
    let g = &scenario.gait.samples[index];
    assert_eq!(
        (g.pct, g.heel_marker, g.ankle_marker(), g.knee_marker()),
        (pct, Some(heel), Some(ankle), Some(knee))
    );
    assert_eq!(
        (g.leg_angle_deg, g.knee_angle_deg, g.ankle_moment()),
        (leg_deg, flexion_deg, Some(ankle_moment))
    );
    let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol;

    // C = H + d_c (A − H)/|A − H|: A − H = (0.0611, 0.0411) m, |A − H| =
    // 0.0736371 m, so C = H + 0.025 × (0.829750, 0.558144) = (1.279244, 0.093354).
    let ah = ankle - heel;
    let ah_len = (0.0611f64 * 0.0611 + 0.0411 * 0.0411).sqrt();
    assert!(close(ah_len, 0.0736371, 1e-7));
    let c = Vec2::new(
        1.2585 + 0.025 * 0.0611 / ah_len,
        0.0794 + 0.025 * 0.0411 / ah_len,
    );
    assert!(
        close(c.x, 1.279244, 1e-6) && close(c.y, 0.093354, 1e-6),
        "{c}"
    );
    assert!((c - (heel + 0.025 * ah / ah.norm())).norm() < 1e-15);

    // The femur at X0 = X_ref = 0 on the plateau (β = 8°) at α = 7.3°: the
    // condyle (centre (5.6, −0.1), a 28.5, b 22.5, tilt −3.6°) has its centre
    // at c = R(7.3°)(5.6, −0.1) = (5.567315, 0.612372) and, with φ = α + tilt =
    // 3.7° and n = (−sin 8°, cos 8°), h(n)² = a²(n·(cos φ, sin φ))² +
    // b²(n·(−sin φ, cos φ))²: h = 22.538196; Y0 = (h + sin 8° c_x)/cos 8° − c_y
    // = 22.929754 mm.
    let (alpha, beta, phi) = (
        7.3f64.to_radians(),
        8f64.to_radians(),
        (7.3f64 - 3.6).to_radians(),
    );
    let centre = Vec2::new(
        5.6 * alpha.cos() + 0.1 * alpha.sin(),
        5.6 * alpha.sin() - 0.1 * alpha.cos(),
    );
    assert!(close(centre.x, 5.567315, 1e-6) && close(centre.y, 0.612372, 1e-6));
    let n = Vec2::new(-beta.sin(), beta.cos());
    let along_a = n.x * phi.cos() + n.y * phi.sin();
    let along_b = -n.x * phi.sin() + n.y * phi.cos();
    let h = (28.5f64.powi(2) * along_a.powi(2) + 22.5f64.powi(2) * along_b.powi(2)).sqrt();
    assert!(close(h, 22.538196, 1e-6));
    let y0 = (h + beta.sin() * centre.x) / beta.cos() - centre.y;
    assert!(close(y0, 22.929754, 1e-6));

    // Q_T = R(α)(−28, 5) + (0, Y0) = (−28.408367, 24.331418) mm in T.
    let q_t = Vec2::new(
        -28.0 * alpha.cos() - 5.0 * alpha.sin(),
        -28.0 * alpha.sin() + 5.0 * alpha.cos() + y0,
    );
    assert!(close(q_t.x, -28.408367, 1e-6) && close(q_t.y, 24.331418, 1e-6));

    // P is 22 mm below the knee marker along the shank line:
    // P = K − 0.022 (cos 65.2°, sin 65.2°) = (1.487672, 0.484829) m; Q_G = P +
    // R(65.2° − 90°) Q_T / 1000 = (1.472089, 0.518832) m.
    let theta = leg_deg.to_radians();
    let p = Vec2::new(1.4969 - 0.022 * theta.cos(), 0.5048 - 0.022 * theta.sin());
    assert!(close(p.x, 1.487672, 1e-6) && close(p.y, 0.484829, 1e-6));
    let turn = (leg_deg - 90.0).to_radians();
    let q = p + Vec2::new(
        (q_t.x * turn.cos() - q_t.y * turn.sin()) / 1000.0,
        (q_t.x * turn.sin() + q_t.y * turn.cos()) / 1000.0,
    );
    assert!(
        close(q.x, 1.472089, 1e-6) && close(q.y, 0.518832, 1e-6),
        "{q}"
    );

    // e = (Q − C)/|Q − C| = (0.192845, 0.425477)/0.467142 = (0.412820, 0.910812).
    let qc = q - c;
    let qc_len = (qc.x * qc.x + qc.y * qc.y).sqrt();
    assert!(close(qc_len, 0.467142, 1e-6));
    let e = qc / qc_len;
    assert!(
        close(e.x, 0.412820, 1e-6) && close(e.y, 0.910812, 1e-6),
        "{e}"
    );

    // r = |(C − A) × e| = |(−0.040356)(0.910812) − (−0.027146)(0.412820)|
    // = 0.0255505 m; F_G = 0.39 × 87 / 0.0255505 = 1327.96 N.
    let ca = c - ankle;
    let r = (ca.x * e.y - ca.y * e.x).abs();
    assert!(close(r, 0.0255505, 1e-7));
    let force = 0.39 * 87.0 / r;
    assert!(close(force, 1327.96, 0.01));

    // The code, from the same data.
    let pull = gastrocnemius_pull(g, &scenario.model, &DEFAULTS);
    assert!((pull.insertion - c).norm() < 1e-12);
    assert!((pull.via_point - q).norm() < 1e-12);
    assert!((pull.direction - e).norm() < 1e-12);
    assert!(close(pull.moment_arm_m, r, 1e-14));
    assert!(close(pull.force_n, force, 1e-9 * force));
    let loads = knee_loads(g, &scenario.model);
    assert_eq!(loads.gastrocnemius_force_n, Some(pull.force_n));

    // The shank's free body gains F_G e at C: the knee's resultant loses it,
    // and its moment about P loses (C − P) × F_G e (N·m → N·mm).
    let without = knee_loads(g, &substitute().model);
    let pull_g = force * e;
    let to_tibia = (90.0 - leg_deg).to_radians();
    let pull_t = Vec2::new(
        pull_g.x * to_tibia.cos() - pull_g.y * to_tibia.sin(),
        pull_g.x * to_tibia.sin() + pull_g.y * to_tibia.cos(),
    );
    assert!((loads.force - (without.force - pull_t)).norm() < 1e-9);
    let moment = cross(c - p, pull_g) * 1000.0;
    assert!(close(loads.moment_p, without.moment_p - moment, 1e-6));
    // The pull runs nearly along the shank (T's y axis) and compresses the knee.
    assert!(pull_t.y > 0.99 * force, "{pull_t}");

    // And the study's solutions carry it.
    assert_eq!(
        samples(study(), "healthy")[index].gastrocnemius_force,
        Some(pull.force_n)
    );
}
