//! What the interface writes: every condition's per-sample results (`e`) and
//! the edited scenario (`s`), each under a name no existing file has.

use std::io;
use std::path::{Path, PathBuf};

use super::app::App;
use crate::ligament::LigamentSet;

/// A path in `dir` named `stem.ext`, or `stem-2.ext`, … if that exists:
/// nothing is overwritten.
fn fresh_path(dir: &Path, stem: &str, ext: &str) -> PathBuf {
    let first = dir.join(format!("{stem}.{ext}"));
    if !first.exists() {
        return first;
    }
    (2..)
        .map(|n| dir.join(format!("{stem}-{n}.{ext}")))
        .find(|p| !p.exists())
        .expect("some numbered name is free")
}

/// Every condition's per-sample results, one CSV with a `condition` column.
pub fn export(app: &App, dir: &Path) -> io::Result<PathBuf> {
    let path = fresh_path(dir, "kneesim-results", "csv");
    let groups: Vec<(&str, &[crate::solver::SampleSolution])> = app
        .study
        .conditions
        .iter()
        .map(|c| (c.name.as_str(), c.samples.as_slice()))
        .collect();
    let mut out = Vec::new();
    crate::report::write_conditions_csv(&mut out, &groups)?;
    std::fs::write(&path, out)?;
    Ok(path)
}

/// The edited scenario, written so that kneesim loads it back unchanged.
pub fn save(app: &App, dir: &Path) -> io::Result<PathBuf> {
    let path = fresh_path(dir, "kneesim-edited", "toml");
    let mut doc = app.document();
    if app.extra_cuts != LigamentSet::EMPTY {
        for (i, c) in app.scenario.conditions.iter().enumerate() {
            doc.set_knee_cut(i, c.cut).map_err(io::Error::other)?;
        }
    }
    std::fs::write(&path, doc.to_string())?;
    Ok(path)
}
