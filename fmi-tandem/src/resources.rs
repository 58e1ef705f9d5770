//! The FMU's `resources/` folder, as the importer names it at instantiation, so that data can
//! travel inside the FMU (a gain schedule, an airfoil polar) and a model can read it at
//! initialization ([`TandemModel::initialize_with`](crate::TandemModel::initialize_with)).
//!
//! The two standards name the folder differently:
//!
//! - FMI 2.0 (section 2.1.7, `fmuResourceLocation`): a URI. Every importer we know gives a
//!   `file` URI of the extracted folder, `file:///tmp/x/resources` (fmpy, rust-fmi), some the
//!   short form `file:/tmp/x/resources`, with reserved and non-ASCII bytes percent-escaped
//!   (`%20` for a space). On Windows the path starts with the drive: `file:///C:/Users/...`.
//! - FMI 3.0 (section 2.3.1, `resourcePath`): the folder's native absolute path with a
//!   trailing separator, or NULL when the importer does not extract the FMU.
//!
//! A location the layer cannot turn into a folder (NULL, another scheme, a remote host) is not
//! an error at instantiation: a model that needs no resources runs all the same, and one that
//! needs them is told why there are none when it asks ([`Resources::folder`]).

use std::path::{Path, PathBuf};

/// Where the FMU's resources folder is, as far as the importer said.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Resources {
    /// The extracted FMU's `resources/` folder (it need not exist: an FMU without resources
    /// has none).
    Folder(PathBuf),
    /// The importer gave no location (NULL or an empty string), or the instance was made
    /// without one (a test, a model run outside an FMU).
    #[default]
    NotGiven,
    /// The importer gave a location that is not a local folder.
    Unusable {
        /// What it gave.
        given: String,
        /// Why the layer cannot use it.
        reason: String,
    },
}

impl Resources {
    /// The resources of FMI 2.0's `fmuResourceLocation` (`None` for NULL): a `file` URI
    /// decoded into a path, see [`file_uri_to_path`].
    #[must_use]
    pub fn from_fmi2_location(location: Option<&[u8]>) -> Self {
        match location {
            None | Some(b"") => Resources::NotGiven,
            Some(bytes) => match file_uri_to_path(bytes) {
                Ok(path) => Resources::Folder(path),
                Err(reason) => Resources::Unusable {
                    given: String::from_utf8_lossy(bytes).into_owned(),
                    reason,
                },
            },
        }
    }

    /// The resources of FMI 3.0's `resourcePath` (`None` for NULL): a native path, taken as
    /// it is.
    #[must_use]
    pub fn from_fmi3_path(path: Option<&[u8]>) -> Self {
        match path {
            None | Some(b"") => Resources::NotGiven,
            Some(bytes) => match path_from_bytes(bytes.to_vec()) {
                Ok(path) => Resources::Folder(path),
                Err(reason) => Resources::Unusable {
                    given: String::from_utf8_lossy(bytes).into_owned(),
                    reason,
                },
            },
        }
    }

    /// The resources folder.
    ///
    /// # Errors
    /// Why there is none, in words for the user's log.
    pub fn folder(&self) -> Result<&Path, String> {
        match self {
            Resources::Folder(path) => Ok(path),
            Resources::NotGiven => Err("the importer gave no resources folder at instantiation \
                                        (fmuResourceLocation or resourcePath is NULL or empty)"
                .to_owned()),
            Resources::Unusable { given, reason } => Err(format!(
                "the importer's resources location \"{given}\" is not a usable folder: {reason}"
            )),
        }
    }

    /// The file `name` (a relative path) inside the resources folder.
    ///
    /// # Errors
    /// As [`Resources::folder`].
    pub fn file(&self, name: impl AsRef<Path>) -> Result<PathBuf, String> {
        self.folder().map(|folder| folder.join(name))
    }
}

/// The local path a `file` URI names: `file:///path`, `file://localhost/path` or `file:/path`,
/// percent-escapes decoded, a query or fragment cut off. On Windows the drive's leading slash
/// goes (`file:///C:/x` is `C:/x`).
///
/// # Errors
/// Another scheme, a host other than `localhost`, a relative path, a broken escape, or (where
/// paths are text) bytes that are not UTF-8.
pub fn file_uri_to_path(uri: &[u8]) -> Result<PathBuf, String> {
    file_uri_to_path_on(uri, cfg!(windows))
}

/// [`file_uri_to_path`] with the Windows drive rule on or off, so that both are tested on
/// every platform.
fn file_uri_to_path_on(uri: &[u8], windows: bool) -> Result<PathBuf, String> {
    let scheme = uri.get(..5).filter(|s| s.eq_ignore_ascii_case(b"file:"));
    let Some(rest) = scheme.map(|s| &uri[s.len()..]) else {
        return Err("not a file URI (only file:// locations are local folders)".to_owned());
    };
    // RFC 8089: "file://host/path", "file:///path" (empty host) and "file:/path".
    let path = match rest.strip_prefix(b"//") {
        Some(authority_and_path) => {
            let slash = authority_and_path
                .iter()
                .position(|&b| b == b'/')
                .unwrap_or(authority_and_path.len());
            let (host, path) = authority_and_path.split_at(slash);
            if !(host.is_empty() || host.eq_ignore_ascii_case(b"localhost")) {
                return Err(format!(
                    "the host \"{}\" is not this machine",
                    String::from_utf8_lossy(host)
                ));
            }
            path
        }
        None => rest,
    };
    // A query or fragment is no part of the path (a '?' or '#' in a file name is escaped).
    let end = path
        .iter()
        .position(|&b| b == b'?' || b == b'#')
        .unwrap_or(path.len());
    let path = &path[..end];
    if path.first() != Some(&b'/') {
        return Err("the URI has no absolute path".to_owned());
    }
    let mut decoded = percent_decode(path)?;
    if windows && is_drive_path(&decoded) {
        decoded.remove(0);
    }
    path_from_bytes(decoded)
}

/// Whether `path` is "/X:" followed by nothing or a slash: a Windows drive in a file URI.
fn is_drive_path(path: &[u8]) -> bool {
    matches!(path, [b'/', drive, b':', ..] if drive.is_ascii_alphabetic())
        && matches!(path.get(3), None | Some(b'/'))
}

/// The bytes `%XX` escapes stand for.
fn percent_decode(text: &[u8]) -> Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(text.len());
    let mut bytes = text.iter().copied();
    while let Some(b) = bytes.next() {
        if b != b'%' {
            out.push(b);
            continue;
        }
        let high = bytes.next().and_then(hex_value);
        let low = bytes.next().and_then(hex_value);
        match (high, low) {
            (Some(h), Some(l)) => out.push(h << 4 | l),
            _ => return Err("a '%' is not followed by two hexadecimal digits".to_owned()),
        }
    }
    Ok(out)
}

fn hex_value(b: u8) -> Option<u8> {
    (b as char).to_digit(16).map(|d| d as u8)
}

/// A path from its bytes: any bytes on Unix, where paths are bytes; UTF-8 elsewhere (FMI's
/// strings are UTF-8).
#[cfg(unix)]
fn path_from_bytes(bytes: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn path_from_bytes(bytes: Vec<u8>) -> Result<PathBuf, String> {
    String::from_utf8(bytes)
        .map(PathBuf::from)
        .map_err(|_| "the path is not UTF-8".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unix(uri: &str) -> Result<PathBuf, String> {
        file_uri_to_path_on(uri.as_bytes(), false)
    }

    fn windows(uri: &str) -> Result<PathBuf, String> {
        file_uri_to_path_on(uri.as_bytes(), true)
    }

    #[test]
    fn the_forms_of_a_file_uri_name_the_same_folder() {
        let folder = Ok(PathBuf::from("/tmp/fmu/resources"));
        assert_eq!(unix("file:///tmp/fmu/resources"), folder);
        assert_eq!(unix("file:/tmp/fmu/resources"), folder);
        assert_eq!(unix("file://localhost/tmp/fmu/resources"), folder);
        assert_eq!(unix("FILE://LocalHost/tmp/fmu/resources"), folder);
        assert_eq!(unix("file:///tmp/fmu/resources?x=1#top"), folder);
        assert_eq!(
            unix("file:///tmp/fmu/resources/"),
            Ok(PathBuf::from("/tmp/fmu/resources/"))
        );
    }

    #[test]
    fn percent_escapes_are_decoded() {
        assert_eq!(
            unix("file:///tmp/my%20fmu/r%C3%A9sources%2a%3F%23"),
            Ok(PathBuf::from("/tmp/my fmu/résources*?#"))
        );
        assert!(unix("file:///tmp/100%").unwrap_err().contains("'%'"));
        assert!(unix("file:///tmp/%4").is_err());
        assert!(unix("file:///tmp/%zz").is_err());
    }

    #[test]
    fn a_windows_drive_loses_its_leading_slash_on_windows_only() {
        assert_eq!(
            windows("file:///C:/Users/me/fmu/resources"),
            Ok(PathBuf::from("C:/Users/me/fmu/resources"))
        );
        assert_eq!(windows("file:/d:/r"), Ok(PathBuf::from("d:/r")));
        assert_eq!(windows("file:///C:"), Ok(PathBuf::from("C:")));
        // Not a drive: a folder called "C:x", and a plain path.
        assert_eq!(windows("file:///C:x/r"), Ok(PathBuf::from("/C:x/r")));
        assert_eq!(windows("file:///tmp/r"), Ok(PathBuf::from("/tmp/r")));
        assert_eq!(unix("file:///C:/Users/r"), Ok(PathBuf::from("/C:/Users/r")));
    }

    #[test]
    fn locations_that_are_not_local_folders_are_refused_with_a_reason() {
        assert!(unix("http://example.com/r")
            .unwrap_err()
            .contains("not a file URI"));
        assert!(unix("/tmp/r").unwrap_err().contains("not a file URI"));
        assert!(unix("file://server/share/r")
            .unwrap_err()
            .contains("server"));
        assert!(unix("file:relative/r").unwrap_err().contains("absolute"));
        assert!(unix("file:").is_err());
    }

    #[test]
    fn resources_tell_why_there_is_no_folder() {
        let given = Resources::from_fmi2_location(Some(b"http://example.com/r"));
        let message = given.folder().unwrap_err();
        assert!(message.contains("http://example.com/r"), "{message}");
        assert!(message.contains("not a file URI"), "{message}");
        assert_eq!(Resources::from_fmi2_location(None), Resources::NotGiven);
        assert_eq!(Resources::from_fmi3_path(Some(b"")), Resources::NotGiven);
        assert!(Resources::NotGiven
            .file("x.csv")
            .unwrap_err()
            .contains("NULL"));
        assert_eq!(
            Resources::from_fmi3_path(Some(b"/tmp/fmu/resources/")).file("x.csv"),
            Ok(PathBuf::from("/tmp/fmu/resources/x.csv"))
        );
        assert_eq!(
            Resources::from_fmi2_location(Some(b"file:///tmp/a%20b")).file("x.csv"),
            Ok(PathBuf::from("/tmp/a b/x.csv"))
        );
    }
}
