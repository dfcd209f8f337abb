//! One gait cycle cut from the tables: the two heel strikes (given, or where
//! a vertical force or contact column rises through its threshold), toe-off
//! (where it falls back, or given), and every quantity resampled linearly at
//! N evenly spaced times from one heel strike to the next.

use super::mapping::{Cut, Mapping, Quantity};
use super::table::Table;
use crate::error::{InputError, Location};

/// The cycle's events (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Events {
    pub heel_strikes: [f64; 2],
    pub toe_off: Option<f64>,
}

/// Where a column rises through `threshold` (`rising`) or falls through
/// it, at or after `after`: the times, interpolated between rows.
fn crossings(times: &[f64], values: &[f64], threshold: f64, rising: bool, after: f64) -> Vec<f64> {
    let mut found = Vec::new();
    for i in 1..values.len() {
        let (a, b) = (values[i - 1], values[i]);
        let crosses = if rising {
            a < threshold && b >= threshold
        } else {
            a >= threshold && b < threshold
        };
        if crosses {
            let t = times[i - 1] + (threshold - a) / (b - a) * (times[i] - times[i - 1]);
            if t >= after {
                found.push(t);
            }
        }
    }
    found
}

/// The cycle's heel strikes and toe-off: from `heel_strikes` where given
/// (the command line's), else from the mapping; the first cycle starting at
/// or after `after` (s) where a contact column finds them. Toe-off is
/// `toe_off` where given, else the mapping's, else where the contact column
/// falls back through its threshold within the cycle.
pub fn events(
    mapping: &Mapping,
    tables: &[&Table],
    times: &[Vec<f64>],
    given: Given,
) -> Result<Events, InputError> {
    let contact = mapping.contact.as_ref().map(|c| {
        let values: Vec<f64> = tables[c.table].rows.iter().map(|r| r[c.column]).collect();
        (c, values)
    });
    let heel_strikes = match (given.heel_strikes, &mapping.cut, &contact) {
        (Some(h), _, _) => h,
        (None, Some(Cut::Times(h)), _) => *h,
        (None, Some(Cut::Contact), Some((c, values))) => {
            let table = tables[c.table];
            let t = &times[c.table];
            let start = given.after.unwrap_or(t[0]);
            let rises = crossings(t, values, c.threshold, true, start);
            match rises.as_slice() {
                [a, b, ..] => [*a, *b],
                _ => {
                    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    return Err(InputError::new(
                        Location {
                            file: table.file.clone(),
                            line: Some(table.header_line),
                            column: Some(c.column + 1),
                        },
                        Some(&table.columns[c.column]),
                        format!(
                            "no heel strike in range: the column rises through {} {} \
                             between {} s and {} s, where two heel strikes are needed \
                             (its largest value is {}); give the heel strikes' times with \
                             --heel-strikes START,END, or another threshold",
                            shown(c.threshold),
                            match rises.len() {
                                0 => "nowhere".to_string(),
                                n => format!("{n} time"),
                            },
                            shown(start),
                            shown(t[t.len() - 1]),
                            shown(max)
                        ),
                    ));
                }
            }
        }
        _ => {
            return Err(InputError::new(
                Location::file(&mapping.file),
                Some("cycle"),
                "the mapping gives neither [cycle] heel-strikes-s nor [cycle] contact, \
                 and no --heel-strikes was given: kneesim cannot tell where the cycle is",
            ));
        }
    };
    let toe_off = given.toe_off.or(mapping.toe_off_s).or_else(|| {
        contact.and_then(|(c, values)| {
            crossings(
                &times[c.table],
                &values,
                c.threshold,
                false,
                heel_strikes[0],
            )
            .into_iter()
            .find(|&x| x < heel_strikes[1])
        })
    });
    if let Some(t) = toe_off
        && !(heel_strikes[0] < t && t < heel_strikes[1])
    {
        // Given on the command line, or by the mapping's [cycle].
        let (location, field) = if given.toe_off.is_some() {
            (Location::file("--toe-off"), None)
        } else {
            (Location::file(&mapping.file), Some("cycle.toe-off-s"))
        };
        return Err(InputError::new(
            location,
            field,
            format!(
                "toe-off at {} s lies outside the cycle, from {} s to {} s: give a time between \
                 its heel strikes",
                shown(t),
                shown(heel_strikes[0]),
                shown(heel_strikes[1])
            ),
        ));
    }
    Ok(Events {
        heel_strikes,
        toe_off,
    })
}

/// What the command line gives of the cycle.
#[derive(Debug, Clone, Copy, Default)]
pub struct Given {
    /// The heel strikes' times (s).
    pub heel_strikes: Option<[f64; 2]>,
    /// Toe-off's time (s).
    pub toe_off: Option<f64>,
    /// With a contact column: the first cycle starting at or after this time (s).
    pub after: Option<f64>,
}

/// A number as a message shows it: to 6 significant digits.
fn shown(v: f64) -> String {
    crate::format::round_significant(v, 6).to_string()
}

/// `samples` evenly spaced times from one heel strike to the next.
pub fn sample_times(events: &Events, samples: usize) -> Vec<f64> {
    let [start, end] = events.heel_strikes;
    (0..samples)
        .map(|k| start + (end - start) * k as f64 / (samples - 1) as f64)
        .collect()
}

/// A quantity's value at a table's row: `scale · (Σ wᵢ cᵢ + offset)`.
pub fn value_at_row(q: &Quantity, row: &[f64]) -> f64 {
    let sum: f64 = q.terms.iter().map(|&(j, w)| w * row[j]).sum();
    q.scale * (sum + q.offset)
}

/// A quantity at `time`, interpolated linearly between the table's rows;
/// an error where the time lies outside the table.
pub fn value_at(
    q: &Quantity,
    table: &Table,
    times: &[f64],
    time: f64,
    events: &Events,
) -> Result<f64, InputError> {
    interpolated(table, times, time, events, &q.column, |row| {
        value_at_row(q, row)
    })
}

/// `value` of the table's rows at `time`, interpolated linearly between
/// them; an error naming `what` the cycle needs there, the cycle and how to
/// choose another, where the time lies outside the table.
pub fn interpolated(
    table: &Table,
    times: &[f64],
    time: f64,
    events: &Events,
    what: &str,
    value: impl Fn(&[f64]) -> f64,
) -> Result<f64, InputError> {
    let (first, last) = (times[0], times[times.len() - 1]);
    // A time a rounding error past an end is the end.
    let slack = 1e-9 * (last - first);
    if time < first - slack || time > last + slack {
        let [start, end] = events.heel_strikes;
        return Err(InputError::new(
            table.location(None, None),
            Some(what),
            format!(
                "the cycle from {} s to {} s needs {what} at {} s, but {} runs from {} s to {} s \
                 only: choose a cycle inside it with --after SECONDS (the first heel strike at or \
                 after it) or --heel-strikes START,END",
                shown(start),
                shown(end),
                shown(time),
                table.file,
                shown(first),
                shown(last)
            ),
        ));
    }
    let time = time.clamp(first, last);
    let i = times
        .partition_point(|&t| t <= time)
        .clamp(1, times.len() - 1);
    let (t0, t1) = (times[i - 1], times[i]);
    let (v0, v1) = (value(&table.rows[i - 1]), value(&table.rows[i]));
    let f = (time - t0) / (t1 - t0);
    Ok(if f == 0.0 {
        v0
    } else if f == 1.0 {
        v1
    } else {
        v0 + f * (v1 - v0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossings_are_interpolated_between_rows() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let v = [0.0, 40.0, 40.0, 0.0, 40.0];
        assert_eq!(crossings(&t, &v, 20.0, true, 0.0), [0.5, 3.5]);
        assert_eq!(crossings(&t, &v, 20.0, false, 0.0), [2.5]);
        assert_eq!(crossings(&t, &v, 20.0, true, 1.0), [3.5]);
        // A crossing exactly at a row is that row's time.
        assert_eq!(
            crossings(&t, &[0.0, 20.0, 30.0, 20.0, 0.0], 20.0, false, 0.0),
            [3.0]
        );
    }
}
