//! Shift quality (docs/model.md section 12): the shifter's force–travel characteristic, the
//! objective metrics of each transition taken from it, and a specification that judges them and
//! the rig's shifts pass or fail.
//!
//! The characteristic is the effort of a quasi-static push from the first gear's notch to the
//! last one's in the robot's direction (toward S): the torque the robot applies against the
//! lever's weight, the detent's normal force and the friction ([`super::calibration::push_effort`]),
//! with the sign turned so that an effort that resists the motion is positive.

use super::calibration::push_effort;
use crate::physics::{Detent, RobotParams, DEG};
use serde::Serialize;
use std::collections::BTreeMap;
use toml::Spanned;

/// The lever-angle step of the characteristic (rad).
pub const STEP: f64 = 0.005 * DEG;

/// How close to a notch a recorded characteristic must begin or end for the transition from
/// or into that notch to count as covered (rad): a sweep's first sample lies a step past its
/// start.
pub const COVER: f64 = 0.05 * DEG;

/// The metrics of one transition, from one gear's notch to the next's.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Transition {
    pub from: String,
    pub to: String,
    /// The largest resisting effort (N m) and where (deg).
    #[serde(rename = "peak_effort_Nm")]
    pub peak_effort_nm: f64,
    pub peak_lever_angle_deg: f64,
    /// The least effort between the peak and the next notch (N m): negative, the most
    /// assisting, where the lever snaps into the next gear; positive where friction outweighs
    /// the detent and the effort never turns to assist.
    #[serde(rename = "min_effort_Nm")]
    pub min_effort_nm: f64,
    /// peak − min (N m).
    #[serde(rename = "force_drop_Nm")]
    pub force_drop_nm: f64,
    /// (peak − min) / peak: above 1 where the lever snaps, below where it does not.
    pub snap_ratio: f64,
    /// Where the effort crosses zero after the peak: the crest the lever snaps over (deg); None
    /// where the effort never turns to assist.
    pub crest_lever_angle_deg: Option<f64>,
    /// The integral of the positive effort over the lever angle (J = N m rad).
    #[serde(rename = "climb_work_J")]
    pub climb_work_j: f64,
}

/// The characteristic: (lever angle rad, effort N m) from the first notch to the last, and each
/// transition's metrics.
#[derive(Clone, Debug)]
pub struct Characteristic {
    pub points: Vec<(f64, f64)>,
    pub transitions: Vec<Transition>,
}

/// The quasi-static characteristic of `detent` pushed by `robot`'s lever toward S.
pub fn characteristic(robot: &RobotParams, detent: &Detent) -> Result<Characteristic, String> {
    let gears = &detent.gears;
    if gears.len() < 2 {
        return Err("a characteristic needs two gears".into());
    }
    let (start, end) = (gears[0].notch, gears[gears.len() - 1].notch);
    let n = ((start - end) / STEP).ceil() as usize;
    let effort = |q: f64| {
        push_effort(robot, detent, q, -1.0)
            .map(|e| -e)
            .ok_or_else(|| format!("the lever angle {:.4} deg lies off the plate", q / DEG))
    };
    let mut points = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let q = (start - i as f64 * STEP).max(end);
        points.push((q, effort(q)?));
    }
    Characteristic::from_points(points, gears)
}

impl Characteristic {
    /// The characteristic of measured or computed `points` (lever angle rad, effort N m, + where
    /// it resists; lever angle decreasing, toward S): each transition between two neighbouring
    /// `gears`' notches that the points cover (to within [`COVER`]) gets its metrics. Serves the quasi-static
    /// [`characteristic`] and a sweep recorded through the rig (the SSP).
    pub fn from_points(
        points: Vec<(f64, f64)>,
        gears: &[crate::physics::Gear],
    ) -> Result<Characteristic, String> {
        let (Some(first), Some(last)) = (points.first(), points.last()) else {
            return Err("the characteristic has no points".into());
        };
        let (hi, lo) = (first.0.max(last.0), first.0.min(last.0));
        let tol = COVER;
        let mut transitions = Vec::new();
        for w in gears.windows(2) {
            if w[0].notch > hi + tol || w[1].notch < lo - tol {
                continue;
            }
            let seg: Vec<(f64, f64)> = points
                .iter()
                .copied()
                .filter(|p| p.0 <= w[0].notch && p.0 >= w[1].notch)
                .collect();
            transitions.push(metrics(&w[0].name, &w[1].name, &seg)?);
        }
        if transitions.is_empty() {
            return Err(format!(
                "the characteristic from {:.3} to {:.3} deg covers no transition from one notch to the next",
                hi / DEG,
                lo / DEG
            ));
        }
        Ok(Characteristic {
            points,
            transitions,
        })
    }
}

/// The metrics of a transition from its points (lever angle decreasing). Shared with the test
/// of a push through the FMU, which measures them the same way.
pub fn metrics(from: &str, to: &str, seg: &[(f64, f64)]) -> Result<Transition, String> {
    let no_peak = || format!("{from}->{to}: the push meets no resistance");
    let (ip, &(q_peak, peak)) = seg
        .iter()
        .enumerate()
        .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
        .ok_or_else(no_peak)?;
    if peak <= 0.0 {
        return Err(no_peak());
    }
    let after = &seg[ip..];
    let min = after.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    // none where the effort never turns to assist (a shifter whose friction outweighs its
    // detent: it does not snap, and its snap ratio is below 1)
    let crest = after
        .windows(2)
        .find(|w| w[0].1 > 0.0 && w[1].1 <= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1));
    let climb = seg
        .windows(2)
        .map(|w| 0.5 * (w[0].1.max(0.0) + w[1].1.max(0.0)) * (w[0].0 - w[1].0).abs())
        .sum();
    Ok(Transition {
        from: from.to_string(),
        to: to.to_string(),
        peak_effort_nm: peak,
        peak_lever_angle_deg: q_peak / DEG,
        min_effort_nm: min,
        force_drop_nm: peak - min,
        snap_ratio: (peak - min) / peak,
        crest_lever_angle_deg: crest.map(|c| c / DEG),
        climb_work_j: climb,
    })
}

/// A closed range `[low, high]` a value must lie in.
pub type Range = [f64; 2];

/// The limits of a transition's characteristic.
#[derive(Clone, Debug, Default, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransitionLimits {
    #[serde(rename = "peak_effort_Nm", default, deserialize_with = "ordered")]
    pub peak_effort_nm: Option<Range>,
    #[serde(default, deserialize_with = "finite")]
    pub min_snap_ratio: Option<f64>,
    #[serde(
        rename = "max_climb_work_J",
        default,
        deserialize_with = "not_negative"
    )]
    pub max_climb_work_j: Option<f64>,
}

/// The limits of a rig shift.
#[derive(Clone, Debug, Default, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShiftLimits {
    #[serde(rename = "peak_effort_Nm", default, deserialize_with = "ordered")]
    pub peak_effort_nm: Option<Range>,
    #[serde(default, deserialize_with = "ordered")]
    pub displacement_deg: Option<Range>,
    #[serde(default, deserialize_with = "not_negative")]
    pub max_settle_time_s: Option<f64>,
}

/// A `[low, high]` limit, refused where the file writes it (its line) unless both are finite and
/// low <= high.
fn ordered<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Range>, D::Error> {
    let [low, high]: Range = serde::Deserialize::deserialize(d)?;
    if low.is_finite() && high.is_finite() && low <= high {
        Ok(Some([low, high]))
    } else {
        Err(serde::de::Error::custom(format!(
            "a range must be [low, high] with low <= high, both finite: found [{}, {}]",
            crate::number::format_real(low),
            crate::number::format_real(high)
        )))
    }
}

/// A one-sided limit, refused where the file writes it unless finite.
fn finite<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    let v: f64 = serde::Deserialize::deserialize(d)?;
    if v.is_finite() {
        Ok(Some(v))
    } else {
        Err(serde::de::Error::custom(format!(
            "a limit must be finite: found {}",
            crate::number::format_real(v)
        )))
    }
}

/// The upper limit of a quantity that is never negative (a work, a time): refused where the
/// file writes it unless finite and at least 0, as no value could pass a negative one.
fn not_negative<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    let v = finite(d)?;
    match v {
        Some(b) if b < 0.0 => Err(serde::de::Error::custom(format!(
            "this upper limit must be at least 0, as the quantity it limits is never negative: found {}",
            crate::number::format_real(b)
        ))),
        _ => Ok(v),
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SpecFile {
    /// Limits for every transition, then per transition (`PR`, `RN`, ...), which win.
    transition: Option<BTreeMap<Spanned<String>, Spanned<TransitionLimits>>>,
    shift: Option<BTreeMap<Spanned<String>, Spanned<ShiftLimits>>>,
}

/// A shift-quality specification: limits for the characteristic's transitions and the rig's
/// shifts, by transition (`PR`, `RN`, `ND`, `DS`) or for all (`all`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Spec {
    pub transition: BTreeMap<String, TransitionLimits>,
    pub shift: BTreeMap<String, ShiftLimits>,
}

/// One judged metric.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    /// The spec's table whose limit this is, and so what is judged: `transition` (of the
    /// characteristic) or `shift` (of the rig's sequence), which share their names.
    pub table: &'static str,
    /// The transition or shift (`PR`, ...).
    pub of: String,
    pub metric: &'static str,
    pub value: f64,
    /// The limit as text (`[3, 7]`, `>= 1.2`, `<= 0.5`).
    pub limit: String,
    pub pass: bool,
}

const KEYS: [&str; 5] = ["all", "PR", "RN", "ND", "DS"];

impl Spec {
    /// Parse a spec file; `file` names it in errors, with the line.
    pub fn parse(text: &str, file: &str) -> Result<Spec, String> {
        let parsed: SpecFile = crate::toml_file::parse(text, file)?;
        let at = |span, m| crate::toml_file::at(text, file, span, m);
        let mut spec = Spec::default();
        for (key, limits) in parsed.transition.into_iter().flatten() {
            if !KEYS.contains(&key.get_ref().as_str()) {
                return Err(at(
                    key.span(),
                    format!(
                        "`{}` is not a transition (all, PR, RN, ND, DS)",
                        key.get_ref()
                    ),
                ));
            }
            if *limits.get_ref() == TransitionLimits::default() {
                return Err(at(
                    key.span(),
                    format!("[transition.{}] sets no limit", key.get_ref()),
                ));
            }
            spec.transition
                .insert(key.into_inner(), limits.into_inner());
        }
        for (key, limits) in parsed.shift.into_iter().flatten() {
            if !KEYS.contains(&key.get_ref().as_str()) {
                return Err(at(
                    key.span(),
                    format!("`{}` is not a shift (all, PR, RN, ND, DS)", key.get_ref()),
                ));
            }
            if *limits.get_ref() == ShiftLimits::default() {
                return Err(at(
                    key.span(),
                    format!("[shift.{}] sets no limit", key.get_ref()),
                ));
            }
            spec.shift.insert(key.into_inner(), limits.into_inner());
        }
        if spec.transition.is_empty() && spec.shift.is_empty() {
            return Err(format!(
                "{file}: the spec sets no limit: it needs one at least, in a [transition.X] or [shift.X] table"
            ));
        }
        Ok(spec)
    }

    /// Read a spec file.
    pub fn load(path: &std::path::Path) -> Result<Spec, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Spec::parse(&text, &path.display().to_string())
    }

    fn transition_limits(&self, key: &str) -> TransitionLimits {
        let all = self.transition.get("all").cloned().unwrap_or_default();
        let own = self.transition.get(key).cloned().unwrap_or_default();
        TransitionLimits {
            peak_effort_nm: own.peak_effort_nm.or(all.peak_effort_nm),
            min_snap_ratio: own.min_snap_ratio.or(all.min_snap_ratio),
            max_climb_work_j: own.max_climb_work_j.or(all.max_climb_work_j),
        }
    }

    fn shift_limits(&self, key: &str) -> ShiftLimits {
        let all = self.shift.get("all").cloned().unwrap_or_default();
        let own = self.shift.get(key).cloned().unwrap_or_default();
        ShiftLimits {
            peak_effort_nm: own.peak_effort_nm.or(all.peak_effort_nm),
            displacement_deg: own.displacement_deg.or(all.displacement_deg),
            max_settle_time_s: own.max_settle_time_s.or(all.max_settle_time_s),
        }
    }

    /// Judge a characteristic's transitions.
    pub fn judge_transitions(&self, ts: &[Transition]) -> Vec<Check> {
        let mut out = Vec::new();
        for t in ts {
            let of = format!("{}{}", t.from, t.to);
            let l = self.transition_limits(&of);
            let at = ("transition", of.as_str());
            judge(
                &mut out,
                at,
                "peak_effort_Nm",
                t.peak_effort_nm,
                Bound::Range(l.peak_effort_nm),
            );
            judge(
                &mut out,
                at,
                "snap_ratio",
                t.snap_ratio,
                Bound::AtLeast(l.min_snap_ratio),
            );
            judge(
                &mut out,
                at,
                "climb_work_J",
                t.climb_work_j,
                Bound::AtMost(l.max_climb_work_j),
            );
        }
        out
    }

    /// Judge a rig shift from `from` to `to` (gear names) by its peak effort (N m), shift
    /// displacement (deg) and settle time (s).
    pub fn judge_shift(
        &self,
        from: &str,
        to: &str,
        peak: f64,
        displacement_deg: f64,
        settle: f64,
    ) -> Vec<Check> {
        let of = format!("{from}{to}");
        let l = self.shift_limits(&of);
        let at = ("shift", of.as_str());
        let mut out = Vec::new();
        judge(
            &mut out,
            at,
            "peak_effort_Nm",
            peak,
            Bound::Range(l.peak_effort_nm),
        );
        judge(
            &mut out,
            at,
            "displacement_deg",
            displacement_deg,
            Bound::Range(l.displacement_deg),
        );
        judge(
            &mut out,
            at,
            "settle_time_s",
            settle,
            Bound::AtMost(l.max_settle_time_s),
        );
        out
    }
}

enum Bound {
    Range(Option<Range>),
    AtLeast(Option<f64>),
    AtMost(Option<f64>),
}

/// Push the check of `value` against `bound` (none when the spec sets no such limit) onto `out`;
/// `table` is the spec's table (`transition`, `shift`) and `of` the transition or shift.
fn judge(
    out: &mut Vec<Check>,
    (table, of): (&'static str, &str),
    metric: &'static str,
    value: f64,
    bound: Bound,
) {
    let (limit, pass) = match bound {
        Bound::Range(Some([a, b])) => (format!("[{a}, {b}]"), (a..=b).contains(&value)),
        Bound::AtLeast(Some(a)) => (format!(">= {a}"), value >= a),
        Bound::AtMost(Some(b)) => (format!("<= {b}"), value <= b),
        _ => return,
    };
    out.push(Check {
        table,
        of: of.to_string(),
        metric,
        value,
        limit,
        pass,
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{default_resources_dir, load_detent, DetentParams};

    fn shipped() -> Detent {
        shipped_plate_with(DetentParams::default())
    }

    /// The shipped plate with the detent parameters `p`.
    fn shipped_plate_with(p: DetentParams) -> Detent {
        load_detent(&default_resources_dir().join("detent_profile.csv"), p).unwrap()
    }

    #[test]
    fn every_transition_climbs_a_peak_drops_below_zero_and_snaps_over_a_crest() {
        let d = shipped();
        let c = characteristic(&RobotParams::default(), &d).unwrap();
        assert_eq!(c.transitions.len(), 4);
        for (t, (w, crest)) in c.transitions.iter().zip(d.gears.windows(2).zip(&d.crests)) {
            assert!(t.peak_effort_nm > 0.0 && t.min_effort_nm < 0.0, "{t:?}");
            assert!((t.force_drop_nm - (t.peak_effort_nm - t.min_effort_nm)).abs() < 1e-12);
            assert!(t.snap_ratio > 1.0);
            let (hi, lo) = (w[0].notch / DEG, w[1].notch / DEG);
            let at = t.crest_lever_angle_deg.expect("the shipped shifter snaps");
            assert!(t.peak_lever_angle_deg < hi && at > lo);
            assert!(at < t.peak_lever_angle_deg);
            // friction resists the push: the effort turns to assist only past the detent's own
            // crest (its R minimum), before the next notch
            assert!(at < crest / DEG, "{t:?} {crest}");
            assert!(t.climb_work_j > 0.0);
        }
    }

    #[test]
    fn a_shifter_whose_friction_outweighs_its_detent_has_metrics_that_say_it_does_not_snap() {
        // mu = 0.45: the push toward S meets more friction than the detent's pull into the next
        // notch, so the effort stays positive: no crest, a positive least effort, a snap ratio
        // below 1 - a shifter a spec fails, not one without a characteristic
        let d = shipped_plate_with(DetentParams {
            mu: 0.45,
            ..DetentParams::default()
        });
        let c = characteristic(&RobotParams::default(), &d).unwrap();
        assert_eq!(c.transitions.len(), 4);
        let stuck: Vec<&Transition> = c
            .transitions
            .iter()
            .filter(|t| t.crest_lever_angle_deg.is_none())
            .collect();
        assert!(!stuck.is_empty());
        for t in &c.transitions {
            // the effort between the peak and the next notch, from the characteristic's points
            let (hi, lo) = (t.peak_lever_angle_deg * DEG, {
                let k = d.gears.iter().position(|g| g.name == t.to).unwrap();
                d.gears[k].notch
            });
            let least = c
                .points
                .iter()
                .filter(|p| p.0 <= hi && p.0 >= lo)
                .map(|p| p.1)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(t.min_effort_nm, least, "{t:?}");
            assert_eq!(t.crest_lever_angle_deg.is_none(), least > 0.0, "{t:?}");
            assert_eq!(t.snap_ratio < 1.0, least > 0.0, "{t:?}");
        }
        let spec = Spec::parse("[transition.all]\nmin_snap_ratio = 1.0\n", "s.toml").unwrap();
        let failed: Vec<String> = spec
            .judge_transitions(&c.transitions)
            .into_iter()
            .filter(|k| !k.pass)
            .map(|k| k.of)
            .collect();
        let expect: Vec<String> = stuck
            .iter()
            .map(|t| format!("{}{}", t.from, t.to))
            .collect();
        assert_eq!(failed, expect);
    }

    #[test]
    fn the_climb_work_is_the_energy_the_push_puts_in_up_to_the_crest() {
        // without friction and gravity's change, the work up to the crest is the spring energy
        // difference: a check of the integral against an independent quantity
        let d = shipped_plate_with(DetentParams {
            mu: 0.0,
            ..DetentParams::default()
        });
        let robot = RobotParams {
            m1: 0.0,
            ..RobotParams::default()
        };
        let c = characteristic(&robot, &d).unwrap();
        for (t, w) in c.transitions.iter().zip(d.gears.windows(2)) {
            let crest = t.crest_lever_angle_deg.unwrap() * DEG;
            let du = d.at(crest).unwrap().energy - d.at(w[0].notch).unwrap().energy;
            assert!(
                (t.climb_work_j - du).abs() < 1e-4 * du,
                "{} {du}",
                t.climb_work_j
            );
        }
    }

    #[test]
    fn a_spec_judges_each_metric_and_refuses_bad_files_with_the_line() {
        let spec = Spec::parse(
            "[transition.all]\npeak_effort_Nm = [3.0, 7.0]\nmin_snap_ratio = 1.2\n[transition.ND]\npeak_effort_Nm = [3.0, 4.0]\n[shift.all]\nmax_settle_time_s = 0.5\n",
            "s.toml",
        )
        .unwrap();
        let c = characteristic(&RobotParams::default(), &shipped()).unwrap();
        let checks = spec.judge_transitions(&c.transitions);
        assert_eq!(checks.len(), 8);
        let nd = checks
            .iter()
            .find(|k| k.of == "ND" && k.metric == "peak_effort_Nm")
            .unwrap();
        assert_eq!(nd.limit, "[3, 4]");
        assert_eq!(nd.pass, (3.0..=4.0).contains(&nd.value));
        let s = spec.judge_shift("P", "R", 5.0, 8.0, 0.6);
        assert_eq!(s.len(), 1);
        assert!(!s[0].pass && s[0].metric == "settle_time_s");
        let e = Spec::parse("[transition.XY]\nmin_snap_ratio = 1\n", "s.toml").unwrap_err();
        assert!(e.starts_with("s.toml:1: `XY` is not a transition"), "{e}");
        let e = Spec::parse("[shift.PR]\n\nsettle = 1\n", "s.toml").unwrap_err();
        assert!(e.starts_with("s.toml:3:"), "{e}");
        // a range out of order is refused at its own line, in a transition or a shift
        for table in ["transition.PR", "shift.all"] {
            let e = Spec::parse(
                &format!("[{table}]\n\npeak_effort_Nm = [7.0, 3.0]\n"),
                "s.toml",
            )
            .unwrap_err();
            assert!(
                e.starts_with("s.toml:3: a range must be [low, high] with low <= high")
                    && e.contains("found [7, 3]"),
                "{e}"
            );
        }
        let e = Spec::parse("[shift.ND]\ndisplacement_deg = [5.0, nan]\n", "s.toml").unwrap_err();
        assert!(
            e.starts_with("s.toml:2: ") && e.contains("both finite"),
            "{e}"
        );
    }

    #[test]
    fn a_spec_that_could_fail_or_pass_nothing_is_refused_at_its_line() {
        // (spec, its refusal): a limit no value can meet, or a verdict with nothing judged
        let cases = [
            (
                "[transition.all]\n\nmin_snap_ratio = nan\n",
                "s.toml:3: a limit must be finite: found NaN",
            ),
            (
                "[shift.all]\nmax_settle_time_s = inf\n",
                "s.toml:2: a limit must be finite: found inf",
            ),
            (
                "[transition.ND]\nmax_climb_work_J = -0.1\n",
                "s.toml:2: this upper limit must be at least 0",
            ),
            (
                "[shift.PR]\nmax_settle_time_s = -1\n",
                "s.toml:2: this upper limit must be at least 0",
            ),
            (
                "[shift.all]\nmax_settle_time_s = 1\n\n[transition.ND]\n",
                "s.toml:4: [transition.ND] sets no limit",
            ),
            ("[shift.DS]\n", "s.toml:1: [shift.DS] sets no limit"),
            ("# nothing yet\n", "s.toml: the spec sets no limit"),
            ("transition = {}\n", "s.toml: the spec sets no limit"),
        ];
        for (text, says) in cases {
            let e = Spec::parse(text, "s.toml").unwrap_err();
            assert!(e.starts_with(says), "{text:?}: {e}");
        }
        // a limit of 0 on a quantity that is never negative, and a negative least snap ratio, are
        // limits a value can meet
        let spec = Spec::parse(
            "[transition.PR]\nmax_climb_work_J = 0.0\nmin_snap_ratio = -1\n[shift.all]\nmax_settle_time_s = 0\n",
            "s.toml",
        )
        .unwrap();
        assert_eq!(spec.transition["PR"].max_climb_work_j, Some(0.0));
        assert_eq!(spec.shift["all"].max_settle_time_s, Some(0.0));
    }
}
