//! Loads on the tibia from the gait data (docs/model.md §4): the shank's
//! Newton–Euler equilibrium (the Winter format), or the resultant the file
//! gives at the knee joint centre shifted to P (the knee-loads format), is
//! the resultant force and moment about P of everything that crosses the
//! knee, in the tibial frame. With a gastrocnemius
//! (docs/model.md §4.1) the shank also gets that muscle's pull at the
//! calcaneus back from the foot's net load.

use crate::gait::{GaitSample, GivenKneeLoad, ShankDynamics, ShankLoad};
use crate::geometry::{CondyleTangency, Rotation, Vec2, cross};
use crate::params::{GastrocnemiusParams, KneeModel, ShankParams};

/// Gravity (m/s²), acting along −Y of the gait data's frame.
pub const GRAVITY: f64 = 9.81;

/// What one sample of the gait cycle asks of the knee.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KneeLoads {
    /// % of the gait cycle.
    pub pct: f64,
    /// Knee flexion α, positive in flexion, as the data give it (deg) and in rad.
    pub flexion_deg: f64,
    pub flexion_rad: f64,
    /// Resultant force on the tibia across the knee, in T (N).
    pub force: Vec2,
    /// Its moment about P, CCW positive (N·mm).
    pub moment_p: f64,
    /// The gastrocnemius force `F_G` (N) included in the loads; `None` for a
    /// model without a gastrocnemius, 0 where the ankle moment is dorsiflexor
    /// (docs/model.md §4.1).
    pub gastrocnemius_force_n: Option<f64>,
}

/// The knee resultant in the gait data's global frame G (SI units), about a
/// point of the shank line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlobalKneeResultant {
    /// N, in G.
    pub force: Vec2,
    /// N·m, about `point`.
    pub moment: f64,
    /// m, in G.
    pub point: Vec2,
}

/// The shank line's unit direction in G, from the ankle to the knee marker.
fn shank_direction(sample: &GaitSample) -> Vec2 {
    let theta = sample.leg_angle_deg.to_radians();
    Vec2::new(theta.cos(), theta.sin())
}

/// The point of the shank line `knee_to_p_m` distal to the knee marker, in G
/// (m). A knee-loads file without markers places the knee joint centre at
/// G's origin: only the gastrocnemius, which needs the markers, reads where
/// the shank is.
fn point_on_shank(sample: &GaitSample, knee_to_p_m: f64) -> Vec2 {
    sample.knee_marker().unwrap_or_default() - knee_to_p_m * shank_direction(sample)
}

/// The resultant across the knee on the tibia, in G, about P placed
/// `knee_to_p_m` distal to the knee marker on the shank line: the shank's
/// Newton–Euler equilibrium in the Winter format, the file's own resultant
/// shifted from the knee joint centre K to P in the knee-loads format
/// (`M_P = M_K + (K − P) × F`, docs/model.md §4).
pub fn knee_resultant(
    sample: &GaitSample,
    shank: &ShankParams,
    knee_to_p_m: f64,
) -> GlobalKneeResultant {
    match &sample.load {
        ShankLoad::Shank(dynamics) => shank_equilibrium(sample, dynamics, shank, knee_to_p_m),
        ShankLoad::Knee(given) => shifted_to_p(sample, given, knee_to_p_m),
    }
}

/// The knee-loads format's resultant, from T to G (`v_G = R(θ_leg − 90°) v_T`)
/// and from the knee joint centre to P: `K − P = d_KP` along the shank line.
fn shifted_to_p(
    sample: &GaitSample,
    given: &GivenKneeLoad,
    knee_to_p_m: f64,
) -> GlobalKneeResultant {
    let force = Rotation::new((sample.leg_angle_deg - 90.0).to_radians()).apply(given.force);
    let moment = given.moment_nm + cross(knee_to_p_m * shank_direction(sample), force);
    GlobalKneeResultant {
        force,
        moment,
        point: point_on_shank(sample, knee_to_p_m),
    }
}

/// Exact Newton–Euler for the shank (docs/model.md §4), about P placed
/// `knee_to_p_m` distal to the knee marker on the shank line:
///
/// `F_knee = m a_C − F_ankle − m g`,
/// `M_knee,P = I_C α + (C − P) × m a_C − M_ankle − (A − P) × F_ankle − (C − P) × m g`.
fn shank_equilibrium(
    sample: &GaitSample,
    d: &ShankDynamics,
    shank: &ShankParams,
    knee_to_p_m: f64,
) -> GlobalKneeResultant {
    let m = shank.mass_kg;
    let gravity = Vec2::new(0.0, -GRAVITY);
    let p = point_on_shank(sample, knee_to_p_m);
    let inertial = m * d.com_acceleration;
    let force = inertial - d.ankle_force - m * gravity;
    let c = d.com - p;
    let moment = shank.inertia_kg_m2 * d.leg_alpha_rad_s2 + cross(c, inertial)
        - d.ankle_moment
        - cross(d.ankle_marker - p, d.ankle_force)
        - cross(c, m * gravity);
    GlobalKneeResultant {
        force,
        moment,
        point: p,
    }
}

/// The gastrocnemius at one sample (docs/model.md §4.1), in the gait data's
/// global frame G and SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GastrocnemiusPull {
    /// The calcaneal insertion `C` (m).
    pub insertion: Vec2,
    /// The via point `Q` (m), placed with the femur at `X0 = X_ref` on the
    /// plateau at the sample's flexion.
    pub via_point: Vec2,
    /// `e = (Q − C)/|Q − C|`, the direction of the pull on the calcaneus.
    pub direction: Vec2,
    /// `r = |(C − A) × e|` (m), the moment arm about the ankle marker A.
    pub moment_arm_m: f64,
    /// `F_G = s · max(0, M_ankle) / r` (N).
    pub force_n: f64,
}

/// Where the gastrocnemius runs at a sample and how hard it pulls
/// (docs/model.md §4.1).
///
/// - `C = H + d_c (A − H)/|A − H|`, from the heel marker H toward the ankle
///   marker A.
/// - `Q_T = R(α) q_F + (X_ref, Y0(X_ref, α))`: the via point with the femur
///   resting on the plateau (§2's tangency) at `X0 = X_ref`, so that the pull
///   is known before the solve; then to G like any point of T, whose origin is
///   P and whose axes are turned by `θ_leg − 90°` from G's (§4).
/// - `F_G = s · max(0, M_ankle) / r`: the muscle's share of the plantarflexor
///   moment the foot exerts on the shank (`M_ankle > 0`), 0 where it is
///   dorsiflexor.
///
/// # Panics
///
/// If the sample has no heel marker, ankle marker or ankle moment: a gait
/// cycle used with a gastrocnemius is checked by
/// [`crate::gait::GaitCycle::require_heel_marker`] first.
pub fn gastrocnemius_pull(
    sample: &GaitSample,
    model: &KneeModel,
    gastrocnemius: &GastrocnemiusParams,
) -> GastrocnemiusPull {
    let needed = "a gait cycle used with a gastrocnemius has the heel marker, the ankle marker and the ankle moment";
    let (Some(heel), Some(ankle), Some(ankle_moment)) = (
        sample.heel_marker,
        sample.ankle_marker(),
        sample.ankle_moment(),
    ) else {
        panic!("{needed}");
    };
    let insertion = heel + gastrocnemius.calcaneus_mm / 1000.0 * (ankle - heel).normalize();

    let params = &model.params;
    let flexion = sample.knee_angle_deg.to_radians();
    let tangency = CondyleTangency::new(&params.condyle, &model.plateau, flexion);
    let femur_origin = Vec2::new(params.x_ref, tangency.y0(params.x_ref));
    let via_point_t = Rotation::new(flexion).apply(gastrocnemius.via_point) + femur_origin;
    // v_T = R(90° − θ_leg) v_G, so v_G = R(θ_leg − 90°) v_T, from P (mm to m).
    let to_global = Rotation::new((sample.leg_angle_deg - 90.0).to_radians());
    let p = point_on_shank(sample, params.shank.knee_to_p_mm / 1000.0);
    let via_point = p + to_global.apply(via_point_t) / 1000.0;

    let direction = (via_point - insertion).normalize();
    let moment_arm_m = cross(insertion - ankle, direction).abs();
    let force_n = gastrocnemius.share * ankle_moment.max(0.0) / moment_arm_m;
    GastrocnemiusPull {
        insertion,
        via_point,
        direction,
        moment_arm_m,
        force_n,
    }
}

/// The loads of one sample in the tibial frame and solver units: `v_T =
/// R(90° − θ_leg) v_G`, forces in N and moments in N·mm about P
/// (docs/model.md §4). A model with a gastrocnemius adds its pull `F_G e` at
/// the calcaneal insertion C to the shank's free body (docs/model.md §4.1):
///
/// `F_knee = (§4's F_knee) − F_G e`,
/// `M_knee,P = (§4's M_knee,P) − (C − P) × F_G e`.
///
/// # Panics
///
/// If the model has a gastrocnemius and the sample no heel marker (see
/// [`gastrocnemius_pull`]).
pub fn knee_loads(sample: &GaitSample, model: &KneeModel) -> KneeLoads {
    let shank = &model.params.shank;
    let mut g = knee_resultant(sample, shank, shank.knee_to_p_mm / 1000.0);
    let gastrocnemius_force_n = model.params.gastrocnemius.map(|params| {
        let pull = gastrocnemius_pull(sample, model, &params);
        // A slack muscle adds nothing: the loads stay exactly those of §4.
        if pull.force_n > 0.0 {
            let force = pull.force_n * pull.direction;
            g.force -= force;
            g.moment -= cross(pull.insertion - g.point, force);
        }
        pull.force_n
    });
    let to_tibia = Rotation::new((90.0 - sample.leg_angle_deg).to_radians());
    KneeLoads {
        pct: sample.pct,
        flexion_deg: sample.knee_angle_deg,
        flexion_rad: sample.knee_angle_deg.to_radians(),
        force: to_tibia.apply(g.force),
        moment_p: g.moment * 1000.0,
        gastrocnemius_force_n,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::GastrocnemiusParams;
    use crate::scenario::Scenario;

    #[test]
    fn without_a_gastrocnemius_the_loads_are_those_of_section_4() {
        let scenario = Scenario::embedded();
        assert_eq!(scenario.model.params.gastrocnemius, None);
        let g = &scenario.gait.samples[31];
        let loads = knee_loads(g, &scenario.model);
        let shank = &scenario.model.params.shank;
        let r = knee_resultant(g, shank, shank.knee_to_p_mm / 1000.0);
        assert_eq!(loads.gastrocnemius_force_n, None);
        assert_eq!(loads.moment_p, r.moment * 1000.0);
        assert_eq!(
            loads.force,
            Rotation::new((90.0 - g.leg_angle_deg).to_radians()).apply(r.force)
        );
    }

    #[test]
    #[should_panic(expected = "heel marker")]
    fn a_gastrocnemius_needs_the_heel_marker() {
        let mut scenario = Scenario::embedded();
        scenario.model.params.gastrocnemius = Some(GastrocnemiusParams::DEFAULT);
        let sample = GaitSample {
            heel_marker: None,
            ..scenario.gait.samples[31]
        };
        knee_loads(&sample, &scenario.model);
    }

    #[test]
    fn a_knee_loads_sample_is_shifted_from_the_knee_joint_centre_to_p() {
        use crate::gait::{GivenKneeLoad, ShankLoad};
        let scenario = Scenario::embedded();
        let d_mm = scenario.model.params.shank.knee_to_p_mm;
        let sample = GaitSample {
            load: ShankLoad::Knee(GivenKneeLoad {
                force: Vec2::new(-80.0, -600.0),
                moment_nm: 20.0,
                ankle_moment: None,
                markers: None,
            }),
            ..scenario.gait.samples[31]
        };
        let loads = knee_loads(&sample, &scenario.model);
        // M_P = M_K + (K − P) × F with K − P = (0, d_KP) in T: M_K − d_KP F_x.
        approx::assert_relative_eq!(loads.moment_p, 20_000.0 + d_mm * 80.0, max_relative = 1e-12);
        approx::assert_relative_eq!(loads.force.x, -80.0, max_relative = 1e-12);
        approx::assert_relative_eq!(loads.force.y, -600.0, max_relative = 1e-12);
        assert_eq!(loads.flexion_deg, sample.knee_angle_deg);
    }
}
