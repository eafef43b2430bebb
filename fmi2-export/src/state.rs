//! The FMI 2.0 co-simulation calling sequence as data (specification §4.2.4, "state machine of calling sequence from
//! master to slave"): for every function, the set of instance states in which the standard allows it. One prologue
//! ([`crate::instance`]) checks this table before any function body runs.

/// Instance states of the co-simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[repr(u16)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated = 1 << 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1 << 1,
    /// A step completed (or initialisation finished).
    StepComplete = 1 << 2,
    /// An asynchronous step runs (never entered: `fmi2DoStep` is synchronous).
    StepInProgress = 1 << 3,
    /// A step returned `fmi2Discard`.
    StepFailed = 1 << 4,
    /// A step was cancelled.
    StepCanceled = 1 << 5,
    /// After `fmi2Terminate`.
    Terminated = 1 << 6,
    /// A call returned `fmi2Error`.
    Error = 1 << 7,
    /// A call returned `fmi2Fatal`.
    Fatal = 1 << 8,
}

/// Every function of the API that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The C name of the function, for log messages.
    pub fn c_name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFmuState => "fmi2SerializeFMUstate",
            Call::DeserializeFmuState => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

const INST: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const DONE: u16 = State::StepComplete as u16;
const BUSY: u16 = State::StepInProgress as u16;
const FAIL: u16 = State::StepFailed as u16;
const CANC: u16 = State::StepCanceled as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;

/// The states (a bit mask of [`State`]) in which `call` is allowed, transcribed from the table in §4.2.4 of the
/// FMI 2.0 specification. `fmi2Fatal` allows nothing.
pub const fn allowed_states(call: Call) -> u16 {
    match call {
        Call::SetDebugLogging => INST | INIT | DONE | BUSY | FAIL | CANC | TERM | ERR,
        Call::FreeInstance => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::SetupExperiment | Call::EnterInitializationMode => INST,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => DONE | FAIL,
        Call::Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => INST | INIT | DONE,
        Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::SetRealInputDerivatives => INST | INIT | DONE,
        Call::GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
        Call::DoStep => DONE,
        Call::CancelStep => BUSY,
        Call::GetStatus
        | Call::GetRealStatus
        | Call::GetIntegerStatus
        | Call::GetBooleanStatus
        | Call::GetStringStatus => DONE | BUSY | FAIL | TERM,
    }
}

/// Whether `call` is allowed in `state`.
pub fn is_allowed(call: Call, state: State) -> bool {
    allowed_states(call) & state as u16 != 0
}

/// The names of the states whose bits are set in `mask`, for log messages.
pub fn describe(mask: u16) -> String {
    const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];
    let names: Vec<String> = ALL.iter().filter(|s| mask & **s as u16 != 0).map(|s| format!("{s:?}")).collect();
    if names.is_empty() { "no state".to_string() } else { names.join(", ") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fatal_allows_nothing_and_do_step_only_after_a_completed_step() {
        for call in [Call::DoStep, Call::GetReal, Call::Reset, Call::FreeInstance, Call::SetDebugLogging] {
            assert!(!is_allowed(call, State::Fatal), "{call:?} in Fatal");
        }
        assert!(is_allowed(Call::DoStep, State::StepComplete));
        assert!(!is_allowed(Call::DoStep, State::InitializationMode));
        assert!(!is_allowed(Call::GetReal, State::Instantiated));
        assert!(is_allowed(Call::SetReal, State::Instantiated));
        assert!(!is_allowed(Call::SetReal, State::Terminated));
        assert_eq!(describe(allowed_states(Call::ExitInitializationMode)), "InitializationMode");
    }
}
