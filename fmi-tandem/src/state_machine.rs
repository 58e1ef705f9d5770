//! The standards' state machines of co-simulation and Model Exchange, one table per FMI version: in which life-cycle
//! state each function of `fmi2Functions.h` and `fmi3Functions.h` may be called. Every exported
//! function that takes an instance is checked against its row before anything else
//! ([`crate::ffi::with_instance`]); a call outside its states returns fmi2Error / fmi3Error,
//! logs "`function`: Illegal call sequence (`function` is not allowed in state `state`)" and
//! changes nothing.
//!
//! # Sources
//!
//! - FMI 2.0 (fmi-standard v2.0.5), section 4.2.4 "State Machine of Calling Sequence from
//!   Master to Slave", the table of functions against the states *instantiated*,
//!   *Initialization Mode*, *stepComplete*, *stepInProgress*, *stepFailed*, *stepCanceled*,
//!   *terminated*, *error* and *fatal*. A numbered cell (a condition on the variable, such as
//!   "1: `initial` = exact or approx") counts as allowed here; the condition is the instance's
//!   business ([`crate::Instance::set`] refuses a fixed parameter after initialization).
//! - FMI 3.0 (fmi-standard v3.0.2) has no single table: its "Allowed Function Calls" are listed
//!   per state, in section 2.3 "State Machine and Semantics" (super state *FMU State Settable*:
//!   fmi3SetDebugLogging, fmi3Reset, fmi3FreeInstance and the FMU-state functions; states
//!   *Instantiated* 2.3.2, *Initialization Mode* 2.3.3, super state *Initialized* 2.3.4:
//!   fmi3Terminate, *Terminated* 2.3.8) and in section 4.2 "State Machine for Co-Simulation"
//!   (*Step Mode* 4.2.1). fmi3Get{VariableType} in *Instantiated* reads start values (the
//!   equations table of 2.3.2; the standard's development branch lists it among the allowed
//!   calls too). Section 2.3.1: "If any function called in super state FMU State Settable
//!   returns fmi3Error, the FMU enters state Terminated" — so [`LifeState::Error`] has the
//!   *Terminated* column in FMI 3.0.
//!
//! # The columns
//!
//! | [`LifeState`] | FMI 2.0 | FMI 3.0 |
//! |---|---|---|
//! | Instantiated | instantiated | Instantiated |
//! | InitializationMode | Initialization Mode | Initialization Mode |
//! | StepMode | stepComplete | Step Mode |
//! | StepFailed | stepFailed | never entered (Discard leaves Step Mode as it was); as Step Mode |
//! | Terminated | terminated | Terminated |
//! | Error | error | Terminated (entered through fmi3Error) |
//! | EventMode | Event Mode (Model Exchange) | Event Mode (Model Exchange) |
//! | ContinuousTimeMode | Continuous-Time Mode | Continuous-Time Mode |
//!
//! The Model Exchange columns follow FMI 2.0 section 3.2.3 (the table of functions against
//! *instantiated*, *Initialization Mode*, *Event Mode*, *Continuous-Time Mode*, *terminated*,
//! *error*) and FMI 3.0 section 3.2 (*Event Mode* 3.2.2, *Continuous-Time Mode* 3.2.3);
//! fmi2Set{Integer, Boolean, String} and fmi3Set of the non-Float types are not allowed in
//! Continuous-Time Mode (only continuous inputs change there). Each function also belongs to
//! one interface or both ([`Function::serves`]): an instance refuses the other interface's
//! functions as not supported before its state is looked at.
//!
//! The other states of the standards are never entered: *start, end* has no instance
//! (fmi2Instantiate and fmi2FreeInstance are not checked), *stepInProgress* and *stepCanceled*
//! need an asynchronous fmi2DoStep, *fatal* is never returned; co-simulation has no Event
//! Mode, and there is no Configuration Mode, Reconfiguration Mode or Intermediate Update Mode.
//!
//! Functions of what this layer does not offer (scheduled execution, clocks, co-simulation's
//! Event Mode, Configuration Mode) are allowed in every state, so that they answer with the
//! reason ("not supported: this FMU has no clocks") rather than with an illegal call sequence.
//!
//! The lookup is one constant per function: each adapter passes its [`Function`] as a
//! constant, so `F.allowed()` folds to a bit mask and the check is one AND.

use crate::instance::{Interface, LifeState};

/// A set of life-cycle states: where one function may be called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Allowed(u8);

impl Allowed {
    /// No state.
    pub const NONE: Allowed = Allowed(0);
    /// Every state.
    pub const ANY: Allowed = Allowed::row([true; LifeState::ALL.len()]);

    /// The set of one table row: `cells[k]` says whether `LifeState::ALL[k]` is in it.
    #[must_use]
    pub const fn row(cells: [bool; LifeState::ALL.len()]) -> Allowed {
        let mut bits = 0;
        let mut k = 0;
        while k < cells.len() {
            if cells[k] {
                bits |= LifeState::ALL[k].bit();
            }
            k += 1;
        }
        Allowed(bits)
    }

    /// Whether `state` is in the set.
    #[must_use]
    #[inline]
    pub const fn contains(self, state: LifeState) -> bool {
        self.0 & state.bit() != 0
    }

    /// The states in the set, in the order of [`LifeState::ALL`].
    pub fn states(self) -> impl Iterator<Item = LifeState> {
        LifeState::ALL
            .into_iter()
            .filter(move |&s| self.contains(s))
    }
}

/// A cell of the table: `x` allowed, `.` not.
macro_rules! cell {
    (x) => {
        true
    };
    (.) => {
        false
    };
}

/// The table: one row per function, named as in the C headers, with one cell per column of
/// [`LifeState::ALL`] (Instantiated, InitializationMode, StepMode, StepFailed, Terminated,
/// Error, EventMode, ContinuousTimeMode). It defines [`Function`], [`Function::name`] and [`Function::allowed`].
macro_rules! state_machine {
    ($($function:ident [$($cell:tt)*])*) => {
        /// Every function of `fmi2Functions.h` and `fmi3Functions.h`, named as in the headers.
        #[allow(non_camel_case_types)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Function {
            $(
                #[doc = concat!("`", stringify!($function), "`.")]
                $function,
            )*
        }

        impl Function {
            /// Every function of both versions, in the order of the table.
            pub const ALL: &'static [Function] = &[$(Function::$function),*];

            /// The function's C name.
            #[must_use]
            #[inline]
            pub const fn name(self) -> &'static str {
                match self {
                    $(Function::$function => stringify!($function),)*
                }
            }

            /// The states in which the function may be called.
            #[must_use]
            #[inline]
            pub const fn allowed(self) -> Allowed {
                match self {
                    $(Function::$function => Allowed::row([$(cell!($cell)),*]),)*
                }
            }
        }
    };
}

state_machine! {
    // ---- FMI 2.0, section 4.2.4 ---------------------------------------------------------------
    //                                 Instantiated
    //                                 |   InitializationMode
    //                                 |   |   StepMode (stepComplete)
    //                                 |   |   |   StepFailed
    //                                 |   |   |   |   Terminated
    //                                 |   |   |   |   |   Error
    //                                 |   |   |   |   |   |   EventMode (Model Exchange)
    //                                 |   |   |   |   |   |   |   ContinuousTimeMode
    fmi2GetTypesPlatform              [x   x   x   x   x   x   x   x]
    fmi2GetVersion                    [x   x   x   x   x   x   x   x]
    fmi2SetDebugLogging               [x   x   x   x   x   x   x   x]
    // Only in "start, end", where there is no instance.
    fmi2Instantiate                   [.   .   .   .   .   .   .   .]
    fmi2FreeInstance                  [x   x   x   x   x   x   x   x]
    fmi2SetupExperiment               [x   .   .   .   .   .   .   .]
    fmi2EnterInitializationMode       [x   .   .   .   .   .   .   .]
    fmi2ExitInitializationMode        [.   x   .   .   .   .   .   .]
    fmi2Terminate                     [.   .   x   x   .   .   x   x]
    fmi2Reset                         [x   x   x   x   x   x   x   x]
    // Initialization Mode: condition 2; stepFailed: 8; error: 7 (values for debugging only).
    fmi2GetReal                       [.   x   x   x   x   x   x   x]
    fmi2GetInteger                    [.   x   x   x   x   x   x   x]
    fmi2GetBoolean                    [.   x   x   x   x   x   x   x]
    fmi2GetString                     [.   x   x   x   x   x   x   x]
    // Conditions 1, 3 and 6: in stepComplete only inputs and tunable parameters.
    fmi2SetReal                       [x   x   x   .   .   .   x   x]
    fmi2SetInteger                    [x   x   x   .   .   .   x   .]
    fmi2SetBoolean                    [x   x   x   .   .   .   x   .]
    fmi2SetString                     [x   x   x   .   .   .   x   .]
    fmi2GetFMUstate                   [x   x   x   x   x   x   x   x]
    fmi2SetFMUstate                   [x   x   x   x   x   x   x   x]
    fmi2FreeFMUstate                  [x   x   x   x   x   x   x   x]
    fmi2SerializedFMUstateSize        [x   x   x   x   x   x   x   x]
    fmi2SerializeFMUstate             [x   x   x   x   x   x   x   x]
    fmi2DeSerializeFMUstate           [x   x   x   x   x   x   x   x]
    fmi2GetDirectionalDerivative      [.   x   x   x   x   x   x   x]
    // Model exchange (not in the co-simulation table; not offered).
    fmi2EnterEventMode                [.   .   .   .   .   .   x   x]
    fmi2NewDiscreteStates             [.   .   .   .   .   .   x   .]
    fmi2EnterContinuousTimeMode       [.   .   .   .   .   .   x   .]
    fmi2CompletedIntegratorStep       [.   .   .   .   .   .   .   x]
    fmi2SetTime                       [.   .   .   .   .   .   x   x]
    fmi2SetContinuousStates           [.   .   .   .   .   .   .   x]
    fmi2GetDerivatives                [.   .   .   .   x   x   x   x]
    fmi2GetEventIndicators            [.   x   .   .   x   x   x   x]
    fmi2GetContinuousStates           [.   x   .   .   x   x   x   x]
    fmi2GetNominalsOfContinuousStates [x   .   .   .   x   x   x   x]
    // Co-simulation.
    fmi2SetRealInputDerivatives       [x   x   x   .   .   .   .   .]
    fmi2GetRealOutputDerivatives      [.   .   x   x   x   x   .   .]
    fmi2DoStep                        [.   .   x   .   .   .   .   .]
    // Only in stepInProgress, which a synchronous fmi2DoStep never leaves the slave in.
    fmi2CancelStep                    [.   .   .   .   .   .   .   .]
    fmi2GetStatus                     [.   .   x   x   x   .   .   .]
    fmi2GetRealStatus                 [.   .   x   x   x   .   .   .]
    fmi2GetIntegerStatus              [.   .   x   x   x   .   .   .]
    fmi2GetBooleanStatus              [.   .   x   x   x   .   .   .]
    fmi2GetStringStatus               [.   .   x   x   x   .   .   .]

    // ---- FMI 3.0, sections 2.3 and 4.2 --------------------------------------------------------
    //                                 Instantiated
    //                                 |   InitializationMode
    //                                 |   |   StepMode
    //                                 |   |   |   StepFailed (never entered; as Step Mode)
    //                                 |   |   |   |   Terminated
    //                                 |   |   |   |   |   Error (Terminated after fmi3Error)
    //                                 |   |   |   |   |   |   EventMode (Model Exchange)
    //                                 |   |   |   |   |   |   |   ContinuousTimeMode
    fmi3GetVersion                    [x   x   x   x   x   x   x   x]
    // Super state FMU State Settable (2.3.1).
    fmi3SetDebugLogging               [x   x   x   x   x   x   x   x]
    // No instance yet.
    fmi3InstantiateModelExchange      [.   .   .   .   .   .   .   .]
    fmi3InstantiateCoSimulation       [.   .   .   .   .   .   .   .]
    fmi3InstantiateScheduledExecution [.   .   .   .   .   .   .   .]
    fmi3FreeInstance                  [x   x   x   x   x   x   x   x]
    fmi3EnterInitializationMode       [x   .   .   .   .   .   .   .]
    fmi3ExitInitializationMode        [.   x   .   .   .   .   .   .]
    // Event Mode (not offered: hasEventMode = false).
    fmi3EnterEventMode                [.   .   .   .   .   .   .   x]
    // Super state Initialized (2.3.4).
    fmi3Terminate                     [.   .   x   x   .   .   x   x]
    fmi3Reset                         [x   x   x   x   x   x   x   x]
    // Instantiated: start values; Terminated: final values (for debugging only after an error).
    fmi3GetFloat32                    [x   x   x   x   x   x   x   x]
    fmi3GetFloat64                    [x   x   x   x   x   x   x   x]
    fmi3GetInt8                       [x   x   x   x   x   x   x   x]
    fmi3GetUInt8                      [x   x   x   x   x   x   x   x]
    fmi3GetInt16                      [x   x   x   x   x   x   x   x]
    fmi3GetUInt16                     [x   x   x   x   x   x   x   x]
    fmi3GetInt32                      [x   x   x   x   x   x   x   x]
    fmi3GetUInt32                     [x   x   x   x   x   x   x   x]
    fmi3GetInt64                      [x   x   x   x   x   x   x   x]
    fmi3GetUInt64                     [x   x   x   x   x   x   x   x]
    fmi3GetBoolean                    [x   x   x   x   x   x   x   x]
    fmi3GetString                     [x   x   x   x   x   x   x   x]
    fmi3GetBinary                     [x   x   x   x   x   x   x   x]
    // Clocks (not offered).
    fmi3GetClock                      [x   x   x   x   x   x   x   x]
    // Step Mode: inputs and tunable parameters only (4.2.1).
    fmi3SetFloat32                    [x   x   x   x   .   .   x   x]
    fmi3SetFloat64                    [x   x   x   x   .   .   x   x]
    fmi3SetInt8                       [x   x   x   x   .   .   x   .]
    fmi3SetUInt8                      [x   x   x   x   .   .   x   .]
    fmi3SetInt16                      [x   x   x   x   .   .   x   .]
    fmi3SetUInt16                     [x   x   x   x   .   .   x   .]
    fmi3SetInt32                      [x   x   x   x   .   .   x   .]
    fmi3SetUInt32                     [x   x   x   x   .   .   x   .]
    fmi3SetInt64                      [x   x   x   x   .   .   x   .]
    fmi3SetUInt64                     [x   x   x   x   .   .   x   .]
    fmi3SetBoolean                    [x   x   x   x   .   .   x   .]
    fmi3SetString                     [x   x   x   x   .   .   x   .]
    fmi3SetBinary                     [x   x   x   x   .   .   x   .]
    // Clocks (not offered).
    fmi3SetClock                      [x   x   x   x   x   x   x   x]
    // Before fmi3ExitInitializationMode the initial dependencies, after it the others (2.2.10).
    fmi3GetNumberOfVariableDependencies [x   x   x   x   x   x   x   x]
    fmi3GetVariableDependencies       [x   x   x   x   x   x   x   x]
    // Super state FMU State Settable (2.3.1).
    fmi3GetFMUState                   [x   x   x   x   x   x   x   x]
    fmi3SetFMUState                   [x   x   x   x   x   x   x   x]
    fmi3FreeFMUState                  [x   x   x   x   x   x   x   x]
    fmi3SerializedFMUStateSize        [x   x   x   x   x   x   x   x]
    fmi3SerializeFMUState             [x   x   x   x   x   x   x   x]
    fmi3DeserializeFMUState           [x   x   x   x   x   x   x   x]
    fmi3GetDirectionalDerivative      [.   x   x   x   x   x   x   x]
    fmi3GetAdjointDerivative          [.   x   x   x   x   x   x   x]
    // Configuration Mode (not offered: no structural parameters).
    fmi3EnterConfigurationMode        [x   x   x   x   x   x   x   x]
    fmi3ExitConfigurationMode         [x   x   x   x   x   x   x   x]
    // Clocks (not offered).
    fmi3GetIntervalDecimal            [x   x   x   x   x   x   x   x]
    fmi3GetIntervalFraction           [x   x   x   x   x   x   x   x]
    fmi3GetShiftDecimal               [x   x   x   x   x   x   x   x]
    fmi3GetShiftFraction              [x   x   x   x   x   x   x   x]
    fmi3SetIntervalDecimal            [x   x   x   x   x   x   x   x]
    fmi3SetIntervalFraction           [x   x   x   x   x   x   x   x]
    fmi3SetShiftDecimal               [x   x   x   x   x   x   x   x]
    fmi3SetShiftFraction              [x   x   x   x   x   x   x   x]
    // Event Mode (not offered).
    fmi3EvaluateDiscreteStates        [x   x   x   x   x   x   x   x]
    fmi3UpdateDiscreteStates          [.   .   .   .   .   .   x   .]
    // Model exchange (not offered).
    fmi3EnterContinuousTimeMode       [.   .   .   .   .   .   x   .]
    fmi3CompletedIntegratorStep       [.   .   .   .   .   .   .   x]
    fmi3SetTime                       [.   .   .   .   .   .   x   x]
    fmi3SetContinuousStates           [.   .   .   .   .   .   .   x]
    fmi3GetContinuousStateDerivatives [.   x   .   .   x   x   x   x]
    fmi3GetEventIndicators            [.   x   .   .   x   x   x   x]
    fmi3GetContinuousStates           [.   x   .   .   x   x   x   x]
    fmi3GetNominalsOfContinuousStates [.   x   .   .   x   x   x   x]
    fmi3GetNumberOfEventIndicators    [x   x   x   x   x   x   x   x]
    fmi3GetNumberOfContinuousStates   [x   x   x   x   x   x   x   x]
    // Event Mode (not offered).
    fmi3EnterStepMode                 [x   x   x   x   x   x   x   x]
    // Step Mode (4.2.1) and Terminated (2.3.8).
    fmi3GetOutputDerivatives          [.   .   x   x   x   x   .   .]
    fmi3DoStep                        [.   .   x   x   .   .   .   .]
    // Scheduled execution (not offered).
    fmi3ActivateModelPartition        [x   x   x   x   x   x   x   x]
}

impl Function {
    /// Whether the function belongs to `interface`: the functions of the other interface
    /// only are refused first ("not supported"), whatever the state, since an instance of one
    /// interface never enters the other's states. (Co-simulation here has no Event Mode, so
    /// FMI 3.0's Event Mode functions belong to Model Exchange alone.)
    #[must_use]
    #[inline]
    pub const fn serves(self, interface: Interface) -> bool {
        use Function::*;
        let model_exchange_only = matches!(
            self,
            fmi2EnterEventMode
                | fmi2NewDiscreteStates
                | fmi2EnterContinuousTimeMode
                | fmi2CompletedIntegratorStep
                | fmi2SetTime
                | fmi2SetContinuousStates
                | fmi2GetDerivatives
                | fmi2GetEventIndicators
                | fmi2GetContinuousStates
                | fmi2GetNominalsOfContinuousStates
                | fmi3EnterEventMode
                | fmi3UpdateDiscreteStates
                | fmi3EnterContinuousTimeMode
                | fmi3CompletedIntegratorStep
                | fmi3SetTime
                | fmi3SetContinuousStates
                | fmi3GetContinuousStateDerivatives
                | fmi3GetEventIndicators
                | fmi3GetContinuousStates
                | fmi3GetNominalsOfContinuousStates
                | fmi3GetNumberOfEventIndicators
                | fmi3GetNumberOfContinuousStates
        );
        let co_simulation_only = matches!(
            self,
            fmi2SetRealInputDerivatives
                | fmi2GetRealOutputDerivatives
                | fmi2DoStep
                | fmi2CancelStep
                | fmi2GetStatus
                | fmi2GetRealStatus
                | fmi2GetIntegerStatus
                | fmi2GetBooleanStatus
                | fmi2GetStringStatus
                | fmi3EnterStepMode
                | fmi3GetOutputDerivatives
                | fmi3DoStep
        );
        match interface {
            Interface::CoSimulation => !model_exchange_only,
            Interface::ModelExchange => !co_simulation_only,
        }
    }
}

impl std::fmt::Display for Function {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_of_both_headers_has_a_row() {
        let count = |prefix: &str| {
            Function::ALL
                .iter()
                .filter(|f| f.name().starts_with(prefix))
                .count()
        };
        // fmi2Functions.h declares 44 functions, fmi3Functions.h 75.
        assert_eq!(count("fmi2"), 44);
        assert_eq!(count("fmi3"), 75);
        assert_eq!(Function::ALL.len(), 44 + 75);
    }

    #[test]
    fn a_row_holds_exactly_its_marked_states() {
        let step = Function::fmi2DoStep.allowed();
        assert_eq!(step.states().collect::<Vec<_>>(), [LifeState::StepMode]);
        let terminate = Function::fmi2Terminate.allowed();
        assert_eq!(
            terminate.states().collect::<Vec<_>>(),
            [
                LifeState::StepMode,
                LifeState::StepFailed,
                LifeState::EventMode,
                LifeState::ContinuousTimeMode
            ]
        );
        let set_states = Function::fmi3SetContinuousStates.allowed();
        assert_eq!(
            set_states.states().collect::<Vec<_>>(),
            [LifeState::ContinuousTimeMode]
        );
        assert_eq!(Function::fmi2CancelStep.allowed(), Allowed::NONE);
        assert_eq!(Function::fmi3Reset.allowed(), Allowed::ANY);
        assert_eq!(Allowed::ANY.states().count(), LifeState::ALL.len());
    }

    #[test]
    fn each_interface_has_its_own_functions() {
        use Interface::{CoSimulation, ModelExchange};
        assert!(Function::fmi2DoStep.serves(CoSimulation));
        assert!(!Function::fmi2DoStep.serves(ModelExchange));
        assert!(!Function::fmi3GetContinuousStateDerivatives.serves(CoSimulation));
        assert!(Function::fmi3GetContinuousStateDerivatives.serves(ModelExchange));
        // The common functions serve both.
        for f in [
            Function::fmi2GetReal,
            Function::fmi3GetDirectionalDerivative,
        ] {
            assert!(f.serves(CoSimulation) && f.serves(ModelExchange), "{f}");
        }
        // A Model Exchange function is never allowed in a co-simulation state, nor the other
        // way round (but for those allowed everywhere, such as the counts).
        for f in Function::ALL.iter().filter(|f| f.allowed() != Allowed::ANY) {
            if !f.serves(CoSimulation) {
                assert!(!f.allowed().contains(LifeState::StepMode), "{f}");
            }
            if !f.serves(ModelExchange) {
                assert!(!f.allowed().contains(LifeState::EventMode), "{f}");
            }
        }
    }
}
