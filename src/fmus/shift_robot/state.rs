//! The ShiftRobot's state in the record format of saved FMU states, field by field.

use crate::fmu::records::{RecordWriter, Records};
use crate::model::{Inputs, Motion, Phase, State, Stop};
use crate::physics::kinematics::BaseAccel;

/// Write the model state.
pub fn write_state(w: &mut RecordWriter, s: &State) {
    w.f64("t", s.t);
    w.f64("q", s.q);
    w.f64("qd", s.qd);
    w.f64("w_friction", s.w_friction);
    w.f64("w_impact", s.w_impact);
    match s.phase {
        Phase::Active { q_hold } => {
            w.u64("phase", 0);
            w.f64("q_hold", q_hold);
        }
        Phase::Passive => w.u64("phase", 1),
    }
    match s.motion {
        Motion::Slip(dir) => {
            w.u64("motion", 0);
            w.f64("slip_dir", dir);
        }
        Motion::Stuck => w.u64("motion", 1),
        Motion::Resting(Stop::SelfLock) => w.u64("motion", 2),
        Motion::Resting(Stop::Limit) => w.u64("motion", 3),
        Motion::Resting(Stop::EndP) => w.u64("motion", 4),
        Motion::Resting(Stop::EndS) => w.u64("motion", 5),
    }
    w.f64("phi0", s.phi0);
    w.f64("x_lock", s.x_lock);
    w.f64("q_lim", s.q_lim);
    w.u64("lock_hits", s.lock_hits as u64);
    w.u64("limit_hits", s.limit_hits as u64);
    w.u64("end_hits", s.end_hits as u64);
    w.bool("settled", s.settled);
    w.f64("settle_time", s.settle_time);
    w.f64("process_start", s.process_start);
    w.u64("target_gear", s.target_gear as u64);
    w.f64("applied.x", s.applied.x);
    w.f64("applied.y", s.applied.y);
    w.bool("applied.locked", s.applied.locked);
    w.f64("applied.base_ax", s.applied.base.ax);
    w.f64("applied.base_ay", s.applied.base.ay);
    w.bool("pushing", s.pushing);
}

pub fn read_state(r: &Records) -> Result<State, String> {
    let phase = match r.u64("phase")? {
        0 => Phase::Active {
            q_hold: r.finite("q_hold")?,
        },
        1 => Phase::Passive,
        p => return Err(format!("state field `phase` has unknown value {p}")),
    };
    let motion = match r.u64("motion")? {
        0 => Motion::Slip(r.finite("slip_dir")?),
        1 => Motion::Stuck,
        2 => Motion::Resting(Stop::SelfLock),
        3 => Motion::Resting(Stop::Limit),
        4 => Motion::Resting(Stop::EndP),
        5 => Motion::Resting(Stop::EndS),
        m => return Err(format!("state field `motion` has unknown value {m}")),
    };
    let count = |k: &str| -> Result<u32, String> {
        u32::try_from(r.u64(k)?).map_err(|_| format!("state field `{k}` out of range"))
    };
    Ok(State {
        t: r.finite("t")?,
        q: r.finite("q")?,
        qd: r.finite("qd")?,
        w_friction: r.finite("w_friction")?,
        w_impact: r.finite("w_impact")?,
        phase,
        motion,
        phi0: r.finite("phi0")?,
        x_lock: r.finite("x_lock")?,
        q_lim: r.finite("q_lim")?,
        lock_hits: count("lock_hits")?,
        limit_hits: count("limit_hits")?,
        end_hits: count("end_hits")?,
        settled: r.bool("settled")?,
        settle_time: r.finite("settle_time")?,
        process_start: r.finite("process_start")?,
        target_gear: count("target_gear")?,
        applied: Inputs {
            x: r.finite("applied.x")?,
            y: r.finite("applied.y")?,
            locked: r.bool("applied.locked")?,
            base: BaseAccel {
                ax: r.finite("applied.base_ax")?,
                ay: r.finite("applied.base_ay")?,
            },
        },
        pushing: r.bool("pushing")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Config, ShiftRobot};
    use crate::physics::{default_resources_dir, load_detent, DetentParams};
    use std::sync::Arc;

    #[test]
    fn state_round_trips_through_records() {
        let det = Arc::new(
            load_detent(
                &default_resources_dir().join("detent_profile.csv"),
                DetentParams::default(),
            )
            .unwrap(),
        );
        let mut m = ShiftRobot::new(
            Config {
                phi0: 1.33,
                ..Default::default()
            },
            det,
            Inputs::default(),
        )
        .unwrap();
        m.advance(0.123).unwrap();
        m.set_inputs(Inputs {
            base: BaseAccel { ax: 1.0, ay: -2.0 },
            ..Inputs::default()
        })
        .unwrap();
        let mut w = RecordWriter::default();
        write_state(&mut w, m.state());
        w.f64s("solver", &m.solver().export());
        let r = Records::parse(&w.buf).unwrap();
        assert_eq!(&read_state(&r).unwrap(), m.state());
        assert_eq!(r.f64s("solver").unwrap(), m.solver().export().as_slice());
    }
}
