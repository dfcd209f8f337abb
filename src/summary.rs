//! A study's summary (docs/model.md §7): per condition, the sample counts and
//! the peak of every output over its solved samples, with its % of cycle and its
//! change against the `healthy` condition; as a terminal table, CSV or JSON.

use std::fmt::Write as _;

use serde_json::{Map, Value, json};

use crate::outputs::{self, Output, Units};
use crate::report;
use crate::solver::{SampleSolution, Status};
use crate::study::StudyResult;

/// The condition peaks are compared against.
pub const BASELINE: &str = "healthy";

/// The largest-magnitude value of an output, sign kept, and where it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub value: f64,
    pub pct: f64,
}

/// One condition's summary.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionSummary {
    pub name: String,
    pub solved: usize,
    pub infeasible: usize,
    pub unreachable: usize,
    /// `(column, peak)` for every summarised column, `None` where no solved
    /// sample defines it.
    pub peaks: Vec<(String, Option<Peak>)>,
    /// `(column, change %)` against the baseline's peak, `None` where either
    /// peak is missing or the baseline's is 0.
    pub change_pct: Vec<(String, Option<f64>)>,
}

/// The peak of an output over the solved samples.
pub fn peak<'s>(
    column: &Output,
    samples: impl IntoIterator<Item = &'s SampleSolution>,
) -> Option<Peak> {
    samples
        .into_iter()
        .filter(|s| s.status == Status::Solved)
        .filter_map(|s| column.value(s).map(|value| Peak { value, pct: s.pct }))
        .fold(None, |best: Option<Peak>, p| match best {
            Some(b) if b.value.abs() >= p.value.abs() => Some(b),
            _ => Some(p),
        })
}

/// Whether a sample at `pct` lies in `window` (% of cycle, inclusive, to
/// 1e-9 so that a bound written in a file includes the sample it names).
pub fn in_window(pct: f64, window: (f64, f64)) -> bool {
    pct >= window.0 - 1e-9 && pct <= window.1 + 1e-9
}

/// `(peak − baseline) / |baseline| × 100`.
pub fn change_pct(peak: Option<Peak>, baseline: Option<Peak>) -> Option<f64> {
    let (p, b) = (peak?, baseline?);
    (b.value != 0.0).then(|| (p.value - b.value) / b.value.abs() * 100.0)
}

pub fn summarise(study: &StudyResult) -> Vec<ConditionSummary> {
    summarise_in(study, Units::Newtons)
}

/// [`summarise`] with forces in `units` (body weights: `…_bw` columns).
pub fn summarise_in(study: &StudyResult, units: Units) -> Vec<ConditionSummary> {
    let cols = outputs::in_units(
        &outputs::summarised(study.conditions.iter().flat_map(|c| &c.samples)),
        units,
    );
    let baseline = study.condition(BASELINE);
    study
        .conditions
        .iter()
        .map(|c| {
            let peaks: Vec<(String, Option<Peak>)> = cols
                .iter()
                .map(|col| (col.key.clone(), peak(col, &c.samples)))
                .collect();
            let change_pct = cols
                .iter()
                .zip(&peaks)
                .map(|(col, (_, p))| {
                    (
                        col.key.clone(),
                        change_pct(*p, baseline.and_then(|b| peak(col, &b.samples))),
                    )
                })
                .collect();
            ConditionSummary {
                name: c.name.clone(),
                solved: c.count(Status::Solved),
                infeasible: c.count(Status::Infeasible),
                unreachable: c.count(Status::Unreachable),
                peaks,
                change_pct,
            }
        })
        .collect()
}

/// `{"conditions": [{"name", "solved", "infeasible", "unreachable", "peaks":
/// {COLUMN: {"value", "pct"}}, "change_pct": {COLUMN: number}}]}`, with `null`
/// where a value is undefined.
pub fn to_json(summaries: &[ConditionSummary]) -> Value {
    let conditions: Vec<Value> = summaries
        .iter()
        .map(|s| {
            let peaks: Map<String, Value> = s
                .peaks
                .iter()
                .map(|(name, p)| {
                    let v = p.map_or(Value::Null, |p| json!({ "value": p.value, "pct": p.pct }));
                    (name.clone(), v)
                })
                .collect();
            let changes: Map<String, Value> = s
                .change_pct
                .iter()
                .map(|(name, c)| (name.clone(), c.map_or(Value::Null, Value::from)))
                .collect();
            json!({
                "name": s.name,
                "solved": s.solved,
                "infeasible": s.infeasible,
                "unreachable": s.unreachable,
                "peaks": peaks,
                "change_pct": changes,
            })
        })
        .collect();
    json!({ "conditions": conditions })
}

/// One row per condition and column: counts, peak, where, change.
pub fn write_csv(out: impl std::io::Write, summaries: &[ConditionSummary]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record([
        "condition",
        "solved",
        "infeasible",
        "unreachable",
        "column",
        "peak",
        "peak_pct",
        "change_pct",
    ])
    .map_err(report::csv_io)?;
    for s in summaries {
        for ((name, p), (_, c)) in s.peaks.iter().zip(&s.change_pct) {
            let num = |v: Option<f64>| v.map(crate::format::format_number).unwrap_or_default();
            w.write_record([
                s.name.clone(),
                s.solved.to_string(),
                s.infeasible.to_string(),
                s.unreachable.to_string(),
                name.clone(),
                num(p.map(|p| p.value)),
                num(p.map(|p| p.pct)),
                num(*c),
            ])
            .map_err(report::csv_io)?;
        }
    }
    w.flush()?;
    Ok(())
}

/// A change in whole percent with its sign; one that rounds to zero is `+0%`.
pub fn signed_percent(c: f64) -> String {
    let rounded = c.round();
    if rounded == 0.0 {
        "+0%".to_string()
    } else {
        format!("{rounded:+.0}%")
    }
}

/// The table a person reads in a terminal: one row per quantity, one column per
/// condition, each cell the peak and its % of cycle, and for other conditions
/// the change against the baseline.
pub fn table(summaries: &[ConditionSummary]) -> String {
    let mut rows: Vec<Vec<String>> = Vec::new();
    let mut header = vec!["peak (% of cycle) [change vs healthy]".to_string()];
    header.extend(summaries.iter().map(|s| s.name.clone()));
    rows.push(header);
    for (label, get) in [
        (
            "solved samples",
            Box::new(|s: &ConditionSummary| s.solved) as Box<dyn Fn(&ConditionSummary) -> usize>,
        ),
        (
            "infeasible samples",
            Box::new(|s: &ConditionSummary| s.infeasible),
        ),
        (
            "unreachable samples",
            Box::new(|s: &ConditionSummary| s.unreachable),
        ),
    ] {
        let mut row = vec![label.to_string()];
        row.extend(summaries.iter().map(|s| get(s).to_string()));
        rows.push(row);
    }
    let Some(first) = summaries.first() else {
        return String::new();
    };
    for (k, (column, _)) in first.peaks.iter().enumerate() {
        let output =
            outputs::find_in(column, Units::Newtons).expect("summaries hold catalogue outputs");
        let mut row = vec![output.label_with_unit()];
        for s in summaries {
            let cell = match s.peaks[k].1 {
                None => "—".to_string(),
                Some(p) => {
                    let mut cell = format!("{} ({:.0}%)", output.format(p.value), p.pct);
                    if s.name != BASELINE {
                        match s.change_pct[k].1 {
                            Some(c) => write!(cell, " [{}]", signed_percent(c)).unwrap(),
                            None => cell.push_str(" [—]"),
                        }
                    }
                    cell
                }
            };
            row.push(cell);
        }
        rows.push(row);
    }
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|i| rows.iter().map(|r| r[i].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for (r, row) in rows.iter().enumerate() {
        for (i, cell) in row.iter().enumerate() {
            let pad = widths[i] - cell.chars().count();
            if i == 0 {
                write!(out, "{cell}{}", " ".repeat(pad)).unwrap();
            } else {
                write!(out, "  {}{cell}", " ".repeat(pad)).unwrap();
            }
        }
        out.push('\n');
        if r == 0 || r == 3 {
            let total: usize = widths.iter().sum::<usize>() + 2 * (widths.len() - 1);
            out.push_str(&"─".repeat(total));
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn changes_are_whole_percents_with_a_sign() {
        assert_eq!(signed_percent(-0.2), "+0%");
        assert_eq!(signed_percent(93.6), "+94%");
        assert_eq!(signed_percent(-100.0), "-100%");
    }

    #[test]
    fn change_is_relative_to_the_baseline_magnitude() {
        let p = |value| Some(Peak { value, pct: 0.0 });
        assert_eq!(change_pct(p(15.0), p(10.0)), Some(50.0));
        assert_eq!(change_pct(p(0.0), p(-248.0)), Some(100.0));
        assert_eq!(change_pct(p(1.0), p(0.0)), None);
        assert_eq!(change_pct(None, p(1.0)), None);
    }
}
