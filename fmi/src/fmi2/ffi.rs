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

pub use super::exchange::*;
pub use super::states::*;

use std::ffi::{c_int, CStr, CString};
use std::fmt;

use super::machine;
use super::types::*;
use crate::cabi::{self, c_str, c_strs, out, slice, slice_mut};
use crate::instance::{CoSimOptions, Events, Instance};
use crate::logging::{Logger, Sink, LOG_ERROR, LOG_WARNING};
use crate::model::{AtEvents, FmiError, Model, NoUpdates, StepError};
use crate::state::{Call, Interface, State, Status};

use fmi2Status::*;

/// The logger function of fmi2CallbackFunctions, known non-NULL.
type LoggerFn =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, c_int, fmi2String, fmi2String, ...);

/// The importer's logger with its componentEnvironment, as fmi2Instantiate received them:
/// the only way the FMU calls into the importer.
#[derive(Clone, Copy)]
pub(crate) struct ImporterLogger {
    logger: LoggerFn,
    env: fmi2ComponentEnvironment,
}

impl ImporterLogger {
    /// The logger of `callbacks`, if it is not NULL.
    ///
    /// # Safety
    /// `callbacks` must be those the importer passed to fmi2Instantiate: by the FMI contract
    /// (FMI 2.0.4 §2.1.5) its logger may then be called with its componentEnvironment, as
    /// fmi2CallbackLogger, until the instance is freed, and the ImporterLogger (kept by the
    /// instance) lives no longer than that.
    unsafe fn new(callbacks: &fmi2CallbackFunctions) -> Option<Self> {
        callbacks.logger.map(|logger| Self {
            logger,
            env: callbacks.componentEnvironment,
        })
    }
}

impl Sink for ImporterLogger {
    /// Calls the importer's logger as `logger(env, instance, status, category, "%s", text)`.
    fn send(&self, instance: &CStr, status: Status, category: &CStr, text: &CStr) {
        // SAFETY: `new`'s contract makes the logger callable with env now; every string is
        // NUL-terminated and outlives the call, and the one variadic argument is the C
        // string that the constant "%s" format asks for.
        unsafe {
            (self.logger)(
                self.env,
                instance.as_ptr(),
                status as c_int,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        }
    }
}

/// An fmi2Boolean argument, checked.
#[inline]
pub(crate) fn flag(v: fmi2Boolean, what: &str) -> Result<bool, String> {
    if v == fmi2False || v == fmi2True {
        return Ok(v == fmi2True);
    }
    Boolean::try_from(v)
        .map(bool::from)
        .map_err(|e| format!("{what}: {e}"))
}

pub(crate) type Outcome = crate::cabi::Outcome<fmi2Status>;

/// Runs `f` on the instance behind `c` (see [`crate::cabi::with`]).
pub(crate) unsafe fn with<M: Model>(
    c: fmi2Component,
    call: &Call,
    f: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe { cabi::with::<M, fmi2Status>(c, call, f) }
}

pub(crate) fn ok<E: Into<FmiError>>(r: Result<(), E>) -> Outcome {
    r.map(|()| fmi2OK).map_err(Into::into)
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
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    cabi::instantiate::<M>(|| {
        if functions.is_null() || !functions.is_aligned() {
            return None;
        }
        // SAFETY: non-NULL and aligned; the importer passes a valid fmi2CallbackFunctions,
        // which is copied here (the standard lets the importer free it after the call).
        let callbacks = unsafe { *functions };
        // SAFETY: these are the callbacks fmi2Instantiate received; the ImporterLogger goes
        // into the instance made here (or is dropped on refusal).
        let sink = unsafe { ImporterLogger::new(&callbacks) }?;
        // SAFETY: forwarded FMI contract for the string arguments.
        let name_str = unsafe { c_str(name, "instanceName") };
        let instance_name = CString::new(*name_str.as_ref().unwrap_or(&"")).unwrap_or_default();
        let logging = flag(logging_on, "loggingOn");
        let logger = Logger::new(
            Box::new(sink),
            instance_name,
            *logging.as_ref().unwrap_or(&false),
        );
        let refuse = |why: &dyn fmt::Display| {
            logger.log(
                Status::Error,
                LOG_ERROR,
                format_args!("fmi2Instantiate: {why}"),
            );
            None
        };
        if let Err(e) = name_str {
            return refuse(&e);
        }
        if let Err(e) = logging.and(flag(visible, "visible")) {
            return refuse(&e);
        }
        // SAFETY: as above.
        let guid = match unsafe { c_str(guid, "fmuGUID") } {
            Ok(g) => g,
            Err(e) => return refuse(&e),
        };
        if guid != M::token() {
            return refuse(&format_args!(
                "fmuGUID {guid} does not match this binary's GUID {}",
                M::token()
            ));
        }
        let interface = match FmuType::try_from(fmu_type) {
            Ok(FmuType::CoSimulation) => Interface::CoSimulation,
            Ok(FmuType::ModelExchange) if M::INFO.model_exchange => Interface::ModelExchange,
            Ok(FmuType::ModelExchange) => {
                return refuse(&"fmuType fmi2ModelExchange: this FMU provides Co-Simulation only")
            }
            Err(e) => return refuse(&format_args!("fmuType {e}")),
        };
        Some(Instance::<M>::new(
            &machine::RULES,
            interface,
            CoSimOptions::default(),
            logger,
        ))
    })
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: forwarded FMI contract for c.
    unsafe { cabi::free_instance::<M>(c) }
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the array of n strings.
    unsafe {
        with::<M>(c, &machine::SET_DEBUG_LOGGING, |inst| {
            let on = flag(on, "loggingOn")?;
            let names = c_strs(categories, n, "categories")?;
            ok(inst.set_debug_logging(on, &names))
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
        with::<M>(c, &machine::SETUP_EXPERIMENT, |inst| {
            let tolerance_defined = flag(tolerance_defined, "toleranceDefined")?;
            let stop_defined = flag(stop_defined, "stopTimeDefined")?;
            ok(inst.setup_experiment(
                tolerance_defined.then_some(tolerance),
                start,
                stop_defined.then_some(stop),
            ))
        })
    }
}

macro_rules! simple {
    ($($fn:ident, $call:ident, $method:ident;)*) => {$(
        pub unsafe fn $fn<M: Model>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c.
            unsafe { with::<M>(c, &machine::$call, |inst| ok(inst.$method())) }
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
            unsafe { with::<M>(c, &machine::$gcall, |inst| {
                let vrs = slice(vr, n, "vr")?;
                let values = slice_mut(value, n, "value")?;
                ok(inst.$gm(vrs, values))
            }) }
        }
        pub unsafe fn $set<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const $t) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
            unsafe { with::<M>(c, &machine::$scall, |inst| {
                let vrs = slice(vr, n, "vr")?;
                let values = slice(value, n, "value")?;
                ok(inst.$sm(vrs, values))
            }) }
        }
    )*};
}

getset! {
    get_real, set_real, fmi2Real, GET_REAL, SET_REAL, get_float64, set_float64;
    get_integer, set_integer, fmi2Integer, GET_INTEGER, SET_INTEGER, get_int32, set_int32;
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
    unsafe {
        with::<M>(c, &machine::GET_BOOLEAN, |inst| {
            let vrs = slice(vr, n, "vr")?;
            let values = slice_mut(value, n, "value")?;
            let mut got = vec![false; n];
            inst.get_boolean(vrs, &mut got)?;
            for (v, b) in values.iter_mut().zip(got) {
                *v = b as fmi2Boolean;
            }
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
    unsafe {
        with::<M>(c, &machine::SET_BOOLEAN, |inst| {
            let vrs = slice(vr, n, "vr")?;
            let values = slice(value, n, "value")?;
            let mut set = Vec::with_capacity(n);
            for (i, v) in values.iter().enumerate() {
                set.push(flag(*v, &format!("value[{i}]"))?);
            }
            ok(inst.set_boolean(vrs, &set))
        })
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two arrays of n elements.
    unsafe {
        with::<M>(c, &machine::GET_STRING, |inst| {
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
        with::<M>(c, &machine::SET_STRING, |inst| {
            let vrs = slice(vr, n, "vr")?;
            slice(value, n, "value")?;
            if n == 0 {
                return Ok(fmi2OK);
            }
            inst.check_strings(vrs).map(|()| fmi2OK)
        })
    }
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe {
        with::<M>(c, &machine::DO_STEP, |inst| {
            flag(no_set_prior, "noSetFMUStatePriorToCurrentPoint")?;
            let end = inst.step_end(t, h)?;
            let events = Events(&inst.logger);
            match inst
                .model
                .step(end, AtEvents::GoThrough, &mut NoUpdates, &events)
            {
                Ok(_) => {
                    inst.time = end;
                    Ok(fmi2OK)
                }
                Err(StepError::Discard { reached, reason }) => {
                    inst.time = reached;
                    inst.state = State::StepFailed;
                    inst.log_discarded_step(&machine::DO_STEP, t, end, reached, &reason);
                    Ok(fmi2Discard)
                }
                Err(StepError::Error(e)) => {
                    Err(format!("step from {t} to {end} failed: {e}").into())
                }
            }
        })
    }
}

/// A status getter: `kind` must be an fmi2StatusKind (else fmi2Error) and the one this
/// getter answers (else fmi2Discard).
unsafe fn status<M: Model, T>(
    c: fmi2Component,
    call: &Call,
    kind: c_int,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, StatusKind) -> Option<T>,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and value.
    unsafe {
        with::<M>(c, call, |inst| {
            let kind = StatusKind::try_from(kind).map_err(|e| format!("status kind {e}"))?;
            let slot = out(value, "value")?;
            match answer(inst, kind) {
                Some(v) => {
                    *slot = v;
                    Ok(fmi2OK)
                }
                None => {
                    inst.logger.log(
                        Status::Discard,
                        LOG_WARNING,
                        format_args!("{}: status kind {kind} is not available from this function (steps are synchronous)", call.name),
                    );
                    Ok(fmi2Discard)
                }
            }
        })
    }
}

/// The value is an fmi2Status, written as int (the importer's slot may hold any int).
pub unsafe fn get_status<M: Model>(c: fmi2Component, kind: c_int, value: *mut c_int) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { status::<M, c_int>(c, &machine::GET_STATUS, kind, value, |_, _| None) }
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        status::<M, fmi2Real>(c, &machine::GET_REAL_STATUS, kind, value, |i, k| {
            (k == StatusKind::LastSuccessfulTime).then(|| i.last_successful_time())
        })
    }
}

pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { status::<M, fmi2Integer>(c, &machine::GET_INTEGER_STATUS, kind, value, |_, _| None) }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        status::<M, fmi2Boolean>(c, &machine::GET_BOOLEAN_STATUS, kind, value, |i, k| {
            (k == StatusKind::Terminated).then_some((i.state() == State::Terminated) as fmi2Boolean)
        })
    }
}

pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { status::<M, fmi2String>(c, &machine::GET_STRING_STATUS, kind, value, |_, _| None) }
}

/// A function whose capability is not provided: fmi2Error, with the reason logged (the
/// state machine's reason if the call is not allowed in the current state either).
pub unsafe fn unsupported<M: Model>(c: fmi2Component, call: &Call, reason: &str) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe { with::<M>(c, call, |_| Err(reason.to_string().into())) }
}
