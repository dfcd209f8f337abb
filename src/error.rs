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

/// Most characters of the input an error quotes: a cell or key beyond it is
/// cut, with its length said, so that a message stays a message.
pub const MOST_QUOTED_CHARS: usize = 80;

/// The first [`MOST_QUOTED_CHARS`] characters of `text` and its length in
/// characters, where it is longer than that; `None` where it is not.
fn long(text: &str) -> Option<(String, usize)> {
    let length = text.chars().count();
    (length > MOST_QUOTED_CHARS).then(|| (text.chars().take(MOST_QUOTED_CHARS).collect(), length))
}

/// `text` as an error quotes it: in quotes and escaped (`{:?}`), cut after
/// [`MOST_QUOTED_CHARS`] characters with its whole length said.
pub fn quoted(text: &str) -> String {
    match long(text) {
        None => format!("{text:?}"),
        Some((head, length)) => format!("{head:?}… ({length} characters)"),
    }
}

/// `text` as written, cut like [`quoted`] (for a command line's argument).
pub fn cut(text: &str) -> String {
    match long(text) {
        None => text.to_string(),
        Some((head, length)) => format!("{head}… ({length} characters)"),
    }
}

/// `text` between `mark`s (a backtick, a double quote), cut like [`quoted`].
fn marked(mark: &str, text: &str) -> String {
    match long(text) {
        None => format!("{mark}{text}{mark}"),
        Some((head, length)) => format!("{mark}{head}…{mark} ({length} characters)"),
    }
}

/// A problem with an input file: where, which field, and what was expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{location}: {}{message}", field.as_deref().map(|f| format!("{}: ", marked("`", f))).unwrap_or_default())]
pub struct InputError {
    pub location: Location,
    /// The dotted key or column name, where one is at fault.
    pub field: Option<String>,
    pub message: String,
}

impl InputError {
    /// A located error; a name in backticks in `message` longer than
    /// [`MOST_QUOTED_CHARS`] is cut (an unknown key of 5000 characters, as
    /// a parser quotes it).
    pub fn new(location: Location, field: Option<&str>, message: impl Into<String>) -> Self {
        Self {
            location,
            field: field.map(str::to_string),
            message: cut_long_names(&message.into()),
        }
    }
}

/// `message` with every name in backticks and every text in double quotes
/// over [`MOST_QUOTED_CHARS`] characters cut, its length said.
fn cut_long_names(message: &str) -> String {
    let mut out = String::new();
    let mut rest = message;
    while let Some(open) = rest.find(['`', '"']) {
        let quote = &rest[open..=open];
        let after = &rest[open + 1..];
        // The closing mark: for a double quote, one not escaped.
        let close = after.char_indices().find(|&(i, c)| {
            c.to_string() == quote && !(quote == "\"" && after[..i].ends_with('\\'))
        });
        let Some((close, _)) = close else {
            break;
        };
        let inside = &after[..close];
        out += &rest[..open];
        // A quote already cut (by `quoted`) ends with "…" and says its length.
        if inside.ends_with('…') {
            out += &format!("{quote}{inside}{quote}");
        } else {
            out += &marked(quote, inside);
        }
        rest = &after[close + 1..];
    }
    out + rest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_quote_is_cut_and_its_length_said() {
        assert_eq!(quoted("n/a"), "\"n/a\"");
        let cell = "x".repeat(5_000_000);
        let q = quoted(&cell);
        assert!(
            q.len() < 120 && q.ends_with("… (5000000 characters)"),
            "{q}"
        );
        let path = vec!["a"; 100_000].join(".");
        let e = InputError::new(Location::file("s.toml"), Some(&path), "unknown field");
        let shown = e.to_string();
        assert!(shown.len() < 200, "{shown}");
        assert!(
            shown.contains("(199999 characters): unknown field"),
            "{shown}"
        );
        let key = "k".repeat(5000);
        let e = InputError::new(
            Location::file("s.toml"),
            None,
            format!("unknown field `{key}`, expected `a` or `b`"),
        );
        assert!(e.to_string().len() < 200, "{e}");
        assert!(
            e.message
                .ends_with("…` (5000 characters), expected `a` or `b`"),
            "{e}"
        );
    }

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
