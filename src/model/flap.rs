//! Theodorsen's trailing-edge flap (SPEC section 7; Theodorsen 1935, NACA Report 496).
//!
//! A flap hinged `c` semichords aft of midchord, deflected by `beta` (positive trailing edge
//! down), adds to the lift and moment through the geometric functions T1 .. T13 of the hinge
//! position, and feels an aerodynamic hinge moment. With `c = 1` the flap has no chord and every
//! T vanishes, so the wing is the seed's.

/// Theodorsen's geometric functions of the hinge position c (and, for T9 and T13, of the
/// elastic-axis position a), as printed in NACA Report 496.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TheodorsenFunctions {
    /// T1 = -(1/3) s1 (2 + c^2) + c mu.
    pub t1: f64,
    /// T3 = -(1/8 + c^2) mu^2 + (1/4) c s1 mu (7 + 2 c^2) - (1/8) (1 - c^2) (5 c^2 + 4).
    pub t3: f64,
    /// T4 = -mu + c s1.
    pub t4: f64,
    /// T5 = -(1 - c^2) - mu^2 + 2 c s1 mu.
    pub t5: f64,
    /// T7 = -(1/8 + c^2) mu + (1/8) c s1 (7 + 2 c^2).
    pub t7: f64,
    /// T8 = -(1/3) s1 (2 c^2 + 1) + c mu.
    pub t8: f64,
    /// T9 = (1/2) ((1/3) s1^3 + a T4).
    pub t9: f64,
    /// T10 = s1 + mu.
    pub t10: f64,
    /// T11 = mu (1 - 2 c) + s1 (2 - c).
    pub t11: f64,
    /// T12 = s1 (2 + c) - mu (2 c + 1).
    pub t12: f64,
    /// T13 = (1/2) (-T7 - (c - a) T1).
    pub t13: f64,
}

impl TheodorsenFunctions {
    /// The functions for a hinge at `hinge` (c, -1 < c <= 1) and an elastic axis at `a`, with
    /// mu = arccos(c) and s1 = sqrt(1 - c^2).
    #[must_use]
    pub fn new(hinge: f64, elastic_axis: f64) -> Self {
        let (c, a) = (hinge, elastic_axis);
        // The libm crate's acos: the same bits on every platform and glibc version.
        let mu = libm::acos(c);
        let s1 = (1.0 - c * c).max(0.0).sqrt();
        let t1 = -s1 * (2.0 + c * c) / 3.0 + c * mu;
        let t3 = -(0.125 + c * c) * mu * mu + 0.25 * c * s1 * mu * (7.0 + 2.0 * c * c)
            - 0.125 * (1.0 - c * c) * (5.0 * c * c + 4.0);
        let t4 = -mu + c * s1;
        let t5 = -(1.0 - c * c) - mu * mu + 2.0 * c * s1 * mu;
        let t7 = -(0.125 + c * c) * mu + 0.125 * c * s1 * (7.0 + 2.0 * c * c);
        let t8 = -s1 * (2.0 * c * c + 1.0) / 3.0 + c * mu;
        TheodorsenFunctions {
            t1,
            t3,
            t4,
            t5,
            t7,
            t8,
            t9: 0.5 * (s1 * s1 * s1 / 3.0 + a * t4),
            t10: s1 + mu,
            t11: mu * (1.0 - 2.0 * c) + s1 * (2.0 - c),
            t12: s1 * (2.0 + c) - mu * (2.0 * c + 1.0),
            t13: 0.5 * (-t7 - (c - a) * t1),
        }
    }

    /// The steady lift-curve slope of the flap, dC_L/dbeta = 2 T10 (per radian, lift over
    /// (1/2) rho V^2 2b): thin-airfoil theory's flap effectiveness times 2 pi.
    #[must_use]
    pub fn steady_lift_slope(&self) -> f64 {
        2.0 * self.t10
    }

    /// The steady moment slope about the quarter chord, dC_M/dbeta = -(T4 + T10) / 2 (moment
    /// over (1/2) rho V^2 (2b)^2, nose-up positive).
    #[must_use]
    pub fn steady_quarter_chord_moment_slope(&self) -> f64 {
        -0.5 * (self.t4 + self.t10)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_flap_without_chord_has_no_terms() {
        let t = TheodorsenFunctions::new(1.0, -0.45);
        for (name, value) in [
            ("T1", t.t1),
            ("T3", t.t3),
            ("T4", t.t4),
            ("T5", t.t5),
            ("T7", t.t7),
            ("T8", t.t8),
            ("T9", t.t9),
            ("T10", t.t10),
            ("T11", t.t11),
            ("T12", t.t12),
            ("T13", t.t13),
        ] {
            assert_eq!(value, 0.0, "{name}");
        }
    }

    /// SPEC section 7's check: -(T4 + T10) / 2 = -s1 (1 + c) / 2, and a flap of the whole
    /// chord hinged at the leading edge (c = -1) lifts like the whole wing pitched, 2 pi.
    #[test]
    fn the_quarter_chord_moment_has_its_closed_form() {
        for c in [-0.9, -0.3, 0.0, 0.4, 0.5, 0.8, 0.99] {
            let t = TheodorsenFunctions::new(c, 0.0);
            let s1 = (1.0 - c * c).sqrt();
            let closed = -s1 * (1.0 + c) / 2.0;
            assert!((t.steady_quarter_chord_moment_slope() - closed).abs() < 1e-14);
        }
        let whole = TheodorsenFunctions::new(-1.0, 0.0);
        assert!((whole.steady_lift_slope() - 2.0 * PI).abs() < 1e-14);
    }
}
