//! Checking input files (scenarios, calibration targets, claims): reading TOML
//! with every error located at its file, line, column and dotted field, and
//! the rules a value must meet, with a hint where a value is far outside its
//! plausible range (a length in metres, a stiffness in N/m).

use std::ops::Range;

use serde::de::DeserializeOwned;
use toml::Spanned;

use crate::error::{InputError, Location, char_boundary_at_or_before};
use crate::format::shown;
use crate::geometry::Vec2;

/// A number as read, with where it was written.
pub type Num = Spanned<f64>;
/// A 2D point `[x, y]` as read.
pub type Point = Spanned<Pair<Xy>>;
/// Bounds `[min, max]` as read.
pub type Bounds = Spanned<Pair<MinMax>>;
/// A window of the cycle `[start, end]` (% of cycle) as read.
pub type Window = Spanned<Pair<StartEnd>>;

/// What the two numbers of a [`Pair`] are, for its message.
pub trait PairKind {
    /// As a message shows them: `[x, y]`.
    const NAMES: &'static str;
}

/// The two numbers are a point's coordinates.
pub struct Xy;
/// The two numbers are bounds.
pub struct MinMax;
/// The two numbers are a window's start and end.
pub struct StartEnd;

impl PairKind for Xy {
    const NAMES: &'static str = "[x, y]";
}
impl PairKind for MinMax {
    const NAMES: &'static str = "[min, max]";
}
impl PairKind for StartEnd {
    const NAMES: &'static str = "[start, end]";
}

/// An array of exactly two numbers: a third is an error, not ignored.
pub struct Pair<K> {
    pub values: [f64; 2],
    kind: std::marker::PhantomData<K>,
}

impl<K> Pair<K> {
    pub fn get(&self) -> [f64; 2] {
        self.values
    }
}

impl<'de, K: PairKind> serde::Deserialize<'de> for Pair<K> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit<K>(std::marker::PhantomData<K>);
        impl<'de, K: PairKind> serde::de::Visitor<'de> for Visit<K> {
            type Value = Pair<K>;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "an array of 2 numbers {}", K::NAMES)
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<Pair<K>, A::Error> {
                let mut values = Vec::new();
                while let Some(v) = seq.next_element::<f64>()? {
                    values.push(v);
                }
                match values[..] {
                    [a, b] => Ok(Pair {
                        values: [a, b],
                        kind: std::marker::PhantomData,
                    }),
                    _ => Err(serde::de::Error::custom(format!(
                        "expected 2 numbers {}, found {}",
                        K::NAMES,
                        match values.len() {
                            0 => "none".to_string(),
                            n => n.to_string(),
                        }
                    ))),
                }
            }
        }
        d.deserialize_seq(Visit(std::marker::PhantomData))
    }
}

/// What a value must be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    Finite,
    Positive,
    NonNegative,
    /// Inclusive.
    Within(f64, f64),
    /// Strictly inside.
    Between(f64, f64),
}

impl Rule {
    pub fn check(self, v: f64) -> Result<(), String> {
        let ok = v.is_finite()
            && match self {
                Rule::Finite => true,
                Rule::Positive => v > 0.0,
                Rule::NonNegative => v >= 0.0,
                Rule::Within(lo, hi) => (lo..=hi).contains(&v),
                Rule::Between(lo, hi) => v > lo && v < hi,
            };
        if ok {
            return Ok(());
        }
        let expected = match self {
            Rule::Finite => "a finite number".to_string(),
            Rule::Positive => "a finite number > 0".to_string(),
            Rule::NonNegative => "a finite number ≥ 0".to_string(),
            Rule::Within(lo, hi) => format!("a number from {lo} to {hi}"),
            Rule::Between(lo, hi) => format!("a number strictly between {lo} and {hi}"),
        };
        Err(format!("expected {expected}, found {}", shown(v)))
    }
}

/// The range a valid value is expected in for a real knee: a value far
/// outside it is almost always a unit slip, and would only give a study of
/// infeasible samples, so it is refused before any solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plausible {
    pub min: f64,
    pub max: f64,
    /// The unit the key is in (`mm`, `N/mm`, `N`, `kg`, `kg·m²`).
    pub unit: &'static str,
    /// What the value is, for the message (`a length`, `a stiffness`).
    pub what: &'static str,
}

impl Plausible {
    pub const fn new(min: f64, max: f64, unit: &'static str, what: &'static str) -> Self {
        Self {
            min,
            max,
            unit,
            what,
        }
    }

    /// `Err` with the range and a hint where `v` is outside.
    pub fn check(&self, v: f64) -> Result<(), String> {
        if (self.min..=self.max).contains(&v) {
            return Ok(());
        }
        let mut message = format!(
            "{} {} is far outside the plausible range of {} here, {} to {} {}",
            shown(v),
            self.unit,
            self.what,
            self.min,
            self.max,
            self.unit
        );
        if let Some(hint) = self.hint(v) {
            message.push_str("; ");
            message.push_str(&hint);
        }
        Err(message)
    }

    /// A likely unit slip: the value scaled by a common factor lands in range.
    fn hint(&self, v: f64) -> Option<String> {
        let slips: &[(f64, &str)] = match self.unit {
            "mm" => &[(1000.0, "metres"), (10.0, "centimetres")],
            "N/mm" => &[(1e-3, "N/m"), (1e3, "kN/mm")],
            "N/mm²" => &[(1e-6, "N/m²")],
            "N" => &[(1e3, "kN")],
            "kg" => &[(1e-3, "grams")],
            "kg·m²" => &[(1e-6, "kg·mm²"), (1e-4, "kg·cm²")],
            _ => &[],
        };
        slips.iter().find_map(|&(factor, unit)| {
            let scaled = v * factor;
            (self.min..=self.max).contains(&scaled).then(|| {
                format!(
                    "is it in {unit}? the key is in {}, so write {}",
                    self.unit,
                    crate::format::format_number(crate::format::round_significant(scaled, 6))
                )
            })
        })
    }
}

/// Reads an input file: its name for messages and its text; an error names
/// the file and what it was to hold (`the targets`, `the claims`).
pub fn read_input(path: &std::path::Path, what: &str) -> Result<(String, String), InputError> {
    let file = path.display().to_string();
    match std::fs::read_to_string(path) {
        Ok(text) => Ok((file, text)),
        Err(e) => Err(InputError::new(
            Location::file(&file),
            None,
            format!("cannot read {what}: {e}"),
        )),
    }
}

/// `text` without the byte-order mark some editors and spreadsheets put at
/// a UTF-8 file's start (it would otherwise be read as part of the first
/// column's name). TOML files need none of this: the TOML parser skips the
/// mark and counts its spans from the file's first byte.
pub fn without_byte_order_mark(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Reads TOML into `T`, locating a syntax or type error at its line and
/// column and naming its dotted field; type errors speak of numbers, tables
/// and arrays, not of Rust types.
pub fn parse_toml<T: DeserializeOwned>(file: &str, text: &str) -> Result<T, InputError> {
    toml::from_str(text).map_err(|e| {
        let mut message = humanise(e.message().trim_end());
        match e.span() {
            // A field missing from the file as a whole: one of its tables.
            Some(span)
                if span.start == 0
                    && (span.end == 0 || span.end >= text.trim_end().len())
                    && message.starts_with("missing field `") =>
            {
                let name = message["missing field `".len()..]
                    .split('`')
                    .next()
                    .unwrap_or_default();
                InputError::new(
                    Location {
                        file: file.to_string(),
                        line: Some(1),
                        column: None,
                    },
                    Some(name),
                    missing_table(name),
                )
            }
            Some(span) => {
                // A date or time reads as a table; say which it is.
                let written = text.get(span.start..).unwrap_or_default();
                if message.ends_with("found a table")
                    && written.starts_with(|c: char| c.is_ascii_digit())
                {
                    message = message.replace("found a table", "found a date or time");
                }
                InputError::new(
                    Location::at_offset(file, text, span.start),
                    field_at(text, span.start, &message).as_deref(),
                    message,
                )
            }
            None => InputError::new(Location::file(file), None, message),
        }
    })
}

/// The message for a table missing from a file: the arrays of tables of the
/// project's files are `[[conditions]]`, `[[target]]` and `[[claim]]`.
fn missing_table(name: &str) -> String {
    if matches!(name, "conditions" | "target" | "claim") {
        format!("the file has no [[{name}]] entry: it needs at least one")
    } else {
        format!("the file has no [{name}] table: it needs one")
    }
}

/// serde's `invalid type: string "34", expected f64` as a person reads it:
/// `expected a number, found the string "34"`.
pub(crate) fn humanise(message: &str) -> String {
    let Some(rest) = message.strip_prefix("invalid type: ") else {
        return message.to_string();
    };
    let Some((found, expected)) = rest.split_once(", expected ") else {
        return message.to_string();
    };
    let expected = match expected {
        "f64" | "i64" | "f32" => "a number".to_string(),
        "u64" | "usize" => "a whole number ≥ 0".to_string(),
        "a boolean" => "true or false".to_string(),
        "a sequence" => "an array".to_string(),
        e if e.starts_with("struct ") || e == "a map" => "a table".to_string(),
        e if e.starts_with("an array of length") || e.starts_with("an array of 2") => e.to_string(),
        e => e.replace("f64", "number"),
    };
    let found = if let Some(v) = found.strip_prefix("string ") {
        format!("the string {v}")
    } else if let Some(v) = found.strip_prefix("integer ") {
        let v = v.trim_matches('`');
        match v.strip_suffix("` as i128") {
            // A whole number beyond 64 bits, which TOML cannot hold.
            Some(digits) => format!(
                "{digits}, a whole number too large to read (TOML whole numbers stop at \
                 ±9223372036854775807); write a number this large with an exponent, such as {}",
                digits.parse::<f64>().map_or("1e30".to_string(), |v| shown(
                    crate::format::round_significant(v, 3)
                ))
            ),
            None => format!("the number {v}"),
        }
    } else if let Some(v) = found.strip_prefix("floating point ") {
        format!("the number {}", v.trim_matches('`'))
    } else if let Some(v) = found.strip_prefix("boolean ") {
        v.trim_matches('`').to_string()
    } else {
        match found {
            "sequence" => "an array".to_string(),
            "map" => "a table".to_string(),
            other => other.to_string(),
        }
    };
    format!("expected {expected}, found {found}")
}

/// The dotted name of the key at byte `offset` of a TOML text, for the errors
/// the TOML reader reports by position only: the last table header before it
/// (with its index, for an array of tables: `conditions[2]`), and the key on
/// its line (or, for a missing field, the key the message names).
pub fn field_at(text: &str, offset: usize, message: &str) -> Option<String> {
    let before = &text[..char_boundary_at_or_before(text, offset)];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[line_start..]
        .find('\n')
        .map_or(text.len(), |i| line_start + i);
    let line = text[line_start..line_end].trim();
    // The header in force at the offset, and the text that leads to it.
    let (header, upto) = if line.starts_with('[') {
        (Some(line), &text[..line_end])
    } else {
        let header = before[..line_start]
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('['));
        (header, before)
    };
    let table = header.and_then(|h| table_name(h, upto));
    let key = match message.strip_prefix("missing field `") {
        Some(rest) => rest.split('`').next().map(str::to_string),
        None if !line.starts_with('[') => line.split('=').next().map(|k| k.trim().to_string()),
        None => None,
    };
    match (table, key) {
        (Some(t), Some(k)) if !k.is_empty() => Some(format!("{t}.{k}")),
        (Some(t), _) => Some(t),
        (None, Some(k)) if !k.is_empty() => Some(k),
        _ => None,
    }
}

/// A header's table name; for an array of tables, with the index of this
/// entry among those in `upto` (the text up to and including the header).
fn table_name(header: &str, upto: &str) -> Option<String> {
    if let Some(inner) = header.strip_prefix("[[") {
        let name = inner.split("]]").next()?.trim();
        let index = upto
            .lines()
            .filter(|l| {
                l.trim()
                    .strip_prefix("[[")
                    .and_then(|r| r.split("]]").next())
                    .is_some_and(|n| n.trim() == name)
            })
            .count()
            .checked_sub(1)?;
        return Some(format!("{name}[{index}]"));
    }
    header
        .trim_start_matches('[')
        .split(']')
        .next()
        .map(|t| t.trim().to_string())
}

/// Checks values against their rules, locating failures in the source text.
#[derive(Debug, Clone, Copy)]
pub struct Checker<'a> {
    pub file: &'a str,
    pub text: &'a str,
}

impl<'a> Checker<'a> {
    pub fn new(file: &'a str, text: &'a str) -> Self {
        Self { file, text }
    }

    /// An error at `span`, naming `field`.
    pub fn error(&self, span: Range<usize>, field: &str, message: impl Into<String>) -> InputError {
        InputError::new(self.location(span), Some(field), message)
    }

    /// An error about the file as a whole, or a field it lacks.
    pub fn file_error(&self, field: Option<&str>, message: impl Into<String>) -> InputError {
        InputError::new(Location::file(self.file), field, message)
    }

    pub fn location(&self, span: Range<usize>) -> Location {
        Location::at_offset(self.file, self.text, span.start)
    }

    /// A number that meets `rule`.
    pub fn num(&self, v: &Num, field: &str, rule: Rule) -> Result<f64, InputError> {
        let value = *v.get_ref();
        rule.check(value)
            .map_err(|m| self.error(v.span(), field, m))?;
        Ok(value)
    }

    /// A number that meets `rule` and lies in the plausible range.
    pub fn plausible(
        &self,
        v: &Num,
        field: &str,
        rule: Rule,
        plausible: Plausible,
    ) -> Result<f64, InputError> {
        let value = self.num(v, field, rule)?;
        plausible
            .check(value)
            .map_err(|m| self.error(v.span(), field, m))?;
        Ok(value)
    }

    /// An optional number that meets `rule` where it is given.
    pub fn optional(
        &self,
        v: Option<&Num>,
        field: &str,
        rule: Rule,
    ) -> Result<Option<f64>, InputError> {
        v.map(|v| self.num(v, field, rule)).transpose()
    }

    /// A point whose coordinates are finite and plausible.
    pub fn point(&self, v: &Point, field: &str, plausible: Plausible) -> Result<Vec2, InputError> {
        let [x, y] = v.get_ref().get();
        for c in [x, y] {
            Rule::Finite
                .check(c)
                .and_then(|()| plausible.check(c))
                .map_err(|m| self.error(v.span(), field, m))?;
        }
        Ok(Vec2::new(x, y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A TOML file saved with a byte-order mark: its errors name the same
    /// line and column as without it.
    #[test]
    fn a_byte_order_mark_does_not_move_locations() {
        #[derive(serde::Deserialize)]
        struct Two {
            #[allow(dead_code)]
            a: f64,
            b: toml::Spanned<f64>,
        }
        let text = "\u{feff}a = 1\nb = 2\n";
        let two: Two = parse_toml("f.toml", text).unwrap();
        let at = Checker::new("f.toml", text).location(two.b.span());
        assert_eq!((at.line, at.column), (Some(2), Some(5)));
    }

    #[test]
    fn type_errors_speak_of_numbers() {
        assert_eq!(
            humanise("invalid type: string \"34\", expected f64"),
            "expected a number, found the string \"34\""
        );
        assert_eq!(
            humanise("invalid type: string \"yes\", expected a boolean"),
            "expected true or false, found the string \"yes\""
        );
        assert_eq!(
            humanise("invalid type: integer `3`, expected struct RawPatella"),
            "expected a table, found the number 3"
        );
        assert_eq!(humanise("unknown field `x`"), "unknown field `x`");
    }

    #[derive(serde::Deserialize)]
    #[allow(dead_code)]
    struct Doc {
        meta: Meta,
        #[serde(default)]
        claim: Vec<Meta>,
    }

    #[derive(serde::Deserialize)]
    #[allow(dead_code)]
    struct Meta {
        at: Option<Point>,
        n: Option<f64>,
    }

    fn refused(text: &str) -> InputError {
        match parse_toml::<Doc>("d.toml", text) {
            Ok(_) => panic!("{text:?} read"),
            Err(e) => e,
        }
    }

    #[test]
    fn pairs_have_exactly_two_numbers() {
        for (text, found) in [
            ("[meta]\nat = [1, 2, 3]\n", "found 3"),
            ("[meta]\nat = [1]\n", "found 1"),
            ("[meta]\nat = []\n", "found none"),
        ] {
            let e = refused(text);
            assert_eq!(
                e.to_string(),
                format!("d.toml:2:6: `meta.at`: expected 2 numbers [x, y], {found}")
            );
        }
        let doc: Doc = parse_toml("d.toml", "[meta]\nat = [1, 2.5]\n").unwrap();
        assert_eq!(doc.meta.at.unwrap().get_ref().get(), [1.0, 2.5]);
    }

    #[test]
    fn a_missing_table_a_huge_whole_number_and_a_date_are_named() {
        let e = refused("[[claim]]\nn = 1\n");
        assert_eq!(
            e.to_string(),
            "d.toml:1: `meta`: the file has no [meta] table: it needs one"
        );
        let e = refused("");
        assert_eq!(
            e.to_string(),
            "d.toml:1: `meta`: the file has no [meta] table: it needs one"
        );
        let e = refused("[meta]\nn = -99999999999999999999999\n");
        assert!(
            e.message.starts_with("expected a number, found -99999999999999999999999, a whole number too large to read")
                && e.message.ends_with("such as -1e23"),
            "{e}"
        );
        let e = refused("[meta]\nn = 1979-05-27\n");
        assert_eq!(e.message, "expected a number, found a date or time");
    }

    #[test]
    fn long_numbers_are_shown_with_an_exponent() {
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(-2.5e-9), "-2.5e-9");
        assert_eq!(shown(34.5), "34.5");
        assert_eq!(shown(0.0), "0");
        assert_eq!(
            Rule::Positive.check(-1e300).unwrap_err(),
            "expected a finite number > 0, found -1e300"
        );
    }

    #[test]
    fn fields_in_arrays_of_tables_carry_their_index() {
        let text = "[a]\nx = 1\n\n[[c]]\nname = \"p\"\n\n[[c]]\nname = \"q\"\nknee = 3\n";
        let at = text.find("knee").unwrap();
        assert_eq!(field_at(text, at, "invalid").as_deref(), Some("c[1].knee"));
        let at = text.find("x = 1").unwrap();
        assert_eq!(field_at(text, at, "invalid").as_deref(), Some("a.x"));
        let at = text.find("name = \"p\"").unwrap();
        assert_eq!(field_at(text, at, "invalid").as_deref(), Some("c[0].name"));
    }

    #[test]
    fn implausible_values_get_a_hint() {
        let length = Plausible::new(10.0, 80.0, "mm", "a patella's height");
        let m = length.check(0.034).unwrap_err();
        assert!(m.contains("10 to 80 mm"), "{m}");
        assert!(
            m.contains("is it in metres? the key is in mm, so write 34"),
            "{m}"
        );
        let stiffness = Plausible::new(1.0, 2000.0, "N/mm", "a ligament's stiffness");
        let m = stiffness.check(83150.0).unwrap_err();
        assert!(m.contains("is it in N/m?"), "{m}");
        assert!(m.contains("write 83.15"), "{m}");
        assert!(length.check(34.0).is_ok());
        let m = length.check(500.0).unwrap_err();
        assert!(!m.contains("is it in"), "no slip explains it: {m}");
    }
}
