//! Scenarios: every parameter of the knee model, the gait data, the normal
//! activation and the study's conditions, read from TOML and checked
//! (docs/model.md §9). One job per file: the schema serde reads (`schema`),
//! the rules and located errors shared by every input file (`checks`), the
//! knee's parameters (`knee`), the conditions (`conditions`), the calibration
//! and robustness bounds (`bounds`), the gait data a scenario names (`gait_data`), the
//! scenarios built into the binary (`builtin`), the document editor that
//! keeps a file's comments (`document`), and running the study (`run`).
//!
//! Every error names the file, line and column, and the dotted field.

mod bounds;
pub mod builtin;
mod conditions;
mod document;
mod gait_data;
mod knee;
mod run;
mod schema;

use std::path::Path;

pub use bounds::{BoundsTable, FreeParameter};
pub use builtin::{BUILTINS, Builtin};
pub use document::{EditError, ScenarioDocument};

use crate::activation::NormalActivation;
use crate::error::{InputError, Location};
use crate::gait::GaitCycle;
use crate::params::KneeModel;
use crate::study::{Condition, UnknownCondition, condition_index};

use crate::checks::{Checker, parse_toml};
use schema::RawScenario;

/// A loaded, validated scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    /// Where it was read from, for messages.
    pub source: String,
    /// The file's text, to edit and save it with its comments.
    pub text: String,
    /// The `gait` value as written.
    pub gait_path: String,
    pub model: KneeModel,
    pub gait: GaitCycle,
    /// Added to the gait file's knee angle to give the model's flexion
    /// (`[scenario] knee-angle-offset-deg`, docs/model.md §4.2; 0 where not
    /// given).
    pub knee_angle_offset_deg: f64,
    pub normal_activation: NormalActivation,
    /// The walking subject's mass (`[subject] mass-kg`), for forces in body
    /// weights; `None` where the file does not give it.
    pub subject_mass_kg: Option<f64>,
    /// The study's conditions, in the file's order.
    pub conditions: Vec<Condition>,
    /// The parameters a calibration may fit, with their bounds, in the file's
    /// order (docs/model.md §10.2).
    pub calibration: Vec<FreeParameter>,
    /// The parameters a robustness study samples, with their bounds, in the
    /// file's order (docs/model.md §11); empty where the file has no
    /// `[robustness]` table.
    pub robustness: Vec<FreeParameter>,
    /// Things worth telling the user that do not stop the load.
    pub warnings: Vec<String>,
}

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    #[error("{path}: cannot read the scenario: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error(
        "no scenario file or built-in scenario named {name:?} (the built-in ones: {}; `kneesim scenarios` lists them)",
        builtin::names()
    )]
    Unknown { name: String },
    #[error("{0}")]
    Input(#[from] InputError),
}

impl Scenario {
    /// The default scenario, built into the binary: the published study.
    pub fn embedded() -> Self {
        Self::from_builtin(builtin::default_builtin())
    }

    /// A scenario built into the binary.
    pub fn from_builtin(b: &Builtin) -> Self {
        Self::parse(&b.source(), b.text, None)
            .expect("the built-in scenarios are valid (checked by tests)")
    }

    /// What `--scenario` names: a file, or else a built-in scenario by name.
    pub fn open(name_or_path: &str) -> Result<Self, ScenarioError> {
        let path = Path::new(name_or_path);
        if path.exists() {
            return Self::load(path);
        }
        match builtin::builtin(name_or_path) {
            Some(b) => Ok(Self::from_builtin(b)),
            None if name_or_path.contains(['/', '\\', '.']) => Self::load(path),
            None => Err(ScenarioError::Unknown {
                name: name_or_path.to_string(),
            }),
        }
    }

    /// Loads a scenario file and the gait file it names (relative to the
    /// scenario's folder).
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Read {
            path: path.display().to_string(),
            source,
        })?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(Self::parse(&path.display().to_string(), &text, Some(&dir))?)
    }

    /// Parses scenario text. `dir` is where relative gait paths are resolved;
    /// with `None` only the built-in gait data can be named.
    pub fn parse(file: &str, text: &str, dir: Option<&Path>) -> Result<Self, InputError> {
        Self::parse_inner(file, text, dir, None, None)
    }

    /// Loads an edited document as if it were a file in `dir`.
    pub fn from_document(doc: &ScenarioDocument, dir: Option<&Path>) -> Result<Self, InputError> {
        Self::parse(doc.file(), &doc.to_string(), dir)
    }

    /// Parses an edited version of this scenario's text that names the same
    /// gait data, reusing the gait cycle already read (for a calibration's many
    /// evaluations).
    pub fn reparse(&self, text: &str) -> Result<Self, InputError> {
        Self::parse_inner(&self.source, text, None, Some(self), None)
    }

    /// [`reparse`](Self::reparse) of an edited document: its text, with its
    /// numbers looked up in the document itself rather than in the text
    /// parsed again.
    pub fn reparse_document(&self, doc: &mut ScenarioDocument) -> Result<Self, InputError> {
        let text = doc.to_string();
        Self::parse_inner(&self.source, &text, None, Some(self), Some(doc))
    }

    fn parse_inner(
        file: &str,
        text: &str,
        dir: Option<&Path>,
        same_gait_as: Option<&Scenario>,
        document: Option<&mut ScenarioDocument>,
    ) -> Result<Self, InputError> {
        let raw: RawScenario = parse_toml(file, text)?;
        let ck = Checker::new(file, text);
        let mut warnings = Vec::new();
        let model = knee::knee(&ck, &raw, &mut warnings)?;
        let normal_activation = knee::normal_activation(&ck, &raw.activation.normal)?;
        let conditions = conditions::conditions(&ck, &raw.conditions)?;
        let subject_mass_kg = knee::subject_mass(&ck, raw.subject.as_ref())?;
        let mut doc = bounds::LazyDocument::new(document);
        let calibration = bounds::calibration(&ck, &mut doc, &raw.calibration, &mut warnings)?;
        let robustness = bounds::free_parameters(
            &ck,
            &mut doc,
            BoundsTable::Robustness,
            &raw.robustness,
            &mut warnings,
        )?;
        let gait_path = raw.scenario.gait.get_ref().clone();
        let gait = match same_gait_as {
            Some(base) if base.gait_path == gait_path => base.gait.clone(),
            Some(_) => {
                return Err(ck.error(
                    raw.scenario.gait.span(),
                    "scenario.gait",
                    "an edited scenario must name the same gait data",
                ));
            }
            None => gait_data::load(&ck, &raw.scenario.gait, dir)?,
        };
        let knee_angle_offset_deg =
            gait_data::knee_angle_offset(&ck, raw.scenario.knee_angle_offset_deg.as_ref())?;
        knee::check_gastrocnemius(
            &ck,
            &raw,
            &model,
            &gait_data::cycle_as_model_sees(&gait, knee_angle_offset_deg),
        )?;
        // A name is shown on one line, in results, messages and the interface.
        if let Some(c) = raw.scenario.name.chars().find(|c| c.is_control()) {
            return Err(InputError::new(
                Location::file(file),
                Some("scenario.name"),
                format!(
                    "the name {} holds a control character ({}); a name is one line of text",
                    crate::error::quoted(&raw.scenario.name),
                    c.escape_default()
                ),
            ));
        }
        Ok(Self {
            name: raw.scenario.name,
            description: raw.scenario.description,
            source: file.to_string(),
            text: text.to_string(),
            gait_path,
            model,
            gait,
            knee_angle_offset_deg,
            normal_activation,
            subject_mass_kg,
            conditions,
            calibration,
            robustness,
            warnings,
        })
    }

    /// The SHA-256 of the scenario's text, as loaded (for provenance).
    pub fn sha256(&self) -> String {
        crate::fingerprint::sha256_hex(self.text.as_bytes())
    }

    /// The scenario's file, parsed for editing (see [`ScenarioDocument`]).
    pub fn document(&self) -> ScenarioDocument {
        ScenarioDocument::parse(&self.source, &self.text)
            .expect("a scenario that loaded parses as a document")
    }

    /// The bounds a robustness study samples within: the `[robustness]` table
    /// where the file has one, else the `[calibration]` table; with the
    /// table's kind.
    pub fn robustness_bounds(&self) -> (BoundsTable, &[FreeParameter]) {
        if self.robustness.is_empty() {
            (BoundsTable::Calibration, &self.calibration)
        } else {
            (BoundsTable::Robustness, &self.robustness)
        }
    }

    /// One body weight of the walking subject in N (`mass × g`), or `None`
    /// where the scenario gives no `[subject] mass-kg`.
    pub fn body_weight_n(&self) -> Option<f64> {
        self.subject_mass_kg.map(|m| m * crate::loads::GRAVITY)
    }

    pub fn condition(&self, name: &str) -> Option<&Condition> {
        self.conditions.iter().find(|c| c.name == name)
    }

    /// The position of the condition named `name`, or an error that lists
    /// the scenario's conditions.
    pub fn condition_index(&self, name: &str) -> Result<usize, UnknownCondition> {
        condition_index(&self.conditions, name)
    }
}
