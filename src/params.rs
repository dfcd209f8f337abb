//! The knee model's parameters (docs/model.md §9), in solver units (mm, N, rad,
//! kg), and the derived quantities every sample needs (zero-load lengths, the
//! reference pose).

use crate::geometry::{CondyleTangency, Ellipse, Plateau, Vec2};
use crate::ligament::{Ligament, LigamentLaw};

/// A circle in a body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    pub centre: Vec2,
    pub radius: f64,
}

/// One ligament bundle as a scenario gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LigamentParams {
    /// Femoral insertion in F (mm).
    pub femoral: Vec2,
    /// Tibial insertion in T (mm).
    pub tibial: Vec2,
    /// Linear stiffness `k_l` (N/mm).
    pub k_linear: f64,
    /// Toe-region coefficient `k_q` (N/mm²); `None` for the continuous value.
    pub k_quadratic: Option<f64>,
    /// Strain at the reference pose, `ε_ref`.
    pub reference_strain: f64,
}

/// A hamstring unit: tibial insertion in T, origin in F.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HamstringUnit {
    pub mif: f64,
    pub insertion: Vec2,
    pub origin: Vec2,
}

/// A quadriceps unit: origin in F (it pulls the patella's base).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadricepsUnit {
    pub mif: f64,
    pub origin: Vec2,
}

/// The shank segment's inertia and where P sits on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShankParams {
    pub mass_kg: f64,
    /// Moment of inertia about the centre of mass (kg·m²).
    pub inertia_kg_m2: f64,
    /// Distance from the knee joint centre distally to P along the shank line (mm).
    pub knee_to_p_mm: f64,
}

/// The gastrocnemius (docs/model.md §4.1), an extension of the published
/// model: it pulls the calcaneus toward a via point behind the femoral
/// condyles, carrying a share of the plantarflexor ankle moment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GastrocnemiusParams {
    /// Its share `s` of the plantarflexor moment at the ankle (a fraction).
    pub share: f64,
    /// The via point `q_F` in F (mm).
    pub via_point: Vec2,
    /// `d_c` (mm): the calcaneal insertion's distance from the heel marker
    /// toward the ankle marker.
    pub calcaneus_mm: f64,
}

impl GastrocnemiusParams {
    /// The defaults of docs/model.md §4.1: the share of the gastrocnemius in
    /// the triceps surae's maximal isometric force in the gait2392 OpenSim
    /// model (2241 of 5790 N), a via point behind the condyles and the
    /// insertion 25 mm from the heel marker.
    pub const DEFAULT: Self = Self {
        share: 0.39,
        via_point: Vec2::new(-28.0, 5.0),
        calcaneus_mm: 25.0,
    };
}

/// Every parameter of the knee model (docs/model.md §9).
#[derive(Debug, Clone, PartialEq)]
pub struct KneeParams {
    pub slope_rad: f64,
    /// `X_ref` (mm): ATT = X_ref − X0.
    pub x_ref: f64,
    pub condyle: Ellipse,
    pub groove: Circle,
    pub patella_height: f64,
    pub patella_thickness: f64,
    /// Whether the patella's base corner may bear on the groove where the
    /// contact runs off the face (docs/model.md §2.1); `false` in the
    /// published model.
    pub patella_extended_contact: bool,
    /// Whether the extensor mechanism may go slack, the hamstrings then
    /// balancing the tibia (docs/model.md §5.5); `false` in the published
    /// model.
    pub extensors_may_go_slack: bool,
    pub tendon_length: f64,
    /// Tibial tuberosity in T (mm).
    pub tuberosity: Vec2,
    /// Long head, short head.
    pub hamstrings: [HamstringUnit; 2],
    pub action_circle: Circle,
    /// Vasti, rectus femoris.
    pub quadriceps: [QuadricepsUnit; 2],
    pub shank: ShankParams,
    /// Linear-threshold strain `ε_l`.
    pub linear_strain: f64,
    /// Indexed by [`Ligament::index`].
    pub ligaments: [LigamentParams; 7],
    /// `None` for the published model, without a gastrocnemius.
    pub gastrocnemius: Option<GastrocnemiusParams>,
}

/// Parameters that describe no knee the model can stand.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    #[error("the {ligament} insertions coincide at the reference pose (zero length)")]
    ZeroLengthLigament { ligament: &'static str },
    #[error("the reference pose has no condyle tangency (non-finite Y0)")]
    NoReferencePose,
}

/// The parameters with everything derived that does not change from sample to
/// sample.
#[derive(Debug, Clone, PartialEq)]
pub struct KneeModel {
    pub params: KneeParams,
    pub plateau: Plateau,
    /// `Y0` at the reference pose (α = 0, X0 = X_ref).
    pub y0_ref: f64,
    /// The resolved law of each ligament, indexed by [`Ligament::index`].
    pub laws: [LigamentLaw; 7],
    /// `w_k = MIF_k / Σ MIF` for the quadriceps units.
    pub quadriceps_weights: [f64; 2],
    pub quadriceps_total_mif: f64,
    pub hamstring_total_mif: f64,
}

impl KneeModel {
    pub fn new(params: KneeParams) -> Result<Self, ModelError> {
        let plateau = Plateau::new(params.slope_rad);
        let reference = CondyleTangency::new(&params.condyle, &plateau, 0.0);
        let y0_ref = reference.y0(params.x_ref);
        if !y0_ref.is_finite() {
            return Err(ModelError::NoReferencePose);
        }
        let femur_ref = Vec2::new(params.x_ref, y0_ref);
        let mut laws = [LigamentLaw {
            zero_load_length: 0.0,
            k_linear: 0.0,
            k_quadratic: 0.0,
            linear_strain: params.linear_strain,
        }; 7];
        for lig in Ligament::ALL {
            let p = &params.ligaments[lig.index()];
            // At α = 0 the femoral frame is only translated.
            let reference_length = (femur_ref + p.femoral - p.tibial).norm();
            if reference_length.is_nan() || reference_length <= 0.0 {
                return Err(ModelError::ZeroLengthLigament {
                    ligament: lig.label(),
                });
            }
            let l0 = reference_length / (1.0 + p.reference_strain);
            laws[lig.index()] = LigamentLaw {
                zero_load_length: l0,
                k_linear: p.k_linear,
                k_quadratic: p.k_quadratic.unwrap_or_else(|| {
                    LigamentLaw::continuous_k_quadratic(p.k_linear, l0, params.linear_strain)
                }),
                linear_strain: params.linear_strain,
            };
        }
        let quadriceps_total_mif: f64 = params.quadriceps.iter().map(|q| q.mif).sum();
        let quadriceps_weights = params.quadriceps.map(|q| q.mif / quadriceps_total_mif);
        let hamstring_total_mif = params.hamstrings.iter().map(|h| h.mif).sum();
        Ok(Self {
            params,
            plateau,
            y0_ref,
            laws,
            quadriceps_weights,
            quadriceps_total_mif,
            hamstring_total_mif,
        })
    }

    /// The search range of X0 (docs/model.md §5).
    pub fn x0_range(&self) -> (f64, f64) {
        (self.params.x_ref - 45.0, self.params.x_ref + 15.0)
    }
}
