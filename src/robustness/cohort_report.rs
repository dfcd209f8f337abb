//! The report of named knees (docs/model.md §11.6): the sampled report's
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

/// Up to this many knees — as long as they are too few to rank — the values
/// in which they differ are shown knee by knee, one column each, with the
/// values that separate the knees where a claim splits them; from
/// [`report::MIN_RANKED_KNEES`] on, by their range and their ρ.
pub const KNEE_COLUMNS: usize = report::MIN_RANKED_KNEES - 1;

/// `1 knee`, `3 knees` (of `what`).
fn knees(n: usize, what: &str) -> String {
    if n == 1 {
        format!("1 {what}")
    } else {
        format!("{n} {what}s")
    }
}

/// One outcome and its margin, as a cell: `holds +12.3%`, `fails −4.0%`,
/// `tie`; `—` where the claim is not defined (the report says why below).
pub fn cell(outcome: ClaimOutcome, margin: Option<f64>) -> String {
    match (outcome, margin) {
        (ClaimOutcome::Undefined(_), _) => "—".to_string(),
        // Tied values differ by round-off: no margin to speak of.
        (ClaimOutcome::Tie, _) => "tie".to_string(),
        (o, Some(m)) => format!("{} {}", o.describe(), signed_percent(m)),
        (o, None) => o.describe(),
    }
}

/// A fraction as a signed percentage with a true minus sign: to 0.1%, or
/// where that would read 0.0% and it is not 0, to two significant digits
/// (`−4.2e-3%`), so that a margin is never shown as none.
fn signed_percent(m: f64) -> String {
    let percent = 100.0 * m;
    let text = if percent != 0.0 && percent.abs() < 0.05 {
        format!("{percent:+.1e}%")
    } else {
        format!("{percent:+.1}%")
    };
    text.replacen('-', "−", 1)
}

/// Each knee's claims that are not defined, and why: `paper-fit-12: claims
/// 2, 3, 4 not defined (too little excess ATT)`, one line per knee and reason.
fn undefined_lines(a: &Analysis) -> String {
    let mut out = String::new();
    for k in &a.knees {
        let mut reasons: Vec<(&'static str, Vec<String>)> = Vec::new();
        for (c, o) in k.outcomes.iter().enumerate() {
            if let ClaimOutcome::Undefined(why) = o {
                let why = why.describe();
                match reasons.iter_mut().find(|(w, _)| *w == why) {
                    Some((_, claims)) => claims.push((c + 1).to_string()),
                    None => reasons.push((why, vec![(c + 1).to_string()])),
                }
            }
        }
        for (why, claims) in reasons {
            let _ = writeln!(
                out,
                "  {}: {} {} not defined ({why})",
                a.plan.knees[k.knee].label,
                if claims.len() == 1 { "claim" } else { "claims" },
                claims.join(", ")
            );
        }
    }
    out
}

/// The report of named knees as text for a terminal.
pub fn table(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "kneesim robustness: {} ({})\n{}, each its own scenario; claims: {}\n{} studied",
        plan.scenario,
        plan.source,
        knees(plan.samples, "named knee"),
        plan.claims_file,
        knees(a.studied, "knee"),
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
        "\nEach knee's claims: the outcome and its margin (the smallest of the claim's comparisons' differences, relative to the larger value: positive where it holds with room, 0 where the values are tied)\n"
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
    out += &undefined_lines(a);
    for (c, claim) in plan.claims.iter().enumerate() {
        let _ = writeln!(out, "  claim {}: {}", c + 1, claim.name);
    }

    out += &values_section(a);
    // Over many knees, the claims' deciders (their ρ) say what separates them.
    if plan.knees.len() <= KNEE_COLUMNS {
        out += &splits_section(a);
    }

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

/// How many separating values a split names.
const SEPARATORS: usize = 3;

/// For each claim that holds for some knees and not for others (fails or
/// ties), the knees on each side and the values that separate them: those
/// where every holding knee's value lies above every other knee's, or below,
/// the widest gaps (as a fraction of the value's range over the knees) first.
/// Over few knees many values separate two groups by chance; the count says
/// how many.
fn splits_section(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    for (c, claim) in plan.claims.iter().enumerate() {
        let defined: Vec<&super::report::KneeClaims> = a
            .knees
            .iter()
            .filter(|k| !matches!(k.outcomes[c], ClaimOutcome::Undefined(_)))
            .collect();
        let (holding, other): (Vec<usize>, Vec<usize>) = (
            defined
                .iter()
                .filter(|k| k.outcomes[c] == ClaimOutcome::Holds)
                .map(|k| k.knee)
                .collect(),
            defined
                .iter()
                .filter(|k| k.outcomes[c] != ClaimOutcome::Holds)
                .map(|k| k.knee)
                .collect(),
        );
        if holding.is_empty() || other.is_empty() {
            continue;
        }
        if out.is_empty() {
            out.push_str("\nWhere the claims split: the knees for which each holds and those for which it does not, and the values that separate them (every knee of one side above every knee of the other)\n");
        }
        let labels = |ks: &[usize]| -> String {
            ks.iter()
                .map(|&k| plan.knees[k].label.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut gaps: Vec<(usize, f64, bool)> = Vec::new();
        for (p, parameter) in plan.parameters.iter().enumerate() {
            let range = parameter.max - parameter.min;
            let side = |ks: &[usize]| {
                let v: Vec<f64> = ks.iter().map(|&k| plan.knees[k].values[p]).collect();
                (
                    v.iter().copied().fold(f64::INFINITY, f64::min),
                    v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            };
            let ((h_lo, h_hi), (o_lo, o_hi)) = (side(&holding), side(&other));
            if range > 0.0 && h_lo > o_hi {
                gaps.push((p, (h_lo - o_hi) / range, true));
            } else if range > 0.0 && h_hi < o_lo {
                gaps.push((p, (o_lo - h_hi) / range, false));
            }
        }
        gaps.sort_by(|x, y| y.1.total_cmp(&x.1));
        let _ = writeln!(
            out,
            "\n{}: holds for {}; not for {}",
            claim.name,
            labels(&holding),
            labels(&other)
        );
        if gaps.is_empty() {
            out.push_str("  no value separates them: they overlap in every one\n");
            continue;
        }
        let _ = writeln!(
            out,
            "  separated by {}{}",
            if plan.parameters.len() == 1 {
                "the one value in which they differ".to_string()
            } else {
                format!("{} of the {} values", gaps.len(), plan.parameters.len())
            },
            if gaps.len() > SEPARATORS {
                format!("; the {SEPARATORS} widest gaps:")
            } else {
                ":".to_string()
            }
        );
        let rows: Vec<Vec<String>> = gaps
            .iter()
            .take(SEPARATORS)
            .map(|&(p, gap, higher)| {
                vec![
                    format!("    {}", plan.parameters[p].path),
                    format!("{} where it holds", if higher { "higher" } else { "lower" }),
                    format!("gap {:.0}% of its range", 100.0 * gap),
                ]
            })
            .collect();
        out += &aligned_with(&rows, 3);
    }
    out
}

/// The numbers in which the knees' scenarios differ: knee by knee where the
/// knees are few, else each one's least and greatest value.
fn values_section(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    let gaits_differ = plan.knees.iter().any(|k| k.gait != plan.knees[0].gait);
    if plan.parameters.is_empty() {
        out.push_str(if gaits_differ {
            "\nThe knees' scenarios hold the same numbers; they differ in their gait data\n"
        } else {
            "\nThe knees' scenarios hold the same numbers and the same gait data\n"
        });
        out += &others_line(a);
        return out;
    }
    let few = plan.knees.len() <= KNEE_COLUMNS;
    let n = plan.parameters.len();
    let _ = writeln!(
        out,
        "\nThe {} in which the knees' scenarios differ{}{}\n",
        if n == 1 {
            "number".to_string()
        } else {
            format!("{n} numbers")
        },
        if few {
            ", knee by knee"
        } else {
            ": least and greatest"
        },
        if gaits_differ {
            " (and their gait data, which the table of knees names)"
        } else {
            ""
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
    out += &others_line(a);
    out
}

/// What else the knees' scenarios differ in, named but not compared.
fn others_line(a: &Analysis) -> String {
    let others = &a.plan.other_differences;
    if others.is_empty() {
        return String::new();
    }
    format!("Also different, not compared: {}\n", others.join(", "))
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
    value["other_differences"] = Value::from(plan.other_differences.clone());
    // What a sampled run says of its scenario and its seed has no meaning
    // here (the plan's reference is only the first knee's study), and over
    // too few knees no ρ is told, as in the text.
    if let Some(object) = value.as_object_mut() {
        object.remove("seed");
    }
    strip(&mut value["peaks"], &["scenario", "scenario_percentile"]);
    strip(&mut value["claims"], &["scenario"]);
    strip(&mut value["parameters"], &["scenario"]);
    if !report::ranks_told(a) {
        value["sensitivity"] = Value::Array(Vec::new());
        if let Some(claims) = value["claims"].as_array_mut() {
            for claim in claims {
                claim["decided_most_by"] = Value::Array(Vec::new());
            }
        }
    }
    value
}

/// Removes `keys` from every object of an array.
fn strip(array: &mut Value, keys: &[&str]) {
    if let Some(items) = array.as_array_mut() {
        for item in items.iter_mut().filter_map(Value::as_object_mut) {
            for key in keys {
                item.remove(*key);
            }
        }
    }
}
