//! A self-describing, little-endian record format for saving and restoring a model's state:
//! a sequence of named, typed fields. Readers look fields up by name, so a field added in a later
//! format version does not break older readers, and a missing or mistyped field is a clear error.
//! The settings of any model are written and read through its variable table.

use super::schema::{Kind, Variable};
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
    /// A number that must be finite (a saved state's fields are).
    pub fn finite(&self, name: &str) -> Result<f64, String> {
        let v = self.f64(name)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("state field `{name}` = {v} is not finite"))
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

/// Write every parameter and input of `table` by name.
pub fn write_settings<S, O>(w: &mut RecordWriter, table: &'static [Variable<S, O>], s: &S) {
    for v in table {
        let key = format!("setting.{}", v.name);
        match v.kind {
            Kind::RealSetting { get, .. } => w.f64(&key, get(s)),
            Kind::BoolSetting { get, .. } => w.bool(&key, get(s)),
            Kind::StringSetting { get, .. } => w.str(&key, get(s)),
            _ => {}
        }
    }
}

/// Read every parameter and input of `table` by name, starting from the defaults.
pub fn read_settings<S: Default, O>(
    r: &Records,
    table: &'static [Variable<S, O>],
) -> Result<S, String> {
    let mut s = S::default();
    for v in table {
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

#[cfg(test)]
mod tests {
    use super::*;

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
