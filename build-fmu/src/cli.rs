//! The packager's command line: `cargo build-fmu [OPTIONS]`.

use crate::platforms::{Platform, PLATFORMS};
use std::path::PathBuf;

/// What the command line asks for.
#[derive(Debug, PartialEq, Eq)]
pub struct Options {
    /// The platforms to build for, in the order of [`PLATFORMS`], the host's alone by default.
    pub platforms: Vec<&'static Platform>,
    /// Whether to run the demonstration of the wing (only when the host's binary is built).
    pub demo: bool,
    /// The folder of a release (every platform, checksums, manifest), if one is asked for.
    pub release: Option<PathBuf>,
    /// Whether the binaries must run on every machine of their platform, as any build that
    /// names its platforms makes them: Linux's linked against the oldest glibc of
    /// [`Platform::minimum_glibc`] and refused if they need a newer one. The default build,
    /// the host's alone for development, links against this machine's glibc without zig.
    pub portable: bool,
}

/// What the command line leads to: a build, or a text to print and leave.
#[derive(Debug, PartialEq, Eq)]
pub enum Command {
    /// Build with these options.
    Build(Options),
    /// Print this (the help) and exit successfully.
    Print(String),
}

/// The help text.
#[must_use]
pub fn help() -> String {
    let mut text = String::from(
        "cargo build-fmu: builds every FMU of the workspace as FMI 2.0 and FMI 3.0 archives under
target/fmu/<FMI version>/, writes their modelDescription files under modelDescription/<model>/,
checks the archives and every binary in them, and runs a short demonstration of the wing.

USAGE:
    cargo build-fmu [OPTIONS]

OPTIONS:
    --all-platforms        build the binaries of every platform below into each archive
    --platform <TUPLE>     build for this platform (repeatable); the host's alone by default
    --release <DIR>        build every platform and write a release into DIR: each FMU for
                           each FMI version, SHA256SUMS and manifest.json
    --no-demo              skip the demonstration run
    -h, --help             print this help

PLATFORMS (FMI 3.0 tuple, Rust target):
",
    );
    for p in &PLATFORMS {
        text.push_str(&format!("    {:<20} {}\n", p.tuple, p.rust_target));
    }
    text.push_str(
        "
Without options the host's binaries are built for this machine alone (on Linux, for its own
glibc). Naming platforms (--platform, --all-platforms, --release) builds each for every machine
of it: Linux through cargo-zigbuild against glibc 2.17, which the packager checks. Any platform
but the host's default build needs its toolchains: scripts/install-toolchains.sh.
",
    );
    text
}

/// Parses the arguments after the program's name.
pub fn parse<I: IntoIterator<Item = String>>(args: I) -> Result<Command, String> {
    let mut args = args.into_iter();
    let mut chosen: Vec<&'static Platform> = Vec::new();
    let mut all = false;
    let mut demo = true;
    let mut release = None;
    while let Some(arg) = args.next() {
        let (name, inline) = match arg.split_once('=') {
            Some((name, value)) if name.starts_with("--") => {
                (name.to_owned(), Some(value.to_owned()))
            }
            _ => (arg.clone(), None),
        };
        let mut value = |what: &str| -> Result<String, String> {
            inline
                .clone()
                .or_else(|| args.next())
                .ok_or_else(|| format!("{name} needs a value: {what}"))
        };
        match name.as_str() {
            "-h" | "--help" => return Ok(Command::Print(help())),
            "--all-platforms" => all = true,
            "--no-demo" => demo = false,
            "--platform" => {
                let tuple = value("a platform tuple such as aarch64-linux")?;
                let platform = Platform::by_tuple(&tuple).ok_or_else(|| {
                    let known: Vec<&str> = PLATFORMS.iter().map(|p| p.tuple).collect();
                    format!(
                        "unknown platform '{tuple}'; the platforms are {}",
                        known.join(", ")
                    )
                })?;
                chosen.push(platform);
            }
            "--release" => release = Some(PathBuf::from(value("a folder")?)),
            // `cargo build-fmu -- --no-demo` once was the way to pass options.
            "--" => {}
            _ => {
                return Err(format!(
                    "unknown option '{arg}'\n\nrun `cargo build-fmu --help` for the options"
                ))
            }
        }
    }
    if release.is_some() && !chosen.is_empty() {
        return Err("--release builds every platform; it takes no --platform".into());
    }
    let portable = all || release.is_some() || !chosen.is_empty();
    let platforms: Vec<&'static Platform> = if all || release.is_some() {
        PLATFORMS.iter().collect()
    } else if chosen.is_empty() {
        vec![Platform::host().ok_or(
            "this machine is none of the platforms; name one with --platform (see --help)",
        )?]
    } else {
        PLATFORMS.iter().filter(|p| chosen.contains(p)).collect()
    };
    Ok(Command::Build(Options {
        platforms,
        demo,
        release,
        portable,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_words(words: &str) -> Result<Command, String> {
        parse(words.split_whitespace().map(str::to_owned))
    }

    fn tuples(words: &str) -> Vec<&'static str> {
        match parse_words(words).unwrap() {
            Command::Build(options) => options.platforms.iter().map(|p| p.tuple).collect(),
            Command::Print(_) => panic!("{words}: a build was expected"),
        }
    }

    #[test]
    fn the_host_alone_by_default() {
        assert_eq!(tuples(""), [Platform::host().unwrap().tuple]);
        assert_eq!(
            parse_words("--no-demo").unwrap(),
            Command::Build(Options {
                platforms: vec![Platform::host().unwrap()],
                demo: false,
                release: None,
                portable: false,
            })
        );
        // The old way of passing options still works.
        assert_eq!(parse_words("-- --no-demo"), parse_words("--no-demo"));
    }

    #[test]
    fn all_platforms_and_chosen_ones_in_the_table_order() {
        assert_eq!(
            tuples("--all-platforms"),
            [
                "x86_64-windows",
                "x86_64-linux",
                "aarch64-linux",
                "x86_64-darwin",
                "aarch64-darwin"
            ]
        );
        assert_eq!(
            tuples("--platform aarch64-darwin --platform=x86_64-windows --platform aarch64-darwin"),
            ["x86_64-windows", "aarch64-darwin"]
        );
    }

    #[test]
    fn only_the_default_host_build_is_for_this_machine_alone() {
        let portable = |words: &str| match parse_words(words).unwrap() {
            Command::Build(options) => options.portable,
            Command::Print(_) => panic!("{words}: a build was expected"),
        };
        assert!(!portable(""));
        assert!(!portable("--no-demo"));
        // The host's platform named is the host's binary for every machine of it.
        let host = Platform::host().unwrap().tuple;
        assert!(portable(&format!("--platform {host}")));
        assert!(portable("--all-platforms"));
        assert!(portable("--release dist"));
    }

    #[test]
    fn a_release_builds_everything_into_its_folder() {
        match parse_words("--release dist").unwrap() {
            Command::Build(options) => {
                assert_eq!(options.platforms.len(), PLATFORMS.len());
                assert_eq!(options.release, Some(PathBuf::from("dist")));
            }
            Command::Print(_) => panic!("a build was expected"),
        }
        assert!(parse_words("--release dist --platform x86_64-linux").is_err());
        assert!(parse_words("--release")
            .unwrap_err()
            .contains("needs a value"));
    }

    #[test]
    fn unknown_options_and_platforms_are_errors() {
        let err = parse_words("--all-platform").unwrap_err();
        assert!(err.contains("unknown option '--all-platform'"), "{err}");
        let err = parse_words("--platform win64").unwrap_err();
        assert!(
            err.contains("unknown platform 'win64'") && err.contains("x86_64-windows"),
            "{err}"
        );
        assert!(
            parse_words("x86_64-linux").is_err(),
            "a bare word is no option"
        );
    }

    #[test]
    fn help_names_every_option_and_platform() {
        let Command::Print(text) = parse_words("--help").unwrap() else {
            panic!("--help prints")
        };
        for word in [
            "--all-platforms",
            "--platform",
            "--release",
            "--no-demo",
            "--help",
        ] {
            assert!(text.contains(word), "{word}");
        }
        for p in &PLATFORMS {
            assert!(
                text.contains(p.tuple) && text.contains(p.rust_target),
                "{}",
                p.tuple
            );
        }
        assert_eq!(parse_words("-h").unwrap(), Command::Print(text));
    }
}
