//! A trapezoidal motion profile in slider position: from rest at `x0` to rest at `x1` with the
//! speed limited to `v` and the acceleration to `a` (a triangle when the move is too short to
//! reach `v`).

/// A point-to-point move starting at `t0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trapezoid {
    t0: f64,
    x0: f64,
    dir: f64,
    /// Peak speed, time spent accelerating, time at peak speed.
    v: f64,
    a: f64,
    t_acc: f64,
    t_flat: f64,
}

impl Trapezoid {
    pub fn new(t0: f64, x0: f64, x1: f64, v_max: f64, a_max: f64) -> Trapezoid {
        let d = (x1 - x0).abs();
        let (v, t_acc, t_flat) = if d * a_max >= v_max * v_max {
            (v_max, v_max / a_max, (d - v_max * v_max / a_max) / v_max)
        } else {
            let v = (d * a_max).sqrt();
            (v, v / a_max, 0.0)
        };
        Trapezoid {
            t0,
            x0,
            dir: if x1 >= x0 { 1.0 } else { -1.0 },
            v,
            a: a_max,
            t_acc,
            t_flat,
        }
    }

    /// The move as numbers (for saved states) and back.
    pub fn to_array(&self) -> [f64; 7] {
        [
            self.t0,
            self.x0,
            self.dir,
            self.v,
            self.a,
            self.t_acc,
            self.t_flat,
        ]
    }

    pub fn from_array(a: [f64; 7]) -> Trapezoid {
        let [t0, x0, dir, v, a, t_acc, t_flat] = a;
        Trapezoid {
            t0,
            x0,
            dir,
            v,
            a,
            t_acc,
            t_flat,
        }
    }

    pub fn end_time(&self) -> f64 {
        self.t0 + 2.0 * self.t_acc + self.t_flat
    }

    /// Distance travelled `tau` after the start.
    fn distance(&self, tau: f64) -> f64 {
        let (ta, tf) = (self.t_acc, self.t_flat);
        let d_acc = 0.5 * self.a * ta * ta;
        if tau <= 0.0 {
            0.0
        } else if tau < ta {
            0.5 * self.a * tau * tau
        } else if tau < ta + tf {
            d_acc + self.v * (tau - ta)
        } else if tau < 2.0 * ta + tf {
            let r = 2.0 * ta + tf - tau;
            2.0 * d_acc + self.v * tf - 0.5 * self.a * r * r
        } else {
            2.0 * d_acc + self.v * tf
        }
    }

    /// Slider position at time `t`.
    pub fn position(&self, t: f64) -> f64 {
        self.x0 + self.dir * self.distance(t - self.t0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_reaches_its_target_at_rest_within_the_limits() {
        for (x0, x1, v, a) in [
            (0.0, 0.1, 0.04, 1.0),
            (0.2, 0.1, 0.04, 1.0),
            (0.0, 1e-4, 0.04, 1.0),
        ] {
            let m = Trapezoid::new(1.0, x0, x1, v, a);
            assert!((m.position(m.end_time()) - x1).abs() < 1e-15);
            assert_eq!(m.position(0.5), x0);
            assert!((m.position(m.end_time() + 1.0) - x1).abs() < 1e-15);
            let dt = 1e-5;
            let mut last_v = 0.0;
            let mut t = 1.0;
            while t < m.end_time() {
                let vel = (m.position(t + dt) - m.position(t)) / dt;
                assert!(vel.abs() <= v * (1.0 + 1e-6), "speed {vel} at {t}");
                assert!(
                    (vel - last_v).abs() / dt <= a * 1.01 + 1e-6,
                    "acceleration at {t}"
                );
                last_v = vel;
                t += dt;
            }
        }
    }
}
