//! Compiles the C-variadic logger (`../support/fmi2_logger.c`) that the demonstration passes
//! to the FMU: Rust cannot define a variadic function, and faking one is undefined behaviour.

fn main() {
    println!("cargo:rerun-if-changed=../support/fmi2_logger.c");
    cc::Build::new()
        .file("../support/fmi2_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .compile("fmi2_logger");
}
