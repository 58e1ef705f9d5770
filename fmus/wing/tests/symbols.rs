//! The exported C symbols: each packaged FMU binary exports every function the headers of both
//! standards name (masters refuse a binary with one missing), and the root library defines
//! none, so that a program linking it exports none and two such libraries never clash.

mod packaged;

use fmi::traits::FmiImport;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The functions `fmi{version}Functions.h` declares (`FMI2_Export fmi2DoStepTYPE fmi2DoStep;`),
/// read from the header of the fmi-sys sources that cargo downloaded for the `fmi` crate.
fn header_functions(version: u32) -> Vec<String> {
    let header = find_header(version);
    let text = std::fs::read_to_string(&header).expect("the header reads");
    let export = format!("FMI{version}_Export");
    text.lines()
        .filter_map(|line| {
            let words: Vec<&str> = line.split_whitespace().collect();
            match words.as_slice() {
                [first, _type, name] if *first == export => Some(name.trim_end_matches(';')),
                _ => None,
            }
        })
        .map(str::to_owned)
        .collect()
}

fn find_header(version: u32) -> PathBuf {
    let cargo_home = std::env::var_os("CARGO_HOME").map_or_else(
        || Path::new(&std::env::var_os("HOME").expect("HOME is set")).join(".cargo"),
        PathBuf::from,
    );
    let registry = cargo_home.join("registry/src");
    let file = format!("fmi-standard{version}/headers/fmi{version}Functions.h");
    let mut found: Vec<PathBuf> = std::fs::read_dir(&registry)
        .unwrap_or_else(|e| panic!("{}: {e}", registry.display()))
        .flatten()
        .flat_map(|index| {
            std::fs::read_dir(index.path())
                .into_iter()
                .flatten()
                .flatten()
        })
        .filter(|package| {
            package
                .file_name()
                .to_string_lossy()
                .starts_with("fmi-sys-")
        })
        .map(|package| package.path().join(&file))
        .filter(|path| path.is_file())
        .collect();
    found.sort();
    found
        .pop()
        .unwrap_or_else(|| panic!("no fmi-sys-*/{file} under {}", registry.display()))
}

/// The names `nm` lists as defined in `binary`: its dynamic symbol table (what a loader sees)
/// or, without `dynamic`, its full symbol table.
fn defined_symbols(binary: &Path, dynamic: bool) -> Vec<String> {
    let mut nm = Command::new("nm");
    if dynamic {
        nm.arg("-D");
    }
    let out = nm
        .arg("--defined-only")
        .arg(binary)
        .output()
        .expect("nm runs (binutils)");
    assert!(out.status.success(), "nm {}: {out:?}", binary.display());
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| line.split_whitespace().nth(2))
        .map(str::to_owned)
        .collect()
}

fn missing(exported: &[String], functions: &[String]) -> Vec<String> {
    functions
        .iter()
        .filter(|f| !exported.contains(f))
        .cloned()
        .collect()
}

#[test]
fn the_headers_are_read_whole() {
    // As many functions as the standards list (FMI 2.0: 44, FMI 3.0: 75), so that a parser
    // that reads too little cannot pass the checks below.
    assert_eq!(header_functions(2).len(), 44, "{:?}", header_functions(2));
    assert_eq!(header_functions(3).len(), 75, "{:?}", header_functions(3));
}

#[test]
fn each_packaged_binary_exports_every_function_of_both_headers() {
    let fmi2 = header_functions(2);
    let fmi3 = header_functions(3);
    let import2: fmi::fmi2::import::Fmi2Import =
        fmi::import::from_path(packaged::packaged_fmu()).expect("the FMI 2.0 FMU opens");
    let import3: fmi::fmi3::import::Fmi3Import =
        fmi::import::from_path(packaged::packaged_fmu3()).expect("the FMI 3.0 FMU opens");
    let binaries = [
        import2
            .archive_path()
            .join("binaries/linux64/AeroelasticWing.so"),
        import3
            .archive_path()
            .join("binaries/x86_64-linux/AeroelasticWing.so"),
    ];
    for binary in &binaries {
        let exported = defined_symbols(binary, true);
        assert_eq!(
            missing(&exported, &fmi2),
            Vec::<String>::new(),
            "{}",
            binary.display()
        );
        assert_eq!(
            missing(&exported, &fmi3),
            Vec::<String>::new(),
            "{}",
            binary.display()
        );
        let fmi_symbols = exported
            .iter()
            .filter(|s| s.starts_with("fmi2") || s.starts_with("fmi3"))
            .count();
        assert_eq!(
            fmi_symbols,
            fmi2.len() + fmi3.len(),
            "no other fmi* symbols"
        );
    }
    let bytes = binaries.map(|b| std::fs::read(b).expect("the binary reads"));
    assert!(bytes[0] == bytes[1], "one binary serves both archives");
}

fn fmi_symbols(symbols: &[String]) -> Vec<&String> {
    symbols
        .iter()
        .filter(|s| s.starts_with("fmi2") || s.starts_with("fmi3"))
        .collect()
}

/// Runs `cargo build` with `args` in the workspace; the target directory.
fn cargo_build(args: &[&str]) -> PathBuf {
    let root = packaged::workspace_root();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "-q"])
        .args(args)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "cargo build {args:?} failed");
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from)
}

/// The cargo profile this test was built with and its folder under the target directory, read
/// from where the test binary is (`<target>/<folder>/deps/symbols-<hash>`): the dev profile's
/// folder is `debug`, every other profile's is its name.
fn own_profile() -> (String, String) {
    let exe = std::env::current_exe().expect("the test binary's path");
    let folder = exe
        .parent()
        .and_then(Path::parent)
        .and_then(Path::file_name)
        .and_then(|name| name.to_str())
        .expect("the test binary is in <target>/<profile>/deps")
        .to_owned();
    let profile = if folder == "debug" {
        "dev".to_owned()
    } else {
        folder.clone()
    };
    (profile, folder)
}

#[test]
fn the_library_defines_no_fmi_symbol() {
    // The object code of the root library, built without LTO (a release rlib holds only LLVM
    // bitcode, which nm cannot read): any `#[no_mangle]` function would be a global symbol of
    // it, as the FMU crate's rlib, checked the same way, shows.
    let target = cargo_build(&[
        "-p",
        "aeroelastic-wing",
        "-p",
        "aeroelastic-wing-fmu",
        "--lib",
    ]);
    let library = defined_symbols(&target.join("debug/libaeroelastic_wing.rlib"), false);
    assert!(library.len() > 100, "nm read the library: {library:?}");
    assert_eq!(fmi_symbols(&library), Vec::<&String>::new());
    let fmu = defined_symbols(&target.join("debug/libaeroelastic_wing_fmu.rlib"), false);
    let (fmi2, fmi3) = (header_functions(2), header_functions(3));
    assert_eq!(
        missing(&fmu, &fmi2),
        Vec::<String>::new(),
        "the check sees them"
    );
    assert_eq!(
        missing(&fmu, &fmi3),
        Vec::<String>::new(),
        "the check sees them"
    );
}

#[test]
fn a_program_linking_the_library_exports_no_fmi_symbol() {
    // Under this test's own profile, whose dependencies `cargo test` has built already (the
    // release profile would build the examples' dev-dependencies again: 4 minutes in CI).
    let (profile, directory) = own_profile();
    let target = cargo_build(&[
        "--profile",
        &profile,
        "-p",
        "aeroelastic-wing",
        "--example",
        "flutter",
    ]);
    let binary = target.join(directory).join("examples/flutter");
    // Neither its dynamic symbol table (empty: an executable exports nothing) nor its full
    // one, which keeps the C-level symbols the program links, as std's rust_eh_personality.
    // (An unused `#[no_mangle]` function of the library would not be linked in at all, which
    // is why the_library_defines_no_fmi_symbol reads the library itself.)
    let symbols = defined_symbols(&binary, false);
    for expected in ["main", "rust_eh_personality"] {
        assert!(
            symbols.iter().any(|s| s == expected),
            "no {expected} in {symbols:?}"
        );
    }
    assert_eq!(fmi_symbols(&symbols), Vec::<&String>::new());
    let dynamic = defined_symbols(&binary, true);
    assert_eq!(fmi_symbols(&dynamic), Vec::<&String>::new());
}
