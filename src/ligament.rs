//! The ligaments and their force law (docs/model.md §3).

use serde::Serialize;

/// The seven ligament bundles of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Ligament {
    Aacl,
    Pacl,
    Apcl,
    Ppcl,
    Mcl,
    Lcl,
    Capsule,
}

impl Ligament {
    pub const ALL: [Ligament; 7] = [
        Ligament::Aacl,
        Ligament::Pacl,
        Ligament::Apcl,
        Ligament::Ppcl,
        Ligament::Mcl,
        Ligament::Lcl,
        Ligament::Capsule,
    ];

    /// The key used in scenario files and output column names.
    pub fn key(self) -> &'static str {
        match self {
            Ligament::Aacl => "aacl",
            Ligament::Pacl => "pacl",
            Ligament::Apcl => "apcl",
            Ligament::Ppcl => "ppcl",
            Ligament::Mcl => "mcl",
            Ligament::Lcl => "lcl",
            Ligament::Capsule => "capsule",
        }
    }

    /// The name a reader knows it by.
    pub fn label(self) -> &'static str {
        match self {
            Ligament::Aacl => "aACL",
            Ligament::Pacl => "pACL",
            Ligament::Apcl => "aPCL",
            Ligament::Ppcl => "pPCL",
            Ligament::Mcl => "MCL",
            Ligament::Lcl => "LCL",
            Ligament::Capsule => "medial capsule",
        }
    }

    /// The name where room is scarce (a plot's legend, a narrow readout).
    pub fn short_label(self) -> &'static str {
        match self {
            Ligament::Capsule => "capsule",
            other => other.label(),
        }
    }

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn from_key(key: &str) -> Option<Ligament> {
        Ligament::ALL.into_iter().find(|l| l.key() == key)
    }
}

/// A set of ligaments (for example the ones cut in a knee).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct LigamentSet(u8);

impl LigamentSet {
    pub const EMPTY: LigamentSet = LigamentSet(0);
    /// Both ACL bundles: what the ACL-deficient knee lacks.
    pub const ACL: LigamentSet =
        LigamentSet((1 << Ligament::Aacl as u8) | (1 << Ligament::Pacl as u8));

    pub fn contains(self, l: Ligament) -> bool {
        self.0 & (1 << l as u8) != 0
    }

    pub fn with(self, l: Ligament) -> Self {
        LigamentSet(self.0 | (1 << l as u8))
    }

    pub fn union(self, other: LigamentSet) -> Self {
        LigamentSet(self.0 | other.0)
    }

    /// The ligaments of `self` that `other` does not hold.
    pub fn difference(self, other: LigamentSet) -> Self {
        LigamentSet(self.0 & !other.0)
    }

    pub fn iter(self) -> impl Iterator<Item = Ligament> {
        Ligament::ALL.into_iter().filter(move |l| self.contains(*l))
    }
}

impl FromIterator<Ligament> for LigamentSet {
    fn from_iter<I: IntoIterator<Item = Ligament>>(iter: I) -> Self {
        iter.into_iter().fold(LigamentSet::EMPTY, LigamentSet::with)
    }
}

/// The piecewise ligament law with its zero-load length resolved: zero when
/// slack, quadratic (toe region) up to `2 ε_l`, linear above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LigamentLaw {
    /// Zero-load length `L0` (mm).
    pub zero_load_length: f64,
    /// Linear stiffness `k_l` (N/mm).
    pub k_linear: f64,
    /// Toe-region coefficient `k_q` (N/mm²).
    pub k_quadratic: f64,
    /// Linear-threshold strain `ε_l`.
    pub linear_strain: f64,
}

impl LigamentLaw {
    /// `k_q = k_l / (4 ε_l L0)`: the value that makes the law and its slope
    /// continuous at `ε = 2 ε_l` (docs/model.md §3, a decision).
    pub fn continuous_k_quadratic(k_linear: f64, zero_load_length: f64, linear_strain: f64) -> f64 {
        k_linear / (4.0 * linear_strain * zero_load_length)
    }

    /// A squared length below which the law certainly gives no tension: its
    /// square root, correctly rounded, is below `L0` (the margin of 1e-9 dwarfs
    /// the few ulps of rounding in `L0²`), so a solver may skip the square root
    /// of a ligament that slack and get what the law gives, exactly. Zero, which
    /// no squared length is below, for an `L0` too small for `L0²` to be a
    /// normal number.
    pub fn slack_below_squared(&self) -> f64 {
        let l0 = self.zero_load_length;
        if l0 >= 1e-100 {
            l0 * l0 * (1.0 - 1e-9)
        } else {
            0.0
        }
    }

    /// Tension (N) at length `length` (mm).
    #[inline]
    pub fn force(&self, length: f64) -> f64 {
        let l0 = self.zero_load_length;
        let stretch = length - l0;
        if stretch <= 0.0 {
            0.0
        } else if stretch <= 2.0 * self.linear_strain * l0 {
            self.k_quadratic * stretch * stretch
        } else {
            self.k_linear * (length - (1.0 + self.linear_strain) * l0)
        }
    }

    /// The jump of the law at `ε = 2 ε_l` (N): zero for a continuous law.
    pub fn jump_at_threshold(&self) -> f64 {
        let stretch = 2.0 * self.linear_strain * self.zero_load_length;
        let quadratic = self.k_quadratic * stretch * stretch;
        let linear = self.k_linear * self.linear_strain * self.zero_load_length;
        linear - quadratic
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn law() -> LigamentLaw {
        let l0 = 30.0;
        LigamentLaw {
            zero_load_length: l0,
            k_linear: 83.15,
            k_quadratic: LigamentLaw::continuous_k_quadratic(83.15, l0, 0.03),
            linear_strain: 0.03,
        }
    }

    #[test]
    fn slack_carries_nothing() {
        let l = law();
        assert_eq!(l.force(20.0), 0.0);
        assert_eq!(l.force(30.0), 0.0);
    }

    #[test]
    fn toe_region_is_quadratic() {
        let l = law();
        // ε = 0.02: stretch 0.6 mm.
        assert_relative_eq!(l.force(30.6), l.k_quadratic * 0.36, epsilon = 1e-12);
        // Doubling the stretch quadruples the force.
        assert_relative_eq!(l.force(30.8) / l.force(30.4), 4.0, epsilon = 1e-12);
    }

    #[test]
    fn linear_region_above_twice_threshold() {
        let l = law();
        // ε = 0.1: F = k_l (L − 1.03 L0) = 83.15 × (33 − 30.9).
        assert_relative_eq!(l.force(33.0), 83.15 * 2.1, epsilon = 1e-9);
        assert_relative_eq!(l.force(34.0) - l.force(33.0), 83.15, epsilon = 1e-9);
    }

    #[test]
    fn continuous_law_and_slope_at_threshold() {
        let l = law();
        let at = 30.0 * 1.06;
        let h = 1e-7;
        assert_relative_eq!(l.force(at - h), l.force(at + h), epsilon = 1e-4);
        let slope_below = (l.force(at - h) - l.force(at - 2.0 * h)) / h;
        let slope_above = (l.force(at + 2.0 * h) - l.force(at + h)) / h;
        assert_relative_eq!(slope_below, slope_above, epsilon = 1e-4);
        assert_relative_eq!(l.jump_at_threshold(), 0.0, epsilon = 1e-9);
        // And continuous at zero strain.
        assert!(l.force(30.0 + 1e-9) < 1e-12);
    }

    #[test]
    fn slack_below_the_squared_threshold() {
        for l0 in [1e-3, 0.7, 30.0, 31.4159, 1e6] {
            let l = LigamentLaw {
                zero_load_length: l0,
                ..law()
            };
            let t = l.slack_below_squared();
            assert_eq!(l.force(t.next_down().sqrt()), 0.0);
            assert_relative_eq!(t, l0 * l0, max_relative = 1e-8);
        }
        let tiny = LigamentLaw {
            zero_load_length: 1e-200,
            ..law()
        };
        assert_eq!(tiny.slack_below_squared(), 0.0);
    }

    #[test]
    fn explicit_quadratic_coefficient_can_jump() {
        let l = LigamentLaw {
            k_quadratic: 29.19,
            ..law()
        };
        assert!(l.jump_at_threshold().abs() > 1.0);
    }

    #[test]
    fn ligament_sets() {
        let acl = LigamentSet::ACL;
        assert!(acl.contains(Ligament::Aacl) && acl.contains(Ligament::Pacl));
        assert!(!acl.contains(Ligament::Mcl));
        let s: LigamentSet = [Ligament::Mcl, Ligament::Lcl].into_iter().collect();
        assert_eq!(
            s.iter().collect::<Vec<_>>(),
            vec![Ligament::Mcl, Ligament::Lcl]
        );
        assert_eq!(Ligament::from_key("capsule"), Some(Ligament::Capsule));
        assert_eq!(Ligament::from_key("acl"), None);
    }
}
