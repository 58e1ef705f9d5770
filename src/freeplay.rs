//! The linear regions of a wing with freeplay and the describing-function (harmonic-balance)
//! prediction of its limit cycle (SPEC section 8).
//!
//! A spring with a gap is linear in each region: k_g K inside the gap, K outside it. Each region
//! has its own flutter speed ([`region_flutter`]); between the two, the wing's motion is a limit
//! cycle whose amplitude the describing function predicts. For a sinusoidal displacement of
//! amplitude A the first harmonic of the restoring load is N(A) A, with
//!
//! ```text
//! N(A) = K (k_g + (1 - k_g) (1 - (2/pi) (asin(r) + r sqrt(1 - r^2)))),  r = delta / A < 1
//! N(A) = k_g K                                                         for A <= delta
//! ```
//!
//! (the freeplay describing function, e.g. Tang & Dowell; a bilinear spring is k_g K plus
//! (1 - k_g) times freeplay). Harmonic balance replaces the spring by N(A): the limit cycle at
//! airspeed V is where the equivalent linear wing flutters, V_flutter(N(A)) = V. N depends on A
//! only through delta / A, so the predicted amplitude is proportional to the gap: the scaling law
//! of piecewise-linear systems. The prediction is for one spring's gap, with linear springs and
//! viscous damping (the cubic hardening and friction are left out, as in [`crate::analysis`]);
//! it assumes the motion of that degree of freedom is nearly sinusoidal about the middle of its
//! gap.

use crate::analysis::{self, Flutter};
use crate::model::spring::Spring;
use crate::model::PLUNGE;
use crate::params::{FlapDrive, Params};
use std::f64::consts::PI;

/// The flutter points of the two linear regions of a wing whose springs have gaps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegionFlutter {
    /// Every spring with a gap inside it (stiffness k_g K); `None` where no oscillatory mode
    /// crosses (a spring with no stiffness at all in its gap makes the wing diverge instead).
    pub inside: Option<Flutter>,
    /// Every spring outside its gap (stiffness K): the `V_flutter` of the FMU.
    pub outside: Option<Flutter>,
}

/// The wing of `params` without gaps: every spring at its full stiffness K, the outer region.
fn outside_the_gaps(params: &Params) -> Params {
    Params {
        plunge_freeplay: 0.0,
        pitch_freeplay: 0.0,
        hinge_freeplay: 0.0,
        ..*params
    }
}

/// The wing of `params` with each spring that has a gap set to its stiffness inside the gap,
/// and no gaps.
fn inside_the_gaps(params: &Params) -> Params {
    let mut inside = outside_the_gaps(params);
    if params.plunge_spring().has_gap_corners() {
        inside.plunge_stiffness *= params.plunge_gap_stiffness;
    }
    if params.pitch_spring().has_gap_corners() {
        inside.pitch_stiffness *= params.pitch_gap_stiffness;
    }
    if params.flap_drive == FlapDrive::HingeSpring && params.hinge_spring().has_gap_corners() {
        // A free flap's hinge has no stiffness in its freeplay: a floating flap.
        inside.hinge_stiffness = 0.0;
    }
    inside
}

/// The flutter speed and frequency of each linear region (the eigenvalue analysis of
/// [`analysis::flutter`] with the region's stiffness).
#[must_use]
pub fn region_flutter(params: &Params) -> RegionFlutter {
    RegionFlutter {
        inside: analysis::flutter(&inside_the_gaps(params)),
        outside: analysis::flutter(&outside_the_gaps(params)),
    }
}

/// The describing function N(A) of the module docs (N/m or N m/rad): the stiffness the spring
/// shows to a sinusoidal displacement of amplitude `amplitude` about the middle of its gap.
/// The spring's cubic hardening is not included.
#[must_use]
pub fn describing_stiffness(spring: &Spring, amplitude: f64) -> f64 {
    let (k, k_g) = (spring.stiffness, spring.gap_stiffness);
    if amplitude <= spring.half_gap {
        return k_g * k;
    }
    k * (k_g + (1.0 - k_g) * freeplay_share(spring.half_gap / amplitude))
}

/// The describing function of freeplay over K as a function of r = delta / A in [0, 1]:
/// 1 at r = 0 (no gap), 0 at r = 1 (all the motion inside it), decreasing in between.
fn freeplay_share(r: f64) -> f64 {
    1.0 - (2.0 / PI) * (r.asin() + r * (1.0 - r * r).sqrt())
}

/// The flutter speed (m/s) of the wing of `params` without gaps and with the spring of `dof`
/// set to `stiffness`; infinite when it does not flutter (it is then stable for every airspeed
/// searched).
fn flutter_speed_with(params: &Params, dof: usize, stiffness: f64) -> f64 {
    let mut p = outside_the_gaps(params);
    if dof == PLUNGE {
        p.plunge_stiffness = stiffness;
    } else {
        p.pitch_stiffness = stiffness;
    }
    analysis::flutter(&p).map_or(f64::INFINITY, |f| f.speed)
}

/// The lowest airspeed (m/s) at which harmonic balance finds a limit cycle of the gap of `dof`:
/// the smallest flutter speed of the wing over the equivalent stiffnesses N between k_g K and K
/// (scanned in steps of 1 % of K, then refined by golden-section search). `None` without corners
/// or when none of those stiffnesses flutters below the outer region's flutter speed.
#[must_use]
pub fn lco_onset(params: &Params, dof: usize) -> Option<f64> {
    let spring = [params.plunge_spring(), params.pitch_spring()][dof];
    if !spring.has_gap_corners() {
        return None;
    }
    let (k, lowest) = (spring.stiffness, spring.gap_stiffness * spring.stiffness);
    let speed = |stiffness: f64| flutter_speed_with(params, dof, stiffness);
    let grid: Vec<f64> = (0..=100)
        .map(|i| lowest + (k - lowest) * f64::from(i) / 100.0)
        .collect();
    let (best, _) = grid
        .iter()
        .enumerate()
        .map(|(i, &g)| (i, speed(g)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let outer = speed(k);
    let (mut a, mut b) = (grid[best.saturating_sub(1)], grid[(best + 1).min(100)]);
    let golden = 0.5 * (5.0_f64.sqrt() - 1.0);
    while b - a > 1e-9 * k {
        let (c, d) = (b - golden * (b - a), a + golden * (b - a));
        if speed(c) < speed(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let onset = speed(0.5 * (a + b));
    (onset < outer).then_some(onset)
}

/// The amplitude of the degree of freedom `dof` ([`PLUNGE`] in m or [`PITCH`](crate::model::PITCH) in rad, about the
/// middle of its gap) in the limit cycle that harmonic balance predicts at `airspeed`: the
/// amplitude A at which the wing with that spring's stiffness replaced by N(A) flutters at
/// `airspeed`. The other spring is taken as it is outside any gap.
///
/// The equivalent stiffness is searched downwards from K, in steps of 1 % of K, for the first
/// stiffness whose flutter speed falls to `airspeed`: the crossing at which a larger amplitude
/// (a larger N) needs a higher airspeed, the stable branch of the cycle. `None` when the spring
/// has no corners, or when `airspeed` is not below the outer region's flutter speed, or when
/// no stiffness between k_g K and K flutters at `airspeed` (the gap does not destabilise the
/// wing there: for the seed's wing, whose pitch frequency is below its plunge frequency, a pitch
/// gap moves the frequencies apart and raises the flutter speed).
#[must_use]
pub fn lco_amplitude(params: &Params, dof: usize, airspeed: f64) -> Option<f64> {
    let spring = [params.plunge_spring(), params.pitch_spring()][dof];
    if !spring.has_gap_corners() {
        return None;
    }
    // Flutter at `airspeed` or below it counts as unstable, as a neutral mode does for the hinge.
    cycle_amplitude(&spring, |stiffness| {
        flutter_speed_with(params, dof, stiffness) <= airspeed
    })
}

/// The harmonic-balance amplitude of `spring`'s limit cycle, given which equivalent stiffnesses
/// make the wing `unstable` (a neutral mode counts as unstable): the stiffness is searched downwards from K, in steps of 1 % of K
/// down to k_g K, for the first that is unstable (the stable branch of the cycle), then bisected
/// to 1e-10 K, and the amplitude is the one whose describing function it is. `None` when the
/// wing is unstable at K already, or stable at every stiffness down to k_g K.
fn cycle_amplitude(spring: &Spring, unstable: impl Fn(f64) -> bool) -> Option<f64> {
    let k = spring.stiffness;
    let lowest = spring.gap_stiffness * k;
    let mut hi = k;
    if unstable(hi) {
        return None;
    }
    let mut lo = hi;
    loop {
        lo = (lo - 0.01 * k).max(lowest);
        if unstable(lo) {
            break;
        }
        if lo == lowest {
            return None;
        }
        hi = lo;
    }
    while hi - lo > 1e-10 * k {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(amplitude_of(spring, 0.5 * (lo + hi)))
}

/// The amplitude A at which the spring's describing function N(A) is `stiffness` (between
/// k_g K and K): the inverse of [`describing_stiffness`].
fn amplitude_of(spring: &Spring, stiffness: f64) -> f64 {
    let k = spring.stiffness;
    let share = (stiffness / k - spring.gap_stiffness) / (1.0 - spring.gap_stiffness);
    // freeplay_share falls from 1 to 0 as r goes from 0 to 1: bisection on r.
    let (mut r_lo, mut r_hi) = (0.0_f64, 1.0_f64);
    for _ in 0..100 {
        let mid = 0.5 * (r_lo + r_hi);
        if freeplay_share(mid) > share {
            r_lo = mid;
        } else {
            r_hi = mid;
        }
    }
    spring.half_gap / (0.5 * (r_lo + r_hi))
}

/// The growth rate (1/s) of the least stable oscillatory mode of the wing of `params` without
/// gaps, its free flap's hinge at `stiffness`, at `airspeed` (minus infinity when no mode is
/// oscillatory): with `stiffness` 0 the floating flap inside the hinge freeplay, with K_beta the
/// flap on its spring outside it.
#[must_use]
pub fn hinge_growth(params: &Params, stiffness: f64, airspeed: f64) -> f64 {
    let p = Params {
        hinge_stiffness: stiffness,
        ..outside_the_gaps(params)
    };
    analysis::Linearization::new(&p, airspeed).least_stable_growth()
}

/// The amplitude of a free flap's deflection from the command (rad, about the middle of the
/// gap) in the limit cycle of its hinge freeplay that harmonic balance predicts at `airspeed`
/// (docs/spec.md section 8): the amplitude A at which the wing with the hinge stiffness
/// replaced by N(A) has a neutral oscillatory mode at `airspeed`.
///
/// The freeplay's limit cycle lives where the floating flap (no stiffness, inside the gap) is
/// unstable and the flap on its spring (outside) is stable: the stiffness is searched
/// downwards from K_beta, in steps of 1 % of it, for the first at which a mode is unstable (the
/// stable branch of the cycle, as for [`lco_amplitude`]), then bisected. `None` without a free
/// flap or without freeplay, or when the wing is unstable with the full hinge stiffness or
/// stable with every stiffness down to 0 at `airspeed`.
#[must_use]
pub fn hinge_lco_amplitude(params: &Params, airspeed: f64) -> Option<f64> {
    let spring = params.hinge_spring();
    if params.flap_drive != FlapDrive::HingeSpring || !spring.has_gap_corners() {
        return None;
    }
    cycle_amplitude(&spring, |stiffness| {
        hinge_growth(params, stiffness, airspeed) >= 0.0
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// N(A) against the first Fourier coefficient of the load, by quadrature.
    #[test]
    fn the_describing_function_is_the_first_harmonic_of_the_load() {
        for gap_stiffness in [0.0, 0.3] {
            let spring = Spring {
                stiffness: 2.57,
                hardening: 0.0,
                half_gap: 0.02,
                gap_stiffness,
                preload: 0.0,
            };
            for amplitude in [0.01, 0.021, 0.05, 0.3] {
                let n = 20_000;
                let first_harmonic: f64 = (0..n)
                    .map(|i| {
                        let theta = 2.0 * PI * (i as f64 + 0.5) / n as f64;
                        spring.load(amplitude * theta.sin()) * theta.sin()
                    })
                    .sum::<f64>()
                    * (2.0 / n as f64);
                let expected = first_harmonic / amplitude;
                let got = describing_stiffness(&spring, amplitude);
                assert!(
                    (got - expected).abs() < 1e-6 * 2.57,
                    "{amplitude}: {got} {expected}"
                );
            }
        }
    }

    #[test]
    fn freeplay_share_falls_from_one_to_zero() {
        assert_eq!(freeplay_share(0.0), 1.0);
        assert!(freeplay_share(1.0).abs() < 1e-15);
        assert!(freeplay_share(0.3) > freeplay_share(0.6));
    }
}
