//! The extensor mechanism gone slack (docs/model.md §5.5): with the patellar
//! tendon, the quadriceps and the patellofemoral contact all unloaded, the
//! tibia is balanced by the TF contact, the ligaments and the hamstrings alone,
//! and the hamstring activation is the third unknown instead of the tendon's
//! tension. It is the limit `T → 0⁺` of the equilibria with the extensors
//! loaded, reached without placing the patella, which carries nothing there.

use crate::geometry::{Vec2, cross, decompose};

use super::super::patella::{PatellaState, S_TOLERANCE};
use super::super::pose::SCAN_STEP_MM;
use super::super::roots::{Bracket, brackets, brent};
use super::super::solution::{Equilibrium, SampleSolution};
use super::{MOMENT_LEVER_MM, SampleProblem, lock};

/// The tibia at one X0 with the extensors slack.
struct SlackPose {
    x0: f64,
    origin: Vec2,
    /// `N_TF` and `a_H` from the tibia's force balance.
    tf: f64,
    activation: f64,
    /// The moment balance about P, times `D = (−n) × h` (no pole).
    residual: f64,
}

impl SampleProblem<'_> {
    fn slack_pose(&self, x0: f64) -> SlackPose {
        let g = &self.geometry;
        let origin = g.femur_origin(x0);
        let n = g.model.plateau.normal;
        let (sum, moment) = self.ligament_load(origin);
        let hamstrings = g.hamstrings(origin);
        let contact = g.contact_point(origin);
        // −N_TF n + a_H h = F_knee − Σ ligaments, with h the hamstrings' pull
        // at full activation.
        let rhs = g.loads.force - sum;
        let h = hamstrings.force;
        let d = cross(-n, h);
        let (tf, activation) = decompose(rhs, -n, h);
        // With the hamstrings' pull along the plateau's normal (or none) the
        // two unknowns cannot be told apart: no equilibrium of this kind.
        let residual = if d == 0.0 {
            f64::NAN
        } else {
            cross(contact, -n) * cross(rhs, h)
                + hamstrings.moment * cross(-n, rhs)
                + (moment - g.loads.moment_p) * d
        };
        SlackPose {
            x0,
            origin,
            tf,
            activation,
            residual,
        }
    }

    /// The equilibrium with the extensors slack nearest X_ref that has
    /// `N_TF ≥ 0` and `0 ≤ a_H ≤ limit`, found on the 1 mm scan of the X0
    /// range; `None` where there is none (or the patella cannot be placed,
    /// to draw it). [`keep`](Self::keep) it where it is the knee's minimum.
    pub fn slack_extensors(&self, limit: f64) -> Option<SampleSolution> {
        let x_ref = self.geometry.model.params.x_ref;
        let residual = |x: f64| self.slack_pose(x).residual;
        let mut best: Option<(SlackPose, Equilibrium)> = None;
        let mut previous: Option<(f64, f64)> = None;
        for b in self.geometry.x0_grid(SCAN_STEP_MM) {
            let fb = residual(b);
            let bracket = previous.filter(|&(_, fa)| brackets(fa, fb));
            previous = Some((b, fb));
            let Some(x0) =
                bracket.and_then(|(a, fa)| brent(Bracket { a, fa, b, fb }, S_TOLERANCE, residual))
            else {
                continue;
            };
            let pose = self.slack_pose(x0);
            let admissible = pose.tf >= 0.0 && (0.0..=limit).contains(&pose.activation);
            let nearer = best
                .as_ref()
                .is_none_or(|(b, _)| (x0 - x_ref).abs() < (b.x0 - x_ref).abs());
            if admissible
                && nearer
                && let Some(eq) = self.slack_equilibrium(&pose)
            {
                best = Some((pose, eq));
            }
        }
        let (pose, eq) = best?;
        Some(self.solved(eq, pose.activation))
    }

    /// Keeps a solution found outside the searches as the sample's solution at
    /// its activation, first in the memo (the loaded search may have tried
    /// that activation).
    pub fn keep(&self, solution: SampleSolution) {
        lock(&self.solved).insert(0, (solution.activation, solution));
    }

    /// Whether the scenario lets this knee's extensors go slack.
    pub fn extensors_may_go_slack(&self) -> bool {
        self.geometry.model.params.extensors_may_go_slack
    }

    fn slack_equilibrium(&self, pose: &SlackPose) -> Option<Equilibrium> {
        let g = &self.geometry;
        let p = &g.model.params;
        let a = pose.activation;
        let (ligament_forces, ligament_tensions) = self.ligament_forces(pose.origin);
        let hamstrings = g.hamstrings(pose.origin);
        let contact = g.contact_point(pose.origin);
        let hamstring_forces = hamstrings.unit_forces.map(|f| a * f);
        let (tibia_force, tibia_moment) = self.tibia_imbalance(
            contact,
            pose.tf,
            Vec2::zeros(),
            &ligament_forces,
            hamstring_forces,
        );
        let scale = 1f64.max(g.loads.force.norm()).max(pose.tf.abs());
        Some(Equilibrium {
            x0: pose.x0,
            y0: pose.origin.y,
            att: p.x_ref - pose.x0,
            hamstring_force: a * g.model.hamstring_total_mif,
            hamstring_forces,
            hamstring_paths: hamstrings.paths,
            hamstring_line: hamstrings.force.normalize(),
            quadriceps_force: 0.0,
            quadriceps_activation: 0.0,
            tendon_tension: 0.0,
            tf_contact_force: pose.tf,
            tf_contact_point: contact,
            pf_contact_force: 0.0,
            patella: self.unloaded_patella(pose.origin)?,
            ligament_forces,
            ligament_tensions,
            // The patella carries nothing: its three equations hold exactly.
            residuals: [
                tibia_force.x / scale,
                tibia_force.y / scale,
                tibia_moment / (scale * MOMENT_LEVER_MM),
                0.0,
                0.0,
                0.0,
            ],
            extensors_slack: true,
        })
    }

    /// Where the unloaded patella is drawn: where its balance would put it
    /// under a vanishing pull, or else against the groove at mid-face.
    fn unloaded_patella(&self, origin: Vec2) -> Option<PatellaState> {
        let problem = self.geometry.patella_problem(origin);
        problem
            .solve(None)
            .map(|(state, _)| state)
            .or_else(|| problem.state(0.5 * problem.height))
    }
}

#[cfg(test)]
mod tests {
    use crate::ligament::LigamentSet;
    use crate::scenario::Scenario;
    use crate::solver::SampleProblem;
    use crate::study::{MIN_ACTIVATION_LIMIT, minimum_activations};

    /// `physiological` at a sample of late swing, its knee at `angle`.
    fn late_swing(scenario: &Scenario, sample: usize, angle: f64) -> crate::loads::KneeLoads {
        let mut loads = scenario.loads()[sample];
        loads.flexion_deg = angle;
        loads.flexion_rad = angle.to_radians();
        loads
    }

    #[test]
    fn the_slack_extensors_balance_the_tibia_with_the_hamstrings_alone() {
        let scenario = Scenario::open("physiological").unwrap();
        // Winter's 97.1% lowered by 3°: the loaded branch has no minimum there.
        let loads = late_swing(&scenario, 67, -6.0);
        let problem = SampleProblem::new(&scenario.model, loads, LigamentSet::EMPTY);
        let minimum = minimum_activations(std::slice::from_ref(&problem))[0];
        let mut published = scenario.model.clone();
        published.params.extensors_may_go_slack = false;
        let loaded = SampleProblem::new(&published, loads, LigamentSet::EMPTY);
        assert_eq!(minimum_activations(std::slice::from_ref(&loaded))[0], None);
        let slack = problem.slack_extensors(MIN_ACTIVATION_LIMIT).unwrap();
        let eq = slack.equilibrium.unwrap();
        assert!(eq.extensors_slack);
        assert_eq!(
            (eq.tendon_tension, eq.quadriceps_force, eq.pf_contact_force),
            (0.0, 0.0, 0.0)
        );
        assert!(eq.tf_contact_force > 0.0);
        assert!((0.0..=MIN_ACTIVATION_LIMIT).contains(&slack.activation));
        assert!(eq.residual() < 1e-9, "{:?}", eq.residuals);
        // It is the minimum, and solving at it gives it again.
        assert_eq!(minimum, Some(slack.activation));
        assert_eq!(problem.solve(slack.activation, Default::default()), slack);
    }

    #[test]
    fn where_the_tendon_binds_the_loaded_minimum_is_the_slack_one() {
        let scenario = Scenario::open("physiological").unwrap();
        // 88.4% of Winter's stride, as it is: the minimum leaves the tendon 0.003 N.
        let loads = scenario.loads()[61];
        let problem = SampleProblem::new(&scenario.model, loads, LigamentSet::EMPTY);
        let loaded = minimum_activations(std::slice::from_ref(&problem))[0].unwrap();
        let eq = problem
            .solve(loaded, Default::default())
            .equilibrium
            .unwrap();
        assert!(
            !eq.extensors_slack && eq.tendon_tension < 0.01,
            "{}",
            eq.tendon_tension
        );
        let fresh = SampleProblem::new(&scenario.model, loads, LigamentSet::EMPTY);
        let slack = fresh.slack_extensors(MIN_ACTIVATION_LIMIT).unwrap();
        assert!(
            (slack.activation - loaded).abs() < 1e-5,
            "{} against {loaded}",
            slack.activation
        );
        let at = slack.equilibrium.unwrap();
        assert!(
            (at.x0 - eq.x0).abs() < 1e-3 && (at.tf_contact_force - eq.tf_contact_force).abs() < 0.1
        );
    }
}
