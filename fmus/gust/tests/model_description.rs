//! The committed modelDescription/Gust/ files are the ones the variable table produces, and no
//! released value reference has moved.

use gust_fmu::GustFmu;

#[test]
fn committed_model_description_is_not_stale() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../modelDescription/Gust");
    let stale = fmi_tandem::description::stale_files::<GustFmu>(dir.as_ref());
    assert!(
        stale.is_empty(),
        "{stale:?}: stale, run `cargo build-fmu` and commit them"
    );
}

#[test]
fn released_value_references_never_move() {
    let released = include_str!("../../../modelDescription/Gust/released-value-references.txt");
    if let Err(problems) = fmi_tandem::released::check::<GustFmu>(released) {
        panic!("{problems}");
    }
}
