//! The Fig. 11 analogue natively: the LCO map over freestream velocity and initial pitch angle,
//! every run on all cores through `aeroelastic_wing::sweep`, written as CSV.
//!
//! ```text
//! cargo run --release --example lco_map                 # 40 x 20 runs of 30 s -> target/lco_map.csv
//! cargo run --release --example lco_map -- --serial     # the same on one thread
//! cargo run --release --example lco_map -- --quick      # the 6 x 4 grid of lco_map.py --quick
//! options: --t-end S  --dt S  --zeta Z  --xi X  --out PATH  --json PATH  --no-progress
//! ```
//!
//! The grid is that of `examples/lco_map.py` (V = 9..17 m/s in 40 steps, alpha0 = 1..20 deg in
//! 20, y0 = 0.0254 m, xi = 0.09, zeta = 500, 5 ms communication steps), with 30 s runs by default
//! (lco_map.py uses 15 s; pass `--t-end 15` to compare). Each run is classified as in
//! `wingfmu.classify`; the CSV has one row per run (`label` is that classifier's label), ready
//! for `python examples/lco_map.py --from-csv target/lco_map.csv` to draw.

use aeroelastic_wing::sweep::{self, Axis, Case, Grid, Outcome, RunConfig};
use aeroelastic_wing::{analysis, Params};
use indicatif::{ProgressBar, ProgressStyle};
use std::error::Error;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::time::Instant;

struct Options {
    serial: bool,
    quick: bool,
    progress: bool,
    t_end: Option<f64>,
    dt: Option<f64>,
    zeta: f64,
    xi: f64,
    out: String,
    json: Option<String>,
}

fn options() -> Result<Options, Box<dyn Error>> {
    let mut o = Options {
        serial: false,
        quick: false,
        progress: true,
        t_end: None,
        dt: None,
        zeta: 500.0,
        xi: 0.09,
        out: "target/lco_map.csv".to_owned(),
        json: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--serial" => o.serial = true,
            "--quick" => o.quick = true,
            "--no-progress" => o.progress = false,
            "--t-end" => o.t_end = Some(value()?.parse()?),
            "--dt" => o.dt = Some(value()?.parse()?),
            "--zeta" => o.zeta = value()?.parse()?,
            "--xi" => o.xi = value()?.parse()?,
            "--out" => o.out = value()?,
            "--json" => o.json = Some(value()?),
            other => return Err(format!("unknown argument {other} (see the example's doc)").into()),
        }
    }
    Ok(o)
}

fn main() -> Result<(), Box<dyn Error>> {
    let o = options()?;
    // lco_map.py's FULL and QUICK grids.
    let (speeds, pitch_deg, t_end, dt) = if o.quick {
        (
            sweep::linspace(10.0, 16.0, 6),
            sweep::linspace(2.0, 17.0, 4),
            12.0,
            0.01,
        )
    } else {
        (
            sweep::linspace(9.0, 17.0, 40),
            sweep::linspace(1.0, 20.0, 20),
            30.0,
            0.005,
        )
    };
    let config = RunConfig {
        duration: o.t_end.unwrap_or(t_end),
        interval: o.dt.unwrap_or(dt),
        ..RunConfig::default()
    };
    let params = Params {
        plunge_hardening: o.xi,
        pitch_hardening: o.zeta,
        ..Params::default()
    };
    let grid = Grid::new(Case {
        params,
        ..Case::default()
    })
    .axis(Axis::airspeed(speeds))
    .axis(Axis::initial_pitch(
        pitch_deg.iter().map(|d| d.to_radians()).collect(),
    ));
    let cases = grid.cases();
    let bar = if o.progress {
        ProgressBar::new(cases.len() as u64)
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(ProgressStyle::with_template(
        "[{elapsed_precise}] {bar:40} {pos}/{len} runs ({per_sec})",
    )?);
    let started = Instant::now();
    let results = if o.serial {
        sweep::sweep_serial(&cases, &config, &|done| bar.set_position(done as u64))?
    } else {
        sweep::sweep(&cases, &config, &|done| bar.set_position(done as u64))?
    };
    let wall = started.elapsed().as_secs_f64();
    bar.finish_and_clear();

    let mut out = BufWriter::new(File::create(&o.out)?);
    writeln!(
        out,
        "V_inf_m_s,alpha0_rad,alpha0_deg,outcome,label,amplitude_rad,amplitude_deg,previous_amplitude_rad,frequency_hz,center_pitch_rad"
    )?;
    for (case, r) in cases.iter().zip(&results) {
        writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{}",
            case.inputs.airspeed,
            case.params.initial_pitch,
            case.params.initial_pitch.to_degrees(),
            r.outcome.name(),
            r.outcome.fmpy_label(),
            r.amplitude,
            r.amplitude.to_degrees(),
            r.previous_amplitude,
            r.frequency_hz,
            r.center_pitch
        )?;
    }
    out.flush()?;

    let count = |o: Outcome| results.iter().filter(|r| r.outcome == o).count();
    let lowest_lco = cases
        .iter()
        .zip(&results)
        .filter(|(_, r)| r.outcome == Outcome::Lco)
        .map(|(c, _)| c.inputs.airspeed)
        .fold(f64::INFINITY, f64::min);
    let v_flutter = analysis::flutter(&params).map_or(0.0, |f| f.speed);
    let mode = if o.serial { "serial" } else { "rayon" };
    println!(
        "{} runs ({} V x {} alpha0, {} s each, step {} s) in {wall:.3} s wall ({mode}, {} threads)",
        cases.len(),
        grid.axes()[0].values.len(),
        grid.axes()[1].values.len(),
        config.duration,
        config.interval,
        if o.serial {
            1
        } else {
            rayon::current_num_threads()
        }
    );
    println!(
        "LCO {}, decay {}, stick {}, divergence {}; lowest LCO speed {lowest_lco:.3} m/s, linear V_flutter {v_flutter:.3} m/s",
        count(Outcome::Lco),
        count(Outcome::Decay),
        count(Outcome::Stick),
        count(Outcome::Divergence)
    );
    println!("map written to {}", o.out);
    if let Some(path) = o.json {
        let summary = serde_json::json!({
            "runs": cases.len(),
            "wall_s": wall,
            "mode": mode,
            "threads": if o.serial { 1 } else { rayon::current_num_threads() },
            "t_end": config.duration,
            "dt": config.interval,
            "V_flutter": v_flutter,
            "csv": o.out,
        });
        std::fs::write(path, summary.to_string())?;
    }
    Ok(())
}
