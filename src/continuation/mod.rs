//! Limit cycles of the nonlinear wing: periodic orbits by shooting, their continuation in a
//! parameter, their stability from the Floquet multipliers, and their bifurcations.
//!
//! The branch of limit-cycle oscillations (LCOs) starts at the Hopf point, the linear flutter
//! speed of [`analysis::flutter`](crate::analysis::flutter), in the direction of the critical
//! eigenvector, and is followed in airspeed by pseudo-arclength continuation through its folds.
//! Every orbit carries its nontrivial Floquet multipliers; where one leaves the unit circle the
//! bifurcation is located and named: a real multiplier through +1 is a fold (or a branch point
//! when the parameter does not turn), through -1 a period doubling, a complex pair a torus.
//!
//! An orbit is a fixed point of the return map to the Poincare section alpha = alpha_e (the
//! static equilibrium's pitch) crossed upward, found by Newton's method on the n - 1 other state
//! components, the period and the parameter. That section lies away from the friction switching
//! surfaces y' = 0 and alpha' = 0 (a section on one of them would make the return map itself
//! non-smooth) and passes through the equilibrium, so it cuts every orbit around it down to the
//! smallest ones near the Hopf point. The flow is the library's event-exact RK4 over N equal
//! steps of T / N with the period T an unknown: at convergence the last step ends on the section,
//! with no partial step whose length would jump whenever the number of whole steps changes, so
//! the discrete flow is a smooth function of the unknowns and Newton converges quadratically.
//!
//! Coulomb friction makes the equations non-smooth. The flow is still continuous and
//! piecewise smooth as long as every velocity reversal on the orbit slips straight through
//! (the load there exceeds the Coulomb limit): the library's event-exact integrator then crosses
//! each switching surface at a located instant, and the finite-difference monodromy includes
//! the jumps (saltation) of the switches. Each friction orbit carries its stick margin, and a
//! branch ends where the margin reaches zero: beyond, a DOF sticks for a while, the flow
//! collapses a direction and the method no longer holds. Friction is switched on along an orbit
//! by continuing in [`Parameter::FrictionScale`] from a frictionless one.
//!
//! ```no_run
//! use aeroelastic_wing::continuation::{hopf_branch, Settings};
//! use aeroelastic_wing::Params;
//! let params = Params { plunge_hardening: 0.09, pitch_hardening: 500.0, ..Params::default() };
//! let lco = hopf_branch(&params, &Settings { parameter_range: (5.0, 20.0), ..Settings::default() })?;
//! for b in &lco.branch.bifurcations {
//!     println!("{} at V = {:.3} m/s", b.kind.name(), b.orbit.airspeed);
//! }
//! # Ok::<(), aeroelastic_wing::continuation::ContinuationError>(())
//! ```

mod branch;
mod family;
mod floquet;
mod hopf;
mod shooting;

pub use branch::{
    hopf_branch, Bifurcation, BifurcationKind, Branch, BranchEnd, Continuation, ContinuationError,
    Criticality, Direction, HopfBranch, Orbit, Settings,
};
pub use family::{state_from_vector, state_vector, Family, Parameter};
pub use hopf::Hopf;
