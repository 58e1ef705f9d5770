//! Adaptive feedback linearisation through the flap (SPEC section 10, `flap_law = adaptive`),
//! after Ko, Kurdila & Strganac (J. Guidance 20(6), 1997) and Ko, Strganac & Kurdila (Nonlinear
//! Dynamics 18, 1999): the law does not assume it knows the wing's pitch stiffness K_alpha and
//! hardening zeta; it estimates the stiffness terms online and cancels them through the flap.
//!
//! # The law
//!
//! The pitch equation of SPEC section 2, reduced (plunge coupling, damping and the quasi-steady
//! aerodynamic moment lumped in F(x)), with the flap's moment written as its steady part
//! u = M_beta beta:
//!
//! ```text
//!     I alpha'' = -theta^T phi(alpha) + F(x) + u,
//!     theta = (K_alpha, K_alpha zeta),  phi(alpha) = (alpha, alpha^3)
//! ```
//!
//! theta is unknown, linear in the parameters through the regressor phi. With the estimate
//! theta_hat = (K_hat, Kz_hat) the law is
//!
//! ```text
//!     u        = (K_hat - K_ref) alpha + Kz_hat alpha^3 - (K_a alpha + K_ad alpha' + K_y y + K_yd y')
//!     beta_cmd = clip(u / M_beta, +-beta_cmd_max)
//!     s        = alpha' + lambda alpha
//!     theta_hat' = Proj[theta_min, theta_max]( -Gamma phi(alpha) s / I_nom )
//! ```
//!
//! The first two terms replace the estimated spring theta_hat^T phi by the nominal linear
//! spring K_ref alpha (K_ref = the nominal K_alpha): once theta_hat = theta the closed loop is the
//! nominal *linear* wing under the linear law (K_a, K_ad, K_y, K_yd), the loop those gains are
//! designed for. With theta_hat = (K_ref, K_ref zeta_nom) and Gamma = 0 the law is, to the bit,
//! [`crate::control::FlapLaw::FeedbackLinearisation`].
//!
//! # Why V' <= 0 (the reduced pitch dynamics)
//!
//! With theta_tilde = theta_hat - theta the reduced closed loop is linear in alpha with an input
//! that is linear in the estimation error:
//!
//! ```text
//!     alpha'' + c alpha' + k alpha = theta_tilde^T phi(alpha) / I,
//! ```
//!
//! with c = (C_alpha + K_ad + aerodynamic pitch damping) / I and k = (K_ref + K_a - M_alpha) / I,
//! both positive (M_alpha the aerodynamic moment per radian; the plunge terms are left out of
//! the reduced model). Take
//!
//! ```text
//!     V = 1/2 alpha'^2 + 1/2 k alpha^2 + lambda (alpha alpha' + 1/2 c alpha^2)
//!         + 1/2 theta_tilde^T Gamma^-1 theta_tilde.
//! ```
//!
//! V is positive definite for 0 <= lambda < c (then k + lambda c > lambda^2). Along the
//! solutions, theta constant,
//!
//! ```text
//!     V' = -(c - lambda) alpha'^2 - lambda k alpha^2 + (theta_tilde^T phi / I) s
//!          + theta_tilde^T Gamma^-1 theta_hat',
//! ```
//!
//! and the update theta_hat' = -Gamma phi s / I cancels the cross term:
//! V' = -(c - lambda) alpha'^2 - lambda k alpha^2 <= 0. The projection onto the box
//! [theta_min, theta_max] (a component at its bound stops when the update pushes it out) only
//! adds theta_tilde_i Gamma_i^-1 (proj - raw)_i <= 0 for each component when the true theta lies
//! in the box (Gamma diagonal), so V' <= 0 still and the estimates never leave the box. V is
//! bounded, alpha, alpha' and theta_hat are bounded; by Barbalat's lemma alpha, alpha' -> 0.
//!
//! The argument gives stability and bounded estimates, not convergence to theta: s is an error
//! against alpha = 0, not against a reference trajectory, so a transient of the reference loop
//! itself (theta_tilde = 0) moves the estimates too, and on the full wing the terms the reduced
//! model leaves out bias them. Measured (`tests/adaptive.rs`, the wing with K_alpha +25 % and
//! zeta x2 under persistent excitation): this term alone, or with Gamma = diag(2, 2000),
//! drives K_hat to 1.3-2.2 N m/rad against the true 3.21.
//!
//! # The composite update: identification
//!
//! So the update has a second, prediction-error term, as in composite adaptive control (Slotine
//! & Li, Int. J. Robotics Research 1989): a least-squares identification of theta from the
//! wing's pitch equation, with everything in it but theta known from the nominal wing and the
//! measured states ([`crate::identification`]). Its Lyapunov function theta_tilde^T P^-1
//! theta_tilde does not grow, and it converges under persistent excitation: any oscillation of
//! the pitch, the limit cycle itself included. It only reads, so it learns before `t_on` too:
//! switched on in a limit cycle, the law starts from the true spring. Measured on the same
//! wing: 0.04 % and 0.03 % from the truth after 15 s of limit cycle, within 1 s under kicks or
//! sinusoids.
//!
//! The default law is the identification alone (Gamma = 0): with both terms the tracking term's
//! bias wins over the 20 s forgetting (K_hat 2.16 against 3.21 after 120 s of kicks). The
//! tracking term stays available (gamma_K, gamma_Kzeta) for a wing whose pitch equation is not
//! the nominal one.
//!
//! On the full wing the plunge coupling, the flap's lift and unsteady terms, the servo's lag,
//! Coulomb friction and the sample-and-hold are left out of this argument: they act on the
//! reduced dynamics as disturbances, which bias the estimates (the projection keeps them
//! bounded whatever the disturbance) and which the linear law's plunge terms are there to hold.
//!
//! # What it measures and what it needs
//!
//! Measures alpha and alpha' (the regressor and s), and y and y' for the linear law's plunge
//! terms (set K_y = K_yd = 0 to use pitch alone). The identification also reads the flap and
//! its rate, the plunge rate and V_inf (it needs them all: connect V_inf to the tunnel's).
//!
//! Of the servo: its bandwidth well above the pitch mode (the law assumes the flap's moment is
//! M_beta beta_cmd at once; the default servo is ~ 10x the 3 Hz limit cycle), and the flap limit:
//! the command is clipped to +-beta_cmd_max, and while it is clipped the cancellation asked for is
//! not applied, so s does not measure the estimation error. The update is then frozen
//! (`freeze_when_clipped`, default true), otherwise the estimates are driven by the saturation,
//! not by the wing (they stay in the box either way).
//!
//! Assumptions: the nominal inertia I_nom and the flap's steady moment per radian M_beta are
//! known (M_beta is quasi-steady and depends on V^2: the default is the Fig. 8 wing's at 15 m/s);
//! the aerodynamics are quasi-steady; the unknown terms are exactly linear in (alpha, alpha^3).
//!
//! # Gains
//!
//! lambda (1/s): the weight of alpha against alpha' in the error; 0 <= lambda < c (c ~ 8 1/s for
//! the default gains at 15 m/s), default 4. Gamma = diag(gamma_K, gamma_Kz): the tracking
//! term's adaptation rates in theta_hat' = -Gamma phi s / I_nom (K_hat moves by gamma_K alpha s
//! / I_nom N m/rad per second); larger Gamma adapts faster but lets the disturbances move the
//! estimates more. Default 0 (see above); with gamma_K = 0.05 and gamma_Kz = 20, at 5 deg of
//! pitch and s = 1 rad/s, K_hat moves 0.25 N m/rad per second and Kz_hat 0.8 N m/rad^3 per
//! second. T_id (s): the identification's forgetting time, default 20 s; 0 switches it off.
//!
//! # Integration
//!
//! Over a communication step the measurements are held (sampled at its start, as in
//! [`crate::control::Controller::advance`]), so theta_hat' is constant and the update is
//! integrated exactly: theta_hat += rate * (time on within the step), then clipped to the box
//! (the exact solution of a constant rate stopped at a bound). The command is computed from the
//! measurements and the estimates at the start of the step and held. Deterministic, no heap
//! allocation in a step.

use crate::control::{ControllerParams, Measurements};
use crate::identification::{least_squares_update, nominal_wing, Covariance, NominalModel};
use serde::{Deserialize, Serialize};

/// The stiffness estimates theta_hat.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Estimates {
    /// K_hat: the linear pitch stiffness K_alpha (N m/rad).
    pub stiffness: f64,
    /// Kz_hat: the cubic pitch stiffness K_alpha zeta (N m/rad^3).
    pub cubic_stiffness: f64,
}

impl Estimates {
    /// zeta_hat = Kz_hat / K_hat (1/rad^2): the hardening these estimates imply.
    #[must_use]
    pub fn hardening(&self) -> f64 {
        self.cubic_stiffness / self.stiffness
    }
}

/// The adaptive law's own parameters; the rest (the linear gains, the nominal K_alpha and
/// zeta, M_beta, the flap limit, enabled and t_on) are the controller's
/// ([`ControllerParams`]), shared with the other laws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Adaptation {
    /// The nominal pitch inertia I_nom (kg m^2): it scales the tracking term and is the
    /// identification's nominal wing's.
    pub nominal_inertia: f64,
    /// lambda (1/s): s = alpha' + lambda alpha.
    pub error_weight: f64,
    /// gamma_K: the tracking term's adaptation rate of K_hat (>= 0; 0 freezes it).
    pub stiffness_rate: f64,
    /// gamma_Kz: the tracking term's adaptation rate of Kz_hat (>= 0; 0 freezes it).
    pub cubic_stiffness_rate: f64,
    /// theta_min: the lower corner of the box the estimates stay in.
    pub lower: Estimates,
    /// theta_max: the upper corner of the box.
    pub upper: Estimates,
    /// Whether the tracking term stops while the flap command is clipped.
    pub freeze_when_clipped: bool,
    /// T_id (s): the forgetting time of the least-squares identification of
    /// [`crate::identification`]; 0 switches the identification off (the update is then the
    /// tracking term alone).
    pub identification_time: f64,
    /// The amplitude (rad) of the probing signal added to the flap command while the law is
    /// on ([`probe`]); 0 (the default) adds none.
    #[serde(default)]
    pub probe_amplitude: f64,
}

/// The default forgetting time of the identification T_id (s): about 60 periods of the 3 Hz
/// pitch mode, long against the residual's noise, short against a test campaign.
pub const DEFAULT_IDENTIFICATION_TIME: f64 = 20.0;

impl Default for Adaptation {
    /// The Fig. 8 wing's I_e = 0.0174 kg m^2, lambda = 4 1/s, Gamma = 0 (identification alone,
    /// T_id = 20 s), the box K in [1, 6] N m/rad and K zeta in [0, 600] N m/rad^3.
    fn default() -> Self {
        Adaptation {
            nominal_inertia: 0.0174,
            error_weight: 4.0,
            stiffness_rate: 0.0,
            cubic_stiffness_rate: 0.0,
            lower: Estimates {
                stiffness: 1.0,
                cubic_stiffness: 0.0,
            },
            upper: Estimates {
                stiffness: 6.0,
                cubic_stiffness: 600.0,
            },
            freeze_when_clipped: true,
            identification_time: DEFAULT_IDENTIFICATION_TIME,
            probe_amplitude: 0.0,
        }
    }
}

impl Adaptation {
    /// Checks that the adaptation can run from the first estimates `first`.
    ///
    /// # Errors
    /// A message naming the first parameter (by its FMU name) that cannot be used.
    pub fn validate(&self, first: &Estimates) -> Result<(), String> {
        let finite = [
            ("I_nominal", self.nominal_inertia),
            ("lambda_adaptive", self.error_weight),
            ("gamma_K", self.stiffness_rate),
            ("gamma_Kzeta", self.cubic_stiffness_rate),
            ("K_alpha_min", self.lower.stiffness),
            ("K_zeta_min", self.lower.cubic_stiffness),
            ("K_alpha_max", self.upper.stiffness),
            ("K_zeta_max", self.upper.cubic_stiffness),
            ("T_identification", self.identification_time),
            ("beta_probe", self.probe_amplitude),
        ];
        crate::control::check_parameters(
            &finite,
            &[
                ("lambda_adaptive", self.error_weight),
                ("gamma_K", self.stiffness_rate),
                ("gamma_Kzeta", self.cubic_stiffness_rate),
                ("T_identification", self.identification_time),
                ("beta_probe", self.probe_amplitude),
            ],
            &[
                ("I_nominal", self.nominal_inertia),
                ("K_alpha_min", self.lower.stiffness),
            ],
        )?;
        for (name, low, value, high) in [
            (
                "K_alpha",
                self.lower.stiffness,
                first.stiffness,
                self.upper.stiffness,
            ),
            (
                "K_zeta",
                self.lower.cubic_stiffness,
                first.cubic_stiffness,
                self.upper.cubic_stiffness,
            ),
        ] {
            if !(low <= value && value <= high) {
                return Err(format!(
                    "the nominal {name} = {value} (from K_alpha_wing and zeta_wing) must lie in \
                     the box [{name}_min, {name}_max] = [{low}, {high}]"
                ));
            }
        }
        Ok(())
    }

    /// theta_hat' = -Gamma phi(alpha) s / I_nom at `m`, before the projection.
    #[must_use]
    pub fn update_rate(&self, m: &Measurements) -> Estimates {
        let s = m.pitch_rate + self.error_weight * m.pitch;
        let scale = -s / self.nominal_inertia;
        Estimates {
            stiffness: self.stiffness_rate * m.pitch * scale,
            cubic_stiffness: self.cubic_stiffness_rate * m.pitch.powi(3) * scale,
        }
    }

    /// `e` projected on the box [theta_min, theta_max], component by component.
    #[must_use]
    pub fn project(&self, e: Estimates) -> Estimates {
        Estimates {
            stiffness: e
                .stiffness
                .clamp(self.lower.stiffness, self.upper.stiffness),
            cubic_stiffness: e
                .cubic_stiffness
                .clamp(self.lower.cubic_stiffness, self.upper.cubic_stiffness),
        }
    }

    /// Whether `e` lies in the box.
    #[must_use]
    pub fn contains(&self, e: &Estimates) -> bool {
        self.project(*e) == *e
    }

    /// The identification's first covariance P0: the squared half widths of the box, the
    /// prior uncertainty of a parameter known only to lie in it.
    #[must_use]
    pub fn initial_covariance(&self) -> Covariance {
        let half = |low: f64, high: f64| 0.5 * (high - low);
        Covariance::diagonal(
            half(self.lower.stiffness, self.upper.stiffness).powi(2),
            half(self.lower.cubic_stiffness, self.upper.cubic_stiffness).powi(2),
        )
    }
}

/// The probing signal's frequencies (Hz): below, near and above the 3 Hz pitch mode, none a
/// multiple of another, so that their sum excites the pitch at every amplitude in turn.
pub const PROBE_FREQUENCIES: [f64; 3] = [1.3, 2.9, 4.7];

/// The probing signal (rad) at `t` s for the amplitude `amplitude`: the mean of three unit
/// sinusoids at [`PROBE_FREQUENCIES`] with fixed phases, times `amplitude` (|probe| <=
/// amplitude). Persistent excitation for the identification when the wing is otherwise at rest;
/// known to the law, so it biases nothing. `libm::sin`, for the same bits on every platform.
#[must_use]
pub fn probe(amplitude: f64, t: f64) -> f64 {
    if amplitude == 0.0 {
        return 0.0;
    }
    let sum: f64 = PROBE_FREQUENCIES
        .iter()
        .zip([0.0, 2.0, 4.0])
        .map(|(f, phase)| libm::sin(std::f64::consts::TAU * f * t + phase))
        .sum();
    amplitude * sum / 3.0
}

/// The estimates at the start: the controller's nominal (K_ref, K_ref zeta_nom), its
/// `K_alpha_wing` and `zeta_wing`.
#[must_use]
pub fn initial_estimates(c: &ControllerParams) -> Estimates {
    Estimates {
        stiffness: c.wing_pitch_stiffness,
        cubic_stiffness: c.wing_pitch_stiffness * c.wing_pitch_hardening,
    }
}

/// The moment u (N m) the law asks for at `m` with the estimates `e`, before the flap.
#[must_use]
pub fn moment(c: &ControllerParams, e: &Estimates, m: &Measurements) -> f64 {
    let linear = c.gains.moment(m);
    // In this order the law with the nominal estimates gives the bits of control.rs's
    // feedback linearisation ((K_hat - K_ref) alpha is then +0).
    e.cubic_stiffness * m.pitch.powi(3) + (e.stiffness - c.wing_pitch_stiffness) * m.pitch + linear
}

/// The flap command (rad) before the clip, u / M_beta.
#[must_use]
pub fn unclipped_command(c: &ControllerParams, e: &Estimates, m: &Measurements) -> f64 {
    moment(c, e, m) / c.flap_moment
}

/// The measurement a step started from, for the identification's regression over it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct StepStart {
    /// The measurements at the start of the step.
    measured: Measurements,
    /// The external moment on the wing then (N m), held over the step.
    moment: f64,
    /// The step's length (s).
    interval: f64,
}

/// The adaptive flap law: its parameters, clock, estimates and held command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveFlap {
    params: ControllerParams,
    /// Time since the start of the run (s).
    time: f64,
    /// theta_hat now.
    estimates: Estimates,
    /// The flap command now (rad), held over the last step.
    flap_command: f64,
    /// The nominal wing the identification's regression is made on.
    model: NominalModel,
    /// The least-squares covariance P.
    covariance: Covariance,
    /// The start of the last step; `None` before the first.
    last_step: Option<StepStart>,
    /// The number of steps the identification has learnt from.
    identified_steps: u64,
}

impl AdaptiveFlap {
    /// The law of the controller `params` at the start of a run: nominal estimates, no
    /// command.
    ///
    /// # Errors
    /// As [`ControllerParams::validate`] and [`Adaptation::validate`].
    pub fn new(params: ControllerParams) -> Result<Self, String> {
        params.validate()?;
        let a = &params.adaptation;
        Ok(AdaptiveFlap {
            params,
            time: 0.0,
            estimates: initial_estimates(&params),
            flap_command: 0.0,
            model: NominalModel::new(&nominal_wing(a.nominal_inertia)),
            covariance: a.initial_covariance(),
            last_step: None,
            identified_steps: 0,
        })
    }

    /// The estimates theta_hat now.
    #[must_use]
    pub fn estimates(&self) -> Estimates {
        self.estimates
    }

    /// The flap command now (rad, trailing edge down), for the wing's `beta_cmd`.
    #[must_use]
    pub fn flap_command(&self) -> f64 {
        self.flap_command
    }

    /// The number of steps the identification has learnt from so far.
    #[must_use]
    pub fn identified_steps(&self) -> u64 {
        self.identified_steps
    }

    /// Whether the restored state is one the law can be in: valid parameters, finite time,
    /// estimates in the box, a command within the limit and a valid covariance.
    ///
    /// # Errors
    /// A message saying what is out of range.
    pub fn check(&self) -> Result<(), String> {
        let p = &self.params;
        p.validate()?;
        let inside = p.adaptation.contains(&self.estimates);
        let last_ok = self.last_step.is_none_or(|s| {
            s.measured.is_finite()
                && s.measured.airspeed.is_finite()
                && s.moment.is_finite()
                && s.interval.is_finite()
                && s.interval > 0.0
        });
        if self.time.is_finite()
            && inside
            && self.flap_command.abs() <= p.flap_limit
            && self.covariance.is_valid()
            && last_ok
        {
            Ok(())
        } else {
            Err(
                "the adaptive law's time, estimates, flap command or identification state are \
                 out of range"
                    .to_owned(),
            )
        }
    }

    /// Advances by `interval` with the measurements `m` held and `moment` (N m) the external
    /// moment on the wing now (the controller's actuator moment, 0 without one):
    ///
    /// 1. the identification learns from the last step, from its start to `m`
    ///    ([`crate::identification`]; it only reads, so it runs before `t_on` too);
    /// 2. the command from `m` and the estimates (0 while off);
    /// 3. the tracking term of the update integrated exactly over the part of the step during
    ///    which the law is on.
    ///
    /// The estimates are projected on the box after each update. Allocates nothing.
    ///
    /// # Errors
    /// A non-finite measurement (the airspeed too) or moment, or a step that is not finite and
    /// > 0; the law is then left as it was.
    pub fn advance(&mut self, interval: f64, m: &Measurements, moment: f64) -> Result<(), String> {
        if !(m.is_finite() && m.airspeed.is_finite() && moment.is_finite()) {
            return Err(format!(
                "a measurement or the external moment {moment} N m is not a finite number: {m:?}"
            ));
        }
        if !(interval.is_finite() && interval > 0.0) {
            return Err(format!(
                "communication step {interval} s must be a finite number > 0"
            ));
        }
        let p = self.params;
        let a = &p.adaptation;
        if p.enabled && a.identification_time > 0.0 {
            self.identify(m);
        }
        let end = self.time + interval;
        let on_now = p.is_on(self.time);
        let raw = unclipped_command(&p, &self.estimates, m);
        let command =
            (raw + probe(a.probe_amplitude, self.time)).clamp(-p.flap_limit, p.flap_limit);
        self.flap_command = if on_now { command } else { 0.0 };
        // The time within the step during which the law is on.
        let active = if on_now {
            interval
        } else if p.is_on(end) {
            end - p.switch_on_time
        } else {
            0.0
        };
        let clipped = raw.abs() > p.flap_limit;
        if active > 0.0 && !(clipped && a.freeze_when_clipped) {
            let rate = a.update_rate(m);
            self.estimates = a.project(Estimates {
                stiffness: self.estimates.stiffness + rate.stiffness * active,
                cubic_stiffness: self.estimates.cubic_stiffness + rate.cubic_stiffness * active,
            });
        }
        self.last_step = Some(StepStart {
            measured: *m,
            moment,
            interval,
        });
        self.time = end;
        Ok(())
    }

    /// The least-squares update from the last step's regression, if it has one.
    fn identify(&mut self, m: &Measurements) {
        let Some(start) = self.last_step else {
            return;
        };
        let Some(row) = self
            .model
            .regression(&start.measured, m, start.moment, start.interval)
        else {
            return;
        };
        let a = &self.params.adaptation;
        let lambda = libm::exp(-start.interval / a.identification_time);
        let theta = least_squares_update(
            [self.estimates.stiffness, self.estimates.cubic_stiffness],
            &mut self.covariance,
            &row,
            lambda,
            a.initial_covariance().trace(),
        );
        self.estimates = a.project(Estimates {
            stiffness: theta[0],
            cubic_stiffness: theta[1],
        });
        self.identified_steps += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{FlapLaw, Law};

    /// The adaptive flap law alone (no moment law) with `adaptation`.
    fn adaptive_with(adaptation: Adaptation) -> ControllerParams {
        ControllerParams {
            law: Law::Off,
            flap_law: FlapLaw::Adaptive,
            adaptation,
            ..ControllerParams::default()
        }
    }

    /// The tracking term of Ko et al.'s update alone, Gamma = diag(0.05, 20), never frozen.
    fn tracking() -> Adaptation {
        Adaptation {
            stiffness_rate: 0.05,
            cubic_stiffness_rate: 20.0,
            freeze_when_clipped: false,
            identification_time: 0.0,
            ..Adaptation::default()
        }
    }

    /// With the nominal estimates the law is control.rs's feedback linearisation, to the bit.
    #[test]
    fn nominal_estimates_give_the_feedback_linearisation_of_control() {
        let fl = ControllerParams {
            law: Law::Off,
            flap_law: FlapLaw::FeedbackLinearisation,
            ..ControllerParams::default()
        };
        let p = adaptive_with(Adaptation::default());
        for m in [
            Measurements::of_motion(0.2, -1.0, 0.01, 0.1),
            Measurements::of_motion(-0.05, 3.0, -0.02, 0.0),
            Measurements::of_motion(0.001, 0.0, 0.0, -0.3),
        ] {
            let ours = unclipped_command(&p, &initial_estimates(&p), &m)
                .clamp(-p.flap_limit, p.flap_limit);
            assert_eq!(ours.to_bits(), fl.flap_command(&m, None).to_bits());
        }
    }

    /// The update against theta_hat' = -Gamma phi s / I by hand, and exact over a held step.
    #[test]
    fn the_tracking_term_is_the_gradient_law_integrated_exactly() {
        let a = tracking();
        let m = Measurements::of_motion(0.05, 0.3, 0.0, 0.0);
        let s = 0.3 + 4.0 * 0.05;
        let rate = a.update_rate(&m);
        assert!((rate.stiffness - (-0.05 * 0.05 * s / 0.0174)).abs() < 1e-15);
        assert!((rate.cubic_stiffness - (-20.0 * 0.05f64.powi(3) * s / 0.0174)).abs() < 1e-15);
        let mut law = AdaptiveFlap::new(adaptive_with(a)).unwrap();
        law.advance(0.25, &m, 0.0).unwrap();
        let e = law.estimates();
        assert!((e.stiffness - (2.57 + 0.25 * rate.stiffness)).abs() < 1e-14);
        assert!((e.cubic_stiffness - (128.5 + 0.25 * rate.cubic_stiffness)).abs() < 1e-12);
    }

    #[test]
    fn the_estimates_stop_at_the_box() {
        let a = Adaptation {
            stiffness_rate: 1e3,
            cubic_stiffness_rate: 1e6,
            ..tracking()
        };
        let mut law = AdaptiveFlap::new(adaptive_with(a)).unwrap();
        law.advance(1.0, &Measurements::of_motion(0.3, 5.0, 0.0, 0.0), 0.0)
            .unwrap();
        assert_eq!(law.estimates(), a.lower);
        law.advance(1.0, &Measurements::of_motion(0.3, -50.0, 0.0, 0.0), 0.0)
            .unwrap();
        assert_eq!(law.estimates(), a.upper);
        law.check().unwrap();
    }

    #[test]
    fn off_commands_nothing_and_adapts_from_the_switch_on() {
        let p = ControllerParams {
            switch_on_time: 0.75,
            ..adaptive_with(tracking())
        };
        let m = Measurements::of_motion(0.05, 0.3, 0.0, 0.0);
        let mut law = AdaptiveFlap::new(p).unwrap();
        law.advance(0.5, &m, 0.0).unwrap();
        assert_eq!(law.flap_command(), 0.0);
        assert_eq!(law.estimates(), initial_estimates(&p));
        law.advance(0.5, &m, 0.0).unwrap(); // on for the last 0.25 s
        let rate = p.adaptation.update_rate(&m);
        assert!((law.estimates().stiffness - (2.57 + 0.25 * rate.stiffness)).abs() < 1e-14);
        assert_eq!(law.flap_command(), 0.0);
        law.advance(0.5, &m, 0.0).unwrap();
        assert!(law.flap_command() != 0.0);
    }

    /// A motion made from a chosen spring by the nominal wing's own equations (the library's
    /// derivative, not the regression's terms): one least-squares pass finds the spring.
    #[test]
    fn the_identification_recovers_the_spring_of_a_nominal_wing() {
        use aeroelastic_wing::{Inputs, Params, Wing};
        let truth = Estimates {
            stiffness: 3.0,
            cubic_stiffness: 250.0,
        };
        let wing = Params {
            pitch_stiffness: truth.stiffness,
            pitch_hardening: truth.cubic_stiffness / truth.stiffness,
            initial_pitch: 0.15,
            ..crate::identification::nominal_wing(0.0174)
        };
        let mut plant = Wing::new(wing).unwrap();
        let mut law = AdaptiveFlap::new(ControllerParams {
            enabled: true,
            switch_on_time: 1e9, // identification only: the law never acts
            ..adaptive_with(Adaptation::default())
        })
        .unwrap();
        let h = 1.0 / 1024.0;
        for _ in 0..2048 {
            let m = Measurements::of_wing(plant.state(), 12.0);
            law.advance(h, &m, 0.0).unwrap();
            plant.advance(h, Inputs::with_airspeed(12.0)).unwrap();
        }
        let e = law.estimates();
        assert!(law.identified_steps() > 1000, "{}", law.identified_steps());
        assert!((e.stiffness / truth.stiffness - 1.0).abs() < 2e-3, "{e:?}");
        assert!(
            (e.cubic_stiffness / truth.cubic_stiffness - 1.0).abs() < 5e-3,
            "{e:?}"
        );
        assert_eq!(law.flap_command(), 0.0);
    }

    #[test]
    fn bad_parameters_and_inputs_are_refused() {
        let bad = adaptive_with(Adaptation {
            stiffness_rate: -1.0,
            ..Adaptation::default()
        });
        assert!(AdaptiveFlap::new(bad).unwrap_err().contains("gamma_K"));
        let bad = ControllerParams {
            wing_pitch_stiffness: 10.0,
            ..adaptive_with(Adaptation::default())
        };
        assert!(AdaptiveFlap::new(bad).unwrap_err().contains("box"));
        let bad = adaptive_with(Adaptation {
            lower: Estimates::default(),
            ..Adaptation::default()
        });
        assert!(AdaptiveFlap::new(bad).unwrap_err().contains("K_alpha_min"));
        let mut law = AdaptiveFlap::new(adaptive_with(Adaptation::default())).unwrap();
        let before = law.clone();
        assert!(law
            .advance(0.01, &Measurements::of_motion(f64::NAN, 0.0, 0.0, 0.0), 0.0)
            .is_err());
        let no_airspeed = Measurements {
            airspeed: f64::NAN,
            ..Measurements::default()
        };
        assert!(law.advance(0.01, &no_airspeed, 0.0).is_err());
        assert!(law
            .advance(0.01, &Measurements::default(), f64::INFINITY)
            .is_err());
        assert!(law.advance(0.0, &Measurements::default(), 0.0).is_err());
        assert_eq!(law, before);
    }
}
