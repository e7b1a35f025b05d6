//! The paper's scenarios (docs/model.md section 8): the four passive shifting processes with and
//! without the robot, and the limit-block sweep in ND (Fig. 11).

use super::hybrid::{check_phi0, Config, Inputs, ModelError, Motion, Outputs, ShiftRobot, Stop};
use crate::physics::kinematics::{robot_pose, x_for_lever_angle, BaseAccel};
use crate::physics::{Detent, DEG};
use serde::Serialize;
use std::sync::Arc;

/// The four shifting processes and their start angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Process {
    PR,
    RN,
    ND,
    DS,
}

impl Process {
    pub const ALL: [Process; 4] = [Process::PR, Process::RN, Process::ND, Process::DS];

    /// Start angle phi0 (rad): 90, 82, 76.3, 70.4 deg (Table 1).
    pub fn phi0(self) -> f64 {
        DEG * match self {
            Process::PR => 90.0,
            Process::RN => 82.0,
            Process::ND => 76.3,
            Process::DS => 70.4,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Process::PR => "PR",
            Process::RN => "RN",
            Process::ND => "ND",
            Process::DS => "DS",
        }
    }

    pub fn parse(s: &str) -> Option<Process> {
        Process::ALL
            .into_iter()
            .find(|p| p.name().eq_ignore_ascii_case(s))
    }
}

/// How a passive process ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Outcome {
    pub phi0_deg: f64,
    pub robot_attached: bool,
    pub settled: bool,
    /// "stuck" (friction holds the lever), "held by self-lock block", "held by limit block",
    /// "held by the end stop beyond P" (or S), or "moving" if it had not settled by the end time.
    pub rest: &'static str,
    pub final_gear: String,
    pub target_gear: String,
    /// At rest past the target gear (toward S).
    pub gear_skip: bool,
    /// At rest before the target gear: the lever fell back or stayed.
    pub fall_back: bool,
    pub final_angle_deg: f64,
    pub settle_time: f64,
    pub lock_hits: u32,
    pub limit_hits: u32,
    /// Impacts on the housing's end stops (beyond P, beyond S).
    pub end_stop_hits: u32,
    pub rhs_evals: u64,
}

fn outcome(m: &ShiftRobot) -> Outcome {
    let o = m.outputs();
    let s = m.state();
    let gears = &m.detent().gears;
    let name = |i: i32| {
        gears
            .get(i as usize)
            .map(|g| g.name.clone())
            .unwrap_or_else(|| i.to_string())
    };
    Outcome {
        phi0_deg: s.phi0 / DEG,
        robot_attached: m.config().robot_attached,
        settled: s.settled,
        rest: match s.motion {
            _ if !s.settled => "moving",
            Motion::Resting(Stop::SelfLock) => "held by self-lock block",
            Motion::Resting(Stop::Limit) => "held by limit block",
            Motion::Resting(Stop::EndP) => "held by the end stop beyond P",
            Motion::Resting(Stop::EndS) => "held by the end stop beyond S",
            _ => "stuck",
        },
        final_gear: name(o.gear),
        target_gear: name(o.target_gear),
        gear_skip: o.gear_skip,
        fall_back: o.fall_back,
        final_angle_deg: o.phi1 / DEG,
        settle_time: o.settle_time,
        lock_hits: s.lock_hits,
        limit_hits: s.limit_hits,
        end_stop_hits: s.end_hits,
        rhs_evals: m.stats().rhs_evals,
    }
}

/// Run one passive process from `cfg.phi0` on a base accelerating as `signal` says (its time 0
/// the start), to `t_end`: the run does not end when the lever settles, since the load goes on.
pub fn run_on_base<F: FnMut(&Outputs)>(
    cfg: &Config,
    detent: Arc<Detent>,
    signal: &super::vehicle::BaseSignal,
    t_end: f64,
    dt: f64,
    mut sample: F,
) -> Result<Outcome, ModelError> {
    let inputs = Inputs {
        base: signal.at(0.0),
        ..Inputs::default()
    };
    let mut m = ShiftRobot::new(cfg.clone(), detent, inputs)?;
    if dt.is_finite() {
        sample(&m.outputs());
    }
    super::vehicle::drive(&mut m, signal, t_end, dt, false, &mut sample)?;
    Ok(outcome(&m))
}

/// Run one passive process from `cfg.phi0` at rest until it settles or `t_max` passes.
/// `sample` receives the outputs every `dt` seconds (pass `f64::INFINITY` for none).
pub fn run_passive<F: FnMut(&Outputs)>(
    cfg: &Config,
    detent: Arc<Detent>,
    t_max: f64,
    dt: f64,
    sample: F,
) -> Result<Outcome, ModelError> {
    run_passive_on(cfg, detent, BaseAccel::REST, t_max, dt, sample)
}

/// [`run_passive`] on a base accelerating at the constant `base` (the whole run).
pub fn run_passive_on<F: FnMut(&Outputs)>(
    cfg: &Config,
    detent: Arc<Detent>,
    base: BaseAccel,
    t_max: f64,
    dt: f64,
    mut sample: F,
) -> Result<Outcome, ModelError> {
    let mut m = ShiftRobot::new(
        cfg.clone(),
        detent,
        Inputs {
            base,
            ..Inputs::default()
        },
    )?;
    if dt.is_finite() {
        sample(&m.outputs());
    }
    // advance in chunks so that the run ends soon after the lever settles
    let chunk = 0.05;
    while m.time() < t_max && !m.state().settled {
        let t_next = (m.time() + chunk).min(t_max);
        m.advance_sampled(t_next, dt, &mut sample)?;
    }
    Ok(outcome(&m))
}

/// One row of the paper's table: a process with or without the robot.
pub fn run_process(
    base: &Config,
    detent: Arc<Detent>,
    process: Process,
    robot: bool,
) -> Result<Outcome, ModelError> {
    let cfg = Config {
        phi0: process.phi0(),
        robot_attached: robot,
        limit_block_enabled: false,
        ..base.clone()
    };
    run_passive(&cfg, detent, PAPER_T_MAX, f64::INFINITY, |_| {})
}

/// Longest a paper scenario runs before it is reported as not settled (s).
pub const PAPER_T_MAX: f64 = 10.0;

/// Longest end time a process may be given (s), by `simulate --t-end` or a study's `t_end`.
pub const MAX_T_END: f64 = 1e4;

/// The section-8 table: PR, RN, ND, DS, each with and without the robot.
/// One row of the section-8 table where each run stands alone: a run that fails (a lever
/// that leaves the plate) is its cell's error, not the table's.
pub type PaperCells = (
    Process,
    Result<Outcome, ModelError>,
    Result<Outcome, ModelError>,
);

/// The section-8 table, each run on its own (see [`PaperCells`]).
pub fn paper_cells(base: &Config, detent: Arc<Detent>) -> Vec<PaperCells> {
    Process::ALL
        .iter()
        .map(|&p| {
            (
                p,
                run_process(base, detent.clone(), p, true),
                run_process(base, detent.clone(), p, false),
            )
        })
        .collect()
}

pub fn paper_table(
    base: &Config,
    detent: Arc<Detent>,
) -> Result<Vec<(Process, Outcome, Outcome)>, ModelError> {
    Process::ALL
        .iter()
        .map(|&p| {
            Ok((
                p,
                run_process(base, detent.clone(), p, true)?,
                run_process(base, detent.clone(), p, false)?,
            ))
        })
        .collect()
}

/// Joint angle of a block placed at lever angle `q` for a process starting at `phi0`.
pub fn joint_angle_for_lever(base: &Config, phi0: f64, q: f64) -> f64 {
    robot_pose(&base.robot, x_for_lever_angle(&base.robot, phi0), q)
        .theta_j
        .v
}

/// The joint angle of a limit block placed by the lever angle `q` (rad) at which it stops the
/// lever in a process from `phi0` ([`joint_angle_for_lever`]), if the lever travels there: `phi0`
/// between the end stops ([`check_phi0`]) and `q` between the end stop beyond it and `phi0`.
/// Every way of placing the block by its lever angle (simulate, rig, sweep-limit, a study's
/// block axis) goes through this one check; the model checks a joint angle the same way.
pub fn limit_block_for_lever(
    base: &Config,
    detent: &Detent,
    phi0: f64,
    q: f64,
) -> Result<f64, ModelError> {
    check_phi0(detent, phi0)?;
    let (stop, _) = detent.end_stops();
    if q > stop && q < phi0 {
        return Ok(joint_angle_for_lever(base, phi0, q));
    }
    Err(ModelError::Parameter(format!(
        "a limit block at lever angle {:.4} deg is outside the lever's travel from phi0 = {:.4} deg to the end stop at {:.4} deg: it must lie in ({:.4}, {:.4}) deg",
        q / DEG,
        phi0 / DEG,
        stop / DEG,
        stop / DEG,
        phi0 / DEG
    )))
}

/// One limit-block position of the ND sweep (Fig. 11).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepRow {
    pub lever_angle_deg: f64,
    pub joint_angle_deg: f64,
    /// More than one impact on the limit block.
    pub secondary_collision: bool,
    pub outcome: Outcome,
}

/// ND with the limit block at each lever angle in `lever_angles` (rad). `progress` is called
/// after each run.
pub fn sweep_limit<P: FnMut()>(
    base: &Config,
    detent: Arc<Detent>,
    lever_angles: &[f64],
    progress: P,
) -> Result<Vec<SweepRow>, ModelError> {
    sweep_limit_from(base, detent, Process::ND.phi0(), lever_angles, progress)
}

/// The limit-block sweep of a passive process from `phi0` (rad): each block position given as
/// the lever angle it stops the lever at in that process.
pub fn sweep_limit_from<P: FnMut()>(
    base: &Config,
    detent: Arc<Detent>,
    phi0: f64,
    lever_angles: &[f64],
    mut progress: P,
) -> Result<Vec<SweepRow>, ModelError> {
    // every position is checked before the first run
    let thetas = lever_angles
        .iter()
        .map(|&q| limit_block_for_lever(base, &detent, phi0, q))
        .collect::<Result<Vec<f64>, ModelError>>()?;
    lever_angles
        .iter()
        .zip(thetas)
        .map(|(&q, theta)| {
            let cfg = Config {
                phi0,
                robot_attached: true,
                limit_block_enabled: true,
                limit_block_joint_angle: theta,
                ..base.clone()
            };
            let outcome = run_passive(&cfg, detent.clone(), PAPER_T_MAX, f64::INFINITY, |_| {})?;
            progress();
            Ok(SweepRow {
                lever_angle_deg: q / DEG,
                joint_angle_deg: theta / DEG,
                secondary_collision: outcome.limit_hits > 1,
                outcome,
            })
        })
        .collect()
}

/// The paper's rule: the block position closest to the target gear (largest lever angle, since
/// the block sits below D) that is hit, settles in the target without gear-skip, and has no
/// secondary collision.
pub fn best_position(rows: &[SweepRow]) -> Option<&SweepRow> {
    rows.iter()
        .filter(|r| {
            r.outcome.limit_hits >= 1
                && !r.secondary_collision
                && r.outcome.settled
                && !r.outcome.gear_skip
        })
        .max_by(|a, b| a.lever_angle_deg.partial_cmp(&b.lever_angle_deg).unwrap())
}

/// An active push: from lever angle `from` to `lock` (rad) at `speed` (rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    pub from: f64,
    pub lock: f64,
    pub speed: f64,
}

/// An active push followed by the passive process: start unlocked with the lever at `push.from`,
/// drive the rod at `push.speed` toward smaller angles in 1 ms control steps until it reaches
/// `push.lock`, lock, and run until settled or `t_max`. `sample` gets the outputs every `dt`.
pub fn run_push<F: FnMut(&Outputs)>(
    cfg: &Config,
    detent: Arc<Detent>,
    push: Push,
    t_max: f64,
    dt: f64,
    mut sample: F,
) -> Result<Outcome, ModelError> {
    let Push {
        from: q_from,
        lock: q_lock,
        speed,
    } = push;
    let p = cfg.robot;
    let x = |q: f64| x_for_lever_angle(&p, q);
    let mut m = ShiftRobot::new(
        cfg.clone(),
        detent,
        Inputs {
            x: x(q_from),
            y: 0.0,
            locked: false,
            ..Inputs::default()
        },
    )?;
    if dt.is_finite() {
        sample(&m.outputs());
    }
    let dt_ctrl = 1e-3;
    let mut q_rod = q_from;
    while q_rod > q_lock {
        q_rod = (q_rod - speed * dt_ctrl).max(q_lock);
        m.set_inputs(Inputs {
            x: x(q_rod),
            y: 0.0,
            locked: false,
            ..Inputs::default()
        })?;
        let t = m.time() + dt_ctrl;
        m.advance_sampled(t, dt, &mut sample)?;
    }
    m.set_inputs(Inputs {
        x: x(q_lock),
        y: 0.0,
        locked: true,
        ..Inputs::default()
    })?;
    while m.time() < t_max && !m.state().settled {
        let t_next = (m.time() + 0.05).min(t_max);
        m.advance_sampled(t_next, dt, &mut sample)?;
    }
    Ok(outcome(&m))
}
