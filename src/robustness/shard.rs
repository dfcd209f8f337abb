//! Shards (docs/model.md §11.4): the K-th of N disjoint, contiguous slices of
//! a run's knees, so that many machines can share one run; and their raw
//! results as JSON lines — first a header with the shard and the run's plan,
//! then one knee per line — which merge back into the unsharded run's
//! records exactly (numbers are written so that they read back to the same
//! bits).

use std::io::Write;
use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::record::{KneeRecord, Plan};
use crate::error::{InputError, Location};

/// The header line's format tag.
pub const FORMAT: &str = "kneesim robustness shard 1";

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
        let at = |k: usize| samples * k / self.count;
        at(self.index - 1)..at(self.index)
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

/// Writes a shard's raw results.
pub fn write(
    mut out: impl Write,
    shard: Shard,
    plan: &Plan,
    records: &[KneeRecord],
) -> std::io::Result<()> {
    let header = Header {
        format: FORMAT.to_string(),
        shard,
        plan: plan.clone(),
    };
    writeln!(out, "{}", json_line(&header))?;
    for r in records {
        writeln!(out, "{}", json_line(r))?;
    }
    out.flush()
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

/// Reads a shard's raw results; an error names the file and line.
pub fn read(file: &str, text: &str) -> Result<ShardFile, InputError> {
    let at = |line: usize| Location {
        file: file.to_string(),
        line: Some(line),
        column: None,
    };
    let mut lines = text.lines().enumerate();
    let not_a_shard = || {
        InputError::new(
            at(1),
            None,
            "not a shard of `kneesim robustness --shard K/N` (its first line is not a shard header)",
        )
    };
    let (_, first) = lines.next().ok_or_else(not_a_shard)?;
    let header: Header = serde_json::from_str(first).map_err(|_| not_a_shard())?;
    if header.format != FORMAT {
        return Err(InputError::new(
            at(1),
            Some("format"),
            format!(
                "a shard of format {:?}; this kneesim reads {FORMAT:?}",
                header.format
            ),
        ));
    }
    let mut records = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let record: KneeRecord = serde_json::from_str(line)
            .map_err(|e| InputError::new(at(i + 1), None, format!("not a knee's record: {e}")))?;
        records.push(record);
    }
    let expected = header.shard.knees(header.plan.samples);
    let knees: Vec<usize> = records.iter().map(|r| r.knee).collect();
    if !knees.iter().copied().eq(expected.clone()) {
        return Err(InputError::new(
            Location::file(file),
            None,
            format!(
                "shard {} of {} knees should hold knees {}..{} in order, and holds {} records{}",
                header.shard,
                header.plan.samples,
                expected.start,
                expected.end,
                knees.len(),
                if knees.is_empty() {
                    String::new()
                } else {
                    format!(" ({}..={})", knees[0], knees[knees.len() - 1])
                }
            ),
        ));
    }
    Ok(ShardFile {
        file: file.to_string(),
        shard: header.shard,
        plan: header.plan,
        records,
    })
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
    let mut seen: Vec<Option<String>> = vec![None; count];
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
        let slot = &mut seen[s.shard.index - 1];
        if let Some(earlier) = slot {
            return Err(MergeError::Twice {
                file: s.file.clone(),
                shard: s.shard.to_string(),
                earlier: earlier.clone(),
            });
        }
        *slot = Some(s.file.clone());
    }
    if let Some(k) = seen.iter().position(Option::is_none) {
        return Err(MergeError::Missing {
            missing: format!("{}/{count}", k + 1),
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
    fn shards_parse_as_k_of_n() {
        assert_eq!(Shard::parse("3/7"), Ok(Shard { index: 3, count: 7 }));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
