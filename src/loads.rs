//! Loads on the tibia from the gait data (docs/model.md §4): the shank's
//! Newton–Euler equilibrium gives the resultant force and moment about P of
//! everything that crosses the knee, in the tibial frame.

use crate::gait::GaitSample;
use crate::geometry::{Rotation, Vec2, cross};
use crate::params::ShankParams;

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

/// Exact Newton–Euler for the shank (docs/model.md §4), about P placed
/// `knee_to_p_m` distal to the knee marker on the shank line:
///
/// `F_knee = m a_C − F_ankle − m g`,
/// `M_knee,P = I_C α + (C − P) × m a_C − M_ankle − (A − P) × F_ankle − (C − P) × m g`.
pub fn knee_resultant(
    sample: &GaitSample,
    shank: &ShankParams,
    knee_to_p_m: f64,
) -> GlobalKneeResultant {
    let m = shank.mass_kg;
    let gravity = Vec2::new(0.0, -GRAVITY);
    let p = sample.knee_marker - knee_to_p_m * shank_direction(sample);
    let inertial = m * sample.com_acceleration;
    let force = inertial - sample.ankle_force - m * gravity;
    let c = sample.com - p;
    let moment = shank.inertia_kg_m2 * sample.leg_alpha_rad_s2 + cross(c, inertial)
        - sample.ankle_moment
        - cross(sample.ankle_marker - p, sample.ankle_force)
        - cross(c, m * gravity);
    GlobalKneeResultant {
        force,
        moment,
        point: p,
    }
}

/// The loads of one sample in the tibial frame and solver units: `v_T =
/// R(90° − θ_leg) v_G`, forces in N and moments in N·mm about P.
pub fn knee_loads(sample: &GaitSample, shank: &ShankParams) -> KneeLoads {
    let g = knee_resultant(sample, shank, shank.knee_to_p_mm / 1000.0);
    let to_tibia = Rotation::new((90.0 - sample.leg_angle_deg).to_radians());
    KneeLoads {
        pct: sample.pct,
        flexion_deg: sample.knee_angle_deg,
        flexion_rad: sample.knee_angle_deg.to_radians(),
        force: to_tibia.apply(g.force),
        moment_p: g.moment * 1000.0,
    }
}
