//! Scenario files: every parameter of the knee model, the gait data and the
//! normal activation, read from TOML and validated (docs/model.md §9).
//!
//! Keys are kebab-case with their units in the name; unknown keys are errors.
//! Every error names the file, line and column, and the dotted field.

use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::activation::NormalActivation;
use crate::calibrate::FreeParameter;
use crate::error::{InputError, Location};
use crate::gait::GaitCycle;
use crate::geometry::{Ellipse, Vec2};
use crate::ligament::{Ligament, LigamentLaw, LigamentSet};
use crate::params::{
    Circle, HamstringUnit, KneeModel, KneeParams, LigamentParams, QuadricepsUnit, ShankParams,
};
use crate::study::{ActivationRule, Compensation, Condition, DEFAULT_CAP};

/// The published study, embedded in the binary as the default scenario.
pub const EMBEDDED_SCENARIO: &str = include_str!("../scenarios/paper.toml");
pub const EMBEDDED_SCENARIO_NAME: &str = "scenarios/paper.toml (embedded)";
/// The gait data the embedded scenario names, embedded too.
pub const EMBEDDED_GAIT: &str = include_str!("../scenarios/gait/winter-normal.csv");
/// The `gait` value that names the embedded gait data: used when no such file
/// exists beside the scenario.
pub const EMBEDDED_GAIT_PATH: &str = "gait/winter-normal.csv";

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
    pub normal_activation: NormalActivation,
    /// The study's conditions, in the file's order.
    pub conditions: Vec<Condition>,
    /// The parameters a calibration may fit, with their bounds, in the file's
    /// order (docs/model.md §10.2).
    pub calibration: Vec<FreeParameter>,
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
    #[error("{0}")]
    Input(#[from] InputError),
}

type Num = Spanned<f64>;
type Point = Spanned<[f64; 2]>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawScenario {
    scenario: RawMeta,
    plateau: RawPlateau,
    condyle: RawEllipse,
    groove: RawCircle,
    patella: RawPatella,
    patellar_tendon: RawTendon,
    hamstrings: RawHamstrings,
    action_circle: RawCircle,
    quadriceps: RawQuadriceps,
    shank: RawShank,
    ligaments: RawLigaments,
    activation: RawActivation,
    conditions: Vec<RawCondition>,
    /// Free parameters of a calibration: dotted path → `[min, max]`.
    #[serde(default)]
    calibration: std::collections::BTreeMap<String, Point>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawCondition {
    name: Spanned<String>,
    knee: Spanned<RawKnee>,
    activation: Spanned<RawRule>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
enum RawKnee {
    Healthy,
    AclDeficient,
    /// The healthy knee with these ligaments cut.
    Cut(Vec<Spanned<String>>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
enum RawRule {
    Normal,
    Minimum,
    Constant(Num),
    Compensate(RawCompensate),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawCompensate {
    fraction: Num,
    window_pct: Point,
    healthy: Spanned<String>,
    deficient: Spanned<String>,
    #[serde(default)]
    cap: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawMeta {
    name: String,
    #[serde(default)]
    description: String,
    gait: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPlateau {
    slope_deg: Num,
    x_ref_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawEllipse {
    centre_mm: Point,
    semi_axis_a_mm: Num,
    semi_axis_b_mm: Num,
    tilt_deg: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawCircle {
    centre_mm: Point,
    radius_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPatella {
    height_mm: Num,
    thickness_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawTendon {
    length_mm: Num,
    tuberosity_mm: Point,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawHamstrings {
    long_head: RawHamstringUnit,
    short_head: RawHamstringUnit,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawHamstringUnit {
    mif_n: Num,
    insertion_mm: Point,
    origin_mm: Point,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawQuadriceps {
    vasti: RawQuadricepsUnit,
    rectus_femoris: RawQuadricepsUnit,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawQuadricepsUnit {
    mif_n: Num,
    origin_mm: Point,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawShank {
    mass_kg: Num,
    inertia_kg_m2: Num,
    knee_to_p_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawLigaments {
    linear_strain: Num,
    aacl: RawLigament,
    pacl: RawLigament,
    apcl: RawLigament,
    ppcl: RawLigament,
    mcl: RawLigament,
    lcl: RawLigament,
    capsule: RawLigament,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawLigament {
    femoral_mm: Point,
    tibial_mm: Point,
    k_linear_n_per_mm: Num,
    #[serde(default)]
    k_quadratic_n_per_mm2: Option<Num>,
    reference_strain: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawActivation {
    normal: RawNormalActivation,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawNormalActivation {
    peak: Num,
    peak_pct: Num,
    width_pct: Num,
    periodic: bool,
}

/// What a value must be.
#[derive(Clone, Copy)]
enum Rule {
    Finite,
    Positive,
    Within(f64, f64),
    /// Strictly inside.
    Between(f64, f64),
}

impl Rule {
    fn check(self, v: f64) -> Result<(), String> {
        let ok = v.is_finite()
            && match self {
                Rule::Finite => true,
                Rule::Positive => v > 0.0,
                Rule::Within(lo, hi) => (lo..=hi).contains(&v),
                Rule::Between(lo, hi) => v > lo && v < hi,
            };
        if ok {
            return Ok(());
        }
        let expected = match self {
            Rule::Finite => "a finite number".to_string(),
            Rule::Positive => "a finite number > 0".to_string(),
            Rule::Within(lo, hi) => format!("a number from {lo} to {hi}"),
            Rule::Between(lo, hi) => format!("a number strictly between {lo} and {hi}"),
        };
        Err(format!("expected {expected}, found {v}"))
    }
}

/// Checks values against their rules, locating failures in the source text.
struct Checker<'a> {
    file: &'a str,
    text: &'a str,
}

impl Checker<'_> {
    fn error(&self, span: Range<usize>, field: &str, message: impl Into<String>) -> InputError {
        InputError::new(
            Location::at_offset(self.file, self.text, span.start),
            Some(field),
            message,
        )
    }

    fn num(&self, v: &Num, field: &str, rule: Rule) -> Result<f64, InputError> {
        let value = *v.get_ref();
        rule.check(value)
            .map_err(|m| self.error(v.span(), field, m))?;
        Ok(value)
    }

    fn point(&self, v: &Point, field: &str) -> Result<Vec2, InputError> {
        let [x, y] = *v.get_ref();
        for c in [x, y] {
            Rule::Finite
                .check(c)
                .map_err(|m| self.error(v.span(), field, m))?;
        }
        Ok(Vec2::new(x, y))
    }

    fn circle(&self, c: &RawCircle, table: &str) -> Result<Circle, InputError> {
        Ok(Circle {
            centre: self.point(&c.centre_mm, &format!("{table}.centre-mm"))?,
            radius: self.num(&c.radius_mm, &format!("{table}.radius-mm"), Rule::Positive)?,
        })
    }

    fn hamstring(&self, h: &RawHamstringUnit, table: &str) -> Result<HamstringUnit, InputError> {
        Ok(HamstringUnit {
            mif: self.num(&h.mif_n, &format!("{table}.mif-n"), Rule::Positive)?,
            insertion: self.point(&h.insertion_mm, &format!("{table}.insertion-mm"))?,
            origin: self.point(&h.origin_mm, &format!("{table}.origin-mm"))?,
        })
    }

    fn quadriceps(&self, q: &RawQuadricepsUnit, table: &str) -> Result<QuadricepsUnit, InputError> {
        Ok(QuadricepsUnit {
            mif: self.num(&q.mif_n, &format!("{table}.mif-n"), Rule::Positive)?,
            origin: self.point(&q.origin_mm, &format!("{table}.origin-mm"))?,
        })
    }

    fn ligament(&self, l: &RawLigament, table: &str) -> Result<LigamentParams, InputError> {
        Ok(LigamentParams {
            femoral: self.point(&l.femoral_mm, &format!("{table}.femoral-mm"))?,
            tibial: self.point(&l.tibial_mm, &format!("{table}.tibial-mm"))?,
            k_linear: self.num(
                &l.k_linear_n_per_mm,
                &format!("{table}.k-linear-n-per-mm"),
                Rule::Positive,
            )?,
            k_quadratic: l
                .k_quadratic_n_per_mm2
                .as_ref()
                .map(|k| self.num(k, &format!("{table}.k-quadratic-n-per-mm2"), Rule::Positive))
                .transpose()?,
            reference_strain: self.num(
                &l.reference_strain,
                &format!("{table}.reference-strain"),
                Rule::Within(-0.5, 0.5),
            )?,
        })
    }
}

impl Checker<'_> {
    /// Validates the conditions: unique names, known ligaments, rules in range,
    /// compensation references that name uncompensated conditions.
    /// The `[calibration]` table: every key a number of the scenario, every
    /// value `[min, max]` with `min < max`; in the file's order.
    fn calibration(
        &self,
        raw: &std::collections::BTreeMap<String, Point>,
        warnings: &mut Vec<String>,
    ) -> Result<Vec<FreeParameter>, InputError> {
        if raw.is_empty() {
            return Ok(Vec::new());
        }
        let mut doc = crate::edit::ScenarioDocument::parse(self.file, self.text)?;
        let mut out = Vec::new();
        for (path, bounds) in raw {
            let field = format!("calibration.\"{path}\"");
            let current = doc
                .number(path)
                .map_err(|e| self.error(bounds.span(), &field, e.to_string()))?;
            if path.starts_with("calibration") {
                return Err(self.error(
                    bounds.span(),
                    &field,
                    "a calibration cannot fit its own bounds",
                ));
            }
            let [min, max] = *bounds.get_ref();
            if !(min.is_finite() && max.is_finite() && min < max) {
                return Err(self.error(
                    bounds.span(),
                    &field,
                    format!("expected [min, max] with min < max, found [{min}, {max}]"),
                ));
            }
            if !(min..=max).contains(&current) {
                warnings.push(format!(
                    "{}: `{path}` = {current} is outside its calibration bounds [{min}, {max}]; a calibration starts from the nearest bound",
                    Location::at_offset(self.file, self.text, bounds.span().start)
                ));
            }
            out.push((
                bounds.span().start,
                FreeParameter {
                    path: path.clone(),
                    min,
                    max,
                    value: current,
                },
            ));
        }
        out.sort_by_key(|(offset, _)| *offset);
        Ok(out.into_iter().map(|(_, p)| p).collect())
    }

    fn conditions(&self, raw: &[RawCondition]) -> Result<Vec<Condition>, InputError> {
        if raw.is_empty() {
            return Err(InputError::new(
                Location::file(self.file),
                Some("conditions"),
                "a scenario needs at least one [[conditions]] entry",
            ));
        }
        let mut out: Vec<Condition> = Vec::new();
        for (i, c) in raw.iter().enumerate() {
            let field = |key: &str| format!("conditions[{i}].{key}");
            let name = c.name.get_ref().trim().to_string();
            if name.is_empty()
                || !name
                    .chars()
                    .all(|ch| ch.is_ascii_alphanumeric() || ch == '-' || ch == '_')
            {
                return Err(self.error(
                    c.name.span(),
                    &field("name"),
                    format!(
                        "expected a name of letters, digits, `-` and `_`, found {:?}",
                        c.name.get_ref()
                    ),
                ));
            }
            if out.iter().any(|o| o.name == name) {
                return Err(self.error(
                    c.name.span(),
                    &field("name"),
                    format!("a condition named `{name}` comes earlier"),
                ));
            }
            let cut = match c.knee.get_ref() {
                RawKnee::Healthy => LigamentSet::EMPTY,
                RawKnee::AclDeficient => LigamentSet::ACL,
                RawKnee::Cut(keys) => keys
                    .iter()
                    .map(|k| {
                        Ligament::from_key(k.get_ref()).ok_or_else(|| {
                            let known: Vec<&str> = Ligament::ALL.iter().map(|l| l.key()).collect();
                            self.error(
                                k.span(),
                                &field("knee.cut"),
                                format!(
                                    "unknown ligament {:?}: expected one of {}",
                                    k.get_ref(),
                                    known.join(", ")
                                ),
                            )
                        })
                    })
                    .collect::<Result<LigamentSet, _>>()?,
            };
            let rule = match c.activation.get_ref() {
                RawRule::Normal => ActivationRule::Normal,
                RawRule::Minimum => ActivationRule::Minimum,
                RawRule::Constant(a) => ActivationRule::Constant(self.num(
                    a,
                    &field("activation.constant"),
                    Rule::Within(0.0, 10.0),
                )?),
                RawRule::Compensate(comp) => {
                    let f = |key: &str| field(&format!("activation.compensate.{key}"));
                    let [start, end] = *comp.window_pct.get_ref();
                    let window_ok =
                        [start, end].iter().all(|v| (0.0..=100.0).contains(v)) && start <= end;
                    if !window_ok {
                        return Err(self.error(
                            comp.window_pct.span(),
                            &f("window-pct"),
                            format!("expected [start, end] with 0 ≤ start ≤ end ≤ 100 (% of cycle), found [{start}, {end}]"),
                        ));
                    }
                    ActivationRule::Compensate(Compensation {
                        fraction: self.num(
                            &comp.fraction,
                            &f("fraction"),
                            Rule::Within(0.0, 1.0),
                        )?,
                        window_pct: (start, end),
                        healthy: comp.healthy.get_ref().clone(),
                        deficient: comp.deficient.get_ref().clone(),
                        cap: comp
                            .cap
                            .as_ref()
                            .map(|cap| self.num(cap, &f("cap"), Rule::Within(0.0, 10.0)))
                            .transpose()?
                            .unwrap_or(DEFAULT_CAP),
                    })
                }
            };
            out.push(Condition { name, cut, rule });
        }
        // References name conditions that exist and are not compensated themselves.
        for (i, c) in raw.iter().enumerate() {
            if let RawRule::Compensate(comp) = c.activation.get_ref() {
                for (key, reference) in [("healthy", &comp.healthy), ("deficient", &comp.deficient)]
                {
                    let target = out.iter().find(|o| o.name == *reference.get_ref());
                    let field = format!("conditions[{i}].activation.compensate.{key}");
                    match target {
                        None => {
                            let names: Vec<&str> = out.iter().map(|o| o.name.as_str()).collect();
                            return Err(self.error(
                                reference.span(),
                                &field,
                                format!(
                                    "no condition named {:?}: expected one of {}",
                                    reference.get_ref(),
                                    names.join(", ")
                                ),
                            ));
                        }
                        Some(t) if matches!(t.rule, ActivationRule::Compensate(_)) => {
                            return Err(self.error(
                                reference.span(),
                                &field,
                                format!("`{}` is itself compensated: a reference must be solved with its own rule", t.name),
                            ));
                        }
                        Some(_) => {}
                    }
                }
            }
        }
        Ok(out)
    }
}

impl RawLigaments {
    fn get(&self, l: Ligament) -> &RawLigament {
        match l {
            Ligament::Aacl => &self.aacl,
            Ligament::Pacl => &self.pacl,
            Ligament::Apcl => &self.apcl,
            Ligament::Ppcl => &self.ppcl,
            Ligament::Mcl => &self.mcl,
            Ligament::Lcl => &self.lcl,
            Ligament::Capsule => &self.capsule,
        }
    }
}

impl Scenario {
    /// The embedded published study.
    pub fn embedded() -> Self {
        Self::parse(EMBEDDED_SCENARIO_NAME, EMBEDDED_SCENARIO, None)
            .expect("the embedded scenario is valid (checked by tests)")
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
    /// with `None` only the embedded gait data can be named.
    pub fn parse(file: &str, text: &str, dir: Option<&Path>) -> Result<Self, InputError> {
        Self::parse_inner(file, text, dir, None)
    }

    /// Parses an edited version of this scenario's text that names the same
    /// gait data, reusing the gait cycle already read (for a calibration's many
    /// evaluations).
    pub fn reparse(&self, text: &str) -> Result<Self, InputError> {
        Self::parse_inner(&self.source, text, None, Some(self))
    }

    fn parse_inner(
        file: &str,
        text: &str,
        dir: Option<&Path>,
        same_gait_as: Option<&Scenario>,
    ) -> Result<Self, InputError> {
        let raw: RawScenario = toml::from_str(text).map_err(|e| {
            let message = e.message().trim_end().to_string();
            match e.span() {
                Some(span) => InputError::new(
                    Location::at_offset(file, text, span.start),
                    field_at(text, span.start, &message).as_deref(),
                    message,
                ),
                None => InputError::new(Location::file(file), None, message),
            }
        })?;
        let ck = Checker { file, text };

        let condyle = Ellipse {
            centre: ck.point(&raw.condyle.centre_mm, "condyle.centre-mm")?,
            a: ck.num(
                &raw.condyle.semi_axis_a_mm,
                "condyle.semi-axis-a-mm",
                Rule::Positive,
            )?,
            b: ck.num(
                &raw.condyle.semi_axis_b_mm,
                "condyle.semi-axis-b-mm",
                Rule::Positive,
            )?,
            tilt_rad: ck
                .num(
                    &raw.condyle.tilt_deg,
                    "condyle.tilt-deg",
                    Rule::Within(-90.0, 90.0),
                )?
                .to_radians(),
        };
        let mut ligaments = [LigamentParams {
            femoral: Vec2::zeros(),
            tibial: Vec2::zeros(),
            k_linear: 0.0,
            k_quadratic: None,
            reference_strain: 0.0,
        }; 7];
        for l in Ligament::ALL {
            ligaments[l.index()] =
                ck.ligament(raw.ligaments.get(l), &format!("ligaments.{}", l.key()))?;
        }
        let params = KneeParams {
            slope_rad: ck
                .num(
                    &raw.plateau.slope_deg,
                    "plateau.slope-deg",
                    Rule::Within(-30.0, 30.0),
                )?
                .to_radians(),
            x_ref: ck.num(
                &raw.plateau.x_ref_mm,
                "plateau.x-ref-mm",
                Rule::Within(-50.0, 50.0),
            )?,
            condyle,
            groove: ck.circle(&raw.groove, "groove")?,
            patella_height: ck.num(&raw.patella.height_mm, "patella.height-mm", Rule::Positive)?,
            patella_thickness: ck.num(
                &raw.patella.thickness_mm,
                "patella.thickness-mm",
                Rule::Positive,
            )?,
            tendon_length: ck.num(
                &raw.patellar_tendon.length_mm,
                "patellar-tendon.length-mm",
                Rule::Positive,
            )?,
            tuberosity: ck.point(
                &raw.patellar_tendon.tuberosity_mm,
                "patellar-tendon.tuberosity-mm",
            )?,
            hamstrings: [
                ck.hamstring(&raw.hamstrings.long_head, "hamstrings.long-head")?,
                ck.hamstring(&raw.hamstrings.short_head, "hamstrings.short-head")?,
            ],
            action_circle: ck.circle(&raw.action_circle, "action-circle")?,
            quadriceps: [
                ck.quadriceps(&raw.quadriceps.vasti, "quadriceps.vasti")?,
                ck.quadriceps(&raw.quadriceps.rectus_femoris, "quadriceps.rectus-femoris")?,
            ],
            shank: ShankParams {
                mass_kg: ck.num(&raw.shank.mass_kg, "shank.mass-kg", Rule::Positive)?,
                inertia_kg_m2: ck.num(
                    &raw.shank.inertia_kg_m2,
                    "shank.inertia-kg-m2",
                    Rule::Positive,
                )?,
                knee_to_p_mm: ck.num(
                    &raw.shank.knee_to_p_mm,
                    "shank.knee-to-p-mm",
                    Rule::Within(0.0, 100.0),
                )?,
            },
            linear_strain: ck.num(
                &raw.ligaments.linear_strain,
                "ligaments.linear-strain",
                Rule::Between(0.0, 0.5),
            )?,
            ligaments,
            gastrocnemius: None,
        };
        let normal = &raw.activation.normal;
        let normal_activation = NormalActivation {
            peak: ck.num(
                &normal.peak,
                "activation.normal.peak",
                Rule::Within(0.0, 3.0),
            )?,
            peak_pct: ck.num(
                &normal.peak_pct,
                "activation.normal.peak-pct",
                Rule::Within(0.0, 100.0),
            )?,
            width_pct: ck.num(
                &normal.width_pct,
                "activation.normal.width-pct",
                Rule::Positive,
            )?,
            periodic: normal.periodic,
        };

        let model = KneeModel::new(params)
            .map_err(|e| InputError::new(Location::file(file), None, e.to_string()))?;

        let mut warnings = Vec::new();
        for l in Ligament::ALL {
            if raw.ligaments.get(l).k_quadratic_n_per_mm2.is_some() {
                let jump = model.laws[l.index()].jump_at_threshold();
                let law: &LigamentLaw = &model.laws[l.index()];
                let at_threshold = law.k_linear * law.linear_strain * law.zero_load_length;
                if jump.abs() > 1e-6 * at_threshold.max(1.0) {
                    warnings.push(format!(
                        "{file}: `ligaments.{}.k-quadratic-n-per-mm2`: the {} law jumps by {:.1} N at twice the linear-threshold strain (continuous value: {:.3} N/mm²)",
                        l.key(),
                        l.label(),
                        jump,
                        LigamentLaw::continuous_k_quadratic(law.k_linear, law.zero_load_length, law.linear_strain),
                    ));
                }
            }
        }

        let conditions = ck.conditions(&raw.conditions)?;
        let calibration = ck.calibration(&raw.calibration, &mut warnings)?;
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
            None => load_gait(&ck, &raw.scenario.gait, dir)?,
        };

        Ok(Self {
            name: raw.scenario.name,
            description: raw.scenario.description,
            source: file.to_string(),
            text: text.to_string(),
            gait_path,
            model,
            gait,
            normal_activation,
            conditions,
            calibration,
            warnings,
        })
    }
}

/// The dotted name of the key at byte `offset` of a scenario's text, for the
/// errors the TOML reader reports by position only: the last table header
/// before it, and the key on its line (or, for a missing field, the key the
/// message names).
fn field_at(text: &str, offset: usize, message: &str) -> Option<String> {
    let before = &text[..crate::error::char_boundary_at_or_before(text, offset)];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[line_start..]
        .find('\n')
        .map_or(text.len(), |i| line_start + i);
    let line = text[line_start..line_end].trim();
    let table_of = |header: &str| {
        header
            .trim_start_matches('[')
            .split(']')
            .next()
            .map(|t| t.trim().to_string())
    };
    let table = if line.starts_with('[') {
        table_of(line)
    } else {
        before[..line_start]
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('['))
            .and_then(table_of)
    };
    let key = match message.strip_prefix("missing field `") {
        Some(rest) => rest.split('`').next().map(str::to_string),
        None if !line.starts_with('[') => line.split('=').next().map(|k| k.trim().to_string()),
        None => None,
    };
    match (table, key) {
        (Some(t), Some(k)) if !k.is_empty() => Some(format!("{t}.{k}")),
        (Some(t), _) => Some(t),
        (None, Some(k)) if !k.is_empty() => Some(k),
        _ => None,
    }
}

/// Reads the gait file a scenario names; the embedded copy stands in for
/// [`EMBEDDED_GAIT_PATH`] when no such file exists.
fn load_gait(
    ck: &Checker<'_>,
    gait: &Spanned<String>,
    dir: Option<&Path>,
) -> Result<GaitCycle, InputError> {
    let name = gait.get_ref();
    let path: Option<PathBuf> = dir.map(|d| d.join(name));
    match path {
        Some(path) if path.exists() => {
            let shown = path.display().to_string();
            let text = std::fs::read_to_string(&path).map_err(|e| {
                ck.error(
                    gait.span(),
                    "scenario.gait",
                    format!("cannot read {shown}: {e}"),
                )
            })?;
            GaitCycle::parse(&shown, &text)
        }
        _ if name == EMBEDDED_GAIT_PATH => {
            GaitCycle::parse("scenarios/gait/winter-normal.csv (embedded)", EMBEDDED_GAIT)
        }
        Some(path) => Err(ck.error(
            gait.span(),
            "scenario.gait",
            format!("no gait file at {}", path.display()),
        )),
        None => Err(ck.error(
            gait.span(),
            "scenario.gait",
            format!("only the embedded gait data `{EMBEDDED_GAIT_PATH}` can be named here"),
        )),
    }
}

impl Scenario {
    /// The knee loads of every gait sample (docs/model.md §4).
    pub fn loads(&self) -> Vec<crate::loads::KneeLoads> {
        self.gait
            .samples
            .iter()
            .map(|g| crate::loads::knee_loads(g, &self.model))
            .collect()
    }

    /// The normal hamstring activation at every gait sample.
    pub fn normal_activations(&self) -> Vec<f64> {
        self.gait
            .samples
            .iter()
            .map(|g| self.normal_activation.at(g.pct))
            .collect()
    }
}

impl Scenario {
    /// Runs the scenario's study: every condition.
    pub fn run_study(&self) -> crate::study::StudyResult {
        self.run_conditions(&self.conditions)
    }

    /// Runs some conditions with this scenario's knee, gait and normal
    /// activation.
    pub fn run_conditions(&self, conditions: &[Condition]) -> crate::study::StudyResult {
        crate::study::run(
            &self.model,
            &self.loads(),
            &self.normal_activations(),
            conditions,
        )
    }

    /// The scenario's file, parsed for editing (see [`crate::edit`]).
    pub fn document(&self) -> crate::edit::ScenarioDocument {
        crate::edit::ScenarioDocument::parse(&self.source, &self.text)
            .expect("a scenario that loaded parses as a document")
    }

    pub fn condition(&self, name: &str) -> Option<&Condition> {
        self.conditions.iter().find(|c| c.name == name)
    }
}
