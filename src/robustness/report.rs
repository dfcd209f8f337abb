//! A robustness study's report (docs/model.md §11.3): the spread of every
//! headline peak over the knees and where the scenario's own value falls,
//! each claim's fraction of knees, the sensitivity of each peak to each
//! parameter (Spearman's ρ, as tornado charts), and the samples that did not
//! solve; as text for a terminal or as JSON.
//!
//! The report is a function of the plan and the knees' records alone, so
//! merged shards give the same bytes as one unsharded run.

use std::fmt::Write as _;

use serde_json::{Value, json};

use super::expression::{ClaimOutcome, Undefined};
use super::record::{KneeRecord, KneeResult, KneeStudy, Plan};
use super::stats::{percentile_rank, quantile, spearman};
use crate::format::{aligned_with, format_number};
use crate::outputs::{self, Output};

/// How many parameters a tornado chart shows (the JSON has them all).
pub const TORNADO_ROWS: usize = 8;
/// How many parameters are named as deciding a claim.
pub const DECIDERS: usize = 3;
/// The fewest named knees over which rank correlations are reported: over
/// fewer, Spearman's ρ takes too few distinct values (over 3 knees only ±0.5
/// and ±1) to tell one parameter from another.
pub const MIN_RANKED_KNEES: usize = 10;

/// Whether the report ranks the parameters by ρ: always for sampled knees,
/// for named knees where there are at least [`MIN_RANKED_KNEES`].
pub fn ranks_told(a: &Analysis) -> bool {
    !a.plan.is_named() || a.studied >= MIN_RANKED_KNEES
}

/// The spread of one peak over the knees that have it.
#[derive(Debug, Clone, PartialEq)]
pub struct Spread {
    pub condition: usize,
    pub output: usize,
    /// How many knees have this peak.
    pub knees: usize,
    pub median: Option<f64>,
    pub p5: Option<f64>,
    pub p95: Option<f64>,
    /// The scenario's own peak, and the percentage of knees below it.
    pub scenario: Option<f64>,
    pub percentile: Option<f64>,
}

/// How one claim fares over the knees.
#[derive(Debug, Clone, PartialEq)]
pub struct Tally {
    pub holds: usize,
    pub fails: usize,
    /// Knees for which a tie within the tolerance decides it.
    pub ties: usize,
    /// Knees for which it is undefined, by reason (every reason, in order).
    pub undefined: Vec<(Undefined, usize)>,
    /// On the scenario's own study.
    pub scenario: ClaimOutcome,
    /// The parameters whose ρ with the claim holding (1) or failing (0) is
    /// largest in magnitude, where it does both: `(parameter, ρ)`.
    pub deciders: Vec<(usize, f64)>,
}

impl Tally {
    /// The knees for which it is defined: it holds, fails or ties.
    pub fn defined(&self) -> usize {
        self.holds + self.fails + self.ties
    }

    /// The fraction of the knees for which it is defined that it holds for:
    /// holds / (holds + fails + ties). A tie does not hold: the values it
    /// compares are not told apart.
    pub fn fraction(&self) -> Option<f64> {
        let defined = self.defined();
        (defined > 0).then(|| self.holds as f64 / defined as f64)
    }
}

/// Spearman's ρ of one peak with every parameter (in the plan's order);
/// `None` where the peak or the parameter does not vary.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    pub condition: usize,
    pub output: usize,
    pub rho: Vec<Option<f64>>,
}

/// One condition's samples that did not solve, over all studied knees.
#[derive(Debug, Clone, PartialEq)]
pub struct Failures {
    pub samples: usize,
    pub infeasible: usize,
    pub infeasible_knees: usize,
    pub unreachable: usize,
    pub unreachable_knees: usize,
}

/// Everything the report says.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    pub plan: Plan,
    pub studied: usize,
    pub rejected: usize,
    /// The first rejected knee and why, for the reader to see one.
    pub first_rejection: Option<(usize, String)>,
    /// Condition-major: every output of the first condition, then the next.
    pub spreads: Vec<Spread>,
    pub claims: Vec<Tally>,
    pub sensitivities: Vec<Sensitivity>,
    /// Per condition.
    pub failures: Vec<Failures>,
    /// Per compensated condition (by its index among the plan's conditions):
    /// the knees whose excess ATT reaches the plan's `min_excess_att_mm`,
    /// which claims compare it for.
    pub to_compensate: Vec<(usize, usize)>,
    /// For named knees, every studied knee's claims (empty for sampled knees).
    pub knees: Vec<KneeClaims>,
}

/// One named knee's claims (each one's outcome and margin, in the plan's
/// order of claims) and its peaks (per condition, per followed output).
#[derive(Debug, Clone, PartialEq)]
pub struct KneeClaims {
    pub knee: usize,
    pub outcomes: Vec<ClaimOutcome>,
    pub margins: Vec<Option<f64>>,
    pub peaks: Vec<Vec<Option<f64>>>,
}

/// Analyses the knees' records (every knee of the plan, in order).
pub fn analyse(plan: &Plan, records: &[KneeRecord]) -> Analysis {
    let studied: Vec<(&KneeRecord, &KneeStudy)> = records
        .iter()
        .filter_map(|r| match &r.result {
            KneeResult::Studied(s) => Some((r, s)),
            KneeResult::Rejected(_) => None,
        })
        .collect();
    let first_rejection = records.iter().find_map(|r| match &r.result {
        KneeResult::Rejected(why) => Some((r.knee, why.clone())),
        KneeResult::Studied(_) => None,
    });
    let parameter = |p: usize| -> Vec<f64> { studied.iter().map(|(r, _)| r.values[p]).collect() };
    let parameters: Vec<Vec<f64>> = (0..plan.parameters.len()).map(parameter).collect();

    let mut spreads = Vec::new();
    let mut sensitivities = Vec::new();
    for condition in 0..plan.conditions.len() {
        for output in 0..plan.outputs.len() {
            // The knees that have this peak, and its values.
            let (knees, values): (Vec<usize>, Vec<f64>) = studied
                .iter()
                .enumerate()
                .filter_map(|(i, (_, s))| s.conditions[condition].peaks[output].map(|v| (i, v)))
                .unzip();
            let mut sorted = values.clone();
            sorted.sort_by(f64::total_cmp);
            let scenario = plan.reference.conditions[condition].peaks[output];
            spreads.push(Spread {
                condition,
                output,
                knees: values.len(),
                median: quantile(&sorted, 0.5),
                p5: quantile(&sorted, 0.05),
                p95: quantile(&sorted, 0.95),
                scenario,
                percentile: scenario.and_then(|v| percentile_rank(&values, v)),
            });
            let rho = parameters
                .iter()
                .map(|p| {
                    let x: Vec<f64> = knees.iter().map(|&i| p[i]).collect();
                    spearman(&x, &values)
                })
                .collect();
            sensitivities.push(Sensitivity {
                condition,
                output,
                rho,
            });
        }
    }

    let claims = (0..plan.claims.len())
        .map(|c| {
            let outcomes: Vec<(usize, ClaimOutcome)> = studied
                .iter()
                .enumerate()
                .map(|(i, (_, s))| (i, s.claims[c]))
                .collect();
            let count = |o: ClaimOutcome| outcomes.iter().filter(|(_, x)| *x == o).count();
            let (holds, fails, ties) = (
                count(ClaimOutcome::Holds),
                count(ClaimOutcome::Fails),
                count(ClaimOutcome::Tie),
            );
            let undefined = Undefined::ALL
                .iter()
                .map(|&why| (why, count(ClaimOutcome::Undefined(why))))
                .collect();
            let mut deciders = Vec::new();
            // Holding (1) against not holding (0: fails or ties), as the fraction counts.
            if holds > 0 && fails + ties > 0 {
                let (knees, truth): (Vec<usize>, Vec<f64>) = outcomes
                    .iter()
                    .filter_map(|&(i, o)| match o {
                        ClaimOutcome::Holds => Some((i, 1.0)),
                        ClaimOutcome::Fails | ClaimOutcome::Tie => Some((i, 0.0)),
                        ClaimOutcome::Undefined(_) => None,
                    })
                    .unzip();
                let rho: Vec<Option<f64>> = parameters
                    .iter()
                    .map(|p| spearman(&knees.iter().map(|&i| p[i]).collect::<Vec<_>>(), &truth))
                    .collect();
                deciders = ranked(&rho);
                deciders.truncate(DECIDERS);
            }
            Tally {
                holds,
                fails,
                ties,
                undefined,
                scenario: plan.reference.claims[c],
                deciders,
            }
        })
        .collect();

    let failures = (0..plan.conditions.len())
        .map(|c| {
            let records: Vec<_> = studied.iter().map(|(_, s)| &s.conditions[c]).collect();
            Failures {
                samples: records
                    .iter()
                    .map(|r| r.solved + r.infeasible + r.unreachable)
                    .sum(),
                infeasible: records.iter().map(|r| r.infeasible).sum(),
                infeasible_knees: records.iter().filter(|r| r.infeasible > 0).count(),
                unreachable: records.iter().map(|r| r.unreachable).sum(),
                unreachable_knees: records.iter().filter(|r| r.unreachable > 0).count(),
            }
        })
        .collect();

    let to_compensate = (0..plan.conditions.len())
        .filter(|&c| plan.compensated.contains(&plan.conditions[c]))
        .map(|c| {
            let enough = studied
                .iter()
                .filter(|(_, s)| {
                    s.conditions[c]
                        .excess_att_mm
                        .is_some_and(|e| e >= plan.min_excess_att_mm)
                })
                .count();
            (c, enough)
        })
        .collect();

    let knees = if plan.is_named() {
        studied
            .iter()
            .map(|(r, s)| KneeClaims {
                knee: r.knee,
                outcomes: s.claims.clone(),
                margins: (0..s.claims.len())
                    .map(|c| s.margins.get(c).copied().flatten())
                    .collect(),
                peaks: s.conditions.iter().map(|c| c.peaks.clone()).collect(),
            })
            .collect()
    } else {
        Vec::new()
    };

    Analysis {
        plan: plan.clone(),
        to_compensate,
        knees,
        studied: studied.len(),
        rejected: records.len() - studied.len(),
        first_rejection,
        spreads,
        claims,
        sensitivities,
        failures,
    }
}

impl Sensitivity {
    /// Each parameter's index and ρ where defined, the largest |ρ| first.
    pub fn ranked(&self) -> Vec<(usize, f64)> {
        ranked(&self.rho)
    }
}

/// `(parameter, ρ)` for every defined ρ, largest magnitude first (ties in
/// the parameters' order).
fn ranked(rho: &[Option<f64>]) -> Vec<(usize, f64)> {
    let mut out: Vec<(usize, f64)> = rho
        .iter()
        .enumerate()
        .filter_map(|(p, r)| r.map(|r| (p, r)))
        .collect();
    out.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    out
}

impl Analysis {
    fn output(&self, k: usize) -> &'static Output {
        outputs::find(&self.plan.outputs[k]).expect("plans name catalogue outputs")
    }

    /// The sensitivity of one peak, by condition and output key.
    pub fn sensitivity(&self, condition: &str, output: &str) -> Option<&Sensitivity> {
        self.sensitivities.iter().find(|s| {
            self.plan.conditions[s.condition] == condition && self.plan.outputs[s.output] == output
        })
    }

    /// The tornado chart of one peak: the parameters with the largest |ρ|,
    /// each a bar from the axis, left for negative and right for positive.
    pub fn tornado(&self, s: &Sensitivity) -> String {
        const HALF: usize = 20;
        let output = self.output(s.output);
        let mut out = format!(
            "{}, {} (Spearman's ρ with each parameter)\n",
            output.label_with_unit(),
            self.plan.conditions[s.condition]
        );
        let rows = ranked(&s.rho);
        if rows.is_empty() {
            out.push_str("  (the peak does not vary over the knees)\n");
            return out;
        }
        // One width for every chart, so that their axes line up.
        let width = self
            .plan
            .parameters
            .iter()
            .map(|p| p.path.chars().count())
            .max()
            .unwrap_or(0);
        for &(p, r) in rows.iter().take(TORNADO_ROWS) {
            // Half-cell resolution: a bar ends in ▌ (right) or ▐ (left).
            let halves = (r.abs() * 2.0 * HALF as f64).round() as usize;
            let (full, half) = ("█".repeat(halves / 2), halves % 2 == 1);
            let (left, right) = if r < 0.0 {
                (
                    format!("{}{full}", if half { "▐" } else { "" }),
                    String::new(),
                )
            } else {
                (
                    String::new(),
                    format!("{full}{}", if half { "▌" } else { "" }),
                )
            };
            let _ = writeln!(
                out,
                "  {:<width$}  {left:>HALF$}│{right:<HALF$}  {r:+.2}",
                self.plan.parameters[p].path
            );
        }
        if rows.len() > TORNADO_ROWS {
            let _ = writeln!(
                out,
                "  … and {} more with |ρ| ≤ {:.2}",
                rows.len() - TORNADO_ROWS,
                rows[TORNADO_ROWS].1.abs()
            );
        }
        out
    }
}

/// A peak with its output's precision, or `—`.
fn value(output: &Output, v: Option<f64>) -> String {
    v.map_or("—".to_string(), |v| output.format(v))
}

fn percent(part: usize, whole: usize) -> String {
    if whole == 0 {
        "—".to_string()
    } else {
        format!("{:.1}%", 100.0 * part as f64 / whole as f64)
    }
}

/// The report as text for a terminal.
pub fn table(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "kneesim robustness: {} ({})\n{} knees, a Latin hypercube (seed {}) within the {} bounds of the scenario's [{}] table; claims: {}\n{} knees studied, {} rejected by the scenario's checks",
        plan.scenario,
        plan.source,
        plan.samples,
        plan.seed,
        plan.parameters.len(),
        plan.table,
        plan.claims_file,
        a.studied,
        a.rejected
    );
    if let Some((knee, why)) = &a.first_rejection {
        let _ = writeln!(out, "  the first rejected, knee {knee}: {why}");
    }
    out.push_str("\nPeaks over the knees: median, 5–95% range, and the scenario's own peak with the % of knees below it\n\n");
    out += &peaks_section(a, true);
    out += &claims_section(a, true);
    out += &sensitivity_section(a, "parameter");
    out += &failures_section(a);
    out
}

/// Each peak's spread over the knees (with the scenario's own peak and the
/// knees below it, where `with_scenario`).
pub fn peaks_section(a: &Analysis, with_scenario: bool) -> String {
    let plan = &a.plan;
    let mut head = ["peak", "condition", "knees", "median", "5%", "95%"]
        .map(String::from)
        .to_vec();
    if with_scenario {
        head.extend(["scenario", "below it"].map(String::from));
    }
    let mut rows = vec![head];
    for s in &a.spreads {
        let output = a.output(s.output);
        let mut row = vec![
            output.short_with_unit(),
            plan.conditions[s.condition].clone(),
            s.knees.to_string(),
            value(output, s.median),
            value(output, s.p5),
            value(output, s.p95),
        ];
        if with_scenario {
            row.push(value(output, s.scenario));
            row.push(s.percentile.map_or("—".to_string(), |p| format!("{p:.0}%")));
        }
        rows.push(row);
    }
    aligned_with(&rows, 2)
}

/// Each claim's tally over the knees (with the scenario's own outcome, where
/// `with_scenario`), its sentence, and the parameters that decide it most.
pub fn claims_section(a: &Analysis, with_scenario: bool) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    let tol = plan.tolerance;
    let _ = writeln!(
        out,
        "\nClaims: the knees for which each holds, fails, ties (a < or > between values within the tolerance decides it: |a − b| ≤ max({}, {} · max(|a|, |b|))) and is not defined, and why; its fraction is holds / (holds + fails + ties)",
        format_number(tol.absolute),
        format_number(tol.relative)
    );
    if !a.to_compensate.is_empty() {
        let counts: Vec<String> = a
            .to_compensate
            .iter()
            .map(|&(c, n)| {
                let of = if a.studied == 1 { "knee" } else { "knees" };
                format!("{} in {n} of {} {of}", plan.conditions[c], a.studied)
            })
            .collect();
        let _ = writeln!(
            out,
            "A compensated condition is compared only where its excess ATT (the deficient knee's ATT over the healthy one's, at its peak in the window) is at least {} mm: {}",
            format_number(plan.min_excess_att_mm),
            counts.join(", ")
        );
    }
    out.push('\n');
    let mut rows = vec![
        [
            "claim",
            "holds",
            "fails",
            "ties",
            "not defined (why)",
            "fraction",
        ]
        .map(String::from)
        .to_vec(),
    ];
    if with_scenario {
        rows[0].push("scenario".to_string());
    }
    for (c, t) in plan.claims.iter().zip(&a.claims) {
        let why: Vec<String> = t
            .undefined
            .iter()
            .filter(|(_, n)| *n > 0)
            .map(|(w, n)| format!("{n} {}", w.describe()))
            .collect();
        let mut row = vec![
            c.name.clone(),
            t.holds.to_string(),
            t.fails.to_string(),
            t.ties.to_string(),
            if why.is_empty() {
                "0".to_string()
            } else {
                why.join(", ")
            },
            t.fraction()
                .map_or("—".to_string(), |f| format!("{:.1}%", 100.0 * f)),
        ];
        if with_scenario {
            row.push(match t.scenario {
                ClaimOutcome::Undefined(_) => "undefined".to_string(),
                o => o.describe(),
            });
        }
        rows.push(row);
    }
    out += &aligned_with(&rows, 1);
    out.push('\n');
    for (c, t) in plan.claims.iter().zip(&a.claims) {
        let _ = writeln!(out, "{}: {}\n  {}", c.name, c.sentence, c.holds);
        if !t.deciders.is_empty() && ranks_told(a) {
            let named: Vec<String> = t
                .deciders
                .iter()
                .map(|&(p, r)| format!("{} (ρ {r:+.2})", plan.parameters[p].path))
                .collect();
            let _ = writeln!(out, "  decided most by: {}", named.join(", "));
        }
    }

    out
}

/// The tornado chart of every peak's sensitivity to each parameter (what the
/// parameters are called in the heading: `parameter`, or for named knees the
/// values in which they differ).
pub fn sensitivity_section(a: &Analysis, what: &str) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "\nSensitivity: Spearman's rank correlation ρ of each peak with each {what} over the knees\n(−1 to +1; the largest |ρ| first)\n"
    );
    for s in &a.sensitivities {
        out.push('\n');
        out += &a.tornado(s);
    }

    out
}

/// The samples that do not solve, per condition.
pub fn failures_section(a: &Analysis) -> String {
    let plan = &a.plan;
    let mut out = String::new();
    out.push_str("\nSamples that do not solve, over all studied knees\n\n");
    let mut rows = vec![
        [
            "condition",
            "samples",
            "infeasible",
            "knees",
            "unreachable",
            "knees",
        ]
        .map(String::from)
        .to_vec(),
    ];
    for (name, f) in plan.conditions.iter().zip(&a.failures) {
        rows.push(vec![
            name.clone(),
            f.samples.to_string(),
            format!("{} ({})", f.infeasible, percent(f.infeasible, f.samples)),
            f.infeasible_knees.to_string(),
            format!("{} ({})", f.unreachable, percent(f.unreachable, f.samples)),
            f.unreachable_knees.to_string(),
        ]);
    }
    out += &aligned_with(&rows, 1);
    out
}

/// The report as JSON (every ρ, not only the charts' rows).
pub fn to_json(a: &Analysis) -> Value {
    let plan = &a.plan;
    let num = |v: Option<f64>| v.map_or(Value::Null, Value::from);
    let peaks: Vec<Value> = a
        .spreads
        .iter()
        .map(|s| {
            json!({
                "condition": plan.conditions[s.condition],
                "output": plan.outputs[s.output],
                "knees": s.knees,
                "median": num(s.median),
                "p5": num(s.p5),
                "p95": num(s.p95),
                "scenario": num(s.scenario),
                "scenario_percentile": num(s.percentile),
            })
        })
        .collect();
    let claims: Vec<Value> = plan
        .claims
        .iter()
        .zip(&a.claims)
        .map(|(c, t)| {
            let undefined: serde_json::Map<String, Value> = t
                .undefined
                .iter()
                .map(|(w, n)| {
                    (
                        w.describe().replace(' ', "_").to_lowercase(),
                        Value::from(*n),
                    )
                })
                .collect();
            json!({
                "name": c.name,
                "sentence": c.sentence,
                "holds": c.holds,
                "knees_holding": t.holds,
                "knees_failing": t.fails,
                "knees_tied": t.ties,
                "fraction": num(t.fraction()),
                "undefined": undefined,
                "scenario": serde_json::to_value(t.scenario).expect("outcomes serialise"),
                "decided_most_by": t.deciders.iter().map(|&(p, r)| json!({
                    "parameter": plan.parameters[p].path, "rho": r
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    let sensitivity: Vec<Value> = a
        .sensitivities
        .iter()
        .map(|s| {
            let rho: serde_json::Map<String, Value> = plan
                .parameters
                .iter()
                .zip(&s.rho)
                .map(|(p, r)| (p.path.clone(), num(*r)))
                .collect();
            json!({
                "condition": plan.conditions[s.condition],
                "output": plan.outputs[s.output],
                "spearman_rho": rho,
            })
        })
        .collect();
    let failures: Vec<Value> = plan
        .conditions
        .iter()
        .zip(&a.failures)
        .map(|(name, f)| {
            json!({
                "condition": name,
                "samples": f.samples,
                "infeasible": f.infeasible,
                "knees_with_infeasible": f.infeasible_knees,
                "unreachable": f.unreachable,
                "knees_with_unreachable": f.unreachable_knees,
            })
        })
        .collect();
    json!({
        "scenario": plan.scenario,
        "source": plan.source,
        "bounds_table": plan.table,
        "samples": plan.samples,
        "seed": plan.seed,
        "claims_file": plan.claims_file,
        "tolerance": {"relative": plan.tolerance.relative, "absolute": plan.tolerance.absolute},
        "min_excess_att_mm": plan.min_excess_att_mm,
        "knees_to_compensate": a.to_compensate.iter().map(|&(c, n)| (plan.conditions[c].clone(), Value::from(n))).collect::<serde_json::Map<_, _>>(),
        "parameters": plan.parameters.iter().map(|p| json!({
            "path": p.path, "min": p.min, "max": p.max, "scenario": p.value
        })).collect::<Vec<_>>(),
        "knees_studied": a.studied,
        "knees_rejected": a.rejected,
        "first_rejection": a.first_rejection.as_ref().map(|(k, why)| json!({"knee": k, "why": why})),
        "peaks": peaks,
        "claims": claims,
        "sensitivity": sensitivity,
        "failures": failures,
    })
}

#[cfg(test)]
mod tests;
