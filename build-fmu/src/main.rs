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
    let targeted: Vec<&Platform> = options
        .platforms
        .iter()
        .copied()
        .filter(|p| built_for_target(p, options.portable))
        .collect();
    // The describe tools that write the modelDescription files come with the host's binaries:
    // from the host's own build, unless the host is built for its target.
    let host_targeted = host.filter(|h| targeted.contains(h));
    if host_targeted.is_none() {
        build(&root, FMUS, &[], true)?;
    }
    let (zig, plain): (Vec<&Platform>, Vec<&Platform>) =
        targeted.iter().partition(|p| p.needs_zig());
    if !plain.is_empty() {
        build(&root, FMUS, &plain, false)?;
    }
    // One build per zig target: each has its own minimum macOS or glibc.
    for platform in zig {
        build(&root, FMUS, &[platform], Some(platform) == host_targeted)?;
    }
    let tools = host_targeted.map_or(target.join("release"), |h| {
        build_dir(&target, h, options.portable)
    });
    let mut written = Vec::new();
    for fmu in FMUS {
        let paths = package(fmu, &root, &target, &tools, options)?;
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

/// Whether `platform` is built with `--target` (into `target/<triple>/release`) rather than by
/// the host's own build: every platform but the host, and in a portable build the host too if
/// it is Linux, where the host's own linker would take this machine's glibc.
fn built_for_target(platform: &Platform, portable: bool) -> bool {
    Some(platform) != Platform::host() || (portable && platform.minimum_glibc.is_some())
}

/// Where cargo puts a platform's build of the FMU crates.
fn build_dir(target: &Path, platform: &Platform, portable: bool) -> PathBuf {
    if built_for_target(platform, portable) {
        target.join(platform.rust_target).join("release")
    } else {
        target.join("release")
    }
}

/// Packages one FMU whose crate is built for the options' platforms, with the describe tools
/// in `tools`: its archives, in the order FMI 2.0, FMI 3.0.
fn package(
    fmu: &Fmu,
    root: &Path,
    target: &Path,
    tools: &Path,
    options: &cli::Options,
) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    let platforms = &options.platforms;
    let exports: Vec<&str> = fmi_tandem::Function::ALL.iter().map(|f| f.name()).collect();
    let mut thin = BTreeMap::new();
    for &platform in platforms {
        let path = build_dir(target, platform, options.portable).join(platform.cargo_file(fmu.lib));
        let bytes = std::fs::read(&path)
            .map_err(|e| format!("the build did not produce {}: {e}", path.display()))?;
        thin.insert(platform.tuple, bytes);
    }
    let described = root.join("modelDescription").join(fmu.identifier);
    describe(fmu, tools, &described)?;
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
            let findings = inspect::check(&bytes, &platforms, &exports, options.portable)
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

/// Runs [`cargo_build`] and says what may be missing if it fails.
fn build(
    root: &Path,
    fmus: &[Fmu],
    platforms: &[&Platform],
    tools: bool,
) -> Result<(), Box<dyn Error>> {
    let status = cargo_build(root, fmus, platforms, tools)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        let hint = if platforms.is_empty() {
            ""
        } else {
            " (are the cross toolchains installed? scripts/install-toolchains.sh)"
        };
        return Err(format!("cargo build of the FMU crates failed: {status}{hint}").into());
    }
    Ok(())
}

/// `cargo build --release -p <each FMU crate>`: with no `platforms`, the host's own build in
/// target/release, describe tools included; else for those targets (their shared libraries,
/// and the describe tools if `tools`): through `cargo zigbuild` for macOS and Linux, plain
/// cargo with Debian's cross linkers (`.cargo/config.toml`) for Windows.
fn cargo_build(root: &Path, fmus: &[Fmu], platforms: &[&Platform], tools: bool) -> Command {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = Command::new(cargo);
    command.current_dir(root);
    let zig = platforms.iter().any(|p| p.needs_zig());
    command.args([if zig { "zigbuild" } else { "build" }, "--release"]);
    if !platforms.is_empty() && !tools {
        command.arg("--lib");
    }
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
        let target = if zig {
            p.zig_target()
        } else {
            p.rust_target.to_owned()
        };
        command.args(["--target", &target]);
    }
    for fmu in fmus {
        command.args(["-p", fmu.package]);
        // Without their symbol tables (rustc's -C strip=symbols: the linker's --strip-all for
        // ELF and PE, `rust-objcopy --discard-all` after linking a Mach-O dylib): a master needs
        // only the dynamic exports, which stay. Set here rather than in Cargo.toml's release
        // profile, which the tests' ci profile and the examples share: their panics keep the
        // names in their backtraces, and no other crate is built twice.
        command.args([
            "--config",
            &format!("profile.release.package.{}.strip=\"symbols\"", fmu.package),
        ]);
    }
    command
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

/// Runs the FMU crate's describe tool (in `tools`), which writes its modelDescription files
/// into `dir`.
fn describe(fmu: &Fmu, tools: &Path, dir: &Path) -> Result<(), Box<dyn Error>> {
    let tool = tools.join(fmu.describe);
    let status = Command::new(&tool).arg(dir).status()?;
    if !status.success() {
        return Err(format!("{} failed: {status}", tool.display()).into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::platforms::PLATFORMS;

    fn words(command: &Command) -> Vec<String> {
        std::iter::once(command.get_program())
            .chain(command.get_args())
            .map(|w| w.to_string_lossy().into_owned())
            .collect()
    }

    fn platform(tuple: &str) -> &'static Platform {
        Platform::by_tuple(tuple).unwrap()
    }

    #[test]
    fn linux_is_linked_by_zig_against_glibc_2_17_with_the_tools_only_for_the_host() {
        let root = Path::new("/w");
        let linux = [platform("aarch64-linux")];
        let command = words(&cargo_build(root, &FMUS[..1], &linux, false));
        assert_eq!(
            command[1..7],
            [
                "zigbuild",
                "--release",
                "--lib",
                "--target",
                "aarch64-unknown-linux-gnu.2.17",
                "-p"
            ]
        );
        let host = words(&cargo_build(
            root,
            &FMUS[..1],
            &[platform("x86_64-linux")],
            true,
        ));
        assert!(!host.contains(&"--lib".to_owned()), "{host:?}");
        let windows = words(&cargo_build(
            root,
            &FMUS[..1],
            &[platform("x86_64-windows")],
            false,
        ));
        assert_eq!(
            windows[1..6],
            [
                "build",
                "--release",
                "--lib",
                "--target",
                "x86_64-pc-windows-gnu"
            ]
        );
    }

    #[test]
    fn every_fmu_crate_is_built_without_its_symbol_table() {
        for platforms in [vec![], vec![platform("x86_64-darwin")]] {
            let command = words(&cargo_build(Path::new("/w"), FMUS, &platforms, true));
            for fmu in FMUS {
                let strip = format!("profile.release.package.{}.strip=\"symbols\"", fmu.package);
                let at = command.iter().position(|w| *w == strip);
                assert!(
                    at.is_some_and(|i| command[i - 1] == "--config"),
                    "{command:?}"
                );
            }
        }
    }

    #[test]
    fn the_host_is_built_for_its_target_only_when_portable_and_linux() {
        let host = Platform::host().unwrap();
        assert!(!built_for_target(host, false));
        assert_eq!(built_for_target(host, true), host.minimum_glibc.is_some());
        assert!(PLATFORMS
            .iter()
            .filter(|p| Some(*p) != Platform::host())
            .all(|p| built_for_target(p, false)));
    }
}
