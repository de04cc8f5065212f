//! The FMI boundary under misuse, bad input and faults. The state tables are checked through
//! the exported `fmi2*` symbols of the FMU binary against the standard's own tables
//! (transcribed in `tests/common/fmi2_tables.rs`); only the injected faults need
//! `--features fault-injection`.

mod api;
mod common;

use std::ffi::{c_char, CString};

use api::exported::{fmi2, Fmi2};
use api::*;
use common::fmi2_tables::{self as std_tables, Cell, Iface, S};
use fmi2Status::*;

/// Brings a fresh instance of `iface` into `state` through the exported symbols.
fn instance_in(f: &Fmi2, log: &Log, iface: Iface, state: S) -> fmi2Component {
    let c = f.instantiate_with(log, "table", iface.fmu_type());
    assert!(!c.is_null());
    if state == S::Instantiated {
        return c;
    }
    // SAFETY: c is live; the out-pointers are writable (every call in this block).
    unsafe {
        assert_eq!((f.setup_experiment)(c, 0, 0.0, 0.0, 1, 10.0), fmi2OK);
        assert_eq!((f.enter_initialization_mode)(c), fmi2OK);
        if state == S::InitializationMode {
            return c;
        }
        assert_eq!((f.exit_initialization_mode)(c), fmi2OK);
        match iface {
            Iface::CoSimulation => assert_eq!(f.step(c, 0.0, 0.01), fmi2OK),
            Iface::ModelExchange => {
                let mut info = fmi2EventInfo::default();
                assert_eq!((f.new_discrete_states)(c, &mut info), fmi2OK);
                if state == S::ContinuousTimeMode {
                    assert_eq!((f.enter_continuous_time_mode)(c), fmi2OK);
                }
            }
        }
        match state {
            S::StepComplete | S::EventMode | S::ContinuousTimeMode => {}
            // Every input and parameter is range-checked and every restored state validated,
            // so no honest call sequence fails a step: stepFailed needs an injected fault
            // (a NaN inside the solver), which only a `fault-injection` build exports.
            S::StepFailed => {
                let inject = f
                    .inject_fault
                    .expect("stepFailed needs the fault-injection build");
                inject(2); // faults::NON_FINITE: the symbol takes one byte
                assert_eq!(f.step(c, 0.01, 0.01), fmi2Discard);
            }
            S::Terminated => assert_eq!((f.terminate)(c), fmi2OK),
            S::Error => match iface {
                Iface::CoSimulation => assert_eq!(f.step(c, 0.01, -1.0), fmi2Error),
                Iface::ModelExchange => assert_eq!((f.set_time)(c, f64::NAN), fmi2Error),
            },
            _ => unreachable!("{state:?}"),
        }
    }
    log.take();
    c
}

/// The variable a Set call is made with in `state`: one that satisfies the cell's footnote
/// (a parameter with initial="exact" before initialization, footnote 1; an input after,
/// footnotes 3 to 6).
fn settable_real(state: S) -> u32 {
    if state == S::Instantiated {
        vr("legs.k1")
    } else {
        vr("ground.y1")
    }
}

/// Makes `function` on `c` with arguments valid for it, through the exported symbol.
fn make(
    f: &Fmi2,
    function: &str,
    c: fmi2Component,
    state: S,
    iface: Iface,
    log: &Log,
) -> fmi2Status {
    let set = [settable_real(state)];
    let set_value = [if state == S::Instantiated {
        3600.0
    } else {
        0.001
    }];
    let get = [vr("stand.y")]; // an output and a state: footnote 2
    let int = [vr("missile.phase")];
    let known = [vr("ground.y1")];
    let unknown = [vr("stand.a")];
    let mut r = [0.0];
    let mut i = [0i32];
    let mut b = [0i32];
    let mut x = [0.0; 8];
    let mut z = [0.0; 2];
    let mut s: [fmi2String; 1] = [std::ptr::null()];
    let null_vr: *const u32 = std::ptr::null();
    let cat = [c"logEvents".as_ptr()];
    // A valid FMU state of another instance of the same interface, after initialization,
    // serialized, then read into `c` (FMU states belong to the instance that made them; in
    // every state where a state function may be called, so may fmi2DeSerializeFMUstate). The
    // preparation's messages are dropped: the cell is about `function`.
    let other = f.instantiate_with(log, "other", iface.fmu_type());
    assert_eq!(f.initialize(other, None), fmi2OK);
    let mut state_bytes = Vec::new();
    let mut fmu_state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: every pointer is valid for the length passed with it; c (unless NULL) and
    // other are live, and fmu_state is a state of `c` (or NULL).
    let status = unsafe {
        let mut theirs: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!((f.get_fmu_state)(other, &mut theirs), fmi2OK);
        let mut n = 0;
        assert_eq!((f.serialized_fmu_state_size)(other, theirs, &mut n), fmi2OK);
        state_bytes.resize(n, 0u8);
        assert_eq!(
            (f.serialize_fmu_state)(other, theirs, state_bytes.as_mut_ptr() as *mut c_char, n),
            fmi2OK
        );
        assert_eq!((f.free_fmu_state)(other, &mut theirs), fmi2OK);
        if !c.is_null() {
            (f.deserialize_fmu_state)(
                c,
                state_bytes.as_ptr() as *const c_char,
                state_bytes.len(),
                &mut fmu_state,
            );
        }
        log.take();
        match function {
            "fmi2SetDebugLogging" => (f.set_debug_logging)(c, 1, 1, cat.as_ptr()),
            "fmi2SetupExperiment" => (f.setup_experiment)(c, 1, 1e-6, 0.0, 1, 3.0),
            "fmi2EnterInitializationMode" => (f.enter_initialization_mode)(c),
            "fmi2ExitInitializationMode" => (f.exit_initialization_mode)(c),
            "fmi2Terminate" => (f.terminate)(c),
            "fmi2Reset" => (f.reset)(c),
            "fmi2GetReal" => (f.get_real)(c, get.as_ptr(), 1, r.as_mut_ptr()),
            "fmi2GetInteger" => (f.get_integer)(c, int.as_ptr(), 1, i.as_mut_ptr()),
            "fmi2GetBoolean" => (f.get_boolean)(c, null_vr, 0, b.as_mut_ptr()),
            "fmi2GetString" => (f.get_string)(c, null_vr, 0, s.as_mut_ptr()),
            "fmi2SetReal" => (f.set_real)(c, set.as_ptr(), 1, set_value.as_ptr()),
            "fmi2SetInteger" => (f.set_integer)(c, null_vr, 0, i.as_ptr()),
            "fmi2SetBoolean" => (f.set_boolean)(c, null_vr, 0, b.as_ptr()),
            "fmi2SetString" => (f.set_string)(c, null_vr, 0, s.as_ptr()),
            "fmi2GetFMUstate" => {
                let mut mine: fmi2FMUstate = std::ptr::null_mut();
                let r = (f.get_fmu_state)(c, &mut mine);
                if !mine.is_null() {
                    (f.free_fmu_state)(c, &mut mine);
                }
                r
            }
            "fmi2SetFMUstate" => (f.set_fmu_state)(c, fmu_state),
            "fmi2FreeFMUstate" => {
                let r = (f.free_fmu_state)(c, &mut fmu_state);
                if r == fmi2OK {
                    assert!(
                        fmu_state.is_null(),
                        "fmi2FreeFMUstate must clear the pointer"
                    );
                }
                r
            }
            "fmi2SerializedFMUstateSize" => {
                let mut n = 0;
                (f.serialized_fmu_state_size)(c, fmu_state, &mut n)
            }
            "fmi2SerializeFMUstate" => {
                let mut buf = vec![0u8; state_bytes.len()];
                (f.serialize_fmu_state)(c, fmu_state, buf.as_mut_ptr() as *mut c_char, buf.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let mut fresh: fmi2FMUstate = std::ptr::null_mut();
                let r = (f.deserialize_fmu_state)(
                    c,
                    state_bytes.as_ptr() as *const c_char,
                    state_bytes.len(),
                    &mut fresh,
                );
                if !fresh.is_null() {
                    (f.free_fmu_state)(c, &mut fresh);
                }
                r
            }
            "fmi2GetDirectionalDerivative" => (f.get_directional_derivative)(
                c,
                unknown.as_ptr(),
                1,
                known.as_ptr(),
                1,
                [1.0].as_ptr(),
                r.as_mut_ptr(),
            ),
            "fmi2SetRealInputDerivatives" => {
                (f.set_real_input_derivatives)(c, known.as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr())
            }
            "fmi2GetRealOutputDerivatives" => (f.get_real_output_derivatives)(
                c,
                unknown.as_ptr(),
                1,
                [1].as_ptr(),
                r.as_mut_ptr(),
            ),
            "fmi2DoStep" => (f.do_step)(c, 0.01, 0.01, 1),
            "fmi2CancelStep" => (f.cancel_step)(c),
            "fmi2GetStatus" => {
                let mut st = fmi2OK;
                (f.get_status)(c, fmi2DoStepStatus, &mut st)
            }
            "fmi2GetRealStatus" => (f.get_real_status)(c, fmi2LastSuccessfulTime, r.as_mut_ptr()),
            "fmi2GetIntegerStatus" => {
                (f.get_integer_status)(c, fmi2LastSuccessfulTime, i.as_mut_ptr())
            }
            "fmi2GetBooleanStatus" => (f.get_boolean_status)(c, fmi2Terminated, b.as_mut_ptr()),
            "fmi2GetStringStatus" => (f.get_string_status)(c, fmi2PendingStatus, s.as_mut_ptr()),
            "fmi2EnterEventMode" => (f.enter_event_mode)(c),
            "fmi2NewDiscreteStates" => {
                let mut info = fmi2EventInfo::default();
                (f.new_discrete_states)(c, &mut info)
            }
            "fmi2EnterContinuousTimeMode" => (f.enter_continuous_time_mode)(c),
            "fmi2CompletedIntegratorStep" => {
                let (mut e, mut t) = (0, 0);
                (f.completed_integrator_step)(c, 1, &mut e, &mut t)
            }
            "fmi2SetTime" => (f.set_time)(c, 0.001),
            "fmi2SetContinuousStates" => (f.set_continuous_states)(c, x.as_ptr(), 8),
            "fmi2GetDerivatives" => (f.get_derivatives)(c, x.as_mut_ptr(), 8),
            "fmi2GetEventIndicators" => (f.get_event_indicators)(c, z.as_mut_ptr(), 2),
            "fmi2GetContinuousStates" => (f.get_continuous_states)(c, x.as_mut_ptr(), 8),
            "fmi2GetNominalsOfContinuousStates" => {
                (f.get_nominals_of_continuous_states)(c, x.as_mut_ptr(), 8)
            }
            other => panic!("no call made for {other}"),
        }
    };
    // fmu_state (if not freed above) is one of c's states: freed with c.
    f.free(other);
    status
}

/// What a legal call with valid arguments must return: fmi2OK, except the status queries that
/// have nothing to report in a synchronous FMU (fmi2DoStepStatus and fmi2PendingStatus are
/// defined for a step that returned fmi2Pending; no Integer status kind exists), which answer
/// fmi2Discard ("not able to return the required status information", §2.1.3).
fn expected_legal(function: &str) -> fmi2Status {
    match function {
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => fmi2Discard,
        _ => fmi2OK,
    }
}

#[derive(Default, Debug)]
struct Tally {
    cells: usize,
    legal: usize,
    illegal: usize,
    not_provided: usize,
    footnote_refusals: usize,
}

/// The states the test can bring an instance into: every reachable one of the standard's
/// table, but stepFailed only in a `fault-injection` build (see `instance_in`).
fn reachable(iface: Iface) -> Vec<S> {
    let can_fail = fmi2().inject_fault.is_some();
    if !can_fail && iface == Iface::CoSimulation {
        println!("stepFailed left out: it needs the fault-injection build (tests/run.sh runs it)");
    }
    iface
        .reachable()
        .iter()
        .copied()
        .filter(|s| can_fail || *s != S::StepFailed)
        .collect()
}

/// Every function of either interface in every reachable state of `iface`, through the
/// exported symbols, against the transcribed table.
fn state_table(iface: Iface) -> Tally {
    let f = fmi2();
    let log = Log::new();
    let functions = std_tables::instance_functions();
    let mut t = Tally::default();
    for &function in &functions {
        for &state in &reachable(iface) {
            let c = instance_in(f, &log, iface, state);
            let status = make(f, function, c, state, iface, &log);
            let messages = log.take();
            let errors: Vec<&Message> = messages
                .iter()
                .filter(|m| m.status == Ok(fmi2Error))
                .collect();
            let cell = std_tables::cell(iface, function, state);
            let at = format!("{function} in {state:?} ({iface:?}, cell {cell:?})");
            if cell.legal() && std_tables::not_provided(function) {
                assert_eq!(status, fmi2Error, "{at}: a capability not provided");
                let m = errors
                    .first()
                    .unwrap_or_else(|| panic!("{at}: nothing logged"));
                assert!(m.text.contains(function), "{at}: {}", m.text);
                assert!(
                    m.text.contains("not supported") || m.text.contains("synchronous"),
                    "{at}: the reason must be the capability: {}",
                    m.text
                );
                t.not_provided += 1;
            } else if cell.legal()
                && state == S::StepFailed
                && function == "fmi2GetDirectionalDerivative"
            {
                // stepFailed was reached by a NaN injected into the solver, which the
                // derivative then sees: discarded rather than returned (never fmi2OK with NaN).
                assert_eq!(status, fmi2Discard, "{at}: log {messages:?}");
                t.legal += 1;
            } else if cell.legal() {
                assert_eq!(status, expected_legal(function), "{at}: log {messages:?}");
                assert!(errors.is_empty(), "{at}: {errors:?}");
                t.legal += 1;
            } else {
                assert_eq!(status, fmi2Error, "{at} must be refused");
                let m = errors
                    .first()
                    .unwrap_or_else(|| panic!("{at}: nothing logged"));
                assert!(m.text.contains(function), "{at}: {}", m.text);
                assert!(m.text.contains("not allowed"), "{at}: {}", m.text);
                assert!(m.text.contains(state.logged()), "{at}: {}", m.text);
                assert_eq!(m.format, "%s");
                t.illegal += 1;
            }
            t.cells += 1;
            f.free(c); // fmi2FreeInstance is legal in every reachable state
        }
    }
    assert_eq!(t.cells, functions.len() * reachable(iface).len());
    // The footnotes of the Set cells: a variable that does not satisfy the condition is
    // refused (an output never; a fixed parameter only before initialization ends).
    for &state in &reachable(iface) {
        for (function, violators) in [
            ("fmi2SetReal", &["stand.a", "legs.k1"][..]),
            ("fmi2SetInteger", &["missile.phase"][..]),
        ] {
            let Cell::If(n) = std_tables::cell(iface, function, state) else {
                continue;
            };
            for name in violators {
                let fixed_ok = *name == "legs.k1" && matches!(n, 1 | 3);
                if fixed_ok {
                    continue; // a fixed parameter has initial="exact": footnotes 1 and 3 hold
                }
                let c = instance_in(f, &log, iface, state);
                let v = [vr(name)];
                // SAFETY: c is live; one-element arrays.
                let status = unsafe {
                    if function == "fmi2SetReal" {
                        (f.set_real)(c, v.as_ptr(), 1, [1.0].as_ptr())
                    } else {
                        (f.set_integer)(c, v.as_ptr(), 1, [1].as_ptr())
                    }
                };
                assert_eq!(
                    status, fmi2Error,
                    "{function}({name}) in {state:?}: footnote {n}"
                );
                assert!(log.last().contains("cannot be set"), "{}", log.last());
                log.take();
                f.free(c);
                t.footnote_refusals += 1;
            }
        }
    }
    t
}

#[test]
fn the_transcribed_tables_are_well_formed() {
    std_tables::check_transcription();
    for iface in [Iface::ModelExchange, Iface::CoSimulation] {
        let (mut legal, mut cells) = (0, 0);
        for (_, row) in iface.rows() {
            cells += row.len();
            legal += row.iter().filter(|c| !c.trim().is_empty()).count();
        }
        println!(
            "{iface:?} table (FMI 2.0.4 {}): {} functions x {} states, {legal} of {cells} cells legal",
            if iface == Iface::ModelExchange { "§3.2.3" } else { "§4.2.4" },
            iface.rows().len(),
            iface.columns().len()
        );
    }
}

#[test]
fn state_table_of_co_simulation() {
    let t = state_table(Iface::CoSimulation);
    println!("Co-Simulation state table through the exported symbols: {t:?}");
}

#[test]
fn state_table_of_model_exchange() {
    let t = state_table(Iface::ModelExchange);
    println!("Model Exchange state table through the exported symbols: {t:?}");
}

/// `fmi::fmi2::machine` (the code under test) against the transcription, cell by cell, for the
/// states this FMU can be in: a disagreement names the cell.
#[test]
fn machine_rs_agrees_with_the_standard_in_every_reachable_cell() {
    let mut compared = 0;
    let mut differ = Vec::new();
    for call in fmi::fmi2::CALLS {
        for (iface, interface) in [
            (Iface::ModelExchange, fmi::Interface::ModelExchange),
            (Iface::CoSimulation, fmi::Interface::CoSimulation),
        ] {
            for &state in &reachable(iface) {
                let machine_state = fmi::State::ALL
                    .into_iter()
                    .find(|s| s.name() == state.logged())
                    .expect("a state of machine.rs");
                let standard = std_tables::cell(iface, call.name, state).legal();
                if call.allowed(interface, machine_state) != standard {
                    differ.push(format!("{} in {state:?} ({iface:?})", call.name));
                }
                compared += 1;
            }
        }
    }
    assert!(
        differ.is_empty(),
        "machine.rs differs from the standard: {differ:#?}"
    );
    assert_eq!(
        fmi::fmi2::CALLS.len(),
        std_tables::instance_functions().len()
    );
    println!("machine.rs: {compared} reachable cells, all as in FMI 2.0.4 §3.2.3 and §4.2.4");
}

#[test]
fn every_call_with_a_null_instance_is_an_error() {
    let f = fmi2();
    let log = Log::new();
    let mut count = 0;
    for function in std_tables::instance_functions() {
        let status = make(
            f,
            function,
            std::ptr::null_mut(),
            S::StepComplete,
            Iface::CoSimulation,
            &log,
        );
        assert_eq!(status, fmi2Error, "{function}");
        count += 1;
    }
    f.free(std::ptr::null_mut()); // a no-op
    println!("{count} exported functions refuse a NULL instance");
}

fn ready(log: &Log, stop: Option<f64>) -> fmi2Component {
    let c = log.instantiate("bad");
    assert_eq!(setup(c, stop), fmi2OK);
    assert_eq!(enter_init(c), fmi2OK);
    assert_eq!(exit_init(c), fmi2OK);
    log.take();
    c
}

/// Asserts fmi2Error with a message containing every fragment, then resets and checks the
/// instance runs again.
fn refused(log: &Log, c: fmi2Component, status: fmi2Status, fragments: &[&str]) {
    assert_eq!(status, fmi2Error, "{fragments:?}");
    let text = log.last();
    for f in fragments {
        assert!(text.contains(f), "message {text:?} lacks {f:?}");
    }
    assert_eq!(reset(c), fmi2OK);
    assert_eq!(setup(c, Some(1.0)), fmi2OK);
    assert_eq!(enter_init(c), fmi2OK);
    assert_eq!(exit_init(c), fmi2OK);
    assert_eq!(do_step(c, 0.0, 0.1), fmi2OK, "usable again after fmi2Reset");
    assert_eq!(reset(c), fmi2OK);
    assert_eq!(setup(c, None), fmi2OK);
    assert_eq!(enter_init(c), fmi2OK);
    assert_eq!(exit_init(c), fmi2OK);
    log.take();
}

#[test]
fn bad_inputs_are_refused_with_a_reason() {
    let log = Log::new();
    let c = ready(&log, Some(3.0));
    let mut tried = 0;
    let mut out = [0.0; 2];
    let y1 = vr("ground.y1");
    // SAFETY: the non-NULL pointers are valid for the lengths given (every call below).
    unsafe {
        refused(
            &log,
            c,
            ffi::get_real::<L>(c, std::ptr::null(), 2, out.as_mut_ptr()),
            &["vr is NULL"],
        );
        refused(
            &log,
            c,
            ffi::get_real::<L>(c, [0, 1].as_ptr(), 2, std::ptr::null_mut()),
            &["value is NULL"],
        );
        refused(
            &log,
            c,
            ffi::set_real::<L>(c, [y1].as_ptr(), 1, std::ptr::null()),
            &["value is NULL"],
        );
        assert_eq!(
            ffi::get_real::<L>(c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(
            ffi::set_real::<L>(c, std::ptr::null(), 0, std::ptr::null()),
            fmi2OK
        );
        tried += 5;
    }
    refused(
        &log,
        c,
        get_real(c, &[9999], &mut out[..1]),
        &["unknown value reference 9999"],
    );
    refused(
        &log,
        c,
        set_real(c, &[9999], &[1.0]),
        &["unknown value reference 9999"],
    );
    let phase = vr("missile.phase");
    refused(
        &log,
        c,
        get_real(c, &[phase], &mut out[..1]),
        &["missile.phase", "Integer", "not Real"],
    );
    let mut i = [0];
    // SAFETY: valid arrays of one element.
    refused(
        &log,
        c,
        unsafe { ffi::get_integer::<L>(c, [y1].as_ptr(), 1, i.as_mut_ptr()) },
        &["ground.y1", "Real", "not Integer"],
    );
    tried += 4;
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        refused(
            &log,
            c,
            set_real(c, &[y1], &[bad]),
            &["ground.y1", "not finite"],
        );
        tried += 1;
    }
    for h in [f64::NAN, 0.0, -1e-3, f64::INFINITY] {
        refused(&log, c, do_step(c, 0.0, h), &["communicationStepSize"]);
        tried += 1;
    }
    refused(
        &log,
        c,
        do_step(c, 0.5, 0.1),
        &["currentCommunicationPoint 0.5", "last step ended (0)"],
    );
    refused(
        &log,
        c,
        do_step(c, f64::NAN, 0.1),
        &["currentCommunicationPoint NaN"],
    );
    tried += 2;
    assert_eq!(reset(c), fmi2OK);
    assert_eq!(setup(c, Some(0.05)), fmi2OK);
    enter_init(c);
    exit_init(c);
    refused(
        &log,
        c,
        do_step(c, 0.0, 0.1),
        &["passes the stop time 0.05"],
    );
    tried += 1;
    // A fixed parameter after initialization.
    refused(
        &log,
        c,
        set_real(c, &[vr("motor.F")], &[1000.0]),
        &["motor.F", "cannot be set in state stepComplete"],
    );
    // An output, at any time.
    refused(
        &log,
        c,
        set_real(c, &[vr("stand.a")], &[1.0]),
        &["stand.a", "cannot be set"],
    );
    tried += 2;
    // Unknown log category.
    let cats = [c"logNothing".as_ptr()];
    // SAFETY: one valid string.
    refused(
        &log,
        c,
        unsafe { ffi::set_debug_logging::<L>(c, 1, 1, cats.as_ptr()) },
        &["unknown log category \"logNothing\""],
    );
    // SAFETY: NULL array with length 1.
    refused(
        &log,
        c,
        unsafe { ffi::set_debug_logging::<L>(c, 1, 1, std::ptr::null()) },
        &["categories is NULL"],
    );
    tried += 2;
    free(c);
    println!(
        "{tried} bad calls refused, each with its reason, each instance usable after fmi2Reset"
    );
}

/// A step starts where the last one ended, to within the rounding of a master's sum of its
/// steps (1e-12 of the time, at least 1e-12 s), and not beyond.
#[test]
fn a_step_starts_where_the_last_ended_to_rounding() {
    let log = Log::new();
    let c = ready(&log, Some(3.0));
    assert_eq!(do_step(c, 0.0, 0.1), fmi2OK);
    assert_eq!(do_step(c, 0.1, 0.1), fmi2OK, "exactly there");
    assert_eq!(do_step(c, 0.2 + 5e-13, 0.1), fmi2OK, "5e-13 s off");
    // That step ended at 0.3 + 5e-13: the next may start 9e-13 s before.
    assert_eq!(do_step(c, 0.3 - 4e-13, 0.1), fmi2OK, "9e-13 s before");
    refused(
        &log,
        c,
        do_step(c, 0.4 + 2e-12, 0.1),
        &[
            "currentCommunicationPoint 0.400000000002",
            "not where the last step ended",
        ],
    );
    free(c);
}

#[test]
fn each_parameter_out_of_range_is_named_with_value_and_range() {
    let log = Log::new();
    let mut tried = 0;
    for spec in shorad_launch::model::PARAMS {
        let (lo, hi) = spec.range.bounds();
        let mut bad = vec![];
        if let Some(lo) = lo {
            bad.push(lo - 1.0);
        }
        if let Some(hi) = hi {
            bad.push(hi + 1.0);
        }
        if lo.is_some_and(|lo| lo > 0.0) {
            bad.push(0.0);
        }
        for v in bad {
            let c = log.instantiate("range");
            let status = set_real(c, &[vr(spec.name)], &[v]);
            assert_eq!(status, fmi2Error, "{} = {v}", spec.name);
            let text = log.last();
            assert!(
                text.contains(spec.name)
                    && text.contains(&format!("{v}"))
                    && text.contains(&spec.range.to_string()),
                "{text}"
            );
            free(c);
            tried += 1;
        }
    }
    // Relations between parameters are checked when initialization ends.
    let c = log.instantiate("relation");
    assert_eq!(set_real(c, &[vr("motor.tRise")], &[2.0]), fmi2OK);
    setup(c, None);
    enter_init(c);
    assert_eq!(exit_init(c), fmi2Error);
    assert!(log.last().contains("motor.tRise = 2"), "{}", log.last());
    free(c);
    println!("{} out-of-range parameter values refused", tried + 1);
}

#[test]
fn deserializing_bad_bytes_is_refused() {
    let log = Log::new();
    let c = ready(&log, None);
    assert_eq!(do_step(c, 0.0, 0.03), fmi2OK);
    let good = serialize(c);
    let mut tried = 0;
    let mut check = |bytes: &[u8], what: &str| {
        let (status, s) = deserialize(c, bytes);
        assert_eq!(status, fmi2Error, "{what}");
        assert!(s.is_null());
        assert!(
            log.last().contains("fmi2DeSerializeFMUstate"),
            "{}",
            log.last()
        );
        assert_eq!(reset(c), fmi2OK);
        tried += 1;
    };
    check(&[], "empty");
    for n in (1..good.len()).step_by(7) {
        check(&good[..n], "truncated");
    }
    for i in 0..good.len() {
        let mut b = good.clone();
        b[i] ^= 0x5a;
        check(&b, "corrupted");
    }
    let mut rng = 0x1234_5678u64;
    for _ in 0..200 {
        let n = (rng % 600) as usize;
        let b: Vec<u8> = (0..n)
            .map(|_| {
                rng ^= rng << 13;
                rng ^= rng >> 7;
                rng ^= rng << 17;
                rng as u8
            })
            .collect();
        check(&b, "foreign");
    }
    let mut longer = good.clone();
    longer.push(0);
    check(&longer, "trailing byte");
    // The good bytes still restore.
    let (status, s) = deserialize(c, &good);
    assert_eq!(status, fmi2OK);
    free_state(c, s);
    free(c);
    println!(
        "{tried} bad serialized states refused ({} bytes in a good one)",
        good.len()
    );
}

#[test]
fn instance_name_full_of_percent_signs_is_logged_verbatim() {
    let log = Log::new();
    let name = "%s%n%d%%%x%s";
    let c = log.instantiate(name);
    assert!(!c.is_null());
    assert_eq!(do_step(c, 0.0, 0.1), fmi2Error);
    let m = log.take().pop().expect("a message");
    assert_eq!(m.instance, name);
    assert_eq!(m.format, "%s");
    assert!(m.text.contains("fmi2DoStep"));
    free(c);
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_callbacks() {
    let log = Log::new();
    let cb = log.callbacks();
    let name = CString::new("x").unwrap();
    let good = CString::new(guid()).unwrap();
    // SAFETY: valid strings and callbacks, or NULL where the test says so.
    unsafe {
        let c = ffi::instantiate::<L>(
            name.as_ptr(),
            fmi2CoSimulation,
            c"{wrong}".as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.last().contains("does not match"), "{}", log.last());
        let c = ffi::instantiate::<L>(name.as_ptr(), 7, good.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(log.last().contains("fmuType 7"), "{}", log.last());
        let c = ffi::instantiate::<L>(
            name.as_ptr(),
            fmi2CoSimulation,
            std::ptr::null(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.last().contains("fmuGUID is NULL"));
        let c = ffi::instantiate::<L>(
            std::ptr::null(),
            fmi2CoSimulation,
            good.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.last().contains("instanceName is NULL"));
        let c = ffi::instantiate::<L>(
            name.as_ptr(),
            fmi2CoSimulation,
            good.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(c.is_null());
        let mut no_logger = cb;
        no_logger.logger = None;
        let c = ffi::instantiate::<L>(
            name.as_ptr(),
            fmi2CoSimulation,
            good.as_ptr(),
            std::ptr::null(),
            &no_logger,
            0,
            0,
        );
        assert!(c.is_null());
        // The component environment comes back with every message (the log saw them).
        let c = ffi::instantiate::<L>(
            name.as_ptr(),
            fmi2CoSimulation,
            good.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            1,
        );
        assert!(!c.is_null());
        assert_eq!(setup(c, None), fmi2OK);
        assert!(log
            .take()
            .iter()
            .any(|m| m.category == "logCalls" && m.text.contains("fmi2SetupExperiment")));
        free(c);
    }
}

/// Needs the model to panic or go non-finite on demand: `--features fault-injection`.
/// A step the FMU discards leaves the state where the last step ended, also where that point
/// lies inside a solver step (its state made from the dense output only when needed): the
/// states read before the discarded step are read after it, as another instance that never
/// failed has them.
#[cfg(feature = "fault-injection")]
#[test]
fn a_discarded_step_leaves_the_state_of_the_last_point() {
    use shorad_launch::fmu::faults;
    // The states' value references, in the order of the state vector.
    let mut vrs = [0u32; 8];
    for (i, k) in shorad_launch::fmu::variables::STATE_OF.iter().enumerate() {
        if let Some(k) = k {
            vrs[*k] = i as u32;
        }
    }
    let read = |c: fmi2Component| {
        let mut out = [0.0; 8];
        // SAFETY: 8 references and 8 writable elements.
        let status = unsafe { ffi::get_real::<L>(c, vrs.as_ptr(), 8, out.as_mut_ptr()) };
        assert_eq!(status, fmi2OK);
        out
    };
    let log = Log::new();
    for end in [0.0123, 0.3, 1.7] {
        let (c, other) = (ready(&log, None), ready(&log, None));
        assert_eq!(do_step(c, 0.0, end), fmi2OK);
        assert_eq!(do_step(other, 0.0, end), fmi2OK);
        faults::inject(faults::NON_FINITE);
        assert_eq!(do_step(c, end, 0.25), fmi2Discard);
        let mut t = [0.0];
        // SAFETY: one writable element.
        let status =
            unsafe { ffi::get_real_status::<L>(c, fmi2LastSuccessfulTime, t.as_mut_ptr()) };
        assert_eq!((status, t[0]), (fmi2OK, end));
        assert_eq!(read(c), read(other), "after the discarded step from {end}");
        free(c);
        free(other);
    }
}

#[cfg(feature = "fault-injection")]
#[test]
fn panics_and_non_finite_states_are_caught() {
    use shorad_launch::fmu::faults;
    let log = Log::new();
    let c = ready(&log, None);
    faults::inject(faults::PANIC);
    let status = do_step(c, 0.0, 0.01);
    assert!(matches!(status, fmi2Error | fmi2Fatal));
    let text = log.last();
    assert!(
        text.contains("panic caught") && text.contains("injected fault"),
        "{text}"
    );
    assert_eq!(reset(c), fmi2OK);
    setup(c, None);
    enter_init(c);
    exit_init(c);
    assert_eq!(do_step(c, 0.0, 0.02), fmi2OK);
    faults::inject(faults::NON_FINITE);
    assert_eq!(do_step(c, 0.02, 0.01), fmi2Discard);
    assert!(log.last().contains("non-finite"), "{}", log.last());
    let mut t = [0.0];
    // SAFETY: one writable element.
    let status = unsafe { ffi::get_real_status::<L>(c, fmi2LastSuccessfulTime, t.as_mut_ptr()) };
    assert_eq!(status, fmi2OK);
    assert_eq!(t[0], 0.02);
    assert_eq!(do_step(c, 0.02, 0.01), fmi2Error, "no step in stepFailed");
    assert_eq!(reset(c), fmi2OK);
    free(c);
}

/// A Get of many references gives each value exactly as a Get of that reference alone, in
/// any order and with repeats (the many-reference read takes them four at a time and makes
/// each part of the point where a chunk first needs it; a Get of one goes one at a time), and
/// so does a Get of references read before (from the read's plan: two lists read first at
/// every point, after a ground input is set, then two others, one of them differing from a
/// planned list in one place; lists in table order, whose plans copy runs of consecutive
/// references as blocks, and lists of too many runs for that, read again from their plans).
/// A reference that is no Float64 variable, anywhere in the list (inside a chunk of four, in
/// the tail, past the table, past any power of two), is refused with its number, also just
/// after a read of a list of the same length.
#[test]
fn a_get_of_many_references_gives_what_each_alone_gives() {
    use shorad_launch::fmu::variables::{Access, VARIABLES};
    let reals: Vec<u32> = (0..VARIABLES.len() as u32)
        .filter(|&i| !matches!(VARIABLES[i as usize].access, Access::Integer(_)))
        .collect();
    let integer = (0..VARIABLES.len() as u32)
        .find(|&i| matches!(VARIABLES[i as usize].access, Access::Integer(_)))
        .expect("an Int32 output");
    let log = Log::new();
    let (many, alone) = (ready(&log, Some(3.0)), ready(&log, Some(3.0)));
    let mut seed = 7u64;
    let mut next = move |n: usize| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) as usize % n
    };
    let mut t = 0.0;
    for k in 0..40 {
        let h = [0.007, 0.0005, 0.031][k % 3];
        assert_eq!(do_step(many, t, h), fmi2OK);
        assert_eq!(do_step(alone, t, h), fmi2OK);
        t += h;
        // Every Float64 variable at least once, shuffled, then repeats, of a length that
        // leaves a tail after the chunks of four half of the time.
        let mut vrs = reals.clone();
        for i in (1..vrs.len()).rev() {
            vrs.swap(i, next(i + 1));
        }
        for _ in 0..(k % 7) {
            vrs.push(reals[next(reals.len())]);
        }
        // A ground input set at most points (the parameters' and inputs' part of the
        // point, made again by the plans).
        let y1 = [vr("ground.y1")];
        let ground = [1e-4 * (k % 5) as f64];
        assert_eq!(set_real(many, &y1, &ground), fmi2OK);
        assert_eq!(set_real(alone, &y1, &ground), fmi2OK);
        let mut one_by_one = std::collections::HashMap::new();
        for vr in &reals {
            let mut one = [0.0];
            assert_eq!(get_real(alone, &[*vr], &mut one), fmi2OK);
            one_by_one.insert(*vr, one[0].to_bits());
        }
        let backwards: Vec<u32> = reals.iter().rev().copied().collect();
        let evens: Vec<u32> = reals.iter().step_by(2).copied().collect();
        let mut near = backwards.clone();
        let (place, other) = (k % near.len(), reals[next(reals.len())]);
        near[place] = other;
        // Ascending (a master's order: a plan copies its runs of consecutive references as
        // blocks), and with gaps that leave more runs than a plan copies as blocks.
        let ascending = reals.clone();
        let gapped: Vec<u32> = reals.iter().copied().filter(|vr| vr % 7 != 3).collect();
        let (one, other) = ([&evens, &backwards], [&ascending, &gapped]);
        let (last, now) = if k % 2 == 0 {
            (one, other)
        } else {
            (other, one)
        };
        // The first two from the plans of the last point's last two reads (made at this
        // new point by the plan's parts), the next two not, the other pair twice (the
        // second time from the plans), and the first two again, each making a plan.
        let lists = [
            last[0], last[1], &vrs, &near, now[0], now[1], now[0], now[1], last[0], last[1],
        ];
        for (j, list) in lists.iter().enumerate() {
            let mut got = vec![0.0; list.len()];
            assert_eq!(get_real(many, list, &mut got), fmi2OK);
            for (vr, v) in list.iter().zip(&got) {
                assert_eq!(
                    v.to_bits(),
                    one_by_one[vr],
                    "value reference {vr}, list {j}, t = {t}"
                );
            }
        }
    }
    for bad in [integer, VARIABLES.len() as u32, 127, 128, 4096, u32::MAX] {
        for at in [0, 3, 5, 9, 10] {
            // Just after a read of the good list of the same length (which makes a plan).
            let mut vrs = reals[..11].to_vec();
            let mut got = vec![0.0; vrs.len()];
            assert_eq!(get_real(many, &vrs, &mut got), fmi2OK);
            vrs[at] = bad;
            refused(
                &log,
                many,
                get_real(many, &vrs, &mut got),
                &[&format!("value reference {bad}")],
            );
        }
    }
    free(many);
    free(alone);
}

/// The outputs that hold still once the missile has left (its exit values, the frozen motor,
/// the phase), kept from one point to the next after the exit, are at every point those of
/// an evaluation with nothing kept (the same point deserialized into another instance, whose
/// reads make every part afresh), bit for bit (the summary outputs, made there from other
/// stretches, to rounding); an FMU state set back into the tube, and a
/// reset, give the values of the tube again (its thrust, its phase), and the steps after
/// them those of the first pass.
#[test]
fn outputs_held_after_the_exit_are_those_of_a_fresh_evaluation_and_made_again_when_set_back() {
    use shorad_launch::fmu::variables::{Access, VARIABLES};
    let reals: Vec<u32> = (0..VARIABLES.len() as u32)
        .filter(|&i| !matches!(VARIABLES[i as usize].access, Access::Integer(_)))
        .collect();
    let phase = [vr("missile.phase")];
    let read = |c: fmi2Component| {
        let mut v = vec![0.0; reals.len()];
        assert_eq!(get_real(c, &reals, &mut v), fmi2OK);
        let mut p = [0];
        assert_eq!(get_integer(c, &phase, &mut p), fmi2OK);
        (v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>(), p[0])
    };
    let log = Log::new();
    let (a, fresh) = (ready(&log, Some(1.0)), ready(&log, Some(1.0)));
    let (h, tube, steps) = (1e-3, 20, 150);
    let mut first = Vec::new();
    let mut saved = None;
    for k in 1..=steps {
        assert_eq!(do_step(a, (k - 1) as f64 * h, h), fmi2OK);
        let got = read(a);
        // The same point, nothing kept: deserialized into the other instance.
        let (status, s) = deserialize(fresh, &serialize(a));
        assert_eq!(status, fmi2OK);
        assert_eq!(set_state(fresh, s), fmi2OK);
        assert_eq!(free_state(fresh, s), fmi2OK);
        let other = read(fresh);
        assert_eq!(other.1, got.1, "phase, t = {} s", k as f64 * h);
        for (i, (x, y)) in got.0.iter().zip(&other.0).enumerate() {
            let (x, y) = (f64::from_bits(*x), f64::from_bits(*y));
            let var = &VARIABLES[reals[i] as usize];
            // The summary outputs agree to rounding only, whichever points read them
            // (tests/summary_reads.rs); every other value to the bit.
            let close = match var.access {
                Access::Summary(..) => (x - y).abs() <= 1e-9 * (1.0 + y.abs()),
                _ => x.to_bits() == y.to_bits(),
            };
            assert!(
                close,
                "{} = {x} vs {y} afresh, t = {} s",
                var.name,
                k as f64 * h
            );
        }
        if k == tube {
            saved = Some(get_state(a));
        }
        first.push(got);
    }
    let value = |at: &(Vec<u64>, i32), name: &str| {
        let i = reals.iter().position(|&v| v == vr(name)).expect(name);
        f64::from_bits(at.0[i])
    };
    let (in_tube, left) = (&first[tube - 1], &first[steps - 1]);
    // In the tube the missile accelerates and burns, and has not left; after the exit its
    // rate is frozen, its mass is that at the exit, and the exit time is about 0.05 s.
    assert_eq!(
        (in_tube.1, left.1),
        (1, 2),
        "in the tube at {tube} ms, left at {steps} ms"
    );
    assert!(value(in_tube, "der(missile.v)") > 0.0 && value(left, "der(missile.v)") == 0.0);
    assert!(value(in_tube, "missile.m") > value(left, "missile.m"));
    assert!(value(in_tube, "missile.tExit") == 0.0);
    assert!((value(left, "missile.tExit") - 0.05).abs() < 1e-3);
    // Set back into the tube, then on past the exit again.
    let saved = saved.expect("saved in the tube");
    assert_eq!(set_state(a, saved), fmi2OK);
    assert_eq!(read(a), first[tube - 1], "set back to {tube} ms");
    for k in tube + 1..=steps {
        assert_eq!(do_step(a, (k - 1) as f64 * h, h), fmi2OK);
        assert_eq!(
            read(a),
            first[k - 1],
            "after the set-back, t = {} s",
            k as f64 * h
        );
    }
    assert_eq!(free_state(a, saved), fmi2OK);
    // A reset after the exit: the launch again from the start.
    assert_eq!(reset(a), fmi2OK);
    assert_eq!(setup(a, Some(1.0)), fmi2OK);
    assert_eq!(enter_init(a), fmi2OK);
    assert_eq!(exit_init(a), fmi2OK);
    for k in 1..=tube {
        assert_eq!(do_step(a, (k - 1) as f64 * h, h), fmi2OK);
        assert_eq!(
            read(a),
            first[k - 1],
            "after the reset, t = {} s",
            k as f64 * h
        );
    }
    free(a);
    free(fresh);
}

/// No read returns fmi2OK with a value that is not finite, and a read is refused only for
/// its own values: in Model Exchange a time set far past the time events the importer has
/// not handled keeps the thrust law's piece of before, whose motor outputs there are not
/// finite; a Get of every Real output, the first time and again by its plan, and a Get of
/// one motor output alone are discarded, naming a variable; a Get of the states alone at
/// the same point gives them.
#[test]
fn a_read_of_values_that_are_not_finite_is_discarded_and_names_one() {
    let f = fmi2();
    let log = Log::new();
    let c = instance_in(f, &log, Iface::ModelExchange, S::ContinuousTimeMode);
    let names: Vec<&str> = shorad_launch::fmu::variables::real_outputs()
        .map(|(_, v)| v.name)
        .collect();
    let all: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let states: Vec<u32> = shorad_launch::fmu::variables::STATES
        .iter()
        .map(|(n, _)| vr(n))
        .collect();
    let mut x = [0.0; 8];
    // SAFETY: c is live; x holds the 8 states, out the values asked for (every call below).
    unsafe {
        assert_eq!((f.get_continuous_states)(c, x.as_mut_ptr(), 8), fmi2OK);
        let s = (f.set_time)(c, T_FAR);
        assert_eq!(s, fmi2OK, "{}", log.last());
        for pass in ["first read", "read by plan"] {
            let mut out = vec![0.0; all.len()];
            let s = (f.get_real)(c, all.as_ptr(), all.len(), out.as_mut_ptr());
            let msg = log.last();
            assert_eq!(s, fmi2Discard, "{pass}: all Real outputs: {out:?} {msg}");
            assert!(
                msg.contains("is not finite") && names.iter().any(|n| msg.contains(n)),
                "{pass}: {msg}"
            );
        }
        let mut got = [0.0; 8];
        let s = (f.get_real)(c, states.as_ptr(), 8, got.as_mut_ptr());
        assert_eq!(s, fmi2OK, "the states alone: {}", log.last());
        assert!(got.iter().zip(&x).all(|(g, x)| g == x), "{got:?}");
    }
    free(c);
}

const T_FAR: f64 = 1e4;
