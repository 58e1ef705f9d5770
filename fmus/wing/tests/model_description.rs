//! The committed modelDescription/AeroelasticWing/ files (FMI2.xml, FMI3.xml, index.html) are the
//! ones the variable table produces.

use aeroelastic_wing_fmu::WingFmu;

#[test]
fn committed_model_description_is_not_stale() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/AeroelasticWing"
    );
    let stale = fmi_tandem::description::stale_files::<WingFmu>(dir.as_ref());
    assert!(
        stale.is_empty(),
        "{stale:?}: stale, run `cargo build-fmu` and commit them"
    );
}

/// The README's variable table is written for people, but it may not drift from the FMU: every
/// variable has a row with its causality and unit, and there are no rows for variables that do
/// not exist.
#[test]
fn readme_lists_every_variable_with_its_causality_and_unit() {
    use aeroelastic_wing_fmu::variables::VARIABLES;
    use fmi_tandem::variables::Kind;
    let readme = include_str!("../../../README.md");
    let section = readme
        .split("\n## ")
        .find(|s| s.starts_with("Variables"))
        .expect("README.md has a Variables section");
    let rows: Vec<Vec<&str>> = section
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| l.trim_matches('|').split('|').map(str::trim).collect())
        .collect();
    for v in &VARIABLES {
        let row = rows
            .iter()
            .find(|r| r[0] == format!("`{}`", v.name))
            .unwrap_or_else(|| panic!("README.md has no row for {}", v.name));
        let unit = match v.kind {
            Kind::Enumeration(_) => "enum",
            Kind::Boolean => "Boolean",
            Kind::Real => v.unit.unwrap_or("1"),
            Kind::String => "String",
        };
        assert_eq!(
            row[1],
            v.causality.as_str(),
            "causality of {} in README.md",
            v.name
        );
        assert_eq!(row[2], unit, "unit of {} in README.md", v.name);
    }
    assert_eq!(
        rows.len(),
        VARIABLES.len(),
        "README.md lists variables the FMU does not have"
    );
}

#[test]
fn released_value_references_never_move() {
    let released =
        include_str!("../../../modelDescription/AeroelasticWing/released-value-references.txt");
    if let Err(problems) = fmi_tandem::released::check::<WingFmu>(released) {
        panic!("{problems}");
    }
}
