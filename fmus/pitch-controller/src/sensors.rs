//! The controller's input stage: what its sensors make of the wing's states before any law
//! reads them (SPEC section 10; issue 22's robustness runs). Off by default, and then the
//! measurements pass through untouched, bit for bit.
//!
//! - **Encoders** on the pitch and flap angles: alpha and beta are rounded to the nearest
//!   multiple of the resolution q (an optical encoder of 0.05 deg is q = 8.7e-4 rad).
//! - **Rate noise**: Gaussian white noise of standard deviation sigma added to alpha', beta'
//!   (rad/s) and y' (m/s) at each sample, from the seeded stream of
//!   [`aeroelastic_wing::noise`]: sample k uses the normals 3k, 3k + 1 and 3k + 2 of the seed's
//!   stream, so a restored FMU state (which keeps k) continues the same sequence, and the same
//!   seed gives the same bits on every platform.
//!
//! The plunge y is left exact: the rig measures it with a linear potentiometer whose
//! resolution is far below the plunge's motion.

use crate::control::Measurements;
use aeroelastic_wing::noise::Noise;
use serde::{Deserialize, Serialize};

/// The largest seed: seeds are whole numbers a double holds exactly.
pub const MAX_SEED: f64 = 9_007_199_254_740_991.0;

/// The input stage's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Sensors {
    /// The pitch and flap encoders' resolution q (rad); 0: exact angles.
    pub encoder_resolution: f64,
    /// The standard deviation of the noise on alpha' and beta' (rad/s); 0: none.
    pub angular_rate_noise: f64,
    /// The standard deviation of the noise on y' (m/s); 0: none.
    pub plunge_rate_noise: f64,
    /// The seed of the noise, a whole number in [0, 2^53 - 1].
    pub seed: f64,
}

impl Sensors {
    /// Checks the parameters.
    ///
    /// # Errors
    /// A message naming the first parameter (by its FMU name) that cannot be used.
    pub fn validate(&self) -> Result<(), String> {
        let values = [
            ("encoder_resolution", self.encoder_resolution),
            ("rate_noise", self.angular_rate_noise),
            ("plunge_rate_noise", self.plunge_rate_noise),
            ("noise_seed", self.seed),
        ];
        crate::control::check_parameters(&values, &values, &[])?;
        if self.seed.fract() != 0.0 || self.seed > MAX_SEED {
            return Err(format!(
                "parameter noise_seed = {} must be a whole number from 0 to 2^53 - 1",
                self.seed
            ));
        }
        Ok(())
    }

    /// Whether the stage changes anything.
    #[must_use]
    pub fn is_active(&self) -> bool {
        self.encoder_resolution > 0.0
            || self.angular_rate_noise > 0.0
            || self.plunge_rate_noise > 0.0
    }

    /// What the sensors read of the wing's state `m` at sample `k`.
    #[must_use]
    pub fn read(&self, m: &Measurements, k: u64) -> Measurements {
        if !self.is_active() {
            return *m;
        }
        let quantise = |x: f64| {
            let q = self.encoder_resolution;
            if q > 0.0 {
                q * (x / q).round()
            } else {
                x
            }
        };
        // Seeds are whole numbers below 2^53 (validated): the conversion is exact.
        let noise = Noise::new(self.seed as u64);
        let normal = |j: u64, sigma: f64| {
            if sigma > 0.0 {
                sigma * noise.normal(3 * k + j)
            } else {
                0.0
            }
        };
        Measurements {
            pitch: quantise(m.pitch),
            pitch_rate: m.pitch_rate + normal(0, self.angular_rate_noise),
            plunge_rate: m.plunge_rate + normal(1, self.plunge_rate_noise),
            flap: quantise(m.flap),
            flap_rate: m.flap_rate + normal(2, self.angular_rate_noise),
            ..*m
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state() -> Measurements {
        Measurements {
            pitch: 0.012_345,
            pitch_rate: 0.3,
            plunge: 0.001,
            plunge_rate: -0.02,
            flap: -0.004_321,
            flap_rate: 1.5,
            airspeed: 15.0,
        }
    }

    #[test]
    fn off_passes_the_measurements_through_bit_for_bit() {
        assert_eq!(Sensors::default().read(&state(), 7), state());
    }

    #[test]
    fn encoders_round_to_their_resolution() {
        let q = 0.05f64.to_radians();
        let s = Sensors {
            encoder_resolution: q,
            ..Sensors::default()
        };
        let r = s.read(&state(), 0);
        for (read, exact) in [(r.pitch, 0.012_345), (r.flap, -0.004_321)] {
            assert!((read / q - (read / q).round()).abs() < 1e-9);
            assert!((read - exact).abs() <= 0.5 * q);
        }
        assert_eq!((r.pitch_rate, r.plunge, r.plunge_rate), (0.3, 0.001, -0.02));
    }

    /// The noise's sample statistics against its standard deviation, and the same numbers for
    /// the same seed and sample, other numbers for another seed.
    #[test]
    fn rate_noise_has_its_standard_deviation_and_is_reproducible() {
        let s = Sensors {
            angular_rate_noise: 0.2,
            plunge_rate_noise: 0.01,
            seed: 42.0,
            ..Sensors::default()
        };
        let n = 20_000u64;
        let (mut sum, mut squares) = (0.0, 0.0);
        for k in 0..n {
            let e = s.read(&state(), k).pitch_rate - 0.3;
            sum += e;
            squares += e * e;
        }
        let mean = sum / n as f64;
        let sd = (squares / n as f64 - mean * mean).sqrt();
        assert!(mean.abs() < 4.0 * 0.2 / (n as f64).sqrt(), "{mean}");
        assert!((sd / 0.2 - 1.0).abs() < 0.03, "{sd}");
        assert_eq!(s.read(&state(), 5), s.read(&state(), 5));
        let other = Sensors { seed: 43.0, ..s };
        assert_ne!(s.read(&state(), 5), other.read(&state(), 5));
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        for (bad, name) in [
            (
                Sensors {
                    encoder_resolution: -1.0,
                    ..Sensors::default()
                },
                "encoder_resolution",
            ),
            (
                Sensors {
                    angular_rate_noise: f64::NAN,
                    ..Sensors::default()
                },
                "rate_noise",
            ),
            (
                Sensors {
                    seed: 1.5,
                    ..Sensors::default()
                },
                "noise_seed",
            ),
        ] {
            assert!(bad.validate().unwrap_err().contains(name), "{name}");
        }
    }
}
