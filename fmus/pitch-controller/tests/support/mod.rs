//! What the closed-loop tests of the controller share: the case of `examples/closed_loop.*`.
// Each test binary that includes this module uses its own part of it.
#![allow(dead_code)]

use aeroelastic_wing::Params;

/// The communication step of the closed-loop examples (s), 2^-10: exact in binary.
pub const STEP: f64 = 1.0 / 1024.0;
/// When the controller switches on in the limit-cycle runs (s).
pub const SWITCH_ON: f64 = 15.0;
/// The end of the limit-cycle runs (s).
pub const STOP: f64 = 30.0;

/// The paper's Fig. 8 wing: xi = 0.09, zeta = 50.
pub fn fig8_wing() -> Params {
    Params {
        plunge_hardening: 0.09,
        pitch_hardening: 50.0,
        ..Params::default()
    }
}
