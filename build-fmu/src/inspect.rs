//! Checks of a built binary that need no machine of its platform: that it is a shared library
//! of the right format and architecture, exports every FMI 2.0 and 3.0 function, and needs no
//! library a user's machine may lack; for macOS also its install name and minimum version.
//!
//! They run on every binary of every archive, so a Mach-O binary, which cannot be run here,
//! is at least checked for what would make it fail to load on a Mac.

use crate::platforms::{Arch, Os, Platform};
use goblin::elf::Elf;
use goblin::mach::load_command::CommandVariant;
use goblin::mach::{Mach, MachO, SingleArch};
use goblin::pe::PE;
use goblin::Object;
use std::error::Error;

/// The C runtime every glibc Linux has (`DT_NEEDED` names).
const LINUX_LIBRARIES: [&str; 6] = [
    "libc.so.6",
    "libm.so.6",
    "libgcc_s.so.1",
    "libpthread.so.0",
    "libdl.so.2",
    "ld-linux",
];

/// DLLs of Windows itself, lower case: no MinGW runtime (`libgcc_s_seh-1.dll`,
/// `libwinpthread-1.dll`), nothing a user would have to install.
const WINDOWS_LIBRARIES: [&str; 7] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
];

/// macOS's one system library, which holds the C runtime.
const DARWIN_LIBRARIES: [&str; 1] = ["/usr/lib/libSystem.B.dylib"];

/// What the check found, for the packager's listing.
#[derive(Debug, PartialEq, Eq)]
pub struct Findings {
    /// Format and architecture(s), e.g. "Mach-O x86_64 + arm64".
    pub format: String,
    /// The libraries it imports.
    pub imports: Vec<String>,
    /// Further facts: the glibc version it needs, the install name and minimum macOS version.
    pub notes: Vec<String>,
}

/// Checks `bytes`, the binary built for `platforms` (two for a universal binary), against
/// `exports`, the C names every binary must export. A `portable` binary must run on every
/// machine of its platform: a Linux one may need no glibc newer than the platform's
/// [`Platform::minimum_glibc`]; one built for this machine alone is only told what it needs.
pub fn check(
    bytes: &[u8],
    platforms: &[&Platform],
    exports: &[&str],
    portable: bool,
) -> Result<Findings, Box<dyn Error>> {
    let first = platforms.first().ok_or("no platform to check against")?;
    match (Object::parse(bytes)?, first.os) {
        (Object::Elf(elf), Os::Linux) if platforms.len() == 1 => {
            check_elf(&elf, first, exports, portable)
        }
        (Object::PE(pe), Os::Windows) if platforms.len() == 1 => check_pe(&pe, first, exports),
        (Object::Mach(Mach::Binary(macho)), Os::Darwin) if platforms.len() == 1 => {
            check_macho(&macho, first, exports)
        }
        (Object::Mach(Mach::Fat(fat)), Os::Darwin) => {
            let mut slices = Vec::new();
            for (index, platform) in platforms.iter().enumerate() {
                match fat.get(index)? {
                    SingleArch::MachO(macho) => {
                        slices.push(check_macho(&macho, platform, exports)?)
                    }
                    SingleArch::Archive(_) => {
                        return Err("a static archive in a universal binary".into())
                    }
                }
            }
            if fat.narches != platforms.len() {
                return Err(format!(
                    "the universal binary holds {} architectures, not {}",
                    fat.narches,
                    platforms.len()
                )
                .into());
            }
            let mut merged = Findings {
                format: format!(
                    "Mach-O universal {}",
                    platforms
                        .iter()
                        .map(|p| mach_arch(p.arch))
                        .collect::<Vec<_>>()
                        .join(" + ")
                ),
                imports: Vec::new(),
                notes: Vec::new(),
            };
            for slice in slices {
                merged.imports.extend(slice.imports);
                merged.notes.extend(slice.notes);
            }
            for list in [&mut merged.imports, &mut merged.notes] {
                let mut seen = Vec::new();
                list.retain(|item| {
                    let first = !seen.contains(item);
                    seen.push(item.clone());
                    first
                });
            }
            Ok(merged)
        }
        (_, os) => Err(format!(
            "not a {os:?} shared library for {}",
            platforms
                .iter()
                .map(|p| p.tuple)
                .collect::<Vec<_>>()
                .join(" + ")
        )
        .into()),
    }
}

fn check_elf(
    elf: &Elf,
    platform: &Platform,
    exports: &[&str],
    portable: bool,
) -> Result<Findings, Box<dyn Error>> {
    let machine = match platform.arch {
        Arch::X86_64 => goblin::elf::header::EM_X86_64,
        Arch::Aarch64 => goblin::elf::header::EM_AARCH64,
    };
    if elf.header.e_machine != machine || !elf.is_64 || !elf.is_lib {
        return Err(format!("not a 64-bit shared object for {}", platform.tuple).into());
    }
    let defined: Vec<&str> = elf
        .dynsyms
        .iter()
        .filter(|sym| !sym.is_import() && sym.st_bind() == goblin::elf::sym::STB_GLOBAL)
        .filter_map(|sym| elf.dynstrtab.get_at(sym.st_name))
        .collect();
    require_exports(&defined, exports, platform)?;
    let imports: Vec<String> = elf.libraries.iter().map(|l| (*l).to_owned()).collect();
    require_imports(&imports, &LINUX_LIBRARIES, platform, |l, a| {
        l.starts_with(a)
    })?;
    let glibc = newest_glibc(elf);
    let note = match (portable, platform.minimum_glibc) {
        (true, Some(floor)) => {
            require_glibc(&glibc, floor, platform)?;
            format!("needs glibc >= {}", dotted(glibc.version))
        }
        _ => format!(
            "needs glibc >= {} (this machine's build; --platform {} builds for every glibc >= {})",
            dotted(glibc.version),
            platform.tuple,
            platform.minimum_glibc.map_or("?".to_owned(), dotted),
        ),
    };
    Ok(Findings {
        format: format!("ELF {}", platform.tuple),
        imports,
        notes: vec![note],
    })
}

/// The newest glibc version a Linux binary asks for (its `GLIBC_` version needs), and the
/// symbols that ask for it.
#[derive(Debug, PartialEq, Eq)]
struct Glibc {
    /// (major, minor): 2.2.5 counts as 2.2.
    version: (u32, u32),
    /// The imported symbols bound to that version, as `name@GLIBC_x.y`.
    symbols: Vec<String>,
}

fn newest_glibc(elf: &Elf) -> Glibc {
    // Each version need has an index (vna_other), which each imported symbol's versym entry
    // names: that is how objdump -T prints `hypot` with GLIBC_2.35.
    let mut versions = Vec::new();
    if let Some(verneed) = &elf.verneed {
        for need in verneed.iter() {
            for aux in need.iter() {
                let name = elf.dynstrtab.get_at(aux.vna_name).unwrap_or("");
                if let Some(version) = name.strip_prefix("GLIBC_").and_then(parse_version) {
                    versions.push((aux.vna_other, version, name));
                }
            }
        }
    }
    let newest = versions.iter().map(|v| v.1).max().unwrap_or((0, 0));
    let mut symbols = Vec::new();
    if let Some(versym) = &elf.versym {
        for (index, sym) in elf.dynsyms.iter().enumerate() {
            let Some(entry) = versym.get_at(index) else {
                continue;
            };
            let need = versions
                .iter()
                .find(|(other, version, _)| *other == entry.version() && *version == newest);
            if let (Some((_, _, tag)), Some(name)) = (need, elf.dynstrtab.get_at(sym.st_name)) {
                symbols.push(format!("{name}@{tag}"));
            }
        }
    }
    symbols.sort();
    Glibc {
        version: newest,
        symbols,
    }
}

/// Refuses a binary that needs a newer glibc than `floor`, naming what needs it.
fn require_glibc(
    glibc: &Glibc,
    floor: (u32, u32),
    platform: &Platform,
) -> Result<(), Box<dyn Error>> {
    if glibc.version <= floor {
        return Ok(());
    }
    let symbols = if glibc.symbols.is_empty() {
        String::new()
    } else {
        format!(" ({})", glibc.symbols.join(", "))
    };
    Err(format!(
        "the {} binary needs glibc {}{symbols}, newer than {}, the oldest it must run on: \
         link it against glibc {} (cargo-zigbuild's --target {}) and take such functions \
         from the libm crate or Rust",
        platform.tuple,
        dotted(glibc.version),
        dotted(floor),
        dotted(floor),
        platform.zig_target(),
    )
    .into())
}

fn dotted((major, minor): (u32, u32)) -> String {
    format!("{major}.{minor}")
}

fn parse_version(text: &str) -> Option<(u32, u32)> {
    let mut parts = text.split('.');
    let major = parts.next()?.parse().ok()?;
    let minor = parts.next().map_or(Some(0), |m| m.parse().ok())?;
    Some((major, minor))
}

fn check_pe(pe: &PE, platform: &Platform, exports: &[&str]) -> Result<Findings, Box<dyn Error>> {
    if pe.header.coff_header.machine != goblin::pe::header::COFF_MACHINE_X86_64 || !pe.is_lib {
        return Err(format!("not an x86-64 DLL for {}", platform.tuple).into());
    }
    // A link time in the header would make every build's bytes differ.
    let stamp = pe.header.coff_header.time_date_stamp;
    if stamp != 0 {
        return Err(format!("the DLL carries a link time ({stamp}); it must be 0").into());
    }
    let defined: Vec<&str> = pe.exports.iter().filter_map(|e| e.name).collect();
    require_exports(&defined, exports, platform)?;
    let mut imports: Vec<String> = pe
        .libraries
        .iter()
        .map(|l| l.to_ascii_lowercase())
        .collect();
    imports.sort();
    require_imports(&imports, &WINDOWS_LIBRARIES, platform, |l, a| l == a)?;
    Ok(Findings {
        format: format!("PE DLL {}", platform.tuple),
        imports,
        notes: Vec::new(),
    })
}

fn mach_arch(arch: Arch) -> &'static str {
    match arch {
        Arch::X86_64 => "x86_64",
        Arch::Aarch64 => "arm64",
    }
}

fn check_macho(
    macho: &MachO,
    platform: &Platform,
    exports: &[&str],
) -> Result<Findings, Box<dyn Error>> {
    let cpu = match platform.arch {
        Arch::X86_64 => goblin::mach::cputype::CPU_TYPE_X86_64,
        Arch::Aarch64 => goblin::mach::cputype::CPU_TYPE_ARM64,
    };
    if macho.header.cputype != cpu || macho.header.filetype != goblin::mach::header::MH_DYLIB {
        return Err(format!(
            "not a {} dylib for {}",
            mach_arch(platform.arch),
            platform.tuple
        )
        .into());
    }
    let names: Vec<String> = macho.exports()?.into_iter().map(|e| e.name).collect();
    // Mach-O symbols carry C's leading underscore.
    let defined: Vec<&str> = names.iter().filter_map(|n| n.strip_prefix('_')).collect();
    require_exports(&defined, exports, platform)?;
    // libs[0] is goblin's "self".
    let imports: Vec<String> = macho.libs.iter().skip(1).map(|l| (*l).to_owned()).collect();
    require_imports(&imports, &DARWIN_LIBRARIES, platform, |l, a| l == a)?;
    let install_name = macho
        .name
        .ok_or("the dylib has no install name (LC_ID_DYLIB)")?;
    if install_name.starts_with('/') || install_name.contains("/target/") {
        return Err(
            format!("the install name {install_name} is a path of the build machine").into(),
        );
    }
    let minimum = macho
        .load_commands
        .iter()
        .find_map(|c| match &c.command {
            CommandVariant::BuildVersion(v) => Some(v.minos),
            CommandVariant::VersionMinMacosx(v) => Some(v.version),
            _ => None,
        })
        .ok_or("the dylib names no minimum macOS version")?;
    let version = (minimum >> 16, (minimum >> 8) & 0xff);
    if Some(version) != platform.minimum_macos {
        return Err(format!(
            "the {} dylib needs macOS {}.{}, not {:?}",
            platform.tuple, version.0, version.1, platform.minimum_macos
        )
        .into());
    }
    Ok(Findings {
        format: format!("Mach-O {}", mach_arch(platform.arch)),
        imports,
        notes: vec![
            format!("install name {install_name}"),
            format!(
                "{}: macOS >= {}.{}",
                mach_arch(platform.arch),
                version.0,
                version.1
            ),
        ],
    })
}

fn require_exports(
    defined: &[&str],
    exports: &[&str],
    platform: &Platform,
) -> Result<(), Box<dyn Error>> {
    let missing: Vec<&&str> = exports.iter().filter(|e| !defined.contains(e)).collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!("the {} binary does not export {missing:?}", platform.tuple).into())
    }
}

fn require_imports(
    imports: &[String],
    allowed: &[&str],
    platform: &Platform,
    matches: impl Fn(&str, &str) -> bool,
) -> Result<(), Box<dyn Error>> {
    let foreign: Vec<&String> = imports
        .iter()
        .filter(|l| !allowed.iter().any(|a| matches(l, a)))
        .collect();
    if foreign.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "the {} binary needs libraries beyond the system's: {foreign:?}",
            platform.tuple
        )
        .into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glibc_versions_parse_with_and_without_a_minor() {
        assert_eq!(parse_version("2.34"), Some((2, 34)));
        assert_eq!(parse_version("2.2.5"), Some((2, 2)));
        assert_eq!(parse_version("3"), Some((3, 0)));
        assert_eq!(parse_version("PRIVATE"), None);
    }

    #[test]
    fn a_binary_of_another_format_is_refused() {
        let linux = Platform::by_tuple("x86_64-linux").unwrap();
        let windows = Platform::by_tuple("x86_64-windows").unwrap();
        let this = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        // The test binary is an ELF executable of the host, not a DLL nor a shared object.
        assert!(check(&this, &[windows], &[], true).is_err());
        let err = check(&this, &[linux], &[], true).unwrap_err().to_string();
        assert!(err.contains("shared object"), "{err}");
        assert!(check(b"not a binary at all", &[linux], &[], true).is_err());
    }

    #[test]
    fn a_foreign_import_is_named() {
        let linux = Platform::by_tuple("x86_64-linux").unwrap();
        let imports = ["libc.so.6".to_owned(), "libssl.so.3".to_owned()];
        let err = require_imports(&imports, &LINUX_LIBRARIES, linux, |l, a| l.starts_with(a))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("libssl.so.3") && !err.contains("libc"),
            "{err}"
        );
        let missing = require_exports(&["fmi2DoStep"], &["fmi2DoStep", "fmi3DoStep"], linux)
            .unwrap_err()
            .to_string();
        assert!(
            missing.contains("fmi3DoStep") && !missing.contains("fmi2DoStep"),
            "{missing}"
        );
    }

    #[test]
    fn a_glibc_above_the_floor_is_refused_with_the_symbols_that_need_it() {
        let linux = Platform::by_tuple("x86_64-linux").unwrap();
        let wing = Glibc {
            version: (2, 35),
            symbols: vec!["hypot@GLIBC_2.35".to_owned()],
        };
        let err = require_glibc(&wing, (2, 17), linux)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("needs glibc 2.35 (hypot@GLIBC_2.35), newer than 2.17")
                && err.contains("x86_64-unknown-linux-gnu.2.17"),
            "{err}"
        );
        assert!(require_glibc(&wing, (2, 35), linux).is_ok());
        let floor = Glibc {
            version: (2, 17),
            symbols: vec!["memcpy@GLIBC_2.17".to_owned()],
        };
        assert!(require_glibc(&floor, (2, 17), linux).is_ok());
        assert!(require_glibc(&floor, (2, 16), linux).is_err());
    }

    /// The versions of a real binary, this test's own, read as the check reads a shared
    /// object's: every glibc binary needs at least its architecture's first version (2.2.5 on
    /// x86-64, 2.17 on aarch64), so a floor below that refuses it.
    #[cfg(target_os = "linux")]
    #[test]
    fn the_glibc_versions_of_a_real_binary_are_read_with_their_symbols() {
        let linux = Platform::host().unwrap();
        let this = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let Object::Elf(elf) = Object::parse(&this).unwrap() else {
            panic!("the test binary is ELF")
        };
        let glibc = newest_glibc(&elf);
        assert!(glibc.version >= (2, 2), "{glibc:?}");
        let tag = format!("@GLIBC_{}", dotted(glibc.version));
        assert!(
            !glibc.symbols.is_empty() && glibc.symbols.iter().all(|s| s.contains(&tag)),
            "{glibc:?}"
        );
        let err = require_glibc(&glibc, (2, 1), linux)
            .unwrap_err()
            .to_string();
        assert!(err.contains(&glibc.symbols[0]), "{err}");
        assert!(require_glibc(&glibc, glibc.version, linux).is_ok());
    }
}
