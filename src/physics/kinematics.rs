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

/// M(q), ½M'(q), V(q), V'(q) from the definitions of docs/model.md section 3, exact via jets,
/// on a base accelerating at `base` (all zero: gravity alone, bit for bit).
pub fn inertia(p: &RobotParams, mech: Mechanism, q: f64, base: BaseAccel) -> Inertia {
    match mech {
        Mechanism::LeverOnly => lever_inertia(p, q, base),
        Mechanism::Robot { x_lock } => {
            let pose = robot_pose(p, x_lock, q);
            let masses = [p.m1, p.m2, p.m3];
            let jr = p.j2 + p.j3;
            let mut m = p.j1 + jr * pose.phi2.d * pose.phi2.d;
            let mut half_dm = jr * pose.phi2.d * pose.phi2.dd;
            let mut v = 0.0;
            let mut dv = 0.0;
            let gy = p.g + base.ay;
            for (mi, gi) in masses.iter().zip(pose.g.iter()) {
                m += mi * gi.speed_sq();
                half_dm += mi * gi.speed_dot_accel();
                v += mi * gy * gi.y.v + mi * base.ax * gi.x.v;
                dv += mi * gy * gi.y.d + mi * base.ax * gi.x.d;
            }
            Inertia { m, half_dm, v, dv }
        }
    }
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
    let f = |q: f64| robot_pose(p, x_lock, q).theta_j.v - theta_lim;
    // theta_J grows monotonically as q falls from phi0 over the shifter's range; bracket and bisect.
    let (mut hi, mut lo) = (phi0, q_min);
    let (fhi, flo) = (f(hi), f(lo));
    if fhi > 0.0 || flo < 0.0 {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (hi + lo);
        if f(mid) < 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
        if (hi - lo).abs() < 1e-15 {
            break;
        }
    }
    Some(0.5 * (hi + lo))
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
