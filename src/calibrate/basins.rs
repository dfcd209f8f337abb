//! The fits a multi-start search found (docs/model.md §10.3): its starts
//! grouped into basins, each start's point within a small distance of its
//! basin's best, so that a user sees whether the answer is one fit or one of
//! several near-equal ones.

use super::calibration::Calibration;
use super::search::SearchResult;

/// Two fits are one basin when their points are this close: the root mean
/// square, over the free parameters, of their difference as a fraction of
/// each parameter's bounds (a chosen value: 2 % of the box).
pub const SAME_BASIN: f64 = 0.02;

/// A start within this fraction of the best cost counts as reaching it.
pub const NEAR_BEST: f64 = 0.01;

/// One basin: the starts that ended in it, its best cost, how many targets
/// its best point meets, and how far that point is from the best fit's.
#[derive(Debug, Clone, PartialEq)]
pub struct Basin {
    /// The starts (numbered from 1; start 1 is the scenario's own values).
    pub starts: Vec<usize>,
    pub cost: f64,
    /// Targets met by the basin's best point; `None` where the scenario
    /// rejects it.
    pub met: Option<usize>,
    /// From the best fit's point (0 for the best basin), as [`SAME_BASIN`]
    /// measures it.
    pub distance: f64,
    /// The basin's best point: the free parameters' values, unrounded.
    pub point: Vec<f64>,
}

/// The root mean square of `a − b` as fractions of the bounds.
pub fn distance(a: &[f64], b: &[f64], bounds: &[(f64, f64)]) -> f64 {
    let n = bounds.len().max(1) as f64;
    let sum: f64 = a
        .iter()
        .zip(b)
        .zip(bounds)
        .map(|((x, y), (lo, hi))| ((x - y) / (hi - lo)).powi(2))
        .sum();
    (sum / n).sqrt()
}

/// The starts of `result` grouped into basins, best first; each start joins
/// the first (best) basin whose best point is within [`SAME_BASIN`] of its
/// own.
pub fn basins(calibration: &Calibration, result: &SearchResult) -> Vec<Basin> {
    let bounds = calibration.bounds();
    let mut order: Vec<usize> = (0..result.starts.len()).collect();
    order.sort_by(|&i, &j| {
        result.starts[i]
            .cost
            .total_cmp(&result.starts[j].cost)
            .then(i.cmp(&j))
    });
    // Each basin: its best start's index, and its starts.
    let mut groups: Vec<(usize, Vec<usize>)> = Vec::new();
    for i in order {
        let point = &result.starts[i].best;
        match groups
            .iter_mut()
            .find(|(best, _)| distance(&result.starts[*best].best, point, &bounds) <= SAME_BASIN)
        {
            Some((_, starts)) => starts.push(i),
            None => groups.push((i, vec![i])),
        }
    }
    let best_point = &result.best;
    groups
        .into_iter()
        .map(|(best, mut starts)| {
            starts.sort_unstable();
            let point = &result.starts[best].best;
            let met = calibration
                .evaluate(point)
                .map(|e| calibration.targets_met(&e));
            Basin {
                starts: starts.iter().map(|s| s + 1).collect(),
                cost: result.starts[best].cost,
                met,
                distance: distance(point, best_point, &bounds),
                point: point.clone(),
            }
        })
        .collect()
}

/// How many starts ended within [`NEAR_BEST`] of the best cost.
pub fn near_best(result: &SearchResult) -> usize {
    result
        .starts
        .iter()
        .filter(|s| s.cost <= result.cost + NEAR_BEST * result.cost.abs())
        .count()
}

/// The basins as a table, with a line saying how many starts reached the best.
pub fn basin_table(basins: &[Basin], result: &SearchResult, targets: usize) -> String {
    let mut rows = vec![vec![
        "fit".to_string(),
        "starts".to_string(),
        "cost".to_string(),
        "targets met".to_string(),
        "distance from the best".to_string(),
    ]];
    for (k, b) in basins.iter().enumerate() {
        let starts: Vec<String> = b.starts.iter().map(usize::to_string).collect();
        rows.push(vec![
            (k + 1).to_string(),
            starts.join(", "),
            format!("{:.5}", b.cost),
            b.met
                .map_or("rejected".to_string(), |m| format!("{m} of {targets}")),
            format!("{:.3}", b.distance),
        ]);
    }
    format!(
        "{}{} of {} starts within {:.0}% of the best cost; {} distinct fit{} (points more than {:.0}% of the bounds apart, root mean square)\n",
        crate::format::aligned_with(&rows, 2),
        near_best(result),
        result.starts.len(),
        NEAR_BEST * 100.0,
        basins.len(),
        if basins.len() == 1 { "" } else { "s" },
        SAME_BASIN * 100.0
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_in_fractions_of_the_bounds() {
        let bounds = [(0.0, 10.0), (0.0, 1.0)];
        assert_eq!(distance(&[0.0, 0.0], &[0.0, 0.0], &bounds), 0.0);
        // 10 % of the first bound on one of two parameters.
        let d = distance(&[1.0, 0.5], &[0.0, 0.5], &bounds);
        assert!((d - (0.01f64 / 2.0).sqrt()).abs() < 1e-15, "{d}");
    }
}
