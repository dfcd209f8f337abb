//! The outer step of the solve (docs/model.md §5.2): for a trial X0 the femur
//! rests on the plateau, the patella fixes the tendon's direction, the tibia's
//! force balance gives the TF contact force and the tendon tension, and what is
//! left of its moment balance is the residual `H(X0)`, whose root is the
//! equilibrium.

use std::cell::Cell;

use crate::geometry::{
    CondyleTangency, HamstringPath, Rotation, Vec2, cross, decompose, hamstring_path,
};
use crate::ligament::{Ligament, LigamentSet};
use crate::loads::KneeLoads;
use crate::params::KneeModel;

use super::patella::{PatellaHint, PatellaProblem, PatellaState, S_TOLERANCE};
use super::roots::{Bracket, bracket_outward, brackets, brent};

/// The moment lever (mm) that turns the force scale into the moment scale of the
/// relative residuals (docs/model.md §5).
pub const MOMENT_LEVER_MM: f64 = 50.0;

/// Outward steps (mm) from the warm start to the first sign change of `H`.
const OUTWARD_STEPS: [f64; 8] = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0];

/// The fallback scan's spacing (mm).
const SCAN_STEP_MM: f64 = 1.0;

/// The brute-force scan's spacing (mm).
const EXHAUSTIVE_SCAN_STEP_MM: f64 = 0.25;

/// Whether a sample found its equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Solved,
    Infeasible,
}

/// Why a sample has no feasible equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Infeasibility {
    /// `H(X0)` has no root in the X0 range.
    NoEquilibrium,
    /// Equilibria exist, but the nearest to X_ref fails a condition of §5.
    Violates(FeasibilityCheck),
}

/// The feasibility conditions of docs/model.md §5 at one equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeasibilityCheck {
    pub tf_pushes: bool,
    pub tendon_pulls: bool,
    pub pf_pushes: bool,
    pub quadriceps_pulls: bool,
    pub contact_on_face: bool,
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

impl std::fmt::Display for Infeasibility {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Infeasibility::NoEquilibrium => write!(f, "no equilibrium in the X0 range"),
            Infeasibility::Violates(check) => write!(f, "{}", check.failures().join("; ")),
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
}

impl Equilibrium {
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
}

/// Everything about one sample that does not depend on X0.
pub struct SampleProblem<'a> {
    model: &'a KneeModel,
    loads: KneeLoads,
    activation: f64,
    tangency: CondyleTangency,
    groove_centre: Vec2,
    quadriceps_origins: [Vec2; 2],
    /// (law index, femoral insertion rotated, tibial insertion) of each intact ligament.
    ligaments: Vec<(usize, Vec2, Vec2)>,
    hamstring_origins: [Vec2; 2],
    circle_centre: Vec2,
    /// The last patella root, to start the next inner search from.
    s_hint: Cell<Option<PatellaHint>>,
    /// Scan every root (inner and outer) instead of warm-starting: slow, for
    /// checking the fast path.
    exhaustive: bool,
}

/// One trial X0 with the quantities the residual needs.
struct Trial {
    origin: Vec2,
    patella: PatellaState,
    rhs: Vec2,
    ligament_forces: [Vec2; 7],
    ligament_tensions: [f64; 7],
    hamstring_forces: [Vec2; 2],
    hamstring_paths: [HamstringPath; 2],
    residual_h: f64,
}

impl<'a> SampleProblem<'a> {
    pub fn new(model: &'a KneeModel, loads: KneeLoads, activation: f64, cut: LigamentSet) -> Self {
        let p = &model.params;
        let rot = Rotation::new(loads.flexion_rad);
        Self {
            model,
            loads,
            activation,
            tangency: CondyleTangency::new(&p.condyle, &model.plateau, loads.flexion_rad),
            groove_centre: rot.apply(p.groove.centre),
            quadriceps_origins: p.quadriceps.map(|q| rot.apply(q.origin)),
            ligaments: Ligament::ALL
                .into_iter()
                .filter(|l| !cut.contains(*l))
                .map(|l| {
                    let lp = &p.ligaments[l.index()];
                    (l.index(), rot.apply(lp.femoral), lp.tibial)
                })
                .collect(),
            hamstring_origins: p.hamstrings.map(|h| rot.apply(h.origin)),
            circle_centre: rot.apply(p.action_circle.centre),
            s_hint: Cell::new(None),
            exhaustive: false,
        }
    }

    /// Starts the inner searches from a known patella contact position.
    pub fn with_patella_hint(self, s: Option<f64>) -> Self {
        self.s_hint.set(s.map(PatellaHint::at));
        self
    }

    /// The femur origin `(X0, Y0)` with the condyle on the plateau.
    fn femur_origin(&self, x0: f64) -> Vec2 {
        Vec2::new(x0, self.tangency.y0(x0))
    }

    fn patella_problem(&self, origin: Vec2) -> PatellaProblem {
        let p = &self.model.params;
        PatellaProblem {
            groove_centre: self.groove_centre + origin,
            groove_radius: p.groove.radius,
            thickness: p.patella_thickness,
            height: p.patella_height,
            tuberosity: p.tuberosity,
            tendon_length: p.tendon_length,
            quadriceps_origins: self.quadriceps_origins.map(|q| q + origin),
            quadriceps_weights: self.model.quadriceps_weights,
        }
    }

    fn trial(&self, x0: f64) -> Option<Trial> {
        let p = &self.model.params;
        let origin = self.femur_origin(x0);
        let problem = self.patella_problem(origin);
        let patella = if self.exhaustive {
            problem.solve_by_scan(problem.contact_range()?)?
        } else {
            let (patella, hint) = problem.solve(self.s_hint.get())?;
            self.s_hint.set(Some(hint));
            patella
        };

        let mut external = Vec2::zeros();
        let mut external_moment = 0.0;
        let mut ligament_forces = [Vec2::zeros(); 7];
        let mut ligament_tensions = [0.0; 7];
        for &(index, femoral, tibial) in &self.ligaments {
            let span = femoral + origin - tibial;
            let length = span.norm();
            let tension = self.model.laws[index].force(length);
            if tension > 0.0 {
                let force = tension / length * span;
                ligament_forces[index] = force;
                ligament_tensions[index] = tension;
                external += force;
                external_moment += cross(tibial, force);
            }
        }
        let mut hamstring_forces = [Vec2::zeros(); 2];
        let mut hamstring_paths = [HamstringPath::Straight(Vec2::y()); 2];
        for (k, unit) in p.hamstrings.iter().enumerate() {
            let path = hamstring_path(
                unit.insertion,
                self.hamstring_origins[k] + origin,
                self.circle_centre + origin,
                p.action_circle.radius,
            );
            let force = self.activation * unit.mif * path.direction();
            hamstring_forces[k] = force;
            hamstring_paths[k] = path;
            external += force;
            external_moment += cross(unit.insertion, force);
        }

        // −N_TF n + T u = rhs, solved by cross products; the moment residual is
        // multiplied by D = (−n) × u to remove its pole (docs/model.md §5.2).
        let n = self.model.plateau.normal;
        let u = patella.tendon_dir;
        let rhs = self.loads.force - external;
        let d = cross(-n, u);
        let contact = self.tangency.contact_point(origin);
        let residual_h = cross(contact, -n) * cross(rhs, u)
            + cross(p.tuberosity, u) * cross(-n, rhs)
            + (external_moment - self.loads.moment_p) * d;
        Some(Trial {
            origin,
            patella,
            rhs,
            ligament_forces,
            ligament_tensions,
            hamstring_forces,
            hamstring_paths,
            residual_h,
        })
    }

    /// `H(X0)`, NaN where the patella cannot be placed.
    pub fn residual(&self, x0: f64) -> f64 {
        self.trial(x0).map_or(f64::NAN, |t| t.residual_h)
    }

    /// The full equilibrium at a root of `H`.
    fn equilibrium(&self, x0: f64) -> Option<(Equilibrium, FeasibilityCheck)> {
        let t = self.trial(x0)?;
        let p = &self.model.params;
        let n = self.model.plateau.normal;
        let u = t.patella.tendon_dir;
        // −N_TF n + T u = rhs.
        let (tf, tension) = decompose(t.rhs, -n, u);
        let quadriceps = tension * t.patella.quadriceps_per_tension();
        let pf = tension * t.patella.contact_per_tension();
        let contact = self.tangency.contact_point(t.origin);

        let check = FeasibilityCheck {
            tf_pushes: tf >= 0.0,
            tendon_pulls: tension > 0.0 && u.y > 0.0,
            pf_pushes: pf >= 0.0,
            quadriceps_pulls: quadriceps >= 0.0,
            contact_on_face: (0.0..=p.patella_height).contains(&t.patella.s),
        };

        // The six equations, evaluated from the forces themselves.
        let tendon = tension * u;
        let tf_force = -tf * n;
        let ext: Vec2 =
            t.ligament_forces.iter().sum::<Vec2>() + t.hamstring_forces.iter().sum::<Vec2>();
        let ext_moment: f64 = self
            .ligaments
            .iter()
            .map(|&(i, _, tib)| cross(tib, t.ligament_forces[i]))
            .sum::<f64>()
            + p.hamstrings
                .iter()
                .zip(t.hamstring_forces)
                .map(|(h, f)| cross(h.insertion, f))
                .sum::<f64>();
        let tibia_force = tf_force + tendon + ext - self.loads.force;
        let tibia_moment = cross(contact, tf_force) + cross(p.tuberosity, tendon) + ext_moment
            - self.loads.moment_p;
        let pf_force = -pf * t.patella.face_normal;
        let quad_force = quadriceps * t.patella.quadriceps_dir;
        let patella_force = -tendon + pf_force + quad_force;
        let patella_moment = cross(t.patella.apex, -tendon)
            + cross(t.patella.contact, pf_force)
            + cross(t.patella.base, quad_force);
        let scale = 1f64.max(self.loads.force.norm()).max(tf.abs());
        let moment_scale = scale * MOMENT_LEVER_MM;
        let residuals = [
            tibia_force.x / scale,
            tibia_force.y / scale,
            tibia_moment / moment_scale,
            patella_force.x / scale,
            patella_force.y / scale,
            patella_moment / moment_scale,
        ];
        let equilibrium = Equilibrium {
            x0,
            y0: t.origin.y,
            att: p.x_ref - x0,
            hamstring_force: self.activation * self.model.hamstring_total_mif,
            hamstring_forces: t.hamstring_forces,
            hamstring_paths: t.hamstring_paths,
            quadriceps_force: quadriceps,
            quadriceps_activation: quadriceps / self.model.quadriceps_total_mif,
            tendon_tension: tension,
            tf_contact_force: tf,
            tf_contact_point: contact,
            pf_contact_force: pf,
            patella: t.patella,
            ligament_forces: t.ligament_forces,
            ligament_tensions: t.ligament_tensions,
            residuals,
        };
        Some((equilibrium, check))
    }

    /// Refines a bracket of `H` and evaluates the equilibrium there.
    fn root_in(&self, bracket: Bracket) -> Option<(Equilibrium, FeasibilityCheck)> {
        let x0 = brent(bracket, S_TOLERANCE, |x| self.residual(x))?;
        self.equilibrium(x0)
    }

    /// Solves the sample (docs/model.md §5.2): from `start` (the previous
    /// sample's X0, or X_ref) step outward to the first sign change of `H` and
    /// refine it; if that root is not feasible, scan the whole X0 range and keep
    /// the feasible root nearest X_ref.
    pub fn solve(&self, start: Option<f64>) -> SampleSolution {
        let (lo, hi) = self.model.x0_range();
        let x_start = start.unwrap_or(self.model.params.x_ref).clamp(lo, hi);
        let mut nearest_failure: Option<FeasibilityCheck> = None;
        if let Some((eq, check)) = self.search_outward(x_start, lo, hi) {
            if check.feasible() {
                return self.solved(eq);
            }
            nearest_failure = Some(check);
        }
        match self.scan(lo, hi, SCAN_STEP_MM) {
            (Some(eq), _) => self.solved(eq),
            (None, failure) => self.infeasible(failure.or(nearest_failure)),
        }
    }

    /// Solves the sample by brute force: every root of the patella's balance and
    /// of `H` on a 0.25 mm scan of the whole X0 range, the feasible one nearest
    /// X_ref kept. The reference the fast [`solve`](Self::solve) is tested against.
    pub fn solve_exhaustive(mut self) -> SampleSolution {
        self.exhaustive = true;
        let (lo, hi) = self.model.x0_range();
        match self.scan(lo, hi, EXHAUSTIVE_SCAN_STEP_MM) {
            (Some(eq), _) => self.solved(eq),
            (None, failure) => self.infeasible(failure),
        }
    }

    /// The first sign change of `H` stepping outward from `x_start`, refined.
    fn search_outward(
        &self,
        x_start: f64,
        lo: f64,
        hi: f64,
    ) -> Option<(Equilibrium, FeasibilityCheck)> {
        let h = |x| self.residual(x);
        let bracket = bracket_outward(x_start, h(x_start), lo, hi, OUTWARD_STEPS, h)?;
        self.root_in(bracket)
    }

    /// Every root of `H` on a scan of `[lo, hi]` with spacing `step`: the
    /// feasible one nearest X_ref, or else the failure of the root nearest X_ref.
    fn scan(&self, lo: f64, hi: f64, step: f64) -> (Option<Equilibrium>, Option<FeasibilityCheck>) {
        let x_ref = self.model.params.x_ref;
        let intervals = ((hi - lo) / step).round().max(1.0) as usize;
        let mut best: Option<Equilibrium> = None;
        let mut failure: Option<(f64, FeasibilityCheck)> = None;
        let mut a = lo;
        let mut h_a = self.residual(a);
        for i in 1..=intervals {
            let b = if i == intervals {
                hi
            } else {
                lo + step * i as f64
            };
            let h_b = self.residual(b);
            if brackets(h_a, h_b)
                && let Some((eq, check)) = self.root_in(Bracket {
                    a,
                    fa: h_a,
                    b,
                    fb: h_b,
                })
            {
                let distance = (eq.x0 - x_ref).abs();
                if check.feasible() {
                    if best.is_none_or(|b| distance < (b.x0 - x_ref).abs()) {
                        best = Some(eq);
                    }
                } else if failure.is_none_or(|(d, _)| distance < d) {
                    failure = Some((distance, check));
                }
            }
            (a, h_a) = (b, h_b);
        }
        (best, failure.map(|(_, c)| c))
    }

    fn solved(&self, eq: Equilibrium) -> SampleSolution {
        SampleSolution {
            insertion_inside_circle: eq
                .hamstring_paths
                .iter()
                .any(|p| matches!(p, HamstringPath::InsertionInsideCircle(_))),
            equilibrium: Some(eq),
            infeasibility: None,
            status: Status::Solved,
            ..self.blank()
        }
    }

    fn infeasible(&self, failure: Option<FeasibilityCheck>) -> SampleSolution {
        SampleSolution {
            infeasibility: Some(
                failure.map_or(Infeasibility::NoEquilibrium, Infeasibility::Violates),
            ),
            ..self.blank()
        }
    }

    fn blank(&self) -> SampleSolution {
        SampleSolution {
            pct: self.loads.pct,
            flexion_deg: self.loads.flexion_deg,
            activation: self.activation,
            status: Status::Infeasible,
            equilibrium: None,
            infeasibility: None,
            insertion_inside_circle: false,
        }
    }
}
