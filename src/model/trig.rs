//! sin and cos of the pitch angle, computed together.
//!
//! Every evaluation of the equations needs cos(alpha + theta) and sin(alpha + theta); through
//! glibc's `sincos` that is a third of an RK4 step. Angles here are a few radians at most, so a
//! Cody-Waite reduction by pi/2 and Taylor polynomials on [-pi/4, pi/4] give the same accuracy
//! (about 1 ulp) in a fraction of the time. Huge or non-finite angles go to the libm crate.

use std::f64::consts::FRAC_PI_2;

/// Above this the two-part reduction loses accuracy; such angles are not physical anyway.
const REDUCTION_LIMIT: f64 = 1e5;
/// pi/2 split into 33 leading bits, so that k * PIO2_HIGH is exact for |k| < 2^20, and the
/// rest of the true pi/2 (not of its nearest double).
const PIO2_HIGH: f64 = 1.570_796_326_734_125_614_166_259_765_625;
const PIO2_LOW: f64 = 6.077_100_506_506_192e-11;

/// (sin x, cos x).
#[must_use]
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= std::f64::consts::FRAC_PI_4 {
        return (sin_taylor(x), cos_taylor(x));
    }
    if x.is_nan() || x.abs() >= REDUCTION_LIMIT {
        // The libm crate's, not the C library's, whose results differ between platforms.
        return libm::sincos(x);
    }
    // Nearest whole number of quarter turns; a cast, since f64::round is a libm call on the
    // baseline x86-64 target.
    let k = (x * (1.0 / FRAC_PI_2) + 0.5_f64.copysign(x)) as i64;
    let quadrant = k as f64;
    let r = (x - quadrant * PIO2_HIGH) - quadrant * PIO2_LOW;
    let (s, c) = (sin_taylor(r), cos_taylor(r));
    match k.rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// sin r for |r| <= pi/4: the Taylor series to r^15 (truncation error below 5e-17), as
/// r + r u Q(u) with u = r^2, Q evaluated by Estrin's scheme: pairs of terms combine in
/// parallel, so the dependency chain is four multiply-adds deep instead of Horner's seven.
#[inline]
fn sin_taylor(r: f64) -> f64 {
    const Q: [f64; 7] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5_040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
    ];
    let u = r * r;
    let u2 = u * u;
    let u4 = u2 * u2;
    let low = (Q[0] + Q[1] * u) + u2 * (Q[2] + Q[3] * u);
    let high = (Q[4] + Q[5] * u) + u2 * Q[6];
    r + r * u * (low + u4 * high)
}

/// cos r for |r| <= pi/4: the Taylor series to r^16 (truncation error below 3e-18), as
/// 1 + u R(u) with u = r^2, R evaluated by Estrin's scheme.
#[inline]
fn cos_taylor(r: f64) -> f64 {
    const R: [f64; 8] = [
        -0.5,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
    ];
    let u = r * r;
    let u2 = u * u;
    let u4 = u2 * u2;
    let low = (R[0] + R[1] * u) + u2 * (R[2] + R[3] * u);
    let high = (R[4] + R[5] * u) + u2 * (R[6] + R[7] * u);
    1.0 + u * (low + u4 * high)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_standard_library() {
        let mut worst: f64 = 0.0;
        let mut x = -40.0;
        while x < 40.0 {
            let (s, c) = sin_cos(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
            x += 0.000_731;
        }
        assert!(worst < 4e-16, "largest difference {worst:e}");
        for x in [
            0.0,
            1e-300,
            -0.5,
            FRAC_PI_2,
            3.0 * FRAC_PI_2,
            2e5,
            f64::NAN,
            f64::INFINITY,
        ] {
            let (s, c) = sin_cos(x);
            let (s_ref, c_ref) = x.sin_cos();
            assert!(s == s_ref || (s - s_ref).abs() < 4e-16 || (s.is_nan() && s_ref.is_nan()));
            assert!(c == c_ref || (c - c_ref).abs() < 4e-16 || (c.is_nan() && c_ref.is_nan()));
        }
    }
}
