//! The packaged PitchController FMUs, built once per test binary by the packager (as the
//! wing's tests do: `cargo run --release -p build-fmu -- --no-demo`, which is incremental).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The workspace root.
pub fn workspace_root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The packaged FMU of FMI `version` ("2.0" or "3.0"), built from the current sources.
pub fn packaged_fmu(version: &str) -> PathBuf {
    static BUILT: OnceLock<()> = OnceLock::new();
    let root = workspace_root();
    BUILT.get_or_init(|| {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(root)
            .args([
                "run",
                "--release",
                "-q",
                "-p",
                "build-fmu",
                "--",
                "--no-demo",
            ])
            .status()
            .expect("cargo runs");
        assert!(
            status.success(),
            "building the FMUs failed ({status}); run `cargo build-fmu` to see why"
        );
    });
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or(root.join("target"), |t| root.join(t));
    let fmu = target.join(format!("fmu/{version}/PitchController.fmu"));
    assert!(
        fmu.is_file(),
        "{} is missing; run `cargo build-fmu`",
        fmu.display()
    );
    fmu
}
