//! Exact directional derivatives of the wing FMU (fmi2GetDirectionalDerivative,
//! fmi3GetDirectionalDerivative and, through it, fmi3GetAdjointDerivative): the library's
//! tangent-linear equations (`Model::derivative_tangent`, `Model::output_tangent`) along the
//! direction the seed gives, read out through the variable table.
//!
//! The table's getters and setters of inputs and outputs are plain field accesses, linear in
//! the field, so the same functions that carry values carry their derivatives: a seed is set
//! into a zero `Inputs` with the input's setter, an output's sensitivity is read from the
//! tangent `Outputs` with the output's getter. Nothing here allocates.

use crate::variables::VARIABLES;
use crate::WingFmu;
use aeroelastic_wing::{Inputs, State};
use fmi_tandem::Binding;

/// The position in the continuous-state vector of the state variable `vr`, if it is one.
fn state_index(vr: u32) -> Option<usize> {
    let name = VARIABLES.get(vr as usize)?.name;
    VARIABLES
        .iter()
        .filter_map(|v| v.derivative_of)
        .position(|state| state == name)
}

/// The position in the continuous-state vector of the state whose derivative `vr` is.
fn derivative_index(vr: u32) -> Option<usize> {
    let v = VARIABLES.get(vr as usize)?;
    v.derivative_of?;
    let before = VARIABLES[..vr as usize]
        .iter()
        .filter(|w| w.derivative_of.is_some())
        .count();
    Some(before)
}

/// The direction `seed` gives along the `knowns`: a change of the continuous states and of the
/// inputs. A value reference that is neither is refused, naming it.
pub(crate) fn direction(knowns: &[u32], seed: &[f64]) -> Result<(State, Inputs), String> {
    let mut d_state = [0.0; aeroelastic_wing::model::STATE_COUNT];
    let mut d_inputs = Inputs::default();
    for (&vr, &s) in knowns.iter().zip(seed) {
        match (VARIABLES[vr as usize].binding, state_index(vr)) {
            (Binding::Input { get, set }, _) => {
                let sum = get(&d_inputs) + s;
                set(&mut d_inputs, sum);
            }
            (_, Some(k)) => d_state[k] += s,
            _ => return Err(format!("{} is not a known", VARIABLES[vr as usize].name)),
        }
    }
    Ok((State::from_array(d_state), d_inputs))
}

impl WingFmu {
    /// The `unknowns`' changes along `(d_state, d_inputs)` ([`direction`]) into
    /// `sensitivity`: `J seed` of [`fmi_tandem::TandemModel::directional_derivative`].
    pub(crate) fn sensitivities(
        &self,
        inputs: &Inputs,
        (d_state, d_inputs): &(State, Inputs),
        unknowns: &[u32],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        let wing = self.wing();
        let model = wing.model();
        // The state derivatives with the contact modes as they are (Model Exchange's
        // discrete states), the outputs with the modes the loads settle into, as the outputs'
        // values are computed.
        let rate = model
            .derivative_tangent(wing.state(), inputs, wing.contacts(), d_state, d_inputs)
            .to_array();
        let settled = wing.settled_contacts(inputs);
        let outputs = model.output_tangent(wing.state(), inputs, &settled, d_state, d_inputs);
        for (&vr, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            let v = &VARIABLES[vr as usize];
            *out = match (v.binding, derivative_index(vr)) {
                (Binding::Output(get), _) => get(&outputs),
                (_, Some(k)) => rate[k],
                // The friction counters change only at events.
                (Binding::Local(_), None) => 0.0,
                _ => return Err(format!("{} is not an unknown", v.name)),
            };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_and_derivatives_are_numbered_alike() {
        let vr = |name: &str| VARIABLES.iter().position(|v| v.name == name).unwrap() as u32;
        for ((state, derivative), k) in [
            ("y", "der(y)"),
            ("alpha_dot", "der(alpha_dot)"),
            ("z_wagner_2", "der(z_wagner_2)"),
            ("beta", "der(beta)"),
            ("z_kussner_2", "der(z_kussner_2)"),
        ]
        .into_iter()
        .zip([0, 3, 5, 6, 9])
        {
            assert_eq!(state_index(vr(state)), Some(k), "{state}");
            assert_eq!(derivative_index(vr(derivative)), Some(k), "{derivative}");
        }
        assert_eq!(state_index(vr("lift")), None);
        assert_eq!(derivative_index(vr("y_dot")), None);
    }
}
