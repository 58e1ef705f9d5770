//! Every exported function in every life-cycle state an instance can reach, through both C
//! APIs of the rlib (as the packaged binary), checked against the standards' tables written
//! out from the standards themselves, independently of the layer's table
//! (`fmi-tandem/src/state_machine.rs`): the tables are `harness::fmi2::TABLE` and
//! `harness::fmi3::TABLE` (co-simulation), `harness::fmi2::ME_TABLE` and
//! `harness::fmi3::ME_TABLE` (Model Exchange), the walk and its checks
//! `harness::state_machine`.

mod harness;
mod master2;
mod master3;

use aeroelastic_wing_fmu::{fmi2_exports as f2, fmi3_exports as f3};
use harness::fmi2::{Fmi2, Fmi2Cs, Fmi2Me};
use harness::fmi3::{Fmi3Cs, Fmi3Me};
use harness::state_machine::{walk, Walk};
use harness::{Fixture, Path, State};
use std::ffi::c_char;

fn show(walk: &Walk) {
    eprintln!(
        "{}: {} functions x {} paths ({} states) = {} pairs checked, {} refused by the table",
        walk.interface, walk.functions, walk.paths, walk.states, walk.pairs, walk.refused
    );
}

#[test]
fn every_fmi2_function_in_every_state_is_answered_as_the_standard_says() {
    let walk = walk::<Fmi2Cs>();
    show(&walk);
    // Every function of fmi2Functions.h but the three without an instance.
    assert_eq!(walk.functions, 44 - 3);
    assert_eq!((walk.paths, walk.states), (6, 6));
    // The cells the table marks as not allowed, of the 41 x 6 calls.
    assert_eq!(walk.refused, 67);
    walk.assert_passed();
}

#[test]
fn every_fmi3_function_in_every_state_is_answered_as_the_standard_says() {
    let walk = walk::<Fmi3Cs>();
    show(&walk);
    // Every function of fmi3Functions.h but the four without an instance.
    assert_eq!(walk.functions, 75 - 4);
    // Step Mode twice: as initialized, and after a discarded step.
    assert_eq!((walk.paths, walk.states), (6, 5));
    // The cells the table marks as not allowed, of the 71 x 6 calls.
    assert_eq!(walk.refused, 48);
    walk.assert_passed();
}

#[test]
fn every_fmi2_function_in_every_model_exchange_state_is_answered_as_the_standard_says() {
    let walk = walk::<Fmi2Me>();
    show(&walk);
    assert_eq!(walk.functions, 44 - 3);
    // Instantiated, Initialization Mode, Event Mode, Continuous-Time Mode, terminated, error.
    assert_eq!((walk.paths, walk.states), (6, 6));
    assert_eq!(walk.refused, ME2_REFUSED);
    walk.assert_passed();
}

#[test]
fn every_fmi3_function_in_every_model_exchange_state_is_answered_as_the_standard_says() {
    let walk = walk::<Fmi3Me>();
    show(&walk);
    assert_eq!(walk.functions, 75 - 4);
    assert_eq!((walk.paths, walk.states), (6, 6));
    assert_eq!(walk.refused, ME3_REFUSED);
    walk.assert_passed();
}

/// The cells of the Model Exchange tables that are not allowed, over the six paths, counted
/// from the tables' marks.
const ME2_REFUSED: usize = 68;
const ME3_REFUSED: usize = 86;

#[test]
fn the_functions_without_an_instance_answer_in_any_state() {
    let f = Fixture::<Fmi2>::new::<Fmi2Cs>(Path::Initialized);
    let text = |p: *const c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(text(f2::fmi2GetTypesPlatform()), "default");
    assert_eq!(text(f2::fmi2GetVersion()), "2.0");
    assert_eq!(text(f3::fmi3GetVersion()), "3.0");
    assert!(f.still_works(State::StepMode));
}
