//! Theodorsen's incompressible thin-airfoil loads (SPEC section 2, seed Eqs. 10-11 corrected).
//!
//! The loads split into apparent-mass (non-circulatory) terms, whose acceleration parts live in
//! the mass matrix, and circulatory terms driven by the downwash at the three-quarter chord,
//! `w = y' + V (alpha + theta) + b (1/2 - a) alpha'`. With quasi-steady aerodynamics the
//! circulation follows w at once (C = 1); with unsteady aerodynamics it follows Wagner's indicial
//! function through two lag states.

use super::state::{State, StateRate, PITCH, PLUNGE};
use crate::params::{AeroModel, Params};
use nalgebra::Vector2;
use std::f64::consts::PI;

/// R. T. Jones' approximation of Wagner's function,
/// phi(tau) = 1 - A1 exp(-B1 tau) - A2 exp(-B2 tau), tau = V t / b.
pub(crate) const JONES_A: [f64; 2] = [0.165, 0.335];
/// Exponents of the Jones approximation (per semichord travelled).
pub(crate) const JONES_B: [f64; 2] = [0.0455, 0.3];

/// The aerodynamic coefficients of one wing, computed once from its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aerodynamics {
    model: AeroModel,
    semichord: f64,
    static_angle: f64,
    /// s pi rho b^2: apparent mass of the whole span (kg).
    apparent_mass: f64,
    /// s 2 pi rho b: circulatory lift per unit airspeed and downwash (kg/m).
    lift_slope: f64,
    /// b (1/2 - a): from the elastic axis to the three-quarter chord (m).
    rear_arm: f64,
    /// b (1/2 + a): from the quarter chord (where circulatory lift acts) to the EA (m).
    front_arm: f64,
    /// The apparent-mass entries of M11, M12 and M22.
    apparent_entries: (f64, f64, f64),
}

/// Total aerodynamic lift (up, N) and moment about the elastic axis (nose-up, N m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads {
    /// Total lift over the span, positive up (N).
    pub lift: f64,
    /// Total moment over the span about the elastic axis, positive nose-up (N m).
    pub moment: f64,
}

impl Aerodynamics {
    /// The coefficients for `params`.
    #[must_use]
    pub fn new(params: &Params) -> Self {
        let (b, a) = (params.semichord, params.elastic_axis);
        let apparent_mass = params.span * PI * params.air_density * b * b;
        Aerodynamics {
            model: params.aero_model,
            semichord: b,
            static_angle: params.static_angle,
            apparent_mass,
            lift_slope: params.span * 2.0 * PI * params.air_density * b,
            rear_arm: b * (0.5 - a),
            front_arm: b * (0.5 + a),
            apparent_entries: (
                apparent_mass,
                -apparent_mass * b * a,
                apparent_mass * b * b * (0.125 + a * a),
            ),
        }
    }

    /// Apparent-mass contribution to the mass matrix (SPEC section 2): the entries
    /// (s pi rho b^2, -s pi rho b^3 a, s pi rho b^4 (1/8 + a^2)) of M11, M12 = M21 and M22.
    #[must_use]
    #[inline]
    pub fn apparent_mass_entries(&self) -> (f64, f64, f64) {
        self.apparent_entries
    }

    /// Downwash at the three-quarter chord, w (m/s).
    #[must_use]
    #[inline]
    pub fn downwash(&self, state: &State, airspeed: f64) -> f64 {
        state.velocity[PLUNGE]
            + airspeed * (state.pitch() + self.static_angle)
            + self.rear_arm * state.velocity[PITCH]
    }

    /// The downwash that the circulation sees: w itself for C = 1, or the Duhamel integral of
    /// Wagner's function, phi(0) w + sum A_i B_i z_i, for the unsteady model.
    #[must_use]
    #[inline]
    pub fn effective_downwash(&self, state: &State, airspeed: f64) -> f64 {
        let w = self.downwash(state, airspeed);
        match self.model {
            AeroModel::QuasiSteady => w,
            AeroModel::Unsteady => {
                (1.0 - JONES_A[0] - JONES_A[1]) * w
                    + JONES_A[0] * JONES_B[0] * state.aero_lag[0]
                    + JONES_A[1] * JONES_B[1] * state.aero_lag[1]
            }
        }
    }

    /// Rates of the lag states, z_i' = (V/b) (w - B_i z_i) (zero for quasi-steady aerodynamics).
    ///
    /// Jones' lags live in reduced time tau = int V dt / b, so their time rates carry V/b as a
    /// factor: the air, not the clock, makes the wake age. With no wind they hold still, and a
    /// tunnel that starts up sees Wagner's indicial response from phi(0) on.
    #[must_use]
    #[inline]
    pub fn lag_rates(&self, state: &State, airspeed: f64) -> Vector2<f64> {
        match self.model {
            AeroModel::QuasiSteady => Vector2::zeros(),
            AeroModel::Unsteady => {
                let w = self.downwash(state, airspeed);
                let rate = airspeed / self.semichord;
                Vector2::new(
                    rate * (w - JONES_B[0] * state.aero_lag[0]),
                    rate * (w - JONES_B[1] * state.aero_lag[1]),
                )
            }
        }
    }

    /// The aerodynamic loads that do not depend on acceleration, as generalised forces on the
    /// right-hand side of the equations of motion: (-s L, s M) without the apparent-mass terms.
    #[must_use]
    #[inline]
    pub fn velocity_loads(&self, state: &State, airspeed: f64) -> Vector2<f64> {
        let circulatory_lift =
            self.lift_slope * airspeed * self.effective_downwash(state, airspeed);
        let apparent = self.apparent_mass * airspeed * state.velocity[PITCH];
        let lift = apparent + circulatory_lift;
        let moment = -apparent * self.rear_arm + self.front_arm * circulatory_lift;
        Vector2::new(-lift, moment)
    }

    /// Total lift and moment at a state moving with the given rates (seed Eqs. 10-11).
    #[must_use]
    pub fn loads(&self, state: &State, rate: &StateRate, airspeed: f64) -> Loads {
        let (m11, m12, m22) = self.apparent_mass_entries();
        let velocity_part = self.velocity_loads(state, airspeed);
        let acc = rate.acceleration;
        // The apparent-mass forces are -M_aero * acceleration in the (-L, M) convention.
        Loads {
            lift: -velocity_part[PLUNGE] + m11 * acc[PLUNGE] + m12 * acc[PITCH],
            moment: velocity_part[PITCH] - m12 * acc[PLUNGE] - m22 * acc[PITCH],
        }
    }
}
