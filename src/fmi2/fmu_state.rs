//! FMU states of the instance: snapshots for fmi2GetFMUstate/fmi2SetFMUstate and their
//! serialized form, a versioned, self-describing little-endian format (magic, version, GUID,
//! then named records) that another instance or another process can restore.

use super::instance::{error, CallError, Instance, MachineState};
use super::xml;
use crate::fmu::records::{read_settings, write_settings, RecordWriter, Records};
use crate::fmu::FmuModel;

/// A saved FMU state (`fmi2FMUstate`).
#[derive(Clone)]
pub struct Snapshot<M: FmuModel> {
    /// Marks a live snapshot of this FMU, to reject foreign pointers.
    pub tag: u64,
    machine: MachineState,
    settings: M::Settings,
    model: Option<M>,
    time: f64,
    last_successful_time: f64,
    start_time: f64,
    stop_time: Option<f64>,
}

/// Tag of a live [`Snapshot`].
pub const SNAPSHOT_TAG: u64 = 0x5348_4946_5452_4f42; // "SHIFTROB"
/// Magic and version of the serialized FMU state.
pub const STATE_MAGIC: &[u8; 8] = b"SRFMUST\0";
pub const STATE_VERSION: u32 = 1;

impl<M: FmuModel> Instance<M> {
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            tag: SNAPSHOT_TAG,
            machine: self.state,
            settings: self.settings.clone(),
            model: if self.dirty { None } else { self.model.clone() },
            time: self.time,
            last_successful_time: self.last_successful_time,
            start_time: self.start_time,
            stop_time: self.stop_time,
        }
    }

    pub fn restore(&mut self, s: &Snapshot<M>) -> Result<(), CallError> {
        self.settings = s.settings.clone();
        self.time = s.time;
        self.last_successful_time = s.last_successful_time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        match &s.model {
            Some(m) => {
                self.model = Some(m.clone());
                self.outputs = m.outputs();
                self.dirty = false;
            }
            None => {
                self.dirty = true;
                self.ensure_model("fmi2SetFMUstate")?;
            }
        }
        self.state = s.machine;
        Ok(())
    }

    /// Serialize a snapshot: magic, version, GUID, then named records, little-endian.
    pub fn serialize(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = RecordWriter::default();
        w.u64("machine", s.machine as u64);
        w.f64("time", s.time);
        w.f64("last_successful_time", s.last_successful_time);
        w.f64("start_time", s.start_time);
        w.bool("stop_time_defined", s.stop_time.is_some());
        w.f64("stop_time", s.stop_time.unwrap_or(0.0));
        write_settings(&mut w, M::VARIABLES, &s.settings);
        w.bool("has_model", s.model.is_some());
        if let Some(m) = &s.model {
            m.save(&mut w);
        }
        let guid = xml::guid::<M>();
        let mut out = Vec::with_capacity(w.buf.len() + 64);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid.as_bytes());
        out.extend_from_slice(&(w.buf.len() as u64).to_le_bytes());
        out.extend_from_slice(&w.buf);
        out
    }

    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<Snapshot<M>, CallError> {
        let e = |m: String| error(format!("fmi2DeSerializeFMUstate: {m}"));
        if bytes.len() < 16 || &bytes[..8] != STATE_MAGIC {
            return Err(e(format!(
                "the buffer is not a {} FMU state (bad magic)",
                M::MODEL_IDENTIFIER
            )));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != STATE_VERSION {
            return Err(e(format!("state format version {version} is not supported (this FMU reads version {STATE_VERSION})")));
        }
        let glen = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
        let rest = &bytes[16..];
        if rest.len() < glen + 8 {
            return Err(e("the buffer is truncated".into()));
        }
        let guid = std::str::from_utf8(&rest[..glen]).map_err(|_| e("GUID is not UTF-8".into()))?;
        if guid != xml::guid::<M>() {
            return Err(e(format!(
                "the state was saved by a different FMU (GUID {guid})"
            )));
        }
        let plen = u64::from_le_bytes(rest[glen..glen + 8].try_into().expect("8 bytes")) as usize;
        let payload = &rest[glen + 8..];
        if payload.len() != plen {
            return Err(e(format!(
                "the buffer is truncated or has trailing bytes: payload {} of {plen} bytes",
                payload.len()
            )));
        }
        let r = Records::parse(payload).map_err(e)?;
        let machine = MachineState::from_bits(r.u64("machine").map_err(e)?)
            .ok_or_else(|| e("unknown machine state".into()))?;
        let settings: M::Settings = read_settings(&r, M::VARIABLES).map_err(e)?;
        M::validate(&settings, &settings, &self.resources).map_err(e)?;
        let model = if r.bool("has_model").map_err(e)? {
            let mut m = M::build(&settings, &self.resources, &mut self.cache).map_err(e)?;
            m.load(&r).map_err(e)?;
            Some(m)
        } else {
            None
        };
        Ok(Snapshot {
            tag: SNAPSHOT_TAG,
            machine,
            settings,
            model,
            time: r.f64("time").map_err(e)?,
            last_successful_time: r.f64("last_successful_time").map_err(e)?,
            start_time: r.f64("start_time").map_err(e)?,
            stop_time: if r.bool("stop_time_defined").map_err(e)? {
                Some(r.f64("stop_time").map_err(e)?)
            } else {
                None
            },
        })
    }
}
