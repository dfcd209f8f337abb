//! Every sample of every condition of every built-in scenario, compared with
//! the results stored in tests/data/stored/ (one CSV per scenario, written by
//! `kneesim::report::write_conditions_csv`, with `#` lines naming the solver
//! that produced them). They are the yardstick for changes to the solver's
//! numerical method that should move results only in their last digits
//! (docs/model.md §5.4).
//!
//! On every sample: the same status and the same set of defined cells; ATT
//! within 1e-6 mm; every other number within 1e-9 relative, with an absolute
//! floor of 1e-9 times the column's scale (the largest magnitude the column
//! takes in the stored file, at least 1e-9 so that a column of zeros is
//! compared exactly to 1e-18): a value near zero is a difference of quantities
//! of that scale (a ligament just taut, a force component along an axis, the
//! contact position at the face's end), so its rounding is relative to the
//! scale, not to itself. The `residual` column (the largest equilibrium
//! residual, already relative to the load scale, about 1e-15) is dimensionless
//! with scale 1: it is compared to 1e-9 absolute, and §5.3 bounds it by 1e-6
//! besides.
//!
//! Regenerate the stored files, after a change that is meant to alter results,
//! with `KNEESIM_STORE=1 cargo test --release --test stored`; the test then
//! writes them instead of comparing (and says so).

use std::path::{Path, PathBuf};
use std::process::Command;

use kneesim::report::write_conditions_csv;
use kneesim::scenario::{BUILTINS, Builtin, Scenario};

/// Relative agreement of every number but ATT.
const RELATIVE: f64 = 1e-9;
/// Agreement of ATT (mm).
const ATT_MM: f64 = 1e-6;
/// The floor of a column's scale, so that a column of zeros still has one.
const MIN_SCALE: f64 = 1e-9;

fn stored_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/stored")
}

fn stored_path(b: &Builtin) -> PathBuf {
    stored_dir().join(format!("{}.csv", b.name))
}

/// Every condition's samples of a built-in scenario, as the CSV writer gives them.
fn results_csv(b: &Builtin) -> String {
    let study = Scenario::from_builtin(b).run_study();
    let groups: Vec<(&str, &[kneesim::solver::SampleSolution])> = study
        .conditions
        .iter()
        .map(|c| (c.name.as_str(), c.samples.as_slice()))
        .collect();
    let mut out = Vec::new();
    write_conditions_csv(&mut out, &groups).unwrap();
    String::from_utf8(out).unwrap()
}

/// The commit the stored files were produced at, and whether the worktree
/// had changes then.
fn producer() -> String {
    let git = |args: &[&str]| {
        Command::new("git")
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let commit = git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let dirty = git(&["status", "--porcelain", "--", "src"]).is_some_and(|s| !s.is_empty());
    format!(
        "kneesim {} at commit {commit}{}",
        env!("CARGO_PKG_VERSION"),
        if dirty { " with changes to src/" } else { "" }
    )
}

fn store(b: &Builtin) {
    let header = format!(
        "# Stored results of the built-in scenario `{}`: every sample of every condition.\n\
         # Produced by {}, the solver of docs/model.md §5.4 as it stood there.\n\
         # Compared by tests/stored.rs; regenerate with KNEESIM_STORE=1 (see that file).\n",
        b.name,
        producer()
    );
    std::fs::create_dir_all(stored_dir()).unwrap();
    std::fs::write(stored_path(b), header + &results_csv(b)).unwrap();
}

/// A CSV's header and rows, `#` lines skipped.
fn parse(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// Every difference between the stored results and today's, in words.
fn differences(name: &str, stored: &str, today: &str) -> Vec<String> {
    let (header, rows) = parse(stored);
    let (today_header, today_rows) = parse(today);
    if header != today_header {
        return vec![format!(
            "{name}: columns differ: stored {header:?}, today {today_header:?}"
        )];
    }
    if rows.len() != today_rows.len() {
        return vec![format!(
            "{name}: {} stored rows, {} today",
            rows.len(),
            today_rows.len()
        )];
    }
    let number = |cell: &str| cell.parse::<f64>().ok();
    let scale: Vec<f64> = (0..header.len())
        .map(|c| {
            rows.iter()
                .filter_map(|r| number(&r[c]))
                .fold(MIN_SCALE, |m, v| m.max(v.abs()))
        })
        .collect();
    let mut out = Vec::new();
    for (i, (s, t)) in rows.iter().zip(&today_rows).enumerate() {
        let at = format!("{name} row {} ({} at {}%)", i + 1, s[0], s[1]);
        for (c, key) in header.iter().enumerate() {
            let (a, b) = (&s[c], &t[c]);
            let close = match (number(a), number(b)) {
                (Some(x), Some(y)) => {
                    let tolerance = match key.as_str() {
                        "att_mm" => ATT_MM,
                        "residual" => RELATIVE,
                        _ => RELATIVE * x.abs().max(scale[c]),
                    };
                    (x - y).abs() <= tolerance
                }
                // Text (condition, status) and empty cells must be the same.
                _ => a == b,
            };
            if !close {
                out.push(format!("{at}: {key} stored {a:?}, today {b:?}"));
            }
        }
    }
    out
}

#[test]
fn every_builtin_scenario_matches_its_stored_results() {
    if std::env::var_os("KNEESIM_STORE").is_some() {
        for b in BUILTINS {
            store(b);
        }
        eprintln!("KNEESIM_STORE is set: stored results written, not compared");
        return;
    }
    let mut all = Vec::new();
    let mut samples = 0;
    for b in BUILTINS {
        let path = stored_path(b);
        let stored = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (KNEESIM_STORE=1 writes it)", path.display()));
        samples += parse(&stored).1.len();
        all.extend(differences(b.name, &stored, &results_csv(b)));
    }
    assert!(samples >= 5 * 4 * 70, "only {samples} stored samples");
    assert!(
        all.is_empty(),
        "{} differences from the stored results:\n{}",
        all.len(),
        all.iter().take(40).cloned().collect::<Vec<_>>().join("\n")
    );
}

#[test]
fn the_comparison_can_fail() {
    let stored = "condition,pct,att_mm,tf_contact_n,acl_n,status\n\
                  healthy,0.0,5.0,1000.0,200.0,solved\n\
                  healthy,1.4,5.1,1000.0,0.0,solved\n";
    assert!(differences("t", stored, stored).is_empty());
    // ATT beyond 1e-6 mm, a force beyond 1e-9 relative, a zero beyond 1e-9
    // of its column's scale, a status.
    for (changed, why) in [
        ("healthy,0.0,5.000002,1000.0,200.0,solved", "ATT"),
        ("healthy,0.0,5.0,1000.000002,200.0,solved", "force"),
        ("healthy,0.0,5.0,1000.0,200.0,infeasible", "status"),
        ("healthy,0.0,5.0,1000.0,,solved", "empty cell"),
    ] {
        let today = stored.replacen("healthy,0.0,5.0,1000.0,200.0,solved", changed, 1);
        assert_eq!(differences("t", stored, &today).len(), 1, "{why}");
    }
    let near_zero = stored.replacen("1000.0,0.0,solved", "1000.0,3e-7,solved", 1);
    assert_eq!(differences("t", stored, &near_zero).len(), 1, "near zero");
    let within = stored.replacen("1000.0,0.0,solved", "1000.0,1e-7,solved", 1);
    assert!(
        differences("t", stored, &within).is_empty(),
        "within the floor"
    );
}
