//! Reading a gait file's table: the header found past the `#` comments,
//! columns by name, and each cell a finite number within its column's
//! plausible range, located by file, line and column.

use csv::StringRecord;

use super::ranges::ColumnRange;
use crate::error::{InputError, Location};

/// A gait file's header: its columns and where it stands.
pub struct Header<'a> {
    pub file: &'a str,
    pub names: StringRecord,
    /// The 1-based line of the header.
    pub line: usize,
}

impl Header<'_> {
    /// The position of a column, by name.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|h| h == name)
    }

    /// No label on two columns: which one is meant cannot be told.
    fn labels_are_unique(&self) -> Result<(), InputError> {
        let mut first = std::collections::HashMap::new();
        for (j, name) in self.names.iter().enumerate() {
            if name.is_empty() {
                continue;
            }
            if let Some(&i) = first.get(name) {
                return Err(InputError::new(
                    Location {
                        column: Some(i + 1),
                        ..self.location()
                    },
                    Some(name),
                    format!(
                        "this label is on two columns ({} and {}); rename one",
                        i + 1,
                        j + 1
                    ),
                ));
            }
            first.insert(name, j);
        }
        Ok(())
    }

    pub fn location(&self) -> Location {
        Location {
            file: self.file.to_string(),
            line: Some(self.line),
            column: None,
        }
    }

    /// The position of a column the format requires.
    pub fn require(&self, name: &str, what: &str) -> Result<usize, InputError> {
        self.find(name).ok_or_else(|| {
            InputError::new(
                self.location(),
                Some(name),
                format!("missing column: expected a column `{name}` ({what}) in the header"),
            )
        })
    }

    /// Columns that come all together or not at all: their positions, or
    /// `None` where the header has none of them.
    pub fn all_or_none(
        &self,
        columns: &[(&str, &str)],
        needed_for: &str,
    ) -> Result<Option<Vec<usize>>, InputError> {
        let found: Vec<Option<usize>> = columns.iter().map(|(n, _)| self.find(n)).collect();
        if found.iter().all(Option::is_none) {
            return Ok(None);
        }
        match found.iter().position(Option::is_none) {
            None => Ok(Some(found.into_iter().flatten().collect())),
            Some(missing) => {
                let given = columns[found.iter().position(Option::is_some).unwrap_or(0)].0;
                let (name, what) = columns[missing];
                Err(InputError::new(
                    self.location(),
                    Some(name),
                    format!(
                        "missing column: the header has `{given}` but no `{name}` ({what}); \
                         {needed_for} needs all of {}, or none",
                        columns
                            .iter()
                            .map(|(n, _)| format!("`{n}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                ))
            }
        }
    }

    /// The number in a record's cell: finite, and within the column's
    /// plausible range where it has one.
    pub fn cell(
        &self,
        record: &StringRecord,
        line: usize,
        index: usize,
    ) -> Result<f64, InputError> {
        let raw = record.get(index).unwrap_or("");
        let name = &self.names[index];
        // Made only for an error: a cell is read for every sample.
        let error = |message: String| {
            let location = Location {
                file: self.file.to_string(),
                line: Some(line),
                column: Some(index + 1),
            };
            InputError::new(location, Some(name), message)
        };
        let value: f64 = raw.parse().map_err(|_| {
            error(format!(
                "expected a number, found {}",
                crate::error::quoted(raw)
            ))
        })?;
        if !value.is_finite() {
            return Err(error(format!(
                "expected a finite number, found {}",
                crate::error::quoted(raw)
            )));
        }
        if let Some(range) = ColumnRange::of(name) {
            range.check(value, raw).map_err(error)?;
        }
        Ok(value)
    }
}

/// A reader of a gait file's text and its header.
pub fn open<'a>(
    file: &'a str,
    text: &'a str,
) -> Result<(csv::Reader<&'a [u8]>, Header<'a>), InputError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let names = reader.headers().map_err(|e| csv_error(file, &e))?.clone();
    // The header is the first line that is not a comment.
    let line = text
        .lines()
        .position(|l| !l.trim_start().starts_with('#'))
        .map_or(1, |i| i + 1);
    let header = Header { file, names, line };
    header.labels_are_unique()?;
    Ok((reader, header))
}

/// The 1-based line of a record.
pub fn line_of(record: &StringRecord) -> usize {
    record.position().map_or(0, |p| p.line() as usize)
}

pub fn csv_error(file: &str, e: &csv::Error) -> InputError {
    let line = e.position().map(|p| p.line() as usize);
    let message = match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => {
            format!("expected {expected_len} fields like the header, found {len}")
        }
        csv::ErrorKind::Utf8 { .. } => "the file is not valid UTF-8".to_string(),
        _ => e.to_string(),
    };
    InputError::new(
        Location {
            file: file.to_string(),
            line,
            column: None,
        },
        None,
        message,
    )
}
