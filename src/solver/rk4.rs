//! Classical fourth-order Runge-Kutta with exact stick/slip events.
//!
//! The Coulomb term switches sign where a velocity passes zero, and a Runge-Kutta step across
//! that switch loses its order and can chatter. So a step that would carry a slipping DOF through
//! zero velocity is cut where that velocity vanishes (found by regula falsi on the step length),
//! the DOF is set exactly at rest, and the friction model decides whether it sticks or slips back.

use crate::model::friction::{Contact, Contacts};
use crate::model::{Inputs, Model, State, PITCH, PLUNGE};

/// Stick/slip events handled inside one substep before the rest of it is taken plainly.
const MAX_EVENTS: usize = 8;
/// Regula falsi iterations when locating the instant a velocity vanishes.
const MAX_ROOT_ITERATIONS: usize = 60;

/// One plain RK4 step of length `h` with the contact modes held fixed.
#[must_use]
#[inline]
pub fn rk4(model: &Model, state: &State, inputs: &Inputs, contacts: &Contacts, h: f64) -> State {
    let k1 = model.derivative(state, inputs, contacts);
    let k2 = model.derivative(&state.advanced(&k1, 0.5 * h), inputs, contacts);
    let k3 = model.derivative(&state.advanced(&k2, 0.5 * h), inputs, contacts);
    let k4 = model.derivative(&state.advanced(&k3, h), inputs, contacts);
    state.advanced(&(k1 + (k2 + k3) * 2.0 + k4), h / 6.0)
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

/// Velocity of `dof` along its slip direction (positive while it keeps slipping that way).
fn forward_velocity(state: &State, contacts: &Contacts, dof: usize) -> Option<f64> {
    match contacts[dof] {
        Contact::Slipping { direction } => Some(state.velocity[dof] * direction),
        Contact::Stuck => None,
    }
}

/// The fraction of a step of length `h` after which `dof` stops, given that it is moving
/// forward at the start and backward at the end (Illinois variant of regula falsi).
fn stopping_fraction(
    model: &Model,
    state: &State,
    inputs: &Inputs,
    contacts: &Contacts,
    h: f64,
    dof: usize,
    end_velocity: f64,
) -> f64 {
    let velocity_after = |fraction: f64| {
        let s = rk4(model, state, inputs, contacts, fraction * h);
        forward_velocity(&s, contacts, dof).unwrap_or(0.0)
    };
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let (mut g_lo, mut g_hi) = (
        forward_velocity(state, contacts, dof).unwrap_or(0.0),
        end_velocity,
    );
    // Zeroing a residual velocity this small moves the event by ~1e-12 of the step: far below
    // the integrator's own error, and it only removes (never adds) kinetic energy.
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
        let g = velocity_after(t);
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
        } else if g < 0.0 {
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

/// Advances `state` by `h` with RK4, stopping at every instant a slipping DOF comes to rest and
/// letting the friction model decide how it continues.
pub fn step(model: &Model, state: &mut State, contacts: &mut Contacts, inputs: &Inputs, h: f64) {
    align_contacts(state, contacts);
    let mut remaining = h;
    for _ in 0..MAX_EVENTS {
        model.settle_contacts(state, inputs, contacts);
        let trial = rk4(model, state, inputs, contacts, remaining);
        let mut first_stop: Option<(usize, f64)> = None;
        // A DOF without friction needs no event: its equations are smooth through v = 0.
        let with_friction = [PLUNGE, PITCH]
            .into_iter()
            .filter(|&d| model.friction_limits()[d] > 0.0);
        for dof in with_friction {
            if let Some(end_velocity) = forward_velocity(&trial, contacts, dof) {
                if end_velocity < 0.0 {
                    let fraction = stopping_fraction(
                        model,
                        state,
                        inputs,
                        contacts,
                        remaining,
                        dof,
                        end_velocity,
                    );
                    if first_stop.is_none_or(|(_, f)| fraction < f) {
                        first_stop = Some((dof, fraction));
                    }
                }
            }
        }
        let Some((dof, fraction)) = first_stop else {
            *state = trial;
            return;
        };
        let taken = fraction * remaining;
        *state = rk4(model, state, inputs, contacts, taken);
        state.velocity[dof] = 0.0;
        contacts[dof] = Contact::Stuck;
        remaining -= taken;
        if remaining <= 1e-14 * h {
            return;
        }
    }
    *state = rk4(model, state, inputs, contacts, remaining);
    align_contacts(state, contacts);
}
