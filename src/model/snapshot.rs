//! A self-describing, little-endian record format for saving and restoring the model's state:
//! a sequence of named, typed fields. Readers look fields up by name, so a field added in a later
//! format version does not break older readers, and a missing or mistyped field is a clear error.

use super::hybrid::{Inputs, Motion, Phase, State, Stop};
use super::variables::{Kind, Settings, VARIABLES};
use std::collections::HashMap;

const T_F64: u8 = 1;
const T_U64: u8 = 2;
const T_BOOL: u8 = 3;
const T_STR: u8 = 4;
const T_F64S: u8 = 5;

/// A decoded field value.
#[derive(Clone, Debug, PartialEq)]
pub enum Field {
    F64(f64),
    U64(u64),
    Bool(bool),
    Str(String),
    F64s(Vec<f64>),
}

/// Writes records: `[u8 name length][name][u8 type][value]`.
#[derive(Default)]
pub struct RecordWriter {
    pub buf: Vec<u8>,
}

impl RecordWriter {
    fn head(&mut self, name: &str, ty: u8) {
        debug_assert!(name.len() < 256);
        self.buf.push(name.len() as u8);
        self.buf.extend_from_slice(name.as_bytes());
        self.buf.push(ty);
    }
    pub fn f64(&mut self, name: &str, v: f64) {
        self.head(name, T_F64);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, name: &str, v: u64) {
        self.head(name, T_U64);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn bool(&mut self, name: &str, v: bool) {
        self.head(name, T_BOOL);
        self.buf.push(v as u8);
    }
    pub fn str(&mut self, name: &str, v: &str) {
        self.head(name, T_STR);
        self.buf.extend_from_slice(&(v.len() as u32).to_le_bytes());
        self.buf.extend_from_slice(v.as_bytes());
    }
    pub fn f64s(&mut self, name: &str, v: &[f64]) {
        self.head(name, T_F64S);
        self.buf.extend_from_slice(&(v.len() as u32).to_le_bytes());
        for x in v {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }
}

/// Decoded records, by name.
#[derive(Debug)]
pub struct Records(HashMap<String, Field>);

fn take<'a>(b: &mut &'a [u8], n: usize) -> Result<&'a [u8], String> {
    if b.len() < n {
        return Err("state buffer is truncated".into());
    }
    let (h, t) = b.split_at(n);
    *b = t;
    Ok(h)
}

fn le_u32(b: &mut &[u8]) -> Result<u32, String> {
    Ok(u32::from_le_bytes(take(b, 4)?.try_into().expect("4 bytes")))
}

fn le_u64(b: &mut &[u8]) -> Result<u64, String> {
    Ok(u64::from_le_bytes(take(b, 8)?.try_into().expect("8 bytes")))
}

impl Records {
    pub fn parse(mut b: &[u8]) -> Result<Records, String> {
        let mut map = HashMap::new();
        while !b.is_empty() {
            let n = take(&mut b, 1)?[0] as usize;
            let name = std::str::from_utf8(take(&mut b, n)?)
                .map_err(|_| "state field name is not UTF-8".to_string())?
                .to_string();
            let ty = take(&mut b, 1)?[0];
            let v = match ty {
                T_F64 => Field::F64(f64::from_bits(le_u64(&mut b)?)),
                T_U64 => Field::U64(le_u64(&mut b)?),
                T_BOOL => Field::Bool(take(&mut b, 1)?[0] != 0),
                T_STR => {
                    let len = le_u32(&mut b)? as usize;
                    let s = take(&mut b, len)?;
                    Field::Str(
                        String::from_utf8(s.to_vec())
                            .map_err(|_| format!("state field {name} is not UTF-8"))?,
                    )
                }
                T_F64S => {
                    let len = le_u32(&mut b)? as usize;
                    if len > b.len() / 8 {
                        return Err("state buffer is truncated".into());
                    }
                    Field::F64s(
                        (0..len)
                            .map(|_| le_u64(&mut b).map(f64::from_bits))
                            .collect::<Result<_, _>>()?,
                    )
                }
                other => return Err(format!("state field {name} has unknown type tag {other}")),
            };
            map.insert(name, v);
        }
        Ok(Records(map))
    }

    fn get(&self, name: &str) -> Result<&Field, String> {
        self.0
            .get(name)
            .ok_or_else(|| format!("state field `{name}` is missing"))
    }
    pub fn f64(&self, name: &str) -> Result<f64, String> {
        match self.get(name)? {
            Field::F64(v) => Ok(*v),
            _ => Err(format!("state field `{name}` is not a number")),
        }
    }
    pub fn u64(&self, name: &str) -> Result<u64, String> {
        match self.get(name)? {
            Field::U64(v) => Ok(*v),
            _ => Err(format!("state field `{name}` is not an integer")),
        }
    }
    pub fn bool(&self, name: &str) -> Result<bool, String> {
        match self.get(name)? {
            Field::Bool(v) => Ok(*v),
            _ => Err(format!("state field `{name}` is not a boolean")),
        }
    }
    pub fn str(&self, name: &str) -> Result<&str, String> {
        match self.get(name)? {
            Field::Str(v) => Ok(v),
            _ => Err(format!("state field `{name}` is not a string")),
        }
    }
    pub fn f64s(&self, name: &str) -> Result<&[f64], String> {
        match self.get(name)? {
            Field::F64s(v) => Ok(v),
            _ => Err(format!("state field `{name}` is not a number list")),
        }
    }
}

/// Write every parameter and input of the variable table by name.
pub fn write_settings(w: &mut RecordWriter, s: &Settings) {
    for v in VARIABLES {
        let key = format!("setting.{}", v.name);
        match v.kind {
            Kind::RealSetting { get, .. } => w.f64(&key, get(s)),
            Kind::BoolSetting { get, .. } => w.bool(&key, get(s)),
            Kind::StringSetting { get, .. } => w.str(&key, get(s)),
            _ => {}
        }
    }
}

pub fn read_settings(r: &Records) -> Result<Settings, String> {
    let mut s = Settings::default();
    for v in VARIABLES {
        let key = format!("setting.{}", v.name);
        match v.kind {
            Kind::RealSetting { set, .. } => set(&mut s, r.f64(&key)?),
            Kind::BoolSetting { set, .. } => set(&mut s, r.bool(&key)?),
            Kind::StringSetting { set, .. } => set(&mut s, r.str(&key)?),
            _ => {}
        }
    }
    Ok(s)
}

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
    }
    w.f64("phi0", s.phi0);
    w.f64("x_lock", s.x_lock);
    w.f64("q_lim", s.q_lim);
    w.u64("lock_hits", s.lock_hits as u64);
    w.u64("limit_hits", s.limit_hits as u64);
    w.bool("settled", s.settled);
    w.f64("settle_time", s.settle_time);
    w.f64("process_start", s.process_start);
    w.u64("target_gear", s.target_gear as u64);
    w.f64("applied.x", s.applied.x);
    w.f64("applied.y", s.applied.y);
    w.bool("applied.locked", s.applied.locked);
    w.bool("pushing", s.pushing);
}

pub fn read_state(r: &Records) -> Result<State, String> {
    let phase = match r.u64("phase")? {
        0 => Phase::Active {
            q_hold: r.f64("q_hold")?,
        },
        1 => Phase::Passive,
        p => return Err(format!("state field `phase` has unknown value {p}")),
    };
    let motion = match r.u64("motion")? {
        0 => Motion::Slip(r.f64("slip_dir")?),
        1 => Motion::Stuck,
        2 => Motion::Resting(Stop::SelfLock),
        3 => Motion::Resting(Stop::Limit),
        m => return Err(format!("state field `motion` has unknown value {m}")),
    };
    let count = |k: &str| -> Result<u32, String> {
        u32::try_from(r.u64(k)?).map_err(|_| format!("state field `{k}` out of range"))
    };
    Ok(State {
        t: r.f64("t")?,
        q: r.f64("q")?,
        qd: r.f64("qd")?,
        w_friction: r.f64("w_friction")?,
        w_impact: r.f64("w_impact")?,
        phase,
        motion,
        phi0: r.f64("phi0")?,
        x_lock: r.f64("x_lock")?,
        q_lim: r.f64("q_lim")?,
        lock_hits: count("lock_hits")?,
        limit_hits: count("limit_hits")?,
        settled: r.bool("settled")?,
        settle_time: r.f64("settle_time")?,
        process_start: r.f64("process_start")?,
        target_gear: count("target_gear")?,
        applied: Inputs {
            x: r.f64("applied.x")?,
            y: r.f64("applied.y")?,
            locked: r.bool("applied.locked")?,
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
    fn state_and_settings_round_trip_through_records() {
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
        let mut w = RecordWriter::default();
        write_state(&mut w, m.state());
        let settings = Settings {
            detent_profile: "x.csv".into(),
            ..Default::default()
        };
        write_settings(&mut w, &settings);
        w.f64s("solver", &m.solver().export());
        let r = Records::parse(&w.buf).unwrap();
        assert_eq!(&read_state(&r).unwrap(), m.state());
        assert_eq!(read_settings(&r).unwrap(), settings);
        assert_eq!(r.f64s("solver").unwrap(), m.solver().export().as_slice());
    }

    #[test]
    fn truncated_or_corrupt_records_are_rejected_with_a_message() {
        let mut w = RecordWriter::default();
        w.f64("t", 1.0);
        w.str("name", "abc");
        for cut in 1..w.buf.len() {
            if let Ok(r) = Records::parse(&w.buf[..cut]) {
                assert!(
                    r.str("name").is_err(),
                    "cut at {cut} must not yield the full record"
                );
            }
        }
        let mut bad = w.buf.clone();
        bad[2] = 99; // type tag of the first record
        assert!(Records::parse(&bad)
            .unwrap_err()
            .contains("unknown type tag"));
    }
}
