//! Numbers and tables as kneesim writes them for people and files: the
//! shortest text that reads back as the same number, a number rounded to
//! significant digits, fixed decimals, a number in a message, and rows of
//! cells as aligned columns. The lowest floor: it uses nothing of the crate.

use std::fmt::Write as _;

/// Rows of cells as aligned columns: the first `left` left-aligned, the rest
/// right-aligned, two spaces apart, trailing spaces trimmed.
pub fn aligned_with(rows: &[Vec<String>], left: usize) -> String {
    let Some(first) = rows.first() else {
        return String::new();
    };
    let width = |i: usize| {
        rows.iter()
            .map(|r| r.get(i).map_or(0, |c| c.chars().count()))
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..first.len()).map(width).collect();
    let mut out = String::new();
    for row in rows {
        let mut line = String::new();
        for (i, cell) in row.iter().enumerate() {
            let gap = if i == 0 { "" } else { "  " };
            if i < left {
                let _ = write!(line, "{gap}{cell:<w$}", w = widths[i]);
            } else {
                let _ = write!(line, "{gap}{cell:>w$}", w = widths[i]);
            }
        }
        out += line.trim_end();
        out.push('\n');
    }
    out
}

/// Rows of cells as aligned columns (the first left-aligned, the rest right).
pub fn aligned(rows: &[Vec<String>]) -> String {
    aligned_with(rows, 1)
}

/// The shortest text that reads back as the same number, in exponent form
/// when very small or large (so residuals stay readable).
pub fn format_number(v: f64) -> String {
    format!("{v:?}")
}

/// `v` rounded to `digits` significant digits (at least 1), through its
/// decimal form: what undoes the last-bit noise of `start + k · step`, or
/// shortens a suggested value, without touching a number a person would type.
/// Never returns `-0.0`.
pub fn round_significant(v: f64, digits: usize) -> f64 {
    let t: f64 = format!("{v:.*e}", digits.max(1) - 1).parse().unwrap_or(v);
    if t == 0.0 { 0.0 } else { t }
}

/// `v` with `decimals` decimals; a value that rounds to zero has no sign.
pub fn fixed(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// A number as a message shows it: in exponent form where the decimal one
/// would be long (`1e300`, not three hundred digits).
pub fn shown(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-6..1e16).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A reading as a panel shows it: counts and large values whole, small ones
/// to two decimals.
pub fn compact(v: f64) -> String {
    let decimals = if v.fract() == 0.0 || v.abs() >= 10.0 {
        0
    } else {
        2
    };
    fixed(v, decimals)
}

/// `text` with its control characters escaped, on one line (a path with a
/// newline must not end a comment line).
pub fn one_line(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_to_significant_digits() {
        assert_eq!(round_significant(0.1 + 0.2, 12), 0.3);
        assert_eq!(round_significant(1234.5678, 6), 1234.57);
        assert_eq!(round_significant(-0.0, 3).to_bits(), 0.0f64.to_bits());
        assert_eq!(round_significant(7.4, 0), 7.0);
    }

    #[test]
    fn fixed_and_compact_readings_have_no_negative_zero() {
        assert_eq!(fixed(-0.001, 2), "0.00");
        assert_eq!(compact(3.0), "3");
        assert_eq!(compact(12.345), "12");
        assert_eq!(compact(0.456), "0.46");
    }
}
