//! What a model provides to be served through FMI, in the terms of no FMI version: its
//! variable table, values by reference, a step to a time that may stop at an event, the
//! event update, and the continuous-time view of Model Exchange. The FMI 2.0 and FMI 3.0
//! layers (`fmi2`, `fmi3`) each adapt this one interface to their C API.

use std::fmt;

use crate::state::Interface;
use crate::variable::{VarKind, Variable};

/// The experiment set up by the importer (fmi2SetupExperiment, fmi3EnterInitializationMode).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub tolerance: Option<f64>,
    pub start: f64,
    pub stop: Option<f64>,
    /// The interface the instance runs under (set by the instance as initialization ends: a
    /// model may prepare only what that interface uses).
    pub interface: Interface,
    /// The latest end a step may have: the stop time with a relative slack of 1e-12 (+inf
    /// without one), made once here for the check of every step.
    pub(crate) stop_limit: f64,
}

impl Experiment {
    pub fn new(tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Self {
        let stop_limit = stop.map_or(f64::INFINITY, |s| s + 1e-12 * s.abs().max(1.0));
        Self {
            tolerance,
            start,
            stop,
            interface: Interface::CoSimulation,
            stop_limit,
        }
    }
}

impl Default for Experiment {
    fn default() -> Self {
        Self::new(None, 0.0, None)
    }
}

/// A failed call, with the status it returns (the same in FMI 2.0 §2.1.3 and FMI 3.0 §2.2.3).
#[derive(Clone, Debug, PartialEq)]
pub enum FmiError {
    /// Discard: the call's result cannot be had now (for example a non-finite derivative at
    /// a trial state); the instance stays usable and the importer may retry.
    Discard(String),
    /// Error: the call failed; the instance enters the error state.
    Error(String),
    /// Fatal: the instance cannot be used any more.
    Fatal(String),
}

impl FmiError {
    pub fn message(&self) -> &str {
        match self {
            FmiError::Discard(m) | FmiError::Error(m) | FmiError::Fatal(m) => m,
        }
    }
}

impl From<String> for FmiError {
    fn from(s: String) -> Self {
        FmiError::Error(s)
    }
}

impl From<&str> for FmiError {
    fn from(s: &str) -> Self {
        FmiError::Error(s.to_string())
    }
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

/// What the model's calls return.
pub type FmiResult<T> = Result<T, FmiError>;

/// Why a step did not reach its end.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The step stopped early at `reached` (Discard: the importer may go back to a saved
    /// state or end; the last successful time is `reached`).
    Discard { reached: f64, reason: String },
    /// The instance cannot go on (Error).
    Error(String),
}

impl From<String> for StepError {
    fn from(s: String) -> Self {
        StepError::Error(s)
    }
}

impl From<FmiError> for StepError {
    fn from(e: FmiError) -> Self {
        StepError::Error(e.message().to_string())
    }
}

/// How a step meets the model's events on its way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtEvents {
    /// Handle every event inside the step and go on (FMI 2.0; FMI 3.0 without early return).
    GoThrough,
    /// Stop at the first event, before it is handled: the state is the left limit there,
    /// and the event is handled by the next `update_discrete_states` (or, if the importer
    /// skips that, at the start of the next step).
    Stop,
}

/// Where a step ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepEnd {
    /// At the requested time.
    Reached,
    /// Early, at an event due at `time` and not yet handled (only with [`AtEvents::Stop`]).
    Event { time: f64 },
    /// Early, at `time`, because the importer asked for it at an intermediate update.
    Requested { time: f64 },
}

/// Called by a step after every internal (accepted) step of the model's integrator with the
/// time reached; may ask the step to return early at a time not before the step's start
/// (FMI 3.0's intermediate update with early return).
pub trait IntermediateUpdate {
    fn internal_step(&mut self, time: f64) -> Option<f64>;
}

/// No intermediate updates.
pub struct NoUpdates;

impl IntermediateUpdate for NoUpdates {
    fn internal_step(&mut self, _time: f64) -> Option<f64> {
        None
    }
}

/// What the event update reports (fmi2NewDiscreteStates, fmi3UpdateDiscreteStates).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// Where a model reports what happened during a step (category logEvents). The message is
/// only formatted when the category is enabled.
pub trait EventLog {
    fn event(&self, message: fmt::Arguments<'_>);
}

/// What the model description says of the model besides its variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelInfo {
    /// The modelIdentifier: the name of the binary and the prefix of nothing (the functions
    /// are exported under their standard names).
    pub identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub license: &'static str,
    pub generation_tool: &'static str,
    /// startTime, stopTime, tolerance, stepSize of the DefaultExperiment.
    pub default_experiment: (f64, f64, f64, f64),
    /// Whether the model provides Model Exchange besides Co-Simulation.
    pub model_exchange: bool,
    /// The event indicators (name, description), in the order of GetEventIndicators. FMI 3.0
    /// declares each as a variable, after the table and time.
    pub event_indicators: &'static [(&'static str, &'static str)],
}

impl ModelInfo {
    /// A model of `identifier` with Model Exchange, no events, and the other attributes
    /// plain; change fields with struct update syntax.
    pub const fn new(
        identifier: &'static str,
        description: &'static str,
        default_experiment: (f64, f64, f64, f64),
    ) -> Self {
        Self {
            identifier,
            description,
            author: "",
            version: "0.1.0",
            license: "",
            generation_tool: "fmi",
            default_experiment,
            model_exchange: true,
            event_indicators: &[],
        }
    }
}

/// A model's state as little-endian numbers (for `serialize`).
pub fn to_bytes(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// The N finite numbers `to_bytes` wrote, or why the bytes are not that.
pub fn from_bytes<const N: usize>(bytes: &[u8]) -> Result<[f64; N], String> {
    if bytes.len() != 8 * N {
        return Err(format!(
            "{} bytes, not the {} of {N} numbers",
            bytes.len(),
            8 * N
        ));
    }
    let mut out = [0.0; N];
    for (o, c) in out.iter_mut().zip(bytes.chunks_exact(8)) {
        *o = f64::from_le_bytes(c.try_into().map_err(|_| "a number of 8 bytes")?);
        if !o.is_finite() {
            return Err(format!("{o} is not finite"));
        }
    }
    Ok(out)
}

/// A model. The layers check states, value references, types, causality and variability,
/// declared ranges, NaN and array pointers before any of these is called.
pub trait Model: Clone + 'static {
    /// How the model reaches a variable's value (the last column of its table).
    type Access: Copy + 'static;
    const INFO: ModelInfo;
    /// The variable table: the value reference of a variable is its position.
    fn variables() -> &'static [Variable<Self::Access>];
    /// The continuous states, in the order of the state vector, with their nominals. Each is
    /// a variable of the table, and one variable of the table is its derivative.
    fn states() -> &'static [(&'static str, f64)];
    /// The GUID (FMI 2.0) and instantiation token (FMI 3.0): a hash of the table
    /// ([`crate::token`]).
    fn token() -> &'static str;
    /// The description of variable `vr` in the model description (by default its table's).
    fn describe(vr: u32) -> String {
        Self::variables()
            .get(vr as usize)
            .map_or_else(String::new, |v| v.description.to_string())
    }

    /// A new instance with every start value.
    fn new() -> Self;

    fn get_float64(&mut self, vr: u32) -> FmiResult<f64>;
    /// Whether `get_float64s` itself refuses, with Discard, every call that would give a
    /// value that is not finite, so that the layer does not check the values again (a model
    /// that makes its outputs in parts can check each part once, where it is made). By
    /// default not: the layer checks every value a read gives.
    const CHECKS_READS: bool = false;
    /// The values of several variables at once, the references not yet checked: the model
    /// refuses (with an error of its own) a call with any reference that is not one of its
    /// Float64 variables, and the layer then names the first such reference and what it is.
    /// A model that makes what its outputs need in parts can make each part once here, and
    /// check each reference in the same pass. By default, each reference is checked against
    /// the table and read with `get_float64`.
    fn get_float64s(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult<()> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match Self::variables().get(*vr as usize) {
                Some(v) if v.kind == VarKind::Float64 => *out = self.get_float64(*vr)?,
                _ => return Err(format!("value reference {vr} is not a Float64").into()),
            }
        }
        Ok(())
    }
    /// Called with a finite value inside the variable's declared range, allowed by its
    /// causality and variability in the current state.
    fn set_float64(&mut self, vr: u32, value: f64) -> FmiResult<()>;
    fn get_int32(&mut self, vr: u32) -> FmiResult<i32> {
        Err(format!("no Int32 variable has value reference {vr}").into())
    }
    fn set_int32(&mut self, vr: u32, _value: i32) -> FmiResult<()> {
        Err(format!("no Int32 variable has value reference {vr}").into())
    }
    fn get_boolean(&mut self, vr: u32) -> FmiResult<bool> {
        Err(format!("no Boolean variable has value reference {vr}").into())
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> FmiResult<()> {
        Err(format!("no Boolean variable has value reference {vr}").into())
    }

    /// Leaves initialization mode: validates the parameters and prepares the integration.
    fn exit_initialization(&mut self, experiment: &Experiment) -> FmiResult<()>;
    /// Integrates from where the last step ended to `to` (Co-Simulation), meeting events as
    /// `at_events` says and reporting internal steps to `updates`.
    fn step(
        &mut self,
        to: f64,
        at_events: AtEvents,
        updates: &mut dyn IntermediateUpdate,
        log: &dyn EventLog,
    ) -> Result<StepEnd, StepError>;

    /// Model Exchange: the importer's integrator sets time and states.
    fn set_time(&mut self, t: f64) -> FmiResult<()>;
    fn continuous_states(&mut self, x: &mut [f64]) -> FmiResult<()>;
    /// Called with finite values only.
    fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult<()>;
    fn derivatives(&mut self, dx: &mut [f64]) -> FmiResult<()>;
    /// The event indicators now (by default none: a model without events).
    fn event_indicators(&mut self, _z: &mut [f64]) -> FmiResult<()> {
        Ok(())
    }
    /// The event iteration at the current time: handles the events due now (by default
    /// there are none).
    /// Model Exchange: the importer has completed an integrator step at the time and state it
    /// set last (the model descriptions ask for the call if `NEEDS_COMPLETED_INTEGRATOR_STEP`).
    fn completed_integrator_step(&mut self) -> FmiResult<()> {
        Ok(())
    }
    /// Whether the model wants to be told of completed integrator steps.
    const NEEDS_COMPLETED_INTEGRATOR_STEP: bool = false;
    fn update_discrete_states(&mut self, _log: &dyn EventLog) -> FmiResult<EventUpdate> {
        Ok(EventUpdate::default())
    }
    /// dv_unknown = J dv_known, J = ∂unknowns/∂knowns; linear in dv_known (the adjoint
    /// derivatives are built from it column by column).
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> FmiResult<()>;

    /// The model's whole state as bytes, by value.
    fn serialize(&self) -> FmiResult<Vec<u8>>;
    /// The inverse of `serialize`. The bytes are input: every field is checked, and a state
    /// that the model could not have reached itself is refused with the reason.
    fn deserialize(bytes: &[u8]) -> FmiResult<Self>;
    /// The time the model stands at once initialized (None before), which an FMU state's
    /// header must agree with.
    fn time(&self) -> Option<f64>;
    /// Called on the instance before it is copied into an FMU state: a model that defers
    /// work its outputs will need does it here, once, so that the instance and its copy both
    /// have it (else every copy would do it again). By default nothing.
    fn before_snapshot(&mut self) {}
}
