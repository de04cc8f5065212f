//! Model Exchange and directional derivatives through the C API.
//!
//! # Safety
//! As for every entry point of [`super::ffi`]: the arguments of the FMI 2.0 function of the
//! same name, under its contract.
#![allow(clippy::missing_safety_doc)] // the module's # Safety section covers every function

use super::ffi::{flag, ok, with};
use super::machine;
use super::types::*;
use crate::cabi::out;
use crate::entry;
use crate::instance::Instance;
use crate::model::Model;

use fmi2Status::*;

pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let call = &machine::GET_DIRECTIONAL_DERIVATIVE;
    // SAFETY: forwarded FMI contract for c and the four arrays with their lengths (the seed
    // has one entry per known, the result one per unknown).
    unsafe {
        entry::derivatives::<M, fmi2Status>(
            c, call, unknown, n_unknown, known, n_known, dv_known, n_known, dv_unknown, n_unknown,
            false,
        )
    }
}

macro_rules! me_simple {
    ($($fn:ident, $call:ident, $method:ident;)*) => {$(
        pub unsafe fn $fn<M: Model>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c.
            unsafe { with::<M>(c, &machine::$call, |inst| ok(inst.$method())) }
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
        with::<M>(c, &machine::NEW_DISCRETE_STATES, |inst| {
            let slot = out(info, "fmi2eventInfo")?;
            let e = inst.update_discrete_states()?;
            *slot = fmi2EventInfo {
                newDiscreteStatesNeeded: e.discrete_states_need_update as fmi2Boolean,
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
    no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded FMI contract for c and the two flags.
    unsafe {
        with::<M>(c, &machine::COMPLETED_INTEGRATOR_STEP, |inst| {
            flag(no_set_prior, "noSetFMUStatePriorToCurrentPoint")?;
            inst.completed_integrator_step()?;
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
    unsafe { entry::set_time::<M, fmi2Status>(c, &machine::SET_TIME, t) }
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    n: usize,
) -> fmi2Status {
    let call = &machine::SET_CONTINUOUS_STATES;
    // SAFETY: forwarded FMI contract for c and the array of n states.
    unsafe { entry::set_continuous_states::<M, fmi2Status>(c, call, x, n) }
}

macro_rules! me_vector {
    ($($fn:ident, $call:ident, $method:ident, $what:literal;)*) => {$(
        pub unsafe fn $fn<M: Model>(c: fmi2Component, v: *mut fmi2Real, n: usize) -> fmi2Status {
            // SAFETY: forwarded FMI contract for c and the array of n values.
            unsafe { entry::vector::<M, fmi2Status>(c, &machine::$call, v, n, $what, Instance::$method) }
        }
    )*};
}

me_vector! {
    get_derivatives, GET_DERIVATIVES, derivatives, "derivatives";
    get_event_indicators, GET_EVENT_INDICATORS, event_indicators, "eventIndicators";
    get_continuous_states, GET_CONTINUOUS_STATES, continuous_states, "x";
    get_nominals_of_continuous_states, GET_NOMINALS_OF_CONTINUOUS_STATES, nominals, "x_nominal";
}
