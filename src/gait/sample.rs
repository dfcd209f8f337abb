//! One sample of the gait cycle, in either gait format: its kinematics and
//! what loads the shank.

use crate::geometry::Vec2;

/// One sample of the gait cycle, in the gait data's global frame G (X forward,
/// Y up, seen from the right side) and SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitSample {
    /// % of the gait cycle.
    pub pct: f64,
    /// Knee flexion (deg), positive in flexion.
    pub knee_angle_deg: f64,
    /// Shank angle (deg), CCW from +X along the ankle→knee line.
    pub leg_angle_deg: f64,
    /// What loads the shank, as the file gives it.
    pub load: ShankLoad,
    /// The data set's own knee reaction on the shank (N, N·m about the knee
    /// marker), where the file carries it: a check of the loads, not an input.
    pub knee_reaction: Option<(Vec2, f64)>,
    /// The heel marker (m), where the file carries it: the gastrocnemius'
    /// calcaneal insertion is placed from it (docs/model.md §4.1).
    pub heel_marker: Option<Vec2>,
}

/// The loads on the shank at one sample, in one of the two formats.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShankLoad {
    /// The Winter format: the shank's motion and the foot's load on it, from
    /// which its Newton–Euler equilibrium gives the knee's (docs/model.md §4).
    Shank(ShankDynamics),
    /// The knee-loads format: the resultant on the tibia at the knee.
    Knee(GivenKneeLoad),
}

/// The shank's motion and the foot's load on it (the Winter format).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShankDynamics {
    /// Shank angular acceleration (rad/s²).
    pub leg_alpha_rad_s2: f64,
    /// Shank centre of mass (m) and its acceleration (m/s²).
    pub com: Vec2,
    pub com_acceleration: Vec2,
    /// Knee and ankle joint centres (m).
    pub knee_marker: Vec2,
    pub ankle_marker: Vec2,
    /// Force (N) and moment (N·m) the foot exerts on the shank at the ankle.
    pub ankle_force: Vec2,
    pub ankle_moment: f64,
}

/// The resultant on the tibia of everything that crosses the knee, as an
/// inverse-dynamics pipeline gives it (the knee-loads format).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GivenKneeLoad {
    /// In T: x anterior, y proximal (N).
    pub force: Vec2,
    /// About the knee joint centre, CCW seen from the right side, i.e.
    /// extension positive (N·m).
    pub moment_nm: f64,
    /// The plantarflexor moment the foot exerts on the shank (N·m), where
    /// the file gives it.
    pub ankle_moment: Option<f64>,
    /// The knee and ankle joint centres (m), where the file gives them.
    pub markers: Option<(Vec2, Vec2)>,
}

impl GaitSample {
    /// The knee joint centre in G (m), where the file gives it.
    pub fn knee_marker(&self) -> Option<Vec2> {
        match &self.load {
            ShankLoad::Shank(s) => Some(s.knee_marker),
            ShankLoad::Knee(k) => k.markers.map(|(knee, _)| knee),
        }
    }

    /// The ankle joint centre in G (m), where the file gives it.
    pub fn ankle_marker(&self) -> Option<Vec2> {
        match &self.load {
            ShankLoad::Shank(s) => Some(s.ankle_marker),
            ShankLoad::Knee(k) => k.markers.map(|(_, ankle)| ankle),
        }
    }

    /// The moment the foot exerts on the shank at the ankle (N·m, CCW
    /// positive: plantarflexor), where the file gives it.
    pub fn ankle_moment(&self) -> Option<f64> {
        match &self.load {
            ShankLoad::Shank(s) => Some(s.ankle_moment),
            ShankLoad::Knee(k) => k.ankle_moment,
        }
    }
}
