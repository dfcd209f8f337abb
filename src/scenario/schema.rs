//! The scenario file's schema: what serde reads, before any check. Keys are
//! kebab-case with their units in the name; unknown keys are errors. The
//! checks that turn these into the model's parameters are in the sibling
//! modules (docs/model.md §9).

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::checks::{Bounds, Num, Point, Window};
use crate::ligament::Ligament;

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawScenario {
    pub scenario: RawMeta,
    pub plateau: RawPlateau,
    pub condyle: RawEllipse,
    pub groove: RawCircle,
    pub patella: RawPatella,
    pub patellar_tendon: RawTendon,
    pub hamstrings: RawHamstrings,
    pub action_circle: RawCircle,
    pub quadriceps: RawQuadriceps,
    pub shank: RawShank,
    pub ligaments: RawLigaments,
    pub activation: RawActivation,
    pub conditions: Vec<RawCondition>,
    /// The gastrocnemius, an extension of the published model
    /// (docs/model.md §4.1); absent, the published model.
    #[serde(default)]
    pub gastrocnemius: Option<RawGastrocnemius>,
    /// The walking subject whose gait data the scenario uses; optional, and
    /// needed only for results in body weights.
    #[serde(default)]
    pub subject: Option<RawSubject>,
    /// Free parameters of a calibration: dotted path → `[min, max]`.
    #[serde(default)]
    pub calibration: BTreeMap<String, Bounds>,
    /// Bounds a robustness study samples within: dotted path → `[min, max]`.
    #[serde(default)]
    pub robustness: BTreeMap<String, Bounds>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawCondition {
    pub name: Spanned<String>,
    pub knee: Spanned<RawKnee>,
    pub activation: Spanned<RawRule>,
    /// The condition of another scenario this one was edited from (written by
    /// the interface's save), so that the two stay comparable.
    #[serde(default)]
    pub edited_from: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub enum RawKnee {
    Healthy,
    AclDeficient,
    /// The healthy knee with these ligaments cut.
    Cut(Vec<Spanned<String>>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub enum RawRule {
    Normal,
    Minimum,
    /// The knee's minimum activation, raised to this floor where it is lower.
    Floor(Num),
    Constant(Num),
    Compensate(RawCompensate),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawCompensate {
    pub fraction: Num,
    pub window_pct: Window,
    pub healthy: Spanned<String>,
    pub deficient: Spanned<String>,
    #[serde(default)]
    pub cap: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawMeta {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub gait: Spanned<String>,
    /// Added to the gait file's knee angle to give the model's flexion α.
    #[serde(default)]
    pub knee_angle_offset_deg: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawPlateau {
    pub slope_deg: Num,
    pub x_ref_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawEllipse {
    pub centre_mm: Point,
    pub semi_axis_a_mm: Num,
    pub semi_axis_b_mm: Num,
    pub tilt_deg: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawCircle {
    pub centre_mm: Point,
    pub radius_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawPatella {
    pub height_mm: Num,
    pub thickness_mm: Num,
    /// The corners of the posterior face may bear on the groove (docs/model.md
    /// §2.1); absent, the published model (a contact off the face is
    /// infeasible).
    #[serde(default)]
    pub extended_contact: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawTendon {
    pub length_mm: Num,
    pub tuberosity_mm: Point,
    /// The extensor mechanism may go slack (docs/model.md §5.5); absent, the
    /// published model (the tendon's tension must be positive).
    #[serde(default)]
    pub may_go_slack: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawHamstrings {
    pub long_head: RawHamstringUnit,
    pub short_head: RawHamstringUnit,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawHamstringUnit {
    pub mif_n: Num,
    pub insertion_mm: Point,
    pub origin_mm: Point,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawQuadriceps {
    pub vasti: RawQuadricepsUnit,
    pub rectus_femoris: RawQuadricepsUnit,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawQuadricepsUnit {
    pub mif_n: Num,
    pub origin_mm: Point,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawSubject {
    pub mass_kg: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawShank {
    pub mass_kg: Num,
    pub inertia_kg_m2: Num,
    pub knee_to_p_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawLigaments {
    pub linear_strain: Num,
    pub aacl: RawLigament,
    pub pacl: RawLigament,
    pub apcl: RawLigament,
    pub ppcl: RawLigament,
    pub mcl: RawLigament,
    pub lcl: RawLigament,
    pub capsule: RawLigament,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawLigament {
    pub femoral_mm: Point,
    pub tibial_mm: Point,
    pub k_linear_n_per_mm: Num,
    #[serde(default)]
    pub k_quadratic_n_per_mm2: Option<Num>,
    pub reference_strain: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawGastrocnemius {
    pub share: Num,
    pub via_point_mm: Point,
    pub calcaneus_mm: Num,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawActivation {
    pub normal: RawNormalActivation,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawNormalActivation {
    pub peak: Num,
    pub peak_pct: Num,
    pub width_pct: Num,
    pub periodic: bool,
}

impl RawLigaments {
    pub fn get(&self, l: Ligament) -> &RawLigament {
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
