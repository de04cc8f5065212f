//! An in-process FMI 2.0 importer for the boundary tests: calls the same generic entry points
//! (`fmi::fmi2::ffi::*::<Launcher>`) that the exported `fmi2*` symbols forward to, and records
//! what the FMU logs through the importer's C logger shim (`fmi::fmi2::import::LogSink`).
#![allow(dead_code)]

pub mod exported;

use std::cell::RefCell;
use std::ffi::{c_char, CString};

pub use fmi::fmi2::ffi;
use fmi::fmi2::import::{LogMessage, LogReceiver, LogSink};
pub use fmi::fmi2::types::*;
pub use shorad_launch::fmu::Launcher as L;

/// One logged message.
#[derive(Clone, Debug)]
pub struct Message {
    pub instance: String,
    /// The status as the logger received it (an Err if it was no fmi2Status).
    pub status: Result<fmi2Status, InvalidEnum>,
    pub category: String,
    pub format: String,
    pub text: String,
}

/// Records every message (through the importer's C logger shim, as any importer would get
/// them).
#[derive(Default)]
pub struct Recorder(RefCell<Vec<Message>>);

impl LogReceiver for Recorder {
    fn message(&self, m: &LogMessage<'_>) {
        let s = |c: &std::ffi::CStr| c.to_string_lossy().into_owned();
        self.0.borrow_mut().push(Message {
            instance: s(m.instance),
            status: m.status,
            category: s(m.category),
            format: s(m.format),
            text: s(m.text),
        });
    }
}

/// Collects the messages of the instances made with its callbacks.
pub struct Log {
    sink: LogSink<Recorder>,
}

impl Log {
    pub fn new() -> Self {
        Self {
            sink: LogSink::new(Recorder::default()),
        }
    }

    /// The callbacks for fmi2Instantiate (valid while the Log lives).
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        self.sink.callbacks()
    }

    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut *self.sink.receiver().0.borrow_mut())
    }

    /// The text of the last message, or "".
    pub fn last(&self) -> String {
        self.sink
            .receiver()
            .0
            .borrow()
            .last()
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    pub fn instantiate(&self, name: &str) -> fmi2Component {
        self.instantiate_as(name, fmi2CoSimulation)
    }

    /// An instance of the given fmuType (fmi2ModelExchange or fmi2CoSimulation).
    pub fn instantiate_as(&self, name: &str, fmu_type: i32) -> fmi2Component {
        let cb = self.callbacks();
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid()).unwrap();
        // SAFETY: valid strings and callbacks (copied by the FMU).
        unsafe {
            ffi::instantiate::<L>(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                c"".as_ptr(),
                &cb,
                0,
                0,
            )
        }
    }
}

pub fn guid() -> String {
    shorad_launch::fmu::variables::GUID.to_string()
}

pub fn vr(name: &str) -> u32 {
    shorad_launch::fmu::variables::value_reference(name).unwrap_or_else(|| panic!("{name}"))
}

// Safe wrappers over the calls the tests make most (the instance must be live).
pub fn setup(c: fmi2Component, stop: Option<f64>) -> fmi2Status {
    // SAFETY: c is live.
    unsafe {
        ffi::setup_experiment::<L>(c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0))
    }
}
pub fn enter_init(c: fmi2Component) -> fmi2Status {
    // SAFETY: c is live.
    unsafe { ffi::enter_initialization_mode::<L>(c) }
}
pub fn exit_init(c: fmi2Component) -> fmi2Status {
    // SAFETY: c is live.
    unsafe { ffi::exit_initialization_mode::<L>(c) }
}
pub fn do_step(c: fmi2Component, t: f64, h: f64) -> fmi2Status {
    // SAFETY: c is live.
    unsafe { ffi::do_step::<L>(c, t, h, 1) }
}
pub fn get_real(c: fmi2Component, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
    assert_eq!(vrs.len(), out.len());
    // SAFETY: c is live; both arrays hold vrs.len() elements.
    unsafe { ffi::get_real::<L>(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
}
pub fn set_real(c: fmi2Component, vrs: &[u32], v: &[f64]) -> fmi2Status {
    assert_eq!(vrs.len(), v.len());
    // SAFETY: c is live; both arrays hold vrs.len() elements.
    unsafe { ffi::set_real::<L>(c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
}
pub fn reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: c is live.
    unsafe { ffi::reset::<L>(c) }
}
pub fn terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: c is live.
    unsafe { ffi::terminate::<L>(c) }
}
pub fn free(c: fmi2Component) {
    // SAFETY: c is live or NULL, and not used afterwards.
    unsafe { ffi::free_instance::<L>(c) }
}
pub fn serialize(c: fmi2Component) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: c is live; s is a slot the FMU fills and frees below.
    unsafe {
        assert_eq!(ffi::get_fmu_state::<L>(c, &mut s), fmi2Status::fmi2OK);
        let mut n = 0;
        assert_eq!(
            ffi::serialized_fmu_state_size::<L>(c, s, &mut n),
            fmi2Status::fmi2OK
        );
        let mut b = vec![0u8; n];
        assert_eq!(
            ffi::serialize_fmu_state::<L>(c, s, b.as_mut_ptr() as *mut c_char, n),
            fmi2Status::fmi2OK
        );
        assert_eq!(ffi::free_fmu_state::<L>(c, &mut s), fmi2Status::fmi2OK);
        b
    }
}
pub fn deserialize(c: fmi2Component, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: c is live; the buffer holds bytes.len() bytes; s is a writable slot.
    let r = unsafe {
        ffi::deserialize_fmu_state::<L>(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
    };
    (r, s)
}
pub fn get_state(c: fmi2Component) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: c is live; s is a writable slot the FMU fills.
    let status = unsafe { ffi::get_fmu_state::<L>(c, &mut s) };
    assert_eq!(status, fmi2Status::fmi2OK);
    s
}
pub fn set_state(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    // SAFETY: c is live; s came from this FMU and is not freed.
    unsafe { ffi::set_fmu_state::<L>(c, s) }
}
pub fn get_integer(c: fmi2Component, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
    assert_eq!(vrs.len(), out.len());
    // SAFETY: c is live; both arrays hold vrs.len() elements.
    unsafe { ffi::get_integer::<L>(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
}
pub fn free_state(c: fmi2Component, mut s: fmi2FMUstate) -> fmi2Status {
    // SAFETY: c is live; s came from this FMU.
    unsafe { ffi::free_fmu_state::<L>(c, &mut s) }
}

/// A default launch, 0 to `t_end` in steps of `h`, returning every Real output per step.
pub fn launch(log: &Log, name: &str, t_end: f64, h: f64) -> Vec<f64> {
    launch_with(log, name, &[], t_end, h)
}

/// A launch with the parameters (or inputs) `set` before initialization, 0 to `t_end` in
/// steps of `h`, returning every Real output per step.
pub fn launch_with(log: &Log, name: &str, set: &[(&str, f64)], t_end: f64, h: f64) -> Vec<f64> {
    let c = log.instantiate(name);
    assert!(!c.is_null());
    for (n, v) in set {
        assert_eq!(
            set_real(c, &[vr(n)], &[*v]),
            fmi2Status::fmi2OK,
            "{n} = {v}"
        );
    }
    assert_eq!(setup(c, Some(t_end)), fmi2Status::fmi2OK);
    assert_eq!(enter_init(c), fmi2Status::fmi2OK);
    assert_eq!(exit_init(c), fmi2Status::fmi2OK);
    let outs: Vec<u32> = shorad_launch::fmu::variables::real_outputs()
        .map(|(vr, _)| vr)
        .collect();
    let mut buf = vec![0.0; outs.len()];
    let mut all = Vec::new();
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        assert_eq!(do_step(c, k as f64 * h, h), fmi2Status::fmi2OK);
        assert_eq!(get_real(c, &outs, &mut buf), fmi2Status::fmi2OK);
        all.extend_from_slice(&buf);
    }
    assert_eq!(terminate(c), fmi2Status::fmi2OK);
    free(c);
    all
}
