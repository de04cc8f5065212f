//! FMI 3.0 steps and events: Event Mode and Step Mode, the event update, Model Exchange's
//! integrator step and counts, and Co-Simulation's fmi3DoStep with event mode, early return
//! and the intermediate update.
//!
//! # Safety
//! Each function takes the arguments of the FMI 3.0 function of the same name, under the
//! caller contract of [`crate::cabi`].
#![allow(clippy::missing_safety_doc)] // the module's # Safety section covers every function

use super::ffi::{ok, with};
use super::machine;
use super::types::*;
use crate::cabi::out;
use crate::instance::Events;
use crate::model::{AtEvents, IntermediateUpdate, Model, NoUpdates, StepEnd, StepError};
use crate::state::{Call, Interface, State};

use fmi3Status::*;

/// The importer's intermediateUpdate, called after every internal step of a step. It allows
/// neither Get nor Set (no variable has intermediateUpdate = true); with early return
/// allowed, the importer may ask for it. An earlyReturnRequested that is not an fmi3Boolean
/// counts as no request.
pub(crate) struct Intermediate {
    pub(crate) update: unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
    pub(crate) env: fmi3InstanceEnvironment,
    pub(crate) can_return_early: bool,
}

impl IntermediateUpdate for Intermediate {
    fn internal_step(&mut self, time: f64) -> Option<f64> {
        let (mut requested, mut at): (fmi3Boolean, f64) = (fmi3False, time);
        // SAFETY: by the FMI contract the callback may be called with its environment
        // during fmi3DoStep of the instance that owns it; the two out-pointers are to locals
        // that outlive the call. A call back into the instance from inside is refused by
        // the instance's guard.
        unsafe {
            (self.update)(
                self.env,
                time,
                fmi3False,
                fmi3False,
                fmi3True,
                self.can_return_early as fmi3Boolean,
                &mut requested,
                &mut at,
            )
        };
        (self.can_return_early && requested == fmi3True).then_some(at)
    }
}

/// fmi3EnterEventMode: from Continuous-Time Mode (ME), or from Step Mode if the instance was
/// made with eventModeUsed (CS).
pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe {
        with::<M>(c, &machine::ENTER_EVENT_MODE, |inst| {
            if inst.interface == Interface::CoSimulation && !inst.options.event_mode_used {
                return Err("the instance was made with eventModeUsed = fmi3False".into());
            }
            ok(inst.enter_event_mode())
        })
    }
}

pub unsafe fn enter_step_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded FMI contract for c.
    unsafe {
        with::<M>(c, &machine::ENTER_STEP_MODE, |inst| {
            inst.state = State::StepMode;
            Ok(fmi3OK)
        })
    }
}

pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    need_update: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_defined: *mut fmi3Boolean,
    next_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded FMI contract for c and the six out-pointers.
    unsafe {
        with::<M>(c, &machine::UPDATE_DISCRETE_STATES, |inst| {
            let slots = (
                out(need_update, "discreteStatesNeedUpdate")?,
                out(terminate, "terminateSimulation")?,
                out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
                out(values_changed, "valuesOfContinuousStatesChanged")?,
                out(next_defined, "nextEventTimeDefined")?,
                out(next_time, "nextEventTime")?,
            );
            let e = inst.update_discrete_states()?;
            // Co-Simulation handles the time events (thrust breakpoints) inside its steps.
            let next = e
                .next_event_time
                .filter(|_| inst.interface == Interface::ModelExchange);
            *slots.0 = e.discrete_states_need_update as fmi3Boolean;
            *slots.1 = e.terminate_simulation as fmi3Boolean;
            *slots.2 = e.nominals_changed as fmi3Boolean;
            *slots.3 = e.values_changed as fmi3Boolean;
            *slots.4 = next.is_some() as fmi3Boolean;
            *slots.5 = next.unwrap_or(0.0);
            Ok(fmi3OK)
        })
    }
}

/// fmi3DoStep. Without event mode and early return, the same step as FMI 2.0's. With
/// eventModeUsed it stops at the first event on the way, before handling it, and asks for
/// Event Mode (eventHandlingNeeded); with earlyReturnAllowed only, it stops there, handles
/// the event itself and returns early. The intermediate update is told of every internal
/// step and, with early return allowed, may ask to return early.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded FMI contract for c and the four out-pointers.
    unsafe {
        with::<M>(c, &machine::DO_STEP, |inst| {
            flag(no_set_prior, "noSetFMUStatePriorToCurrentPoint")?;
            let slots = (
                out(event_handling_needed, "eventHandlingNeeded")?,
                out(terminate, "terminateSimulation")?,
                out(early_return, "earlyReturn")?,
                out(last_successful_time, "lastSuccessfulTime")?,
            );
            let end = inst.step_end(t, h)?;
            let options = &inst.options;
            let at_events = if options.event_mode_used || options.early_return_allowed {
                AtEvents::Stop
            } else {
                AtEvents::GoThrough
            };
            let mut updates = inst.options.intermediate.take();
            let mut none = NoUpdates;
            let events = Events(&inst.logger);
            let hook: &mut dyn IntermediateUpdate = match updates.as_deref_mut() {
                Some(u) => u,
                None => &mut none,
            };
            let result = inst.model.step(end, at_events, hook, &events);
            inst.options.intermediate = updates;
            *slots.0 = fmi3False;
            *slots.1 = fmi3False;
            *slots.2 = fmi3False;
            *slots.3 = inst.time;
            let reached = match result {
                Ok(StepEnd::Reached) => end,
                Ok(StepEnd::Event { time }) => {
                    if inst.options.event_mode_used {
                        *slots.0 = fmi3True;
                    } else {
                        let events = Events(&inst.logger);
                        inst.model.update_discrete_states(&events)?;
                    }
                    time
                }
                Ok(StepEnd::Requested { time }) => time,
                Err(StepError::Discard { reached, reason }) => {
                    inst.time = reached;
                    *slots.3 = reached;
                    inst.log_discarded_step(&machine::DO_STEP, t, end, reached, &reason);
                    return Ok(fmi3Discard);
                }
                Err(StepError::Error(e)) => {
                    return Err(format!("step from {t} to {end} failed: {e}").into())
                }
            };
            inst.time = reached;
            *slots.2 = (reached < end) as fmi3Boolean;
            *slots.3 = reached;
            Ok(fmi3OK)
        })
    }
}

/// fmi3CompletedIntegratorStep: every event is a state or time event, none a step event.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    no_set_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: forwarded FMI contract for c and the two out-pointers.
    unsafe {
        with::<M>(c, &machine::COMPLETED_INTEGRATOR_STEP, |inst| {
            flag(no_set_prior, "noSetFMUStatePriorToCurrentPoint")?;
            inst.completed_integrator_step()?;
            let e = out(enter_event_mode, "enterEventMode")?;
            let t = out(terminate, "terminateSimulation")?;
            *e = fmi3False;
            *t = fmi3False;
            Ok(fmi3OK)
        })
    }
}

/// fmi3GetNumberOfEventIndicators / fmi3GetNumberOfContinuousStates.
pub unsafe fn get_count<M: Model>(c: fmi3Instance, call: &Call, n: *mut usize) -> fmi3Status {
    // SAFETY: forwarded FMI contract for c and n.
    unsafe {
        with::<M>(c, call, |_| {
            *out(n, "n")? = if call.name == machine::GET_NUMBER_OF_EVENT_INDICATORS.name {
                M::INFO.event_indicators.len()
            } else {
                M::states().len()
            };
            Ok(fmi3OK)
        })
    }
}
