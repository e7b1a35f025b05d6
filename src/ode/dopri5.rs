//! Adaptive Dormand–Prince 5(4) (the method of MATLAB's ode45) with Hairer's continuous
//! extension. All storage is fixed-size arrays inside the stepper: no allocation per step.

use super::OdeSystem;
use std::fmt;

/// The largest counter a saved stepper may carry: 2^53, below which every count is exact in an
/// f64 and far from overflowing.
const MAX_COUNT: f64 = 9_007_199_254_740_992.0;

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Error-control tolerances: a component's error is scaled by `abs + rel * |y|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    pub rel: f64,
    pub abs: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            rel: 1e-8,
            abs: 1e-10,
        }
    }
}

/// Work counters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub rhs_evals: u64,
    pub accepted: u64,
    pub rejected: u64,
}

/// Why the stepper could not go on.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError<E> {
    /// The right-hand side failed at `t` even for the smallest step.
    Rhs { t: f64, error: E },
    /// The step size fell below the resolution of `t`.
    StepTooSmall { t: f64 },
    /// The state became NaN or infinite.
    NonFinite { t: f64 },
}

impl<E: fmt::Display> fmt::Display for SolverError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::Rhs { t, error } => write!(f, "at t = {t:.9} s: {error}"),
            SolverError::StepTooSmall { t } => write!(f, "step size underflow at t = {t:.9} s"),
            SolverError::NonFinite { t } => write!(f, "state became non-finite at t = {t:.9} s"),
        }
    }
}

/// Dormand–Prince 5(4) stepper for a system of dimension `N`.
#[derive(Clone, Debug)]
pub struct Dopri5<const N: usize> {
    pub tol: Tolerances,
    /// Largest step allowed (s).
    pub h_max: f64,
    t: f64,
    y: [f64; N],
    /// f(t, y) at the current point (FSAL).
    f: [f64; N],
    f_valid: bool,
    h: f64,
    // the last accepted step: [t_prev, t], dense-output coefficients
    t_prev: f64,
    cont: [[f64; N]; 5],
    pub stats: Stats,
}

#[inline]
fn axpy<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (i, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (c, k) in terms {
            s += c * k[i];
        }
        *o += h * s;
    }
    out
}

impl<const N: usize> Dopri5<N> {
    /// The smallest step at the current time, `1e-14 * max(|t|, 1 s)`: a step this small is an
    /// underflow (the time would no longer advance by it to rounding that means anything).
    fn min_step(&self) -> f64 {
        1e-14 * self.t.abs().max(1.0)
    }

    pub fn new(tol: Tolerances) -> Self {
        Dopri5 {
            tol,
            h_max: f64::INFINITY,
            t: 0.0,
            y: [0.0; N],
            f: [0.0; N],
            f_valid: false,
            h: 0.0,
            t_prev: 0.0,
            cont: [[0.0; N]; 5],
            stats: Stats::default(),
        }
    }

    /// Start (or restart after a jump) at `(t, y)`. The next step size is chosen anew.
    pub fn reset(&mut self, t: f64, y: [f64; N]) {
        self.t = t;
        self.y = y;
        self.t_prev = t;
        self.f_valid = false;
        self.h = 0.0;
        self.cont = [[0.0; N]; 5];
        self.cont[0] = y;
    }

    /// Restart at `(t, y)` but keep the current step-size estimate (after a small jump).
    pub fn restart_keep_step(&mut self, t: f64, y: [f64; N]) {
        let h = self.h;
        self.reset(t, y);
        self.h = h;
    }

    pub fn t(&self) -> f64 {
        self.t
    }

    pub fn y(&self) -> &[f64; N] {
        &self.y
    }

    /// Start of the last accepted step.
    pub fn t_prev(&self) -> f64 {
        self.t_prev
    }

    fn err_norm(&self, y0: &[f64; N], y1: &[f64; N], err: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let sc = self.tol.abs + self.tol.rel * y0[i].abs().max(y1[i].abs());
            s += (err[i] / sc).powi(2);
        }
        (s / N as f64).sqrt()
    }

    fn ensure_f<S: OdeSystem<N>>(&mut self, sys: &S) -> Result<(), SolverError<S::Error>> {
        if !self.f_valid {
            sys.rhs(self.t, &self.y, &mut self.f)
                .map_err(|error| SolverError::Rhs { t: self.t, error })?;
            self.stats.rhs_evals += 1;
            self.f_valid = true;
        }
        Ok(())
    }

    /// Hairer's initial step-size heuristic.
    fn initial_step<S: OdeSystem<N>>(&mut self, sys: &S, span: f64) -> f64 {
        let sc = |v: f64| self.tol.abs + self.tol.rel * v.abs();
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            d0 += (self.y[i] / sc(self.y[i])).powi(2);
            d1 += (self.f[i] / sc(self.y[i])).powi(2);
        }
        let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(span).min(self.h_max);
        let y1 = axpy(&self.y, h0, &[(1.0, &self.f)]);
        let mut f1 = [0.0; N];
        let d2 = if sys.rhs(self.t + h0, &y1, &mut f1).is_ok() {
            self.stats.rhs_evals += 1;
            let mut d2 = 0.0;
            for ((fi1, fi0), yi) in f1.iter().zip(&self.f).zip(&self.y) {
                d2 += ((fi1 - fi0) / sc(*yi)).powi(2);
            }
            (d2 / N as f64).sqrt() / h0
        } else {
            return h0;
        };
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        // Hairer's h0 = 0.01 ||y|| / ||f|| weighs the components by their tolerances: a state
        // at zero with a nonzero rate weighs 1 / abs_tol, so a tiny abs_tol (1e-21 here) gave a
        // first step below the floor `step` calls underflow, and the run failed before any
        // attempt. Start at least a hundred times above that floor: the error control takes it
        // down from there if it must, and grows it fivefold per step otherwise.
        let floor = 100.0 * self.min_step();
        (100.0 * h0).min(h1).max(floor).min(span).min(self.h_max)
    }

    /// One Runge–Kutta attempt of size `h`: the new state, f at it, the error vector, the stages.
    #[allow(clippy::type_complexity)]
    fn attempt<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        h: f64,
    ) -> Result<([f64; N], [f64; N], [f64; N], [[f64; N]; 5]), S::Error> {
        let (t, y, k1) = (self.t, self.y, self.f);
        let mut k2 = [0.0; N];
        let mut k3 = [0.0; N];
        let mut k4 = [0.0; N];
        let mut k5 = [0.0; N];
        let mut k6 = [0.0; N];
        let mut k7 = [0.0; N];
        sys.rhs(t + C2 * h, &axpy(&y, h, &[(A21, &k1)]), &mut k2)?;
        sys.rhs(t + C3 * h, &axpy(&y, h, &[(A31, &k1), (A32, &k2)]), &mut k3)?;
        sys.rhs(
            t + C4 * h,
            &axpy(&y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]),
            &mut k4,
        )?;
        sys.rhs(
            t + C5 * h,
            &axpy(&y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
            &mut k5,
        )?;
        let y6 = axpy(
            &y,
            h,
            &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
        );
        sys.rhs(t + h, &y6, &mut k6)?;
        let y1 = axpy(
            &y,
            h,
            &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
        );
        sys.rhs(t + h, &y1, &mut k7)?;
        self.stats.rhs_evals += 6;
        let mut err = [0.0; N];
        for i in 0..N {
            err[i] =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        }
        // dense output coefficients
        let mut cont = [[0.0; N]; 5];
        for i in 0..N {
            let ydiff = y1[i] - y[i];
            let bspl = h * k1[i] - ydiff;
            cont[0][i] = y[i];
            cont[1][i] = ydiff;
            cont[2][i] = bspl;
            cont[3][i] = ydiff - h * k7[i] - bspl;
            cont[4][i] =
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        }
        Ok((y1, k7, err, cont))
    }

    /// Take one accepted step toward `t_stop` (never beyond it; landing exactly on it).
    /// Returns the new time.
    pub fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t_stop: f64,
    ) -> Result<f64, SolverError<S::Error>> {
        self.ensure_f(sys)?;
        let span = t_stop - self.t;
        if span <= 0.0 {
            return Ok(self.t);
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(sys, span);
        }
        let mut rejected_last = false;
        loop {
            let mut h = self.h.min(self.h_max);
            let mut last = false;
            if h >= span * (1.0 - 1e-12) {
                h = span;
                last = true;
            }
            // the caller's own short interval is no underflow: a step that lands on `t_stop`
            // is taken however short (its error is far below the tolerance)
            if h <= self.min_step() && !last {
                return Err(SolverError::StepTooSmall { t: self.t });
            }
            match self.attempt(sys, h) {
                Err(error) => {
                    // The trial stages left the domain: shrink, unless nothing is left to shrink.
                    self.stats.rejected += 1;
                    if h <= 1e-12 * self.t.abs().max(1.0) {
                        return Err(SolverError::Rhs { t: self.t, error });
                    }
                    self.h = 0.25 * h;
                    rejected_last = true;
                }
                Ok((y1, f1, err, cont)) => {
                    let en = self.err_norm(&self.y, &y1, &err);
                    if !en.is_finite() || y1.iter().any(|v| !v.is_finite()) {
                        self.stats.rejected += 1;
                        self.h = 0.25 * h;
                        if self.h <= self.min_step() {
                            return Err(SolverError::NonFinite { t: self.t });
                        }
                        rejected_last = true;
                        continue;
                    }
                    if en <= 1.0 {
                        self.stats.accepted += 1;
                        self.t_prev = self.t;
                        self.t = if last { t_stop } else { self.t + h };
                        self.y = y1;
                        self.f = f1;
                        self.cont = cont;
                        let mut fac = 0.9 * en.max(1e-10).powf(-0.2);
                        fac = fac.clamp(0.2, if rejected_last { 1.0 } else { 5.0 });
                        // do not let the landing on t_stop shrink the estimate for later steps
                        self.h = if last { self.h.max(h * fac) } else { h * fac };
                        return Ok(self.t);
                    }
                    self.stats.rejected += 1;
                    self.h = h * (0.9 * en.powf(-0.2)).clamp(0.1, 0.9);
                    rejected_last = true;
                }
            }
        }
    }

    /// Number of words [`Self::export`] writes.
    pub const EXPORT_LEN: usize = 1 + N + N + 3 + 5 * N + 3 + 1;

    /// The complete internal state as plain numbers (for FMU state serialization):
    /// `t, y[N], f[N], f_valid, h, t_prev, cont[5][N], rhs_evals, accepted, rejected, h_max`.
    pub fn export(&self) -> Vec<f64> {
        let mut w = Vec::with_capacity(Self::EXPORT_LEN);
        w.push(self.t);
        w.extend_from_slice(&self.y);
        w.extend_from_slice(&self.f);
        w.push(if self.f_valid { 1.0 } else { 0.0 });
        w.push(self.h);
        w.push(self.t_prev);
        for c in &self.cont {
            w.extend_from_slice(c);
        }
        w.push(self.stats.rhs_evals as f64);
        w.push(self.stats.accepted as f64);
        w.push(self.stats.rejected as f64);
        w.push(self.h_max);
        w
    }

    /// Rebuild a stepper from [`Self::export`]'s words; `None` if the length is wrong or a word
    /// is not a number it can be.
    pub fn import(tol: Tolerances, w: &[f64]) -> Option<Self> {
        // every word is finite but the step-size limit, which is positive (infinite: no limit)
        let (h_max, rest) = w.split_last()?;
        if w.len() != Self::EXPORT_LEN
            || rest.iter().any(|v| !v.is_finite())
            || h_max.is_nan()
            || *h_max <= 0.0
        {
            return None;
        }
        let mut it = w.iter().copied();
        let mut next = || it.next().unwrap_or(f64::NAN);
        let mut s = Dopri5::new(tol);
        s.t = next();
        for v in s.y.iter_mut() {
            *v = next();
        }
        for v in s.f.iter_mut() {
            *v = next();
        }
        s.f_valid = next() != 0.0;
        s.h = next();
        s.t_prev = next();
        for c in s.cont.iter_mut() {
            for v in c.iter_mut() {
                *v = next();
            }
        }
        // the counters are counts: whole, non-negative, and far from overflowing
        let mut count = || -> Option<u64> {
            let v = next();
            ((0.0..=MAX_COUNT).contains(&v) && v.fract() == 0.0).then_some(v as u64)
        };
        s.stats.rhs_evals = count()?;
        s.stats.accepted = count()?;
        s.stats.rejected = count()?;
        s.h_max = next();
        Some(s)
    }

    /// One step of exactly `h`, without error control (for convergence-order tests).
    pub fn step_fixed<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        h: f64,
    ) -> Result<f64, SolverError<S::Error>> {
        self.ensure_f(sys)?;
        let (y1, f1, _, cont) = self
            .attempt(sys, h)
            .map_err(|error| SolverError::Rhs { t: self.t, error })?;
        self.t_prev = self.t;
        self.t += h;
        self.y = y1;
        self.f = f1;
        self.cont = cont;
        self.stats.accepted += 1;
        Ok(self.t)
    }

    /// Dense output at `t` inside the last accepted step `[t_prev, t]`.
    #[inline]
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        let h = self.t - self.t_prev;
        if h == 0.0 {
            return self.y;
        }
        let th = (t - self.t_prev) / h;
        let th1 = 1.0 - th;
        let c = &self.cont;
        let mut out = [0.0; N];
        for (i, o) in out.iter_mut().enumerate() {
            *o = c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * c[4][i])));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Oscillator; // y'' = -y
    impl OdeSystem<2> for Oscillator {
        type Error = ();
        fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
            dy[0] = y[1];
            dy[1] = -y[0];
            Ok(())
        }
    }

    struct Logistic; // y' = y (1 - y), y(0) = 0.1
    impl OdeSystem<1> for Logistic {
        type Error = ();
        fn rhs(&self, _t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
            dy[0] = y[0] * (1.0 - y[0]);
            Ok(())
        }
    }

    fn logistic_exact(t: f64) -> f64 {
        1.0 / (1.0 + 9.0 * (-t).exp())
    }

    #[test]
    fn adaptive_solution_of_oscillator_meets_tolerance_and_lands_on_output_times() {
        let mut s = Dopri5::<2>::new(Tolerances {
            rel: 1e-10,
            abs: 1e-12,
        });
        s.reset(0.0, [1.0, 0.0]);
        for k in 1..=100 {
            let t_out = 0.1 * k as f64;
            while s.t() < t_out {
                s.step(&Oscillator, t_out).unwrap();
            }
            assert_eq!(s.t(), t_out, "lands exactly on the output time");
            assert!((s.y()[0] - t_out.cos()).abs() < 1e-8);
            assert!((s.y()[1] + t_out.sin()).abs() < 1e-8);
        }
    }

    #[test]
    fn a_tiny_absolute_tolerance_starts_above_the_step_floor_and_still_meets_the_tolerance() {
        // x = 1 weighs 1 / rel_tol and its rate 0, v = 0 weighs 1 / abs_tol and its rate -1:
        // Hairer's first guess 0.01 ||y|| / ||f|| is about 1e-294 s, far below the floor
        for abs in [1e-21, 1e-100, 1e-300, 5e-324] {
            let mut s = Dopri5::<2>::new(Tolerances { rel: 1e-10, abs });
            s.reset(0.0, [1.0, 0.0]);
            while s.t() < 2.0 {
                s.step(&Oscillator, 2.0)
                    .unwrap_or_else(|e| panic!("abs_tol {abs:e}: {e:?}"));
            }
            assert!((s.y()[0] - 2f64.cos()).abs() < 1e-8, "abs_tol {abs:e}");
            assert!((s.y()[1] + 2f64.sin()).abs() < 1e-8, "abs_tol {abs:e}");
        }
    }

    /// A step to a time closer than the step floor (1e-14 s at t = 0.1 s: a communication step
    /// of 1e-15 s, or what an event leaves of an interval) lands on it, where it had failed as
    /// an underflow; the state moves by its rate over that time. The error control's own steps
    /// still stop at the floor.
    #[test]
    fn a_step_to_a_time_closer_than_the_step_floor_lands_on_it() {
        let mut s = Dopri5::<2>::new(Tolerances::default());
        s.reset(0.0, [1.0, 0.0]);
        s.step(&Oscillator, 0.1).unwrap();
        let (t0, y0) = (s.t(), *s.y());
        for h in [1e-15, 1e-17, 5e-324] {
            let t_stop = s.t() + h;
            let t = s.step(&Oscillator, t_stop).unwrap();
            assert_eq!(t, t_stop, "a step of {h:e} s");
        }
        let dt = s.t() - t0;
        assert!(dt > 0.0 && dt < 2e-15, "{dt}");
        // x' = v, v' = -x, to the rounding of x and v
        assert!((s.y()[0] - (y0[0] + dt * y0[1])).abs() <= 2.0 * f64::EPSILON);
        assert!((s.y()[1] - (y0[1] - dt * y0[0])).abs() <= 2.0 * f64::EPSILON);
        // and on from there as before
        while s.t() < 2.0 {
            s.step(&Oscillator, 2.0).unwrap();
        }
        assert!((s.y()[0] - 2f64.cos()).abs() < 1e-6);
    }

    #[test]
    fn export_import_round_trip_continues_with_identical_bits() {
        let mut a = Dopri5::<2>::new(Tolerances::default());
        a.reset(0.0, [1.0, 0.0]);
        a.step(&Oscillator, 1.0).unwrap();
        let words = a.export();
        assert_eq!(words.len(), Dopri5::<2>::EXPORT_LEN);
        let mut b = Dopri5::<2>::import(a.tol, &words).unwrap();
        assert!(Dopri5::<2>::import(a.tol, &words[1..]).is_none());
        for _ in 0..20 {
            a.step(&Oscillator, 3.0).unwrap();
            b.step(&Oscillator, 3.0).unwrap();
            assert_eq!(a.y().map(f64::to_bits), b.y().map(f64::to_bits));
        }
    }

    #[test]
    fn fixed_step_global_error_shows_order_five() {
        let err = |n: usize| {
            let mut s = Dopri5::<1>::new(Tolerances::default());
            s.reset(0.0, [0.1]);
            let h = 4.0 / n as f64;
            for _ in 0..n {
                s.step_fixed(&Logistic, h).unwrap();
            }
            (s.y()[0] - logistic_exact(4.0)).abs()
        };
        let (e1, e2, e3) = (err(20), err(40), err(80));
        let p1 = (e1 / e2).log2();
        let p2 = (e2 / e3).log2();
        assert!(
            (4.7..5.5).contains(&p1) && (4.7..5.5).contains(&p2),
            "observed orders {p1} {p2}"
        );
    }

    #[test]
    fn dense_output_is_accurate_inside_steps() {
        let mut s = Dopri5::<2>::new(Tolerances {
            rel: 1e-10,
            abs: 1e-12,
        });
        s.reset(0.0, [1.0, 0.0]);
        let mut worst: f64 = 0.0;
        while s.t() < 5.0 {
            s.step(&Oscillator, 5.0).unwrap();
            for j in 1..10 {
                let t = s.t_prev() + (s.t() - s.t_prev()) * j as f64 / 10.0;
                worst = worst.max((s.interpolate(t)[0] - t.cos()).abs());
            }
        }
        assert!(worst < 1e-8, "dense output error {worst}");
    }

    #[test]
    fn tighter_tolerance_costs_more_evaluations_and_reduces_error() {
        let run = |rel: f64| {
            let mut s = Dopri5::<1>::new(Tolerances {
                rel,
                abs: rel * 1e-2,
            });
            s.reset(0.0, [0.1]);
            while s.t() < 4.0 {
                s.step(&Logistic, 4.0).unwrap();
            }
            ((s.y()[0] - logistic_exact(4.0)).abs(), s.stats.rhs_evals)
        };
        let (e6, n6) = run(1e-6);
        let (e10, n10) = run(1e-10);
        assert!(e10 < e6 && e6 < 1e-5 && e10 < 1e-9, "{e6} {e10}");
        assert!(n10 > n6);
    }

    #[test]
    fn rhs_failure_shrinks_the_step_up_to_the_domain_edge_then_reports_it() {
        // y' = 1, but the right-hand side refuses y > 1: integrating to t = 2 must creep up to the
        // wall by shrinking steps and then fail with the right-hand side's error, not hang.
        struct Wall;
        impl OdeSystem<1> for Wall {
            type Error = &'static str;
            fn rhs(&self, _t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), &'static str> {
                if y[0] > 1.0 {
                    return Err("outside");
                }
                dy[0] = 1.0;
                Ok(())
            }
        }
        let mut s = Dopri5::<1>::new(Tolerances::default());
        s.reset(0.0, [0.0]);
        let err = loop {
            match s.step(&Wall, 2.0) {
                Ok(_) => assert!(s.t() < 2.0),
                Err(e) => break e,
            }
        };
        assert!(
            matches!(
                err,
                SolverError::Rhs {
                    error: "outside",
                    ..
                }
            ),
            "{err:?}"
        );
        assert!(
            s.y()[0] <= 1.0 && s.y()[0] > 1.0 - 1e-9,
            "crept up to the wall: {}",
            s.y()[0]
        );
        assert!(s.stats.rejected > 10);
    }

    #[test]
    fn import_refuses_counters_that_are_not_counts() {
        // found by the state fuzzer: a counter near u64::MAX overflowed at the next step
        let d = Dopri5::<1>::new(Tolerances::default());
        let good = d.export();
        assert!(Dopri5::<1>::import(Tolerances::default(), &good).is_some());
        let n = good.len();
        for (at, bad) in [(n - 4, 1.8e19), (n - 3, -1.0), (n - 2, 0.5)] {
            let mut w = good.clone();
            w[at] = bad;
            assert!(
                Dopri5::<1>::import(Tolerances::default(), &w).is_none(),
                "word {at} = {bad}"
            );
        }
    }
}
