//! What a model implements to become an FMU: its variable table, how it initializes, one
//! communication step, its outputs, and (through serde) its complete state.

use crate::resources::Resources;
use crate::variables::Variable;
use serde::de::DeserializeOwned;
use serde::Serialize;

/// The facts about a model that the modelDescription and the documentation state.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelIdentifier`: the name of the binary inside the archive and of the model.
    pub model_identifier: &'static str,
    /// One sentence on what the model is.
    pub description: &'static str,
    /// The model's version (`version` attribute).
    pub version: &'static str,
    /// What the FMU's warnings are about (the description of the `logStatusWarning` category).
    pub warnings: &'static str,
    /// HTML paragraphs for `documentation/index.html`, before the table of variables.
    pub documentation: &'static str,
    /// `DefaultExperiment`: start time, stop time and step size (s).
    pub default_experiment: (f64, f64, f64),
}

/// The [`ModelInfo`] of an FMU crate, its `version` the crate's own (`CARGO_PKG_VERSION` of
/// the crate that invokes it), the other fields as given:
///
/// ```
/// const INFO: fmi_tandem::ModelInfo = fmi_tandem::model_info! {
///     model_identifier: "Lag",
///     description: "A first-order lag",
///     warnings: "nothing (the lag has no warnings)",
///     documentation: "<p>A lag.</p>",
///     default_experiment: (0.0, 1.0, 0.01),
/// };
/// assert_eq!(INFO.version, env!("CARGO_PKG_VERSION"));
/// ```
#[macro_export]
macro_rules! model_info {
    ($($field:ident: $value:expr),+ $(,)?) => {
        $crate::ModelInfo {
            version: env!("CARGO_PKG_VERSION"),
            $($field: $value),+
        }
    };
}

/// Something the user should know that leaves the results valid (for example: the motion left
/// the range where the aerodynamics are accurate). It always reaches the log, under
/// `logStatusWarning`; whether it also changes the call's status is the model's choice (a
/// strict master stops at any status but OK, so the default should be [`Notice::Log`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Notice {
    /// Logged; the call returns OK.
    Log(String),
    /// Logged; the call returns Warning.
    Warning(String),
}

/// What a model's communication step gives the layer: its report, or why it was not taken.
pub type StepResult = Result<StepReport, StepFailure>;

/// What one successful communication step has to report.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct StepReport {
    /// A notice for the user. `None` on the normal path, which therefore allocates nothing.
    pub notice: Option<Notice>,
}

/// Why a communication step was not taken.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StepFailure {
    /// The model is exactly where it was before the step and can go on: the master may retry
    /// (a shorter step, a restored state) or stop. FMI's Discard.
    Discard {
        /// Why, for the log.
        message: String,
        /// Whether the model asks the master to end the simulation (retrying cannot help).
        terminate: bool,
    },
    /// The model cannot go on. FMI's Error.
    Error(String),
}

impl StepFailure {
    /// A refused step the master may retry: [`StepFailure::Discard`] without the request to
    /// terminate, what a model whose step checks its arguments before it moves returns.
    #[must_use]
    pub fn retry(message: String) -> Self {
        StepFailure::Discard {
            message,
            terminate: false,
        }
    }
}

/// A model that the layer can run as an FMU instance.
///
/// The instance owns one value of the model from initialization on and drives it: the layer
/// checks every call, every value reference and every value against the table, so the model
/// sees only validated parameters and finite inputs within their bounds.
///
/// The model value, its parameters and its inputs are the complete dynamic state of an
/// instance, so they must serialize losslessly (every `f64` bit for bit): the FMU state of both
/// FMI versions is their serde encoding.
pub trait TandemModel: Sized + Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The parameters the user sets before initialization (`Default`: the start values).
    type Parameters: Clone + Default + Send + Serialize + DeserializeOwned + 'static;
    /// The inputs the master sets at every communication point (`Default`: the start values).
    type Inputs: Copy + Default + Send + Serialize + DeserializeOwned + 'static;
    /// The outputs at a communication point.
    type Outputs: Copy + Default + 'static;

    /// The model's identity for the modelDescription.
    const INFO: ModelInfo;

    /// Whether the FMUs offer Model Exchange besides co-simulation: true exactly for the
    /// models that implement [`ModelExchange`] and are exported with
    /// `export_tandem_fmu!(Model, model_exchange)` (which checks it).
    const MODEL_EXCHANGE: bool = false;

    /// Whether the model computes exact directional derivatives
    /// ([`TandemModel::directional_derivative`]).
    const DIRECTIONAL_DERIVATIVES: bool = false;

    /// The variable table; a variable's value reference is its index.
    fn variables() -> &'static [Variable<Self>];

    /// The model at its initial conditions for `params` (called at exitInitializationMode and
    /// whenever outputs are read in initialization mode). `Ok((model, Some(notice)))` when the
    /// parameters are valid but the user should be told something.
    ///
    /// # Errors
    /// A message naming the first parameter that does not describe a valid model.
    fn initialize(params: &Self::Parameters) -> Result<(Self, Option<Notice>), String>;

    /// [`TandemModel::initialize`] for a model that reads data of its own at initialization:
    /// `resources` is the FMU's `resources/` folder as the importer gave it at instantiation
    /// (see [`Resources`]). The instance calls this one; by default it is `initialize`, so
    /// a model without data implements only that. Read and check the data here, where an
    /// error is still a refused initialization, never in a step.
    ///
    /// # Errors
    /// As [`TandemModel::initialize`]; also data that is missing or unreadable, naming the
    /// file.
    fn initialize_with(
        params: &Self::Parameters,
        resources: &Resources,
    ) -> Result<(Self, Option<Notice>), String> {
        let _ = resources;
        Self::initialize(params)
    }

    /// Advances the model by `interval` seconds with `inputs` held constant.
    ///
    /// # Errors
    /// Why the step was not taken; with [`StepFailure::Discard`] the model must be left
    /// exactly as it was before the step.
    fn step(&mut self, interval: f64, inputs: &Self::Inputs) -> StepResult;

    /// The outputs now, under `inputs`.
    fn outputs(&self, inputs: &Self::Inputs) -> Self::Outputs;

    /// The directional derivative `sensitivity = J seed` of the variables `unknowns` with
    /// respect to the variables `knowns` (value references, which the layer has checked:
    /// knowns are inputs or, in Model Exchange, continuous states; unknowns are outputs or,
    /// in Model Exchange, state derivatives), at the model's present state under `inputs`.
    /// Exact, not a difference quotient. Only called when [`TandemModel::DIRECTIONAL_DERIVATIVES`]
    /// is true.
    ///
    /// # Errors
    /// Why it cannot be given.
    fn directional_derivative(
        &self,
        _inputs: &Self::Inputs,
        _knowns: &[u32],
        _seed: &[f64],
        _unknowns: &[u32],
        _sensitivity: &mut [f64],
    ) -> Result<(), String> {
        Err("this model provides no directional derivatives".to_owned())
    }

    /// Whether a model restored from FMU-state bytes is consistent (the bytes passed the
    /// checksum, but they may come from a corrupted or hand-made file).
    ///
    /// # Errors
    /// What is wrong with it.
    fn check_restored(&self) -> Result<(), String> {
        Ok(())
    }
}

/// What an event-mode update (fmi2NewDiscreteStates, fmi3UpdateDiscreteStates) reports.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct EventUpdate {
    /// The update changed continuous states (a velocity stopped, a flap put on its stop): the
    /// integrator must restart from them (valuesOfContinuousStatesChanged).
    pub continuous_states_changed: bool,
    /// The model asks the importer to end the simulation (terminateSimulation).
    pub terminate: bool,
    /// A notice for the user.
    pub notice: Option<Notice>,
}

/// A model that also runs as a Model Exchange FMU: the importer integrates its continuous
/// states with its own solver, and the model handles its discrete states at events.
///
/// The continuous states and their derivatives are variables of the table: each derivative
/// names its state ([`Variable::derivative_of`](crate::Variable::derivative_of)), and the state
/// vector is in the table's order of the derivatives; the event indicators are the variables
/// marked [`Variable::event_indicator`](crate::Variable::event_indicator), in the table's order.
/// The layer checks counts, pointers and finiteness before it calls these.
pub trait ModelExchange: TandemModel {
    /// The continuous states into `x` (one per state, in the state vector's order).
    fn continuous_states(&self, x: &mut [f64]);

    /// Makes `x` (finite, one per state) the continuous states.
    ///
    /// # Errors
    /// States the model cannot be evaluated at (for example beyond the bound past which its
    /// loads overflow); the model is then left as it was.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String>;

    /// The importer's time, set before the model is evaluated at it.
    fn set_time(&mut self, time: f64);

    /// The state derivatives into `dx` under `inputs`, with the discrete states as they are;
    /// whether every one is a finite number. Asked by the model of its values before it
    /// stores them: read back from `dx` just after they were written, each is a load that waits
    /// for its store to land, and an importer's integrator asks for the derivatives at every
    /// stage.
    fn derivatives(&self, inputs: &Self::Inputs, dx: &mut [f64]) -> bool;

    /// The event indicators into `z` under `inputs`: a state event happens where one changes
    /// sign (FMI: from z > 0 to z <= 0 or back).
    fn event_indicators(&self, inputs: &Self::Inputs, z: &mut [f64]);

    /// Nominal magnitudes of the continuous states, for the importer's error control.
    fn nominals(&self, nominal: &mut [f64]) {
        nominal.fill(1.0);
    }

    /// Event Mode: updates the discrete states for the present continuous states and inputs
    /// (one call settles them completely, so newDiscreteStatesNeeded is false).
    fn update_discrete_states(&mut self, inputs: &Self::Inputs) -> EventUpdate;
}
