//! The shift robot as a hybrid system: continuous passive dynamics integrated by Dormand–Prince,
//! with every switching instant (stick, slip, impact, rest) located on the dense output.

use crate::ode::{brent_root, Dopri5, OdeSystem, SolverError, Stats, Tolerances};
use crate::physics::kinematics::{self, lever_inertia, BaseAccel, Mechanism};
use crate::physics::{Detent, DetentState, ParamError, RobotParams, DEG};
use std::fmt;
use std::sync::Arc;

/// Event-location tolerance on time (s).
pub const EVENT_TIME_TOL: f64 = 1e-13;

/// Number of event indicators for external integration (Model Exchange).
pub const EVENT_INDICATORS: usize = 6;

/// Everything fixed for a run: parameters, options and tolerances.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    pub robot: RobotParams,
    /// false: the lever alone (Eq. 11), no blocks.
    pub robot_attached: bool,
    /// Start angle when starting locked (rad).
    pub phi0: f64,
    pub limit_block_enabled: bool,
    /// Joint angle of the limit block (rad).
    pub limit_block_joint_angle: f64,
    pub tol: Tolerances,
    /// Rebound speed below which the lever comes to rest on a stop (rad/s).
    pub rest_speed: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            robot: RobotParams::default(),
            robot_attached: true,
            phi0: 90.0 * DEG,
            limit_block_enabled: false,
            limit_block_joint_angle: 190.08 * DEG,
            tol: Tolerances::default(),
            rest_speed: 1e-4,
        }
    }
}

impl Config {
    /// Check every parameter: each on its own, then their relations.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_values()?;
        self.validate_relations()
    }

    /// Check the relations between the parameters: the robot's geometry, and a limit block only
    /// with the robot (it stops the robot's passive joint: without the robot there is none, and
    /// the block would be ignored).
    pub fn validate_relations(&self) -> Result<(), ParamError> {
        self.robot.validate_relations()?;
        if self.limit_block_enabled && !self.robot_attached {
            return Err(ParamError {
                name: "limit_block_enabled",
                value: true.into(),
                requirement: "false without the robot (the block stops the robot's passive joint)",
                against: Some(("robot_attached", false.into())),
            });
        }
        Ok(())
    }

    /// Check each parameter on its own against its physical range.
    pub fn validate_values(&self) -> Result<(), ParamError> {
        use crate::physics::params::{check, Rule};
        self.robot.validate_values()?;
        check("phi0", self.phi0, Rule::Positive)?;
        check(
            "limit_block_joint_angle",
            self.limit_block_joint_angle,
            Rule::Positive,
        )?;
        check("rel_tol", self.tol.rel, Rule::Positive)?;
        check("abs_tol", self.tol.abs, Rule::Positive)?;
        check("rest_speed", self.rest_speed, Rule::Positive)?;
        if self.tol.rel > 0.1 || self.tol.rel < 1e-14 {
            return Err(ParamError {
                name: "rel_tol",
                value: self.tol.rel.into(),
                requirement: "in [1e-14, 0.1]",
                against: None,
            });
        }
        if self.phi0 >= std::f64::consts::PI {
            return Err(ParamError {
                name: "phi0",
                value: self.phi0.into(),
                requirement: "below 180 deg",
                against: None,
            });
        }
        Ok(())
    }
}

/// Inputs of the robot (docs/model.md section 6).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// X actuator position (m).
    pub x: f64,
    /// Y actuator position (m).
    pub y: f64,
    pub locked: bool,
    /// Acceleration of the base (m/s²), held over a communication step.
    pub base: BaseAccel,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            x: 0.0,
            y: 0.0,
            locked: true,
            base: BaseAccel::REST,
        }
    }
}

/// What stops the lever: a block of the passive joint, or an end stop of the housing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    SelfLock,
    Limit,
    /// The housing's stop beyond P (the top of the lever's travel).
    EndP,
    /// The housing's stop beyond S (the bottom of the lever's travel).
    EndS,
}

impl Stop {
    /// Does the stop stand above the lever (the lever presses into it with a positive torque)?
    fn above(self) -> bool {
        matches!(self, Stop::SelfLock | Stop::EndP)
    }
}

/// A base acceleration ramped linearly in time from the applied value (native drivers of a
/// sampled acceleration: `rate` in m/s³ from time `t0`); zero for the FMU, which holds it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Ramp {
    rate: BaseAccel,
    t0: f64,
}

/// Motion of the lever in the passive process.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// Slipping with the sign of q_dot (+1 or -1).
    Slip(f64),
    /// Held by friction.
    Stuck,
    /// Resting on a block that the static torque pushes it into.
    Resting(Stop),
}

/// Phase of the robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase {
    /// Position-controlled push; `q_hold` is the lowest angle reached in this phase.
    Active { q_hold: f64 },
    /// Actuators locked at `x_lock`, lever free (sections 3–5).
    Passive,
}

/// Why the model could not go on.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The lever angle is outside its travel between the end stops (a start or a rod position
    /// there; in the passive process the stops hold the lever).
    OutOfProfile { t: f64, q: f64, range: (f64, f64) },
    /// The integrator failed.
    Solver(String),
    /// Parameters that are valid one by one do not fit together (the message names them).
    Parameter(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::OutOfProfile { t, q, range } => write!(
                f,
                "at t = {t:.6} s the lever angle {:.4} deg is outside the lever's travel between the end stops, [{:.4}, {:.4}] deg",
                q / DEG,
                range.0 / DEG,
                range.1 / DEG
            ),
            ModelError::Solver(m) => write!(f, "integrator failure: {m}"),
            ModelError::Parameter(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ModelError {}

/// The state that evolves: continuous part and discrete part. Plain data, `Copy`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    pub t: f64,
    pub q: f64,
    pub qd: f64,
    /// Friction work since the start (J).
    pub w_friction: f64,
    /// Kinetic energy lost in impacts and in coming to rest on stops (J).
    pub w_impact: f64,
    pub phase: Phase,
    pub motion: Motion,
    /// Start angle and actuator lock position of the current (or last) passive process.
    pub phi0: f64,
    pub x_lock: f64,
    /// Lever angle of the limit block in the current passive process (rad).
    pub q_lim: f64,
    pub lock_hits: u32,
    pub limit_hits: u32,
    /// Impacts on the end stops in this process.
    pub end_hits: u32,
    /// The lever sticks or rests on a stop: it came to rest in the passive process and has not
    /// slipped since (the active phase after it keeps that process's value).
    pub settled: bool,
    /// Time since the start of the passive process at which the lever last came to rest (s),
    /// -1 while it has not or slips again.
    pub settle_time: f64,
    pub process_start: f64,
    pub target_gear: u32,
    /// Inputs applied at the last communication point.
    pub applied: Inputs,
    /// In the active phase: the rod touches the lever and pushes it.
    pub pushing: bool,
}

/// Outputs of the model (docs/variables.md).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub time: f64,
    pub phi1: f64,
    pub phi1_dot: f64,
    pub phi2: f64,
    pub l3: f64,
    pub joint_angle: f64,
    pub gamma: f64,
    pub shift_torque: f64,
    pub detent_torque: f64,
    pub friction_torque: f64,
    pub spring_force: f64,
    pub transmission_angle: f64,
    pub robot_torque: f64,
    pub energy: f64,
    pub dissipated_energy: f64,
    pub phi1_ddot: f64,
    pub friction_work: f64,
    pub friction_power: f64,
    pub gear: i32,
    pub target_gear: i32,
    pub limit_hits: i32,
    pub lock_hits: i32,
    pub end_stop_hits: i32,
    pub settled: bool,
    /// Settled in a gear past the target (the lever ran on, toward S).
    pub gear_skip: bool,
    /// Settled in a gear before the target (the lever fell back or stayed).
    pub fall_back: bool,
    pub settle_time: f64,
    pub limit_block_lever_angle: f64,
}

/// Right-hand side of the passive process while slipping in direction `dir`.
/// State: `[q, q_dot, friction work]`.
struct PassiveSlip<'a> {
    robot: &'a RobotParams,
    detent: &'a Detent,
    mech: Mechanism,
    dir: f64,
    base: BaseAccel,
    ramp: Ramp,
}

impl OdeSystem<3> for PassiveSlip<'_> {
    type Error = f64;
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 3], dy: &mut [f64; 3]) -> Result<(), f64> {
        let (q, qd) = (y[0], y[1]);
        let d = self.detent.at(q).ok_or(q)?;
        let base = self.base.ramped(self.ramp.rate, t - self.ramp.t0);
        let inr = kinematics::inertia(self.robot, self.mech, q, base);
        let tau_f = -self.dir * d.tau_f_max;
        dy[0] = qd;
        dy[1] = (d.tau_e + tau_f - inr.half_dm * qd * qd - inr.dv) / inr.m;
        dy[2] = self.dir * d.tau_f_max * qd;
        Ok(())
    }
}

/// Events watched while slipping.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Event {
    Reversal,
    Hit(Stop),
}

/// The shift robot and gear shifter: configuration, shifter data, state, integrator.
#[derive(Clone, Debug)]
pub struct ShiftRobot {
    cfg: Config,
    detent: Arc<Detent>,
    state: State,
    solver: Dopri5<3>,
    /// A message for the importer's log (unlocking while moving), taken by [`Self::take_warning`].
    warning: Option<String>,
    /// The base acceleration's ramp during [`Self::advance_ramped`], zero otherwise.
    ramp: Ramp,
}

/// A passive process may start at `phi0` (rad): inside the lever's travel between the end
/// stops ([`Detent::end_stops`]). The start's own error, naming the parameter, before any run.
pub fn check_phi0(detent: &Detent, phi0: f64) -> Result<(), ModelError> {
    let (lo, hi) = detent.end_stops();
    if (lo..=hi).contains(&phi0) {
        return Ok(());
    }
    Err(ModelError::Parameter(format!(
        "phi0 = {:.4} deg is outside the lever's travel between the end stops, [{:.4}, {:.4}] deg",
        phi0 / DEG,
        lo / DEG,
        hi / DEG
    )))
}

impl ShiftRobot {
    /// A robot in its starting state (docs/model.md section 6, "Starting state").
    pub fn new(cfg: Config, detent: Arc<Detent>, inputs: Inputs) -> Result<ShiftRobot, ModelError> {
        let solver = Dopri5::new(cfg.tol);
        let (lo, hi) = detent.end_stops();
        let state = State {
            t: 0.0,
            q: cfg.phi0,
            qd: 0.0,
            w_friction: 0.0,
            w_impact: 0.0,
            phase: Phase::Passive,
            motion: Motion::Stuck,
            phi0: cfg.phi0,
            x_lock: kinematics::x_for_lever_angle(&cfg.robot, cfg.phi0),
            q_lim: lo,
            lock_hits: 0,
            limit_hits: 0,
            end_hits: 0,
            settled: false,
            settle_time: -1.0,
            process_start: 0.0,
            target_gear: 0,
            applied: inputs,
            pushing: false,
        };
        let mut m = ShiftRobot {
            cfg,
            detent,
            state,
            solver,
            warning: None,
            ramp: Ramp::default(),
        };
        let range = (lo, hi);
        if inputs.locked {
            check_phi0(&m.detent, m.cfg.phi0)?;
            m.check_limit_block()?;
            m.start_passive(m.state.x_lock);
        } else {
            let q = kinematics::lever_angle_for_x(&m.cfg.robot, inputs.x);
            if !(lo..=hi).contains(&q) {
                return Err(ModelError::OutOfProfile { t: 0.0, q, range });
            }
            m.state.q = q;
            m.state.phase = Phase::Active { q_hold: q };
        }
        Ok(m)
    }

    /// With the block enabled, its joint angle must put it inside the lever's travel in this
    /// process, between phi0 and the end stop beyond it: otherwise the block would silently
    /// never be met.
    fn check_limit_block(&self) -> Result<(), ModelError> {
        if !self.limit_active() {
            return Ok(());
        }
        let (stop, _) = self.detent.end_stops();
        let (p, phi0) = (&self.cfg.robot, self.cfg.phi0);
        let joint = self.cfg.limit_block_joint_angle;
        if kinematics::lever_angle_for_joint_angle(p, phi0, joint, stop).is_some_and(|q| q > stop) {
            return Ok(());
        }
        let x_lock = kinematics::x_for_lever_angle(p, phi0);
        let at = |q: f64| kinematics::robot_pose(p, x_lock, q).theta_j.v / DEG;
        Err(ModelError::Parameter(format!(
            "limit_block_joint_angle = {:.4} deg puts the enabled limit block outside the lever's travel from phi0 = {:.4} deg to the end stop at {:.4} deg: it must lie in ({:.4}, {:.4}) deg",
            joint / DEG,
            phi0 / DEG,
            stop / DEG,
            at(phi0),
            at(stop)
        )))
    }

    /// Move the starting state to time `t0` (before any step).
    pub fn set_start_time(&mut self, t0: f64) {
        let dt = t0 - self.state.t;
        self.state.t = t0;
        self.state.process_start += dt;
        let s = &self.state;
        self.solver.reset(s.t, [s.q, s.qd, s.w_friction]);
    }

    pub fn config(&self) -> &Config {
        &self.cfg
    }

    pub fn detent(&self) -> &Detent {
        &self.detent
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn time(&self) -> f64 {
        self.state.t
    }

    pub fn stats(&self) -> Stats {
        self.solver.stats
    }

    /// Leave a message for the importer's log (appended to one not yet taken).
    pub fn warn(&mut self, text: String) {
        self.warning = Some(match self.warning.take() {
            Some(w) => format!("{w}; {text}"),
            None => text,
        });
    }

    pub fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    /// Replace the whole evolving state (FMU state restore). The configuration must match.
    pub fn restore(&mut self, state: State, solver: Dopri5<3>) {
        self.state = state;
        self.solver = solver;
    }

    pub fn solver(&self) -> &Dopri5<3> {
        &self.solver
    }

    /// One evaluation of the passive right-hand side `[q_dot, q_ddot, friction power]` while
    /// slipping in direction `dir` (for benchmarks and external checks); `Err(q)` off the profile.
    pub fn passive_rhs(&self, dir: f64, y: &[f64; 3]) -> Result<[f64; 3], f64> {
        let sys = self.slip(dir);
        let mut dy = [0.0; 3];
        sys.rhs(self.state.t, y, &mut dy)?;
        Ok(dy)
    }

    // ------------------------------------------------------------------ external integration
    // The same hybrid automaton, integrated by somebody else (FMI Model Exchange): the importer
    // sets time and continuous states, reads derivatives and event indicators, and calls
    // [`Self::update_discrete`] at events.

    /// Continuous states `[q, q_dot, friction work]`.
    pub fn continuous_states(&self) -> [f64; 3] {
        [self.state.q, self.state.qd, self.state.w_friction]
    }

    pub fn set_time(&mut self, t: f64) {
        self.state.t = t;
    }

    pub fn set_continuous_states(&mut self, y: [f64; 3]) {
        self.state.q = y[0];
        self.state.qd = y[1];
        self.state.w_friction = y[2];
    }

    /// Derivatives of the continuous states in the current discrete mode (zero unless slipping).
    pub fn derivatives(&self) -> Result<[f64; 3], ModelError> {
        match (self.state.phase, self.state.motion) {
            (Phase::Passive, Motion::Slip(dir)) => self
                .passive_rhs(dir, &self.continuous_states())
                .map_err(|q| self.range_error(self.state.t, q)),
            _ => Ok([0.0; 3]),
        }
    }

    /// Event indicators: a sign change of any of them is an event (a positive constant where an
    /// indicator does not apply in the current mode). In order: velocity reversal, stick-to-slip
    /// margin, self-lock contact, limit contact, release from a block or stop, end-stop contact.
    pub fn event_indicators(&self) -> [f64; EVENT_INDICATORS] {
        let s = &self.state;
        let mut z = [1.0; EVENT_INDICATORS];
        if s.phase != Phase::Passive {
            return z;
        }
        let at_rest = |m: &ShiftRobot| {
            m.detent
                .at(s.q)
                .map(|d| (m.tau_static(s.q, &d, m.base_at(s.t)), d.tau_f_max))
        };
        // Indicators depend on the mode and are never exactly zero at a consistent state: a slip
        // that starts from rest (q̇ = 0) accelerates in its direction, and a lever on a block
        // that it leaves (after a rebound, or at the start on the self-lock block) moves away
        // from it; in those states the indicator is armed (+1) until the motion has moved it
        // off zero, so that an importer that detects a crossing only by a strict sign change
        // finds every event, and none twice.
        match s.motion {
            Motion::Slip(dir) => {
                z[0] = if s.qd == 0.0 { 1.0 } else { dir * s.qd };
                if self.cfg.robot_attached {
                    z[2] = if s.q >= s.phi0 && dir < 0.0 {
                        1.0
                    } else {
                        s.phi0 - s.q
                    };
                }
                if self.limit_active() {
                    z[3] = if s.q <= s.q_lim && dir > 0.0 {
                        1.0
                    } else {
                        s.q - s.q_lim
                    };
                }
                let (lo, hi) = self.detent.end_stops();
                let to_p = if s.q >= hi && dir < 0.0 {
                    1.0
                } else {
                    hi - s.q
                };
                let to_s = if s.q <= lo && dir > 0.0 {
                    1.0
                } else {
                    s.q - lo
                };
                z[5] = to_p.min(to_s);
            }
            Motion::Stuck => {
                if let Some((ts, fmax)) = at_rest(self) {
                    z[1] = fmax - ts.abs();
                }
            }
            Motion::Resting(stop) => {
                if let Some((ts, _)) = at_rest(self) {
                    z[4] = if stop.above() { ts } else { -ts };
                }
            }
        }
        z
    }

    /// Apply what the event indicators (or new inputs) say happened at the current time and state:
    /// impacts, reversals with stick or slip, release from a block, phase changes. Returns true if
    /// the continuous states changed.
    pub fn update_discrete(&mut self, inputs: Inputs) -> Result<bool, ModelError> {
        let before = self.continuous_states();
        self.set_inputs(inputs)?;
        let mut changed = self.continuous_states() != before;
        let (lo, hi) = self.detent.end_stops();
        // At most one event at a time: an impact already includes coming to rest, and a
        // reversal leaves q_dot = 0 with the stick/slip decision made. A root finder may land
        // exactly on q_dot = 0: that is a reversal when the acceleration of the current mode
        // points against the slip direction, and a slip just begun from rest when it points along.
        let s = self.state;
        if s.phase != Phase::Passive {
            return Ok(changed);
        }
        // an importer locates an end stop's contact to its tolerance, or only at the end of its
        // step: a slipping lever past a stop, still on the plate, hits it
        let (plate_lo, plate_hi) = self.detent.lever_range();
        let slipping = matches!(s.motion, Motion::Slip(_));
        if !(plate_lo..=plate_hi).contains(&s.q) || (!slipping && !(lo..=hi).contains(&s.q)) {
            return Err(self.range_error(s.t, s.q));
        }
        match s.motion {
            Motion::Slip(dir) => {
                let ev = if self.cfg.robot_attached && s.q >= s.phi0 && s.qd > 0.0 {
                    Some(Event::Hit(Stop::SelfLock))
                } else if self.limit_active() && s.q <= s.q_lim && s.qd < 0.0 {
                    Some(Event::Hit(Stop::Limit))
                } else if s.q >= hi && s.qd > 0.0 {
                    Some(Event::Hit(Stop::EndP))
                } else if s.q <= lo && s.qd < 0.0 {
                    Some(Event::Hit(Stop::EndS))
                } else if dir * s.qd < 0.0 || (s.qd == 0.0 && dir * self.derivatives()?[1] <= 0.0) {
                    Some(Event::Reversal)
                } else {
                    None
                };
                if let Some(ev) = ev {
                    self.apply_event(ev, s.q, s.qd)?;
                    changed = true;
                }
            }
            // stuck or resting: decide again if the torques no longer hold the lever
            Motion::Stuck | Motion::Resting(_) => {
                let z = self.event_indicators();
                if z[1] < 0.0 || z[4] < 0.0 {
                    self.release();
                    changed = true;
                }
            }
        }
        Ok(changed)
    }

    fn mechanism(&self) -> Mechanism {
        if self.cfg.robot_attached {
            Mechanism::Robot {
                x_lock: self.state.x_lock,
            }
        } else {
            Mechanism::LeverOnly
        }
    }

    fn range_error(&self, t: f64, q: f64) -> ModelError {
        ModelError::OutOfProfile {
            t,
            q,
            range: self.detent.end_stops(),
        }
    }

    /// The base acceleration at time `t`: the applied one, ramped during
    /// [`Self::advance_ramped`].
    fn base_at(&self, t: f64) -> BaseAccel {
        self.state
            .applied
            .base
            .ramped(self.ramp.rate, t - self.ramp.t0)
    }

    /// The passive right-hand side slipping in direction `dir`, in the current mechanism and
    /// base acceleration.
    fn slip(&self, dir: f64) -> PassiveSlip<'_> {
        PassiveSlip {
            robot: &self.cfg.robot,
            detent: &self.detent,
            mech: self.mechanism(),
            dir,
            base: self.state.applied.base,
            ramp: self.ramp,
        }
    }

    /// Every non-friction generalized force at rest, tau_e - V' (section 4), on a base
    /// accelerating at `base`.
    fn tau_static(&self, q: f64, d: &DetentState, base: BaseAccel) -> f64 {
        d.tau_e - kinematics::inertia(&self.cfg.robot, self.mechanism(), q, base).dv
    }

    /// While the lever is held (stuck, or resting on a stop): how far the torques at time `t`
    /// are from no longer holding it (negative: it moves); `None` while it slips.
    fn hold_margin(&self, t: f64) -> Option<f64> {
        let s = &self.state;
        if s.phase != Phase::Passive {
            return None;
        }
        let d = self.detent.at(s.q)?;
        let ts = self.tau_static(s.q, &d, self.base_at(t));
        match s.motion {
            Motion::Slip(_) => None,
            Motion::Stuck => Some(d.tau_f_max - ts.abs()),
            Motion::Resting(stop) if stop.above() => Some(ts),
            Motion::Resting(_) => Some(-ts),
        }
    }

    /// The stop the lever stands at, if any: at `q` on the side the stop blocks.
    fn stop_at(&self, q: f64) -> Option<Stop> {
        let s = &self.state;
        let (lo, hi) = self.detent.end_stops();
        if self.cfg.robot_attached && q >= s.phi0 {
            Some(Stop::SelfLock)
        } else if self.limit_active() && q <= s.q_lim {
            Some(Stop::Limit)
        } else if q >= hi {
            Some(Stop::EndP)
        } else if q <= lo {
            Some(Stop::EndS)
        } else {
            None
        }
    }

    /// The torques no longer hold the lever (its hold margin has reached zero): a stuck lever
    /// slips, or rests on the stop it stands at if they push it into that; one resting on a stop
    /// sticks there or slips off. Always a change of motion, so that an event loop advances.
    fn release(&mut self) {
        let q = self.state.q;
        let on = self.stop_at(q);
        match self.state.motion {
            Motion::Stuck => {
                let Some(d) = self.detent.at(q) else { return };
                let ts = self.tau_static(q, &d, self.base_at(self.state.t));
                self.state.qd = 0.0;
                self.set_motion(match on {
                    Some(stop) if stop.above() == (ts > 0.0) => Motion::Resting(stop),
                    _ => Motion::Slip(if ts > 0.0 { 1.0 } else { -1.0 }),
                });
            }
            Motion::Resting(_) => self.set_rest(q, on),
            Motion::Slip(_) => {}
        }
    }

    /// The base acceleration changed while the lever is in its passive process: a held lever
    /// is decided again, a slipping one goes on with the new right-hand side.
    fn rebase(&mut self) {
        if self.state.phase != Phase::Passive {
            return;
        }
        if self.hold_margin(self.state.t).is_some_and(|m| m < 0.0) {
            self.release();
        }
        let s = &self.state;
        self.solver
            .restart_keep_step(s.t, [s.q, s.qd, s.w_friction]);
    }

    /// Begin a passive process with the actuators locked at `x_lock`, lever at rest at q.
    fn start_passive(&mut self, x_lock: f64) {
        let s = &mut self.state;
        s.phase = Phase::Passive;
        s.x_lock = x_lock;
        s.phi0 = kinematics::lever_angle_for_x(&self.cfg.robot, x_lock);
        s.qd = 0.0;
        s.lock_hits = 0;
        s.limit_hits = 0;
        s.end_hits = 0;
        s.settled = false;
        s.settle_time = -1.0;
        s.process_start = s.t;
        s.pushing = false;
        s.target_gear = self.detent.target_gear(s.phi0) as u32;
        let (lo, _) = self.detent.lever_range();
        s.q_lim = if self.cfg.robot_attached {
            kinematics::lever_angle_for_joint_angle(
                &self.cfg.robot,
                s.phi0,
                self.cfg.limit_block_joint_angle,
                lo,
            )
            .unwrap_or(lo)
        } else {
            lo
        };
        let on = (self.cfg.robot_attached && s.q >= s.phi0).then_some(Stop::SelfLock);
        let q = s.q;
        self.set_rest(q, on);
        self.solver
            .reset(self.state.t, [self.state.q, 0.0, self.state.w_friction]);
    }

    fn limit_active(&self) -> bool {
        self.cfg.robot_attached && self.cfg.limit_block_enabled
    }

    /// The lever is at rest at `q` (possibly on a block): stick, rest on the block, or slip off.
    fn set_rest(&mut self, q: f64, on: Option<Stop>) {
        let d = match self.detent.at(q) {
            Some(d) => d,
            None => return, // reported by the caller's range check
        };
        let ts = self.tau_static(q, &d, self.base_at(self.state.t));
        let motion = if ts.abs() <= d.tau_f_max {
            Motion::Stuck
        } else {
            match on {
                Some(stop) if stop.above() == (ts > 0.0) => Motion::Resting(stop),
                _ => Motion::Slip(ts.signum()),
            }
        };
        self.state.q = q;
        self.state.qd = 0.0;
        self.set_motion(motion);
    }

    /// The lever's motion in the passive process is now `motion`. It is settled while it does
    /// not slip, and its settle time is when it last came to rest (from the start of the
    /// passive process; -1 while it slips): a lever that a base acceleration shakes loose is
    /// no longer settled, and settles again where it next comes to rest.
    fn set_motion(&mut self, motion: Motion) {
        let s = &mut self.state;
        let at_rest = !matches!(motion, Motion::Slip(_));
        if at_rest && !s.settled {
            s.settle_time = s.t - s.process_start;
        } else if !at_rest {
            s.settle_time = -1.0;
        }
        s.settled = at_rest;
        s.motion = motion;
    }

    /// Store the inputs for the next communication interval and apply their edges now (at the
    /// current communication point): locking starts a passive process, unlocking an active one.
    /// In the active phase the lever follows the rod (quasi-static).
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), ModelError> {
        let t = self.state.t;
        let (ax, ay) = (inputs.base.ax, inputs.base.ay);
        if !(ax.is_finite() && ay.is_finite()) {
            return Err(ModelError::Parameter(format!(
                "the base acceleration ({ax}, {ay}) m/s2 is not finite"
            )));
        }
        let rebase = inputs.base != self.state.applied.base;
        if let Phase::Active { q_hold } = self.state.phase {
            let q_rod = kinematics::lever_angle_for_x(&self.cfg.robot, inputs.x);
            let q = q_hold.min(q_rod);
            let (lo, hi) = self.detent.end_stops();
            if !(lo..=hi).contains(&q) {
                return Err(self.range_error(t, q));
            }
            self.state.pushing = q_rod <= q_hold;
            self.state.q = q;
            self.state.phase = Phase::Active { q_hold: q };
            if inputs.locked {
                self.start_passive(inputs.x);
            }
        } else if !inputs.locked {
            if self.state.qd != 0.0 {
                self.warning = Some(format!(
                    "unlocked at t = {t:.6} s while the lever moves at {:.4} deg/s: the rod catches it (q_dot := 0)",
                    self.state.qd / DEG
                ));
            }
            let q = self.state.q;
            self.state.qd = 0.0;
            self.state.phase = Phase::Active { q_hold: q };
            self.state.applied = inputs;
            return self.set_inputs(inputs);
        }
        self.state.applied = inputs;
        if rebase {
            self.rebase();
        }
        Ok(())
    }

    /// Take a continuous input's new value between events (FMI Model Exchange in
    /// Continuous-Time Mode): the base acceleration acts on the derivatives and the event
    /// indicators at once; what it makes happen (a held lever slips) is an event the importer
    /// finds through the indicators.
    pub fn set_continuous_inputs(&mut self, inputs: Inputs) {
        if inputs.base.ax.is_finite() && inputs.base.ay.is_finite() {
            self.state.applied.base = inputs.base;
        }
    }

    /// Advance to `t_end`, locating and handling every event on the way.
    pub fn advance(&mut self, t_end: f64) -> Result<(), ModelError> {
        self.advance_sampled(t_end, f64::INFINITY, |_| {})
    }

    /// Advance to `t_end`, calling `sample` with the outputs at every multiple of `dt` on the way
    /// (from the dense output, without shortening the integrator's steps).
    pub fn advance_sampled<F: FnMut(&Outputs)>(
        &mut self,
        t_end: f64,
        dt: f64,
        sample: F,
    ) -> Result<(), ModelError> {
        self.advance_inner(t_end, dt, sample, false).map(|_| ())
    }

    /// Advance to `t_end` with the base acceleration ramped linearly from the applied value now
    /// to `to` at `t_end` (a sampled acceleration between two of its samples), calling `sample`
    /// as [`Self::advance_sampled`] does; afterwards `to` is applied and held.
    pub fn advance_ramped<F: FnMut(&Outputs)>(
        &mut self,
        t_end: f64,
        to: BaseAccel,
        dt: f64,
        sample: F,
    ) -> Result<(), ModelError> {
        self.ramped(t_end, to, dt, sample, false)
    }

    /// [`Self::advance_ramped`], calling `watch` also with the outputs just after each event
    /// on the way (an impact, a reversal, a stick or a slip), the same run: the lever's angle has
    /// its extremes at such events, so a watch of the samples and the events sees its exact
    /// range, which the samples alone miss by up to the angle travelled between two of them.
    pub fn advance_ramped_watching_events<F: FnMut(&Outputs)>(
        &mut self,
        t_end: f64,
        to: BaseAccel,
        dt: f64,
        watch: F,
    ) -> Result<(), ModelError> {
        self.ramped(t_end, to, dt, watch, true)
    }

    fn ramped<F: FnMut(&Outputs)>(
        &mut self,
        t_end: f64,
        to: BaseAccel,
        dt: f64,
        mut sample: F,
        at_events: bool,
    ) -> Result<(), ModelError> {
        let t0 = self.state.t;
        if !(to.ax.is_finite() && to.ay.is_finite()) {
            return Err(ModelError::Parameter(format!(
                "the base acceleration ({}, {}) m/s2 at t = {t_end} s is not finite",
                to.ax, to.ay
            )));
        }
        if t_end <= t0 {
            return Ok(());
        }
        let from = self.state.applied.base;
        let span = t_end - t0;
        self.ramp = Ramp {
            rate: BaseAccel {
                ax: (to.ax - from.ax) / span,
                ay: (to.ay - from.ay) / span,
            },
            t0,
        };
        if self.ramp.rate != BaseAccel::REST {
            // the right-hand side changes from now on: no derivative carried over
            let s = &self.state;
            self.solver
                .restart_keep_step(s.t, [s.q, s.qd, s.w_friction]);
        }
        // stopping at each event and going on is the same run as not stopping
        let result = loop {
            match self.advance_inner(t_end, dt, &mut sample, at_events) {
                Ok(Some(_)) => sample(&self.outputs()),
                done => break done,
            }
        };
        self.ramp = Ramp::default();
        let result = result.map(|_| ());
        if result.is_ok() && to != from {
            self.state.applied.base = to;
            self.rebase();
        }
        result
    }

    /// Advance to `t_end` or to the first event on the way (an impact, stick or slip, rest, the
    /// end of a push), handled: the time of that event if the run stopped at one before `t_end`.
    pub fn advance_to_event(&mut self, t_end: f64) -> Result<Option<f64>, ModelError> {
        self.advance_inner(t_end, f64::INFINITY, |_| {}, true)
    }

    fn advance_inner<F: FnMut(&Outputs)>(
        &mut self,
        t_end: f64,
        dt: f64,
        mut sample: F,
        stop_at_event: bool,
    ) -> Result<Option<f64>, ModelError> {
        // sample times are k * dt for integer k (no accumulated rounding), strictly after now
        let mut k_next = if dt.is_finite() {
            (self.state.t / dt * (1.0 + 1e-12) + 1e-9).floor() as u64 + 1
        } else {
            u64::MAX
        };
        let mut emit = |m: &ShiftRobot, upto: f64, interp: Option<&Dopri5<3>>, k: &mut u64| {
            if *k == u64::MAX {
                return;
            }
            let slack = 1e-12 * upto.abs().max(1.0);
            loop {
                let ts = *k as f64 * dt;
                if ts > upto + slack || ts > t_end + slack {
                    break;
                }
                let o = match interp {
                    Some(s) => {
                        let y = s.interpolate(ts.min(s.t()));
                        m.outputs_at(ts, y[0], y[1], y[2])
                    }
                    None => m.outputs_at(ts, m.state.q, m.state.qd, m.state.w_friction),
                };
                sample(&o);
                *k += 1;
            }
        };
        while self.state.t < t_end {
            let dir = match (self.state.phase, self.state.motion) {
                (Phase::Passive, Motion::Slip(dir)) => dir,
                _ => {
                    // nothing moves: the state is constant until the next input change, or
                    // until a ramped base acceleration no longer holds the lever
                    if let Some(te) = self.hold_breaks(t_end) {
                        emit(self, te, None, &mut k_next);
                        self.state.t = te;
                        self.release();
                        let s = &self.state;
                        self.solver
                            .restart_keep_step(s.t, [s.q, s.qd, s.w_friction]);
                        if stop_at_event && te < t_end {
                            return Ok(Some(te));
                        }
                        continue;
                    }
                    emit(self, t_end, None, &mut k_next);
                    self.state.t = t_end;
                    break;
                }
            };
            let sys = PassiveSlip {
                robot: &self.cfg.robot,
                detent: &self.detent,
                mech: self.mechanism(),
                dir,
                base: self.state.applied.base,
                ramp: self.ramp,
            };
            let y0 = [self.state.q, self.state.qd, self.state.w_friction];
            if self.solver.t() != self.state.t || self.solver.y() != &y0 {
                self.solver.restart_keep_step(self.state.t, y0);
            }
            let t0 = self.state.t;
            let t1 = match self.solver.step(&sys, t_end) {
                Ok(t1) => t1,
                Err(SolverError::Rhs { t, error: q }) => return Err(self.range_error(t, q)),
                Err(e) => return Err(ModelError::Solver(e.to_string())),
            };
            let y1 = *self.solver.y();
            match self.first_event(dir, t0, &y0, t1, &y1) {
                None => {
                    emit(self, t1, Some(&self.solver), &mut k_next);
                    self.state.t = t1;
                    self.state.q = y1[0];
                    self.state.qd = y1[1];
                    self.state.w_friction = y1[2];
                }
                Some((te, ev)) => {
                    emit(self, te, Some(&self.solver), &mut k_next);
                    let y = self.solver.interpolate(te);
                    self.state.t = te;
                    self.state.w_friction = y[2];
                    self.apply_event(ev, y[0], y[1])?;
                    let s = &self.state;
                    self.solver
                        .restart_keep_step(s.t, [s.q, s.qd, s.w_friction]);
                    if stop_at_event && te < t_end {
                        return Ok(Some(te));
                    }
                }
            }
        }
        self.state.t = t_end;
        Ok(None)
    }

    /// While the lever is held and the base acceleration ramps: the time before `t_end` at
    /// which the torques stop holding it. The static torque is linear in the acceleration, so
    /// the margin is concave in time and a sign change between the ends is the only way out.
    fn hold_breaks(&self, t_end: f64) -> Option<f64> {
        if self.ramp.rate == BaseAccel::REST {
            return None;
        }
        let t0 = self.state.t;
        let (a, b) = (self.hold_margin(t0)?, self.hold_margin(t_end)?);
        if b >= 0.0 {
            return None;
        }
        if a <= 0.0 {
            return Some(t0);
        }
        let g = |t: f64| self.hold_margin(t).unwrap_or(-1.0);
        Some(brent_root(g, t0, t_end, a, b, EVENT_TIME_TOL))
    }

    fn event_values(&self, dir: f64, y: &[f64; 3]) -> [(Event, f64); 5] {
        let (lo, hi) = self.detent.end_stops();
        let lock = if self.cfg.robot_attached {
            self.state.phi0 - y[0]
        } else {
            f64::INFINITY
        };
        let limit = if self.limit_active() {
            y[0] - self.state.q_lim
        } else {
            f64::INFINITY
        };
        [
            (Event::Reversal, dir * y[1]),
            (Event::Hit(Stop::SelfLock), lock),
            (Event::Hit(Stop::Limit), limit),
            (Event::Hit(Stop::EndP), hi - y[0]),
            (Event::Hit(Stop::EndS), y[0] - lo),
        ]
    }

    /// The earliest event in the last step `[t0, t1]`: an event function that was positive at
    /// t0 and is not at t1, located by Brent's method on the dense output.
    fn first_event(
        &self,
        dir: f64,
        t0: f64,
        y0: &[f64; 3],
        t1: f64,
        y1: &[f64; 3],
    ) -> Option<(f64, Event)> {
        let g0 = self.event_values(dir, y0);
        let g1 = self.event_values(dir, y1);
        let mut best: Option<(f64, Event)> = None;
        for k in 0..g0.len() {
            let (ev, a) = g0[k];
            let b = g1[k].1;
            if !(a > 0.0 && b <= 0.0) {
                continue;
            }
            let g = |t: f64| {
                let y = self.solver.interpolate(t);
                self.event_values(dir, &y)[k].1
            };
            let te = brent_root(g, t0, t1, a, b, EVENT_TIME_TOL);
            if best.is_none_or(|(tb, _)| te < tb) {
                best = Some((te, ev));
            }
        }
        best
    }

    fn apply_event(&mut self, ev: Event, q: f64, qd: f64) -> Result<(), ModelError> {
        match ev {
            Event::Reversal => {
                self.set_rest(q, None);
                Ok(())
            }
            Event::Hit(stop) => {
                let (s_end, p_end) = self.detent.end_stops();
                let q_stop = match stop {
                    Stop::SelfLock => self.state.phi0,
                    Stop::Limit => self.state.q_lim,
                    Stop::EndP => p_end,
                    Stop::EndS => s_end,
                };
                let e = match stop {
                    Stop::SelfLock => {
                        self.state.lock_hits += 1;
                        self.detent.params.restitution
                    }
                    Stop::Limit => {
                        self.state.limit_hits += 1;
                        self.detent.params.restitution
                    }
                    Stop::EndP | Stop::EndS => {
                        self.state.end_hits += 1;
                        self.detent.params.end_stop_restitution
                    }
                };
                let base = self.base_at(self.state.t);
                let m = kinematics::inertia(&self.cfg.robot, self.mechanism(), q_stop, base).m;
                let qd_plus = -e * qd;
                if qd_plus.abs() < self.cfg.rest_speed
                    || !self.rebound_leaves(q_stop, qd_plus, self.state.w_friction)
                {
                    self.state.w_impact += 0.5 * m * qd * qd;
                    self.set_rest(q_stop, Some(stop));
                } else {
                    self.state.w_impact += 0.5 * m * (qd * qd - qd_plus * qd_plus);
                    self.state.q = q_stop;
                    self.state.qd = qd_plus;
                    self.set_motion(Motion::Slip(qd_plus.signum()));
                }
                Ok(())
            }
        }
    }

    /// Does a rebound off the stop at `q_stop` at speed `v` lift the lever off it by an angle
    /// the lever's angle can hold? It rises `v² / 2|q̈|` before the torques turn it back (q̈ in
    /// the rebound's slip); below a few units in the last place of `q_stop` (~1e-15 rad) it
    /// never leaves the stop in floating point, and an integrator (ours or an importer's) that
    /// went on bouncing would chatter at the stop: it rests there instead, whatever
    /// `rest_speed` (on the default shifter's limit block, a rebound below about 3e-7 rad/s).
    fn rebound_leaves(&self, q_stop: f64, v: f64, w_friction: f64) -> bool {
        let resolution = 4.0 * f64::EPSILON * q_stop.abs().max(1.0);
        match self.passive_rhs(v.signum(), &[q_stop, v, w_friction]) {
            // pushed on away from the stop, or decelerated too slowly to turn back so soon
            Ok([_, qdd, _]) => qdd * v >= 0.0 || v * v > 2.0 * qdd.abs() * resolution,
            // off the plate: the motion's own check says so
            Err(_) => true,
        }
    }

    /// Outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        let s = &self.state;
        self.outputs_at(s.t, s.q, s.qd, s.w_friction)
    }

    /// Outputs for the discrete state of now and the continuous state `(q, qd, w)` at time `t`.
    pub fn outputs_at(&self, t: f64, q: f64, qd: f64, w_friction: f64) -> Outputs {
        let s = &self.state;
        let p = &self.cfg.robot;
        let x_rod = match s.phase {
            Phase::Passive => s.x_lock,
            Phase::Active { .. } => s.applied.x,
        };
        let pose = kinematics::robot_pose(p, x_rod, q);
        let mech = match s.phase {
            Phase::Passive => self.mechanism(),
            Phase::Active { .. } if self.cfg.robot_attached => Mechanism::Robot { x_lock: x_rod },
            Phase::Active { .. } => Mechanism::LeverOnly,
        };
        let base = self.base_at(t);
        let inr = kinematics::inertia(p, mech, q, base);
        let lever = lever_inertia(p, q, base);
        let mut o = Outputs {
            time: t,
            phi1: q,
            phi1_dot: qd,
            phi2: pose.phi2.v,
            l3: pose.l3.v,
            joint_angle: pose.theta_j.v,
            gamma: kinematics::gamma_for_y(p, s.applied.y),
            gear: self.detent.gear_index(q) as i32,
            target_gear: s.target_gear as i32,
            limit_hits: s.limit_hits as i32,
            lock_hits: s.lock_hits as i32,
            end_stop_hits: s.end_hits as i32,
            settled: s.settled,
            settle_time: s.settle_time,
            limit_block_lever_angle: s.q_lim,
            dissipated_energy: w_friction + s.w_impact,
            friction_work: w_friction,
            ..Outputs::default()
        };
        let judged = s.settled && matches!(s.phase, Phase::Passive);
        o.gear_skip = judged && o.gear > o.target_gear;
        o.fall_back = judged && o.gear < o.target_gear;
        let Some(d) = self.detent.at(q) else {
            return o;
        };
        let tau_static = d.tau_e - inr.dv;
        let (tau_f, qdd) = match (s.phase, s.motion) {
            (Phase::Active { .. }, _) if s.pushing => (d.tau_f_max, 0.0),
            (Phase::Active { .. }, _) => (
                (-(d.tau_e - lever.dv)).clamp(-d.tau_f_max, d.tau_f_max),
                0.0,
            ),
            (Phase::Passive, Motion::Slip(dir)) => {
                let tf = -dir * d.tau_f_max;
                (tf, (d.tau_e + tf - inr.half_dm * qd * qd - inr.dv) / inr.m)
            }
            (Phase::Passive, Motion::Stuck) => (-tau_static, 0.0),
            (Phase::Passive, Motion::Resting(_)) => (0.0, 0.0),
        };
        let tau_s = d.tau_e + tau_f;
        o.shift_torque = tau_s;
        o.detent_torque = d.tau_e;
        o.friction_torque = tau_f;
        o.spring_force = d.force;
        o.transmission_angle = d.lambda();
        o.robot_torque = match (s.phase, self.cfg.robot_attached) {
            (Phase::Active { .. }, _) if !s.pushing => 0.0,
            (Phase::Passive, false) => 0.0,
            _ => lever.m * qdd + lever.dv - tau_s,
        };
        o.energy = 0.5 * inr.m * qd * qd + inr.v + d.energy;
        o.phi1_ddot = qdd;
        if let (Phase::Passive, Motion::Slip(dir)) = (s.phase, s.motion) {
            o.friction_power = dir * d.tau_f_max * qd;
        }
        o
    }
}
