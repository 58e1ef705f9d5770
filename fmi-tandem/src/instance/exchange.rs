//! Model Exchange on an instance (FMI 2.0 chapter 3, FMI 3.0 chapter 3): the importer sets the
//! time and the continuous states, reads the derivatives and the event indicators, and at an
//! event lets the model update its discrete states. Also the directional derivatives of both
//! interfaces.
//!
//! Nothing here allocates on the path an integrator calls at every evaluation (set time,
//! set states, get derivatives, get event indicators).

use super::{Instance, Interface, LifeState};
use crate::logging::{CallResult, Status};
use crate::model::{EventUpdate, ModelExchange, TandemModel};
use crate::variables::{self, Causality, Variable};

/// How many continuous states `M` has: its variables that are the derivative of one.
#[must_use]
pub fn state_count<M: TandemModel>() -> usize {
    M::variables()
        .iter()
        .filter(|v| v.derivative_of.is_some())
        .count()
}

/// How many event indicators `M` has.
#[must_use]
pub fn indicator_count<M: TandemModel>() -> usize {
    M::variables().iter().filter(|v| v.event_indicator).count()
}

impl<M: TandemModel> Instance<M> {
    /// The model as it stands now, rebuilt from the parameters first in initialization mode
    /// when they changed.
    fn current_model(&mut self, function: &str) -> Result<&mut M, Status> {
        if self.now.state == LifeState::InitializationMode && !self.now.fresh {
            self.rebuild()
                .map_err(|message| self.fail(&format!("{function}: {message}")))?;
        }
        if self.now.model.is_none() {
            return Err(self.fail(&format!(
                "{function}: the model is computed from valid parameters, from \
                 initialization mode on"
            )));
        }
        Ok(self.now.model.as_mut().expect("checked above"))
    }

    /// The check of an array's length against what the FMU has.
    #[inline]
    fn count(&self, function: &str, argument: &str, given: usize, has: usize) -> CallResult {
        if given == has {
            Ok(Status::Ok)
        } else {
            Err(self.wrong_count(function, argument, given, has))
        }
    }

    #[cold]
    #[inline(never)]
    fn wrong_count(&self, function: &str, argument: &str, given: usize, has: usize) -> Status {
        self.fail(&format!(
            "{function}: {argument} = {given}, but this FMU has {has}"
        ))
    }

    /// Directional derivative (fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative;
    /// `adjoint` false): `sensitivity = J seed`, J the partial derivatives of `unknowns` with
    /// respect to `knowns`. In co-simulation the knowns are inputs and the unknowns outputs; in
    /// Model Exchange the knowns may also be continuous states and the unknowns state
    /// derivatives. Adjoint derivative (fmi3GetAdjointDerivative; `adjoint` true):
    /// `sensitivity = J^T seed`, with `seed` one value per unknown and `sensitivity` one per
    /// known: the same J, a column at a time.
    ///
    /// # Errors
    /// A model without directional derivatives, a value reference of a variable that cannot
    /// be a known or an unknown, a seed that is not finite, or a result that is not.
    pub fn derivative(
        &mut self,
        function: &str,
        (unknowns, knowns): (&[u32], &[u32]),
        seed: &[f64],
        sensitivity: &mut [f64],
        adjoint: bool,
    ) -> CallResult {
        if !M::DIRECTIONAL_DERIVATIVES {
            let kind = if adjoint { "adjoint" } else { "directional" };
            return Err(self.fail(&format!(
                "{function}: not supported: this FMU provides no {kind} derivatives"
            )));
        }
        self.check_seeds(function, unknowns, knowns, seed)?;
        let inputs = self.now.inputs;
        let model = self.current_model(function)?;
        let result = if adjoint {
            adjoint_derivative(model, &inputs, (unknowns, knowns), seed, sensitivity)
        } else {
            model.directional_derivative(&inputs, knowns, seed, unknowns, sensitivity)
        };
        match result {
            Err(message) => Err(self.fail(&format!("{function}: {message}"))),
            Ok(()) => self.finite(function, "sensitivity", sensitivity),
        }
    }

    /// The checks of a derivative request's value references and seed.
    fn check_seeds(
        &self,
        function: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> CallResult {
        let exchange = self.interface == Interface::ModelExchange;
        let is_state = |v: &Variable<M>| {
            M::variables()
                .iter()
                .any(|w| w.derivative_of == Some(v.name))
        };
        let known = |v: &Variable<M>| v.causality == Causality::Input || exchange && is_state(v);
        let roles = [
            "an input or a continuous state",
            "an input (in co-simulation)",
        ];
        self.check_role(function, "known", knowns, known, roles)?;
        let unknown = |v: &Variable<M>| {
            v.causality == Causality::Output || exchange && v.derivative_of.is_some()
        };
        let roles = [
            "an output or a state derivative",
            "an output (in co-simulation)",
        ];
        self.check_role(function, "unknown", unknowns, unknown, roles)?;
        self.finite(function, "seed", seed)
    }

    /// Refuses the first of `vrs` that is no variable or not `fit` to be a `role` ("known",
    /// "unknown") of a derivative, `what` saying what it must be in Model Exchange and in
    /// co-simulation.
    fn check_role(
        &self,
        function: &str,
        role: &str,
        vrs: &[u32],
        fit: impl Fn(&Variable<M>) -> bool,
        [exchange, co_simulation]: [&str; 2],
    ) -> CallResult {
        for &vr in vrs {
            let Some(v) = variables::variable::<M>(vr) else {
                return Err(self.unknown_reference(function, vr));
            };
            if !fit(v) {
                let what = if self.interface == Interface::ModelExchange {
                    exchange
                } else {
                    co_simulation
                };
                return Err(self.fail(&format!(
                    "{function}: {role} {} (value reference {vr}) is not {what}",
                    v.name
                )));
            }
        }
        Ok(Status::Ok)
    }

    fn unknown_reference(&self, function: &str, vr: u32) -> Status {
        self.fail(&format!(
            "{function}: unknown value reference {vr} (valid: 0 to {})",
            M::variables().len() - 1
        ))
    }

    /// Refuses non-finite values, naming the first.
    fn finite(&self, function: &str, argument: &str, values: &[f64]) -> CallResult {
        match values.iter().position(|x| !x.is_finite()) {
            None => Ok(Status::Ok),
            Some(i) => Err(self.fail(&format!(
                "{function}: {argument}[{i}] = {} is not a finite number",
                values[i]
            ))),
        }
    }
}

impl<M: ModelExchange> Instance<M> {
    /// EnterEventMode (from Continuous-Time Mode, or in Event Mode again).
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.now.state = LifeState::EventMode;
        Ok(Status::Ok)
    }

    /// NewDiscreteStates / UpdateDiscreteStates: the model's event update, in Event Mode, and
    /// the call's status (Warning when the model's notice says so).
    ///
    /// # Errors
    /// The model was never initialized.
    pub fn update_discrete_states(
        &mut self,
        function: &str,
    ) -> Result<(EventUpdate, Status), Status> {
        let inputs = self.now.inputs;
        let mut update = self
            .current_model(function)?
            .update_discrete_states(&inputs);
        self.now.terminate_requested = update.terminate;
        let status = self.notify(update.notice.take());
        Ok((update, status))
    }

    /// EnterContinuousTimeMode, from Event Mode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.now.state = LifeState::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// SetTime: the time at which the model is evaluated next.
    ///
    /// # Errors
    /// A time that is not finite.
    pub fn set_time(&mut self, function: &str, time: f64) -> CallResult {
        if !time.is_finite() {
            return Err(self.fail(&format!("{function}: time = {time} is not finite")));
        }
        self.now.time = time;
        self.current_model(function)?.set_time(time);
        Ok(Status::Ok)
    }

    /// SetContinuousStates.
    ///
    /// # Errors
    /// The wrong number of states, or one that is not finite (nothing is set then).
    pub fn set_continuous_states(&mut self, function: &str, x: &[f64]) -> CallResult {
        self.count(function, "nx", x.len(), self.exchange_counts.0)?;
        // Asked of all at once, without a branch a state; which one failed only when one did.
        if !all_finite(x) {
            let i = x.iter().position(|v| !v.is_finite()).unwrap_or(0);
            let name = self.state_name(i);
            return Err(self.fail(&format!(
                "{function}: x[{i}] ({name}) = {} is not a finite number",
                x[i]
            )));
        }
        match self.current_model(function)?.set_continuous_states(x) {
            Ok(()) => Ok(Status::Ok),
            Err(message) => Err(self.fail(&format!("{function}: {message}"))),
        }
    }

    /// The name of the continuous state at position `i` of the state vector.
    fn state_name(&self, i: usize) -> &'static str {
        M::variables()
            .iter()
            .filter_map(|v| v.derivative_of)
            .nth(i)
            .unwrap_or("?")
    }

    /// GetContinuousStates.
    ///
    /// # Errors
    /// The wrong number of states.
    pub fn continuous_states(&mut self, function: &str, x: &mut [f64]) -> CallResult {
        self.count(function, "nx", x.len(), self.exchange_counts.0)?;
        self.current_model(function)?.continuous_states(x);
        Ok(Status::Ok)
    }

    /// GetDerivatives / GetContinuousStateDerivatives.
    ///
    /// # Errors
    /// The wrong number of states, or derivatives that are not finite (the motion diverged:
    /// the instance is then in the Error state).
    pub fn derivatives(&mut self, function: &str, dx: &mut [f64]) -> CallResult {
        self.count(function, "nx", dx.len(), self.exchange_counts.0)?;
        let inputs = self.now.inputs;
        if self.current_model(function)?.derivatives(&inputs, dx) {
            Ok(Status::Ok)
        } else {
            self.diverged(function, "derivative", dx)
        }
    }

    /// GetEventIndicators.
    ///
    /// # Errors
    /// The wrong number of indicators, or indicators that are not finite.
    pub fn event_indicators(&mut self, function: &str, z: &mut [f64]) -> CallResult {
        self.count(function, "ni", z.len(), self.exchange_counts.1)?;
        let inputs = self.now.inputs;
        self.current_model(function)?.event_indicators(&inputs, z);
        self.diverged(function, "event indicator", z)
    }

    /// GetNominalsOfContinuousStates; before initialization (where FMI 2.0 allows it) the
    /// nominals of the default parameters' model.
    ///
    /// # Errors
    /// The wrong number of states.
    pub fn nominals(&mut self, function: &str, nominal: &mut [f64]) -> CallResult {
        self.count(function, "nx", nominal.len(), self.exchange_counts.0)?;
        match &self.now.model {
            Some(model) => model.nominals(nominal),
            None => match M::initialize(&self.now.params) {
                Ok((model, _)) => model.nominals(nominal),
                Err(_) => nominal.fill(1.0),
            },
        }
        Ok(Status::Ok)
    }

    /// Non-finite model results put the instance in the Error state with the first one named.
    fn diverged(&mut self, function: &str, what: &str, values: &[f64]) -> CallResult {
        if all_finite(values) {
            return Ok(Status::Ok);
        }
        match values.iter().position(|x| !x.is_finite()) {
            None => Ok(Status::Ok),
            Some(i) => {
                self.now.state = LifeState::Error;
                Err(self.fail(&format!(
                    "{function}: {what} {i} is {} at t = {}: the motion has diverged (past \
                     flutter?) or the states set are not physical",
                    values[i], self.now.time
                )))
            }
        }
    }
}

/// Whether every value is a finite number, asked without a branch a value (the arrays of
/// states and derivatives that an importer's integrator passes at every stage).
#[inline]
fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(true, |finite, v| finite & v.is_finite())
}

/// `sensitivity = J^T seed` from the model's directional derivatives: column k of J is J e_k,
/// and the adjoint is the dot product of each column with the seed.
fn adjoint_derivative<M: TandemModel>(
    model: &M,
    inputs: &M::Inputs,
    (unknowns, knowns): (&[u32], &[u32]),
    seed: &[f64],
    sensitivity: &mut [f64],
) -> Result<(), String> {
    let mut column = vec![0.0; unknowns.len()];
    for (k, &known) in knowns.iter().enumerate() {
        model.directional_derivative(
            inputs,
            std::slice::from_ref(&known),
            &[1.0],
            unknowns,
            &mut column,
        )?;
        sensitivity[k] = column.iter().zip(seed).map(|(j, s)| j * s).sum();
    }
    Ok(())
}
