//! FMU states: copies of an instance by value, and their serialized form with a checked
//! header (magic of the FMI version, format version, token, length, checksum).

use crate::instance::Rules;
use crate::model::{Experiment, FmiResult, Model};
use crate::state::{Interface, State};

/// 2: the model's part is a checked checkpoint, no longer a copy of its memory.
const FORMAT_VERSION: u32 = 2;

/// A saved instance state (what an fmi2FMUstate or fmi3FMUState stands for). Holds no pointers into the
/// instance. The handle the importer gets is only ever compared with the instance's
/// registry of its live states (ffi/states.rs), never dereferenced.
#[derive(Clone)]
pub struct Snapshot<M: Model> {
    pub interface: Interface,
    pub state: State,
    pub experiment: Experiment,
    pub time: f64,
    pub model: M,
}

impl<M: Model> Snapshot<M> {
    /// Checks what the header says against the rules of the state machine and the model:
    /// the state belongs to the interface, the experiment is one the importer could
    /// have set up, the time is finite and is the model's time once it runs.
    pub fn check(&self, rules: &Rules) -> Result<(), String> {
        // The states GetFMUState may be called in are those a state can be taken in.
        if !rules.get_fmu_state.allowed(self.interface, self.state) {
            return Err(format!(
                "state {} is not one a {:?} instance can be saved in",
                self.state, self.interface
            ));
        }
        let e = &self.experiment;
        if let Some(tol) = e.tolerance {
            if tol.is_nan() || tol <= 0.0 || tol >= 1.0 {
                return Err(format!("tolerance {tol} is not in (0, 1)"));
            }
        }
        if !e.start.is_finite() {
            return Err(format!("start time {} is not finite", e.start));
        }
        if let Some(stop) = e.stop {
            if !stop.is_finite() || stop < e.start {
                return Err(format!(
                    "stop time {stop} is not finite and >= start time {}",
                    e.start
                ));
            }
        }
        if !self.time.is_finite() {
            return Err(format!("time {} is not finite", self.time));
        }
        let before_init = self.state.before_initialization();
        match self.model.time() {
            Some(t) if before_init => Err(format!(
                "the model runs (at t = {t}) but the instance is in state {}",
                self.state
            )),
            None if !before_init && self.state != State::Error => Err(format!(
                "the instance is in state {} but the model was never initialized",
                self.state
            )),
            Some(t) if t != self.time => Err(format!(
                "the instance's time {} is not the model's time {t}",
                self.time
            )),
            _ => Ok(()),
        }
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
pub fn encode<M: Model>(magic: u64, s: &Snapshot<M>) -> FmiResult<Vec<u8>> {
    let guid = M::token().as_bytes();
    let payload = s.model.serialize()?;
    let mut out = Vec::with_capacity(80 + guid.len() + payload.len());
    out.extend_from_slice(&magic.to_le_bytes());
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
    Ok(out)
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

/// Reads a serialized snapshot, checking every part of the header, the checksum (which only
/// catches accidents: anyone can recompute it) and then every field of what it holds.
pub fn decode<M: Model>(rules: &Rules, bytes: &[u8]) -> FmiResult<Snapshot<M>> {
    let mut r = Reader { bytes, at: 0 };
    if u64::from_le_bytes(r.array("magic")?) != rules.magic {
        return Err(format!(
            "not a serialized {:?} FMU state of this FMU (bad magic)",
            rules.version
        )
        .into());
    }
    let version = u32::from_le_bytes(r.array("format version")?);
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state format version {version}, expected {FORMAT_VERSION}"
        )
        .into());
    }
    let n = u32::from_le_bytes(r.array("GUID length")?) as usize;
    let guid = r.take(n, "GUID")?;
    if guid != M::token().as_bytes() {
        return Err(format!(
            "serialized state belongs to GUID {}, this FMU is {}",
            String::from_utf8_lossy(guid),
            M::token()
        )
        .into());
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
        i => return Err(format!("serialized state corrupted: interface {i}").into()),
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
        )
        .into());
    }
    let model = M::deserialize(payload)?;
    let snapshot = Snapshot {
        interface,
        state,
        experiment: Experiment {
            interface,
            ..Experiment::new(tolerance, start, stop)
        },
        time,
        model,
    };
    snapshot
        .check(rules)
        .map_err(|e| format!("serialized state rejected: {e}"))?;
    Ok(snapshot)
}
