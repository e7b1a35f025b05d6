//! The ball-centre radius R(alpha) of a plate and a ball (docs/model.md section 4): by the
//! tangency rule, tabulated by the sweep along the plate's inner offset curve, interpolated by
//! cubic Hermite polynomials, and for another ball from a table by the offset rule.

use super::profile::{PlateSpline, Profile};
use nalgebra::Vector2;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, OnceLock};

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

/// The table's angles `alpha0 + i step` for `first <= i < first + n`: `first` is negative where a
/// built table carries nodes before its range ([`EXTENSION`]).
#[derive(Clone, Copy, Debug)]
pub struct Grid {
    alpha0: f64,
    step: f64,
    first: isize,
    n: usize,
    k: usize,
}

impl Iterator for Grid {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        (self.k < self.n).then(|| {
            self.k += 1;
            self.alpha0 + (self.first + self.k as isize - 1) as f64 * self.step
        })
    }
}

/// What the sweep gives a table: every node's R and R' (NaN at a node outside the range that has
/// no contact) and what it learnt of the contacts (none: unknown), or, where the ball touches the
/// plate at one point throughout, the crossings from which each node follows when first read.
enum Sweep {
    Computed(Vec<f64>, Vec<f64>, Option<Shape>),
    Deferred(Box<Crossings>),
}

/// The largest turn of the plate's tangent (rad) between two points of the sweep's polyline.
const SWEEP_MAX_TURN: f64 = 0.02;

/// Two crossings closer than this (m) on the polyline are both refined, so that the polyline's
/// error can never choose the wrong branch of a self-intersecting offset curve.
const SWEEP_TIE: f64 = 1e-6;

/// Ball-centre curve (inner offset by `r`) of the spline at `s`: point and derivative in s, and
/// the plate's point, derivative and curvature there.
#[inline(always)]
fn offset_point(
    spline: &PlateSpline,
    r: f64,
    seg: usize,
    s: f64,
) -> (Vector2<f64>, Vector2<f64>, Vector2<f64>, Vector2<f64>, f64) {
    let (p, dp, ddp) = spline.eval_on(seg, s);
    let inv_speed = 1.0 / dp.norm();
    let t = dp * inv_speed;
    let dt = (ddp - t * t.dot(&ddp)) * inv_speed;
    // the plate runs counter-clockwise about A: its left normal points toward A
    let left = |v: Vector2<f64>| Vector2::new(-v.y, v.x);
    let kappa = cross(dp, ddp) * inv_speed * inv_speed * inv_speed;
    (p + left(t) * r, dp + left(dt) * r, p, dp, kappa)
}

/// The sweep's first pass over the inner offset curve of the plate (docs/model.md section 4):
/// every ball-centre position of a one-point contact lies on it, and the first position along
/// the ray at which the ball meets the plate is the nearest crossing of the ray with it (its
/// loops, where a notch is narrower than the ball, lie behind the ball's envelope and never come
/// first). One pass over a polyline of the offset curve finds, for each grid angle, the nearest
/// crossing and the second nearest; [`Crossings::contact`] then puts the contact point on the
/// ray to machine precision by a safeguarded Newton iteration on the spline, and the tangency
/// rule at that contact gives R and R' exactly as the direct minimum does.
#[derive(Debug)]
struct Crossings {
    spline: PlateSpline,
    /// The ball's radius (m).
    r: f64,
    grid: Grid,
    /// The polyline's parameters on the spline, the segment each lies on, and its offset points
    /// with their derivatives in s.
    samples: Vec<f64>,
    seg_of: Vec<usize>,
    offset: Vec<(Vector2<f64>, Vector2<f64>)>,
    /// Per grid angle: the sample interval of the nearest crossing, its radius on the polyline,
    /// and the second nearest crossing (radius, interval). Where no ray crosses twice (`second`
    /// empty) the radii are not kept: only the tie with a second crossing reads them.
    best: Nearest,
    best_radius: Vec<f64>,
    second: Vec<(f64, usize)>,
    /// sin and cos of `m step`, `m < RAY_BLOCK` (see [`Crossings::ray_block`]).
    fine: Vec<(f64, f64)>,
}

/// The grid's rays are computed in blocks of this many angles ([`Crossings::ray_block`]).
const RAY_BLOCK: isize = 64;

/// [`Nearest::PerNode`]'s mark of a grid angle whose ray crosses no part of the offset curve.
const NO_CROSSING: u32 = u32::MAX;

/// For each grid angle, the interval of the sweep's polyline that its ray crosses nearest.
#[derive(Debug)]
enum Nearest {
    /// From the pass over every interval ([`Crossings::new`]): per grid node, `NO_CROSSING` for
    /// none.
    PerNode(Vec<u32>),
    /// Where the polyline's polar angle increases along it, within a sixth of a turn, and no
    /// sample but the two ends lies on a grid ray: interval `j` is the one interval the rays
    /// `starts[j]..starts[j + 1]` cross (grid indices from the grid's first), at a positive
    /// radius, and no ray crosses two. This is what the pass finds, from the same index
    /// arithmetic on the same angles, without visiting the nodes.
    Monotone(Vec<i64>),
}

impl Nearest {
    /// The nearest crossing's interval for grid node `k`, if its ray crosses the polyline.
    #[cfg(test)]
    fn of(&self, k: usize) -> Option<usize> {
        self.cursor()(k)
    }

    /// Whether grid node `k`'s ray crosses the polyline.
    fn has(&self, k: usize) -> bool {
        match self {
            Nearest::PerNode(best) => best[k] != NO_CROSSING,
            // the runs are consecutive: the rays from the first run's start to the last's end
            Nearest::Monotone(starts) => {
                (starts[0]..starts[starts.len() - 1]).contains(&(k as i64))
            }
        }
    }

    /// `f` of each node's nearest crossing's interval, for the `len` nodes from grid node `skip`
    /// (0 for a node whose ray crosses the polyline nowhere): [`Nearest::cursor`]'s for every
    /// node, by runs where the runs are known.
    fn per_node(&self, len: usize, skip: usize, f: impl Fn(usize) -> i8) -> Vec<i8> {
        match self {
            Nearest::PerNode(_) => {
                let mut nearest = self.cursor();
                (0..len).map(|j| nearest(j + skip).map_or(0, &f)).collect()
            }
            Nearest::Monotone(starts) => {
                let mut out = vec![0; len];
                let node = |k: i64| (k - skip as i64).clamp(0, len as i64) as usize;
                for (i, run) in starts.windows(2).enumerate() {
                    out[node(run[0])..node(run[1])].fill(f(i));
                }
                out
            }
        }
    }

    /// [`Nearest::of`] for nodes read mostly in increasing order (a block's, the table's): the
    /// run found last is kept, and the next found by stepping on from it (by a binary search
    /// the first time, and where a node comes before the last).
    fn cursor(&self) -> impl FnMut(usize) -> Option<usize> + '_ {
        let mut at = usize::MAX;
        move |k| match self {
            Nearest::PerNode(best) => (best[k] != NO_CROSSING).then_some(best[k] as usize),
            Nearest::Monotone(starts) => {
                let k = k as i64;
                if !(starts[0]..starts[starts.len() - 1]).contains(&k) {
                    return None;
                }
                if at == usize::MAX || starts[at] > k {
                    at = starts.partition_point(|&s| s <= k) - 1;
                }
                while starts[at + 1] <= k {
                    at += 1;
                }
                Some(at)
            }
        }
    }

    /// [`Nearest::Monotone`] for the polyline whose samples have the polar angles `angle`, if
    /// it applies. The pass gives interval `j` the nodes from ceil(x_j) to floor(x_(j+1))
    /// (x: an angle in grid steps), so where the angles increase and no inner x is a whole
    /// number, the nodes fall into consecutive runs, one interval each; where an inner x is
    /// whole, the two intervals meeting there both claim that node (the pass keeps both).
    /// Within a sixth of a turn every chord's point on a ray between its ends is at more than
    /// half its ends' distance from A, so no crossing is dropped for a radius at or below 0.
    fn monotone(angle: &[f64], grid: &Grid) -> Option<Nearest> {
        let x = |t: f64| (t - grid.alpha0) / grid.step;
        let (first, last) = (angle[0], angle[angle.len() - 1]);
        let increasing = angle.windows(2).all(|w| w[1] > w[0]);
        // (a NaN angle fails `increasing`)
        if !increasing || last - first > std::f64::consts::FRAC_PI_3 {
            return None;
        }
        let inner = &angle[1..angle.len() - 1];
        if inner.iter().any(|&t| x(t).fract() == 0.0) {
            return None;
        }
        let offset = grid.first as f64;
        let mut starts: Vec<i64> = angle[..angle.len() - 1]
            .iter()
            .map(|&t| (x(t).ceil() - offset) as i64)
            .collect();
        starts.push((x(last).floor() - offset) as i64 + 1);
        Some(Nearest::Monotone(starts))
    }
}

impl Crossings {
    fn new(spline: PlateSpline, r: f64, grid: Grid) -> Crossings {
        let knots = spline.knots();
        // the polyline: finer where the plate turns fast (a sharp rim's offset is a fan of
        // radius r)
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
        seg_of.push(knots.len() - 2);
        let offset: Vec<(Vector2<f64>, Vector2<f64>)> = samples
            .iter()
            .zip(&seg_of)
            .map(|(&s, &seg)| {
                let (c, dc, _, _, _) = offset_point(&spline, r, seg, s);
                (c, dc)
            })
            .collect();
        let fine: Vec<(f64, f64)> = (0..RAY_BLOCK)
            .map(|m| (m as f64 * grid.step).sin_cos())
            .collect();
        let mut crossings = Crossings {
            spline,
            r,
            grid,
            samples,
            seg_of,
            offset,
            best: Nearest::PerNode(Vec::new()),
            best_radius: Vec::new(),
            second: Vec::new(),
            fine,
        };
        let angle = crossings.angles();
        match Nearest::monotone(&angle, &grid) {
            Some(starts) => crossings.best = starts,
            None => {
                let (best, best_radius, second) = crossings.pass(&angle);
                (crossings.best, crossings.best_radius, crossings.second) =
                    (Nearest::PerNode(best), best_radius, second);
            }
        }
        crossings
    }

    /// The polar angles of the polyline's samples.
    fn angles(&self) -> Vec<f64> {
        self.offset.iter().map(|(c, _)| c.y.atan2(c.x)).collect()
    }

    /// The pass over every interval of the polyline (whose samples have the polar angles
    /// `angle`, [`Crossings::angles`]): per grid node, the nearest crossing's interval (`NO_CROSSING`: none) and
    /// radius, and the second nearest crossing (empty where no ray crosses twice; then the
    /// radii are empty too).
    #[allow(clippy::type_complexity)]
    fn pass(&self, angle: &[f64]) -> (Vec<u32>, Vec<f64>, Vec<(f64, usize)>) {
        let grid = self.grid;
        let mut ray = self.ray_cursor();
        let none = (f64::INFINITY, usize::MAX);
        let (mut best, mut best_radius) = (vec![NO_CROSSING; grid.n], vec![f64::INFINITY; grid.n]);
        // allocated at the first second crossing (most plates have none)
        let mut second = Vec::new();
        let offset = &self.offset;
        // the intervals are numbered in u32: a profile within MAX_PROFILE_BYTES has at most a
        // million points, each cut in at most 1024 pieces
        debug_assert!(offset.len() < NO_CROSSING as usize);
        for j in 0..offset.len() - 1 {
            let (c0, c1) = (offset[j].0, offset[j + 1].0);
            let (t0, t1) = (angle[j], angle[j + 1]);
            let (lo, hi) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
            let first = (((lo - grid.alpha0) / grid.step).ceil() - grid.first as f64).max(0.0);
            let last = ((hi - grid.alpha0) / grid.step).floor() - grid.first as f64;
            if first > last || first.is_nan() || first >= grid.n as f64 {
                continue;
            }
            let last = (last as usize).min(grid.n - 1);
            for i in first as usize..=last {
                let u = ray(i);
                // where the chord c0-c1 meets the ray
                let (g0, g1) = (cross(u, c0), cross(u, c1));
                let f = if g0 == g1 { 0.0 } else { g0 / (g0 - g1) };
                let radius = u.dot(&(c0 + (c1 - c0) * f));
                if radius <= 0.0 {
                    continue;
                }
                let b = (best_radius[i], best[i]);
                if radius < b.0 {
                    if b.1 != NO_CROSSING {
                        if second.is_empty() {
                            second = vec![none; grid.n];
                        }
                        second[i] = (b.0, b.1 as usize);
                    }
                    (best_radius[i], best[i]) = (radius, j as u32);
                } else if radius < second.get(i).map_or(f64::INFINITY, |s| s.0) {
                    if second.is_empty() {
                        second = vec![none; grid.n];
                    }
                    second[i] = (radius, j);
                }
            }
        }
        if second.is_empty() {
            best_radius = Vec::new();
        }
        (best, best_radius, second)
    }

    /// Whether a ray crosses the offset curve twice anywhere (two-point contact somewhere near).
    fn one_point(&self) -> bool {
        self.second.is_empty()
    }

    /// sin and cos of the angle of the grid's index `block` (a multiple of [`RAY_BLOCK`]): the
    /// ray of index `block + m` follows by angle addition with `fine[m]` (a few rounding errors
    /// each, instead of one `sin_cos` per angle). The blocks start at the range's first angle
    /// whatever the grid's first index, so a node's ray is the same in a grid that extends
    /// past the range, and whichever nodes are computed together.
    #[inline]
    fn ray_block(&self, block: isize) -> (f64, f64) {
        (self.grid.alpha0 + block as f64 * self.grid.step).sin_cos()
    }

    #[inline]
    fn ray(&self, (sb, cb): (f64, f64), m: usize) -> Vector2<f64> {
        let (sf, cf) = self.fine[m];
        Vector2::new(cb * cf - sb * sf, sb * cf + cb * sf)
    }

    /// The unit ray of a grid node (index from the grid's first), by angle addition within its
    /// block ([`Crossings::ray_block`]), as [`RadiusTable`]'s deferred nodes get theirs: the
    /// block's angle is kept from the last call, so nodes read in order cost one `sin_cos` a
    /// block.
    fn ray_cursor(&self) -> impl FnMut(usize) -> Vector2<f64> + '_ {
        let mut at: Option<(isize, (f64, f64))> = None;
        move |k| {
            let g = self.grid.first + k as isize;
            let block = g.div_euclid(RAY_BLOCK) * RAY_BLOCK;
            let sc = match at {
                Some((b, sc)) if b == block => sc,
                _ => {
                    let sc = self.ray_block(block);
                    at = Some((block, sc));
                    sc
                }
            };
            self.ray(sc, (g - block) as usize)
        }
    }

    /// The contact of grid node `k` (ray `u`): R and R', and the plate's curvature there (`None`
    /// where the ray crosses no part of the offset curve). The nearest crossing on the polyline
    /// is refined, and the second too where the two are closer than the polyline's error.
    /// `nearest` is the nearest crossing's interval ([`Nearest`]).
    fn contact(
        &self,
        k: usize,
        nearest: Option<usize>,
        u: Vector2<f64>,
    ) -> Option<((f64, f64), f64)> {
        let mut out = nearest.and_then(|j| self.refine(u, j));
        if let Some(&(est2, j2)) = self.second.get(k) {
            let est = self.best_radius[k];
            if j2 != usize::MAX && est2 - est < SWEEP_TIE {
                if let Some(o2) = self.refine(u, j2) {
                    if out.is_none_or(|o| o2.0 .0 < o.0 .0) {
                        out = Some(o2);
                    }
                }
            }
        }
        out
    }

    /// The contact where the ray `u` crosses the offset curve in the polyline's interval `j`.
    fn refine(&self, u: Vector2<f64>, j: usize) -> Option<((f64, f64), f64)> {
        let (spline, r) = (&self.spline, self.r);
        let seg = self.seg_of[j];
        let (mut a, mut b) = (self.samples[j], self.samples[j + 1]);
        let h = b - a;
        let ((ca, dca), (cb, dcb)) = (self.offset[j], self.offset[j + 1]);
        let (ga, gb) = (cross(u, ca), cross(u, cb));
        let a_positive = ga > 0.0;
        // first guess: near the root of g's cubic Hermite interpolant on the interval, then
        // Newton on the spline itself, kept inside the bracket
        let mut s = a + h * hermite_root(ga, cross(u, dca) * h, gb, cross(u, dcb) * h);
        let converged = 1e-6 * h;
        // the contact point at the last evaluation, its derivative in s and the plate's
        // curvature there
        let (mut p, mut dp, mut at, mut kappa) = (Vector2::zeros(), Vector2::zeros(), s, 0.0);
        for _ in 0..100 {
            let (c, dc, pp, dpp, k) = offset_point(spline, r, seg, s);
            (p, dp, at, kappa) = (pp, dpp, s, k);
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
        // last step is below 1e-6 of the interval: its second-order term is below rounding);
        // the curvature, which only bounds the balls the offset rule serves, is the last
        // evaluation's
        touch(u, p + dp * (s - at), r).map(|t| (t, kappa))
    }

    /// The sign of R' at the grid nodes whose nearest crossing lies on each segment of the
    /// spline, where the segment decides it: R' = R (c.c') / (c x c') on the offset curve
    /// c = p + r n, whose tangent c' = p' (1 - r kappa) keeps the direction of p' where the
    /// contact is one point, so R' has the sign of p.p'. On a segment, p.p' is a polynomial of
    /// degree 5 whose Bernstein coefficients bound it: where all of them are above (or all
    /// below) 1e-9 of their scale, every contact on the segment has that sign of R', far beyond
    /// the rounding of R'. 0 where the segment does not decide (an extremum of R may lie on it).
    fn slope_signs(&self) -> Vec<i8> {
        let (knots, pts) = (self.spline.knots(), self.spline.points());
        (0..knots.len() - 1)
            .map(|i| {
                let h = knots[i + 1] - knots[i];
                let (d0, d1) = (
                    self.spline.eval_on(i, knots[i]).1,
                    self.spline.eval_on(i, knots[i + 1]).1,
                );
                // p in the Bernstein basis of degree 3 on the segment, p' of degree 2
                let cp = [
                    pts[i],
                    pts[i] + d0 * (h / 3.0),
                    pts[i + 1] - d1 * (h / 3.0),
                    pts[i + 1],
                ];
                let cd = [d0, (cp[2] - cp[1]) * (3.0 / h), d1];
                const C3: [f64; 4] = [1.0, 3.0, 3.0, 1.0];
                const C2: [f64; 3] = [1.0, 2.0, 1.0];
                const C5: [f64; 6] = [1.0, 5.0, 10.0, 10.0, 5.0, 1.0];
                let mut coef = [0.0; 6];
                for (a, pa) in cp.iter().enumerate() {
                    for (b, db) in cd.iter().enumerate() {
                        coef[a + b] += C3[a] * C2[b] * pa.dot(db);
                    }
                }
                let scale = cp.iter().map(|v| v.norm()).fold(0.0, f64::max)
                    * cd.iter().map(|v| v.norm()).fold(0.0, f64::max);
                let margin = 1e-9 * scale;
                let coef = coef.iter().zip(C5).map(|(c, n)| c / n);
                let (lo, hi) = coef.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
                    (lo.min(c), hi.max(c))
                });
                if lo > margin {
                    1
                } else if hi < -margin {
                    -1
                } else {
                    0
                }
            })
            .collect()
    }
}

/// The sweep of [`Crossings`] on the grid: a table whose ball touches the plate at one point
/// throughout defers each node to its first reading; otherwise every node is computed now. A
/// node outside `required` (the table's range, in the grid's indices) without a contact is NaN;
/// inside, it fails the sweep with its index there.
fn offset_sweep(
    spline: PlateSpline,
    r: f64,
    grid: Grid,
    required: std::ops::Range<usize>,
) -> Result<Sweep, usize> {
    let crossings = Crossings::new(spline, r, grid);
    if let Some(k) = required.clone().find(|&k| !crossings.best.has(k)) {
        return Err(k - required.start);
    }
    if crossings.one_point() {
        return Ok(Sweep::Deferred(Box::new(crossings)));
    }
    let mut ray = crossings.ray_cursor();
    let (mut r_out, mut dr_out) = (Vec::with_capacity(grid.n), Vec::with_capacity(grid.n));
    let mut shape = Shape {
        one_point: false,
        kappa_max: f64::NEG_INFINITY,
        min_polar: f64::INFINITY,
    };
    let mut nearest = crossings.best.cursor();
    for k in 0..grid.n {
        let Some(((ri, dri), kappa)) = crossings.contact(k, nearest(k), ray(k)) else {
            if required.contains(&k) {
                return Err(k - required.start);
            }
            r_out.push(f64::NAN);
            dr_out.push(f64::NAN);
            continue;
        };
        shape.kappa_max = shape.kappa_max.max(kappa);
        shape.min_polar = shape.min_polar.min(ri * ri / (ri * ri + dri * dri).sqrt());
        r_out.push(ri);
        dr_out.push(dri);
    }
    Ok(Sweep::Computed(r_out, dr_out, Some(shape)))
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
    /// The least R^2 / rho over the nodes (m): moved by less than half of it along its normal,
    /// the ball-centre curve stays a graph of the polar angle (its nodes keep their order).
    pub min_polar: f64,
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

#[inline]
fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Exact R(alpha) by the tangency rule, without the table: for tests and validation.
pub fn radius_exact(profile: &Profile, ball_radius: f64, alpha: f64) -> Option<(f64, f64)> {
    radius_at(&PlateSpline::new(profile), ball_radius, alpha)
}

/// R(alpha) on a grid with exact slopes, interpolated by cubic Hermite polynomials (C1). Its
/// nodes are either built from the plate on a uniform grid, or follow lazily from another ball's
/// table by the offset rule ([`RadiusTable::for_ball`]).
#[derive(Debug)]
pub struct RadiusTable {
    /// The range: `alpha0 + i step`, `i < n`, the grid a build for this ball has.
    alpha0: f64,
    step: f64,
    /// 1 / step.
    inv_step: f64,
    n: usize,
    ball_radius: f64,
    nodes: Nodes,
    /// Polar angle and distance from A of the plate's first and last points (for the range of a
    /// table for another ball).
    ends: [(f64, f64); 2],
    shape: Option<Shape>,
}

#[derive(Debug)]
enum Nodes {
    /// On the uniform grid, from `lead` nodes before the range to the nodes past it (the
    /// [`EXTENSION`], for the tables of smaller balls by the offset rule); the range's node `i`
    /// is node `lead + i`. Per node the bits of R, R' and the plate's curvature at the contact,
    /// R = 0 while not computed (R > 0 for every contact, NaN where a node past the range has
    /// none). A table whose ball touches the plate at one point throughout computes each of its
    /// nodes when first read (`deferred`); the others, at the build.
    Built {
        memo: Box<[AtomicU64]>,
        lead: usize,
        /// The extrema of R over the range, and over every node (located once, at the build).
        extrema: Vec<Extremum>,
        all_extrema: Vec<Extremum>,
        deferred: Option<Box<Deferred>>,
    },
    /// The nodes of the table for the ball `delta` larger than `base`'s: the base's nodes
    /// `first..first + count`, each moved by the offset rule to its own angle (a non-uniform
    /// grid that brackets the range), computed when first read: (alpha, R, R', 1 / h) bits per
    /// node, h the width of the cell from it to the next, R = 0 while not computed (R > 0 for
    /// every contact). Atomics, so that a table may be read by several threads; the values are
    /// the same whoever writes.
    Offset {
        base: Arc<RadiusTable>,
        delta: f64,
        first: usize,
        count: usize,
        memo: NodeMemory,
    },
}

/// What a built table computes its nodes from when they are first read: the sweep's crossings,
/// whose grid index `skip` is the table's node 0, and the [`Shape`] of its contacts once asked
/// (it needs every node).
#[derive(Debug)]
struct Deferred {
    crossings: Crossings,
    skip: usize,
    shape: OnceLock<Shape>,
}

/// A memo of `count` nodes of `W` values each, none computed: zeroed by the allocator, so that
/// fresh memory is not written (the pages a run never reads are never touched).
fn empty_memo<const W: usize>(count: usize) -> Box<[AtomicU64]> {
    bytemuck::zeroed_slice_box(W * count)
}

/// Store node `j`'s `W` values in a memo, the second (R) last, so that a reader who sees R sees
/// them all.
#[inline]
fn store_node<const W: usize>(memo: &[AtomicU64], j: usize, values: [f64; W]) {
    for (w, v) in values.iter().enumerate().filter(|&(w, _)| w != 1) {
        memo[W * j + w].store(v.to_bits(), Ordering::Relaxed);
    }
    memo[W * j + 1].store(values[1].to_bits(), Ordering::Release);
}

/// Node `j`'s `W` values from a memo, `None` while not computed.
#[inline(always)]
fn load_node<const W: usize>(memo: &[AtomicU64], j: usize) -> Option<[f64; W]> {
    let bits = memo[W * j + 1].load(Ordering::Acquire);
    (bits != 0).then(|| {
        std::array::from_fn(|w| match w {
            1 => f64::from_bits(bits),
            _ => f64::from_bits(memo[W * j + w].load(Ordering::Relaxed)),
        })
    })
}

/// How much smaller a ball a built table serves by the offset rule, as a fraction of its own:
/// its sweep carries nodes past its range on either side for the wider range of such a ball (3 of
/// its radii from the plate's ends), plus a few nodes for the angle the rule moves a node by.
pub const EXTENSION: f64 = 0.1;

/// Nodes past the range of the smallest ball [`EXTENSION`] serves, on either side.
const EXTENSION_NODES: usize = 8;

/// An offset table's memory: its nodes' values (four words a node, R = 0 while not computed)
/// and a bit a chunk for the chunks computed. A table done with gives it back
/// ([`RadiusTable::into_memory`]) for the next ([`RadiusTable::for_ball_with`]): a study's runs
/// on one thread then clear the few chunks a run computed, where a new table's memo is about
/// 290 kB to clear.
#[derive(Debug)]
pub struct NodeMemory {
    nodes: Box<[AtomicU64]>,
    computed: Box<[AtomicU64]>,
}

impl NodeMemory {
    /// The memory of `count` nodes, none computed.
    fn new(count: usize) -> NodeMemory {
        NodeMemory {
            nodes: empty_memo::<4>(count),
            computed: bytemuck::zeroed_slice_box(count.div_ceil(OFFSET_CHUNK).div_ceil(64)),
        }
    }

    /// Whether it holds `count` nodes (its bits then cover their chunks: made for as many).
    fn holds(&self, count: usize) -> bool {
        self.nodes.len() >= 4 * count
    }

    /// Chunk `c`'s nodes are stored.
    fn mark(&self, c: usize) {
        self.computed[c / 64].fetch_or(1 << (c % 64), Ordering::Relaxed);
    }

    /// No node computed: R = 0 in each node of the chunks marked (a node's other words are
    /// read only after its R, and written before it).
    fn clear(&mut self) {
        for (w, word) in self.computed.iter_mut().enumerate() {
            let mut bits = std::mem::take(word.get_mut());
            while bits != 0 {
                let c = 64 * w + bits.trailing_zeros() as usize;
                let first = c * OFFSET_CHUNK;
                let last = (first + OFFSET_CHUNK).min(self.nodes.len() / 4);
                for j in first..last {
                    *self.nodes[4 * j + 1].get_mut() = 0;
                }
                bits &= bits - 1;
            }
        }
    }
}

/// The grid of ball radii whose tables are built (m): any other ball's table follows from the
/// nearest one's by the offset rule, within 10 um.
pub const BALL_GRID: f64 = 20e-6;

/// Nodes of an offset table computed together ([`RadiusTable::for_ball`]).
const OFFSET_CHUNK: usize = 16;

/// Below this |z|, atan(z) for the small corrections of the offset rule is its Taylor series,
/// exact to rounding (the first term left out is below 1e-26 of z).
const ATAN_SERIES: f64 = 2e-3;

/// The offset rule (docs/model.md section 4): on the ray at angle beta the ball-centre curve of
/// ball r has radius `r0` and slope `dr0`; its point moved by `delta` along the curve's normal
/// toward A is the centre curve of ball r + delta (every one-point contact keeps its plate point
/// and normal). That point lies at angle beta + theta with radius `r1` and slope `dr1`:
/// tan(theta) = delta R' / (R (rho - delta)), r1^2 = R^2 - 2 delta R^2 / rho + delta^2, and the
/// tangent keeps its direction, so atan(R'/R), the angle between the curve's normal and the
/// ray, grows by theta as the ray turns by theta. For `N` nodes at once, (theta, r1, dr1) each:
/// one loop without branches over the nodes, which the compiler runs two nodes to an
/// instruction (the same operations on each, so the same numbers as one node at a time), then
/// `atan` where the series does not serve.
#[inline(always)]
fn offset_rule<const N: usize>(
    r0: &[f64; N],
    dr0: &[f64; N],
    delta: f64,
) -> ([f64; N], [f64; N], [f64; N]) {
    let (mut z, mut theta, mut r1, mut dr1) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    for l in 0..N {
        let (r0, dr0) = (r0[l], dr0[l]);
        let r2 = r0 * r0;
        let rho = (r2 + dr0 * dr0).sqrt();
        let inv_r = 1.0 / r0;
        let zl = delta * dr0 * inv_r / (rho - delta);
        let z2 = zl * zl;
        z[l] = zl;
        theta[l] = zl * (1.0 - z2 * (1.0 / 3.0 - z2 * (0.2 - z2 * (1.0 / 7.0))));
        r1[l] = (r2 - 2.0 * delta * r2 / rho + delta * delta).sqrt();
        let tan_l = dr0 * inv_r;
        dr1[l] = r1[l] * (tan_l + zl) / (1.0 - tan_l * zl);
    }
    for l in 0..N {
        if z[l].abs() >= ATAN_SERIES {
            theta[l] = z[l].atan();
        }
    }
    (theta, r1, dr1)
}

/// The cubic Hermite interpolant on a cell of width `h` (and its inverse `inv_h`) from (y0, d0)
/// to (y1, d1), at `t` in [0, 1]: value, slope and second derivative. In powers of t about the
/// cell's start, y0 + t (m0 + t (c2 + t c3)): y0 plus increments of the cell's size, fewer
/// operations and less rounding than the basis-function form.
#[inline(always)]
fn hermite(
    t: f64,
    (h, inv_h): (f64, f64),
    (y0, d0): (f64, f64),
    (y1, d1): (f64, f64),
) -> (f64, f64, f64) {
    let (m0, m1) = (d0 * h, d1 * h);
    let rise = y1 - y0;
    let c2 = 3.0 * rise - 2.0 * m0 - m1;
    let c3 = m0 + m1 - 2.0 * rise;
    let v = y0 + t * (m0 + t * (c2 + t * c3));
    let d = (m0 + t * (2.0 * c2 + 3.0 * t * c3)) * inv_h;
    let dd = (2.0 * c2 + 6.0 * t * c3) * (inv_h * inv_h);
    (v, d, dd)
}

/// A local extremum of R: its angle, and whether it is a maximum.
type Extremum = (f64, bool);

/// Local extrema of an interpolant in its cells `cells`, in increasing order (cell i from node
/// i to i + 1 of `len` nodes; a cell whose ends' slopes have one sign, not 0, may be left out:
/// it has none), `dr(i)` the slope at node i or a number of its sign, `alpha_at` a node's angle,
/// `slope` the interpolant's slope): `(alpha, is_max)`, in increasing alpha, each located by
/// bisection on the slope inside its cell.
fn extrema_in(
    len: usize,
    dr: impl Fn(usize) -> f64,
    cells: impl Iterator<Item = usize>,
    alpha_at: impl Fn(usize) -> f64,
    slope: impl Fn(f64) -> f64,
) -> Vec<(f64, bool)> {
    let mut out = Vec::new();
    for i in cells {
        let (d0, d1) = (dr(i), dr(i + 1));
        if d0 == 0.0 || (d0 > 0.0) == (d1 > 0.0) || d1 == 0.0 && i + 1 < len - 1 {
            if d0 == 0.0 && i > 0 && d1 != 0.0 {
                let before = dr(i - 1);
                if (before > 0.0) != (d1 > 0.0) {
                    out.push((alpha_at(i), before > 0.0));
                }
            }
            continue;
        }
        let (mut a, mut b) = (alpha_at(i), alpha_at(i + 1));
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if (slope(m) > 0.0) == (d0 > 0.0) {
                a = m;
            } else {
                b = m;
            }
        }
        out.push((0.5 * (a + b), d0 > 0.0));
    }
    out
}

impl RadiusTable {
    /// Tabulate R(alpha) over the part of the plate the ball can reach, by the sweep of
    /// `offset_sweep` (O(n) in the profile and the table), with the [`EXTENSION`]'s nodes. Where
    /// the ball touches the plate at one point throughout, the table holds the sweep's crossings
    /// and computes each node when first read (64 neighbouring nodes at a time; the values do not
    /// depend on when, or which nodes are read), so a run pays for the part of the plate it
    /// travels. The build computes only the nodes near the extrema of R: elsewhere the sign of
    /// R', all that locating them needs, follows from the plate (docs/model.md section 4).
    pub fn new(profile: &Profile, ball_radius: f64) -> Result<RadiusTable, String> {
        Self::build(profile, ball_radius, true, offset_sweep)
    }

    /// The same table by the direct tangency rule: a minimum over the plate's contacts for each
    /// table angle, every node at the build. Slower by two orders of magnitude; kept as the
    /// reference the sweep and the offset rule are tested against.
    pub fn new_direct(profile: &Profile, ball_radius: f64) -> Result<RadiusTable, String> {
        Self::build(profile, ball_radius, false, |spline, r, alphas, _| {
            let (mut rs, mut drs) = (Vec::new(), Vec::new());
            for (i, a) in alphas.enumerate() {
                let (ri, dri) = radius_at(&spline, r, a).ok_or(i)?;
                rs.push(ri);
                drs.push(dri);
            }
            Ok(Sweep::Computed(rs, drs, None))
        })
    }

    /// The table's range for a ball of `ball_radius`: 3 ball radii from the plate's ends.
    fn range_for(ends: [(f64, f64); 2], ball_radius: f64) -> (f64, f64) {
        (
            ends[0].0 + 3.0 * ball_radius / ends[0].1,
            ends[1].0 - 3.0 * ball_radius / ends[1].1,
        )
    }

    fn build<F>(
        profile: &Profile,
        ball_radius: f64,
        extend: bool,
        values: F,
    ) -> Result<RadiusTable, String>
    where
        F: FnOnce(PlateSpline, f64, Grid, std::ops::Range<usize>) -> Result<Sweep, usize>,
    {
        let spline = PlateSpline::new(profile);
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
        // the nodes a ball EXTENSION smaller needs past the range, on either side
        let (lead, trail) = if extend {
            let (e_lo, e_hi) = Self::range_for(ends, (1.0 - EXTENSION) * ball_radius);
            let past = |angle: f64| (angle / R_TABLE_STEP).ceil() as usize + EXTENSION_NODES;
            (past(a_lo - e_lo), past(e_hi - a_hi))
        } else {
            (0, 0)
        };
        let grid = Grid {
            alpha0: a_lo,
            step: R_TABLE_STEP,
            first: -(lead as isize),
            n: lead + n + trail,
            k: 0,
        };
        let sweep = values(spline, ball_radius, grid, lead..lead + n).map_err(|i| {
            format!(
                "{}: no ball contact at spring-lever angle {:.4} deg",
                profile.source,
                (a_lo + i as f64 * R_TABLE_STEP).to_degrees()
            )
        })?;
        // past the range, only the nodes up to the first without a contact
        let kept = |has: &dyn Fn(usize) -> bool| {
            let before = (0..lead).rev().take_while(|&k| has(k)).count();
            let after = (lead + n..grid.n).take_while(|&k| has(k)).count();
            (lead - before)..(lead + n + after)
        };
        let (memo, shape, deferred, kept) = match sweep {
            Sweep::Computed(r, dr, shape) => {
                let kept = kept(&|k| r[k].is_finite());
                let memo = empty_memo::<3>(kept.len());
                for (j, k) in kept.clone().enumerate() {
                    store_node(&memo, j, [0.0, r[k], dr[k]]);
                }
                (memo, shape, None, kept)
            }
            Sweep::Deferred(crossings) => {
                let kept = kept(&|k| crossings.best.has(k));
                let deferred = Deferred {
                    crossings: *crossings,
                    skip: kept.start,
                    shape: OnceLock::new(),
                };
                (
                    empty_memo::<3>(kept.len()),
                    None,
                    Some(Box::new(deferred)),
                    kept,
                )
            }
        };
        let mut table = RadiusTable {
            alpha0: a_lo,
            step: R_TABLE_STEP,
            inv_step: 1.0 / R_TABLE_STEP,
            n,
            ball_radius,
            nodes: Nodes::Built {
                memo,
                lead: lead - kept.start,
                extrema: Vec::new(),
                all_extrema: Vec::new(),
                deferred,
            },
            ends,
            shape,
        };
        let (extrema, all_extrema) = table.locate_extrema();
        if let Nodes::Built {
            extrema: e,
            all_extrema: a,
            ..
        } = &mut table.nodes
        {
            (*e, *a) = (extrema, all_extrema);
        }
        Ok(table)
    }

    /// A built table's extrema over its range, and over every node (the range's, then those of
    /// the cells before and after it). The slope's sign at a node not computed yet is its
    /// segment's ([`Crossings::slope_signs`]) where that decides it: then it is the sign the node
    /// would have, and only the nodes near an extremum are computed.
    fn locate_extrema(&self) -> (Vec<Extremum>, Vec<Extremum>) {
        self.locate_extrema_by(true)
    }

    /// [`RadiusTable::locate_extrema`], with the slopes' signs from the plate where `by_plate`
    /// (else every node read, every cell looked at: the reference the tests compare with).
    fn locate_extrema_by(&self, by_plate: bool) -> (Vec<Extremum>, Vec<Extremum>) {
        let Nodes::Built { lead, deferred, .. } = &self.nodes else {
            unreachable!("only a built table locates its extrema")
        };
        let len = self.built_len();
        // R' at node j, or its sign where the plate's segment decides it (a node whose sign is
        // open is read wherever it could end a cell with an extremum, so a table read when
        // needed computes it, as one with every node would have it)
        let signs: Vec<i8> = match deferred {
            Some(d) if by_plate => {
                let (c, segment) = (&d.crossings, d.crossings.slope_signs());
                c.best.per_node(len, d.skip, |i| segment[c.seg_of[i]])
            }
            _ => Vec::new(),
        };
        // the nodes are read one at a time: the few near each extremum, not their chunks
        let node = |j: usize| self.built_node_alone(j);
        let dr = |j: usize| match signs.get(j) {
            None | Some(0) => node(j).2,
            Some(&sign) => f64::from(sign),
        };
        // only a cell whose ends' signs differ or are open can hold an extremum: the others
        // are passed over without reading their nodes, as extrema_in would
        let open = |j: usize| {
            signs.is_empty() || {
                let (a, b) = (signs[j], signs[j + 1]);
                a == 0 || b == 0 || a != b
            }
        };
        let (lead, n) = (*lead, self.n);
        let in_range = extrema_in(
            n,
            |i| dr(lead + i),
            (0..n - 1).filter(|&i| open(lead + i)),
            |i| self.alpha0 + i as f64 * self.step,
            |a| self.eval_built(a, node).map(|e| e.1).unwrap_or(0.0),
        );
        let angle = |j: usize| self.built_angle(j);
        let slope = |a: f64| {
            let x = ((a - self.alpha0) / self.step + lead as f64).clamp(0.0, (len - 1) as f64);
            let j = (x as usize).min(len - 2);
            let cell = (self.step, 1.0 / self.step);
            let (n0, n1) = (node(j), node(j + 1));
            hermite(x - j as f64, cell, (n0.1, n0.2), (n1.1, n1.2)).1
        };
        let mut all = extrema_in(len, dr, (0..lead).filter(|&j| open(j)), angle, slope);
        all.extend_from_slice(&in_range);
        let after = (lead + n - 1..len - 1).filter(|&j| open(j));
        all.extend(extrema_in(len, dr, after, angle, slope));
        (in_range, all)
    }

    /// What the build learnt of the contacts; a table that computes its nodes when read
    /// computes them all for it, once.
    fn shape(&self) -> Option<Shape> {
        let Nodes::Built {
            deferred: Some(d), ..
        } = &self.nodes
        else {
            return self.shape;
        };
        Some(*d.shape.get_or_init(|| {
            let mut shape = Shape {
                one_point: true,
                kappa_max: f64::NEG_INFINITY,
                min_polar: f64::INFINITY,
            };
            for j in 0..self.built_len() {
                let (kappa, ri, dri) = self.built_node(j);
                if ri.is_finite() {
                    shape.kappa_max = shape.kappa_max.max(kappa);
                    shape.min_polar = shape.min_polar.min(ri * ri / (ri * ri + dri * dri).sqrt());
                }
            }
            shape
        }))
    }

    /// The table of the same plate for a ball of `ball_radius`, from this one's by the offset
    /// rule, in O(1): each of its nodes is a node of this table (or of the table this one's
    /// come from) moved by the rule, computed when first read, so it has that ball's exact R and
    /// R' at its own angle and equals the table [`RadiusTable::new`] builds for that ball to the
    /// interpolation error (1e-11 m; tested to 1e-10 m). Its range is the build's for that ball.
    /// `None` where the rule does not hold, and the ball needs a table of its own: where this
    /// ball touches the plate at two points anywhere (the new ball could reach plate this one
    /// never touches), or where the plate bends toward the ball more sharply than the larger
    /// ball fits (it would touch twice), or where the moved nodes do not reach over the range (a
    /// ball more than [`EXTENSION`] smaller), or for a table that was built without the sweep.
    /// The first table for a ball from a base whose nodes are computed when read computes all
    /// of the base's (the rule's conditions need every contact).
    pub fn for_ball(self: &Arc<Self>, ball_radius: f64) -> Option<RadiusTable> {
        self.for_ball_with(ball_radius, None)
    }

    /// [`RadiusTable::for_ball`], its nodes kept in `spare` where that is large enough (the
    /// same table: only where its memory comes from differs).
    pub fn for_ball_with(
        self: &Arc<Self>,
        ball_radius: f64,
        spare: Option<NodeMemory>,
    ) -> Option<RadiusTable> {
        let base = self.base();
        let delta = ball_radius - base.ball_radius;
        if ball_radius.is_nan() || ball_radius <= 0.0 {
            return None;
        }
        let shape = base.shape()?;
        if !shape.one_point
            || shape.kappa_max * ball_radius >= 1.0 - 1e-3
            || delta.abs() >= 0.5 * shape.min_polar
        {
            return None;
        }
        // the build's range for that ball
        let (alpha0, a_hi) = Self::range_for(base.ends, ball_radius);
        if a_hi <= alpha0 + 10.0 * R_TABLE_STEP {
            return None;
        }
        let n = ((a_hi - alpha0) / R_TABLE_STEP).floor() as usize + 1;
        let hi = alpha0 + (n - 1) as f64 * R_TABLE_STEP;
        // the base's nodes whose images bracket it
        let len = base.built_len();
        let guess = |a: f64| base.built_index(a).floor().clamp(0.0, (len - 1) as f64) as usize;
        let image = |j: usize| base.offset_node(j, delta).0;
        let mut first = guess(alpha0);
        while first > 0 && image(first) > alpha0 {
            first -= 1;
        }
        let mut last = (guess(hi) + 1).min(len - 1);
        while last < len - 1 && image(last) < hi {
            last += 1;
        }
        if image(first) > alpha0 || image(last) < hi || last < first + 1 {
            return None;
        }
        let count = last - first + 1;
        Some(RadiusTable {
            alpha0,
            step: R_TABLE_STEP,
            inv_step: 1.0 / R_TABLE_STEP,
            n,
            ball_radius,
            nodes: Nodes::Offset {
                base,
                delta,
                first,
                count,
                memo: match spare {
                    Some(memory) if memory.holds(count) => memory,
                    _ => NodeMemory::new(count),
                },
            },
            ends: self.ends,
            shape: None,
        })
    }

    /// An offset table's memory, no node computed, for the next table
    /// ([`RadiusTable::for_ball_with`]); `None` for a built table.
    pub fn into_memory(self) -> Option<NodeMemory> {
        let Nodes::Offset { mut memo, .. } = self.nodes else {
            return None;
        };
        memo.clear();
        Some(memo)
    }

    /// The ball this table is for (m).
    pub fn ball_radius(&self) -> f64 {
        self.ball_radius
    }

    /// The built table this one's nodes come from: itself, if built.
    pub fn base(self: &Arc<Self>) -> Arc<RadiusTable> {
        match &self.nodes {
            Nodes::Built { .. } => self.clone(),
            Nodes::Offset { base, .. } => base.clone(),
        }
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

    /// A built table's nodes, past its range included.
    fn built_len(&self) -> usize {
        match &self.nodes {
            Nodes::Built { memo, .. } => memo.len() / 3,
            Nodes::Offset { .. } => unreachable!("a built table's"),
        }
    }

    /// The position of `alpha` on a built table's nodes, past its range included (node j at j).
    #[inline]
    fn built_index(&self, alpha: f64) -> f64 {
        let Nodes::Built { lead, .. } = &self.nodes else {
            unreachable!("a built table's")
        };
        (alpha - self.alpha0) * self.inv_step + *lead as f64
    }

    /// A built table's node `j` (past its range included): the plate's curvature at the
    /// contact, R and R' (computed if not yet).
    #[inline(always)]
    fn built_node(&self, j: usize) -> (f64, f64, f64) {
        let Nodes::Built { memo, .. } = &self.nodes else {
            unreachable!("a built table's")
        };
        match load_node::<3>(memo, j) {
            Some([kappa, r, dr]) => (kappa, r, dr),
            None => self.compute_built_chunk(j),
        }
    }

    /// A built table's node `j` not computed yet: the nodes of its block of rays at once (a run
    /// reads neighbouring nodes), each by [`RadiusTable::deferred_node`], stored in the memo.
    #[cold]
    #[inline(never)]
    fn compute_built_chunk(&self, j: usize) -> (f64, f64, f64) {
        let Nodes::Built {
            memo,
            deferred: Some(d),
            ..
        } = &self.nodes
        else {
            unreachable!("a table that computes its nodes when read")
        };
        let c = &d.crossings;
        let g = c.grid.first + (j + d.skip) as isize;
        let block = g.div_euclid(RAY_BLOCK) * RAY_BLOCK;
        let sc = c.ray_block(block);
        let mut out = (0.0, 0.0, 0.0);
        // the block's nodes: grid indices k, the table's jj = k - skip
        let len = self.built_len() as isize;
        let mut nearest = c.best.cursor();
        for m in 0..RAY_BLOCK {
            let k = block + m - c.grid.first;
            let jj = k - d.skip as isize;
            if jj < 0 {
                continue;
            }
            if jj >= len {
                break;
            }
            let (k, jj) = (k as usize, jj as usize);
            let node = self.deferred_node(c, k, nearest(k), c.ray(sc, m as usize), jj);
            store_node(memo, jj, [node.0, node.1, node.2]);
            if jj == j {
                out = node;
            }
        }
        out
    }

    /// A built table's node `j` (past its range included), computed alone if not yet: for
    /// reads that skip about the table (the build's search for extrema), where computing each
    /// node's chunk would compute many nodes never read. The same node as
    /// [`RadiusTable::built_node`]'s: the same ray from its block's angle, the same contact.
    fn built_node_alone(&self, j: usize) -> (f64, f64, f64) {
        let Nodes::Built { memo, deferred, .. } = &self.nodes else {
            unreachable!("a built table's")
        };
        if let Some([kappa, r, dr]) = load_node::<3>(memo, j) {
            return (kappa, r, dr);
        }
        let Some(d) = deferred else {
            unreachable!("a table that computes its nodes when read")
        };
        let (c, k) = (&d.crossings, j + d.skip);
        let node = self.deferred_node(c, k, c.best.cursor()(k), c.ray_cursor()(k), j);
        store_node(memo, j, [node.0, node.1, node.2]);
        node
    }

    /// A deferred node: grid node `k` (ray `u`, nearest crossing `nearest`) as the table's node
    /// `j`. A crossing of the ray with the offset curve is a contact; should the Newton
    /// iteration not reach one, the direct rule decides.
    #[inline]
    fn deferred_node(
        &self,
        c: &Crossings,
        k: usize,
        nearest: Option<usize>,
        u: Vector2<f64>,
        j: usize,
    ) -> (f64, f64, f64) {
        match c.contact(k, nearest, u) {
            Some(((ri, dri), kappa)) => (kappa, ri, dri),
            None => radius_at(&c.spline, c.r, self.built_angle(j))
                .map_or((f64::NAN, f64::NAN, f64::NAN), |(ri, dri)| {
                    (f64::NAN, ri, dri)
                }),
        }
    }

    /// A built table's node `j` (past its range included) moved by the offset rule for a ball
    /// `delta` larger: its angle, R and R' there.
    #[inline]
    fn offset_node(&self, j: usize, delta: f64) -> (f64, f64, f64) {
        let (_, r0, dr0) = self.built_node(j);
        let ([theta], [r1], [dr1]) = offset_rule(&[r0], &[dr0], delta);
        (self.built_angle(j) + theta, r1, dr1)
    }

    /// The angle of a built table's node `j` (past its range included).
    #[inline]
    fn built_angle(&self, j: usize) -> f64 {
        let Nodes::Built { lead, .. } = &self.nodes else {
            unreachable!("a built table's")
        };
        self.alpha0 + (j as f64 - *lead as f64) * self.step
    }

    /// The number of nodes.
    fn len(&self) -> usize {
        match &self.nodes {
            Nodes::Built { .. } => self.n,
            Nodes::Offset { count, .. } => *count,
        }
    }

    /// Angle, R and R' at node `i` (of the range, for a built table).
    #[inline(always)]
    fn node(&self, i: usize) -> (f64, f64, f64) {
        match &self.nodes {
            Nodes::Built { lead, .. } => {
                let (_, r, dr) = self.built_node(lead + i);
                (self.alpha0 + i as f64 * self.step, r, dr)
            }
            Nodes::Offset { .. } => {
                let [alpha, r, dr, _] = self.offset_table_node(i);
                (alpha, r, dr)
            }
        }
    }

    /// An offset table's node `i`: its angle, R, R' and the inverse width of the cell from it
    /// to the next (computed if not yet).
    #[inline(always)]
    fn offset_table_node(&self, i: usize) -> [f64; 4] {
        let Nodes::Offset { memo, .. } = &self.nodes else {
            unreachable!("an offset table's")
        };
        match load_node::<4>(&memo.nodes, i) {
            Some(node) => node,
            None => self.compute_offset_chunk(i),
        }
    }

    /// An offset table's node `i` not computed yet: its chunk at once (a run reads neighbouring
    /// nodes), stored in the memo. The base's nodes of the chunk and the one after it (for the
    /// width of the chunk's last cell) are moved together by the rule.
    #[cold]
    #[inline(never)]
    fn compute_offset_chunk(&self, i: usize) -> [f64; 4] {
        let Nodes::Offset {
            base,
            delta,
            first,
            count,
            memo,
        } = &self.nodes
        else {
            unreachable!("only an offset table computes its nodes")
        };
        let start = i - i % OFFSET_CHUNK;
        let end = (start + OFFSET_CHUNK).min(*count);
        let moved = (end + 1).min(*count) - start;
        // lanes past the table's end keep a harmless R = 1, R' = 0
        let (mut r0, mut dr0) = ([1.0; OFFSET_CHUNK + 1], [0.0; OFFSET_CHUNK + 1]);
        for l in 0..moved {
            (_, r0[l], dr0[l]) = base.built_node(first + start + l);
        }
        let (theta, r1, dr1) = offset_rule(&r0, &dr0, *delta);
        let alpha: [f64; OFFSET_CHUNK + 1] =
            std::array::from_fn(|l| base.built_angle(first + start + l) + theta[l]);
        // every cell's inverse width in one loop without branches (two to an instruction); the
        // table's last node starts no cell
        let mut inv_h: [f64; OFFSET_CHUNK] =
            std::array::from_fn(|l| 1.0 / (alpha[l + 1] - alpha[l]));
        inv_h[moved - 1..].fill(f64::NAN);
        let mut out = [0.0; 4];
        for l in 0..end - start {
            let node = [alpha[l], r1[l], dr1[l], inv_h[l]];
            store_node(&memo.nodes, start + l, node);
            if start + l == i {
                out = node;
            }
        }
        memo.mark(start / OFFSET_CHUNK);
        out
    }

    /// Every node: its angle, R and R' (computing those not computed yet).
    pub fn nodes(&self) -> Vec<(f64, f64, f64)> {
        (0..self.len()).map(|i| self.node(i)).collect()
    }

    /// R at every node (computing those not computed yet).
    pub fn r_values(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.node(i).1).collect()
    }

    /// R' at every node (computing those not computed yet).
    pub fn dr_values(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.node(i).2).collect()
    }

    /// Range of spring-lever angles covered.
    pub fn alpha_range(&self) -> (f64, f64) {
        (self.alpha0, self.alpha0 + (self.n - 1) as f64 * self.step)
    }

    /// R, dR/dalpha, d2R/dalpha2 at `alpha`, or `None` outside the table.
    #[inline]
    pub fn eval(&self, alpha: f64) -> Option<(f64, f64, f64)> {
        let x = self.position(alpha)?;
        let last = (self.n - 1) as f64;
        match &self.nodes {
            Nodes::Built { lead, .. } => Some(self.hermite_built(*lead, x, |j| self.built_node(j))),
            Nodes::Offset {
                base, first, count, ..
            } => {
                // the cell of the moved nodes around alpha: near the base's cell (the rule
                // moves a node by less than a cell), then stepped to it
                let alpha = alpha.clamp(self.alpha0, self.alpha0 + last * self.step);
                // (truncation is the floor where it matters: below 0 the cell is 0 either way)
                let guess = base.built_index(alpha) as isize - *first as isize;
                let mut i = guess.clamp(0, *count as isize - 2) as usize;
                let node = |i| self.offset_table_node(i);
                let (mut a, mut b) = (node(i), node(i + 1));
                while alpha < a[0] && i > 0 {
                    i -= 1;
                    (a, b) = (node(i), a);
                }
                while alpha > b[0] && i + 2 < *count {
                    i += 1;
                    (a, b) = (b, node(i + 1));
                }
                let [a0, r0, dr0, inv_h] = a;
                Some(hermite(
                    (alpha - a0) * inv_h,
                    (b[0] - a0, inv_h),
                    (r0, dr0),
                    (b[1], b[2]),
                ))
            }
        }
    }

    /// A built table's interpolant at `x` (its position on the range's nodes, within them), from
    /// the nodes `node` reads (`lead`: the nodes before the range).
    #[inline(always)]
    fn hermite_built(
        &self,
        lead: usize,
        x: f64,
        node: impl Fn(usize) -> (f64, f64, f64),
    ) -> (f64, f64, f64) {
        let i = (x as usize).min(self.n - 2);
        let j = lead + i;
        let (n0, n1) = (node(j), node(j + 1));
        hermite(
            x - i as f64,
            (self.step, self.inv_step),
            (n0.1, n0.2),
            (n1.1, n1.2),
        )
    }

    /// `alpha`'s position on the range's nodes (node i at i), within them, or `None` outside
    /// the table.
    #[inline(always)]
    fn position(&self, alpha: f64) -> Option<f64> {
        let last = (self.n - 1) as f64;
        let x = (alpha - self.alpha0) * self.inv_step;
        // the range's own ends, `alpha_range()`, may round to just outside it
        (x >= -1e-9 && x <= last + 1e-9).then(|| x.clamp(0.0, last))
    }

    /// [`RadiusTable::eval`] of a built table with its nodes read by `node`.
    fn eval_built(
        &self,
        alpha: f64,
        node: impl Fn(usize) -> (f64, f64, f64),
    ) -> Option<(f64, f64, f64)> {
        let Nodes::Built { lead, .. } = &self.nodes else {
            unreachable!("a built table's")
        };
        Some(self.hermite_built(*lead, self.position(alpha)?, node))
    }

    /// Local extrema of R: `(alpha, is_max)`, located on the interpolant, in increasing alpha.
    /// An offset table's are its base's inside its range: where R' = 0 the curve's normal is
    /// the ray, so the offset rule keeps the angle (theta = 0) and moves R by -delta.
    pub fn extrema(&self) -> Vec<(f64, bool)> {
        match &self.nodes {
            Nodes::Built { extrema, .. } => extrema.clone(),
            Nodes::Offset { base, .. } => {
                let Nodes::Built { all_extrema, .. } = &base.nodes else {
                    unreachable!("an offset table's base is built")
                };
                let (lo, hi) = self.alpha_range();
                all_extrema
                    .iter()
                    .filter(|e| e.0 >= lo && e.0 <= hi)
                    .copied()
                    .collect()
            }
        }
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

    /// The shipped plate with Gaussian noise of `sigma` (m) on y, as a measured plate, and the
    /// same fitted by the smoothing spline.
    fn measured_plates(sigma: f64, seed: u64) -> [Profile; 2] {
        let mut rng = crate::random::Random::new(seed);
        let text = std::fs::read_to_string(
            crate::physics::default_resources_dir().join("detent_profile.csv"),
        )
        .unwrap();
        let mut noisy = String::from("x_mm,y_mm\n");
        for line in text.lines().skip(1) {
            let (x, y) = line.split_once(',').unwrap();
            let y: f64 = y.parse().unwrap();
            noisy += &format!("{x},{:.6}\n", y + sigma * 1e3 * rng.normal());
        }
        let raw = Profile::parse(&noisy, "measured").unwrap();
        let smoothed = crate::physics::smoothing::smooth_profile(&raw, sigma);
        [raw, smoothed]
    }

    /// How many of a built table's nodes are computed.
    fn computed_nodes(t: &RadiusTable) -> usize {
        let Nodes::Built { memo, .. } = &t.nodes else {
            unreachable!()
        };
        (0..t.built_len())
            .filter(|&j| load_node::<3>(memo, j).is_some())
            .count()
    }

    /// Plates and balls with one-point contact throughout: the shipped plate for four balls, a
    /// notched plate, and measured plates raw and smoothed.
    fn one_point_plates() -> Vec<(Profile, f64)> {
        let shipped = default_profile();
        let notched = notched_plate(
            &[(48.0, 6.0, -1.2), (55.0, 2.0, -0.4), (62.0, 6.0, -1.2)],
            |x| (1.0 - x * x).powi(2),
        );
        let mut plates = vec![(notched, 0.0015)];
        for ball in [0.0005, 0.001, 0.0015, 0.0025] {
            plates.push((shipped.clone(), ball));
        }
        for (sigma, seed) in [(2e-6, 1), (5e-6, 2)] {
            for plate in measured_plates(sigma, seed) {
                plates.push((plate, 0.0015));
            }
        }
        plates
    }

    #[test]
    fn a_table_read_when_needed_locates_the_extrema_that_every_node_gives_bit_for_bit() {
        let plates = one_point_plates();
        let mut deferred = 0;
        for (k, (plate, ball)) in plates.iter().enumerate() {
            let table = RadiusTable::new(plate, *ball).unwrap();
            let Nodes::Built {
                extrema,
                all_extrema,
                deferred: d,
                ..
            } = &table.nodes
            else {
                unreachable!()
            };
            let (extrema, all_extrema) = (extrema.clone(), all_extrema.clone());
            if d.is_some() {
                deferred += 1;
                // the build computed the nodes near the extrema, few of all
                let computed = computed_nodes(&table);
                assert!(
                    computed * 5 < table.built_len(),
                    "plate {k}: the build computed {computed} of {} nodes",
                    table.built_len()
                );
            }
            // with every node computed, the same extrema, bit for bit
            (0..table.built_len()).for_each(|j| {
                table.built_node(j);
            });
            assert_eq!(computed_nodes(&table), table.built_len());
            let (again, all_again) = table.locate_extrema();
            assert_eq!(extrema, again, "plate {k}");
            assert_eq!(all_extrema, all_again, "plate {k}");
            // and the same as every cell looked at with every node's own slope (no sign from
            // the plate, no cell passed over)
            let (by_nodes, all_by_nodes) = table.locate_extrema_by(false);
            assert_eq!(extrema, by_nodes, "plate {k}");
            assert_eq!(all_extrema, all_by_nodes, "plate {k}");
            assert!(extrema.len() >= 9, "plate {k}: {} extrema", extrema.len());
        }
        assert!(deferred >= 6, "{deferred} tables read when needed");
    }

    #[test]
    fn the_nearest_crossings_found_without_the_pass_are_the_passs_on_every_plate() {
        let mut plates = one_point_plates();
        plates.push((notched_plate(&[(55.0, 2.0, -0.4)], |x| 1.0 - x * x), 0.003));
        let mut monotone = 0;
        for (k, (plate, ball)) in plates.iter().enumerate() {
            let table = RadiusTable::new(plate, *ball).unwrap();
            let Nodes::Built {
                deferred: Some(d), ..
            } = &table.nodes
            else {
                continue;
            };
            let c = &d.crossings;
            let (best, _, second) = c.pass(&c.angles());
            assert!(second.is_empty(), "plate {k}");
            if matches!(c.best, Nearest::Monotone(_)) {
                monotone += 1;
            }
            for (i, &j) in best.iter().enumerate() {
                let pass = (j != NO_CROSSING).then_some(j as usize);
                assert_eq!(c.best.of(i), pass, "plate {k}, node {i}");
            }
        }
        // the shipped plate for every ball, and the measured plates
        assert!(monotone >= 6, "{monotone} plates without the pass");
    }

    #[test]
    fn a_table_read_when_needed_has_the_same_nodes_whichever_are_read_first() {
        let prof = default_profile();
        let ascending = RadiusTable::new(&prof, 0.0015).unwrap();
        let scattered = RadiusTable::new(&prof, 0.0015).unwrap();
        let n = scattered.built_len();
        // every 7th node from the top, then the rest
        for j in (0..n).rev().step_by(7) {
            scattered.built_node(j);
        }
        let nodes = |t: &RadiusTable| -> Vec<(u64, u64, u64)> {
            (0..n)
                .map(|j| {
                    let v = t.built_node(j);
                    (v.0.to_bits(), v.1.to_bits(), v.2.to_bits())
                })
                .collect()
        };
        assert_eq!(nodes(&ascending), nodes(&scattered));
        assert_eq!(ascending.shape(), scattered.shape());
    }

    #[test]
    fn a_node_computed_alone_is_the_node_its_chunk_computes_bit_for_bit() {
        let prof = default_profile();
        let bits = |v: (f64, f64, f64)| (v.0.to_bits(), v.1.to_bits(), v.2.to_bits());
        for ball in [0.0015, 0.00124] {
            let (alone, chunks) = (
                RadiusTable::new(&prof, ball).unwrap(),
                RadiusTable::new(&prof, ball).unwrap(),
            );
            let n = chunks.built_len();
            let Nodes::Built {
                deferred: Some(d), ..
            } = &chunks.nodes
            else {
                panic!("ball {ball}: the shipped plate's table computes its nodes when read")
            };
            // every chunk computed whole, over the nodes the build computed alone
            let block =
                |j: usize| (d.crossings.grid.first + (j + d.skip) as isize).div_euclid(RAY_BLOCK);
            for j in 0..n {
                if j == 0 || block(j) != block(j - 1) {
                    chunks.compute_built_chunk(j);
                }
            }
            // every node alone, from the top down
            for j in (0..n).rev() {
                alone.built_node_alone(j);
            }
            assert_eq!(computed_nodes(&alone), n);
            for j in 0..n {
                assert_eq!(
                    bits(alone.built_node(j)),
                    bits(chunks.built_node(j)),
                    "ball {ball}, node {j}"
                );
            }
        }
    }

    #[test]
    fn an_offset_tables_nodes_moved_a_chunk_at_a_time_are_the_rule_on_each_node_bit_for_bit() {
        let prof = default_profile();
        let base = Arc::new(RadiusTable::new(&prof, 0.0015).unwrap());
        for ball in [0.0015 - 9e-6, 0.0015 + 7e-6] {
            let table = base.for_ball(ball).unwrap();
            let Nodes::Offset {
                first,
                count,
                delta,
                ..
            } = table.nodes
            else {
                unreachable!()
            };
            // chunks computed out of order: every 5th node from the top first
            for i in (0..count).rev().step_by(5) {
                table.offset_table_node(i);
            }
            for i in 0..count {
                let [alpha, r, dr, inv_h] = table.offset_table_node(i);
                let alone = base.offset_node(first + i, delta);
                let bits = |v: (f64, f64, f64)| (v.0.to_bits(), v.1.to_bits(), v.2.to_bits());
                assert_eq!(bits((alpha, r, dr)), bits(alone), "node {i} of ball {ball}");
                if i + 1 < count {
                    let next = base.offset_node(first + i + 1, delta).0;
                    assert_eq!(inv_h.to_bits(), (1.0 / (next - alpha)).to_bits());
                } else {
                    assert!(inv_h.is_nan(), "the last node starts no cell");
                }
            }
        }
    }

    #[test]
    fn an_offset_table_in_the_memory_of_the_one_before_is_the_fresh_table_bit_for_bit() {
        let prof = default_profile();
        let base = Arc::new(RadiusTable::new(&prof, 0.0015).unwrap());
        let nodes = |t: &RadiusTable| -> Vec<[u64; 4]> {
            let Nodes::Offset { count, .. } = t.nodes else {
                unreachable!()
            };
            (0..count)
                .map(|i| t.offset_table_node(i).map(f64::to_bits))
                .collect()
        };
        let computed = |t: &RadiusTable| {
            let Nodes::Offset { memo, count, .. } = &t.nodes else {
                unreachable!()
            };
            (0..*count)
                .filter(|&j| load_node::<4>(&memo.nodes, j).is_some())
                .count()
        };
        // a table that read part of its range, as a run does, then gives its memory on
        let before = base.for_ball(0.0015 + 6e-6).unwrap();
        let (lo, hi) = before.alpha_range();
        for k in 0..=200 {
            before.eval(lo + (hi - lo) * (0.3 + 0.2 * k as f64 / 200.0));
        }
        assert!(computed(&before) > 0);
        let mut spare = before.into_memory();
        for ball in [0.0015 - 8e-6, 0.0015 + 3e-6, 0.0015 - 1e-6] {
            let table = base.for_ball_with(ball, spare.take()).unwrap();
            assert_eq!(
                computed(&table),
                0,
                "no node of ball {ball} computed before read"
            );
            let fresh = base.for_ball(ball).unwrap();
            assert_eq!(nodes(&table), nodes(&fresh), "ball {ball}");
            spare = table.into_memory();
        }
        // memory too small for the table: a fresh memo of its own
        let small = base.for_ball_with(0.0015 + 2e-6, Some(NodeMemory::new(3)));
        let Some(Nodes::Offset { memo, count, .. }) = small.map(|t| t.nodes) else {
            unreachable!()
        };
        assert_eq!(memo.nodes.len(), 4 * count);
    }

    #[test]
    fn the_offset_rule_takes_the_arc_tangent_where_its_series_is_not_exact() {
        // (R, R', delta): small corrections, a plate steep enough for the series to stop
        // serving, and a flat ray (theta = 0)
        let cases = [
            (0.03, 0.004, 7e-6),
            (0.01, 0.01, 1e-3),
            (0.01, -0.02, 5e-4),
            (0.03, 0.0, 9e-6),
        ];
        let r0 = cases.map(|c| c.0);
        let dr0 = cases.map(|c| c.1);
        for (l, &(r, dr, delta)) in cases.iter().enumerate() {
            let (theta, r1, dr1) = offset_rule(&r0, &dr0, delta);
            let ([theta1], [r11], [dr11]) = offset_rule(&[r], &[dr], delta);
            assert_eq!(
                (theta[l].to_bits(), r1[l].to_bits(), dr1[l].to_bits()),
                (theta1.to_bits(), r11.to_bits(), dr11.to_bits()),
                "a node among others is moved as alone"
            );
            // tan(theta) = delta R' / (R (rho - delta)), r1^2 = R^2 - 2 delta R^2 / rho + delta^2
            let rho = (r * r + dr * dr).sqrt();
            let z = delta * dr / (r * (rho - delta));
            assert!(
                (theta1 - z.atan()).abs() <= 2e-16 * z.abs(),
                "theta {theta1} against atan {}",
                z.atan()
            );
            let r1_sq = r * r - 2.0 * delta * r * r / rho + delta * delta;
            assert!((r11 * r11 - r1_sq).abs() <= 1e-15 * r1_sq);
        }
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
