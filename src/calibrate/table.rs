//! A fit as text: every target (published, fitted, error) and every free
//! parameter (bounds, start, fitted).

use std::fmt::Write as _;

use super::calibration::{Calibration, Evaluation};
use crate::format::{aligned, format_number};

/// A number with few digits for a table.
fn short(v: f64) -> String {
    if v == 0.0 {
        "0".to_string()
    } else if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else if v.abs() >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    }
}

/// The targets of a fit: published and fitted values, the error and whether
/// it is within the target set's tolerance.
pub fn fit_table(calibration: &Calibration, evaluation: &Evaluation) -> String {
    let tolerance = calibration.targets.tolerance;
    let mut rows = vec![
        [
            "target",
            "condition",
            "output",
            "where",
            "published",
            "fitted",
            "error",
            "met",
        ]
        .map(String::from)
        .to_vec(),
    ];
    for (t, r) in calibration.targets.targets.iter().zip(&evaluation.results) {
        let unit = if t.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", t.unit)
        };
        let fitted = match (r.fitted, r.outside) {
            (_, Some((n, of))) => format!("{n} of {of} outside"),
            (Some(v), _) => format!("{}{unit}", short(v)),
            (None, _) => "undefined".to_string(),
        };
        let published = format!("{}{unit}", t.published());
        rows.push(vec![
            t.name.clone(),
            t.condition.clone(),
            t.output.clone(),
            t.span(),
            published,
            fitted,
            format!("{:+.1}%", r.error * 100.0),
            if calibration.targets.met(r) {
                "yes".to_string()
            } else {
                "no".to_string()
            },
        ]);
    }
    let mut out = aligned(&rows);
    let _ = writeln!(
        out,
        "penalties: {:.1}% of all samples infeasible, {:.1}% of compensation-window samples unreachable; cost {}",
        evaluation.infeasible_fraction * 100.0,
        evaluation.unreachable_fraction * 100.0,
        short_cost(evaluation.cost)
    );
    let met = calibration.targets_met(evaluation);
    let _ = writeln!(
        out,
        "{met} of {} targets met within {}%",
        evaluation.results.len(),
        tolerance * 100.0
    );
    out
}

fn short_cost(c: f64) -> String {
    format!("{c:.5}")
}

/// The free parameters: bounds, the scenario's value and the fitted one.
pub fn parameter_table(calibration: &Calibration, fitted: &[f64]) -> String {
    let mut rows = vec![
        ["parameter", "min", "max", "start", "fitted"]
            .map(String::from)
            .to_vec(),
    ];
    for (p, v) in calibration.parameters.iter().zip(fitted) {
        rows.push(vec![
            p.path.clone(),
            format_number(p.min),
            format_number(p.max),
            format_number(p.value),
            format_number(*v),
        ]);
    }
    aligned(&rows)
}
