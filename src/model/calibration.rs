//! Calibration of the detent from a rig's measured push (docs/model.md section 10): the
//! quasi-static effort the model predicts, and its nonlinear least-squares fit to a measured
//! effort curve by Levenberg–Marquardt with exact derivatives.

use crate::physics::kinematics::{inertia, BaseAccel, Mechanism};
use crate::physics::{Detent, DetentParams, RobotParams, DEG};

/// One point of a measured push: the lever angle (rad), the torque the robot applies (N m, the
/// sign of `robot_torque`), and the direction of motion (−1 toward S, +1 toward P).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EffortPoint {
    pub lever_angle: f64,
    pub effort: f64,
    pub direction: f64,
}

/// The header of an effort file.
pub const EFFORT_HEADER: &str = "lever_angle_deg,effort_Nm,direction";

/// Read an effort CSV (`lever_angle_deg,effort_Nm,direction`); errors name the file and line.
pub fn parse_effort(text: &str, file: &str) -> Result<Vec<EffortPoint>, String> {
    let rows = crate::csv_file::read(text, file, &EFFORT_HEADER.split(',').collect::<Vec<_>>())?;
    let mut out = Vec::with_capacity(rows.len());
    for (line, row) in rows {
        let (q, e, d) = (row[0], row[1], row[2]);
        if d != 1.0 && d != -1.0 {
            return Err(format!(
                "{file}:{line}: direction `{d}` must be -1 (toward S) or 1 (toward P)"
            ));
        }
        out.push(EffortPoint {
            lever_angle: q * DEG,
            effort: e,
            direction: d,
        });
    }
    if out.len() < 8 {
        return Err(format!(
            "{file}: a fit needs at least 8 points, found {}",
            out.len()
        ));
    }
    Ok(out)
}

/// The torque the robot applies to move the lever quasi-statically through `q` in `direction`:
/// it balances the lever's weight, the detent's normal force and the friction that opposes the
/// motion (docs/model.md section 6, the active push with the lever's acceleration neglected).
/// `None` off the plate.
pub fn push_effort(robot: &RobotParams, detent: &Detent, q: f64, direction: f64) -> Option<f64> {
    let d = detent.at(q)?;
    let lever = inertia(robot, Mechanism::LeverOnly, q, BaseAccel::REST);
    Some(lever.dv - d.tau_e + direction * d.tau_f_max)
}

/// The parameters the fit can move, by their FMU names.
pub const FIT_PARAMETERS: [&str; 4] = ["detent_k", "detent_x0", "mu", "detent_offset"];

fn get(p: &DetentParams, i: usize) -> f64 {
    [p.k, p.x0, p.mu, p.offset][i]
}

fn set(p: &mut DetentParams, i: usize, v: f64) {
    match i {
        0 => p.k = v,
        1 => p.x0 = v,
        2 => p.mu = v,
        _ => p.offset = v,
    }
}

/// The effort at one point and its derivatives in (k, x0, mu, offset), from the radius table
/// (which the four do not change). `None` off the plate.
fn effort_and_gradient(
    robot: &RobotParams,
    detent: &Detent,
    p: &DetentParams,
    pt: &EffortPoint,
) -> Option<(f64, [f64; 4])> {
    let q = pt.lever_angle;
    let (r, dr, ddr) = detent.table.eval(q - p.offset)?;
    let lever = inertia(robot, Mechanism::LeverOnly, q, BaseAccel::REST);
    let rb = p.ball_radius;
    let compression = p.x0 + p.r0 - r;
    let dmu = pt.direction * p.mu;
    // friction lever arm G = R + r sqrt(R^2 + R'^2) / R (= R + r / cos(lambda))
    let s = (r * r + dr * dr).sqrt();
    let g = r + rb * s / r;
    let g_alpha = dr + rb * ((r * dr + dr * ddr) / s * r - s * dr) / (r * r);
    if compression <= 0.0 {
        // the ball has left the spring: nothing but the lever's weight
        return Some((lever.dv, [0.0; 4]));
    }
    let f = p.k * compression;
    let f_alpha = -p.k * dr;
    let arm = -dr + dmu * g;
    let effort = lever.dv + f * arm;
    let effort_alpha = -(f_alpha * dr + f * ddr) + dmu * (f_alpha * g + f * g_alpha);
    Some((
        effort,
        [
            compression * arm,
            p.k * arm,
            pt.direction * f * g,
            -effort_alpha,
        ],
    ))
}

/// A fitted parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub name: &'static str,
    pub value: f64,
    /// Standard error from the residual and the Jacobian at the solution; `None` when held.
    pub std_error: Option<f64>,
}

/// The result of a fit.
#[derive(Clone, Debug)]
pub struct Fit {
    pub params: DetentParams,
    pub estimates: Vec<Estimate>,
    /// Parameters held at their starting value because the data do not fix them.
    pub held: Vec<&'static str>,
    /// Root-mean-square residual (N m).
    pub rms_residual: f64,
    pub iterations: usize,
}

/// Fit `detent_k`, `detent_x0`, `mu` and `detent_offset` to a measured push, from the starting
/// values in `start` (the other detent parameters stay as they are). The offset is held when
/// the data do not fix it (its standard error above 1 deg, or a singular normal matrix). The
/// detent's table (plate and ball) is `detent`'s.
pub fn fit_detent(
    robot: &RobotParams,
    detent: &Detent,
    start: DetentParams,
    data: &[EffortPoint],
) -> Result<Fit, String> {
    let located = locate_offset(robot, detent, start, data);
    let from = located.as_ref().map_or(start, |l| l.best);
    let full = levenberg_marquardt(robot, detent, from, data, &[0, 1, 2, 3]);
    if let Ok(fit) = &full {
        let offset_se = fit.estimates[3].std_error.unwrap_or(f64::INFINITY);
        if offset_se <= OFFSET_FIXED {
            if let Some((rival, excess)) = located.and_then(|l| l.rival) {
                if excess <= AMBIGUOUS_EXCESS {
                    return Err(format!(
                        "the push fits detent_offset = {:.2} deg and {:.2} deg about equally well (the second's squared residual exceeds the first's by {:.1} residual variances, at most {AMBIGUOUS_EXCESS}): it does not tell which notch the ball is in. A push across more of the plate, toward S and back, tells them apart",
                        fit.params.offset / DEG,
                        rival / DEG,
                        excess
                    ));
                }
            }
            return full;
        }
    }
    let mut fit = levenberg_marquardt(robot, detent, start, data, &[0, 1, 2])?;
    fit.held.push("detent_offset");
    Ok(fit)
}

/// The standard error of the offset up to which the data fix it; above, it is held.
const OFFSET_FIXED: f64 = 1.0 * DEG;

/// A fit is refused when the offset scan's cost has another minimum, OFFSET_FIXED or more away,
/// whose squared residual exceeds the best's by at most this many residual variances (the best's
/// squared residual over its degrees of freedom): the data would favour one offset over the
/// other by no more than a likelihood ratio of exp(25 / 2) for Gaussian noise. Measured on the
/// shipped push cut short: 78 to 80 deg picks an offset 6.3 deg off the truth, whose own minimum
/// exceeds it by 7.4; 77 to 80 deg picks the truth, the other by 46.7; the whole push 295,000.
pub const AMBIGUOUS_EXCESS: f64 = 25.0;

/// How much larger than the stated measurement noise the fit's rms residual may be before the
/// model is said not to explain the data.
pub const RESIDUAL_FACTOR: f64 = 3.0;

/// The mean of `effort(toward P) − effort(toward S)` where both directions were measured at the
/// same lever angle (linear interpolation in each direction's points), or `None` when the push
/// went one way only. Friction resists the motion, so for the sign of `robot_torque` it is
/// positive.
pub fn hysteresis(data: &[EffortPoint]) -> Option<f64> {
    let sorted = |d: f64| {
        let mut v: Vec<(f64, f64)> = data
            .iter()
            .filter(|p| p.direction == d)
            .map(|p| (p.lever_angle, p.effort))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    };
    let (to_p, to_s) = (sorted(1.0), sorted(-1.0));
    if to_s.len() < 2 {
        return None;
    }
    let at = |q: f64| {
        let i = to_s.partition_point(|p| p.0 < q);
        if i == 0 || i == to_s.len() {
            return None;
        }
        let (a, b) = (to_s[i - 1], to_s[i]);
        Some(a.1 + (b.1 - a.1) * (q - a.0) / (b.0 - a.0))
    };
    let diffs: Vec<f64> = to_p
        .iter()
        .filter_map(|&(q, e)| at(q).map(|s| e - s))
        .collect();
    (!diffs.is_empty()).then(|| diffs.iter().sum::<f64>() / diffs.len() as f64)
}

/// Refuse data the model cannot explain, with the reason: an effort of the wrong sign for the
/// direction (before fitting), then a fit that puts a parameter at its bound (a spring without
/// preload, friction that does not resist) or leaves a residual many times `noise` (N m, the
/// measurement's stated standard deviation, if given).
pub fn check_data(data: &[EffortPoint]) -> Result<(), String> {
    if let Some(h) = hysteresis(data) {
        if h <= 0.0 {
            return Err(format!(
                "the effort has the wrong sign for the direction: toward P it is {:.4} N m below toward S on average, and friction makes it above. effort_Nm has the sign of robot_torque (negative while the robot pushes toward S against the detent); was the push's sign flipped?",
                -h
            ));
        }
    }
    Ok(())
}

/// See [`check_data`]: the fit's side.
pub fn check_fit(fit: &Fit, noise: Option<f64>) -> Result<(), String> {
    let p = &fit.params;
    if p.mu <= 0.0 {
        return Err("the fit puts mu at its bound 0: the data show no friction resisting the motion (was the effort's sign flipped, or the direction?)".into());
    }
    if p.x0 <= 0.0 {
        return Err(format!(
            "the fit puts detent_x0 at {:.4} mm: a spring without preload cannot hold the ball in its notch",
            p.x0 * 1e3
        ));
    }
    if let Some(sigma) = noise {
        if fit.rms_residual > RESIDUAL_FACTOR * sigma {
            return Err(format!(
                "the fit's rms residual {:.4} N m is {:.1} times the stated noise {sigma} N m: the model does not explain the data (another plate, ball or robot?)",
                fit.rms_residual,
                fit.rms_residual / sigma
            ));
        }
    }
    Ok(())
}

/// Half-width (rad) and step of the offset scan around the starting offset.
const OFFSET_SCAN: (f64, f64) = (8.0 * DEG, 0.05 * DEG);

/// A starting point near the global minimum. The effort is linear in (k x0, k, mu k x0, mu k)
/// once the offset is fixed (the spring force k (x0 + R0 − R) times the arm −R' ± mu G), so a
/// scan of the offset solves a 4-parameter linear least-squares problem at each, and the best
/// gives all four (mu from the two products). Without it, a start a few degrees off lands the
/// ball in the wrong notch and Levenberg–Marquardt in a wrong minimum.
fn locate_offset(
    robot: &RobotParams,
    detent: &Detent,
    start: DetentParams,
    data: &[EffortPoint],
) -> Option<Located> {
    use nalgebra::{Matrix4, Vector4};
    let weight_torque: Vec<f64> = data
        .iter()
        .map(|pt| inertia(robot, Mechanism::LeverOnly, pt.lever_angle, BaseAccel::REST).dv)
        .collect();
    let (half, step) = OFFSET_SCAN;
    let steps = (2.0 * half / step).round() as usize;
    // the cost and the start at each offset of the scan, in order, but where the data leave the
    // plate or the linear problem has no spring
    let mut valid: Vec<(f64, DetentParams)> = Vec::with_capacity(steps + 1);
    for i in 0..=steps {
        let offset = start.offset - half + i as f64 * step;
        let mut ata = Matrix4::zeros();
        let mut atb = Vector4::zeros();
        let mut yy = 0.0;
        let mut inside = true;
        for (pt, dv) in data.iter().zip(&weight_torque) {
            let Some((r, dr, _)) = detent.table.eval(pt.lever_angle - offset) else {
                inside = false;
                break;
            };
            let g = r + start.ball_radius * (r * r + dr * dr).sqrt() / r;
            let c = start.r0 - r;
            let d = pt.direction;
            let row = Vector4::new(-dr, -c * dr, d * g, d * c * g);
            let y = pt.effort - dv;
            ata += row * row.transpose();
            atb += row * y;
            yy += y * y;
        }
        let solved = inside
            .then(|| ata.cholesky().map(|c| c.solve(&atb)))
            .flatten()
            .filter(|x| x[1] > 0.0);
        valid.extend(solved.map(|x| {
            let (a, b) = (x[0], x[1]);
            let mu = (x[2] * a + x[3] * b) / (a * a + b * b);
            let candidate = DetentParams {
                k: b,
                x0: a / b,
                mu: mu.max(0.0),
                offset,
                ..start
            };
            (yy - x.dot(&atb), candidate)
        }));
    }
    let ibest = (0..valid.len()).reduce(|b, i| if valid[i].0 < valid[b].0 { i } else { b })?;
    let (least, best) = valid[ibest];
    // the lowest other minimum (among the offsets that have a cost) at least OFFSET_FIXED from
    // the best: another notch the ball could be in
    let variance = least / (data.len() as f64 - 4.0);
    let rival = (1..valid.len().saturating_sub(1))
        .filter(|&i| {
            let c = valid[i].0;
            c <= valid[i - 1].0
                && c <= valid[i + 1].0
                && (valid[i].1.offset - best.offset).abs() >= OFFSET_FIXED
        })
        .min_by(|&a, &b| valid[a].0.total_cmp(&valid[b].0))
        .map(|i| {
            let excess = if valid[i].0 <= least {
                0.0
            } else {
                (valid[i].0 - least) / variance
            };
            (valid[i].1.offset, excess)
        });
    Some(Located { best, rival })
}

/// The offset scan's answer: the best start, and the lowest other minimum of its cost at least
/// OFFSET_FIXED away, as the offset and by how many residual variances its squared residual
/// exceeds the best's.
struct Located {
    best: DetentParams,
    rival: Option<(f64, f64)>,
}

fn levenberg_marquardt(
    robot: &RobotParams,
    detent: &Detent,
    start: DetentParams,
    data: &[EffortPoint],
    free: &[usize],
) -> Result<Fit, String> {
    use nalgebra::{DMatrix, DVector};
    let n = free.len();
    if data.len() <= n {
        return Err(format!("{} points cannot fix {n} parameters", data.len()));
    }
    let evaluate = |p: &DetentParams| -> Result<(DVector<f64>, DMatrix<f64>), String> {
        let mut r = DVector::zeros(data.len());
        let mut j = DMatrix::zeros(data.len(), n);
        for (i, pt) in data.iter().enumerate() {
            let (e, grad) = effort_and_gradient(robot, detent, p, pt).ok_or_else(|| {
                format!(
                    "the measured lever angle {:.3} deg lies off the plate for detent_offset = {:.3} deg",
                    pt.lever_angle / DEG,
                    p.offset / DEG
                )
            })?;
            r[i] = e - pt.effort;
            for (c, &k) in free.iter().enumerate() {
                j[(i, c)] = grad[k];
            }
        }
        Ok((r, j))
    };
    let mut p = start;
    let (mut r, mut j) = evaluate(&p)?;
    let mut cost = r.norm_squared();
    let mut lambda = 1e-3;
    let mut iterations = 0;
    for _ in 0..500 {
        iterations += 1;
        let jtj = j.transpose() * &j;
        let g = j.transpose() * &r;
        let mut improved = false;
        for _ in 0..60 {
            let mut a = jtj.clone();
            for d in 0..n {
                a[(d, d)] += lambda * jtj[(d, d)].max(1e-300);
            }
            let Some(step) = a.cholesky().map(|c| c.solve(&(-&g))) else {
                lambda *= 10.0;
                continue;
            };
            let mut trial = p;
            for (c, &k) in free.iter().enumerate() {
                set(&mut trial, k, get(&p, k) + step[c]);
            }
            // a spring pushes and friction resists: the fit stays where the model means something
            if trial.k <= 0.0 || trial.mu < 0.0 {
                lambda *= 4.0;
                continue;
            }
            let Ok((r_t, j_t)) = evaluate(&trial) else {
                lambda *= 10.0;
                continue;
            };
            let cost_t = r_t.norm_squared();
            if cost_t < cost {
                let small = free
                    .iter()
                    .enumerate()
                    .all(|(c, &k)| step[c].abs() <= 1e-13 * get(&p, k).abs().max(1e-12));
                let flat = cost - cost_t <= 1e-15 * cost;
                (p, r, j, cost) = (trial, r_t, j_t, cost_t);
                lambda = (lambda / 3.0).max(1e-12);
                improved = true;
                if small || flat {
                    return finish(p, &r, &j, free, iterations);
                }
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            // no step lowers the cost: a minimum to rounding
            return finish(p, &r, &j, free, iterations);
        }
    }
    finish(p, &r, &j, free, iterations)
}

/// The least eigenvalue of the fit's normal matrix scaled to a unit diagonal (its largest is at
/// most the number of parameters) below which the data are taken not to fix the parameters: the
/// rounding of the matrix is about 1e-16, and a fit of the shipped push has 5e-3.
const LEAST_EIGENVALUE: f64 = 1e-10;

fn finish(
    params: DetentParams,
    r: &nalgebra::DVector<f64>,
    j: &nalgebra::DMatrix<f64>,
    free: &[usize],
    iterations: usize,
) -> Result<Fit, String> {
    let (m, n) = (r.len(), free.len());
    let dof = (m - n) as f64;
    let s2 = r.norm_squared() / dof;
    // The normal matrix scaled to a unit diagonal: a combination of the parameters that the data
    // do not see makes it singular to rounding (all points at one lever angle, say), where its
    // inverse would be noise, with variances of either sign.
    let jtj = j.transpose() * j;
    let scale: Vec<f64> = (0..n).map(|c| jtj[(c, c)].sqrt()).collect();
    let scaled = nalgebra::DMatrix::from_fn(n, n, |a, b| jtj[(a, b)] / (scale[a] * scale[b]));
    let least = if scale.iter().all(|v| v.is_finite() && *v > 0.0) {
        scaled.clone().symmetric_eigenvalues().min()
    } else {
        0.0
    };
    let cov = (least > LEAST_EIGENVALUE)
        .then(|| jtj.try_inverse())
        .flatten()
        .map(|c| c * s2)
        .ok_or_else(|| {
            let names: Vec<&str> = free.iter().map(|&k| FIT_PARAMETERS[k]).collect();
            let (last, rest) = names.split_last().expect("a fit has parameters");
            format!(
                "the data do not fix {} and {last} together: a combination of them leaves the effort unchanged (the scaled normal matrix's least eigenvalue is {least:.1e}). A push across a whole detent, toward S and back, fixes them",
                rest.join(", ")
            )
        })?;
    let estimates = free
        .iter()
        .enumerate()
        .map(|(c, &k)| Estimate {
            name: FIT_PARAMETERS[k],
            value: get(&params, k),
            std_error: Some(cov[(c, c)].sqrt()),
        })
        .collect();
    Ok(Fit {
        params,
        estimates,
        held: Vec::new(),
        rms_residual: (r.norm_squared() / m as f64).sqrt(),
        iterations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{default_resources_dir, load_detent};

    #[test]
    fn effort_gradient_matches_central_differences() {
        let robot = RobotParams::default();
        let p = DetentParams::default();
        let det = load_detent(&default_resources_dir().join("detent_profile.csv"), p).unwrap();
        // at the centre of a table cell: the interpolant's R'' (for the offset) jumps at nodes,
        // where a central difference would average the two sides
        let (a0, _) = det.table.alpha_range();
        let step = crate::physics::detent::R_TABLE_STEP;
        let centre = |deg: f64| {
            let cell = ((deg * DEG - p.offset - a0) / step).floor();
            a0 + (cell + 0.5) * step + p.offset
        };
        for (k, q) in [70.3, 74.9, 80.2, 88.7].into_iter().map(centre).enumerate() {
            let q = q / DEG;
            let pt = EffortPoint {
                lever_angle: q * DEG,
                effort: 0.0,
                direction: if k % 2 == 0 { -1.0 } else { 1.0 },
            };
            let (e, grad) = effort_and_gradient(&robot, &det, &p, &pt).unwrap();
            // the value is the model's push effort
            assert!((e - push_effort(&robot, &det, q * DEG, pt.direction).unwrap()).abs() < 1e-12);
            for i in 0..4 {
                // the offset's step: R' carries a rounding noise of ~1e-13 (its Hermite formula
                // cancels), which F turns into ~1e-11 N m; 1e-5 rad keeps that and the
                // truncation below 1e-6 and stays inside the cell
                let h = if i == 3 {
                    1e-5
                } else {
                    1e-6 * get(&p, i).abs()
                };
                let at = |v: f64| {
                    let mut pp = p;
                    set(&mut pp, i, v);
                    effort_and_gradient(&robot, &det, &pp, &pt).unwrap().0
                };
                let fd = (at(get(&p, i) + h) - at(get(&p, i) - h)) / (2.0 * h);
                assert!(
                    (grad[i] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                    "{} at {q}: {} against {fd}",
                    FIT_PARAMETERS[i],
                    grad[i]
                );
            }
        }
    }

    /// A push toward S and back over 69..93 deg with `truth`'s detent, its effort times `sign`.
    fn push(truth: DetentParams, sign: f64) -> (Detent, Vec<EffortPoint>) {
        let det = load_detent(&default_resources_dir().join("detent_profile.csv"), truth).unwrap();
        let robot = RobotParams::default();
        let mut data = Vec::new();
        for d in [-1.0, 1.0] {
            for i in 0..=200 {
                let q = (69.0 + 0.12 * i as f64) * DEG;
                let e = push_effort(&robot, &det, q, d).unwrap();
                data.push(EffortPoint {
                    lever_angle: q,
                    effort: sign * e,
                    direction: d,
                });
            }
        }
        (det, data)
    }

    #[test]
    fn a_push_with_its_effort_sign_flipped_is_refused_before_and_after_the_fit() {
        let truth = DetentParams {
            k: 13_000.0,
            x0: 0.0042,
            mu: 0.16,
            ..Default::default()
        };
        let (det, good) = push(truth, 1.0);
        assert!(hysteresis(&good).unwrap() > 0.0);
        check_data(&good).unwrap();
        let fit = fit_detent(
            &RobotParams::default(),
            &det,
            DetentParams::default(),
            &good,
        )
        .unwrap();
        check_fit(&fit, Some(1e-3)).unwrap();
        assert!((fit.params.k / truth.k - 1.0).abs() < 1e-3);
        let (_, flipped) = push(truth, -1.0);
        let e = check_data(&flipped).unwrap_err();
        assert!(e.contains("wrong sign for the direction"), "{e}");
        // the fit itself, if run anyway, lands on a bound: refused too
        if let Ok(fit) = fit_detent(
            &RobotParams::default(),
            &det,
            DetentParams::default(),
            &flipped,
        ) {
            assert!(check_fit(&fit, None).is_err(), "{:?}", fit.params);
        }
        // a residual far above the stated noise: the model does not explain the data
        let e = check_fit(
            &Fit {
                rms_residual: 0.5,
                ..fit
            },
            Some(0.05),
        )
        .unwrap_err();
        assert!(e.contains("10.0 times the stated noise"), "{e}");
    }

    #[test]
    fn effort_file_errors_name_the_file_and_line() {
        let e = parse_effort("lever_angle_deg,effort_Nm\n", "push.csv").unwrap_err();
        assert!(e.starts_with("push.csv:1: header"), "{e}");
        let e = parse_effort(
            "lever_angle_deg,effort_Nm,direction\n80,1.0,-1\n79,x,-1\n",
            "push.csv",
        )
        .unwrap_err();
        assert!(e.starts_with("push.csv:3:") && e.contains("`x`"), "{e}");
        let e = parse_effort(
            "lever_angle_deg,effort_Nm,direction\n80,1.0,0\n",
            "push.csv",
        )
        .unwrap_err();
        assert!(
            e.starts_with("push.csv:2:") && e.contains("direction"),
            "{e}"
        );
    }
}
