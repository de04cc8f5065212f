//! The launch as an FMI model: the variable table, and the implementation of the generic
//! layers' version-neutral [`fmi::Model`], which the FMI 2.0 and FMI 3.0 shims export.

mod exchange;
mod reads;
pub mod variables;

use fmi::{
    AtEvents, EventLog, EventUpdate, Experiment, FmiError, FmiResult, Interface,
    IntermediateUpdate, ModelInfo, StepEnd, StepError,
};
use serde::{Deserialize, Serialize};

use crate::model::{Inputs, Params, Phase, RELATIONS};
use crate::simulation::{Advance, Checkpoint, Simulator};
use variables::{variable, Access, GUID, STATES, VARIABLES};

pub const MODEL_IDENTIFIER: &str = "ShoradLaunch";
/// Relative tolerance of the embedded solver when the experiment gives none.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The most whole steps whose stretches of the summary outputs an instance defers (until a
/// summary output is read; beyond them each is taken in as the solver leaves it): a default
/// 3 s launch takes 289 steps, and each kept step is half a kilobyte.
const DEFERRED_STEPS: usize = 512;

/// One FMU instance's model: parameters and inputs as set, and the simulation once
/// initialization has ended.
#[derive(Debug)]
pub struct Launcher {
    params: Params,
    inputs: Inputs,
    /// Boxed: most of an instance's size, and the instance is moved as it is made (each
    /// move a copy of all of it).
    sim: Option<Box<Simulator>>,
    /// The values of the current point, made in parts as Gets ask.
    point: reads::Point,
}

impl Clone for Launcher {
    fn clone(&self) -> Self {
        Self {
            params: self.params,
            inputs: self.inputs,
            sim: self.sim.clone(),
            point: self.point.clone(),
        }
    }
    /// Keeps this simulation's room for deferred steps (an FMU state set back into an
    /// instance, `Simulator::clone_from`).
    fn clone_from(&mut self, source: &Self) {
        self.params = source.params;
        self.inputs = source.inputs;
        self.sim.clone_from(&source.sim);
        self.point.clone_from(&source.point);
    }
}

/// The serialized form of a launcher: before initialization its settings, afterwards the
/// simulation's checkpoint (which holds them).
#[derive(Serialize, Deserialize)]
#[allow(clippy::large_enum_variant)] // built and read once per FMU state, never stored
enum Saved {
    Setup { params: Params, inputs: Inputs },
    Running(Checkpoint),
}

/// Settings as fmi2SetReal could have left them: every parameter inside its range (the
/// relations between them are checked when initialization ends), inputs inside theirs.
fn check_setup(params: &Params, inputs: &Inputs) -> Result<(), String> {
    params.check_ranges().map_err(|e| e.to_string())?;
    inputs.check()
}

impl Launcher {
    /// Applies `f` to the simulation now: the live one, or before the end of initialization
    /// one built from the parameters and inputs as set.
    fn with_current<R>(&self, f: impl FnOnce(&Simulator) -> R) -> Result<R, String> {
        match &self.sim {
            Some(sim) => Ok(f(sim)),
            None => Ok(f(&self.setup_simulator()?)),
        }
    }

    /// The simulation the parameters and inputs as set would start (before initialization
    /// ends: its static equilibrium).
    fn setup_simulator(&self) -> Result<Simulator, String> {
        let mut sim =
            Simulator::new(self.params, DEFAULT_TOLERANCE, 0.0).map_err(|e| e.to_string())?;
        sim.set_inputs(self.inputs);
        Ok(sim)
    }

    fn var(vr: u32) -> Result<&'static variables::Variable, String> {
        variable(vr).ok_or_else(|| format!("unknown value reference {vr}"))
    }
}

/// What the model descriptions say of the launcher besides its variables.
pub const INFO: ModelInfo = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    description: "First launch stage of a short-range air-defence missile from a stand (RBS-70 class): \
                  stand on two leg spring-dampers, sight/tube on a torsion hinge, variable-mass missile \
                  sliding along the tube under thrust",
    author: "ShoradLaunch developers",
    version: env!("CARGO_PKG_VERSION"),
    license: env!("CARGO_PKG_LICENSE"),
    generation_tool: concat!(
        "ShoradLaunch ",
        env!("CARGO_PKG_VERSION"),
        " (",
        env!("SHORAD_RUSTC_VERSION"),
        ")"
    ),
    default_experiment: (0.0, 3.0, DEFAULT_TOLERANCE, 1e-3),
    model_exchange: true,
    event_indicators: &[
        (
            "events.primary",
            "event indicator 0: while held, the stop reaction over the missile's weight at ignition (release where it falls through zero); in the tube, the travel left to the exit over missile.travel (exit); 1 after exit",
        ),
        (
            "events.fallBack",
            "event indicator 1: in the tube, the travel over missile.travel plus 1e-13 (the missile falls back onto its stop where it falls through zero); 1 otherwise",
        ),
    ],
};

const _: () = assert!(INFO.event_indicators.len() == crate::model::phase::EVENTS);

impl fmi::Model for Launcher {
    type Access = Access;
    const INFO: ModelInfo = INFO;

    fn variables() -> &'static [variables::Variable] {
        &VARIABLES
    }

    fn states() -> &'static [(&'static str, f64)] {
        &STATES
    }

    fn token() -> &'static str {
        GUID
    }

    /// A parameter's description names the relations with other parameters it takes part
    /// in, which are checked at the end of initialization.
    fn describe(vr: u32) -> String {
        let Some(v) = variable(vr) else {
            return String::new();
        };
        let relations: Vec<&str> = RELATIONS
            .iter()
            .filter(|r| v.causality == fmi::Causality::Parameter && r.params.contains(&v.name))
            .map(|r| r.formula)
            .collect();
        if relations.is_empty() {
            v.description.to_string()
        } else {
            format!(
                "{} (checked at exit of initialization: {})",
                v.description,
                relations.join("; ")
            )
        }
    }

    fn new() -> Self {
        Self {
            params: Params::default(),
            inputs: Inputs::default(),
            sim: None,
            point: Default::default(),
        }
    }

    fn get_float64(&mut self, vr: u32) -> FmiResult<f64> {
        let mut value = [0.0];
        self.read(&[vr], &mut value)?;
        Ok(value[0])
    }

    /// The parts the references need (state, outputs, summary) are made once, then each
    /// value is read off them.
    /// Every read is checked (each part where it is made, [`Launcher::read`]).
    const CHECKS_READS: bool = true;
    fn get_float64s(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult<()> {
        self.read(vrs, values)
    }

    /// The layer has checked the declared range.
    fn set_float64(&mut self, vr: u32, value: f64) -> FmiResult<()> {
        let v = Self::var(vr)?;
        match v.access {
            Access::Param(_, set) => set(&mut self.params, value),
            Access::Input(_, set) => {
                set(&mut self.inputs, value);
                if let Some(sim) = &mut self.sim {
                    sim.set_inputs(self.inputs);
                }
            }
            _ => return Err(format!("{} cannot be set", v.name).into()),
        }
        self.point.clear();
        Ok(())
    }

    fn get_int32(&mut self, vr: u32) -> FmiResult<i32> {
        Self::var(vr)?;
        Ok(self.read_int32(vr)?)
    }

    fn set_int32(&mut self, vr: u32, _value: i32) -> FmiResult<()> {
        Err(format!("{} cannot be set", Self::var(vr)?.name).into())
    }

    fn exit_initialization(&mut self, experiment: &Experiment) -> FmiResult<()> {
        // Tolerances below what doubles resolve would only make the solver crawl.
        let rtol = experiment
            .tolerance
            .unwrap_or(DEFAULT_TOLERANCE)
            .clamp(1e-14, 0.1);
        let bound = crate::simulation::TIME_BOUND;
        if experiment.start.abs() > bound {
            return Err(format!(
                "start time {} is outside the model's time domain ±{bound} s",
                experiment.start
            )
            .into());
        }
        let mut sim =
            Simulator::new(self.params, rtol, experiment.start).map_err(|e| e.to_string())?;
        sim.set_inputs(self.inputs);
        // Only Co-Simulation steps the solver (a Model Exchange importer integrates: the
        // room would never hold a step).
        if experiment.interface == Interface::CoSimulation {
            sim.defer_summary(DEFERRED_STEPS);
        }
        self.sim = Some(Box::new(sim));
        self.point.clear();
        Ok(())
    }

    #[inline(always)] // into the entry point of every step
    fn step(
        &mut self,
        to: f64,
        at_events: AtEvents,
        updates: &mut dyn IntermediateUpdate,
        log: &dyn EventLog,
    ) -> Result<StepEnd, StepError> {
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| "not initialized".to_string())?;
        let before = sim.phase();
        self.point.moved();
        #[cfg(feature = "fault-injection")]
        faults::apply(sim);
        let stop = at_events == AtEvents::Stop;
        let end = sim
            .advance(to, stop, &mut |t| updates.internal_step(t))
            .map_err(|e| StepError::Discard {
                reached: sim.time(),
                reason: e.to_string(),
            })?;
        log_transitions(sim, before, log);
        Ok(match end {
            Advance::Reached => StepEnd::Reached,
            Advance::Event(time) => StepEnd::Event { time },
            Advance::Requested(time) => StepEnd::Requested { time },
        })
    }

    fn set_time(&mut self, t: f64) -> FmiResult<()> {
        Ok(self.me_set_time(t)?)
    }
    fn continuous_states(&mut self, x: &mut [f64]) -> FmiResult<()> {
        Ok(self.me_states(x)?)
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult<()> {
        self.me_set_states(x)
    }
    fn derivatives(&mut self, dx: &mut [f64]) -> FmiResult<()> {
        self.me_derivatives(dx)
    }
    fn event_indicators(&mut self, z: &mut [f64]) -> FmiResult<()> {
        Ok(self.me_event_indicators(z)?)
    }
    fn update_discrete_states(&mut self, log: &dyn EventLog) -> FmiResult<EventUpdate> {
        Ok(self.me_update(log)?)
    }
    fn completed_integrator_step(&mut self) -> FmiResult<()> {
        Ok(self.me_completed_step()?)
    }
    const NEEDS_COMPLETED_INTEGRATOR_STEP: bool = true;
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> FmiResult<()> {
        Ok(self.directional(unknowns, knowns, dv_known, dv_unknown)?)
    }

    fn serialize(&self) -> FmiResult<Vec<u8>> {
        let state = match &self.sim {
            Some(sim) => Saved::Running(sim.checkpoint()),
            None => Saved::Setup {
                params: self.params,
                inputs: self.inputs,
            },
        };
        postcard::to_allocvec(&state)
            .map_err(|e| FmiError::Error(format!("model state cannot be written: {e}")))
    }

    fn deserialize(bytes: &[u8]) -> FmiResult<Self> {
        let (state, rest): (Saved, _) =
            postcard::take_from_bytes(bytes).map_err(|e| format!("model state unreadable: {e}"))?;
        if !rest.is_empty() {
            return Err(format!("model state has {} bytes too many", rest.len()).into());
        }
        let rejected = |e: String| FmiError::Error(format!("model state rejected: {e}"));
        match state {
            Saved::Setup { params, inputs } => {
                check_setup(&params, &inputs).map_err(rejected)?;
                Ok(Self {
                    params,
                    inputs,
                    sim: None,
                    point: Default::default(),
                })
            }
            Saved::Running(c) => {
                let sim = Simulator::from_checkpoint(&c).map_err(rejected)?;
                Ok(Self {
                    params: c.params,
                    inputs: c.inputs,
                    sim: Some(Box::new(sim)),
                    point: Default::default(),
                })
            }
        }
    }

    fn time(&self) -> Option<f64> {
        self.sim.as_deref().map(Simulator::time)
    }

    /// The kept steps taken into the summary (the FMU state's copy then copies none).
    fn before_snapshot(&mut self) {
        if let Some(sim) = &mut self.sim {
            sim.take_in_deferred();
        }
    }
}

/// Logs the release and the exit if they happened since the phase was `before`.
fn log_transitions(sim: &Simulator, before: Phase, log: &dyn EventLog) {
    if before == Phase::Held && sim.phase() != Phase::Held {
        if let Some(t) = sim.release_time() {
            log.event(format_args!(
                "missile released from its stop at t = {t:.9} s"
            ));
        }
    }
    if before != Phase::Exited && sim.phase() == Phase::Exited {
        if let Some(e) = sim.exit() {
            log.event(format_args!(
                "missile left the tube at t = {:.9} s with {:.4} m/s",
                e.time, e.speed
            ));
        }
    }
}

/// Faults on demand for the tests of the FMI boundary (cargo feature `fault-injection`).
#[cfg(feature = "fault-injection")]
pub mod faults {
    use std::cell::Cell;

    use crate::simulation::Simulator;

    /// No fault.
    pub const NONE: u8 = 0;
    /// The next step panics inside the model.
    pub const PANIC: u8 = 1;
    /// The next step meets a non-finite right-hand side (a NaN ground rate inside the solver).
    pub const NON_FINITE: u8 = 2;

    thread_local! {
        static FAULT: Cell<u8> = const { Cell::new(NONE) };
    }

    /// Arms a fault for the next fmi2DoStep made on this thread.
    pub fn inject(fault: u8) {
        FAULT.with(|f| f.set(fault));
    }

    pub(super) fn apply(sim: &mut Simulator) {
        match FAULT.with(|f| f.replace(NONE)) {
            PANIC => panic!("injected fault: model panic at t = {}", sim.time()),
            NON_FINITE => {
                let inputs = crate::model::Inputs {
                    v1: f64::NAN,
                    ..*sim.inputs()
                };
                sim.set_inputs(inputs);
            }
            _ => {}
        }
    }
}

/// The FMI 2.0 model description of the launcher; `generated` is the generation date and
/// time (RFC 3339).
pub fn model_description(generated: &str) -> model_description::FmiModelDescription {
    fmi::fmi2::description::model_description::<Launcher>(generated)
}
