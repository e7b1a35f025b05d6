//! Kinematics of the robot in the passive process and the lever-only mechanism
//! (docs/model.md sections 2 and 3), with exact derivatives through [`Jet`].

use super::jet::{Jet, JetVec2};
use super::params::RobotParams;
use std::f64::consts::PI;

/// Which mechanism the lever belongs to in the passive process.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mechanism {
    /// Lever with the robot attached: D is locked at `(x_lock, H)` (Eq. 4-7).
    Robot { x_lock: f64 },
    /// Lever alone (Eq. 11): no passive joint, no blocks.
    LeverOnly,
}

/// Actuator X position that puts the lever at `phi0` with the joint straight (Eq. 3 inverted).
pub fn x_for_lever_angle(p: &RobotParams, phi0: f64) -> f64 {
    p.h / phi0.tan()
}

/// Lever angle with the passive joint straight for actuator position `x` (Eq. 3).
pub fn lever_angle_for_x(p: &RobotParams, x: f64) -> f64 {
    p.h.atan2(x)
}

/// Transverse angle for actuator position `y` (Eq. 3, second line).
pub fn gamma_for_y(p: &RobotParams, y: f64) -> f64 {
    p.h.atan2(y)
}

/// Pose of the four-bar mechanism at lever angle q, as jets in q.
#[derive(Clone, Copy, Debug)]
pub struct Pose {
    /// Rod direction angle (B to D).
    pub phi2: Jet,
    /// Length D to C.
    pub l3: Jet,
    /// Passive-joint angle, theta_J = phi2 - q + pi.
    pub theta_j: Jet,
    /// Centroids G1, G2, G3.
    pub g: [JetVec2; 3],
}

/// The four-bar pose for lever angle `q` with D at `(x_lock, H)` (docs/model.md section 2).
pub fn robot_pose(p: &RobotParams, x_lock: f64, q: f64) -> Pose {
    let q = Jet::variable(q);
    let (c, s) = (q.cos(), q.sin());
    let b = JetVec2::new(c * p.l1, s * p.l1);
    let d = JetVec2::constant(x_lock, p.h);
    let v = d - b;
    let len = v.norm();
    let inv = len.recip();
    let e = v.scale(inv);
    let phi2 = Jet::atan2(v.y, v.x);
    let g1 = JetVec2::new(c * p.rho1, s * p.rho1);
    let g2 = b + e.scale(Jet::constant(p.l2 - p.rho2));
    let g3 = d - e.scale(Jet::constant(p.rho3));
    Pose {
        phi2,
        l3: len + (-p.l2),
        theta_j: phi2 - q + PI,
        g: [g1, g2, g3],
    }
}

/// Acceleration of the base (m/s²) in the lever plane, along X and Y of docs/model.md: the
/// base carries the pivot A and the carriage D and translates without rotating. In the base's
/// frame every body feels -m·a besides gravity, so gravity (0, -g) becomes (0, -g) - a: the
/// potential is V = Σ m_i (a_x x_i + (g + a_y) y_i) (docs/model.md section 3).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BaseAccel {
    pub ax: f64,
    pub ay: f64,
}

impl BaseAccel {
    /// The base at rest (or moving uniformly).
    pub const REST: BaseAccel = BaseAccel { ax: 0.0, ay: 0.0 };

    /// `self + rate · dt`: a base acceleration ramped linearly (the rate in m/s³).
    pub fn ramped(self, rate: BaseAccel, dt: f64) -> BaseAccel {
        BaseAccel {
            ax: self.ax + rate.ax * dt,
            ay: self.ay + rate.ay * dt,
        }
    }
}

/// Mass, Coriolis factor and gravity of the passive mechanism at lever angle q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Generalized mass M(q).
    pub m: f64,
    /// ½ M'(q).
    pub half_dm: f64,
    /// Potential energy of gravity and of the base's acceleration, V(q).
    pub v: f64,
    /// V'(q).
    pub dv: f64,
}

/// Inertia of the lever alone (Eq. 11) on a base accelerating at `base`.
pub fn lever_inertia(p: &RobotParams, q: f64, base: BaseAccel) -> Inertia {
    let (s, c) = q.sin_cos();
    let gy = p.g + base.ay;
    Inertia {
        m: p.m1 * p.rho1 * p.rho1 + p.j1,
        half_dm: 0.0,
        v: p.m1 * gy * p.rho1 * s + p.m1 * base.ax * p.rho1 * c,
        dv: p.m1 * gy * p.rho1 * c - p.m1 * base.ax * p.rho1 * s,
    }
}

/// M(q), ½M'(q), V(q), V'(q) of docs/model.md section 3 on a base accelerating at `base` (all
/// zero: gravity alone, bit for bit). Exact, in closed form: the rod's unit direction e turns
/// at phi2', so e' = phi2' n and e'' = phi2'' n - phi2'^2 e (n is e turned by +90 deg), and
/// every centroid's velocity and acceleration follow from B's and the rod's two rates. This is
/// the right-hand side's cost, so it skips the general jet products of [`robot_pose`] (and the
/// angle phi2 itself); a test holds the two to each other.
pub fn inertia(p: &RobotParams, mech: Mechanism, q: f64, base: BaseAccel) -> Inertia {
    let x_lock = match mech {
        Mechanism::LeverOnly => return lever_inertia(p, q, base),
        Mechanism::Robot { x_lock } => x_lock,
    };
    let (s, c) = q.sin_cos();
    // B = l1 (cos q, sin q), B' = l1 (-sin q, cos q), B'' = -B
    let (bx, by) = (p.l1 * c, p.l1 * s);
    let (dbx, dby) = (-by, bx);
    // the rod v = D - B: v' = -B', v'' = B
    let (vx, vy) = (x_lock - bx, p.h - by);
    let len2 = vx * vx + vy * vy;
    let len = len2.sqrt();
    let (ex, ey) = (vx / len, vy / len);
    let (nx, ny) = (-ey, ex);
    // phi2' = (v x v') / |v|^2, phi2'' = (v x v'') / |v|^2 - 2 phi2' (v . v') / |v|^2
    let w1 = (vy * dbx - vx * dby) / len2;
    let w2 = ((vx * by - vy * bx) + 2.0 * w1 * (vx * dbx + vy * dby)) / len2;
    // e' and e''
    let (dex, dey) = (w1 * nx, w1 * ny);
    let (ddex, ddey) = (w2 * nx - w1 * w1 * ex, w2 * ny - w1 * w1 * ey);
    // G1 = rho1 (cos q, sin q); G2 = B + (l2 - rho2) e; G3 = D - rho3 e
    let (a, b) = (p.l2 - p.rho2, p.rho3);
    let g1 = [(p.rho1 * c, p.rho1 * s), (-p.rho1 * s, p.rho1 * c)];
    let g2 = [
        (bx + a * ex, by + a * ey),
        (dbx + a * dex, dby + a * dey),
        (-bx + a * ddex, -by + a * ddey),
    ];
    let g3 = [(x_lock - b * ex, p.h - b * ey), (-b * dex, -b * dey)];
    let jr = p.j2 + p.j3;
    let rotating = jr + p.m3 * b * b;
    let m = p.j1
        + rotating * w1 * w1
        + p.m1 * (g1[1].0 * g1[1].0 + g1[1].1 * g1[1].1)
        + p.m2 * (g2[1].0 * g2[1].0 + g2[1].1 * g2[1].1);
    // G1' . G1'' = 0 (a circle at constant speed), G3' . G3'' = rho3^2 phi2' phi2''
    let half_dm = rotating * w1 * w2 + p.m2 * (g2[1].0 * g2[2].0 + g2[1].1 * g2[2].1);
    let gy = p.g + base.ay;
    let (mut v, mut dv) = (0.0, 0.0);
    for (mi, g) in [(p.m1, g1), (p.m2, [g2[0], g2[1]]), (p.m3, g3)] {
        v += mi * gy * g[0].1 + mi * base.ax * g[0].0;
        dv += mi * gy * g[1].1 + mi * base.ax * g[1].0;
    }
    Inertia { m, half_dm, v, dv }
}

/// Lever angle at which the passive joint reaches `theta_lim` for a process started at `phi0`
/// (docs/model.md section 5), searched below `phi0` down to `q_min`. `None` if it is not reached.
pub fn lever_angle_for_joint_angle(
    p: &RobotParams,
    phi0: f64,
    theta_lim: f64,
    q_min: f64,
) -> Option<f64> {
    let x_lock = x_for_lever_angle(p, phi0);
    let f = |q: f64| {
        let theta = robot_pose(p, x_lock, q).theta_j;
        (theta.v - theta_lim, theta.d)
    };
    // theta_J grows monotonically as q falls from phi0 over the shifter's range: bracket, then
    // Newton on the exact slope, kept inside the bracket (bisection where it would leave it)
    let (mut hi, mut lo) = (phi0, q_min);
    if f(hi).0 > 0.0 || f(lo).0 < 0.0 {
        return None;
    }
    let mut q = 0.5 * (hi + lo);
    for _ in 0..200 {
        let (v, d) = f(q);
        if v == 0.0 {
            break;
        }
        if v < 0.0 {
            hi = q;
        } else {
            lo = q;
        }
        let newton = q - v / d;
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (hi + lo)
        };
        let step = (next - q).abs();
        q = next;
        // quadratic convergence: what is left after a step this small is below rounding
        if step < 1e-15 || hi - lo < 1e-15 {
            break;
        }
    }
    Some(q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::DEG;

    fn central<F: Fn(f64) -> f64>(f: F, q: f64) -> f64 {
        let h = 1e-5;
        (f(q + h) - f(q - h)) / (2.0 * h)
    }

    #[test]
    fn joint_angle_is_pi_at_phi0_for_every_process() {
        let p = RobotParams::default();
        for phi0 in [90.0, 82.0, 76.3, 70.4] {
            let x = x_for_lever_angle(&p, phi0 * DEG);
            let pose = robot_pose(&p, x, phi0 * DEG);
            assert!(
                (pose.theta_j.v - PI).abs() < 1e-12,
                "phi0 {phi0}: {}",
                pose.theta_j.v
            );
        }
    }

    #[test]
    fn link_lengths_add_up_to_distance_b_to_d() {
        let p = RobotParams::default();
        let x = x_for_lever_angle(&p, 76.3 * DEG);
        for q_deg in [60.0, 66.0, 72.0, 76.3] {
            let q = q_deg * DEG;
            let pose = robot_pose(&p, x, q);
            let bd = ((x - p.l1 * q.cos()).powi(2) + (p.h - p.l1 * q.sin()).powi(2)).sqrt();
            assert!((pose.l3.v + p.l2 - bd).abs() < 1e-14);
        }
    }

    /// The inertia from the pose's jets, term by term as docs/model.md section 3 defines it:
    /// M = j1 + (j2 + j3) phi2'^2 + sum m_i |G_i'|^2, V = sum m_i ((g + a_y) y_i + a_x x_i).
    fn inertia_by_jets(p: &RobotParams, x_lock: f64, q: f64, base: BaseAccel) -> Inertia {
        let pose = robot_pose(p, x_lock, q);
        let jr = p.j2 + p.j3;
        let mut m = p.j1 + jr * pose.phi2.d * pose.phi2.d;
        let mut half_dm = jr * pose.phi2.d * pose.phi2.dd;
        let (mut v, mut dv) = (0.0, 0.0);
        let gy = p.g + base.ay;
        for (mi, gi) in [p.m1, p.m2, p.m3].iter().zip(pose.g.iter()) {
            m += mi * gi.speed_sq();
            half_dm += mi * gi.speed_dot_accel();
            v += mi * gy * gi.y.v + mi * base.ax * gi.x.v;
            dv += mi * gy * gi.y.d + mi * base.ax * gi.x.d;
        }
        Inertia { m, half_dm, v, dv }
    }

    #[test]
    fn closed_form_inertia_equals_the_pose_jets_to_rounding() {
        let p = RobotParams {
            j1: 1e-3,
            j2: 2e-4,
            j3: 3e-4,
            ..Default::default()
        };
        for phi0 in [90.0, 82.0, 76.3, 70.4] {
            let x_lock = x_for_lever_angle(&p, phi0 * DEG);
            for base in [
                BaseAccel::REST,
                BaseAccel {
                    ax: -20.0,
                    ay: 35.0,
                },
            ] {
                for i in 0..=60 {
                    let q = (phi0 - 25.0 + i as f64 * 0.5) * DEG;
                    let got = inertia(&p, Mechanism::Robot { x_lock }, q, base);
                    let want = inertia_by_jets(&p, x_lock, q, base);
                    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-13 * scale;
                    assert!(
                        close(got.m, want.m, want.m),
                        "M at {q}: {got:?} vs {want:?}"
                    );
                    assert!(close(got.half_dm, want.half_dm, want.m), "M' at {q}");
                    let v_scale = want.v.abs() + want.dv.abs();
                    assert!(close(got.v, want.v, v_scale), "V at {q}");
                    assert!(close(got.dv, want.dv, v_scale), "V' at {q}");
                }
            }
        }
    }

    #[test]
    fn phi2_and_mass_derivatives_agree_with_central_differences() {
        let p = RobotParams {
            j1: 1e-3,
            j2: 2e-4,
            j3: 3e-4,
            ..Default::default()
        };
        let mech = Mechanism::Robot {
            x_lock: x_for_lever_angle(&p, 82.0 * DEG),
        };
        let x = x_for_lever_angle(&p, 82.0 * DEG);
        for i in 0..40 {
            let q = (62.0 + i as f64) * DEG;
            let pose = robot_pose(&p, x, q);
            let fd1 = central(|q| robot_pose(&p, x, q).phi2.v, q);
            let fd2 = central(|q| robot_pose(&p, x, q).phi2.d, q);
            assert!((pose.phi2.d - fd1).abs() < 1e-8, "phi2' at {q}");
            assert!((pose.phi2.dd - fd2).abs() < 1e-7, "phi2'' at {q}");
            let base = BaseAccel { ax: -2.0, ay: 3.0 };
            let inr = inertia(&p, mech, q, base);
            let fd_m = central(|q| inertia(&p, mech, q, base).m, q);
            let fd_v = central(|q| inertia(&p, mech, q, base).v, q);
            assert!(
                (2.0 * inr.half_dm - fd_m).abs() < 1e-9 * (1.0 + fd_m.abs()),
                "M' at {q}"
            );
            assert!((inr.dv - fd_v).abs() < 1e-8, "V' at {q}");
        }
    }

    #[test]
    fn lever_71_5_deg_in_nd_is_joint_angle_190_08_deg() {
        let p = RobotParams::default();
        let x = x_for_lever_angle(&p, 76.3 * DEG);
        let theta = robot_pose(&p, x, 71.5 * DEG).theta_j.v / DEG;
        assert!((theta - 190.08).abs() < 0.005, "theta_J = {theta}");
        let q = lever_angle_for_joint_angle(&p, 76.3 * DEG, theta * DEG, 60.0 * DEG).unwrap();
        assert!((q / DEG - 71.5).abs() < 1e-10);
    }

    #[test]
    fn lever_angle_for_joint_angle_puts_the_joint_at_that_angle_to_rounding() {
        let p = RobotParams::default();
        for phi0 in [90.0, 82.0, 76.3, 70.4] {
            let x = x_for_lever_angle(&p, phi0 * DEG);
            for dq in [0.01, 0.5, 3.0, 9.0] {
                let want = robot_pose(&p, x, (phi0 - dq) * DEG).theta_j.v;
                let q =
                    lever_angle_for_joint_angle(&p, phi0 * DEG, want, (phi0 - 12.0) * DEG).unwrap();
                let got = robot_pose(&p, x, q).theta_j.v;
                assert!(
                    (got - want).abs() < 1e-14,
                    "phi0 {phi0}, dq {dq}: {got} vs {want}"
                );
                assert!(
                    (q / DEG - (phi0 - dq)).abs() < 1e-11,
                    "phi0 {phi0}, dq {dq}"
                );
            }
        }
        // beyond the search's range: not reached
        let theta = robot_pose(&p, x_for_lever_angle(&p, 76.3 * DEG), 60.0 * DEG)
            .theta_j
            .v;
        assert_eq!(
            lever_angle_for_joint_angle(&p, 76.3 * DEG, theta, 65.0 * DEG),
            None
        );
    }

    #[test]
    fn lever_only_inertia_is_the_point_mass_of_eq_11() {
        let p = RobotParams::default();
        let i = inertia(&p, Mechanism::LeverOnly, 1.0, BaseAccel::REST);
        assert_eq!(i.m, p.m1 * p.rho1 * p.rho1);
        assert_eq!(i.dv, p.m1 * p.g * p.rho1 * 1f64.cos());
    }

    #[test]
    fn base_acceleration_is_gravity_minus_a_on_every_centroid() {
        // V = sum m_i ((g + a_y) y_i + a_x x_i), evaluated from the centroids directly
        let p = RobotParams::default();
        let x = x_for_lever_angle(&p, 76.3 * DEG);
        let base = BaseAccel { ax: 1.5, ay: -2.5 };
        for q_deg in [64.0, 70.0, 76.0] {
            let q = q_deg * DEG;
            let pose = robot_pose(&p, x, q);
            let want: f64 = [p.m1, p.m2, p.m3]
                .iter()
                .zip(pose.g.iter())
                .map(|(m, g)| m * ((p.g + base.ay) * g.y.v + base.ax * g.x.v))
                .sum();
            let got = inertia(&p, Mechanism::Robot { x_lock: x }, q, base).v;
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
            let lever = lever_inertia(&p, q, base);
            let (gx, gy) = (p.rho1 * q.cos(), p.rho1 * q.sin());
            let want = p.m1 * ((p.g + base.ay) * gy + base.ax * gx);
            assert!((lever.v - want).abs() < 1e-14);
            let fd = central(|q| lever_inertia(&p, q, base).v, q);
            assert!((lever.dv - fd).abs() < 1e-8);
        }
    }
}
