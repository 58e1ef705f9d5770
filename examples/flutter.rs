//! Linear analysis of the seed's wing: coupled frequencies at V = 0, the flutter and divergence
//! points, the V-g diagram, and both critical speeds against the elastic-axis position (the
//! data of the Fig. 6 analogue), written as CSV.
//!
//! `cargo run --release --example flutter [-- path/to/vg.csv [path/to/ea_sweep.csv]]`
//! (defaults `target/vg.csv` and `target/ea_sweep.csv`).

use aeroelastic_wing::{analysis, Params};
use std::error::Error;
use std::fs::File;
use std::io::{BufWriter, Write};

/// The seed's c.g. position (41 % chord) and wing inertia about it (kg m^2): moving the elastic
/// axis keeps the wing and so changes r and I_e (as `wingfmu.ea_params` does for the FMU).
const CG_CHORD_FRACTION: f64 = 0.41;
const INERTIA_ABOUT_CG: f64 = 0.0160;

/// The seed's wing with its elastic axis at `chord_fraction` of the chord.
fn with_elastic_axis(chord_fraction: f64) -> Params {
    let base = Params::default();
    let r = (CG_CHORD_FRACTION - chord_fraction) * 2.0 * base.semichord;
    Params {
        elastic_axis: 2.0 * chord_fraction - 1.0,
        cg_offset: r,
        pitch_inertia: INERTIA_ABOUT_CG + base.pitch_mass * r * r,
        ..base
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let params = Params::default();
    let mut args = std::env::args().skip(1);
    let vg_path = args.next().unwrap_or_else(|| "target/vg.csv".to_owned());
    let ea_path = args
        .next()
        .unwrap_or_else(|| "target/ea_sweep.csv".to_owned());
    let f = analysis::natural_frequencies(&params);
    println!("coupled frequencies at V = 0 (undamped):");
    println!("  f_alpha = {:.4} Hz  (seed Fig. 4: ~1.9 Hz)", f.pitch_hz);
    println!("  f_y     = {:.4} Hz  (seed Fig. 4: ~2.7 Hz)", f.plunge_hz);
    let stability = analysis::stability(&params);
    let top = match stability.flutter {
        Some(flutter) => {
            println!("linear flutter (an oscillatory mode loses its damping):");
            println!(
                "  V_flutter = {:.4} m/s  (seed Fig. 5: ~15.0 m/s)",
                flutter.speed
            );
            println!(
                "  f_flutter = {:.4} Hz   (seed Fig. 5: ~2.5 Hz)",
                flutter.frequency_hz
            );
            1.5 * flutter.speed
        }
        None => {
            println!("no flutter below {} m/s", analysis::FLUTTER_SEARCH_LIMIT);
            analysis::FLUTTER_SEARCH_LIMIT
        }
    };
    match stability.divergence {
        Some(v) => println!(
            "static divergence (a real eigenvalue through zero): V_divergence = {v:.4} m/s"
        ),
        None => println!(
            "no static divergence below {} m/s",
            analysis::FLUTTER_SEARCH_LIMIT
        ),
    }
    let speeds: Vec<f64> = (0..=300).map(|i| top * i as f64 / 300.0).collect();
    let mut out = BufWriter::new(File::create(&vg_path)?);
    writeln!(
        out,
        "V_inf_m_s,pitch_mode_damping_ratio,pitch_mode_frequency_hz,plunge_mode_damping_ratio,plunge_mode_frequency_hz"
    )?;
    for point in analysis::vg_diagram(&params, &speeds) {
        let [pitch, plunge] = point.modes;
        writeln!(
            out,
            "{},{},{},{},{}",
            point.airspeed,
            pitch.damping_ratio,
            pitch.frequency_hz,
            plunge.damping_ratio,
            plunge.frequency_hz
        )?;
    }
    out.flush()?;
    println!("V-g data ({} airspeeds) written to {vg_path}", speeds.len());

    // Fig. 6 analogue: 0 in the CSV means "none up to the search limit", as in the FMU.
    let mut out = BufWriter::new(File::create(&ea_path)?);
    writeln!(
        out,
        "x_ea_over_c,a,V_flutter_m_s,f_flutter_hz,V_divergence_m_s"
    )?;
    println!("elastic axis sweep (c.g. at 41 % chord):");
    println!("  x_ea/c   V_flutter   f_flutter   V_divergence");
    for i in 0..=40 {
        let x = 0.20 + 0.005 * f64::from(i);
        let s = analysis::stability(&with_elastic_axis(x));
        let (v_f, f_f) = s.flutter.map_or((0.0, 0.0), |f| (f.speed, f.frequency_hz));
        let v_d = s.divergence.unwrap_or(0.0);
        writeln!(out, "{x},{},{v_f},{f_f},{v_d}", 2.0 * x - 1.0)?;
        if i % 4 == 0 {
            println!("  {x:6.3}   {v_f:9.4}   {f_f:9.4}   {v_d:12.4}");
        }
    }
    out.flush()?;
    println!("elastic-axis sweep written to {ea_path}");
    Ok(())
}
