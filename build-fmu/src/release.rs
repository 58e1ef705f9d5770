//! A release: every FMU for each FMI version in one folder, named
//! `<model>-<version>-fmi<2|3>.fmu`, with `SHA256SUMS` (the format `sha256sum -c` reads) and
//! `manifest.json` (per FMU its FMI version, platforms, crate versions, the git commit and the
//! compiler it came from).
//!
//! Beside them, for FMI 2.0 only, `<model>-<version>-fmi2-aarch64-linux.fmu`: fmpy, FMI Library
//! and rust-fmi open `linux64` for FMI 2.0 on aarch64 Linux too, where the main archive has the
//! x86-64 binary, as FMI 2.0 defines the folder. This one has the aarch64 binary there.

use crate::archive::{self, Entry};
use crate::fmus::Fmu;
use crate::platforms::Platform;
use serde_json::{json, Value};
use sha2::{Digest, Sha256};
use std::error::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Writes the release of `written` (each FMU with its archives, FMI 2.0 then 3.0) into `dir`.
pub fn write(
    dir: &Path,
    root: &Path,
    written: &[(&Fmu, Vec<PathBuf>)],
    platforms: &[&Platform],
) -> Result<(), Box<dyn Error>> {
    let versions = crate_versions(root)?;
    let version_of = |package: &str| -> Result<String, Box<dyn Error>> {
        versions
            .iter()
            .find(|(name, _)| name == package)
            .map(|(_, v)| v.clone())
            .ok_or_else(|| format!("cargo metadata does not list {package}").into())
    };
    std::fs::create_dir_all(dir)?;
    let mut sums = String::new();
    let mut fmus = Vec::new();
    for (fmu, archives) in written {
        let version = version_of(fmu.package)?;
        for (archive, fmi) in archives.iter().zip(["2.0", "3.0"]) {
            let name = file_name(fmu.identifier, &version, fmi);
            let bytes = std::fs::read(archive)?;
            std::fs::write(dir.join(&name), &bytes)?;
            let digest = hex(&Sha256::digest(&bytes));
            writeln!(sums, "{digest}  {name}")?;
            let tuples: Vec<&str> = platforms.iter().map(|p| p.tuple).collect();
            fmus.push(entry(
                &name,
                fmu,
                fmi,
                &tuples,
                &version,
                &digest,
                bytes.len(),
            ));
            if fmi == "2.0" && tuples.contains(&"aarch64-linux") {
                let name = format!("{}-aarch64-linux.fmu", name.trim_end_matches(".fmu"));
                let bytes = archive::zip(&aarch64_linux_variant(&bytes, fmu.identifier)?)?;
                std::fs::write(dir.join(&name), &bytes)?;
                let digest = hex(&Sha256::digest(&bytes));
                writeln!(sums, "{digest}  {name}")?;
                let only = ["aarch64-linux"];
                fmus.push(entry(
                    &name,
                    fmu,
                    fmi,
                    &only,
                    &version,
                    &digest,
                    bytes.len(),
                ));
            }
        }
    }
    let manifest = json!({
        "fmus": fmus,
        "crates": versions.iter().map(|(n, v)| json!({ "name": n, "version": v })).collect::<Vec<Value>>(),
        "gitCommit": git_commit(root),
        "rustc": command_line_output(root, "rustc", &["--version"]),
    });
    std::fs::write(dir.join("SHA256SUMS"), &sums)?;
    std::fs::write(
        dir.join("manifest.json"),
        serde_json::to_string_pretty(&manifest)? + "\n",
    )?;
    println!(
        "release: {} ({} FMUs, SHA256SUMS, manifest.json)",
        dir.display(),
        fmus.len()
    );
    Ok(())
}

/// The manifest's entry of one archive.
fn entry(
    name: &str,
    fmu: &Fmu,
    fmi: &str,
    platforms: &[&str],
    version: &str,
    digest: &str,
    bytes: usize,
) -> Value {
    json!({
        "file": name,
        "model": fmu.identifier,
        "fmiVersion": fmi,
        "platforms": platforms,
        "crate": { "name": fmu.package, "version": version },
        "sha256": digest,
        "bytes": bytes,
    })
}

/// The entries of an FMI 2.0 archive for aarch64 Linux alone: its binary both in
/// `aarch64-linux` and in `linux64`, the modelDescription, documentation and resources
/// unchanged.
fn aarch64_linux_variant(fmi2: &[u8], identifier: &str) -> Result<Vec<Entry>, Box<dyn Error>> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(fmi2))?;
    let prefix = format!("{}/", archive::RESOURCES);
    let names: Vec<String> = zip.file_names().map(str::to_owned).collect();
    let mut resources = Vec::new();
    for name in names.iter().filter(|n| n.starts_with(&prefix)) {
        let mut bytes = Vec::new();
        std::io::copy(&mut zip.by_name(name)?, &mut bytes)?;
        resources.push((name[prefix.len()..].to_owned(), bytes));
    }
    let mut read = |path: &str| -> Result<Vec<u8>, Box<dyn Error>> {
        let mut bytes = Vec::new();
        std::io::copy(&mut zip.by_name(path)?, &mut bytes)?;
        Ok(bytes)
    };
    let file = format!("{identifier}.so");
    let binary = read(&format!("binaries/aarch64-linux/{file}"))?;
    let xml = String::from_utf8(read("modelDescription.xml")?)?;
    let html = String::from_utf8(read("documentation/index.html")?)?;
    let binaries = vec![
        ("aarch64-linux", file.clone(), binary.clone()),
        ("linux64", file, binary),
    ];
    Ok(archive::entries(&xml, binaries, &html, &resources))
}

/// `<model>-<crate version>-fmi<major>.fmu`.
fn file_name(identifier: &str, version: &str, fmi: &str) -> String {
    let major = fmi.split('.').next().unwrap_or(fmi);
    format!("{identifier}-{version}-fmi{major}.fmu")
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// (name, version) of every package of the workspace.
fn crate_versions(root: &Path) -> Result<Vec<(String, String)>, Box<dyn Error>> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .current_dir(root)
        .args(["metadata", "--no-deps", "--format-version", "1"])
        .output()?;
    if !out.status.success() {
        return Err("cargo metadata failed".into());
    }
    let metadata: Value = serde_json::from_slice(&out.stdout)?;
    let mut versions: Vec<(String, String)> = metadata["packages"]
        .as_array()
        .ok_or("cargo metadata lists no packages")?
        .iter()
        .filter_map(|p| {
            Some((
                p["name"].as_str()?.to_owned(),
                p["version"].as_str()?.to_owned(),
            ))
        })
        .collect();
    versions.sort();
    Ok(versions)
}

/// The commit checked out, with "-dirty" if the work tree has changes, or null outside git.
fn git_commit(root: &Path) -> Value {
    let Some(commit) = command_line_output(root, "git", &["rev-parse", "HEAD"]) else {
        return Value::Null;
    };
    let dirty = command_line_output(
        root,
        "git",
        &["status", "--porcelain", "--untracked-files=no"],
    )
    .is_some_and(|s| !s.is_empty());
    Value::String(if dirty {
        format!("{commit}-dirty")
    } else {
        commit
    })
}

fn command_line_output(root: &Path, program: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(program)
        .current_dir(root)
        .args(args)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_carry_model_version_and_fmi_major() {
        assert_eq!(
            file_name("AeroelasticWing", "0.1.0", "2.0"),
            "AeroelasticWing-0.1.0-fmi2.fmu"
        );
        assert_eq!(
            file_name("WindTunnel", "1.2.3", "3.0"),
            "WindTunnel-1.2.3-fmi3.fmu"
        );
    }

    #[test]
    fn the_aarch64_linux_variant_puts_its_binary_in_linux64() {
        let binaries = vec![
            ("aarch64-linux", "W.so".to_owned(), b"arm".to_vec()),
            ("linux64", "W.so".to_owned(), b"intel".to_vec()),
            ("win64", "W.dll".to_owned(), b"windows".to_vec()),
        ];
        let resources = [("table.csv".to_owned(), b"1, 2".to_vec())];
        let full =
            archive::zip(&archive::entries("<xml/>", binaries, "<html/>", &resources)).unwrap();
        let variant = aarch64_linux_variant(&full, "W").unwrap();
        assert_eq!(
            variant,
            [
                ("binaries/aarch64-linux/W.so".to_owned(), b"arm".to_vec()),
                ("binaries/linux64/W.so".to_owned(), b"arm".to_vec()),
                ("documentation/index.html".to_owned(), b"<html/>".to_vec()),
                ("modelDescription.xml".to_owned(), b"<xml/>".to_vec()),
                ("resources/table.csv".to_owned(), b"1, 2".to_vec()),
            ]
        );
    }

    #[test]
    fn checksums_are_sha256_in_lower_case_hex() {
        // FIPS 180-2, appendix B.1: SHA-256 of "abc".
        assert_eq!(
            hex(&Sha256::digest(b"abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
