//! Plane geometry of the knee (docs/model.md §1–§3): rotations, ellipse support
//! functions, the condyle's tangency with the plateau, patella placement on a
//! circular groove and hamstring wrapping on the action circle.

use nalgebra::{Matrix2, Vector2};

/// A point or vector in the sagittal plane (mm unless stated otherwise).
pub type Vec2 = Vector2<f64>;

/// 2D cross product `a × b = a_x b_y − a_y b_x`.
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Splits `v` along two directions: the `(x, y)` with `x a + y b = v`, by
/// Cramer's rule in cross products, `x = (v × b)/(a × b)`, `y = (a × v)/(a × b)`.
/// Not finite when `a` and `b` are parallel.
#[inline]
pub fn decompose(v: Vec2, a: Vec2, b: Vec2) -> (f64, f64) {
    let det = cross(a, b);
    (cross(v, b) / det, cross(a, v) / det)
}

/// A counter-clockwise rotation, stored as its cosine and sine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    cos: f64,
    sin: f64,
}

impl Rotation {
    pub fn new(angle_rad: f64) -> Self {
        let (sin, cos) = angle_rad.sin_cos();
        Self { cos, sin }
    }

    #[inline]
    pub fn apply(&self, v: Vec2) -> Vec2 {
        Vec2::new(
            self.cos * v.x - self.sin * v.y,
            self.sin * v.x + self.cos * v.y,
        )
    }

    pub fn matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.cos, -self.sin, self.sin, self.cos)
    }
}

/// `R(90°)·v`.
#[inline]
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// An ellipse given in its body's frame (docs/model.md §1): centre, semi-axis `a`
/// along the body's first axis before tilt, semi-axis `b`, and the CCW tilt of the
/// `a` axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    pub centre: Vec2,
    pub a: f64,
    pub b: f64,
    pub tilt_rad: f64,
}

impl Ellipse {
    /// Shape matrix `S = Q diag(a², b²) Qᵀ` with `Q = R(body_angle + tilt)`.
    pub fn shape_matrix(&self, body_angle_rad: f64) -> Matrix2<f64> {
        let q = Rotation::new(body_angle_rad + self.tilt_rad).matrix();
        q * Matrix2::new(self.a * self.a, 0.0, 0.0, self.b * self.b) * q.transpose()
    }
}

/// Support distance `h(n) = √(nᵀ S n)` of an ellipse with shape matrix `S` along
/// the unit vector `n`, and the offset `−S n / h(n)` from its centre to its extreme
/// point along `−n`.
pub fn support(shape: &Matrix2<f64>, n: Vec2) -> (f64, Vec2) {
    let sn = shape * n;
    let h = n.dot(&sn).sqrt();
    (h, -sn / h)
}

/// The tibial plateau (docs/model.md §2): the line through P sloped `β`
/// posteriorly, with direction `t` and outward (proximal) normal `n`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plateau {
    pub slope_rad: f64,
    pub normal: Vec2,
}

impl Plateau {
    pub fn new(slope_rad: f64) -> Self {
        let (s, c) = slope_rad.sin_cos();
        Self {
            slope_rad,
            normal: Vec2::new(-s, c),
        }
    }
}

/// The condyle resting on the plateau at a flexion angle: everything about the
/// tangency that does not depend on X0 (docs/model.md §2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CondyleTangency {
    /// The condyle centre rotated into T, `c = R(α) c_F`.
    pub centre_rotated: Vec2,
    /// `h(n)`, the support distance along the plateau normal.
    pub support: f64,
    /// From the condyle centre to the contact point, `−S n / h(n)`.
    pub contact_offset: Vec2,
    /// The plateau's slope: `(sin β, cos β)`.
    slope_sin_cos: (f64, f64),
}

impl CondyleTangency {
    pub fn new(condyle: &Ellipse, plateau: &Plateau, flexion_rad: f64) -> Self {
        let centre_rotated = Rotation::new(flexion_rad).apply(condyle.centre);
        let (support, contact_offset) = support(&condyle.shape_matrix(flexion_rad), plateau.normal);
        Self {
            centre_rotated,
            support,
            contact_offset,
            slope_sin_cos: plateau.slope_rad.sin_cos(),
        }
    }

    /// `Y0 = (h(n) + sin β (X0 + c_x)) / cos β − c_y`: the femur height at which
    /// the condyle touches the plateau from above.
    pub fn y0(&self, x0: f64) -> f64 {
        let (s, c) = self.slope_sin_cos;
        (self.support + s * (x0 + self.centre_rotated.x)) / c - self.centre_rotated.y
    }

    /// The tibiofemoral contact point in T for the femur origin `(X0, Y0)`.
    pub fn contact_point(&self, femur_origin: Vec2) -> Vec2 {
        femur_origin + self.centre_rotated + self.contact_offset
    }
}

/// The patella's orientation when its posterior face touches a circular groove
/// (docs/model.md §2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatellaPlacement {
    /// Unit normal of the posterior face, pointing to the femur.
    pub face_normal: Vec2,
    /// Contact position on the posterior face, from the apex end along `e_l`.
    pub contact_s: f64,
}

/// Places the patella, given its apex vertex `A`, against a groove circle of
/// centre `groove_centre` and radius `radius`. `None` when the apex is too close
/// to the groove (`d < r + t_p`).
pub fn place_patella(
    apex: Vec2,
    groove_centre: Vec2,
    radius: f64,
    thickness: f64,
) -> Option<PatellaPlacement> {
    let to_centre = groove_centre - apex;
    let d = to_centre.norm();
    let k = radius + thickness;
    if d.is_nan() || d < k {
        return None;
    }
    let angle = to_centre.y.atan2(to_centre.x) + (k / d).acos();
    Some(PatellaPlacement {
        face_normal: Vec2::new(angle.cos(), angle.sin()),
        contact_s: (d * d - k * k).sqrt(),
    })
}

/// How a hamstring unit's line of action leaves its tibial insertion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HamstringPath {
    /// Straight from the insertion to the origin.
    Straight(Vec2),
    /// Along the posterior tangent to the action circle.
    Wrapped(Vec2),
    /// The insertion lies inside the action circle: a geometry error (the line
    /// of action is taken straight, and the sample is flagged).
    InsertionInsideCircle(Vec2),
}

impl HamstringPath {
    /// The unit direction of the pull on the tibia.
    pub fn direction(&self) -> Vec2 {
        match *self {
            Self::Straight(d) | Self::Wrapped(d) | Self::InsertionInsideCircle(d) => d,
        }
    }
}

/// The hamstring line of action at the tibia (docs/model.md §3): straight to the
/// origin unless that line passes anterior of the posterior tangent to the action
/// circle and the tangent point is nearer than the origin.
pub fn hamstring_path(
    insertion: Vec2,
    origin: Vec2,
    circle_centre: Vec2,
    radius: f64,
) -> HamstringPath {
    let straight = origin - insertion;
    let straight_len = straight.norm();
    let straight_dir = straight / straight_len;
    let v = circle_centre - insertion;
    let v_len = v.norm();
    if v_len <= radius {
        return HamstringPath::InsertionInsideCircle(straight_dir);
    }
    // R(+asin(r/|v|)) v̂, with the sine and cosine written out (no trigonometry).
    let tangent_len = (v_len * v_len - radius * radius).sqrt();
    let rotation = Rotation {
        cos: tangent_len / v_len,
        sin: radius / v_len,
    };
    let tangent = rotation.apply(v / v_len);
    if cross(tangent, straight_dir) < 0.0 && tangent_len < straight_len {
        HamstringPath::Wrapped(tangent)
    } else {
        HamstringPath::Straight(straight_dir)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn rotation_quarter_turn_is_perp() {
        let v = Vec2::new(3.0, 4.0);
        let r = Rotation::new(FRAC_PI_2).apply(v);
        assert_relative_eq!(r, perp(v), epsilon = 1e-12);
        assert_relative_eq!(cross(Vec2::x(), Vec2::y()), 1.0);
    }

    #[test]
    fn decompose_solves_the_two_by_two_system() {
        let (a, b) = (Vec2::new(-0.14, -0.99), Vec2::new(0.3, 0.95));
        let v = Vec2::new(120.0, -850.0);
        let (x, y) = decompose(v, a, b);
        let m = Matrix2::from_columns(&[a, b]);
        let expected = m.lu().solve(&v).unwrap();
        assert_relative_eq!(Vec2::new(x, y), expected, epsilon = 1e-9);
        assert_relative_eq!(x * a + y * b, v, epsilon = 1e-9);
        assert!(!decompose(v, a, 2.0 * a).0.is_finite());
    }

    #[test]
    fn circle_support_is_its_radius() {
        let circle = Ellipse {
            centre: Vec2::zeros(),
            a: 5.0,
            b: 5.0,
            tilt_rad: 0.3,
        };
        let (h, off) = support(&circle.shape_matrix(0.7), Vec2::new(0.6, 0.8));
        assert_relative_eq!(h, 5.0, epsilon = 1e-12);
        assert_relative_eq!(off, Vec2::new(-3.0, -4.0), epsilon = 1e-12);
    }

    /// Hand-computed: an axis-aligned ellipse a = 4 (along x), b = 2, centre
    /// (1, 3) in F, on a flat plateau (β = 0) at α = 0 rests with its lowest point
    /// at distance b below the centre, so Y0 = b − c_y = −1 and the contact point
    /// is (X0 + 1, 0).
    #[test]
    fn flat_plateau_tangency_by_hand() {
        let e = Ellipse {
            centre: Vec2::new(1.0, 3.0),
            a: 4.0,
            b: 2.0,
            tilt_rad: 0.0,
        };
        let t = CondyleTangency::new(&e, &Plateau::new(0.0), 0.0);
        assert_relative_eq!(t.y0(7.0), -1.0, epsilon = 1e-12);
        let c = t.contact_point(Vec2::new(7.0, t.y0(7.0)));
        assert_relative_eq!(c, Vec2::new(8.0, 0.0), epsilon = 1e-12);
    }

    /// Hand-computed: the same ellipse on a plateau sloped 30°. With
    /// n = (−sin β, cos β) = (−1/2, √3/2), h² = a² n_x² + b² n_y² = 4 + 3 = 7, the
    /// contact point is centre − S n/h = centre + (8, −2√3)/√7, and it lies on the
    /// plateau line (n · p = 0).
    #[test]
    fn sloped_plateau_tangency_by_hand() {
        let e = Ellipse {
            centre: Vec2::new(1.0, 3.0),
            a: 4.0,
            b: 2.0,
            tilt_rad: 0.0,
        };
        let plateau = Plateau::new(30f64.to_radians());
        let t = CondyleTangency::new(&e, &plateau, 0.0);
        assert_relative_eq!(t.support, 7f64.sqrt(), epsilon = 1e-12);
        let x0 = 2.0;
        let origin = Vec2::new(x0, t.y0(x0));
        // The centre is h above the line: n·(origin + c) = h.
        assert_relative_eq!(
            plateau.normal.dot(&(origin + e.centre)),
            7f64.sqrt(),
            epsilon = 1e-12
        );
        let contact = t.contact_point(origin);
        let expected = origin + e.centre + Vec2::new(8.0, -2.0 * 3f64.sqrt()) / 7f64.sqrt();
        assert_relative_eq!(contact, expected, epsilon = 1e-12);
        assert_relative_eq!(plateau.normal.dot(&contact), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn tangency_rotates_with_flexion() {
        // A tilted ellipse rotated by α has the same support as one with tilt + α.
        let e = Ellipse {
            centre: Vec2::new(5.6, -0.1),
            a: 28.5,
            b: 22.5,
            tilt_rad: -3.6f64.to_radians(),
        };
        let plateau = Plateau::new(8f64.to_radians());
        let alpha = 0.6;
        let t = CondyleTangency::new(&e, &plateau, alpha);
        let e2 = Ellipse {
            tilt_rad: e.tilt_rad + alpha,
            ..e
        };
        let t2 = CondyleTangency::new(&e2, &plateau, 0.0);
        assert_relative_eq!(t.support, t2.support, epsilon = 1e-12);
    }

    /// Hand-computed 3-4-5 case: groove radius 1, thickness 2, so k = 3; an apex
    /// 5 mm below the centre gives s = 4 and a face normal at atan2(1, 0) +
    /// acos(3/5) from +x.
    #[test]
    fn patella_placed_by_hand() {
        let p = place_patella(Vec2::new(0.0, -5.0), Vec2::zeros(), 1.0, 2.0).unwrap();
        assert_relative_eq!(p.contact_s, 4.0, epsilon = 1e-12);
        let angle = FRAC_PI_2 + (0.6f64).acos();
        assert_relative_eq!(
            p.face_normal,
            Vec2::new(angle.cos(), angle.sin()),
            epsilon = 1e-12
        );
        // The face is tangent: the contact point A + t_p e_p + s e_l is r from the centre
        // along −e_p.
        let e_l = Vec2::new(p.face_normal.y, -p.face_normal.x);
        let contact = Vec2::new(0.0, -5.0) + 2.0 * p.face_normal + 4.0 * e_l;
        assert_relative_eq!(contact, -1.0 * p.face_normal, epsilon = 1e-12);
    }

    #[test]
    fn patella_not_placed_when_apex_too_close() {
        assert!(place_patella(Vec2::new(0.0, -2.9), Vec2::zeros(), 1.0, 2.0).is_none());
        assert!(place_patella(Vec2::new(0.0, -3.0), Vec2::zeros(), 1.0, 2.0).is_some());
    }

    #[test]
    fn hamstring_wraps_when_straight_line_cuts_the_circle() {
        // The origin is anterior and proximal: the straight line would cut
        // through the circle, so the unit wraps on its posterior tangent.
        let insertion = Vec2::new(-4.0, -10.0);
        let origin = Vec2::new(6.0, 40.0);
        match hamstring_path(insertion, origin, Vec2::zeros(), 5.0) {
            HamstringPath::Wrapped(d) => {
                // The tangent line is at distance r from the centre.
                let dist = cross(d, Vec2::zeros() - insertion).abs();
                assert_relative_eq!(dist, 5.0, epsilon = 1e-12);
                // And it passes posterior of the centre: the centre lies clockwise
                // of (anterior to) the upward line.
                assert!(cross(d, -insertion) < 0.0);
                assert!(d.x < (origin - insertion).normalize().x);
            }
            other => panic!("expected wrapping, got {other:?}"),
        }
    }

    #[test]
    fn hamstring_straight_when_line_passes_behind() {
        let insertion = Vec2::new(-20.0, -10.0);
        let origin = Vec2::new(-30.0, 300.0);
        let path = hamstring_path(insertion, origin, Vec2::zeros(), 5.0);
        let expected = (origin - insertion).normalize();
        assert_eq!(path, HamstringPath::Straight(expected));
    }

    #[test]
    fn hamstring_straight_when_origin_nearer_than_tangent_point() {
        // The origin lies anterior of the tangent but closer than the tangent
        // point: the muscle never reaches the circle.
        let insertion = Vec2::new(-4.0, -30.0);
        let origin = Vec2::new(-3.0, -27.0);
        assert!(matches!(
            hamstring_path(insertion, origin, Vec2::zeros(), 5.0),
            HamstringPath::Straight(_)
        ));
    }

    #[test]
    fn hamstring_inside_circle_is_flagged() {
        let path = hamstring_path(
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 100.0),
            Vec2::zeros(),
            5.0,
        );
        assert!(matches!(path, HamstringPath::InsertionInsideCircle(_)));
    }
}
