//! FMU state snapshots (fmi2GetFMUstate) and their serialized byte format.
//!
//! Format version 1, little-endian:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `MRFMU2ST` |
//! | 4 | format version (u32) = 1 |
//! | 4 + n | model identifier (u32 length, UTF-8) |
//! | 4 + n | GUID (u32 length, UTF-8) |
//! | 1 | state machine state |
//! | 1 | outputs stale flag |
//! | 8 | time (f64) |
//! | 4 + 8n | value vector (u32 count, f64 each) |
//! | 4 + 8n | model internal state (u32 count, f64 each) |
//! | 4 | CRC-32 of every byte before it |
//!
//! Deserialization refuses another FMU's state (identifier or GUID), another format version,
//! truncated or trailing bytes, and any corruption caught by the checksum.

use std::ffi::c_void;
use std::sync::{Mutex, MutexGuard, PoisonError};

pub const MAGIC: &[u8; 8] = b"MRFMU2ST";
pub const FORMAT_VERSION: u32 = 1;

/// A snapshot of an instance. `tag` tells our snapshots from foreign pointers.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub tag: u64,
    pub machine: u8,
    pub outputs_stale: bool,
    pub time: f64,
    pub values: Vec<f64>,
    pub model: Vec<f64>,
}

pub const SNAPSHOT_TAG: u64 = 0x4d52_464d_5553_5441; // "MRFMUSTA"

/// The addresses of the states this library handed out (fmi2GetFMUstate, fmi2DeSerializeFMUstate)
/// and has not freed. An FMU-state argument is looked up here before it is dereferenced, so that a
/// pointer the library never made is refused instead of followed (fmusim 0.0.39 passes the state
/// itself to fmi2FreeFMUstate, where the standard asks for its address). Library-wide, not per
/// instance, because a state may be set on another instance of the same FMU.
static LIVE_STATES: Mutex<Vec<usize>> = Mutex::new(Vec::new());

fn live_states() -> MutexGuard<'static, Vec<usize>> {
    // The list stays consistent even if a holder panicked: every change is a single push or remove.
    LIVE_STATES.lock().unwrap_or_else(PoisonError::into_inner)
}

/// `snapshot` (from `Box::into_raw`) is handed out as an FMU state.
pub fn register(snapshot: *mut Snapshot) {
    live_states().push(snapshot as usize);
}

/// `state` is no longer handed out (it is being freed).
pub fn unregister(state: *const c_void) {
    let mut live = live_states();
    if let Some(k) = live.iter().position(|&a| a == state as usize) {
        live.swap_remove(k);
    }
    if live.is_empty() {
        // Give the buffer back: a static is never dropped, so a buffer still held when the
        // importer unloads the library would be lost (valgrind: "definitely lost").
        *live = Vec::new();
    }
}

/// `state` is a state this library handed out and has not freed.
pub fn is_live(state: *const c_void) -> bool {
    !state.is_null() && live_states().contains(&(state as usize))
}

impl Snapshot {
    pub fn serialize(&self, identifier: &str, guid: &str) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + 8 * (self.values.len() + self.model.len()));
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        for s in [identifier, guid] {
            b.extend_from_slice(&(s.len() as u32).to_le_bytes());
            b.extend_from_slice(s.as_bytes());
        }
        b.push(self.machine);
        b.push(self.outputs_stale as u8);
        b.extend_from_slice(&self.time.to_le_bytes());
        for v in [&self.values, &self.model] {
            b.extend_from_slice(&(v.len() as u32).to_le_bytes());
            for x in v.iter() {
                b.extend_from_slice(&x.to_le_bytes());
            }
        }
        let crc = crc32fast::hash(&b);
        b.extend_from_slice(&crc.to_le_bytes());
        b
    }

    pub fn deserialize(bytes: &[u8], identifier: &str, guid: &str) -> Result<Snapshot, String> {
        if bytes.len() < MAGIC.len() + 8 {
            return Err(format!(
                "serialized state is truncated: {} bytes",
                bytes.len()
            ));
        }
        if &bytes[..8] != MAGIC {
            return Err("serialized state does not start with this project's magic bytes: it is not an FMU state of this FMU".into());
        }
        let (body, crc) = bytes.split_at(bytes.len() - 4);
        let mut r = Reader { b: body, pos: 8 };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!("serialized state has format version {version}; this FMU reads version {FORMAT_VERSION}"));
        }
        let id = r.string()?;
        if id != identifier {
            return Err(format!(
                "serialized state belongs to FMU \"{id}\", not \"{identifier}\""
            ));
        }
        let g = r.string()?;
        if g != guid {
            return Err(format!(
                "serialized state was made by an FMU with GUID {g}; this FMU's GUID is {guid}"
            ));
        }
        let expected = u32::from_le_bytes(crc.try_into().map_err(|_| "truncated checksum")?);
        if crc32fast::hash(body) != expected {
            return Err("serialized state fails its checksum: it is corrupted or truncated".into());
        }
        let machine = r.u8()?;
        let outputs_stale = r.u8()? != 0;
        let time = r.f64()?;
        let values = r.f64s()?;
        let model = r.f64s()?;
        if r.pos != body.len() {
            return Err(format!(
                "serialized state has {} unexpected trailing bytes",
                body.len() - r.pos
            ));
        }
        Ok(Snapshot {
            tag: SNAPSHOT_TAG,
            machine,
            outputs_stale,
            time,
            values,
            model,
        })
    }
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        if self.b.len() - self.pos < n {
            return Err(format!(
                "serialized state is truncated at byte {}",
                self.pos
            ));
        }
        let s = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    fn string(&mut self) -> Result<String, String> {
        let n = self.u32()? as usize;
        String::from_utf8(self.take(n)?.to_vec())
            .map_err(|_| "serialized state holds a malformed name".to_string())
    }
    fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.u32()? as usize;
        if n > (self.b.len() - self.pos) / 8 {
            return Err(format!(
                "serialized state is truncated: {n} values announced at byte {}",
                self.pos
            ));
        }
        (0..n).map(|_| self.f64()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            tag: SNAPSHOT_TAG,
            machine: 2,
            outputs_stale: true,
            time: 1.25,
            values: vec![1.0, -2.5, f64::MIN_POSITIVE],
            model: vec![3.0],
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let bytes = s.serialize("M", "{g}");
        assert_eq!(Snapshot::deserialize(&bytes, "M", "{g}").unwrap(), s);
    }

    #[test]
    fn every_truncation_and_every_single_byte_corruption_is_refused() {
        let bytes = sample().serialize("M", "{g}");
        for n in 0..bytes.len() {
            assert!(
                Snapshot::deserialize(&bytes[..n], "M", "{g}").is_err(),
                "truncated to {n} accepted"
            );
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x5a;
            assert!(
                Snapshot::deserialize(&b, "M", "{g}").is_err(),
                "corruption at byte {i} accepted"
            );
        }
    }

    #[test]
    fn foreign_state_is_refused_with_a_reason() {
        let bytes = sample().serialize("Other", "{g}");
        let e = Snapshot::deserialize(&bytes, "M", "{g}").unwrap_err();
        assert!(e.contains("Other"), "{e}");
        let bytes = sample().serialize("M", "{h}");
        assert!(Snapshot::deserialize(&bytes, "M", "{g}")
            .unwrap_err()
            .contains("GUID"));
    }
}
