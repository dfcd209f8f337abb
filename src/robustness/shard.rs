//! Shards (docs/model.md §11.4): the K-th of N disjoint, contiguous slices of
//! a run's knees, so that many machines can share one run; and their raw
//! results as JSON lines — first a header with the shard and the run's plan,
//! then one knee per line — which merge back into the unsharded run's
//! records exactly (numbers are written so that they read back to the same
//! bits).

use std::collections::BTreeMap;
use std::io::Write;
use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::record::{ConditionRecord, KneeRecord, KneeResult, KneeStudy, Plan};
use super::sampling::LatinHypercube;
use crate::error::{InputError, Location};
use crate::outputs;

/// The header line's format tag, for sampled knees.
pub const FORMAT: &str = "kneesim robustness shard 3";
/// The header line's format tag for named knees (`--knees`): a format of its
/// own, so that a kneesim that does not know named knees refuses the shard
/// rather than reading it as sampled.
pub const NAMED_FORMAT: &str = "kneesim robustness shard 4, named knees";

/// One slice of a run: the `index`-th (from 1) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole run as one shard.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Parses `K/N`, with 1 ≤ K ≤ N.
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = || format!("--shard {text:?}: expected K/N with 1 ≤ K ≤ N, such as 3/8");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }

    /// Its knees among `samples`: every knee in exactly one shard, the
    /// shards' sizes within one of each other.
    pub fn knees(&self, samples: usize) -> Range<usize> {
        // In 128 bits: `samples * k` need not fit a usize.
        let at = |k: usize| (samples as u128 * k as u128 / self.count.max(1) as u128) as usize;
        at(self.index.saturating_sub(1))..at(self.index)
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[derive(Serialize, Deserialize)]
struct Header {
    format: String,
    shard: Shard,
    plan: Plan,
}

/// Writes a shard's first line, which its records follow one a line
/// ([`write_record`]): a shard written as its knees are studied.
pub fn write_header(out: &mut dyn Write, shard: Shard, plan: &Plan) -> std::io::Result<()> {
    let header = Header {
        format: if plan.is_named() {
            NAMED_FORMAT
        } else {
            FORMAT
        }
        .to_string(),
        shard,
        plan: plan.clone(),
    };
    writeln!(out, "{}", json_line(&header))
}

/// Writes one knee's record of a shard.
pub fn write_record(out: &mut dyn Write, record: &KneeRecord) -> std::io::Result<()> {
    writeln!(out, "{}", json_line(record))
}

fn json_line(value: &impl Serialize) -> String {
    serde_json::to_string(value).expect("records always serialise")
}

/// A shard as read back.
#[derive(Debug, Clone, PartialEq)]
pub struct ShardFile {
    pub file: String,
    pub shard: Shard,
    pub plan: Plan,
    pub records: Vec<KneeRecord>,
}

/// Reads a shard's raw results, checking that every part fits the header's
/// plan (every knee's values, conditions, peaks and claim outcomes as many as
/// the plan has); an error names the file, line and field.
pub fn read(file: &str, text: &str) -> Result<ShardFile, InputError> {
    let at = |line: usize, column: Option<usize>| Location {
        file: file.to_string(),
        line: Some(line),
        column,
    };
    let mut lines = text.lines().enumerate();
    let not_a_shard = || {
        InputError::new(
            at(1, None),
            None,
            "not a shard of `kneesim robustness --shard K/N` (its first line is not a shard header)",
        )
    };
    let (_, first) = lines.next().ok_or_else(not_a_shard)?;
    let value: serde_json::Value = serde_json::from_str(first).map_err(|_| not_a_shard())?;
    let format = value
        .get("format")
        .and_then(serde_json::Value::as_str)
        .ok_or_else(not_a_shard)?;
    if format != FORMAT && format != NAMED_FORMAT {
        return Err(InputError::new(
            at(1, None),
            Some("format"),
            format!(
                "a shard of format {format:?}; this kneesim reads {FORMAT:?} and {NAMED_FORMAT:?}"
            ),
        ));
    }
    let header: Header = serde_json::from_str(first).map_err(|e| {
        InputError::new(
            at(1, Some(e.column())),
            None,
            format!("the shard header does not read: {}", json_message(&e)),
        )
    })?;
    check_header(&header).map_err(|(field, m)| InputError::new(at(1, None), Some(&field), m))?;
    let plan = &header.plan;
    // Each knee is drawn from the seed and its index alone: its record's
    // values can be drawn again and compared.
    let bounds: Vec<(f64, f64)> = plan.parameters.iter().map(|p| (p.min, p.max)).collect();
    let sampler = LatinHypercube::new(&bounds, plan.samples, plan.seed);
    let mut records: Vec<KneeRecord> = Vec::new();
    let mut record_lines = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let record: KneeRecord = serde_json::from_str(line).map_err(|e| {
            InputError::new(
                at(i + 1, Some(e.column())),
                None,
                format!("not a knee's record: {}", json_message(&e)),
            )
        })?;
        check_record(plan, &record).map_err(|(field, m)| {
            InputError::new(
                at(i + 1, None),
                Some(&field),
                format!("knee {}: {m}", record.knee),
            )
        })?;
        records.push(record);
        record_lines.push(i + 1);
    }
    let expected = header.shard.knees(plan.samples);
    let knees: Vec<usize> = records.iter().map(|r| r.knee).collect();
    if !knees.iter().copied().eq(expected.clone()) {
        // The first record out of place, or the end of the file.
        let wrong = knees
            .iter()
            .zip(expected.clone())
            .position(|(&k, e)| k != e)
            .or((knees.len() > expected.len()).then_some(expected.len()));
        let location = match wrong {
            Some(j) => at(record_lines[j], None),
            None => Location::file(file),
        };
        return Err(InputError::new(
            location,
            None,
            format!(
                "shard {} of {} knees should hold knees {}..{} in order, and holds {}{}",
                header.shard,
                plan.samples,
                expected.start,
                expected.end,
                count(knees.len(), "record"),
                if knees.is_empty() {
                    String::new()
                } else {
                    format!(" ({}..={})", knees[0], knees[knees.len() - 1])
                }
            ),
        ));
    }
    // The shard holds its knees: each holds the values drawn for it.
    for (record, &line) in records.iter().zip(&record_lines) {
        check_values(plan, &sampler, record).map_err(|(field, m)| {
            InputError::new(
                at(line, None),
                Some(&field),
                format!("knee {}: {m}", record.knee),
            )
        })?;
    }
    Ok(ShardFile {
        file: file.to_string(),
        shard: header.shard,
        plan: header.plan,
        records,
    })
}

/// serde_json's message without its position (the location gives it), as a
/// person reads it.
fn json_message(e: &serde_json::Error) -> String {
    let message = e.to_string();
    let message = match message.rfind(" at line ") {
        Some(i) => &message[..i],
        None => &message,
    };
    if message.starts_with("number out of range") {
        "a number too large to read (beyond ±1.8e308)".to_string()
    } else if message.starts_with("EOF while parsing") {
        "the line ends before the record does (is the file cut short?)".to_string()
    } else {
        crate::checks::humanise(message)
    }
}

/// `1 value`, `31 values`.
fn count(n: usize, what: &str) -> String {
    if n == 1 {
        format!("1 {what}")
    } else {
        format!("{n} {what}s")
    }
}

/// A problem in a shard: the dotted field and what is wrong.
type Misfit = (String, String);

/// The header: a shard of a run of one or more knees, its plan consistent
/// with itself (the scenario's own study as the plan has it).
fn check_header(header: &Header) -> Result<(), Misfit> {
    let misfit = |field: &str, m: String| Err((field.to_string(), m));
    let Shard { index, count: n } = header.shard;
    if n == 0 {
        return misfit(
            "shard.count",
            "a run cut into 0 shards: expected 1 or more".into(),
        );
    }
    if index == 0 || index > n {
        return misfit(
            "shard.index",
            format!("shard {index} of {n}: expected a shard from 1 to {n}"),
        );
    }
    let plan = &header.plan;
    if plan.samples == 0 {
        return misfit(
            "plan.samples",
            "a run of 0 knees: expected 1 or more".into(),
        );
    }
    let hex = &plan.scenario_sha256;
    if hex.len() != 64 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
        return misfit(
            "plan.scenario_sha256",
            format!(
                "expected the SHA-256 of the scenario's text, 64 hexadecimal digits, found {hex:?}"
            ),
        );
    }
    let named = header.format == NAMED_FORMAT;
    if named != plan.is_named() {
        return misfit(
            "plan.knees",
            format!(
                "a shard of format {:?} with {} named knees",
                header.format,
                plan.knees.len()
            ),
        );
    }
    if plan.is_named() && plan.knees.len() != plan.samples {
        return misfit(
            "plan.knees",
            format!(
                "{} named, and the plan counts {} knees",
                plan.knees.len(),
                plan.samples
            ),
        );
    }
    for (k, knee) in plan.knees.iter().enumerate() {
        let field = format!("plan.knees[{k}]");
        if plan.knees[..k]
            .iter()
            .any(|other| other.label == knee.label)
        {
            return misfit(&field, format!("the label {:?} again", knee.label));
        }
        if knee.values.len() != plan.parameters.len() {
            return misfit(
                &format!("{field}.values"),
                format!(
                    "{}, the plan has {}",
                    count(knee.values.len(), "value"),
                    count(plan.parameters.len(), "parameter")
                ),
            );
        }
        for (p, (v, parameter)) in knee.values.iter().zip(&plan.parameters).enumerate() {
            if !(parameter.min..=parameter.max).contains(v) {
                return misfit(
                    &format!("{field}.values[{p}]"),
                    format!(
                        "{} = {v} lies outside the knees' range [{}, {}]",
                        parameter.path, parameter.min, parameter.max
                    ),
                );
            }
        }
    }
    // Named knees need not differ in any number (only in their gait data).
    if plan.parameters.is_empty() && !plan.is_named() {
        return misfit(
            "plan.parameters",
            "no parameters: a run samples one or more".into(),
        );
    }
    for (i, p) in plan.parameters.iter().enumerate() {
        if p.path.is_empty() || p.min > p.max {
            return misfit(
                &format!("plan.parameters[{i}]"),
                format!(
                    "expected a dotted path with bounds min ≤ max, found {:?} [{}, {}]",
                    p.path, p.min, p.max
                ),
            );
        }
    }
    for (i, o) in plan.outputs.iter().enumerate() {
        if outputs::find(o).is_none() {
            return misfit(
                &format!("plan.outputs[{i}]"),
                format!("unknown output {o:?}: not a column of `kneesim solve`"),
            );
        }
    }
    let reference = &plan.reference;
    check_study(plan, reference, "plan.reference", None)
        .map_err(|(field, m)| (field, format!("the scenario's own study: {m}")))?;
    for (c, r) in reference.conditions.iter().enumerate() {
        if samples(r).is_none() {
            return misfit(
                &format!("plan.reference.conditions[{c}]"),
                format!(
                    "the scenario's own study: condition {:?} counts too many samples to add up",
                    plan.conditions[c]
                ),
            );
        }
    }
    Ok(())
}

/// A knee's values are the ones the run's seed draws for it: within the
/// plan's bounds, and each the very value drawn (a record edited after the
/// run would change the merged report's sensitivities unseen).
fn check_values(plan: &Plan, sampler: &LatinHypercube, record: &KneeRecord) -> Result<(), Misfit> {
    if record.knee >= plan.samples {
        return Err((
            "knee".into(),
            format!("the run samples {} knees, from 0", plan.samples),
        ));
    }
    // A named knee's values are the plan's; a sampled knee's, the seed's.
    let drawn = match plan.knees.get(record.knee) {
        Some(named) => named.values.clone(),
        None => sampler.point(record.knee),
    };
    for (j, ((value, expected), p)) in record
        .values
        .iter()
        .zip(&drawn)
        .zip(&plan.parameters)
        .enumerate()
    {
        if !(p.min..=p.max).contains(value) {
            return Err((
                format!("values[{j}]"),
                format!(
                    "{} = {value} lies outside the plan's bounds [{}, {}]",
                    p.path, p.min, p.max
                ),
            ));
        }
        if value != expected {
            return Err((
                format!("values[{j}]"),
                format!(
                    "{} = {value} is not the value {} for this knee ({expected}): the record was changed after the run",
                    p.path,
                    if plan.is_named() {
                        "the run read from its file"
                    } else {
                        "the run's seed draws"
                    }
                ),
            ));
        }
    }
    Ok(())
}

/// A condition's sample count, where it does not overflow.
fn samples(r: &ConditionRecord) -> Option<usize> {
    r.solved
        .checked_add(r.infeasible)?
        .checked_add(r.unreachable)
}

/// A knee's record: as many values as the plan has parameters, and its study
/// as the plan has it.
fn check_record(plan: &Plan, record: &KneeRecord) -> Result<(), Misfit> {
    let (n, m) = (record.values.len(), plan.parameters.len());
    if n != m {
        return Err((
            "values".into(),
            format!(
                "{}, the plan has {}",
                count(n, "value"),
                count(m, "parameter")
            ),
        ));
    }
    match &record.result {
        // Named knees may walk different gait cycles, of different lengths.
        KneeResult::Studied(study) => check_study(
            plan,
            study,
            "result.studied",
            (!plan.is_named()).then_some(&plan.reference),
        ),
        KneeResult::Rejected(_) => Ok(()),
    }
}

/// A study as the plan has it: every condition, every followed output's peak
/// in each, every claim's outcome; with `reference`, each condition's sample
/// count the reference's (every knee is solved over the same gait cycle).
fn check_study(
    plan: &Plan,
    study: &KneeStudy,
    prefix: &str,
    reference: Option<&KneeStudy>,
) -> Result<(), Misfit> {
    let (n, m) = (study.conditions.len(), plan.conditions.len());
    if n != m {
        return Err((
            format!("{prefix}.conditions"),
            format!(
                "{}, the plan has {} ({})",
                count(n, "condition"),
                count(m, "condition"),
                plan.conditions.join(", ")
            ),
        ));
    }
    for (c, (record, name)) in study.conditions.iter().zip(&plan.conditions).enumerate() {
        let (n, m) = (record.peaks.len(), plan.outputs.len());
        if n != m {
            return Err((
                format!("{prefix}.conditions[{c}].peaks"),
                format!(
                    "{} in condition {name:?}, the plan follows {}",
                    count(n, "peak"),
                    count(m, "output")
                ),
            ));
        }
        let expected = reference.and_then(|r| samples(&r.conditions[c]));
        if reference.is_some() && samples(record) != expected {
            return Err((
                format!("{prefix}.conditions[{c}]"),
                format!(
                    "condition {name:?} counts {} samples (solved, infeasible and unreachable), the scenario's own study {}",
                    samples(record).map_or("too many".to_string(), |s| s.to_string()),
                    expected.map_or("too many".to_string(), |s| s.to_string())
                ),
            ));
        }
    }
    let (n, m) = (study.claims.len(), plan.claims.len());
    if n != m {
        return Err((
            format!("{prefix}.claims"),
            format!(
                "{}, the plan has {}",
                count(n, "claim outcome"),
                count(m, "claim")
            ),
        ));
    }
    Ok(())
}

/// Why shards do not merge into one run.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum MergeError {
    #[error("no shards to merge")]
    Empty,
    #[error(
        "{file}: a shard of another run than {first}'s (scenario, bounds, seed, samples or claims differ)"
    )]
    OtherRun { file: String, first: String },
    #[error("{file}: shard {shard}, but {first} is one of {count}")]
    OtherCount {
        file: String,
        shard: String,
        first: String,
        count: usize,
    },
    #[error("{file}: shard {shard} again (first in {earlier})")]
    Twice {
        file: String,
        shard: String,
        earlier: String,
    },
    #[error("shard {missing} of {count} is missing")]
    Missing { missing: String, count: usize },
}

/// The shards of one run, in any order, as its plan and every knee's record
/// in order: what the unsharded run would have.
pub fn merge(mut shards: Vec<ShardFile>) -> Result<(Plan, Vec<KneeRecord>), MergeError> {
    let first = shards.first().ok_or(MergeError::Empty)?.clone();
    let count = first.shard.count;
    // By index, not a slot for each of `count`: a header may claim any count.
    let mut seen: BTreeMap<usize, String> = BTreeMap::new();
    for s in &shards {
        if s.plan != first.plan {
            return Err(MergeError::OtherRun {
                file: s.file.clone(),
                first: first.file.clone(),
            });
        }
        if s.shard.count != count {
            return Err(MergeError::OtherCount {
                file: s.file.clone(),
                shard: s.shard.to_string(),
                first: first.file.clone(),
                count,
            });
        }
        if let Some(earlier) = seen.get(&s.shard.index) {
            return Err(MergeError::Twice {
                file: s.file.clone(),
                shard: s.shard.to_string(),
                earlier: earlier.clone(),
            });
        }
        seen.insert(s.shard.index, s.file.clone());
    }
    if let Some(k) = (1..=count).find(|k| !seen.contains_key(k)) {
        return Err(MergeError::Missing {
            missing: format!("{k}/{count}"),
            count,
        });
    }
    shards.sort_by_key(|s| s.shard.index);
    let records = shards.into_iter().flat_map(|s| s.records).collect();
    Ok((first.plan, records))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_cover_every_knee_once() {
        for samples in [0, 1, 5, 1000] {
            for count in [1, 3, 7] {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.knees(samples);
                    assert_eq!(r.start, next);
                    assert!(r.len() <= samples / count + 1);
                    next = r.end;
                }
                assert_eq!(next, samples);
            }
        }
    }

    #[test]
    fn any_count_of_any_samples_gives_a_range_without_overflow() {
        let whole = Shard {
            index: 2,
            count: usize::MAX,
        };
        assert_eq!(whole.knees(usize::MAX), 1..2);
        let last = Shard { index: 3, count: 3 };
        assert_eq!(last.knees(usize::MAX).end, usize::MAX);
    }

    #[test]
    fn a_shard_of_a_huge_count_is_missing_the_others_without_a_slot_for_each() {
        let text = include_str!("../../tests/fixtures/shards/valid/1-of-2.jsonl");
        let mut s = read("1-of-2.jsonl", text).unwrap();
        s.shard.count = usize::MAX;
        let e = merge(vec![s]).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("shard 2/{} of {} is missing", usize::MAX, usize::MAX)
        );
    }

    #[test]
    fn shards_parse_as_k_of_n() {
        assert_eq!(Shard::parse("3/7"), Ok(Shard { index: 3, count: 7 }));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
