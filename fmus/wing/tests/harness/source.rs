//! Where a call sequence's choices come from ([`Source`]: a seeded generator or a fuzz input),
//! and the values drawn from it: sensible, odd and hostile numbers, FMU-state bytes that are
//! no state, serialized states corrupted behind their checksum.

use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::fmu_state::fnv1a_64;
use fmi_tandem::Variable;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

/// The choices of a call sequence: a seeded generator, or the bytes of a fuzz input (zeros
/// once they are used up, when [`Source::exhausted`] tells the interpreter to stop).
pub enum Source<'a> {
    /// xorshift64* from a seed.
    Random(u64),
    /// A fuzz input, read front to back.
    Bytes(&'a [u8], usize),
}

impl<'a> Source<'a> {
    /// A generator for `seed` (any seed, 0 included, gives a valid nonzero state).
    #[must_use]
    pub fn seeded(seed: u64) -> Self {
        Source::Random(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// The choices in `data`.
    #[must_use]
    pub fn bytes(data: &'a [u8]) -> Self {
        Source::Bytes(data, 0)
    }

    /// Whether a fuzz input is used up (a generator never is).
    #[must_use]
    pub fn exhausted(&self) -> bool {
        matches!(self, Source::Bytes(data, at) if *at >= data.len())
    }

    pub fn next(&mut self) -> u64 {
        match self {
            Source::Random(x) => {
                *x ^= *x >> 12;
                *x ^= *x << 25;
                *x ^= *x >> 27;
                x.wrapping_mul(0x2545_F491_4F6C_DD1D)
            }
            Source::Bytes(data, at) => {
                let b = data.get(*at).copied().unwrap_or(0);
                *at += 1;
                u64::from(b)
            }
        }
    }

    /// Eight bytes of a fuzz input, or 64 random bits.
    pub fn word(&mut self) -> u64 {
        match self {
            Source::Random(_) => self.next(),
            Source::Bytes(..) => (0..8).fold(0, |w, _| (w << 8) | self.next()),
        }
    }

    /// A choice in 0..n (n <= 256 takes one byte of a fuzz input).
    pub fn below(&mut self, n: usize) -> usize {
        assert!(n > 0);
        if n <= 256 {
            (self.next() & 0xff) as usize % n
        } else {
            (self.word() % n as u64) as usize
        }
    }

    /// True once in `n` on average.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    /// One of `items`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A number in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.word() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Layer bugs this harness found that are not fixed yet: the inputs that trigger them are not
/// generated (so that the rest stays checked in CI), and `tests/robustness_regressions.rs`
/// reproduces each in an ignored test. Set a field to false when its bug is fixed.
pub struct KnownBugs {
    /// `Instance::do_step` takes currentCommunicationPoint = +-inf as the current time (the
    /// tolerance test `|t - time| <= 1e-9 * inf` holds), and the time becomes infinite.
    pub infinite_communication_point: bool,
    /// The inputs V_inf, F_ext and M_ext have no max: a finite but huge value (1e308) is
    /// accepted and the accelerations and loads computed from it are infinite. Values of the
    /// inputs are kept within +-1e12 while this is set.
    pub unbounded_inputs: bool,
    /// fmi3DoStep writes terminateSimulation = true on an accepted step after a discarded step
    /// asked to terminate (the flag is never cleared by a step that is taken). While this is
    /// set the flag is not checked after accepted steps.
    pub stale_terminate_simulation: bool,
}

/// See [`KnownBugs`].
pub const KNOWN_BUGS: KnownBugs = KnownBugs {
    infinite_communication_point: false,
    unbounded_inputs: false,
    stale_terminate_simulation: false,
};

/// `value` for `v`, kept within +-1e12 for the inputs while [`KnownBugs::unbounded_inputs`].
pub fn avoiding_known_bugs(v: Option<&Variable<WingFmu>>, value: f64) -> f64 {
    let input = v.is_some_and(|v| v.causality == fmi_tandem::variables::Causality::Input);
    if KNOWN_BUGS.unbounded_inputs && input && value.is_finite() {
        value.clamp(-1e12, 1e12)
    } else {
        value
    }
}

/// An instance name: mostly fine, sometimes one of printf's conversions, empty, or NULL.
pub fn instance_name(source: &mut Source) -> Option<&'static CStr> {
    source.pick(&[
        Some(c"wing"),
        Some(c"wing"),
        Some(c"%s%n%d 100% sure"),
        Some(c""),
        None,
    ])
}

/// The instantiation token (FMI 2.0: GUID) to pass: mostly `right`, sometimes another or NULL.
pub fn token_argument<'a>(source: &mut Source, right: &'a CStr) -> Option<&'a CStr> {
    match source.below(8) {
        0 => None,
        1 => Some(c"{00000000-0000-0000-0000-000000000000}"),
        _ => Some(right),
    }
}

/// NULL once in 16 when `n` > 0, else `ptr`.
pub fn maybe_null<T>(source: &mut Source, ptr: *const T, n: usize) -> *const T {
    if n > 0 && source.one_in(16) {
        null()
    } else {
        ptr
    }
}

pub fn maybe_null_mut<T>(source: &mut Source, ptr: *mut T, n: usize) -> *mut T {
    if n > 0 && source.one_in(16) {
        null_mut()
    } else {
        ptr
    }
}

/// A value no variable should take, or an odd one.
pub fn special_real(source: &mut Source) -> f64 {
    match source.below(12) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => f64::MAX,
        4 => -1e300,
        5 => 1e-300,
        6 => 5e-324,
        7 => -0.0,
        8 => -1.0,
        9 => f64::from_bits(source.word()),
        10 => 1e6 * (source.unit() - 0.5),
        _ => 0.0,
    }
}

/// A value for `v`: often a sensible one near its start value, sometimes its bounds or just
/// past them, sometimes nonsense.
pub fn real_for(source: &mut Source, v: &Variable<WingFmu>) -> f64 {
    let start = v.start().unwrap_or(0.0);
    if v.name == "V_inf" && source.one_in(2) {
        return source.pick(&[0.0, 5.0, 15.0, 30.0, 60.0, 300.0, 1e4]);
    }
    match source.below(10) {
        0 => v.min.unwrap_or(-1e300),
        1 => v.max.unwrap_or(1e300),
        2 => v.min.map_or(f64::NAN, |m| m - 1e-9 * m.abs().max(1.0)),
        3 => v.max.map_or(f64::NAN, |m| m + 1e-9 * m.abs().max(1.0)),
        4 => special_real(source),
        5 => match (v.min, v.max) {
            (Some(lo), Some(hi)) => lo + (hi - lo) * source.unit(),
            _ => start,
        },
        _ => near(source, v, start),
    }
}

/// `start` changed by up to a factor of two, or a small offset when it is 0; kept inside the
/// variable's bounds.
pub fn near(source: &mut Source, v: &Variable<WingFmu>, start: f64) -> f64 {
    let x = if start == 0.0 {
        0.1 * (source.unit() - 0.5)
    } else {
        start * (0.5 + 1.5 * source.unit())
    };
    x.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX))
}

/// A communication point: mostly the instance's time `now`, sometimes just off it or odd.
pub fn communication_point(source: &mut Source, now: Option<f64>) -> f64 {
    match (now, source.below(12)) {
        (_, 0) => match special_real(source) {
            t if t.is_infinite() && KNOWN_BUGS.infinite_communication_point => f64::NAN,
            t => t,
        },
        (Some(t), 1) => t + source.pick(&[1e-3, -1e-3, 1.0]),
        (Some(t), 2) => t * (1.0 + 1e-12) + 1e-15,
        (Some(t), _) => t,
        (None, _) => 0.0,
    }
}

/// A communication step size: mostly a sensible one, sometimes zero, negative, odd or huge.
pub fn step_size(source: &mut Source) -> f64 {
    if source.one_in(6) {
        source.pick(&[
            0.0,
            -1e-3,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            1e-300,
            5e-324,
            1.0,
            10.0,
        ])
    } else {
        source.pick(&[1e-3, 1e-3, 5e-3, 1e-2, 2e-2]) * (0.5 + source.unit())
    }
}

/// Bytes that are no state at all (sometimes beginning like one).
pub fn garbage(source: &mut Source) -> Vec<u8> {
    let n = source.pick(&[0, 1, 8, 16, 40, 300]);
    let mut bytes: Vec<u8> = (0..n).map(|_| source.word() as u8).collect();
    if n >= 8 && source.one_in(2) {
        bytes[..8].copy_from_slice(&fmi_tandem::fmu_state::MAGIC);
    }
    bytes
}

/// `bytes` (a serialized state) with its payload changed, its length and checksum made right
/// again, so that the reader gets past its integrity checks and has to judge the content.
pub fn resealed_corruption(source: &mut Source, bytes: &[u8]) -> Vec<u8> {
    let mut body = bytes[..bytes.len() - 8].to_vec();
    // The header: magic 8, version 4, length 4, then the identifier and the token, 2 + n each.
    let id = usize::from(u16::from_le_bytes([body[16], body[17]]));
    let token_at = 18 + id;
    let token = usize::from(u16::from_le_bytes([body[token_at], body[token_at + 1]]));
    let payload = token_at + 2 + token;
    match source.below(4) {
        0 => {
            // A few flipped bits.
            for _ in 0..1 + source.below(3) {
                let i = payload + source.below(body.len() - payload);
                body[i] ^= 1 << source.below(8);
            }
        }
        1 => {
            // An odd number where a float may be.
            let x = source.pick(&[f64::NAN, f64::INFINITY, -1.0, 0.0, 1e300, -1e-300, 5e-324]);
            let i = payload + source.below(body.len().saturating_sub(payload + 8).max(1));
            let end = (i + 8).min(body.len());
            body[i..end].copy_from_slice(&x.to_le_bytes()[..end - i]);
        }
        2 => {
            // A payload cut short or grown.
            let n = payload + source.below(body.len() - payload + 16);
            body.resize(n, source.word() as u8);
        }
        _ => {
            // A nonsense payload.
            body.truncate(payload);
            body.extend((0..source.below(200)).map(|_| source.word() as u8));
        }
    }
    let length = (body.len() + 8) as u32;
    body[12..16].copy_from_slice(&length.to_le_bytes());
    let checksum = fnv1a_64(&body);
    body.extend_from_slice(&checksum.to_le_bytes());
    body
}
