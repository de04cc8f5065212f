//! The FMI 2.0 Co-Simulation state machine: states, and the states each function may be
//! called in (FMI 2.0.4, section 4.2.4, the table of the slave's states).

use std::fmt;

/// The states of a Co-Simulation slave (asynchronous stepping is not supported, so
/// stepInProgress and stepCanceled never occur).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    Fatal = 6,
}

impl State {
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    pub fn from_u8(v: u8) -> Option<State> {
        State::ALL.get(v as usize).copied()
    }

    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateSet(u8);

impl StateSet {
    pub const fn of(states: &[State]) -> StateSet {
        let mut bits = 0u8;
        let mut i = 0;
        while i < states.len() {
            bits |= 1 << states[i] as u8;
            i += 1;
        }
        StateSet(bits)
    }
    pub const NONE: StateSet = StateSet(0);
    pub fn contains(self, s: State) -> bool {
        self.0 & (1 << s as u8) != 0
    }
}

use State::*;

const ANY_LIVE: StateSet = StateSet::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
const READABLE: StateSet = StateSet::of(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
const WRITABLE: StateSet = StateSet::of(&[Instantiated, InitializationMode, StepComplete]);
const STATUS: StateSet = StateSet::of(&[StepComplete, StepFailed, Terminated]);

/// A function of the API and the states it may be called in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Call {
    pub name: &'static str,
    pub allowed: StateSet,
}

macro_rules! calls {
    ($($id:ident = $name:literal in $set:expr;)*) => {
        impl Call { $( pub const $id: Call = Call { name: $name, allowed: $set }; )* }
        /// Every function that takes an instance, for table-driven tests.
        pub const CALLS: &[Call] = &[ $( Call::$id, )* ];
    };
}

calls! {
    SET_DEBUG_LOGGING = "fmi2SetDebugLogging" in ANY_LIVE;
    SETUP_EXPERIMENT = "fmi2SetupExperiment" in StateSet::of(&[Instantiated]);
    ENTER_INITIALIZATION_MODE = "fmi2EnterInitializationMode" in StateSet::of(&[Instantiated]);
    EXIT_INITIALIZATION_MODE = "fmi2ExitInitializationMode" in StateSet::of(&[InitializationMode]);
    TERMINATE = "fmi2Terminate" in StateSet::of(&[StepComplete, StepFailed]);
    RESET = "fmi2Reset" in ANY_LIVE;
    GET_REAL = "fmi2GetReal" in READABLE;
    GET_INTEGER = "fmi2GetInteger" in READABLE;
    GET_BOOLEAN = "fmi2GetBoolean" in READABLE;
    GET_STRING = "fmi2GetString" in READABLE;
    SET_REAL = "fmi2SetReal" in WRITABLE;
    SET_INTEGER = "fmi2SetInteger" in WRITABLE;
    SET_BOOLEAN = "fmi2SetBoolean" in WRITABLE;
    SET_STRING = "fmi2SetString" in WRITABLE;
    GET_FMU_STATE = "fmi2GetFMUstate" in ANY_LIVE;
    SET_FMU_STATE = "fmi2SetFMUstate" in ANY_LIVE;
    FREE_FMU_STATE = "fmi2FreeFMUstate" in ANY_LIVE;
    SERIALIZED_FMU_STATE_SIZE = "fmi2SerializedFMUstateSize" in ANY_LIVE;
    SERIALIZE_FMU_STATE = "fmi2SerializeFMUstate" in ANY_LIVE;
    DESERIALIZE_FMU_STATE = "fmi2DeSerializeFMUstate" in ANY_LIVE;
    GET_DIRECTIONAL_DERIVATIVE = "fmi2GetDirectionalDerivative" in READABLE;
    SET_REAL_INPUT_DERIVATIVES = "fmi2SetRealInputDerivatives" in WRITABLE;
    GET_REAL_OUTPUT_DERIVATIVES = "fmi2GetRealOutputDerivatives" in StateSet::of(&[StepComplete, StepFailed, Terminated, Error]);
    DO_STEP = "fmi2DoStep" in StateSet::of(&[StepComplete]);
    CANCEL_STEP = "fmi2CancelStep" in StateSet::NONE;
    GET_STATUS = "fmi2GetStatus" in STATUS;
    GET_REAL_STATUS = "fmi2GetRealStatus" in STATUS;
    GET_INTEGER_STATUS = "fmi2GetIntegerStatus" in STATUS;
    GET_BOOLEAN_STATUS = "fmi2GetBooleanStatus" in STATUS;
    GET_STRING_STATUS = "fmi2GetStringStatus" in STATUS;
    ENTER_EVENT_MODE = "fmi2EnterEventMode" in StateSet::NONE;
    NEW_DISCRETE_STATES = "fmi2NewDiscreteStates" in StateSet::NONE;
    ENTER_CONTINUOUS_TIME_MODE = "fmi2EnterContinuousTimeMode" in StateSet::NONE;
    COMPLETED_INTEGRATOR_STEP = "fmi2CompletedIntegratorStep" in StateSet::NONE;
    SET_TIME = "fmi2SetTime" in StateSet::NONE;
    SET_CONTINUOUS_STATES = "fmi2SetContinuousStates" in StateSet::NONE;
    GET_DERIVATIVES = "fmi2GetDerivatives" in StateSet::NONE;
    GET_EVENT_INDICATORS = "fmi2GetEventIndicators" in StateSet::NONE;
    GET_CONTINUOUS_STATES = "fmi2GetContinuousStates" in StateSet::NONE;
    GET_NOMINALS_OF_CONTINUOUS_STATES = "fmi2GetNominalsOfContinuousStates" in StateSet::NONE;
}
