//! What the interface writes: every condition's per-sample results (`e`) and
//! the edited scenario (`s`), each under a name no existing file has, each
//! written atomically, each saying what it came from: the results start with
//! `#` provenance lines (the scenario, its SHA-256, every edit), and a
//! condition whose own values were edited is renamed for what it now is, so
//! a 70 % compensation is not called `comp100` in either file.

use std::io;
use std::path::{Path, PathBuf};

use super::app::App;
use crate::ligament::LigamentSet;
use crate::output::Destination;
use crate::provenance::{Edit, Provenance};
use crate::study::ActivationRule;

/// Every value edited away from the scenario's text, in the order of the
/// controls: numbers, then the ligaments cut in every condition.
pub fn edits(app: &App) -> Vec<Edit> {
    let mut doc = app.document();
    let mut before = app.original().document();
    let mut edits: Vec<Edit> = app
        .editable_paths()
        .into_iter()
        .filter_map(|p| {
            let (was, now) = (before.number(&p).ok()?, doc.number(&p).ok()?);
            (was != now).then(|| Edit {
                path: p,
                old: was.to_string(),
                new: now.to_string(),
            })
        })
        .collect();
    let keys = |cut: LigamentSet| cut.iter().map(|l| l.key()).collect::<Vec<_>>();
    for (i, was, now) in changed_cuts(app) {
        edits.push(Edit {
            path: format!("conditions[{i}].knee.cut"),
            old: format!("{:?}", keys(was)),
            new: format!("{:?}", keys(now)),
        });
    }
    edits
}

/// Each condition whose knee the edits cut differently: its index, its cuts
/// as the scenario was loaded, and now.
fn changed_cuts(app: &App) -> Vec<(usize, LigamentSet, LigamentSet)> {
    app.original()
        .conditions
        .iter()
        .zip(&app.scenario().conditions)
        .enumerate()
        .filter(|(_, (was, now))| was.cut != now.cut)
        .map(|(i, (was, now))| (i, was.cut, now.cut))
        .collect()
}

/// Each condition's name as the files call it: its own, or, where its own
/// compensation was edited, one that says so — `comp100` compensating 70 %
/// becomes `comp70`, and any other edited condition `NAME-edited`.
pub fn condition_names(app: &App) -> Vec<String> {
    let original = &app.original().conditions;
    let mut names: Vec<String> = Vec::new();
    for (was, now) in original.iter().zip(&app.scenario().conditions) {
        let name = match (&was.rule, &now.rule) {
            (ActivationRule::Compensate(a), ActivationRule::Compensate(b)) if a != b => renamed(
                &was.name,
                a.fraction,
                b.fraction,
                a.window_pct == b.window_pct,
            ),
            _ => was.name.clone(),
        };
        let taken = |n: &str| names.iter().any(|m| m == n) || original.iter().any(|c| c.name == n);
        names.push(if name != was.name && taken(&name) {
            format!("{}-edited", was.name)
        } else {
            name
        });
    }
    names
}

/// A compensated condition's name after an edit: where only the fraction
/// changed and the name ends in its old percentage, the new one; else
/// `NAME-edited`.
fn renamed(name: &str, old: f64, new: f64, same_window: bool) -> String {
    let percent = |f: f64| {
        let p = f * 100.0;
        ((p - p.round()).abs() < 1e-9).then(|| format!("{}", p.round() as i64))
    };
    if same_window
        && let (Some(was), Some(now)) = (percent(old), percent(new))
        && let Some(stem) = name.strip_suffix(&was)
        && !stem.is_empty()
    {
        return format!("{stem}{now}");
    }
    format!("{name}-edited")
}

/// The provenance of what the interface writes.
fn provenance(app: &App) -> Provenance {
    let args = std::env::args_os().skip(1);
    let command = std::iter::once("kneesim".to_string())
        .chain(args.map(|a| a.to_string_lossy().into_owned()));
    Provenance::of(
        app.original(),
        &format!(
            "{} (the interface)",
            crate::provenance::command_line(command)
        ),
        edits(app),
    )
}

/// The provenance of a figure of the interface's: its own, and the
/// compared knee's scenario and gait data where one is compared.
pub fn figure_provenance(app: &App) -> Provenance {
    let record = provenance(app);
    match app.comparison() {
        Some(other) => record.with_compared(other.scenario()),
        None => record,
    }
}

fn written(e: crate::output::OutputError) -> io::Error {
    io::Error::other(e.to_string())
}

/// Every condition's per-sample results, one CSV with a `condition` column,
/// after `#` lines of provenance.
pub fn export(app: &App, path: &Path) -> io::Result<PathBuf> {
    let names = condition_names(app);
    let groups: Vec<(&str, &[crate::solver::SampleSolution])> = app
        .study()
        .conditions
        .iter()
        .zip(&names)
        .map(|(c, name)| (name.as_str(), c.samples.as_slice()))
        .collect();
    let lines = provenance(app).comment_lines();
    Destination::new(path, false)
        .write(|w| {
            for line in &lines {
                writeln!(w, "{line}")?;
            }
            crate::report::write_conditions_csv(w, &groups)
        })
        .map_err(written)?;
    Ok(path.to_path_buf())
}

/// The open trade-off's points, one CSV row per fraction, after `#` lines of
/// provenance and one naming the condition swept.
pub fn export_tradeoff(app: &App, path: &Path) -> io::Result<PathBuf> {
    let crate::tui::app::TradeOffState::Ready {
        condition, points, ..
    } = app.tradeoff()
    else {
        return Err(io::Error::other("the trade-off is not computed"));
    };
    let name = &condition_names(app)[*condition];
    let mut lines = provenance(app).comment_lines();
    lines.push(format!(
        "# trade-off of {name}: its compensation fraction swept 0 to 100 % in steps of {} %",
        crate::tradeoff::STEP * 100.0
    ));
    Destination::new(path, false)
        .write(|w| {
            for line in &lines {
                writeln!(w, "{line}")?;
            }
            crate::tradeoff::write_csv(w, points)
        })
        .map_err(written)?;
    Ok(path.to_path_buf())
}

/// The edited scenario, written so that kneesim loads it back unchanged;
/// it is named after its file, every edited value is commented with what it
/// was, an edited condition is renamed for what it now is and records the
/// condition it was edited from (`edited-from`, which keeps the two
/// comparable), each knee keeps its own cuts, and a header says so.
pub fn save(app: &App, path: &Path) -> io::Result<PathBuf> {
    let mut doc = app.document();
    let stem = path.file_stem().map_or("kneesim-edited".into(), |s| {
        s.to_string_lossy().into_owned()
    });
    let was_named = app.original().name.clone();
    doc.set_string("scenario.name", &stem)
        .map_err(io::Error::other)?;
    doc.set_comment(
        "scenario.name",
        &format!("saved by kneesim (was {was_named})"),
    )
    .map_err(io::Error::other)?;
    let edits = edits(app);
    // The edits of one condition's compensation may share a line (an inline
    // table): each of them carries the comment of all, so that whichever the
    // line shows names every change (`fraction was 0.5, window-pct[0] was 7`).
    let numbers: Vec<&Edit> = edits
        .iter()
        .filter(|e| !e.path.ends_with(".knee.cut"))
        .collect();
    for e in &numbers {
        let group = e.path.rsplit_once('.').map_or("", |(g, _)| g);
        let together: Vec<&&Edit> = numbers
            .iter()
            .filter(|o| {
                group.starts_with("conditions[")
                    && o.path.rsplit_once('.').map(|(g, _)| g) == Some(group)
            })
            .collect();
        let comment = if together.len() > 1 {
            let parts: Vec<String> = together
                .iter()
                .map(|o| {
                    format!(
                        "{} was {}",
                        o.path.rsplit_once('.').map_or(o.path.as_str(), |(_, k)| k),
                        o.old
                    )
                })
                .collect();
            format!("edited in kneesim ({})", parts.join(", "))
        } else {
            format!("edited in kneesim (was {})", e.old)
        };
        doc.set_comment(&e.path, &comment)
            .map_err(io::Error::other)?;
    }
    let mut renames = Vec::new();
    for (i, (c, name)) in app
        .original()
        .conditions
        .iter()
        .zip(condition_names(app))
        .enumerate()
    {
        if c.name != name {
            let at = format!("conditions[{i}].name");
            doc.set_string(&at, &name).map_err(io::Error::other)?;
            doc.set_comment(&at, &format!("edited in kneesim (was {})", c.name))
                .map_err(io::Error::other)?;
            // Where it came from: its own origin if it had one, else itself.
            // (A file that lists its conditions inline has no table to add
            // the key to: the header's rename then says it alone.)
            let from = c.edited_from.clone().unwrap_or_else(|| c.name.clone());
            let key = format!("conditions[{i}].edited-from");
            if doc.set_string(&key, &from).is_err() {
                let _ = doc.insert_value(&key, &format!("{from:?}"));
            }
            renames.push(format!("{} is now {name}", c.name));
        }
    }
    let cuts: Vec<&str> = app.extra_cuts().iter().map(|l| l.key()).collect();
    let lifted: Vec<&str> = app.lifted_cuts().iter().map(|l| l.key()).collect();
    let numbers = edits
        .iter()
        .filter(|e| !e.path.ends_with(".knee.cut"))
        .count();
    let mut header = vec![format!(
        "Saved by kneesim's interface from {} ({was_named}, sha256 {}): {numbers} value(s) commented `edited in kneesim`{}{}{}.",
        app.original().source,
        app.original().sha256(),
        if cuts.is_empty() {
            String::new()
        } else {
            format!(", {} cut in every condition", cuts.join(", "))
        },
        if lifted.is_empty() {
            String::new()
        } else {
            format!(", {} restored in every condition", lifted.join(", "))
        },
        if renames.is_empty() {
            String::new()
        } else {
            format!(", renamed for their edits: {}", renames.join(", "))
        }
    )];
    header.push(String::new());
    doc.prepend_comment(&header);
    for (i, _, now) in changed_cuts(app) {
        doc.set_knee_cut(i, now).map_err(io::Error::other)?;
    }
    let text = doc.to_string();
    Destination::new(path, false)
        .write(|w| w.write_all(text.as_bytes()))
        .map_err(written)?;
    Ok(path.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::renamed;

    #[test]
    fn an_edited_compensation_is_named_for_what_it_is() {
        assert_eq!(renamed("comp100", 1.0, 0.7, true), "comp70");
        assert_eq!(renamed("comp50", 0.5, 0.25, true), "comp25");
        assert_eq!(renamed("comp100", 1.0, 0.705, true), "comp100-edited");
        assert_eq!(renamed("comp100", 1.0, 1.0, false), "comp100-edited");
        assert_eq!(renamed("partial", 0.5, 0.7, true), "partial-edited");
        assert_eq!(renamed("100", 1.0, 0.7, true), "100-edited");
    }
}
