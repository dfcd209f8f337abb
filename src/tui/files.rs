//! What the interface writes: every condition's per-sample results (`e`) and
//! the edited scenario (`s`), each under a name no existing file has.

use std::io;
use std::path::{Path, PathBuf};

use super::app::{App, Control};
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

/// The dotted paths of every number the controls can edit.
fn editable_paths(app: &App) -> Vec<String> {
    let mut paths: Vec<String> = Control::all()
        .into_iter()
        .filter_map(Control::scenario_path)
        .map(str::to_string)
        .collect();
    for i in 0..app.scenario.conditions.len() {
        for key in ["fraction", "window-pct[0]", "window-pct[1]"] {
            paths.push(format!("conditions[{i}].activation.compensate.{key}"));
        }
    }
    paths
}

/// The edited scenario, written so that kneesim loads it back unchanged;
/// every edited value is commented with what it was, and a header says so.
pub fn save(app: &App, dir: &Path) -> io::Result<PathBuf> {
    let path = fresh_path(dir, "kneesim-edited", "toml");
    let mut doc = app.document();
    let mut before = app.original().document();
    let mut edited = 0;
    for p in editable_paths(app) {
        if let (Ok(was), Ok(now)) = (before.number(&p), doc.number(&p))
            && was != now
        {
            doc.set_comment(&p, &format!("edited in kneesim (was {was})"))
                .map_err(io::Error::other)?;
            edited += 1;
        }
    }
    let cuts: Vec<&str> = app.extra_cuts.iter().map(|l| l.key()).collect();
    let mut header = vec![format!(
        "Saved by kneesim's interface from {}: {edited} value(s) commented `edited in kneesim`{}.",
        app.original().source,
        if cuts.is_empty() {
            String::new()
        } else {
            format!(", and {} cut in every condition", cuts.join(", "))
        }
    )];
    header.push(String::new());
    doc.prepend_comment(&header);
    if app.extra_cuts != LigamentSet::EMPTY {
        for (i, c) in app.scenario.conditions.iter().enumerate() {
            doc.set_knee_cut(i, c.cut).map_err(io::Error::other)?;
        }
    }
    std::fs::write(&path, doc.to_string())?;
    Ok(path)
}
