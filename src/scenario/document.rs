//! The scenario document editor: a scenario file edited in place. Numbers
//! addressed by dotted paths (`plateau.slope-deg`, `condyle.centre-mm[0]`,
//! `conditions[2].activation.compensate.fraction`) are read and replaced, and
//! everything else — comments, layout, key order — stays as written. Saving an
//! edited scenario gives a file that loads back to the edited values. The
//! editor knows the file's syntax only; loading it is `Scenario`'s job.

use toml_edit::{DocumentMut, Item, Table, Value};

use crate::error::{InputError, Location};
use crate::format::one_line;

/// A scenario file's text, parsed for editing.
#[derive(Debug, Clone)]
pub struct ScenarioDocument {
    file: String,
    doc: DocumentMut,
}

/// Why an edit could not be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum EditError {
    #[error("`{path}`: no such field in the scenario")]
    NoSuchField { path: String },
    #[error("`{path}`: not a number")]
    NotANumber { path: String },
    #[error(
        "`{path}`: no element [{index}]: `{array}` has {len} {}{}",
        if *len == 1 { "element" } else { "elements" },
        if *len == 0 { String::new() } else { format!(" (indices 0 to {})", len - 1) }
    )]
    NoSuchIndex {
        path: String,
        array: String,
        index: usize,
        len: usize,
    },
    #[error(
        "`{path}`: malformed path (expected names separated by `.`, each with an optional `[index]`)"
    )]
    BadPath { path: String },
    #[error("`{path}`: {} is not a TOML value", crate::error::quoted(text))]
    NotAValue { path: String, text: String },
    #[error(
        "`{path}`: expected a {expected}, found {}",
        crate::error::quoted(text)
    )]
    WrongKind {
        path: String,
        expected: &'static str,
        text: String,
    },
    #[error("`{path}`: not a string")]
    NotAString { path: String },
    #[error("`{path}`: {value} is not a finite number")]
    NotFinite { path: String, value: String },
}

/// One step of a path: a key, with an index into an array or array of tables.
struct Segment<'p> {
    key: &'p str,
    index: Option<usize>,
}

fn segments(path: &str) -> Result<Vec<Segment<'_>>, EditError> {
    let bad = || EditError::BadPath {
        path: path.to_string(),
    };
    path.split('.')
        .map(|seg| match seg.split_once('[') {
            None if !seg.is_empty() => Ok(Segment {
                key: seg,
                index: None,
            }),
            Some((key, rest)) if !key.is_empty() => {
                let index = rest
                    .strip_suffix(']')
                    .and_then(|i| i.parse().ok())
                    .ok_or_else(bad)?;
                Ok(Segment {
                    key,
                    index: Some(index),
                })
            }
            _ => Err(bad()),
        })
        .collect()
}

/// Where a path has led so far.
enum Cursor<'d> {
    Table(&'d mut Table),
    Item(&'d mut Item),
    Value(&'d mut Value),
}

/// A step along a path: on to the next cursor, or (for a line's value when
/// that is what is sought) done.
enum Step<'d> {
    Go(Cursor<'d>),
    Line(&'d mut Value),
}

/// Enters an item found in a table: a value there is the one written on the
/// path's line.
fn enter(item: &mut Item, whole_line: bool) -> Step<'_> {
    match item {
        Item::Value(v) => {
            if whole_line {
                Step::Line(v)
            } else {
                Step::Go(Cursor::Value(v))
            }
        }
        item => Step::Go(Cursor::Item(item)),
    }
}

impl ScenarioDocument {
    /// Parses a scenario's text for editing; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let doc = text.parse::<DocumentMut>().map_err(|e| {
            let location = match e.span() {
                Some(span) => Location::at_offset(file, text, span.start),
                None => Location::file(file),
            };
            InputError::new(location, None, e.message().trim_end().to_string())
        })?;
        Ok(Self {
            file: file.to_string(),
            doc,
        })
    }

    /// The value at `path`; with `whole_line`, the value written on the path's
    /// line instead: the outermost value (an inline table or array holding the
    /// number, or the number itself), which is where a comment can go.
    fn value_mut(&mut self, path: &str, whole_line: bool) -> Result<&mut Value, EditError> {
        let missing = || EditError::NoSuchField {
            path: path.to_string(),
        };
        let mut cursor = Cursor::Table(self.doc.as_table_mut());
        let segments = segments(path)?;
        for (k, seg) in segments.iter().enumerate() {
            let past_the_end = |len: usize| {
                let array: Vec<String> = segments[..=k]
                    .iter()
                    .enumerate()
                    .map(|(j, s)| match s.index {
                        Some(i) if j < k => format!("{}[{i}]", s.key),
                        _ => s.key.to_string(),
                    })
                    .collect();
                EditError::NoSuchIndex {
                    path: path.to_string(),
                    array: array.join("."),
                    index: seg.index.unwrap_or_default(),
                    len,
                }
            };
            // Step to the key (looking up never inserts).
            let step = match cursor {
                Cursor::Table(t) => enter(t.get_mut(seg.key).ok_or_else(missing)?, whole_line),
                Cursor::Item(Item::Table(t)) => {
                    enter(t.get_mut(seg.key).ok_or_else(missing)?, whole_line)
                }
                Cursor::Item(Item::Value(Value::InlineTable(t)))
                | Cursor::Value(Value::InlineTable(t)) => {
                    Step::Go(Cursor::Value(t.get_mut(seg.key).ok_or_else(missing)?))
                }
                _ => return Err(missing()),
            };
            cursor = match step {
                Step::Line(v) => return Ok(v),
                Step::Go(c) => c,
            };
            // And to its element.
            if let Some(n) = seg.index {
                cursor = match cursor {
                    Cursor::Item(Item::ArrayOfTables(tables)) => {
                        let len = tables.len();
                        Cursor::Table(tables.get_mut(n).ok_or_else(|| past_the_end(len))?)
                    }
                    Cursor::Item(Item::Value(Value::Array(values)))
                    | Cursor::Value(Value::Array(values)) => {
                        let len = values.len();
                        Cursor::Value(values.get_mut(n).ok_or_else(|| past_the_end(len))?)
                    }
                    _ => return Err(missing()),
                };
            }
        }
        match cursor {
            Cursor::Item(Item::Value(v)) | Cursor::Value(v) => Ok(v),
            _ => Err(EditError::NotANumber {
                path: path.to_string(),
            }),
        }
    }

    /// The number at `path`.
    pub fn number(&mut self, path: &str) -> Result<f64, EditError> {
        let not_a_number = || EditError::NotANumber {
            path: path.to_string(),
        };
        match self.value_mut(path, false)? {
            Value::Float(f) => Ok(*f.value()),
            Value::Integer(i) => Ok(*i.value() as f64),
            _ => Err(not_a_number()),
        }
    }

    /// The value at `path` as TOML text (`1.0`, `true`, `"healthy"`, `[7.0, 60.0]`).
    pub fn value_text(&mut self, path: &str) -> Result<String, EditError> {
        let mut value = self.value_mut(path, false)?.clone();
        value.decor_mut().clear();
        Ok(value.to_string())
    }

    /// Replaces the number at `path`, keeping the comments around it, or, with
    /// `comment`, replacing the comment that follows it on its line.
    pub fn set_number(
        &mut self,
        path: &str,
        value: f64,
        comment: Option<&str>,
    ) -> Result<(), EditError> {
        if !value.is_finite() {
            return Err(EditError::NotFinite {
                path: path.to_string(),
                value: value.to_string(),
            });
        }
        let target = self.value_mut(path, false)?;
        if !matches!(target, Value::Float(_) | Value::Integer(_)) {
            return Err(EditError::NotANumber {
                path: path.to_string(),
            });
        }
        let decor = target.decor().clone();
        *target = Value::from(value);
        *target.decor_mut() = decor;
        if let Some(c) = comment {
            self.set_comment(path, c)?;
        }
        Ok(())
    }

    /// Replaces the comment at the end of `path`'s line, lined up like the
    /// file's own comment where there was one.
    pub fn set_comment(&mut self, path: &str, comment: &str) -> Result<(), EditError> {
        let line = self.value_mut(path, true)?.decor_mut();
        let pad = line
            .suffix()
            .and_then(|s| s.as_str())
            .map(|s| s.len() - s.trim_start().len())
            .filter(|n| *n > 0)
            .unwrap_or(2);
        line.set_suffix(format!("{}# {}", " ".repeat(pad), one_line(comment)));
        Ok(())
    }

    /// Replaces the string at `path` (such as `scenario.name`), keeping the
    /// comments around it.
    pub fn set_string(&mut self, path: &str, value: &str) -> Result<(), EditError> {
        let target = self.value_mut(path, false)?;
        if !matches!(target, Value::String(_)) {
            return Err(EditError::NotAString {
                path: path.to_string(),
            });
        }
        let decor = target.decor().clone();
        *target = Value::from(value);
        *target.decor_mut() = decor;
        Ok(())
    }

    /// Replaces the value at `path` with `text` read as a TOML value (a
    /// number, boolean, string or array), keeping the comments around it; the
    /// new value must be of the same kind as the old.
    /// Where the old value is a string, a bare word is that string
    /// (`scenario.name=mine`), as well as a quoted one.
    pub fn set_value(&mut self, path: &str, text: &str) -> Result<(), EditError> {
        let target = self.value_mut(path, false)?;
        let value: Value = match text.trim().parse() {
            Ok(v @ Value::String(_)) => v,
            _ if matches!(target, Value::String(_)) => Value::from(text.trim()),
            Ok(v) => v,
            // Not TOML: no number, array or table, whatever the key takes.
            Err(_) => Value::from(text.trim()),
        };
        let kind = |v: &Value| match v {
            Value::Integer(_) | Value::Float(_) => "number",
            Value::String(_) => "string",
            Value::Boolean(_) => "boolean",
            Value::Array(_) => "array",
            Value::InlineTable(_) => "table",
            Value::Datetime(_) => "date",
        };
        if kind(target) != kind(&value) {
            return Err(EditError::WrongKind {
                path: path.to_string(),
                expected: kind(target),
                text: text.to_string(),
            });
        }
        let decor = target.decor().clone();
        *target = value;
        *target.decor_mut() = decor;
        Ok(())
    }

    /// Writes `key = text` (a TOML value, or a bare word as a string) where
    /// the file leaves a key out: the last step of `path` in the table the
    /// rest names, made where the file has no such table (an array of
    /// tables' element must be there). Whether the scenario has such a
    /// field is for loading to say.
    pub fn insert_value(&mut self, path: &str, text: &str) -> Result<(), EditError> {
        let missing = || EditError::NoSuchField {
            path: path.to_string(),
        };
        let segments = segments(path)?;
        let Some((last, parents)) = segments.split_last() else {
            return Err(missing());
        };
        if last.index.is_some() {
            return Err(missing());
        }
        let value: Value = text
            .trim()
            .parse()
            .unwrap_or_else(|_| Value::from(text.trim()));
        let mut table: &mut dyn toml_edit::TableLike = self.doc.as_table_mut();
        for segment in parents {
            if segment.index.is_none() && table.get(segment.key).is_none() {
                table.insert(segment.key, Item::Table(Table::new()));
            }
            let item = table.get_mut(segment.key).ok_or_else(missing)?;
            table = match segment.index {
                None => item.as_table_like_mut(),
                Some(i) => item
                    .as_array_of_tables_mut()
                    .and_then(|tables| tables.get_mut(i))
                    .map(|t| t as &mut dyn toml_edit::TableLike),
            }
            .ok_or_else(missing)?;
        }
        if table.contains_key(last.key) {
            return Err(missing());
        }
        table.insert(last.key, Item::Value(value));
        Ok(())
    }

    /// Puts comment lines at the top of the file, before its own.
    pub fn prepend_comment(&mut self, lines: &[String]) {
        let mut header: String = lines
            .iter()
            .map(|l| format!("# {}\n", one_line(l)))
            .collect();
        header = header.replace("# \n", "#\n");
        let table = self.doc.as_table_mut();
        // The file's leading comments belong to its first table's header.
        let first = table.iter().next().map(|(k, _)| k.to_string());
        let decor = match first {
            Some(k) => match table.get_mut(&k) {
                Some(Item::Table(t)) => t.decor_mut(),
                _ => table.decor_mut(),
            },
            None => table.decor_mut(),
        };
        let own = decor
            .prefix()
            .and_then(|p| p.as_str())
            .unwrap_or("")
            .to_string();
        decor.set_prefix(format!("{header}{own}"));
    }

    /// Makes condition `index`'s knee the healthy knee with `cut` removed.
    pub fn set_knee_cut(
        &mut self,
        index: usize,
        cut: crate::ligament::LigamentSet,
    ) -> Result<(), EditError> {
        let path = format!("conditions[{index}].knee");
        let target = self.value_mut(&path, false)?;
        let mut keys = toml_edit::Array::new();
        for l in cut.iter() {
            keys.push(l.key());
        }
        let mut table = toml_edit::InlineTable::new();
        table.insert("cut", Value::Array(keys));
        let decor = target.decor().clone();
        *target = Value::InlineTable(table);
        *target.decor_mut() = decor;
        Ok(())
    }

    /// The name of the file it was read from, for messages.
    pub fn file(&self) -> &str {
        &self.file
    }
}

impl std::fmt::Display for ScenarioDocument {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.doc)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "[plateau]\nslope-deg = 8.0   # published\n\n[condyle]\ncentre-mm = [5.6, -0.1]\n\n[[conditions]]\nname = \"a\"\nactivation = { compensate = { fraction = 0.5 } }\n\n[[conditions]]\nname = \"b\"\nactivation = { constant = 1 }\n";

    #[test]
    fn numbers_are_found_by_path() {
        let mut d = ScenarioDocument::parse("t.toml", TEXT).unwrap();
        assert_eq!(d.number("plateau.slope-deg").unwrap(), 8.0);
        assert_eq!(d.number("condyle.centre-mm[1]").unwrap(), -0.1);
        assert_eq!(
            d.number("conditions[0].activation.compensate.fraction")
                .unwrap(),
            0.5
        );
        assert_eq!(d.number("conditions[1].activation.constant").unwrap(), 1.0);
        let e = d.number("conditions[2].activation.constant").unwrap_err();
        assert_eq!(
            e.to_string(),
            "`conditions[2].activation.constant`: no element [2]: `conditions` has 2 elements (indices 0 to 1)"
        );
        let r = d.number("plateau.width");
        assert!(matches!(r, Err(EditError::NoSuchField { .. })), "{r:?}");
        assert!(matches!(
            d.number("conditions[0].name"),
            Err(EditError::NotANumber { .. })
        ));
        assert!(matches!(
            d.number("plateau..x"),
            Err(EditError::BadPath { .. })
        ));
        assert!(matches!(
            d.number("condyle.centre-mm[x]"),
            Err(EditError::BadPath { .. })
        ));
    }

    #[test]
    fn an_index_past_an_array_names_the_array_and_its_length() {
        let mut d = ScenarioDocument::parse("t.toml", TEXT).unwrap();
        for path in ["condyle.centre-mm[2]", "condyle.centre-mm[3]"] {
            let e = d.number(path).unwrap_err();
            assert!(matches!(e, EditError::NoSuchIndex { len: 2, .. }), "{e:?}");
            assert!(
                e.to_string()
                    .ends_with("`condyle.centre-mm` has 2 elements (indices 0 to 1)"),
                "{e}"
            );
            assert!(d.set_number(path, 1.0, None).is_err());
        }
        let e = d
            .number("conditions[1].activation.constant[0]")
            .unwrap_err();
        assert!(matches!(e, EditError::NoSuchField { .. }), "{e:?}");
    }

    #[test]
    fn edits_keep_everything_else() {
        let mut d = ScenarioDocument::parse("t.toml", TEXT).unwrap();
        assert_eq!(
            d.to_string(),
            TEXT,
            "an unedited document is the file itself"
        );
        d.set_number("plateau.slope-deg", 6.5, None).unwrap();
        d.set_number("condyle.centre-mm[0]", 7.25, None).unwrap();
        d.set_number(
            "conditions[0].activation.compensate.fraction",
            0.75,
            Some("edited"),
        )
        .unwrap();
        let text = d.to_string();
        assert!(text.contains("slope-deg = 6.5   # published\n"), "{text}");
        assert!(text.contains("centre-mm = [7.25, -0.1]"), "{text}");
        assert!(
            text.contains("activation = { compensate = { fraction = 0.75 } }  # edited\n"),
            "{text}"
        );
        // And the edited file still reads.
        let mut again = ScenarioDocument::parse("t.toml", &text).unwrap();
        assert_eq!(
            again
                .number("conditions[0].activation.compensate.fraction")
                .unwrap(),
            0.75
        );
        assert!(d.set_number("plateau.slope-deg", f64::NAN, None).is_err());
        assert!(d.set_number("conditions[0].name", 1.0, None).is_err());
    }
}
