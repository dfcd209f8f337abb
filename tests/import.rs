//! Your own walking data: Winter's stride written out as an inverse-dynamics
//! pipeline would (OpenSim-style IK, ID, JointReaction and ground-force
//! tables; and a knee-loads gait file), read back by `kneesim import` with a
//! shipped mapping, gives the built-in study to 1e-9; and every bad import
//! under tests/fixtures/import/ is refused with a located message.

mod common;

use std::path::{Path, PathBuf};

use common::{Table, assert_refused_as_bad_input, kneesim, stderr, stdout, table_of};
use kneesim::gait::{GaitFormat, GaitSample, ShankLoad};
use kneesim::geometry::{Rotation, Vec2};
use kneesim::loads::knee_resultant;
use kneesim::scenario::Scenario;
use kneesim::study::StudyResult;

/// Winter's frames 28–97 at 69.9 frames/s (the gait file's first comment).
const FRAME_RATE: f64 = 69.9;
/// The frame of Winter's toe-off (the gait file's `TOR`).
const TOE_OFF_INDEX: usize = 42;
/// The vertical force below which the foot is off the ground (N), as the
/// shipped mappings have it.
const THRESHOLD_N: f64 = 20.0;

/// The point the JointReaction table reports its moment about, in the
/// tibia's frame (m): walker_knee_r's child frame in the scaled Rajagopal
/// subject of opensim-models' walking pipeline, 9.3 mm behind and 4.1 mm
/// below K.
const JR_POINT_M: (f64, f64) = (-0.0093, -0.0041);

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// What the knee-loads format and the OpenSim tables carry, per Winter
/// sample: the knee's resultant on the tibia in T (N) and its moment about
/// the knee marker (N·m), the plantarflexor moment, the markers.
struct KneeRow {
    knee_deg: f64,
    leg_deg: f64,
    force_t: Vec2,
    moment_nm: f64,
    ankle_moment_nm: f64,
    knee: Vec2,
    ankle: Vec2,
    heel: Vec2,
}

fn knee_rows(scenario: &Scenario) -> Vec<KneeRow> {
    let shank = &scenario.model.params.shank;
    scenario
        .gait
        .samples
        .iter()
        .map(|g: &GaitSample| {
            let ShankLoad::Shank(d) = &g.load else {
                panic!("the built-in data are in the Winter format")
            };
            // P at the knee marker: the resultant about the knee joint centre.
            let r = knee_resultant(g, shank, 0.0);
            KneeRow {
                knee_deg: g.knee_angle_deg,
                leg_deg: g.leg_angle_deg,
                force_t: Rotation::new((90.0 - g.leg_angle_deg).to_radians()).apply(r.force),
                moment_nm: r.moment,
                ankle_moment_nm: d.ankle_moment,
                knee: d.knee_marker,
                ankle: d.ankle_marker,
                heel: g.heel_marker.unwrap(),
            }
        })
        .collect()
}

/// Winter's stride as a knee-loads gait file, every number as written exactly.
fn knee_loads_file(scenario: &Scenario) -> String {
    let mut text = String::from(
        "# Winter's stride, the knee's load computed by kneesim\n\
         pct_stride,event,knee_theta_deg,leg_theta_deg,knee_force_anterior_n,\
         knee_force_proximal_n,knee_moment_nm,ankle_moment_nm,knee_marker_x_m,\
         knee_marker_y_m,ankle_marker_x_m,ankle_marker_y_m,heel_x_m,heel_y_m\n",
    );
    for (i, (g, r)) in scenario
        .gait
        .samples
        .iter()
        .zip(knee_rows(scenario))
        .enumerate()
    {
        let event = match i {
            0 => "HCR",
            TOE_OFF_INDEX => "TOR",
            _ => "",
        };
        text += &format!(
            "{:?},{event},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}\n",
            g.pct,
            r.knee_deg,
            r.leg_deg,
            r.force_t.x,
            r.force_t.y,
            r.moment_nm,
            r.ankle_moment_nm,
            r.knee.x,
            r.knee.y,
            r.ankle.x,
            r.ankle.y,
            r.heel.x,
            r.heel.y
        );
    }
    text
}

/// An OpenSim table: a header ended by `endheader`, then tab-separated rows.
fn opensim(name: &str, in_degrees: bool, columns: &[&str], rows: &[Vec<f64>]) -> String {
    let mut text = format!(
        "{name}\nversion=1\nnRows={}\nnColumns={}\ninDegrees={}\nendheader\n",
        rows.len(),
        columns.len(),
        if in_degrees { "yes" } else { "no" }
    );
    text += &columns.join("\t");
    text.push('\n');
    for r in rows {
        text += &r
            .iter()
            .map(|v| format!("{v:?}"))
            .collect::<Vec<_>>()
            .join("\t");
        text.push('\n');
    }
    text
}

/// Winter's stride as OpenSim's Rajagopal 2015 outputs would give it, in
/// `dir`: `ik.mot`, `id.sto`, `jr.sto` and `grf.mot`, one row a frame from
/// frame 27 to 98 (the frames outside the stride repeat its ends). The
/// pelvis tilts (a made-up 2–4°) so that the shank's angle is a sum of three
/// coordinates, as the mapping reads it.
fn write_opensim_tables(scenario: &Scenario, dir: &Path) {
    let rows = knee_rows(scenario);
    let n = rows.len();
    let frames: Vec<usize> = (0..n + 2).collect(); // 0 is frame 27
    let row_of = |f: usize| &rows[f.clamp(1, n) - 1];
    let time = |f: usize| f as f64 / FRAME_RATE;
    let mut ik = Vec::new();
    let mut id = Vec::new();
    let mut jr = Vec::new();
    let mut grf = Vec::new();
    for &f in &frames {
        let r = row_of(f);
        let tilt = 3.0 + (f as f64 / 7.0).sin();
        let hip = r.leg_deg - 90.0 + r.knee_deg - tilt;
        ik.push(vec![time(f), tilt, hip, r.knee_deg, -5.0]);
        id.push(vec![time(f), 12.0, -r.moment_nm, -r.ankle_moment_nm]);
        // JointReaction gives the moment about the child frame's origin Q
        // (its _px, _py columns), here a point behind and below K as in the
        // scaled Rajagopal model: M_Q = M_K − (Q − K) × F.
        let (qx, qy) = JR_POINT_M;
        let moment_q = r.moment_nm - (qx * r.force_t.y - qy * r.force_t.x);
        jr.push(vec![
            time(f),
            r.force_t.x,
            r.force_t.y,
            0.0,
            0.0,
            0.0,
            moment_q,
            qx,
            qy,
            0.0,
        ]);
        // On the ground from frame 28 (index 1) to toe-off; the force is at
        // the threshold exactly at heel strikes and toe-off, so that the
        // crossings fall on those frames.
        let stance = (1..=TOE_OFF_INDEX + 1).contains(&f) || f >= n;
        let at_event = f == 1 || f == TOE_OFF_INDEX + 1 || f == n;
        let vy = match (stance, at_event) {
            (_, true) => THRESHOLD_N,
            (true, false) => 650.0,
            (false, false) => 0.0,
        };
        grf.push(vec![time(f), 3.0, vy, 0.0]);
    }
    let write = |name: &str, text: String| std::fs::write(dir.join(name), text).unwrap();
    write(
        "ik.mot",
        opensim(
            "Coordinates",
            true,
            &[
                "time",
                "pelvis_tilt",
                "hip_flexion_r",
                "knee_angle_r",
                "ankle_angle_r",
            ],
            &ik,
        ),
    );
    write(
        "id.sto",
        opensim(
            "Inverse Dynamics Generalized Forces",
            false,
            &[
                "time",
                "hip_flexion_r_moment",
                "knee_angle_r_moment",
                "ankle_angle_r_moment",
            ],
            &id,
        ),
    );
    let jr_columns: Vec<String> = ["fx", "fy", "fz", "mx", "my", "mz", "px", "py", "pz"]
        .iter()
        .map(|c| format!("walker_knee_r_on_tibia_r_in_tibia_r_{c}"))
        .collect();
    let mut jr_header = vec!["time"];
    jr_header.extend(jr_columns.iter().map(String::as_str));
    write("jr.sto", opensim("JointReaction", false, &jr_header, &jr));
    write(
        "grf.mot",
        opensim(
            "GRF",
            false,
            &[
                "time",
                "ground_force_vx",
                "ground_force_vy",
                "ground_force_vz",
            ],
            &grf,
        ),
    );
}

/// The example tables under tests/fixtures/import/winter/, which
/// docs/own-data.md imports, are those [`write_opensim_tables`] writes.
#[test]
fn the_example_tables_are_winters_stride() {
    let dir = tempfile::tempdir().unwrap();
    write_opensim_tables(&Scenario::open("paper").unwrap(), dir.path());
    let examples = manifest().join("tests/fixtures/import/winter");
    for file in ["ik.mot", "id.sto", "jr.sto", "grf.mot"] {
        let ours = std::fs::read_to_string(dir.path().join(file)).unwrap();
        if std::env::var_os("KNEESIM_WRITE_EXAMPLES").is_some() {
            std::fs::create_dir_all(&examples).unwrap();
            std::fs::write(examples.join(file), &ours).unwrap();
        }
        let committed = std::fs::read_to_string(examples.join(file)).unwrap();
        assert!(
            committed == ours,
            "{file}: not what write_opensim_tables writes (KNEESIM_WRITE_EXAMPLES=1 writes it again)"
        );
    }
}

/// A copy of a built-in scenario in `dir`, naming the gait file `gait`.
fn scenario_with_gait(builtin: &str, dir: &Path, gait: &str) -> Scenario {
    let text = std::fs::read_to_string(manifest().join(format!("scenarios/{builtin}.toml")))
        .unwrap()
        .replace(
            "gait = \"gait/winter-normal.csv\"",
            &format!("gait = \"{gait}\""),
        );
    let path = dir.join(format!("{builtin}.toml"));
    std::fs::write(&path, text).unwrap();
    Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Every condition has the same statuses, and every output the same value
/// within 1e-9 of the largest magnitude that output takes over the cycle
/// (a value near zero is compared on the output's own scale). The solver's
/// `residual`, round-off of some 1e-16 N, is not a result and is not
/// compared. Returns the largest relative difference found.
fn assert_same_study(ours: &StudyResult, reference: &StudyResult, what: &str) -> f64 {
    assert_eq!(ours.conditions.len(), reference.conditions.len(), "{what}");
    let mut largest: f64 = 0.0;
    for (a, b) in ours.conditions.iter().zip(&reference.conditions) {
        let (ta, tb) = (table_of(&a.samples), table_of(&b.samples));
        common::assert_same_statuses(&ta, &tb, &format!("{what} / {}", a.name));
        for column in tb.rows[0].keys().filter(|c| *c != "residual") {
            let values = |t: &Table| -> Vec<Option<f64>> {
                (0..t.rows.len())
                    .map(|r| t.text(r, column).parse::<f64>().ok())
                    .collect()
            };
            let (va, vb) = (values(&ta), values(&tb));
            let scale = vb.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (row, (x, y)) in va.iter().zip(&vb).enumerate() {
                match (x, y) {
                    (Some(x), Some(y)) => {
                        let d = if scale > 0.0 {
                            (x - y).abs() / scale
                        } else {
                            0.0
                        };
                        largest = largest.max(d);
                        assert!(
                            d <= 1e-9,
                            "{what} / {} row {row} {column}: {x} against {y} (scale {scale})",
                            a.name
                        );
                    }
                    (None, None) => {}
                    _ => panic!(
                        "{what} / {} row {row} {column}: {x:?} against {y:?}",
                        a.name
                    ),
                }
            }
        }
    }
    largest
}

#[test]
fn winter_as_a_knee_loads_file_gives_the_built_in_study() {
    for builtin in ["paper", "paper-gastrocnemius"] {
        let reference = Scenario::open(builtin).unwrap();
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("knee-loads.csv"),
            knee_loads_file(&reference),
        )
        .unwrap();
        let ours = scenario_with_gait(builtin, dir.path(), "knee-loads.csv");
        assert_eq!(ours.gait.format, GaitFormat::KneeLoads);
        assert_eq!(ours.gait.toe_off_pct, reference.gait.toe_off_pct);
        let d = assert_same_study(&ours.run_study(), &reference.run_study(), builtin);
        eprintln!("{builtin}: knee-loads file, largest relative difference {d:e}");
    }
}

#[test]
fn winter_as_opensim_tables_imported_with_the_shipped_mapping_gives_the_built_in_study() {
    let reference = Scenario::open("paper").unwrap();
    let dir = tempfile::tempdir().unwrap();
    write_opensim_tables(&reference, dir.path());
    let out = dir.path().join("imported.csv");
    let p = |name: &str| dir.path().join(name).display().to_string();
    let args = [
        "import",
        "--mapping",
        "rajagopal2015",
        "--table",
        &format!("ik={}", p("ik.mot")),
        "--table",
        &format!("id={}", p("id.sto")),
        "--table",
        &format!("jr={}", p("jr.sto")),
        "--table",
        &format!("grf={}", p("grf.mot")),
        "--out",
        out.to_str().unwrap(),
    ];
    let run = kneesim(&args);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(stdout(&run).is_empty());
    let text = std::fs::read_to_string(&out).unwrap();
    // Provenance: the version, the command, the mapping and each table.
    assert!(
        text.starts_with(&format!(
            "# kneesim {}\n# command: kneesim import",
            env!("CARGO_PKG_VERSION")
        )),
        "{text}"
    );
    for name in [
        "mapping: scenarios/mappings/rajagopal2015.toml",
        "table ik:",
        "table grf:",
    ] {
        assert!(text.contains(name), "{name}: {text}");
    }
    let ours = scenario_with_gait("paper", dir.path(), "imported.csv");
    assert_eq!(ours.gait.format, GaitFormat::KneeLoads);
    assert_eq!(ours.gait.len(), 70);
    let pct = |s: &Scenario| s.gait.samples.iter().map(|g| g.pct).collect::<Vec<_>>();
    assert_eq!(pct(&ours), pct(&reference));
    assert_eq!(ours.gait.toe_off_pct, reference.gait.toe_off_pct);
    let d = assert_same_study(&ours.run_study(), &reference.run_study(), "imported");
    eprintln!("imported OpenSim tables: largest relative difference {d:e}");
    // The self-checks find nothing wrong with Winter's stride.
    let err = stderr(&run);
    assert!(!err.contains("warning"), "{err}");
}

/// The guide's three commands (docs/own-data.md): import the tables, copy a
/// built-in scenario pointed at the gait file, study it. Winter's stride
/// written as OpenSim tables gives the built-in study's table again, under
/// the copy's own name.
#[test]
fn import_copy_and_study_give_the_built_in_study() {
    let dir = tempfile::tempdir().unwrap();
    write_opensim_tables(&Scenario::open("paper").unwrap(), dir.path());
    let p = |name: &str| dir.path().join(name).display().to_string();
    let table = |name: &str| format!("{name}={}", p(&format!("{name}.mot")));
    let (ik, grf) = (table("ik"), table("grf"));
    let (id, jr) = (format!("id={}", p("id.sto")), format!("jr={}", p("jr.sto")));
    let (gait, knee) = (p("my-gait.csv"), p("my-knee.toml"));
    let import = kneesim(&[
        "import",
        "--mapping",
        "rajagopal2015",
        "--table",
        &ik,
        "--table",
        &id,
        "--table",
        &jr,
        "--table",
        &grf,
        "--out",
        &gait,
    ]);
    assert!(import.status.success(), "{}", stderr(&import));
    assert!(
        stderr(&import).contains("kneesim: imported 70 samples in the knee-loads format to"),
        "{}",
        stderr(&import)
    );
    let copy = kneesim(&[
        "scenarios",
        "--copy",
        "paper",
        "--gait",
        &gait,
        "--mass-kg",
        "56.7",
        "--out",
        &knee,
    ]);
    assert!(copy.status.success(), "{}", stderr(&copy));
    assert!(
        stderr(&copy).contains("my-knee, a copy of paper, with the gait data my-gait.csv (70 samples, knee-loads format)"),
        "{}",
        stderr(&copy)
    );
    let text = std::fs::read_to_string(&knee).unwrap();
    assert!(text.contains("gait = \"my-gait.csv\""), "{text}");
    assert!(text.contains("name = \"my-knee\""), "{text}");
    let ours = stdout(&kneesim(&["study", "--scenario", &knee]));
    let built_in = stdout(&kneesim(&["study"]));
    let (head, body) = ours.split_once('\n').unwrap();
    assert!(head.starts_with("kneesim study: my-knee ("), "{head}");
    assert_eq!(body, built_in.split_once('\n').unwrap().1);
    // Another name, by --name; an existing file is kept without --force.
    let named = kneesim(&[
        "scenarios",
        "--copy",
        "paper",
        "--name",
        "subject-7",
        "--out",
        &p("seven.toml"),
    ]);
    assert!(named.status.success(), "{}", stderr(&named));
    assert!(
        std::fs::read_to_string(p("seven.toml"))
            .unwrap()
            .contains("name = \"subject-7\"")
    );
    let unnamed = kneesim(&[
        "scenarios",
        "--copy",
        "paper",
        "--name",
        " ",
        "--out",
        &p("blank.toml"),
    ]);
    assert_eq!(unnamed.status.code(), Some(2), "{}", stderr(&unnamed));
    assert!(
        stderr(&unnamed).contains("must not be empty"),
        "{}",
        stderr(&unnamed)
    );
    assert!(!dir.path().join("blank.toml").exists());
    let again = kneesim(&["scenarios", "--copy", "paper", "--out", &knee]);
    assert_eq!(again.status.code(), Some(2), "{}", stderr(&again));
    assert_eq!(std::fs::read_to_string(&knee).unwrap(), text);
}

/// The tables of a bad-import fixture: the good ones, with any of the
/// fixture's own tables (`NAME.TABLE.csv`) in their place.
fn fixture_args(fixture: &Path, dir: &Path) -> Vec<String> {
    let stem = fixture.file_stem().unwrap().to_str().unwrap();
    let folder = fixture.parent().unwrap();
    let mut args = vec![
        "import".to_string(),
        "--mapping".into(),
        fixture.display().to_string(),
    ];
    for (table, file) in [
        ("ik", "ik.mot"),
        ("id", "id.sto"),
        ("jr", "jr.sto"),
        ("grf", "grf.mot"),
    ] {
        let own = folder.join(format!("{stem}.{table}.csv"));
        let path = if own.exists() { own } else { dir.join(file) };
        args.push("--table".into());
        args.push(format!("{table}={}", path.display()));
    }
    args
}

/// Each mapping under tests/fixtures/import/ (with its own tables where it
/// has them, else Winter's) is refused as bad input, with what its `# expect:`
/// lines say: the file, line and column, and the field.
#[test]
fn every_bad_import_is_refused_with_a_located_message() {
    let reference = Scenario::open("paper").unwrap();
    let dir = tempfile::tempdir().unwrap();
    write_opensim_tables(&reference, dir.path());
    let fixtures: Vec<PathBuf> = common::fixtures("import");
    assert!(fixtures.len() >= 6, "{} fixtures", fixtures.len());
    for fixture in fixtures {
        let text = std::fs::read_to_string(&fixture).unwrap();
        let expected: Vec<String> = text
            .lines()
            .filter_map(|l| l.strip_prefix("# expect: "))
            .map(|e| e.replace("{dir}", &dir.path().display().to_string()))
            .collect();
        assert!(
            !expected.is_empty(),
            "{}: no `# expect:` lines",
            fixture.display()
        );
        let args = fixture_args(&fixture, dir.path());
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let expected: Vec<&str> = expected.iter().map(String::as_str).collect();
        assert_refused_as_bad_input(&kneesim(&args), &fixture.display().to_string(), &expected);
    }
}

/// Winter's stride with every knee angle 10° lower (the knee hyperextended
/// to −10.6° at heel strike, as an implant's coordinates may put it): the
/// knee with a gastrocnemius in the published structure (without the extended
/// contact and the slack extensors of docs/model.md §2.1, §5.5) cannot solve
/// the samples beyond about −4°, and says why; as built in, it solves them
/// all; the physiological knee's samples below −10° say why, and the detail
/// panel shows it; the scenario's knee-angle offset of 10° gives the built-in
/// study back.
#[test]
fn hyperextended_samples_say_why_and_a_knee_angle_offset_moves_them_back() {
    let reference = Scenario::open("paper-gastrocnemius").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let winter =
        std::fs::read_to_string(manifest().join("scenarios/gait/winter-normal.csv")).unwrap();
    let mut lines = winter.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap();
    let knee = header
        .split(',')
        .position(|c| c == "knee_theta_deg")
        .unwrap();
    let mut shifted = format!("{header}\n");
    for line in lines {
        let mut cells: Vec<String> = line.split(',').map(String::from).collect();
        cells[knee] = format!("{:?}", cells[knee].parse::<f64>().unwrap() - 10.0);
        shifted += &(cells.join(",") + "\n");
    }
    std::fs::write(dir.path().join("shifted.csv"), shifted).unwrap();
    let ours = scenario_with_gait("paper-gastrocnemius", dir.path(), "shifted.csv");
    let unsolved = |s: &Scenario| -> Vec<(f64, f64, String)> {
        let study = s.run_study();
        study
            .condition("healthy")
            .unwrap()
            .samples
            .iter()
            .zip(&s.gait.samples)
            .filter(|(s, _)| s.status != kneesim::solver::Status::Solved)
            .map(|(s, g)| {
                let why = s.infeasibility.map(|w| w.to_string()).unwrap_or_default();
                (s.pct, g.knee_angle_deg, why)
            })
            .collect()
    };
    assert_eq!(unsolved(&ours), vec![], "as built in, every sample solves");
    let mut doc = ours.document();
    doc.set_value("patella.extended-contact", "false").unwrap();
    doc.set_value("patellar-tendon.may-go-slack", "false")
        .unwrap();
    let published = ours.reparse(&doc.to_string()).unwrap();
    let failing = unsolved(&published);
    assert!(failing.len() >= 10, "{} unsolved", failing.len());
    for (pct, angle, why) in &failing {
        assert!(*angle < -2.5, "{pct}% at {angle}°");
        assert!(
            why.contains("PF contact off the patella's face"),
            "{pct}%: {why}"
        );
    }
    // Where a condition asks for the minimum activation and none is feasible,
    // the status still says which condition fails (without the hamstrings).
    let physiological = scenario_with_gait("physiological", dir.path(), "shifted.csv");
    let study = physiological.run_study();
    let reasons: Vec<String> = study
        .conditions
        .iter()
        .flat_map(|c| &c.samples)
        .filter_map(|s| s.infeasibility)
        .filter(|w| matches!(w, kneesim::solver::Infeasibility::NoFeasibleActivation(_)))
        .map(|w| w.to_string())
        .collect();
    assert!(
        !reasons.is_empty(),
        "a sample without a feasible activation"
    );
    for why in &reasons {
        assert!(
            why.starts_with("no feasible hamstring activation up to the limit (at 0: ")
                && why.len() > "no feasible hamstring activation up to the limit (at 0: )".len(),
            "{why}"
        );
    }
    // Every sample at −10° or above solves; the interface's detail panel shows
    // the reason of one below it whole, wrapped between words, at 80×24
    // (sample 69, 98.6% of the cycle, at −12.3°).
    assert!(
        study
            .conditions
            .iter()
            .flat_map(|c| &c.samples)
            .all(|s| s.flexion_deg < -10.0 || s.status != kneesim::solver::Status::Infeasible)
    );
    let frame = kneesim(&[
        "render",
        "--scenario",
        dir.path().join("physiological.toml").to_str().unwrap(),
        "--sample",
        "69",
        "--keys",
        "v",
    ]);
    let text = stdout(&frame);
    assert!(frame.status.success(), "{}", stderr(&frame));
    let joined = text
        .lines()
        .map(|l| l.trim_matches(|c: char| c == '│' || c.is_whitespace()))
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        joined.contains("infeasible: the patella has no equilibrium against")
            && joined.contains("the groove where the tibia's lies (ATT"),
        "{text}"
    );
    // The offset, stated in the scenario, gives the model its own flexion back.
    let path = dir.path().join("paper-gastrocnemius.toml");
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "gait = \"shifted.csv\"",
        "gait = \"shifted.csv\"\nknee-angle-offset-deg = 10",
    );
    std::fs::write(&path, text).unwrap();
    let offset = Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(offset.knee_angle_offset_deg, 10.0);
    assert_same_study(&offset.run_study(), &reference.run_study(), "offset");
}

/// A reversed sign in the mapping (the knee's force on the femur, not the
/// tibia) is imported, with a warning that gives its numbers.
#[test]
fn the_self_checks_warn_of_a_knee_pulled_apart_in_stance() {
    let dir = tempfile::tempdir().unwrap();
    write_opensim_tables(&Scenario::open("paper").unwrap(), dir.path());
    let shipped =
        std::fs::read_to_string(manifest().join("scenarios/mappings/rajagopal2015.toml")).unwrap();
    let flipped = shipped.replace(
        "sum = { walker_knee_r_on_tibia_r_in_tibia_r_fy = 1 }",
        "sum = { walker_knee_r_on_tibia_r_in_tibia_r_fy = -1 }",
    );
    assert_ne!(flipped, shipped);
    let mapping = dir.path().join("flipped.toml");
    std::fs::write(&mapping, flipped).unwrap();
    let mut args = fixture_args(&mapping, dir.path());
    args.extend([
        "--out".to_string(),
        dir.path().join("out.csv").display().to_string(),
    ]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let run = kneesim(&args);
    let err = stderr(&run);
    assert!(run.status.success(), "{err}");
    assert!(
        err.contains("warning: the knee is pulled apart in stance at 38 of 39 samples before pre-swing (knee_force_proximal_n up to 574 N at 13.043%)"),
        "{err}"
    );
}

/// The Winter format written by `kneesim import`: Winter's own file read as
/// a plain CSV table (its `frame` column as the time), every column mapped to
/// itself and the cycle cut at frames 28 and 97, gives the built-in study.
#[test]
fn winter_s_own_file_imported_in_the_winter_format_gives_the_built_in_study() {
    let reference = Scenario::open("paper-gastrocnemius").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let winter = manifest().join("scenarios/gait/winter-normal.csv");
    let header = std::fs::read_to_string(&winter)
        .unwrap()
        .lines()
        .find(|l| !l.starts_with('#'))
        .unwrap()
        .to_string();
    let mut mapping = String::from(
        "[tables]\nw = { what = \"Winter's table\", time-column = \"frame\" }\n\n\
         [cycle]\nheel-strikes-s = [28, 97]\ntoe-off-s = 70\n",
    );
    for column in header.split(',').skip(3) {
        let unit = kneesim::import::mapping::units_of(column)[0].0;
        mapping += &format!(
            "\n[columns.{column}]\ntable = \"w\"\nsum = {{ {column} = 1 }}\nunit = \"{unit}\"\n"
        );
    }
    let mapping_path = dir.path().join("winter.toml");
    std::fs::write(&mapping_path, mapping).unwrap();
    let out = dir.path().join("imported.csv");
    let table = format!("w={}", winter.display());
    let run = kneesim(&[
        "import",
        "--mapping",
        mapping_path.to_str().unwrap(),
        "--table",
        &table,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let ours = scenario_with_gait("paper-gastrocnemius", dir.path(), "imported.csv");
    assert_eq!(ours.gait.format, GaitFormat::Winter);
    assert_eq!(ours.gait, reference.gait);
    assert_same_study(&ours.run_study(), &reference.run_study(), "Winter format");
}
