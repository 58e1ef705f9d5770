//! [`Wing`]: one simulated wing, advanced in time like a co-simulation slave.

use crate::analysis;
use crate::model::friction::{contacts_from_velocity, Contacts};
use crate::model::polar::{StallCurves, StaticPolar};
use crate::model::{Inputs, Model, State, PITCH, PLUNGE};
use crate::params::{limits, Limits, ParamError, Params};
use crate::solver::{self, Integrator};
use serde::{Deserialize, Serialize};
use thiserror::Error;

mod hybrid;
pub use hybrid::{FrictionEvents, EVENT_INDICATORS};

pub use crate::model::outputs::{Outputs, OUTPUT_COUNT};

/// Why a step was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    /// An input is NaN or infinite.
    #[error("input {name} = {value} is not a finite number")]
    NonFiniteInput {
        /// FMU variable name of the input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The freestream comes from behind: thin-airfoil theory assumes it meets the leading edge.
    #[error("input V_inf = {0} m/s must be >= 0 (the flow meets the leading edge)")]
    NegativeAirspeed(f64),
    /// An input lies outside its [`limits`]: no wing meets such a load,
    /// and the accelerations it gives would overflow.
    #[error("input {name} = {value} is outside its limits [{min}, {max}]")]
    InputOutsideLimits {
        /// FMU variable name of the input.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The smallest allowed value.
        min: f64,
        /// The largest allowed value.
        max: f64,
    },
    /// The interval is zero, negative or not finite.
    #[error("communication step {0} s must be a finite number > 0")]
    BadInterval(f64),
    /// The interval needs more internal steps than [`MAX_SUBSTEPS`]: a master asked for a
    /// communication step far longer than a co-simulation step, or h_internal is tiny.
    #[error(
        "communication step {interval} s needs {substeps} internal steps of {step} s, more than \
         the {MAX_SUBSTEPS} allowed per step: use shorter communication steps or a larger h_internal"
    )]
    TooManySubsteps {
        /// The communication step (s).
        interval: f64,
        /// The internal steps it would take.
        substeps: f64,
        /// The internal step (s).
        step: f64,
    },
    /// The solution left the floating-point range (the state, or the accelerations and loads
    /// at its end); the state is kept at the last good instant.
    #[error(
        "the solution diverged (non-finite state or loads) between t = {from} s and t = {to} s"
    )]
    Diverged {
        /// Start of the failed step (s).
        from: f64,
        /// Its intended end (s).
        to: f64,
    },
}

/// The largest |component| of a state that has not diverged: far beyond any motion of a wing
/// (m, rad, m/s, rad/s), small enough that the cubic springs' loads stay finite (1e8 * 1e90).
pub const DIVERGED: f64 = 1e30;

/// The most internal steps one [`Wing::advance`] takes (about 0.15 s of computing): beyond it a
/// call would hang its master.
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// One wing: its equations, its state at the current time and its integrator.
///
/// Everything is held by value on the stack, so a `Wing` is cheap to clone (a complete snapshot
/// of the simulation) and many run in parallel threads without sharing anything.
///
/// ```
/// use aeroelastic_wing::{Inputs, Params, Wing};
/// let mut wing = Wing::new(Params { pitch_hardening: 50.0, plunge_hardening: 0.09, ..Params::default() })?;
/// let out = wing.advance(0.01, Inputs { airspeed: 15.0, ..Inputs::default() })?;
/// assert!(out.pitch.abs() < 0.2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// A `Wing` serializes (serde) to its parameters and its dynamic state — time, state, friction
/// contact modes and the integrator's history — bit for bit; deserializing rebuilds the
/// equations from the parameters, validating them, so that a `Wing` is only ever made from
/// parameters that describe a wing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(into = "WingRecord", try_from = "WingRecord")]
pub struct Wing {
    model: Model,
    max_step: f64,
    time: f64,
    state: State,
    contacts: Contacts,
    integrator: Integrator,
    events: FrictionEvents,
}

/// What a [`Wing`] serializes to: everything that is not computed from the parameters.
#[derive(Serialize, Deserialize)]
struct WingRecord {
    params: Params,
    time: f64,
    state: State,
    contacts: Contacts,
    integrator: Integrator,
    #[serde(default)]
    events: FrictionEvents,
    /// The dynamic-stall model's polar (SPEC section 9), with `aero_model = dynamic_stall`.
    #[serde(default)]
    polar: Option<StaticPolar>,
}

impl From<Wing> for WingRecord {
    fn from(wing: Wing) -> Self {
        WingRecord {
            polar: wing.polar().cloned(),
            params: *wing.params(),
            time: wing.time,
            state: wing.state,
            contacts: wing.contacts,
            integrator: wing.integrator,
            events: wing.events,
        }
    }
}

impl TryFrom<WingRecord> for Wing {
    type Error = ParamError;

    fn try_from(record: WingRecord) -> Result<Self, ParamError> {
        let mut wing = Wing::with_polar(record.params, record.polar)?;
        wing.time = record.time;
        wing.state = record.state;
        wing.contacts = record.contacts;
        wing.integrator = record.integrator;
        wing.events = record.events;
        Ok(wing)
    }
}

impl Wing {
    /// A wing at its initial conditions (y0, alpha0, y_dot0, alpha_dot0) at t = 0.
    ///
    /// # Errors
    /// The first parameter that does not describe a physical wing.
    pub fn new(params: Params) -> Result<Self, ParamError> {
        Self::with_polar(params, None)
    }

    /// A wing at its initial conditions whose dynamic-stall model (`aero_model =
    /// dynamic_stall`, SPEC section 9) draws on `polar`; `None`, or another aerodynamic model:
    /// as [`Wing::new`] (the shipped NACA 0012 polar).
    ///
    /// # Errors
    /// The first parameter that does not describe a physical wing.
    pub fn with_polar(params: Params, polar: Option<StaticPolar>) -> Result<Self, ParamError> {
        params.validate()?;
        let max_step = if params.internal_step > 0.0 {
            params.internal_step
        } else {
            analysis::automatic_step(&params)
        };
        let state = Self::initial_state(&params);
        Ok(Wing {
            model: Model::with_polar(&params, polar.as_ref().map(StallCurves::new)),
            max_step,
            time: 0.0,
            contacts: contacts_from_velocity(&state.velocity),
            state,
            integrator: Integrator::new(params.solver),
            events: FrictionEvents::default(),
        })
    }

    fn initial_state(params: &Params) -> State {
        State::new(
            params.initial_plunge,
            params.initial_pitch,
            params.initial_plunge_rate,
            params.initial_pitch_rate,
        )
    }

    /// The parameters of this wing.
    #[must_use]
    pub fn params(&self) -> &Params {
        self.model.params()
    }

    /// The equations of motion of this wing.
    #[must_use]
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The static polar of the dynamic-stall model (`None` with the other aerodynamic models).
    #[must_use]
    pub fn polar(&self) -> Option<&StaticPolar> {
        self.model
            .aerodynamics()
            .dynamic_stall()
            .map(|stall| stall.curves().polar())
    }

    /// Current simulation time (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Current state.
    #[must_use]
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Current friction contact modes (plunge, pitch).
    #[must_use]
    pub fn contacts(&self) -> &Contacts {
        &self.contacts
    }

    /// The largest internal step (s): `h_internal`, or the paper's automatic rule when it is 0.
    #[must_use]
    pub fn internal_step(&self) -> f64 {
        self.max_step
    }

    /// Returns to the initial conditions at t = 0.
    pub fn reset(&mut self) {
        self.set_state(0.0, Self::initial_state(self.model.params()));
    }

    /// Puts the wing into `state` at `time`; the integrator forgets its history.
    pub fn set_state(&mut self, time: f64, state: State) {
        self.time = time;
        self.state = state;
        self.contacts = contacts_from_velocity(&state.velocity);
        self.integrator.restart();
    }

    /// Integrates the interval `interval` (a communication step H) with the inputs held
    /// constant, in n = ceil(H / h) equal substeps, and returns the outputs at its end.
    ///
    /// Allocates nothing.
    ///
    /// # Errors
    /// A bad interval or input, or a diverged solution (the wing then stays where it was).
    pub fn advance(&mut self, interval: f64, inputs: Inputs) -> Result<Outputs, StepError> {
        self.integrate(interval, &inputs)?;
        Ok(self.outputs(&inputs))
    }

    /// [`Wing::advance`] without computing the outputs at the end: the accelerations and loads
    /// cost one more evaluation of the equations, which a caller that reads them later (an FMU
    /// answering fmi2GetReal) or not at all need not pay on every step.
    ///
    /// Allocates nothing. The inputs come by reference, like those of [`Wing::outputs`]: a
    /// copy made just before the call costs a stalled load (its store is still in flight) on
    /// every step.
    ///
    /// # Errors
    /// As [`Wing::advance`].
    #[inline]
    pub fn integrate(&mut self, interval: f64, inputs: &Inputs) -> Result<(), StepError> {
        check_inputs(inputs)?;
        if !(interval.is_finite() && interval > 0.0) {
            return Err(StepError::BadInterval(interval));
        }
        // A product, not a quotient: this sits on the path of every step.
        if interval > MAX_SUBSTEPS as f64 * self.max_step {
            return Err(StepError::TooManySubsteps {
                interval,
                substeps: (interval / self.max_step).ceil(),
                step: self.max_step,
            });
        }
        if self.model.has_prescribed_motion() {
            return self.integrate_prescribed(interval, inputs);
        }
        // Only these change while stepping; the model (half the wing's bytes) stays as it is.
        // RK4 keeps no history, so only Houbolt's (a few hundred bytes) is copied.
        let before = (self.state, self.contacts, self.events);
        let history = match self.integrator {
            Integrator::Rk4 => None,
            houbolt @ Integrator::Houbolt(_) => Some(houbolt),
        };
        let (n, h) = solver::substeps(interval, self.max_step);
        // A state can still be finite where the accelerations and loads it implies are not
        // (cubic springs at |y| ~ 1e100): past DIVERGED the step has diverged too. A bound on
        // the state costs nothing, where evaluating the outputs would cost a quarter of a step;
        // it also catches NaN and inf.
        let mut within = true;
        for _ in 0..n {
            let modes = self.contacts;
            within &= self.integrator.step_within(
                &self.model,
                &mut self.state,
                &mut self.contacts,
                inputs,
                h,
                DIVERGED,
            );
            // Most substeps change no mode: the count is asked only of those that do.
            if self.contacts != modes {
                self.events
                    .count(self.model.friction().breakaway(), &modes, &self.contacts);
            }
        }
        if !within {
            (self.state, self.contacts, self.events) = before;
            if let Some(history) = history {
                self.integrator = history;
            }
            return Err(StepError::Diverged {
                from: self.time,
                to: self.time + interval,
            });
        }
        self.time += interval;
        Ok(())
    }

    /// [`Wing::integrate`] with `motion = prescribed` (SPEC section 9): the structure starts the
    /// interval where the inputs put it and moves with their accelerations through it (the
    /// motion's second-order expansion, which RK4 integrates exactly); the aerodynamic lags and
    /// the servo are integrated with RK4 whatever the solver (Houbolt's method is one for the
    /// structure's equations, which a prescribed motion does not have).
    #[cold]
    fn integrate_prescribed(&mut self, interval: f64, inputs: &Inputs) -> Result<(), StepError> {
        check_prescribed_motion(inputs)?;
        let mut state = self.model.follow(&self.state, inputs);
        let mut contacts = contacts_from_velocity(&state.velocity);
        let (n, h) = solver::substeps(interval, self.max_step);
        for _ in 0..n {
            Integrator::Rk4.step(&self.model, &mut state, &mut contacts, inputs, h);
        }
        if !state.is_within(DIVERGED) {
            return Err(StepError::Diverged {
                from: self.time,
                to: self.time + interval,
            });
        }
        (self.state, self.contacts) = (state, contacts);
        self.time += interval;
        Ok(())
    }

    /// The outputs at the current state under `inputs` (accelerations and loads depend on the
    /// inputs directly).
    #[must_use]
    pub fn outputs(&self, inputs: &Inputs) -> Outputs {
        // With the friction modes the loads would settle into (a stuck DOF that the present
        // loads pull free reports the acceleration it breaks away with).
        self.model
            .outputs(&self.state, inputs, &self.settled_contacts(inputs))
    }

    /// The friction modes the present loads settle into (what the outputs are computed with).
    #[must_use]
    pub fn settled_contacts(&self, inputs: &Inputs) -> Contacts {
        let mut contacts = self.contacts;
        self.model
            .settle_contacts(&self.state, inputs, &mut contacts);
        contacts
    }

    /// Total mechanical energy now (J), see [`Model::energy`].
    #[must_use]
    pub fn energy(&self) -> f64 {
        self.model.energy(&self.state)
    }

    /// Runs from the current time for `duration`, in communication steps of `interval`, with
    /// inputs given as a function of time (sampled at the start of each step), and records the
    /// time and outputs after every step (the initial point first).
    ///
    /// # Errors
    /// As [`Wing::advance`].
    pub fn record(
        &mut self,
        duration: f64,
        interval: f64,
        inputs: impl Fn(f64) -> Inputs,
    ) -> Result<Vec<(f64, Outputs)>, StepError> {
        let steps = (duration / interval).round() as usize;
        let start = self.time;
        let mut samples = Vec::with_capacity(steps + 1);
        samples.push((self.time, self.outputs(&inputs(self.time))));
        for k in 0..steps {
            let t = start + k as f64 * interval;
            let out = self.advance(interval, inputs(t))?;
            samples.push((self.time, out));
        }
        Ok(samples)
    }
}

/// Checks the inputs against their limits (which are finite, so that NaN and infinity fail
/// them too); which rule failed is worked out only when one did.
#[inline]
fn check_inputs(inputs: &Inputs) -> Result<(), StepError> {
    let within = |value: f64, range: Limits| (range.min..=range.max).contains(&value);
    if within(inputs.airspeed, limits::AIRSPEED)
        & within(inputs.external_force, limits::EXTERNAL_FORCE)
        & within(inputs.external_moment, limits::EXTERNAL_MOMENT)
        & within(inputs.flap_command, limits::FLAP_COMMAND)
        & within(inputs.gust_velocity, limits::GUST_VELOCITY)
    {
        Ok(())
    } else {
        input_problem(inputs).map_or(Ok(()), Err)
    }
}

/// The prescribed-motion inputs against their limits (checked only when the motion is
/// prescribed: otherwise nothing reads them).
fn check_prescribed_motion(inputs: &Inputs) -> Result<(), StepError> {
    let m = &inputs.prescribed;
    let named = [
        (
            "y_prescribed",
            m.displacement[PLUNGE],
            limits::PRESCRIBED_PLUNGE,
        ),
        (
            "alpha_prescribed",
            m.displacement[PITCH],
            limits::PRESCRIBED_PITCH,
        ),
        (
            "y_dot_prescribed",
            m.velocity[PLUNGE],
            limits::PRESCRIBED_PLUNGE_RATE,
        ),
        (
            "alpha_dot_prescribed",
            m.velocity[PITCH],
            limits::PRESCRIBED_PITCH_RATE,
        ),
        (
            "y_ddot_prescribed",
            m.acceleration[PLUNGE],
            limits::PRESCRIBED_PLUNGE_ACCELERATION,
        ),
        (
            "alpha_ddot_prescribed",
            m.acceleration[PITCH],
            limits::PRESCRIBED_PITCH_ACCELERATION,
        ),
    ];
    non_finite(&named)
        .or_else(|| outside_limits(&named))
        .map_or(Ok(()), Err)
}

/// The first rule of [`check_inputs`] that `inputs` break, if any.
#[cold]
#[inline(never)]
fn input_problem(inputs: &Inputs) -> Option<StepError> {
    let named = [
        ("V_inf", inputs.airspeed, limits::AIRSPEED),
        ("F_ext", inputs.external_force, limits::EXTERNAL_FORCE),
        ("M_ext", inputs.external_moment, limits::EXTERNAL_MOMENT),
        ("beta_cmd", inputs.flap_command, limits::FLAP_COMMAND),
        ("w_gust", inputs.gust_velocity, limits::GUST_VELOCITY),
    ];
    non_finite(&named)
        .or_else(|| (inputs.airspeed < 0.0).then_some(StepError::NegativeAirspeed(inputs.airspeed)))
        .or_else(|| outside_limits(&named))
}

/// The first of the named inputs that is NaN or infinite.
fn non_finite(named: &[(&'static str, f64, Limits)]) -> Option<StepError> {
    named
        .iter()
        .find(|(_, value, _)| !value.is_finite())
        .map(|&(name, value, _)| StepError::NonFiniteInput { name, value })
}

/// The first of the named inputs outside its limits.
fn outside_limits(named: &[(&'static str, f64, Limits)]) -> Option<StepError> {
    named
        .iter()
        .find(|(_, value, range)| !(range.min..=range.max).contains(value))
        .map(|&(name, value, range)| StepError::InputOutsideLimits {
            name,
            value,
            min: range.min,
            max: range.max,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_input_is_refused_and_leaves_the_wing_untouched() {
        let mut wing = Wing::new(Params::default()).unwrap();
        let before = wing.clone();
        let err = wing
            .advance(
                0.01,
                Inputs {
                    external_moment: f64::NAN,
                    ..Inputs::default()
                },
            )
            .unwrap_err();
        assert!(err.to_string().contains("M_ext = NaN"), "{err}");
        assert_eq!(wing, before);
        let err = wing.advance(0.01, Inputs::with_airspeed(-3.0)).unwrap_err();
        assert!(err.to_string().contains("V_inf = -3"), "{err}");
        assert_eq!(wing, before);
    }

    #[test]
    fn nonpositive_or_infinite_interval_is_refused() {
        let mut wing = Wing::new(Params::default()).unwrap();
        for h in [0.0, -0.01, f64::INFINITY, f64::NAN] {
            assert!(matches!(
                wing.advance(h, Inputs::default()),
                Err(StepError::BadInterval(_))
            ));
        }
        assert_eq!(wing.time(), 0.0);
    }

    #[test]
    fn a_step_needing_more_than_the_substep_limit_is_refused_before_any_work() {
        let mut wing = Wing::new(Params {
            internal_step: 1e-6,
            ..Params::default()
        })
        .unwrap();
        let before = wing.clone();
        assert!(wing.advance(0.01, Inputs::default()).is_ok());
        let err = wing.advance(1.5, Inputs::default()).unwrap_err();
        assert!(matches!(err, StepError::TooManySubsteps { .. }), "{err}");
        assert!(err.to_string().contains("1500000 internal steps"), "{err}");
        assert_ne!(wing, before);
        assert_eq!(wing.time(), 0.01);
    }

    #[test]
    fn divergence_is_reported_and_rolled_back() {
        // Far past flutter with linear springs the motion grows without bound.
        let mut wing = Wing::new(Params {
            internal_step: 0.01,
            ..Params::default()
        })
        .unwrap();
        let mut result = Ok(Outputs::default());
        let mut last_good = wing.clone();
        for _ in 0..20_000 {
            last_good = wing.clone();
            result = wing.advance(0.05, Inputs::with_airspeed(200.0));
            if result.is_err() {
                break;
            }
        }
        assert!(
            matches!(result, Err(StepError::Diverged { .. })),
            "{result:?}"
        );
        assert!(wing.state().is_finite());
        assert_eq!(
            wing, last_good,
            "a failed step must leave the wing where it was"
        );
    }

    #[test]
    fn integrate_then_outputs_is_advance() {
        let params = Params {
            pitch_hardening: 50.0,
            plunge_hardening: 0.09,
            ..Params::default()
        };
        let inputs = Inputs::with_airspeed(15.0);
        let (mut a, mut b) = (Wing::new(params).unwrap(), Wing::new(params).unwrap());
        for _ in 0..500 {
            let out = a.advance(0.005, inputs).unwrap();
            b.integrate(0.005, &inputs).unwrap();
            assert_eq!(b.outputs(&inputs), out);
        }
        assert_eq!(a, b);
        assert!(matches!(
            b.integrate(0.0, &inputs),
            Err(StepError::BadInterval(_))
        ));
    }

    #[test]
    fn a_step_to_a_finite_state_with_infinite_loads_is_a_divergence() {
        // A motion that has already run away (the randomised call sequences reached one
        // through an enormous force, which the inputs' limits now refuse): one more step ends
        // at a state whose cubic spring forces, accelerations and loads overflow. The step
        // must fail and roll back, not hand out infinite outputs.
        let mut wing = Wing::new(Params {
            plunge_hardening: 0.09,
            ..Params::default()
        })
        .unwrap();
        wing.set_state(0.0, State::new(1e29, 0.0, 1e33, 0.0));
        let before = wing.clone();
        let pushed = Inputs::with_airspeed(100.0);
        let result = wing.advance(1.28e-3, pushed);
        assert!(
            matches!(result, Err(StepError::Diverged { .. })),
            "{result:?}"
        );
        assert_eq!(wing, before);
        assert!(wing.outputs(&pushed).plunge.is_finite());
    }

    #[test]
    fn reset_replays_the_same_trajectory() {
        let mut wing = Wing::new(Params {
            pitch_hardening: 50.0,
            solver: crate::Solver::Houbolt,
            ..Params::default()
        })
        .unwrap();
        let run = |wing: &mut Wing| {
            (0..500)
                .map(|_| wing.advance(0.004, Inputs::with_airspeed(15.0)).unwrap())
                .collect::<Vec<_>>()
        };
        let first = run(&mut wing);
        wing.reset();
        assert_eq!(wing.time(), 0.0);
        assert_eq!(run(&mut wing), first);
    }

    #[test]
    fn steady_wind_settles_on_the_static_equilibrium() {
        // Lift is up, so a nose-up static angle lifts the wing: y (positive down) goes negative.
        let params = Params {
            static_angle: 0.05,
            plunge_friction: 0.0,
            pitch_friction: 0.0,
            pitch_hardening: 50.0,
            plunge_hardening: 0.09,
            initial_plunge: 0.0,
            initial_pitch: 0.0,
            ..Params::default()
        };
        let inputs = Inputs {
            airspeed: 10.0,
            external_force: 2.0,
            external_moment: 0.05,
            ..Inputs::default()
        };
        let mut wing = Wing::new(params).unwrap();
        for _ in 0..200 {
            wing.advance(1.0, inputs).unwrap();
        }
        let expected = analysis::equilibrium(&params, &inputs).unwrap();
        let reached = wing.state().displacement;
        assert!(
            (reached - expected).norm() < 1e-9,
            "{reached} vs {expected}"
        );
        let out = wing.outputs(&inputs);
        // At rest the springs carry the external and aerodynamic loads.
        let spring = wing.model().spring_loads(&reached);
        assert!((spring[PLUNGE] - (inputs.external_force - out.lift)).abs() < 1e-9);
        assert!((spring[PITCH] - (inputs.external_moment + out.moment)).abs() < 1e-9);
        assert!(out.lift > 0.0);
    }
}
