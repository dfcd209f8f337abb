//! What solving a sample gives: its status, the equilibrium with every force
//! of docs/model.md §7, why a sample is infeasible, and where the next search
//! may start.

use crate::geometry::{HamstringPath, Vec2};

use super::patella::{PatellaHint, PatellaState};

/// Whether a sample found its equilibrium (and, for a compensated condition,
/// its target).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Solved,
    Infeasible,
    /// A compensation target no activation up to the cap reaches; the sample
    /// holds the lowest-ATT solution found (docs/model.md §6).
    Unreachable,
}

/// How many of `samples` have `status`.
pub fn count_status(samples: &[SampleSolution], status: Status) -> usize {
    samples.iter().filter(|s| s.status == status).count()
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Solved => "solved",
            Status::Infeasible => "infeasible",
            Status::Unreachable => "unreachable",
        }
    }
}

/// Why a sample has no feasible equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Infeasibility {
    /// `H(X0)` has no root in the X0 range.
    NoEquilibrium,
    /// No hamstring activation up to the limit gives a feasible equilibrium (a
    /// condition that asks for the minimum activation where there is none),
    /// with the conditions the equilibrium nearest X_ref fails without the
    /// hamstrings (none where there is no equilibrium then).
    NoFeasibleActivation(Unaided),
    /// Equilibria exist, but the nearest to X_ref fails a condition of §5.
    Violates(FeasibilityCheck),
    /// The tibia's equilibrium lies where the patella has none against the
    /// groove (docs/model.md §4.2, §5.3).
    PatellaUnbalanced(PatellaGap),
}

/// Where `H` changes sign only across poses at which the patella cannot be
/// placed in equilibrium against the groove: the ATT (mm) at the gap's ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatellaGap {
    pub att_from_mm: f64,
    pub att_to_mm: f64,
}

impl std::fmt::Display for PatellaGap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the patella has no equilibrium against the groove where the tibia's lies \
             (ATT {:.0} to {:.0} mm)",
            self.att_from_mm, self.att_to_mm
        )
    }
}

/// Why a sample fails without the hamstrings, where no activation helps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Unaided {
    Violates(FeasibilityCheck),
    PatellaUnbalanced(PatellaGap),
    NoEquilibrium,
}

/// The feasibility conditions of docs/model.md §5 at one equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeasibilityCheck {
    pub tf_pushes: bool,
    pub tendon_pulls: bool,
    pub pf_pushes: bool,
    pub quadriceps_pulls: bool,
    pub contact_on_face: bool,
    /// How far inside the feasible region the equilibrium is: the least of the
    /// forces relative to the load scale and of the contact's distances to the
    /// face's ends relative to its height; negative when infeasible. Continuous
    /// along a branch of equilibria.
    pub margin: f64,
}

impl FeasibilityCheck {
    pub fn feasible(&self) -> bool {
        self.tf_pushes
            && self.tendon_pulls
            && self.pf_pushes
            && self.quadriceps_pulls
            && self.contact_on_face
    }

    /// The failed conditions, in words.
    pub fn failures(&self) -> Vec<&'static str> {
        let mut out = Vec::new();
        if !self.tf_pushes {
            out.push("TF contact would pull (N_TF < 0)");
        }
        if !self.tendon_pulls {
            out.push("patellar tendon would push (T ≤ 0)");
        }
        if !self.pf_pushes {
            out.push("PF contact would pull (N_PF < 0)");
        }
        if !self.quadriceps_pulls {
            out.push("quadriceps would push (F_Q < 0)");
        }
        if !self.contact_on_face {
            out.push("PF contact off the patella's face");
        }
        out
    }
}

impl Infeasibility {
    /// No activation is feasible; `unaided` is why the sample fails without
    /// the hamstrings.
    pub fn no_feasible_activation(unaided: Option<Infeasibility>) -> Self {
        Self::NoFeasibleActivation(match unaided {
            Some(Self::Violates(check)) => Unaided::Violates(check),
            Some(Self::PatellaUnbalanced(gap)) => Unaided::PatellaUnbalanced(gap),
            _ => Unaided::NoEquilibrium,
        })
    }
}

impl std::fmt::Display for Infeasibility {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Infeasibility::NoEquilibrium => write!(f, "no equilibrium in the X0 range"),
            Infeasibility::NoFeasibleActivation(unaided) => {
                write!(f, "no feasible hamstring activation up to the limit")?;
                match unaided {
                    Unaided::Violates(check) => {
                        write!(f, " (at 0: {})", check.failures().join("; "))
                    }
                    Unaided::PatellaUnbalanced(gap) => write!(f, " (at 0: {gap})"),
                    Unaided::NoEquilibrium => write!(f, " (at 0: no equilibrium in the X0 range)"),
                }
            }
            Infeasibility::Violates(check) => write!(f, "{}", check.failures().join("; ")),
            Infeasibility::PatellaUnbalanced(gap) => write!(f, "{gap}"),
        }
    }
}

/// A solved equilibrium: every force and point of docs/model.md §7, in T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    pub x0: f64,
    pub y0: f64,
    /// `X_ref − X0` (mm).
    pub att: f64,
    /// Total hamstring force (N), `a_H Σ MIF`.
    pub hamstring_force: f64,
    /// Each unit's force vector on the tibia, and its path.
    pub hamstring_forces: [Vec2; 2],
    pub hamstring_paths: [HamstringPath; 2],
    /// The unit direction of the hamstrings' resultant pull on the tibia
    /// (MIF-weighted sum of the units' lines of action), defined at any
    /// activation.
    pub hamstring_line: Vec2,
    pub quadriceps_force: f64,
    pub quadriceps_activation: f64,
    pub tendon_tension: f64,
    pub tf_contact_force: f64,
    pub tf_contact_point: Vec2,
    pub pf_contact_force: f64,
    pub patella: PatellaState,
    /// Each ligament's force vector on the tibia (zero when slack or cut).
    pub ligament_forces: [Vec2; 7],
    pub ligament_tensions: [f64; 7],
    /// The six equilibrium residuals relative to the load scale: tibia x, y,
    /// moment; patella x, y, moment.
    pub residuals: [f64; 6],
    /// The extensor mechanism is slack (docs/model.md §5.5): no tendon,
    /// quadriceps or PF force, the hamstrings' activation balancing the tibia.
    pub extensors_slack: bool,
}

impl Equilibrium {
    /// The hamstrings' line of action relative to the tibial axis (degrees):
    /// 0 along the axis, positive when it pulls the tibia posteriorly
    /// (docs/model.md §7).
    pub fn hamstring_angle_deg(&self) -> f64 {
        (-self.hamstring_line.x)
            .atan2(self.hamstring_line.y)
            .to_degrees()
    }

    /// The patellar tendon relative to the tibial axis (degrees): positive when
    /// it runs anteriorly from the tuberosity to the patella, so that its pull
    /// draws the tibia forward (docs/model.md §7).
    pub fn tendon_angle_deg(&self) -> f64 {
        let u = self.patella.tendon_dir;
        u.x.atan2(u.y).to_degrees()
    }

    /// Where the equilibrium is in a state the published model does not have
    /// (docs/model.md §2.1, §5.5), in words.
    pub fn extended_state(&self, patella_height: f64) -> Option<&'static str> {
        if self.extensors_slack {
            Some("extensors slack: the hamstrings alone balance the knee")
        } else if self.patella.lifted {
            Some("patella lifted off the groove: no PF contact")
        } else if self.patella.s < 0.0 {
            Some("PF contact on the patella's apex corner")
        } else if self.patella.s > patella_height {
            Some("PF contact on the patella's base corner")
        } else {
            None
        }
    }

    /// The largest relative residual.
    pub fn residual(&self) -> f64 {
        self.residuals.iter().fold(0.0, |m, r| m.max(r.abs()))
    }
}

/// The result of one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleSolution {
    pub pct: f64,
    pub flexion_deg: f64,
    pub activation: f64,
    pub status: Status,
    /// The equilibrium, for a solved sample.
    pub equilibrium: Option<Equilibrium>,
    /// Why not, for an infeasible one.
    pub infeasibility: Option<Infeasibility>,
    /// A hamstring insertion lies inside the action circle at the solution (a
    /// geometry error: docs/model.md §3).
    pub insertion_inside_circle: bool,
    /// The minimum hamstring activation of this knee at this sample, where it
    /// was computed (`None` also where no activation up to the limit is feasible).
    pub min_activation: Option<f64>,
    /// The compensation target for ATT (mm), where the condition has one.
    pub att_target: Option<f64>,
    /// The gastrocnemius force of the sample's loads (N), where the model has
    /// one (docs/model.md §4.1).
    pub gastrocnemius_force: Option<f64>,
    /// `(dH0/dX0, dH1/dX0)` at the solution, where the search measured them: a
    /// warm start for neighbouring activations and samples.
    pub slopes: Option<(f64, f64)>,
}

/// Where to start a sample's searches: an X0 and a patella root from a nearby
/// solution.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WarmStart {
    pub x0: Option<f64>,
    pub patella: Option<PatellaHint>,
    /// `(dH0/dX0, dH1/dX0)` near `x0`, where known: with them the residual's
    /// slope at any activation is known, and a Newton step starts the search.
    pub slopes: Option<(f64, f64)>,
}

impl WarmStart {
    /// Starting at a solved equilibrium.
    pub fn at(eq: &Equilibrium) -> Self {
        Self {
            x0: Some(eq.x0),
            patella: Some(PatellaHint::at(eq.patella.s)),
            slopes: None,
        }
    }

    /// Starting at a solution: where it solved, with the slopes it found.
    pub fn from_solution(solution: &SampleSolution) -> Option<Self> {
        solution.equilibrium.as_ref().map(|eq| Self {
            slopes: solution.slopes,
            ..Self::at(eq)
        })
    }
}
