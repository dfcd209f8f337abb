//! A trial pose of the femur at one sample (docs/model.md §5.2), but for the
//! ligaments: the femur on the plateau, the patella's inner step, the hamstring
//! paths, and what turns the forces on the tibia into the residual `H`.

use std::cell::Cell;
use std::sync::OnceLock;

use crate::geometry::{CondyleTangency, HamstringPath, Rotation, Vec2, cross, hamstring_path};
use crate::loads::KneeLoads;
use crate::params::KneeModel;

use super::patella::{PatellaHint, PatellaProblem, PatellaState};

/// The spacing (mm) of the scan of the X0 range that the fallback search and
/// the proof of infeasibility use (docs/model.md §5.4).
pub(super) const SCAN_STEP_MM: f64 = 1.0;

/// Everything about one sample that depends on no ligament: shared by the
/// problems of every knee at that sample, with the knee-independent part of the
/// 1 mm scan of X0 (the patella and the hamstring paths at each point).
pub struct SampleGeometry<'a> {
    pub(super) model: &'a KneeModel,
    pub(super) loads: KneeLoads,
    pub(super) tangency: CondyleTangency,
    pub(super) groove_centre: Vec2,
    pub(super) quadriceps_origins: [Vec2; 2],
    pub(super) hamstring_origins: [Vec2; 2],
    pub(super) circle_centre: Vec2,
    pub(super) scan_bases: OnceLock<Vec<(f64, Option<PoseBase>)>>,
}

/// The last patella root, where it was found, and how fast it moves with X0:
/// the next trial pose starts from the root extrapolated to its X0.
#[derive(Debug, Clone, Copy)]
pub(super) struct InnerHint {
    patella: PatellaHint,
    x0: Option<f64>,
    ds_dx0: f64,
}

impl InnerHint {
    pub(super) fn start(patella: Option<PatellaHint>) -> Option<Self> {
        patella.map(|patella| Self {
            patella,
            x0: None,
            ds_dx0: 0.0,
        })
    }

    /// The hint moved to `x0`.
    pub(super) fn at(&self, x0: f64) -> PatellaHint {
        match self.x0 {
            Some(last) => PatellaHint {
                s: self.patella.s + (x0 - last) * self.ds_dx0,
                ..self.patella
            },
            None => self.patella,
        }
    }

    /// The hint after a root `next` was found at `x0`.
    pub(super) fn after(previous: Option<Self>, x0: f64, next: PatellaHint) -> Self {
        let ds_dx0 = match previous {
            Some(InnerHint {
                patella,
                x0: Some(last),
                ds_dx0,
            }) => {
                let dx = x0 - last;
                if dx.abs() > 1e-9 {
                    (next.s - patella.s) / dx
                } else {
                    ds_dx0
                }
            }
            _ => 0.0,
        };
        Self {
            patella: next,
            x0: Some(x0),
            ds_dx0,
        }
    }
}

/// How a trial pose finds its patella root.
#[derive(Clone, Copy)]
pub(super) enum Inner<'h> {
    /// From the hint in the cell, which each solve updates.
    Warm(&'h Cell<Option<InnerHint>>),
    /// By a scan of every root: slow, for checking the fast path.
    Scan,
}

/// The part of a trial pose that depends on no ligament: what `H` and the
/// feasibility conditions need. The hamstring paths and the TF contact point,
/// wanted only at an equilibrium, are recomputed there from the femur origin
/// ([`SampleGeometry::hamstrings`], [`SampleGeometry::contact_point`]), so
/// that the many trial poses of a search stay small.
#[derive(Clone, Copy)]
pub(super) struct PoseBase {
    pub(super) origin: Vec2,
    pub(super) patella: PatellaState,
    pub(super) hamstring_force_per_activation: Vec2,
    /// The tibia's moment residual (times D) from the gait loads alone, and per
    /// unit hamstring activation.
    pub(super) h_loads: f64,
    pub(super) h1: f64,
    /// What turns a force and moment on the tibia into their share of `H`.
    pub(super) levers: Levers,
}

/// The hamstrings at a pose, per unit activation (docs/model.md §3).
pub(super) struct Hamstrings {
    pub(super) paths: [HamstringPath; 2],
    /// Each unit's force on the tibia at full activation.
    pub(super) unit_forces: [Vec2; 2],
    /// Their sum, and the sum of their moments about P.
    pub(super) force: Vec2,
    pub(super) moment: f64,
}

/// `H` is linear in the forces on the tibia: a force `f` with moment `m` about P
/// adds `lever_tf (f × u) + lever_tendon ((−n) × f) + m D` (docs/model.md §5.2).
#[derive(Clone, Copy)]
pub(super) struct Levers {
    pub(super) u: Vec2,
    pub(super) n: Vec2,
    pub(super) lever_tf: f64,
    pub(super) lever_tendon: f64,
    pub(super) d: f64,
}

impl Levers {
    #[inline]
    pub(super) fn h(&self, force: Vec2, moment: f64) -> f64 {
        self.lever_tf * cross(force, self.u)
            + self.lever_tendon * cross(-self.n, force)
            + moment * self.d
    }
}

impl PoseBase {
    /// `(H0, H1)` once a knee's ligaments add the force `sum` with moment
    /// `moment` about P.
    pub(super) fn residual_parts(&self, sum: Vec2, moment: f64) -> (f64, f64) {
        (self.h_loads + self.levers.h(-sum, moment), self.h1)
    }
}

impl<'a> SampleGeometry<'a> {
    pub fn new(model: &'a KneeModel, loads: KneeLoads) -> Self {
        let p = &model.params;
        let rot = Rotation::new(loads.flexion_rad);
        Self {
            model,
            loads,
            tangency: CondyleTangency::new(&p.condyle, &model.plateau, loads.flexion_rad),
            groove_centre: rot.apply(p.groove.centre),
            quadriceps_origins: p.quadriceps.map(|q| rot.apply(q.origin)),
            hamstring_origins: p.hamstrings.map(|h| rot.apply(h.origin)),
            circle_centre: rot.apply(p.action_circle.centre),
            scan_bases: OnceLock::new(),
        }
    }

    /// The femur origin `(X0, Y0)` with the condyle on the plateau.
    pub(super) fn femur_origin(&self, x0: f64) -> Vec2 {
        Vec2::new(x0, self.tangency.y0(x0))
    }

    /// The TF contact point with the femur at `origin`.
    pub(super) fn contact_point(&self, origin: Vec2) -> Vec2 {
        self.tangency.contact_point(origin)
    }

    /// The hamstrings' lines of action with the femur at `origin`.
    pub(super) fn hamstrings(&self, origin: Vec2) -> Hamstrings {
        let p = &self.model.params;
        let mut h = Hamstrings {
            paths: [HamstringPath::Straight(Vec2::y()); 2],
            unit_forces: [Vec2::zeros(); 2],
            force: Vec2::zeros(),
            moment: 0.0,
        };
        for (k, unit) in p.hamstrings.iter().enumerate() {
            let path = hamstring_path(
                unit.insertion,
                self.hamstring_origins[k] + origin,
                self.circle_centre + origin,
                p.action_circle.radius,
            );
            let force = unit.mif * path.direction();
            h.unit_forces[k] = force;
            h.paths[k] = path;
            h.force += force;
            h.moment += cross(unit.insertion, force);
        }
        h
    }

    pub(super) fn patella_problem(&self, origin: Vec2) -> PatellaProblem {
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
            extended_contact: p.patella_extended_contact,
        }
    }

    /// The pose at `x0` but for the ligaments.
    pub(super) fn pose_base(&self, x0: f64, inner: Inner<'_>) -> Option<PoseBase> {
        let p = &self.model.params;
        let origin = self.femur_origin(x0);
        let problem = self.patella_problem(origin);
        let patella = match inner {
            Inner::Scan => problem.solve_by_scan(problem.contact_range()?)?,
            Inner::Warm(hint) => {
                let previous = hint.get();
                let (patella, next) = problem.solve(previous.map(|h| h.at(x0)))?;
                hint.set(Some(InnerHint::after(previous, x0, next)));
                patella
            }
        };
        let hamstrings = self.hamstrings(origin);
        // −N_TF n + T u = rhs; the moment residual is multiplied by
        // D = (−n) × u to remove its pole (docs/model.md §5.2), which leaves it
        // linear in the forces on the tibia and so affine in a_H.
        let n = self.model.plateau.normal;
        let u = patella.tendon_dir;
        let contact = self.contact_point(origin);
        let levers = Levers {
            u,
            n,
            lever_tf: cross(contact, -n),
            lever_tendon: cross(p.tuberosity, u),
            d: cross(-n, u),
        };
        Some(PoseBase {
            origin,
            patella,
            hamstring_force_per_activation: hamstrings.force,
            h_loads: levers.h(self.loads.force, -self.loads.moment_p),
            h1: levers.h(-hamstrings.force, hamstrings.moment),
            levers,
        })
    }

    /// The knee-independent part of the 1 mm scan of the X0 range, computed on
    /// first need with its own chain of patella roots (so it is the same
    /// whichever knee asks first).
    pub(super) fn scan_bases(&self) -> &[(f64, Option<PoseBase>)] {
        self.scan_bases.get_or_init(|| {
            let hint = Cell::new(None);
            self.x0_grid(SCAN_STEP_MM)
                .map(|x| (x, self.pose_base(x, Inner::Warm(&hint))))
                .collect()
        })
    }

    /// The X0 range at about `step` mm, both ends included.
    pub(super) fn x0_grid(&self, step: f64) -> impl Iterator<Item = f64> {
        let (lo, hi) = self.model.x0_range();
        let steps = ((hi - lo) / step).round().max(1.0) as usize;
        (0..=steps).map(move |i| if i == steps { hi } else { lo + step * i as f64 })
    }
}
