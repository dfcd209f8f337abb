//! The inner step of the solve (docs/model.md §5.1): the massless patella is a
//! three-force member, so its equilibrium alone fixes the tendon's direction for
//! a given femur pose. The unknown is the contact position `s` on the posterior
//! face, measured from the apex end.

use crate::geometry::{Vec2, cross, perp};

/// The tendon may point at most this far from the tibial axis (docs/model.md §5.1).
pub const MAX_TENDON_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_3;

/// The patellofemoral problem for one femur pose, all in T.
#[derive(Debug, Clone, Copy)]
pub struct PatellaProblem {
    pub groove_centre: Vec2,
    pub groove_radius: f64,
    pub thickness: f64,
    pub height: f64,
    pub tuberosity: Vec2,
    pub tendon_length: f64,
    pub quadriceps_origins: [Vec2; 2],
    pub quadriceps_weights: [f64; 2],
    /// Whether the patella may bear on the groove with the posterior corner at
    /// either end of its face, and lift off it where the contact would pull
    /// (docs/model.md §2.1); without it, a contact off the face has the face's
    /// formula and is infeasible.
    pub extended_contact: bool,
}

/// The patella placed for one contact position `s`, with the force ratios its
/// equilibrium gives per unit tendon tension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatellaState {
    pub s: f64,
    /// A: the anterior apex vertex, where the tendon attaches.
    pub apex: Vec2,
    /// Unit tendon direction from the tuberosity to A.
    pub tendon_dir: Vec2,
    /// `e_p`: unit normal of the posterior face, pointing to the femur.
    pub face_normal: Vec2,
    /// The unit normal of the contact, from the patella to the groove centre:
    /// `e_p` on the face; on a corner (`s < 0` the apex's, `s > l_p` the
    /// base's, docs/model.md §2.1) `e_p` turned away from the face by the
    /// overhang angle.
    pub contact_normal: Vec2,
    /// The patellofemoral contact point.
    pub contact: Vec2,
    /// B: the middle of the base, where the quadriceps attach.
    pub base: Vec2,
    /// `q = Σ w_k û_k`, the quadriceps resultant per unit quadriceps force.
    pub quadriceps_dir: Vec2,
    /// `G(s)`: the patella's moment balance; zero at equilibrium.
    pub residual: f64,
    /// Lifted off the groove (docs/model.md §2.1): tendon and quadriceps in
    /// one line through A and B, no PF force; `s` is then the contact root
    /// the patella left, and `contact` its point nearest the groove.
    pub lifted: bool,
}

impl PatellaState {
    /// Quadriceps force per unit tendon tension, `(m × u)/(m × q)`, with `m`
    /// the contact's normal (`e_p` on the face).
    pub fn quadriceps_per_tension(&self) -> f64 {
        if self.lifted {
            // Lifted, the quadriceps' pull lies along the tendon: F_Q |q| = T.
            return 1.0 / self.quadriceps_dir.norm();
        }
        cross(self.contact_normal, self.tendon_dir)
            / cross(self.contact_normal, self.quadriceps_dir)
    }

    /// Patellofemoral contact force per unit tendon tension, `(q × u)/(m × q)`.
    pub fn contact_per_tension(&self) -> f64 {
        if self.lifted {
            return 0.0;
        }
        cross(self.quadriceps_dir, self.tendon_dir)
            / cross(self.contact_normal, self.quadriceps_dir)
    }

    /// Whether the contact is on a corner (the apex's or the base's) rather
    /// than the face.
    pub fn on_corner(&self, height: f64) -> bool {
        !(0.0..=height).contains(&self.s)
    }

    /// `e_l = R(−90°) e_p`, from apex to base along the posterior face.
    pub fn face_direction(&self) -> Vec2 {
        -perp(self.face_normal)
    }
}

/// See [`PatellaProblem::frame`].
#[derive(Debug, Clone, Copy)]
struct Frame {
    e: Vec2,
    d: f64,
    k: f64,
    /// `1/(2d)` and `1/L`: each placement multiplies by them.
    inv_two_d: f64,
    inv_length: f64,
}

/// The range of `s` over which the tendon stays within
/// [`MAX_TENDON_ANGLE_RAD`] of the tibial axis: `s ≥ 0` on the face and past
/// the base; without the extended contact the mirror range `−hi..−lo` holds the
/// contacts beyond the apex, with it `lo` may be negative (the apex's corner).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactRange {
    pub lo: f64,
    pub hi: f64,
}

impl PatellaProblem {
    fn k(&self) -> f64 {
        self.groove_radius + self.thickness
    }

    /// The admissible contact positions, or `None` when no tendon direction
    /// within the allowed angle places the patella against the groove.
    pub fn contact_range(&self) -> Option<ContactRange> {
        let to_groove = self.groove_centre - self.tuberosity;
        let d = to_groove.norm();
        let l = self.tendon_length;
        // ψ: the tendon's angle from the tuberosity→groove line, toward anterior;
        // the tendon's angle from the tibial axis (toward anterior) is φ_e + ψ.
        let phi_e = to_groove.x.atan2(to_groove.y);
        let psi_lo = (-MAX_TENDON_ANGLE_RAD - phi_e).max(0.0);
        let psi_hi = (MAX_TENDON_ANGLE_RAD - phi_e).min(std::f64::consts::PI);
        if psi_hi.is_nan() || psi_hi < psi_lo {
            return None;
        }
        let rho2 = |psi: f64| l * l + d * d - 2.0 * l * d * psi.cos();
        let k2 = self.k() * self.k();
        // Nearer the groove than `k`, only the apex's corner can be placed.
        let hi2 = rho2(psi_hi) - k2;
        if hi2.is_nan() || (hi2 < 0.0 && !self.extended_contact) {
            return None;
        }
        Some(ContactRange {
            lo: self.s_at(rho2(psi_lo)),
            hi: self.s_at(rho2(psi_hi)),
        })
    }

    /// The largest overhang angle of the base's corner: turned further, the
    /// apex would come back toward the groove (`ρ` falls) and one contact
    /// position would stand for two placements, so the branch ends where `ρ`
    /// is largest, at `atan(l_p / t_p)` — a limit of this parametrisation, not
    /// of the contact (docs/model.md §2.1).
    fn max_overhang(&self) -> f64 {
        self.height.atan2(self.thickness)
    }

    /// `q = Σ w_k unit(Q_k − B)`, the quadriceps' resultant per unit force.
    #[inline(always)]
    fn quadriceps_dir(&self, base: Vec2) -> Vec2 {
        let mut q = Vec2::zeros();
        for (origin, weight) in self.quadriceps_origins.iter().zip(self.quadriceps_weights) {
            let to_origin = origin - base;
            q += (weight / to_origin.norm()) * to_origin;
        }
        q
    }

    /// The contact position at which the apex lies `ρ` from the groove centre
    /// (given `ρ²`; `ρ` grows with `s`): on the face `ρ² = k² + s²`; on the
    /// base's corner `ρ² = r² + t² + l² + 2r(t cos γ + l sin γ)` with
    /// `s = l + r γ`, on the apex's `ρ² = r² + t² + 2rt cos γ` with `s = −r γ`.
    /// Without corner contacts, never below 0.
    fn s_at(&self, rho2: f64) -> f64 {
        let k = self.k();
        let (r, t, h) = (self.groove_radius, self.thickness, self.height);
        if self.extended_contact && rho2 < k * k {
            let cos = (rho2 - r * r - t * t) / (2.0 * r * t);
            return -r * cos.max(0.0).acos();
        }
        let on_face = (rho2 - k * k).max(0.0).sqrt();
        if !self.extended_contact || on_face <= h {
            return on_face;
        }
        let amplitude = (t * t + h * h).sqrt();
        let cos = (rho2 - r * r - t * t - h * h) / (2.0 * r * amplitude);
        let gamma = self.max_overhang() - cos.min(1.0).acos();
        h + r * gamma.max(0.0)
    }

    /// What every contact position of this pose shares: the unit vector `e`
    /// from the tuberosity to the groove centre, their distance `d`, and `k`.
    fn frame(&self) -> Frame {
        let to_groove = self.groove_centre - self.tuberosity;
        let d = to_groove.norm();
        Frame {
            e: to_groove / d,
            d,
            k: self.k(),
            inv_two_d: 0.5 / d,
            inv_length: 1.0 / self.tendon_length,
        }
    }

    /// The patella placed with its contact at `s` (docs/model.md §5.1), or `None`
    /// when the tendon cannot reach that far.
    pub fn state(&self, s: f64) -> Option<PatellaState> {
        self.state_in(&self.frame(), s)
    }

    // Always inlined: the secant steps of every trial pose run through it, and
    // a call would pass the whole state through memory on that chain.
    #[inline(always)]
    fn state_in(&self, frame: &Frame, s: f64) -> Option<PatellaState> {
        let Frame {
            e,
            d,
            k,
            inv_two_d,
            inv_length,
        } = *frame;
        let (r, t, h) = (self.groove_radius, self.thickness, self.height);
        let overhang = if self.extended_contact && !(0.0..=h).contains(&s) {
            let (gamma, limit) = if s > h {
                ((s - h) / r, self.max_overhang())
            } else {
                (-s / r, std::f64::consts::FRAC_PI_2)
            };
            if gamma > limit {
                return None;
            }
            Some(gamma)
        } else {
            None
        };
        // The apex lies `along_normal e_p + along_face e_l` from the groove
        // centre: `k e_p + s e_l` on the face; on a corner (docs/model.md
        // §2.1), with the overhang γ, `(r cos γ + t) e_p + (r sin γ + l) e_l`
        // for the base's and `(r cos γ + t) e_p − r sin γ e_l` for the apex's.
        let (along_normal, along_face) = match overhang {
            Some(gamma) if s > h => (r * gamma.cos() + t, r * gamma.sin() + h),
            Some(gamma) => (r * gamma.cos() + t, -r * gamma.sin()),
            None => (k, s),
        };
        let rho2 = along_normal * along_normal + along_face * along_face;
        let l = self.tendon_length;
        let a = (l * l - rho2 + d * d) * inv_two_d;
        let off2 = l * l - a * a;
        if off2.is_nan() || off2 < 0.0 {
            return None;
        }
        let to_apex = a * e - off2.sqrt() * perp(e);
        let apex = self.tuberosity + to_apex;
        let tendon_dir = to_apex * inv_length;
        let w = self.groove_centre - apex;
        let face_normal = (along_normal * w + along_face * perp(w)) * (1.0 / rho2);
        let face_dir = -perp(face_normal);
        // On a corner the contact's normal is the groove's radius through it:
        // `e_p` turned by γ toward the base (base corner) or the apex.
        let contact_normal = match overhang {
            Some(gamma) if s > h => gamma.cos() * face_normal + gamma.sin() * face_dir,
            Some(gamma) => gamma.cos() * face_normal - gamma.sin() * face_dir,
            None => face_normal,
        };
        let contact = self.groove_centre - r * contact_normal;
        let base = apex + h * face_dir + 0.5 * t * face_normal;
        let quadriceps_dir = self.quadriceps_dir(base);
        // The moment balance about the contact point C, with the apex and the
        // base written from C along the face (A − C = −t e_p − s e_l, B − C =
        // (h − s) e_l − t/2 e_p, and a × b for e_l is e_p · b): the same `G` as
        // `(m × q)((A − C) × −u) + (m × u)((B − C) × q)`, from products of
        // unit vectors rather than differences of positions. On a corner the
        // contact sits at the face's end, `s` clamped to `0..=h` in those
        // differences, and only the contact's normal `m` differs from `e_p`.
        let (np_q, np_u) = (
            cross(face_normal, quadriceps_dir),
            cross(face_normal, tendon_dir),
        );
        let residual = match overhang {
            None => {
                0.5 * t * np_q * np_u
                    + s * np_q * face_normal.dot(&tendon_dir)
                    + (h - s) * np_u * face_normal.dot(&quadriceps_dir)
            }
            Some(_) => {
                let end = s.clamp(0.0, h);
                let (m_q, m_u) = (
                    cross(contact_normal, quadriceps_dir),
                    cross(contact_normal, tendon_dir),
                );
                m_q * (t * np_u + end * face_normal.dot(&tendon_dir))
                    + m_u * ((h - end) * face_normal.dot(&quadriceps_dir) - 0.5 * t * np_q)
            }
        };
        Some(PatellaState {
            s,
            apex,
            tendon_dir,
            face_normal,
            contact_normal,
            contact,
            base,
            quadriceps_dir,
            residual,
            lifted: false,
        })
    }
}

/// How finely the inner and outer roots are resolved (mm).
pub const S_TOLERANCE: f64 = 1e-11;

/// Intervals of the scan used when no nearby root is known.
const SCAN_INTERVALS: usize = 32;

/// The first step (mm) from a warm start with no slope to predict from.
const FIRST_STEP: f64 = 0.05;

/// Secant steps tried from a warm start before falling back to a bracket.
const SECANT_ITERATIONS: usize = 12;

/// A root of `G` from a nearby pose, to start the next search from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatellaHint {
    pub s: f64,
    /// `dG/ds` near `s`, NaN where unknown.
    pub slope: f64,
}

impl PatellaHint {
    pub fn at(s: f64) -> Self {
        Self { s, slope: f64::NAN }
    }
}

impl PatellaProblem {
    fn g(&self, frame: &Frame, s: f64) -> f64 {
        self.state_in(frame, s).map_or(f64::NAN, |st| st.residual)
    }

    /// Solves the patella's moment balance `G(s) = 0` for the contact position
    /// (docs/model.md §5.1). Of several roots, one with `s ≥ 0` is taken (the one
    /// nearest the middle of the face); where none has `s ≥ 0`, the root with
    /// `s < 0` nearest 0, which keeps the outer residual continuous (such a pose
    /// is infeasible).
    ///
    /// `hint`, a root of a nearby pose, makes it fast: the root nearest the hint
    /// is taken when it has `s ≥ 0` (`G` has a single root on every pose seen
    /// with the default parameters; the tests check this fast path against the
    /// full scan). Without a hint, or when that root is negative, every root is
    /// scanned for.
    ///
    /// With the extended contact (docs/model.md §2.1), a contact that would
    /// pull gives way to the patella lifted off the groove where that is clear
    /// of it; the hint still follows the contact's root.
    pub fn solve(&self, hint: Option<PatellaHint>) -> Option<(PatellaState, PatellaHint)> {
        match self.solve_contact(hint) {
            Some((state, next)) => Some((self.lifted_if_pulled(state), next)),
            None => self
                .lifted_without_contact()
                .map(|state| (state, PatellaHint::at(state.s))),
        }
    }

    fn solve_contact(&self, hint: Option<PatellaHint>) -> Option<(PatellaState, PatellaHint)> {
        if let Some(hint) = hint {
            let found = self.solve_near(hint);
            if found.is_some() {
                return found;
            }
        }
        let state = self.contact_by_scan(self.contact_range()?)?;
        Some((state, PatellaHint::at(state.s)))
    }

    /// The root nearest a hint, if it is admissible and has `s ≥ 0`: secant
    /// steps from the hint (using its slope where known), and where they do not
    /// settle, the nearest bracket refined by Brent's method.
    fn solve_near(&self, hint: PatellaHint) -> Option<(PatellaState, PatellaHint)> {
        // The admissible range is exactly where the patella can be placed with
        // the tendon within the angle limit (`u_y ≥ cos 60°`), so the warm search
        // needs no range, only that check on its root.
        let frame = self.frame();
        let reach = self.tendon_length + frame.d;
        let admissible = |st: &PatellaState| {
            (st.s >= 0.0 || self.extended_contact) && st.tendon_dir.y >= MAX_TENDON_ANGLE_RAD.cos()
        };
        let first = self.state_in(&frame, hint.s)?;
        if let Some(found) = self.secant(&frame, first, hint.slope, reach) {
            return Some(found).filter(|(st, _)| admissible(st));
        }
        let g = |s| self.g(&frame, s);
        let steps = geometric_steps(FIRST_STEP, reach);
        let bracket = bracket_outward(hint.s, first.residual, -reach, reach, steps, g)?;
        let slope = (bracket.fb - bracket.fa) / (bracket.b - bracket.a);
        let s = brent(bracket, S_TOLERANCE, g)?;
        let state = self.state_in(&frame, s).filter(admissible)?;
        Some((state, PatellaHint { s, slope }))
    }

    /// Secant iteration from a state, until a step is below [`S_TOLERANCE`];
    /// `None` if it leaves the reachable poses or does not settle quickly.
    fn secant(
        &self,
        frame: &Frame,
        start: PatellaState,
        slope: f64,
        reach: f64,
    ) -> Option<(PatellaState, PatellaHint)> {
        let mut previous = start;
        if previous.residual == 0.0 {
            return Some((
                previous,
                PatellaHint {
                    s: previous.s,
                    slope,
                },
            ));
        }
        let mut s = if slope.is_finite() && slope != 0.0 {
            // Settled already when the Newton step with the carried slope is
            // below the tolerance: the hint was the root of a pose this close.
            let step = previous.residual / slope;
            if step.abs() <= S_TOLERANCE {
                return Some((
                    previous,
                    PatellaHint {
                        s: previous.s,
                        slope,
                    },
                ));
            }
            previous.s - step
        } else {
            previous.s + FIRST_STEP
        };
        for _ in 0..SECANT_ITERATIONS {
            if s.is_nan() || s.abs() > reach {
                return None;
            }
            let current = self.state_in(frame, s)?;
            let slope = (current.residual - previous.residual) / (current.s - previous.s);
            if !(slope.is_finite() && slope != 0.0) {
                return None;
            }
            // Settled when the last step, or the next one, is below the
            // tolerance: the root is then that close to `s`.
            let next_step = current.residual / slope;
            if current.residual == 0.0
                || (current.s - previous.s).abs() <= S_TOLERANCE
                || next_step.abs() <= S_TOLERANCE
            {
                return Some((current, PatellaHint { s, slope }));
            }
            s = current.s - next_step;
            previous = current;
        }
        None
    }

    /// Every root of `G` found on a regular scan of the range, chosen by the rule
    /// of [`solve`](Self::solve).
    pub fn solve_by_scan(&self, range: ContactRange) -> Option<PatellaState> {
        match self.contact_by_scan(range) {
            Some(state) => Some(self.lifted_if_pulled(state)),
            None => self.lifted_without_contact(),
        }
    }

    fn contact_by_scan(&self, range: ContactRange) -> Option<PatellaState> {
        let frame = self.frame();
        // With corner contacts, every contact from the apex's corner turned a
        // right angle to the base's is a placement; without, the mirror range
        // below 0 keeps the residual continuous.
        let from = if self.extended_contact {
            -self.groove_radius * std::f64::consts::FRAC_PI_2
        } else {
            -range.hi
        };
        let g = |s| self.g(&frame, s);
        // Without corner contacts a root below 0 is taken only where none is
        // at or above it, and then only the highest.
        let found = if self.extended_contact {
            scan_roots(from, range.hi, SCAN_INTERVALS, S_TOLERANCE, g)
        } else {
            scan_roots_or_highest(from, range.hi, SCAN_INTERVALS, S_TOLERANCE, 0.0, g)
        };
        let middle = 0.5 * self.height;
        let best = found
            .iter()
            .copied()
            .filter(|s| *s >= 0.0 || self.extended_contact)
            .min_by(|x, y| (x - middle).abs().total_cmp(&(y - middle).abs()))
            .or_else(|| found.iter().copied().max_by(f64::total_cmp))?;
        self.state_in(&frame, best)
    }
}

use super::roots::{bracket_outward, brent, geometric_steps, scan_roots, scan_roots_or_highest};

mod lift;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::place_patella;
    use approx::assert_relative_eq;

    /// Roughly the default knee near extension, in T.
    pub(super) fn problem() -> PatellaProblem {
        PatellaProblem {
            groove_centre: Vec2::new(9.3, 32.3),
            groove_radius: 24.1,
            thickness: 22.0,
            height: 34.0,
            tuberosity: Vec2::new(34.9, -26.2),
            tendon_length: 46.3,
            quadriceps_origins: [Vec2::new(29.0, 162.0), Vec2::new(30.0, 423.0)],
            quadriceps_weights: [4723.0 / 5572.0, 849.0 / 5572.0],
            extended_contact: false,
        }
    }

    #[test]
    fn state_places_the_patella_as_the_placement_rule_does() {
        let p = problem();
        // (Not s = 0, where `s = √(d² − k²)` turns rounding into 1e-7 mm.)
        for s in [2.0, 5.0, 12.5, 30.0] {
            let st = p.state(s).unwrap();
            // The tendon is inextensible and the face touches the groove.
            assert_relative_eq!(
                (st.apex - p.tuberosity).norm(),
                p.tendon_length,
                epsilon = 1e-9
            );
            assert_relative_eq!(
                (st.contact - p.groove_centre).norm(),
                p.groove_radius,
                epsilon = 1e-9
            );
            // Placing the patella from its apex by docs/model.md §2 gives the same pose.
            let placed =
                place_patella(st.apex, p.groove_centre, p.groove_radius, p.thickness).unwrap();
            assert_relative_eq!(placed.contact_s, s, epsilon = 1e-9);
            assert_relative_eq!(placed.face_normal, st.face_normal, epsilon = 1e-9);
            let on_face = st.apex + p.thickness * st.face_normal + s * st.face_direction();
            assert_relative_eq!(on_face, st.contact, epsilon = 1e-9);
        }
    }

    #[test]
    fn solved_patella_is_in_equilibrium() {
        let p = problem();
        let (st, _) = p.solve(None).unwrap();
        assert!(st.s >= 0.0 && st.s <= p.height, "s = {}", st.s);
        assert!(st.residual.abs() < 1e-9);
        // Per unit tendon tension, the three forces sum to zero, and so do their moments.
        let tendon = -st.tendon_dir;
        let pf = -st.contact_per_tension() * st.face_normal;
        let quad = st.quadriceps_per_tension() * st.quadriceps_dir;
        assert_relative_eq!(tendon + pf + quad, Vec2::zeros(), epsilon = 1e-9);
        let moment = cross(st.apex, tendon) + cross(st.contact, pf) + cross(st.base, quad);
        assert!(moment.abs() < 1e-8, "{moment}");
        // A warm start finds the same root.
        let (warm, _) = p.solve(Some(PatellaHint::at(st.s + 3.0))).unwrap();
        assert_relative_eq!(warm.s, st.s, epsilon = 1e-10);
    }

    #[test]
    fn tendon_angle_limits_the_contact_range() {
        let p = problem();
        let range = p.contact_range().unwrap();
        let at_limit = p.state(range.hi).unwrap();
        assert_relative_eq!(
            at_limit.tendon_dir.y,
            MAX_TENDON_ANGLE_RAD.cos(),
            epsilon = 1e-9
        );
        assert!(at_limit.tendon_dir.x > 0.0, "the limit is anterior");
        // A groove so close to the tuberosity that the patella cannot fit
        // between them with the tendon within the limit: no placement.
        let near = PatellaProblem {
            groove_centre: p.tuberosity + Vec2::new(0.0, 10.0),
            ..p
        };
        assert!(near.contact_range().is_none());
        assert!(near.solve(None).is_none());
    }

    /// The corners continue the face: the placement and `G` run on across
    /// `s = 0` and `s = l_p`; on a corner the contact is that corner, on the
    /// groove, and `G` is the moment balance about it written from positions.
    #[test]
    fn corner_contacts_continue_the_face() {
        let p = PatellaProblem {
            extended_contact: true,
            ..problem()
        };
        let (h, t, r) = (p.height, p.thickness, p.groove_radius);
        for end in [0.0, h] {
            let (a, b) = (p.state(end - 1e-7).unwrap(), p.state(end + 1e-7).unwrap());
            assert!((a.apex - b.apex).norm() < 1e-5, "apex at {end}");
            assert!((a.residual - b.residual).abs() < 1e-5, "G at {end}");
            assert!((a.contact - b.contact).norm() < 1e-5, "contact at {end}");
        }
        for s in [-30.0, -10.0, -1.0, h + 1.0, h + 10.0] {
            let st = p.state(s).unwrap();
            assert!(st.on_corner(h));
            let e_l = st.face_direction();
            let corner = if s < 0.0 {
                st.apex + t * st.face_normal
            } else {
                st.apex + t * st.face_normal + h * e_l
            };
            assert_relative_eq!(st.contact, corner, epsilon = 1e-9);
            assert_relative_eq!((st.contact - p.groove_centre).norm(), r, epsilon = 1e-9);
            assert_relative_eq!(
                (p.groove_centre - st.contact) / r,
                st.contact_normal,
                epsilon = 1e-9
            );
            // The rest of the face stands off the groove.
            for k in 0..=10 {
                let on_face = st.apex + t * st.face_normal + (h * k as f64 / 10.0) * e_l;
                assert!((on_face - p.groove_centre).norm() >= r - 1e-9, "s = {s}");
            }
            let (m, q, u) = (st.contact_normal, st.quadriceps_dir, st.tendon_dir);
            let g = cross(m, q) * cross(st.apex - st.contact, -u)
                + cross(m, u) * cross(st.base - st.contact, q);
            assert_relative_eq!(st.residual, g, epsilon = 1e-9, max_relative = 1e-9);
        }
        // Turned past its limit, a corner has no placement.
        assert!(p.state(-r * std::f64::consts::FRAC_PI_2 - 0.1).is_none());
        // Without the extended contact, the face's formula holds beyond its ends.
        let face = problem().state(-10.0).unwrap();
        assert_eq!(face.contact_normal, face.face_normal);
    }
}
