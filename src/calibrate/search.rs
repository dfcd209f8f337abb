//! A derivative-free global search in a box: multi-start Nelder–Mead (the
//! `argmin` crate's), the starts run in parallel (docs/model.md §10.3).
//!
//! Bounds are kept by a sine transform, `x = lo + (hi − lo)(1 + sin y)/2`:
//! the simplex moves freely in `y` and every point it tries is inside the box.
//! The first start is the scenario's own values, the others a seeded Latin
//! hypercube of the box, the robustness study's sampler (docs/model.md §11.1:
//! each parameter's range cut into as many equal strata as there are such
//! starts, every stratum used once, so that a few starts still spread over
//! every parameter's whole range); each start is followed by a restart from
//! its best point (a fresh simplex undoes a collapsed one). The
//! result does not depend on how the starts are scheduled: it is the best
//! start, ties going to the earlier.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use argmin::core::{CostFunction, Error, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use rayon::prelude::*;

use crate::robustness::sampling::latin_hypercube;

/// How the starts after the first (the initial point) are placed in the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StartDesign {
    /// A Latin hypercube: every parameter's range cut into one stratum per
    /// start, each stratum used once.
    #[default]
    LatinHypercube,
    /// Each start drawn uniformly and independently in the box (how starts
    /// were placed before the Latin hypercube; kept so that the files fitted
    /// then are written again by their recorded command).
    Uniform,
}

impl StartDesign {
    /// The name the command line and a fitted file's header use.
    pub fn name(self) -> &'static str {
        match self {
            Self::LatinHypercube => "latin-hypercube",
            Self::Uniform => "uniform",
        }
    }
}

/// How hard to search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// Independent starts (the first is the initial point).
    pub starts: usize,
    /// Where the starts after the first are placed.
    pub design: StartDesign,
    /// Nelder–Mead iterations per start, for each of its two runs.
    pub iterations: u64,
    /// Seeds the starting points.
    pub seed: u64,
    /// The initial simplex's size, in the transformed coordinate (radians).
    pub simplex_size: f64,
    /// A run ends when its simplex's costs spread less than this (standard
    /// deviation).
    pub cost_tolerance: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        Self {
            starts: 4,
            design: StartDesign::default(),
            iterations: 300,
            seed: 1,
            simplex_size: 0.6,
            cost_tolerance: 1e-7,
        }
    }
}

/// Counters a caller can watch while the search runs (from another thread).
#[derive(Debug, Default)]
pub struct Progress {
    evaluations: AtomicUsize,
    starts_done: AtomicUsize,
    best: Mutex<Option<f64>>,
}

impl Progress {
    pub fn evaluations(&self) -> usize {
        self.evaluations.load(Ordering::Relaxed)
    }

    pub fn starts_done(&self) -> usize {
        self.starts_done.load(Ordering::Relaxed)
    }

    /// The lowest cost seen so far.
    pub fn best(&self) -> Option<f64> {
        *self.best.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn record(&self, cost: f64) {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let mut best = self.best.lock().unwrap_or_else(|e| e.into_inner());
        if best.is_none_or(|b| cost < b) {
            *best = Some(cost);
        }
    }
}

/// One start's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct StartResult {
    pub initial: Vec<f64>,
    pub best: Vec<f64>,
    pub cost: f64,
    pub evaluations: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SearchResult {
    /// The best point found and its cost.
    pub best: Vec<f64>,
    pub cost: f64,
    pub starts: Vec<StartResult>,
    pub evaluations: usize,
}

/// The box's coordinate change.
struct Transform<'b> {
    bounds: &'b [(f64, f64)],
}

impl Transform<'_> {
    fn boxed(&self, y: &[f64]) -> Vec<f64> {
        self.bounds
            .iter()
            .zip(y)
            .map(|(&(lo, hi), &y)| lo + (hi - lo) * 0.5 * (1.0 + y.sin()))
            .collect()
    }

    fn unbounded(&self, x: &[f64]) -> Vec<f64> {
        self.bounds
            .iter()
            .zip(x)
            .map(|(&(lo, hi), &x)| (2.0 * (x - lo) / (hi - lo) - 1.0).clamp(-1.0, 1.0).asin())
            .collect()
    }
}

struct Problem<'f, 'b> {
    cost: &'f (dyn Fn(&[f64]) -> f64 + Sync),
    transform: &'f Transform<'b>,
    progress: &'f Progress,
    evaluations: AtomicUsize,
}

impl CostFunction for &Problem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, y: &Self::Param) -> Result<f64, Error> {
        let c = (self.cost)(&self.transform.boxed(y));
        let c = if c.is_finite() { c } else { f64::MAX };
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        self.progress.record(c);
        Ok(c)
    }
}

/// Minimises `cost` over the box `bounds`, starting from `initial` and from
/// random points (see the module's account).
pub fn minimise(
    cost: &(dyn Fn(&[f64]) -> f64 + Sync),
    bounds: &[(f64, f64)],
    initial: &[f64],
    options: &SearchOptions,
    progress: &Progress,
) -> SearchResult {
    let transform = Transform { bounds };
    let mut starts_at = vec![initial.to_vec()];
    let more = options.starts.max(1) - 1;
    starts_at.extend(match options.design {
        StartDesign::LatinHypercube => latin_hypercube(bounds, more, options.seed),
        StartDesign::Uniform => uniform_points(bounds, more, options.seed),
    });
    let starts: Vec<StartResult> = starts_at
        .par_iter()
        .map(|x0| {
            let problem = Problem {
                cost,
                transform: &transform,
                progress,
                evaluations: AtomicUsize::new(0),
            };
            let mut y = transform.unbounded(x0);
            let mut best_cost = f64::INFINITY;
            for _ in 0..2 {
                if let Some((y_best, c)) = nelder_mead(&problem, &y, options)
                    && c <= best_cost
                {
                    best_cost = c;
                    y = y_best;
                }
            }
            progress.starts_done.fetch_add(1, Ordering::Relaxed);
            StartResult {
                initial: x0.clone(),
                best: transform.boxed(&y),
                cost: best_cost,
                evaluations: problem.evaluations.load(Ordering::Relaxed),
            }
        })
        .collect();
    let winner = starts
        .iter()
        .enumerate()
        .min_by(|(i, a), (j, b)| a.cost.total_cmp(&b.cost).then(i.cmp(j)))
        .map(|(_, s)| s.clone())
        .expect("at least one start");
    SearchResult {
        best: winner.best,
        cost: winner.cost,
        evaluations: starts.iter().map(|s| s.evaluations).sum(),
        starts,
    }
}

/// `n` points drawn uniformly and independently in the box, seeded.
fn uniform_points(bounds: &[(f64, f64)], n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            bounds
                .iter()
                .map(|&(lo, hi)| lo + (hi - lo) * rng.random::<f64>())
                .collect()
        })
        .collect()
}

/// One Nelder–Mead run from `y0`, its simplex `y0` plus a step along each
/// axis; the best point and its cost.
fn nelder_mead(
    problem: &Problem<'_, '_>,
    y0: &[f64],
    options: &SearchOptions,
) -> Option<(Vec<f64>, f64)> {
    let mut simplex = vec![y0.to_vec()];
    for i in 0..y0.len() {
        let mut v = y0.to_vec();
        // Step towards the middle of the box (y = 0), where the transform is
        // steepest, so that a start on a bound still moves.
        v[i] += if y0[i] > 0.0 {
            -options.simplex_size
        } else {
            options.simplex_size
        };
        simplex.push(v);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(options.cost_tolerance)
        .ok()?;
    let result = Executor::new(problem, solver)
        .configure(|state| state.max_iters(options.iterations))
        .run()
        .ok()?;
    let state = result.state();
    Some((state.get_best_param()?.clone(), state.get_best_cost()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rosenbrock(x: &[f64]) -> f64 {
        (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2)
    }

    #[test]
    fn finds_the_minimum_of_a_curved_valley_inside_the_box() {
        let progress = Progress::default();
        let r = minimise(
            &rosenbrock,
            &[(-2.0, 2.0), (-1.0, 3.0)],
            &[-1.5, 2.5],
            &SearchOptions {
                starts: 4,
                iterations: 2000,
                cost_tolerance: 1e-14,
                ..SearchOptions::default()
            },
            &progress,
        );
        assert!(
            (r.best[0] - 1.0).abs() < 1e-3 && (r.best[1] - 1.0).abs() < 1e-3,
            "{r:?}"
        );
        assert_eq!(progress.evaluations(), r.evaluations);
        assert_eq!(progress.starts_done(), 4);
    }

    #[test]
    fn a_minimum_outside_the_box_ends_on_its_bound() {
        let r = minimise(
            &|x: &[f64]| (x[0] - 5.0).powi(2) + (x[1] + 1.0).powi(2),
            &[(0.0, 1.0), (0.0, 1.0)],
            &[0.5, 0.5],
            &SearchOptions::default(),
            &Progress::default(),
        );
        assert!(
            (r.best[0] - 1.0).abs() < 1e-4 && r.best[1].abs() < 1e-4,
            "{r:?}"
        );
        assert!(r.best.iter().all(|x| (0.0..=1.0).contains(x)));
    }

    #[test]
    fn the_same_seed_gives_the_same_result() {
        let run = |seed| {
            minimise(
                &rosenbrock,
                &[(-2.0, 2.0), (-1.0, 3.0)],
                &[0.0, 0.0],
                &SearchOptions {
                    seed,
                    iterations: 50,
                    ..SearchOptions::default()
                },
                &Progress::default(),
            )
        };
        assert_eq!(run(7), run(7));
        assert_ne!(run(7).starts[1].initial, run(8).starts[1].initial);
    }

    #[test]
    fn the_starts_after_the_first_are_the_designs_points() {
        let bounds = [(-2.0, 2.0), (-1.0, 3.0)];
        let run = |design| {
            minimise(
                &rosenbrock,
                &bounds,
                &[0.0, 0.0],
                &SearchOptions {
                    starts: 5,
                    design,
                    iterations: 5,
                    ..SearchOptions::default()
                },
                &Progress::default(),
            )
        };
        let initial = |r: SearchResult| -> Vec<Vec<f64>> {
            r.starts.into_iter().skip(1).map(|s| s.initial).collect()
        };
        assert_eq!(
            initial(run(StartDesign::LatinHypercube)),
            latin_hypercube(&bounds, 4, 1)
        );
        assert_eq!(
            initial(run(StartDesign::Uniform)),
            uniform_points(&bounds, 4, 1)
        );
    }
}
