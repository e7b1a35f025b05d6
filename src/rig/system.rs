//! The rig as a system, in-process: the controller coupled to the robot model at a fixed
//! communication step, exchanging values as a fixed-step co-simulation master does (both
//! advance over the step with the other's values from its start, then exchange). No FMI.

use super::{Command, RigController, Sensors, Stage};
use crate::model::{Inputs, ModelError, Outputs, ShiftRobot};

/// What both sides show at a communication point.
#[derive(Clone, Copy, Debug)]
pub struct RigSample {
    pub t: f64,
    pub robot: Outputs,
    pub command: Command,
    pub stage: Stage,
    /// 0-based index of the shift under way.
    pub shift: usize,
}

/// The robot's inputs from a command.
pub fn robot_inputs(c: Command) -> Inputs {
    Inputs {
        x: c.x,
        y: c.y,
        locked: c.locked,
        ..Inputs::default()
    }
}

/// What the rig's sensors read from the robot's outputs.
pub fn sensors(o: &Outputs) -> Sensors {
    Sensors {
        phi1: o.phi1,
        joint_angle: o.joint_angle,
        robot_torque: o.robot_torque,
    }
}

/// Run the sequence with communication step `h` until it is done, faults, or `t_max` passes;
/// `sample` sees every communication point.
pub fn run(
    robot: &mut ShiftRobot,
    ctrl: &mut RigController,
    h: f64,
    t_max: f64,
    mut sample: impl FnMut(&RigSample),
) -> Result<(), ModelError> {
    let t0 = robot.time();
    let mut k: u64 = 0;
    loop {
        let t = t0 + k as f64 * h;
        let (cmd, out) = (ctrl.command(), robot.outputs());
        sample(&RigSample {
            t,
            robot: out,
            command: cmd,
            stage: ctrl.stage,
            shift: ctrl.current,
        });
        if matches!(ctrl.stage, Stage::Done | Stage::Fault) || t >= t_max {
            return Ok(());
        }
        let t_next = t0 + (k + 1) as f64 * h;
        robot.set_inputs(robot_inputs(cmd))?;
        robot.advance(t_next)?;
        ctrl.step(&sensors(&out), t_next);
        k += 1;
    }
}

/// The robot for the rig: the shifter's detent, starting at rest in the first gear of the
/// sequence (its notch), actuators locked, with the limit block at `limit_joint_angle` if any.
pub fn robot_at_start(
    cfg: &crate::model::Config,
    detent: std::sync::Arc<crate::physics::Detent>,
    first_gear: usize,
    limit_joint_angle: Option<f64>,
) -> Result<ShiftRobot, String> {
    let notch = detent
        .gears
        .get(first_gear)
        .ok_or_else(|| format!("the plate has no gear {first_gear}"))?
        .notch;
    let mut cfg = cfg.clone();
    cfg.phi0 = notch;
    if let Some(j) = limit_joint_angle {
        cfg.limit_block_enabled = true;
        cfg.limit_block_joint_angle = j;
    }
    ShiftRobot::new(cfg, detent, Inputs::default()).map_err(|e| e.to_string())
}
