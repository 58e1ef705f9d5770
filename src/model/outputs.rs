//! What the wing reports at one instant: the model's outputs (SPEC section 4), computed by
//! [`crate::model::Model::outputs`] and reported by [`crate::wing::Wing`] and the FMUs.

use serde::{Deserialize, Serialize};

/// What the wing reports at one instant (SPEC section 4, outputs).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    /// Plunge y (m, positive down).
    pub plunge: f64,
    /// Pitch alpha (rad, positive nose-up).
    pub pitch: f64,
    /// Plunge rate y' (m/s).
    pub plunge_rate: f64,
    /// Pitch rate alpha' (rad/s).
    pub pitch_rate: f64,
    /// Plunge acceleration y'' (m/s^2), what the carriage accelerometer measures.
    pub plunge_acceleration: f64,
    /// Pitch acceleration alpha'' (rad/s^2).
    pub pitch_acceleration: f64,
    /// Total aerodynamic lift, positive up (N).
    pub lift: f64,
    /// Total aerodynamic moment about the elastic axis, positive nose-up (N m).
    pub moment: f64,
    /// Flap deflection beta (rad, trailing edge down), the servo's position.
    pub flap: f64,
    /// Flap rate beta' (rad/s).
    pub flap_rate: f64,
    /// Aerodynamic hinge moment on the flap (N m, positive trailing edge down), what the servo
    /// has to hold.
    pub hinge_moment: f64,
}

/// How many outputs there are ([`Outputs::to_array`]).
pub const OUTPUT_COUNT: usize = 11;

impl Outputs {
    /// The outputs as one vector, in the order of the fields: (y, alpha, y', alpha', y'',
    /// alpha'', lift, moment, beta, beta', hinge moment). The rows of the output Jacobians
    /// C and D ([`crate::model::Jacobians`]).
    #[must_use]
    pub fn to_array(&self) -> [f64; OUTPUT_COUNT] {
        [
            self.plunge,
            self.pitch,
            self.plunge_rate,
            self.pitch_rate,
            self.plunge_acceleration,
            self.pitch_acceleration,
            self.lift,
            self.moment,
            self.flap,
            self.flap_rate,
            self.hinge_moment,
        ]
    }

    /// True when every output is a finite number.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|x| x.is_finite())
    }
}
