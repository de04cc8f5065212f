//! What a model must provide to be served through the FMI 2.0 Co-Simulation API.

use std::fmt;

use model_description::{Causality, Initial, Variability};

/// The FMI type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarKind {
    Real,
    Integer,
    Boolean,
    String,
}

/// What the layer needs to know of a variable to apply the rules of the standard.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VarInfo {
    pub name: &'static str,
    pub kind: VarKind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
}

/// The experiment set up by fmi2SetupExperiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub tolerance: Option<f64>,
    pub start: f64,
    pub stop: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Self {
            tolerance: None,
            start: 0.0,
            stop: None,
        }
    }
}

/// Why a step did not reach its end.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The step stopped early at `reached` (fmi2Discard; the slave enters stepFailed and
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime) gives `reached`).
    Discard { reached: f64, reason: String },
    /// The instance cannot go on (fmi2Error).
    Error(String),
}

impl From<String> for StepError {
    fn from(s: String) -> Self {
        StepError::Error(s)
    }
}

/// What fmi2NewDiscreteStates reports (Model Exchange).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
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

/// A Co-Simulation model. The layer checks states, value references, types, causality and
/// variability, NaN and array pointers before any of these is called.
pub trait Model: Clone + 'static {
    const MODEL_IDENTIFIER: &'static str;
    /// The GUID of the model description this binary implements.
    fn guid() -> &'static str;
    /// The variable with value reference `vr`, if any.
    fn variable(vr: u32) -> Option<VarInfo>;
    /// A new instance with every start value.
    fn new() -> Self;

    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    /// Called with a finite value, allowed by the variable's causality in the current state.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_integer(&mut self, vr: u32) -> Result<i32, String>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        Err(format!("no Boolean variable has value reference {vr}"))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), String> {
        Err(format!("no Boolean variable has value reference {vr}"))
    }

    /// Leaves initialization mode: validates the parameters and prepares the integration.
    /// (Model Exchange then drives the model through the functions below; Co-Simulation
    /// through `do_step`.)
    fn exit_initialization(&mut self, experiment: &Experiment) -> Result<(), String>;
    /// Integrates from `from` (where the last step ended) to exactly `to`.
    fn do_step(&mut self, from: f64, to: f64, log: &dyn EventLog) -> Result<(), StepError>;

    /// Model Exchange: the numbers of continuous states and event indicators.
    const STATES: usize;
    const EVENT_INDICATORS: usize;
    /// Whether the model provides Model Exchange.
    const MODEL_EXCHANGE: bool;
    fn set_time(&mut self, t: f64) -> Result<(), String>;
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String>;
    /// Called with finite values only.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String>;
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String>;
    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), String>;
    fn nominals(&self, x: &mut [f64]);
    /// The event iteration of fmi2NewDiscreteStates at the current time.
    fn update_discrete_states(&mut self, log: &dyn EventLog) -> Result<EventInfo, String>;
    /// fmi2GetDirectionalDerivative: dv_unknown = J dv_known, J = ∂unknowns/∂knowns.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String>;

    /// The model's whole state as bytes, by value.
    fn serialize(&self) -> Vec<u8>;
    /// The inverse of `serialize`; rejects bytes it did not write.
    fn deserialize(bytes: &[u8]) -> Result<Self, String>;
}
