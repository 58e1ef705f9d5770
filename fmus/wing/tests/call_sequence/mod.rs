//! A call-sequence interpreter over the wing FMU's FMI 2.0 C API, shared by the randomised test
//! (`tests/random_calls.rs`, choices from a seeded xorshift generator) and the cargo-fuzz target
//! (`fuzz/fuzz_targets/fmi2_calls.rs`, choices from the fuzzer's bytes): every choice of
//! function and argument is drawn from a [`Source`], so one decoder serves both.
//!
//! The calls go to a few instances, with sensible, nonsense and hostile arguments: unknown and
//! huge value references, NaN, infinite and huge values, NULL arrays with nonzero counts, calls
//! in the wrong state, random communication points and step sizes, FMU states saved, restored,
//! freed, serialized and deserialized from intact, corrupted and resealed bytes. Only NULL or
//! valid buffers are passed: a dangling pointer is undefined behaviour no FMU can detect.
//!
//! Checked after every call ([`Calls::call`]): no panic escapes (and, where the caller counts
//! them with [`count_panics`], none happens inside the FMU either); the status is OK, Warning,
//! Discard or Error, never Fatal or Pending; every Error leaves a new Error line in the
//! instance's log while its error category is on (and none while it is off); no message reports
//! an internal error; values read after an OK or Warning step are finite. Where the outcome is
//! known in advance, it is checked too: a NULL instance or a NULL array with a nonzero count is an
//! error, a value set is read back, a restored state reads back the values it was saved with,
//! intact serialized bytes deserialize and bytes with a changed byte do not.

#![allow(dead_code)]

use crate::master2::Master;
use aeroelastic_wing_fmu::fmi2_exports::*;
use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::fmi2::*;
use fmi_tandem::fmu_state::fnv1a_64;
use fmi_tandem::variables;
use fmi_tandem::{Category, Kind, TandemModel, Variable};
use std::cell::Cell;
use std::collections::VecDeque;
use std::ffi::{c_char, CString};
use std::fmt::Write as _;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{null, null_mut};

use fmi2Status::{fmi2Discard as DISCARD, fmi2Error as ERROR, fmi2OK as OK};
use fmi2Status::{fmi2Fatal as FATAL, fmi2Pending as PENDING, fmi2Warning as WARNING};

// ---- where the choices come from ---------------------------------------------------------------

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

// ---- panics anywhere -------------------------------------------------------------------------

thread_local! {
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

/// Counts every panic of the process per thread (then runs the previous hook), so that a panic
/// the FMU catches at its C boundary still fails the run. Call once per test binary.
pub fn count_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|p| p.set(p.get() + 1));
            previous(info);
        }));
    });
}

pub fn panics() -> usize {
    PANICS.with(Cell::get)
}

// ---- what the harness knows of each instance ---------------------------------------------------

/// The master's model of one instance's log filter: per category of the layer, whether it is
/// on (`None`: not known, a category this harness does not know the default of).
#[derive(Debug, Clone)]
pub struct Filter(Vec<(&'static str, Option<bool>)>);

impl Filter {
    /// As after fmi2Instantiate: warnings and errors on, debug events only with loggingOn.
    pub fn at_instantiation(logging_on: bool) -> Self {
        Filter(
            Category::ALL
                .iter()
                .map(|c| {
                    let on = match c {
                        Category::Events => Some(logging_on),
                        Category::Warning | Category::Discard | Category::Error => Some(true),
                        #[allow(unreachable_patterns)]
                        _ => logging_on.then_some(true),
                    };
                    (c.name(), on)
                })
                .collect(),
        )
    }

    /// fmi2SetDebugLogging with known names (`logAll`, or none, standing for all).
    pub fn switch(&mut self, on: bool, names: &[&str]) {
        for (name, state) in &mut self.0 {
            if names.is_empty() || names.contains(&"logAll") || names.contains(name) {
                *state = Some(on);
            }
        }
    }

    pub fn errors(&self) -> Option<bool> {
        self.get(Category::Error.name())
    }

    pub fn get(&self, name: &str) -> Option<bool> {
        self.0
            .iter()
            .find(|(n, _)| *n == name)
            .and_then(|(_, s)| *s)
    }
}

/// One instance slot: the master's side and the handle (NULL when not instantiated).
struct Slot {
    master: Master,
    c: fmi2Component,
    /// Whether a logger was given at instantiation.
    logger: bool,
    filter: Filter,
}

/// A saved FMU state owned by the harness, with the values (bits of every Real variable) read
/// right after it was saved, when they could be read.
struct Saved {
    state: fmi2FMUstate,
    values: Option<Vec<u64>>,
    /// The slot whose instance made it: only that instance takes it (any other refuses it as
    /// not one of its states), and fmi2FreeInstance frees it if the harness has not.
    owner: usize,
}

/// Serialized bytes, with the values of the state they came from.
struct Blob {
    bytes: Vec<u8>,
    values: Option<Vec<u64>>,
}

/// What a run did: how many calls, and their statuses.
#[derive(Debug, Default, Clone, Copy)]
pub struct Report {
    /// Calls of the C API.
    pub calls: usize,
    /// Calls answered OK.
    pub ok: usize,
    /// Answered Warning.
    pub warning: usize,
    /// Answered Discard.
    pub discard: usize,
    /// Answered Error.
    pub error: usize,
    /// fmi2DoStep calls answered OK or Warning.
    pub steps: usize,
    /// States restored (fmi2SetFMUstate OK) whose values were compared.
    pub replays: usize,
    /// Deserializations of resealed (corrupted, checksum fixed) bytes that were accepted.
    pub resealed_accepted: usize,
}

impl std::ops::AddAssign for Report {
    fn add_assign(&mut self, r: Report) {
        self.calls += r.calls;
        self.ok += r.ok;
        self.warning += r.warning;
        self.discard += r.discard;
        self.error += r.error;
        self.steps += r.steps;
        self.replays += r.replays;
        self.resealed_accepted += r.resealed_accepted;
    }
}

/// The operations a sequence is made of, with their weights.
#[derive(Debug, Clone, Copy)]
enum Op {
    Instantiate,
    Free,
    Setup,
    Enter,
    Exit,
    Terminate,
    Reset,
    Logging,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetState,
    SetState,
    FreeState,
    StateSize,
    Serialize,
    Deserialize,
    DoStep,
    CancelStep,
    StatusQuery,
    Unsupported,
    Start,
}

const OPS: [(Op, usize); 27] = [
    (Op::Instantiate, 2),
    (Op::Free, 1),
    (Op::Setup, 3),
    (Op::Enter, 3),
    (Op::Exit, 3),
    (Op::Terminate, 1),
    (Op::Reset, 1),
    (Op::Logging, 2),
    (Op::GetReal, 4),
    (Op::GetInteger, 2),
    (Op::GetBoolean, 2),
    (Op::GetString, 1),
    (Op::SetReal, 10),
    (Op::SetInteger, 2),
    (Op::SetBoolean, 2),
    (Op::SetString, 1),
    (Op::GetState, 3),
    (Op::SetState, 3),
    (Op::FreeState, 2),
    (Op::StateSize, 1),
    (Op::Serialize, 2),
    (Op::Deserialize, 4),
    (Op::DoStep, 14),
    (Op::CancelStep, 1),
    (Op::StatusQuery, 2),
    (Op::Unsupported, 1),
    (Op::Start, 3),
];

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

const SLOTS: usize = 3;
/// At most this many saved states and serialized blobs are kept.
const POOL: usize = 6;
/// The log of a slot is cleared between calls once it is this long.
const LOG_LINES: usize = 512;

/// A run of calls over [`SLOTS`] instances.
pub struct Calls {
    slots: Vec<Slot>,
    states: Vec<Saved>,
    blobs: Vec<Blob>,
    guid: CString,
    /// Memory that is no state of the FMU: the "foreign" FMU-state pointer. The FMU only
    /// compares such pointers with its own, but a bug that read one should read harmless
    /// memory rather than crash before the harness can report it.
    foreign: Vec<u64>,
    /// Value references of the Real variables, of the enumerations, of the Booleans.
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    /// The last calls, for the failure message.
    trace: VecDeque<String>,
    /// What the run did.
    pub report: Report,
}

fn all_of(kind: fn(Kind) -> bool) -> Vec<u32> {
    WingFmu::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| kind(v.kind))
        .map(|(i, _)| i as u32)
        .collect()
}

impl Default for Calls {
    fn default() -> Self {
        Self::new()
    }
}

impl Calls {
    /// No instance yet, no saved state.
    #[must_use]
    pub fn new() -> Self {
        let words = 64;
        Calls {
            slots: (0..SLOTS)
                .map(|_| Slot {
                    master: Master::new(),
                    c: null_mut(),
                    logger: false,
                    filter: Filter::at_instantiation(false),
                })
                .collect(),
            states: Vec::new(),
            blobs: Vec::new(),
            guid: CString::new(variables::token::<WingFmu>()).unwrap(),
            foreign: vec![0; words],
            reals: all_of(|k| k == Kind::Real),
            integers: all_of(|k| matches!(k, Kind::Enumeration(_))),
            booleans: all_of(|k| k == Kind::Boolean),
            trace: VecDeque::new(),
            report: Report::default(),
        }
    }

    /// Runs up to `calls` operations (fewer when a fuzz input is used up).
    pub fn run(&mut self, source: &mut Source, calls: usize) {
        let total: usize = OPS.iter().map(|(_, w)| w).sum();
        for _ in 0..calls {
            if source.exhausted() {
                break;
            }
            let mut pick = source.below(total);
            let op = OPS
                .iter()
                .find(|(_, w)| {
                    let hit = pick < *w;
                    pick = pick.saturating_sub(*w);
                    hit
                })
                .map(|(op, _)| *op)
                .unwrap();
            // The last slot number stands for the NULL instance.
            let slot = source.below(SLOTS * 8 + 1) / 8;
            let slot = (slot < SLOTS).then_some(slot);
            self.operate(op, slot, source);
        }
    }

    fn component(&self, slot: Option<usize>) -> fmi2Component {
        slot.map_or(null_mut(), |k| self.slots[k].c)
    }

    fn fail(&self, what: String) -> ! {
        let mut message = format!("{what}\nlast calls (oldest first):");
        for line in &self.trace {
            let _ = write!(message, "\n  {line}");
        }
        panic!("{message}");
    }

    /// Calls `f` (one function of the C API on `slot`'s instance, described by `what`) and
    /// checks what every call must satisfy (see the module documentation).
    fn call(
        &mut self,
        slot: Option<usize>,
        what: String,
        f: impl FnOnce() -> fmi2Status,
    ) -> fmi2Status {
        if self.trace.len() == trace_length() {
            self.trace.pop_front();
        }
        self.trace.push_back(format!("slot {slot:?}: {what}"));
        if let Some(k) = slot {
            if self.slots[k].master.lines() > LOG_LINES {
                self.slots[k].master.clear();
            }
        }
        let before = slot.map_or(0, |k| self.slots[k].master.lines());
        let panics_before = panics();
        let status = match catch_unwind(AssertUnwindSafe(f)) {
            Ok(status) => status,
            Err(_) => self.fail(format!("{what}: a panic escaped the C API")),
        };
        if panics() != panics_before {
            self.fail(format!(
                "{what}: panicked inside the FMU (caught at its boundary)"
            ));
        }
        self.report.calls += 1;
        match status {
            OK => self.report.ok += 1,
            WARNING => self.report.warning += 1,
            DISCARD => self.report.discard += 1,
            ERROR => self.report.error += 1,
            FATAL | PENDING => self.fail(format!("{what} returned {status:?}")),
        }
        let c = self.component(slot);
        if c.is_null() && status != ERROR {
            self.fail(format!("{what} on a NULL instance returned {status:?}"));
        }
        if let Some(k) = slot {
            let s = &self.slots[k];
            let new = s.master.since(before);
            if let Some((_, _, m)) = new.iter().find(|(_, _, m)| m.contains("internal error")) {
                self.fail(format!("{what}: the FMU reported an internal error: {m}"));
            }
            let errors = new.iter().filter(|(st, _, _)| *st == ERROR).count();
            if !c.is_null() && s.logger {
                if status == ERROR && s.filter.errors() == Some(true) && errors == 0 {
                    self.fail(format!("{what} returned fmi2Error and logged nothing"));
                }
                let discards = new.iter().filter(|(st, _, _)| *st == DISCARD).count();
                let discard_on = s.filter.get(Category::Discard.name()) == Some(true);
                if status == DISCARD && discard_on && discards == 0 {
                    self.fail(format!("{what} returned fmi2Discard and logged nothing"));
                }
            }
            let error_category = Category::Error.name();
            if s.filter.errors() == Some(false)
                && new.iter().any(|(_, cat, _)| cat == error_category)
            {
                self.fail(format!(
                    "{what} logged under {error_category}, which is switched off: {new:?}"
                ));
            }
        }
        status
    }

    fn operate(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        match op {
            Op::Instantiate => self.instantiate(slot, source),
            Op::Free => {
                if let Some(k) = slot {
                    self.trace.push_back(format!("slot {k}: fmi2FreeInstance"));
                    let free_states_first = source.one_in(2);
                    self.release(k, free_states_first);
                } else {
                    // SAFETY: NULL is ignored.
                    unsafe { fmi2FreeInstance(null_mut()) }
                }
            }
            Op::Setup => {
                let c = self.component(slot);
                let tolerance_defined = source.pick(&[0, 1, 2, -1]);
                let tolerance = special_real(source);
                let start = if source.one_in(3) {
                    special_real(source)
                } else {
                    0.0
                };
                let stop_defined = source.pick(&[0, 0, 1, 1, 7]);
                let stop = match source.below(4) {
                    0 => special_real(source),
                    1 => start - 1.0,
                    _ => start + 0.05 + source.unit(),
                };
                self.call(
                    slot,
                    format!("fmi2SetupExperiment({tolerance_defined}, {tolerance:e}, {start:e}, {stop_defined}, {stop:e})"),
                    // SAFETY: c is NULL or live.
                    || unsafe {
                        fmi2SetupExperiment(
                            c,
                            tolerance_defined,
                            tolerance,
                            start,
                            stop_defined,
                            stop,
                        )
                    },
                );
            }
            Op::Enter => {
                let c = self.component(slot);
                // SAFETY: c is NULL or live.
                self.call(slot, "fmi2EnterInitializationMode".into(), || unsafe {
                    fmi2EnterInitializationMode(c)
                });
            }
            Op::Exit => self.exit(slot),
            Op::Terminate => {
                let c = self.component(slot);
                // SAFETY: c is NULL or live.
                self.call(slot, "fmi2Terminate".into(), || unsafe { fmi2Terminate(c) });
            }
            Op::Reset => {
                let c = self.component(slot);
                // SAFETY: c is NULL or live.
                self.call(slot, "fmi2Reset".into(), || unsafe { fmi2Reset(c) });
            }
            Op::Logging => self.debug_logging(slot, source),
            Op::GetReal => {
                let vrs = self.value_references(source, Kind::Real);
                self.get_reals(slot, source, &vrs);
            }
            Op::GetInteger | Op::GetBoolean => {
                let kind = if matches!(op, Op::GetInteger) {
                    fmi_tandem::INTEGER
                } else {
                    Kind::Boolean
                };
                let vrs = self.value_references(source, kind);
                self.get_ints(slot, source, kind, &vrs);
            }
            Op::GetString | Op::SetString => self.strings(op, slot, source),
            Op::SetReal => self.set_reals(slot, source),
            Op::SetInteger | Op::SetBoolean => self.set_ints(op, slot, source),
            Op::GetState => self.get_state(slot, source),
            Op::SetState => self.set_state(slot, source),
            Op::FreeState => self.free_state(slot, source),
            Op::StateSize => {
                let c = self.component(slot);
                let (s, _) = self.state_argument(source);
                let mut size = usize::MAX;
                let size_ptr: *mut usize = if source.one_in(8) {
                    null_mut()
                } else {
                    &mut size
                };
                // SAFETY: s is NULL, one of ours or readable foreign memory; size_ptr NULL or valid.
                self.call(
                    slot,
                    format!("fmi2SerializedFMUstateSize({s:?})"),
                    || unsafe { fmi2SerializedFMUstateSize(c, s, size_ptr) },
                );
            }
            Op::Serialize => self.serialize(slot, source),
            Op::Deserialize => self.deserialize(slot, source),
            Op::DoStep => self.do_step(slot, source),
            Op::CancelStep => {
                let c = self.component(slot);
                // SAFETY: c is NULL or live.
                self.call(slot, "fmi2CancelStep".into(), || unsafe {
                    fmi2CancelStep(c)
                });
            }
            Op::StatusQuery => self.status_query(slot, source),
            Op::Unsupported => self.unsupported(slot, source),
            Op::Start => self.start(slot, source),
        }
    }

    /// Frees the instance of slot `k`, and before it the states it made if
    /// `free_states_first` (else fmi2FreeInstance must free them: a leak checker sees it).
    fn release(&mut self, k: usize, free_states_first: bool) {
        let c = std::mem::replace(&mut self.slots[k].c, null_mut());
        let mut i = 0;
        while i < self.states.len() {
            if self.states[i].owner != k {
                i += 1;
                continue;
            }
            let mut saved = self.states.swap_remove(i);
            if !free_states_first {
                continue;
            }
            // SAFETY: c is the live instance that made the state, freed once here.
            let status = unsafe { fmi2FreeFMUstate(c, &mut saved.state) };
            if status != OK || !saved.state.is_null() {
                self.fail(format!("freeing a saved state returned {status:?}"));
            }
        }
        // SAFETY: c is NULL or a live instance of this harness, forgotten above.
        if catch_unwind(|| unsafe { fmi2FreeInstance(c) }).is_err() {
            self.fail("fmi2FreeInstance: a panic escaped".to_owned());
        }
    }

    // ---- life cycle ----------------------------------------------------------------------

    fn instantiate(&mut self, slot: Option<usize>, source: &mut Source) {
        let Some(k) = slot else { return };
        self.release(k, false);
        let names: [Option<&std::ffi::CStr>; 5] = [
            Some(c"wing"),
            Some(c"wing"),
            Some(c"%s%n%d 100% sure"),
            Some(c""),
            None,
        ];
        let name = source.pick(&names);
        let fmu_type = source.pick(&[1, 1, 1, 1, 0, 2, -1]);
        let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let guid = match source.below(8) {
            0 => None,
            1 => Some(wrong.as_c_str()),
            _ => Some(self.guid.as_c_str()),
        };
        let logger = !source.one_in(10);
        let mut functions = self.slots[k].master.functions;
        if !logger {
            functions.logger = None;
        }
        let functions_ptr: *const fmi2CallbackFunctions = if !logger && source.one_in(2) {
            null()
        } else {
            &functions
        };
        let logging_on = source.pick(&[0, 1, 2]);
        let valid = name.is_some_and(|n| !n.is_empty())
            && (fmu_type == FMI2_CO_SIMULATION || fmu_type == FMI2_MODEL_EXCHANGE)
            && guid == Some(self.guid.as_c_str());
        self.trace.push_back(format!(
            "slot {k}: fmi2Instantiate({name:?}, {fmu_type}, {guid:?}, logger {logger}, \
             loggingOn {logging_on})"
        ));
        let before = self.slots[k].master.lines();
        let c = match catch_unwind(|| {
            // SAFETY: NULL or NUL-terminated strings, NULL or valid callbacks that outlive the
            // instance (the Master's log lives as long as the slot).
            unsafe {
                fmi2Instantiate(
                    name.map_or(null(), |n| n.as_ptr()),
                    fmu_type,
                    guid.map_or(null(), |g| g.as_ptr()),
                    null(),
                    functions_ptr,
                    0,
                    logging_on,
                )
            }
        }) {
            Ok(c) => c,
            Err(_) => self.fail("fmi2Instantiate: a panic escaped".to_owned()),
        };
        self.report.calls += 1;
        if c.is_null() == valid {
            self.fail(format!(
                "fmi2Instantiate returned {c:?} for arguments that are {}",
                if valid { "valid" } else { "invalid" }
            ));
        }
        if c.is_null() && logger && self.slots[k].master.lines() == before {
            self.fail("fmi2Instantiate refused and logged nothing".to_owned());
        }
        let s = &mut self.slots[k];
        s.c = c;
        s.logger = logger;
        s.filter = Filter::at_instantiation(logging_on != 0);
    }

    fn exit(&mut self, slot: Option<usize>) {
        let c = self.component(slot);
        // SAFETY: c is NULL or live.
        let status = self.call(slot, "fmi2ExitInitializationMode".into(), || unsafe {
            fmi2ExitInitializationMode(c)
        });
        if matches!(status, OK | WARNING) {
            self.assert_finite(slot, "after fmi2ExitInitializationMode");
        }
    }

    /// A valid way into step mode with parameters near their defaults (most sequences would
    /// otherwise rarely get there): instantiate if needed, reset, set, initialize.
    fn start(&mut self, slot: Option<usize>, source: &mut Source) {
        let Some(k) = slot else { return };
        if self.slots[k].c.is_null() {
            let functions = self.slots[k].master.functions;
            // SAFETY: valid strings and callbacks.
            let c = unsafe {
                fmi2Instantiate(
                    c"wing".as_ptr(),
                    FMI2_CO_SIMULATION,
                    self.guid.as_ptr(),
                    null(),
                    &functions,
                    0,
                    0,
                )
            };
            assert!(!c.is_null());
            self.report.calls += 1;
            let s = &mut self.slots[k];
            s.c = c;
            s.logger = true;
            s.filter = Filter::at_instantiation(false);
        }
        let c = self.slots[k].c;
        // SAFETY: c is live; every array holds its count.
        unsafe {
            self.call(slot, "fmi2Reset".into(), || fmi2Reset(c));
            for _ in 0..source.below(4) {
                let vr = source.pick(&self.reals);
                let v = variables::variable::<WingFmu>(vr).unwrap();
                let Some(start) = v.start() else { continue };
                let value = near(source, v, start);
                self.call(slot, format!("fmi2SetReal([{vr}], [{value:e}])"), || {
                    fmi2SetReal(c, &vr, 1, &value)
                });
            }
            let stop = if source.one_in(4) { 1 } else { 0 };
            self.call(slot, "fmi2SetupExperiment".into(), || {
                fmi2SetupExperiment(c, 0, 0.0, 0.0, stop, 0.5)
            });
            self.call(slot, "fmi2EnterInitializationMode".into(), || {
                fmi2EnterInitializationMode(c)
            });
        }
        self.exit(slot);
        if source.one_in(2) {
            let vr = 0; // V_inf
            let v = source.pick(&[5.0, 15.0, 30.0, 100.0]);
            // SAFETY: as above.
            self.call(slot, format!("fmi2SetReal([V_inf], [{v}])"), || unsafe {
                fmi2SetReal(c, &vr, 1, &v)
            });
        }
    }

    fn debug_logging(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let on = source.pick(&[0, 1, 1, 2]);
        let known: Vec<&'static str> = Category::ALL
            .iter()
            .map(|c| c.name())
            .chain(["logAll"])
            .collect();
        let n = source.pick(&[0, 0, 1, 1, 2, 3]);
        let mut names: Vec<Option<CString>> = Vec::new();
        for _ in 0..n {
            names.push(match source.below(12) {
                0 => None,
                1 => Some(CString::new("logNonsense").unwrap()),
                2 => Some(CString::new("").unwrap()),
                _ => Some(CString::new(source.pick(&known)).unwrap()),
            });
        }
        let pointers: Vec<*const c_char> = names
            .iter()
            .map(|n| n.as_ref().map_or(null(), |n| n.as_ptr()))
            .collect();
        let array = if n > 0 && source.one_in(10) {
            null()
        } else {
            pointers.as_ptr()
        };
        let texts: Vec<Option<&str>> = names
            .iter()
            .map(|n| n.as_ref().map(|n| n.to_str().unwrap()))
            .collect();
        let valid = !c.is_null()
            && (n == 0 || !array.is_null())
            && texts.iter().all(|t| t.is_some_and(|t| known.contains(&t)));
        // SAFETY: array is NULL or holds n pointers, each NULL or a C string.
        let status = self.call(
            slot,
            format!("fmi2SetDebugLogging({on}, {n}, {texts:?})"),
            || unsafe { fmi2SetDebugLogging(c, on, n, array) },
        );
        if c.is_null() {
            return;
        }
        if valid != (status == OK) {
            self.fail(format!(
                "fmi2SetDebugLogging({on}, {texts:?}) returned {status:?}"
            ));
        }
        if status == OK {
            let names: Vec<&str> = texts.iter().map(|t| t.unwrap()).collect();
            self.slots[slot.unwrap()].filter.switch(on != 0, &names);
        }
    }

    // ---- values --------------------------------------------------------------------------

    /// A list of value references, mostly of `kind`, some of other kinds, some unknown.
    fn value_references(&self, source: &mut Source, kind: Kind) -> Vec<u32> {
        let count = WingFmu::variables().len() as u32;
        let own = if kind == Kind::Real {
            &self.reals
        } else if kind == Kind::Boolean {
            &self.booleans
        } else {
            &self.integers
        };
        let n = match source.below(10) {
            0 => 0,
            1 => 2,
            2 => 3,
            3 => own.len(),
            _ => 1,
        };
        (0..n)
            .map(|i| match source.below(20) {
                0 => count,
                1 => u32::MAX,
                2 => source.word() as u32,
                3..=6 => source.below(count as usize) as u32,
                _ if n == own.len() => own[i],
                _ => source.pick(own),
            })
            .collect()
    }

    fn get_reals(&mut self, slot: Option<usize>, source: &mut Source, vrs: &[u32]) {
        let c = self.component(slot);
        let mut values = vec![f64::NAN; vrs.len()];
        let vr_ptr = maybe_null(source, vrs.as_ptr(), vrs.len());
        let value_ptr = maybe_null_mut(source, values.as_mut_ptr(), vrs.len());
        // SAFETY: each pointer is NULL or holds vrs.len() elements.
        let status = self.call(slot, format!("fmi2GetReal({vrs:?})"), || unsafe {
            fmi2GetReal(c, vr_ptr, vrs.len(), value_ptr)
        });
        self.expect_null_refused("fmi2GetReal", c, status, vrs.len(), vr_ptr, value_ptr);
    }

    fn get_ints(&mut self, slot: Option<usize>, source: &mut Source, kind: Kind, vrs: &[u32]) {
        let c = self.component(slot);
        let mut values = vec![i32::MIN; vrs.len()];
        let vr_ptr = maybe_null(source, vrs.as_ptr(), vrs.len());
        let value_ptr = maybe_null_mut(source, values.as_mut_ptr(), vrs.len());
        let boolean = kind == Kind::Boolean;
        let name = if boolean {
            "fmi2GetBoolean"
        } else {
            "fmi2GetInteger"
        };
        // SAFETY: each pointer is NULL or holds vrs.len() elements.
        let status = self.call(slot, format!("{name}({vrs:?})"), || unsafe {
            if boolean {
                fmi2GetBoolean(c, vr_ptr, vrs.len(), value_ptr)
            } else {
                fmi2GetInteger(c, vr_ptr, vrs.len(), value_ptr)
            }
        });
        self.expect_null_refused(name, c, status, vrs.len(), vr_ptr, value_ptr);
        if status == OK && boolean && values.iter().any(|&b| b != 0 && b != 1) {
            self.fail(format!(
                "fmi2GetBoolean gave {values:?}, not fmi2True/fmi2False"
            ));
        }
    }

    fn expect_null_refused<A, B>(
        &self,
        function: &str,
        c: fmi2Component,
        status: fmi2Status,
        n: usize,
        a: *const A,
        b: *mut B,
    ) {
        if !c.is_null() && n > 0 && (a.is_null() || b.is_null()) && status != ERROR {
            self.fail(format!(
                "{function} with a NULL array and n = {n} returned {status:?}"
            ));
        }
    }

    fn set_reals(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, Kind::Real);
        let values: Vec<f64> = vrs
            .iter()
            .map(|&vr| {
                let v = variables::variable::<WingFmu>(vr);
                let value = match v {
                    Some(v) if !source.one_in(4) => real_for(source, v),
                    _ => special_real(source),
                };
                avoiding_known_bugs(v, value)
            })
            .collect();
        let vr_ptr = maybe_null(source, vrs.as_ptr(), vrs.len());
        let value_ptr = maybe_null(source, values.as_ptr(), vrs.len());
        // SAFETY: each pointer is NULL or holds vrs.len() elements.
        let status = self.call(
            slot,
            format!("fmi2SetReal({vrs:?}, {values:?})"),
            || unsafe { fmi2SetReal(c, vr_ptr, vrs.len(), value_ptr) },
        );
        self.expect_null_refused(
            "fmi2SetReal",
            c,
            status,
            vrs.len(),
            vr_ptr,
            value_ptr.cast_mut(),
        );
        for (&vr, &value) in vrs.iter().zip(&values) {
            if let Some(v) = variables::variable::<WingFmu>(vr) {
                if v.kind == Kind::Real && v.check_range(value).is_some() && status != ERROR {
                    self.fail(format!(
                        "fmi2SetReal({}, {value}) outside the variable's range returned {status:?}",
                        v.name
                    ));
                }
            }
        }
        if status == OK && !vrs.is_empty() {
            self.read_back(slot, &vrs, &values);
        }
    }

    fn set_ints(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let boolean = matches!(op, Op::SetBoolean);
        let kind = if boolean {
            Kind::Boolean
        } else {
            fmi_tandem::INTEGER
        };
        let vrs = self.value_references(source, kind);
        let values: Vec<i32> = vrs
            .iter()
            .map(|_| {
                if source.one_in(3) {
                    source.word() as i32
                } else {
                    source.pick(&[0, 1, 1, 2, 2, 3, -1, i32::MIN, i32::MAX])
                }
            })
            .collect();
        let vr_ptr = maybe_null(source, vrs.as_ptr(), vrs.len());
        let value_ptr = maybe_null(source, values.as_ptr(), vrs.len());
        let name = if boolean {
            "fmi2SetBoolean"
        } else {
            "fmi2SetInteger"
        };
        // SAFETY: each pointer is NULL or holds vrs.len() elements.
        let status = self.call(slot, format!("{name}({vrs:?}, {values:?})"), || unsafe {
            if boolean {
                fmi2SetBoolean(c, vr_ptr, vrs.len(), value_ptr)
            } else {
                fmi2SetInteger(c, vr_ptr, vrs.len(), value_ptr)
            }
        });
        self.expect_null_refused(name, c, status, vrs.len(), vr_ptr, value_ptr.cast_mut());
        if status == OK && !vrs.is_empty() {
            // As the C API reads them back through fmi2GetReal's sibling: Booleans as 0/1.
            let read: Vec<f64> = values
                .iter()
                .map(|&x| {
                    if boolean {
                        f64::from(u8::from(x != 0))
                    } else {
                        f64::from(x)
                    }
                })
                .collect();
            self.read_back(slot, &vrs, &read);
        }
    }

    /// After a set that succeeded: where values can be read, each variable reads back its last
    /// value set.
    fn read_back(&mut self, slot: Option<usize>, vrs: &[u32], set: &[f64]) {
        let c = self.component(slot);
        let mut got = vec![f64::NAN; vrs.len()];
        let (mut ints, mut bools) = (vec![0; vrs.len()], vec![0; vrs.len()]);
        let kind = variables::variable::<WingFmu>(vrs[0]).unwrap().kind;
        // SAFETY: every array holds vrs.len() elements.
        let status = self.call(slot, format!("read back {vrs:?}"), || unsafe {
            match kind {
                Kind::Real => fmi2GetReal(c, vrs.as_ptr(), vrs.len(), got.as_mut_ptr()),
                Kind::Boolean => fmi2GetBoolean(c, vrs.as_ptr(), vrs.len(), bools.as_mut_ptr()),
                Kind::Enumeration(_) => {
                    fmi2GetInteger(c, vrs.as_ptr(), vrs.len(), ints.as_mut_ptr())
                }
            }
        });
        if status != OK {
            return; // not readable in this state, or the parameters do not make a wing
        }
        for i in 0..vrs.len() {
            let value = match kind {
                Kind::Real => got[i],
                Kind::Boolean => f64::from(bools[i]),
                Kind::Enumeration(_) => f64::from(ints[i]),
            };
            let last = vrs.iter().rposition(|&v| v == vrs[i]).unwrap();
            if value.to_bits() != set[last].to_bits() && !(value == 0.0 && set[last] == 0.0) {
                self.fail(format!(
                    "value reference {} was set to {} and reads back {value}",
                    vrs[i], set[last]
                ));
            }
        }
    }

    fn strings(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, Kind::Real);
        let text = c"text";
        let mut values: Vec<*const c_char> = (0..vrs.len())
            .map(|_| {
                if source.one_in(3) {
                    null()
                } else {
                    text.as_ptr()
                }
            })
            .collect();
        let vr_ptr = maybe_null(source, vrs.as_ptr(), vrs.len());
        let value_ptr = maybe_null_mut(source, values.as_mut_ptr(), vrs.len());
        let get = matches!(op, Op::GetString);
        let name = if get {
            "fmi2GetString"
        } else {
            "fmi2SetString"
        };
        // SAFETY: each pointer is NULL or holds vrs.len() elements, the strings NULL or valid.
        let status = self.call(slot, format!("{name}({vrs:?})"), || unsafe {
            if get {
                fmi2GetString(c, vr_ptr, vrs.len(), value_ptr)
            } else {
                fmi2SetString(c, vr_ptr, vrs.len(), value_ptr.cast_const())
            }
        });
        if !vrs.is_empty() && status != ERROR {
            self.fail(format!(
                "{name}({vrs:?}) on an FMU without strings returned {status:?}"
            ));
        }
    }

    /// Reads every Real variable; `None` when they cannot be read now.
    fn values(&mut self, slot: Option<usize>) -> Option<Vec<u64>> {
        let c = self.component(slot);
        let vrs = self.reals.clone();
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: both arrays hold vrs.len() elements.
        let status = self.call(slot, "fmi2GetReal(every Real)".into(), || unsafe {
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        });
        (status == OK).then(|| values.iter().map(|x| x.to_bits()).collect())
    }

    fn assert_finite(&mut self, slot: Option<usize>, when: &str) {
        let Some(values) = self.values(slot) else {
            self.fail(format!("the values cannot be read {when}"));
        };
        for (&vr, &bits) in self.reals.iter().zip(&values) {
            let x = f64::from_bits(bits);
            if !x.is_finite() {
                let name = variables::variable::<WingFmu>(vr).unwrap().name;
                self.fail(format!("{name} = {x} {when}"));
            }
        }
    }

    // ---- stepping ------------------------------------------------------------------------

    fn last_successful_time(&mut self, slot: Option<usize>) -> Option<f64> {
        let c = self.component(slot);
        let mut t = f64::NAN;
        // SAFETY: t is valid.
        let status = self.call(
            slot,
            "fmi2GetRealStatus(fmi2LastSuccessfulTime)".into(),
            || unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        );
        (status == OK).then_some(t)
    }

    fn do_step(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let now = self.last_successful_time(slot);
        let t = match (now, source.below(12)) {
            (_, 0) => match special_real(source) {
                t if t.is_infinite() && KNOWN_BUGS.infinite_communication_point => f64::NAN,
                t => t,
            },
            (Some(t), 1) => t + source.pick(&[1e-3, -1e-3, 1.0]),
            (Some(t), 2) => t * (1.0 + 1e-12) + 1e-15,
            (Some(t), _) => t,
            (None, _) => 0.0,
        };
        let h = if source.one_in(6) {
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
        };
        let no_set_prior = source.pick(&[0, 1]);
        let before = if now.is_some() {
            self.values(slot)
        } else {
            None
        };
        // SAFETY: c is NULL or live.
        let status = self.call(
            slot,
            format!("fmi2DoStep({t:e}, {h:e}, {no_set_prior})"),
            || unsafe { fmi2DoStep(c, t, h, no_set_prior) },
        );
        if status == DISCARD {
            // The standard's answer to a step not taken: the outputs stay at the last good
            // values, fmi2LastSuccessfulTime says where.
            let after = self.values(slot);
            if after != before {
                self.fail("a discarded step changed the values".to_owned());
            }
            let last = self.last_successful_time(slot);
            if last != now {
                self.fail(format!(
                    "after a discarded step fmi2LastSuccessfulTime is {last:?}, not {now:?}"
                ));
            }
            return;
        }
        if !matches!(status, OK | WARNING) {
            return;
        }
        self.report.steps += 1;
        if !(h.is_finite() && h > 0.0) {
            self.fail(format!("fmi2DoStep accepted the step size {h}"));
        }
        let after = self.last_successful_time(slot);
        let expected = t + h;
        if after.is_none_or(|a| (a - expected).abs() > 1e-9 * expected.abs().max(h)) {
            self.fail(format!(
                "after fmi2DoStep({t}, {h}) fmi2LastSuccessfulTime is {after:?}"
            ));
        }
        self.assert_finite(slot, "after an accepted fmi2DoStep");
    }

    fn status_query(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let kind = source.pick(&[0, 1, 2, 2, 3, 3, 4, -1, i32::MIN]);
        let null_value = source.one_in(8);
        let which = source.below(5);
        let (mut status_value, mut real, mut int, mut boolean) = (OK, f64::NAN, 0, -7);
        let mut string: *const c_char = null();
        let names = [
            "fmi2GetStatus",
            "fmi2GetRealStatus",
            "fmi2GetIntegerStatus",
            "fmi2GetBooleanStatus",
            "fmi2GetStringStatus",
        ];
        // SAFETY: every value pointer is NULL or valid.
        let status = self.call(
            slot,
            format!("{}({kind}, NULL value: {null_value})", names[which]),
            || unsafe {
                match (which, null_value) {
                    (0, false) => fmi2GetStatus(c, kind, &mut status_value),
                    (0, true) => fmi2GetStatus(c, kind, null_mut()),
                    (1, false) => fmi2GetRealStatus(c, kind, &mut real),
                    (1, true) => fmi2GetRealStatus(c, kind, null_mut()),
                    (2, false) => fmi2GetIntegerStatus(c, kind, &mut int),
                    (2, true) => fmi2GetIntegerStatus(c, kind, null_mut()),
                    (3, false) => fmi2GetBooleanStatus(c, kind, &mut boolean),
                    (3, true) => fmi2GetBooleanStatus(c, kind, null_mut()),
                    (_, false) => fmi2GetStringStatus(c, kind, &mut string),
                    (_, true) => fmi2GetStringStatus(c, kind, null_mut()),
                }
            },
        );
        if status == OK && null_value {
            self.fail(format!(
                "{} with a NULL value returned fmi2OK",
                names[which]
            ));
        }
        if status == OK && which == 1 && !real.is_finite() {
            self.fail(format!("fmi2GetRealStatus({kind}) gave {real}"));
        }
        if status == OK && which == 3 && boolean != 0 && boolean != 1 {
            self.fail(format!("fmi2GetBooleanStatus({kind}) gave {boolean}"));
        }
    }

    fn unsupported(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let which = source.below(13);
        let vr = [0u32, 3];
        let order = [1, 1];
        let mut x = [0.0f64; 4];
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        };
        let (mut a, mut b) = (0, 0);
        let n = source.pick(&[0, 2]);
        let px = x.as_mut_ptr();
        // SAFETY: every array is valid for the counts given.
        let status = self.call(slot, format!("unsupported function {which}"), || unsafe {
            match which {
                0 => fmi2GetDirectionalDerivative(c, vr.as_ptr(), n, vr.as_ptr(), n, px, px),
                1 => fmi2EnterEventMode(c),
                2 => fmi2NewDiscreteStates(c, &mut info),
                3 => fmi2EnterContinuousTimeMode(c),
                4 => fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b),
                5 => fmi2SetTime(c, 1.0),
                6 => fmi2SetContinuousStates(c, px, n),
                7 => fmi2GetDerivatives(c, px, n),
                8 => fmi2GetEventIndicators(c, px, n),
                9 => fmi2GetContinuousStates(c, px, n),
                10 => fmi2GetNominalsOfContinuousStates(c, px, n),
                11 => fmi2SetRealInputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
                12 => fmi2GetRealOutputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
                _ => fmi2GetRealOutputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
            }
        });
        // Co-simulation refuses them all; a Model Exchange instance answers its own
        // functions, and the directional derivatives are offered to both.
        // SAFETY: c is NULL or a live instance of this FMU.
        let exchange = unsafe { fmi_tandem::ffi::instance_of::<WingFmu>(c) }
            .is_some_and(|i| i.interface() == fmi_tandem::Interface::ModelExchange);
        let must_fail = c.is_null() || !exchange && which != 0;
        if must_fail && status != ERROR {
            self.fail(format!("unsupported function {which} returned {status:?}"));
        }
    }

    // ---- FMU state -----------------------------------------------------------------------

    /// `k` if the state of the pool it names belongs to the instance of `slot`: a state of
    /// another instance is, to this one, as foreign as any other pointer.
    fn owned_by(&self, k: Option<usize>, slot: Option<usize>) -> Option<usize> {
        k.filter(|&k| slot == Some(self.states[k].owner))
    }

    /// An FMU-state argument: a saved state of the pool (its index), NULL, or the foreign
    /// pointer.
    fn state_argument(&mut self, source: &mut Source) -> (fmi2FMUstate, Option<usize>) {
        match source.below(8) {
            0 => (null_mut(), None),
            1 => (self.foreign.as_mut_ptr().cast(), None),
            _ if self.states.is_empty() => (null_mut(), None),
            _ => {
                let k = source.below(self.states.len());
                (self.states[k].state, Some(k))
            }
        }
    }

    fn get_state(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let foreign: fmi2FMUstate = self.foreign.as_mut_ptr().cast();
        let choice = source.below(8);
        // Into an existing state, a new one (NULL), the foreign pointer, or no place at all.
        let into = match choice {
            0 => None,
            1 => Some((foreign, None)),
            2..=4 if !self.states.is_empty() => {
                let k = source.below(self.states.len());
                Some((self.states[k].state, Some(k)))
            }
            _ if self.states.len() >= POOL => return,
            _ => Some((null_mut(), None)),
        };
        let mut s = into.map_or(null_mut(), |(s, _)| s);
        let place: *mut fmi2FMUstate = if into.is_some() { &mut s } else { null_mut() };
        let before = s;
        // SAFETY: place is NULL or points to NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("fmi2GetFMUstate({before:?})"), || unsafe {
            fmi2GetFMUstate(c, place)
        });
        let existing = self.owned_by(into.and_then(|(_, k)| k), slot);
        if status != OK {
            if s != before {
                self.fail(format!(
                    "fmi2GetFMUstate returned {status:?} but changed the state to {s:?}"
                ));
            }
            return;
        }
        if into.is_none() {
            self.fail("fmi2GetFMUstate(NULL) returned fmi2OK".to_owned());
        }
        let values = self.values(slot);
        match existing {
            Some(k) => {
                if s != before {
                    self.fail("fmi2GetFMUstate on an existing state moved it".to_owned());
                }
                self.states[k].values = values;
            }
            None => {
                if s.is_null() || s == foreign || self.states.iter().any(|saved| saved.state == s) {
                    self.fail(format!(
                        "fmi2GetFMUstate returned fmi2OK and the state {s:?}"
                    ));
                }
                self.states.push(Saved {
                    state: s,
                    values,
                    owner: slot.unwrap(),
                });
            }
        }
    }

    fn set_state(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let (s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        // SAFETY: s is NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("fmi2SetFMUstate({s:?})"), || unsafe {
            fmi2SetFMUstate(c, s)
        });
        if k.is_none() && status != ERROR {
            self.fail(format!(
                "fmi2SetFMUstate({s:?}) of no state returned {status:?}"
            ));
        }
        if status != OK {
            return;
        }
        if let Some(saved) = k.and_then(|k| self.states[k].values.clone()) {
            let now = self.values(slot);
            if now.as_ref() != Some(&saved) {
                self.fail(format!(
                    "a restored state reads {:?}, saved with {:?}",
                    now.map(|v| v.iter().map(|&b| f64::from_bits(b)).collect::<Vec<_>>()),
                    saved.iter().map(|&b| f64::from_bits(b)).collect::<Vec<_>>()
                ));
            }
            self.report.replays += 1;
        }
    }

    fn free_state(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let null_place = source.one_in(10);
        let (mut s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let place: *mut fmi2FMUstate = if null_place { null_mut() } else { &mut s };
        // SAFETY: place is NULL or points to NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("fmi2FreeFMUstate({s:?})"), || unsafe {
            fmi2FreeFMUstate(c, place)
        });
        match (status, k) {
            (OK, _) if null_place => self.fail("fmi2FreeFMUstate(NULL) returned fmi2OK".into()),
            (OK, Some(k)) => {
                if !s.is_null() {
                    self.fail("fmi2FreeFMUstate left the pointer set".into());
                }
                self.states.swap_remove(k);
            }
            (OK, None) if !s.is_null() => {
                self.fail(format!("fmi2FreeFMUstate freed the foreign pointer {s:?}"));
            }
            _ => {}
        }
    }

    fn serialize(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let (s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let mut size = 0usize;
        // SAFETY: s is NULL, one of ours or readable foreign memory; size is valid.
        let status = self.call(
            slot,
            format!("fmi2SerializedFMUstateSize({s:?})"),
            || unsafe { fmi2SerializedFMUstateSize(c, s, &mut size) },
        );
        if k.is_some() && !c.is_null() && status != OK {
            self.fail(format!(
                "fmi2SerializedFMUstateSize of a saved state returned {status:?}"
            ));
        }
        let asked = match source.below(8) {
            0 => size.saturating_sub(1),
            1 => size + 1,
            2 => 0,
            _ => size,
        };
        let null_buffer = source.one_in(12);
        let mut buffer = vec![0u8; asked];
        let ptr = if null_buffer {
            null_mut()
        } else {
            buffer.as_mut_ptr().cast::<fmi2Byte>()
        };
        // SAFETY: ptr is NULL or holds `asked` bytes.
        let status = self.call(
            slot,
            format!("fmi2SerializeFMUstate({s:?}, {asked})"),
            || unsafe { fmi2SerializeFMUstate(c, s, ptr, asked) },
        );
        let right = k.is_some() && !c.is_null() && asked == size && (asked == 0 || !null_buffer);
        if right != (status == OK) {
            self.fail(format!(
                "fmi2SerializeFMUstate of {asked} bytes (state takes {size}) returned {status:?}"
            ));
        }
        if status == OK {
            let values = k.and_then(|k| self.states[k].values.clone());
            if self.blobs.len() >= POOL {
                let drop = source.below(POOL);
                self.blobs.swap_remove(drop);
            }
            self.blobs.push(Blob {
                bytes: buffer,
                values,
            });
        }
    }

    fn deserialize(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        // The bytes: intact, corrupted (must be refused), resealed (checksum made right again:
        // anything may happen but a crash), or nonsense.
        let (bytes, intact, values, resealed) = match self.blobs.len() {
            0 => (garbage(source), false, None, false),
            n => {
                let blob = &self.blobs[source.below(n)];
                let values = blob.values.clone();
                let mut bytes = blob.bytes.clone();
                match source.below(8) {
                    0 | 1 => (bytes, true, values, false),
                    2 => {
                        let i = source.below(bytes.len());
                        bytes[i] ^= 1 << source.below(8);
                        (bytes, false, None, false)
                    }
                    3 => {
                        let n = source.below(bytes.len());
                        bytes.truncate(n);
                        (bytes, false, None, false)
                    }
                    4 => {
                        bytes.extend((0..1 + source.below(9)).map(|_| source.word() as u8));
                        (bytes, false, None, false)
                    }
                    5 | 6 => (resealed_corruption(source, &bytes), false, None, true),
                    _ => (garbage(source), false, None, false),
                }
            }
        };
        let null_bytes = !bytes.is_empty() && source.one_in(12);
        let ptr: *const fmi2Byte = if null_bytes {
            null()
        } else {
            bytes.as_ptr().cast()
        };
        let into = match source.below(8) {
            0 => None,
            1..=3 if !self.states.is_empty() => Some(source.below(self.states.len())),
            _ if self.states.len() >= POOL => return,
            _ => Some(usize::MAX),
        };
        let mut s = match into {
            Some(k) if k != usize::MAX => self.states[k].state,
            _ => null_mut(),
        };
        let place: *mut fmi2FMUstate = if into.is_some() { &mut s } else { null_mut() };
        let before = s;
        // SAFETY: ptr is NULL or holds bytes.len() bytes; place is NULL or valid.
        let status = self.call(
            slot,
            format!(
                "fmi2DeSerializeFMUstate({} bytes, intact {intact}, resealed {resealed}, into {into:?})",
                bytes.len()
            ),
            || unsafe { fmi2DeSerializeFMUstate(c, ptr, bytes.len(), place) },
        );
        if !c.is_null() && into.is_some() && !null_bytes {
            if intact && status != OK {
                self.fail(format!("intact bytes did not deserialize: {status:?}"));
            }
            if !intact && !resealed && status != ERROR {
                self.fail(format!("corrupted bytes deserialized: {status:?}"));
            }
        }
        if status != OK {
            if s != before {
                self.fail("a refused fmi2DeSerializeFMUstate changed the state pointer".into());
            }
            return;
        }
        if resealed {
            self.report.resealed_accepted += 1;
        }
        match into {
            Some(k) if k != usize::MAX && self.owned_by(Some(k), slot).is_some() => {
                if s != before {
                    self.fail("fmi2DeSerializeFMUstate into a state moved it".into());
                }
                self.states[k].values = values;
            }
            Some(_) => {
                if s.is_null() {
                    self.fail("fmi2DeSerializeFMUstate returned fmi2OK and NULL".into());
                }
                self.states.push(Saved {
                    state: s,
                    values,
                    owner: slot.unwrap(),
                });
            }
            None => self.fail("fmi2DeSerializeFMUstate into NULL returned fmi2OK".into()),
        }
    }
}

impl Drop for Calls {
    /// Frees every saved state and every instance: a leak checker sees the harness leave
    /// nothing behind.
    fn drop(&mut self) {
        if std::thread::panicking() {
            return; // the failure is what matters; the process ends soon
        }
        for k in 0..SLOTS {
            self.release(k, k % 2 == 0);
        }
    }
}

// ---- values ------------------------------------------------------------------------------------

/// How many calls a failure message lists: `ROBUST_TRACE`, 16 by default.
pub fn trace_length() -> usize {
    static LENGTH: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *LENGTH.get_or_init(|| std::env::var("ROBUST_TRACE").map_or(16, |n| n.parse().unwrap_or(16)))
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
