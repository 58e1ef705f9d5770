//! `describe DIR`: writes this FMU's modelDescription files and documentation into DIR, for
//! the packager (`cargo build-fmu`).

fn main() -> std::io::Result<()> {
    let dir = std::env::args_os()
        .nth(1)
        .map(std::path::PathBuf::from)
        .ok_or_else(|| std::io::Error::other("usage: describe DIR"))?;
    fmi_tandem::description::write_files::<aeroelastic_wing_fmu::WingFmu>(&dir)
}
