//! A sweep's results as text: every grid point's study summary (docs/model.md
//! §7) as CSV (one row per point and condition), as JSON, or as a table of
//! the headline peaks against the varied values.

use std::io::Write;

use serde_json::{Value, json};

use super::Axis;
use crate::format::{aligned_with, format_number};
use crate::outputs::{self, Output};
use crate::report::csv_io;
use crate::summary::ConditionSummary;

/// How many headline outputs the table shows: ATT, both activations, TF and
/// PF contact and the ACL bundles' AP forces.
pub const TABLE_HEADLINES: usize = 7;

/// One grid point's results: its values (one per axis) and every condition's
/// summary.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    pub values: Vec<f64>,
    pub conditions: Vec<ConditionSummary>,
}

/// The summarised outputs of the rows, in the order of `kneesim solve`'s
/// columns.
fn columns(rows: &[SweepRow]) -> Vec<&'static Output> {
    let Some(first) = rows.first().and_then(|r| r.conditions.first()) else {
        return Vec::new();
    };
    outputs::catalogue()
        .iter()
        .filter(|o| first.peaks.iter().any(|(k, _)| *k == o.key))
        .collect()
}

/// The peak of `key` in a summary.
fn peak_of(s: &ConditionSummary, key: &str) -> Option<crate::summary::Peak> {
    s.peaks.iter().find(|(k, _)| k == key).and_then(|(_, p)| *p)
}

/// One row per point and condition: each axis's value (headed by its path),
/// `condition`, `solved`, `infeasible`, `unreachable`, then `peak_<column>`
/// and `peak_<column>_pct` for every summarised output (empty where
/// undefined).
pub fn write_csv(out: impl Write, axes: &[Axis], rows: &[SweepRow]) -> std::io::Result<()> {
    let cols = columns(rows);
    let mut w = csv::Writer::from_writer(out);
    let mut header: Vec<String> = axes.iter().map(|a| a.path.clone()).collect();
    header.extend(["condition", "solved", "infeasible", "unreachable"].map(String::from));
    for c in &cols {
        header.push(format!("peak_{}", c.key));
        header.push(format!("peak_{}_pct", c.key));
    }
    w.write_record(&header).map_err(csv_io)?;
    for row in rows {
        for s in &row.conditions {
            let mut record: Vec<String> = row.values.iter().map(|&v| format_number(v)).collect();
            record.extend([
                s.name.clone(),
                s.solved.to_string(),
                s.infeasible.to_string(),
                s.unreachable.to_string(),
            ]);
            for c in &cols {
                let p = peak_of(s, &c.key);
                record.push(p.map(|p| format_number(p.value)).unwrap_or_default());
                record.push(p.map(|p| format_number(p.pct)).unwrap_or_default());
            }
            w.write_record(&record).map_err(csv_io)?;
        }
    }
    w.flush()
}

/// `{"axes": [{"argument", "path", "values"}], "points": [{"values": {PATH:
/// value}, "conditions": […as `kneesim study --format json`…]}]}`.
pub fn to_json(axes: &[Axis], rows: &[SweepRow]) -> Value {
    let points: Vec<Value> = rows
        .iter()
        .map(|row| {
            let values: serde_json::Map<String, Value> = axes
                .iter()
                .zip(&row.values)
                .map(|(a, &v)| (a.path.clone(), Value::from(v)))
                .collect();
            let mut summary = crate::summary::to_json(&row.conditions);
            json!({ "values": values, "conditions": summary["conditions"].take() })
        })
        .collect();
    let axes: Vec<Value> = axes
        .iter()
        .map(|a| json!({ "argument": a.argument, "path": a.path, "values": a.values }))
        .collect();
    json!({ "axes": axes, "points": points })
}

/// The headline peaks against the varied values: one line per point and
/// condition.
pub fn table(axes: &[Axis], rows: &[SweepRow]) -> String {
    let headlines = outputs::headlines(TABLE_HEADLINES);
    let mut header: Vec<String> = axes.iter().map(|a| a.path.clone()).collect();
    header.extend(["condition", "solved", "infeasible", "unreachable"].map(String::from));
    header.extend(headlines.iter().map(|o| o.short_with_unit()));
    let mut lines = vec![header];
    for row in rows {
        for s in &row.conditions {
            let mut line: Vec<String> = row.values.iter().map(|v| v.to_string()).collect();
            line.extend([
                s.name.clone(),
                s.solved.to_string(),
                s.infeasible.to_string(),
                s.unreachable.to_string(),
            ]);
            line.extend(
                headlines
                    .iter()
                    .map(|o| peak_of(s, &o.key).map_or("—".to_string(), |p| o.format(p.value))),
            );
            lines.push(line);
        }
    }
    aligned_with(&lines, 0)
}
