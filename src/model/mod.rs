//! The equations of motion of the pitch/plunge wing (SPEC section 2, seed Eqs. 6-7 corrected).
//!
//! In matrix form, with q = (y, alpha),
//!
//! ```text
//! M(alpha) q'' = f(q, q', z, inputs) + friction
//! M11 = m_T + s pi rho b^2
//! M12 = M21 = m_w r cos(alpha + theta) - s pi rho b^3 a
//! M22 = I_e + s pi rho b^4 (1/8 + a^2)
//! f_y     =  m_w r sin(alpha + theta) alpha'^2 - C_y y' - K_y (y + xi y^3) - s L' + F_ext
//! f_alpha = -C_alpha alpha' - K_alpha (alpha + zeta alpha^3) + s M' + M_ext
//! ```
//!
//! where L' and M' are the aerodynamic loads without their apparent-mass (acceleration) terms.
//! The flap's servo (SPEC section 7) moves on its own: its deflection, rate and acceleration
//! enter L' and M' as known loads, and the wing does not push back on it. A free flap
//! (`flap_drive = hinge_spring`, [`free_flap`]) is a third degree of freedom instead: its
//! acceleration terms move into the mass matrix, and the system of three is reduced to pitch
//! and plunge for the friction, the flap's acceleration following from theirs.
//!
//! With `motion = prescribed` (SPEC section 9) none of this moves the structure: pitch and
//! plunge follow the prescribed-motion inputs ([`Model::follow`]), their accelerations are the
//! prescribed ones, and only the aerodynamic lags and the servo are integrated.
//!
//! The exact derivatives of these equations and of the outputs along a direction (the
//! tangent-linear equations, for FMI directional derivatives and linearisation about any state)
//! are [`Model::derivative_tangent`], [`Model::output_tangent`] and [`Model::jacobians`].

pub mod aero;
pub mod flap;
pub mod free_flap;
pub mod friction;
pub mod outputs;
pub mod polar;
pub mod servo;
pub mod spring;
pub mod state;
mod tangent;
mod trig;

use crate::params::{FlapDrive, Motion, Params};
use aero::{Aerodynamics, Loads};
use free_flap::FreeFlap;
use friction::{Contact, Contacts, FrictionLaw};
use nalgebra::{Matrix2, Vector2};
use outputs::Outputs;
use servo::Servo;
use spring::Spring;
pub use state::{
    Inputs, PrescribedMotion, State, StateRate, INPUT_COUNT, PITCH, PLUNGE, STATE_COUNT,
};
use std::borrow::Cow;
pub use tangent::Jacobians;

/// The wing's equations of motion with every coefficient computed once from its [`Params`].
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    params: Params,
    aero: Aerodynamics,
    /// The friction limits of both DOFs, Coulomb's or Stribeck's (SPEC sections 2 and 8).
    friction: FrictionLaw,
    /// m_w r, the static imbalance that couples the two DOFs (kg m).
    imbalance: f64,
    /// The flap's servo.
    servo: Servo,
    /// The plunge and the pitch spring, indexed by [`PLUNGE`] and [`PITCH`].
    springs: [Spring; 2],
    /// Whether either spring has corners, decided once: the seed's springs keep the short path
    /// through every evaluation.
    piecewise: bool,
    /// Neither corners nor a Stribeck effect: the laws of the seed.
    seed_laws: bool,
    /// `motion = prescribed`: the structure follows the inputs (SPEC section 9).
    prescribed: bool,
    /// Either spring is preloaded (SPEC section 8): its preload holds with the friction at 0.
    preloaded: bool,
    /// The flap as a degree of freedom (`flap_drive = hinge_spring`); `None`: the servo's.
    free_flap: Option<FreeFlap>,
}

impl Model {
    /// The equations for `params` (which the caller has validated); with dynamic stall, of the
    /// shipped NACA 0012 polar.
    #[must_use]
    pub fn new(params: &Params) -> Self {
        Self::with_polar(params, None)
    }

    /// The equations for `params`, with dynamic stall of the polar whose curves are `curves`
    /// (`None`: the shipped NACA 0012 polar; unused by the other aerodynamic models).
    #[must_use]
    pub fn with_polar(params: &Params, curves: Option<polar::StallCurves>) -> Self {
        let prescribed = params.motion == Motion::Prescribed;
        // A prescribed motion has no friction events nor spring corners to stop at: the
        // structure's own laws play no part in it.
        let free_flap = (params.flap_drive == FlapDrive::HingeSpring)
            .then(|| FreeFlap::new(params, &aero::FlapTerms::new(params)));
        let piecewise = !prescribed
            && (params.plunge_spring().has_corners()
                || params.pitch_spring().has_corners()
                || free_flap.is_some_and(|flap| flap.spring().has_corners()));
        let acting = if prescribed { 0.0 } else { 1.0 };
        let friction = FrictionLaw::new(
            Vector2::new(
                params.plunge_friction_force(),
                params.pitch_friction_moment(),
            ) * acting,
            Vector2::new(
                params.plunge_breakaway_force(),
                params.pitch_breakaway_moment(),
            ) * acting,
            Vector2::new(
                params.plunge_stribeck_velocity,
                params.pitch_stribeck_velocity,
            ),
        );
        let preloaded = piecewise
            && (params.plunge_spring().has_preload() || params.pitch_spring().has_preload());
        Model {
            params: *params,
            aero: Aerodynamics::with_curves(params, curves),
            friction,
            imbalance: params.pitch_mass * params.cg_offset,
            servo: params.servo(),
            springs: [params.plunge_spring(), params.pitch_spring()],
            piecewise,
            // The prescribed motion takes the path that tests for the laws of section 8, so
            // that the seed's path tests for nothing.
            seed_laws: !piecewise && !friction.has_stribeck() && !prescribed && free_flap.is_none(),
            prescribed,
            preloaded,
            free_flap,
        }
    }

    /// True when either spring is preloaded (SPEC section 8).
    #[must_use]
    #[inline]
    pub fn has_preload(&self) -> bool {
        self.preloaded
    }

    /// True when something holds `dof` at rest in its present mode: its friction, or, while it
    /// is stuck, its spring's preload (which holds it at 0, SPEC section 8).
    #[must_use]
    #[inline]
    pub fn holds(&self, dof: usize, contacts: &Contacts) -> bool {
        self.friction.acts_on(dof)
            || (self.preloaded && self.springs[dof].has_preload() && contacts[dof].is_stuck())
    }

    /// The limits against DOFs slipping at `state`: friction's sliding limits (SPEC sections 2
    /// and 8).
    #[must_use]
    #[inline]
    pub fn sliding_limits(&self, state: &State) -> Vector2<f64> {
        self.friction.sliding(&state.velocity)
    }

    /// The largest loads that hold DOFs at rest at `state`: friction's static limits, and for a
    /// DOF at exactly 0 its spring's preload too (SPEC section 8: the preload's load is anything
    /// in [-P, P] there).
    #[must_use]
    #[inline]
    pub fn holding_limits(&self, state: &State) -> Vector2<f64> {
        let breakaway = *self.friction.breakaway();
        if !self.preloaded {
            return breakaway;
        }
        breakaway
            + Vector2::from_fn(|dof, _| {
                if state.displacement[dof] == 0.0 {
                    self.springs[dof].preload
                } else {
                    0.0
                }
            })
    }

    /// `inputs` with the springs' preloads P sgn(x) (SPEC section 8) taken into the external
    /// loads, the one place the equations meet them: a DOF off 0 feels its side's, one slipping
    /// from 0 the side it moves to, one held at 0 none (the holding reaction, within
    /// [`Model::holding_limits`], is its preload). Between the corners where a step stops the
    /// side does not change, so the stepper takes these loads once per part of a step, and no
    /// stage of the springs' law carries the preload's jump.
    #[must_use]
    #[inline]
    pub fn preloaded_inputs<'a>(
        &self,
        state: &State,
        contacts: &Contacts,
        inputs: &'a Inputs,
    ) -> Cow<'a, Inputs> {
        // Borrowed without a preload: no copy of the inputs on the seed's path.
        if self.preloaded {
            Cow::Owned(self.preload_into(state, contacts, inputs))
        } else {
            Cow::Borrowed(inputs)
        }
    }

    #[inline(never)]
    fn preload_into(&self, state: &State, contacts: &Contacts, inputs: &Inputs) -> Inputs {
        let side = |dof: usize| {
            let x = state.displacement[dof];
            match contacts[dof] {
                _ if x != 0.0 => x.signum(),
                Contact::Slipping { direction } => direction,
                Contact::Stuck => 0.0,
            }
        };
        Inputs {
            external_force: inputs.external_force - self.springs[PLUNGE].preload * side(PLUNGE),
            external_moment: inputs.external_moment - self.springs[PITCH].preload * side(PITCH),
            ..*inputs
        }
    }

    /// True with `motion = prescribed`: the structure follows the inputs (SPEC section 9).
    #[must_use]
    #[inline]
    pub fn has_prescribed_motion(&self) -> bool {
        self.prescribed
    }

    /// `state` with the structure (y, alpha, y', alpha') where the prescribed-motion inputs
    /// put it, when the motion is prescribed; `state` itself otherwise. The lags and the servo
    /// keep their values.
    #[must_use]
    #[inline]
    pub fn follow(&self, state: &State, inputs: &Inputs) -> State {
        if self.prescribed {
            State {
                displacement: inputs.prescribed.displacement,
                velocity: inputs.prescribed.velocity,
                ..*state
            }
        } else {
            *state
        }
    }

    /// The free flap (`flap_drive = hinge_spring`); `None` with the servo-driven flap.
    #[must_use]
    #[inline]
    pub fn free_flap(&self) -> Option<&FreeFlap> {
        self.free_flap.as_ref()
    }

    /// True when either spring, or a free flap's hinge spring, has corners (freeplay or a
    /// bilinear law, SPEC section 8).
    #[must_use]
    #[inline]
    pub fn has_piecewise_springs(&self) -> bool {
        self.piecewise
    }

    /// The plunge and the pitch spring, indexed by [`PLUNGE`] and [`PITCH`].
    #[must_use]
    pub fn springs(&self) -> &[Spring; 2] {
        &self.springs
    }

    /// The flap's servo.
    #[must_use]
    pub fn servo(&self) -> &Servo {
        &self.servo
    }

    /// The servo's acceleration beta'' at `state` under the command of `inputs`. A free flap's
    /// acceleration is not a load but an unknown of the equations ([`Model::derivative`]).
    #[must_use]
    #[inline]
    pub fn flap_acceleration(&self, state: &State, inputs: &Inputs) -> f64 {
        self.servo
            .acceleration(state.servo[0], state.servo[1], inputs.flap_command)
    }

    /// The parameters these equations were built from.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The aerodynamic model.
    #[must_use]
    pub fn aerodynamics(&self) -> &Aerodynamics {
        &self.aero
    }

    /// The kinetic (Coulomb) friction limits of plunge (N) and pitch (N m).
    #[must_use]
    pub fn friction_limits(&self) -> &Vector2<f64> {
        self.friction.kinetic()
    }

    /// The friction law of both DOFs: kinetic, static and sliding limits.
    #[must_use]
    pub fn friction(&self) -> &FrictionLaw {
        &self.friction
    }

    /// cos and sin of alpha + theta in the kinematic terms; (1, 0) with linear kinematics.
    #[inline]
    fn kinematic_terms(&self, pitch: f64) -> (f64, f64) {
        if self.params.kinematic_nonlinearity {
            let (sin, cos) = trig::sin_cos(pitch + self.params.static_angle);
            (cos, sin)
        } else {
            (1.0, 0.0)
        }
    }

    /// The symmetric mass matrix M(alpha), structural plus apparent mass (SPEC section 2).
    #[must_use]
    pub fn mass_matrix(&self, pitch: f64) -> Matrix2<f64> {
        let (cos, _) = self.kinematic_terms(pitch);
        self.mass_matrix_with(cos)
    }

    #[inline]
    fn mass_matrix_with(&self, cos: f64) -> Matrix2<f64> {
        let (a11, a12, a22) = self.aero.apparent_mass_entries();
        let m12 = self.imbalance * cos + a12;
        Matrix2::new(
            self.params.plunge_mass + a11,
            m12,
            m12,
            self.params.pitch_inertia + a22,
        )
    }

    /// Spring restoring loads (K_y (u + xi u^3), K_alpha (u + zeta u^3)), u the deflection
    /// past any freeplay (SPEC sections 2 and 8), without the preloads (which
    /// [`Model::preloaded_inputs`] carries).
    #[must_use]
    #[inline]
    pub fn spring_loads(&self, displacement: &Vector2<f64>) -> Vector2<f64> {
        self.spring_loads_for::<false>(displacement)
    }

    /// [`Model::spring_loads`]; with `SEED` the caller has checked that the springs are the
    /// seed's (no corners), and the test is not repeated.
    #[inline(always)]
    fn spring_loads_for<const SEED: bool>(&self, displacement: &Vector2<f64>) -> Vector2<f64> {
        if !SEED && self.piecewise {
            return self.piecewise_spring_loads(displacement);
        }
        let p = &self.params;
        let (y, alpha) = (displacement[PLUNGE], displacement[PITCH]);
        Vector2::new(
            p.plunge_stiffness * (y + p.plunge_hardening * y * y * y),
            p.pitch_stiffness * (alpha + p.pitch_hardening * alpha * alpha * alpha),
        )
    }

    // Inlined: only the instantiation that is not the seed's reaches it (out of line it cost a
    // call and the caller's saved registers in every stage, 1.40x against 1.28x for the Fig. 8
    // cycle with pitch freeplay).
    #[inline]
    fn piecewise_spring_loads(&self, displacement: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(
            self.springs[PLUNGE].elastic_load(displacement[PLUNGE]),
            self.springs[PITCH].elastic_load(displacement[PITCH]),
        )
    }

    /// The generalised forces f of the module docs: everything but inertia, friction and the
    /// preloads (which come with `inputs` from [`Model::preloaded_inputs`]).
    #[must_use]
    pub fn applied_loads(&self, state: &State, inputs: &Inputs) -> Vector2<f64> {
        let (_, sin) = self.kinematic_terms(state.pitch());
        let flap_acceleration = self.load_flap_acceleration(state, inputs);
        self.applied_loads_with::<false>(sin, state, inputs, flap_acceleration)
    }

    #[inline(always)]
    fn applied_loads_with<const SEED: bool>(
        &self,
        sin: f64,
        state: &State,
        inputs: &Inputs,
        flap_acceleration: f64,
    ) -> Vector2<f64> {
        let p = &self.params;
        let v = &state.velocity;
        let centripetal = self.imbalance * sin * v[PITCH] * v[PITCH];
        let damping = Vector2::new(p.plunge_damping * v[PLUNGE], p.pitch_damping * v[PITCH]);
        Vector2::new(centripetal + inputs.external_force, inputs.external_moment)
            - damping
            - self.spring_loads_for::<SEED>(&state.displacement)
            + self.aero.velocity_loads(state, inputs, flap_acceleration)
    }

    /// The flap's acceleration as a load on the wing: the servo's, 0 for a free flap (whose
    /// acceleration terms are in the mass matrix).
    #[inline]
    fn load_flap_acceleration(&self, state: &State, inputs: &Inputs) -> f64 {
        if self.free_flap.is_some() {
            0.0
        } else {
            self.flap_acceleration(state, inputs)
        }
    }

    /// Mass matrix and applied loads at one state, sharing one evaluation of sin and cos; with
    /// a free flap those of pitch and plunge with the flap's acceleration eliminated
    /// ([`FreeFlap::reduce`]), the system the friction resolves.
    #[must_use]
    #[inline(always)]
    pub fn mass_and_loads(&self, state: &State, inputs: &Inputs) -> (Matrix2<f64>, Vector2<f64>) {
        let flap_acceleration = self.load_flap_acceleration(state, inputs);
        self.mass_and_loads_with::<false>(state, inputs, flap_acceleration)
    }

    #[inline(always)]
    fn mass_and_loads_with<const SEED: bool>(
        &self,
        state: &State,
        inputs: &Inputs,
        flap_acceleration: f64,
    ) -> (Matrix2<f64>, Vector2<f64>) {
        if !SEED {
            if let Some(flap) = &self.free_flap {
                let (mass, applied, _) = self.free_flap_system(flap, state, inputs);
                return (mass, applied);
            }
        }
        let (cos, sin) = self.kinematic_terms(state.pitch());
        (
            self.mass_matrix_with(cos),
            self.applied_loads_with::<SEED>(sin, state, inputs, flap_acceleration),
        )
    }

    /// The free flap's equations ([`free_flap`]) with beta'' eliminated: the reduced mass
    /// matrix and applied loads of pitch and plunge ([`FreeFlap::reduce`]), and the flap's own
    /// load g = M_beta' - C_beta beta' - K_beta(beta - beta_cmd), from which beta'' follows
    /// once q'' is known ([`FreeFlap::acceleration`]).
    #[inline]
    fn free_flap_system(
        &self,
        flap: &FreeFlap,
        state: &State,
        inputs: &Inputs,
    ) -> (Matrix2<f64>, Vector2<f64>, f64) {
        let (cos, sin) = self.kinematic_terms(state.pitch());
        let hinge = self.aero.hinge_velocity_moment(state, inputs)
            + flap.structural_moment(state.servo[0], state.servo[1], inputs.flap_command);
        // Without the flap's acceleration terms (0): they are the column c of the mass matrix.
        let (mass, applied) = flap.reduce(
            &self.mass_matrix_with(cos),
            &self.applied_loads_with::<false>(sin, state, inputs, 0.0),
            hinge,
        );
        (mass, applied, hinge)
    }

    /// [`Model::derivative_for`] with a free flap: the reduced system resolved with the
    /// friction, then beta'' from q''.
    #[inline(never)]
    fn free_flap_rate(
        &self,
        flap: &FreeFlap,
        state: &State,
        inputs: &Inputs,
        contacts: &Contacts,
    ) -> StateRate {
        let (mass, applied, hinge) = self.free_flap_system(flap, state, inputs);
        let (velocity, acceleration) =
            self.resolve_structure::<false>(state, contacts, &mass, &applied);
        StateRate {
            velocity,
            acceleration,
            aero_lag: self.aero.lag_rates(state, inputs.airspeed),
            servo: Vector2::new(state.servo[1], flap.acceleration(hinge, &acceleration)),
            gust_lag: self.aero.gust_lag_rates(state, inputs),
            stall: self.aero.stall_rates(state, inputs),
        }
    }

    /// The time derivative of `state` with the given friction contact modes.
    ///
    /// A stuck DOF neither moves nor accelerates; its friction is the reaction that holds it.
    #[must_use]
    #[inline]
    pub fn derivative(&self, state: &State, inputs: &Inputs, contacts: &Contacts) -> StateRate {
        if self.seed_laws {
            self.derivative_for::<true>(state, inputs, contacts)
        } else {
            let inputs = self.preloaded_inputs(state, contacts, inputs);
            self.derivative_for::<false>(state, &inputs, contacts)
        }
    }

    /// True when the springs and the friction are the seed's (no corners, no Stribeck effect):
    /// an integrator may then take [`Model::derivative_for`] with `SEED` for a whole step.
    #[must_use]
    #[inline]
    pub fn has_seed_laws(&self) -> bool {
        self.seed_laws
    }

    /// [`Model::derivative`]; with `SEED` the caller has checked [`Model::has_seed_laws`], so
    /// that the evaluation does not test for the laws of SPEC section 8 again (the tests sat on
    /// the critical path of every stage: 8 % of a step). The preloads are not added here: the
    /// caller passes [`Model::preloaded_inputs`].
    #[must_use]
    #[inline(always)]
    pub fn derivative_for<const SEED: bool>(
        &self,
        state: &State,
        inputs: &Inputs,
        contacts: &Contacts,
    ) -> StateRate {
        if !SEED {
            if let Some(flap) = &self.free_flap {
                return self.free_flap_rate(flap, state, inputs, contacts);
            }
        }
        let flap_acceleration = self.flap_acceleration(state, inputs);
        if !SEED && self.prescribed {
            return self.prescribed_rate(state, inputs, flap_acceleration);
        }
        let (velocity, acceleration) =
            self.structural_rate_for::<SEED>(state, inputs, contacts, flap_acceleration);
        StateRate {
            velocity,
            acceleration,
            aero_lag: self.aero.lag_rates(state, inputs.airspeed),
            servo: Vector2::new(state.servo[1], flap_acceleration),
            gust_lag: self.aero.gust_lag_rates(state, inputs),
            stall: self.aero.stall_rates(state, inputs),
        }
    }

    /// False when the flap stays exactly where it is over a step from `state` under `inputs`:
    /// driven by the servo, at rest in line and not commanded (its equations then give zero
    /// rates, and the stops cannot be reached). A free flap moves with the wing.
    #[must_use]
    #[inline]
    pub fn flap_may_move(&self, state: &State, inputs: &Inputs) -> bool {
        self.free_flap.is_some() || state.servo != Vector2::zeros() || inputs.flap_command != 0.0
    }

    /// True when only the structure moves at `state` under `inputs`: quasi-steady aerodynamics
    /// (no lag states), the servo-driven flap in line, at rest and not commanded (the servo
    /// stays so), the motion free. Then every other component of the rate is exactly 0, and an integrator
    /// may step the displacements and velocities alone ([`Model::structural_rate_for`]), to the
    /// same bits: the seed's wing and every wing whose flap is not used.
    #[must_use]
    #[inline]
    pub fn moves_structure_only(&self, state: &State, inputs: &Inputs) -> bool {
        self.aero.model == crate::params::AeroModel::QuasiSteady
            && !self.prescribed
            && !self.flap_may_move(state, inputs)
    }

    /// The structure's part of [`Model::derivative_for`], (y', alpha') and (y'', alpha''), with
    /// the servo's beta'' given: a stuck DOF neither moves nor accelerates.
    #[must_use]
    #[inline(always)]
    pub fn structural_rate_for<const SEED: bool>(
        &self,
        state: &State,
        inputs: &Inputs,
        contacts: &Contacts,
        flap_acceleration: f64,
    ) -> (Vector2<f64>, Vector2<f64>) {
        let (mass, applied) = self.mass_and_loads_with::<SEED>(state, inputs, flap_acceleration);
        self.resolve_structure::<SEED>(state, contacts, &mass, &applied)
    }

    /// The structure's rates from its mass matrix and applied loads, with the friction of the
    /// contact modes (the sliding limits only with Stribeck's law, the kinetic ones otherwise):
    /// a stuck DOF neither moves nor accelerates.
    #[inline(always)]
    fn resolve_structure<const SEED: bool>(
        &self,
        state: &State,
        contacts: &Contacts,
        mass: &Matrix2<f64>,
        applied: &Vector2<f64>,
    ) -> (Vector2<f64>, Vector2<f64>) {
        let (acceleration, _) = if !SEED && self.friction.has_stribeck() {
            let sliding = self.sliding_limits(state);
            friction::resolve(mass, applied, &sliding, contacts)
        } else {
            friction::resolve(mass, applied, self.friction.kinetic(), contacts)
        };
        let mut velocity = state.velocity;
        for dof in [PLUNGE, PITCH] {
            if contacts[dof].is_stuck() {
                velocity[dof] = 0.0;
            }
        }
        (velocity, acceleration)
    }

    /// The rate of `state` under a prescribed motion (SPEC section 9): the structure moves with
    /// its own velocity and the prescribed acceleration, so that over a step it follows the
    /// prescribed motion's second-order expansion; the lags and the servo as in free motion.
    #[cold]
    fn prescribed_rate(&self, state: &State, inputs: &Inputs, flap_acceleration: f64) -> StateRate {
        StateRate {
            velocity: state.velocity,
            acceleration: inputs.prescribed.acceleration,
            aero_lag: self.aero.lag_rates(state, inputs.airspeed),
            servo: Vector2::new(state.servo[1], flap_acceleration),
            gust_lag: self.aero.gust_lag_rates(state, inputs),
            stall: self.aero.stall_rates(state, inputs),
        }
    }

    /// Releases the stuck DOFs that the present loads pull free (see [`friction::settle`]).
    pub fn settle_contacts(&self, state: &State, inputs: &Inputs, contacts: &mut Contacts) {
        self.settle_with(state, inputs, contacts, friction::HOLDING_SLACK);
    }

    /// Releases the stuck DOF whose load has just reached its static limit (a breakaway event).
    pub fn break_loose(&self, state: &State, inputs: &Inputs, contacts: &mut Contacts) {
        self.settle_with(state, inputs, contacts, friction::BREAKAWAY_SLACK);
    }

    #[inline]
    fn settle_with(&self, state: &State, inputs: &Inputs, contacts: &mut Contacts, slack: f64) {
        if contacts.iter().any(friction::Contact::is_stuck) {
            self.settle_stuck(state, inputs, contacts, slack);
        }
    }

    /// [`Model::settle_with`] once a DOF is stuck, out of line: most steps have none.
    #[inline(never)]
    fn settle_stuck(&self, state: &State, inputs: &Inputs, contacts: &mut Contacts, slack: f64) {
        let (mass, applied) =
            self.mass_and_loads(state, &self.preloaded_inputs(state, contacts, inputs));
        let sliding = self.sliding_limits(state);
        let limits = self.holding_limits(state);
        friction::settle(&mass, &applied, &sliding, &limits, contacts, slack);
    }

    /// The friction loads (N, N m) with the given contact modes: the sliding limit against a
    /// slipping DOF, the holding reaction on a stuck one.
    #[must_use]
    pub fn friction_loads(
        &self,
        state: &State,
        inputs: &Inputs,
        contacts: &Contacts,
    ) -> Vector2<f64> {
        let (mass, applied) =
            self.mass_and_loads(state, &self.preloaded_inputs(state, contacts, inputs));
        let sliding = self.sliding_limits(state);
        friction::resolve(&mass, &applied, &sliding, contacts).1
    }

    /// Total aerodynamic lift and moment at `state` moving with `rate`.
    #[must_use]
    pub fn loads(&self, state: &State, rate: &StateRate, inputs: &Inputs) -> Loads {
        self.aero.loads(state, rate, inputs)
    }

    /// The flap's aerodynamic hinge moment (N m, positive trailing edge down) at `state`
    /// moving with `rate`.
    #[must_use]
    pub fn hinge_moment(&self, state: &State, rate: &StateRate, inputs: &Inputs) -> f64 {
        self.aero.hinge_moment(state, rate, inputs)
    }

    /// The outputs of SPEC section 4 at `state` under `inputs` with the given friction
    /// contact modes, as they are (no settling: [`crate::Wing::outputs`] settles them first).
    #[must_use]
    #[inline]
    pub fn outputs(&self, state: &State, inputs: &Inputs, contacts: &Contacts) -> Outputs {
        let rate = self.derivative(state, inputs, contacts);
        let loads = self.loads(state, &rate, inputs);
        let [lift_scale, moment_scale] = self.coefficient_scales(inputs.airspeed);
        Outputs {
            plunge: state.displacement[PLUNGE],
            pitch: state.displacement[PITCH],
            plunge_rate: state.velocity[PLUNGE],
            pitch_rate: state.velocity[PITCH],
            plunge_acceleration: rate.acceleration[PLUNGE],
            pitch_acceleration: rate.acceleration[PITCH],
            lift: loads.lift,
            moment: loads.moment,
            flap: state.flap(),
            flap_rate: state.flap_rate(),
            hinge_moment: self.hinge_moment(state, &rate, inputs),
            lift_coefficient: loads.lift * lift_scale,
            moment_coefficient: self.quarter_chord_moment(loads.lift, loads.moment) * moment_scale,
            separation: self.aero.separation(state),
        }
    }

    /// What the total lift and the total quarter-chord moment are multiplied by to give c_l and
    /// c_m (SPEC section 9): 1 / (s rho V^2 b) and 1 / (2 s rho V^2 b^2); 0 at V = 0 or in a
    /// vacuum, where the coefficients are defined as 0.
    #[must_use]
    pub fn coefficient_scales(&self, airspeed: f64) -> [f64; 2] {
        let p = &self.params;
        let dynamic = p.span * p.air_density * airspeed * airspeed * p.semichord;
        if dynamic > 0.0 {
            [1.0 / dynamic, 1.0 / (2.0 * dynamic * p.semichord)]
        } else {
            [0.0, 0.0]
        }
    }

    /// The total aerodynamic moment about the quarter chord (N m, nose-up) from the total lift
    /// and the moment about the elastic axis, b (1/2 + a) aft of it: M_c/4 = M_EA - L b (1/2 + a).
    #[must_use]
    pub fn quarter_chord_moment(&self, lift: f64, moment: f64) -> f64 {
        moment - lift * self.params.semichord * (0.5 + self.params.elastic_axis)
    }

    /// Total mechanical energy (J): kinetic energy of the structure and the apparent mass,
    /// (1/2) q'^T M(alpha) q', plus the energy stored in the springs; with a free flap its
    /// kinetic energy and its hinge spring's (with the command at 0) too.
    #[must_use]
    pub fn energy(&self, state: &State) -> f64 {
        let kinetic = 0.5
            * state
                .velocity
                .dot(&(self.mass_matrix(state.pitch()) * state.velocity));
        let flap = self.free_flap.as_ref().map_or(0.0, |flap| {
            flap.energy(&state.velocity, state.flap_rate(), state.flap())
        });
        kinetic
            + flap
            + self.springs[PLUNGE].energy(state.plunge())
            + self.springs[PITCH].energy(state.pitch())
    }
}

#[cfg(test)]
mod tests {
    use super::friction::contacts_from_velocity;
    use super::*;

    fn moving_state() -> State {
        State::new(0.01, 0.1, -0.2, 1.5)
    }

    /// The equations written out term by term from SPEC section 2, independently of the
    /// matrix form: the residual of both equations must vanish at the computed accelerations.
    #[test]
    fn derivative_satisfies_the_spec_equations() {
        let p = Params {
            plunge_hardening: 0.09,
            pitch_hardening: 50.0,
            static_angle: 0.02,
            ..Params::default()
        };
        let model = Model::new(&p);
        let s = moving_state();
        let inputs = Inputs {
            airspeed: 12.0,
            external_force: 0.3,
            external_moment: -0.04,
            ..Inputs::default()
        };
        let rate = model.derivative(&s, &inputs, &contacts_from_velocity(&s.velocity));
        let (y, al) = (s.plunge(), s.pitch());
        let (yd, ald) = (s.velocity[0], s.velocity[1]);
        let (ydd, aldd) = (rate.acceleration[0], rate.acceleration[1]);
        let (b, a, v, rho, sp) = (p.semichord, p.elastic_axis, 12.0, p.air_density, p.span);
        let pi = std::f64::consts::PI;
        let w = yd + v * (al + p.static_angle) + b * (0.5 - a) * ald;
        let lift = pi * rho * b * b * (ydd + v * ald - b * a * aldd) + 2.0 * pi * rho * v * b * w;
        let moment = pi
            * rho
            * b
            * b
            * (b * a * ydd - v * b * (0.5 - a) * ald - b * b * (0.125 + a * a) * aldd)
            + 2.0 * pi * rho * v * b * b * (0.5 + a) * w;
        let th = al + p.static_angle;
        let plunge_eq = p.plunge_mass * ydd + p.pitch_mass * p.cg_offset * th.cos() * aldd
            - p.pitch_mass * p.cg_offset * th.sin() * ald * ald
            + p.plunge_damping * yd
            + p.plunge_friction * p.plunge_mass * p.gravity * yd.signum()
            + p.plunge_stiffness * (y + p.plunge_hardening * y.powi(3))
            + sp * lift
            - 0.3;
        let pitch_eq = p.pitch_mass * p.cg_offset * th.cos() * ydd
            + p.pitch_inertia * aldd
            + p.pitch_damping * ald
            + p.pitch_friction * p.pitch_mass * p.gravity * p.bearing_radius * ald.signum()
            + p.pitch_stiffness * (al + p.pitch_hardening * al.powi(3))
            - sp * moment
            + 0.04;
        assert!(plunge_eq.abs() < 1e-10, "plunge residual {plunge_eq}");
        assert!(pitch_eq.abs() < 1e-12, "pitch residual {pitch_eq}");
        let loads = model.loads(&s, &rate, &inputs);
        assert!((loads.lift - sp * lift).abs() < 1e-10);
        assert!((loads.moment - sp * moment).abs() < 1e-12);
    }

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        let model = Model::new(&Params::default());
        for alpha in [-3.0, -1.0, 0.0, 0.5, 2.0] {
            let m = model.mass_matrix(alpha);
            assert_eq!(m[(0, 1)], m[(1, 0)]);
            assert!(m[(0, 0)] > 0.0 && m.determinant() > 0.0);
        }
    }

    #[test]
    fn linear_kinematics_drop_the_cos_and_centripetal_terms() {
        let p = Params {
            kinematic_nonlinearity: false,
            ..Params::default()
        };
        let model = Model::new(&p);
        let m = model.mass_matrix(1.0);
        assert_eq!(m, model.mass_matrix(0.0));
        let still = State::new(0.0, 1.0, 0.0, 3.0);
        let pitching = Model::new(&Params {
            pitch_damping: 0.0,
            ..p
        });
        let f = pitching.applied_loads(&still, &Inputs::default());
        assert_eq!(f[PLUNGE], 0.0);
    }
}
