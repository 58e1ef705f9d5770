//! One FMU instance of a model, independent of the FMI version: the life cycle, the variables'
//! values, stepping, FMU state and logging. The adapters (`fmi2`, `fmi3`) only translate calls
//! into these methods.

use crate::fmu_state;
use crate::logging::{CallResult, Category, LogFilter, LogSink, Status};
use crate::model::{Notice, StepFailure, TandemModel};
use crate::resources::Resources;
use crate::saved_states::SavedStates;
use crate::state_machine::Function;
use crate::variables::{self, Binding, Causality, Kind, Variable};
use serde::{Deserialize, Serialize};
use std::ffi::{c_void, CString};

pub mod exchange;

/// The life-cycle states of a co-simulation instance (FMI 2.0 section 4.2.4, FMI 3.0 section
/// 4.2), the ones this layer implements; [`crate::state_machine`] maps them onto each
/// standard's states and says which function is allowed in which.
///
/// The declaration order is the order of the serialized FMU state and of the table columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum LifeState {
    /// After instantiation (and reset): parameters and inputs may be set.
    Instantiated,
    /// Between enter- and exitInitializationMode.
    InitializationMode,
    /// Stepping (FMI 2.0 stepComplete, FMI 3.0 Step Mode).
    StepMode,
    /// After a step returned Discard, in FMI 2.0 (stepFailed): reading, the status functions,
    /// restoring a state, terminate and reset remain. (In FMI 3.0 the instance stays in
    /// StepMode, as the standard has Discard leave it where it was.)
    StepFailed,
    /// After terminate: reading, FMU state, reset and free.
    Terminated,
    /// After an error: reading (for debugging), FMU state, reset and free.
    Error,
    /// Model Exchange: at an event (and right after initialization), where the discrete
    /// states are updated (FMI 2.0 section 3.2.3, FMI 3.0 section 3.2).
    EventMode,
    /// Model Exchange: between events, while the importer integrates the continuous states.
    ContinuousTimeMode,
}

impl LifeState {
    /// Every state, in the order of the columns of the [`crate::state_machine`] tables.
    pub const ALL: [LifeState; 8] = [
        LifeState::Instantiated,
        LifeState::InitializationMode,
        LifeState::StepMode,
        LifeState::StepFailed,
        LifeState::Terminated,
        LifeState::Error,
        LifeState::EventMode,
        LifeState::ContinuousTimeMode,
    ];

    /// The state's bit in a [`crate::state_machine::Allowed`] set.
    #[inline]
    pub(crate) const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Relative tolerance of the check that the master's communication point is the instance's
/// time: masters that count time in integer nanoseconds or accumulate t += h land within it.
const TIME_TOLERANCE: f64 = 1e-9;

/// What [`TIME_TOLERANCE`] is relative to: the largest of a communication point, the
/// instance's time and the step.
fn time_scale(current: f64, time: f64, step: f64) -> f64 {
    current.abs().max(time.abs()).max(step.abs())
}

/// The FMI version an instance answers, where the standards' semantics differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

/// The interface an instance was instantiated for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    /// Co-simulation: the FMU integrates with its own solver (DoStep).
    CoSimulation,
    /// Model Exchange: the importer integrates the continuous states.
    ModelExchange,
}

/// Everything an FMU state holds: the instance less its name and its logging.
#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Snapshot<M: TandemModel> {
    state: LifeState,
    interface: Interface,
    params: M::Parameters,
    inputs: M::Inputs,
    /// The model, from the first preview or initialization on.
    model: Option<M>,
    /// Whether `model` follows from the current `params`.
    fresh: bool,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// Whether the model asked the master to end the simulation (fmi2Terminated,
    /// fmi3DoStep's terminateSimulation).
    terminate_requested: bool,
}

impl<M: TandemModel> Clone for Snapshot<M> {
    fn clone(&self) -> Self {
        Snapshot {
            state: self.state,
            interface: self.interface,
            params: self.params.clone(),
            inputs: self.inputs,
            model: self.model.clone(),
            fresh: self.fresh,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            terminate_requested: self.terminate_requested,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.state = source.state;
        self.interface = source.interface;
        self.params.clone_from(&source.params);
        self.inputs = source.inputs;
        self.model.clone_from(&source.model);
        self.fresh = source.fresh;
        self.start_time = source.start_time;
        self.stop_time = source.stop_time;
        self.time = source.time;
        self.terminate_requested = source.terminate_requested;
    }
}

impl<M: TandemModel> Snapshot<M> {
    fn at_start(interface: Interface) -> Self {
        Snapshot {
            state: LifeState::Instantiated,
            interface,
            params: M::Parameters::default(),
            inputs: M::Inputs::default(),
            model: None,
            fresh: false,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            terminate_requested: false,
        }
    }

    /// Whether the restored fields are consistent with each other and with the table.
    pub(crate) fn check(&self) -> Result<(), String> {
        if !(self.time.is_finite() && self.start_time.is_finite()) {
            return Err("the time is not finite".to_owned());
        }
        if self.stop_time.is_some_and(|t| !t.is_finite()) {
            return Err("the stop time is not finite".to_owned());
        }
        for v in M::variables() {
            let value = match v.binding {
                Binding::Parameter { get, .. } => get(&self.params),
                Binding::Input { get, .. } => get(&self.inputs),
                // Text has no range; the model checks what it made of it (check_restored).
                Binding::Output(_)
                | Binding::Calculated(_)
                | Binding::Local(_)
                | Binding::Text { .. } => continue,
            };
            if let Some(problem) = v.check_range(value) {
                return Err(problem);
            }
        }
        let needs_model = matches!(
            self.state,
            LifeState::StepMode
                | LifeState::StepFailed
                | LifeState::Terminated
                | LifeState::EventMode
                | LifeState::ContinuousTimeMode
        );
        let states_of = |interface| match self.state {
            LifeState::StepMode | LifeState::StepFailed => interface == Interface::CoSimulation,
            LifeState::EventMode | LifeState::ContinuousTimeMode => {
                interface == Interface::ModelExchange
            }
            _ => true,
        };
        if !states_of(self.interface) {
            return Err(format!(
                "state {:?} is not a state of {:?}",
                self.state, self.interface
            ));
        }
        match &self.model {
            Some(model) => model.check_restored(),
            None if needs_model => Err(format!("no model in state {:?}", self.state)),
            None => Ok(()),
        }
    }
}

/// One instance of a model `M`.
///
/// Its methods do not check the life-cycle state: the adapters check every call against the
/// standard's table first ([`Instance::check_call`]); each method says where it belongs.
pub struct Instance<M: TandemModel> {
    name: String,
    version: Version,
    interface: Interface,
    sink: LogSink,
    filter: LogFilter,
    now: Snapshot<M>,
    /// The FMU states handed to the master; freed with the instance at the latest.
    saved: SavedStates<M>,
    /// The FMU's resources folder as the importer gave it at instantiation: a property of
    /// the instance, like its name, not of its state (a state restored in another process
    /// reads that process's folder, if it reads at all).
    resources: Resources,
    /// The texts the last GetString returned: the standards let the master read them until
    /// its next call to the instance.
    returned_texts: Vec<CString>,
    /// How many continuous states and event indicators the model has, counted once: counting
    /// them in the variable table on every Model Exchange call read the whole table each time
    /// (a table past the first-level cache doubled the cost of a derivative evaluation).
    exchange_counts: (usize, usize),
}

impl<M: TandemModel> Instance<M> {
    /// A new instance called `name`, answering FMI `version` for `interface`, in the
    /// Instantiated state, with every variable at its start value.
    #[must_use]
    pub fn new(
        name: &str,
        version: Version,
        interface: Interface,
        logging_on: bool,
        sink: LogSink,
    ) -> Self {
        Instance {
            name: name.to_owned(),
            version,
            interface,
            sink,
            filter: LogFilter::at_instantiation(logging_on),
            now: Snapshot::at_start(interface),
            saved: SavedStates::default(),
            resources: Resources::NotGiven,
            returned_texts: Vec::new(),
            exchange_counts: (
                exchange::state_count::<M>(),
                exchange::indicator_count::<M>(),
            ),
        }
    }

    /// The same instance with the FMU's resources folder as the importer gave it.
    #[must_use]
    pub fn with_resources(mut self, resources: Resources) -> Self {
        self.resources = resources;
        self
    }

    /// The FMU's resources folder as the importer gave it at instantiation.
    #[must_use]
    pub fn resources(&self) -> &Resources {
        &self.resources
    }

    /// The interface the instance was instantiated for.
    #[must_use]
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// The instance name given at instantiation.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The current life-cycle state.
    #[must_use]
    pub fn life_state(&self) -> LifeState {
        self.now.state
    }

    /// The current communication point (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.now.time
    }

    // ---- logging -------------------------------------------------------------------------

    /// Sends `message` to the master if its category is switched on.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if self.filter.reports(category) {
            (self.sink)(status, category, message);
        }
    }

    /// Logs an error and returns the error status, for `return Err(self.fail(..))`.
    pub fn fail(&self, message: &str) -> Status {
        self.log(Status::Error, Category::Error, message);
        Status::Error
    }

    /// SetDebugLogging, see [`LogFilter::switch`].
    ///
    /// # Errors
    /// A category that is not in the modelDescription; the filter is then left unchanged.
    pub fn set_debug_logging<'a>(
        &mut self,
        function: &str,
        logging_on: bool,
        categories: impl IntoIterator<Item = &'a str>,
    ) -> CallResult {
        match self.filter.switch(logging_on, categories) {
            Ok(()) => Ok(Status::Ok),
            Err(message) => Err(self.fail(&format!("{function}: {message}"))),
        }
    }

    // ---- life cycle ----------------------------------------------------------------------

    /// The check every exported function makes first ([`crate::ffi::with_instance`]): whether
    /// `function` may be called in the current state, by the standard's table
    /// ([`crate::state_machine`]). A refusal is logged as "Illegal call sequence" and changes
    /// nothing.
    ///
    /// # Errors
    /// The call is not allowed in the current state.
    #[inline]
    pub fn check_call(&self, function: Function) -> Result<(), Status> {
        if !function.serves(self.interface) {
            return Err(self.other_interface(function));
        }
        if function.allowed().contains(self.now.state) {
            Ok(())
        } else {
            Err(self.illegal_call(function))
        }
    }

    #[cold]
    #[inline(never)]
    fn other_interface(&self, function: Function) -> Status {
        let what = match self.interface {
            Interface::CoSimulation => "co-simulation",
            Interface::ModelExchange => "Model Exchange",
        };
        let offered = if M::MODEL_EXCHANGE {
            ""
        } else {
            " (this FMU implements co-simulation only)"
        };
        self.fail(&format!(
            "{function}: not supported: the instance was instantiated for {what}{offered}"
        ))
    }

    #[cold]
    #[inline(never)]
    fn illegal_call(&self, function: Function) -> Status {
        self.fail(&format!(
            "{function}: Illegal call sequence ({function} is not allowed in state {:?})",
            self.now.state
        ))
    }

    /// The experiment (fmi2SetupExperiment, the arguments of fmi3EnterInitializationMode):
    /// the start time becomes the current communication point; a stop time, when given, is
    /// the last communication point a step may reach.
    ///
    /// Belongs to the Instantiated state.
    ///
    /// # Errors
    /// A non-finite start or stop time, or a stop time before the start time.
    pub fn setup_experiment(
        &mut self,
        function: &str,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        if !start_time.is_finite() {
            return Err(self.fail(&format!(
                "{function}: startTime = {start_time} is not finite"
            )));
        }
        if let Some(stop) = stop_time.filter(|&stop| !(stop.is_finite() && stop >= start_time)) {
            return Err(self.fail(&format!(
                "{function}: stopTime = {stop} must be finite and >= startTime = {start_time}"
            )));
        }
        self.now.start_time = start_time;
        self.now.stop_time = stop_time;
        self.now.time = start_time;
        Ok(Status::Ok)
    }

    /// Enter initialization mode (from the Instantiated state).
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.now.state = LifeState::InitializationMode;
        self.log(Status::Ok, Category::Events, "Entered initialization mode");
        Ok(Status::Ok)
    }

    /// Exit initialization mode: validates the parameters, puts the model at its initial
    /// conditions and computes the calculated parameters.
    ///
    /// Belongs to initialization mode.
    ///
    /// # Errors
    /// Parameters that do not describe a valid model (the instance is then in the Error
    /// state).
    pub fn exit_initialization_mode(&mut self, function: &str) -> CallResult {
        let notice = match self.rebuild() {
            Ok(notice) => notice,
            Err(message) => {
                self.now.state = LifeState::Error;
                return Err(self.fail(&format!("{function}: {message}")));
            }
        };
        self.now.state = match self.interface {
            Interface::CoSimulation => LifeState::StepMode,
            Interface::ModelExchange => LifeState::EventMode,
        };
        self.log(Status::Ok, Category::Events, "Exited initialization mode");
        Ok(self.notify(notice))
    }

    /// Logs a notice under logStatusWarning: the call succeeded and the user should know
    /// something; its status is the notice's.
    fn notify(&self, notice: Option<Notice>) -> Status {
        match notice {
            Some(Notice::Log(message)) => {
                self.log(Status::Warning, Category::Warning, &message);
                Status::Ok
            }
            Some(Notice::Warning(message)) => {
                self.log(Status::Warning, Category::Warning, &message);
                Status::Warning
            }
            None => Status::Ok,
        }
    }

    /// The model from the current parameters at the start time.
    fn rebuild(&mut self) -> Result<Option<Notice>, String> {
        let (model, notice) = M::initialize_with(&self.now.params, &self.resources)?;
        self.now.model = Some(model);
        self.now.time = self.now.start_time;
        self.now.fresh = true;
        self.now.terminate_requested = false;
        Ok(notice)
    }

    /// Terminate (from step mode or, in FMI 2.0, the stepFailed state).
    pub fn terminate(&mut self) -> CallResult {
        self.now.state = LifeState::Terminated;
        self.log(Status::Ok, Category::Events, "Terminated");
        Ok(Status::Ok)
    }

    /// Reset: back to the state right after instantiation, every variable at its start
    /// value (the logging settings stay).
    pub fn reset(&mut self) -> CallResult {
        self.now = Snapshot::at_start(self.interface);
        self.log(Status::Ok, Category::Events, "Reset");
        Ok(Status::Ok)
    }

    // ---- stepping ------------------------------------------------------------------------

    /// DoStep: integrates from `current` to `current + step` with the inputs as set now.
    ///
    /// Allocates nothing unless it has to log.
    ///
    /// Belongs to step mode.
    ///
    /// # Errors
    /// A communication point that is not the instance's time, a step that is not finite and
    /// positive, a step past the stop time, a step the model
    /// discards (Discard: the instance stays at the last successful time; in FMI 2.0 it is then
    /// in the stepFailed state), or a step the model cannot take (Error state).
    pub fn do_step(&mut self, function: &str, current: f64, step: f64) -> CallResult {
        let time = self.now.time;
        // A master that adds up its steps as the instance does passes its time to the bit:
        // the common case costs a comparison.
        let on_time = (current == time && current.is_finite()) || self.near_time(current, step);
        if !on_time {
            return Err(self.fail(&format!(
                "{function}: Expected currentCommunicationPoint = {time} but was {current}"
            )));
        }
        if !(step.is_finite() && step > 0.0) {
            return Err(self.fail(&format!(
                "{function}: communicationStepSize = {step} must be a finite number > 0"
            )));
        }
        if let Some(stop) = self.now.stop_time {
            let scale = time_scale(current, time, step).max(stop.abs());
            if current + step > stop + TIME_TOLERANCE * scale {
                return Err(self.fail(&format!(
                    "{function}: a step from {current} by {step} would pass stopTime = {stop}"
                )));
            }
        }
        let Some(model) = self.now.model.as_mut() else {
            return Err(self.fail(&format!("{function}: the model was never initialized")));
        };
        // The inputs by reference, not a copy: a fresh copy is read back before its stores
        // have landed (a stalled load on every step).
        match model.step(step, &self.now.inputs) {
            Ok(report) => {
                self.now.time = current + step;
                // A request to end belongs to the discarded step that made it.
                self.now.terminate_requested = false;
                Ok(self.notify(report.notice))
            }
            Err(StepFailure::Discard { message, terminate }) => {
                if self.version == Version::Fmi2 {
                    self.now.state = LifeState::StepFailed;
                }
                self.now.terminate_requested = terminate;
                self.log(
                    Status::Discard,
                    Category::Discard,
                    &format!(
                        "{function}: step from t = {current} by {step} discarded, the outputs stay \
                         at t = {current}: {message}"
                    ),
                );
                Err(Status::Discard)
            }
            Err(StepFailure::Error(message)) => {
                self.now.state = LifeState::Error;
                Err(self.fail(&format!("{function} at t = {current}: {message}")))
            }
        }
    }

    /// Whether a communication point other than the instance's time is that time to round-off
    /// (relative to the largest of the two and the step). Written so that a NaN point counts as
    /// a mismatch; an infinite one would pass the scaled tolerance, so finiteness is asked
    /// first.
    #[cold]
    fn near_time(&self, current: f64, step: f64) -> bool {
        let time = self.now.time;
        current.is_finite()
            && (current - time).abs() <= TIME_TOLERANCE * time_scale(current, time, step)
    }

    /// Whether the model asked the master to end the simulation (at a discarded step).
    #[must_use]
    pub fn terminate_requested(&self) -> bool {
        self.now.terminate_requested
    }

    // ---- variables -----------------------------------------------------------------------

    /// The variable with value reference `vr` if it has type `kind` (enumerations match any
    /// enumeration).
    fn variable(
        &self,
        function: &str,
        vr: u32,
        kind: Kind,
    ) -> Result<&'static Variable<M>, Status> {
        let Some(v) = variables::variable::<M>(vr) else {
            return Err(self.fail(&format!(
                "{function}: unknown value reference {vr} (valid: 0 to {})",
                M::variables().len() - 1
            )));
        };
        if v.kind.same_accessor(kind) {
            Ok(v)
        } else {
            Err(self.fail(&format!(
                "{function}: variable {} (value reference {vr}) is of type {}, not {}",
                v.name,
                kind_name(v.kind, self.version),
                kind_name(kind, self.version)
            )))
        }
    }

    /// Reads the values of `vrs` of type `kind` (as f64) into `store(i, value)`.
    ///
    /// Before initialization mode (which FMI 3.0 allows, for start values) only parameters and
    /// inputs have values.
    ///
    /// # Errors
    /// An unknown value reference or one of another type, a variable without a value yet, or
    /// (in initialization mode) parameters that do not describe a valid model.
    pub fn get(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[u32],
        mut store: impl FnMut(usize, f64),
    ) -> CallResult {
        if self.now.state == LifeState::InitializationMode && !self.now.fresh {
            // In initialization mode the outputs and calculated parameters follow the
            // parameters as they are set so far.
            self.rebuild()
                .map_err(|message| self.fail(&format!("{function}: {message}")))?;
        }
        // The outputs cost one evaluation of the model: computed once, and only when an output
        // is asked for (not for parameters, inputs or calculated parameters).
        let mut outputs = None;
        for (i, &vr) in vrs.iter().enumerate() {
            let v = self.variable(function, vr, kind)?;
            if matches!(v.binding, Binding::Output(_)) && outputs.is_none() {
                outputs = self.now.model.as_ref().map(|m| m.outputs(&self.now.inputs));
            }
            let value = match (v.binding, &self.now.model, &outputs) {
                (Binding::Parameter { get, .. }, _, _) => get(&self.now.params),
                (Binding::Input { get, .. }, _, _) => get(&self.now.inputs),
                (Binding::Output(get), _, Some(outputs)) => get(outputs),
                (Binding::Calculated(get), Some(model), _) => get(model),
                (Binding::Local(get), Some(model), _) => get(model, &self.now.inputs),
                // The accessor's kind was checked against the variable's: text never gets here.
                (Binding::Text { .. }, _, _) => {
                    return Err(self.fail(&format!("{function}: {} is a String", v.name)))
                }
                _ => {
                    return Err(self.fail(&format!(
                        "{function}: {} has no value yet: the FMU computes it from valid \
                         parameters, from initialization mode on",
                        v.name
                    )))
                }
            };
            store(i, value);
        }
        Ok(Status::Ok)
    }

    /// Sets the variables `vrs` of type `kind` to `value(i)` (as f64).
    ///
    /// # Errors
    /// An unknown value reference or one of another type, a value
    /// outside the variable's min/max (or NaN), a parameter after initialization, or a
    /// variable the FMU computes. The values before the refused one are set.
    pub fn set(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[u32],
        value: impl Fn(usize) -> f64,
    ) -> CallResult {
        for (i, &vr) in vrs.iter().enumerate() {
            let v = self.variable(function, vr, kind)?;
            self.set_one(function, v, value(i))?;
        }
        Ok(Status::Ok)
    }

    fn set_one(&mut self, function: &str, v: &Variable<M>, value: f64) -> Result<(), Status> {
        if let Some(problem) = v.check_range(value) {
            return Err(self.fail(&format!("{function}: {problem}")));
        }
        match v.binding {
            Binding::Input { set, .. } => set(&mut self.now.inputs, value),
            Binding::Parameter { set, .. } => self.set_parameter(function, v, |p| set(p, value))?,
            _ => return Err(self.fail(&not_settable(function, v))),
        }
        Ok(())
    }

    /// Changes the parameters through `v`'s setter `change` while they may still change
    /// (until initialization ends); later, `v` is refused as not settable.
    fn set_parameter(
        &mut self,
        function: &str,
        v: &Variable<M>,
        change: impl FnOnce(&mut M::Parameters),
    ) -> Result<(), Status> {
        if !matches!(
            self.now.state,
            LifeState::Instantiated | LifeState::InitializationMode
        ) {
            return Err(self.fail(&not_settable(function, v)));
        }
        change(&mut self.now.params);
        self.now.fresh = false;
        Ok(())
    }

    /// GetString: the values of the String variables `vrs`, as C strings the master may read
    /// until its next call to this instance (both standards say so).
    ///
    /// # Errors
    /// An unknown value reference or one of another type; nothing is returned then.
    pub fn get_texts(&mut self, function: &str, vrs: &[u32]) -> Result<&[CString], Status> {
        self.returned_texts.clear();
        for &vr in vrs {
            let v = self.variable(function, vr, Kind::String)?;
            let Binding::Text { get, .. } = v.binding else {
                return Err(self.fail(&format!("{function}: {} is not text", v.name)));
            };
            let text = crate::ffi::c_string(get(&self.now.params));
            self.returned_texts.push(text);
        }
        Ok(&self.returned_texts)
    }

    /// SetString: the String parameters `vrs` become `values` (one each).
    ///
    /// # Errors
    /// An unknown value reference or one of another type, or a parameter after
    /// initialization (String parameters are fixed). The values before the refused one are
    /// set.
    pub fn set_texts(&mut self, function: &str, vrs: &[u32], values: &[&str]) -> CallResult {
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.variable(function, vr, Kind::String)?;
            match v.binding {
                Binding::Text { set, .. } => self.set_parameter(function, v, |p| set(p, value))?,
                _ => return Err(self.fail(&not_settable(function, v))),
            }
        }
        Ok(Status::Ok)
    }

    /// Puts the instance into the Error state after an internal failure (a caught panic), so
    /// that only what the standards allow after an error remains (reading for debugging, FMU
    /// state, reset, free).
    pub fn poison(&mut self) {
        self.now.state = LifeState::Error;
    }

    /// The last communication point reached (fmi2LastSuccessfulTime, fmi3's lastSuccessfulTime).
    #[must_use]
    pub fn last_successful_time(&self) -> f64 {
        self.now.time
    }

    // ---- FMU state ---------------------------------------------------------------------------

    /// A copy of the complete state (fmi2GetFMUstate, fmi3GetFMUState).
    #[must_use]
    pub fn snapshot(&self) -> Snapshot<M> {
        self.log(Status::Ok, Category::Events, "FMU state saved");
        self.now.clone()
    }

    /// Makes `saved` the instance's state (fmi2SetFMUstate, fmi3SetFMUState).
    pub fn restore(&mut self, saved: &Snapshot<M>) -> CallResult {
        self.same_interface(saved, || "the FMU state".to_owned())?;
        self.now.clone_from(saved);
        Ok(self.restored())
    }

    /// The refusal of a state that an instance of the other interface saved, `what` naming it
    /// in the message.
    fn same_interface(&self, saved: &Snapshot<M>, what: impl FnOnce() -> String) -> CallResult {
        if saved.interface == self.interface {
            return Ok(Status::Ok);
        }
        Err(self.fail(&format!(
            "{} was saved by a {:?} instance, this one is {:?}",
            what(),
            saved.interface,
            self.interface
        )))
    }

    /// Logs that the state now in place was restored.
    fn restored(&self) -> Status {
        self.log(
            Status::Ok,
            Category::Events,
            &format!(
                "FMU state restored: t = {}, state {:?}",
                self.now.time, self.now.state
            ),
        );
        Status::Ok
    }

    // ---- FMU states held for the master (see [`SavedStates`]) --------------------------------

    /// GetFMUState: the complete state saved into `handle` when that is one of this
    /// instance's states (as both standards say), else into a new one; its handle.
    pub fn save_state(&mut self, handle: *mut c_void) -> *mut c_void {
        let handle = match self.saved.get_mut(handle) {
            Some(existing) => {
                existing.clone_from(&self.now);
                handle
            }
            None => self.saved.keep(self.now.clone()),
        };
        self.log(Status::Ok, Category::Events, "FMU state saved");
        handle
    }

    /// DeserializeFMUState's last part: `snapshot` kept in `handle` when that is one of this
    /// instance's states, else in a new one; its handle.
    pub fn keep_state(&mut self, handle: *mut c_void, snapshot: Snapshot<M>) -> *mut c_void {
        match self.saved.get_mut(handle) {
            Some(existing) => {
                *existing = snapshot;
                handle
            }
            None => self.saved.keep(snapshot),
        }
    }

    /// The saved state behind `handle`, or a logged refusal naming `argument` of `function`.
    ///
    /// # Errors
    /// A handle that is not one of this instance's states.
    pub fn saved_state(
        &self,
        function: &str,
        argument: &str,
        handle: *mut c_void,
    ) -> Result<&Snapshot<M>, Status> {
        self.saved
            .get(handle)
            .ok_or_else(|| self.not_a_state(function, argument, handle))
    }

    /// SetFMUState: the saved state behind `handle` becomes the instance's state.
    ///
    /// # Errors
    /// A handle that is not one of this instance's states.
    pub fn restore_state(
        &mut self,
        function: &str,
        argument: &str,
        handle: *mut c_void,
    ) -> CallResult {
        let Some(saved) = self.saved.get(handle) else {
            return Err(self.not_a_state(function, argument, handle));
        };
        self.same_interface(saved, || format!("{function}: the {argument}"))?;
        self.now.clone_from(saved);
        Ok(self.restored())
    }

    /// FreeFMUState: frees the saved state behind `handle`.
    ///
    /// # Errors
    /// A handle that is not one of this instance's states.
    pub fn free_state(
        &mut self,
        function: &str,
        argument: &str,
        handle: *mut c_void,
    ) -> CallResult {
        if self.saved.free(handle) {
            Ok(Status::Ok)
        } else {
            Err(self.not_a_state(function, argument, handle))
        }
    }

    #[cold]
    fn not_a_state(&self, function: &str, argument: &str, handle: *mut c_void) -> Status {
        self.fail(&format!(
            "{function}: {argument} {handle:?} is not a state of this instance (NULL, freed, \
             made by another instance or not an FMU state; move states between instances \
             by serializing them)"
        ))
    }

    /// The bytes of `saved` in the serialized FMU-state format ([`fmu_state`]).
    #[must_use]
    pub fn serialize(&self, saved: &Snapshot<M>) -> Vec<u8> {
        fmu_state::encode(saved)
    }

    /// A snapshot from serialized bytes.
    ///
    /// # Errors
    /// Bytes that are truncated, corrupted, of another model, another interface or another
    /// format version; the reason is logged.
    pub fn deserialize(&self, function: &str, bytes: &[u8]) -> Result<Snapshot<M>, Status> {
        fmu_state::decode(bytes).map_err(|message| {
            self.fail(&format!(
                "{function}: the {} bytes are not a state of this FMU: {message}",
                bytes.len()
            ))
        })
    }
}

fn not_settable<M: TandemModel>(function: &str, v: &Variable<M>) -> String {
    match v.causality {
        Causality::Parameter => format!(
            "{function}: parameter {} has variability fixed and cannot be set after \
             initialization",
            v.name
        ),
        _ => format!(
            "{function}: {} is computed by the FMU ({}) and cannot be set",
            v.name,
            v.causality.as_str()
        ),
    }
}

/// The name of a type in `version`'s messages: its accessors' type (fmi2GetReal, fmi3GetFloat64).
fn kind_name(kind: Kind, version: Version) -> &'static str {
    match (kind, version) {
        (Kind::Real, Version::Fmi2) => "Real",
        (Kind::Real, Version::Fmi3) => "Float64",
        (Kind::Enumeration(_), Version::Fmi2) => "Integer (Enumeration)",
        (Kind::Enumeration(_), Version::Fmi3) => "Int64 (Enumeration)",
        (Kind::Boolean, _) => "Boolean",
        (Kind::String, _) => "String",
    }
}
