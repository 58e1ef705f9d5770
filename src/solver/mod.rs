//! Fixed-step integrators and the rule that picks their step (SPEC section 3, "Solver").

pub mod houbolt;
pub mod rk4;

use crate::model::friction::Contacts;
use crate::model::{Inputs, Model, State};
use crate::params::Solver;
pub use houbolt::Houbolt;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Steps per period of the faster free-vibration mode: the paper's rule (after Lee & LeBlanc).
pub const STEPS_PER_PERIOD: f64 = 256.0;

/// One integrator with whatever history it carries between steps.
// Houbolt's history is a few hundred bytes held inline on purpose: a Wing is one flat value with
// no heap behind it, so copying it is a complete snapshot.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Integrator {
    /// Classical RK4 (no history).
    Rk4,
    /// Houbolt's method with its two-point history.
    Houbolt(Houbolt),
}

impl Integrator {
    /// A fresh integrator of the chosen kind.
    #[must_use]
    pub fn new(solver: Solver) -> Self {
        match solver {
            Solver::Rk4 => Integrator::Rk4,
            Solver::Houbolt => Integrator::Houbolt(Houbolt::new()),
        }
    }

    /// Advances `state` by one internal step `h` with the inputs held constant.
    pub fn step(
        &mut self,
        model: &Model,
        state: &mut State,
        contacts: &mut Contacts,
        inputs: &Inputs,
        h: f64,
    ) {
        self.step_checked::<false>(model, state, contacts, inputs, h, 0.0);
    }

    /// [`Integrator::step`], and whether the state it ends in is within `bound`
    /// ([`State::is_within`]), checked on the step's result before it is stored (cheaper than
    /// reading it back).
    pub fn step_within(
        &mut self,
        model: &Model,
        state: &mut State,
        contacts: &mut Contacts,
        inputs: &Inputs,
        h: f64,
        bound: f64,
    ) -> bool {
        self.step_checked::<true>(model, state, contacts, inputs, h, bound)
    }

    /// The step, with `CHECK` also whether it ends within `bound` (true without).
    #[inline(always)]
    fn step_checked<const CHECK: bool>(
        &mut self,
        model: &Model,
        state: &mut State,
        contacts: &mut Contacts,
        inputs: &Inputs,
        h: f64,
        bound: f64,
    ) -> bool {
        // Asked before the step, of the state as it was: after it, each component read back
        // would wait for the step's store to land.
        let flap_may_move = model.flap_may_move(state, inputs);
        let within = match self {
            Integrator::Rk4 => rk4::step_checked::<CHECK>(model, state, contacts, inputs, h, bound),
            Integrator::Houbolt(method) => {
                method.step(model, state, contacts, inputs, h);
                !CHECK || state.is_within(bound)
            }
        };
        // The stops only pull the flap back: a state within the bound stays so. A flap at rest
        // stays where it is, inside them.
        if flap_may_move {
            let (mut position, mut rate) = (state.servo[0], state.servo[1]);
            model.servo().stop_at_limits(&mut position, &mut rate);
            state.servo = Vector2::new(position, rate);
        }
        within
    }

    /// Forgets any history (after the state was changed from outside).
    pub fn restart(&mut self) {
        if let Integrator::Houbolt(method) = self {
            method.restart();
        }
    }
}

/// The number of equal substeps, n = ceil(H / h), and their length H / n, for an interval H.
///
/// A ratio within 1e-9 of a whole number counts as that number, so that H = 2 h computed in
/// floating point does not become three substeps.
#[must_use]
pub fn substeps(interval: f64, max_step: f64) -> (usize, f64) {
    // The common case (communication step no longer than the internal step) without the
    // two divisions and the ceil, which sit on the path of every step: the same answer, since
    // a ratio of at most 1 gives n = 1 below.
    if interval <= max_step {
        return (1, interval);
    }
    let ratio = interval / max_step;
    let n = ((ratio - 1e-9).ceil() as usize).max(1);
    (n, interval / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substeps_cover_the_interval_without_exceeding_the_step() {
        assert_eq!(substeps(1.0, 0.25), (4, 0.25));
        assert_eq!(substeps(0.1 + 0.2, 0.1), (3, (0.1 + 0.2) / 3.0));
        let (n, h) = substeps(0.007, 0.00145);
        assert_eq!(n, 5);
        assert!(h <= 0.00145 && (h * n as f64 - 0.007).abs() < 1e-18);
        assert_eq!(substeps(1e-6, 0.001).0, 1);
        // Either side of the shortcut for H <= h: one substep of exactly H.
        assert_eq!(substeps(0.001, 0.001), (1, 0.001));
        assert_eq!(substeps(0.001 * (1.0 + 1e-12), 0.001).0, 1);
        assert_eq!(substeps(0.001 * (1.0 + 1e-6), 0.001).0, 2);
    }
}
