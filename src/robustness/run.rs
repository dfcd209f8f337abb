//! Running a robustness study (docs/model.md §11): knees sampled within the
//! scenario's bounds, each one's values written into the scenario's text and
//! loaded (so every knee passes the scenario's own checks, and one that does
//! not is counted, not fatal), its whole study solved and kept as a record.

use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use super::claims::ClaimSet;
use super::record::{KneeFile, KneeRecord, KneeResult, KneeStudy, Plan};
use super::sampling::LatinHypercube;
use crate::error::InputError;
use crate::scenario::{Scenario, ScenarioDocument};

/// The default number of knees.
pub const DEFAULT_SAMPLES: usize = 1000;

/// The knees [`Robustness::each`] studies at once: enough that both cores stay
/// busy (a block waits only for its slowest knee, a few milliseconds), few
/// enough that their records are a small, fixed amount of memory.
pub const BLOCK: usize = 64;

/// Why a robustness study cannot start.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobustnessError {
    #[error(
        "{0}: the scenario declares no bounds to sample within: add a [robustness] (or [calibration]) table of \"dotted.path\" = [min, max]"
    )]
    NoBounds(String),
    #[error("a robustness study needs at least one knee (--samples 1 or more)")]
    NoSamples,
    #[error("{0}")]
    Input(#[from] InputError),
    #[error("a cohort needs at least one knee")]
    NoKnees,
    /// A named knee whose scenario does not fit the claims or the first knee.
    #[error("knee {label:?} ({file}): {message}")]
    Knee {
        label: String,
        file: String,
        message: String,
    },
}

/// A knee of a cohort: its label, where it was read from, and its scenario
/// (as edited for the run).
pub struct NamedKnee {
    pub label: String,
    pub file: String,
    /// The SHA-256 of the file's text as read.
    pub sha256: String,
    pub scenario: Scenario,
}

/// Knees drawn within the bounds of one scenario, each written into its text.
struct Sampled {
    base: Scenario,
    document: ScenarioDocument,
    points: LatinHypercube,
}

/// The knees a study is made of.
enum Knees {
    Sampled(Box<Sampled>),
    /// Each its own scenario.
    Named(Vec<Scenario>),
}

/// A robustness study: the claims and the knees, sampled or named.
pub struct Robustness {
    plan: Plan,
    claims: ClaimSet,
    knees: Knees,
}

impl Robustness {
    /// `samples` knees drawn with `seed` within `scenario`'s bounds (its
    /// `[robustness]` table, else its `[calibration]` table); the claims are
    /// checked against the scenario, and its own study is solved.
    pub fn new(
        scenario: Scenario,
        claims: ClaimSet,
        samples: usize,
        seed: u64,
    ) -> Result<Self, RobustnessError> {
        let (_, parameters) = scenario.robustness_bounds();
        if parameters.is_empty() {
            return Err(RobustnessError::NoBounds(scenario.source.clone()));
        }
        if samples == 0 {
            return Err(RobustnessError::NoSamples);
        }
        claims.check(&scenario)?;
        let bounds: Vec<(f64, f64)> = parameters.iter().map(|p| (p.min, p.max)).collect();
        let knees = LatinHypercube::new(&bounds, samples, seed);
        let mut document = scenario.document();
        let reference = KneeStudy::of(&scenario.run_study(), &scenario, &claims, &mut document);
        Ok(Self {
            plan: Plan::new(&scenario, &claims, samples, seed, reference),
            claims,
            knees: Knees::Sampled(Box::new(Sampled {
                base: scenario,
                document,
                points: knees,
            })),
        })
    }

    /// The claims over named knees (`cohort` names the run: its name, where
    /// it was read from and that text's SHA-256). Every knee must have the
    /// first knee's conditions, in its order, and fit the claims; the first
    /// knee's study is the plan's reference.
    pub fn named(
        cohort: (&str, &str, &str),
        knees: Vec<NamedKnee>,
        claims: ClaimSet,
    ) -> Result<Self, RobustnessError> {
        let first = knees.first().ok_or(RobustnessError::NoKnees)?;
        let names = |s: &Scenario| -> Vec<(String, bool)> {
            s.conditions
                .iter()
                .map(|c| {
                    let compensated = matches!(c.rule, crate::study::ActivationRule::Compensate(_));
                    (c.name.clone(), compensated)
                })
                .collect()
        };
        let expected = names(&first.scenario);
        let listed = |n: &[(String, bool)]| {
            n.iter()
                .map(|(c, _)| c.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        for k in &knees {
            let fault = |message: String| RobustnessError::Knee {
                label: k.label.clone(),
                file: k.file.clone(),
                message,
            };
            let own = names(&k.scenario);
            if own != expected {
                return Err(fault(format!(
                    "its conditions are {}, the first knee's ({:?}) {}: a cohort's knees are compared condition by condition, each compensated in both or in neither",
                    listed(&own),
                    first.label,
                    listed(&expected)
                )));
            }
            claims
                .check(&k.scenario)
                .map_err(|e| fault(e.to_string()))?;
        }
        let compared: Vec<toml::Table> = knees
            .iter()
            .map(|k| super::cohort::knee_values(&k.scenario.text))
            .collect();
        let (parameters, values) = super::cohort::differing(&compared);
        let other_differences = super::cohort::other_differences(&compared);
        let mut document = first.scenario.document();
        let reference = KneeStudy::of(
            &first.scenario.run_study(),
            &first.scenario,
            &claims,
            &mut document,
        );
        let mut plan = Plan::new(&first.scenario, &claims, knees.len(), 0, reference);
        let (name, source, sha256) = cohort;
        plan.scenario = name.to_string();
        plan.source = source.to_string();
        plan.scenario_sha256 = sha256.to_string();
        plan.table = "knees".to_string();
        plan.parameters = parameters;
        plan.other_differences = other_differences;
        plan.knees = knees
            .iter()
            .zip(values)
            .map(|(k, values)| KneeFile {
                label: k.label.clone(),
                file: k.file.clone(),
                sha256: k.sha256.clone(),
                gait: k.scenario.gait.file.clone(),
                gait_sha256: k.scenario.gait.sha256.clone(),
                values,
            })
            .collect();
        Ok(Self {
            plan,
            claims,
            knees: Knees::Named(knees.into_iter().map(|k| k.scenario).collect()),
        })
    }

    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// Records what the scenario was before the run's edits: the SHA-256 of
    /// the text as read and the values changed from it (the scenario given
    /// to [`Robustness::new`] is the edited one).
    pub fn record_origin(&mut self, sha256: &str, edits: &[crate::provenance::Edit]) {
        self.plan.scenario_sha256 = sha256.to_string();
        self.plan.edits = edits.to_vec();
    }

    /// The `knee`-th knee's study.
    pub fn knee(&self, knee: usize) -> KneeRecord {
        let (values, result) = match &self.knees {
            Knees::Sampled(sampled) => {
                let Sampled {
                    base,
                    document,
                    points,
                } = sampled.as_ref();
                let values = points.point(knee);
                let mut doc = document.clone();
                for (p, &v) in self.plan.parameters.iter().zip(&values) {
                    doc.set_number(&p.path, v, None)
                        .expect("bounds name numbers of the scenario (checked at load)");
                }
                let result = match base.reparse_document(&mut doc) {
                    Ok(scenario) => KneeResult::Studied(KneeStudy::of(
                        &scenario.run_study(),
                        &scenario,
                        &self.claims,
                        &mut doc,
                    )),
                    Err(e) => KneeResult::Rejected(e.to_string()),
                };
                (values, result)
            }
            Knees::Named(scenarios) => {
                let scenario = &scenarios[knee];
                // The first knee's study is the plan's reference: solved once.
                let study = if knee == 0 {
                    self.plan.reference.clone()
                } else {
                    KneeStudy::of(
                        &scenario.run_study(),
                        scenario,
                        &self.claims,
                        &mut scenario.document(),
                    )
                };
                (
                    self.plan.knees[knee].values.clone(),
                    KneeResult::Studied(study),
                )
            }
        };
        KneeRecord {
            knee,
            values,
            result,
        }
    }

    /// The knees of `knees` (a range of the samples), each record handed to
    /// `take` in order as soon as it and those before it are studied: the
    /// knees are studied in parallel a block of [`BLOCK`] at a time, so the
    /// records in memory do not grow with the run. Stops at the first error
    /// `take` returns. `done` counts the knees finished.
    pub fn each<E>(
        &self,
        knees: Range<usize>,
        done: &AtomicUsize,
        mut take: impl FnMut(KneeRecord) -> Result<(), E>,
    ) -> Result<(), E> {
        assert!(knees.end <= self.plan.samples, "knees among the samples");
        let mut start = knees.start;
        while start < knees.end {
            let end = knees.end.min(start.saturating_add(BLOCK));
            for record in self.run(start..end, done) {
                take(record)?;
            }
            start = end;
        }
        Ok(())
    }

    /// The knees of `knees` (a range of the samples), in parallel and in
    /// order; `done` counts those finished.
    pub fn run(&self, knees: Range<usize>, done: &AtomicUsize) -> Vec<KneeRecord> {
        assert!(knees.end <= self.plan.samples, "knees among the samples");
        knees
            .into_par_iter()
            .map(|k| {
                let record = self.knee(k);
                done.fetch_add(1, Ordering::Relaxed);
                record
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robustness::record::KneeResult;

    #[test]
    fn the_knees_do_not_depend_on_the_threads_that_study_them() {
        let study = Robustness::new(Scenario::embedded(), ClaimSet::paper(), 6, 5).unwrap();
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| study.run(0..6, &AtomicUsize::new(0)))
        };
        let one = on(1);
        assert_eq!(one, on(3));
        assert_eq!(
            one.iter().map(|r| r.knee).collect::<Vec<_>>(),
            [0, 1, 2, 3, 4, 5]
        );
        assert!(
            one.iter()
                .all(|r| matches!(r.result, KneeResult::Studied(_)))
        );
        // A knee alone is the same knee.
        assert_eq!(study.knee(4), one[4]);
    }

    #[test]
    fn knees_handed_over_a_block_at_a_time_are_the_knees_of_a_run_in_order() {
        let samples = BLOCK + 3;
        let study = Robustness::new(Scenario::embedded(), ClaimSet::paper(), samples, 2).unwrap();
        let knees = 1..samples;
        let done = AtomicUsize::new(0);
        let mut streamed = Vec::new();
        study
            .each(knees.clone(), &done, |r| {
                streamed.push(r);
                Ok::<(), ()>(())
            })
            .unwrap();
        assert_eq!(done.load(Ordering::Relaxed), knees.len());
        assert_eq!(streamed, study.run(knees, &AtomicUsize::new(0)));
        // The first error ends the run: the knees after it are not studied.
        let done = AtomicUsize::new(0);
        let mut taken = 0;
        let stopped = study.each(0..samples, &done, |_| {
            taken += 1;
            if taken == 2 { Err("stop") } else { Ok(()) }
        });
        assert_eq!(stopped, Err("stop"));
        assert_eq!(taken, 2);
        assert_eq!(done.load(Ordering::Relaxed), BLOCK, "one block studied");
    }

    #[test]
    fn a_scenario_without_bounds_or_knees_is_refused() {
        let text = Scenario::embedded().text;
        let cut = &text[..text.find("[calibration]").unwrap()];
        let bare = Scenario::embedded().reparse(cut).unwrap();
        assert!(matches!(
            Robustness::new(bare, ClaimSet::paper(), 4, 1),
            Err(RobustnessError::NoBounds(_))
        ));
        assert!(matches!(
            Robustness::new(Scenario::embedded(), ClaimSet::paper(), 0, 1),
            Err(RobustnessError::NoSamples)
        ));
    }
}
