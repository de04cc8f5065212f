//! FMU states through the C API: get, set, free, and the serialization trio.

use super::{out, slice, slice_mut, with};
use crate::model::Model;
use crate::snapshot::{decode, encode, Snapshot};
use crate::types::*;
use crate::Call;

use fmi2Status::*;

/// The snapshot behind an fmi2FMUstate, checked.
unsafe fn snapshot<'a, M: Model>(s: fmi2FMUstate) -> Result<&'a mut Snapshot<M>, String> {
    if s.is_null() {
        return Err("FMUstate is NULL".into());
    }
    if !(s as *const Snapshot<M>).is_aligned() {
        return Err("FMUstate is not a state of this FMU".into());
    }
    // SAFETY: non-NULL and aligned; by the FMI contract an FMUstate passed in was made by
    // fmi2GetFMUstate or fmi2DeSerializeFMUstate of this FMU and not freed. The magic check
    // catches states freed through fmi2FreeFMUstate.
    let snap = unsafe { &mut *(s as *mut Snapshot<M>) };
    if snap.is_valid() {
        Ok(snap)
    } else {
        Err("FMUstate is not a valid state of this FMU (freed, or foreign)".into())
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and s.
    unsafe {
        with::<M>(c, &Call::GET_FMU_STATE, |inst| {
            let slot = out(s, "FMUstate")?;
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(inst.snapshot())) as fmi2FMUstate;
            } else {
                *snapshot::<M>(*slot)? = inst.snapshot();
            }
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and s.
    unsafe {
        with::<M>(c, &Call::SET_FMU_STATE, |inst| {
            let snap = snapshot::<M>(s)?;
            inst.restore(snap)?;
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and s.
    unsafe {
        with::<M>(c, &Call::FREE_FMU_STATE, |_| {
            let slot = out(s, "FMUstate")?;
            if slot.is_null() {
                return Ok(fmi2OK);
            }
            snapshot::<M>(*slot)?.invalidate();
            // SAFETY: *slot came from Box::into_raw of a Snapshot<M> and is freed once here.
            drop(Box::from_raw(*slot as *mut Snapshot<M>));
            *slot = std::ptr::null_mut();
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c, s and size.
    unsafe {
        with::<M>(c, &Call::SERIALIZED_FMU_STATE_SIZE, |_| {
            let snap = snapshot::<M>(s)?;
            *out(size, "size")? = encode(snap).len();
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c, s and the buffer of size bytes.
    unsafe {
        with::<M>(c, &Call::SERIALIZE_FMU_STATE, |_| {
            let data = encode(snapshot::<M>(s)?);
            if size < data.len() {
                return Err(format!(
                    "buffer of {size} bytes is too small for the serialized state of {} bytes",
                    data.len()
                ));
            }
            let buf = slice_mut(bytes as *mut u8, size, "serializedState")?;
            buf[..data.len()].copy_from_slice(&data);
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c, the buffer of size bytes and s.
    unsafe {
        with::<M>(c, &Call::DESERIALIZE_FMU_STATE, |_| {
            let data = slice(bytes as *const u8, size, "serializedState")?;
            let slot = out(s, "FMUstate")?;
            let snap = decode::<M>(data)?;
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                *snapshot::<M>(*slot)? = snap;
            }
            Ok(fmi2OK)
        })
    }
}
