//! FMU states: copies of an instance by value, and their serialized form with a checked
//! header (magic, format version, GUID, length, checksum).

use crate::machine::{Interface, State};
use crate::model::{Experiment, Model};

const MAGIC: u64 = u64::from_le_bytes(*b"FMI2STAT");
const FORMAT_VERSION: u32 = 1;

/// A saved instance state (what fmi2FMUstate points to). Holds no pointers into the instance.
#[derive(Clone)]
#[repr(C)]
pub struct Snapshot<M: Model> {
    magic: u64,
    pub interface: Interface,
    pub state: State,
    pub experiment: Experiment,
    pub time: f64,
    pub model: M,
}

impl<M: Model> Snapshot<M> {
    pub fn new(
        interface: Interface,
        state: State,
        experiment: Experiment,
        time: f64,
        model: M,
    ) -> Self {
        Self {
            magic: MAGIC,
            interface,
            state,
            experiment,
            time,
            model,
        }
    }

    /// Whether this really is a snapshot (a best-effort check of a pointer from the importer).
    pub fn is_valid(&self) -> bool {
        self.magic == MAGIC
    }

    /// Marks a freed snapshot, so that its reuse is recognised.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

/// FNV-1a, 64 bit.
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn put_f64(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(&v.to_le_bytes());
}

fn put_opt(out: &mut Vec<u8>, v: Option<f64>) {
    out.push(v.is_some() as u8);
    put_f64(out, v.unwrap_or(0.0));
}

/// The serialized form of a snapshot.
pub fn encode<M: Model>(s: &Snapshot<M>) -> Vec<u8> {
    let guid = M::guid().as_bytes();
    let payload = s.model.serialize();
    let mut out = Vec::with_capacity(80 + guid.len() + payload.len());
    out.extend_from_slice(&MAGIC.to_le_bytes());
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid);
    out.push(s.interface as u8);
    out.push(s.state as u8);
    put_f64(&mut out, s.time);
    put_opt(&mut out, s.experiment.tolerance);
    put_f64(&mut out, s.experiment.start);
    put_opt(&mut out, s.experiment.stop);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = checksum(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| {
            format!(
                "serialized state truncated: {what} needs {n} bytes at offset {}, only {} in all",
                self.at,
                self.bytes.len()
            )
        })?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn array<const K: usize>(&mut self, what: &str) -> Result<[u8; K], String> {
        let mut a = [0u8; K];
        a.copy_from_slice(self.take(K, what)?);
        Ok(a)
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
    fn opt(&mut self, what: &str) -> Result<Option<f64>, String> {
        let flag = self.array::<1>(what)?[0];
        let v = self.f64(what)?;
        match flag {
            0 => Ok(None),
            1 => Ok(Some(v)),
            f => Err(format!("serialized state corrupted: flag {f} of {what}")),
        }
    }
}

/// Reads a serialized snapshot, checking every part of the header and the checksum.
pub fn decode<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    let mut r = Reader { bytes, at: 0 };
    if u64::from_le_bytes(r.array("magic")?) != MAGIC {
        return Err("not a serialized FMU state of this FMU (bad magic)".into());
    }
    let version = u32::from_le_bytes(r.array("format version")?);
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state format version {version}, expected {FORMAT_VERSION}"
        ));
    }
    let n = u32::from_le_bytes(r.array("GUID length")?) as usize;
    let guid = r.take(n, "GUID")?;
    if guid != M::guid().as_bytes() {
        return Err(format!(
            "serialized state belongs to GUID {}, this FMU is {}",
            String::from_utf8_lossy(guid),
            M::guid()
        ));
    }
    let body_end = bytes.len().saturating_sub(8);
    if bytes.len() < r.at + 8
        || checksum(&bytes[..body_end])
            != u64::from_le_bytes(bytes[body_end..].try_into().unwrap_or_default())
    {
        return Err("serialized state corrupted or truncated (checksum mismatch)".into());
    }
    let interface = match r.array::<1>("interface")?[0] {
        0 => Interface::ModelExchange,
        1 => Interface::CoSimulation,
        i => return Err(format!("serialized state corrupted: interface {i}")),
    };
    let state_byte = r.array::<1>("state")?[0];
    let state = State::from_u8(state_byte)
        .ok_or_else(|| format!("serialized state corrupted: state {state_byte}"))?;
    let time = r.f64("time")?;
    let tolerance = r.opt("tolerance")?;
    let start = r.f64("start time")?;
    let stop = r.opt("stop time")?;
    let len = u64::from_le_bytes(r.array("payload length")?) as usize;
    let payload = r.take(len, "model state")?;
    if r.at + 8 != bytes.len() {
        return Err(format!(
            "serialized state has {} bytes, its header says {}",
            bytes.len(),
            r.at + 8
        ));
    }
    let model = M::deserialize(payload)?;
    Ok(Snapshot::new(
        interface,
        state,
        Experiment {
            tolerance,
            start,
            stop,
        },
        time,
        model,
    ))
}
