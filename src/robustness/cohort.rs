//! Named knees (docs/model.md §11.6): a cohort of scenario files — a lab's
//! subjects, or every fit `kneesim calibrate --keep-fits` kept — whose claims
//! are evaluated knee by knee instead of over sampled knees. A manifest (TOML)
//! lists the knees with their labels; the values in which the knees' scenarios
//! differ are found here, so that the report can say which of them go with
//! the claims' outcomes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::checks::{Checker, parse_toml};
use crate::error::InputError;
use crate::scenario::FreeParameter;

/// A manifest's format, as its `[cohort]` table names it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawManifest {
    cohort: RawCohort,
    #[serde(default)]
    knee: Vec<RawKnee>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawCohort {
    name: String,
    #[serde(default)]
    description: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawKnee {
    label: Spanned<String>,
    scenario: Spanned<String>,
}

/// One knee of a manifest, as written.
#[derive(Debug, Clone, PartialEq)]
pub struct ManifestKnee {
    pub label: String,
    /// The scenario as the manifest names it: a file relative to the
    /// manifest's folder, or a built-in scenario's name.
    pub scenario: String,
    /// Where the entry's `scenario` is written, for an error about the file.
    pub at: crate::error::Location,
}

/// A manifest: the cohort's name and its knees, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Manifest {
    pub name: String,
    pub description: String,
    pub knees: Vec<ManifestKnee>,
}

impl Manifest {
    /// Whether `text` is meant as a manifest (it has a `[cohort]` table) rather
    /// than a scenario: a file given to `--knees` may be either.
    pub fn is_manifest(text: &str) -> bool {
        // By its `[cohort]` header, so that a manifest that does not parse is
        // reported as a manifest, where it is wrong.
        text.lines().any(|l| {
            let l = l.trim_start_matches('\u{feff}').trim();
            l == "[cohort]" || l.starts_with("[cohort]") && l[8..].trim_start().starts_with('#')
        }) && !text.lines().any(|l| l.trim() == "[scenario]")
    }

    /// Parses a manifest: at least one knee, each label used once and made of
    /// letters, digits, `-`, `_` and `.`.
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let raw: RawManifest = parse_toml(file, text)?;
        let ck = Checker::new(file, text);
        if raw.knee.is_empty() {
            return Err(ck.file_error(
                Some("knee"),
                "a manifest needs at least one [[knee]] entry (label = \"…\", scenario = \"FILE\")",
            ));
        }
        let mut seen: BTreeMap<String, usize> = BTreeMap::new();
        let mut knees = Vec::new();
        for (i, k) in raw.knee.iter().enumerate() {
            let label = k.label.get_ref().trim();
            let field = format!("knee[{i}].label");
            check_label(label).map_err(|m| ck.error(k.label.span(), &field, m))?;
            if let Some(first) = seen.insert(label.to_string(), i) {
                return Err(ck.error(
                    k.label.span(),
                    &field,
                    format!(
                        "label {label:?} again (first at knee[{first}]): each knee needs its own"
                    ),
                ));
            }
            let scenario = k.scenario.get_ref().trim();
            if scenario.is_empty() {
                return Err(ck.error(
                    k.scenario.span(),
                    &format!("knee[{i}].scenario"),
                    "expected a scenario file (relative to the manifest) or a built-in scenario's name",
                ));
            }
            knees.push(ManifestKnee {
                label: label.to_string(),
                scenario: scenario.to_string(),
                at: ck.location(k.scenario.span()),
            });
        }
        Ok(Self {
            name: raw.cohort.name,
            description: raw.cohort.description,
            knees,
        })
    }

    /// Where a knee's scenario is read from: the file beside the manifest
    /// (also for the error that it is missing), or the built-in scenario of
    /// that name where there is no such file.
    pub fn resolve(manifest: &Path, scenario: &str) -> PathBuf {
        let dir = manifest.parent().unwrap_or(Path::new(""));
        let beside = dir.join(scenario);
        if !beside.exists() && crate::scenario::builtin::builtin(scenario).is_some() {
            PathBuf::from(scenario)
        } else {
            beside
        }
    }
}

/// A character a label may hold.
fn label_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '-' | '_' | '.')
}

/// A label: 1–40 letters, digits, `-`, `_` or `.` (it heads a column of the
/// report and names a knee in its records).
pub fn check_label(label: &str) -> Result<(), String> {
    if label.is_empty() || label.chars().count() > 40 || !label.chars().all(label_char) {
        return Err(format!(
            "label {label:?}: expected 1 to 40 letters, digits, `-`, `_` or `.`"
        ));
    }
    Ok(())
}

/// A label from a file's name (its stem), or a built-in scenario's name.
pub fn label_of(scenario: &str) -> String {
    let stem = Path::new(scenario)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let cleaned: String = stem
        .chars()
        .map(|c| if label_char(c) { c } else { '_' })
        .take(40)
        .collect();
    if cleaned.is_empty() {
        "knee".to_string()
    } else {
        cleaned
    }
}

/// The tables of a scenario that hold bounds for a search, not values of the
/// knee: they are not compared between knees.
const NOT_KNEE_VALUES: [&str; 2] = ["calibration", "robustness"];

/// A knee's scenario text as compared with other knees': its TOML, the
/// bounds tables left out (an unreadable text is empty: a knee's scenario has
/// loaded already). [`differing`] and [`other_differences`] read it.
pub fn knee_values(text: &str) -> toml::Table {
    let mut table = text.parse::<toml::Table>().unwrap_or_default();
    for key in NOT_KNEE_VALUES {
        table.remove(key);
    }
    table
}

/// Every number of a knee's values ([`knee_values`]) by its dotted path (as
/// `--set` and the bounds name them: `condyle.centre-mm[0]`,
/// `conditions[2].activation.compensate.fraction`), in the order of the
/// paths' names.
pub fn numbers(knee: &toml::Table) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    for (key, value) in knee {
        walk(key, value, &mut out);
    }
    out
}

fn walk(path: &str, value: &toml::Value, out: &mut Vec<(String, f64)>) {
    match value {
        toml::Value::Integer(i) => out.push((path.to_string(), *i as f64)),
        toml::Value::Float(f) => out.push((path.to_string(), *f)),
        toml::Value::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                walk(&format!("{path}[{i}]"), item, out);
            }
        }
        toml::Value::Table(t) => {
            for (key, v) in t {
                walk(&format!("{path}.{key}"), v, out);
            }
        }
        toml::Value::String(_) | toml::Value::Boolean(_) | toml::Value::Datetime(_) => {}
    }
}

/// The numbers in which the knees' scenarios differ: each path that every
/// knee has and not all with the same value, as a parameter whose bounds are
/// the knees' least and greatest value and whose `value` is the first knee's;
/// with each knee's values in the parameters' order. Paths that only some
/// knees have are not compared (they are named in the knees' files).
pub fn differing(knees: &[toml::Table]) -> (Vec<FreeParameter>, Vec<Vec<f64>>) {
    let per_knee: Vec<Vec<(String, f64)>> = knees.iter().map(numbers).collect();
    let lookup: Vec<BTreeMap<&str, f64>> = per_knee
        .iter()
        .map(|n| n.iter().map(|(p, v)| (p.as_str(), *v)).collect())
        .collect();
    let Some(first) = per_knee.first() else {
        return (Vec::new(), Vec::new());
    };
    let mut parameters = Vec::new();
    for (path, value) in first {
        let values: Option<Vec<f64>> = lookup
            .iter()
            .map(|l| l.get(path.as_str()).copied())
            .collect();
        let Some(values) = values else { continue };
        if values.iter().all(|v| v == value) {
            continue;
        }
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        parameters.push((
            FreeParameter {
                path: path.clone(),
                min,
                max,
                value: *value,
            },
            values,
        ));
    }
    let values = (0..knees.len())
        .map(|k| parameters.iter().map(|(_, v)| v[k]).collect())
        .collect();
    (parameters.into_iter().map(|(p, _)| p).collect(), values)
}

/// What a scenario's text says of itself rather than of its knee: its name,
/// description and gait file (which the report names on its own).
const NOT_COMPARED: [&str; 3] = ["scenario.name", "scenario.description", "scenario.gait"];

/// What else differs between the knees' scenarios, beyond the numbers every
/// knee has ([`differing`]): a switch or a name that differs, or a table, an
/// array's element or a value that only some knees have (named once, at its
/// top: `gastrocnemius (in 1 of 3 knees)`). In the order of the paths' names.
pub fn other_differences(knees: &[toml::Table]) -> Vec<String> {
    let values: Vec<toml::Value> = knees.iter().cloned().map(toml::Value::Table).collect();
    let mut out = Vec::new();
    compare("", &values.iter().map(Some).collect::<Vec<_>>(), &mut out);
    out
}

/// The differences below `path`, where each knee has `values[k]` there (or
/// nothing).
fn compare(path: &str, values: &[Option<&toml::Value>], out: &mut Vec<String>) {
    if NOT_COMPARED.contains(&path) {
        return;
    }
    let present = values.iter().filter(|v| v.is_some()).count();
    if present < values.len() {
        out.push(format!("{path} (in {present} of {} knees)", values.len()));
        return;
    }
    let all: Vec<&toml::Value> = values.iter().flatten().copied().collect();
    let join = |key: &str| {
        if path.is_empty() {
            key.to_string()
        } else {
            format!("{path}.{key}")
        }
    };
    if all.iter().all(|v| v.is_table()) {
        let mut keys: Vec<&String> = all
            .iter()
            .flat_map(|v| v.as_table().unwrap().keys())
            .collect();
        keys.sort();
        keys.dedup();
        for key in keys {
            let below: Vec<Option<&toml::Value>> =
                all.iter().map(|v| v.get(key.as_str())).collect();
            compare(&join(key), &below, out);
        }
    } else if all.iter().all(|v| v.is_array()) {
        let longest = all
            .iter()
            .map(|v| v.as_array().unwrap().len())
            .max()
            .unwrap_or(0);
        for i in 0..longest {
            let below: Vec<Option<&toml::Value>> = all.iter().map(|v| v.get(i)).collect();
            compare(&format!("{path}[{i}]"), &below, out);
        }
    } else if all.iter().all(|v| v.is_integer() || v.is_float()) {
        // Numbers every knee has are the compared values (`differing`).
    } else if all.iter().any(|v| *v != all[0]) {
        out.push(path.to_string());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_named_by_the_paths_set_takes() {
        let text = "[a]\nx = 1\ny = [2.5, 3]\n[[c]]\nz = 4.0\n[[c]]\nz = 5.0\n[calibration]\n\"a.x\" = [0, 2]\n";
        assert_eq!(
            numbers(&knee_values(text)),
            [
                ("a.x".to_string(), 1.0),
                ("a.y[0]".to_string(), 2.5),
                ("a.y[1]".to_string(), 3.0),
                ("c[0].z".to_string(), 4.0),
                ("c[1].z".to_string(), 5.0),
            ]
        );
    }

    #[test]
    fn only_values_that_differ_between_the_knees_are_parameters() {
        let (parameters, values) = differing(&[
            knee_values("[a]\nx = 1\ny = 2\nonly = 3\n"),
            knee_values("[a]\nx = 1\ny = 5\n"),
            knee_values("[a]\nx = 1\ny = -1\nonly = 4\n"),
        ]);
        assert_eq!(parameters.len(), 1, "{parameters:?}");
        assert_eq!(parameters[0].path, "a.y");
        assert_eq!((parameters[0].min, parameters[0].max), (-1.0, 5.0));
        assert_eq!(parameters[0].value, 2.0);
        assert_eq!(values, [[2.0], [5.0], [-1.0]]);
    }

    #[test]
    fn what_else_differs_is_named_once_at_its_top() {
        let differences = other_differences(&[
            knee_values("[scenario]\nname = \"a\"\n[p]\nx = 1\non = true\n"),
            knee_values("[scenario]\nname = \"b\"\n[p]\nx = 2\non = false\n[g]\ny = 1\nz = 2\n"),
        ]);
        assert_eq!(differences, ["g (in 1 of 2 knees)", "p.on"]);
    }

    #[test]
    fn a_manifest_names_each_knee_once() {
        let ok = "[cohort]\nname = \"c\"\n[[knee]]\nlabel = \"a\"\nscenario = \"a.toml\"\n[[knee]]\nlabel = \"b\"\nscenario = \"paper\"\n";
        let m = Manifest::parse("m.toml", ok).unwrap();
        assert_eq!(m.knees.len(), 2);
        assert_eq!(m.knees[1].scenario, "paper");
        assert_eq!(m.knees[1].at.line, Some(8));
        let twice = ok.replace("label = \"b\"", "label = \"a\"");
        let e = Manifest::parse("m.toml", &twice).unwrap_err().to_string();
        assert!(e.contains("m.toml:7") && e.contains("again"), "{e}");
        let empty = "[cohort]\nname = \"c\"\n";
        assert!(Manifest::parse("m.toml", empty).is_err());
        let bad = ok.replace("label = \"b\"", "label = \"b c\"");
        assert!(
            Manifest::parse("m.toml", &bad)
                .unwrap_err()
                .to_string()
                .contains("label")
        );
        assert!(Manifest::is_manifest(ok));
        assert!(!Manifest::is_manifest(
            crate::scenario::Scenario::embedded().text.as_str()
        ));
    }

    #[test]
    fn labels_come_from_file_names() {
        assert_eq!(label_of("fits/fit-03.toml"), "fit-03");
        assert_eq!(label_of("paper"), "paper");
        assert_eq!(label_of("a b/c d.toml"), "c_d");
    }
}
