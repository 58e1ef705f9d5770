//! `cargo build-fmu [-- --no-demo]`: builds the AeroelasticWing cdylib in release mode, lays out
//! and zips the FMI 2.0 co-simulation FMU reproducibly, writes `modelDescription/FMI2.xml`,
//! checks the archive and its binary, and runs a short demonstration through the packaged
//! binary's C API.

mod archive;
mod demo;

use aeroelastic_wing::description::{self, MODEL_IDENTIFIER};
use std::error::Error;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Libraries the FMU's binary may need: the C runtime, which every Linux master has.
const ALLOWED_LIBRARIES: [&str; 7] = [
    "linux-vdso",
    "libc.so",
    "libm.so",
    "libgcc_s.so",
    "libpthread.so",
    "libdl.so",
    "ld-linux",
];

fn main() -> Result<(), Box<dyn Error>> {
    let demo = !std::env::args().any(|a| a == "--no-demo");
    let root = workspace_root();
    let target = target_dir(&root);
    let binary = build_library(&root, &target)?;
    check_dependencies(&binary)?;
    let xml = description::model_description_fmi2();
    std::fs::write(root.join("modelDescription/FMI2.xml"), &xml)?;
    let entries = archive::fmi2_entries(&xml, &std::fs::read(&binary)?);
    let bytes = archive::zip(&entries)?;
    let fmu = target
        .join("fmu/2.0")
        .join(format!("{MODEL_IDENTIFIER}.fmu"));
    std::fs::create_dir_all(fmu.parent().expect("a directory"))?;
    std::fs::write(&fmu, &bytes)?;
    archive::check(&fmu, &entries)?;
    println!("FMU: {}", fmu.display());
    if demo {
        demo::run(&fmu, &target.join("fmu/2.0/demo"))?;
    }
    Ok(())
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("build-fmu lives in the workspace root")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from)
}

/// `cargo build --release --lib -p aeroelastic-wing`, and the path of the shared library.
fn build_library(root: &Path, target: &Path) -> Result<PathBuf, Box<dyn Error>> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "aeroelastic-wing"])
        .status()?;
    if !status.success() {
        return Err(format!("cargo build of the FMU binary failed: {status}").into());
    }
    let binary = target.join("release/libaeroelastic_wing.so");
    if !binary.is_file() {
        return Err(format!("the build did not produce {}", binary.display()).into());
    }
    Ok(binary)
}

/// Fails if `ldd` lists a library beyond the C runtime: the FMU must load on any Linux.
fn check_dependencies(binary: &Path) -> Result<(), Box<dyn Error>> {
    let out = Command::new("ldd").arg(binary).output()?;
    if !out.status.success() {
        return Err(format!("ldd {} failed", binary.display()).into());
    }
    let listing = String::from_utf8_lossy(&out.stdout);
    let foreign: Vec<&str> = listing
        .lines()
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .filter(|line| !ALLOWED_LIBRARIES.iter().any(|lib| line.contains(lib)))
        .collect();
    if foreign.is_empty() {
        Ok(())
    } else {
        Err(format!("the FMU binary needs more than the C runtime: {foreign:?}").into())
    }
}
