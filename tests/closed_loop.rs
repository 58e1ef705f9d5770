//! The closed loop through the three packaged FMUs, run by the Rust master of
//! `examples/closed_loop.rs` (the `fmi` crate): the controller suppresses the Fig. 8 limit cycle
//! by at least 90 % with either law, the limit cycle is there with it off, the FMI 3.0 FMUs give
//! the FMI 2.0 results, the tunnel's and the actuator's first-order lags follow their analytic
//! responses through the FMI API, and across the envelope run (0 -> 26 -> 0 m/s in turbulence)
//! the scheduled flap law beats every fixed-gain one.

#[path = "../examples/closed_loop.rs"]
#[allow(dead_code)]
mod closed_loop;

use aeroelastic_wing::params::Params;
use closed_loop::{
    envelope_with, fig8_with, fmu_path, load, run, Fmi2Slave, Slave, ENVELOPE_STOP, STEP,
};
use pitch_controller_fmu::control::GUST_FLAP_GAINS;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// `target/fmu`, with every FMU (re)built once per test binary by `cargo build-fmu`, which is
/// incremental: when nothing changed it only re-zips the same bytes.
fn packaged_fmus() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(root)
            .args([
                "run",
                "--release",
                "-q",
                "-p",
                "build-fmu",
                "--",
                "--no-demo",
            ])
            .status()
            .expect("cargo runs");
        assert!(status.success(), "cargo build-fmu failed ({status})");
        root.join("target/fmu")
    })
}

/// max |alpha| over the last 5 s of a 30 s closed-loop run with `overrides` (rad), and the
/// peak actuator moment (N m).
fn last_amplitude(overrides: &[(&str, f64)]) -> (f64, f64) {
    let overrides: Vec<(String, f64)> = overrides.iter().map(|&(n, v)| (n.to_owned(), v)).collect();
    let mut slaves = load(packaged_fmus(), 2).expect("the FMUs load");
    let result = run(&mut slaves, STEP, 30.0, &fig8_with(&overrides)).expect("the run succeeds");
    let alpha = result.column("wing.alpha");
    let moment = result.column("controller.M_cmd");
    let last = result
        .times
        .iter()
        .zip(&alpha)
        .filter(|(t, _)| **t > 25.0)
        .map(|(_, a)| a.abs())
        .fold(0.0, f64::max);
    (last, moment.iter().map(|m| m.abs()).fold(0.0, f64::max))
}

#[test]
fn controller_fmu_suppresses_the_limit_cycle_with_both_laws() {
    let (open, no_moment) = last_amplitude(&[("controller.enabled", 0.0)]);
    println!("controller off: {:.3} deg", open.to_degrees());
    assert!(
        open > 12f64.to_radians(),
        "no LCO: {} deg",
        open.to_degrees()
    );
    assert_eq!(no_moment, 0.0);
    // The moment laws (law 1, 2), and the flap laws alone (law = none, flap_law 2, 3, and 4,
    // scheduled on the tunnel's V_inf from the FMU's default table).
    for (law, flap_law) in [(1.0, 1.0), (2.0, 1.0), (3.0, 2.0), (3.0, 3.0), (3.0, 4.0)] {
        let (closed, peak) =
            last_amplitude(&[("controller.law", law), ("controller.flap_law", flap_law)]);
        println!(
            "law {law}, flap law {flap_law}: {:.4} deg ({:.2} % less), peak M_cmd {peak:.4} N m",
            closed.to_degrees(),
            100.0 * (1.0 - closed / open)
        );
        assert!(
            closed <= 0.1 * open,
            "law {law}: {} deg",
            closed.to_degrees()
        );
        assert!(peak <= 0.5 + 1e-12, "beyond the saturation: {peak}");
    }
}

#[test]
fn fmi3_closed_loop_agrees_with_fmi2() {
    // Both laws, 20 s (the switch-on at 15 s included), the same master on both versions.
    for law in [1.0, 2.0] {
        let parameters = fig8_with(&[("controller.law".to_owned(), law)]);
        let mut fmi2 = load(packaged_fmus(), 2).expect("the FMI 2.0 FMUs load");
        let mut fmi3 = load(packaged_fmus(), 3).expect("the FMI 3.0 FMUs load");
        let a = run(&mut fmi2, STEP, 20.0, &parameters).expect("FMI 2.0 run");
        let b = run(&mut fmi3, STEP, 20.0, &parameters).expect("FMI 3.0 run");
        assert_eq!(a.times, b.times);
        let difference = a
            .rows
            .iter()
            .zip(&b.rows)
            .flat_map(|(x, y)| x.iter().zip(y).map(|(x, y)| (x - y).abs()))
            .fold(0.0, f64::max);
        println!("law {law}: max |FMI 3.0 - FMI 2.0| = {difference:e}");
        assert!(difference <= 1e-9, "law {law}: {difference}");
        // The run is not trivial: the LCO is there before the switch-on.
        let alpha = a.column("wing.alpha");
        assert!(alpha.iter().any(|a| a.abs() > 12f64.to_radians()));
    }
}

/// One FMU on its own: instantiated, `parameters` set, stepped by `h` `steps` times; returns the
/// Real `output` after every step.
fn single(
    identifier: &str,
    parameters: &[(&str, f64)],
    output: &str,
    h: f64,
    steps: u32,
) -> Vec<f64> {
    let path = fmu_path(packaged_fmus(), 2, identifier);
    let mut slave = Fmi2Slave::new(&path, identifier).expect("the FMU loads");
    let own: Vec<_> = parameters
        .iter()
        .map(|&(name, value)| {
            let (vr, kind) = slave.variable(name).expect("a variable of the FMU");
            (vr, kind, value)
        })
        .collect();
    slave.initialize(&own).expect("initializes");
    let (vr, _) = slave.variable(output).expect("the output exists");
    let mut values = Vec::new();
    let mut value = [0.0];
    for k in 0..steps {
        slave.do_step(f64::from(k) * h, h).expect("a step succeeds");
        slave
            .get_reals(&[vr], &mut value)
            .expect("the output is read");
        values.push(value[0]);
    }
    values
}

#[test]
fn tunnel_fmu_follows_the_analytic_first_order_response() {
    // Up-and-down ramp 8 -> 16 m/s from 2 to 6 s, 1.5 s at 16, back to 8 at 11.5 s; tau 0.8 s.
    let tau = 0.8;
    let parameters = [
        ("schedule", 4.0),
        ("V0", 8.0),
        ("V1", 16.0),
        ("t_start", 2.0),
        ("t_end", 6.0),
        ("t_hold", 1.5),
        ("tau_fan", tau),
    ];
    // 3 ms steps: the breakpoints 2, 6, 7.5 and 11.5 s fall inside steps.
    let h = 0.003;
    let speeds = single("WindTunnel", &parameters, "V_inf", h, 5000);
    // The response of tau V' = r - V (V(0) = r(0) = 8) to the slope changes of r, each the
    // ramp response s ((t - c) - tau (1 - e^-(t-c)/tau)), superposed.
    let rate = 2.0;
    let changes = [(2.0, rate), (6.0, -rate), (7.5, -rate), (11.5, rate)];
    let exact = |t: f64| {
        8.0 + changes
            .iter()
            .filter(|(c, _)| t > *c)
            .map(|(c, s)| s * ((t - c) - tau * (1.0 - (-(t - c) / tau).exp())))
            .sum::<f64>()
    };
    let worst = speeds
        .iter()
        .enumerate()
        .map(|(k, v)| (v - exact((k + 1) as f64 * h)).abs())
        .fold(0.0, f64::max);
    println!("tunnel FMU vs the analytic response: {worst:e} m/s");
    assert!(worst < 1e-9, "{worst}");
}

#[test]
fn actuator_fmu_follows_the_analytic_first_order_response() {
    // Constant alpha = 0.02 rad with K_a = 5 N m/rad: u = -0.1 N m from t_on = 0.5 s on,
    // within M_max = 0.5 N m; tau = 0.05 s; steps of 1/128 s, internal steps of 1/384 s.
    let tau = 0.05;
    let parameters = [
        ("K_a", 5.0),
        ("K_ad", 0.0),
        ("K_y", 0.0),
        ("K_yd", 0.0),
        ("t_on", 0.5),
        ("tau_actuator", tau),
        ("h_controller", 0.003),
    ];
    let h = 1.0 / 128.0;
    let path = fmu_path(packaged_fmus(), 2, "PitchController");
    let mut slave = Fmi2Slave::new(&path, "controller").expect("the FMU loads");
    let own: Vec<_> = parameters
        .iter()
        .map(|&(name, value)| {
            let (vr, kind) = slave.variable(name).expect("a variable of the FMU");
            (vr, kind, value)
        })
        .collect();
    slave.initialize(&own).expect("initializes");
    let (alpha, _) = slave.variable("alpha").expect("alpha");
    let (moment, _) = slave.variable("M_cmd").expect("M_cmd");
    slave.set_reals(&[alpha], &[0.02]).expect("input set");
    let mut worst: f64 = 0.0;
    let mut value = [0.0];
    for k in 0..256 {
        slave.do_step(f64::from(k) * h, h).expect("a step");
        slave.get_reals(&[moment], &mut value).expect("read");
        let t = f64::from(k + 1) * h;
        let exact = if t <= 0.5 {
            0.0
        } else {
            -0.1 * (1.0 - (-(t - 0.5) / tau).exp())
        };
        worst = worst.max((value[0] - exact).abs());
    }
    println!("actuator FMU vs the analytic response: {worst:e} N m");
    assert!(worst < 1e-9, "{worst}");
}

/// What the envelope run is judged by (as closed_loop.py's `envelope_metrics`): the peak and the
/// RMS pitch over the run (rad), and the percentage of the steps with the flap off its end stops
/// and below its rate limit (within 0.1 % of either counts as on it).
struct EnvelopeMeasures {
    peak: f64,
    rms: f64,
    within_limits: f64,
}

/// The envelope run (`closed_loop::ENVELOPE` over the Fig. 8 SSD parameters) with the control
/// law's `overrides`, through the FMI 2.0 FMUs.
fn envelope_run(overrides: &[(&str, f64)]) -> EnvelopeMeasures {
    let overrides: Vec<(String, f64)> = overrides.iter().map(|&(n, v)| (n.to_owned(), v)).collect();
    let mut slaves = load(packaged_fmus(), 2).expect("the FMUs load");
    let result = run(&mut slaves, STEP, ENVELOPE_STOP, &envelope_with(&overrides))
        .expect("the run succeeds");
    // The wing's servo at its defaults, which the envelope run keeps.
    let servo = Params::default();
    let alpha = result.column("wing.alpha");
    let beta = result.column("wing.beta");
    let beta_dot = result.column("wing.beta_dot");
    let n = alpha.len() as f64;
    let within = beta
        .iter()
        .zip(&beta_dot)
        .filter(|(b, r)| {
            b.abs() < 0.999 * servo.flap_limit && r.abs() < 0.999 * servo.flap_rate_limit
        })
        .count();
    EnvelopeMeasures {
        peak: alpha.iter().map(|a| a.abs()).fold(0.0, f64::max),
        rms: (alpha.iter().map(|a| a * a).sum::<f64>() / n).sqrt(),
        within_limits: 100.0 * within as f64 / n,
    }
}

#[test]
fn scheduled_flap_law_beats_every_fixed_gain_law_across_the_envelope() {
    // The flap laws alone (law = none): state feedback with the 15 m/s defaults and with the
    // gust preset, feedback linearisation through the flap, the schedule.
    let g = GUST_FLAP_GAINS;
    let gust_preset = [
        ("controller.law", 3.0),
        ("controller.flap_law", 2.0),
        ("controller.Kb_y", g.plunge),
        ("controller.Kb_alpha", g.pitch),
        ("controller.Kb_ydot", g.plunge_rate),
        ("controller.Kb_alphadot", g.pitch_rate),
        ("controller.Kb_beta", g.flap),
        ("controller.Kb_betadot", g.flap_rate),
    ];
    let fixed = [
        envelope_run(&[("controller.law", 3.0), ("controller.flap_law", 2.0)]),
        envelope_run(&gust_preset),
        envelope_run(&[("controller.law", 3.0), ("controller.flap_law", 3.0)]),
    ];
    let scheduled = envelope_run(&[("controller.law", 3.0), ("controller.flap_law", 4.0)]);
    for (name, m) in [
        "state feedback",
        "gust preset",
        "feedback linearisation",
        "scheduled",
    ]
    .iter()
    .zip(fixed.iter().chain([&scheduled]))
    {
        println!(
            "{name}: peak {:.3} deg, RMS {:.4} deg, flap within its limits {:.2} %",
            m.peak.to_degrees(),
            m.rms.to_degrees(),
            m.within_limits
        );
    }
    let best_peak = fixed.iter().map(|m| m.peak).fold(f64::INFINITY, f64::min);
    let best_rms = fixed.iter().map(|m| m.rms).fold(f64::INFINITY, f64::min);
    assert!(
        scheduled.peak <= 0.6 * best_peak,
        "{} of {best_peak}",
        scheduled.peak
    );
    assert!(
        scheduled.rms <= 0.5 * best_rms,
        "{} of {best_rms}",
        scheduled.rms
    );
    assert!(
        scheduled.within_limits >= 95.0,
        "{}",
        scheduled.within_limits
    );
    // A fixed law does reach the stops: the measure counts them.
    assert!(fixed.iter().any(|m| m.within_limits < 100.0));
}
