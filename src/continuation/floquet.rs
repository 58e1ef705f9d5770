//! Floquet multipliers of a periodic orbit and the test functions of its bifurcations.
//!
//! The monodromy matrix M = d phi_T / d x0 comes from central differences of the discrete flow
//! (2n integrations of one period). One multiplier of an autonomous system is exactly 1, along
//! the flow: M f(x0) = f(x0). The other n - 1 are the eigenvalues of the Jacobian of the
//! Poincare map on the section alpha = alpha_e,
//!
//! ```text
//! DP = (I - f e_alpha^T / f_alpha) M      restricted to the section (row and column alpha out)
//! ```
//!
//! (the projection along the flow accounts for the change of the return time), so they need no
//! guessing which eigenvalue of M is the trivial one, even at a fold where two are near 1.
//! How far M f is from f measures the accuracy of the whole computation.

use super::family::{state_from_vector, state_vector, Instance, ALPHA};
use nalgebra::{Complex, DMatrix, DVector};

/// Relative perturbation of the monodromy's central differences.
const DIFFERENCE_STEP: f64 = 1e-6;

/// The nontrivial multipliers and the accuracy check of one orbit.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Multipliers {
    /// The n - 1 nontrivial multipliers, largest modulus first.
    pub nontrivial: Vec<Complex<f64>>,
    /// |M f - f| / |f| in scaled variables: zero for an exact monodromy.
    pub trivial_error: f64,
}

/// Monodromy and multipliers of the orbit from `x0` (on the section) with period `period`.
pub(crate) fn multipliers(
    instance: &Instance,
    x0: &DVector<f64>,
    period: f64,
    steps: usize,
    state_scales: &DVector<f64>,
) -> Multipliers {
    let n = x0.len();
    let end = |x: &DVector<f64>| {
        state_vector(&instance.flow_end(&state_from_vector(x), period, steps), n)
    };
    // Monodromy of the scaled state, S^-1 M S, which has the same eigenvalues and is well
    // conditioned.
    let mut monodromy = DMatrix::zeros(n, n);
    for j in 0..n {
        let delta = DIFFERENCE_STEP * state_scales[j];
        let mut plus = x0.clone();
        plus[j] += delta;
        let mut minus = x0.clone();
        minus[j] -= delta;
        let column =
            (end(&plus) - end(&minus)).component_div(state_scales) / (2.0 * DIFFERENCE_STEP);
        monodromy.set_column(j, &column);
    }
    let flow = instance
        .rate_vector(&state_from_vector(x0), n)
        .component_div(state_scales);
    let trivial_error = (&monodromy * &flow - &flow).norm() / flow.norm();
    // DP = (I - f e_alpha^T / f_alpha) M, then the section's rows and columns.
    let projection = DMatrix::identity(n, n)
        - &flow * DVector::from_fn(n, |i, _| f64::from(u8::from(i == ALPHA))).transpose()
            / flow[ALPHA];
    let poincare = (projection * monodromy)
        .remove_row(ALPHA)
        .remove_column(ALPHA);
    let mut nontrivial: Vec<Complex<f64>> =
        poincare.complex_eigenvalues().iter().copied().collect();
    nontrivial.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    Multipliers {
        nontrivial,
        trivial_error,
    }
}

/// det(DP - I) = prod (mu - 1): changes sign where a real multiplier passes +1 (a fold or a
/// branch point of cycles).
pub(crate) fn fold_test(multipliers: &[Complex<f64>]) -> f64 {
    product(multipliers.iter().map(|m| m - 1.0))
}

/// det(DP + I) = prod (mu + 1): changes sign where a real multiplier passes -1 (period doubling).
pub(crate) fn flip_test(multipliers: &[Complex<f64>]) -> f64 {
    product(multipliers.iter().map(|m| m + 1.0))
}

/// prod over pairs (mu_i mu_j - 1): changes sign where a complex pair crosses the unit circle
/// (a torus, Neimark-Sacker) or where two real multipliers pass mu_i mu_j = 1 (a neutral saddle,
/// which is no bifurcation; the caller tells them apart).
pub(crate) fn torus_test(multipliers: &[Complex<f64>]) -> f64 {
    let mut factors = Vec::new();
    for (i, a) in multipliers.iter().enumerate() {
        for b in &multipliers[i + 1..] {
            factors.push(a * b - 1.0);
        }
    }
    product(factors.into_iter())
}

/// The real part of a product over a conjugation-closed set (whose product is real).
fn product(factors: impl Iterator<Item = Complex<f64>>) -> f64 {
    factors.fold(Complex::new(1.0, 0.0), |acc, f| acc * f).re
}

/// The pair of multipliers whose product is nearest 1 (the candidates of a torus point).
pub(crate) fn torus_pair(multipliers: &[Complex<f64>]) -> Option<(Complex<f64>, Complex<f64>)> {
    let mut best: Option<(f64, Complex<f64>, Complex<f64>)> = None;
    for (i, a) in multipliers.iter().enumerate() {
        for b in &multipliers[i + 1..] {
            let distance = (a * b - 1.0).norm();
            if best.is_none_or(|(d, _, _)| distance < d) {
                best = Some((distance, *a, *b));
            }
        }
    }
    best.map(|(_, a, b)| (a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex<f64> {
        Complex::new(re, im)
    }

    #[test]
    fn test_functions_change_sign_at_their_crossings() {
        let inside = [c(0.9, 0.0), c(0.2, 0.1), c(0.2, -0.1)];
        let through_plus_one = [c(1.1, 0.0), c(0.2, 0.1), c(0.2, -0.1)];
        assert!(fold_test(&inside) * fold_test(&through_plus_one) < 0.0);
        let minus = [c(-0.9, 0.0), c(0.2, 0.0), c(0.1, 0.0)];
        let through_minus_one = [c(-1.1, 0.0), c(0.2, 0.0), c(0.1, 0.0)];
        assert!(flip_test(&minus) * flip_test(&through_minus_one) < 0.0);
        assert!(fold_test(&minus) * fold_test(&through_minus_one) > 0.0);
        let pair_in = [c(0.5, 0.8), c(0.5, -0.8), c(0.1, 0.0)];
        let pair_out = [c(0.6, 0.9), c(0.6, -0.9), c(0.1, 0.0)];
        assert!(torus_test(&pair_in) * torus_test(&pair_out) < 0.0);
        assert!(fold_test(&pair_in) * fold_test(&pair_out) > 0.0);
    }
}
