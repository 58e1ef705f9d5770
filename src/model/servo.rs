//! The flap's servo (SPEC section 7): a second-order actuator with position and rate limits.
//!
//! The servo follows the command through a proportional position loop around a rate loop:
//!
//! ```text
//! target       = clip(beta_cmd, +-beta_max)
//! rate_command = clip(omega / (2 zeta) (target - beta), +-beta_dot_max)
//! beta''       = 2 zeta omega (rate_command - beta')
//! ```
//!
//! Unsaturated this is the linear second-order response beta'' = omega^2 (beta_cmd - beta) -
//! 2 zeta omega beta'. The rate loop saturates the way a real servo does (its motor's speed is
//! bounded, so beta' approaches beta_dot_max and never passes it), and the position command is
//! clipped. The end stops hold beta itself within +-beta_max: a servo that would overshoot a stop
//! is stopped there ([`Servo::stop_at_limits`], applied after every internal step).

use serde::{Deserialize, Serialize};

/// The servo's dynamics and limits. The fields are private to `model` because the loop gains
/// are computed from them once, in [`Servo::new`]; the tangent-linear equations (`tangent.rs`)
/// read them to differentiate [`Servo::acceleration`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Servo {
    /// Position limit beta_max (rad), the end stops.
    pub(super) position_limit: f64,
    /// Rate limit beta_dot_max (rad/s).
    pub(super) rate_limit: f64,
    /// omega / (2 zeta), the position loop's gain (1/s).
    pub(super) position_gain: f64,
    /// 2 zeta omega, the rate loop's gain (1/s).
    pub(super) rate_gain: f64,
}

impl Servo {
    /// A servo of natural frequency `frequency` (rad/s), damping ratio `damping`, end stops at
    /// +-`position_limit` (rad) and rate limit `rate_limit` (rad/s).
    #[must_use]
    pub fn new(frequency: f64, damping: f64, position_limit: f64, rate_limit: f64) -> Self {
        Servo {
            position_limit,
            rate_limit,
            position_gain: frequency / (2.0 * damping),
            rate_gain: 2.0 * damping * frequency,
        }
    }

    /// The unsaturated servo's coefficients (omega^2, 2 zeta omega), in
    /// beta'' = omega^2 (beta_cmd - beta) - 2 zeta omega beta'.
    #[must_use]
    pub fn linear_coefficients(&self) -> (f64, f64) {
        (self.position_gain * self.rate_gain, self.rate_gain)
    }

    /// The servo's acceleration beta'' at deflection `position` moving at `rate` under
    /// `command` (SPEC section 7).
    #[must_use]
    #[inline]
    pub fn acceleration(&self, position: f64, rate: f64, command: f64) -> f64 {
        // At rest and not commanded the answer is 0: the common case of a wing whose flap is
        // not used, without the clamps on the path of every evaluation.
        if position == 0.0 && rate == 0.0 && command == 0.0 {
            return 0.0;
        }
        let target = command.clamp(-self.position_limit, self.position_limit);
        let rate_command =
            (self.position_gain * (target - position)).clamp(-self.rate_limit, self.rate_limit);
        self.rate_gain * (rate_command - rate)
    }

    /// The end stops: a deflection past +-beta_max is put back on the stop, and a rate that
    /// drives further into it is taken away (a stop absorbs the impact).
    #[inline]
    pub fn stop_at_limits(&self, position: &mut f64, rate: &mut f64) {
        if position.abs() > self.position_limit {
            *position = position.clamp(-self.position_limit, self.position_limit);
            if *rate * *position > 0.0 {
                *rate = 0.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn servo() -> Servo {
        Servo::new(100.0, 0.7, 0.3, 2.0)
    }

    #[test]
    fn unsaturated_it_is_the_linear_second_order_servo() {
        let s = servo();
        let (beta, rate, cmd) = (0.01, -0.05, 0.012);
        // servo(): omega = 100 rad/s, zeta = 0.7.
        let (w, zeta) = (100.0, 0.7);
        let linear = w * w * (cmd - beta) - 2.0 * zeta * w * rate;
        assert!((s.acceleration(beta, rate, cmd) - linear).abs() < 1e-12 * linear.abs().max(1.0));
    }

    #[test]
    fn the_rate_loop_saturates_and_the_command_is_clipped() {
        let s = servo();
        // Far from the target at the rate limit: no further acceleration.
        assert_eq!(s.acceleration(0.0, 2.0, 0.25), 0.0);
        // A command past the stop is the stop.
        assert_eq!(s.acceleration(0.1, 0.0, 5.0), s.acceleration(0.1, 0.0, 0.3));
    }

    #[test]
    fn the_end_stops_hold_the_flap() {
        let s = servo();
        let (mut beta, mut rate) = (0.31, 1.0);
        s.stop_at_limits(&mut beta, &mut rate);
        assert_eq!((beta, rate), (0.3, 0.0));
        let (mut beta, mut rate) = (-0.35, 0.5);
        s.stop_at_limits(&mut beta, &mut rate);
        assert_eq!((beta, rate), (-0.3, 0.5));
        let (mut beta, mut rate) = (0.2, 1.0);
        s.stop_at_limits(&mut beta, &mut rate);
        assert_eq!((beta, rate), (0.2, 1.0));
    }
}
