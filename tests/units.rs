//! Forces in body weights (`--unit bw`): the subject's mass from the
//! scenario's `[subject]` table, every force column renamed `…_bw` and
//! divided by one body weight, everything else unchanged; refused where the
//! scenario gives no subject.

mod common;

use common::{Table, kneesim, kneesim_ok, stderr};

const BODY_WEIGHT_N: f64 = 56.7 * 9.81;

#[test]
fn a_solve_in_body_weights_is_the_solve_in_newtons_divided_by_one_body_weight() {
    for scenario in ["paper", "physiological"] {
        let args = ["solve", "--scenario", scenario, "--condition", "comp100"];
        let newtons = Table::parse(&kneesim_ok(&args));
        let bw = Table::parse(&kneesim_ok(&[&args[..], &["--unit", "bw"]].concat()));
        assert_eq!(newtons.rows.len(), bw.rows.len());
        let columns: Vec<&String> = bw.rows[0].keys().collect();
        assert!(columns.iter().all(|c| !c.ends_with("_n")), "{columns:?}");
        for key in newtons.rows[0].keys().filter(|k| *k != "status") {
            assert_eq!(newtons.text(0, "status"), bw.text(0, "status"));
            let bw_key = match key.strip_suffix("_n") {
                Some(force) => format!("{force}_bw"),
                None => key.clone(),
            };
            let scale = if key.ends_with("_n") {
                BODY_WEIGHT_N
            } else {
                1.0
            };
            for row in 0..newtons.rows.len() {
                match (newtons.number(row, key), bw.number(row, &bw_key)) {
                    (Some(n), Some(b)) => assert!(
                        (n / scale - b).abs() <= 1e-12 * (n / scale).abs().max(1e-12),
                        "{scenario} {key} row {row}: {n} N, {b} BW"
                    ),
                    (None, None) => {}
                    other => panic!("{scenario} {key} row {row}: {other:?}"),
                }
            }
        }
    }
}

#[test]
fn a_study_in_body_weights_says_so_and_names_its_columns() {
    let table = kneesim_ok(&["study", "--scenario", "physiological", "--unit", "bw"]);
    assert!(
        table.contains("forces in body weights: 1 BW = 556.2 N"),
        "{table}"
    );
    assert!(table.contains("tibiofemoral contact force (BW)"), "{table}");
    assert!(!table.contains("(N)"), "{table}");
    let csv = kneesim_ok(&["study", "--unit", "bw", "--format", "csv"]);
    assert!(csv.contains(",tf_contact_bw,"), "{csv}");
    assert!(!csv.contains(",tf_contact_n,"), "{csv}");
    let json = kneesim_ok(&["study", "--unit", "bw", "--format", "json"]);
    assert!(json.contains("\"pf_contact_bw\""), "{json}");
}

#[test]
fn body_weights_need_the_subject_mass() {
    let dir = std::env::temp_dir().join(format!("kneesim-units-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("scenarios/substitute.toml")).unwrap();
    let start = text.find("[subject]").unwrap();
    let end = start + text[start..].find("[plateau]").unwrap();
    let gait = root.join("scenarios/gait/winter-normal.csv");
    let text = format!("{}{}", &text[..start], &text[end..]).replace(
        "gait = \"gait/winter-normal.csv\"",
        &format!("gait = {:?}", gait.display().to_string()),
    );
    let scenario = dir.join("no-subject.toml");
    std::fs::write(&scenario, text).unwrap();
    let path = scenario.to_str().unwrap();
    // In newtons it runs; in body weights it is refused, saying what to add.
    kneesim_ok(&["study", "--scenario", path]);
    for command in ["study", "solve"] {
        let o = kneesim(&[command, "--scenario", path, "--unit", "bw"]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains("--unit bw"), "{e}");
        assert!(e.contains("no-subject.toml gives no subject mass"), "{e}");
        assert!(e.contains("add `[subject] mass-kg"), "{e}");
    }
}
