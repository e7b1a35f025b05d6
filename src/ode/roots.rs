//! Brent's method for a bracketed root of a scalar function.

/// Root of `f` in `[a, b]` where `f(a)` and `f(b)` have opposite signs (or one is zero), to an
/// absolute tolerance `xtol` on the abscissa. Returns the end of the final bracket on the side
/// where `f` has the sign of `f(b)` (so an event is never reported before it happened).
pub fn brent_root<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    xtol: f64,
) -> f64 {
    if fb == 0.0 {
        return b;
    }
    if fa == 0.0 {
        return a;
    }
    debug_assert!(fa.signum() != fb.signum());
    // the side the root is reported on: where f has the sign it has at the given b
    let past = fb.is_sign_positive();
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    // keep `b` as the best estimate and `c` as the other end of the bracket
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            break;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
    }
    // the final bracket is [b, c] (after the last step, c is the previous b where the step
    // did not cross): its end on the reported side, which b, the best estimate, need not be
    if fb != 0.0 && fb.signum() == fc.signum() {
        (c, fc) = (a, fa);
    }
    if fb == 0.0 || fb.is_sign_positive() == past {
        b
    } else {
        debug_assert!(fc == 0.0 || fc.is_sign_positive() == past);
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_cosine_root_to_tolerance() {
        let r = brent_root(f64::cos, 1.0, 2.0, 1f64.cos(), 2f64.cos(), 1e-14);
        assert!((r - std::f64::consts::FRAC_PI_2).abs() < 1e-13);
    }

    /// An event is never reported before it happens: the root comes back on the side where the
    /// function has the sign it has at `b`, also when the bracket is narrower than the
    /// tolerance (where the best estimate is the end before the sign change) and when it is not.
    #[test]
    fn brent_reports_the_root_on_the_far_side_of_the_sign_change() {
        for (root, xtol) in [(0.3, 10.0), (0.3, 1e-13), (0.7, 1e-9), (0.999, 0.5)] {
            let f = |x: f64| root - x;
            for (a, b) in [(0.0, 1.0), (root - 1e-15, root + 1e-15)] {
                let r = brent_root(f, a, b, f(a), f(b), xtol);
                assert!(f(r) <= 0.0, "root {root}, [{a}, {b}], xtol {xtol}: {r}");
                assert!((r - root).abs() <= xtol + 4.0 * f64::EPSILON, "{r}");
            }
            // the other way round: f rises through zero
            let g = |x: f64| x - root;
            let r = brent_root(g, 0.0, 1.0, g(0.0), g(1.0), xtol);
            assert!(g(r) >= 0.0, "root {root}, xtol {xtol}: {r}");
        }
    }

    #[test]
    fn brent_handles_flat_then_steep_function() {
        let f = |x: f64| (x - 0.3).powi(3);
        let r = brent_root(f, 0.0, 1.0, f(0.0), f(1.0), 1e-12);
        assert!((r - 0.3).abs() < 1e-6); // cubic root: |f| tiny well before x is exact
    }
}
