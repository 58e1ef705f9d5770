//! The platforms an FMU's binaries are built for, and the folders each FMI version puts them in.
//!
//! FMI 3.0 (section 2.5.1.4) names a binary folder by its platform tuple. FMI 2.0 (section 2.3)
//! names `win64`, `linux64` and `darwin64` for 64-bit x86, and asks for the FMI 3.0 tuple on
//! any other platform. The importers do not all follow it (README, "Platforms"): fmpy and FMI
//! Library open `darwin64` for FMI 2.0 on Apple silicon too, so that folder holds a universal
//! x86-64 + arm64 binary.

/// An operating system, as far as its binaries differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Os {
    /// Windows: a PE DLL.
    Windows,
    /// Linux with glibc: an ELF shared object.
    Linux,
    /// macOS: a Mach-O dylib.
    Darwin,
}

/// A processor architecture.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arch {
    /// x86-64 (AMD64).
    X86_64,
    /// 64-bit ARM (arm64 on Apple's platforms).
    Aarch64,
}

/// One platform the FMUs are built for.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 3.0 platform tuple, which is also the option's value (`--platform aarch64-linux`).
    pub tuple: &'static str,
    /// The Rust target triple.
    pub rust_target: &'static str,
    /// Its operating system.
    pub os: Os,
    /// Its architecture.
    pub arch: Arch,
    /// For macOS, the oldest version the binary runs on (`MACOSX_DEPLOYMENT_TARGET`): the
    /// oldest the Rust target supports. Without it zig's linker assumes its own newest.
    pub minimum_macos: Option<(u32, u32)>,
    /// For Linux, the oldest glibc the binary runs on: the one cargo-zigbuild links it against
    /// and the newest whose symbols the packager lets it use. 2.17, as manylinux2014 wheels:
    /// RHEL 7, Ubuntu 14.04 and later. The machine's own linker would take its own glibc's.
    pub minimum_glibc: Option<(u32, u32)>,
}

/// The glibc of [`Platform::minimum_glibc`] for both Linux platforms.
const GLIBC_FLOOR: Option<(u32, u32)> = Some((2, 17));

/// Every platform `--all-platforms` builds, in the order of the README's table.
pub const PLATFORMS: [Platform; 5] = [
    Platform {
        tuple: "x86_64-windows",
        rust_target: "x86_64-pc-windows-gnu",
        os: Os::Windows,
        arch: Arch::X86_64,
        minimum_macos: None,
        minimum_glibc: None,
    },
    Platform {
        tuple: "x86_64-linux",
        rust_target: "x86_64-unknown-linux-gnu",
        os: Os::Linux,
        arch: Arch::X86_64,
        minimum_macos: None,
        minimum_glibc: GLIBC_FLOOR,
    },
    Platform {
        tuple: "aarch64-linux",
        rust_target: "aarch64-unknown-linux-gnu",
        os: Os::Linux,
        arch: Arch::Aarch64,
        minimum_macos: None,
        minimum_glibc: GLIBC_FLOOR,
    },
    Platform {
        tuple: "x86_64-darwin",
        rust_target: "x86_64-apple-darwin",
        os: Os::Darwin,
        arch: Arch::X86_64,
        minimum_macos: Some((10, 12)),
        minimum_glibc: None,
    },
    Platform {
        tuple: "aarch64-darwin",
        rust_target: "aarch64-apple-darwin",
        os: Os::Darwin,
        arch: Arch::Aarch64,
        minimum_macos: Some((11, 0)),
        minimum_glibc: None,
    },
];

impl Platform {
    /// The platform with this FMI 3.0 tuple.
    #[must_use]
    pub fn by_tuple(tuple: &str) -> Option<&'static Platform> {
        PLATFORMS.iter().find(|p| p.tuple == tuple)
    }

    /// The platform this packager runs on, if it is one of [`PLATFORMS`].
    #[must_use]
    pub fn host() -> Option<&'static Platform> {
        let os = match std::env::consts::OS {
            "windows" => Os::Windows,
            "linux" => Os::Linux,
            "macos" => Os::Darwin,
            _ => return None,
        };
        let arch = match std::env::consts::ARCH {
            "x86_64" => Arch::X86_64,
            "aarch64" => Arch::Aarch64,
            _ => return None,
        };
        PLATFORMS.iter().find(|p| p.os == os && p.arch == arch)
    }

    /// The file name of a shared library in the archive: `<model identifier>.<extension>`.
    #[must_use]
    pub fn archive_file(&self, identifier: &str) -> String {
        format!("{identifier}.{}", self.extension())
    }

    /// The file name cargo gives the crate's shared library.
    #[must_use]
    pub fn cargo_file(&self, lib: &str) -> String {
        match self.os {
            Os::Windows => format!("{lib}.dll"),
            Os::Linux | Os::Darwin => format!("lib{lib}.{}", self.extension()),
        }
    }

    /// The shared-library extension of FMI 2.0 section 2.3 and FMI 3.0 section 2.5.1.4.
    #[must_use]
    pub fn extension(&self) -> &'static str {
        match self.os {
            Os::Windows => "dll",
            Os::Linux => "so",
            Os::Darwin => "dylib",
        }
    }

    /// Whether cargo-zigbuild links it rather than plain cargo: macOS, whose SDK zig carries,
    /// and Linux, for the glibc floor, which zig's stubs of every glibc version give.
    #[must_use]
    pub fn needs_zig(&self) -> bool {
        matches!(self.os, Os::Darwin | Os::Linux)
    }

    /// The target cargo-zigbuild is given: the Rust target, with the glibc to link against for
    /// Linux (`x86_64-unknown-linux-gnu.2.17`). cargo builds for the Rust target alone.
    #[must_use]
    pub fn zig_target(&self) -> String {
        match self.minimum_glibc {
            Some((major, minor)) => format!("{}.{major}.{minor}", self.rust_target),
            None => self.rust_target.to_owned(),
        }
    }
}

/// Where one archive puts one binary: its folder under `binaries/` and the platforms whose
/// builds it holds (two for a universal Mach-O binary).
#[derive(Debug, PartialEq, Eq)]
pub struct Folder {
    /// The folder under `binaries/`.
    pub name: &'static str,
    /// The platforms whose binaries go into it, merged into one universal binary if two.
    pub platforms: Vec<&'static Platform>,
}

/// The FMI 3.0 layout of the built platforms: one folder per platform tuple.
#[must_use]
pub fn fmi3_folders(built: &[&'static Platform]) -> Vec<Folder> {
    built
        .iter()
        .map(|p| Folder {
            name: p.tuple,
            platforms: vec![p],
        })
        .collect()
}

/// The FMI 2.0 layout of the built platforms: `win64` and `linux64` for x86-64 Windows and
/// Linux; `darwin64` for every macOS build at once (universal when both are built), since
/// importers open it on Apple silicon too; the FMI 3.0 tuple for the platforms FMI 2.0 names no
/// folder for (aarch64 Linux, Apple silicon), as FMI 2.0.4 section 2.3 asks.
#[must_use]
pub fn fmi2_folders(built: &[&'static Platform]) -> Vec<Folder> {
    let mut folders: Vec<Folder> = built
        .iter()
        .filter_map(|&p| {
            let name = match (p.os, p.arch) {
                (Os::Windows, Arch::X86_64) => "win64",
                (Os::Linux, Arch::X86_64) => "linux64",
                // Only in darwin64, the folder FMI 2.0 names for it.
                (Os::Darwin, Arch::X86_64) => return None,
                _ => p.tuple,
            };
            Some(Folder {
                name,
                platforms: vec![p],
            })
        })
        .collect();
    let mut darwin: Vec<&'static Platform> = built
        .iter()
        .copied()
        .filter(|p| p.os == Os::Darwin)
        .collect();
    // x86-64 first, as lipo orders them.
    darwin.sort_by_key(|p| p.arch != Arch::X86_64);
    if !darwin.is_empty() {
        folders.push(Folder {
            name: "darwin64",
            platforms: darwin,
        });
    }
    folders.sort_by_key(|f| f.name);
    folders
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all() -> Vec<&'static Platform> {
        PLATFORMS.iter().collect()
    }

    fn layout(folders: &[Folder]) -> Vec<(&str, Vec<&str>)> {
        folders
            .iter()
            .map(|f| (f.name, f.platforms.iter().map(|p| p.tuple).collect()))
            .collect()
    }

    #[test]
    fn fmi3_names_each_binary_by_its_tuple() {
        // FMI 3.0 section 2.5.1.4: <arch>-<sys>.
        assert_eq!(
            layout(&fmi3_folders(&all())),
            [
                ("x86_64-windows", vec!["x86_64-windows"]),
                ("x86_64-linux", vec!["x86_64-linux"]),
                ("aarch64-linux", vec!["aarch64-linux"]),
                ("x86_64-darwin", vec!["x86_64-darwin"]),
                ("aarch64-darwin", vec!["aarch64-darwin"]),
            ]
        );
    }

    #[test]
    fn fmi2_uses_its_own_names_and_a_universal_darwin64() {
        assert_eq!(
            layout(&fmi2_folders(&all())),
            [
                ("aarch64-darwin", vec!["aarch64-darwin"]),
                ("aarch64-linux", vec!["aarch64-linux"]),
                ("darwin64", vec!["x86_64-darwin", "aarch64-darwin"]),
                ("linux64", vec!["x86_64-linux"]),
                ("win64", vec!["x86_64-windows"]),
            ]
        );
    }

    #[test]
    fn a_host_build_keeps_the_one_folder_of_each_version() {
        let linux = Platform::by_tuple("x86_64-linux").unwrap();
        assert_eq!(
            layout(&fmi2_folders(&[linux])),
            [("linux64", vec!["x86_64-linux"])]
        );
        assert_eq!(
            layout(&fmi3_folders(&[linux])),
            [("x86_64-linux", vec!["x86_64-linux"])]
        );
    }

    #[test]
    fn the_universal_binary_puts_x86_64_first_whatever_the_order_asked() {
        let arm = Platform::by_tuple("aarch64-darwin").unwrap();
        let intel = Platform::by_tuple("x86_64-darwin").unwrap();
        assert_eq!(
            layout(&fmi2_folders(&[arm, intel])),
            [
                ("aarch64-darwin", vec!["aarch64-darwin"]),
                ("darwin64", vec!["x86_64-darwin", "aarch64-darwin"])
            ]
        );
    }

    #[test]
    fn a_single_mac_build_still_fills_darwin64() {
        let arm = Platform::by_tuple("aarch64-darwin").unwrap();
        assert_eq!(
            layout(&fmi2_folders(&[arm])),
            [
                ("aarch64-darwin", vec!["aarch64-darwin"]),
                ("darwin64", vec!["aarch64-darwin"])
            ]
        );
        let intel = Platform::by_tuple("x86_64-darwin").unwrap();
        assert_eq!(
            layout(&fmi2_folders(&[intel])),
            [("darwin64", vec!["x86_64-darwin"])]
        );
    }

    #[test]
    fn file_names_follow_each_os() {
        let names: Vec<(String, String)> = PLATFORMS
            .iter()
            .map(|p| (p.cargo_file("wing"), p.archive_file("Wing")))
            .collect();
        assert_eq!(
            names,
            [
                ("wing.dll", "Wing.dll"),
                ("libwing.so", "Wing.so"),
                ("libwing.so", "Wing.so"),
                ("libwing.dylib", "Wing.dylib"),
                ("libwing.dylib", "Wing.dylib"),
            ]
            .map(|(a, b)| (a.to_owned(), b.to_owned()))
        );
        assert!(Platform::by_tuple("x86_64-win64").is_none());
    }

    #[test]
    fn zig_links_linux_against_glibc_2_17_and_macos_as_it_is() {
        let targets: Vec<(bool, String)> = PLATFORMS
            .iter()
            .map(|p| (p.needs_zig(), p.zig_target()))
            .collect();
        assert_eq!(
            targets,
            [
                (false, "x86_64-pc-windows-gnu"),
                (true, "x86_64-unknown-linux-gnu.2.17"),
                (true, "aarch64-unknown-linux-gnu.2.17"),
                (true, "x86_64-apple-darwin"),
                (true, "aarch64-apple-darwin"),
            ]
            .map(|(zig, target)| (zig, target.to_owned()))
        );
    }
}
