//! The step path of the controller (set the inputs, DoStep, read the outputs) allocates
//! nothing with any flap law, the scheduled one too: its table is read at initialization and
//! a step only interpolates in it.

use fmi_tandem::instance::Version;
use fmi_tandem::{Instance, Interface, Kind, Resources};
use pitch_controller_fmu::PitchControllerFmu;

#[path = "../../../support/counting_allocator.rs"]
mod counting_allocator;
use counting_allocator::allocations;

fn vr(name: &str) -> u32 {
    fmi_tandem::variables::value_reference::<PitchControllerFmu>(name).unwrap()
}

/// Allocations during 1000 steps of an initialized instance with `flap_law`, the table of the
/// crate's resources folder for the scheduled law.
fn allocations_while_stepping(flap_law: f64) -> usize {
    let resources = Resources::Folder(concat!(env!("CARGO_MANIFEST_DIR"), "/resources").into());
    let mut i = Instance::<PitchControllerFmu>::new(
        "controller",
        Version::Fmi2,
        Interface::CoSimulation,
        false,
        Box::new(|_, _, _| {}),
    )
    .with_resources(resources);
    i.set("set", fmi_tandem::INTEGER, &[vr("flap_law")], |_| flap_law)
        .unwrap();
    i.setup_experiment("setup", 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode("exit").unwrap();
    let inputs = [
        "alpha",
        "alpha_dot",
        "y",
        "y_dot",
        "beta",
        "beta_dot",
        "V_inf",
    ]
    .map(vr);
    let outputs = ["M_cmd", "M_demand", "beta_cmd", "K_alpha_hat", "zeta_hat"].map(vr);
    let h = 1.0 / 1024.0;
    let mut sum = 0.0;
    let before = allocations();
    for k in 0..1000 {
        let phase = f64::from(k) * 0.02;
        let values = [
            0.2 * phase.sin(),
            3.0 * phase.cos(),
            0.01 * phase.cos(),
            0.1 * phase.sin(),
            0.05 * phase.sin(),
            1.0 * phase.cos(),
            15.0 + 14.0 * phase.sin(),
        ];
        i.set("set", Kind::Real, &inputs, |j| values[j]).unwrap();
        i.do_step("step", f64::from(k) * h, h).unwrap();
        i.get("get", Kind::Real, &outputs, |_, v| sum += v).unwrap();
    }
    let after = allocations();
    assert!(sum.is_finite());
    after - before
}

#[test]
fn stepping_allocates_nothing_with_any_flap_law() {
    for flap_law in [1.0, 2.0, 3.0, 4.0, 5.0] {
        assert_eq!(
            allocations_while_stepping(flap_law),
            0,
            "flap_law {flap_law}"
        );
    }
    // The counter itself works.
    let before = allocations();
    let boxed = std::hint::black_box(Box::new(1u64));
    assert_eq!(allocations(), before + 1, "{boxed}");
}
