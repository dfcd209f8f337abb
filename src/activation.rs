//! The normal hamstring activation over the gait cycle (docs/model.md §6).

/// `a_H(t) = A0 · exp(−((t − t0)/w)²)`, t in % of the cycle.
///
/// Two decisions (docs/model.md §6): the exponent carries a minus sign (A0 is the
/// peak, as the published text defines it), and `periodic` measures `t − t0`
/// around the cycle, `d = min(|t − t0|, 100 − |t − t0|)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalActivation {
    /// A0, the peak activation (fraction of MIF).
    pub peak: f64,
    /// t0, where the peak occurs (% of cycle).
    pub peak_pct: f64,
    /// w, the width (% of cycle).
    pub width_pct: f64,
    pub periodic: bool,
}

impl NormalActivation {
    pub fn at(&self, pct: f64) -> f64 {
        let mut d = (pct - self.peak_pct).abs();
        if self.periodic {
            d = d.rem_euclid(100.0);
            d = d.min(100.0 - d);
        }
        let z = d / self.width_pct;
        self.peak * (-z * z).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const PUBLISHED: NormalActivation = NormalActivation {
        peak: 0.6,
        peak_pct: 96.0,
        width_pct: 100.0,
        periodic: false,
    };

    #[test]
    fn published_curve_is_nearly_flat() {
        // docs/model.md §6: 0.24 at 0 %, 0.49 at 50 %.
        assert_relative_eq!(PUBLISHED.at(0.0), 0.6 * (-0.9216f64).exp(), epsilon = 1e-15);
        assert!((PUBLISHED.at(0.0) - 0.24).abs() < 0.005);
        assert!((PUBLISHED.at(50.0) - 0.49).abs() < 0.005);
        assert_relative_eq!(PUBLISHED.at(96.0), 0.6);
    }

    #[test]
    fn periodic_wraps_around_the_cycle() {
        let a = NormalActivation {
            periodic: true,
            width_pct: 10.0,
            ..PUBLISHED
        };
        // 0 % is 4 % from the peak at 96 % when measured around the cycle.
        assert_relative_eq!(a.at(0.0), a.at(92.0), epsilon = 1e-15);
        assert_relative_eq!(a.at(0.0), 0.6 * (-0.16f64).exp(), epsilon = 1e-15);
    }
}
