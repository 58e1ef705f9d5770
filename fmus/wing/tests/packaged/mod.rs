//! Helpers shared by the integration tests that load the packaged FMUs.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The wing's state and load outputs in the FMU's order, written out here rather than read
/// from the table the FMU is built from, for the tests that compare runs output by output.
pub const STATE_AND_LOAD_OUTPUTS: [&str; 8] = [
    "y",
    "alpha",
    "y_dot",
    "alpha_dot",
    "y_ddot",
    "alpha_ddot",
    "lift",
    "moment",
];

/// The packaged FMI 2.0 FMU, target/fmu/2.0/AeroelasticWing.fmu (see [`packaged_model`]).
pub fn packaged_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| packaged_model("AeroelasticWing", "2.0"))
}

/// The packaged FMI 3.0 FMU, target/fmu/3.0/AeroelasticWing.fmu (see [`packaged_model`]).
pub fn packaged_fmu3() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| packaged_model("AeroelasticWing", "3.0"))
}

/// The workspace root.
pub fn workspace_root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The FMU of `model` (its model identifier) for FMI `version`, after the packaging has run
/// once per test binary (`cargo run --release -p build-fmu`). The other FMU crates' tests
/// include this file too.
///
/// The packager is incremental: when nothing changed it only re-zips the same bytes, so the
/// tests always see an FMU built from the current sources, never a stale one.
pub fn packaged_model(model: &str, version: &str) -> PathBuf {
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
    // Where the packager writes: CARGO_TARGET_DIR (from the root it runs in), else target/.
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or(root.join("target"), |t| root.join(t));
    let fmu = target.join(format!("fmu/{version}/{model}.fmu"));
    assert!(
        fmu.is_file(),
        "{} is missing; run `cargo build-fmu`",
        fmu.display()
    );
    fmu
}
