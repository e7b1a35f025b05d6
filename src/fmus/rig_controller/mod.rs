//! The RigController FMU: the rig's test-sequence controller ([`crate::rig`]) exported through
//! the same model-independent layer as the robot: this [`FmuModel`] impl and its table are all
//! it takes.

pub mod variables;

use crate::fmu::records::{RecordWriter, Records};
use crate::fmu::schema::Variable;
use crate::fmu::{Experiment, FmuModel, StepError};
use crate::rig::{
    Command, RigController, RigParams, Sensors, ShiftRecord, Stage, Trapezoid, MAX_SHIFTS,
};
use std::path::Path;

/// Parameters and inputs of the controller.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigSettings {
    pub params: RigParams,
    pub sensors: Sensors,
}

impl From<RigParams> for RigSettings {
    /// The controller with the parameters `params` and its inputs at their start values.
    fn from(params: RigParams) -> Self {
        RigSettings {
            params,
            ..RigSettings::default()
        }
    }
}

/// The results of one shift as outputs (-1 / 0 before the shift has ended).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlotOutputs {
    pub from: i32,
    pub to: i32,
    pub released_at: f64,
    pub peak_effort: f64,
    pub displacement: f64,
    pub rest_angle: f64,
    pub gear_reached: i32,
    pub gear_skip: bool,
    pub settle_time: f64,
}

impl Default for SlotOutputs {
    fn default() -> Self {
        SlotOutputs {
            from: -1,
            to: -1,
            released_at: 0.0,
            peak_effort: 0.0,
            displacement: 0.0,
            rest_angle: 0.0,
            gear_reached: -1,
            gear_skip: false,
            settle_time: -1.0,
        }
    }
}

impl From<&ShiftRecord> for SlotOutputs {
    fn from(r: &ShiftRecord) -> Self {
        SlotOutputs {
            from: r.from as i32,
            to: r.to as i32,
            released_at: r.released_at,
            peak_effort: r.peak_effort,
            displacement: r.displacement,
            rest_angle: r.rest_angle,
            gear_reached: r.gear_reached as i32,
            gear_skip: r.gear_skip,
            settle_time: r.settle_time,
        }
    }
}

/// Everything the controller FMU computes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RigOutputs {
    pub time: f64,
    /// When the current stage began: the time of the controller's last decision (a stage change
    /// happens at a sample, the start of the step that makes it).
    pub stage_time: f64,
    pub x: f64,
    pub y: f64,
    pub locked: bool,
    pub stage: i32,
    pub shift: i32,
    pub shifts_done: i32,
    /// The shifts of `shift_order`.
    pub shifts_planned: i32,
    pub done: bool,
    pub gear: i32,
    pub effort: f64,
    pub slots: [SlotOutputs; MAX_SHIFTS],
}

/// The controller with the sensor values held over the next step.
#[derive(Clone, Debug)]
pub struct RigControllerFmu {
    pub ctrl: RigController,
    pub sensors: Sensors,
}

fn stage_from(n: u64) -> Result<Stage, String> {
    Stage::from_code(n as f64).ok_or_else(|| format!("state field `stage` has unknown value {n}"))
}

const RECORD_FIELDS: usize = 10;

fn record_to_f64s(r: &ShiftRecord) -> [f64; RECORD_FIELDS] {
    [
        r.from as f64,
        r.to as f64,
        r.released_at,
        r.release_time,
        r.peak_effort,
        r.displacement,
        r.rest_angle,
        r.gear_reached as f64,
        r.gear_skip as u8 as f64,
        r.settle_time,
    ]
}

fn record_from_f64s(a: &[f64]) -> ShiftRecord {
    ShiftRecord {
        from: a[0] as usize,
        to: a[1] as usize,
        released_at: a[2],
        release_time: a[3],
        peak_effort: a[4],
        displacement: a[5],
        rest_angle: a[6],
        gear_reached: a[7] as usize,
        gear_skip: a[8] != 0.0,
        // follows from the gears (the record format is unchanged)
        fall_back: (a[7] as usize) < (a[1] as usize),
        settle_time: a[9],
    }
}

fn optional(w: &mut RecordWriter, name: &str, v: Option<f64>) {
    w.f64s(name, v.as_slice());
}

fn read_optional(r: &Records, name: &str) -> Result<Option<f64>, String> {
    match r.f64s(name)? {
        [] => Ok(None),
        [v] => Ok(Some(*v)),
        _ => Err(format!("state field `{name}` has the wrong length")),
    }
}

impl FmuModel for RigControllerFmu {
    type Settings = RigSettings;
    type Outputs = RigOutputs;
    type Cache = ();

    const MODEL_IDENTIFIER: &'static str = "RigController";
    const MODEL_NAME: &'static str = "RigController";
    const DESCRIPTION: &'static str = "Test-sequence controller of the shift robot rig: trapezoidal X-slider pushes, release when the effort turns to assist, rest detection from the measured angle, shift results";
    const DOCUMENTATION: &'static str = include_str!("documentation.html");
    const VARIABLES: &'static [Variable<RigSettings, RigOutputs>] = variables::VARIABLES;
    const LOG_CATEGORIES: &'static [(&'static str, &'static str)] = &[(
        "logEvents",
        "Stage changes: pushes, releases, rest, the end of the sequence",
    )];
    const EXPERIMENT: Experiment = Experiment {
        stop_time: 12.0,
        step: 1e-3,
        tolerance: 1e-8,
    };
    const RESOURCE_FILES: &'static [&'static str] = &[];
    const TOLERANCE_VARIABLE: Option<&'static str> = None;
    const MODEL_EXCHANGE: bool = false;
    const STATES: usize = 0;
    const EVENT_INDICATORS: usize = 0;

    fn validate(trial: &RigSettings, _current: &RigSettings, _: &Path) -> Result<(), String> {
        trial.params.validate_values()
    }

    fn validate_relations(settings: &RigSettings) -> Result<(), String> {
        settings.params.validate_relations()
    }

    fn build(settings: &RigSettings, _: &Path, _: &mut ()) -> Result<Self, String> {
        Ok(RigControllerFmu {
            ctrl: RigController::new(settings.params.clone(), 0.0, settings.sensors.phi1)?,
            sensors: settings.sensors,
        })
    }

    fn set_start_time(&mut self, t0: f64) {
        self.ctrl.set_start_time(t0);
    }

    fn apply_inputs(&mut self, settings: &RigSettings) -> Result<(), StepError> {
        self.sensors = settings.sensors;
        Ok(())
    }

    fn advance(&mut self, t_end: f64) -> Result<(), StepError> {
        self.ctrl.step(&self.sensors, t_end);
        Ok(())
    }

    fn outputs(&self) -> RigOutputs {
        let c = &self.ctrl;
        let Command { x, y, locked } = c.command();
        let mut slots = [SlotOutputs::default(); MAX_SHIFTS];
        for (s, r) in slots.iter_mut().zip(&c.records) {
            *s = r.into();
        }
        RigOutputs {
            time: c.time(),
            stage_time: c.stage_start,
            x,
            y,
            locked,
            stage: c.stage as i32,
            shift: (c.current + 1).min(c.shifts().len()) as i32,
            shifts_done: c.records.len() as i32,
            shifts_planned: c.shifts().len() as i32,
            done: matches!(c.stage, Stage::Done | Stage::Fault),
            gear: c.params().gear_of(self.sensors.phi1) as i32,
            // 0 - torque, not -torque: an effort of zero reads 0, never -0
            effort: 0.0 - self.sensors.robot_torque,
            slots,
        }
    }

    fn time(&self) -> f64 {
        self.ctrl.time()
    }

    fn take_message(&mut self) -> Option<String> {
        self.ctrl.take_message()
    }

    fn event_messages(before: &RigOutputs, o: &RigOutputs, push: &mut dyn FnMut(String)) {
        let name = ["dwell", "push", "passive", "done", "fault", "sweep"];
        if before.stage != o.stage {
            push(format!(
                "t = {:.4} s: shift {}: {} -> {}",
                o.stage_time, o.shift, name[before.stage as usize], name[o.stage as usize]
            ));
        }
        if o.shifts_done > before.shifts_done {
            let s = &o.slots[o.shifts_done as usize - 1];
            push(format!(
                "t = {:.4} s: shift {} from gear {} to {} came to rest in gear {}{}",
                o.stage_time,
                o.shifts_done,
                s.from,
                s.to,
                s.gear_reached,
                if s.gear_skip { " (gear-skip)" } else { "" }
            ));
        }
    }

    fn save(&self, w: &mut RecordWriter) {
        let c = &self.ctrl;
        w.u64("stage", c.stage as u64);
        w.u64("current", c.current as u64);
        w.f64("stage_start", c.stage_start);
        w.f64("t", c.t);
        w.f64("command.x", c.command.x);
        w.f64("command.y", c.command.y);
        w.bool("command.locked", c.command.locked);
        w.f64s(
            "motion",
            c.motion
                .map(|m| m.to_array().to_vec())
                .unwrap_or_default()
                .as_slice(),
        );
        w.bool("armed", c.armed);
        w.f64("peak", c.peak);
        w.f64s(
            "release",
            c.release
                .map(|(a, b, j)| vec![a, b, j])
                .unwrap_or_default()
                .as_slice(),
        );
        optional(w, "last_phi1", c.last_phi1);
        optional(w, "still_since", c.still_since);
        optional(w, "sweep_from", c.sweep_from);
        let recs: Vec<f64> = c.records.iter().flat_map(record_to_f64s).collect();
        w.f64s("records", &recs);
        w.f64("sensors.phi1", self.sensors.phi1);
        w.f64("sensors.joint_angle", self.sensors.joint_angle);
        w.f64("sensors.robot_torque", self.sensors.robot_torque);
    }

    fn load(&mut self, r: &Records) -> Result<(), String> {
        let c = &mut self.ctrl;
        c.stage = stage_from(r.u64("stage")?)?;
        c.current = r.u64("current")? as usize;
        if c.current > c.shifts().len() {
            return Err("state field `current` is out of range".into());
        }
        c.stage_start = r.finite("stage_start")?;
        c.t = r.finite("t")?;
        c.command = Command {
            x: r.finite("command.x")?,
            y: r.finite("command.y")?,
            locked: r.bool("command.locked")?,
        };
        let all_finite = |name: &str| -> Result<(), String> {
            if r.f64s(name)?.iter().all(|v| v.is_finite()) {
                Ok(())
            } else {
                Err(format!("state field `{name}` has a non-finite value"))
            }
        };
        for name in [
            "motion",
            "release",
            "last_phi1",
            "still_since",
            "sweep_from",
            "records",
        ] {
            all_finite(name)?;
        }
        c.motion = match r.f64s("motion")? {
            [] => None,
            m if m.len() == 7 => Some(Trapezoid::from_array(m.try_into().expect("7 values"))),
            _ => return Err("state field `motion` has the wrong length".into()),
        };
        c.armed = r.bool("armed")?;
        c.peak = r.finite("peak")?;
        c.release = match r.f64s("release")? {
            [] => None,
            [a, b, j] => Some((*a, *b, *j)),
            _ => return Err("state field `release` has the wrong length".into()),
        };
        c.last_phi1 = read_optional(r, "last_phi1")?;
        c.still_since = read_optional(r, "still_since")?;
        c.sweep_from = read_optional(r, "sweep_from")?;
        let recs = r.f64s("records")?;
        if recs.len() % RECORD_FIELDS != 0 || recs.len() / RECORD_FIELDS > MAX_SHIFTS {
            return Err("state field `records` has the wrong length".into());
        }
        c.records = Vec::with_capacity(MAX_SHIFTS);
        c.records
            .extend(recs.chunks(RECORD_FIELDS).map(record_from_f64s));
        // the stage's invariants: a running shift is one of the sequence, a push has a motion
        let running = matches!(
            c.stage,
            Stage::Dwell | Stage::Push | Stage::Passive | Stage::Sweep
        );
        if running && c.current >= c.shifts().len() {
            return Err("state field `current` names no shift of the sequence".into());
        }
        if c.stage == Stage::Push && c.motion.is_none() {
            return Err("state field `motion` is empty in the push stage".into());
        }
        if c.stage == Stage::Sweep && c.sweep_from.is_none() {
            return Err("state field `sweep_from` is empty in the sweep stage".into());
        }
        self.sensors = Sensors {
            phi1: r.finite("sensors.phi1")?,
            joint_angle: r.finite("sensors.joint_angle")?,
            robot_torque: r.finite("sensors.robot_torque")?,
        };
        Ok(())
    }
}
