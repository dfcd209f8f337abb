//! Per-sample results as rows of the output catalogue's columns (docs/model.md
//! §7), written as CSV or JSON. Undefined values (an infeasible sample's
//! forces) are empty cells in CSV and `null` in JSON, never NaN.

use std::io::Write;

use serde_json::{Map, Value};

use crate::format::format_number;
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
