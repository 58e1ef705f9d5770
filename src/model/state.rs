//! The state of the wing, its time derivative and the inputs that drive it.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};
use std::ops::{Add, Mul};

/// Index of the plunge degree of freedom in every two-component vector.
pub const PLUNGE: usize = 0;
/// Index of the pitch degree of freedom in every two-component vector.
pub const PITCH: usize = 1;

/// How many inputs there are ([`Inputs::to_array`]).
pub const INPUT_COUNT: usize = 11;

/// How many continuous states there are ([`State::to_array`]).
pub const STATE_COUNT: usize = 12;

/// The inputs of SPEC section 4, held constant over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Inputs {
    /// Freestream velocity (V_inf, m/s).
    pub airspeed: f64,
    /// External force on the elastic axis along +y, i.e. downward (F_ext, N).
    pub external_force: f64,
    /// External moment about the elastic axis, nose-up (M_ext, N m).
    pub external_moment: f64,
    /// Flap deflection commanded of the servo, trailing edge down (beta_cmd, rad; SPEC
    /// section 7).
    #[serde(default)]
    pub flap_command: f64,
    /// Vertical gust velocity at the wing, positive up (w_gust, m/s; SPEC section 7).
    #[serde(default)]
    pub gust_velocity: f64,
    /// The motion that pitch and plunge follow with `motion = prescribed` (SPEC section 9);
    /// unused otherwise.
    #[serde(default)]
    pub prescribed: PrescribedMotion,
}

/// A prescribed motion of the structure at one instant (SPEC section 9): the inputs
/// y_prescribed, alpha_prescribed, their rates and their accelerations, each a (plunge, pitch)
/// pair indexed by [`PLUNGE`] and [`PITCH`] like the [`State`]'s.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PrescribedMotion {
    /// (y, alpha) in m and rad.
    pub displacement: Vector2<f64>,
    /// (y', alpha') in m/s and rad/s.
    pub velocity: Vector2<f64>,
    /// (y'', alpha'') in m/s^2 and rad/s^2.
    pub acceleration: Vector2<f64>,
}

impl Inputs {
    /// The inputs as one vector, in the order of [`Inputs::from_array`]: (V_inf, F_ext, M_ext,
    /// beta_cmd, w_gust, y_prescribed, alpha_prescribed, y_dot_prescribed,
    /// alpha_dot_prescribed, y_ddot_prescribed, alpha_ddot_prescribed).
    #[must_use]
    pub fn to_array(&self) -> [f64; INPUT_COUNT] {
        let m = &self.prescribed;
        [
            self.airspeed,
            self.external_force,
            self.external_moment,
            self.flap_command,
            self.gust_velocity,
            m.displacement[PLUNGE],
            m.displacement[PITCH],
            m.velocity[PLUNGE],
            m.velocity[PITCH],
            m.acceleration[PLUNGE],
            m.acceleration[PITCH],
        ]
    }

    /// The inputs of a vector in the order of [`Inputs::to_array`].
    #[must_use]
    pub fn from_array(u: [f64; INPUT_COUNT]) -> Self {
        Inputs {
            airspeed: u[0],
            external_force: u[1],
            external_moment: u[2],
            flap_command: u[3],
            gust_velocity: u[4],
            prescribed: PrescribedMotion {
                displacement: Vector2::new(u[5], u[6]),
                velocity: Vector2::new(u[7], u[8]),
                acceleration: Vector2::new(u[9], u[10]),
            },
        }
    }

    /// Inputs with the given freestream velocity and no external loads.
    #[must_use]
    pub fn with_airspeed(airspeed: f64) -> Self {
        Inputs {
            airspeed,
            ..Inputs::default()
        }
    }

    /// True when every input is a finite number.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|u| u.is_finite())
    }
}

/// Complete dynamic state: displacements, velocities, the aerodynamic lag states, the flap
/// servo's and the gust's lag states.
///
/// The lag states are those of the unsteady (Wagner/Jones, Küssner) aerodynamics; they stay
/// zero with quasi-steady aerodynamics. Everything lives on the stack.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct State {
    /// (y, alpha): plunge (m, positive down) and pitch (rad, positive nose-up).
    pub displacement: Vector2<f64>,
    /// (y', alpha') in m/s and rad/s.
    pub velocity: Vector2<f64>,
    /// The two lag states of the Jones approximation of Wagner's function (m/s, filtered
    /// downwash).
    pub aero_lag: Vector2<f64>,
    /// The flap servo: deflection beta (rad, trailing edge down) and its rate beta' (rad/s).
    #[serde(default)]
    pub servo: Vector2<f64>,
    /// The two lag states of the Küssner approximation, through which the gust reaches the
    /// circulation in unsteady aerodynamics (m/s, filtered gust velocity).
    #[serde(default)]
    pub gust_lag: Vector2<f64>,
    /// The dynamic-stall states (SPEC section 9, `aero_model = dynamic_stall`): the lagged
    /// potential-flow lift coefficient c_l^p' (the pressure lag, 1) and the separation deficit
    /// 1 - f of the lagged separation point f (the boundary-layer lag, 1). Zero, attached flow
    /// at rest, with the other models.
    #[serde(default)]
    pub stall: Vector2<f64>,
}

impl State {
    /// A state at rest-free initial conditions with zero aerodynamic lag.
    #[must_use]
    pub fn new(plunge: f64, pitch: f64, plunge_rate: f64, pitch_rate: f64) -> Self {
        State {
            displacement: Vector2::new(plunge, pitch),
            velocity: Vector2::new(plunge_rate, pitch_rate),
            aero_lag: Vector2::zeros(),
            servo: Vector2::zeros(),
            gust_lag: Vector2::zeros(),
            stall: Vector2::zeros(),
        }
    }

    /// The state as one vector: (y, alpha, y', alpha', the two Wagner lags, beta, beta', the two
    /// Küssner lags, the two dynamic-stall states). The order of the continuous states of the Model Exchange FMU and of the
    /// linear model's A matrix.
    #[must_use]
    #[inline]
    pub fn to_array(&self) -> [f64; STATE_COUNT] {
        [
            self.displacement[PLUNGE],
            self.displacement[PITCH],
            self.velocity[PLUNGE],
            self.velocity[PITCH],
            self.aero_lag[0],
            self.aero_lag[1],
            self.servo[0],
            self.servo[1],
            self.gust_lag[0],
            self.gust_lag[1],
            self.stall[0],
            self.stall[1],
        ]
    }

    /// The state of a vector in the order of [`State::to_array`].
    #[must_use]
    pub fn from_array(x: [f64; STATE_COUNT]) -> Self {
        State {
            displacement: Vector2::new(x[0], x[1]),
            velocity: Vector2::new(x[2], x[3]),
            aero_lag: Vector2::new(x[4], x[5]),
            servo: Vector2::new(x[6], x[7]),
            gust_lag: Vector2::new(x[8], x[9]),
            stall: Vector2::new(x[10], x[11]),
        }
    }

    /// Plunge displacement y (m).
    #[must_use]
    pub fn plunge(&self) -> f64 {
        self.displacement[PLUNGE]
    }

    /// Pitch angle alpha (rad).
    #[must_use]
    pub fn pitch(&self) -> f64 {
        self.displacement[PITCH]
    }

    /// Flap deflection beta (rad, trailing edge down).
    #[must_use]
    pub fn flap(&self) -> f64 {
        self.servo[0]
    }

    /// Flap rate beta' (rad/s).
    #[must_use]
    pub fn flap_rate(&self) -> f64 {
        self.servo[1]
    }

    /// The state moved along `rate` for a time `h` (one Euler increment, the building block of
    /// every integrator).
    #[must_use]
    pub fn advanced(&self, rate: &StateRate, h: f64) -> State {
        State {
            displacement: self.displacement + rate.velocity * h,
            velocity: self.velocity + rate.acceleration * h,
            aero_lag: self.aero_lag + rate.aero_lag * h,
            servo: self.servo + rate.servo * h,
            gust_lag: self.gust_lag + rate.gust_lag * h,
            stall: self.stall + rate.stall * h,
        }
    }

    /// True when every component is a finite number.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.displacement.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.aero_lag.iter().all(|v| v.is_finite())
            && self.servo.iter().all(|v| v.is_finite())
            && self.gust_lag.iter().all(|v| v.is_finite())
            && self.stall.iter().all(|v| v.is_finite())
    }

    /// True when every component is smaller than `bound` in magnitude (NaN never is).
    ///
    /// Evaluated without early exit: twelve independent comparisons are cheaper than a chain of
    /// `max` (this runs once per communication step, see `Wing::integrate`).
    #[must_use]
    pub fn is_within(&self, bound: f64) -> bool {
        self.displacement
            .iter()
            .chain(self.velocity.iter())
            .chain(self.aero_lag.iter())
            .chain(self.servo.iter())
            .chain(self.gust_lag.iter())
            .chain(self.stall.iter())
            .fold(true, |within, v| within & (v.abs() < bound))
    }
}

/// Time derivative of a [`State`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StateRate {
    /// (y', alpha').
    pub velocity: Vector2<f64>,
    /// (y'', alpha'').
    pub acceleration: Vector2<f64>,
    /// Rates of the aerodynamic lag states.
    pub aero_lag: Vector2<f64>,
    /// (beta', beta''): the flap servo's rate and acceleration.
    pub servo: Vector2<f64>,
    /// Rates of the Küssner lag states.
    pub gust_lag: Vector2<f64>,
    /// Rates of the dynamic-stall states.
    pub stall: Vector2<f64>,
}

impl StateRate {
    /// The rate as one vector, in the order of [`State::to_array`].
    #[must_use]
    #[inline]
    pub fn to_array(&self) -> [f64; STATE_COUNT] {
        State {
            displacement: self.velocity,
            velocity: self.acceleration,
            aero_lag: self.aero_lag,
            servo: self.servo,
            gust_lag: self.gust_lag,
            stall: self.stall,
        }
        .to_array()
    }
}

impl Add for StateRate {
    type Output = StateRate;
    fn add(self, other: StateRate) -> StateRate {
        StateRate {
            velocity: self.velocity + other.velocity,
            acceleration: self.acceleration + other.acceleration,
            aero_lag: self.aero_lag + other.aero_lag,
            servo: self.servo + other.servo,
            gust_lag: self.gust_lag + other.gust_lag,
            stall: self.stall + other.stall,
        }
    }
}

impl Mul<f64> for StateRate {
    type Output = StateRate;
    fn mul(self, factor: f64) -> StateRate {
        StateRate {
            velocity: self.velocity * factor,
            acceleration: self.acceleration * factor,
            aero_lag: self.aero_lag * factor,
            servo: self.servo * factor,
            gust_lag: self.gust_lag * factor,
            stall: self.stall * factor,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vectors_keep_every_component_in_place() {
        let x: [f64; STATE_COUNT] = std::array::from_fn(|i| i as f64 + 0.5);
        let state = State::from_array(x);
        assert_eq!(state.to_array(), x);
        assert_eq!((state.pitch(), state.flap_rate()), (1.5, 7.5));
        assert_eq!(state.gust_lag[1], 9.5);
        assert_eq!(state.stall[1], 11.5);
        let u: [f64; INPUT_COUNT] = std::array::from_fn(|i| i as f64 + 1.0);
        let inputs = Inputs::from_array(u);
        assert_eq!((inputs.external_moment, inputs.gust_velocity), (3.0, 5.0));
        let m = &inputs.prescribed;
        assert_eq!((m.displacement[PITCH], m.velocity[PLUNGE]), (7.0, 8.0));
        assert_eq!(m.acceleration[PITCH], 11.0);
        assert_eq!(inputs.to_array(), u);
    }

    #[test]
    fn is_within_bounds_every_component_and_never_holds_for_nan() {
        let bound = 1e30;
        assert!(State::new(1.0, -2.0, 3.0, -4.0).is_within(bound));
        for component in 0..STATE_COUNT {
            for (value, within) in [
                (0.999e30, true),
                (-0.999e30, true),
                (1e30, false),
                (-1e30, false),
                (f64::INFINITY, false),
                (f64::NEG_INFINITY, false),
                (f64::NAN, false),
            ] {
                let mut state = State::default();
                let vectors = [
                    &mut state.displacement,
                    &mut state.velocity,
                    &mut state.aero_lag,
                    &mut state.servo,
                    &mut state.gust_lag,
                    &mut state.stall,
                ];
                vectors[component / 2][component % 2] = value;
                assert_eq!(state.is_within(bound), within, "{component}: {value}");
            }
        }
    }
}
