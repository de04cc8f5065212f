//! A minimal FMI 2.0 Co-Simulation importer over dlopen: loads an FMU's binary and drives
//! it through its exported C functions only (used by the main job, benchmarks and the
//! memory-check driver).
//!
//! What comes back from the FMU is checked: every status is read as the `int` a C
//! fmi2Status is and converted with [`fmi2Status::try_from`] (a value outside the enum is an
//! `Err`), and the logger given to the FMU is a real C-variadic function (`fmi2_shim_logger`
//! in csrc/logger_shim.c, compiled by build.rs) that formats the message and hands the
//! finished text to a [`LogReceiver`] through a [`LogSink`].

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::types::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2ComponentEnvironment,
    fmi2FMUstate, fmi2Status, fmi2String, InvalidEnum,
};

extern "C" {
    /// The variadic logger of csrc/logger_shim.c. Its componentEnvironment must point to an
    /// [`Env`], whose first field is the function it forwards to.
    fn fmi2_shim_logger(
        env: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: c_int,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// One message of the FMU, as the shim forwards it.
#[derive(Clone, Copy, Debug)]
pub struct LogMessage<'a> {
    pub instance: &'a CStr,
    /// The status the FMU passed, or why it is not an fmi2Status.
    pub status: Result<fmi2Status, InvalidEnum>,
    pub category: &'a CStr,
    /// The format the FMU passed (already applied to give `text`).
    pub format: &'a CStr,
    /// The formatted message.
    pub text: &'a CStr,
}

/// What receives the FMU's messages. Called on the thread that called the FMU function that
/// logs; a panic is caught (and the message lost) rather than unwound into C.
pub trait LogReceiver {
    fn message(&self, m: &LogMessage<'_>);
}

impl<F: Fn(&LogMessage<'_>)> LogReceiver for F {
    fn message(&self, m: &LogMessage<'_>) {
        self(m)
    }
}

/// Writes each message to standard error.
#[derive(Clone, Copy, Debug, Default)]
pub struct StderrLog;

impl LogReceiver for StderrLog {
    fn message(&self, m: &LogMessage<'_>) {
        let status = match m.status {
            Ok(s) => format!("{s:?}"),
            Err(e) => format!("<{e}>"),
        };
        eprintln!(
            "[{}] {status} {}: {}",
            m.instance.to_string_lossy(),
            m.category.to_string_lossy(),
            m.text.to_string_lossy()
        );
    }
}

/// The function the shim forwards to: fixed arguments, status as int.
type Forward = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    text: *const c_char,
);

/// The componentEnvironment: `struct fmi2_shim_env` of the shim (the forwarding function
/// first), then the receiver.
#[repr(C)]
struct Env<R> {
    forward: Forward,
    receiver: R,
}

/// # Safety
/// `env` must be the componentEnvironment of a [`LogSink<R>`]'s callbacks, still alive;
/// each string must be NULL or NUL-terminated and valid during the call.
unsafe extern "C" fn forward<R: LogReceiver>(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    text: *const c_char,
) {
    let string = |p: *const c_char| -> &CStr {
        if p.is_null() {
            c""
        } else {
            // SAFETY: non-NULL, and by this function's contract NUL-terminated and valid
            // during the call (the FMU's strings and the shim's formatted text).
            unsafe { CStr::from_ptr(p) }
        }
    };
    if env.is_null() {
        return;
    }
    // SAFETY: by this function's contract env points to the live Env<R> of a LogSink<R>
    // (this function is stored only in an Env<R>, by LogSink::<R>::new), which is only
    // ever shared (&), never mutated, while the sink lives.
    let env = unsafe { &*(env as *const Env<R>) };
    let m = LogMessage {
        instance: string(instance),
        status: fmi2Status::try_from(status),
        category: string(category),
        format: string(format),
        text: string(text),
    };
    let _ = catch_unwind(AssertUnwindSafe(|| env.receiver.message(&m)));
}

/// A receiver with the fmi2CallbackFunctions that route an FMU's messages to it.
pub struct LogSink<R: LogReceiver> {
    env: Box<Env<R>>,
}

impl<R: LogReceiver> LogSink<R> {
    pub fn new(receiver: R) -> Self {
        Self {
            env: Box::new(Env {
                forward: forward::<R>,
                receiver,
            }),
        }
    }

    pub fn receiver(&self) -> &R {
        &self.env.receiver
    }

    pub fn into_receiver(self) -> R {
        self.env.receiver
    }

    /// The callbacks for fmi2Instantiate: the shim as logger, this sink as
    /// componentEnvironment, no memory callbacks (FMI 2.0.4 lets them be NULL). They may be
    /// used only while the sink lives (the environment is a pointer to it), and an instance
    /// made with them must not log from two threads at once unless `R` is `Sync`.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        let logger: fmi2CallbackLogger = Some(fmi2_shim_logger);
        fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*self.env as *const Env<R> as *mut c_void,
        }
    }
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const fmi2CallbackFunctions,
    c_int,
    c_int,
) -> fmi2Component;
// Every status is received as the int a C fmi2Status is, and checked by `check`.
type Free = unsafe extern "C" fn(fmi2Component);
type Setup = unsafe extern "C" fn(fmi2Component, c_int, f64, f64, c_int, f64) -> c_int;
type Simple = unsafe extern "C" fn(fmi2Component) -> c_int;
type GetReal = unsafe extern "C" fn(fmi2Component, *const c_uint, usize, *mut f64) -> c_int;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, c_int) -> c_int;
type SetReal = unsafe extern "C" fn(fmi2Component, *const c_uint, usize, *const f64) -> c_int;
type GetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> c_int;
type StateSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> c_int;
type Serialize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut c_char, usize) -> c_int;
/// The FMU library and the functions this driver uses.
pub struct Library {
    handle: *mut c_void,
    instantiate: Instantiate,
    free: Free,
    setup: Setup,
    enter_init: Simple,
    exit_init: Simple,
    terminate: Simple,
    reset: Simple,
    get_real: GetReal,
    set_real: SetReal,
    do_step: DoStep,
    get_state: GetState,
    free_state: GetState,
    state_size: StateSize,
    serialize: Serialize,
}

impl Library {
    /// Loads the FMU binary at `path` (its initializers run) and looks up the functions
    /// this driver uses. The binary is trusted to be an FMI 2.0 FMU: its functions are
    /// called with the C signatures of the standard.
    pub fn load(path: &std::path::Path) -> Result<Library, String> {
        let handle = crate::dl::open(path)?;
        // SAFETY: (every call of `function`) each type is that of the FMI 2.0 function of
        // the name given, with enums received as c_int.
        let lib = unsafe {
            (|| {
                Ok(Library {
                    handle,
                    instantiate: crate::dl::function(handle, c"fmi2Instantiate")?,
                    free: crate::dl::function(handle, c"fmi2FreeInstance")?,
                    setup: crate::dl::function(handle, c"fmi2SetupExperiment")?,
                    enter_init: crate::dl::function(handle, c"fmi2EnterInitializationMode")?,
                    exit_init: crate::dl::function(handle, c"fmi2ExitInitializationMode")?,
                    terminate: crate::dl::function(handle, c"fmi2Terminate")?,
                    reset: crate::dl::function(handle, c"fmi2Reset")?,
                    get_real: crate::dl::function(handle, c"fmi2GetReal")?,
                    do_step: crate::dl::function(handle, c"fmi2DoStep")?,
                    set_real: crate::dl::function(handle, c"fmi2SetReal")?,
                    get_state: crate::dl::function(handle, c"fmi2GetFMUstate")?,
                    free_state: crate::dl::function(handle, c"fmi2FreeFMUstate")?,
                    state_size: crate::dl::function(handle, c"fmi2SerializedFMUstateSize")?,
                    serialize: crate::dl::function(handle, c"fmi2SerializeFMUstate")?,
                })
            })()
        };
        if lib.is_err() {
            // SAFETY: the handle came from dlopen above and nothing of it is used any more.
            unsafe { crate::dl::close(handle) };
        }
        lib
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen; no instance outlives the library (it
        // borrows it).
        unsafe { crate::dl::close(self.handle) };
    }
}

/// A status received from the FMU: `Ok` for fmi2OK; an `Err` saying which for any other
/// fmi2Status, and for an int that is none.
fn check(status: c_int, what: &str) -> Result<(), String> {
    match fmi2Status::try_from(status) {
        Ok(fmi2Status::fmi2OK) => Ok(()),
        Ok(s) => Err(format!("{what} returned {s:?}")),
        Err(e) => Err(format!("{what} returned {e}")),
    }
}

/// A Co-Simulation instance of the loaded library.
pub struct Instance<'a> {
    lib: &'a Library,
    c: fmi2Component,
    pub time: f64,
    /// The FMU's messages go to standard error. The FMU instance is freed in `drop`, which
    /// runs before any field is dropped, so the sink outlives it.
    _log: LogSink<StderrLog>,
}

impl<'a> Instance<'a> {
    pub fn new(lib: &'a Library, name: &str, guid: &str) -> Result<Self, String> {
        let log = LogSink::new(StderrLog);
        let callbacks = log.callbacks();
        let name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(guid).map_err(|e| e.to_string())?;
        // SAFETY: fmi2Instantiate of the library, called as fmi2FunctionTypes.h declares it:
        // all strings are NUL-terminated and live for the call, the callbacks are copied by
        // the FMU, and the sink their environment points to is moved into the Instance,
        // which frees the FMU instance before the sink is dropped.
        let c = unsafe {
            (lib.instantiate)(
                name.as_ptr(),
                super::types::fmi2CoSimulation,
                guid.as_ptr(),
                c"".as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err("fmi2Instantiate returned NULL".into());
        }
        Ok(Self {
            lib,
            c,
            time: 0.0,
            _log: log,
        })
    }

    pub fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), String> {
        assert_eq!(vr.len(), v.len());
        check(
            // SAFETY: live instance; both arrays hold vr.len() elements.
            unsafe { (self.lib.set_real)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) },
            "fmi2SetReal",
        )
    }

    /// The instance's state, serialized (fmi2GetFMUstate, then the serialization pair).
    pub fn serialize_state(&mut self) -> Result<Vec<u8>, String> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance; `state` is a writable slot, freed below.
        unsafe {
            check((self.lib.get_state)(self.c, &mut state), "fmi2GetFMUstate")?;
            let mut size = 0usize;
            let r = check(
                (self.lib.state_size)(self.c, state, &mut size),
                "fmi2SerializedFMUstateSize",
            );
            let mut bytes = vec![0u8; size];
            let r = r.and_then(|()| {
                check(
                    (self.lib.serialize)(self.c, state, bytes.as_mut_ptr() as *mut c_char, size),
                    "fmi2SerializeFMUstate",
                )
            });
            check(
                (self.lib.free_state)(self.c, &mut state),
                "fmi2FreeFMUstate",
            )?;
            r.map(|()| bytes)
        }
    }

    pub fn get_real(&mut self, vr: &[u32], v: &mut [f64]) -> Result<(), String> {
        assert_eq!(vr.len(), v.len());
        check(
            // SAFETY: live instance; both arrays hold vr.len() elements.
            unsafe { (self.lib.get_real)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) },
            "fmi2GetReal",
        )
    }

    /// Sets up (tolerance, 0 to stop) and initializes.
    pub fn initialize(&mut self, tolerance: f64, stop: f64) -> Result<(), String> {
        // SAFETY: live instance (for the three calls).
        unsafe {
            check(
                (self.lib.setup)(self.c, 1, tolerance, 0.0, 1, stop),
                "fmi2SetupExperiment",
            )?;
            check((self.lib.enter_init)(self.c), "fmi2EnterInitializationMode")?;
            check((self.lib.exit_init)(self.c), "fmi2ExitInitializationMode")
        }
    }

    /// Back to the state right after instantiation (fmi2Reset): start values, time 0.
    pub fn reset(&mut self) -> Result<(), String> {
        // SAFETY: live instance.
        check(unsafe { (self.lib.reset)(self.c) }, "fmi2Reset")?;
        self.time = 0.0;
        Ok(())
    }

    /// Steps from the current time to `t` (given as k * h by the caller, so that no
    /// rounding error accumulates in the time).
    pub fn step_to(&mut self, t: f64) -> Result<(), String> {
        check(
            // SAFETY: live instance.
            unsafe { (self.lib.do_step)(self.c, self.time, t - self.time, 1) },
            "fmi2DoStep",
        )?;
        self.time = t;
        Ok(())
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: live instance, freed once.
        unsafe {
            (self.lib.terminate)(self.c);
            (self.lib.free)(self.c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    #[test]
    fn statuses_from_c_are_checked() {
        assert_eq!(check(0, "f"), Ok(()));
        assert_eq!(check(2, "f"), Err("f returned fmi2Discard".to_string()));
        let e = check(99, "fmi2DoStep").unwrap_err();
        assert!(e.contains("99 is not a valid fmi2Status"), "{e}");
        assert!(check(-1, "f").is_err());
    }

    type Seen = RefCell<Vec<(Result<fmi2Status, InvalidEnum>, String, String, String)>>;

    #[test]
    fn the_shim_formats_and_forwards_with_the_status_checked() {
        let seen: Seen = RefCell::new(Vec::new());
        let sink = LogSink::new(|m: &LogMessage<'_>| {
            seen.borrow_mut().push((
                m.status,
                m.instance.to_string_lossy().into_owned(),
                m.format.to_string_lossy().into_owned(),
                m.text.to_string_lossy().into_owned(),
            ))
        });
        let cb = sink.callbacks();
        let logger = cb.logger.expect("the shim");
        let long = "x".repeat(5000);
        let long_c = CString::new(long.clone()).unwrap();
        // SAFETY: the shim is called as an FMU calls its logger: the environment of the
        // callbacks (the live sink), NUL-terminated strings, arguments matching the format.
        unsafe {
            logger(
                cb.componentEnvironment,
                c"inst%n".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"%s = %d, %.2f".as_ptr(),
                c"a%n".as_ptr(),
                42 as c_int,
                1.5f64,
            );
            logger(
                cb.componentEnvironment,
                c"inst".as_ptr(),
                99,
                c"logCalls".as_ptr(),
                c"%s".as_ptr(),
                long_c.as_ptr(),
            );
            logger(
                cb.componentEnvironment,
                std::ptr::null(),
                -1,
                std::ptr::null(),
                std::ptr::null(),
            );
            // No environment: nothing happens.
            logger(
                std::ptr::null_mut(),
                c"inst".as_ptr(),
                0,
                c"logCalls".as_ptr(),
                c"%s".as_ptr(),
                c"lost".as_ptr(),
            );
        }
        let seen = seen.into_inner();
        assert_eq!(seen.len(), 3);
        assert_eq!(seen[0].0, Ok(fmi2Status::fmi2Error));
        assert_eq!(seen[0].1, "inst%n");
        assert_eq!(seen[0].2, "%s = %d, %.2f");
        assert_eq!(seen[0].3, "a%n = 42, 1.50");
        let e = seen[1].0.unwrap_err();
        assert_eq!((e.type_name, e.value), ("fmi2Status", 99));
        assert_eq!(seen[1].3, long, "longer than the shim's stack buffer");
        assert_eq!(seen[2].0.unwrap_err().value, -1);
        assert_eq!((seen[2].1.as_str(), seen[2].3.as_str()), ("", ""));
    }

    #[test]
    fn a_panicking_receiver_does_not_unwind_into_c() {
        let sink = LogSink::new(|_: &LogMessage<'_>| panic!("receiver panics"));
        let cb = sink.callbacks();
        // SAFETY: as above.
        unsafe {
            cb.logger.expect("the shim")(
                cb.componentEnvironment,
                c"inst".as_ptr(),
                0,
                c"logCalls".as_ptr(),
                c"%s".as_ptr(),
                c"m".as_ptr(),
            );
        }
    }
}
