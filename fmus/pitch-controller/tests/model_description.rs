//! The committed modelDescription/PitchController/ files are the ones the variable table produces.

use fmi_tandem::description::files;

#[test]
fn committed_model_description_is_not_stale() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/PitchController"
    );
    for (name, text) in files::<pitch_controller_fmu::PitchControllerFmu>() {
        let path = format!("{dir}/{name}");
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == text,
            "{path} is stale: run `cargo build-fmu` and commit the file"
        );
    }
}

#[test]
fn released_value_references_never_move() {
    let released =
        include_str!("../../../modelDescription/PitchController/released-value-references.txt");
    if let Err(problems) =
        fmi_tandem::released::check::<pitch_controller_fmu::PitchControllerFmu>(released)
    {
        panic!("{problems}");
    }
}
