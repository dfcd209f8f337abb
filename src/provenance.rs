//! What a result came from (docs/scenarios.md, *Provenance*): the kneesim version, the
//! command line, the scenario (its name, where it was read from and the
//! SHA-256 of its text), the gait data (likewise), every value edited away
//! from the scenario's text, and the other files read. A JSON result carries
//! it as a `provenance` object, a CSV or text file as `#` lines before its
//! first row, so that a result can be traced to, and re-run from, exactly
//! what produced it.

pub use crate::fingerprint::sha256_hex;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// A file a result was computed from.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Source {
    /// A path as given, or `NAME (built in)`.
    pub source: String,
    pub sha256: String,
}

/// One value changed from the scenario's text before the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Edit {
    /// Its dotted path in the scenario (`conditions[3].activation.compensate.fraction`).
    pub path: String,
    pub old: String,
    pub new: String,
}

/// What produced a result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// `kneesim X.Y.Z`.
    pub kneesim: String,
    /// The command line, as typed (quoted where a word needs it).
    pub command: String,
    /// The scenario's `scenario.name`.
    pub scenario_name: String,
    pub scenario: Source,
    /// The gait data, where known (a merged report knows only the scenario).
    pub gait: Option<Source>,
    /// Values changed from the scenario's text, in the order made.
    pub edits: Vec<Edit>,
    /// Other files read (targets, claims, shards): what each is, and the file.
    pub inputs: Vec<(String, Source)>,
}

/// `kneesim` and its version.
pub fn version() -> String {
    format!("kneesim {}", env!("CARGO_PKG_VERSION"))
}

impl Provenance {
    /// The provenance of a result computed from `scenario` (as loaded, before
    /// `edits`) by `command`.
    pub fn of(scenario: &Scenario, command: &str, edits: Vec<Edit>) -> Self {
        Self {
            kneesim: version(),
            command: command.to_string(),
            scenario_name: scenario.name.clone(),
            scenario: Source {
                source: scenario.source.clone(),
                sha256: scenario.sha256(),
            },
            gait: Some(Source {
                source: scenario.gait.file.clone(),
                sha256: scenario.gait.sha256.clone(),
            }),
            edits,
            inputs: Vec::new(),
        }
    }

    /// With another file read, such as `("claims", …)`.
    pub fn with_input(mut self, what: &str, source: &str, text: &[u8]) -> Self {
        self.inputs.push((
            what.to_string(),
            Source {
                source: source.to_string(),
                sha256: sha256_hex(text),
            },
        ));
        self
    }

    /// With a second knee drawn beside the first: its scenario, and its gait
    /// data by the hash it was read with.
    pub fn with_compared(self, other: &Scenario) -> Self {
        let mut record = self.with_input("compared scenario", &other.source, other.text.as_bytes());
        record.inputs.push((
            "compared gait data".to_string(),
            Source {
                source: other.gait.file.clone(),
                sha256: other.gait.sha256.clone(),
            },
        ));
        record
    }

    pub fn to_json(&self) -> Value {
        serde_json::to_value(self).expect("provenance always serialises")
    }

    /// `value` (a JSON object) with a `provenance` entry first.
    pub fn into_json_result(&self, value: Value) -> Value {
        let mut out = serde_json::Map::new();
        out.insert("provenance".into(), self.to_json());
        match value {
            Value::Object(fields) => out.extend(fields),
            other => {
                out.insert("result".into(), other);
            }
        }
        Value::Object(out)
    }

    /// The lines a CSV or text file starts with, each beginning `# `.
    pub fn comment_lines(&self) -> Vec<String> {
        let mut lines = vec![
            format!("# {}", self.kneesim),
            format!("# command: {}", self.command),
            format!(
                "# scenario: {} from {} (sha256 {})",
                self.scenario_name, self.scenario.source, self.scenario.sha256
            ),
        ];
        if let Some(gait) = &self.gait {
            lines.push(format!("# gait: {} (sha256 {})", gait.source, gait.sha256));
        }
        for (what, s) in &self.inputs {
            lines.push(format!("# {what}: {} (sha256 {})", s.source, s.sha256));
        }
        if self.edits.is_empty() {
            lines.push("# edits: none".into());
        }
        for e in &self.edits {
            lines.push(format!("# edit: {} = {} (was {})", e.path, e.new, e.old));
        }
        // A newline in a value (a path, a description) must not end the
        // comment: control characters are written escaped (`\n`).
        lines.iter().map(|l| crate::format::one_line(l)).collect()
    }

    /// Reads back the lines of [`Provenance::comment_lines`] from the start of
    /// a file's text: the edits and the scenario's source and SHA-256, enough
    /// to re-run the result. `None` where the text has no such lines.
    pub fn read_comment_lines(text: &str) -> Option<(Source, Vec<Edit>)> {
        let mut scenario = None;
        let mut edits = Vec::new();
        for line in text.lines().take_while(|l| l.starts_with('#')) {
            let line = line.trim_start_matches('#').trim();
            if let Some(rest) = line.strip_prefix("scenario: ") {
                let (head, sha) = rest.rsplit_once(" (sha256 ")?;
                let (_, source) = head.split_once(" from ")?;
                scenario = Some(Source {
                    source: source.to_string(),
                    sha256: sha.trim_end_matches(')').to_string(),
                });
            } else if let Some(rest) = line.strip_prefix("edit: ") {
                let (path, rest) = rest.split_once(" = ")?;
                let (new, old) = rest.rsplit_once(" (was ")?;
                edits.push(Edit {
                    path: path.to_string(),
                    new: new.to_string(),
                    old: old.trim_end_matches(')').to_string(),
                });
            }
        }
        scenario.map(|s| (s, edits))
    }
}

/// A command line as one string, each word quoted where a shell would need
/// it.
pub fn command_line(words: impl IntoIterator<Item = String>) -> String {
    words
        .into_iter()
        .map(|w| {
            let plain = !w.is_empty()
                && w.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c));
            if plain {
                w
            } else {
                format!("'{}'", w.replace('\'', r"'\''"))
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comment_lines_read_back() {
        let scenario = Scenario::embedded();
        let edits = vec![Edit {
            path: "conditions[3].activation.compensate.fraction".into(),
            old: "1.0".into(),
            new: "0.7".into(),
        }];
        let p = Provenance::of(&scenario, "kneesim study", edits.clone());
        let text = p.comment_lines().join("\n") + "\npct,att_mm\n";
        let (source, read) = Provenance::read_comment_lines(&text).unwrap();
        assert_eq!(source, p.scenario);
        assert_eq!(read, edits);
        assert!(text.starts_with(&format!("# kneesim {}", env!("CARGO_PKG_VERSION"))));
        assert_eq!(Provenance::read_comment_lines("pct,att_mm\n"), None);
    }

    #[test]
    fn a_newline_in_a_value_stays_in_its_comment() {
        let edits = vec![Edit {
            path: "scenario.description".into(),
            old: "\"x\"".into(),
            new: "\"a\nb\"".into(),
        }];
        let p = Provenance::of(
            &Scenario::embedded(),
            "kneesim study --out 'a\nb.csv'",
            edits,
        );
        let lines = p.comment_lines();
        assert!(
            lines
                .iter()
                .all(|l| l.starts_with("# ") && !l.contains('\n')),
            "{lines:?}"
        );
        assert!(lines.iter().any(|l| l.contains(r"a\nb.csv")), "{lines:?}");
    }

    #[test]
    fn a_json_result_names_its_provenance_first() {
        let p = Provenance::of(&Scenario::embedded(), "kneesim study", Vec::new());
        let v = p.into_json_result(serde_json::json!({ "conditions": [] }));
        let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
        assert_eq!(keys, ["provenance", "conditions"]);
        assert_eq!(
            v["provenance"]["scenario"]["sha256"],
            Scenario::embedded().sha256()
        );
    }

    #[test]
    fn command_lines_are_quoted_where_needed() {
        let words = ["kneesim", "sweep", "--vary", "a.b[2]=0:1:0.5", "it's"];
        assert_eq!(
            command_line(words.map(String::from)),
            r"kneesim sweep --vary 'a.b[2]=0:1:0.5' 'it'\''s'"
        );
    }
}
