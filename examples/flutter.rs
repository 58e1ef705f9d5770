//! Linear analysis of the seed's wing: coupled frequencies at V = 0, the flutter point, and the
//! V-g diagram written as CSV.
//!
//! `cargo run --release --example flutter [-- path/to/vg.csv]` (default `target/vg.csv`).

use aeroelastic_wing::{analysis, Params};
use std::error::Error;
use std::fs::File;
use std::io::{BufWriter, Write};

fn main() -> Result<(), Box<dyn Error>> {
    let params = Params::default();
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/vg.csv".to_owned());
    let f = analysis::natural_frequencies(&params);
    println!("coupled frequencies at V = 0 (undamped):");
    println!("  f_alpha = {:.4} Hz  (seed Fig. 4: ~1.9 Hz)", f.pitch_hz);
    println!("  f_y     = {:.4} Hz  (seed Fig. 4: ~2.7 Hz)", f.plunge_hz);
    let top = match analysis::flutter(&params) {
        Some(flutter) => {
            println!("linear flutter:");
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
    let speeds: Vec<f64> = (0..=300).map(|i| top * i as f64 / 300.0).collect();
    let mut out = BufWriter::new(File::create(&path)?);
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
    println!("V-g data ({} airspeeds) written to {path}", speeds.len());
    Ok(())
}
