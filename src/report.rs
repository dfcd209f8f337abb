//! Per-sample results as rows of the output catalogue's columns (docs/model.md
//! §7), written as CSV or JSON. Undefined values (an infeasible sample's
//! forces) are empty cells in CSV and `null` in JSON, never NaN.

use std::fmt::Write as _;
use std::io::Write;

use serde_json::{Map, Value};

use crate::outputs::{Units, in_units, present};
use crate::solver::SampleSolution;

/// Writes the samples as CSV: a header row of the outputs they have (the
/// catalogue's, docs/model.md §7), then one row per sample.
pub fn write_csv(out: impl Write, samples: &[SampleSolution]) -> std::io::Result<()> {
    write_csv_in(out, samples, Units::Newtons)
}

/// [`write_csv`] with forces in `units` (body weights: `…_bw` columns).
pub fn write_csv_in(
    out: impl Write,
    samples: &[SampleSolution],
    units: Units,
) -> std::io::Result<()> {
    write_rows(out, None, &[("", samples)], units)
}

/// Writes several conditions' samples as one CSV, with a leading `condition`
/// column naming each row's condition.
pub fn write_conditions_csv(
    out: impl Write,
    conditions: &[(&str, &[SampleSolution])],
) -> std::io::Result<()> {
    write_rows(out, Some("condition"), conditions, Units::Newtons)
}

/// The header, then a row per sample, each led by its group's label when
/// `label` names a leading column.
fn write_rows(
    out: impl Write,
    label: Option<&str>,
    groups: &[(&str, &[SampleSolution])],
    units: Units,
) -> std::io::Result<()> {
    let cols = in_units(
        &present(groups.iter().flat_map(|(_, samples)| samples.iter())),
        units,
    );
    let mut w = csv::Writer::from_writer(out);
    let mut header: Vec<&str> = label.into_iter().collect();
    header.extend(cols.iter().map(|c| c.key.as_str()));
    header.push("status");
    w.write_record(&header).map_err(csv_io)?;
    for (group, samples) in groups {
        for s in *samples {
            let mut row: Vec<String> = label.map(|_| group.to_string()).into_iter().collect();
            row.extend(
                cols.iter()
                    .map(|c| c.value(s).map(format_number).unwrap_or_default()),
            );
            row.push(s.status.name().to_string());
            w.write_record(&row).map_err(csv_io)?;
        }
    }
    w.flush()?;
    Ok(())
}

/// A CSV writer's error as the I/O error it is, so that a closed pipe reads
/// as one (`ErrorKind::BrokenPipe`) to whoever handles it.
pub fn csv_io(e: csv::Error) -> std::io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => std::io::Error::other(format!("{other:?}")),
    }
}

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

/// The samples as JSON: `{"samples": [{COLUMN: number|null, …, "status": …}]}`.
pub fn to_json(samples: &[SampleSolution]) -> Value {
    to_json_in(samples, Units::Newtons)
}

/// [`to_json`] with forces in `units`.
pub fn to_json_in(samples: &[SampleSolution], units: Units) -> Value {
    let cols = in_units(&present(samples), units);
    let rows: Vec<Value> = samples
        .iter()
        .map(|s| {
            let mut m = Map::new();
            for c in &cols {
                m.insert(c.key.clone(), c.value(s).map_or(Value::Null, Value::from));
            }
            m.insert("status".into(), Value::from(s.status.name()));
            Value::Object(m)
        })
        .collect();
    serde_json::json!({ "samples": rows })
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
}
