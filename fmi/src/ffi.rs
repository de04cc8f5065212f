//! The C entry points, generic over the model: every pointer and length checked, every call
//! guarded against panics, the instance's state machine consulted before anything is done.
//! `export_fmi2!` exports these under the standard names.
//!
//! # Safety
//! Each function takes the arguments of the FMI 2.0 function of the same name. The instance
//! pointer must be NULL or one returned by `instantiate` for the same model and not yet freed;
//! non-NULL arrays must hold at least the number of elements given with them.
#![allow(clippy::missing_safety_doc)] // the module's # Safety section covers every function
#![allow(non_upper_case_globals)] // the C names of the FMI constants

use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::Instance;
use crate::logging::{Logger, LOG_ERROR, LOG_WARNING};
use crate::machine::{Call, Interface, State};
use crate::model::Model;
use crate::snapshot::{decode, encode, Snapshot};
use crate::types::*;

use fmi2Status::*;

type Outcome = Result<fmi2Status, String>;

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".into())
}

/// Runs `f` on the instance behind `c` if `call` is allowed in its state; logs and records
/// any failure or panic.
unsafe fn with<M: Model>(
    c: fmi2Component,
    call: &Call,
    f: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: c is non-NULL and, by the FMI contract, the pointer fmi2Instantiate returned
    // from Box<Instance<M>>::into_raw, not yet freed; the importer calls one instance from
    // one thread at a time, so this is the only reference.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        inst.check(call)?;
        f(inst)
    }));
    match result {
        Ok(Ok(status)) => {
            inst.log_call(call, format_args!(""));
            status
        }
        Ok(Err(message)) => {
            inst.fail(call, &message);
            fmi2Error
        }
        Err(panic) => {
            let message = format!("internal error (panic caught): {}", panic_message(&*panic));
            inst.fail(call, &message);
            fmi2Error
        }
    }
}

fn ok(r: Result<(), String>) -> Outcome {
    r.map(|()| fmi2OK)
}

/// A slice from a C array; NULL is allowed only with n = 0.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with length {n}"));
    }
    if !p.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!(
            "{what} is misaligned or its length {n} is impossible"
        ));
    }
    // SAFETY: p is non-NULL and aligned, and the caller guarantees n readable elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with length {n}"));
    }
    if !p.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!(
            "{what} is misaligned or its length {n} is impossible"
        ));
    }
    // SAFETY: p is non-NULL and aligned, and the caller guarantees n writable elements that
    // nothing else refers to during the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, String> {
    // SAFETY: forwarded contract: one writable element.
    unsafe { slice_mut(p, 1, what) }.map(|s| &mut s[0])
}

unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: p is non-NULL and, by the FMI contract, a NUL-terminated string.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

pub fn get_types_platform() -> fmi2String {
    c"default".as_ptr()
}

pub fn get_version() -> fmi2String {
    c"2.0".as_ptr()
}

pub unsafe fn instantiate<M: Model>(
    name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(|| {
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL and aligned; the importer passes a valid fmi2CallbackFunctions,
        // which is copied here (the standard lets the importer free it after the call).
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            return std::ptr::null_mut();
        }
        // SAFETY: forwarded FMI contract for the string arguments.
        let name_str = unsafe { c_str(name, "instanceName") };
        let instance_name = CString::new(*name_str.as_ref().unwrap_or(&"")).unwrap_or_default();
        let logger = Logger::new(callbacks, instance_name, logging_on != 0);
        let refuse = |why: String| {
            logger.log(fmi2Error, LOG_ERROR, &format!("fmi2Instantiate: {why}"));
            std::ptr::null_mut()
        };
        if let Err(e) = name_str {
            return refuse(e);
        }
        // SAFETY: as above.
        let guid = match unsafe { c_str(guid, "fmuGUID") } {
            Ok(g) => g,
            Err(e) => return refuse(e),
        };
        if guid != M::guid() {
            return refuse(format!(
                "fmuGUID {guid} does not match this binary's GUID {}",
                M::guid()
            ));
        }
        let interface = match fmu_type {
            fmi2CoSimulation => Interface::CoSimulation,
            fmi2ModelExchange if M::MODEL_EXCHANGE => Interface::ModelExchange,
            fmi2ModelExchange => {
                return refuse(
                    "fmuType fmi2ModelExchange: this FMU provides Co-Simulation only".into(),
                )
            }
            t => {
                return refuse(format!(
                    "fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                ))
            }
        };
        Box::into_raw(Box::new(Instance::<M>::new(interface, logger))) as fmi2Component
    });
    made.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: c came from Box::into_raw in instantiate and is freed once, by this call.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    });
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the array of n strings.
    unsafe {
        with::<M>(c, &Call::SET_DEBUG_LOGGING, |inst| {
            let ptrs = slice(categories, n, "categories")?;
            let mut names = Vec::with_capacity(n);
            for (i, p) in ptrs.iter().enumerate() {
                names.push(c_str(*p, &format!("categories[{i}]"))?);
            }
            ok(inst.set_debug_logging(on != 0, &names))
        })
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe {
        with::<M>(c, &Call::SETUP_EXPERIMENT, |inst| {
            ok(inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            ))
        })
    }
}

macro_rules! simple {
    ($($fn:ident, $call:ident, $method:ident;)*) => {$(
        pub unsafe fn $fn<M: Model>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c.
            unsafe { with::<M>(c, &Call::$call, |inst| ok(inst.$method())) }
        }
    )*};
}

simple! {
    enter_initialization_mode, ENTER_INITIALIZATION_MODE, enter_initialization_mode;
    exit_initialization_mode, EXIT_INITIALIZATION_MODE, exit_initialization_mode;
    terminate, TERMINATE, terminate;
    reset, RESET, reset;
}

macro_rules! getset {
    ($($get:ident, $set:ident, $t:ty, $gcall:ident, $scall:ident, $gm:ident, $sm:ident;)*) => {$(
        pub unsafe fn $get<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut $t) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
            unsafe { with::<M>(c, &Call::$gcall, |inst| {
                let vrs = slice(vr, n, "vr")?;
                let values = slice_mut(value, n, "value")?;
                ok(inst.$gm(vrs, values))
            }) }
        }
        pub unsafe fn $set<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const $t) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
            unsafe { with::<M>(c, &Call::$scall, |inst| {
                let vrs = slice(vr, n, "vr")?;
                let values = slice(value, n, "value")?;
                ok(inst.$sm(vrs, values))
            }) }
        }
    )*};
}

getset! {
    get_real, set_real, fmi2Real, GET_REAL, SET_REAL, get_real, set_real;
    get_integer, set_integer, fmi2Integer, GET_INTEGER, SET_INTEGER, get_integer, set_integer;
    get_boolean, set_boolean, fmi2Boolean, GET_BOOLEAN, SET_BOOLEAN, get_boolean, set_boolean;
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
    unsafe {
        with::<M>(c, &Call::GET_STRING, |inst| {
            let vrs = slice(vr, n, "vr")?;
            slice_mut(value, n, "value")?;
            if n == 0 {
                return Ok(fmi2OK);
            }
            inst.check_strings(vrs).map(|()| fmi2OK)
        })
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
    unsafe {
        with::<M>(c, &Call::SET_STRING, |inst| {
            let vrs = slice(vr, n, "vr")?;
            slice(value, n, "value")?;
            if n == 0 {
                return Ok(fmi2OK);
            }
            inst.check_strings(vrs).map(|()| fmi2OK)
        })
    }
}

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

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe { with::<M>(c, &Call::DO_STEP, |inst| inst.do_step(t, h)) }
}

/// A status getter: `kind` must be the one this getter answers, else fmi2Discard.
unsafe fn status<M: Model, T>(
    c: fmi2Component,
    call: &Call,
    kind: c_int,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, c_int) -> Option<T>,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and value.
    unsafe {
        with::<M>(c, call, |inst| {
            let slot = out(value, "value")?;
            match answer(inst, kind) {
                Some(v) => {
                    *slot = v;
                    Ok(fmi2OK)
                }
                None => {
                    inst.logger.log(
                        fmi2Discard,
                        LOG_WARNING,
                        &format!("{}: status kind {kind} is not available from this function (steps are synchronous)", call.name),
                    );
                    Ok(fmi2Discard)
                }
            }
        })
    }
}

pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { status::<M, fmi2Status>(c, &Call::GET_STATUS, kind, value, |_, _| None) }
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        status::<M, fmi2Real>(c, &Call::GET_REAL_STATUS, kind, value, |i, k| {
            (k == fmi2LastSuccessfulTime).then(|| i.last_successful_time())
        })
    }
}

pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { status::<M, fmi2Integer>(c, &Call::GET_INTEGER_STATUS, kind, value, |_, _| None) }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        status::<M, fmi2Boolean>(c, &Call::GET_BOOLEAN_STATUS, kind, value, |i, k| {
            (k == fmi2Terminated).then_some((i.state() == State::Terminated) as fmi2Boolean)
        })
    }
}

pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { status::<M, fmi2String>(c, &Call::GET_STRING_STATUS, kind, value, |_, _| None) }
}

/// A function whose capability is not provided: fmi2Error, with the reason logged.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, call: &Call, reason: &str) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: as in `with`: c is a live instance of M, referenced only here.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    let _ = catch_unwind(AssertUnwindSafe(|| inst.fail(call, reason)));
    fmi2Error
}

pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the four arrays with their lengths.
    unsafe {
        with::<M>(c, &Call::GET_DIRECTIONAL_DERIVATIVE, |inst| {
            let u = slice(unknown, n_unknown, "vUnknown_ref")?;
            let k = slice(known, n_known, "vKnown_ref")?;
            let dk = slice(dv_known, n_known, "dvKnown")?;
            let du = slice_mut(dv_unknown, n_unknown, "dvUnknown")?;
            ok(inst.directional_derivative(u, k, dk, du))
        })
    }
}

macro_rules! me_simple {
    ($($fn:ident, $call:ident, $method:ident;)*) => {$(
        pub unsafe fn $fn<M: Model>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c.
            unsafe { with::<M>(c, &Call::$call, |inst| ok(inst.$method())) }
        }
    )*};
}

me_simple! {
    enter_event_mode, ENTER_EVENT_MODE, enter_event_mode;
    enter_continuous_time_mode, ENTER_CONTINUOUS_TIME_MODE, enter_continuous_time_mode;
}

pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and info.
    unsafe {
        with::<M>(c, &Call::NEW_DISCRETE_STATES, |inst| {
            let slot = out(info, "fmi2eventInfo")?;
            let e = inst.new_discrete_states()?;
            *slot = fmi2EventInfo {
                newDiscreteStatesNeeded: e.new_discrete_states_needed as fmi2Boolean,
                terminateSimulation: e.terminate_simulation as fmi2Boolean,
                nominalsOfContinuousStatesChanged: e.nominals_changed as fmi2Boolean,
                valuesOfContinuousStatesChanged: e.values_changed as fmi2Boolean,
                nextEventTimeDefined: e.next_event_time.is_some() as fmi2Boolean,
                nextEventTime: e.next_event_time.unwrap_or(0.0),
            };
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two flags.
    unsafe {
        with::<M>(c, &Call::COMPLETED_INTEGRATOR_STEP, |_| {
            let e = out(enter_event_mode, "enterEventMode")?;
            let t = out(terminate, "terminateSimulation")?;
            // Every event of the model is a state or time event: no step events.
            *e = fmi2False;
            *t = fmi2False;
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe { with::<M>(c, &Call::SET_TIME, |inst| ok(inst.set_time(t))) }
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    n: usize,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the array of n states.
    unsafe {
        with::<M>(c, &Call::SET_CONTINUOUS_STATES, |inst| {
            ok(inst.set_continuous_states(slice(x, n, "x")?))
        })
    }
}

macro_rules! me_vector {
    ($($fn:ident, $call:ident, $method:ident, $what:literal;)*) => {$(
        pub unsafe fn $fn<M: Model>(c: fmi2Component, v: *mut fmi2Real, n: usize) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c and the array of n values.
            unsafe { with::<M>(c, &Call::$call, |inst| ok(inst.$method(slice_mut(v, n, $what)?))) }
        }
    )*};
}

me_vector! {
    get_derivatives, GET_DERIVATIVES, derivatives, "derivatives";
    get_event_indicators, GET_EVENT_INDICATORS, event_indicators, "eventIndicators";
    get_continuous_states, GET_CONTINUOUS_STATES, continuous_states, "x";
    get_nominals_of_continuous_states, GET_NOMINALS_OF_CONTINUOUS_STATES, nominals, "x_nominal";
}
