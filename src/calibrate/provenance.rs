//! How a fitted scenario was made: the changes made before fitting (`--set`),
//! the command that reproduces the fit, and the fitted file with its name,
//! description and a header that records both (docs/model.md §10.3).

use std::path::{Path, PathBuf};

use super::calibration::{Calibration, Evaluation};
use super::search::StartDesign;
use crate::scenario::{Scenario, ScenarioDocument};

/// What a calibration was run with, as the command line gave it.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// `PATH=VALUE` changes made before fitting, as given.
    pub sets: Vec<String>,
    /// The target file, as given.
    pub targets: String,
    /// The fitted scenario's name, where one was given.
    pub name: Option<String>,
    /// Its description, where one was given.
    pub description: Option<String>,
    pub seed: u64,
    pub starts: usize,
    pub design: StartDesign,
    pub iterations: u64,
}

impl Provenance {
    /// The scenario with the `--set` changes made, each line commented with
    /// the change.
    pub fn apply_sets(&self, scenario: Scenario) -> Result<Scenario, String> {
        if self.sets.is_empty() {
            return Ok(scenario);
        }
        let mut doc = scenario.document();
        for change in &self.sets {
            let (path, value) = change
                .split_once('=')
                .ok_or_else(|| format!("--set {change:?}: expected PATH=VALUE"))?;
            let path = path.trim();
            doc.set_value(path, value)
                .and_then(|()| {
                    doc.set_comment(
                        path,
                        &format!("set for this calibration (--set {path}={})", value.trim()),
                    )
                })
                .map_err(|e| format!("--set: {e}"))?;
        }
        scenario
            .reparse_document(&mut doc)
            .map_err(|e| format!("after --set: {e}"))
    }

    /// The command that writes the same file (the description aside, which
    /// the file holds itself).
    pub fn command(&self, scenario_source: &str) -> String {
        format!(
            "kneesim calibrate --scenario {scenario_source}{} --targets {}{} --seed {} --starts {} --start-design {} --iterations {}",
            self.sets
                .iter()
                .map(|s| format!(" --set {s}"))
                .collect::<String>(),
            self.targets,
            self.name
                .as_ref()
                .map(|n| format!(" --name {n}"))
                .unwrap_or_default(),
            self.seed,
            self.starts,
            self.design.name(),
            self.iterations
        )
    }

    /// The fitted scenario's name: the one given, else the scenario's.
    pub fn fitted_name(&self, calibration: &Calibration) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| calibration.scenario().name.clone())
    }

    /// The fitted scenario: the fitted values (each commented with its bounds
    /// and its value before), the name and description, and a header naming
    /// the command, what was fitted and the fit's cost.
    pub fn fitted_scenario(
        &self,
        calibration: &Calibration,
        evaluation: &Evaluation,
        start_cost: f64,
        evaluations: usize,
        basins: &Basins,
    ) -> Result<ScenarioDocument, String> {
        let base = calibration.scenario();
        let targets = &calibration.targets;
        let mut doc = calibration.fitted_document(&evaluation.values, &self.targets);
        let name = self.fitted_name(calibration);
        let description = self
            .description
            .clone()
            .unwrap_or_else(|| format!("{}; calibrated to {}", base.description, targets.name));
        doc.set_string("scenario.name", &name)
            .and_then(|()| doc.set_string("scenario.description", &description))
            .map_err(|e| e.to_string())?;
        doc.prepend_comment(&[
            format!("Written by `{}`:", self.command(&base.source)),
            format!(
                "the values commented `calibrated` were fitted to {}; everything else is as in {}.",
                targets.name, base.source
            ),
            format!(
                "Fit: cost {:.5} (started at {start_cost:.5}), {} of {} targets met, {evaluations} evaluations.",
                evaluation.cost,
                calibration.targets_met(evaluation),
                targets.targets.len()
            ),
            format!(
                "Starts: {} of {} within {:.0}% of the best cost; {} distinct fit{} (`kneesim calibrate` lists them).",
                basins.near_best,
                basins.starts,
                super::basins::NEAR_BEST * 100.0,
                basins.distinct,
                if basins.distinct == 1 { "" } else { "s" }
            ),
            String::new(),
        ]);
        Ok(doc)
    }
}

/// A distinct fit kept beside the best (`--keep-fits`): its rank among the
/// fits, how many there are, and how it compares with the best.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kept<'a> {
    /// From 1 (the best fit).
    pub rank: usize,
    pub of: usize,
    pub basin: &'a super::basins::Basin,
    pub best_cost: f64,
}

impl Provenance {
    /// A kept fit's scenario: as [`Provenance::fitted_scenario`] writes the
    /// best, named `NAME-fit-K`, its header saying which fit it is, its
    /// cost against the best's, the targets it meets and its distance from
    /// the best fit.
    pub fn kept_scenario(
        &self,
        calibration: &Calibration,
        evaluation: &Evaluation,
        start_cost: f64,
        evaluations: usize,
        basins: &Basins,
        kept: Kept<'_>,
    ) -> Result<ScenarioDocument, String> {
        let mut doc =
            self.fitted_scenario(calibration, evaluation, start_cost, evaluations, basins)?;
        let name = self.fitted_name(calibration);
        doc.set_string("scenario.name", &format!("{name}-fit-{}", kept.rank))
            .map_err(|e| e.to_string())?;
        let starts: Vec<String> = kept.basin.starts.iter().map(usize::to_string).collect();
        // The best fit's own file is not compared with itself (its rounded
        // point may cost a hair less than the search's best, read -0.0%).
        let above = if kept.rank == 1 {
            " (the best fit)".to_string()
        } else if kept.best_cost != 0.0 {
            format!(
                " ({:+.1}% of the best's {:.5})",
                (evaluation.cost / kept.best_cost - 1.0) * 100.0,
                kept.best_cost
            )
        } else {
            String::new()
        };
        doc.prepend_comment(&[
            format!(
                "Kept fit {} of {} (--keep-fits): cost {:.5}{above}, {} of {} targets met, distance {:.4} from the best fit, reached by start{} {}.",
                kept.rank,
                kept.of,
                evaluation.cost,
                calibration.targets_met(evaluation),
                calibration.targets.targets.len(),
                kept.basin.distance,
                if starts.len() == 1 { "" } else { "s" },
                starts.join(", ")
            ),
        ]);
        Ok(doc)
    }
}

/// What a fitted file records of the search's basins.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Basins {
    /// Starts within [`super::basins::NEAR_BEST`] of the best cost.
    pub near_best: usize,
    pub starts: usize,
    /// Distinct fits (see [`super::basins::basins`]).
    pub distinct: usize,
}

/// Where a fitted scenario goes by default: beside the scenario file (or in
/// the current folder for a built-in one), named `NAME-calibrated.toml`.
pub fn default_output(scenario_file: Option<&Path>, name: &str) -> PathBuf {
    scenario_file
        .and_then(Path::parent)
        .map(Path::to_path_buf)
        .unwrap_or_default()
        .join(format!("{name}-calibrated.toml"))
}
