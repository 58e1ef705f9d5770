//! The serialized FMU state: an explicit, versioned, self-contained byte format that another
//! instance, in another process, restores (fmi2SerializeFMUstate, fmi3SerializeFMUState).
//!
//! ```text
//! offset  size  field
//! 0       8     magic "FMIXSTAT"
//! 8       4     format version, u32 little-endian (FORMAT_VERSION)
//! 12      4     total length of the record in bytes, u32 little-endian
//! 16      2     length n of the model identifier, u16 little-endian
//! 18      n     model identifier, UTF-8
//! ..      2     length m of the instantiation token, u16 little-endian
//! ..      m     instantiation token, UTF-8 (the GUID of FMI 2.0)
//! ..      p     payload: the postcard encoding of the instance's Snapshot
//! end-8   8     checksum: FNV-1a 64 of every byte before it, little-endian
//! ```
//!
//! The reader checks, in this order, the magic, the length, the checksum (any single changed
//! byte changes an FNV-1a hash), the format version, the model identifier, the token, the
//! payload's decoding and the consistency of the decoded state. Every refusal says which.

use crate::instance::Snapshot;
use crate::model::TandemModel;
use crate::variables;

/// Identifies the record.
pub const MAGIC: [u8; 8] = *b"FMIXSTAT";

/// The layout described above. A reader refuses every other version.
pub const FORMAT_VERSION: u32 = 1;

/// The size of the record around a payload, without the identifier and token texts.
const FIXED_SIZE: usize = 8 + 4 + 4 + 2 + 2 + 8;

/// FNV-1a, 64 bits.
#[must_use]
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The record of `snapshot`.
#[must_use]
pub fn encode<M: TandemModel>(snapshot: &Snapshot<M>) -> Vec<u8> {
    let identifier = M::INFO.model_identifier.as_bytes();
    let token = variables::token_str::<M>();
    let payload = postcard::to_allocvec(snapshot).expect("a snapshot always encodes");
    let length = FIXED_SIZE + identifier.len() + token.len() + payload.len();
    let mut bytes = Vec::with_capacity(length);
    bytes.extend_from_slice(&MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(length as u32).to_le_bytes());
    for text in [identifier, token.as_bytes()] {
        bytes.extend_from_slice(&(text.len() as u16).to_le_bytes());
        bytes.extend_from_slice(text);
    }
    bytes.extend_from_slice(&payload);
    let checksum = fnv1a_64(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    debug_assert_eq!(bytes.len(), length);
    bytes
}

/// Reads `bytes` front to back, each read naming what was missing.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&end| end <= self.bytes.len());
        let Some(end) = end else {
            return Err(format!("truncated in the {what}"));
        };
        let taken = &self.bytes[self.at..end];
        self.at = end;
        Ok(taken)
    }

    fn u16(&mut self, what: &str) -> Result<u16, String> {
        let b = self.take(2, what)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        let b = self.take(4, what)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn text(&mut self, what: &str) -> Result<&'a [u8], String> {
        let n = self.u16(what)?;
        self.take(usize::from(n), what)
    }
}

/// The snapshot in the record `bytes`.
///
/// # Errors
/// Which check the bytes failed (see the module documentation).
pub fn decode<M: TandemModel>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    let mut reader = Reader { bytes, at: 0 };
    if reader.take(8, "magic")? != MAGIC {
        return Err("no FMU-state record (wrong magic number)".to_owned());
    }
    let version_field = reader.u32("format version")?;
    let length = reader.u32("length")? as usize;
    if length != bytes.len() {
        return Err(format!(
            "the record says it is {length} bytes long (truncated or extended)"
        ));
    }
    let (body, sum) = bytes.split_at(length - 8.min(length));
    let stored = u64::from_le_bytes(sum.try_into().map_err(|_| "truncated in the checksum")?);
    if fnv1a_64(body) != stored {
        return Err("the checksum does not match (the bytes are corrupted)".to_owned());
    }
    if version_field != FORMAT_VERSION {
        return Err(format!(
            "format version {version_field}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let identifier = reader.text("model identifier")?;
    if identifier != M::INFO.model_identifier.as_bytes() {
        return Err(format!(
            "it is a state of the model \"{}\", not {}",
            String::from_utf8_lossy(identifier),
            M::INFO.model_identifier
        ));
    }
    let token = reader.text("instantiation token")?;
    let expected = variables::token_str::<M>();
    if token != expected.as_bytes() {
        return Err(format!(
            "it was saved by an FMU with instantiation token {} (this one is {expected})",
            String::from_utf8_lossy(token)
        ));
    }
    let payload = reader.take(body.len().saturating_sub(reader.at), "payload")?;
    let snapshot: Snapshot<M> = match postcard::take_from_bytes(payload) {
        Ok((snapshot, [])) => snapshot,
        Ok((_, rest)) => return Err(format!("{} bytes after the payload", rest.len())),
        Err(e) => return Err(format!("the payload does not decode: {e}")),
    };
    snapshot
        .check()
        .map_err(|problem| format!("the saved state is inconsistent: {problem}"))?;
    Ok(snapshot)
}
