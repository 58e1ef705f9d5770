//! Compiles the C-variadic test logger (`../support/fmi2_logger.c`) that the shared master
//! helper (`fmus/wing/tests/master2`) links, as the FMU crate's build script does for its tests.

fn main() {
    println!("cargo:rerun-if-changed=../support/fmi2_logger.c");
    cc::Build::new()
        .file("../support/fmi2_logger.c")
        .warnings(true)
        .cargo_metadata(false)
        .compile("fmi2_logger");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    println!("cargo:rustc-link-search=native={out}");
}
