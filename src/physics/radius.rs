//! The ball-centre radius R(alpha) of a plate and a ball (docs/model.md section 4): by the
//! tangency rule, tabulated by the sweep along the plate's inner offset curve, interpolated by
//! cubic Hermite polynomials, and for another ball from a table by the offset rule.

use super::profile::{PlateSpline, Profile};
use nalgebra::Vector2;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// Grid step of the precomputed R(alpha) table (rad). The cubic Hermite interpolant with exact
/// node slopes has an error far below the integrator tolerance at this spacing (tested).
pub const R_TABLE_STEP: f64 = 0.004 * std::f64::consts::PI / 180.0;

/// Ball-centre radius of one contact: the distance along the ray `u` at which a ball of radius
/// `r` first touches the plate point `p`, with its slope in alpha. `None` if the ray misses.
#[inline]
fn touch(u: Vector2<f64>, p: Vector2<f64>, r: f64) -> Option<(f64, f64)> {
    let c = u.x * p.y - u.y * p.x; // u x p, and d(u.p)/d alpha
    let d = u.dot(&p);
    if c.abs() >= r || d <= 0.0 {
        return None;
    }
    let w = (r * r - c * c).sqrt();
    Some((d - w, c * (1.0 - d / w)))
}

/// R and dR/dalpha at one spring-lever angle, as the minimum over every plate contact
/// (the largest radius at which the ball does not penetrate the plate, Eq. 8).
fn radius_at(spline: &PlateSpline, r: f64, alpha: f64) -> Option<(f64, f64)> {
    let u = Vector2::new(alpha.cos(), alpha.sin());
    let pts = spline.points();
    let knots = spline.knots();
    let n = pts.len();
    // Polar angles increase along the profile: find the knot nearest the ray.
    let ang = |i: usize| pts[i].y.atan2(pts[i].x);
    let (mut lo, mut hi) = (0usize, n - 1);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if ang(mid) < alpha {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Knot band within reach of the ball (plus one knot either side).
    let f = |i: usize| touch(u, pts[i], r).map(|t| t.0).unwrap_or(f64::INFINITY);
    let mut first = lo;
    while first > 0 && f(first) < f64::INFINITY {
        first -= 1;
    }
    let mut last = hi;
    while last < n - 1 && f(last) < f64::INFINITY {
        last += 1;
    }
    if first == 0 || last == n - 1 {
        return None; // the ball would reach past the end of the plate
    }
    let fs = |s: f64| {
        touch(u, spline.eval(s).0, r)
            .map(|t| t.0)
            .unwrap_or(f64::INFINITY)
    };
    let mut best: Option<(f64, f64)> = None;
    for i in first + 1..last {
        let (fm, f0, fp) = (f(i - 1), f(i), f(i + 1));
        if !(f0 <= fm && f0 <= fp) || f0 == f64::INFINITY {
            continue;
        }
        // Golden-section refinement on [s_{i-1}, s_{i+1}] (f is unimodal there).
        let (mut a, mut b) = (knots[i - 1], knots[i + 1]);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let mut x1 = b - g * (b - a);
        let mut x2 = a + g * (b - a);
        let (mut f1, mut f2) = (fs(x1), fs(x2));
        for _ in 0..80 {
            if f1 <= f2 {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - g * (b - a);
                f1 = fs(x1);
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + g * (b - a);
                f2 = fs(x2);
            }
            if b - a < 1e-13 {
                break;
            }
        }
        let s = 0.5 * (a + b);
        if let Some(t) = touch(u, spline.eval(s).0, r) {
            if best.is_none_or(|bt| t.0 < bt.0) {
                best = Some(t);
            }
        }
    }
    best
}

/// The table's angles `alpha0 + i step`, `i < n`.
#[derive(Clone, Copy, Debug)]
pub struct Grid {
    alpha0: f64,
    step: f64,
    n: usize,
    i: usize,
}

impl Iterator for Grid {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        (self.i < self.n).then(|| {
            self.i += 1;
            self.alpha0 + (self.i - 1) as f64 * self.step
        })
    }
}

/// R and R' at the grid's angles, and what the build learnt of the contacts with R'' at the
/// angles (none: unknown).
type Sweep = (Vec<f64>, Vec<f64>, Option<(Shape, Vec<f64>)>);

/// The largest turn of the plate's tangent (rad) between two points of the sweep's polyline.
const SWEEP_MAX_TURN: f64 = 0.02;

/// Two crossings closer than this (m) on the polyline are both refined, so that the polyline's
/// error can never choose the wrong branch of a self-intersecting offset curve.
const SWEEP_TIE: f64 = 1e-6;

/// Ball-centre curve (inner offset by `r`) of the spline at `s`: point and derivative in s, and
/// the plate's point and derivative there.
#[inline(always)]
fn offset_point(
    spline: &PlateSpline,
    r: f64,
    seg: usize,
    s: f64,
) -> (Vector2<f64>, Vector2<f64>, Vector2<f64>, Vector2<f64>) {
    let (p, dp, ddp) = spline.eval_on(seg, s);
    let inv_speed = 1.0 / dp.norm();
    let t = dp * inv_speed;
    let dt = (ddp - t * t.dot(&ddp)) * inv_speed;
    // the plate runs counter-clockwise about A: its left normal points toward A
    let left = |v: Vector2<f64>| Vector2::new(-v.y, v.x);
    (p + left(t) * r, dp + left(dt) * r, p, dp)
}

/// R(alpha) and R'(alpha) at every grid angle from the inner offset curve of the plate (docs/model.md
/// section 4): every ball-centre position of a one-point contact lies on it, and the first
/// position along the ray at which the ball meets the plate is the nearest crossing of the ray
/// with it (its loops, where a notch is narrower than the ball, lie behind the ball's envelope
/// and never come first). One pass over a polyline of the offset curve finds, for each table
/// angle, the nearest crossing; a safeguarded Newton iteration on the spline then puts the
/// contact point on the ray to machine precision, and the tangency rule at that contact gives R
/// and R' exactly as the direct minimum does.
fn offset_sweep(spline: &PlateSpline, r: f64, grid: Grid) -> Result<Sweep, usize> {
    let knots = spline.knots();
    // the polyline: finer where the plate turns fast (a sharp rim's offset is a fan of radius r)
    let mut samples = Vec::with_capacity(2 * knots.len());
    let mut seg_of = Vec::with_capacity(2 * knots.len());
    let tangent = |i: usize, s: f64| spline.eval_on(i, s).1.normalize();
    for (i, w) in knots.windows(2).enumerate() {
        let (t0, tm, t1) = (
            tangent(i, w[0]),
            tangent(i, 0.5 * (w[0] + w[1])),
            tangent(i, w[1]),
        );
        // sin of each half's turn (pi when a half turns by more than a right angle)
        let half = |a: Vector2<f64>, b: Vector2<f64>| {
            if a.dot(&b) > 0.0 {
                cross(a, b).abs()
            } else {
                std::f64::consts::PI
            }
        };
        let turn = half(t0, tm) + half(tm, t1);
        let pieces = ((turn / SWEEP_MAX_TURN).ceil() as usize).clamp(1, 1024);
        for k in 0..pieces {
            samples.push(w[0] + (w[1] - w[0]) * k as f64 / pieces as f64);
            seg_of.push(i);
        }
    }
    samples.push(knots[knots.len() - 1]);
    let segment = |j: usize| seg_of[j.min(seg_of.len() - 1)];
    // offset points and their derivatives in s
    let offset: Vec<(Vector2<f64>, Vector2<f64>)> = samples
        .iter()
        .enumerate()
        .map(|(j, &s)| {
            let (c, dc, _, _) = offset_point(spline, r, segment(j), s);
            (c, dc)
        })
        .collect();
    let rays = rays(grid);
    // nearest and second-nearest crossing per angle: (radius on the polyline, sample interval)
    let none = (f64::INFINITY, usize::MAX);
    let mut best = vec![none; grid.n];
    let mut second = vec![none; grid.n];
    let angle: Vec<f64> = offset.iter().map(|(c, _)| c.y.atan2(c.x)).collect();
    for j in 0..offset.len() - 1 {
        let (c0, c1) = (offset[j].0, offset[j + 1].0);
        let (t0, t1) = (angle[j], angle[j + 1]);
        let (lo, hi) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        let first = ((lo - grid.alpha0) / grid.step).ceil().max(0.0);
        let last = ((hi - grid.alpha0) / grid.step).floor();
        if first > last || first.is_nan() || first >= grid.n as f64 {
            continue;
        }
        let last = (last as usize).min(grid.n - 1);
        for i in first as usize..=last {
            let u = rays[i];
            // where the chord c0-c1 meets the ray
            let (g0, g1) = (cross(u, c0), cross(u, c1));
            let f = if g0 == g1 { 0.0 } else { g0 / (g0 - g1) };
            let radius = u.dot(&(c0 + (c1 - c0) * f));
            if radius <= 0.0 {
                continue;
            }
            if radius < best[i].0 {
                second[i] = best[i];
                best[i] = (radius, j);
            } else if radius < second[i].0 {
                second[i] = (radius, j);
            }
        }
    }
    let refine = |u: Vector2<f64>, j: usize| -> Option<((f64, f64), f64)> {
        let seg = segment(j);
        let (mut a, mut b) = (samples[j], samples[j + 1]);
        let h = b - a;
        let ((ca, dca), (cb, dcb)) = (offset[j], offset[j + 1]);
        let (ga, gb) = (cross(u, ca), cross(u, cb));
        let a_positive = ga > 0.0;
        // first guess: near the root of g's cubic Hermite interpolant on the interval, then
        // Newton on the spline itself, kept inside the bracket
        let mut s = a + h * hermite_root(ga, cross(u, dca) * h, gb, cross(u, dcb) * h);
        let converged = 1e-6 * h;
        // the contact point at the last evaluation and its derivative in s
        let (mut p, mut dp, mut at) = (Vector2::zeros(), Vector2::zeros(), s);
        for _ in 0..100 {
            let (c, dc, pp, dpp) = offset_point(spline, r, seg, s);
            (p, dp, at) = (pp, dpp, s);
            let (gs, dgs) = (cross(u, c), cross(u, dc));
            if gs == 0.0 {
                break;
            }
            if (gs > 0.0) == a_positive {
                a = s;
            } else {
                b = s;
            }
            let newton = s - gs / dgs;
            if newton >= a && newton <= b {
                let step = newton - s;
                s = newton;
                // quadratic convergence: the error left after this step is far below rounding
                if step.abs() <= converged {
                    break;
                }
            } else {
                s = 0.5 * (a + b);
            }
            if b - a <= converged {
                break;
            }
        }
        // R' = (u x p)(1 - d/w) magnifies an error of the contact, so move it to the final s (the
        // last step is below 1e-6 of the interval: its second-order term is below rounding)
        let kappa = {
            let (_, dp, ddp) = spline.eval_on(seg, s);
            cross(dp, ddp) / dp.norm().powi(3)
        };
        touch(u, p + dp * (s - at), r).map(|t| (t, kappa))
    };
    let (mut r_out, mut dr_out) = (Vec::with_capacity(grid.n), Vec::with_capacity(grid.n));
    let mut ddr_out = Vec::with_capacity(grid.n);
    let mut shape = Shape {
        one_point: true,
        kappa_max: f64::NEG_INFINITY,
    };
    for i in 0..grid.n {
        let (est, j) = best[i];
        if j == usize::MAX {
            return Err(i);
        }
        let mut out = refine(rays[i], j);
        let (est2, j2) = second[i];
        // a second crossing: the offset curve loops (two-point contact somewhere near)
        shape.one_point &= j2 == usize::MAX;
        if j2 != usize::MAX && est2 - est < SWEEP_TIE {
            if let Some(o2) = refine(rays[i], j2) {
                if out.is_none_or(|o| o2.0 .0 < o.0 .0) {
                    out = Some(o2);
                }
            }
        }
        let ((ri, dri), kappa) = out.ok_or(i)?;
        shape.kappa_max = shape.kappa_max.max(kappa);
        r_out.push(ri);
        dr_out.push(dri);
        // R'' from the centre curve's curvature, kappa / (1 - r kappa) (an offset keeps the
        // centre of curvature), and the polar form kappa_c = (R^2 + 2R'^2 - R R'') / rho^3
        let kappa_c = kappa / (1.0 - r * kappa);
        let rho2 = ri * ri + dri * dri;
        ddr_out.push((rho2 + dri * dri - kappa_c * rho2 * rho2.sqrt()) / ri);
    }
    Ok((r_out, dr_out, Some((shape, ddr_out))))
}

/// What the sweep learns of the ball's contacts, which decides whether a table for another ball
/// follows from this one by the offset rule ([`RadiusTable::for_ball`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// Every ray of the table crosses the ball-centre curve once: one-point contact throughout,
    /// every plate point the table's range reaches is touched.
    pub one_point: bool,
    /// The largest curvature of the plate at a contact, positive where it bends toward the ball
    /// (1/m): a ball of radius 1/kappa_max or larger would fit that bend and touch twice.
    pub kappa_max: f64,
}

/// An estimate of the root in [0, 1] of the cubic Hermite polynomial with values `g0`, `g1` and
/// derivatives `d0`, `d1` at 0 and 1 (which change sign over it): one Newton step from the chord's
/// root (the spline's Newton iteration finishes the job); the chord's root if the step leaves
/// the interval.
fn hermite_root(g0: f64, d0: f64, g1: f64, d1: f64) -> f64 {
    let chord = if g0 == g1 { 0.0 } else { g0 / (g0 - g1) };
    let mut t = chord;
    for _ in 0..1 {
        let (t2, t3) = (t * t, t * t * t);
        let v = (2.0 * t3 - 3.0 * t2 + 1.0) * g0
            + (t3 - 2.0 * t2 + t) * d0
            + (-2.0 * t3 + 3.0 * t2) * g1
            + (t3 - t2) * d1;
        let dv = (6.0 * t2 - 6.0 * t) * (g0 - g1)
            + (3.0 * t2 - 4.0 * t + 1.0) * d0
            + (3.0 * t2 - 2.0 * t) * d1;
        let next = t - v / dv;
        if !(0.0..=1.0).contains(&next) {
            return chord;
        }
        t = next;
    }
    t
}

/// The unit rays of the grid's angles, by angle addition from a coarse and a fine set of exact
/// sines and cosines (a few rounding errors each, instead of one `sin_cos` per angle).
fn rays(grid: Grid) -> Vec<Vector2<f64>> {
    const FINE: usize = 64;
    let fine: Vec<(f64, f64)> = (0..FINE)
        .map(|m| (m as f64 * grid.step).sin_cos())
        .collect();
    let mut out = Vec::with_capacity(grid.n);
    for k in 0..grid.n.div_ceil(FINE) {
        let (sb, cb) = (grid.alpha0 + (k * FINE) as f64 * grid.step).sin_cos();
        for &(sf, cf) in fine.iter().take(grid.n - k * FINE) {
            out.push(Vector2::new(cb * cf - sb * sf, sb * cf + cb * sf));
        }
    }
    out
}

#[inline]
fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Exact R(alpha) by the tangency rule, without the table: for tests and validation.
pub fn radius_exact(profile: &Profile, ball_radius: f64, alpha: f64) -> Option<(f64, f64)> {
    radius_at(&PlateSpline::new(profile), ball_radius, alpha)
}

/// R(alpha) on a uniform grid with exact slopes, interpolated by cubic Hermite polynomials (C1).
/// Its nodes are either built from the plate, or follow lazily from another ball's table by the
/// offset rule ([`RadiusTable::for_ball`]).
#[derive(Debug)]
pub struct RadiusTable {
    alpha0: f64,
    step: f64,
    ball_radius: f64,
    nodes: Nodes,
    /// Polar angle and distance from A of the plate's first and last points (for the range of a
    /// table for another ball).
    ends: [(f64, f64); 2],
    shape: Option<Shape>,
}

#[derive(Debug)]
enum Nodes {
    Built {
        r: Vec<f64>,
        dr: Vec<f64>,
        /// R'' at the nodes, from the contacts' curvature (empty without the sweep): the
        /// quintic interpolant the offset rule reads between nodes.
        ddr: Vec<f64>,
        /// The plate, for the nodes of an offset table whose pre-image lies past this range.
        spline: Arc<PlateSpline>,
    },
    /// The nodes of the table for the ball `delta` larger than `base`'s, each computed when first
    /// read: (R, R') bits per node, R = 0 while not computed (R > 0 for every contact). Atomics,
    /// so that a table may be read by several threads; the values are the same whoever writes.
    Offset {
        base: Arc<RadiusTable>,
        delta: f64,
        memo: Box<[AtomicU64]>,
        n: usize,
    },
}

/// The grid of ball radii whose tables are built (m): any other ball's table follows from the
/// nearest one's by the offset rule, within 10 um.
pub const BALL_GRID: f64 = 20e-6;

/// Nodes of an offset table computed together ([`RadiusTable::for_ball`]).
const OFFSET_CHUNK: usize = 16;

/// atan(z) for the small corrections of the offset rule: its Taylor series where it is exact to
/// rounding (|z| < 2e-3: the first term left out is below 1e-26 of z), `atan` elsewhere.
#[inline]
fn atan_small(z: f64) -> f64 {
    if z.abs() < 2e-3 {
        let z2 = z * z;
        z * (1.0 - z2 * (1.0 / 3.0 - z2 * (0.2 - z2 / 7.0)))
    } else {
        z.atan()
    }
}

/// The offset rule (docs/model.md section 4): on the ray at angle beta the ball-centre curve of
/// ball r has radius `r0` and slope `dr0`; its point moved by `delta` along the curve's normal
/// toward A is the centre curve of ball r + delta (every one-point contact keeps its plate point
/// and normal). That point lies at angle beta + theta with radius `r1` and slope `dr1`:
/// tan(theta) = delta R' / (R (rho - delta)), r1^2 = R^2 - 2 delta R^2 / rho + delta^2, and the
/// tangent keeps its direction, so atan(R'/R), the angle between the curve's normal and the
/// ray, grows by theta as the ray turns by theta. Returns (theta, r1, dr1).
#[inline]
fn offset_rule(r0: f64, dr0: f64, delta: f64) -> (f64, f64, f64) {
    let r2 = r0 * r0;
    let rho = (r2 + dr0 * dr0).sqrt();
    let inv_r = 1.0 / r0;
    let z = delta * dr0 * inv_r / (rho - delta);
    let r1 = (r2 - 2.0 * delta * r2 / rho + delta * delta).sqrt();
    let tan_l = dr0 * inv_r;
    (atan_small(z), r1, r1 * (tan_l + z) / (1.0 - tan_l * z))
}

impl RadiusTable {
    /// Tabulate R(alpha) over the part of the plate the ball can reach, by the sweep of
    /// `offset_sweep` (O(n) in the profile and the table).
    pub fn new(profile: &Profile, ball_radius: f64) -> Result<RadiusTable, String> {
        Self::build(profile, ball_radius, offset_sweep)
    }

    /// The same table by the direct tangency rule: a minimum over the plate's contacts for each
    /// table angle. Slower by two orders of magnitude; kept as the reference the sweep and the
    /// offset rule are tested against.
    pub fn new_direct(profile: &Profile, ball_radius: f64) -> Result<RadiusTable, String> {
        Self::build(profile, ball_radius, |spline, r, alphas| {
            let mut out = (Vec::new(), Vec::new(), None);
            for (i, a) in alphas.enumerate() {
                let (ri, dri) = radius_at(spline, r, a).ok_or(i)?;
                out.0.push(ri);
                out.1.push(dri);
            }
            Ok(out)
        })
    }

    /// The table's range for a ball of `ball_radius`: 3 ball radii from the plate's ends.
    fn range_for(ends: [(f64, f64); 2], ball_radius: f64) -> (f64, f64) {
        (
            ends[0].0 + 3.0 * ball_radius / ends[0].1,
            ends[1].0 - 3.0 * ball_radius / ends[1].1,
        )
    }

    fn build<F>(profile: &Profile, ball_radius: f64, values: F) -> Result<RadiusTable, String>
    where
        F: FnOnce(&PlateSpline, f64, Grid) -> Result<Sweep, usize>,
    {
        let spline = Arc::new(PlateSpline::new(profile));
        let pts = spline.points();
        let polar = |p: Vector2<f64>| (p.y.atan2(p.x), p.norm());
        let ends = [polar(pts[0]), polar(pts[pts.len() - 1])];
        let (a_lo, a_hi) = Self::range_for(ends, ball_radius);
        if a_hi <= a_lo + 10.0 * R_TABLE_STEP {
            return Err(format!(
                "{}: the profile spans too small an angle for ball radius {ball_radius} m",
                profile.source
            ));
        }
        let n = ((a_hi - a_lo) / R_TABLE_STEP).floor() as usize + 1;
        let grid = Grid {
            alpha0: a_lo,
            step: R_TABLE_STEP,
            n,
            i: 0,
        };
        let (r, dr, learnt) = values(&spline, ball_radius, grid).map_err(|i| {
            format!(
                "{}: no ball contact at spring-lever angle {:.4} deg",
                profile.source,
                (a_lo + i as f64 * R_TABLE_STEP).to_degrees()
            )
        })?;
        Ok(RadiusTable {
            alpha0: a_lo,
            step: R_TABLE_STEP,
            ball_radius,
            nodes: Nodes::Built {
                r,
                dr,
                ddr: learnt.as_ref().map(|l| l.1.clone()).unwrap_or_default(),
                spline,
            },
            ends,
            shape: learnt.map(|l| l.0),
        })
    }

    /// The table of the same plate for a ball of `ball_radius`, from this one's by the offset
    /// rule, in O(1): its nodes are computed when first read, each from this table's interpolant
    /// at the node's pre-image, so it equals the table [`RadiusTable::new`] builds for that ball
    /// to the interpolation error (1e-11 m; tested to 1e-10 m). `None` where the rule does not
    /// hold, and the ball needs a table of its own: where this ball touches the plate at two
    /// points anywhere (the new ball could reach plate this one never touches), or where the
    /// plate bends toward the ball more sharply than the larger ball fits (it would touch twice),
    /// or for a table that was built without the sweep. A node whose pre-image lies past this
    /// table's range (at the ends, within a few nodes) is computed by the direct tangency rule.
    pub fn for_ball(self: &Arc<Self>, ball_radius: f64) -> Option<RadiusTable> {
        let (base, delta) = match &self.nodes {
            Nodes::Built { .. } => (self.clone(), ball_radius - self.ball_radius),
            Nodes::Offset { base, .. } => (base.clone(), ball_radius - base.ball_radius),
        };
        let shape = base.shape?;
        if !shape.one_point
            || ball_radius.is_nan()
            || ball_radius <= 0.0
            || shape.kappa_max * ball_radius >= 1.0 - 1e-3
        {
            return None;
        }
        // the build's grid for that ball
        let (alpha0, a_hi) = Self::range_for(base.ends, ball_radius);
        if a_hi <= alpha0 + 10.0 * R_TABLE_STEP {
            return None;
        }
        let n = ((a_hi - alpha0) / R_TABLE_STEP).floor() as usize + 1;
        let table = RadiusTable {
            alpha0,
            step: R_TABLE_STEP,
            ball_radius,
            nodes: Nodes::Offset {
                base,
                delta,
                memo: (0..2 * n).map(|_| AtomicU64::new(0)).collect(),
                n,
            },
            ends: self.ends,
            shape: None,
        };
        // the end nodes (which the detent reads for the end notches' depths) exist, as the
        // build's do
        let ok = |i: usize| {
            let (r, dr) = table.node(i);
            r.is_finite() && dr.is_finite() && r > 0.0
        };
        (ok(0) && ok(n - 1)).then_some(table)
    }

    /// The ball this table is for (m).
    pub fn ball_radius(&self) -> f64 {
        self.ball_radius
    }

    /// The ball of the built table this one's nodes come from (its own, if built).
    pub fn base_ball_radius(&self) -> f64 {
        match &self.nodes {
            Nodes::Built { .. } => self.ball_radius,
            Nodes::Offset { base, .. } => base.ball_radius,
        }
    }

    /// Whether the nodes follow from another ball's table ([`RadiusTable::for_ball`]).
    pub fn is_offset(&self) -> bool {
        matches!(self.nodes, Nodes::Offset { .. })
    }

    fn len(&self) -> usize {
        match &self.nodes {
            Nodes::Built { r, .. } => r.len(),
            Nodes::Offset { n, .. } => *n,
        }
    }

    /// R and R' at node `i`.
    #[inline]
    fn node(&self, i: usize) -> (f64, f64) {
        match &self.nodes {
            Nodes::Built { r, dr, .. } => (r[i], dr[i]),
            Nodes::Offset {
                base, delta, memo, ..
            } => {
                let bits = memo[2 * i].load(Ordering::Acquire);
                if bits != 0 {
                    return (
                        f64::from_bits(bits),
                        f64::from_bits(memo[2 * i + 1].load(Ordering::Relaxed)),
                    );
                }
                // the node's chunk at once: its nodes' iterations are independent, so the
                // processor overlaps them (a run reads neighbouring nodes)
                let first = i - i % OFFSET_CHUNK;
                let count = OFFSET_CHUNK.min(self.len() - first);
                let mut out = [(0.0, 0.0); OFFSET_CHUNK];
                Self::offset_nodes(
                    base,
                    *delta,
                    self.alpha0 + first as f64 * self.step,
                    self.step,
                    &mut out[..count],
                );
                for (k, (r, dr)) in out[..count].iter().enumerate() {
                    memo[2 * (first + k) + 1].store(dr.to_bits(), Ordering::Relaxed);
                    memo[2 * (first + k)].store(r.to_bits(), Ordering::Release);
                }
                out[i - first]
            }
        }
    }

    /// R and R' of the ball `delta` larger than `base`'s at the angles `alpha0 + k step` (k <
    /// out.len()): each node's pre-image beta with beta + theta(beta) = alpha by fixed-point
    /// iteration on the base's quintic interpolant (each step shrinks the error by |theta'|,
    /// about delta R'' / R^2), from theta at the nearest base node. A pre-image past the base's
    /// range (at its ends) takes the tangency rule itself.
    fn offset_nodes(
        base: &RadiusTable,
        delta: f64,
        alpha0: f64,
        step: f64,
        out: &mut [(f64, f64)],
    ) {
        let Nodes::Built { r, dr, spline, .. } = &base.nodes else {
            unreachable!("an offset table's base is built")
        };
        let mut beta = [0.0; OFFSET_CHUNK];
        let mut open = [false; OFFSET_CHUNK];
        let alpha = |k: usize| alpha0 + k as f64 * step;
        let last = r.len() - 1;
        let theta = |j: usize| offset_rule(r[j], dr[j], delta).0;
        // theta at the base nodes around the last pre-image: (node, theta there, at the next)
        let mut near: Option<(usize, f64, f64)> = None;
        for k in 0..out.len() {
            let a = alpha(k);
            // first guess: the previous node's theta (or the nearest base node's), then the root
            // of beta + theta(beta) = a with theta linear between the two base nodes around
            // that guess (exact node values; one or two steps of the iteration below confirm it)
            let t_guess = match near {
                Some((_, t0, t1)) => 0.5 * (t0 + t1),
                None => theta(
                    ((a - base.alpha0) / base.step)
                        .round()
                        .clamp(0.0, last as f64) as usize,
                ),
            };
            let b0 = a - t_guess;
            let i = (((b0 - base.alpha0) / base.step).floor().max(0.0) as usize).min(last - 1);
            let (t0, t1) = match near {
                Some((n, t0, t1)) if n == i => (t0, t1),
                Some((n, _, t1)) if n + 1 == i => (t1, theta(i + 1)),
                _ => (theta(i), theta(i + 1)),
            };
            near = Some((i, t0, t1));
            let s = (t1 - t0) / base.step;
            let bi = base.alpha0 + i as f64 * base.step;
            beta[k] = (a - t0 + s * bi) / (1.0 + s);
            open[k] = true;
        }
        for _ in 0..40 {
            let mut any = false;
            for k in 0..out.len() {
                if !open[k] {
                    continue;
                }
                let Some((r0, dr0)) = base.eval_quintic(beta[k]) else {
                    open[k] = false;
                    out[k] = (f64::NAN, f64::NAN);
                    continue;
                };
                let (theta, r1, dr1) = offset_rule(r0, dr0, delta);
                let next = alpha(k) - theta;
                // the step shrinks by |theta'| (below 1e-2) each time: after a step of 1e-11
                // the pre-image is within 1e-13 rad, R within R' 1e-13 (below 1e-14 m)
                if (next - beta[k]).abs() <= 1e-11 {
                    open[k] = false;
                    out[k] = (r1, dr1);
                } else {
                    beta[k] = next;
                    any = true;
                }
            }
            if !any {
                break;
            }
        }
        for (k, o) in out.iter_mut().enumerate() {
            if open[k] || o.0.is_nan() {
                // past the base's range (or, never seen, no convergence)
                *o = radius_at(spline, base.ball_radius + delta, alpha(k))
                    .unwrap_or((f64::NAN, f64::NAN));
            }
        }
    }

    /// R at every node (computing an offset table's).
    pub fn r_values(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.node(i).0).collect()
    }

    /// R' at every node (computing an offset table's).
    pub fn dr_values(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.node(i).1).collect()
    }

    /// R and R' at `alpha` by the quintic Hermite interpolant of a built table's R, R' and R''
    /// (its R' is as accurate as the cubic's R: the offset rule needs the slope between nodes),
    /// or `None` outside the table or without R''.
    fn eval_quintic(&self, alpha: f64) -> Option<(f64, f64)> {
        let Nodes::Built { r, dr, ddr, .. } = &self.nodes else {
            return None;
        };
        if ddr.len() != r.len() {
            return None;
        }
        let last = (r.len() - 1) as f64;
        let x = (alpha - self.alpha0) / self.step;
        if !(x >= -1e-9 && x <= last + 1e-9) {
            return None;
        }
        let x = x.clamp(0.0, last);
        let i = (x as usize).min(r.len() - 2);
        let t = x - i as f64;
        let h = self.step;
        let (y0, y1) = (r[i], r[i + 1]);
        let (m0, m1) = (dr[i] * h, dr[i + 1] * h);
        let (a0, a1) = (ddr[i] * h * h, ddr[i + 1] * h * h);
        let (t2, t3) = (t * t, t * t * t);
        let (t4, t5) = (t3 * t, t3 * t2);
        let v = (1.0 - 10.0 * t3 + 15.0 * t4 - 6.0 * t5) * y0
            + (t - 6.0 * t3 + 8.0 * t4 - 3.0 * t5) * m0
            + 0.5 * (t2 - 3.0 * t3 + 3.0 * t4 - t5) * a0
            + 0.5 * (t3 - 2.0 * t4 + t5) * a1
            + (-4.0 * t3 + 7.0 * t4 - 3.0 * t5) * m1
            + (10.0 * t3 - 15.0 * t4 + 6.0 * t5) * y1;
        let d = (-30.0 * t2 + 60.0 * t3 - 30.0 * t4) * (y0 - y1)
            + (1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t4) * m0
            + 0.5 * (2.0 * t - 9.0 * t2 + 12.0 * t3 - 5.0 * t4) * a0
            + 0.5 * (3.0 * t2 - 8.0 * t3 + 5.0 * t4) * a1
            + (-12.0 * t2 + 28.0 * t3 - 15.0 * t4) * m1;
        Some((v, d / h))
    }

    /// Range of spring-lever angles covered.
    pub fn alpha_range(&self) -> (f64, f64) {
        (
            self.alpha0,
            self.alpha0 + (self.len() - 1) as f64 * self.step,
        )
    }

    /// R, dR/dalpha, d2R/dalpha2 at `alpha`, or `None` outside the table.
    #[inline]
    pub fn eval(&self, alpha: f64) -> Option<(f64, f64, f64)> {
        let len = self.len();
        let last = (len - 1) as f64;
        let x = (alpha - self.alpha0) / self.step;
        // the range's own ends, `alpha_range()`, may round to just outside it
        if !(x >= -1e-9 && x <= last + 1e-9) {
            return None;
        }
        let x = x.clamp(0.0, last);
        let i = (x as usize).min(len - 2);
        let t = x - i as f64;
        let h = self.step;
        let ((y0, d0), (y1, d1)) = (self.node(i), self.node(i + 1));
        let (m0, m1) = (d0 * h, d1 * h);
        let t2 = t * t;
        let t3 = t2 * t;
        let v = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
            + (t3 - 2.0 * t2 + t) * m0
            + (-2.0 * t3 + 3.0 * t2) * y1
            + (t3 - t2) * m1;
        let d = (6.0 * t2 - 6.0 * t) * y0
            + (3.0 * t2 - 4.0 * t + 1.0) * m0
            + (-6.0 * t2 + 6.0 * t) * y1
            + (3.0 * t2 - 2.0 * t) * m1;
        let dd = (12.0 * t - 6.0) * y0
            + (6.0 * t - 4.0) * m0
            + (-12.0 * t + 6.0) * y1
            + (6.0 * t - 2.0) * m1;
        Some((v, d / h, dd / (h * h)))
    }

    /// Local extrema of R: `(alpha, is_max)`, located on the interpolant, in increasing alpha.
    /// An offset table's are its base's inside its range: where R' = 0 the curve's normal is
    /// the ray, so the offset rule keeps the angle (theta = 0) and moves R by -delta.
    pub fn extrema(&self) -> Vec<(f64, bool)> {
        let (dr, base) = match &self.nodes {
            Nodes::Built { dr, .. } => (dr, self),
            Nodes::Offset { base, .. } => {
                let (lo, hi) = self.alpha_range();
                let mut out = base.extrema();
                out.retain(|e| e.0 >= lo && e.0 <= hi);
                return out;
            }
        };
        let mut out = Vec::new();
        for i in 0..dr.len() - 1 {
            let (d0, d1) = (dr[i], dr[i + 1]);
            if d0 == 0.0 || (d0 > 0.0) == (d1 > 0.0) || d1 == 0.0 && i + 1 < dr.len() - 1 {
                if d0 == 0.0 && i > 0 && (dr[i - 1] > 0.0) != (d1 > 0.0) && d1 != 0.0 {
                    out.push((base.alpha0 + i as f64 * base.step, dr[i - 1] > 0.0));
                }
                continue;
            }
            // bisection on the interpolant's slope inside cell i
            let (mut a, mut b) = (
                base.alpha0 + i as f64 * base.step,
                base.alpha0 + (i + 1) as f64 * base.step,
            );
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                let dm = base.eval(m).map(|e| e.1).unwrap_or(0.0);
                if (dm > 0.0) == (d0 > 0.0) {
                    a = m;
                } else {
                    b = m;
                }
            }
            out.push((0.5 * (a + b), d0 > 0.0));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::{DetentParams, DEG};

    fn default_profile() -> Profile {
        Profile::load(&crate::physics::default_resources_dir().join("detent_profile.csv")).unwrap()
    }

    /// The sweep's and the direct minimum's tables, on the same grid.
    fn both_tables(prof: &Profile, ball_radius: f64) -> (RadiusTable, RadiusTable) {
        let fast = RadiusTable::new(prof, ball_radius).unwrap();
        let direct = RadiusTable::new_direct(prof, ball_radius).unwrap();
        assert_eq!(
            (fast.alpha0, fast.r_values().len()),
            (direct.alpha0, direct.r_values().len())
        );
        (fast, direct)
    }

    fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// A circular plate of radius 115 mm from 40 to 70 degrees with notches of the given centre
    /// (deg), width and depth (mm), each shaped by `shape` on [-1, 1] (1 at the bottom).
    fn notched_plate(notches: &[(f64, f64, f64)], shape: fn(f64) -> f64) -> Profile {
        let mut pts = String::from("x_mm,y_mm\n");
        let n = 3001;
        for i in 0..n {
            let a = 40.0 + 30.0 * i as f64 / (n - 1) as f64;
            let mut rad = 115.0;
            for &(centre, width, depth) in notches {
                let x = (a - centre) * DEG * 115.0 / (0.5 * width);
                if x.abs() < 1.0 {
                    rad += depth * shape(x);
                }
            }
            pts += &format!("{},{}\n", rad * (a * DEG).cos(), rad * (a * DEG).sin());
        }
        Profile::parse(&pts, "notched").unwrap()
    }

    #[test]
    fn offset_sweep_equals_the_direct_tangency_minimum_on_the_shipped_plate() {
        let prof = default_profile();
        for ball in [0.0005, 0.001, 0.0015, 0.0025] {
            let (fast, direct) = both_tables(&prof, ball);
            let dr = largest_difference(&fast.r_values(), &direct.r_values());
            assert!(dr < 1e-10, "ball {ball}: R differs by {dr} m");
            // the slopes agree to the direct search's golden-section precision...
            let dslope = largest_difference(&fast.dr_values(), &direct.dr_values());
            assert!(dslope < 1e-7, "ball {ball}: R' differs by {dslope} m/rad");
        }
        // ...and the sweep's slope is the derivative of R (central differences of the exact R)
        let (fast, _) = both_tables(&prof, 0.0015);
        let (a0, _) = fast.alpha_range();
        for i in (50..fast.r_values().len() - 50).step_by(97) {
            let alpha = a0 + i as f64 * R_TABLE_STEP;
            // fourth-order central differences: truncation and rounding both near 1e-12 here
            let h = 1e-5;
            let r = |a: f64| radius_exact(&prof, 0.0015, a).unwrap().0;
            let fd = (8.0 * (r(alpha + h) - r(alpha - h))
                - (r(alpha + 2.0 * h) - r(alpha - 2.0 * h)))
                / (12.0 * h);
            assert!(
                (fast.dr_values()[i] - fd).abs() < 1e-10,
                "at {} deg: R' {} against {fd}",
                alpha / DEG,
                fast.dr_values()[i]
            );
        }
    }

    #[test]
    fn offset_sweep_equals_the_direct_minimum_where_smooth_notches_are_narrower_than_the_ball() {
        // rounded notches 1.2 and 2 mm wide for a 3 mm ball (two-point contact) and a wide one
        let rounded = |x: f64| (0.5 + 0.5 * (std::f64::consts::PI * x).cos()).powi(2);
        let prof = notched_plate(
            &[(48.0, 1.2, 0.8), (55.0, 2.0, 0.6), (62.0, 12.0, 1.5)],
            rounded,
        );
        let (fast, direct) = both_tables(&prof, 0.0015);
        let dr = largest_difference(&fast.r_values(), &direct.r_values());
        assert!(dr < 1e-10, "R differs by {dr} m");
        // the narrow notches do give two-point contact: R has a kink at their centres
        let (a0, _) = fast.alpha_range();
        let at = |deg: f64| ((deg * DEG - a0) / R_TABLE_STEP).round() as usize;
        for centre in [48.0, 55.0] {
            let (l, r) = (
                fast.dr_values()[at(centre) - 3],
                fast.dr_values()[at(centre) + 3],
            );
            assert!(l > 1e-3 && r < -1e-3, "kink at {centre}: {l} {r}");
        }
    }

    #[test]
    fn offset_sweep_finds_the_rim_contacts_of_a_sharp_v_notch_that_the_knot_search_misses() {
        // a V-notch with sharp rims: the ball rests on the rims, between knots of the profile
        let prof = notched_plate(&[(48.0, 0.8, 1.0)], |x| 1.0 - x.abs());
        let (fast, direct) = both_tables(&prof, 0.0015);
        let spline = PlateSpline::new(&prof);
        let (a0, _) = fast.alpha_range();
        let mut checked = 0;
        for i in 0..fast.r_values().len() {
            if (fast.r_values()[i] - direct.r_values()[i]).abs() < 1e-10 {
                continue;
            }
            // where the two differ, a dense scan of every contact decides: the sweep is right
            let alpha = a0 + i as f64 * R_TABLE_STEP;
            let u = Vector2::new(alpha.cos(), alpha.sin());
            let last = spline.knots()[spline.len() - 1];
            let dense = (0..400_000)
                .filter_map(|k| touch(u, spline.eval(last * k as f64 / 400_000.0).0, 0.0015))
                .map(|t| t.0)
                .fold(f64::INFINITY, f64::min);
            assert!(
                fast.r_values()[i] <= dense + 1e-12,
                "sweep penetrates at {}",
                alpha / DEG
            );
            assert!(
                dense - fast.r_values()[i] < 1e-9,
                "sweep {} dense {dense}",
                fast.r_values()[i]
            );
            assert!(
                direct.r_values()[i] > dense + 1e-8,
                "the knot search sits deeper than allowed"
            );
            checked += 1;
        }
        assert!(checked > 0, "the knot search was expected to miss the rims");
    }

    #[test]
    fn radius_table_interpolant_matches_exact_tangency_between_nodes() {
        let prof = default_profile();
        let params = DetentParams::default();
        let table = RadiusTable::new(&prof, params.ball_radius).unwrap();
        let (a0, a1) = table.alpha_range();
        let mut worst: f64 = 0.0;
        for k in 0..997 {
            let alpha = a0 + (a1 - a0) * (k as f64 + 0.5) / 997.0;
            let exact = radius_exact(&prof, params.ball_radius, alpha).unwrap().0;
            worst = worst.max((table.eval(alpha).unwrap().0 - exact).abs());
        }
        assert!(worst < 1e-11, "max interpolation error {worst} m");
    }
}
