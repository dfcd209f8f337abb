//! Sweeps: the study at every point of a grid of scenario numbers, each
//! addressed by its dotted path (`plateau.slope-deg`,
//! `conditions[2].activation.compensate.fraction`), run in parallel.
//!
//! Every point is written into the scenario's text and loaded again before
//! any work, so a value the scenario refuses is an error naming its axis, and
//! each point's study is exactly what that edited file would give. The
//! results as CSV, JSON or a table are in `table`.

pub mod table;

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::scenario::{Scenario, ScenarioDocument};
use crate::study::StudyResult;

/// One varied number: its path and the values it takes.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The `--vary` argument as given, for messages and headers.
    pub argument: String,
    pub path: String,
    pub values: Vec<f64>,
}

/// Why a sweep cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    #[error("--vary {argument:?}: {message}")]
    Axis { argument: String, message: String },
    #[error("--vary {argument:?}: at {path} = {value}: {message}")]
    Value {
        argument: String,
        path: String,
        value: f64,
        message: String,
    },
    #[error("a sweep needs at least one --vary PATH=START:STOP:STEP")]
    NoAxis,
    #[error(
        "the grid has {points} points ({sizes}), more than the {max} allowed (a study each, all held in memory); give --max-points {points} to run it anyway"
    )]
    TooLarge {
        points: String,
        sizes: String,
        max: usize,
    },
}

/// The most points a range may have: a guard against a step typed too small.
pub const MAX_POINTS: usize = 100_000;

/// The most points a whole grid may have unless asked for more: a study
/// each (a few milliseconds), and every point's scenario held in memory
/// (about 100 kB each), so 10 000 points are a minute's work and a gigabyte.
pub const MAX_GRID_POINTS: usize = 10_000;

/// The number of points of the grid of `axes`, or an error where it is more
/// than `max`.
pub fn grid_size(axes: &[Axis], max: usize) -> Result<usize, SweepError> {
    let sizes: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
    let total = sizes
        .iter()
        .try_fold(1usize, |n, &s| n.checked_mul(s).filter(|&t| t <= max));
    total.ok_or_else(|| {
        let product: f64 = sizes.iter().map(|&s| s as f64).product();
        SweepError::TooLarge {
            points: format!("{product:.0}"),
            sizes: sizes
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(" × "),
            max,
        }
    })
}

impl Axis {
    /// The values `START, START + STEP, …` up to `STOP` (included where it
    /// falls on the grid, within a millionth of a step).
    pub fn new(
        argument: &str,
        path: &str,
        start: f64,
        stop: f64,
        step: f64,
    ) -> Result<Self, SweepError> {
        let bad = |message: String| SweepError::Axis {
            argument: argument.to_string(),
            message,
        };
        if ![start, stop, step].iter().all(|v| v.is_finite()) {
            return Err(bad("START, STOP and STEP must be finite numbers".into()));
        }
        if step <= 0.0 {
            return Err(bad(format!("expected a STEP > 0, found {step}")));
        }
        if stop < start {
            return Err(bad(format!(
                "the range is empty: STOP ({stop}) is below START ({start})"
            )));
        }
        let intervals = ((stop - start) / step + 1e-6).floor();
        if intervals + 1.0 > MAX_POINTS as f64 {
            return Err(bad(format!(
                "{} points; at most {MAX_POINTS} on one axis",
                intervals + 1.0
            )));
        }
        // Each value from the start and its index, so that steps do not drift;
        // written with the fewest digits that say it (0.30000000000000004 is 0.3).
        let values = (0..=intervals as usize)
            .map(|k| crate::format::round_significant(start + k as f64 * step, 12))
            .collect();
        Ok(Self {
            argument: argument.to_string(),
            path: path.to_string(),
            values,
        })
    }

    /// Parses `PATH=START:STOP:STEP`.
    pub fn parse(argument: &str) -> Result<Self, SweepError> {
        let bad = |message: &str| SweepError::Axis {
            argument: argument.to_string(),
            message: message.to_string(),
        };
        let (path, range) = argument
            .split_once('=')
            .ok_or_else(|| bad("expected PATH=START:STOP:STEP"))?;
        let numbers: Vec<&str> = range.split(':').collect();
        let [start, stop, step] = numbers[..] else {
            return Err(bad("expected START:STOP:STEP after the `=`"));
        };
        let number = |text: &str, what: &str| {
            text.trim()
                .parse::<f64>()
                .map_err(|_| bad(&format!("{what} {text:?} is not a number")))
        };
        Self::new(
            argument,
            path.trim(),
            number(start, "START")?,
            number(stop, "STOP")?,
            number(step, "STEP")?,
        )
    }
}

/// A grid point: one value per axis, and the scenario with them written in.
#[derive(Debug, Clone)]
pub struct Point {
    pub values: Vec<f64>,
    pub scenario: Scenario,
}

/// Every point of the grid of `axes` (the first axis varies slowest), each
/// written into `scenario`'s text and loaded: any path or value the scenario
/// refuses is an error before any study is run.
pub fn points(scenario: &Scenario, axes: &[Axis]) -> Result<Vec<Point>, SweepError> {
    points_within(scenario, axes, MAX_GRID_POINTS)
}

/// As [`points`], for a grid of at most `max` points.
pub fn points_within(
    scenario: &Scenario,
    axes: &[Axis],
    max: usize,
) -> Result<Vec<Point>, SweepError> {
    if axes.is_empty() {
        return Err(SweepError::NoAxis);
    }
    grid_size(axes, max)?;
    let base = scenario.document();
    for (k, axis) in axes.iter().enumerate() {
        base.clone()
            .number(&axis.path)
            .map_err(|e| SweepError::Axis {
                argument: axis.argument.clone(),
                message: e.to_string(),
            })?;
        if let Some(first) = axes[..k].iter().find(|a| a.path == axis.path) {
            return Err(SweepError::Axis {
                argument: axis.argument.clone(),
                message: format!(
                    "`{}` is varied twice (first by --vary {:?})",
                    axis.path, first.argument
                ),
            });
        }
    }
    let mut combinations: Vec<Vec<f64>> = vec![Vec::new()];
    for axis in axes {
        combinations = combinations
            .into_iter()
            .flat_map(|c| {
                axis.values.iter().map(move |&v| {
                    let mut next = c.clone();
                    next.push(v);
                    next
                })
            })
            .collect();
    }
    combinations
        .into_par_iter()
        .map(|values| {
            let scenario = with_values(scenario, &base, axes, &values)?;
            Ok(Point { values, scenario })
        })
        .collect()
}

/// `scenario` with `values` written at the axes' paths.
fn with_values(
    scenario: &Scenario,
    base: &ScenarioDocument,
    axes: &[Axis],
    values: &[f64],
) -> Result<Scenario, SweepError> {
    let mut doc = base.clone();
    for (axis, &value) in axes.iter().zip(values) {
        let refused = |message: String| SweepError::Value {
            argument: axis.argument.clone(),
            path: axis.path.clone(),
            value,
            message,
        };
        doc.set_number(&axis.path, value, None)
            .map_err(|e| refused(e.to_string()))?;
    }
    scenario.reparse_document(&mut doc).map_err(|e| {
        // The axis whose path the scenario names in its complaint, else the first.
        let axis = e
            .field
            .as_deref()
            .and_then(|f| axes.iter().position(|a| field_of(&a.path) == f))
            .unwrap_or(0);
        SweepError::Value {
            argument: axes[axis].argument.clone(),
            path: axes[axis].path.clone(),
            value: values[axis],
            message: e.message,
        }
    })
}

/// The field a path's errors name: the path without a coordinate's index
/// (`condyle.centre-mm[0]` is reported as `condyle.centre-mm`).
fn field_of(path: &str) -> &str {
    match path.rsplit_once('[') {
        Some((head, tail)) if tail.ends_with(']') && !tail.contains('.') => head,
        _ => path,
    }
}

/// Runs the study at every point, in parallel, and maps each with `what`;
/// `done` counts the points finished, for a progress report. Results are in
/// the points' order whatever the scheduling.
pub fn run<T: Send>(
    points: &[Point],
    done: &AtomicUsize,
    what: impl Fn(&Point, StudyResult) -> T + Sync,
) -> Vec<T> {
    run_unless(points, done, &|| false, what).unwrap_or_default()
}

/// As [`run`], given up (`None`) once `stale` says so: each point asks
/// before its study, so that work no one waits for stops within a study.
pub fn run_unless<T: Send>(
    points: &[Point],
    done: &AtomicUsize,
    stale: &(dyn Fn() -> bool + Sync),
    what: impl Fn(&Point, StudyResult) -> T + Sync,
) -> Option<Vec<T>> {
    points
        .par_iter()
        .map(|p| {
            if stale() {
                return None;
            }
            let result = what(p, p.scenario.run_study());
            done.fetch_add(1, Ordering::Relaxed);
            Some(result)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_land_on_their_grid() {
        let a = Axis::parse("x=0:1:0.1").unwrap();
        assert_eq!(a.values.len(), 11);
        assert_eq!(a.values[3], 0.3);
        assert_eq!(a.values[10], 1.0);
        let a = Axis::parse("plateau.slope-deg = 4 : 12 : 3").unwrap();
        assert_eq!(a.path, "plateau.slope-deg");
        assert_eq!(a.values, [4.0, 7.0, 10.0]);
        assert_eq!(Axis::parse("x=2:2:1").unwrap().values, [2.0]);
        for bad in [
            "x",
            "x=1:2",
            "x=a:2:1",
            "x=2:1:1",
            "x=0:1:0",
            "x=0:1:-1",
            "x=0:1e9:1e-9",
        ] {
            assert!(
                matches!(Axis::parse(bad), Err(SweepError::Axis { .. })),
                "{bad}"
            );
        }
    }

    #[test]
    fn a_grid_too_large_is_refused_before_it_is_built() {
        let s = Scenario::embedded();
        let big = [
            Axis::parse("plateau.slope-deg=0:9.999:0.001").unwrap(),
            Axis::parse("condyle.tilt-deg=-5:4.999:0.001").unwrap(),
        ];
        assert_eq!(grid_size(&big[..1], MAX_GRID_POINTS).unwrap(), 10_000);
        let e = points(&s, &big).unwrap_err();
        assert!(matches!(e, SweepError::TooLarge { .. }), "{e}");
        let text = e.to_string();
        assert!(text.contains("100000000 points (10000 × 10000)"), "{text}");
        assert!(text.contains("--max-points 100000000"), "{text}");
        // The product of many axes does not overflow.
        let many = vec![Axis::parse("x=0:99999:1").unwrap(); 6];
        assert!(matches!(
            grid_size(&many, usize::MAX),
            Err(SweepError::TooLarge { .. })
        ));
        assert_eq!(grid_size(&big, 100_000_000).unwrap(), 100_000_000);
    }

    #[test]
    fn every_point_is_checked_before_any_work() {
        let s = Scenario::embedded();
        let ok = points(&s, &[Axis::parse("plateau.slope-deg=6:10:2").unwrap()]).unwrap();
        assert_eq!(ok.len(), 3);
        assert!((ok[2].scenario.model.params.slope_rad - 10f64.to_radians()).abs() < 1e-12);
        let e = points(&s, &[Axis::parse("plateau.slope-deg=20:40:10").unwrap()]).unwrap_err();
        assert!(
            matches!(&e, SweepError::Value { value, .. } if *value == 40.0),
            "{e}"
        );
        assert!(e.to_string().contains("from -30 to 30"), "{e}");
        let e = points(&s, &[Axis::parse("plateau.width=1:2:1").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("no such field"), "{e}");
        let grid = points(
            &s,
            &[
                Axis::parse("plateau.slope-deg=6:10:2").unwrap(),
                Axis::parse("conditions[2].activation.compensate.fraction=0:1:0.5").unwrap(),
            ],
        )
        .unwrap();
        assert_eq!(grid.len(), 9);
        assert_eq!(grid[1].values, [6.0, 0.5]);
        let twice = [
            Axis::parse("plateau.slope-deg=6:10:2").unwrap(),
            Axis::parse("plateau.slope-deg=7:8:1").unwrap(),
        ];
        let e = points(&s, &twice).unwrap_err();
        assert!(
            matches!(&e, SweepError::Axis { argument, .. } if argument == "plateau.slope-deg=7:8:1"),
            "{e}"
        );
        assert!(e.to_string().contains("varied twice"), "{e}");
    }
}
