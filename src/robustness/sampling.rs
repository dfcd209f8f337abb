//! Latin hypercube sampling (docs/model.md §11.1): `n` points in a box, each
//! parameter's range cut into `n` strata of equal width with exactly one
//! point in each, the strata of different parameters paired at random.
//!
//! Seeded (xoshiro256++, as the calibration's starts are), so the same seed
//! gives the same points; all `n` points are drawn before any is used, so a
//! slice of them (a shard) is the same slice whoever draws it.

use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// `n` points in the box `bounds` (one `(min, max)` per parameter), as one
/// row of values per point. A parameter with `min == max` takes that value
/// at every point.
pub fn latin_hypercube(bounds: &[(f64, f64)], n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut points = vec![Vec::with_capacity(bounds.len()); n];
    for &(lo, hi) in bounds {
        // Fisher–Yates, written out so that the pairing depends on the
        // generator's numbers only.
        let mut strata: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            strata.swap(i, rng.random_range(0..=i));
        }
        for (point, stratum) in points.iter_mut().zip(strata) {
            let u = (stratum as f64 + rng.random::<f64>()) / n as f64;
            // `lo + (hi − lo) u` is exactly `lo` when the bounds are collapsed.
            point.push(if lo == hi { lo } else { lo + (hi - lo) * u });
        }
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_parameter_falls_once_in_every_stratum() {
        let bounds = [(0.0, 1.0), (-5.0, 20.0), (3000.0, 6000.0)];
        for n in [1, 2, 7, 100] {
            let points = latin_hypercube(&bounds, n, 42);
            assert_eq!(points.len(), n);
            for (k, &(lo, hi)) in bounds.iter().enumerate() {
                let mut seen = vec![0; n];
                for p in &points {
                    assert!((lo..hi).contains(&p[k]), "{} outside [{lo}, {hi})", p[k]);
                    let stratum = ((p[k] - lo) / (hi - lo) * n as f64).floor() as usize;
                    seen[stratum.min(n - 1)] += 1;
                }
                assert!(
                    seen.iter().all(|&c| c == 1),
                    "n {n}, parameter {k}: {seen:?}"
                );
            }
        }
    }

    #[test]
    fn the_seed_decides_the_points() {
        let bounds = [(0.0, 1.0), (0.0, 1.0)];
        assert_eq!(
            latin_hypercube(&bounds, 20, 1),
            latin_hypercube(&bounds, 20, 1)
        );
        assert_ne!(
            latin_hypercube(&bounds, 20, 1),
            latin_hypercube(&bounds, 20, 2)
        );
    }

    #[test]
    fn collapsed_bounds_hold_their_value() {
        let points = latin_hypercube(&[(8.904, 8.904), (0.0, 1.0)], 10, 3);
        assert!(points.iter().all(|p| p[0] == 8.904));
    }
}
