//! Bugs found by the randomised call sequences and the fuzzer (issue 8), each reduced to the
//! few calls that show it. An ignored test is a bug not fixed yet: `harness::source::KNOWN_BUGS`
//! keeps the harness from generating its input until it is; un-ignore both together.

mod master2;
mod master3;

use aeroelastic_wing_fmu::fmi2_exports::*;
use fmi_tandem::fmi2::*;
use master2::Master;

const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

fn last_successful_time(c: fmi2Component) -> f64 {
    let mut t = f64::NAN;
    let status = unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
    assert_eq!(status, OK);
    t
}

#[test]
fn an_infinite_communication_point_is_refused() {
    for t in [f64::INFINITY, f64::NEG_INFINITY] {
        let master = Master::new();
        let c = master.instantiate();
        c.initialize();
        assert_eq!(unsafe { fmi2DoStep(c.0, t, 1e-3, 1) }, ERROR, "t = {t}");
        assert!(master.logged("currentCommunicationPoint"));
        assert_eq!(last_successful_time(c.0), 0.0);
    }
}

fn real(c: fmi2Component, name: &str) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { fmi2GetReal(c, &master2::vr(name), 1, &mut x) }, OK);
    x
}

#[test]
fn a_huge_finite_input_is_refused_rather_than_making_infinite_outputs() {
    for (input, value) in [("F_ext", 1e308), ("M_ext", -1e308), ("V_inf", 1e300)] {
        let master = Master::new();
        let c = master.instantiate();
        let status = c.set_real(input, value);
        c.initialize();
        let outputs = ["y_ddot", "alpha_ddot", "lift", "moment"].map(|o| real(c.0, o));
        assert!(
            status == ERROR || outputs.iter().all(|x| x.is_finite()),
            "{input} = {value}: {status:?}, then y_ddot, alpha_ddot, lift, moment = {outputs:?}"
        );
    }
}

#[test]
fn an_accepted_fmi3_step_does_not_repeat_an_old_termination_request() {
    use fmi_tandem::fmi3::fmi3Status;
    let importer = master3::Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.initialize(), fmi3Status::fmi3OK);
    // Three times the flutter speed (linear springs): over a long enough step the motion
    // diverges, the step is discarded and the FMU asks to terminate. (The harness found it
    // through F_ext = 1e9, which the inputs' limits now refuse.)
    assert_eq!(c.set("V_inf", 40.0), fmi3Status::fmi3OK);
    let long = c.step(0.0, 800.0);
    assert_eq!(long.status, fmi3Status::fmi3Discard, "{long:?}");
    assert!(long.terminate_simulation);
    // A shorter one from the same point is taken: nothing asks to terminate now.
    let short = c.step(0.0, 1e-3);
    assert_eq!(short.status, fmi3Status::fmi3OK, "{short:?}");
    assert!(!short.terminate_simulation, "{short:?}");
}
