//! The committed modelDescription/FMI2.xml is the one the variable table produces.

use aeroelastic_wing::description::model_description_fmi2;

#[test]
fn committed_model_description_is_not_stale() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/FMI2.xml");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == model_description_fmi2(),
        "{path} is stale: run `cargo build-fmu` and commit the file"
    );
}
