//! An FMU instance: the state machine around a model, and every operation of the API on
//! Rust values, the same for each FMI version. A version's [`Rules`] say which variables may
//! be set in which state and where initialization ends; its ffi module turns C pointers into
//! the slices these functions take.

use crate::logging::{Logger, LOG_CALLS, LOG_DISCARD, LOG_ERROR, LOG_EVENTS, LOG_FATAL};
use crate::model::{EventLog, Experiment, FmiError, Model};
use crate::state::{Call, Interface, State, Status, Version};
use crate::variable::{VarInfo, VarKind};

pub type Result<T> = std::result::Result<T, FmiError>;

/// What an FMI version decides for the generic instance.
pub struct Rules {
    pub version: Version,
    /// May a variable be set in a state?
    pub settable: fn(State, &VarInfo) -> bool,
    /// The state initialization ends in (the flag: Co-Simulation with event mode).
    pub running: fn(Interface, bool) -> State,
    /// The version's GetFMUState, whose states are those an FMU state can be taken in.
    pub get_fmu_state: &'static Call,
    /// The first eight bytes of a serialized FMU state of this version.
    pub magic: u64,
    /// The version's name of a type (FMI 2.0 Real, FMI 3.0 Float64, ...).
    pub type_name: fn(VarKind) -> &'static str,
    /// Whether time (the independent variable) and the event indicators are variables, with
    /// the value references after the table's (FMI 3.0).
    pub extra_variables: bool,
}

/// How a Co-Simulation instance was made (FMI 3.0's fmi3InstantiateCoSimulation; FMI 2.0
/// has neither).
#[derive(Default)]
pub struct CoSimOptions {
    /// The importer handles events in Event Mode: a step stops at an event, before it.
    pub event_mode_used: bool,
    /// A step may return early (at an event, or when the intermediate update asks).
    pub early_return_allowed: bool,
    /// The importer's intermediate update, told of every internal step.
    pub intermediate: Option<Box<dyn crate::model::IntermediateUpdate>>,
}

/// Whether every value is finite.
#[inline]
pub fn all_finite(values: &[f64]) -> bool {
    // v - v is 0 for a finite v and NaN otherwise: one subtraction and one addition a value,
    // in two independent sums (one vector register).
    #[allow(clippy::eq_op)] // the point: NaN for inf and NaN, 0 for every finite number
    let probe = {
        let mut sums = [0.0; 2];
        let chunks = values.chunks_exact(2);
        let rest: f64 = chunks.remainder().iter().map(|v| v - v).sum();
        for c in chunks {
            sums[0] += c[0] - c[0];
            sums[1] += c[1] - c[1];
        }
        sums[0] + sums[1] + rest
    };
    probe == 0.0
}

/// Refuses non-finite numbers produced by the model: the call is discarded (the importer may
/// retry, e.g. with a smaller step) instead of returning OK with them.
pub(crate) fn finite(what: &str, values: &[f64]) -> Result<()> {
    if all_finite(values) {
        return Ok(());
    }
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(FmiError::Discard(format!(
            "{what}[{i}] = {} is not finite",
            values[i]
        ))),
    }
}

/// An instance of model M with its state machine.
pub struct Instance<M: Model> {
    pub(crate) rules: &'static Rules,
    pub(crate) interface: Interface,
    pub(crate) options: CoSimOptions,
    pub(crate) logger: std::rc::Rc<Logger>,
    pub(crate) state: State,
    pub(crate) experiment: Experiment,
    pub(crate) time: f64,
    pub(crate) model: M,
    /// The FMU states this instance has handed out and not yet freed (freed with it).
    pub(crate) states: crate::StateRegistry<M>,
}

pub(crate) struct Events<'a>(pub(crate) &'a Logger);

impl EventLog for Events<'_> {
    fn event(&self, message: std::fmt::Arguments<'_>) {
        self.0.log(Status::Ok, LOG_EVENTS, message);
    }
}

impl<M: Model> Instance<M> {
    pub fn new(
        rules: &'static Rules,
        interface: Interface,
        options: CoSimOptions,
        logger: Logger,
    ) -> Self {
        Self {
            rules,
            interface,
            options,
            logger: std::rc::Rc::new(logger),
            state: State::Instantiated,
            experiment: Experiment::default(),
            time: 0.0,
            model: M::new(),
            states: crate::StateRegistry::default(),
        }
    }

    pub fn state(&self) -> State {
        self.state
    }

    /// Refuses a call that the state machine does not allow now.
    pub fn check(&self, call: &Call) -> Result<()> {
        if call.version != self.rules.version {
            return Err(format!(
                "{} is an {:?} function, but this instance was made by the {:?} API",
                call.name, call.version, self.rules.version
            )
            .into());
        }
        if call.allowed(self.interface, self.state) {
            Ok(())
        } else {
            Err(format!(
                "{} is not allowed in state {} ({:?})",
                call.name, self.state, self.interface
            )
            .into())
        }
    }

    /// Records a failed call: logs why and moves to the error state.
    pub fn fail(&mut self, call: &Call, message: &str) {
        let was = self.state;
        if self.state != State::Fatal {
            self.state = State::Error;
        }
        self.logger.log(
            Status::Error,
            LOG_ERROR,
            format_args!("{}: {message} (state was {was})", call.name),
        );
    }

    /// Records a discarded call: logs why; the state is unchanged.
    pub fn discard(&mut self, call: &Call, message: &str) {
        self.logger.log(
            Status::Discard,
            LOG_DISCARD,
            format_args!("{}: {message} (discarded; state {})", call.name, self.state),
        );
    }

    /// Records a fatal failure: logs why; the instance can only be freed.
    pub fn fatal(&mut self, call: &Call, message: &str) {
        let was = self.state;
        self.state = State::Fatal;
        self.logger.log(
            Status::Fatal,
            LOG_FATAL,
            format_args!("{}: {message} (state was {was})", call.name),
        );
    }

    #[inline]
    pub fn log_call(&self, call: &Call) {
        // Checked first: the message is not even laid out when nobody asked for it.
        if self.logger.enabled(LOG_CALLS) {
            self.logger.log(
                Status::Ok,
                LOG_CALLS,
                format_args!("{}() -> state {}", call.name, self.state),
            );
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<()> {
        self.logger.set(on, categories).map_err(Into::into)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
                return Err(format!("tolerance {tol} is not in (0, 1)").into());
            }
        }
        if !start.is_finite() {
            return Err(format!("startTime {start} is not finite").into());
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(
                    format!("stopTime {stop} is not finite and >= startTime {start}").into(),
                );
            }
        }
        self.experiment = Experiment::new(tolerance, start, stop);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.time = self.experiment.start;
        self.state = State::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.experiment.interface = self.interface;
        self.model.exit_initialization(&self.experiment)?;
        self.state = (self.rules.running)(self.interface, self.options.event_mode_used);
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.model = M::new();
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.state = State::Instantiated;
        Ok(())
    }

    /// The checks of a Co-Simulation step from `t` by `h`: finite, from where the last step
    /// ended, not past the stop time. Returns the end time.
    #[inline(always)] // on the path of every step
    pub fn step_end(&self, t: f64, h: f64) -> Result<f64> {
        if !t.is_finite() {
            return Err(format!("currentCommunicationPoint {t} is not finite").into());
        }
        if !(h > 0.0 && h <= f64::MAX) {
            return Err(format!("communicationStepSize {h} is not finite and > 0").into());
        }
        // Exactly where the last step ended, as a master that passes its own sum of the
        // steps most often is; else within the slack of the rounding of that sum.
        if t != self.time && (t - self.time).abs() > 1e-12 * self.time.abs().max(1.0) {
            return Err(format!(
                "currentCommunicationPoint {t} is not where the last step ended ({})",
                self.time
            )
            .into());
        }
        let end = t + h;
        if end > self.experiment.stop_limit {
            return Err(self.past_stop(end));
        }
        Ok(end)
    }

    #[cold]
    fn past_stop(&self, end: f64) -> FmiError {
        let stop = self.experiment.stop.unwrap_or(f64::INFINITY);
        format!("the step to {end} passes the stop time {stop}").into()
    }

    /// Logs a step that stopped short of its end with Discard.
    pub fn log_discarded_step(&self, call: &Call, t: f64, end: f64, reached: f64, reason: &str) {
        self.logger.log(
            Status::Discard,
            LOG_DISCARD,
            format_args!(
                "{}: step from {t} to {end} stopped at {reached}: {reason}",
                call.name
            ),
        );
    }

    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}

#[cfg(test)]
mod tests {
    use super::finite;

    /// A NaN or an infinity anywhere (in the paired sums or the remainder) is refused, naming
    /// its place; finite values of any size pass (their v − v is exactly 0).
    #[test]
    fn the_finiteness_probe_finds_every_non_finite_value() {
        for n in 0..12 {
            let ok: Vec<f64> = (0..n).map(|i| (i as f64 - 5.0) * 1e300).collect();
            assert!(finite("v", &ok).is_ok(), "{ok:?}");
            for i in 0..n {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = ok.clone();
                    v[i] = bad;
                    let e = finite("v", &v).expect_err("refused");
                    assert!(e.message().contains(&format!("v[{i}]")), "{}", e.message());
                }
            }
        }
    }
}
