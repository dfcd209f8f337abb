//! Errors in user input (scenario and gait files), located as precisely as the
//! input allows.

use std::fmt;

/// Where in an input file something went wrong.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Location {
    pub file: String,
    /// 1-based line, where known.
    pub line: Option<usize>,
    /// 1-based column, where known.
    pub column: Option<usize>,
}

impl Location {
    pub fn file(file: &str) -> Self {
        Self {
            file: file.to_string(),
            ..Self::default()
        }
    }

    /// The location of byte `offset` of `text`.
    pub fn at_offset(file: &str, text: &str, offset: usize) -> Self {
        let offset = char_boundary_at_or_before(text, offset);
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Self {
            file: file.to_string(),
            line: Some(line),
            column: Some(column),
        }
    }
}

/// The largest char boundary of `text` at or before `offset`.
pub fn char_boundary_at_or_before(text: &str, offset: usize) -> usize {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(column) = self.column {
                write!(f, ":{column}")?;
            }
        }
        Ok(())
    }
}

/// A problem with an input file: where, which field, and what was expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{location}: {}{message}", field.as_ref().map(|f| format!("`{f}`: ")).unwrap_or_default())]
pub struct InputError {
    pub location: Location,
    /// The dotted key or column name, where one is at fault.
    pub field: Option<String>,
    pub message: String,
}

impl InputError {
    pub fn new(location: Location, field: Option<&str>, message: impl Into<String>) -> Self {
        Self {
            location,
            field: field.map(str::to_string),
            message: message.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let text = "a = 1\nbb = 2\n";
        let loc = Location::at_offset("x.toml", text, 11);
        assert_eq!((loc.line, loc.column), (Some(2), Some(6)));
        assert_eq!(loc.to_string(), "x.toml:2:6");
        assert_eq!(Location::at_offset("x", text, 0).to_string(), "x:1:1");
        // An offset inside a character falls back to its start.
        assert_eq!(Location::at_offset("x", "é = 1", 1).to_string(), "x:1:1");
    }

    #[test]
    fn message_names_the_field() {
        let e = InputError::new(
            Location::file("s.toml"),
            Some("patella.height-mm"),
            "must be positive",
        );
        assert_eq!(
            e.to_string(),
            "s.toml: `patella.height-mm`: must be positive"
        );
    }
}
