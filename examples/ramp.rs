//! The Fig. 8 wing (xi = 0.09, zeta = 50) in a wind ramping from 0 to 16 m/s over 10 s, run by
//! the library in 10 ms communication steps and printed as CSV, for comparison with an FMI
//! master (tests/python/test_fmu.py feeds the FMU the same ramp through fmpy).
//!
//! Like fmpy, the input of each step is the ramp's value at the start of the step.
//!
//! `cargo run --release --example ramp > ramp.csv`

use aeroelastic_wing::{Inputs, Params, Wing};
use std::error::Error;
use std::io::{BufWriter, Write};

/// Duration of the ramp (s) and the airspeed it reaches (m/s).
const DURATION: f64 = 10.0;
const TOP_SPEED: f64 = 16.0;
/// Communication step (s).
const STEP: f64 = 0.01;

fn main() -> Result<(), Box<dyn Error>> {
    let params = Params {
        plunge_hardening: 0.09,
        pitch_hardening: 50.0,
        ..Params::default()
    };
    let ramp = |t: f64| Inputs::with_airspeed(TOP_SPEED * t / DURATION);
    let samples = Wing::new(params)?.record(DURATION, STEP, ramp)?;
    let mut out = BufWriter::new(std::io::stdout().lock());
    writeln!(
        out,
        "time,y,alpha,y_dot,alpha_dot,y_ddot,alpha_ddot,lift,moment"
    )?;
    // Written out field by field, not through the FMU's variable table, so that the comparison
    // with the FMU also checks the table's bindings.
    for (t, o) in samples {
        writeln!(
            out,
            "{t:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
            o.plunge,
            o.pitch,
            o.plunge_rate,
            o.pitch_rate,
            o.plunge_acceleration,
            o.pitch_acceleration,
            o.lift,
            o.moment
        )?;
    }
    Ok(())
}
