//! The paper's Fig. 7 and Fig. 8 runs (xi = 0.09, zeta = 1.33 and 50, V_inf = 15 m/s) in a
//! strict master, one that stops at the first status other than OK, for FMI 2.0 and FMI 3.0
//! (issue 8). Both wings swing past the stall angle within the first second; with the default
//! `notices = log_only` that is one message in the log, and the run goes on to its stop time.
//!
//! The two masters also send time their own way: the FMI 2.0 one accumulates t += h, the
//! FMI 3.0 one counts integer nanoseconds and divides.

mod master2;
mod master3;

use aeroelastic_wing_fmu::fmi2_exports::*;
use aeroelastic_wing_fmu::fmi3_exports::*;
use fmi_tandem::fmi2::fmi2Status;
use fmi_tandem::fmi3::fmi3Status;

/// 10 s in 1 ms steps, as in the paper's figures.
const STOP_TIME: f64 = 10.0;
const STEP_NS: u64 = 1_000_000;
const STEPS: u64 = 10_000;

/// The paper's two LCO cases at 15 m/s: (pitch hardening zeta, label).
const CASES: [(f64, &str); 2] = [(1.33, "Fig. 7"), (50.0, "Fig. 8")];

/// What a strict run saw: the largest |alpha| of the last second and the messages logged.
struct Run {
    late_pitch_amplitude: f64,
    messages: Vec<String>,
}

fn stall_notices(run: &Run) -> usize {
    run.messages
        .iter()
        .filter(|m| m.contains("exceeds alpha_stall"))
        .count()
}

/// The checks common to both versions: the run reached its stop time (a strict master would
/// have panicked on the way), the stall was told once, and the limit cycle is still there.
fn assert_strict_run(run: &Run, label: &str) {
    assert_eq!(stall_notices(run), 1, "{label}: {:?}", run.messages);
    assert!(
        run.late_pitch_amplitude > 5f64.to_radians() && run.late_pitch_amplitude.is_finite(),
        "{label}: |alpha| in the last second only {} rad",
        run.late_pitch_amplitude
    );
}

fn run_fmi2(pitch_hardening: f64, label: &str) -> Run {
    let master = master2::Master::new();
    let c = master.instantiate();
    for (name, value) in [("xi", 0.09), ("zeta", pitch_hardening), ("V_inf", 15.0)] {
        assert_eq!(
            c.set_real(name, value),
            fmi2Status::fmi2OK,
            "{label}: {name}"
        );
    }
    let strict = |status: fmi2Status, what: &str| {
        assert_eq!(
            status,
            fmi2Status::fmi2OK,
            "{label}: a strict master stops at {what}: {:?}",
            master.messages()
        );
    };
    unsafe {
        strict(
            fmi2SetupExperiment(c.0, 0, 0.0, 0.0, 1, STOP_TIME),
            "fmi2SetupExperiment",
        );
        strict(
            fmi2EnterInitializationMode(c.0),
            "fmi2EnterInitializationMode",
        );
        strict(
            fmi2ExitInitializationMode(c.0),
            "fmi2ExitInitializationMode",
        );
    }
    let h = STEP_NS as f64 * 1e-9;
    let (mut t, mut late_pitch_amplitude) = (0.0, 0.0_f64);
    for k in 0..STEPS {
        strict(c.step(t, h), &format!("fmi2DoStep {k} at t = {t}"));
        t += h;
        let (status, pitch) = c.get_real("alpha");
        strict(status, "fmi2GetReal");
        if t > STOP_TIME - 1.0 {
            late_pitch_amplitude = late_pitch_amplitude.max(pitch.abs());
        }
    }
    assert!((t - STOP_TIME).abs() < 1e-9, "{label}: ended at {t}");
    unsafe { strict(fmi2Terminate(c.0), "fmi2Terminate") };
    Run {
        late_pitch_amplitude,
        messages: master.messages(),
    }
}

fn run_fmi3(pitch_hardening: f64, label: &str) -> Run {
    let importer = master3::Importer::new();
    let c = importer.instantiate();
    for (name, value) in [("xi", 0.09), ("zeta", pitch_hardening), ("V_inf", 15.0)] {
        assert_eq!(c.set(name, value), fmi3Status::fmi3OK, "{label}: {name}");
    }
    let strict = |status: fmi3Status, what: &str| {
        assert_eq!(
            status,
            fmi3Status::fmi3OK,
            "{label}: a strict importer stops at {what}: {:?}",
            importer.messages()
        );
    };
    strict(
        c.enter_initialization(Some(STOP_TIME)),
        "fmi3EnterInitializationMode",
    );
    unsafe {
        strict(
            fmi3ExitInitializationMode(c.0),
            "fmi3ExitInitializationMode",
        )
    };
    let mut late_pitch_amplitude = 0.0_f64;
    for k in 0..STEPS {
        let t = (k * STEP_NS) as f64 * 1e-9;
        let h = ((k + 1) * STEP_NS) as f64 * 1e-9 - t;
        let step = c.step(t, h);
        strict(step.status, &format!("fmi3DoStep {k} at t = {t}"));
        assert!(!step.terminate_simulation, "{label}: terminate at t = {t}");
        let (status, pitch) = c.get("alpha");
        strict(status, "fmi3GetFloat64");
        if t + h > STOP_TIME - 1.0 {
            late_pitch_amplitude = late_pitch_amplitude.max(pitch.abs());
        }
    }
    unsafe { strict(fmi3Terminate(c.0), "fmi3Terminate") };
    Run {
        late_pitch_amplitude,
        messages: importer.messages(),
    }
}

#[test]
fn fig7_and_fig8_run_to_the_end_in_a_strict_fmi2_master_with_the_stall_in_the_log() {
    for (pitch_hardening, label) in CASES {
        assert_strict_run(&run_fmi2(pitch_hardening, label), label);
    }
}

#[test]
fn fig7_and_fig8_run_to_the_end_in_a_strict_fmi3_importer_with_the_stall_in_the_log() {
    for (pitch_hardening, label) in CASES {
        assert_strict_run(&run_fmi3(pitch_hardening, label), label);
    }
}

#[test]
fn with_warning_status_the_same_runs_stop_a_strict_master_at_the_stall() {
    // The opposite choice of the `notices` parameter, to show that the runs above pass
    // because of it and not because the stall never happens: warning_status (2) makes the
    // stall step return fmi2Warning, where a strict master stops.
    for (pitch_hardening, label) in CASES {
        let master = master2::Master::new();
        let c = master.instantiate();
        for (name, value) in [("xi", 0.09), ("zeta", pitch_hardening), ("V_inf", 15.0)] {
            assert_eq!(c.set_real(name, value), fmi2Status::fmi2OK);
        }
        let warning_status = 2;
        let notices = master2::vr("notices");
        assert_eq!(
            unsafe { fmi2SetInteger(c.0, &notices, 1, &warning_status) },
            fmi2Status::fmi2OK
        );
        assert_eq!(c.initialize(), fmi2Status::fmi2OK);
        let h = 1e-3;
        let stopped_at = (0..STEPS)
            .find(|&k| c.step(k as f64 * h, h) != fmi2Status::fmi2OK)
            .map(|k| k as f64 * h);
        let stopped_at = stopped_at.unwrap_or_else(|| panic!("{label}: never stopped"));
        assert!(
            stopped_at > 0.0 && stopped_at < 1.0,
            "{label}: the stall step is at {stopped_at} s"
        );
    }
}
