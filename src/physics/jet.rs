//! Second-order forward-mode automatic differentiation in one variable.
//!
//! A [`Jet`] carries a value together with its first and second derivative with respect to the
//! generalized coordinate `q`. Arithmetic follows the chain rule exactly, so quantities such as
//! `M'(q)` and `phi2''(q)` are exact to rounding, never finite differences (docs/model.md section 3).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// `(f, f', f'')` of a function of one variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet {
    pub v: f64,
    pub d: f64,
    pub dd: f64,
}

impl Jet {
    pub const fn constant(v: f64) -> Self {
        Jet { v, d: 0.0, dd: 0.0 }
    }

    /// The independent variable itself: `(q, 1, 0)`.
    pub const fn variable(v: f64) -> Self {
        Jet { v, d: 1.0, dd: 0.0 }
    }

    /// Compose with a scalar function given its value and first two derivatives at `self.v`.
    #[inline]
    fn chain(self, f: f64, df: f64, ddf: f64) -> Self {
        Jet {
            v: f,
            d: df * self.d,
            dd: ddf * self.d * self.d + df * self.dd,
        }
    }

    #[inline]
    pub fn sin(self) -> Self {
        let (s, c) = self.v.sin_cos();
        self.chain(s, c, -s)
    }

    #[inline]
    pub fn cos(self) -> Self {
        let (s, c) = self.v.sin_cos();
        self.chain(c, -s, -c)
    }

    #[inline]
    pub fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        self.chain(r, 0.5 / r, -0.25 / (r * self.v))
    }

    #[inline]
    pub fn recip(self) -> Self {
        let r = 1.0 / self.v;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }

    #[inline]
    pub fn powi2(self) -> Self {
        self * self
    }

    /// `atan2(y, x)` with exact first and second derivatives.
    #[inline]
    pub fn atan2(y: Jet, x: Jet) -> Jet {
        let den = x.v * x.v + y.v * y.v;
        let num = x.v * y.d - y.v * x.d;
        let num_d = x.v * y.dd - y.v * x.dd;
        let den_d = 2.0 * (x.v * x.d + y.v * y.d);
        Jet {
            v: y.v.atan2(x.v),
            d: num / den,
            dd: (num_d * den - num * den_d) / (den * den),
        }
    }
}

impl Add for Jet {
    type Output = Jet;
    #[inline]
    fn add(self, o: Jet) -> Jet {
        Jet {
            v: self.v + o.v,
            d: self.d + o.d,
            dd: self.dd + o.dd,
        }
    }
}

impl Sub for Jet {
    type Output = Jet;
    #[inline]
    fn sub(self, o: Jet) -> Jet {
        Jet {
            v: self.v - o.v,
            d: self.d - o.d,
            dd: self.dd - o.dd,
        }
    }
}

impl Neg for Jet {
    type Output = Jet;
    #[inline]
    fn neg(self) -> Jet {
        Jet {
            v: -self.v,
            d: -self.d,
            dd: -self.dd,
        }
    }
}

impl Mul for Jet {
    type Output = Jet;
    #[inline]
    fn mul(self, o: Jet) -> Jet {
        Jet {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
            dd: self.dd * o.v + 2.0 * self.d * o.d + self.v * o.dd,
        }
    }
}

impl Mul<f64> for Jet {
    type Output = Jet;
    #[inline]
    fn mul(self, k: f64) -> Jet {
        Jet {
            v: self.v * k,
            d: self.d * k,
            dd: self.dd * k,
        }
    }
}

impl Mul<Jet> for f64 {
    type Output = Jet;
    #[inline]
    fn mul(self, j: Jet) -> Jet {
        j * self
    }
}

impl Add<f64> for Jet {
    type Output = Jet;
    #[inline]
    fn add(self, k: f64) -> Jet {
        Jet {
            v: self.v + k,
            ..self
        }
    }
}

impl Div for Jet {
    type Output = Jet;
    #[inline]
    fn div(self, o: Jet) -> Jet {
        // quotient rule through the reciprocal's jet
        let r = o.recip();
        Jet {
            v: self.v * r.v,
            d: self.d * r.v + self.v * r.d,
            dd: self.dd * r.v + 2.0 * self.d * r.d + self.v * r.dd,
        }
    }
}

/// A planar vector of jets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JetVec2 {
    pub x: Jet,
    pub y: Jet,
}

impl JetVec2 {
    pub const fn new(x: Jet, y: Jet) -> Self {
        JetVec2 { x, y }
    }
    pub fn constant(x: f64, y: f64) -> Self {
        JetVec2::new(Jet::constant(x), Jet::constant(y))
    }
    #[inline]
    pub fn norm(self) -> Jet {
        (self.x * self.x + self.y * self.y).sqrt()
    }
    #[inline]
    pub fn scale(self, k: Jet) -> Self {
        JetVec2::new(self.x * k, self.y * k)
    }
    /// `|dP/dq|^2`, the squared speed per unit `q_dot` of a point.
    #[inline]
    pub fn speed_sq(self) -> f64 {
        self.x.d * self.x.d + self.y.d * self.y.d
    }
    /// `dP/dq . d2P/dq2`, half the derivative of [`Self::speed_sq`].
    #[inline]
    pub fn speed_dot_accel(self) -> f64 {
        self.x.d * self.x.dd + self.y.d * self.y.dd
    }
}

impl Add for JetVec2 {
    type Output = JetVec2;
    #[inline]
    fn add(self, o: JetVec2) -> JetVec2 {
        JetVec2::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for JetVec2 {
    type Output = JetVec2;
    #[inline]
    fn sub(self, o: JetVec2) -> JetVec2 {
        JetVec2::new(self.x - o.x, self.y - o.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * (1.0 + b.abs())
    }

    #[test]
    fn jet_derivatives_of_composite_match_closed_form() {
        // f(q) = sin(q) * sqrt(1 + q^2) / cos(q)
        let q = 0.7;
        let x = Jet::variable(q);
        let f = x.sin() * (x * x + 1.0).sqrt() / x.cos();
        // closed form: f = tan(q) * s, s = sqrt(1+q^2)
        let s = (1.0 + q * q).sqrt();
        let t = q.tan();
        let sec2 = 1.0 + t * t;
        let ds = q / s;
        let dds = 1.0 / (s * s * s);
        let df = sec2 * s + t * ds;
        let ddf = 2.0 * sec2 * t * s + 2.0 * sec2 * ds + t * dds;
        assert!(close(f.v, t * s, 1e-14));
        assert!(close(f.d, df, 1e-13));
        assert!(close(f.dd, ddf, 1e-12));
    }

    #[test]
    fn jet_atan2_derivatives_match_angle_of_rotating_point() {
        // point (cos 2q, sin 2q) * (3 + q): angle is 2q for q in a small range
        let q = 0.3;
        let x = Jet::variable(q);
        let r = x + 3.0;
        let a = Jet::atan2((2.0 * x).sin() * r, (2.0 * x).cos() * r);
        assert!(close(a.v, 2.0 * q, 1e-14));
        assert!(close(a.d, 2.0, 1e-13));
        assert!(a.dd.abs() < 1e-12);
    }
}
