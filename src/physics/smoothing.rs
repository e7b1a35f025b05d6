//! A measured plate: the smoothing spline whose residual matches the measurement's noise
//! (docs/model.md section 4, "Measured plates").
//!
//! The plate is a function `rho(theta)` of the polar angle about the lever pivot (the profile's
//! validation guarantees it). Its cubic smoothing spline minimizes the bending `∫ f''² dθ`
//! among the curves whose weighted residual `Σ ((rho_i − f(theta_i)) / σ_i)²` is at most `n`, the
//! number of points (its expected value for measurements of standard deviation σ_i): C. H.
//! Reinsch, "Smoothing by spline functions", Numerische Mathematik 10 (1967) 177–183. The
//! Lagrange multiplier is found by a safeguarded secant iteration on the residual, which
//! increases with it; each evaluation is one banded (pentadiagonal) solve, O(n).
//!
//! The noise is on the measured `y` (a profilometer scanning along `x`): an error `ε` in `y`
//! moves the point off the curve `rho(theta)` by `ε (sin θ − (rho'/rho) cos θ)` to first order,
//! which gives each point's σ_i. The slope `rho'/rho` comes from a local least-squares line
//! through the point's neighbours, which averages the noise out of it.

use super::profile::Profile;
use nalgebra::Vector2;

/// Neighbours on each side in the local slope estimate.
const SLOPE_HALF_WIDTH: usize = 6;

/// The profile with its points moved onto the smoothing spline of `rho(theta)` for measurement
/// noise `sigma` (m, standard deviation in y). `sigma` = 0 returns the profile as it is.
pub fn smooth_profile(profile: &Profile, sigma: f64) -> Profile {
    if sigma <= 0.0 {
        return profile.clone();
    }
    let theta: Vec<f64> = profile.points.iter().map(|p| p.y.atan2(p.x)).collect();
    let rho: Vec<f64> = profile.points.iter().map(|p| p.norm()).collect();
    let n = rho.len();
    let weights: Vec<f64> = (0..n)
        .map(|i| {
            let lo = i.saturating_sub(SLOPE_HALF_WIDTH);
            let hi = (i + SLOPE_HALF_WIDTH).min(n - 1);
            let slope = line_slope(&theta[lo..=hi], &rho[lo..=hi]) / rho[i];
            let gain = (theta[i].sin() - slope * theta[i].cos()).abs();
            // where y barely moves the curve, a floor keeps the weight finite
            sigma * gain.max(1e-3)
        })
        .collect();
    let fitted = SmoothingSpline::new(&theta, &rho, &weights).fit(n as f64);
    Profile {
        points: theta
            .iter()
            .zip(&fitted)
            .map(|(t, r)| Vector2::new(r * t.cos(), r * t.sin()))
            .collect(),
        lines: profile.lines.clone(),
        source: profile.source.clone(),
    }
}

/// Slope of the least-squares line through `(x, y)`.
fn line_slope(x: &[f64], y: &[f64]) -> f64 {
    let m = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / m, y.iter().sum::<f64>() / m);
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
    }
    sxy / sxx
}

/// Reinsch's smoothing spline of data `(x_i, y_i)` with standard deviations `σ_i`, through its
/// second derivatives `c` at the interior knots (natural ends: zero at the first and last).
pub struct SmoothingSpline<'a> {
    y: &'a [f64],
    sigma: &'a [f64],
    h: Vec<f64>,
}

impl<'a> SmoothingSpline<'a> {
    /// `x` strictly increasing, all slices of one length of at least 4.
    pub fn new(x: &[f64], y: &'a [f64], sigma: &'a [f64]) -> SmoothingSpline<'a> {
        SmoothingSpline {
            y,
            sigma,
            h: x.windows(2).map(|w| w[1] - w[0]).collect(),
        }
    }

    /// Column j of Q (interior knot k = j + 1): its entries in rows k − 1, k, k + 1.
    fn q(&self, j: usize) -> [f64; 3] {
        let (a, b) = (1.0 / self.h[j], 1.0 / self.h[j + 1]);
        [a, -a - b, b]
    }

    /// The fitted values for multiplier `lambda`, and their weighted residual sum of squares.
    pub fn values(&self, lambda: f64) -> (Vec<f64>, f64) {
        let n = self.y.len();
        let m = n - 2;
        let w2: Vec<f64> = self.sigma.iter().map(|s| s * s).collect();
        // M = R + lambda Q^T D^2 Q: pentadiagonal, symmetric positive definite
        let (mut e, mut f, mut g) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let mut rhs = vec![0.0; m];
        for j in 0..m {
            let k = j + 1;
            let q = self.q(j);
            e[j] = (self.h[j] + self.h[j + 1]) / 3.0
                + lambda
                    * (q[0] * q[0] * w2[k - 1] + q[1] * q[1] * w2[k] + q[2] * q[2] * w2[k + 1]);
            if j + 1 < m {
                let q1 = self.q(j + 1);
                f[j] = self.h[j + 1] / 6.0
                    + lambda * (q[1] * q1[0] * w2[k] + q[2] * q1[1] * w2[k + 1]);
            }
            if j + 2 < m {
                let q2 = self.q(j + 2);
                g[j] = lambda * q[2] * q2[0] * w2[k + 1];
            }
            rhs[j] = q[0] * self.y[k - 1] + q[1] * self.y[k] + q[2] * self.y[k + 1];
        }
        let c = solve_pentadiagonal(&e, &f, &g, &rhs);
        // residual y - a = lambda D^2 Q c
        let mut qc = vec![0.0; n];
        for (j, cj) in c.iter().enumerate() {
            let q = self.q(j);
            qc[j] += q[0] * cj;
            qc[j + 1] += q[1] * cj;
            qc[j + 2] += q[2] * cj;
        }
        let mut chi2 = 0.0;
        let values = (0..n)
            .map(|i| {
                let r = lambda * w2[i] * qc[i];
                chi2 += (r / self.sigma[i]).powi(2);
                self.y[i] - r
            })
            .collect();
        (values, chi2)
    }

    /// The fitted values whose weighted residual sum of squares is `target`: the root of
    /// ln chi²(λ) = ln target in ln λ, bracketed and then found by the Illinois variant of
    /// regula falsi. If no λ reaches the target (data closer to a straight line than their
    /// noise), the smoothest fit found.
    pub fn fit(&self, target: f64) -> Vec<f64> {
        let phi = |ln_l: f64| {
            let (v, chi2) = self.values(ln_l.exp());
            (chi2.max(f64::MIN_POSITIVE).ln() - target.ln(), v)
        };
        // a starting multiplier that balances the two terms of M for the typical spacing
        let h = self.h.iter().sum::<f64>() / self.h.len() as f64;
        let s = self.sigma.iter().sum::<f64>() / self.sigma.len() as f64;
        let mut a = (h.powi(3) / (s * s)).ln();
        let (mut fa, mut va) = phi(a);
        let mut b = a;
        let (mut fb, mut vb) = (fa, va.clone());
        let step = if fa < 0.0 { 2.0 } else { -2.0 };
        for _ in 0..200 {
            b = a + step;
            (fb, vb) = phi(b);
            if (fa < 0.0) != (fb < 0.0) {
                break;
            }
            (a, fa, va) = (b, fb, vb.clone());
        }
        if (fa < 0.0) == (fb < 0.0) {
            return vb;
        }
        let mut side = 0;
        for _ in 0..200 {
            let c = (a * fb - b * fa) / (fb - fa);
            let (fc, vc) = phi(c);
            if fc.abs() < 1e-12 || (b - a).abs() < 1e-12 {
                return vc;
            }
            if (fc < 0.0) == (fb < 0.0) {
                (b, fb) = (c, fc);
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            } else {
                (a, fa) = (c, fc);
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            }
            va = vc;
        }
        va
    }
}

/// Solve `A x = b` for the symmetric positive definite pentadiagonal `A` with diagonal `e`, first
/// off-diagonal `f` (`A[j][j+1]`) and second `g` (`A[j][j+2]`), by its LDLᵀ factorization.
fn solve_pentadiagonal(e: &[f64], f: &[f64], g: &[f64], b: &[f64]) -> Vec<f64> {
    let m = e.len();
    let (mut d, mut l1, mut l2) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    for j in 0..m {
        let mut dj = e[j];
        if j >= 1 {
            dj -= l1[j - 1] * l1[j - 1] * d[j - 1];
        }
        if j >= 2 {
            dj -= l2[j - 2] * l2[j - 2] * d[j - 2];
        }
        d[j] = dj;
        let mut fj = f[j];
        if j >= 1 {
            fj -= l2[j - 1] * d[j - 1] * l1[j - 1];
        }
        l1[j] = fj / dj;
        l2[j] = g[j] / dj;
    }
    let mut z = vec![0.0; m];
    for j in 0..m {
        let mut v = b[j];
        if j >= 1 {
            v -= l1[j - 1] * z[j - 1];
        }
        if j >= 2 {
            v -= l2[j - 2] * z[j - 2];
        }
        z[j] = v;
    }
    let mut x = vec![0.0; m];
    for j in (0..m).rev() {
        let mut v = z[j] / d[j];
        if j + 1 < m {
            v -= l1[j] * x[j + 1];
        }
        if j + 2 < m {
            v -= l2[j] * x[j + 2];
        }
        x[j] = v;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pentadiagonal_solve_matches_a_dense_solve() {
        let m = 9;
        let e: Vec<f64> = (0..m).map(|j| 6.0 + j as f64 * 0.1).collect();
        let f: Vec<f64> = (0..m).map(|j| -1.0 + 0.05 * j as f64).collect();
        let g: Vec<f64> = (0..m).map(|j| 0.3 - 0.02 * j as f64).collect();
        let b: Vec<f64> = (0..m).map(|j| (j as f64).sin()).collect();
        let x = solve_pentadiagonal(&e, &f, &g, &b);
        let a = nalgebra::DMatrix::from_fn(m, m, |i, j| match i.abs_diff(j) {
            0 => e[i],
            1 => f[i.min(j)],
            2 => g[i.min(j)],
            _ => 0.0,
        });
        let want = a.lu().solve(&nalgebra::DVector::from_vec(b)).unwrap();
        for j in 0..m {
            assert!((x[j] - want[j]).abs() < 1e-14, "{j}: {} {}", x[j], want[j]);
        }
    }

    #[test]
    fn smoothing_spline_residual_matches_the_target_and_keeps_a_straight_line() {
        let x: Vec<f64> = (0..200).map(|i| i as f64 * 0.01).collect();
        let mut rng = crate::random::Random::new(7);
        let y: Vec<f64> = x.iter().map(|t| t.sin() + 0.01 * rng.normal()).collect();
        let sigma = vec![0.01; x.len()];
        let sp = SmoothingSpline::new(&x, &y, &sigma);
        let fitted = sp.fit(x.len() as f64);
        let chi2: f64 = fitted
            .iter()
            .zip(&y)
            .map(|(a, b)| ((a - b) / 0.01).powi(2))
            .sum();
        assert!((chi2 / x.len() as f64 - 1.0).abs() < 1e-9, "chi2 = {chi2}");
        // the fit is far closer to the true curve than the data are
        let err: f64 = fitted
            .iter()
            .zip(&x)
            .map(|(a, t)| (a - t.sin()).powi(2))
            .sum::<f64>()
            / x.len() as f64;
        assert!(err.sqrt() < 0.004, "rms error {}", err.sqrt());
        // data on a straight line stay on it: the spline has zero bending there
        let line: Vec<f64> = x.iter().map(|t| 2.0 * t + 1.0).collect();
        let (v, chi2) = SmoothingSpline::new(&x, &line, &sigma).values(1e3);
        assert!(chi2 < 1e-20 && v.iter().zip(&line).all(|(a, b)| (a - b).abs() < 1e-12));
    }
}
