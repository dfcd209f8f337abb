//! The knee at a solved pose, as lines to draw: the bones' outlines, the
//! patella, the ligaments with their tensions and the muscle and contact
//! forces as arrows, all in the tibial frame T (mm; docs/model.md §1–§3).
//! A view only maps these to its cells.

use crate::geometry::{Rotation, Vec2};
use crate::ligament::{Ligament, LigamentSet};
use crate::params::KneeModel;
use crate::solver::Equilibrium;

/// How far the drawn femoral shaft rises above the condyle's centre (mm).
const FEMUR_SHAFT_MM: f64 = 110.0;
/// How far the drawn tibial shaft reaches below P (mm).
const TIBIA_SHAFT_MM: f64 = 70.0;
/// Half the plateau's drawn width (mm).
const PLATEAU_HALF_WIDTH_MM: f64 = 38.0;
/// Points on the drawn condyle outline.
const CONDYLE_POINTS: usize = 48;

/// A straight line between two points of T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub from: Vec2,
    pub to: Vec2,
}

/// A ligament bundle as drawn: its insertions and its tension (0 when slack).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LigamentLine {
    pub ligament: Ligament,
    pub segment: Segment,
    pub tension: f64,
}

/// A force that acts on the tibia or the patella.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceKind {
    /// The quadriceps' pull on the patella's base.
    Quadriceps,
    /// The hamstrings' resultant pull on the tibia.
    Hamstrings,
    /// The femur's push on the tibial plateau.
    TfContact,
    /// The femur's push on the patella.
    PfContact,
}

impl ForceKind {
    pub const ALL: [ForceKind; 4] = [
        ForceKind::Quadriceps,
        ForceKind::Hamstrings,
        ForceKind::TfContact,
        ForceKind::PfContact,
    ];

    pub fn label(self) -> &'static str {
        match self {
            ForceKind::Quadriceps => "quadriceps",
            ForceKind::Hamstrings => "hamstrings",
            ForceKind::TfContact => "TF contact",
            ForceKind::PfContact => "PF contact",
        }
    }
}

/// A force as an arrow: where it acts, its unit direction and its size (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arrow {
    pub force: ForceKind,
    pub at: Vec2,
    pub direction: Vec2,
    pub magnitude: f64,
}

/// The knee at one solved sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Schematic {
    /// The femoral condyle's outline (closed: the last point is the first).
    pub condyle: Vec<Vec2>,
    /// The femoral shaft's anterior and posterior edges, rising from the
    /// condyle along the femur's axis.
    pub femur_shaft: [Segment; 2],
    /// The trochlear groove: centre and radius.
    pub groove: (Vec2, f64),
    /// The tibial plateau, from its posterior to its anterior end.
    pub plateau: Segment,
    /// The tibial shaft's posterior and anterior edges, down from the plateau.
    pub tibia_shaft: [Segment; 2],
    /// The patella's corners: apex, the posterior face's ends, base.
    pub patella: [Vec2; 4],
    /// The patellar tendon, tuberosity to apex, and its tension (N).
    pub tendon: Segment,
    pub tendon_tension: f64,
    /// Every intact ligament bundle.
    pub ligaments: Vec<LigamentLine>,
    pub arrows: Vec<Arrow>,
    /// Where to write each bone's name.
    pub femur_label: Vec2,
    pub tibia_label: Vec2,
    pub patella_label: Vec2,
    /// The anterior direction (+x of T).
    pub anterior: Vec2,
}

impl Schematic {
    /// The most loaded intact ligament and its tension, if any is loaded.
    pub fn most_loaded(&self) -> Option<&LigamentLine> {
        self.ligaments
            .iter()
            .filter(|l| l.tension > 0.0)
            .max_by(|a, b| a.tension.total_cmp(&b.tension))
    }

    /// Every point drawn, for choosing a view's bounds.
    pub fn points(&self) -> impl Iterator<Item = Vec2> + '_ {
        let segments = self
            .femur_shaft
            .iter()
            .chain(&self.tibia_shaft)
            .chain([&self.plateau, &self.tendon])
            .chain(self.ligaments.iter().map(|l| &l.segment))
            .flat_map(|s| [s.from, s.to]);
        self.condyle
            .iter()
            .copied()
            .chain(self.patella)
            .chain(segments)
    }
}

/// The knee of `model` with `cut` removed, at flexion `flexion_rad` and the
/// solved equilibrium `eq`.
pub fn schematic(
    model: &KneeModel,
    cut: LigamentSet,
    flexion_rad: f64,
    eq: &Equilibrium,
) -> Schematic {
    let p = &model.params;
    let femur = Rotation::new(flexion_rad);
    let origin = Vec2::new(eq.x0, eq.y0);
    let to_t = |q: Vec2| femur.apply(q) + origin;

    // The condyle's outline, and the shaft rising from its anterior and
    // posterior extremes along the femur's axis (v in F).
    let tilt = Rotation::new(flexion_rad + p.condyle.tilt_rad);
    let centre = to_t(p.condyle.centre);
    let condyle: Vec<Vec2> = (0..=CONDYLE_POINTS)
        .map(|k| {
            let th = k as f64 / CONDYLE_POINTS as f64 * std::f64::consts::TAU;
            centre + tilt.apply(Vec2::new(p.condyle.a * th.cos(), p.condyle.b * th.sin()))
        })
        .collect();
    let half_width = 0.7 * p.condyle.b.min(p.condyle.a);
    let shaft_edge = |side: f64| {
        let foot = p.condyle.centre + Vec2::new(side * half_width, 0.0);
        Segment {
            from: to_t(foot),
            to: to_t(foot + Vec2::new(0.0, FEMUR_SHAFT_MM)),
        }
    };

    // The plateau through P along t = (cos β, sin β), and the tibial shaft
    // below it.
    let n = model.plateau.normal;
    let along = Vec2::new(n.y, -n.x);
    let plateau = Segment {
        from: -PLATEAU_HALF_WIDTH_MM * along,
        to: PLATEAU_HALF_WIDTH_MM * along,
    };
    let tibia_edge = |end: Vec2, x: f64| Segment {
        from: end,
        to: Vec2::new(x, -TIBIA_SHAFT_MM),
    };
    let tibia_half_width = 0.55 * PLATEAU_HALF_WIDTH_MM;

    let pat = eq.patella;
    let face = pat.face_direction();
    let patella = [
        pat.apex,
        pat.apex + p.patella_thickness * pat.face_normal,
        pat.apex + p.patella_thickness * pat.face_normal + p.patella_height * face,
        pat.apex + p.patella_height * face,
    ];

    let ligaments = Ligament::ALL
        .into_iter()
        .filter(|l| !cut.contains(*l))
        .map(|l| {
            let lp = &p.ligaments[l.index()];
            LigamentLine {
                ligament: l,
                segment: Segment {
                    from: to_t(lp.femoral),
                    to: lp.tibial,
                },
                tension: eq.ligament_tensions[l.index()],
            }
        })
        .collect();

    let unit = |v: Vec2| {
        let n = v.norm();
        if n > 0.0 { v / n } else { v }
    };
    let arrows = vec![
        Arrow {
            force: ForceKind::Quadriceps,
            at: pat.base,
            direction: unit(pat.quadriceps_dir),
            magnitude: eq.quadriceps_force,
        },
        Arrow {
            force: ForceKind::Hamstrings,
            at: p.hamstrings[0].insertion,
            direction: unit(eq.hamstring_line),
            magnitude: eq.hamstring_force,
        },
        // The contacts push: the femur on the plateau along −n, the femur on
        // the patella along −e_p (docs/model.md §5).
        Arrow {
            force: ForceKind::TfContact,
            at: eq.tf_contact_point,
            direction: -model.plateau.normal,
            magnitude: eq.tf_contact_force,
        },
        Arrow {
            force: ForceKind::PfContact,
            at: pat.contact,
            direction: -pat.contact_normal,
            magnitude: eq.pf_contact_force,
        },
    ];

    Schematic {
        condyle,
        femur_shaft: [shaft_edge(1.0), shaft_edge(-1.0)],
        groove: (to_t(p.groove.centre), p.groove.radius),
        plateau,
        tibia_shaft: [
            tibia_edge(plateau.from, -tibia_half_width),
            tibia_edge(plateau.to, tibia_half_width),
        ],
        patella,
        tendon: Segment {
            from: p.tuberosity,
            to: pat.apex,
        },
        tendon_tension: eq.tendon_tension,
        ligaments,
        arrows,
        femur_label: to_t(p.condyle.centre + Vec2::new(0.0, 0.28 * FEMUR_SHAFT_MM)),
        tibia_label: Vec2::new(0.0, -0.6 * TIBIA_SHAFT_MM),
        patella_label: 0.25 * patella.iter().sum::<Vec2>(),
        anterior: Vec2::new(1.0, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    #[test]
    fn the_knee_is_drawn_where_it_was_solved() {
        let scenario = Scenario::embedded();
        let study = scenario.run_study();
        let healthy = &study.conditions[0];
        let s = healthy.samples[20];
        let eq = s.equilibrium.unwrap();
        let k = schematic(
            &scenario.model,
            healthy.cut,
            s.flexion_deg.to_radians(),
            &eq,
        );
        // The condyle touches the plateau at the TF contact point: the outline
        // passes within a few tenths of a millimetre of it.
        let nearest = k
            .condyle
            .iter()
            .map(|q| (q - eq.tf_contact_point).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 3.0, "{nearest}");
        // The tendon runs from the tuberosity to the patella's apex.
        assert_eq!(k.tendon.to, k.patella[0]);
        assert_eq!(k.ligaments.len(), 7);
        let acld = schematic(&scenario.model, LigamentSet::ACL, 0.3, &eq);
        assert_eq!(acld.ligaments.len(), 5, "cut ligaments are not drawn");
        for a in &k.arrows {
            assert!((a.direction.norm() - 1.0).abs() < 1e-9, "{:?}", a.force);
            assert!(a.magnitude >= 0.0);
        }
        // The femur rises above the tibia.
        assert!(k.femur_shaft[0].to.y > 60.0 && k.tibia_shaft[0].to.y < -60.0);
    }
}
