//! Linear stability analysis: frequencies at V = 0, flutter, static divergence and the V-g
//! diagram.
//!
//! The equations of SPEC section 2 are linearised about the static equilibrium. Coulomb friction
//! has no linearisation (its force does not vanish with the motion) and is left out, so the
//! flutter speed is that of the viscously damped wing; the cubic springs enter through their
//! tangent stiffness at the equilibrium (K (1 + 3 xi y_e^2) and K (1 + 3 zeta alpha_e^2)).
//! With unsteady aerodynamics the two lag states join the state vector.
//!
//! Flutter and divergence are told apart (SPEC section 4): flutter is a complex pair of
//! eigenvalues crossing to a positive real part ([`flutter`]), divergence a real eigenvalue
//! passing through zero, where the static aeroelastic stiffness becomes singular
//! ([`divergence`]). With the elastic axis aft of the quarter chord the quasi-steady wing
//! diverges; whichever comes first, the other is still computed ([`stability`]).

use crate::model::aero::{JONES_A, JONES_B};
use crate::model::{Inputs, Model, State, PITCH, PLUNGE};
use crate::params::{AeroModel, Params};
use nalgebra::{Complex, DMatrix, Matrix2, Vector2};
use std::f64::consts::PI;

/// Airspeed range searched for the flutter and the divergence speed (m/s).
pub const FLUTTER_SEARCH_LIMIT: f64 = 300.0;
/// Coarse airspeed step of both searches before bisection (m/s).
const FLUTTER_SEARCH_STEP: f64 = 0.25;
/// An eigenvalue is oscillatory when its imaginary part exceeds this fraction of its modulus;
/// below it the pair has merged on the real axis (up to round-off of the eigensolver).
const OSCILLATORY_SHARE: f64 = 1e-9;
/// Largest jump of the oscillatory growth rate across a converged flutter bracket, relative to
/// the critical eigenvalue's modulus, for the bracket to be a crossing and not the birth of an
/// already unstable complex pair from two real roots.
const CROSSING_JUMP: f64 = 1e-4;

/// Frequencies of the two coupled modes (Hz).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalFrequencies {
    /// The pitch-dominated mode (f_alpha).
    pub pitch_hz: f64,
    /// The plunge-dominated mode (f_y).
    pub plunge_hz: f64,
}

/// The linear flutter point: where an oscillatory mode loses its damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flutter {
    /// Smallest airspeed at which a complex pair of eigenvalues crosses to a positive real
    /// part (V_flutter, m/s).
    pub speed: f64,
    /// Frequency of that pair there, Im(lambda) / 2 pi (f_flutter, Hz); always > 0.
    pub frequency_hz: f64,
}

/// Both linear instabilities of one wing, each searched up to [`FLUTTER_SEARCH_LIMIT`]
/// independently of the other: the calculated parameters V_flutter, f_flutter and
/// V_divergence of SPEC section 4 (0 in the FMU where a field is `None`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stability {
    /// Dynamic instability of an oscillatory mode, or `None` when no complex pair crosses.
    pub flutter: Option<Flutter>,
    /// Static divergence speed (m/s): a real eigenvalue through zero, or `None` when the
    /// static aeroelastic stiffness stays regular.
    pub divergence: Option<f64>,
}

impl Stability {
    /// The lower of the two critical speeds (m/s): the edge of the linearly stable envelope.
    #[must_use]
    pub fn critical_speed(&self) -> Option<f64> {
        match (self.flutter.map(|f| f.speed), self.divergence) {
            (Some(f), Some(d)) => Some(f.min(d)),
            (f, d) => f.or(d),
        }
    }
}

/// One mode at one airspeed in a V-g diagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModePoint {
    /// Damping ratio -Re(lambda) / |lambda| (negative means growing).
    pub damping_ratio: f64,
    /// Frequency Im(lambda) / 2 pi (Hz).
    pub frequency_hz: f64,
    /// The eigenvalue itself (1/s).
    pub eigenvalue: Complex<f64>,
}

/// Both modes at one airspeed: `modes[0]` is the pitch-dominated mode at V = 0, `modes[1]` the
/// plunge-dominated one, each followed continuously as V grows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VgPoint {
    /// Freestream velocity (m/s).
    pub airspeed: f64,
    /// (pitch-dominated, plunge-dominated) modes.
    pub modes: [ModePoint; 2],
}

/// The linearised equations M q'' + C q' + K q = 0 about an equilibrium, plus the lag states.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearization {
    /// Mass matrix at the equilibrium (kg, kg m, kg m^2).
    pub mass: Matrix2<f64>,
    /// Structural plus aerodynamic damping.
    pub damping: Matrix2<f64>,
    /// Tangent structural stiffness plus aerodynamic stiffness.
    pub stiffness: Matrix2<f64>,
    /// Equilibrium displacements (y_e, alpha_e).
    pub equilibrium: Vector2<f64>,
    /// Airspeed of the linearisation (m/s).
    pub airspeed: f64,
    aero_model: AeroModel,
    /// Loads of the lag states on the two DOFs (columns z1, z2).
    lag_loads: Matrix2<f64>,
    /// Downwash coefficients: w = downwash_q . q + downwash_v . q'.
    downwash_q: Vector2<f64>,
    downwash_v: Vector2<f64>,
    /// Decay rates B_i V / b of the lag states.
    lag_decay: Vector2<f64>,
    /// V / b, the rate of reduced time.
    lag_rate: f64,
    /// With a free flap (docs/spec.md section 8), the state matrix of the three degrees of
    /// freedom: [`crate::linear::StateSpace`]'s, from the exact tangent-linear equations.
    coupled: Option<DMatrix<f64>>,
}

/// The static equilibrium under constant inputs: the cubic pitch equation first (pitch does not
/// feel plunge statically), then the cubic plunge equation, both by Newton's method.
///
/// Returns `None` past static divergence, where no nearby equilibrium exists.
#[must_use]
pub fn equilibrium(params: &Params, inputs: &Inputs) -> Option<Vector2<f64>> {
    let p = params;
    let v = inputs.airspeed;
    let lift_slope = p.span * 2.0 * PI * p.air_density * p.semichord * v * v;
    let arm = p.semichord * (0.5 + p.elastic_axis);
    // K_alpha (alpha + zeta alpha^3) = s 2 pi rho V^2 b^2 (1/2 + a)(alpha + theta) + M_ext
    let pitch = newton(
        |a| {
            p.pitch_stiffness * (a + p.pitch_hardening * a.powi(3))
                - lift_slope * arm * (a + p.static_angle)
                - inputs.external_moment
        },
        |a| p.pitch_stiffness * (1.0 + 3.0 * p.pitch_hardening * a * a) - lift_slope * arm,
    )?;
    // K_y (y + xi y^3) = -s 2 pi rho V^2 b (alpha + theta) + F_ext
    let plunge = newton(
        |y| {
            p.plunge_stiffness * (y + p.plunge_hardening * y.powi(3))
                + lift_slope * (pitch + p.static_angle)
                - inputs.external_force
        },
        |y| p.plunge_stiffness * (1.0 + 3.0 * p.plunge_hardening * y * y),
    )?;
    Some(Vector2::new(plunge, pitch))
}

fn newton(f: impl Fn(f64) -> f64, df: impl Fn(f64) -> f64) -> Option<f64> {
    let mut x = 0.0_f64;
    for _ in 0..100 {
        let slope = df(x);
        if slope == 0.0 || !slope.is_finite() {
            return None;
        }
        let step = f(x) / slope;
        x -= step;
        if step.abs() <= 1e-15 * (1.0 + x.abs()) {
            return (x.is_finite() && df(x) > 0.0).then_some(x);
        }
    }
    None
}

impl Linearization {
    /// Linearises the wing about its equilibrium at the given airspeed (no external loads).
    ///
    /// # Panics
    /// Never for validated parameters below static divergence; past it the equilibrium at
    /// the origin is used (it still exists when theta = 0).
    #[must_use]
    pub fn new(params: &Params, airspeed: f64) -> Self {
        Self::of_model(params, &Model::new(params), airspeed)
    }

    /// [`Linearization::new`] with the equations of `params` already built (`model`): the
    /// flutter search builds them once (with dynamic stall that samples the polar).
    fn of_model(params: &Params, model: &Model, airspeed: f64) -> Self {
        let p = params;
        let inputs = Inputs::with_airspeed(airspeed);
        let q_e = equilibrium(p, &inputs).unwrap_or_else(Vector2::zeros);
        let mass = model.mass_matrix(q_e[PITCH]);
        let (b, a, v) = (p.semichord, p.elastic_axis, airspeed);
        let apparent = p.span * PI * p.air_density * b * b;
        // Attached flow with dynamic stall is the unsteady model with the polar's lift slope
        // (its separation point stays 1 about the small-angle equilibria these analyses take).
        let section_slope = model
            .aerodynamics()
            .dynamic_stall()
            .map_or(2.0 * PI, |stall| stall.curves().lift_slope);
        let lift_slope = p.span * section_slope * p.air_density * b;
        // Generalised aerodynamic load of unit circulatory lift: (-1, b (1/2 + a)).
        let lift_arm = Vector2::new(-1.0, b * (0.5 + a));
        let (direct, lag_weights) = match p.aero_model {
            AeroModel::QuasiSteady => (1.0, Vector2::zeros()),
            AeroModel::Unsteady | AeroModel::DynamicStall => (
                1.0 - JONES_A[0] - JONES_A[1],
                Vector2::new(JONES_A[0] * JONES_B[0], JONES_A[1] * JONES_B[1]),
            ),
        };
        let downwash_q = Vector2::new(0.0, v);
        let downwash_v = Vector2::new(1.0, b * (0.5 - a));
        let circulatory = lift_arm * (lift_slope * v * direct);
        // Loads are -(C q' + K q), so the aerodynamic parts enter with a minus sign.
        let structural_damping = Matrix2::new(p.plunge_damping, 0.0, 0.0, p.pitch_damping);
        let apparent_damping = Matrix2::new(0.0, apparent * v, 0.0, apparent * b * v * (0.5 - a));
        let damping = structural_damping + apparent_damping - circulatory * downwash_v.transpose();
        let (y_e, alpha_e) = (q_e[PLUNGE], q_e[PITCH]);
        let tangent = Matrix2::new(
            p.plunge_stiffness * (1.0 + 3.0 * p.plunge_hardening * y_e * y_e),
            0.0,
            0.0,
            p.pitch_stiffness * (1.0 + 3.0 * p.pitch_hardening * alpha_e * alpha_e),
        );
        let stiffness = tangent - circulatory * downwash_q.transpose();
        let lag_loads = lift_arm * (lift_slope * v) * lag_weights.transpose();
        Linearization {
            mass,
            damping,
            stiffness,
            equilibrium: q_e,
            airspeed,
            aero_model: p.aero_model,
            lag_loads,
            downwash_q,
            downwash_v,
            lag_decay: Vector2::new(JONES_B[0], JONES_B[1]) * (v / b),
            lag_rate: v / b,
            coupled: model
                .free_flap()
                .map(|_| crate::linear::StateSpace::of_model(p, model, airspeed).a),
        }
    }

    /// The first-order system matrix A of x' = A x, x = (q, q') or (q, q', z); with a free flap
    /// that of [`crate::linear::StateSpace`] (the flap's and the gust's states too).
    #[must_use]
    pub fn state_matrix(&self) -> DMatrix<f64> {
        if let Some(coupled) = &self.coupled {
            return coupled.clone();
        }
        let n = match self.aero_model {
            AeroModel::QuasiSteady => 4,
            AeroModel::Unsteady | AeroModel::DynamicStall => 6,
        };
        let inverse = self
            .mass
            .try_inverse()
            .expect("validated mass matrix is invertible");
        let mut a = DMatrix::zeros(n, n);
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        let minus_k = -(inverse * self.stiffness);
        let minus_c = -(inverse * self.damping);
        for i in 0..2 {
            for j in 0..2 {
                a[(2 + i, j)] = minus_k[(i, j)];
                a[(2 + i, 2 + j)] = minus_c[(i, j)];
            }
        }
        if n == 6 {
            let lag = inverse * self.lag_loads;
            for i in 0..2 {
                for j in 0..2 {
                    a[(2 + i, 4 + j)] = lag[(i, j)];
                }
                // z_i' = (V/b) (w - B_i z_i)
                for j in 0..2 {
                    a[(4 + i, j)] = self.lag_rate * self.downwash_q[j];
                    a[(4 + i, 2 + j)] = self.lag_rate * self.downwash_v[j];
                }
                a[(4 + i, 4 + i)] = -self.lag_decay[i];
            }
        }
        a
    }

    /// Eigenvalues of the state matrix (1/s).
    #[must_use]
    pub fn eigenvalues(&self) -> Vec<Complex<f64>> {
        self.state_matrix()
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect()
    }

    /// The largest real part of any eigenvalue: the growth rate of the least stable mode (1/s).
    #[must_use]
    pub fn max_growth_rate(&self) -> f64 {
        self.eigenvalues()
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The least stable oscillatory eigenvalue (a complex pair, Im > 0), or `None` when every
    /// eigenvalue is real.
    #[must_use]
    pub fn least_stable_oscillatory(&self) -> Option<Complex<f64>> {
        self.eigenvalues()
            .into_iter()
            .filter(|&l| l.im > OSCILLATORY_SHARE * modulus(l))
            .max_by(|x, y| x.re.total_cmp(&y.re))
    }

    /// The growth rate (1/s) of [`Linearization::least_stable_oscillatory`]: its real part,
    /// minus infinity when every eigenvalue is real.
    #[must_use]
    pub fn least_stable_growth(&self) -> f64 {
        self.least_stable_oscillatory()
            .map_or(f64::NEG_INFINITY, |l| l.re)
    }

    /// The stiffness the wing shows to a static displacement, K_s: q' = 0 and, with unsteady
    /// aerodynamics, the lag states settled where z_i' = 0.
    ///
    /// Settled lag states sit at z_i = w / B_i with w = V (alpha + theta) the static downwash,
    /// so their loads sum to (A_1 + A_2) of the circulatory lift and with the direct part
    /// phi(0) = 1 - A_1 - A_2 restore Wagner's final value phi(inf) = 1: the static stiffness of
    /// the unsteady model equals the quasi-steady one (C(0) = 1), and so does its divergence
    /// speed. A real eigenvalue of the state matrix is zero exactly where det K_s = 0.
    #[must_use]
    pub fn static_stiffness(&self) -> Matrix2<f64> {
        match self.aero_model {
            AeroModel::QuasiSteady => self.stiffness,
            AeroModel::Unsteady | AeroModel::DynamicStall => {
                // z = D q at rest, D's rows downwash_q^T / B_i; M q'' + C q' + K q = lag_loads z.
                let settled = Matrix2::from_rows(&[
                    self.downwash_q.transpose() / JONES_B[0],
                    self.downwash_q.transpose() / JONES_B[1],
                ]);
                self.stiffness - self.lag_loads * settled
            }
        }
    }
}

/// Undamped frequencies of the coupled modes at V = 0 (f_alpha and f_y of SPEC section 4).
///
/// They are the eigenvalues of the first-order system with damping removed, labelled by which
/// DOF holds more of each mode's kinetic energy. Those of the wing with its flap held (a free
/// flap's hinge mode is not one of them).
#[must_use]
pub fn natural_frequencies(params: &Params) -> ModalFrequencies {
    let undamped = Params {
        plunge_damping: 0.0,
        pitch_damping: 0.0,
        aero_model: AeroModel::QuasiSteady,
        flap_drive: crate::params::FlapDrive::Servo,
        ..*params
    };
    let lin = Linearization::new(&undamped, 0.0);
    let mut omegas: Vec<f64> = lin
        .eigenvalues()
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| l.im)
        .collect();
    omegas.sort_by(f64::total_cmp);
    let (low, high) = match omegas[..] {
        [low, high] => (low, high),
        _ => unreachable!("a positive definite undamped 2-DOF system has two oscillatory modes"),
    };
    // Mode shape from the first row of (K - w^2 M) phi = 0, and its pitch share of kinetic energy.
    let pitch_share = |omega: f64| {
        let (k, m) = (&lin.stiffness, &lin.mass);
        let w2 = omega * omega;
        let phi = Vector2::new(k[(0, 1)] - w2 * m[(0, 1)], -(k[(0, 0)] - w2 * m[(0, 0)]));
        let pitch = m[(1, 1)] * phi[1] * phi[1];
        pitch / (pitch + m[(0, 0)] * phi[0] * phi[0])
    };
    let (pitch, plunge) = if pitch_share(low) >= pitch_share(high) {
        (low, high)
    } else {
        (high, low)
    };
    ModalFrequencies {
        pitch_hz: pitch / (2.0 * PI),
        plunge_hz: plunge / (2.0 * PI),
    }
}

/// Internal steps per period of the flap servo at the least: RK4 then resolves its response
/// to a fraction of a percent, far inside its stability limit.
pub const STEPS_PER_SERVO_PERIOD: f64 = 32.0;

/// The internal step of the paper's rule, 1/256 of the shorter free-vibration period at V = 0,
/// or 1/32 of the flap servo's period where that is shorter (a servo faster than the default
/// one, which this never shortens the step for).
#[must_use]
pub fn automatic_step(params: &Params) -> f64 {
    let f = natural_frequencies(params);
    let structural = 1.0 / (f.pitch_hz.max(f.plunge_hz) * crate::solver::STEPS_PER_PERIOD);
    // A free flap's hinge in vacuum, sqrt(K_beta / I_beta), where it is faster than the servo
    // (whose frequency stays the floor: the airflow stiffens the hinge by about as much over the
    // rig's speeds, docs/spec.md section 8).
    let flap = if params.flap_drive == crate::params::FlapDrive::HingeSpring {
        (params.hinge_stiffness / params.flap_inertia).sqrt()
    } else {
        0.0
    };
    let servo = 2.0 * PI / (params.servo_frequency.max(flap) * STEPS_PER_SERVO_PERIOD);
    structural.min(servo)
}

/// The growth rate (1/s) of the least stable oscillatory mode at `airspeed`; minus infinity
/// when every eigenvalue is real.
fn oscillatory_growth(params: &Params, model: &Model, airspeed: f64) -> f64 {
    Linearization::of_model(params, model, airspeed).least_stable_growth()
}

/// The linear flutter point: the smallest airspeed above zero where a complex pair of
/// eigenvalues crosses to a positive real part, located by bisection to 1e-7 relative.
///
/// Real eigenvalues are ignored, so static divergence (a real eigenvalue through zero, see
/// [`divergence`]) is never reported as flutter, and flutter past the divergence speed is still
/// found (the linearisation is then about the unstable equilibrium at the origin when theta = 0).
/// `None` when no oscillatory mode crosses up to [`FLUTTER_SEARCH_LIMIT`], or when one is
/// already unstable at rest.
#[must_use]
pub fn flutter(params: &Params) -> Option<Flutter> {
    let model = Model::new(params);
    let growth = |v: f64| oscillatory_growth(params, &model, v);
    let mut lo = FLUTTER_SEARCH_STEP;
    let mut growth_lo = growth(lo);
    if growth_lo >= 0.0 {
        return None;
    }
    while lo < FLUTTER_SEARCH_LIMIT {
        let hi = (lo + FLUTTER_SEARCH_STEP).min(FLUTTER_SEARCH_LIMIT);
        let growth_hi = growth(hi);
        if growth_lo < 0.0 && growth_hi >= 0.0 {
            if let Some(point) = bisect_flutter(params, &model, lo, hi) {
                return Some(point);
            }
        }
        (lo, growth_lo) = (hi, growth_hi);
    }
    None
}

/// Bisects a bracket where the oscillatory growth rate goes from negative to non-negative; the
/// flutter point when it is a continuous crossing, `None` when it is a jump (a complex pair
/// born with positive real part from two real roots, which is not a loss of damping).
fn bisect_flutter(params: &Params, model: &Model, mut lo: f64, mut hi: f64) -> Option<Flutter> {
    let growth = |v: f64| oscillatory_growth(params, model, v);
    while hi - lo > 1e-7 * hi {
        let mid = 0.5 * (lo + hi);
        if growth(mid) >= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let speed = 0.5 * (lo + hi);
    let critical = Linearization::of_model(params, model, speed).least_stable_oscillatory()?;
    let jump = growth(hi) - growth(lo);
    (jump.is_finite() && jump <= CROSSING_JUMP * modulus(critical)).then(|| Flutter {
        speed,
        frequency_hz: critical.im / (2.0 * PI),
    })
}

/// The static divergence speed (m/s): the smallest airspeed above zero where the determinant of
/// the static aeroelastic stiffness ([`Linearization::static_stiffness`]) changes sign, i.e. a
/// real eigenvalue passes through zero; located by bisection to the last bits of a double.
///
/// For both aerodynamic models (their static stiffness is the same). `None` when the stiffness
/// stays regular up to [`FLUTTER_SEARCH_LIMIT`] (for example with the elastic axis at or ahead
/// of the quarter chord, where lift does not twist the wing nose-up).
#[must_use]
pub fn divergence(params: &Params) -> Option<f64> {
    let det = |v: f64| {
        Linearization::new(params, v)
            .static_stiffness()
            .determinant()
    };
    let mut lo = 0.0;
    if det(lo) <= 0.0 {
        return None;
    }
    let hi = loop {
        let hi = (lo + FLUTTER_SEARCH_STEP).min(FLUTTER_SEARCH_LIMIT);
        if det(hi) <= 0.0 {
            break hi;
        }
        if hi >= FLUTTER_SEARCH_LIMIT {
            return None;
        }
        lo = hi;
    };
    let mut hi = hi;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if det(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The steady lift of a flap deflection at `airspeed` (N per radian of beta), with the wing
/// displaced and twisted by it through its springs: the flap's loads at rest, then the static
/// aeroelastic response K_s q = F_beta ([`Linearization::static_stiffness`]), then the lift of
/// the flap and of that response together (SPEC section 7).
///
/// Steady loads are those of C = 1 for both aerodynamic models. Infinite at the divergence
/// speed, where K_s is singular.
#[must_use]
pub fn steady_flap_lift(params: &Params, airspeed: f64) -> f64 {
    let (numerator, determinant) = flap_lift_parts(params, airspeed);
    numerator / determinant
}

/// The steady flap lift as a numerator and det K_s: the numerator is continuous through the
/// divergence speed, so only its sign change is a reversal.
fn flap_lift_parts(params: &Params, airspeed: f64) -> (f64, f64) {
    let steady = Params {
        aero_model: AeroModel::QuasiSteady,
        ..*params
    };
    let model = Model::new(&steady);
    let inputs = Inputs::with_airspeed(airspeed);
    // The aerodynamic loads are affine in the state: differences from rest are exact.
    let loads = |state: &State| model.aerodynamics().velocity_loads(state, &inputs, 0.0);
    let rest = State::default();
    let base = loads(&rest);
    let mut deflected = rest;
    deflected.servo[0] = 1.0;
    let flap_loads = loads(&deflected) - base;
    let stiffness = Linearization::new(&steady, airspeed).static_stiffness();
    let determinant = stiffness.determinant();
    // K_s^-1 det K_s: the adjugate, finite at divergence too.
    let adjugate = Matrix2::new(
        stiffness[(1, 1)],
        -stiffness[(0, 1)],
        -stiffness[(1, 0)],
        stiffness[(0, 0)],
    );
    let response = adjugate * flap_loads;
    // Lift is minus the plunge load; the flap's own part scales with det K_s here.
    let lift_of_response = -(loads(&State {
        displacement: response,
        ..rest
    }) - base)[PLUNGE];
    let flap_lift = -flap_loads[PLUNGE];
    (flap_lift * determinant + lift_of_response, determinant)
}

/// The flap reversal speed (m/s): the smallest airspeed above zero at which the flap's steady
/// lift ([`steady_flap_lift`]) vanishes, the elastic twist cancelling the flap's camber; by
/// bisection to the last bits. `None` without a flap (c_h = 1) or when the lift keeps its sign
/// up to [`FLUTTER_SEARCH_LIMIT`].
#[must_use]
pub fn flap_reversal(params: &Params) -> Option<f64> {
    let numerator = |v: f64| flap_lift_parts(params, v).0;
    let mut lo = FLUTTER_SEARCH_STEP;
    let sign = numerator(lo).signum();
    if numerator(lo) == 0.0 {
        return None;
    }
    let mut hi = loop {
        let hi = (lo + FLUTTER_SEARCH_STEP).min(FLUTTER_SEARCH_LIMIT);
        if numerator(hi) * sign <= 0.0 {
            break hi;
        }
        if hi >= FLUTTER_SEARCH_LIMIT {
            return None;
        }
        lo = hi;
    };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if numerator(mid) * sign <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Flutter and divergence of one wing: what the FMU reports as its calculated parameters
/// V_flutter, f_flutter and V_divergence (SPEC section 4).
///
/// ```
/// use aeroelastic_wing::{analysis, Params};
/// // The seed's wing, elastic axis at 27.5 % chord: it flutters near 13.6 m/s and, being aft of
/// // the quarter chord, would diverge statically near 31.4 m/s.
/// let s = analysis::stability(&Params::default());
/// let (flutter, divergence) = (s.flutter.unwrap(), s.divergence.unwrap());
/// assert!(flutter.speed < divergence && flutter.frequency_hz > 2.0);
/// assert_eq!(s.critical_speed(), Some(flutter.speed));
/// ```
#[must_use]
pub fn stability(params: &Params) -> Stability {
    Stability {
        flutter: flutter(params),
        divergence: divergence(params),
    }
}

/// Damping ratio and frequency of both modes at each airspeed (a V-g diagram), each mode
/// followed from one airspeed to the next by the nearest eigenvalue.
#[must_use]
pub fn vg_diagram(params: &Params, airspeeds: &[f64]) -> Vec<VgPoint> {
    let labels = natural_frequencies(params);
    let mut previous: Option<[Complex<f64>; 2]> = None;
    airspeeds
        .iter()
        .map(|&v| {
            let candidates: Vec<Complex<f64>> = Linearization::new(params, v)
                .eigenvalues()
                .into_iter()
                .filter(|l| l.im >= 0.0)
                .collect();
            let reference = previous.unwrap_or_else(|| {
                // Start each mode from its undamped eigenvalue at V = 0.
                let w = |f: f64| Complex::new(0.0, 2.0 * PI * f);
                [w(labels.pitch_hz), w(labels.plunge_hz)]
            });
            let first = nearest(&candidates, reference[0], None);
            let second = nearest(&candidates, reference[1], Some(first));
            let chosen = [candidates[first], candidates[second]];
            previous = Some(chosen);
            VgPoint {
                airspeed: v,
                modes: chosen.map(mode_point),
            }
        })
        .collect()
}

fn nearest(candidates: &[Complex<f64>], target: Complex<f64>, exclude: Option<usize>) -> usize {
    (0..candidates.len())
        .filter(|&i| Some(i) != exclude)
        .min_by(|&i, &j| {
            modulus(candidates[i] - target).total_cmp(&modulus(candidates[j] - target))
        })
        .expect("at least two modes")
}

/// |z|, with the libm crate's `hypot` rather than the C library's, which `Complex::norm` calls:
/// the FMU computes its calculated parameters through here, and the C libraries' `hypot`
/// round differently (and glibc's needs glibc 2.35).
fn modulus(z: Complex<f64>) -> f64 {
    libm::hypot(z.re, z.im)
}

fn mode_point(eigenvalue: Complex<f64>) -> ModePoint {
    ModePoint {
        damping_ratio: -eigenvalue.re / modulus(eigenvalue),
        frequency_hz: eigenvalue.im / (2.0 * PI),
        eigenvalue,
    }
}
