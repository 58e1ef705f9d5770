//! `cargo build-fmu [OPTIONS]` (`--help` lists them): builds every FMU crate of the workspace in
//! release mode for the host or for every platform (`--all-platforms`), writes their
//! modelDescription files under `modelDescription/<model>/`, lays out and zips each FMU
//! reproducibly for FMI 2.0 and FMI 3.0 (each binary exports both APIs), checks the archives
//! and every binary in them, runs a short demonstration of the wing through its packaged FMI
//! 2.0 binary's C API, and with `--release DIR` writes a release.

mod archive;
mod cli;
mod demo;
mod fmus;
mod inspect;
mod platforms;
mod release;
mod universal;

use fmus::{Fmu, FMUS};
use platforms::{Folder, Platform};
use std::collections::BTreeMap;
use std::error::Error;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let options = match cli::parse(std::env::args().skip(1)) {
        Ok(cli::Command::Build(options)) => options,
        Ok(cli::Command::Print(text)) => {
            print!("{text}");
            return ExitCode::SUCCESS;
        }
        Err(message) => {
            eprintln!("error: {message}");
            return ExitCode::from(2);
        }
    };
    match run(&options) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}

fn run(options: &cli::Options) -> Result<(), Box<dyn Error>> {
    let root = workspace_root();
    let target = target_dir(&root);
    let host = Platform::host();
    // The host build also gives the describe tools that write the modelDescription files.
    build(&root, FMUS, None)?;
    let foreign: Vec<&Platform> = options
        .platforms
        .iter()
        .copied()
        .filter(|p| Some(*p) != host)
        .collect();
    let (zig, plain): (Vec<&Platform>, Vec<&Platform>) =
        foreign.iter().partition(|p| p.needs_zig());
    if !plain.is_empty() {
        build(&root, FMUS, Some(&plain))?;
    }
    // One build per macOS target: each has its own minimum version.
    for platform in zig {
        build(&root, FMUS, Some(&[platform]))?;
    }
    let mut written = Vec::new();
    for fmu in FMUS {
        let paths = package(fmu, &root, &target, &options.platforms)?;
        if options.demo && fmu.demonstrate && host.is_some_and(|h| options.platforms.contains(&h)) {
            demo::run(&paths[0], &target.join("fmu/2.0/demo"))?;
        }
        written.push((fmu, paths));
    }
    if let Some(dir) = &options.release {
        release::write(dir, &root, &written, &options.platforms)?;
    }
    Ok(())
}

/// Where cargo puts a platform's build of the FMU crates.
fn build_dir(target: &Path, platform: &Platform) -> PathBuf {
    if Some(platform) == Platform::host() {
        target.join("release")
    } else {
        target.join(platform.rust_target).join("release")
    }
}

/// Packages one FMU whose crate is built for `platforms`: its archives, in the order FMI 2.0,
/// FMI 3.0.
fn package(
    fmu: &Fmu,
    root: &Path,
    target: &Path,
    platforms: &[&'static Platform],
) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    let exports: Vec<&str> = fmi_tandem::Function::ALL.iter().map(|f| f.name()).collect();
    let mut thin = BTreeMap::new();
    for &platform in platforms {
        let path = build_dir(target, platform).join(platform.cargo_file(fmu.lib));
        let bytes = std::fs::read(&path)
            .map_err(|e| format!("the build did not produce {}: {e}", path.display()))?;
        thin.insert(platform.tuple, bytes);
    }
    let described = root.join("modelDescription").join(fmu.identifier);
    describe(fmu, target, &described)?;
    let resources = archive::resources(&root.join(fmu.dir).join(archive::RESOURCES))?;
    let mut written = Vec::new();
    for version in &archive::VERSIONS {
        let mut binaries = Vec::new();
        for Folder { name, platforms } in (version.folders)(platforms) {
            let slices: Vec<&[u8]> = platforms.iter().map(|p| thin[p.tuple].as_slice()).collect();
            let bytes = match slices.as_slice() {
                [one] => one.to_vec(),
                several => universal::merge(several)?,
            };
            let findings = inspect::check(&bytes, &platforms, &exports)
                .map_err(|e| format!("{} FMI {} {name}: {e}", fmu.identifier, version.name))?;
            println!(
                "  {name:<15} {}; imports {}; {}",
                findings.format,
                findings.imports.join(", "),
                findings.notes.join("; ")
            );
            binaries.push((name, platforms[0].archive_file(fmu.identifier), bytes));
        }
        let xml = std::fs::read_to_string(described.join(version.model_description))?;
        let html = std::fs::read_to_string(described.join("index.html"))?;
        let entries = archive::entries(&xml, binaries, &html, &resources);
        let bytes = archive::zip(&entries)?;
        let path = target
            .join("fmu")
            .join(version.name)
            .join(format!("{}.fmu", fmu.identifier));
        std::fs::create_dir_all(path.parent().expect("a directory"))?;
        std::fs::write(&path, &bytes)?;
        archive::check(&path, &entries)?;
        println!("FMU: {} ({} bytes)", path.display(), bytes.len());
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

/// `cargo build --release -p <each FMU crate>` for the host (their shared libraries and
/// describe tools), or the shared libraries alone for `foreign` platforms: through
/// `cargo zigbuild` for macOS, plain cargo with Debian's cross linkers (`.cargo/config.toml`)
/// for the others.
fn build(root: &Path, fmus: &[Fmu], foreign: Option<&[&Platform]>) -> Result<(), Box<dyn Error>> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = Command::new(cargo);
    command.current_dir(root);
    match foreign {
        None => {
            command.args(["build", "--release"]);
        }
        Some(platforms) => {
            let zig = platforms.iter().any(|p| p.needs_zig());
            command.args([if zig { "zigbuild" } else { "build" }, "--release", "--lib"]);
            if zig {
                prefer_venv(&mut command, root);
            }
            if let [Platform {
                minimum_macos: Some((major, minor)),
                ..
            }] = platforms
            {
                command.env("MACOSX_DEPLOYMENT_TARGET", format!("{major}.{minor}"));
            }
            for p in platforms {
                command.args(["--target", p.rust_target]);
            }
        }
    }
    for fmu in fmus {
        command.args(["-p", fmu.package]);
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        let hint = if foreign.is_some() {
            " (are the cross toolchains installed? scripts/install-toolchains.sh)"
        } else {
            ""
        };
        return Err(format!("cargo build of the FMU crates failed: {status}{hint}").into());
    }
    Ok(())
}

/// Puts the project's venv first on the PATH, where scripts/install-toolchains.sh installs the
/// zig toolchain (PyPI's `ziglang`) that cargo-zigbuild runs as `python3 -m ziglang`.
fn prefer_venv(command: &mut Command, root: &Path) {
    let venv = root.join(".venv").join("bin");
    if venv.is_dir() {
        let path = std::env::var_os("PATH").unwrap_or_default();
        let paths = std::iter::once(venv).chain(std::env::split_paths(&path));
        if let Ok(joined) = std::env::join_paths(paths) {
            command.env("PATH", joined);
        }
    }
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
