//! Times one simulation of the seed's Fig. 8 case (xi = 0.09, zeta = 50, V = 15 m/s, from the
//! seed's y0, alpha0) through the library or through the packaged FMU's C ABI, with the
//! communication step equal to the internal step (one RK4 substep per call), and prints one
//! JSON line for `benches/compare.py`.
//!
//! ```text
//! cargo run --release --example bench_case -- library [--t-end 30] [--repeat 21]
//! cargo run --release --example bench_case -- fmu [--fmu PATH] [--t-end 30] [--repeat 21]
//! options: --substeps N    internal steps per communication step (a finer reference run)
//!          --interval K    library only: communication step of K internal steps (outputs
//!                          every K steps; the run is cut to a whole number of them)
//!          --samples PATH  also write t, y, alpha every --every K steps (default 16) as CSV
//! ```
//!
//! The library loop is `Wing::advance(h)`, the FMU loop `fmi2DoStep(t, h)` then `fmi2GetReal`
//! of y and alpha, so both return the outputs of every step as a master would read them.

#[path = "../benches/support/fmu_ffi.rs"]
mod fmu_ffi;

use aeroelastic_wing::{analysis, Inputs, Params, Wing};
use fmi_tandem::fmi2::fmi2Status;
use std::error::Error;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

const AIRSPEED: f64 = 15.0;

struct Options {
    via_fmu: bool,
    fmu: PathBuf,
    t_end: f64,
    repeat: usize,
    substeps: usize,
    interval: usize,
    samples: Option<PathBuf>,
    every: usize,
}

fn options() -> Result<Options, Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let via_fmu = match args.next().as_deref() {
        Some("library") => false,
        Some("fmu") => true,
        other => return Err(format!("first argument library or fmu, not {other:?}").into()),
    };
    let mut o = Options {
        via_fmu,
        fmu: fmu_ffi::default_fmu(),
        t_end: 30.0,
        repeat: 21,
        substeps: 1,
        interval: 1,
        samples: None,
        every: 16,
    };
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--fmu" => o.fmu = PathBuf::from(value()?),
            "--t-end" => o.t_end = value()?.parse()?,
            "--repeat" => o.repeat = value()?.parse()?,
            "--substeps" => o.substeps = value()?.parse()?,
            "--interval" => o.interval = value()?.parse()?,
            "--samples" => o.samples = Some(PathBuf::from(value()?)),
            "--every" => o.every = value()?.parse()?,
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    if o.repeat == 0 || o.substeps == 0 || o.every == 0 || o.interval == 0 {
        return Err("--repeat, --substeps, --interval and --every must be >= 1".into());
    }
    if o.via_fmu && o.interval != 1 {
        return Err(
            "--interval is for the library: the FMU runs one internal step per call".into(),
        );
    }
    Ok(o)
}

/// The seed's Fig. 8 wing.
fn fig8() -> Params {
    Params {
        plunge_hardening: 0.09,
        pitch_hardening: 50.0,
        ..Params::default()
    }
}

/// What one run leaves: the final (y, alpha) and the sampled (t, y, alpha).
struct Run {
    last: [f64; 2],
    samples: Vec<[f64; 3]>,
}

/// `steps` internal steps of `h` in communication steps of `interval` internal steps.
fn run_library(
    params: Params,
    h: f64,
    steps: usize,
    interval: usize,
    every: usize,
) -> Result<Run, Box<dyn Error>> {
    let mut wing = Wing::new(params)?;
    let inputs = Inputs::with_airspeed(AIRSPEED);
    let mut samples = Vec::with_capacity(steps / every + 2);
    let mut last = [wing.state().plunge(), wing.state().pitch()];
    samples.push([0.0, last[0], last[1]]);
    let communication_step = interval as f64 * h;
    for call in 1..=steps / interval {
        let out = wing.advance(communication_step, inputs)?;
        last = [out.plunge, out.pitch];
        let k = call * interval;
        if k.is_multiple_of(every) {
            samples.push([k as f64 * h, last[0], last[1]]);
        }
    }
    Ok(Run { last, samples })
}

fn run_fmu(
    instance: &mut fmu_ffi::Instance<'_>,
    params: &[(&str, f64)],
    h: f64,
    steps: usize,
    every: usize,
) -> Result<Run, Box<dyn Error>> {
    instance.initialize(params)?;
    let outputs = [fmu_ffi::vr("y"), fmu_ffi::vr("alpha")];
    let mut last = [0.0; 2];
    instance.get_real(&outputs, &mut last);
    let mut samples = Vec::with_capacity(steps / every + 2);
    samples.push([0.0, last[0], last[1]]);
    let mut time = 0.0;
    for k in 1..=steps {
        // fmi2Warning: the once-only stall warning (the transient passes alpha_stall).
        let status = instance.do_step(time, h);
        if !matches!(status, fmi2Status::fmi2OK | fmi2Status::fmi2Warning) {
            return Err(format!("fmi2DoStep returned {status:?} at t = {time}").into());
        }
        time += h;
        instance.get_real(&outputs, &mut last);
        if k.is_multiple_of(every) {
            samples.push([k as f64 * h, last[0], last[1]]);
        }
    }
    instance.terminate()?;
    Ok(Run { last, samples })
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n % 2 == 1 {
        xs[n / 2]
    } else {
        0.5 * (xs[n / 2 - 1] + xs[n / 2])
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let o = options()?;
    let base = fig8();
    // The communication step is the paper's automatic internal step; --substeps refines inside it.
    let h = analysis::automatic_step(&base);
    let params = Params {
        internal_step: h / o.substeps as f64,
        ..base
    };
    let steps = (o.t_end / h).round() as usize / o.interval * o.interval;
    let every = o.every;
    let mut times = Vec::with_capacity(o.repeat);
    let mut result = None;
    if o.via_fmu {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench-fmu");
        let fmu = fmu_ffi::LoadedFmu::load(&o.fmu, &dir)?;
        let mut instance = fmu.instantiate()?;
        let values = [
            ("xi", params.plunge_hardening),
            ("zeta", params.pitch_hardening),
            ("h_internal", params.internal_step),
            ("V_inf", AIRSPEED),
        ];
        for _ in 0..o.repeat {
            let started = Instant::now();
            let run = run_fmu(&mut instance, &values, h, steps, every)?;
            times.push(started.elapsed().as_secs_f64());
            result = Some(run);
        }
    } else {
        for _ in 0..o.repeat {
            let started = Instant::now();
            let run = run_library(params, h, steps, o.interval, every)?;
            times.push(started.elapsed().as_secs_f64());
            result = Some(run);
        }
    }
    let run = result.ok_or("no run")?;
    if let Some(path) = &o.samples {
        let mut text = String::from("t,y,alpha\n");
        for [t, y, alpha] in &run.samples {
            writeln!(text, "{t:e},{y:e},{alpha:e}")?;
        }
        std::fs::write(path, text)?;
    }
    let best = times.iter().copied().fold(f64::INFINITY, f64::min);
    let total = median(times);
    let substeps = steps * o.substeps;
    println!(
        "{{\"via\":\"{}\",\"t_end\":{},\"h\":{h:e},\"steps\":{steps},\"substeps\":{substeps},\"interval\":{},\"repeat\":{},\
         \"median_s\":{total:e},\"min_s\":{best:e},\"ns_per_step\":{:.3},\"final_y\":{:e},\"final_alpha\":{:e}}}",
        if o.via_fmu { "fmu" } else { "library" },
        o.t_end,
        o.interval,
        o.repeat,
        total / substeps as f64 * 1e9,
        run.last[0],
        run.last[1]
    );
    Ok(())
}
