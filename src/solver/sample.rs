//! The outer step of the solve (docs/model.md §5.2): for a trial X0 the femur
//! rests on the plateau, the patella fixes the tendon's direction, the tibia's
//! force balance gives the TF contact force and the tendon tension, and what is
//! left of its moment balance is the residual `H(X0)`, whose root is the
//! equilibrium.

use std::cell::Cell;
use std::sync::{Arc, Mutex, OnceLock};

use crate::geometry::{HamstringPath, Rotation, Vec2, cross, decompose};
use crate::ligament::{Ligament, LigamentLaw, LigamentSet};
use crate::loads::KneeLoads;
use crate::params::KneeModel;

use super::patella::{PatellaHint, S_TOLERANCE};
use super::pose::{Inner, InnerHint, PoseBase, SampleGeometry};
use super::roots::{Bracket, bracket_outward, brent};
use super::solution::{
    Equilibrium, FeasibilityCheck, Infeasibility, SampleSolution, Status, WarmStart,
};

mod scan;
mod slack;

/// The moment lever (mm) that turns the force scale into the moment scale of the
/// relative residuals (docs/model.md §5).
pub const MOMENT_LEVER_MM: f64 = 50.0;

/// Outward steps (mm) from the warm start to the first sign change of `H`.
const OUTWARD_STEPS: [f64; 8] = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0];

/// The first step (mm) along a branch of equilibria toward its feasibility
/// threshold, and how many doubling steps are tried.
const THRESHOLD_FIRST_STEP_MM: f64 = 0.02;
const THRESHOLD_STEPS: usize = 16;

/// The step (mm) of the difference that measures the slopes of `H`.
const SLOPE_STEP_MM: f64 = 1e-4;

/// Newton and secant steps tried from a warm start with known slopes.
const SECANT_ITERATIONS: usize = 8;

/// Everything about one sample and one knee that does not depend on X0 or on
/// the hamstring activation. It is shared by every activation tried at the
/// sample (minimum activation, compensation), and caches the scan of `H` that
/// proving a sample infeasible needs.
pub struct SampleProblem<'a> {
    geometry: Arc<SampleGeometry<'a>>,
    ligaments: Vec<IntactLigament>,
    /// `(H0, H1)` at every point of the 1 mm scan of the X0 range, computed on
    /// first need.
    scan_grid: OnceLock<Vec<GridPoint>>,
    /// Solutions already found, by activation: the activation searches of
    /// several conditions on one knee try many of the same activations.
    solved: Mutex<Vec<(f64, SampleSolution)>>,
    /// The trial poses the searches started at, and the feasible roots they
    /// found: a search at another activation that starts at one of them
    /// starts with `H` known there.
    known: Mutex<Vec<KnownPoint>>,
}

/// A memo's contents: a panic elsewhere while it was held leaves it whole,
/// as every change to it is a single push.
fn lock<T>(memo: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    memo.lock().unwrap_or_else(|e| e.into_inner())
}

/// A trial X0 already placed for this knee: `(H0, H1)` there, which serve
/// every activation, and the patella's root, which the next trial pose
/// starts from.
#[derive(Debug, Clone, Copy)]
struct KnownPoint {
    x0: f64,
    parts: (f64, f64),
    patella_s: f64,
}

/// A point of the X0 scan: X0 and `(H0, H1)` there, `None` where the patella
/// cannot be placed.
type GridPoint = (f64, Option<(f64, f64)>);

/// A ligament of this knee at this sample.
#[derive(Debug, Clone, Copy)]
struct IntactLigament {
    index: usize,
    law: LigamentLaw,
    /// The femoral insertion rotated into T, and the tibial insertion.
    femoral: Vec2,
    tibial: Vec2,
    /// [`LigamentLaw::slack_below_squared`].
    slack_below_squared: f64,
}

impl IntactLigament {
    /// The ligament's force on the tibia and its tension with the femur at
    /// `origin`, `None` when it is slack. A ligament certainly slack by its
    /// squared length is not measured: the law would give it no tension.
    #[inline(always)]
    fn force(&self, origin: Vec2) -> Option<(Vec2, f64)> {
        let span = self.femoral + origin - self.tibial;
        // `span.norm()` is exactly this square root.
        let length_squared = span.norm_squared();
        if length_squared < self.slack_below_squared {
            return None;
        }
        let length = length_squared.sqrt();
        let tension = self.law.force(length);
        (tension > 0.0).then(|| (tension / length * span, tension))
    }
}

/// One trial X0 for this knee: everything but the hamstring activation. The
/// tibia's moment residual is affine in the activation, `H = H0 + a_H H1`,
/// because the hamstring lines of action depend on the pose only. Each
/// ligament's force is worked out again at an equilibrium.
struct Pose {
    base: PoseBase,
    /// `F_knee − Σ ligaments`.
    rhs_passive: Vec2,
    /// `(H0, H1)`.
    residual_parts: (f64, f64),
}

/// The contact forces and tensions at a pose and activation (docs/model.md §5.2).
#[derive(Clone, Copy)]
struct Forces {
    tf: f64,
    tension: f64,
    quadriceps: f64,
    pf: f64,
}

impl Pose {
    fn residual(&self, activation: f64) -> f64 {
        self.residual_parts.0 + activation * self.residual_parts.1
    }
}

impl<'a> SampleProblem<'a> {
    pub fn new(model: &'a KneeModel, loads: KneeLoads, cut: LigamentSet) -> Self {
        Self::sharing(Arc::new(SampleGeometry::new(model, loads)), cut)
    }

    /// A knee's problem at a sample whose geometry other knees share.
    pub fn sharing(geometry: Arc<SampleGeometry<'a>>, cut: LigamentSet) -> Self {
        let p = &geometry.model.params;
        let rot = Rotation::new(geometry.loads.flexion_rad);
        let ligaments = Ligament::ALL
            .into_iter()
            .filter(|l| !cut.contains(*l))
            .map(|l| {
                let lp = &p.ligaments[l.index()];
                let law = geometry.model.laws[l.index()];
                IntactLigament {
                    index: l.index(),
                    law,
                    femoral: rot.apply(lp.femoral),
                    tibial: lp.tibial,
                    slack_below_squared: law.slack_below_squared(),
                }
            })
            .collect();
        Self {
            geometry,
            ligaments,
            scan_grid: OnceLock::new(),
            solved: Mutex::new(Vec::new()),
            known: Mutex::new(Vec::new()),
        }
    }

    pub fn loads(&self) -> &KneeLoads {
        &self.geometry.loads
    }

    /// The ligaments' resultant on the tibia at a pose: their force and its
    /// moment about P.
    #[inline]
    fn ligament_load(&self, origin: Vec2) -> (Vec2, f64) {
        let mut sum = Vec2::zeros();
        let mut moment = 0.0;
        for ligament in &self.ligaments {
            if let Some((force, _)) = ligament.force(origin) {
                sum += force;
                moment += cross(ligament.tibial, force);
            }
        }
        (sum, moment)
    }

    /// Each ligament's force on the tibia and tension at a pose (zero when slack
    /// or cut).
    fn ligament_forces(&self, origin: Vec2) -> ([Vec2; 7], [f64; 7]) {
        let mut forces = [Vec2::zeros(); 7];
        let mut tensions = [0.0; 7];
        for ligament in &self.ligaments {
            if let Some((force, tension)) = ligament.force(origin) {
                forces[ligament.index] = force;
                tensions[ligament.index] = tension;
            }
        }
        (forces, tensions)
    }

    /// `(H0, H1)` of this knee at a pose base.
    fn residual_parts(&self, base: &PoseBase) -> (f64, f64) {
        let (sum, moment) = self.ligament_load(base.origin);
        base.residual_parts(sum, moment)
    }

    fn pose(&self, x0: f64, inner: Inner<'_>) -> Option<Pose> {
        let base = self.geometry.pose_base(x0, inner)?;
        let (sum, moment) = self.ligament_load(base.origin);
        Some(Pose {
            residual_parts: base.residual_parts(sum, moment),
            base,
            rhs_passive: self.geometry.loads.force - sum,
        })
    }

    /// `H(X0)` at an activation, NaN where the patella cannot be placed.
    fn residual(&self, x0: f64, activation: f64, inner: Inner<'_>) -> f64 {
        self.pose(x0, inner)
            .map_or(f64::NAN, |pose| pose.residual(activation))
    }

    /// The contact forces and tensions of a pose at an activation: the tibia's
    /// force balance gives `N_TF` and `T`, the patella's `F_Q` and `N_PF`.
    fn forces(&self, t: &Pose, activation: f64) -> Forces {
        let n = self.geometry.model.plateau.normal;
        let u = t.base.patella.tendon_dir;
        let rhs = t.rhs_passive - activation * t.base.hamstring_force_per_activation;
        // −N_TF n + T u = rhs.
        let (tf, tension) = decompose(rhs, -n, u);
        Forces {
            tf,
            tension,
            quadriceps: tension * t.base.patella.quadriceps_per_tension(),
            pf: tension * t.base.patella.contact_per_tension(),
        }
    }

    /// The feasibility conditions of docs/model.md §5.3 at a pose's forces.
    fn check(&self, t: &Pose, f: Forces) -> FeasibilityCheck {
        let p = &self.geometry.model.params;
        let s = t.base.patella.s;
        let load_scale = 1.0 + self.geometry.loads.force.norm();
        FeasibilityCheck {
            tf_pushes: f.tf >= 0.0,
            tendon_pulls: f.tension > 0.0 && t.base.patella.tendon_dir.y > 0.0,
            pf_pushes: f.pf >= 0.0,
            quadriceps_pulls: f.quadriceps >= 0.0,
            contact_on_face: p.patella_extended_contact || (0.0..=p.patella_height).contains(&s),
            margin: [
                f.tf / load_scale,
                f.tension / load_scale,
                // Lifted off the groove, no PF force is the state, not a bound.
                if t.base.patella.lifted {
                    f64::INFINITY
                } else {
                    f.pf / load_scale
                },
                f.quadriceps / load_scale,
                if p.patella_extended_contact {
                    f64::INFINITY
                } else {
                    (s / p.patella_height).min((p.patella_height - s) / p.patella_height)
                },
            ]
            .into_iter()
            .fold(f64::INFINITY, f64::min),
        }
    }

    /// The feasibility of a pose at an activation.
    fn feasibility(&self, t: &Pose, activation: f64) -> FeasibilityCheck {
        self.check(t, self.forces(t, activation))
    }

    /// The full equilibrium of a pose at a root of `H`: the ligaments' and the
    /// hamstrings' forces, and the contact point, are worked out again from the
    /// femur origin here, as the trial poses do not keep them.
    fn equilibrium_of(&self, t: &Pose, x0: f64, activation: f64) -> Equilibrium {
        let p = &self.geometry.model.params;
        let u = t.base.patella.tendon_dir;
        let Forces {
            tf,
            tension,
            quadriceps,
            pf,
        } = self.forces(t, activation);
        let (ligament_forces, ligament_tensions) = self.ligament_forces(t.base.origin);
        let hamstrings = self.geometry.hamstrings(t.base.origin);
        let contact = self.geometry.contact_point(t.base.origin);

        // The six equations, evaluated from the forces themselves.
        let tendon = tension * u;
        let hamstring_forces = hamstrings.unit_forces.map(|f| activation * f);
        let (tibia_force, tibia_moment) =
            self.tibia_imbalance(contact, tf, tendon, &ligament_forces, hamstring_forces);
        let pf_force = -pf * t.base.patella.contact_normal;
        let quad_force = quadriceps * t.base.patella.quadriceps_dir;
        let patella_force = -tendon + pf_force + quad_force;
        let patella_moment = cross(t.base.patella.apex, -tendon)
            + cross(t.base.patella.contact, pf_force)
            + cross(t.base.patella.base, quad_force);
        let scale = 1f64.max(self.geometry.loads.force.norm()).max(tf.abs());
        let moment_scale = scale * MOMENT_LEVER_MM;
        let residuals = [
            tibia_force.x / scale,
            tibia_force.y / scale,
            tibia_moment / moment_scale,
            patella_force.x / scale,
            patella_force.y / scale,
            patella_moment / moment_scale,
        ];
        Equilibrium {
            x0,
            y0: t.base.origin.y,
            att: p.x_ref - x0,
            hamstring_force: activation * self.geometry.model.hamstring_total_mif,
            hamstring_forces,
            hamstring_paths: hamstrings.paths,
            hamstring_line: t.base.hamstring_force_per_activation.normalize(),
            quadriceps_force: quadriceps,
            quadriceps_activation: quadriceps / self.geometry.model.quadriceps_total_mif,
            tendon_tension: tension,
            tf_contact_force: tf,
            tf_contact_point: contact,
            pf_contact_force: pf,
            patella: t.base.patella,
            ligament_forces,
            ligament_tensions,
            residuals,
            extensors_slack: false,
        }
    }

    /// What is left of the tibia's force balance and of its moment balance
    /// about P under these forces (docs/model.md §5): zero at equilibrium.
    fn tibia_imbalance(
        &self,
        contact: Vec2,
        tf: f64,
        tendon: Vec2,
        ligament_forces: &[Vec2; 7],
        hamstring_forces: [Vec2; 2],
    ) -> (Vec2, f64) {
        let p = &self.geometry.model.params;
        let tf_force = -tf * self.geometry.model.plateau.normal;
        let ext: Vec2 =
            ligament_forces.iter().sum::<Vec2>() + hamstring_forces.iter().sum::<Vec2>();
        let ext_moment: f64 = self
            .ligaments
            .iter()
            .map(|l| cross(l.tibial, ligament_forces[l.index]))
            .sum::<f64>()
            + p.hamstrings
                .iter()
                .zip(hamstring_forces)
                .map(|(h, f)| cross(h.insertion, f))
                .sum::<f64>();
        let force = tf_force + tendon + ext - self.geometry.loads.force;
        let moment = cross(contact, tf_force) + cross(p.tuberosity, tendon) + ext_moment
            - self.geometry.loads.moment_p;
        (force, moment)
    }

    /// Refines a bracket of `H`: the root, with the pose there.
    fn root_in(&self, bracket: Bracket, activation: f64, inner: Inner<'_>) -> Option<(Pose, f64)> {
        let x0 = brent(bracket, S_TOLERANCE, |x| {
            self.residual(x, activation, inner)
        })?;
        Some((self.pose(x0, inner)?, x0))
    }

    /// Solves the sample at a hamstring activation (docs/model.md §5.4): from the
    /// warm start (or X_ref) step outward to the first sign change of `H` and
    /// refine it; if that root is not feasible, scan the whole X0 range at 1 mm
    /// and keep the feasible root nearest X_ref.
    ///
    /// A sample solved before at the same activation gives the same solution
    /// again, whatever the warm start.
    pub fn solve(&self, activation: f64, warm: WarmStart) -> SampleSolution {
        let (lo, hi) = self.geometry.model.x0_range();
        let x_start = warm
            .x0
            .unwrap_or(self.geometry.model.params.x_ref)
            .clamp(lo, hi);
        let memo = lock(&self.solved)
            .iter()
            .find(|(a, _)| *a == activation)
            .map(|(_, s)| *s);
        if let Some(s) = memo {
            return s;
        }
        let solution = self.solve_uncached(activation, warm, x_start);
        lock(&self.solved).push((activation, solution));
        solution
    }

    /// The trial pose at exactly `x0`, if a search has placed it.
    fn known_at(&self, x0: f64) -> Option<KnownPoint> {
        lock(&self.known).iter().find(|k| k.x0 == x0).copied()
    }

    /// Keeps the trial pose at `x0` for the searches at other activations.
    fn remember(&self, x0: f64, pose: &Pose) {
        let mut known = lock(&self.known);
        if !known.iter().any(|k| k.x0 == x0) {
            known.push(KnownPoint {
                x0,
                parts: pose.residual_parts,
                patella_s: pose.base.patella.s,
            });
        }
    }

    /// `(H0, H1)` at the start of a search, from a known trial pose or by
    /// placing one (then kept); `None` where the patella cannot be placed.
    fn start_parts(&self, x_start: f64, inner: Inner<'_>) -> Option<(f64, f64)> {
        if let Some(k) = self.known_at(x_start) {
            return Some(k.parts);
        }
        let pose = self.pose(x_start, inner)?;
        self.remember(x_start, &pose);
        Some(pose.residual_parts)
    }

    fn solve_uncached(&self, activation: f64, warm: WarmStart, x_start: f64) -> SampleSolution {
        let (lo, hi) = self.geometry.model.x0_range();
        // Where the start is a known trial pose, the next pose extrapolates
        // from the patella's root there.
        let hint = Cell::new(match self.known_at(x_start) {
            Some(k) => Some(InnerHint::after(
                None,
                x_start,
                PatellaHint::at(k.patella_s),
            )),
            None => InnerHint::start(warm.patella),
        });
        let inner = Inner::Warm(&hint);
        // The root nearest the start: by Newton and secant steps where the
        // slopes are known, else by the first sign change stepping outward.
        let nearest = match warm
            .slopes
            .and_then(|slopes| self.newton_secant(x_start, slopes, activation, inner))
        {
            Some((pose, x0, slopes)) => Some((pose, x0, Some(slopes))),
            None => {
                let h = |x| self.residual(x, activation, inner);
                let h_start = self
                    .start_parts(x_start, inner)
                    .map_or(f64::NAN, |(h0, h1)| h0 + activation * h1);
                bracket_outward(x_start, h_start, lo, hi, OUTWARD_STEPS, h)
                    .and_then(|bracket| self.root_in(bracket, activation, inner))
                    .map(|(pose, x0)| (pose, x0, None))
            }
        };
        let mut nearest_failure = None;
        if let Some((pose, x0, slopes)) = nearest {
            let check = self.feasibility(&pose, activation);
            if check.feasible() {
                let eq = self.equilibrium_of(&pose, x0, activation);
                self.remember(x0, &pose);
                return SampleSolution {
                    slopes: slopes.or_else(|| self.slopes_at(x0, inner)),
                    ..self.solved(eq, activation)
                };
            }
            nearest_failure = Some((x0, check));
        }
        let grid = self.scan_grid.get_or_init(|| {
            self.geometry
                .scan_bases()
                .iter()
                .map(|(x, base)| (*x, base.as_ref().map(|b| self.residual_parts(b))))
                .collect()
        });
        let values = grid
            .iter()
            .map(|&(x, parts)| (x, parts.map_or(f64::NAN, |(h0, h1)| h0 + activation * h1)));
        match self.best_root(values, activation, inner, nearest_failure) {
            (Some(eq), _) => self.solved(eq, activation),
            (None, failure) => self.infeasible(activation, failure),
        }
    }

    /// The activation below which the branch of equilibria through a feasible
    /// solution stops being feasible, searched toward lower activation but not
    /// below `a_floor`: along the branch, `a_H(X0) = −H0/H1`, and the threshold
    /// is where the feasibility margin crosses zero (docs/model.md §6). `None`
    /// where the branch does not behave so (the caller then bisects).
    pub fn feasibility_threshold(&self, from: &Equilibrium, a_floor: f64) -> Option<f64> {
        let (lo, hi) = self.geometry.model.x0_range();
        let hint = Cell::new(InnerHint::start(Some(PatellaHint::at(from.patella.s))));
        let inner = Inner::Warm(&hint);
        // The branch point at X0, with its activation and margin.
        let on_branch = |x: f64| -> Option<(f64, f64)> {
            let pose = self.pose(x, inner)?;
            let (h0, h1) = pose.residual_parts;
            let a = -h0 / h1;
            if !a.is_finite() {
                return None;
            }
            Some((a, self.feasibility(&pose, a).margin))
        };
        let x_from = from.x0;
        let (a_from, m_from) = on_branch(x_from)?;
        if m_from < 0.0 {
            return None;
        }
        // Which way along X0 the activation falls.
        let probe = THRESHOLD_FIRST_STEP_MM;
        let (a_probe, _) = on_branch((x_from + probe).min(hi))?;
        let direction = if a_probe < a_from { 1.0 } else { -1.0 };
        let mut inside = (x_from, m_from);
        let mut step = probe;
        for _ in 0..THRESHOLD_STEPS {
            let x = (inside.0 + direction * step).clamp(lo, hi);
            if x == inside.0 {
                return None;
            }
            let (a, m) = on_branch(x)?;
            if m < 0.0 {
                let margin = |x: f64| on_branch(x).map_or(f64::NAN, |(_, m)| m);
                let (a_end, f_end) = if direction > 0.0 {
                    (inside, (x, m))
                } else {
                    ((x, m), inside)
                };
                let root = brent(
                    Bracket {
                        a: a_end.0,
                        fa: a_end.1,
                        b: f_end.0,
                        fb: f_end.1,
                    },
                    S_TOLERANCE,
                    margin,
                )?;
                let (a_star, _) = on_branch(root)?;
                return (a_floor..=a_from).contains(&a_star).then_some(a_star);
            }
            if a < a_floor {
                return None;
            }
            inside = (x, m);
            step *= 2.0;
        }
        None
    }

    /// `(dH0/dX0, dH1/dX0)` at `x0`, by a central difference.
    fn slopes_at(&self, x0: f64, inner: Inner<'_>) -> Option<(f64, f64)> {
        let h = SLOPE_STEP_MM;
        let (a0, a1) = self.pose(x0 - h, inner)?.residual_parts;
        let (b0, b1) = self.pose(x0 + h, inner)?.residual_parts;
        Some(((b0 - a0) / (2.0 * h), (b1 - a1) / (2.0 * h)))
    }

    /// The root of `H` near `x_start` by a Newton step with the known slopes
    /// and secant steps after it, with the pose there and the slopes measured
    /// on the way; `None` if it leaves the X0 range or does not settle quickly
    /// (the bracketing search then takes over).
    fn newton_secant(
        &self,
        x_start: f64,
        slopes: (f64, f64),
        activation: f64,
        inner: Inner<'_>,
    ) -> Option<(Pose, f64, (f64, f64))> {
        let (lo, hi) = self.geometry.model.x0_range();
        // Of the last pose only its `(H0, H1)` is carried to the next step.
        let mut x_a = x_start;
        let mut parts_a = self.start_parts(x_start, inner)?;
        let mut slope = slopes.0 + activation * slopes.1;
        for _ in 0..SECANT_ITERATIONS {
            if !(slope.is_finite() && slope != 0.0) {
                return None;
            }
            let x_b = x_a - (parts_a.0 + activation * parts_a.1) / slope;
            if x_b.is_nan() || x_b < lo || x_b > hi {
                return None;
            }
            let pose_b = self.pose(x_b, inner)?;
            let dx = x_b - x_a;
            let (b0, b1) = pose_b.residual_parts;
            let (a0, a1) = parts_a;
            let measured = ((b0 - a0) / dx, (b1 - a1) / dx);
            // Settled when the last step, or the next one, is below the
            // tolerance.
            let next_step = pose_b.residual(activation) / (measured.0 + activation * measured.1);
            if dx.abs() <= S_TOLERANCE
                || pose_b.residual(activation) == 0.0
                || next_step.abs() <= S_TOLERANCE
            {
                let slopes = if measured.0.is_finite() && measured.1.is_finite() {
                    measured
                } else {
                    slopes
                };
                return Some((pose_b, x_b, slopes));
            }
            slope = measured.0 + activation * measured.1;
            (x_a, parts_a) = (x_b, pose_b.residual_parts);
        }
        None
    }

    fn solved(&self, eq: Equilibrium, activation: f64) -> SampleSolution {
        SampleSolution {
            insertion_inside_circle: eq
                .hamstring_paths
                .iter()
                .any(|p| matches!(p, HamstringPath::InsertionInsideCircle(_))),
            equilibrium: Some(eq),
            status: Status::Solved,
            ..self.blank(activation)
        }
    }

    fn infeasible(&self, activation: f64, failure: Option<Infeasibility>) -> SampleSolution {
        SampleSolution {
            infeasibility: Some(failure.unwrap_or(Infeasibility::NoEquilibrium)),
            ..self.blank(activation)
        }
    }

    /// The sample where no activation is feasible, with what fails at 0.
    pub fn without_activation(&self) -> SampleSolution {
        let unaided = self.solve(0.0, WarmStart::default()).infeasibility;
        SampleSolution {
            infeasibility: Some(Infeasibility::no_feasible_activation(unaided)),
            ..self.blank(f64::NAN)
        }
    }

    fn blank(&self, activation: f64) -> SampleSolution {
        SampleSolution {
            pct: self.geometry.loads.pct,
            flexion_deg: self.geometry.loads.flexion_deg,
            activation,
            status: Status::Infeasible,
            equilibrium: None,
            infeasibility: None,
            insertion_inside_circle: false,
            min_activation: None,
            att_target: None,
            gastrocnemius_force: self.geometry.loads.gastrocnemius_force_n,
            slopes: None,
        }
    }
}
