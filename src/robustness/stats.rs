//! The statistics of a robustness study (docs/model.md §11.3): quantiles,
//! where a value falls among others, and Spearman's rank correlation.
//!
//! The sensitivity measure is Spearman's ρ between a parameter and a peak over
//! the sampled knees: the Pearson correlation of their ranks. It asks only
//! that the peak rise or fall with the parameter, not that it do so in a
//! straight line, so it is not misled by the model's thresholds (a ligament
//! going slack, a search reaching its cap) or by a few extreme knees, and it
//! needs no fitted model. With Latin hypercube samples the parameters are
//! nearly uncorrelated, so each ρ is that parameter's own share of the trend.

/// The `p`-quantile (`0 ≤ p ≤ 1`) of values sorted ascending, interpolating
/// linearly between order statistics (Hyndman and Fan's type 7, the default
/// of R and NumPy); `None` for no values.
pub fn quantile(sorted: &[f64], p: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let h = p.clamp(0.0, 1.0) * last as f64;
    let below = h.floor() as usize;
    let above = (below + 1).min(last);
    let (a, b) = (sorted[below], sorted[above]);
    // Equal neighbours give their value exactly, whatever the weight.
    Some(if a == b {
        a
    } else {
        a + (h - below as f64) * (b - a)
    })
}

/// Where `x` falls among `values`: the percentage of them below it, counting
/// those equal to it as half below; `None` for no values.
pub fn percentile_rank(values: &[f64], x: f64) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let below = values.iter().filter(|&&v| v < x).count() as f64;
    let equal = values.iter().filter(|&&v| v == x).count() as f64;
    Some(100.0 * (below + equal / 2.0) / values.len() as f64)
}

/// The ranks of values (1 for the smallest), ties sharing their mean rank.
pub fn ranks(values: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let mut out = vec![0.0; values.len()];
    let mut start = 0;
    while start < order.len() {
        let mut end = start + 1;
        while end < order.len() && values[order[end]] == values[order[start]] {
            end += 1;
        }
        // Positions start..end hold equal values: ranks start + 1 ..= end.
        let mean = (start + 1 + end) as f64 / 2.0;
        for &i in &order[start..end] {
            out[i] = mean;
        }
        start = end;
    }
    out
}

/// Pearson's correlation; `None` for fewer than 3 pairs or where either
/// variable is constant.
pub fn pearson(x: &[f64], y: &[f64]) -> Option<f64> {
    assert_eq!(x.len(), y.len(), "pairs of values");
    let n = x.len();
    if n < 3 {
        return None;
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / n as f64;
    let (mx, my) = (mean(x), mean(y));
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        let (dx, dy) = (a - mx, b - my);
        sxy += dx * dy;
        sxx += dx * dx;
        syy += dy * dy;
    }
    (sxx > 0.0 && syy > 0.0).then(|| (sxy / (sxx * syy).sqrt()).clamp(-1.0, 1.0))
}

/// Spearman's rank correlation: Pearson's on the ranks.
pub fn spearman(x: &[f64], y: &[f64]) -> Option<f64> {
    pearson(&ranks(x), &ranks(y))
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(quantile(&v, 0.5), Some(3.0));
        assert_eq!(quantile(&v, 0.0), Some(1.0));
        assert_eq!(quantile(&v, 1.0), Some(5.0));
        assert_relative_eq!(quantile(&v, 0.05).unwrap(), 1.2);
        assert_relative_eq!(quantile(&v, 0.95).unwrap(), 4.8);
        assert_eq!(quantile(&[1.0, 2.0], 0.5), Some(1.5));
        assert_eq!(quantile(&[7.0], 0.05), Some(7.0));
        assert_eq!(quantile(&[], 0.5), None);
        // numpy.percentile([0, 10, 20, 30], 95) = 28.5
        assert_relative_eq!(quantile(&[0.0, 10.0, 20.0, 30.0], 0.95).unwrap(), 28.5);
        let same = [0.1 + 0.2; 4];
        assert_eq!(quantile(&same, 0.37), Some(0.1 + 0.2));
    }

    #[test]
    fn a_value_falls_among_others_with_ties_half_below() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile_rank(&v, 0.5), Some(0.0));
        assert_eq!(percentile_rank(&v, 2.5), Some(50.0));
        assert_eq!(percentile_rank(&v, 2.0), Some(37.5));
        assert_eq!(percentile_rank(&[5.0; 3], 5.0), Some(50.0));
        assert_eq!(percentile_rank(&[], 1.0), None);
    }

    #[test]
    fn ties_share_their_mean_rank() {
        assert_eq!(ranks(&[10.0, 30.0, 20.0]), [1.0, 3.0, 2.0]);
        assert_eq!(ranks(&[2.0, 1.0, 2.0, 3.0]), [2.5, 1.0, 2.5, 4.0]);
    }

    #[test]
    fn spearman_on_known_data() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        // Any increasing function has ρ = 1, a decreasing one −1.
        let cubes: Vec<f64> = x.iter().map(|v: &f64| v.powi(3)).collect();
        assert_relative_eq!(spearman(&x, &cubes).unwrap(), 1.0);
        let falling: Vec<f64> = x.iter().map(|v| (-v).exp()).collect();
        assert_relative_eq!(spearman(&x, &falling).unwrap(), -1.0);
        // A textbook case: d² sums to 4 over 5 pairs, ρ = 1 − 6·4/(5·24) = 0.8.
        assert_relative_eq!(
            spearman(&x, &[2.0, 1.0, 4.0, 3.0, 5.0]).unwrap(),
            0.8,
            epsilon = 1e-12
        );
        // With ties (scipy.stats.spearmanr([1,2,3,4,5],[1,2,2,3,3]) = 0.9486833).
        assert_relative_eq!(
            spearman(&x, &[1.0, 2.0, 2.0, 3.0, 3.0]).unwrap(),
            0.9486832980505138,
            epsilon = 1e-12
        );
        assert_eq!(spearman(&x, &[1.0; 5]), None);
        assert_eq!(spearman(&x[..2], &x[..2]), None);
    }
}
