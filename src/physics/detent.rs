//! The gear shifter's detent: the radius table of its plate and ball ([`super::radius`]), the
//! gears and crests found on it, and the spring's normal force and shift torque (docs/model.md
//! sections 4 and 7).

use super::params::DetentParams;
use super::profile::{Dimensions, Profile};
pub use super::radius::{
    radius_exact, NodeMemory, RadiusTable, Shape, BALL_GRID, EXTENSION, R_TABLE_STEP,
};
use std::collections::{HashMap, VecDeque};
use std::sync::Arc;

/// A gear notch or a crest between two gears, in lever angle.
#[derive(Clone, Debug, PartialEq)]
pub struct Gear {
    pub name: String,
    /// Lever angle of the notch (rad).
    pub notch: f64,
    /// How far the ball climbs to leave the notch, on the easier side (m of ball-centre travel).
    pub depth: f64,
}

/// Where a plate's table comes from.
enum Base {
    Own(RadiusTable),
    Grid(Arc<RadiusTable>),
}

/// Names of the gears in order of decreasing lever angle when the plate has five notches.
const GEAR_NAMES: [&str; 5] = ["P", "R", "N", "D", "S"];

/// The detent of a shifter: radius table, parameters, gears and crests.
#[derive(Clone, Debug)]
pub struct Detent {
    pub params: DetentParams,
    /// R(alpha): shared between detents of one plate and ball.
    pub table: Arc<RadiusTable>,
    /// Gears in order of decreasing lever angle (P first).
    pub gears: Vec<Gear>,
    /// Lever angles of the crests between consecutive gears (decreasing).
    pub crests: Vec<f64>,
    /// Notches too shallow to be gears, if the plate has any.
    pub minor: Option<MinorNotches>,
}

/// Detent quantities at one lever angle (docs/model.md section 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DetentState {
    /// Ball-centre radius R (m).
    pub r: f64,
    /// dR/dq = dR/dalpha (m/rad).
    pub dr: f64,
    /// Spring force F (N).
    pub force: f64,
    /// Normal-force torque tau_e = F R' (N m).
    pub tau_e: f64,
    /// Friction torque bound mu N (r + R cos lambda) (N m).
    pub tau_f_max: f64,
    /// Spring energy U (J).
    pub energy: f64,
}

impl DetentState {
    /// Transmission angle lambda (rad): tan(lambda) = R' / R.
    pub fn lambda(&self) -> f64 {
        (self.dr / self.r).atan()
    }
}

/// Maxima of R that are too shallow to be gears: noise, a micro-notch, a dent in the flank.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinorNotches {
    pub count: usize,
    /// The deepest of them (m of ball-centre travel).
    pub largest_depth: f64,
}

/// A notch of the plate: a maximum of R and its depth (topographic prominence).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Notch {
    alpha: f64,
    depth: f64,
}

/// The depth of every maximum of `r` (samples in increasing alpha): how far the ball must climb
/// to leave it toward a deeper notch or the plate's end, on the easier side. This is the
/// topographic prominence of the maximum; the shallower notch of two that a low crest
/// separates is the one that loses its depth.
fn notch_depths(maxima: &[(f64, f64)], minima: &[(f64, f64)], ends: (f64, f64)) -> Vec<Notch> {
    // the crest (lowest R) between two angles, and the plate's ends as crests
    let lowest = |lo: f64, hi: f64| {
        minima
            .iter()
            .filter(|m| m.0 > lo && m.0 < hi)
            .map(|m| m.1)
            .fold(f64::INFINITY, f64::min)
    };
    maxima
        .iter()
        .enumerate()
        .map(|(i, &(alpha, r))| {
            let left = maxima[..i].iter().rev().find(|m| m.1 > r);
            let right = maxima[i + 1..].iter().find(|m| m.1 > r);
            let base_left = match left {
                Some(m) => lowest(m.0, alpha),
                None => lowest(f64::NEG_INFINITY, alpha).min(ends.0),
            };
            let base_right = match right {
                Some(m) => lowest(alpha, m.0),
                None => lowest(alpha, f64::INFINITY).min(ends.1),
            };
            Notch {
                alpha,
                depth: r - base_left.max(base_right),
            }
        })
        .collect()
}

impl Detent {
    /// Build the detent of a plate: the radius table (of the smoothed plate when
    /// `params.profile_noise` > 0), the gears (notches at least `params.min_depth` deep) and the
    /// crests between them. Errors name the profile.
    pub fn new(profile: &Profile, params: DetentParams) -> Result<Detent, String> {
        let table = Detent::plate_table(profile, &params)?;
        Detent::from_table(Arc::new(table), params, &profile.source)
    }

    /// The radius table of a plate for `params`' ball and measurement noise, after the checks
    /// that need the shifter's dimensions. The other parameters do not change it. A ball off the
    /// grid of [`BALL_GRID`] takes its table from the table of the nearest ball on it by the
    /// offset rule (within half a grid step; the table is built where the rule does not hold),
    /// so that every path (the CLI, the FMU, the study) gets the same table for the same ball,
    /// and a study of an uncertain ball shares the few tables on the grid.
    pub fn plate_table(profile: &Profile, params: &DetentParams) -> Result<RadiusTable, String> {
        match Self::plate_base(profile, params)? {
            Base::Own(t) => Ok(t),
            Base::Grid(base) => Ok(base
                .for_ball(params.ball_radius)
                .map(Ok)
                .unwrap_or_else(|| Self::build_table(profile, params))?),
        }
    }

    /// The grid ball of `ball_radius` (m), if it is off the grid.
    pub fn grid_ball(ball_radius: f64) -> Option<f64> {
        let on = (ball_radius / BALL_GRID).round() * BALL_GRID;
        (on > 0.0 && (on - ball_radius).abs() > 1e-12 * ball_radius).then_some(on)
    }

    /// The table the plate's table for `params` comes from: its own (a ball on the grid), or the
    /// grid ball's.
    fn plate_base(profile: &Profile, params: &DetentParams) -> Result<Base, String> {
        params.validate().map_err(|e| e.to_string())?;
        profile
            .check_dimensions(params.ball_radius, params.r0)
            .map_err(|e| e.to_string())?;
        match Self::grid_ball(params.ball_radius) {
            None => Self::build_table(profile, params).map(Base::Own),
            Some(on) => {
                let grid = DetentParams {
                    ball_radius: on,
                    ..*params
                };
                match Self::build_table(profile, &grid) {
                    Ok(t) => Ok(Base::Grid(Arc::new(t))),
                    // the grid ball does not fit where this one does: its own table
                    Err(_) => Self::build_table(profile, params).map(Base::Own),
                }
            }
        }
    }

    fn build_table(profile: &Profile, params: &DetentParams) -> Result<RadiusTable, String> {
        if params.profile_noise > 0.0 {
            let smoothed = super::smoothing::smooth_profile(profile, params.profile_noise);
            RadiusTable::new(&smoothed, params.ball_radius)
        } else {
            RadiusTable::new(profile, params.ball_radius)
        }
    }

    /// The table [`Detent::plate_table`] gives for `params`, taken from `near` (a table of the
    /// same plate and measurement noise) where that is the grid ball's table it would start
    /// from: then in O(1). Otherwise the same as `plate_table`. `dims` is the plate's
    /// [`Profile::dimensions`] (found once for the many shifters of a study); a table that
    /// follows from `near` keeps its nodes in `spare` where given ([`Detent::into_memory`]).
    pub fn plate_table_from(
        near: &Arc<RadiusTable>,
        profile: &Profile,
        dims: &Dimensions,
        params: &DetentParams,
        spare: Option<NodeMemory>,
    ) -> Result<Arc<RadiusTable>, String> {
        if near.ball_radius() == params.ball_radius {
            return Ok(near.clone());
        }
        if Self::grid_ball(params.ball_radius) == Some(near.base_ball_radius()) {
            params.validate().map_err(|e| e.to_string())?;
            profile
                .check_dimensions_with(dims, params.ball_radius, params.r0)
                .map_err(|e| e.to_string())?;
            if let Some(t) = near.for_ball_with(params.ball_radius, spare) {
                return Ok(Arc::new(t));
            }
        }
        Detent::plate_table(profile, params).map(Arc::new)
    }

    /// The memory of this detent's table's nodes for the next table
    /// ([`Detent::plate_table_from`]), where nothing else holds the detent or its table and the
    /// table follows from another's ([`RadiusTable::into_memory`]).
    pub fn into_memory(self: Arc<Self>) -> Option<NodeMemory> {
        let table = Arc::try_unwrap(self).ok()?.table;
        Arc::try_unwrap(table).ok()?.into_memory()
    }

    /// The detent of a radius table built for `params`' plate and ball (`params.ball_radius`,
    /// `params.profile_noise`): the gears and crests for the other parameters. This is cheap
    /// (the table's extrema), so a study that varies the spring, the friction or the offset
    /// shares one table. `source` names the plate in errors.
    pub fn from_table(
        table: Arc<RadiusTable>,
        params: DetentParams,
        source: &str,
    ) -> Result<Detent, String> {
        params.validate().map_err(|e| e.to_string())?;
        let ext = table.extrema();
        let (a_lo, a_hi) = table.alpha_range();
        let r_at = |a: f64| {
            let inside = a.clamp(a_lo, a_hi);
            table.eval(inside).expect("clamped into the table").0
        };
        let maxima: Vec<(f64, f64)> = ext
            .iter()
            .filter(|e| e.1)
            .map(|e| (e.0, r_at(e.0)))
            .collect();
        let minima: Vec<(f64, f64)> = ext
            .iter()
            .filter(|e| !e.1)
            .map(|e| (e.0, r_at(e.0)))
            .collect();
        let depths = notch_depths(&maxima, &minima, (r_at(a_lo), r_at(a_hi)));
        // Gears are the notches deep enough to be one, in decreasing lever angle (P first)
        let mut gear_notches: Vec<Notch> = depths
            .iter()
            .filter(|n| n.depth >= params.min_depth)
            .copied()
            .collect();
        gear_notches.reverse();
        let gear_alphas: Vec<f64> = gear_notches.iter().map(|n| n.alpha).collect();
        let minor: Vec<&Notch> = depths
            .iter()
            .filter(|n| n.depth < params.min_depth)
            .collect();
        let minor = (!minor.is_empty()).then(|| MinorNotches {
            count: minor.len(),
            largest_depth: minor.iter().map(|n| n.depth).fold(0.0, f64::max),
        });
        if gear_alphas.len() < 2 {
            let deepest = depths.iter().map(|n| n.depth).fold(0.0, f64::max);
            return Err(format!(
                "{}: the plate has {} gear notch{} at least {:.3} mm deep (detent_min_depth), a shifter needs two or more (its deepest notch is {:.4} mm)",
                source,
                gear_alphas.len(),
                if gear_alphas.len() == 1 { "" } else { "es" },
                params.min_depth * 1e3,
                deepest * 1e3
            ));
        }
        // each crest: the lowest R between two consecutive gears
        let crests = gear_alphas
            .windows(2)
            .map(|w| {
                minima
                    .iter()
                    .filter(|m| m.0 < w[0] && m.0 > w[1])
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .map(|m| m.0 + params.offset)
                    .ok_or_else(|| format!("{}: no crest between two notches", source))
            })
            .collect::<Result<Vec<f64>, String>>()?;
        let named = gear_alphas.len() == GEAR_NAMES.len();
        let gears = gear_notches
            .iter()
            .enumerate()
            .map(|(i, n)| Gear {
                name: if named {
                    GEAR_NAMES[i].to_string()
                } else {
                    format!("G{}", i + 1)
                },
                notch: n.alpha + params.offset,
                depth: n.depth,
            })
            .collect::<Vec<Gear>>();
        let (q_lo, q_hi) = (a_lo + params.offset, a_hi + params.offset);
        let (stop_s, stop_p) = (q_lo + params.end_stop_margin, q_hi - params.end_stop_margin);
        let (first, last) = (gears[0].notch, gears[gears.len() - 1].notch);
        if stop_p <= first || stop_s >= last {
            return Err(format!(
                "{}: end_stop_margin = {:.4} deg puts the end stops at {:.4} and {:.4} deg, not beyond the first and last gears' notches at {:.4} and {:.4} deg (the plate's travel is {:.4} to {:.4} deg)",
                source,
                params.end_stop_margin.to_degrees(),
                stop_p.to_degrees(),
                stop_s.to_degrees(),
                first.to_degrees(),
                last.to_degrees(),
                q_hi.to_degrees(),
                q_lo.to_degrees()
            ));
        }
        Ok(Detent {
            params,
            table,
            gears,
            crests,
            minor,
        })
    }

    /// Every warning a user should see once about this shifter: notches too shallow to be
    /// gears ([`Self::minor_notches_warning`]) and a preload off its stated value
    /// ([`Self::preload_warning`]). A tool that builds a shifter from a user's files says them.
    pub fn warnings(&self) -> impl Iterator<Item = String> {
        [self.minor_notches_warning(), self.preload_warning()]
            .into_iter()
            .flatten()
    }

    /// The warning a user should see once about notches too shallow to be gears, if any.
    pub fn minor_notches_warning(&self) -> Option<String> {
        self.minor.map(|m| {
            format!(
                "the plate has {} notch{} shallower than detent_min_depth = {:.3} mm that {} (the deepest is {:.4} mm)",
                m.count,
                if m.count == 1 { "" } else { "es" },
                self.params.min_depth * 1e3,
                if m.count == 1 { "is not a gear" } else { "are not gears" },
                m.largest_depth * 1e3
            )
        })
    }

    /// The ball-centre radius R in the first gear (P), the spring's deformation there
    /// (x0 + R0 − R) and the first gear's name (`None` only if its notch left the table, which
    /// the notches are found on).
    pub fn spring_in_first_gear(&self) -> Option<(f64, f64, &str)> {
        let first = &self.gears[0];
        let r = self.at(first.notch)?.r;
        Some((r, self.params.x0 + self.params.r0 - r, &first.name))
    }

    /// The warning a user should see once where `detent_R0` is not the ball-centre radius in P
    /// (the first gear) of this plate and ball by more than a tenth of `detent_x0` and more
    /// than 0.01 mm (the paper gives R0 to 0.01 mm): the spring's deformation in P is then not
    /// `detent_x0`. Only x0 + R0 enters the force, so the shifter is a valid one, but the
    /// usual cause is an R0 left from another plate (the default shifter's, with a plate of
    /// one's own), which silently changes the preload. Says the R0 that makes x0 the
    /// deformation in P, and the pair that keeps this spring (docs/model.md section 4).
    pub fn preload_warning(&self) -> Option<String> {
        let (r, deformation, gear) = self.spring_in_first_gear()?;
        let (x0, r0) = (self.params.x0, self.params.r0);
        if (r0 - r).abs() <= (0.1 * x0.abs()).max(1e-5) {
            return None;
        }
        // to 0.1 um, as a value to write into a shifter file
        let metres = |v: f64| format!("{}", (v * 1e7).round() / 1e7);
        Some(format!(
            "detent_R0 = {:.4} mm, but the ball centre in {gear} is at R = {:.4} mm on this plate with this ball: the spring's deformation in {gear} is x0 + R0 - R = {:.4} mm, not detent_x0 = {:.4} mm. Set detent_R0 = {} (m) for detent_x0 to be the deformation in {gear}; detent_R0 = {} with detent_x0 = {} keeps this spring",
            r0 * 1e3,
            r * 1e3,
            deformation * 1e3,
            x0 * 1e3,
            metres(r),
            metres(r),
            metres(deformation),
        ))
    }

    /// Lever-angle range the detent covers (rad).
    pub fn lever_range(&self) -> (f64, f64) {
        let (a, b) = self.table.alpha_range();
        (a + self.params.offset, b + self.params.offset)
    }

    /// The end stops' lever angles (rad), beyond the last gear and beyond the first: the housing's
    /// travel limits, `end_stop_margin` inside the plate's travel. The lever moves between them.
    pub fn end_stops(&self) -> (f64, f64) {
        let (lo, hi) = self.lever_range();
        let m = self.params.end_stop_margin;
        (lo + m, hi - m)
    }

    /// Detent state at lever angle `q`, or `None` if q leaves the profile.
    #[inline]
    pub fn at(&self, q: f64) -> Option<DetentState> {
        let p = &self.params;
        let (r, dr, _) = self.table.eval(q - p.offset)?;
        let compression = p.x0 + p.r0 - r;
        let force = (p.k * compression).max(0.0);
        // 1 / cos(lambda), tan(lambda) = R' / R: N = F / cos(lambda), and mu N (r + R cos(lambda))
        // = mu F (R + r / cos(lambda)), the lever arm of the calibration's effort
        let sec_l = (r * r + dr * dr).sqrt() / r;
        Some(DetentState {
            r,
            dr,
            force,
            tau_e: force * dr,
            tau_f_max: p.mu * force * (r + p.ball_radius * sec_l),
            energy: 0.5 * p.k * compression.max(0.0).powi(2),
        })
    }

    /// Index of the gear basin containing lever angle q (0 = P).
    pub fn gear_index(&self, q: f64) -> usize {
        self.crests.iter().take_while(|&&c| q < c).count()
    }

    /// The first gear at or below `phi0` (the target of a passive process from phi0): a lever
    /// released in a notch is in that notch's gear.
    pub fn target_gear(&self, phi0: f64) -> usize {
        self.gears
            .iter()
            .position(|g| g.notch <= phi0)
            .unwrap_or(self.gears.len() - 1)
    }
}

/// The radius tables of the grid balls ([`BALL_GRID`]) built on one plate, by grid ball and
/// measurement noise: the table of every ball near a kept one follows from it in O(1)
/// ([`Detent::plate_table_from`]), and the others are built ([`Detent::plate_table`]). The one
/// keeper for every path that makes many tables of a plate: the FMU keeps the last few it built
/// (an instance reset to the nominal ball between runs of new balls), a study one per grid ball
/// of its plan, built ahead. Which tables are kept changes how fast a table comes, never what it
/// is: the offset rule from the grid ball's table is what `plate_table` computes.
pub struct GridTables {
    kept: HashMap<GridKey, Arc<RadiusTable>>,
    /// The kept tables' keys, oldest first.
    order: VecDeque<GridKey>,
    limit: usize,
}

/// The grid ball and the measurement noise (their bits) a table comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GridKey(u64, u64);

impl GridKey {
    /// The key of the grid table `params`' table comes from (or is, for a ball on the grid).
    pub fn of(params: &DetentParams) -> GridKey {
        let r = params.ball_radius;
        GridKey(
            Detent::grid_ball(r).unwrap_or(r).to_bits(),
            params.profile_noise.to_bits(),
        )
    }
}

impl GridTables {
    /// Keeping at most `limit` tables (the oldest goes first).
    pub fn new(limit: usize) -> GridTables {
        GridTables {
            kept: HashMap::new(),
            order: VecDeque::new(),
            limit: limit.max(1),
        }
    }

    /// The table [`Detent::plate_table`] gives for `params` on `profile` (the plate whose
    /// tables these are; `dims` its [`Profile::dimensions`]): from the grid ball's table if kept,
    /// its nodes in `spare` where given ([`Detent::plate_table_from`]), else built.
    pub fn table(
        &self,
        profile: &Profile,
        dims: &Dimensions,
        params: &DetentParams,
        spare: Option<NodeMemory>,
    ) -> Result<Arc<RadiusTable>, String> {
        match self.kept.get(&GridKey::of(params)) {
            Some(base) => Detent::plate_table_from(base, profile, dims, params, spare),
            None => Detent::plate_table(profile, params).map(Arc::new),
        }
    }

    /// [`GridTables::table`], keeping the grid table a built one comes from.
    pub fn table_keeping(
        &mut self,
        profile: &Profile,
        dims: &Dimensions,
        params: &DetentParams,
    ) -> Result<Arc<RadiusTable>, String> {
        let table = self.table(profile, dims, params, None)?;
        self.keep(params, &table);
        Ok(table)
    }

    /// Keep the table `table` (built for `params`) comes from, when that is its grid ball's and
    /// not kept yet: not a table the ball had to have built for itself because its grid ball
    /// does not fit.
    pub fn keep(&mut self, params: &DetentParams, table: &Arc<RadiusTable>) {
        let key = GridKey::of(params);
        let base = table.base();
        if base.ball_radius().to_bits() != key.0 || self.kept.contains_key(&key) {
            return;
        }
        if self.kept.len() == self.limit {
            if let Some(oldest) = self.order.pop_front() {
                self.kept.remove(&oldest);
            }
        }
        self.kept.insert(key, base);
        self.order.push_back(key);
    }

    /// Whether the grid table of `params`' table is kept.
    #[cfg(test)]
    pub(crate) fn holds(&self, params: &DetentParams) -> bool {
        self.kept.contains_key(&GridKey::of(params))
    }

    /// How many tables are kept.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.kept.len()
    }

    /// Drop every table (another plate).
    pub fn clear(&mut self) {
        self.kept.clear();
        self.order.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::DEG;

    fn default_profile() -> Profile {
        Profile::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/resources/detent_profile.csv"
        )))
        .unwrap()
    }

    fn arc_profile(radius_mm: f64, from_deg: f64, to_deg: f64, n: usize) -> Profile {
        let pts: String = (0..n)
            .map(|i| {
                let a = (from_deg + (to_deg - from_deg) * i as f64 / (n - 1) as f64).to_radians();
                format!("{},{}\n", radius_mm * a.cos(), radius_mm * a.sin())
            })
            .collect();
        Profile::parse(&format!("x_mm,y_mm\n{pts}"), "arc").unwrap()
    }

    #[test]
    fn grid_tables_past_their_limit_drop_the_oldest_and_every_table_is_the_direct_build() {
        let profile = default_profile();
        let dims = profile.dimensions();
        let ball = |r: f64| DetentParams {
            ball_radius: r,
            ..DetentParams::default()
        };
        let mut grid = GridTables::new(2);
        // grid balls 1.50, 1.50, 1.52, 1.54 mm: the third drops the first
        for (r, kept) in [(1.503e-3, 1), (1.497e-3, 1), (1.518e-3, 2), (1.541e-3, 2)] {
            let table = grid.table_keeping(&profile, &dims, &ball(r)).unwrap();
            assert_eq!(grid.len(), kept, "{r}");
            assert!(table.is_offset(), "{r}: from its grid ball's table");
            let direct = Detent::plate_table(&profile, &ball(r)).unwrap();
            let (lo, hi) = direct.alpha_range();
            assert_eq!(table.alpha_range(), (lo, hi));
            for k in 0..=200 {
                let a = lo + (hi - lo) * k as f64 / 200.0;
                assert_eq!(table.eval(a), direct.eval(a), "{r} at alpha = {a}");
            }
        }
        assert!(!grid.holds(&ball(1.503e-3)), "the oldest is dropped");
        assert!(grid.holds(&ball(1.518e-3)) && grid.holds(&ball(1.541e-3)));
        let noisy = DetentParams {
            profile_noise: 1e-6,
            ..ball(1.518e-3)
        };
        assert!(
            !grid.holds(&noisy),
            "another measurement noise, another table"
        );
        // a table a ball off the grid built for itself is not its grid ball's: not kept
        let own = Arc::new(RadiusTable::new(&profile, 1.509e-3).unwrap());
        grid.keep(&ball(1.509e-3), &own);
        assert!(!grid.holds(&ball(1.509e-3)));
        grid.clear();
        assert_eq!(grid.len(), 0);
    }

    #[test]
    fn circular_plate_gives_radius_rho_minus_r_and_zero_torque() {
        let prof = arc_profile(115.0, 30.0, 80.0, 400);
        let params = DetentParams::default();
        let table = RadiusTable::new(&prof, params.ball_radius).unwrap();
        for k in 0..50 {
            let alpha = (40.0 + 0.5 * k as f64 * 0.7) * DEG;
            let (r, dr, _) = table.eval(alpha).unwrap();
            assert!((r - (0.115 - 0.0015)).abs() < 1e-9, "R = {r}");
            assert!(dr.abs() < 1e-6, "R' = {dr}");
        }
        let table_free = Detent {
            params,
            table: Arc::new(table),
            gears: vec![],
            crests: vec![],
            minor: None,
        };
        let st = table_free.at(60.0 * DEG + params.offset).unwrap();
        assert!(
            st.tau_e.abs() < 1e-4 * st.force * st.r,
            "tau_e = {}",
            st.tau_e
        );
    }

    #[test]
    fn notch_narrower_than_ball_gives_two_point_contact_kink_not_nan() {
        // A circular plate with a V-notch 0.8 mm wide, 1 mm deep: narrower than the 3 mm ball.
        let mut pts = String::from("x_mm,y_mm\n");
        let n = 2001;
        for i in 0..n {
            let a = 40.0 + 20.0 * i as f64 / (n - 1) as f64;
            let da = (a - 50.0) * DEG * 115.0; // arc length from the notch centre, mm
            let depth = (1.0 - da.abs() / 0.4).max(0.0);
            let rad = 115.0 + depth;
            pts += &format!("{},{}\n", rad * (a * DEG).cos(), rad * (a * DEG).sin());
        }
        let prof = Profile::parse(&pts, "v-notch").unwrap();
        let table = RadiusTable::new(&prof, 0.0015).unwrap();
        let mut left = Vec::new();
        let mut right = Vec::new();
        for k in -40..=40 {
            let alpha = 50.0 * DEG + k as f64 * 0.01 * DEG;
            let (r, dr, _) = table.eval(alpha).unwrap();
            assert!(r.is_finite() && dr.is_finite());
            if k < 0 {
                left.push(dr)
            } else if k > 0 {
                right.push(dr)
            }
        }
        // The ball rests on both flanks: R peaks at the centre with a kink (slope jumps sign)
        let (r_c, _, _) = table.eval(50.0 * DEG).unwrap();
        let (r_far, _, _) = table.eval(52.0 * DEG).unwrap();
        assert!(r_c > r_far, "centre sits deeper than the plain arc");
        assert!(
            r_c < 0.115 + 0.001 - 0.0015 - 1e-5,
            "the ball cannot reach the notch bottom"
        );
        let near_left = left[left.len() - 2];
        let near_right = right[1];
        assert!(
            near_left > 1e-3 && near_right < -1e-3,
            "slope jumps across the kink: {near_left} {near_right}"
        );
    }

    #[test]
    fn default_plate_has_the_notches_and_crests_of_model_md() {
        let d = Detent::new(&default_profile(), DetentParams::default()).unwrap();
        let names: Vec<&str> = d.gears.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["P", "R", "N", "D", "S"]);
        let notches = [94.00, 86.00, 79.21, 72.95, 67.50];
        for (g, want) in d.gears.iter().zip(notches) {
            assert!(
                (g.notch / DEG - want).abs() < 0.02,
                "{} at {}",
                g.name,
                g.notch / DEG
            );
        }
        let crests = [90.88, 82.70, 76.97, 70.76];
        for (c, want) in d.crests.iter().zip(crests) {
            assert!((c / DEG - want).abs() < 0.02, "crest at {}", c / DEG);
        }
        assert_eq!(d.target_gear(90.0 * DEG), 1);
        assert_eq!(d.target_gear(76.3 * DEG), 3);
        assert_eq!(d.gear_index(72.0 * DEG), 3);
    }

    #[test]
    fn a_lever_released_in_a_notch_targets_that_notchs_gear_and_just_below_it_the_next() {
        // the vehicle SSP and the load tests start the lever at rest in a gear's notch: its
        // target is that gear, so that staying there is no fall-back
        let d = Detent::new(&default_profile(), DetentParams::default()).unwrap();
        let last = d.gears.len() - 1;
        for (i, g) in d.gears.iter().enumerate() {
            assert_eq!(d.target_gear(g.notch), i, "{}", g.name);
            assert_eq!(
                d.target_gear(g.notch - 1e-9),
                (i + 1).min(last),
                "{}",
                g.name
            );
        }
    }

    #[test]
    fn normal_force_torque_is_minus_the_spring_energy_gradient() {
        let d = Detent::new(&default_profile(), DetentParams::default()).unwrap();
        for k in 0..60 {
            let q = (66.0 + 0.47 * k as f64) * DEG;
            let h = 1e-6;
            let du = (d.at(q + h).unwrap().energy - d.at(q - h).unwrap().energy) / (2.0 * h);
            let st = d.at(q).unwrap();
            assert!(
                (st.tau_e + du).abs() < 1e-6 * (1.0 + st.tau_e.abs()),
                "at {}: {} vs {}",
                q / DEG,
                st.tau_e,
                -du
            );
        }
    }
}
