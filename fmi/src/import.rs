//! A minimal FMI 2.0 Co-Simulation importer over dlopen: loads an FMU's binary and drives
//! it through its exported C functions only (used by the main job, benchmarks and the
//! memory-check driver).

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};

use crate::types::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2FMUstate, fmi2Status,
};

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const fmi2CallbackFunctions,
    c_int,
    c_int,
) -> fmi2Component;
type Free = unsafe extern "C" fn(fmi2Component);
type Setup = unsafe extern "C" fn(fmi2Component, c_int, f64, f64, c_int, f64) -> fmi2Status;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const c_uint, usize, *mut f64) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, c_int) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const c_uint, usize, *const f64) -> fmi2Status;
type GetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type StateSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type Serialize =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut c_char, usize) -> fmi2Status;

/// The logger given to the FMU. This FMU always calls its logger as
/// `logger(env, name, status, category, "%s", message)`, so a function with exactly these
/// six arguments reads them as passed (on x86_64 and aarch64 Linux a variadic call passes
/// them in the same registers as a non-variadic one).
unsafe extern "C" fn print_log(
    _env: *mut c_void,
    name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    _format: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings that live during the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    eprintln!(
        "[{}] {status:?} {}: {}",
        text(name),
        text(category),
        text(message)
    );
}

/// A logger with the fixed arguments of fmi2CallbackLogger and the one message argument.
pub type MessageLogger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    fmi2Status,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// The variadic fmi2CallbackLogger for a six-argument function. Sound only for an FMU that
/// calls its logger as `logger(env, name, status, category, "%s", message)`, as this
/// project's does: on x86_64 and aarch64 Linux a variadic call passes these arguments in the
/// same registers as a non-variadic one.
pub fn callback_logger(f: MessageLogger) -> fmi2CallbackLogger {
    // SAFETY: same fixed arguments; see above for the one variadic argument.
    Some(unsafe {
        std::mem::transmute::<
            MessageLogger,
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                fmi2Status,
                *const c_char,
                *const c_char,
                ...
            ),
        >(f)
    })
}

/// The FMU library and the functions this driver uses.
pub struct Library {
    handle: *mut c_void,
    instantiate: Instantiate,
    free: Free,
    setup: Setup,
    enter_init: Simple,
    exit_init: Simple,
    terminate: Simple,
    get_real: GetReal,
    set_real: SetReal,
    do_step: DoStep,
    get_state: GetState,
    free_state: GetState,
    state_size: StateSize,
    serialize: Serialize,
}

fn symbol(handle: *mut c_void, name: &str) -> Result<*mut c_void, String> {
    let c = CString::new(name).map_err(|e| e.to_string())?;
    // SAFETY: handle is a live dlopen handle and c a NUL-terminated name.
    let p = unsafe { libc::dlsym(handle, c.as_ptr()) };
    if p.is_null() {
        Err(format!("symbol {name} not found"))
    } else {
        Ok(p)
    }
}

impl Library {
    pub fn load(path: &std::path::Path) -> Result<Library, String> {
        let c = CString::new(path.to_string_lossy().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: c is a NUL-terminated path; RTLD_LOCAL keeps the symbols to this handle.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            // SAFETY: dlerror returns a thread-local message or NULL.
            let e = unsafe { libc::dlerror() };
            let msg = if e.is_null() {
                "unknown".into()
            } else {
                // SAFETY: non-NULL dlerror message is NUL-terminated.
                unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
            };
            return Err(format!("cannot load {}: {msg}", path.display()));
        }
        // SAFETY (for every transmute below): each symbol is the FMI 2.0 function of that
        // name, whose C signature is the function type it is turned into.
        unsafe {
            Ok(Library {
                handle,
                instantiate: std::mem::transmute::<*mut c_void, Instantiate>(symbol(
                    handle,
                    "fmi2Instantiate",
                )?),
                free: std::mem::transmute::<*mut c_void, Free>(symbol(handle, "fmi2FreeInstance")?),
                setup: std::mem::transmute::<*mut c_void, Setup>(symbol(
                    handle,
                    "fmi2SetupExperiment",
                )?),
                enter_init: std::mem::transmute::<*mut c_void, Simple>(symbol(
                    handle,
                    "fmi2EnterInitializationMode",
                )?),
                exit_init: std::mem::transmute::<*mut c_void, Simple>(symbol(
                    handle,
                    "fmi2ExitInitializationMode",
                )?),
                terminate: std::mem::transmute::<*mut c_void, Simple>(symbol(
                    handle,
                    "fmi2Terminate",
                )?),
                get_real: std::mem::transmute::<*mut c_void, GetReal>(symbol(
                    handle,
                    "fmi2GetReal",
                )?),
                do_step: std::mem::transmute::<*mut c_void, DoStep>(symbol(handle, "fmi2DoStep")?),
                set_real: std::mem::transmute::<*mut c_void, SetReal>(symbol(
                    handle,
                    "fmi2SetReal",
                )?),
                get_state: std::mem::transmute::<*mut c_void, GetState>(symbol(
                    handle,
                    "fmi2GetFMUstate",
                )?),
                free_state: std::mem::transmute::<*mut c_void, GetState>(symbol(
                    handle,
                    "fmi2FreeFMUstate",
                )?),
                state_size: std::mem::transmute::<*mut c_void, StateSize>(symbol(
                    handle,
                    "fmi2SerializedFMUstateSize",
                )?),
                serialize: std::mem::transmute::<*mut c_void, Serialize>(symbol(
                    handle,
                    "fmi2SerializeFMUstate",
                )?),
            })
        }
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen; no instance outlives the library (Instance
        // borrows it).
        unsafe { libc::dlclose(self.handle) };
    }
}

fn check(status: fmi2Status, what: &str) -> Result<(), String> {
    if status == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(format!("{what} returned {status:?}"))
    }
}

/// A Co-Simulation instance of the loaded library.
pub struct Instance<'a> {
    lib: &'a Library,
    c: fmi2Component,
    pub time: f64,
}

impl<'a> Instance<'a> {
    pub fn new(lib: &'a Library, name: &str, guid: &str) -> Result<Self, String> {
        let logger = callback_logger(print_log);
        let callbacks = fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(guid).map_err(|e| e.to_string())?;
        // SAFETY: all strings are NUL-terminated and the callbacks valid for the call (the FMU
        // copies them).
        let c = unsafe {
            (lib.instantiate)(
                name.as_ptr(),
                1,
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
        Ok(Self { lib, c, time: 0.0 })
    }

    pub fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), String> {
        assert_eq!(vr.len(), v.len());
        // SAFETY: live instance; both arrays hold vr.len() elements.
        check(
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
        // SAFETY: live instance; both arrays hold vr.len() elements.
        check(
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

    /// Steps from the current time to `t` (given as k * h by the caller, so that no
    /// rounding error accumulates in the time).
    pub fn step_to(&mut self, t: f64) -> Result<(), String> {
        // SAFETY: live instance.
        check(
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
