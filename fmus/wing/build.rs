//! Compiles the C-variadic test logger (`../../support/fmi2_logger.c`) into a static library that
//! only the integration tests link (with `#[link]`): no `rustc-link-lib` is printed, so the
//! FMU's cdylib neither links nor exports it. It also names the macOS dylib by its place in the
//! FMU (`@rpath/AeroelasticWing.dylib`): without it the linker records the path the dylib was
//! linked at on the build machine as its install name.

fn main() {
    println!("cargo:rerun-if-changed=../../support/fmi2_logger.c");
    cc::Build::new()
        .file("../../support/fmi2_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .cargo_metadata(false)
        .compile("fmi2_logger");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    println!("cargo:rustc-link-search=native={out}");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("macos") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/AeroelasticWing.dylib");
    }
}
