//! One FMU instance, independent of the FMI version: the life cycle, the variables' values,
//! stepping and logging. The adapters (`fmi2`) only translate calls into these methods.

use crate::model::Inputs;
use crate::params::Params;
use crate::variables::{self, Binding, Calculated, Causality, Kind, Variable};
use crate::wing::{Outputs, StepError, Wing};

/// The life-cycle states of a co-simulation slave (FMI 2.0 section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LifeState {
    /// After instantiation (and reset): parameters and inputs may be set.
    Instantiated,
    /// Between enter- and exitInitializationMode.
    InitializationMode,
    /// Stepping.
    StepComplete,
    /// After terminate: only reading, reset and free.
    Terminated,
    /// After an error: only reading, reset and free.
    Error,
}

impl LifeState {
    const fn bit(self) -> u8 {
        match self {
            LifeState::Instantiated => 1,
            LifeState::InitializationMode => 2,
            LifeState::StepComplete => 4,
            LifeState::Terminated => 8,
            LifeState::Error => 16,
        }
    }
}

/// A set of life-cycle states, in which one API function is allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Allowed(u8);

impl Allowed {
    /// Every state.
    pub const ANY: Allowed = Allowed(31);
    /// Only after instantiation.
    pub const INSTANTIATED: Allowed = Allowed(1);
    /// Only in initialization mode.
    pub const INITIALIZATION: Allowed = Allowed(2);
    /// Only while stepping.
    pub const STEPPING: Allowed = Allowed(4);
    /// Where values may be set (fmi2SetXXX).
    pub const SETTABLE: Allowed = Allowed(1 | 2 | 4);
    /// Where values may be read (fmi2GetXXX).
    pub const READABLE: Allowed = Allowed(2 | 4 | 8 | 16);
    /// Where the status of the last step may be asked for (fmi2GetXXXStatus).
    pub const AFTER_STEP: Allowed = Allowed(4 | 8 | 16);

    /// Whether `state` is in the set.
    #[must_use]
    pub fn contains(self, state: LifeState) -> bool {
        self.0 & state.bit() != 0
    }
}

/// The status of an API call, in the order of severity FMI uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok,
    /// Done, but something the user should know about was logged.
    Warning,
    /// Refused: the call was wrong or the model failed; the reason was logged.
    Error,
}

/// The outcome of an API call: `Err` carries the message already logged.
pub type CallResult = Result<Status, Status>;

/// The log categories of the modelDescription.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Life-cycle events.
    Events,
    /// Warnings.
    Warning,
    /// Errors.
    Error,
}

impl Category {
    /// Every category, in the order of the modelDescription.
    pub const ALL: [Category; 3] = [Category::Events, Category::Warning, Category::Error];

    /// The category's name in the modelDescription.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Error => "logStatusError",
        }
    }

    /// The category's description in the modelDescription: what is logged under it.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Category::Events => {
                "Life-cycle events: entering and leaving initialization, termination, reset"
            }
            Category::Warning => {
                "Warnings: flight past the stall angle, no flutter below the search limit"
            }
            Category::Error => "Errors: illegal calls, bad values, invalid parameters, divergence",
        }
    }

    /// The category called `name` in the modelDescription.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn bit(self) -> u8 {
        match self {
            Category::Events => 1,
            Category::Warning => 2,
            Category::Error => 4,
        }
    }
}

/// The name of the pseudo-category that stands for all of [`Category::ALL`] in
/// fmi2SetDebugLogging (listed in the modelDescription after the real ones).
pub const LOG_ALL: &str = "logAll";

/// The description of [`LOG_ALL`] in the modelDescription.
pub const LOG_ALL_DESCRIPTION: &str = "Every message";

/// Where log messages go: the adapter's bridge to the master's callback.
pub type LogSink = Box<dyn Fn(Status, Category, &str)>;

/// Which categories are reported, as a bit set of [`Category`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct LogFilter(u8);

impl LogFilter {
    const ALL: LogFilter = LogFilter(7);

    /// As the Reference FMUs do: errors (and warnings) are always reported after
    /// instantiation; debug events only with loggingOn.
    fn at_instantiation(logging_on: bool) -> Self {
        if logging_on {
            LogFilter::ALL
        } else {
            LogFilter(Category::Warning.bit() | Category::Error.bit())
        }
    }
}

/// Relative tolerance of the check that the master's communication point is the instance's time.
const TIME_TOLERANCE: f64 = 1e-9;

/// One instance of the AeroelasticWing FMU.
pub struct Instance {
    name: String,
    sink: LogSink,
    filter: LogFilter,
    state: LifeState,
    params: Params,
    inputs: Inputs,
    wing: Wing,
    calculated: Calculated,
    /// Whether `wing` and `calculated` follow from the current `params`.
    fresh: bool,
    start_time: f64,
    time: f64,
    stall_warned: bool,
}

impl Instance {
    /// A new instance called `name` in the Instantiated state, with every variable at its
    /// start value.
    #[must_use]
    pub fn new(name: &str, logging_on: bool, sink: LogSink) -> Self {
        let params = Params::default();
        Instance {
            name: name.to_owned(),
            sink,
            filter: LogFilter::at_instantiation(logging_on),
            state: LifeState::Instantiated,
            params,
            inputs: Inputs::default(),
            wing: Wing::new(params).expect("the default parameters are valid"),
            calculated: Calculated::default(),
            fresh: false,
            start_time: 0.0,
            time: 0.0,
            stall_warned: false,
        }
    }

    /// The instance name given at instantiation.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The current life-cycle state.
    #[must_use]
    pub fn life_state(&self) -> LifeState {
        self.state
    }

    /// The current communication point (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The parameters as they are set now.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    // ---- logging -------------------------------------------------------------------------

    /// Sends `message` to the master if its category is switched on.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if self.filter.0 & category.bit() != 0 {
            (self.sink)(status, category, message);
        }
    }

    /// Logs an error and returns the error status, for `return Err(self.fail(..))`.
    pub fn fail(&self, message: &str) -> Status {
        self.log(Status::Error, Category::Error, message);
        Status::Error
    }

    /// fmi2SetDebugLogging (FMI 2.0 section 2.1.5): with no categories `logging_on` switches
    /// every category on or off; with a list it switches only the listed ones (`logAll` stands
    /// for all of them) and leaves the others as they were.
    ///
    /// # Errors
    /// A category that is not in the modelDescription; the filter is then left unchanged.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> CallResult {
        let mut bits = 0;
        for &name in categories {
            bits |= match Category::from_name(name) {
                Some(category) => category.bit(),
                None if name == LOG_ALL => LogFilter::ALL.0,
                None => {
                    let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
                    return Err(self.fail(&format!(
                        "fmi2SetDebugLogging: unknown log category \"{name}\" (known: {}, {LOG_ALL})",
                        known.join(", ")
                    )));
                }
            };
        }
        if categories.is_empty() {
            bits = LogFilter::ALL.0;
        }
        if logging_on {
            self.filter.0 |= bits;
        } else {
            self.filter.0 &= !bits;
        }
        Ok(Status::Ok)
    }

    // ---- life cycle ----------------------------------------------------------------------

    /// Checks that `function` may be called now; logs "Illegal call sequence" if not.
    ///
    /// # Errors
    /// The call is not allowed in the current state.
    pub fn allow(&self, function: &str, allowed: Allowed) -> Result<(), Status> {
        if allowed.contains(self.state) {
            Ok(())
        } else {
            Err(self.fail(&format!(
                "{function}: Illegal call sequence ({function} is not allowed in state {:?})",
                self.state
            )))
        }
    }

    /// fmi2SetupExperiment: the start time becomes the current communication point.
    ///
    /// # Errors
    /// Called outside the Instantiated state, or with a non-finite start time.
    pub fn setup_experiment(&mut self, start_time: f64) -> CallResult {
        self.allow("fmi2SetupExperiment", Allowed::INSTANTIATED)?;
        if !start_time.is_finite() {
            return Err(self.fail(&format!(
                "fmi2SetupExperiment: startTime = {start_time} is not finite"
            )));
        }
        self.start_time = start_time;
        self.time = start_time;
        Ok(Status::Ok)
    }

    /// fmi2EnterInitializationMode.
    ///
    /// # Errors
    /// Called outside the Instantiated state.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.allow("fmi2EnterInitializationMode", Allowed::INSTANTIATED)?;
        self.state = LifeState::InitializationMode;
        self.log(Status::Ok, Category::Events, "Entered initialization mode");
        Ok(Status::Ok)
    }

    /// fmi2ExitInitializationMode: validates the parameters, puts the wing at its initial
    /// conditions and computes the calculated parameters.
    ///
    /// # Errors
    /// Called outside initialization mode, or a parameter that does not describe a wing (the
    /// instance is then in the Error state).
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.allow("fmi2ExitInitializationMode", Allowed::INITIALIZATION)?;
        if let Err(message) = self.rebuild() {
            self.state = LifeState::Error;
            return Err(self.fail(&format!("fmi2ExitInitializationMode: {message}")));
        }
        self.state = LifeState::StepComplete;
        self.log(Status::Ok, Category::Events, "Exited initialization mode");
        if self.calculated.v_flutter == 0.0 {
            let message = format!(
                "No linear flutter below {} m/s: V_flutter = 0 and f_flutter = 0",
                crate::analysis::FLUTTER_SEARCH_LIMIT
            );
            self.log(Status::Warning, Category::Warning, &message);
            return Ok(Status::Warning);
        }
        Ok(Status::Ok)
    }

    /// A wing and calculated parameters from the current parameters at the start time.
    fn rebuild(&mut self) -> Result<(), String> {
        self.wing = Wing::new(self.params).map_err(|e| e.to_string())?;
        self.calculated = variables::calculated_parameters(&self.params).0;
        self.time = self.start_time;
        self.stall_warned = false;
        self.fresh = true;
        Ok(())
    }

    /// fmi2Terminate.
    ///
    /// # Errors
    /// Called outside step mode.
    pub fn terminate(&mut self) -> CallResult {
        self.allow("fmi2Terminate", Allowed::STEPPING)?;
        self.state = LifeState::Terminated;
        self.log(Status::Ok, Category::Events, "Terminated");
        Ok(Status::Ok)
    }

    /// fmi2Reset: back to the state right after instantiation, every variable at its start
    /// value (the logging settings stay).
    pub fn reset(&mut self) -> CallResult {
        self.state = LifeState::Instantiated;
        self.params = Params::default();
        self.inputs = Inputs::default();
        self.wing = Wing::new(self.params).expect("the default parameters are valid");
        self.calculated = Calculated::default();
        self.fresh = false;
        self.start_time = 0.0;
        self.time = 0.0;
        self.stall_warned = false;
        self.log(Status::Ok, Category::Events, "Reset");
        Ok(Status::Ok)
    }

    // ---- stepping ------------------------------------------------------------------------

    /// fmi2DoStep: integrates from `current` to `current + step` with the inputs as set now.
    ///
    /// Allocates nothing unless it has to log.
    ///
    /// # Errors
    /// Called outside step mode, a communication point that is not the instance's time, a
    /// non-positive step, or a diverged solution (then the instance is in the Error state).
    pub fn do_step(&mut self, current: f64, step: f64) -> CallResult {
        self.allow("fmi2DoStep", Allowed::STEPPING)?;
        let scale = current.abs().max(self.time.abs()).max(step.abs());
        // Written so that a NaN communication point counts as a mismatch.
        let on_time = (current - self.time).abs() <= TIME_TOLERANCE * scale;
        if !on_time {
            return Err(self.fail(&format!(
                "fmi2DoStep: Expected currentCommunicationPoint = {} but was {current}",
                self.time
            )));
        }
        if !(step.is_finite() && step > 0.0) {
            return Err(self.fail(&format!(
                "fmi2DoStep: communicationStepSize = {step} must be a finite number > 0"
            )));
        }
        match self.wing.advance(step, self.inputs) {
            Ok(_) => {
                self.time = current + step;
                Ok(self.check_stall())
            }
            Err(e) => Err(self.step_failed(&e)),
        }
    }

    fn step_failed(&mut self, error: &StepError) -> Status {
        self.state = LifeState::Error;
        self.fail(&format!("fmi2DoStep at t = {}: {error}", self.time))
    }

    /// Warns once when |alpha| first exceeds the stall angle.
    fn check_stall(&mut self) -> Status {
        let pitch = self.wing.state().pitch();
        if self.stall_warned || pitch.abs() <= self.params.stall_angle {
            return Status::Ok;
        }
        self.stall_warned = true;
        self.log(
            Status::Warning,
            Category::Warning,
            &format!(
                "At t = {} s |alpha| = {} rad exceeds alpha_stall = {} rad: the linear \
                 aerodynamics are outside their range (warned once)",
                self.time,
                pitch.abs(),
                self.params.stall_angle
            ),
        );
        Status::Warning
    }

    // ---- variables -----------------------------------------------------------------------

    /// The variable with value reference `vr` if it has type `kind` (enumerations match any
    /// enumeration).
    fn variable(&self, function: &str, vr: u32, kind: Kind) -> Result<&'static Variable, Status> {
        let Some(v) = variables::variable(vr) else {
            return Err(self.fail(&format!(
                "{function}: unknown value reference {vr} (valid: 0 to {})",
                variables::COUNT - 1
            )));
        };
        let same = matches!(
            (v.kind, kind),
            (Kind::Real, Kind::Real)
                | (Kind::Boolean, Kind::Boolean)
                | (Kind::Enumeration(_), Kind::Enumeration(_))
        );
        if same {
            Ok(v)
        } else {
            Err(self.fail(&format!(
                "{function}: variable {} (value reference {vr}) is of type {:?}, not {}",
                v.name,
                v.kind,
                kind_name(kind)
            )))
        }
    }

    /// Reads the values of `vrs` of type `kind` (as f64) into `values` through `store`.
    ///
    /// # Errors
    /// Called before initialization mode, an unknown value reference or one of another type, or
    /// (in initialization mode) parameters that do not describe a wing.
    pub fn get(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[u32],
        mut store: impl FnMut(usize, f64),
    ) -> CallResult {
        self.allow(function, Allowed::READABLE)?;
        if self.state == LifeState::InitializationMode {
            self.preview(function)?;
        }
        let outputs = self.wing.outputs(&self.inputs);
        for (i, &vr) in vrs.iter().enumerate() {
            let v = self.variable(function, vr, kind)?;
            store(i, self.value(v, &outputs));
        }
        Ok(Status::Ok)
    }

    /// In initialization mode the outputs and calculated parameters follow the parameters as
    /// they are set so far.
    fn preview(&mut self, function: &str) -> Result<(), Status> {
        if self.fresh {
            return Ok(());
        }
        self.rebuild()
            .map_err(|message| self.fail(&format!("{function}: {message}")))
    }

    fn value(&self, v: &Variable, outputs: &Outputs) -> f64 {
        match v.binding {
            Binding::Parameter { get, .. } => get(&self.params),
            Binding::Input { get, .. } => get(&self.inputs),
            Binding::Output(get) => get(outputs),
            Binding::Calculated(get) => get(&self.calculated),
        }
    }

    /// Sets the variables `vrs` of type `kind` to `values` (as f64).
    ///
    /// # Errors
    /// Called after terminate, an unknown value reference or one of another type, a value
    /// outside the variable's min/max (or NaN), a parameter after initialization, or a
    /// variable the FMU computes.
    pub fn set(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[u32],
        value: impl Fn(usize) -> f64,
    ) -> CallResult {
        self.allow(function, Allowed::SETTABLE)?;
        for (i, &vr) in vrs.iter().enumerate() {
            let v = self.variable(function, vr, kind)?;
            self.set_one(function, v, value(i))?;
        }
        Ok(Status::Ok)
    }

    fn set_one(&mut self, function: &str, v: &Variable, value: f64) -> Result<(), Status> {
        if let Some(problem) = v.check_range(value) {
            return Err(self.fail(&format!("{function}: {problem}")));
        }
        match v.binding {
            Binding::Input { set, .. } => set(&mut self.inputs, value),
            Binding::Parameter { set, .. } if self.state != LifeState::StepComplete => {
                set(&mut self.params, value);
                self.fresh = false;
            }
            _ => return Err(self.fail(&not_settable(function, v))),
        }
        Ok(())
    }

    /// Puts the instance into the Error state after an internal failure (a caught panic), so
    /// that only reading, reset and free remain allowed.
    pub fn poison(&mut self) {
        self.state = LifeState::Error;
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the current communication point.
    #[must_use]
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}

fn not_settable(function: &str, v: &Variable) -> String {
    match v.causality {
        Causality::Parameter => format!(
            "{function}: parameter {} has variability fixed and cannot be set after \
             initialization",
            v.name
        ),
        _ => format!(
            "{function}: {} is computed by the FMU ({:?}) and cannot be set",
            v.name, v.causality
        ),
    }
}

fn kind_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Real",
        Kind::Enumeration(_) => "Integer (Enumeration)",
        Kind::Boolean => "Boolean",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    fn instance() -> (Instance, Rc<RefCell<Vec<String>>>) {
        let log = Rc::new(RefCell::new(Vec::new()));
        let sink = Rc::clone(&log);
        let instance = Instance::new(
            "unit",
            true,
            Box::new(move |_, _, m| sink.borrow_mut().push(m.to_owned())),
        );
        (instance, log)
    }

    #[test]
    fn each_transition_is_allowed_only_in_its_state() {
        let (mut i, log) = instance();
        assert!(i.exit_initialization_mode().is_err());
        assert!(i.terminate().is_err());
        assert!(i.enter_initialization_mode().is_ok());
        assert!(i.setup_experiment(0.0).is_err());
        assert!(i.enter_initialization_mode().is_err());
        assert!(i.exit_initialization_mode().is_ok());
        assert!(i.do_step(0.0, 0.01).is_ok());
        assert!(i.terminate().is_ok());
        assert!(i.do_step(0.01, 0.01).is_err());
        assert_eq!(i.life_state(), LifeState::Terminated);
        assert!(log.borrow().iter().any(|m| {
            m == "fmi2DoStep: Illegal call sequence (fmi2DoStep is not allowed in state Terminated)"
        }));
        assert!(i.reset().is_ok());
        assert_eq!(i.life_state(), LifeState::Instantiated);
    }

    #[test]
    fn the_start_time_is_the_first_communication_point() {
        let (mut i, _) = instance();
        i.setup_experiment(2.5).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert!(i.do_step(0.0, 0.01).is_err());
        assert!(i.do_step(2.5, 0.01).is_ok());
        assert_eq!(i.time(), 2.51);
    }

    #[test]
    fn values_cannot_be_read_before_initialization_mode() {
        let (mut i, _) = instance();
        assert!(i.get("fmi2GetReal", Kind::Real, &[0], |_, _| ()).is_err());
        i.enter_initialization_mode().unwrap();
        assert!(i.get("fmi2GetReal", Kind::Real, &[0], |_, _| ()).is_ok());
    }
}
