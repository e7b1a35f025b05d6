//! FMU states of the instance: snapshots to get and set by handle, and their
//! serialized form, a versioned, self-describing little-endian format (magic, version, GUID,
//! then named records) that another instance or another process can restore.

use super::instance::{error, CallError, FmuKind, Instance, MachineState};
use crate::fmu::records::{read_settings, write_settings, RecordWriter, Records};
use crate::fmu::FmuModel;

/// A saved FMU state (the importer's opaque FMU-state handle stands for one).
#[derive(Clone)]
pub struct Snapshot<M: FmuModel> {
    /// The interface it was saved from: a state is restored only into an instance of the same.
    kind: FmuKind,
    machine: MachineState,
    settings: M::Settings,
    model: Option<M>,
    time: f64,
    last_successful_time: f64,
    start_time: f64,
    stop_time: Option<f64>,
}

/// The FMU states an instance has handed out, by handle. The importer holds only the handle
/// (an opaque pointer, never dereferenced): a freed handle, or one of another instance, is
/// simply not found, and the states still live are freed with the instance.
pub struct StateStore<M: FmuModel> {
    /// Random per instance, so that handles of different instances do not collide.
    base: u64,
    next: u64,
    live: Vec<(u64, Snapshot<M>)>,
}

impl<M: FmuModel> Default for StateStore<M> {
    fn default() -> Self {
        use std::hash::BuildHasher;
        let base = std::collections::hash_map::RandomState::new().hash_one(0u8) & !0xffff_ffff;
        StateStore {
            base,
            next: 1,
            live: Vec::new(),
        }
    }
}

impl<M: FmuModel> StateStore<M> {
    fn insert(&mut self, s: Snapshot<M>) -> u64 {
        let h = self.base.wrapping_add(self.next).max(1);
        self.next += 1;
        self.live.push((h, s));
        h
    }

    fn get(&self, h: u64) -> Option<&Snapshot<M>> {
        self.live.iter().find(|(k, _)| *k == h).map(|(_, s)| s)
    }

    fn get_mut(&mut self, h: u64) -> Option<&mut Snapshot<M>> {
        self.live.iter_mut().find(|(k, _)| *k == h).map(|(_, s)| s)
    }

    fn remove(&mut self, h: u64) -> bool {
        let n = self.live.len();
        self.live.retain(|(k, _)| *k != h);
        self.live.len() < n
    }
}

fn not_live(h: u64) -> CallError {
    error(format!(
        "FMU state {h:#x} is not a live state of this instance (already freed, or from another instance)"
    ))
}
/// Magic and version of the serialized FMU state.
pub const STATE_MAGIC: &[u8; 8] = b"SRFMUST\0";
pub const STATE_VERSION: u32 = 1;

impl<M: FmuModel> Instance<M> {
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            kind: self.kind,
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
        if s.kind != self.kind {
            return Err(error(format!(
                "the state was saved by a {:?} instance; this one is {:?}",
                s.kind, self.kind
            )));
        }
        self.replace_settings(s.settings.clone());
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
                self.ensure_model()?;
            }
        }
        self.state = s.machine;
        Ok(())
    }

    /// Serialize a snapshot: magic, version, GUID, then named records, little-endian.
    pub fn serialize(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = RecordWriter::default();
        w.u64(
            "kind",
            match s.kind {
                FmuKind::ModelExchange => 0,
                FmuKind::CoSimulation => 1,
            },
        );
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
        let guid = &self.guid;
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
        let e = |m: String| error(m);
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
        if guid != self.guid {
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
        // states written before the field existed: the machine state tells the interface
        let kind = match r.u64("kind") {
            Ok(0) => FmuKind::ModelExchange,
            Ok(1) => FmuKind::CoSimulation,
            Ok(k) => return Err(e(format!("unknown interface type {k}"))),
            Err(_)
                if matches!(
                    machine,
                    MachineState::EventMode | MachineState::ContinuousTimeMode
                ) =>
            {
                FmuKind::ModelExchange
            }
            Err(_) => FmuKind::CoSimulation,
        };
        if kind != self.kind {
            return Err(e(format!(
                "the state was saved by a {kind:?} instance; this one is {:?}",
                self.kind
            )));
        }
        if !self.rules.has_state(kind, machine) {
            return Err(e(format!(
                "machine state `{}` is not one a {kind:?} state can be restored to",
                machine.name(self.rules.version)
            )));
        }
        let settings: M::Settings = read_settings(&r, M::VARIABLES).map_err(e)?;
        // the table's fixed ranges, as a set call checks them
        for v in M::VARIABLES {
            if let crate::fmu::schema::Kind::RealSetting { get, .. } = v.kind {
                v.check_range(get(&settings))
                    .map_err(|m| e(format!("state field `setting.{}`: {m}", v.name)))?;
            }
        }
        M::validate(&settings, &settings, &self.resources).map_err(e)?;
        let model = if r.bool("has_model").map_err(e)? {
            // as before a build in the instance (a state taken between set calls before
            // initialization may hold values whose relations are not yet met: no model)
            M::validate_relations(&settings).map_err(e)?;
            let mut m = M::build(&settings, &self.resources, &mut self.cache).map_err(e)?;
            m.load(&r).map_err(e)?;
            Some(m)
        } else {
            None
        };
        let finite = |name: &str| -> Result<f64, CallError> {
            let v = r.f64(name).map_err(e)?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(e(format!("state field `{name}` = {v} is not finite")))
            }
        };
        if let Some(m) = &model {
            self.finite_outputs(&m.outputs()).map_err(e)?;
        }
        Ok(Snapshot {
            kind,
            machine,
            settings,
            model,
            time: finite("time")?,
            last_successful_time: finite("last_successful_time")?,
            start_time: finite("start_time")?,
            stop_time: if r.bool("stop_time_defined").map_err(e)? {
                Some(finite("stop_time")?)
            } else {
                None
            },
        })
    }

    // ---------------------------------------------------------------- by handle

    /// Save the current state into the live state `slot` (0: a new one); the handle.
    pub fn get_fmu_state(&mut self, slot: u64) -> Result<u64, CallError> {
        let snap = self.snapshot();
        self.put_state(slot, snap)
    }

    fn put_state(&mut self, slot: u64, snap: Snapshot<M>) -> Result<u64, CallError> {
        if slot == 0 {
            return Ok(self.states.insert(snap));
        }
        let live = self.states.get_mut(slot).ok_or_else(|| not_live(slot))?;
        *live = snap;
        Ok(slot)
    }

    /// Restore a live state.
    pub fn set_fmu_state(&mut self, h: u64) -> Result<(), CallError> {
        let snap = self.states.get(h).ok_or_else(|| not_live(h))?.clone();
        self.restore(&snap)
    }

    /// Free a live state (0 is a no-op).
    pub fn free_fmu_state(&mut self, h: u64) -> Result<(), CallError> {
        if h == 0 || self.states.remove(h) {
            Ok(())
        } else {
            Err(not_live(h))
        }
    }

    /// A live state's serialized bytes (their length is the serialized size).
    pub fn serialize_state(&self, h: u64) -> Result<Vec<u8>, CallError> {
        let snap = self.states.get(h).ok_or_else(|| not_live(h))?;
        Ok(self.serialize(snap))
    }

    /// Deserialize into the live state `slot` (0: a new one); the handle.
    pub fn deserialize_state(&mut self, bytes: &[u8], slot: u64) -> Result<u64, CallError> {
        let snap = self.deserialize(bytes)?;
        self.put_state(slot, snap)
    }
}
