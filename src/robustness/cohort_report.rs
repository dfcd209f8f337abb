//! The report of named knees (docs/model.md §11.5): the sampled report's
//! tallies, plus each knee's claims with their margins and the values in
//! which the knees differ — knee by knee where they are few, as rank
//! correlations where there are enough of them to rank.

use std::fmt::Write as _;

use serde_json::{Value, json};

use super::expression::ClaimOutcome;
use super::report::{
    self, Analysis, claims_section, failures_section, peaks_section, sensitivity_section,
};
use crate::format::{aligned_with, format_number};

/// Up to this many knees, the values in which they differ are shown knee by
/// knee, one column each; beyond, by their range (a column each would not fit
/// a terminal).
pub const KNEE_COLUMNS: usize = 8;

/// One outcome and its margin, as a cell: `holds +12.3%`, `fails −4.0%`,
/// `— (too little excess ATT)`.
pub fn cell(outcome: ClaimOutcome, margin: Option<f64>) -> String {
    match (outcome, margin) {
        (ClaimOutcome::Undefined(why), _) => format!("— ({})", why.describe()),
        // Tied values differ by round-off: no margin to speak of.
        (ClaimOutcome::Tie, _) => "tie".to_string(),
        (o, Some(m)) => format!("{} {}", o.describe(), signed_percent(m)),
        (o, None) => o.describe(),
    }
}

/// A fraction as a signed percentage, with a true minus sign.
fn signed_percent(m: f64) -> String {
    let text = format!("{:+.1}%", 100.0 * m);
    text.replacen('-', "−", 1)
}

/// The report of named knees as text for a terminal.
pub fn table(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "kneesim robustness: {} ({})\n{} named knees, each its own scenario; claims: {}\n{} knees studied",
        plan.scenario, plan.source, plan.samples, plan.claims_file, a.studied,
    );

    out.push_str("\nThe knees\n\n");
    let mut rows = vec![
        ["knee", "scenario", "gait", "SHA-256"]
            .map(String::from)
            .to_vec(),
    ];
    for k in &plan.knees {
        rows.push(vec![
            k.label.clone(),
            k.file.clone(),
            k.gait.clone(),
            k.sha256.chars().take(12).collect(),
        ]);
    }
    out += &aligned_with(&rows, 4);

    out += &claims_section(a, false);

    let _ = writeln!(
        out,
        "\nEach knee's claims: the outcome and its margin (the smallest of the claim's comparisons' differences, relative to the larger value; positive where it holds)\n"
    );
    let mut head = vec!["knee".to_string()];
    head.extend((1..=plan.claims.len()).map(|c| format!("claim {c}")));
    let mut rows = vec![head];
    for k in &a.knees {
        let mut row = vec![plan.knees[k.knee].label.clone()];
        row.extend(k.outcomes.iter().zip(&k.margins).map(|(&o, &m)| cell(o, m)));
        rows.push(row);
    }
    out += &aligned_with(&rows, 1);
    for (c, claim) in plan.claims.iter().enumerate() {
        let _ = writeln!(out, "  claim {}: {}", c + 1, claim.name);
    }

    out += &values_section(a);

    out.push_str("\nPeaks over the knees: median and 5–95% range\n\n");
    out += &peaks_section(a, false);

    if report::ranks_told(a) {
        out += &sensitivity_section(a, "value in which the knees differ");
    } else {
        let _ = writeln!(
            out,
            "\nSensitivity: not ranked over {} knees (fewer than {}: a rank correlation over so few takes too few values to tell one value from another); the table of values above shows them knee by knee",
            a.studied,
            report::MIN_RANKED_KNEES
        );
    }
    out += &failures_section(a);
    out
}

/// The numbers in which the knees' scenarios differ: knee by knee where the
/// knees are few, else each one's least and greatest value.
fn values_section(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    if plan.parameters.is_empty() {
        out.push_str(
            "\nThe knees' scenarios hold the same numbers: they differ in their gait data only\n",
        );
        return out;
    }
    let few = plan.knees.len() <= KNEE_COLUMNS;
    let _ = writeln!(
        out,
        "\nThe {} numbers in which the knees' scenarios differ{}\n",
        plan.parameters.len(),
        if few {
            ", knee by knee"
        } else {
            ": least and greatest"
        }
    );
    let mut head = vec!["value".to_string()];
    if few {
        head.extend(plan.knees.iter().map(|k| k.label.clone()));
    } else {
        head.extend(["least", "greatest"].map(String::from));
    }
    let mut rows = vec![head];
    for (p, parameter) in plan.parameters.iter().enumerate() {
        let mut row = vec![parameter.path.clone()];
        if few {
            row.extend(plan.knees.iter().map(|k| format_number(k.values[p])));
        } else {
            row.extend([format_number(parameter.min), format_number(parameter.max)]);
        }
        rows.push(row);
    }
    out += &aligned_with(&rows, 1);
    out
}

/// The report of named knees as JSON: the sampled report's, with each knee's
/// file, values and claims.
pub fn to_json(a: &Analysis) -> Value {
    let plan = &a.plan;
    let mut value = report::to_json(a);
    let knees: Vec<Value> = plan
        .knees
        .iter()
        .enumerate()
        .map(|(i, k)| {
            let claims = a.knees.iter().find(|c| c.knee == i).map(|c| {
                plan.claims
                    .iter()
                    .zip(c.outcomes.iter().zip(&c.margins))
                    .map(|(claim, (o, m))| {
                        json!({
                            "name": claim.name,
                            "outcome": serde_json::to_value(o).expect("outcomes serialise"),
                            "margin": m.map_or(Value::Null, Value::from),
                        })
                    })
                    .collect::<Vec<_>>()
            });
            let peaks = a.knees.iter().find(|c| c.knee == i).map(|c| {
                plan.conditions
                    .iter()
                    .zip(&c.peaks)
                    .map(|(condition, peaks)| {
                        let by_output: serde_json::Map<String, Value> = plan
                            .outputs
                            .iter()
                            .zip(peaks)
                            .map(|(o, v)| (o.clone(), v.map_or(Value::Null, Value::from)))
                            .collect();
                        (condition.clone(), Value::from(by_output))
                    })
                    .collect::<serde_json::Map<_, _>>()
            });
            let values: serde_json::Map<String, Value> = plan
                .parameters
                .iter()
                .zip(&k.values)
                .map(|(p, v)| (p.path.clone(), Value::from(*v)))
                .collect();
            json!({
                "label": k.label,
                "file": k.file,
                "sha256": k.sha256,
                "gait": k.gait,
                "values": values,
                "peaks": peaks,
                "claims": claims,
            })
        })
        .collect();
    value["knees"] = Value::from(knees);
    value
}
