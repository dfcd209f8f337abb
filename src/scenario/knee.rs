//! The knee's parameters and the normal activation, checked from the schema:
//! every number valid for the model and plausible for a knee (docs/model.md
//! §9), each error at its line with its dotted field.

use super::schema::{
    RawCircle, RawGastrocnemius, RawHamstringUnit, RawLigament, RawNormalActivation,
    RawQuadricepsUnit, RawScenario, RawSubject,
};
use crate::activation::NormalActivation;
use crate::checks::{Checker, Num, Plausible, Rule};
use crate::error::InputError;
use crate::gait::GaitCycle;
use crate::geometry::{Ellipse, Vec2};
use crate::ligament::{Ligament, LigamentLaw};
use crate::loads::gastrocnemius_pull;
use crate::params::{
    Circle, GastrocnemiusParams, HamstringUnit, KneeModel, KneeParams, LigamentParams,
    QuadricepsUnit, ShankParams,
};

/// Coordinates of points in the femoral or tibial frame (mm): the muscles'
/// effective origins reach 400 mm up the femur.
const COORDINATE: Plausible = Plausible::new(-500.0, 500.0, "mm", "a coordinate");
/// The condyle's semi-axes, the groove's and the action circle's radii.
const RADIUS: Plausible = Plausible::new(5.0, 80.0, "mm", "a radius");
const PATELLA_HEIGHT: Plausible = Plausible::new(10.0, 80.0, "mm", "a patella's height");
const PATELLA_THICKNESS: Plausible = Plausible::new(5.0, 50.0, "mm", "a patella's thickness");
const TENDON_LENGTH: Plausible = Plausible::new(20.0, 100.0, "mm", "a patellar tendon's length");
/// A muscle unit's maximal isometric force.
const MIF: Plausible = Plausible::new(50.0, 20_000.0, "N", "a maximal isometric force");
const STIFFNESS: Plausible = Plausible::new(1.0, 2000.0, "N/mm", "a ligament's stiffness");
const TOE_STIFFNESS: Plausible =
    Plausible::new(0.1, 500.0, "N/mm²", "a ligament's toe-region coefficient");
const SHANK_MASS: Plausible = Plausible::new(0.5, 20.0, "kg", "a shank's mass");
/// A walking adult's mass (the gait data's subject).
const SUBJECT_MASS: Plausible = Plausible::new(20.0, 250.0, "kg", "a walking subject's mass");
const SHANK_INERTIA: Plausible = Plausible::new(0.001, 1.0, "kg·m²", "a shank's inertia");
/// The calcaneal insertion's distance from the heel marker toward the ankle
/// marker: Winter's two markers are about 74 mm apart.
const CALCANEUS: Plausible = Plausible::new(0.0, 60.0, "mm", "the heel-to-insertion distance");

/// The knee model and the warnings worth telling (a ligament law that jumps).
pub fn knee(
    ck: &Checker<'_>,
    raw: &RawScenario,
    warnings: &mut Vec<String>,
) -> Result<KneeModel, InputError> {
    let condyle = Ellipse {
        centre: ck.point(&raw.condyle.centre_mm, "condyle.centre-mm", COORDINATE)?,
        a: length(
            ck,
            &raw.condyle.semi_axis_a_mm,
            "condyle.semi-axis-a-mm",
            RADIUS,
        )?,
        b: length(
            ck,
            &raw.condyle.semi_axis_b_mm,
            "condyle.semi-axis-b-mm",
            RADIUS,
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
            ligament(ck, raw.ligaments.get(l), &format!("ligaments.{}", l.key()))?;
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
        groove: circle(ck, &raw.groove, "groove")?,
        patella_height: length(
            ck,
            &raw.patella.height_mm,
            "patella.height-mm",
            PATELLA_HEIGHT,
        )?,
        patella_thickness: length(
            ck,
            &raw.patella.thickness_mm,
            "patella.thickness-mm",
            PATELLA_THICKNESS,
        )?,
        patella_extended_contact: raw.patella.extended_contact.unwrap_or(false),
        extensors_may_go_slack: raw.patellar_tendon.may_go_slack.unwrap_or(false),
        tendon_length: length(
            ck,
            &raw.patellar_tendon.length_mm,
            "patellar-tendon.length-mm",
            TENDON_LENGTH,
        )?,
        tuberosity: ck.point(
            &raw.patellar_tendon.tuberosity_mm,
            "patellar-tendon.tuberosity-mm",
            COORDINATE,
        )?,
        hamstrings: [
            hamstring(ck, &raw.hamstrings.long_head, "hamstrings.long-head")?,
            hamstring(ck, &raw.hamstrings.short_head, "hamstrings.short-head")?,
        ],
        action_circle: circle(ck, &raw.action_circle, "action-circle")?,
        quadriceps: [
            quadriceps(ck, &raw.quadriceps.vasti, "quadriceps.vasti")?,
            quadriceps(
                ck,
                &raw.quadriceps.rectus_femoris,
                "quadriceps.rectus-femoris",
            )?,
        ],
        shank: ShankParams {
            mass_kg: ck.plausible(
                &raw.shank.mass_kg,
                "shank.mass-kg",
                Rule::Positive,
                SHANK_MASS,
            )?,
            inertia_kg_m2: ck.plausible(
                &raw.shank.inertia_kg_m2,
                "shank.inertia-kg-m2",
                Rule::Positive,
                SHANK_INERTIA,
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
        gastrocnemius: raw
            .gastrocnemius
            .as_ref()
            .map(|g| gastrocnemius(ck, g))
            .transpose()?,
    };
    let model = KneeModel::new(params).map_err(|e| ck.file_error(None, e.to_string()))?;
    law_warnings(ck.file, raw, &model, warnings);
    Ok(model)
}

/// The normal hamstring activation curve (docs/model.md §6).
pub fn normal_activation(
    ck: &Checker<'_>,
    normal: &RawNormalActivation,
) -> Result<NormalActivation, InputError> {
    Ok(NormalActivation {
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
    })
}

/// The gastrocnemius (docs/model.md §4.1): its share of the plantarflexor
/// moment, its via point behind the condyles (in F) and its insertion on the
/// calcaneus.
fn gastrocnemius(
    ck: &Checker<'_>,
    g: &RawGastrocnemius,
) -> Result<GastrocnemiusParams, InputError> {
    Ok(GastrocnemiusParams {
        share: ck.num(&g.share, "gastrocnemius.share", Rule::Within(0.0, 1.0))?,
        via_point: ck.point(&g.via_point_mm, "gastrocnemius.via-point-mm", COORDINATE)?,
        calcaneus_mm: ck.plausible(
            &g.calcaneus_mm,
            "gastrocnemius.calcaneus-mm",
            Rule::NonNegative,
            CALCANEUS,
        )?,
    })
}

/// The least moment arm (m) of the gastrocnemius about the ankle that a
/// scenario may give: a line through the ankle would ask an unbounded force.
const LEAST_MOMENT_ARM_M: f64 = 0.002;

/// With a gastrocnemius, the gait data must carry the heel marker, and the
/// muscle's line must pass clear of the ankle on every sample.
pub fn check_gastrocnemius(
    ck: &Checker<'_>,
    raw: &RawScenario,
    model: &KneeModel,
    gait: &GaitCycle,
) -> Result<(), InputError> {
    let (Some(params), Some(g)) = (model.params.gastrocnemius, raw.gastrocnemius.as_ref()) else {
        return Ok(());
    };
    gait.require_heel_marker()?;
    for sample in &gait.samples {
        let pull = gastrocnemius_pull(sample, model, &params);
        if !pull.moment_arm_m.is_finite() || pull.moment_arm_m < LEAST_MOMENT_ARM_M {
            return Err(ck.error(
                g.via_point_mm.span(),
                "gastrocnemius.via-point-mm",
                format!(
                    "the gastrocnemius' line passes {:.1} mm from the ankle at {}% of the cycle (at least {} mm is needed)",
                    pull.moment_arm_m * 1000.0,
                    sample.pct,
                    LEAST_MOMENT_ARM_M * 1000.0
                ),
            ));
        }
    }
    Ok(())
}

/// A positive length in its plausible range.
fn length(ck: &Checker<'_>, v: &Num, field: &str, plausible: Plausible) -> Result<f64, InputError> {
    ck.plausible(v, field, Rule::Positive, plausible)
}

fn circle(ck: &Checker<'_>, c: &RawCircle, table: &str) -> Result<Circle, InputError> {
    Ok(Circle {
        centre: ck.point(&c.centre_mm, &format!("{table}.centre-mm"), COORDINATE)?,
        radius: length(ck, &c.radius_mm, &format!("{table}.radius-mm"), RADIUS)?,
    })
}

fn hamstring(
    ck: &Checker<'_>,
    h: &RawHamstringUnit,
    table: &str,
) -> Result<HamstringUnit, InputError> {
    Ok(HamstringUnit {
        mif: ck.plausible(&h.mif_n, &format!("{table}.mif-n"), Rule::Positive, MIF)?,
        insertion: ck.point(
            &h.insertion_mm,
            &format!("{table}.insertion-mm"),
            COORDINATE,
        )?,
        origin: ck.point(&h.origin_mm, &format!("{table}.origin-mm"), COORDINATE)?,
    })
}

fn quadriceps(
    ck: &Checker<'_>,
    q: &RawQuadricepsUnit,
    table: &str,
) -> Result<QuadricepsUnit, InputError> {
    Ok(QuadricepsUnit {
        mif: ck.plausible(&q.mif_n, &format!("{table}.mif-n"), Rule::Positive, MIF)?,
        origin: ck.point(&q.origin_mm, &format!("{table}.origin-mm"), COORDINATE)?,
    })
}

fn ligament(ck: &Checker<'_>, l: &RawLigament, table: &str) -> Result<LigamentParams, InputError> {
    Ok(LigamentParams {
        femoral: ck.point(&l.femoral_mm, &format!("{table}.femoral-mm"), COORDINATE)?,
        tibial: ck.point(&l.tibial_mm, &format!("{table}.tibial-mm"), COORDINATE)?,
        k_linear: ck.plausible(
            &l.k_linear_n_per_mm,
            &format!("{table}.k-linear-n-per-mm"),
            Rule::Positive,
            STIFFNESS,
        )?,
        k_quadratic: l
            .k_quadratic_n_per_mm2
            .as_ref()
            .map(|k| {
                ck.plausible(
                    k,
                    &format!("{table}.k-quadratic-n-per-mm2"),
                    Rule::Positive,
                    TOE_STIFFNESS,
                )
            })
            .transpose()?,
        reference_strain: ck.num(
            &l.reference_strain,
            &format!("{table}.reference-strain"),
            Rule::Within(-0.5, 0.5),
        )?,
    })
}

/// Warns where an explicit toe-region coefficient makes a ligament's law jump
/// at twice the linear-threshold strain (docs/model.md §3).
fn law_warnings(file: &str, raw: &RawScenario, model: &KneeModel, warnings: &mut Vec<String>) {
    for l in Ligament::ALL {
        if raw.ligaments.get(l).k_quadratic_n_per_mm2.is_none() {
            continue;
        }
        let law: &LigamentLaw = &model.laws[l.index()];
        let jump = law.jump_at_threshold();
        let at_threshold = law.k_linear * law.linear_strain * law.zero_load_length;
        if jump.abs() > 1e-6 * at_threshold.max(1.0) {
            warnings.push(format!(
                "{file}: `ligaments.{}.k-quadratic-n-per-mm2`: the {} law jumps by {:.1} N at twice the linear-threshold strain (continuous value: {:.3} N/mm²)",
                l.key(),
                l.label(),
                jump,
                LigamentLaw::continuous_k_quadratic(
                    law.k_linear,
                    law.zero_load_length,
                    law.linear_strain
                ),
            ));
        }
    }
}

/// The subject's mass, where the scenario gives one (`[subject] mass-kg`).
pub fn subject_mass(ck: &Checker, raw: Option<&RawSubject>) -> Result<Option<f64>, InputError> {
    raw.map(|s| ck.plausible(&s.mass_kg, "subject.mass-kg", Rule::Positive, SUBJECT_MASS))
        .transpose()
}
