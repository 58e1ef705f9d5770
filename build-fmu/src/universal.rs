//! A universal ("fat") Mach-O binary from thin ones, as `lipo -create` makes it: a big-endian
//! header listing each architecture's CPU type and where its slice starts, then the slices,
//! each at a multiple of 2^14 bytes (the arm64 page size, which serves x86-64 too).
//!
//! Written here rather than calling `lipo`, which Debian ships only inside LLVM: the format is
//! five words per architecture (`<mach-o/fat.h>`), and writing it ourselves keeps the bytes
//! fixed by the inputs alone.

use std::error::Error;

/// `FAT_MAGIC`, stored big-endian.
const FAT_MAGIC: u32 = 0xcafe_babe;
/// `MH_MAGIC_64`, the thin 64-bit header's magic, stored in the target's (little) byte order.
const MH_MAGIC_64: u32 = 0xfeed_facf;
/// log2 of the slices' alignment.
const ALIGN_LOG2: u32 = 14;

/// The CPU type and subtype of a thin 64-bit little-endian Mach-O binary.
pub fn cpu_of(thin: &[u8]) -> Result<(u32, u32), Box<dyn Error>> {
    let word = |i: usize| -> Option<u32> {
        Some(u32::from_le_bytes(
            thin.get(4 * i..4 * i + 4)?.try_into().ok()?,
        ))
    };
    match (word(0), word(1), word(2)) {
        (Some(MH_MAGIC_64), Some(cpu), Some(sub)) => Ok((cpu, sub)),
        _ => Err("not a thin 64-bit little-endian Mach-O binary".into()),
    }
}

/// The universal binary of `thin` slices, in the order given.
pub fn merge(thin: &[&[u8]]) -> Result<Vec<u8>, Box<dyn Error>> {
    let align = 1usize << ALIGN_LOG2;
    let header_len = 8 + 20 * thin.len();
    let mut offsets = Vec::with_capacity(thin.len());
    let mut end = header_len;
    for slice in thin {
        let start = end.div_ceil(align) * align;
        offsets.push(start);
        end = start + slice.len();
    }
    let word = |value: usize| -> Result<[u8; 4], Box<dyn Error>> {
        Ok(u32::try_from(value)
            .map_err(|_| "a universal binary's slices must lie below 4 GiB")?
            .to_be_bytes())
    };
    let mut fat = Vec::with_capacity(end);
    fat.extend_from_slice(&FAT_MAGIC.to_be_bytes());
    fat.extend_from_slice(&word(thin.len())?);
    for (slice, &offset) in thin.iter().zip(&offsets) {
        let (cpu, sub) = cpu_of(slice)?;
        fat.extend_from_slice(&cpu.to_be_bytes());
        fat.extend_from_slice(&sub.to_be_bytes());
        fat.extend_from_slice(&word(offset)?);
        fat.extend_from_slice(&word(slice.len())?);
        fat.extend_from_slice(&ALIGN_LOG2.to_be_bytes());
    }
    for (slice, &offset) in thin.iter().zip(&offsets) {
        fat.resize(offset, 0);
        fat.extend_from_slice(slice);
    }
    Ok(fat)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fake thin binary: the 64-bit magic, a CPU type and subtype, then filler.
    fn thin(cpu: u32, sub: u32, len: usize) -> Vec<u8> {
        let mut bytes = [MH_MAGIC_64, cpu, sub]
            .iter()
            .flat_map(|w| w.to_le_bytes())
            .collect::<Vec<u8>>();
        bytes.resize(len, 0x5a);
        bytes
    }

    fn be(bytes: &[u8], word: usize) -> u32 {
        u32::from_be_bytes(bytes[4 * word..4 * word + 4].try_into().unwrap())
    }

    #[test]
    fn the_header_lists_each_slice_where_it_lies() {
        // CPU_TYPE_X86_64 with CPU_SUBTYPE_X86_64_ALL, CPU_TYPE_ARM64 with CPU_SUBTYPE_ARM64_ALL.
        let intel = thin(0x0100_0007, 3, 10_000);
        let arm = thin(0x0100_000c, 0, 100);
        let fat = merge(&[&intel, &arm]).unwrap();
        assert_eq!(be(&fat, 0), 0xcafe_babe);
        assert_eq!(be(&fat, 1), 2);
        assert_eq!(
            (2..12).map(|w| be(&fat, w)).collect::<Vec<_>>(),
            [
                0x0100_0007,
                3,
                16384,
                10_000,
                14,
                0x0100_000c,
                0,
                32768,
                100,
                14
            ]
        );
        assert_eq!(&fat[16384..26384], &intel[..]);
        assert_eq!(&fat[32768..], &arm[..]);
        assert!(fat[48..16384].iter().all(|&b| b == 0));
    }

    #[test]
    fn only_thin_64_bit_binaries_are_merged() {
        assert!(merge(&[b"\x7fELF\x02\x01\x01\0\0\0\0\0"]).is_err());
        assert!(merge(&[&[0xcf, 0xfa]]).is_err());
        let fat = merge(&[&thin(7, 3, 64)]).unwrap();
        assert!(merge(&[&fat]).is_err(), "a universal binary is not thin");
    }
}
