//! `cargo build-fmu [-- --no-demo]`: builds every FMU crate of the workspace in release mode,
//! writes their modelDescription files under `modelDescription/<model>/`, lays out and zips
//! each FMU reproducibly for FMI 2.0 and FMI 3.0 (one binary exports both APIs), checks the
//! archives and their binaries, and runs a short demonstration of the wing through its packaged
//! FMI 2.0 binary's C API.

mod archive;
mod demo;
mod fmus;

use fmus::{Fmu, FMUS};
use std::error::Error;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Libraries an FMU's binary may need: the C runtime, which every Linux master has.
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
    build(&root, FMUS)?;
    for fmu in FMUS {
        let paths = package(fmu, &root, &target)?;
        if demo && fmu.demonstrate {
            demo::run(&paths[0], &target.join("fmu/2.0/demo"))?;
        }
    }
    Ok(())
}

/// Packages one FMU whose crate is built: its archives, in the order FMI 2.0, FMI 3.0.
fn package(fmu: &Fmu, root: &Path, target: &Path) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    let binary = target.join(format!("release/lib{}.so", fmu.lib));
    if !binary.is_file() {
        return Err(format!("the build did not produce {}", binary.display()).into());
    }
    check_dependencies(&binary)?;
    let described = root.join("modelDescription").join(fmu.identifier);
    describe(fmu, target, &described)?;
    let binary = std::fs::read(&binary)?;
    let mut written = Vec::new();
    for version in &archive::VERSIONS {
        let xml = std::fs::read_to_string(described.join(version.model_description))?;
        let html = std::fs::read_to_string(described.join("index.html"))?;
        let entries = archive::entries(version, fmu.identifier, &xml, &binary, &html);
        let bytes = archive::zip(&entries)?;
        let path = target
            .join("fmu")
            .join(version.name)
            .join(format!("{}.fmu", fmu.identifier));
        std::fs::create_dir_all(path.parent().expect("a directory"))?;
        std::fs::write(&path, &bytes)?;
        archive::check(&path, &entries)?;
        println!("FMU: {}", path.display());
        written.push(path);
    }
    Ok(written)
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

/// `cargo build --release -p <each FMU crate>`: their shared libraries and describe tools.
fn build(root: &Path, fmus: &[Fmu]) -> Result<(), Box<dyn Error>> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = Command::new(cargo);
    command.current_dir(root).args(["build", "--release"]);
    for fmu in fmus {
        command.args(["-p", fmu.package]);
    }
    let status = command.status()?;
    if !status.success() {
        return Err(format!("cargo build of the FMU crates failed: {status}").into());
    }
    Ok(())
}

/// Runs the FMU crate's describe tool, which writes its modelDescription files into `dir`.
fn describe(fmu: &Fmu, target: &Path, dir: &Path) -> Result<(), Box<dyn Error>> {
    let tool = target.join("release").join(fmu.describe);
    let status = Command::new(&tool).arg(dir).status()?;
    if !status.success() {
        return Err(format!("{} failed: {status}", tool.display()).into());
    }
    Ok(())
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
