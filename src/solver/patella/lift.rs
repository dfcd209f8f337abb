//! The patella lifted off the groove (docs/model.md §2.1): where its contact
//! with the groove would have to pull, the patella is a two-force member, the
//! tendon at A and the quadriceps at B in one line, with no PF force. It is
//! the contact's continuation where that force passes through zero, and holds
//! while the patella stays clear of the groove.

use crate::geometry::{Rotation, Vec2, cross, perp};

use super::super::roots::{bracket_outward, brent};
use super::{MAX_TENDON_ANGLE_RAD, PatellaProblem, PatellaState};

/// Outward steps (rad) from the contact's tendon angle to the lifted one's.
const ANGLE_STEPS: [f64; 6] = [0.005, 0.02, 0.05, 0.1, 0.2, 0.4];

/// How finely the lifted tendon angle is resolved (rad).
const ANGLE_TOLERANCE: f64 = 1e-13;

impl PatellaProblem {
    /// `contact`, or, with the extended contact, the lifted patella where the
    /// contact would pull and the lifted patella is clear of the groove.
    pub(super) fn lifted_if_pulled(&self, contact: PatellaState) -> PatellaState {
        if !self.extended_contact || contact.contact_per_tension() >= 0.0 {
            return contact;
        }
        self.lifted(&contact).unwrap_or(contact)
    }

    /// Where no contact balances the patella, the lifted patella, if it is
    /// clear of the groove (searched from the pose with mid-face contact).
    pub(super) fn lifted_without_contact(&self) -> Option<PatellaState> {
        if !self.extended_contact {
            return None;
        }
        self.lifted(&self.state(0.5 * self.height)?)
    }

    /// The lifted patella nearest the contact's pose: the tendon angle ψ
    /// (from the tibial axis, toward anterior) at which the quadriceps' pull at
    /// B lies along the tendon, B on the tendon's line.
    fn lifted(&self, contact: &PatellaState) -> Option<PatellaState> {
        let start = contact.tendon_dir.x.atan2(contact.tendon_dir.y);
        let misalignment = |psi: f64| {
            let st = self.lifted_at(psi);
            cross(st.quadriceps_dir, st.tendon_dir)
        };
        let limit = MAX_TENDON_ANGLE_RAD;
        let bracket = bracket_outward(
            start,
            misalignment(start),
            -limit,
            limit,
            ANGLE_STEPS,
            misalignment,
        )?;
        let psi = brent(bracket, ANGLE_TOLERANCE, misalignment)?;
        let lifted = self.lifted_at(psi);
        // The quadriceps must pull along the tendon, not against it.
        let along = lifted.quadriceps_dir.dot(&lifted.tendon_dir) > 0.0;
        (along && self.clearance(&lifted) >= 0.0).then_some(PatellaState {
            s: contact.s,
            ..lifted
        })
    }

    /// The patella with its tendon at angle ψ and its A→B diagonal along the
    /// tendon.
    fn lifted_at(&self, psi: f64) -> PatellaState {
        let (t, h) = (self.thickness, self.height);
        let tendon_dir = Vec2::new(psi.sin(), psi.cos());
        let apex = self.tuberosity + self.tendon_length * tendon_dir;
        // B − A = h e_l + (t/2) e_p = |AB| R(β) e_l, with e_p = R(90°) e_l.
        let face_dir = Rotation::new(-(0.5 * t).atan2(h)).apply(tendon_dir);
        let face_normal = perp(face_dir);
        let base = apex + h * face_dir + 0.5 * t * face_normal;
        let quadriceps_dir = self.quadriceps_dir(base);
        let contact = self.nearest_point(apex, face_normal, face_dir);
        PatellaState {
            s: f64::NAN,
            apex,
            tendon_dir,
            face_normal,
            contact_normal: face_normal,
            contact,
            base,
            quadriceps_dir,
            residual: 0.0,
            lifted: true,
        }
    }

    /// The point of the patella's outline nearest the groove centre.
    fn nearest_point(&self, apex: Vec2, face_normal: Vec2, face_dir: Vec2) -> Vec2 {
        let (t, h) = (self.thickness, self.height);
        let corners = [
            apex,
            apex + t * face_normal,
            apex + t * face_normal + h * face_dir,
            apex + h * face_dir,
        ];
        (0..4)
            .map(|i| {
                let (a, b) = (corners[i], corners[(i + 1) % 4]);
                let along = (self.groove_centre - a).dot(&(b - a)) / (b - a).norm_squared();
                a + along.clamp(0.0, 1.0) * (b - a)
            })
            .min_by(|p, q| {
                (p - self.groove_centre)
                    .norm()
                    .total_cmp(&(q - self.groove_centre).norm())
            })
            .expect("a rectangle has four sides")
    }

    /// How far the lifted patella stands off the groove (mm; negative where it
    /// would overlap it).
    fn clearance(&self, lifted: &PatellaState) -> f64 {
        (lifted.contact - self.groove_centre).norm() - self.groove_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The patella tests' knee near extension, its groove moved far enough
    /// behind the extensors' line for the patella to clear it.
    fn problem() -> PatellaProblem {
        PatellaProblem {
            groove_centre: Vec2::new(-15.0, 32.3),
            extended_contact: true,
            ..super::super::tests::problem()
        }
    }

    #[test]
    fn the_lifted_patella_is_a_two_force_member_clear_of_the_groove() {
        let p = problem();
        let start = p.state(10.0).unwrap();
        let lifted = p.lifted(&start).expect("clear of the groove");
        assert!(lifted.lifted);
        assert!(p.clearance(&lifted) > 0.0);
        let u = lifted.tendon_dir;
        // The quadriceps pull along the tendon, from a base on its line.
        assert!(cross(lifted.quadriceps_dir, u).abs() < 1e-12);
        assert!(cross(lifted.base - lifted.apex, u).abs() < 1e-9);
        assert!(((lifted.apex - p.tuberosity).norm() - p.tendon_length).abs() < 1e-9);
        // Per unit tendon tension: no PF force, and the patella balances.
        assert_eq!(lifted.contact_per_tension(), 0.0);
        let net = -u + lifted.quadriceps_per_tension() * lifted.quadriceps_dir;
        assert!(net.norm() < 1e-12, "{net:?}");
        // The hint still follows the contact's root.
        assert_eq!(lifted.s, start.s);
    }

    #[test]
    fn a_patella_that_would_cut_into_the_groove_stays_in_contact() {
        // The groove on the extensors' line: lifting would overlap it.
        let p = PatellaProblem {
            groove_centre: Vec2::new(20.0, 32.3),
            ..problem()
        };
        let start = p.state(10.0).unwrap();
        assert!(p.lifted(&start).is_none());
        assert!(!p.lifted_if_pulled(start).lifted);
    }
}
