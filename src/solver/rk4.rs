//! Classical fourth-order Runge-Kutta with exact stick/slip events.
//!
//! The Coulomb term switches where a velocity passes zero or a holding load reaches the limit, and
//! a Runge-Kutta step across such a switch loses its order and can chatter. So a step is cut at
//! every friction event (found by regula falsi on the step length): where a slipping DOF's
//! velocity vanishes, the DOF is set exactly at rest and the friction model decides whether it
//! sticks or slips back; where a stuck DOF's holding load reaches the Coulomb limit, it breaks
//! loose. A spring with freeplay has corners where its law changes (SPEC section 8); the step is
//! cut there too, so that no RK4 stage straddles a kink by more than the step's own error.

use crate::model::friction::{Contact, Contacts};
use crate::model::{Inputs, Model, State, PITCH, PLUNGE};
use nalgebra::Vector2;

/// Stick/slip events and spring corners handled inside one substep before the rest of it is
/// taken plainly.
const MAX_EVENTS: usize = 8;
/// Regula falsi iterations when locating the instant a velocity vanishes.
const MAX_ROOT_ITERATIONS: usize = 60;

/// One plain RK4 step of length `h` with the contact modes held fixed.
#[must_use]
#[inline]
pub fn rk4(model: &Model, state: &State, inputs: &Inputs, contacts: &Contacts, h: f64) -> State {
    // The laws are tested once for the four stages.
    if model.has_seed_laws() {
        rk4_for::<true>(model, state, inputs, contacts, h)
    } else {
        let inputs = model.preloaded_inputs(state, contacts, inputs);
        rk4_for::<false>(model, state, &inputs, contacts, h)
    }
}

// Out of line, as the compiler chose for the one RK4 step before the laws of SPEC section 8:
// inlined into `step` it made the step slower (1.36x the naive step against 1.07x).
#[inline(never)]
fn rk4_for<const SEED: bool>(
    model: &Model,
    state: &State,
    inputs: &Inputs,
    contacts: &Contacts,
    h: f64,
) -> State {
    if model.moves_structure_only(state, inputs) {
        return rk4_structure::<SEED>(model, state, inputs, contacts, h);
    }
    let k1 = model.derivative_for::<SEED>(state, inputs, contacts);
    let k2 = model.derivative_for::<SEED>(&state.advanced(&k1, 0.5 * h), inputs, contacts);
    let k3 = model.derivative_for::<SEED>(&state.advanced(&k2, 0.5 * h), inputs, contacts);
    let k4 = model.derivative_for::<SEED>(&state.advanced(&k3, h), inputs, contacts);
    state.advanced(&(k1 + (k2 + k3) * 2.0 + k4), h / 6.0)
}

/// [`rk4_for`] when only the structure moves ([`Model::moves_structure_only`]): the same
/// stages and the same arithmetic for (y, alpha, y', alpha'), whose rates are the only ones not
/// exactly 0, so the same bits; the other eight states are carried along untouched (the issue
/// 25 step: the full stage cost 1.25x the naive step, this one 1.0x).
#[inline(always)]
fn rk4_structure<const SEED: bool>(
    model: &Model,
    state: &State,
    inputs: &Inputs,
    contacts: &Contacts,
    h: f64,
) -> State {
    type Rate = (Vector2<f64>, Vector2<f64>);
    let rate = |s: &State| model.structural_rate_for::<SEED>(s, inputs, contacts, 0.0);
    let advanced = |k: &Rate, h: f64| State {
        displacement: state.displacement + k.0 * h,
        velocity: state.velocity + k.1 * h,
        ..*state
    };
    let k1 = rate(state);
    let k2 = rate(&advanced(&k1, 0.5 * h));
    let k3 = rate(&advanced(&k2, 0.5 * h));
    let k4 = rate(&advanced(&k3, h));
    let sum = |i: fn(&Rate) -> Vector2<f64>| i(&k1) + (i(&k2) + i(&k3)) * 2.0 + i(&k4);
    advanced(&(sum(|k| k.0), sum(|k| k.1)), h / 6.0)
}

/// One RK4 step of length `h` of the states that do not feel the wing, the flap servo and the
/// Küssner lags: their values at its end. The same stages as [`rk4`] would take for them.
#[must_use]
pub fn exogenous_step(
    model: &Model,
    state: &State,
    inputs: &Inputs,
    h: f64,
) -> (Vector2<f64>, Vector2<f64>) {
    // A flap at rest and not commanded, and no gust nor gust memory: nothing moves (the RK4
    // step would add zeros), the common case of a wing whose flap and gust are not used.
    if !model.flap_may_move(state, inputs)
        && state.gust_lag == Vector2::zeros()
        && inputs.gust_velocity == 0.0
    {
        return (state.servo, state.gust_lag);
    }
    let rate = |s: &State| {
        let servo = Vector2::new(s.servo[1], model.flap_acceleration(s, inputs));
        (servo, model.aerodynamics().gust_lag_rates(s, inputs))
    };
    let advanced = |k: &(Vector2<f64>, Vector2<f64>), h: f64| State {
        servo: state.servo + k.0 * h,
        gust_lag: state.gust_lag + k.1 * h,
        ..*state
    };
    let k1 = rate(state);
    let k2 = rate(&advanced(&k1, 0.5 * h));
    let k3 = rate(&advanced(&k2, 0.5 * h));
    let k4 = rate(&advanced(&k3, h));
    (
        state.servo + (k1.0 + (k2.0 + k3.0) * 2.0 + k4.0) * (h / 6.0),
        state.gust_lag + (k1.1 + (k2.1 + k3.1) * 2.0 + k4.1) * (h / 6.0),
    )
}

/// Makes every slipping DOF's direction agree with its velocity (a velocity set from outside,
/// or one left over after the event budget ran out, may disagree).
pub fn align_contacts(state: &State, contacts: &mut Contacts) {
    for dof in [PLUNGE, PITCH] {
        let v = state.velocity[dof];
        if v != 0.0 {
            contacts[dof] = Contact::Slipping {
                direction: v.signum(),
            };
        }
    }
}

/// How far `dof` is from its next friction event, positive until it happens: the velocity
/// along its slip direction while it slips (it stops at zero), the unused part of the static
/// limit while it is stuck (it breaks loose at zero).
pub(crate) fn event_margin(
    model: &Model,
    state: &State,
    inputs: &Inputs,
    contacts: &Contacts,
    dof: usize,
) -> f64 {
    match contacts[dof] {
        Contact::Slipping { direction } => state.velocity[dof] * direction,
        Contact::Stuck => {
            let holding = model.friction_loads(state, inputs, contacts)[dof];
            model.holding_limits(state)[dof] - holding.abs()
        }
    }
}

/// The fraction of a step of length `h` at which `margin` reaches zero, given that it is
/// positive at the start and `end_margin` < 0 at the end (Illinois variant of regula falsi on
/// the length of an RK4 step).
fn event_fraction<const SEED: bool>(
    model: &Model,
    state: &State,
    inputs: &Inputs,
    contacts: &Contacts,
    h: f64,
    margin: impl Fn(&State) -> f64,
    end_margin: f64,
) -> f64 {
    let margin_after = |fraction: f64| {
        margin(&rk4_for::<SEED>(
            model,
            state,
            inputs,
            contacts,
            fraction * h,
        ))
    };
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let (mut g_lo, mut g_hi) = (margin(state), end_margin);
    // A residual margin this small moves the event by ~1e-12 of the step: far below the
    // integrator's own error. Zeroing a velocity that small only removes kinetic energy.
    let tolerance = 1e-12 * (g_lo.abs() + g_hi.abs());
    let mut side = 0;
    for _ in 0..MAX_ROOT_ITERATIONS {
        if hi - lo <= 1e-14 {
            break;
        }
        let mut t = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        if !(t > lo && t < hi) {
            t = 0.5 * (lo + hi);
        }
        let g = margin_after(t);
        if g.abs() <= tolerance {
            return t;
        }
        if g > 0.0 {
            lo = t;
            g_lo = g;
            if side == -1 {
                g_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = t;
            g_hi = g;
            if side == 1 {
                g_lo *= 0.5;
            }
            side = 1;
        }
    }
    hi
}

/// What ends the part of a step that an event cuts off.
#[derive(Clone, Copy)]
enum Event {
    /// The friction of a degree of freedom: a slipping one comes to rest, a stuck one breaks
    /// loose.
    Friction(usize),
    /// A degree of freedom's spring reaches the corner at this displacement (SPEC section 8).
    Corner(usize, f64),
    /// A free flap's hinge spring reaches the corner at this deflection (docs/spec.md
    /// section 8, the free flap).
    HingeCorner(f64),
}

/// Offers `consider` every corner of a spring with freeplay that the step from `state` to
/// `trial` (of length `h`) crosses, with the fraction of the step at which it does.
#[inline(never)]
fn corner_events(
    model: &Model,
    state: &State,
    trial: &State,
    inputs: &Inputs,
    contacts: &Contacts,
    h: f64,
    consider: &mut impl FnMut(Event, f64),
) {
    for dof in [PLUNGE, PITCH] {
        let spring = &model.springs()[dof];
        if !spring.has_corners() {
            continue;
        }
        for corner in spring.corners() {
            // The side the step starts on; a step that starts on the corner itself (the
            // previous event put it there) leaves it and has nothing to find.
            let side = (state.displacement[dof] - corner).signum();
            let end_margin = side * (trial.displacement[dof] - corner);
            if state.displacement[dof] != corner && end_margin < 0.0 {
                let margin = |s: &State| side * (s.displacement[dof] - corner);
                let fraction =
                    event_fraction::<false>(model, state, inputs, contacts, h, margin, end_margin);
                consider(Event::Corner(dof, corner), fraction);
            }
        }
    }
    let Some(flap) = model.free_flap() else {
        return;
    };
    // The hinge spring's corners are about the command, which is constant over the step.
    for corner in flap.spring().corners() {
        let corner = corner + inputs.flap_command;
        let side = (state.flap() - corner).signum();
        let end_margin = side * (trial.flap() - corner);
        if state.flap() != corner && end_margin < 0.0 {
            let margin = |s: &State| side * (s.flap() - corner);
            let fraction =
                event_fraction::<false>(model, state, inputs, contacts, h, margin, end_margin);
            consider(Event::HingeCorner(corner), fraction);
        }
    }
}

/// A DOF that crosses its spring's preload corner (x = 0, SPEC section 8) so slowly that the
/// preload alone would turn it back within this time (s) is held there. Crossing back and forth
/// against the preload and friction it would cross ever more slowly and ever more often,
/// infinitely often in a finite time (a Zeno run); this ends it, taking away the kinetic energy
/// of a swing shorter than a microsecond.
pub const PRELOAD_CAPTURE_TIME: f64 = 1e-6;

/// Events a substep may stop at when a spring is preloaded: the swings through 0 shorten
/// geometrically before a capture ends them, and every one is two events.
const MAX_PRELOAD_EVENTS: usize = 512;

/// True when `dof`, at its preload corner with `state`'s velocity, would be turned back by the
/// preload alone within [`PRELOAD_CAPTURE_TIME`]: 2 M_ii |v| / P.
pub(crate) fn preload_captures(model: &Model, state: &State, dof: usize) -> bool {
    let spring = &model.springs()[dof];
    let inertia = model.mass_matrix(state.pitch())[(dof, dof)];
    model.has_preload()
        && spring.has_preload()
        && 2.0 * inertia * state.velocity[dof].abs() <= PRELOAD_CAPTURE_TIME * spring.preload
}

/// Holds `dof` at its preload corner x = 0 when [`preload_captures`] says so: at rest and
/// stuck, for the friction model (with the preload in its limits) to decide whether it stays.
fn capture_at_preload(model: &Model, state: &mut State, contacts: &mut Contacts, dof: usize) {
    if state.displacement[dof] == 0.0 && preload_captures(model, state, dof) {
        state.velocity[dof] = 0.0;
        contacts[dof] = Contact::Stuck;
    }
}

/// Advances `state` by `h` with RK4, stopping at every instant a slipping DOF comes to rest
/// and letting the friction model decide how it continues, and at every corner of a spring
/// with freeplay (where the next part of the step goes on with the law of the other side).
pub fn step(model: &Model, state: &mut State, contacts: &mut Contacts, inputs: &Inputs, h: f64) {
    step_checked::<false>(model, state, contacts, inputs, h, 0.0);
}

/// [`step`], with `CHECK` also whether it ends within `bound` (true without). The bound is
/// checked on the step's result before it is stored: read back from memory just after the step
/// wrote it, its components cost a stalled load each (the store of a scalar does not forward to
/// a load of two), 8 ns a step, which was most of what `Wing::integrate` added to the step.
#[inline(always)]
pub(crate) fn step_checked<const CHECK: bool>(
    model: &Model,
    state: &mut State,
    contacts: &mut Contacts,
    inputs: &Inputs,
    h: f64,
    bound: f64,
) -> bool {
    // The laws are tested once for the whole step: the seed's step carries none of the code of
    // SPEC section 8's (corners, preloads), which kept changing its cost as they grew.
    if model.has_seed_laws() {
        step_for::<true, CHECK>(model, state, contacts, inputs, h, bound)
    } else {
        step_for::<false, CHECK>(model, state, contacts, inputs, h, bound)
    }
}

/// [`step`] with the laws of [`Model::derivative_for`]'s `SEED`; with `CHECK`, whether the end
/// state is within `bound` (true without).
#[inline(always)]
fn step_for<const SEED: bool, const CHECK: bool>(
    model: &Model,
    state: &mut State,
    contacts: &mut Contacts,
    inputs: &Inputs,
    h: f64,
    bound: f64,
) -> bool {
    align_contacts(state, contacts);
    let mut remaining = h;
    let budget = if model.has_preload() {
        MAX_PRELOAD_EVENTS
    } else {
        MAX_EVENTS
    };
    for _ in 0..budget {
        model.settle_contacts(state, inputs, contacts);
        // The preloads' side holds until the part of the step ends at a corner or an event.
        let part = model.preloaded_inputs(state, contacts, inputs);
        let trial = rk4_for::<SEED>(model, state, &part, contacts, remaining);
        let mut first_event: Option<(Event, f64)> = None;
        let mut consider = |event: Event, fraction: f64| {
            if first_event.is_none_or(|(_, f)| fraction < f) {
                first_event = Some((event, fraction));
            }
        };
        // A DOF that nothing holds needs no event: its equations are smooth through v = 0.
        let with_friction = [PLUNGE, PITCH]
            .into_iter()
            .filter(|&d| model.holds(d, contacts));
        for dof in with_friction {
            let end_margin = event_margin(model, &trial, inputs, contacts, dof);
            if end_margin < 0.0 {
                let margin = |s: &State| event_margin(model, s, inputs, contacts, dof);
                let fraction = event_fraction::<SEED>(
                    model, state, &part, contacts, remaining, margin, end_margin,
                );
                consider(Event::Friction(dof), fraction);
            }
        }
        if !SEED && model.has_piecewise_springs() {
            corner_events(
                model,
                state,
                &trial,
                &part,
                contacts,
                remaining,
                &mut consider,
            );
        }
        let Some((event, fraction)) = first_event else {
            let within = !CHECK || trial.is_within(bound);
            *state = trial;
            return within;
        };
        let taken = fraction * remaining;
        *state = rk4_for::<SEED>(model, state, &part, contacts, taken);
        match event {
            Event::Friction(dof) if contacts[dof].is_stuck() => {
                model.break_loose(state, inputs, contacts);
            }
            Event::Friction(dof) => {
                state.velocity[dof] = 0.0;
                contacts[dof] = Contact::Stuck;
            }
            // On the corner to round-off: put it there exactly, so that the next part of the
            // step starts on the corner and goes on with the law of the side it moves to.
            Event::Corner(dof, corner) => {
                state.displacement[dof] = corner;
                capture_at_preload(model, state, contacts, dof);
            }
            Event::HingeCorner(corner) => state.servo[0] = corner,
        }
        remaining -= taken;
        if remaining <= 1e-14 * h {
            return !CHECK || state.is_within(bound);
        }
    }
    let part = model.preloaded_inputs(state, contacts, inputs);
    *state = rk4_for::<SEED>(model, state, &part, contacts, remaining);
    align_contacts(state, contacts);
    !CHECK || state.is_within(bound)
}
