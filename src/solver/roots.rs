//! One-dimensional root finding: Brent's method on a bracket, and the outward
//! search that finds a bracket near a warm start.
//!
//! Brent's method is written here rather than taken from a crate: the small
//! crates that offer it evaluate the function twice per iteration or cannot take
//! end values already known, and every evaluation here is an inner solve.

/// A bracket `[a, b]` with the function's values at its ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    pub a: f64,
    pub fa: f64,
    pub b: f64,
    pub fb: f64,
}

/// Whether `fa` and `fb` bracket a root (differ in sign, or one is exactly 0).
/// False when either is NaN.
#[inline]
pub fn brackets(fa: f64, fb: f64) -> bool {
    (fa <= 0.0 && fb >= 0.0) || (fa >= 0.0 && fb <= 0.0)
}

/// Brent's method (Brent 1973, *Algorithms for Minimization without
/// Derivatives*, ch. 4): inverse quadratic interpolation and secant steps,
/// safeguarded by bisection, on a bracket whose end values differ in sign. The
/// root is found to within `x_tol` (plus a few ulps). `None` when the ends do
/// not bracket a root or `f` is NaN on the way.
pub fn brent(bracket: Bracket, x_tol: f64, mut f: impl FnMut(f64) -> f64) -> Option<f64> {
    let Bracket {
        mut a,
        mut fa,
        mut b,
        mut fb,
    } = bracket;
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if !brackets(fa, fb) {
        return None;
    }
    // b is the best estimate, a the previous one, c the far end of the bracket.
    let (mut c, mut fc) = (a, fa);
    let mut step = b - a;
    let mut previous_step = step;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            (c, fc) = (a, fa);
            step = b - a;
            previous_step = step;
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (b, fb);
            (b, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * x_tol;
        let half = 0.5 * (c - b);
        if half.abs() <= tol || fb == 0.0 {
            return Some(b);
        }
        if previous_step.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                // Secant.
                (2.0 * half * s, 1.0 - s)
            } else {
                // Inverse quadratic interpolation.
                let qa = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * half * qa * (qa - r) - (b - a) * (r - 1.0)),
                    (qa - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            // Accept the interpolation only if it stays well inside the bracket
            // and shrinks faster than bisection would.
            if 2.0 * p < (3.0 * half * q - (tol * q).abs()).min((previous_step * q).abs()) {
                previous_step = step;
                step = p / q;
            } else {
                step = half;
                previous_step = half;
            }
        } else {
            step = half;
            previous_step = half;
        }
        (a, fa) = (b, fb);
        b += if step.abs() > tol {
            step
        } else {
            tol.copysign(half)
        };
        fb = f(b);
        if fb.is_nan() {
            return None;
        }
    }
    None
}

/// Steps outward from `start` (where `f` is `f_start`) by each of `steps` in
/// turn, to the right then to the left, staying within `[lo, hi]`, and returns
/// the first interval over which `f` changes sign: the bracket nearest the
/// start. Points where `f` is NaN break no bracket but are stepped over.
pub fn bracket_outward(
    start: f64,
    f_start: f64,
    lo: f64,
    hi: f64,
    steps: impl IntoIterator<Item = f64>,
    mut f: impl FnMut(f64) -> f64,
) -> Option<Bracket> {
    let mut right = (start, f_start);
    let mut left = (start, f_start);
    for step in steps {
        let xr = (start + step).min(hi);
        if xr > right.0 {
            let fr = f(xr);
            if brackets(right.1, fr) {
                return Some(Bracket {
                    a: right.0,
                    fa: right.1,
                    b: xr,
                    fb: fr,
                });
            }
            right = (xr, fr);
        }
        let xl = (start - step).max(lo);
        if xl < left.0 {
            let fl = f(xl);
            if brackets(fl, left.1) {
                return Some(Bracket {
                    a: xl,
                    fa: fl,
                    b: left.0,
                    fb: left.1,
                });
            }
            left = (xl, fl);
        }
        if right.0 >= hi && left.0 <= lo {
            break;
        }
    }
    None
}

/// Steps growing fourfold from `first` until they exceed `reach`.
pub fn geometric_steps(first: f64, reach: f64) -> impl Iterator<Item = f64> {
    std::iter::successors(Some(first), |s| Some(s * 4.0)).take_while(move |s| *s <= 4.0 * reach)
}

/// Every root of `f` found on a regular scan of `[lo, hi]` with `intervals`
/// intervals (1 to 64), each refined to `x_tol`, in increasing order.
pub fn scan_roots(
    lo: f64,
    hi: f64,
    intervals: usize,
    x_tol: f64,
    f: impl FnMut(f64) -> f64,
) -> Vec<f64> {
    LazyScan::new(lo, hi, intervals, f).all_roots(x_tol)
}

/// What a choice of "a root at or above `pivot` where there is one, else the
/// highest root" needs of [`scan_roots`] on the same scan: every root it finds
/// where its highest is at or above `pivot`, or lies within `2 x_tol` of its
/// interval's lower end; otherwise only that highest root (or none). It
/// evaluates some of the points the whole scan does and refines some of its
/// brackets, the same ones, so the roots are the same to the bit; what is saved
/// is the scan below the highest root where that root is below `pivot`
/// (docs/model.md §5.4, the inner root: the patella's contact below the apex).
pub fn scan_roots_or_highest(
    lo: f64,
    hi: f64,
    intervals: usize,
    x_tol: f64,
    pivot: f64,
    f: impl FnMut(f64) -> f64,
) -> Vec<f64> {
    let mut scan = LazyScan::new(lo, hi, intervals, f);
    // Interval `i` is [point(i − 1), point(i)], as in `scan_roots`; from the
    // top down, the first root found is the highest.
    let highest = (1..=intervals)
        .rev()
        .find_map(|i| scan.root(i, x_tol).map(|root| (i, root)));
    match highest {
        None => return Vec::new(),
        // A root this close to its interval's lower end could be dropped as
        // the lower interval's root again: that is left to the whole scan.
        // Brent's root lies in its bracket; the choice rests on it, so it is
        // checked.
        Some((i, root))
            if root < pivot && root - scan.point(i - 1) > 2.0 * x_tol && root <= scan.point(i) =>
        {
            return vec![root];
        }
        Some(_) => {}
    }
    scan.all_roots(x_tol)
}

/// The most intervals a [`LazyScan`] holds.
const MAX_SCAN_INTERVALS: usize = 64;

/// A regular scan whose points are evaluated, and whose brackets refined,
/// once each and only when asked for.
struct LazyScan<F> {
    lo: f64,
    hi: f64,
    intervals: usize,
    step: f64,
    values: [Option<f64>; MAX_SCAN_INTERVALS + 1],
    roots: [Option<Option<f64>>; MAX_SCAN_INTERVALS + 1],
    f: F,
}

impl<F: FnMut(f64) -> f64> LazyScan<F> {
    fn new(lo: f64, hi: f64, intervals: usize, f: F) -> Self {
        assert!(
            (1..=MAX_SCAN_INTERVALS).contains(&intervals),
            "a scan of 1 to {MAX_SCAN_INTERVALS} intervals"
        );
        Self {
            lo,
            hi,
            intervals,
            step: (hi - lo) / intervals as f64,
            values: [None; MAX_SCAN_INTERVALS + 1],
            roots: [None; MAX_SCAN_INTERVALS + 1],
            f,
        }
    }

    /// The scan's `i`-th point.
    fn point(&self, i: usize) -> f64 {
        match i {
            0 => self.lo,
            i if i == self.intervals => self.hi,
            i => self.lo + self.step * i as f64,
        }
    }

    fn value(&mut self, i: usize) -> f64 {
        if let Some(v) = self.values[i] {
            return v;
        }
        let x = self.point(i);
        let v = (self.f)(x);
        self.values[i] = Some(v);
        v
    }

    /// Every interval's root, in increasing order. An exact zero at a scan
    /// point shows in two intervals: it is kept once.
    fn all_roots(&mut self, x_tol: f64) -> Vec<f64> {
        let mut found: Vec<f64> = Vec::new();
        for i in 1..=self.intervals {
            if let Some(root) = self.root(i, x_tol)
                && found
                    .last()
                    .is_none_or(|last| (root - last).abs() > 2.0 * x_tol)
            {
                found.push(root);
            }
        }
        found
    }

    /// The root `scan_roots` refines in interval `i`, if it brackets one.
    fn root(&mut self, i: usize, x_tol: f64) -> Option<f64> {
        if let Some(r) = self.roots[i] {
            return r;
        }
        let (fa, fb) = (self.value(i - 1), self.value(i));
        let (a, b) = (self.point(i - 1), self.point(i));
        let r = if brackets(fa, fb) {
            brent(Bracket { a, fa, b, fb }, x_tol, &mut self.f)
        } else {
            None
        };
        self.roots[i] = Some(r);
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bracket(a: f64, b: f64, f: impl Fn(f64) -> f64) -> Bracket {
        Bracket {
            a,
            fa: f(a),
            b,
            fb: f(b),
        }
    }

    #[test]
    fn finds_a_bracketed_root_to_tolerance() {
        let f = |x: f64| x * x - 2.0;
        let r = brent(bracket(0.0, 3.0, f), 1e-13, f).unwrap();
        assert!((r - 2f64.sqrt()).abs() < 1e-12, "{r}");
        let g = |x: f64| (x - 1.0).powi(3);
        let r = brent(bracket(-4.0, 3.0, g), 1e-12, g).unwrap();
        assert!((r - 1.0).abs() < 1e-4, "{r}"); // a triple root is flat: f is ~1e-12 there
    }

    #[test]
    fn converges_in_few_evaluations_on_a_smooth_function() {
        let mut calls = 0;
        let f = |x: f64| x.exp() - 3.0;
        let r = brent(bracket(0.0, 2.0, f), 1e-13, |x| {
            calls += 1;
            f(x)
        })
        .unwrap();
        assert!((r - 3f64.ln()).abs() < 1e-12);
        assert!(calls <= 12, "{calls} evaluations");
    }

    #[test]
    fn no_bracket_no_root() {
        let f = |x: f64| x * x - 2.0;
        assert!(brent(bracket(2.0, 3.0, f), 1e-13, f).is_none());
        let nan = |_: f64| f64::NAN;
        assert!(brent(bracket(0.0, 3.0, f), 1e-13, nan).is_none());
    }

    #[test]
    fn brackets_includes_exact_zeros() {
        assert!(brackets(-1.0, 2.0) && brackets(0.0, 2.0) && !brackets(1.0, 2.0));
        assert!(!brackets(f64::NAN, 1.0));
    }

    #[test]
    fn outward_search_finds_the_nearest_sign_change() {
        // Roots at −3 and 5.5. From 1, the right side reaches 2, 3, 5 with no
        // change of sign while the left side reaches 0, −1 and then −3, a root.
        let f = |x: f64| (x + 3.0) * (x - 5.5);
        let b = bracket_outward(1.0, f(1.0), -10.0, 10.0, [1.0, 2.0, 4.0, 8.0], f).unwrap();
        assert!(b.a <= -3.0 && b.b >= -3.0, "{b:?}");
        // Confined to [0, 10] only the right root is found.
        let b = bracket_outward(1.0, f(1.0), 0.0, 10.0, [1.0, 2.0, 4.0, 8.0], f).unwrap();
        assert!(b.a <= 5.5 && b.b >= 5.5, "{b:?}");
        assert!(bracket_outward(1.0, f(1.0), 0.0, 2.0, [1.0, 2.0], f).is_none());
    }

    #[test]
    fn scan_finds_every_root() {
        let f = |x: f64| (x + 3.0) * (x - 0.5) * (x - 5.5);
        let roots = scan_roots(-10.0, 10.0, 40, 1e-13, f);
        assert_eq!(roots.len(), 3, "{roots:?}");
        for (r, e) in roots.iter().zip([-3.0, 0.5, 5.5]) {
            assert!((r - e).abs() < 1e-12);
        }
    }

    /// The choice the patella's scan makes of `scan_roots`' roots: the one
    /// at or above the pivot nearest `middle`, else the highest.
    fn chosen(roots: &[f64], pivot: f64, middle: f64) -> Option<f64> {
        roots
            .iter()
            .copied()
            .filter(|s| *s >= pivot)
            .min_by(|x, y| (x - middle).abs().total_cmp(&(y - middle).abs()))
            .or_else(|| roots.iter().copied().max_by(f64::total_cmp))
    }

    proptest::proptest! {
        /// The shortened scan chooses what the whole scan chooses, to the
        /// bit, and evaluates no point the whole scan does not.
        #[test]
        fn the_shortened_scan_chooses_what_the_whole_scan_does(
            roots in proptest::collection::vec(-12.0..12.0f64, 0..5),
            gap in proptest::option::of((-12.0..12.0f64, 0.0..4.0f64)),
            sign in proptest::bool::ANY,
        ) {
            // A polynomial with these roots, NaN over a gap where it "cannot
            // be placed".
            let f = |x: f64| {
                if let Some((from, width)) = gap && (from..from + width).contains(&x) {
                    return f64::NAN;
                }
                let p: f64 = roots.iter().map(|r| x - r).product();
                if sign { p } else { -p }
            };
            let mut whole_points = Vec::new();
            let whole = scan_roots(-10.0, 10.0, 32, 1e-11, |x| {
                whole_points.push(x);
                f(x)
            });
            let mut short_points = Vec::new();
            let short = scan_roots_or_highest(-10.0, 10.0, 32, 1e-11, 0.0, |x| {
                short_points.push(x);
                f(x)
            });
            let (a, b) = (chosen(&whole, 0.0, 3.0), chosen(&short, 0.0, 3.0));
            proptest::prop_assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
            proptest::prop_assert!(short_points.iter().all(|x| whole_points.contains(x)));
        }
    }

    #[test]
    fn a_root_at_a_scan_point_is_chosen_as_the_whole_scan_chooses_it() {
        // -5 is the 8th of 32 points from -10 to 10: an exact zero there.
        for f in [
            |x: f64| (x + 5.0) * (x + 9.0),
            |x: f64| (x + 5.0) * (x - 1.0),
            |x: f64| x + 5.0,
        ] {
            let whole = scan_roots(-10.0, 10.0, 32, 1e-11, f);
            let short = scan_roots_or_highest(-10.0, 10.0, 32, 1e-11, 0.0, f);
            assert_eq!(chosen(&whole, 0.0, 3.0), chosen(&short, 0.0, 3.0));
        }
    }

    #[test]
    fn two_roots_closer_than_twice_the_tolerance_across_a_scan_point_are_chosen_as_one() {
        // -5 is a scan point; the whole scan keeps the lower root and drops
        // the upper one as the same root again.
        let f = |x: f64| (x + 5.0 + 5e-12) * (x + 5.0 - 5e-12);
        let whole = scan_roots(-10.0, 10.0, 32, 1e-11, f);
        let short = scan_roots_or_highest(-10.0, 10.0, 32, 1e-11, 0.0, f);
        assert_eq!(whole.len(), 1, "{whole:?}");
        assert_eq!(
            chosen(&whole, 0.0, 3.0).map(f64::to_bits),
            chosen(&short, 0.0, 3.0).map(f64::to_bits)
        );
    }

    #[test]
    fn a_scan_below_the_pivot_stops_at_its_highest_root() {
        let f = |x: f64| (x + 1.3) * (x + 6.2) * (x + 8.7);
        let mut points = 0;
        let short = scan_roots_or_highest(-10.0, 10.0, 32, 1e-11, 0.0, |x| {
            points += 1;
            f(x)
        });
        assert_eq!(short.len(), 1);
        assert!((short[0] + 1.3).abs() < 1e-10);
        // Down from the top to -1.3's interval and Brent's steps in it: the
        // lower roots' intervals are never reached.
        assert!(points < 33, "{points} points");
    }
}
