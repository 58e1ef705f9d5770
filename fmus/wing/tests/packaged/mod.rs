//! Helpers shared by the integration tests that load the packaged FMU.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The packaged FMU, (re)built once per test binary by `cargo run --release -p build-fmu`.
///
/// The packager is incremental: when nothing changed it only re-zips the same bytes, so the
/// tests always see an FMU built from the current sources, never a stale one.
pub fn packaged_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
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
            "building the FMU failed ({status}); run `cargo build-fmu` to see why"
        );
        let fmu = root.join("target/fmu/2.0/AeroelasticWing.fmu");
        assert!(
            fmu.is_file(),
            "{} is missing; run `cargo build-fmu`",
            fmu.display()
        );
        fmu
    })
}
