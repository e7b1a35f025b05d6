//! The shift-test rig's controller: the robot's test sequence, as the real rig runs it (the
//! paper, sections 1 and 3). Stepper motors with ball screws move the X slider under position
//! control along a trapezoidal motion profile; the rod pushes the lever through the passive
//! joint on its self-lock block. As soon as the effort turns from resisting to assisting the
//! actuators stop and hold (`locked`), and the lever runs into the next gear by itself while
//! the joint encoder measures the shift displacement. The controller decides that the lever is
//! at rest from the measured angle alone (speed below a threshold for a hold time), as a rig
//! would; then the carriage follows the lever and the next shift begins.
//!
//! The controller is a discrete-time system: [`RigController::step`] takes the sensors measured
//! at the start of a communication step and gives the command for its end. It knows nothing
//! of FMI; [`system`] couples it to the robot model in-process.

pub mod system;
mod trapezoid;

pub use trapezoid::Trapezoid;

use crate::physics::DEG;

/// Gear names, in order of decreasing lever angle.
pub const GEARS: [char; 5] = ['P', 'R', 'N', 'D', 'S'];
/// The most shifts one sequence can hold (P to S).
pub const MAX_SHIFTS: usize = GEARS.len() - 1;

/// The rig's parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct RigParams {
    /// Gears in the order they are shifted, each the next below the previous: "PRNDS".
    pub shift_order: String,
    /// Height of the actuator carriage D above the lever pivot (m): x = H / tan(phi1).
    pub h: f64,
    /// Lever angles of the crests between P-R, R-N, N-D and D-S (rad), from the shifter's
    /// drawing: they decide which gear a measured angle is in.
    pub crests: [f64; 4],
    /// X slider speed and acceleration limits of the trapezoidal profile (m/s, m/s2).
    pub slider_speed: f64,
    pub slider_accel: f64,
    /// The push ends this far past the crest (rad) if the release rule has not fired by then.
    pub overtravel: f64,
    /// Release rule: once the rod meets resistance (`robot_torque` < 0), the actuators stop
    /// when `robot_torque` rises above this torque (N.m): the shifter pulls the lever onward.
    pub release_torque: f64,
    /// The lever is at rest when its measured speed stays below `rest_speed` (rad/s) for
    /// `hold_time` (s).
    pub rest_speed: f64,
    pub hold_time: f64,
    /// Pause between shifts with the actuators locked (s), also before the first.
    pub dwell: f64,
    /// Longest time any phase may take (s) before the sequence stops with a fault (the sweep
    /// of a characteristic: this long beyond its planned duration).
    pub timeout: f64,
    /// Instead of the shifts, run the force–travel characteristic: after the dwell the carriage
    /// leads the lever from where it rests (in the first gear of `shift_order`) to
    /// `characteristic_end` at the constant lever rate `characteristic_rate` (rad/s), and never
    /// releases; the effort against the lever angle is the characteristic.
    pub characteristic: bool,
    pub characteristic_rate: f64,
    /// Lever angle where the sweep ends (rad): the notch of the last gear.
    pub characteristic_end: f64,
}

impl Default for RigParams {
    fn default() -> Self {
        RigParams {
            shift_order: "PRNDS".into(),
            h: 0.6779,
            crests: [90.88 * DEG, 82.70 * DEG, 76.97 * DEG, 70.76 * DEG],
            slider_speed: 0.04,
            slider_accel: 1.0,
            overtravel: 2.0 * DEG,
            release_torque: 0.1,
            rest_speed: 0.2 * DEG,
            hold_time: 0.05,
            dwell: 0.1,
            timeout: 5.0,
            characteristic: false,
            characteristic_rate: 2.0 * DEG,
            characteristic_end: 67.501 * DEG,
        }
    }
}

fn positive(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {v:?} must be finite and > 0"))
    }
}

/// The FMU names of the crests, P-R to D-S.
pub const CREST_NAMES: [&str; 4] = ["crest_PR", "crest_RN", "crest_ND", "crest_DS"];

impl RigParams {
    /// The gears of `shift_order`, in order (separators skipped), or the first character that is
    /// not a gear.
    fn gears(&self) -> impl Iterator<Item = Result<usize, String>> + '_ {
        self.shift_order
            .chars()
            .filter(|c| !c.is_whitespace() && *c != ',' && *c != '-' && *c != '>')
            .map(|c| {
                GEARS
                    .iter()
                    .position(|g| *g == c.to_ascii_uppercase())
                    .ok_or_else(|| {
                        format!(
                            "shift_order `{}`: `{c}` is not a gear (P, R, N, D, S)",
                            self.shift_order
                        )
                    })
            })
    }

    /// Check `shift_order` without allocating (it runs at every set call): the number of gears.
    fn check_order(&self) -> Result<usize, String> {
        let (mut n, mut prev) = (0, None);
        for g in self.gears() {
            let g = g?;
            if let Some(p) = prev.filter(|p: &usize| g != p + 1) {
                return Err(format!(
                    "shift_order `{}`: {} to {} is not a shift to the next gear toward S (the robot pushes toward smaller lever angles, one gear at a time)",
                    self.shift_order, GEARS[p], GEARS[g]
                ));
            }
            prev = Some(g);
            n += 1;
        }
        if n < 2 {
            return Err(format!(
                "shift_order `{}` needs at least two gears",
                self.shift_order
            ));
        }
        Ok(n)
    }

    /// The shifts of `shift_order` as (from, to) gear indices, or why the order is not one.
    pub fn shifts(&self) -> Result<Vec<(usize, usize)>, String> {
        self.check_order()?;
        let gears: Vec<usize> = self.gears().collect::<Result<_, _>>()?;
        Ok(gears.windows(2).map(|w| (w[0], w[1])).collect())
    }

    /// Check every parameter, each on its own and then their relations; the message names the
    /// parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.validate_values()?;
        self.validate_relations()
    }

    /// Check the relations between parameters: the crests in order, `overtravel` within the
    /// gaps between them. An FMU checks them where the values are used together, as an
    /// importer sets them one at a time in any order.
    pub fn validate_relations(&self) -> Result<(), String> {
        if self.crests.windows(2).any(|w| w[1] >= w[0]) {
            let values: Vec<String> = CREST_NAMES
                .iter()
                .zip(self.crests)
                .map(|(name, c)| format!("{name} = {c:?}"))
                .collect();
            return Err(format!(
                "the crests must decrease from crest_PR to crest_DS: {} rad",
                values.join(", ")
            ));
        }
        // each push ends `overtravel` past its crest: before the next crest, and at a lever
        // angle the rod reaches (the D-S push ends above 0)
        let spacing = self
            .crests
            .windows(2)
            .map(|w| w[0] - w[1])
            .chain([self.crests[3]])
            .fold(f64::INFINITY, f64::min);
        if self.overtravel >= spacing {
            return Err(format!(
                "overtravel = {:?} rad ({:.3} deg) must be below the smallest gap between crests, and below crest_DS ({spacing:?} rad, {:.3} deg): allowed (0, {spacing:?})",
                self.overtravel,
                self.overtravel / DEG,
                spacing / DEG
            ));
        }
        Ok(())
    }

    /// Check each parameter on its own; the message names the parameter.
    pub fn validate_values(&self) -> Result<(), String> {
        self.check_order()?;
        positive("H", self.h)?;
        for (name, c) in CREST_NAMES.iter().zip(self.crests) {
            if !(c.is_finite() && c > 0.0 && c < std::f64::consts::PI) {
                return Err(format!(
                    "{name} = {c:?} rad must lie in (0, pi): a lever angle the rod can reach"
                ));
            }
        }
        positive("slider_speed", self.slider_speed)?;
        positive("slider_accel", self.slider_accel)?;
        positive("overtravel", self.overtravel)?;
        // on its own: less than a half turn of the lever (the gaps between the crests, which
        // bound it further, are a relation)
        if self.overtravel >= std::f64::consts::PI {
            return Err(format!(
                "overtravel = {:?} rad must lie in (0, pi): an angle of the lever's travel",
                self.overtravel
            ));
        }
        positive("rest_speed", self.rest_speed)?;
        positive("hold_time", self.hold_time)?;
        positive("timeout", self.timeout)?;
        positive("characteristic_rate", self.characteristic_rate)?;
        if !(self.characteristic_end > 0.0 && self.characteristic_end < std::f64::consts::PI) {
            return Err(format!(
                "characteristic_end = {:?} rad must lie in (0, pi): a lever angle the rod can reach",
                self.characteristic_end
            ));
        }
        if !(self.release_torque.is_finite() && self.release_torque >= 0.0) {
            return Err(format!(
                "release_torque = {:?} must be finite and >= 0",
                self.release_torque
            ));
        }
        if !(self.dwell.is_finite() && self.dwell >= 0.0) {
            return Err(format!("dwell = {:?} must be finite and >= 0", self.dwell));
        }
        Ok(())
    }

    /// The gear whose basin holds lever angle `q`, by the crests (0 = P ... 4 = S).
    pub fn gear_of(&self, q: f64) -> usize {
        self.crests.iter().filter(|c| q < **c).count()
    }

    /// Carriage position that puts the rod on the lever at angle `q`, for a lever angle the rod
    /// can reach (between 0 and 180°, exclusive).
    pub fn x_for(&self, q: f64) -> Option<f64> {
        (q > 0.0 && q < std::f64::consts::PI).then(|| self.h / q.tan())
    }
}

/// What the rig's sensors give: the lever's and the joint's encoders and the effort.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensors {
    /// Lever angle (rad).
    pub phi1: f64,
    /// Passive-joint angle (rad).
    pub joint_angle: f64,
    /// Torque the robot applies to the lever (N.m); negative while the rod meets resistance.
    pub robot_torque: f64,
}

impl Default for Sensors {
    /// The rod upright on the lever (90°, joint on its self-lock block), no effort.
    fn default() -> Self {
        Sensors {
            phi1: 90.0 * DEG,
            joint_angle: std::f64::consts::PI,
            robot_torque: 0.0,
        }
    }
}

/// What the controller commands: the actuator positions and their lock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    pub x: f64,
    pub y: f64,
    pub locked: bool,
}

/// Where the sequence is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Actuators locked, waiting before the next push.
    Dwell = 0,
    /// The carriage follows the lever and pushes it.
    Push = 1,
    /// Actuators locked; the lever runs by itself until it is at rest.
    Passive = 2,
    /// Every shift is done.
    Done = 3,
    /// A phase timed out; the actuators hold.
    Fault = 4,
    /// The characteristic's sweep: the carriage leads the lever at a constant lever rate.
    Sweep = 5,
}

impl Stage {
    /// Every stage, in the order of its code (the FMU's `stage` output).
    pub const ALL: [Stage; 6] = [
        Stage::Dwell,
        Stage::Push,
        Stage::Passive,
        Stage::Done,
        Stage::Fault,
        Stage::Sweep,
    ];

    /// The stage whose code is `code`, if any.
    pub fn from_code(code: f64) -> Option<Stage> {
        Stage::ALL.into_iter().find(|s| *s as u8 as f64 == code)
    }
}

/// The result of one shift, as the rig measures it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShiftRecord {
    pub from: usize,
    pub to: usize,
    /// Lever angle at which the actuators stopped and the passive run began (rad), and when (s).
    pub released_at: f64,
    pub release_time: f64,
    /// Largest resistance the rod met in the push (N.m, the largest −robot_torque).
    pub peak_effort: f64,
    /// Shift displacement: the passive joint's travel from release to rest (rad).
    pub displacement: f64,
    /// Lever angle at rest (rad).
    pub rest_angle: f64,
    /// The gear the measured rest angle lies in.
    pub gear_reached: usize,
    /// The lever came to rest past the target gear (toward S).
    pub gear_skip: bool,
    /// The lever came to rest before the target gear (fell back or stayed).
    pub fall_back: bool,
    /// From release until the lever was at rest (the start of the hold window) (s).
    pub settle_time: f64,
}

/// The controller's state between steps: plain data, so that it can be saved and restored.
#[derive(Clone, Debug, PartialEq)]
pub struct RigController {
    pub params: RigParams,
    pub shifts: Vec<(usize, usize)>,
    pub stage: Stage,
    /// The shift under way (index into the shifts).
    pub current: usize,
    pub stage_start: f64,
    pub t: f64,
    pub command: Command,
    pub motion: Option<Trapezoid>,
    /// In the push: the rod has met resistance.
    pub armed: bool,
    pub peak: f64,
    pub release: Option<(f64, f64, f64)>,
    pub last_phi1: Option<f64>,
    pub still_since: Option<f64>,
    /// In the sweep: the lever angle it started from (at `stage_start`).
    pub sweep_from: Option<f64>,
    pub records: Vec<ShiftRecord>,
    pub message: Option<String>,
}

impl RigController {
    /// A controller at the start of its sequence at time `t0`, the lever measured at `phi1`.
    pub fn new(params: RigParams, t0: f64, phi1: f64) -> Result<RigController, String> {
        params.validate()?;
        let shifts = params.shifts()?;
        let x = params.x_for(phi1).ok_or_else(|| {
            format!(
                "the measured lever angle {:.4} deg is outside (0, 180) deg",
                phi1 / DEG
            )
        })?;
        Ok(RigController {
            params,
            shifts,
            stage: Stage::Dwell,
            current: 0,
            stage_start: t0,
            t: t0,
            command: Command {
                x,
                y: 0.0,
                locked: true,
            },
            motion: None,
            armed: false,
            peak: 0.0,
            release: None,
            last_phi1: None,
            still_since: None,
            sweep_from: None,
            // a sequence holds at most MAX_SHIFTS records: no allocation while it runs
            records: Vec::with_capacity(MAX_SHIFTS),
            message: None,
        })
    }

    /// Restart the clock at `t0` (the importer's start time).
    pub fn set_start_time(&mut self, t0: f64) {
        self.t = t0;
        self.stage_start = t0;
    }

    pub fn params(&self) -> &RigParams {
        &self.params
    }

    pub fn shifts(&self) -> &[(usize, usize)] {
        &self.shifts
    }

    /// The command for the time reached.
    pub fn command(&self) -> Command {
        self.command
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    /// A warning for the log (a fault), taken once.
    pub fn take_message(&mut self) -> Option<String> {
        self.message.take()
    }

    fn enter(&mut self, stage: Stage, t: f64) {
        self.stage = stage;
        self.stage_start = t;
    }

    /// One communication step from `self.time()` to `t_end`, with the sensors measured at the
    /// start of the step; the command is the one for `t_end`.
    pub fn step(&mut self, s: &Sensors, t_end: f64) {
        let t = self.t;
        let h = t_end - t;
        let speed = self.last_phi1.filter(|_| h > 0.0).map(|q| (s.phi1 - q) / h);
        self.last_phi1 = Some(s.phi1);
        let planned = match (self.stage, self.sweep_from) {
            (Stage::Sweep, Some(q0)) => self.sweep_duration(q0),
            _ => 0.0,
        };
        if matches!(
            self.stage,
            Stage::Dwell | Stage::Push | Stage::Passive | Stage::Sweep
        ) && t - self.stage_start > planned + self.params.timeout
        {
            self.message = Some(format!(
                "t = {t:.4} s: the {:?} phase of shift {} took longer than timeout = {:?} s; the actuators hold (a longer phase, such as a slower push: a larger timeout)",
                self.stage,
                self.current + 1,
                self.params.timeout
            ));
            self.command.locked = true;
            self.enter(Stage::Fault, t);
        }
        match self.stage {
            Stage::Dwell => {
                if self.current == 0 && self.records.is_empty() && self.motion.is_none() {
                    // before the first push the carriage sits where the rod meets the lever
                    if let Some(x) = self.params.x_for(s.phi1) {
                        self.command.x = x;
                    }
                }
                if t - self.stage_start >= self.params.dwell - 1e-12 {
                    let (from, to) = self.shifts[self.current];
                    // the shift starts where the lever is: in the gear it is planned from
                    let measured = self.params.gear_of(s.phi1);
                    if measured != from {
                        self.message = Some(format!(
                            "t = {t:.4} s: shift {} is planned from {}, but the lever is in {} ({:.3} deg); the actuators hold",
                            self.current + 1,
                            GEARS[from],
                            GEARS[measured],
                            s.phi1 / DEG
                        ));
                        self.command.locked = true;
                        self.enter(Stage::Fault, t);
                        self.t = t_end;
                        return;
                    }
                    if self.params.characteristic {
                        self.start_sweep(s.phi1, t, t_end);
                        self.t = t_end;
                        return;
                    }
                    let target = self.params.crests[to - 1] - self.params.overtravel;
                    self.motion = Some(Trapezoid::new(
                        t,
                        self.command.x,
                        // validate() keeps every push target in (0, pi)
                        self.params.x_for(target).unwrap_or(self.command.x),
                        self.params.slider_speed,
                        self.params.slider_accel,
                    ));
                    self.armed = false;
                    self.peak = 0.0;
                    self.command.locked = false;
                    self.enter(Stage::Push, t);
                    self.command.x = self.motion.as_ref().expect("set above").position(t_end);
                }
            }
            Stage::Push => {
                let effort = -s.robot_torque;
                if effort > 0.0 {
                    self.armed = true;
                    self.peak = self.peak.max(effort);
                }
                if self.armed && s.robot_torque > self.params.release_torque {
                    // stop and hold where the carriage is; the release is measured at the next
                    // sample, where the lever starts its passive run
                    self.command.locked = true;
                    self.release = None;
                    self.still_since = None;
                    self.enter(Stage::Passive, t);
                } else {
                    let m = self.motion.as_ref().expect("a push has a motion");
                    if t >= m.end_time() {
                        let to = self.shifts[self.current].1;
                        self.message = Some(format!(
                            "t = {t:.4} s: shift {} reached the end of its push at {:.3} deg, overtravel = {:.3} deg past {} = {:.3} deg, without the effort turning to assist; the actuators hold (a longer push: a larger overtravel)",
                            self.current + 1,
                            s.phi1 / DEG,
                            self.params.overtravel / DEG,
                            CREST_NAMES[to - 1],
                            self.params.crests[to - 1] / DEG
                        ));
                        self.command.locked = true;
                        self.enter(Stage::Fault, t);
                    } else {
                        self.command.x = m.position(t_end);
                    }
                }
            }
            Stage::Passive if self.release.is_none() => {
                self.release = Some((s.phi1, t, s.joint_angle));
            }
            Stage::Passive => {
                let still = speed.is_some_and(|v| v.abs() < self.params.rest_speed);
                if !still {
                    self.still_since = None;
                } else {
                    let since = *self.still_since.get_or_insert(t);
                    if t - since >= self.params.hold_time - 1e-12 {
                        self.finish_shift(s, since, t);
                    }
                }
            }
            Stage::Sweep => {
                let q0 = self.sweep_from.expect("a sweep has its start");
                if t >= self.stage_start + self.sweep_duration(q0) {
                    self.command.locked = true;
                    self.enter(Stage::Done, t);
                } else if let Some(x) = self.params.x_for(self.sweep_angle(q0, t_end)) {
                    self.command.x = x;
                }
            }
            Stage::Done | Stage::Fault => {}
        }
        self.t = t_end;
    }

    /// How long the sweep from lever angle `q0` to `characteristic_end` takes (s).
    pub fn sweep_duration(&self, q0: f64) -> f64 {
        (q0 - self.params.characteristic_end).max(0.0) / self.params.characteristic_rate
    }

    /// The lever angle the sweep from `q0` leads the lever to at time `t`.
    fn sweep_angle(&self, q0: f64, t: f64) -> f64 {
        (q0 - self.params.characteristic_rate * (t - self.stage_start))
            .max(self.params.characteristic_end)
    }

    /// Begin the characteristic's sweep at `t` from the measured lever angle `q0`, or fault if
    /// the sweep's end is not toward S of it.
    fn start_sweep(&mut self, q0: f64, t: f64, t_end: f64) {
        if q0 <= self.params.characteristic_end {
            self.message = Some(format!(
                "t = {t:.4} s: the characteristic's sweep ends at characteristic_end = {:.3} deg, not toward S of the lever at {:.3} deg; the actuators hold",
                self.params.characteristic_end / DEG,
                q0 / DEG
            ));
            self.command.locked = true;
            self.enter(Stage::Fault, t);
            return;
        }
        self.sweep_from = Some(q0);
        self.command.locked = false;
        self.enter(Stage::Sweep, t);
        if let Some(x) = self.params.x_for(self.sweep_angle(q0, t_end)) {
            self.command.x = x;
        }
    }

    fn finish_shift(&mut self, s: &Sensors, rest_from: f64, t: f64) {
        let (from, to) = self.shifts[self.current];
        let (released_at, release_time, joint0) =
            self.release.expect("a passive phase follows a release");
        let gear = self.params.gear_of(s.phi1);
        self.records.push(ShiftRecord {
            from,
            to,
            released_at,
            release_time,
            peak_effort: self.peak,
            displacement: s.joint_angle - joint0,
            rest_angle: s.phi1,
            gear_reached: gear,
            gear_skip: gear > to,
            fall_back: gear < to,
            settle_time: rest_from - release_time,
        });
        self.current += 1;
        // the end of the sequence is reported by the stage (and in the FMU's logEvents), not
        // as a warning: after a gear-skip the next shift would start from a gear the lever is
        // not in, so the sequence ends there
        if self.current == self.shifts.len() || self.shifts[self.current].0 != gear {
            self.enter(Stage::Done, t);
        } else {
            self.enter(Stage::Dwell, t);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shift_order_is_parsed_into_consecutive_shifts_and_bad_orders_are_refused() {
        let p = RigParams::default();
        assert_eq!(p.shifts().unwrap(), vec![(0, 1), (1, 2), (2, 3), (3, 4)]);
        let with = |s: &str| RigParams {
            shift_order: s.into(),
            ..RigParams::default()
        };
        assert_eq!(with("N,D,S").shifts().unwrap(), vec![(2, 3), (3, 4)]);
        assert_eq!(with("P->R").shifts().unwrap(), vec![(0, 1)]);
        assert!(with("PNS").shifts().unwrap_err().contains("P to N"));
        assert!(with("SD").shifts().unwrap_err().contains("S to D"));
        assert!(with("PX")
            .shifts()
            .unwrap_err()
            .contains("`X` is not a gear"));
        assert!(with("P").shifts().unwrap_err().contains("at least two"));
    }

    #[test]
    fn bad_parameters_are_refused_with_their_name() {
        let bad = |f: fn(&mut RigParams)| {
            let mut p = RigParams::default();
            f(&mut p);
            p.validate().unwrap_err()
        };
        assert!(bad(|p| p.slider_speed = 0.0).contains("slider_speed"));
        assert!(bad(|p| p.slider_accel = f64::NAN).contains("slider_accel"));
        assert!(bad(|p| p.release_torque = -1.0).contains("release_torque"));
        assert!(bad(|p| p.hold_time = -1.0).contains("hold_time"));
        assert!(bad(|p| p.crests.swap(0, 1)).contains("decrease"));
    }

    #[test]
    fn a_shift_from_a_gear_the_lever_is_not_in_is_a_fault_naming_the_measured_gear() {
        let p = RigParams {
            dwell: 0.0,
            ..RigParams::default()
        };
        let mut c = RigController::new(p, 0.0, 79.2 * DEG).unwrap();
        let s = Sensors {
            phi1: 79.2 * DEG,
            ..Sensors::default()
        };
        c.step(&s, 1e-3);
        assert_eq!(c.stage, Stage::Fault);
        assert!(c.command().locked);
        let m = c.take_message().unwrap();
        assert!(
            m.contains("shift 1 is planned from P, but the lever is in N"),
            "{m}"
        );
        assert!(c.records.is_empty());
    }

    #[test]
    fn gears_by_measured_angle_follow_the_crests() {
        let p = RigParams::default();
        for (deg, gear) in [(94.0, 0), (86.0, 1), (79.2, 2), (72.95, 3), (67.5, 4)] {
            assert_eq!(p.gear_of(deg * DEG), gear, "{deg} deg");
        }
    }

    #[test]
    fn release_happens_when_the_effort_turns_from_resisting_to_assisting() {
        // the lever rests in N: the sequence starts there
        let p = RigParams {
            dwell: 0.0,
            shift_order: "NDS".into(),
            ..RigParams::default()
        };
        let mut c = RigController::new(p, 0.0, 79.2 * DEG).unwrap();
        let h = 1e-3;
        let mut t = 0.0;
        let sensors = |torque: f64| Sensors {
            phi1: 79.0 * DEG,
            joint_angle: std::f64::consts::PI,
            robot_torque: torque,
        };
        c.step(&sensors(0.0), t + h);
        t += h;
        assert_eq!(c.stage, Stage::Push);
        assert!(!c.command().locked);
        // no contact yet: a positive torque before any resistance does not release
        c.step(&sensors(0.5), t + h);
        t += h;
        assert_eq!(c.stage, Stage::Push);
        for torque in [-2.0, -4.0, -1.0, 0.05] {
            c.step(&sensors(torque), t + h);
            t += h;
            assert_eq!(c.stage, Stage::Push, "torque {torque}");
        }
        c.step(&sensors(0.2), t + h);
        t += h;
        assert_eq!(c.stage, Stage::Passive);
        assert!(c.command().locked);
        // the release is the angle measured when the lock has taken effect
        c.step(&sensors(0.0), t + h);
        assert_eq!(c.release, Some((79.0 * DEG, t, std::f64::consts::PI)));
    }
}
