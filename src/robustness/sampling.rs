//! Latin hypercube sampling (docs/model.md §11.1): `n` points in a box, each
//! parameter's range cut into `n` strata of equal width with exactly one
//! point in each, the strata of different parameters paired at random.
//!
//! Any one point is computed on its own, from the seed and its index: each
//! parameter's pairing is a seeded permutation of `0..n` evaluated at the
//! point's index (a Feistel network on the next power of four at or above
//! `n`, walking the cycle back into `0..n`), and its place within its stratum
//! a seeded hash of the index. So a shard draws only its own knees, in memory
//! that does not grow with `n`, and gets the same knees whoever draws them.

use rand::{RngCore, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The Feistel network's rounds: four make a keyed permutation whose
/// pairings show no pattern a study could notice.
const ROUNDS: u64 = 4;

/// SplitMix64's finaliser: a bijective mix of 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A seeded permutation of `0..n`, evaluated one index at a time.
#[derive(Debug, Clone)]
struct Permutation {
    n: u64,
    /// Bits in each half of the network's domain, `4^half_bits ≥ n`.
    half_bits: u32,
    key: u64,
}

impl Permutation {
    fn new(n: u64, key: u64) -> Self {
        let mut half_bits = 0;
        while (1u128 << (2 * half_bits)) < u128::from(n) {
            half_bits += 1;
        }
        Self { n, half_bits, key }
    }

    fn feistel(&self, x: u64) -> u64 {
        let mask = (1u64 << self.half_bits) - 1;
        let (mut left, mut right) = (x >> self.half_bits, x & mask);
        for round in 0..ROUNDS {
            let f = mix(self.key ^ mix(right ^ (round << 58))) & mask;
            (left, right) = (right, left ^ f);
        }
        (left << self.half_bits) | right
    }

    /// The image of `i < n`: the network maps the domain onto itself, so
    /// following it from `i` until it lands in `0..n` stays a bijection of
    /// `0..n` (fewer than four steps on average, as `n` fills over a quarter
    /// of the domain).
    fn at(&self, i: u64) -> u64 {
        let mut x = self.feistel(i);
        while x >= self.n {
            x = self.feistel(x);
        }
        x
    }
}

/// `n` points in a box, any one of them on demand.
#[derive(Debug, Clone)]
pub struct LatinHypercube {
    bounds: Vec<(f64, f64)>,
    n: usize,
    /// Per parameter: the pairing of points with strata, and the key of the
    /// place within the stratum.
    parameters: Vec<(Permutation, u64)>,
}

impl LatinHypercube {
    /// `n` points in the box `bounds` (one `(min, max)` per parameter). A
    /// parameter with `min == max` takes that value at every point.
    pub fn new(bounds: &[(f64, f64)], n: usize, seed: u64) -> Self {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let parameters = bounds
            .iter()
            .map(|_| (Permutation::new(n as u64, rng.next_u64()), rng.next_u64()))
            .collect();
        Self {
            bounds: bounds.to_vec(),
            n,
            parameters,
        }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The `i`-th point (`i < n`), one value per parameter.
    pub fn point(&self, i: usize) -> Vec<f64> {
        assert!(i < self.n, "point {i} of {}", self.n);
        self.bounds
            .iter()
            .zip(&self.parameters)
            .map(|(&(lo, hi), (pairing, jitter))| {
                let stratum = pairing.at(i as u64) as f64;
                // 53 random bits: a uniform place in [0, 1).
                let place = (mix(jitter ^ mix(i as u64)) >> 11) as f64 / (1u64 << 53) as f64;
                // Rounding may carry the top of the last stratum to 1: kept below.
                let u = ((stratum + place) / self.n as f64).min(1.0 - f64::EPSILON / 2.0);
                // `lo + (hi − lo) u` is exactly `lo` when the bounds are collapsed.
                if lo == hi { lo } else { lo + (hi - lo) * u }
            })
            .collect()
    }
}

/// All `n` points at once, one row of values per point.
pub fn latin_hypercube(bounds: &[(f64, f64)], n: usize, seed: u64) -> Vec<Vec<f64>> {
    let sampler = LatinHypercube::new(bounds, n, seed);
    (0..n).map(|i| sampler.point(i)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pairings_are_permutations() {
        for n in [1u64, 2, 3, 4, 5, 15, 16, 17, 1000, 4097] {
            for key in [0, 1, 0xdead_beef] {
                let p = Permutation::new(n, key);
                let mut seen = vec![false; n as usize];
                for i in 0..n {
                    let j = p.at(i) as usize;
                    assert!(!seen[j], "n {n}, key {key}: {j} twice");
                    seen[j] = true;
                }
            }
        }
        // Not the identity, and keyed.
        let a: Vec<u64> = (0..100).map(|i| Permutation::new(100, 1).at(i)).collect();
        let b: Vec<u64> = (0..100).map(|i| Permutation::new(100, 2).at(i)).collect();
        assert_ne!(a, (0..100).collect::<Vec<_>>());
        assert_ne!(a, b);
    }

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
    fn parameters_are_paired_without_a_pattern() {
        // Two parameters' strata are not correlated (|ρ| of ranks ≈ 0 for
        // independent pairings; 0.1 is over four standard errors at n = 2000).
        let n = 2000;
        let points = latin_hypercube(&[(0.0, 1.0), (0.0, 1.0)], n, 9);
        let mean = |k: usize| points.iter().map(|p| p[k]).sum::<f64>() / n as f64;
        let (m0, m1) = (mean(0), mean(1));
        let cov: f64 = points.iter().map(|p| (p[0] - m0) * (p[1] - m1)).sum();
        let var = |k: usize, m: f64| points.iter().map(|p| (p[k] - m).powi(2)).sum::<f64>();
        let rho = cov / (var(0, m0) * var(1, m1)).sqrt();
        assert!(rho.abs() < 0.1, "ρ = {rho}");
    }

    #[test]
    fn a_point_alone_is_the_same_point() {
        let bounds = [(0.0, 1.0), (2.0, 3.0)];
        let all = latin_hypercube(&bounds, 50, 7);
        let sampler = LatinHypercube::new(&bounds, 50, 7);
        assert_eq!(sampler.point(37), all[37]);
        // A huge run's last point costs no more than its first.
        let huge = LatinHypercube::new(&bounds, 100_000_000, 7);
        let last = huge.point(99_999_999);
        assert!(
            last.iter()
                .zip(&bounds)
                .all(|(v, (lo, hi))| (lo..hi).contains(&v))
        );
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
