//! One-dimensional root finding on a bracket, with the tolerances the solver
//! needs (Brent's method from the `roots` crate).

/// Converges when the bracket is narrower than `x_tol` or the value is exactly 0.
struct Tolerance {
    x_tol: f64,
    max_iter: usize,
}

impl roots::Convergency<f64> for Tolerance {
    fn is_root_found(&mut self, y: f64) -> bool {
        y == 0.0
    }

    fn is_converged(&mut self, a: f64, b: f64) -> bool {
        (a - b).abs() <= self.x_tol
    }

    fn is_iteration_limit_reached(&mut self, iter: usize) -> bool {
        iter >= self.max_iter
    }
}

/// A root of `f` in `[a, b]`, whose end values must differ in sign, to within
/// `x_tol`. `None` when `f` is undefined (NaN) somewhere on the way or the
/// search fails to converge.
pub fn brent(a: f64, b: f64, x_tol: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    let mut tolerance = Tolerance {
        x_tol,
        max_iter: 100,
    };
    roots::find_root_brent(a, b, f, &mut tolerance)
        .ok()
        .filter(|x| x.is_finite())
}

/// Whether `fa` and `fb` bracket a root (differ in sign, or one is exactly 0).
#[inline]
pub fn brackets(fa: f64, fb: f64) -> bool {
    (fa <= 0.0 && fb >= 0.0) || (fa >= 0.0 && fb <= 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_bracketed_root() {
        let r = brent(0.0, 3.0, 1e-13, |x| x * x - 2.0).unwrap();
        assert!((r - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn no_bracket_no_root() {
        assert!(brent(2.0, 3.0, 1e-13, |x| x * x - 2.0).is_none());
    }

    #[test]
    fn brackets_includes_exact_zeros() {
        assert!(brackets(-1.0, 2.0) && brackets(0.0, 2.0) && !brackets(1.0, 2.0));
        assert!(!brackets(f64::NAN, 1.0));
    }
}
