//! Scenario files: the shipped ones hold the documented parameters, and
//! loading reports what it cannot take.

mod common;

use common::substitute;
use kneesim::geometry::Vec2;
use kneesim::ligament::Ligament;
use kneesim::scenario::{Scenario, builtin};
use kneesim::study::ActivationRule;

#[test]
fn embedded_study_loads_from_anywhere() {
    let s = Scenario::embedded();
    assert_eq!(s.name, "paper");
    assert_eq!(s.gait.len(), 70);
    // Winter's toe-off, frame 70: (70 − 28) / 69.
    assert_eq!(s.gait.toe_off_pct, Some(60.87));
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    // The embedded copy stands in for the gait file when no file is beside it.
    let elsewhere = Scenario::parse(
        "/nowhere/paper.toml",
        builtin::default_builtin().text,
        Some(std::path::Path::new("/nowhere")),
    );
    assert_eq!(elsewhere.unwrap().gait, s.gait);
}

/// scenarios/substitute.toml holds docs/model.md §9 exactly.
#[test]
fn substitute_holds_the_documented_defaults() {
    let s = substitute();
    let p = &s.model.params;
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(p.slope_rad, 8f64.to_radians()));
    assert_eq!(p.x_ref, 0.0);
    assert_eq!(p.condyle.centre, Vec2::new(5.6, -0.1));
    assert_eq!((p.condyle.a, p.condyle.b), (28.5, 22.5));
    assert!(close(p.condyle.tilt_rad, (-3.6f64).to_radians()));
    assert_eq!(
        (p.groove.centre, p.groove.radius),
        (Vec2::new(14.5, 9.1), 24.1)
    );
    assert_eq!((p.patella_height, p.patella_thickness), (34.0, 22.0));
    assert_eq!(
        (p.tendon_length, p.tuberosity),
        (46.3, Vec2::new(34.9, -26.2))
    );
    let [long, short] = p.hamstrings;
    assert_eq!(
        (long.mif, long.insertion, long.origin),
        (2170.0, Vec2::new(-24.5, -20.5), Vec2::new(-40.0, 315.0))
    );
    assert_eq!(
        (short.mif, short.insertion, short.origin),
        (632.0, Vec2::new(-24.3, -20.2), Vec2::new(10.2, 178.9))
    );
    assert_eq!(
        (p.action_circle.centre, p.action_circle.radius),
        (Vec2::new(5.6, -0.1), 25.0)
    );
    let [vasti, rectus] = p.quadriceps;
    assert_eq!((vasti.mif, vasti.origin), (4723.0, Vec2::new(34.2, 139.6)));
    assert_eq!((rectus.mif, rectus.origin), (849.0, Vec2::new(35.0, 400.0)));
    assert_eq!(
        (p.shank.mass_kg, p.shank.inertia_kg_m2, p.shank.knee_to_p_mm),
        (2.664, 0.035, 22.0)
    );
    assert_eq!(p.linear_strain, 0.03);
    let table = [
        (Ligament::Aacl, (0.0, 2.2), (15.7, 0.9), 83.15),
        (Ligament::Pacl, (-2.3, -2.3), (12.2, 0.6), 83.15),
        (Ligament::Apcl, (4.5, -3.2), (-12.3, -7.2), 125.0),
        (Ligament::Ppcl, (4.0, -7.1), (-15.0, -9.9), 60.0),
        (Ligament::Mcl, (2.1, 12.2), (10.1, -42.9), 91.25),
        (Ligament::Lcl, (-1.2, 4.7), (-12.9, -28.7), 72.22),
        (Ligament::Capsule, (1.0, 1.7), (2.5, -10.3), 52.59),
    ];
    for (l, f, t, k) in table {
        let lp = &p.ligaments[l.index()];
        assert_eq!(lp.femoral, Vec2::new(f.0, f.1), "{}", l.label());
        assert_eq!(lp.tibial, Vec2::new(t.0, t.1), "{}", l.label());
        assert_eq!(
            (lp.k_linear, lp.k_quadratic, lp.reference_strain),
            (k, None, 0.0),
            "{}",
            l.label()
        );
    }
    let n = s.normal_activation;
    assert_eq!(
        (n.peak, n.peak_pct, n.width_pct, n.periodic),
        (0.6, 96.0, 100.0, false)
    );
    // docs/model.md §1: the reference pose is about 23.9 mm high.
    assert!((s.model.y0_ref - 23.9).abs() < 0.05, "{}", s.model.y0_ref);
}

#[test]
fn the_published_study_differs_from_the_substitute_only_where_calibrated() {
    // paper.toml is the substitute set with its free parameters fitted
    // (docs/model.md §10.4): writing the substitute's values back into it
    // gives the substitute's knee again.
    let paper = Scenario::embedded();
    let substitute = substitute();
    assert_ne!(paper.model, substitute.model);
    assert_eq!(paper.calibration.len(), substitute.calibration.len());
    let mut doc = paper.document();
    for p in &substitute.calibration {
        doc.set_number(&p.path, p.value, None).unwrap();
    }
    doc.set_value("activation.normal.periodic", "false")
        .unwrap();
    let restored = Scenario::from_document(&doc, None).unwrap();
    assert_eq!(restored.model, substitute.model);
    assert_eq!(restored.normal_activation, substitute.normal_activation);
    assert_eq!(restored.conditions, substitute.conditions);
}

#[test]
fn explicit_quadratic_coefficient_that_jumps_is_warned_about() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/substitute.toml"
    ))
    .unwrap();
    let text = text.replacen(
        "k-linear-n-per-mm = 60.0",
        "k-linear-n-per-mm = 60.0\nk-quadratic-n-per-mm2 = 29.19",
        1,
    );
    let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"));
    let s = Scenario::parse("edited.toml", &text, Some(dir)).unwrap();
    assert_eq!(s.model.laws[Ligament::Ppcl.index()].k_quadratic, 29.19);
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    assert!(
        s.warnings[0].contains("ligaments.ppcl.k-quadratic-n-per-mm2"),
        "{}",
        s.warnings[0]
    );
    // An explicit value that keeps the law continuous is not warned about.
    let continuous = s.model.laws[Ligament::Ppcl.index()];
    let k = 60.0 / (4.0 * 0.03 * continuous.zero_load_length);
    let text2 = text.replacen(
        "k-quadratic-n-per-mm2 = 29.19",
        &format!("k-quadratic-n-per-mm2 = {k:?}"),
        1,
    );
    assert!(
        Scenario::parse("edited.toml", &text2, Some(dir))
            .unwrap()
            .warnings
            .is_empty()
    );
}

mod mangled {
    use super::*;
    use proptest::prelude::*;

    fn substitute_text() -> String {
        std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/substitute.toml"
        ))
        .unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

        /// A scenario with a line dropped, or a character replaced, loads or
        /// fails with a located message: it never panics.
        #[test]
        fn mangled_scenarios_never_panic(line in 0usize..200, at in 0usize..8000, with in "[0-9a-z=\\[\\]\"., -é]") {
            let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"));
            let text = substitute_text();
            let lines: Vec<&str> = text.lines().collect();
            let dropped: String = lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != line % lines.len())
                .map(|(_, l)| format!("{l}\n"))
                .collect();
            let mut chars: Vec<char> = text.chars().collect();
            let i = at % chars.len();
            chars[i] = with.chars().next().unwrap();
            let replaced: String = chars.into_iter().collect();
            for candidate in [dropped, replaced] {
                if let Err(e) = Scenario::parse("mangled.toml", &candidate, Some(dir)) {
                    prop_assert!(e.to_string().starts_with("mangled.toml"), "{e}");
                }
            }
        }
    }
}

/// Edited parameters saved to a file load back to the edited values, with every
/// other parameter and every comment as it was.
#[test]
fn edited_scenarios_save_and_load_back() {
    let original = substitute();
    let mut doc = original.document();
    assert_eq!(doc.to_string(), original.text);
    doc.set_number("plateau.slope-deg", 6.5, None).unwrap();
    doc.set_number("condyle.centre-mm[0]", 7.0, Some("moved anterior"))
        .unwrap();
    doc.set_number("ligaments.aacl.reference-strain", 0.02, None)
        .unwrap();
    doc.set_number("activation.normal.width-pct", 25.0, None)
        .unwrap();
    doc.set_number(
        "conditions[2].activation.compensate.fraction",
        0.75,
        Some("edited"),
    )
    .unwrap();
    doc.set_number(
        "conditions[2].activation.compensate.window-pct[0]",
        10.0,
        None,
    )
    .unwrap();

    let dir = std::env::temp_dir().join(format!("kneesim-edit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("edited.toml");
    std::fs::write(&path, doc.to_string()).unwrap();
    // Saved elsewhere, it still finds its gait data (the embedded copy).
    let edited = Scenario::load(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();

    let (a, b) = (&original.model.params, &edited.model.params);
    assert!((b.slope_rad - 6.5f64.to_radians()).abs() < 1e-15);
    assert_eq!(b.condyle.centre, Vec2::new(7.0, -0.1));
    assert_eq!(b.ligaments[Ligament::Aacl.index()].reference_strain, 0.02);
    assert_eq!(edited.normal_activation.width_pct, 25.0);
    let ActivationRule::Compensate(c) = &edited.condition("comp50").unwrap().rule else {
        panic!("comp50 is compensated");
    };
    assert_eq!((c.fraction, c.window_pct), (0.75, (10.0, 60.0)));
    // Everything else as it was.
    assert_eq!(b.groove, a.groove);
    assert_eq!(b.hamstrings, a.hamstrings);
    assert_eq!(
        b.ligaments[Ligament::Mcl.index()],
        a.ligaments[Ligament::Mcl.index()]
    );
    assert_eq!(edited.gait, original.gait);
    assert_eq!(edited.condition("comp100"), original.condition("comp100"));
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/substitute.toml"
    ))
    .unwrap();
    let saved = edited.text;
    for line in text.lines().filter(|l| l.starts_with('#')) {
        assert!(saved.contains(line), "comment lost: {line}");
    }
    assert!(saved.contains("# moved anterior"));
}

/// Every built-in scenario loads without a warning.
#[test]
fn built_in_scenarios_load_cleanly() {
    for b in kneesim::scenario::BUILTINS {
        let s = Scenario::from_builtin(b);
        assert_eq!(s.name, b.name);
        assert!(s.warnings.is_empty(), "{}: {:?}", b.name, s.warnings);
    }
}

/// The physiological knee starts from the knee with a gastrocnemius: before
/// its calibration (scenarios/substitute-physiological.toml) only its name,
/// description, the hamstring activation of its healthy and ACL-deficient
/// conditions and its bounds differ.
#[test]
fn the_physiological_knee_starts_from_the_knee_with_a_gastrocnemius() {
    let start = Scenario::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios/substitute-physiological.toml"),
    )
    .unwrap();
    let knee = Scenario::from_builtin(builtin::builtin("substitute-gastrocnemius").unwrap());
    assert_eq!(start.model, knee.model);
    assert_eq!(start.gait, knee.gait);
    assert_eq!(start.subject_mass_kg, Some(56.7));
    assert_eq!(start.conditions.len(), knee.conditions.len());
    for (p, c) in start.conditions.iter().zip(&knee.conditions) {
        assert_eq!((&p.name, p.cut), (&c.name, c.cut));
        match p.name.as_str() {
            "healthy" | "acld" => {
                assert_eq!(p.rule, ActivationRule::Floor(0.05));
                assert_eq!(c.rule, ActivationRule::Normal);
            }
            _ => assert_eq!(p.rule, c.rule),
        }
    }
    // What a fit may change, and what a robustness study samples, are bounded.
    assert!(!start.calibration.is_empty() && !start.robustness.is_empty());
}

/// A scenario and a gait file saved with a UTF-8 byte-order mark (as some
/// editors and spreadsheets write them) load as the same knee and cycle.
#[test]
fn a_byte_order_mark_does_not_change_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"));
    let gait = std::fs::read_to_string(root.join("gait/winter-normal.csv")).unwrap();
    std::fs::write(dir.path().join("gait.csv"), format!("\u{feff}{gait}")).unwrap();
    let text = builtin::default_builtin()
        .text
        .replace("gait/winter-normal.csv", "gait.csv");
    let path = dir.path().join("bom.toml");
    std::fs::write(&path, format!("\u{feff}{text}")).unwrap();
    let marked = Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
    // The provenance's fingerprints are the files' own bytes, mark and all.
    let sha = |p: &std::path::Path| kneesim::fingerprint::sha256_hex(&std::fs::read(p).unwrap());
    assert_eq!(marked.sha256(), sha(&path));
    assert_eq!(marked.gait.sha256, sha(&dir.path().join("gait.csv")));
    let plain = Scenario::embedded();
    assert_eq!(marked.name, plain.name);
    assert_eq!(marked.gait, plain.gait);
    assert_eq!(marked.run_study(), plain.run_study());
}
