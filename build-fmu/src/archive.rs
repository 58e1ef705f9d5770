//! The FMU archive: its entries, a reproducible zip of them, and the check of the result.

use crate::platforms::{fmi2_folders, fmi3_folders, Folder, Platform};
use std::error::Error;
use std::io::{Cursor, Write};
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipArchive, ZipWriter};

/// One file of the archive: its path inside the zip and its bytes.
pub type Entry = (String, Vec<u8>);

/// How one FMI version lays out an archive.
pub struct Version {
    /// The folder under `target/fmu/` ("2.0", "3.0").
    pub name: &'static str,
    /// The file of `modelDescription/<model>/` that becomes `modelDescription.xml`.
    pub model_description: &'static str,
    /// The folders under `binaries/` of the platforms built.
    pub folders: fn(&[&'static Platform]) -> Vec<Folder>,
}

/// The versions every FMU is packaged for, each with the same binaries (each exports both
/// APIs) under the platform folders its standard names.
pub const VERSIONS: [Version; 2] = [
    Version {
        name: "2.0",
        model_description: "FMI2.xml",
        folders: fmi2_folders,
    },
    Version {
        name: "3.0",
        model_description: "FMI3.xml",
        folders: fmi3_folders,
    },
];

/// The files of one FMU archive, sorted by path: the modelDescription, the documentation,
/// `binaries`, each given as (folder under `binaries/`, file name, bytes), and `resources`
/// (path under `resources/`, bytes: see [`resources`]).
pub fn entries(
    model_description: &str,
    binaries: Vec<(&str, String, Vec<u8>)>,
    documentation: &str,
    resources: &[Entry],
) -> Vec<Entry> {
    let mut entries = vec![
        (
            "modelDescription.xml".to_owned(),
            model_description.as_bytes().to_vec(),
        ),
        (
            "documentation/index.html".to_owned(),
            documentation.as_bytes().to_vec(),
        ),
    ];
    entries.extend(
        binaries
            .into_iter()
            .map(|(folder, file, bytes)| (format!("binaries/{folder}/{file}"), bytes)),
    );
    entries.extend(
        resources
            .iter()
            .map(|(path, bytes)| (format!("{RESOURCES}/{path}"), bytes.clone())),
    );
    entries.sort();
    entries
}

/// The archive's folder of the model's data (FMI 2.0 section 2.4, FMI 3.0 section 2.5), which
/// the importer extracts and names at instantiation.
pub const RESOURCES: &str = "resources";

/// The files under `folder` (a model crate's `resources/`), recursively, as (path relative to
/// it with `/` separators, bytes), sorted by path so that the archive does not depend on the
/// order the file system lists them in. Hidden files and folders (names starting with '.',
/// an editor's or the OS's) are left out. No folder: no files.
///
/// # Errors
/// A file that cannot be read, or a name that is not UTF-8 (zip names are).
pub fn resources(folder: &Path) -> Result<Vec<Entry>, Box<dyn Error>> {
    let mut files = Vec::new();
    if folder.is_dir() {
        collect(folder, "", &mut files)?;
    }
    files.sort();
    Ok(files)
}

fn collect(dir: &Path, prefix: &str, files: &mut Vec<Entry>) -> Result<(), Box<dyn Error>> {
    for item in std::fs::read_dir(dir)? {
        let path = item?.path();
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .ok_or_else(|| format!("{}: the name is not UTF-8", path.display()))?;
        if name.starts_with('.') {
            continue;
        }
        let relative = format!("{prefix}{name}");
        if path.is_dir() {
            collect(&path, &format!("{relative}/"), files)?;
        } else {
            let bytes =
                std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            files.push((relative, bytes));
        }
    }
    Ok(())
}

/// Zips `entries` in order with a fixed timestamp (1980-01-01) and fixed permissions, so that
/// the same entries always give the same bytes.
pub fn zip(entries: &[Entry]) -> Result<Vec<u8>, Box<dyn Error>> {
    let mut writer = ZipWriter::new(Cursor::new(Vec::new()));
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::DEFAULT)
        .unix_permissions(0o644);
    for (path, bytes) in entries {
        writer.start_file(path.as_str(), options)?;
        writer.write_all(bytes)?;
    }
    Ok(writer.finish()?.into_inner())
}

/// Re-opens the written FMU and checks that it holds exactly `entries`, byte for byte: the
/// binaries, the descriptions and every file of the model's resources folder.
pub fn check(fmu: &Path, entries: &[Entry]) -> Result<(), Box<dyn Error>> {
    let mut archive = ZipArchive::new(std::fs::File::open(fmu)?)?;
    let names: Vec<String> = archive.file_names().map(str::to_owned).collect();
    let expected: Vec<&String> = entries.iter().map(|(p, _)| p).collect();
    if names.len() != entries.len() {
        return Err(format!("{} holds {names:?}, expected {expected:?}", fmu.display()).into());
    }
    for (path, bytes) in entries {
        let mut file = archive.by_name(path)?;
        let mut read = Vec::new();
        std::io::copy(&mut file, &mut read)?;
        if &read != bytes {
            return Err(format!("{path} in {} differs from its source", fmu.display()).into());
        }
        println!("  {path:<40} {:>9} bytes", bytes.len());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::platforms::PLATFORMS;

    /// The entries of a version's archive with a fake binary per folder.
    fn entries_of(version: &Version, xml: &str, platforms: &[&'static Platform]) -> Vec<Entry> {
        let binaries = (version.folders)(platforms)
            .into_iter()
            .map(|f| {
                let file = f.platforms[0].archive_file("AeroelasticWing");
                (f.name, file, f.name.as_bytes().to_vec())
            })
            .collect();
        entries(xml, binaries, "<html/>", &[])
    }

    fn linux() -> Vec<&'static Platform> {
        vec![Platform::by_tuple("x86_64-linux").unwrap()]
    }

    #[test]
    fn the_same_sources_give_the_same_bytes() {
        for version in &VERSIONS {
            let entries = entries_of(version, "<xml/>", &PLATFORMS.iter().collect::<Vec<_>>());
            let first = zip(&entries).unwrap();
            std::thread::sleep(std::time::Duration::from_millis(1100));
            assert_eq!(zip(&entries).unwrap(), first, "FMI {}", version.name);
        }
    }

    #[test]
    fn entries_are_sorted_and_laid_out_as_fmi_requires() {
        let layout = |version: &Version, platforms: &[&'static Platform]| -> Vec<String> {
            entries_of(version, "<xml/>", platforms)
                .into_iter()
                .map(|(p, _)| p)
                .collect()
        };
        assert_eq!(
            layout(&VERSIONS[0], &linux()),
            [
                "binaries/linux64/AeroelasticWing.so",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        // FMI 3.0 section 2.5.1: platform tuples name the binary folders.
        assert_eq!(
            layout(&VERSIONS[1], &linux()),
            [
                "binaries/x86_64-linux/AeroelasticWing.so",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        let all: Vec<&'static Platform> = PLATFORMS.iter().collect();
        assert_eq!(
            layout(&VERSIONS[0], &all),
            [
                "binaries/aarch64-darwin/AeroelasticWing.dylib",
                "binaries/aarch64-linux/AeroelasticWing.so",
                "binaries/darwin64/AeroelasticWing.dylib",
                "binaries/linux64/AeroelasticWing.so",
                "binaries/win64/AeroelasticWing.dll",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        assert_eq!(
            layout(&VERSIONS[1], &all),
            [
                "binaries/aarch64-darwin/AeroelasticWing.dylib",
                "binaries/aarch64-linux/AeroelasticWing.so",
                "binaries/x86_64-darwin/AeroelasticWing.dylib",
                "binaries/x86_64-linux/AeroelasticWing.so",
                "binaries/x86_64-windows/AeroelasticWing.dll",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        assert_eq!(
            VERSIONS.map(|v| (v.name, v.model_description)),
            [("2.0", "FMI2.xml"), ("3.0", "FMI3.xml")]
        );
    }

    /// A folder of its own under the system's temporary folder, removed when dropped.
    struct Folder(std::path::PathBuf);

    impl Folder {
        /// `files` (relative path, text) written in the order given.
        fn with(name: &str, files: &[(&str, &str)]) -> Self {
            let dir = std::env::temp_dir().join(format!("build-fmu-{name}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            for (path, text) in files {
                let path = dir.join(path);
                std::fs::create_dir_all(path.parent().unwrap()).unwrap();
                std::fs::write(path, text).unwrap();
            }
            Folder(dir)
        }
    }

    impl Drop for Folder {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    const FILES: [(&str, &str); 5] = [
        ("schedule.csv", "1, 2\n"),
        ("polars/naca0012.csv", "0, 0\n"),
        ("a.txt", "a"),
        (".hidden", "left out"),
        (".git/objects/x", "left out"),
    ];

    #[test]
    fn a_models_resources_are_archived_sorted_and_checked_byte_for_byte() {
        let folder = Folder::with("resources", &FILES);
        let files = resources(&folder.0).unwrap();
        assert_eq!(
            files,
            [
                ("a.txt".to_owned(), b"a".to_vec()),
                ("polars/naca0012.csv".to_owned(), b"0, 0\n".to_vec()),
                ("schedule.csv".to_owned(), b"1, 2\n".to_vec()),
            ]
        );
        let all = entries("<xml/>", Vec::new(), "<html/>", &files);
        let paths: Vec<&str> = all.iter().map(|(p, _)| p.as_str()).collect();
        assert_eq!(
            paths,
            [
                "documentation/index.html",
                "modelDescription.xml",
                "resources/a.txt",
                "resources/polars/naca0012.csv",
                "resources/schedule.csv"
            ]
        );
        // Written and checked as the packager does: a changed or missing resource fails.
        let fmu = folder.0.join("Model.fmu");
        std::fs::write(&fmu, zip(&all).unwrap()).unwrap();
        check(&fmu, &all).unwrap();
        let mut other = all.clone();
        other[4].1 = b"1, 3\n".to_vec();
        let error = check(&fmu, &other).unwrap_err().to_string();
        assert!(error.contains("resources/schedule.csv"), "{error}");
        assert!(check(&fmu, &all[..4]).is_err());
        // The same files written in another order give the same archive.
        let mut reversed = FILES;
        reversed.reverse();
        let again = Folder::with("resources-reversed", &reversed);
        assert_eq!(
            zip(&entries(
                "<x/>",
                Vec::new(),
                "<h/>",
                &resources(&again.0).unwrap()
            ))
            .unwrap(),
            zip(&entries("<x/>", Vec::new(), "<h/>", &files)).unwrap()
        );
        // No folder, no resources.
        assert_eq!(
            resources(&folder.0.join("none")).unwrap(),
            Vec::<Entry>::new()
        );
    }

    #[test]
    fn other_sources_give_other_bytes() {
        for version in &VERSIONS {
            let a = zip(&entries_of(version, "<xml/>", &linux())).unwrap();
            let b = zip(&entries_of(version, "<xmm/>", &linux())).unwrap();
            assert_ne!(a, b, "FMI {}", version.name);
        }
        let fmi2 = zip(&entries_of(&VERSIONS[0], "<xml/>", &linux())).unwrap();
        let fmi3 = zip(&entries_of(&VERSIONS[1], "<xml/>", &linux())).unwrap();
        assert_ne!(fmi2, fmi3);
    }
}
