//! Writes the linear model for control design, x' = A x + B u, y = C x + D u, of the wing about
//! rest at an airspeed as JSON: state, input and output names, the reference state, the four
//! matrices (as lists of rows) and the eigenvalues of A (`aeroelastic_wing::linear`).
//!
//! ```sh
//! cargo run --release --example linear_model -- --speed 12 > linear_12.json
//! cargo run --release --example linear_model -- --speed 12 --unsteady --set pitch_hardening=50
//! cargo run --release --example linear_model -- --speeds 1,12.03,15 > linear_models.json
//! ```
//!
//! Options: `--speed V` (m/s, default 12), `--speeds V1,V2,...` (the models at every listed speed
//! as one JSON array, in that order: one run for a gain schedule's whole grid), `--unsteady`
//! (Wagner/Küssner lag states),
//! `--set field=value` (repeatable: any numeric field of `Params`, by its Rust name, e.g.
//! `flap_hinge=0.6`; applied through the parameters' serde form).

use aeroelastic_wing::linear::StateSpace;
use aeroelastic_wing::{AeroModel, Params};
use nalgebra::DMatrix;
use serde_json::{json, Value};
use std::error::Error;

fn rows(m: &DMatrix<f64>) -> Value {
    json!((0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect::<Vec<f64>>())
        .collect::<Vec<_>>())
}

/// The linear model of `params` at `speed` as a JSON object.
fn model_json(params: &Params, speed: f64) -> Value {
    let lin = StateSpace::new(params, speed);
    let eigenvalues: Vec<[f64; 2]> = lin.eigenvalues().iter().map(|l| [l.re, l.im]).collect();
    json!({
        "airspeed": lin.airspeed,
        "params": params,
        "states": lin.states,
        "inputs": lin.inputs,
        "outputs": lin.outputs,
        "reference": lin.reference,
        "A": rows(&lin.a),
        "B": rows(&lin.b),
        "C": rows(&lin.c),
        "D": rows(&lin.d),
        "eigenvalues": eigenvalues,
    })
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut speed = 12.0;
    // Some(list) with --speeds: print an array of models rather than one.
    let mut speeds: Option<Vec<f64>> = None;
    let mut params = serde_json::to_value(Params::default())?;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--speed" => speed = args.next().ok_or("--speed needs a value")?.parse()?,
            "--speeds" => {
                let list = args.next().ok_or("--speeds needs a comma-separated list")?;
                speeds = Some(
                    list.split(',')
                        .map(|v| v.trim().parse::<f64>())
                        .collect::<Result<_, _>>()?,
                );
            }
            "--unsteady" => params["aero_model"] = serde_json::to_value(AeroModel::Unsteady)?,
            "--set" => {
                let setting = args.next().ok_or("--set needs field=value")?;
                let (field, value) = setting.split_once('=').ok_or("--set needs field=value")?;
                if params.get(field).is_none() {
                    return Err(format!("Params has no field {field}").into());
                }
                params[field] = json!(value.parse::<f64>()?);
            }
            "--help" | "-h" => {
                println!("usage: linear_model [--speed V | --speeds V1,V2,...] [--unsteady] [--set field=value]...");
                return Ok(());
            }
            other => return Err(format!("unknown option {other} (try --help)").into()),
        }
    }
    let params: Params = serde_json::from_value(params)?;
    params.validate()?;
    let out = match speeds {
        Some(list) => Value::Array(list.iter().map(|&v| model_json(&params, v)).collect()),
        None => model_json(&params, speed),
    };
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
