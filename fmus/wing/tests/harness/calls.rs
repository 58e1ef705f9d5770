//! The call-sequence interpreter, over any [`Interface`]: shared by the randomised test
//! (`tests/random_calls.rs`, choices from a seeded xorshift generator) and the cargo-fuzz
//! targets (`fuzz/fuzz_targets/fmi2_calls.rs`, `fmi3_calls.rs`, choices from the fuzzer's
//! bytes): every choice of function and argument is drawn from a [`Source`], so one decoder
//! serves both.
//!
//! The calls go to a few instances, with sensible, nonsense and hostile arguments: unknown and
//! huge value references, NaN, infinite and huge values, NULL arrays with nonzero counts,
//! nValues that does not match (FMI 3.0), calls in the wrong state, random communication points
//! and step sizes, NULL out-arguments (FMI 3.0), FMU states saved, restored, freed, serialized
//! and deserialized from intact, corrupted and resealed bytes, instantiations asking for what
//! the FMU does not serve. Only NULL or valid buffers are passed: a dangling pointer is
//! undefined behaviour no FMU can detect.
//!
//! Checked after every call ([`Calls::call`]): no panic escapes (and, where the caller counts
//! them with [`count_panics`], none happens inside the FMU either); the status is OK, Warning,
//! Discard or Error, never Fatal or Pending; every Error leaves a new Error line in the
//! instance's log while its error category is on (and none while it is off), every Discard a
//! Discard line; no message reports an internal error. Where the outcome is known in advance,
//! it is checked too: a NULL instance, a NULL array with a nonzero count or a wrong nValues is
//! an error, a value outside its variable's range or of the independent variable is refused,
//! a value set is read back, Float64/Real values read are finite and Booleans 0 or 1, a
//! restored state reads back the values it was saved with, intact serialized bytes
//! deserialize and bytes with a changed byte do not, an accepted step lands on t + h with
//! finite values, a discarded one changes nothing.

use super::source::{
    avoiding_known_bugs, communication_point, garbage, maybe_null, near, real_for,
    resealed_corruption, special_real, step_size, Source,
};
use super::Value;
use super::{Api, Exchanged, Experiment, FmuState, Importer, Instance, Interface, Status, Step};
use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::variables;
use fmi_tandem::{Category, Kind, TandemModel};
use std::cell::Cell;
use std::collections::VecDeque;
use std::ffi::{c_char, CString};
use std::fmt::Write as _;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{null, null_mut};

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

/// How many calls a failure message lists: `ROBUST_TRACE`, 16 by default.
pub fn trace_length() -> usize {
    static LENGTH: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *LENGTH.get_or_init(|| std::env::var("ROBUST_TRACE").map_or(16, |n| n.parse().unwrap_or(16)))
}

// ---- what the harness knows of each instance ---------------------------------------------------

/// The master's model of one instance's log filter: per category of the layer, whether it is
/// on (`None`: not known, a category this harness does not know the default of).
#[derive(Debug, Clone)]
pub struct Filter(Vec<(&'static str, Option<bool>)>);

impl Filter {
    /// As after instantiation: warnings and errors on, debug events only with loggingOn.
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

    /// SetDebugLogging with known names (`logAll`, or none, standing for all).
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

/// One instance slot: the importer's side and the handle (NULL when not instantiated).
struct Slot<A: Api> {
    importer: A::Importer,
    c: Instance,
    /// Whether a logger was given at instantiation.
    logger: bool,
    filter: Filter,
}

/// A saved FMU state owned by the harness, with the values (bits of every Real variable) read
/// right after it was saved, when they could be read.
struct Saved {
    state: FmuState,
    values: Option<Vec<u64>>,
    /// The slot whose instance made it: only that instance takes it (any other refuses it as
    /// not one of its states), and freeing the instance frees it if the harness has not.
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
    /// Steps answered OK or Warning.
    pub steps: usize,
    /// States restored (SetFMUState OK) whose values were compared.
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

/// The type of an accessor: fmi2Real/fmi3Float64, fmi2Integer/fmi3Int64 (the enumerations),
/// fmi2Boolean/fmi3Boolean.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
}

/// The operations a sequence is made of; each interface lists those it draws, with weights
/// ([`Interface::OPS`]). The generic ones are performed by [`Calls::operate`], the others by
/// [`Interface::operate`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Instantiate,
    Free,
    /// fmi2SetupExperiment (where [`Api::SETUP_EXPERIMENT`]).
    Setup,
    /// EnterInitializationMode, with the experiment where the version passes it there.
    Enter,
    Exit,
    Terminate,
    Reset,
    Logging,
    Get(Type),
    Set(Type),
    GetState,
    SetState,
    FreeState,
    /// SerializedFMUStateSize alone, the size pointer sometimes NULL.
    StateSize,
    /// SerializedFMUStateSize and SerializeFMUState.
    Serialize,
    Deserialize,
    DoStep,
    /// A function this interface does not offer ([`Interface::unsupported`]).
    Unsupported,
    /// A valid way into step mode.
    Start,
    // ---- the interfaces' own ([`Interface::operate`]) ----
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2Get*Status.
    StatusQuery,
    /// fmi2GetString, fmi2SetString.
    GetString,
    SetString,
    /// fmi3EnterStepMode.
    EnterStepMode,
    /// fmi3Get/SetBinary, fmi3Get/SetClock.
    BinaryOrClock,
    /// Model Exchange: one of its functions (time, states, derivatives, event indicators,
    /// nominals, the modes), with arguments sensible, nonsense and hostile.
    Exchange,
}

/// The values of one Get or Set call, of one type.
pub enum Values<A: Api> {
    Real(Vec<f64>),
    Integer(Vec<A::Integer>),
    Boolean(Vec<A::Boolean>),
}

impl<A: Api> Values<A> {
    /// `n` values of type `ty` that the FMU has to overwrite.
    pub fn unset(ty: Type, n: usize) -> Self {
        match ty {
            Type::Real => Values::Real(vec![f64::NAN; n]),
            Type::Integer => Values::Integer(vec![Value::UNSET; n]),
            Type::Boolean => Values::Boolean(vec![Value::UNSET; n]),
        }
    }

    /// The values as the harness compares them ([`Value::as_f64`]).
    pub fn read(&self) -> Vec<f64> {
        match self {
            Values::Real(v) => v.clone(),
            Values::Integer(v) => v.iter().map(|x| x.as_f64()).collect(),
            Values::Boolean(v) => v.iter().map(|x| x.as_f64()).collect(),
        }
    }

    /// The values as they read back once set: Booleans as 0 or 1.
    pub fn set(&self) -> Vec<f64> {
        let truth = |x: f64| if x == 0.0 { 0.0 } else { 1.0 };
        match self {
            Values::Boolean(_) => self.read().into_iter().map(truth).collect(),
            _ => self.read(),
        }
    }
}

/// `nv` values of type `ty` for `vrs` (values past the value references are for no variable).
pub fn draw_values<A: Api>(source: &mut Source, ty: Type, vrs: &[u32], nv: usize) -> Values<A> {
    match ty {
        Type::Real => Values::Real(draw_reals(source, vrs, nv)),
        Type::Integer => Values::Integer((0..nv).map(|_| A::integer_value(source)).collect()),
        Type::Boolean => Values::Boolean((0..nv).map(|_| A::boolean_value(source)).collect()),
    }
}

/// Real values for `vrs`: mostly fit for their variable, sometimes odd.
pub fn draw_reals(source: &mut Source, vrs: &[u32], nv: usize) -> Vec<f64> {
    (0..nv)
        .map(|i| {
            let v = vrs
                .get(i)
                .and_then(|&vr| variables::variable::<WingFmu>(vr));
            let value = match v {
                Some(v) if !source.one_in(4) => real_for(source, v),
                _ => special_real(source),
            };
            avoiding_known_bugs(v, value)
        })
        .collect()
}

const SLOTS: usize = 3;
/// At most this many saved states and serialized blobs are kept.
const POOL: usize = 6;
/// The log of a slot is cleared between calls once it is this long.
const LOG_LINES: usize = 512;

/// A run of calls of interface `I` over [`SLOTS`] instances.
pub struct Calls<I: Interface> {
    slots: Vec<Slot<I::Api>>,
    states: Vec<Saved>,
    blobs: Vec<Blob>,
    token: CString,
    /// Memory that is no state of the FMU: the "foreign" FMU-state pointer. The FMU only
    /// compares such pointers with its own, but a bug that read one should read harmless
    /// memory rather than crash before the harness can report it.
    foreign: Vec<u64>,
    /// Value references of the Real variables (the independent variable last, where the
    /// version has one), of the enumerations, of the Booleans.
    pub reals: Vec<u32>,
    pub integers: Vec<u32>,
    pub booleans: Vec<u32>,
    /// The last calls, for the failure message.
    trace: VecDeque<String>,
    /// What the run did.
    pub report: Report,
    interface: std::marker::PhantomData<I>,
}

fn all_of(kind: fn(Kind) -> bool) -> Vec<u32> {
    WingFmu::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| kind(v.kind))
        .map(|(i, _)| i as u32)
        .collect()
}

impl<I: Interface> Default for Calls<I> {
    fn default() -> Self {
        Self::new()
    }
}

impl<I: Interface> Calls<I> {
    /// No instance yet, no saved state.
    #[must_use]
    pub fn new() -> Self {
        let words = 64;
        let mut reals = all_of(|k| k == Kind::Real);
        reals.extend(I::Api::time());
        Calls {
            slots: (0..SLOTS)
                .map(|_| Slot {
                    importer: <I::Api as Api>::Importer::new(),
                    c: null_mut(),
                    logger: false,
                    filter: Filter::at_instantiation(false),
                })
                .collect(),
            states: Vec::new(),
            blobs: Vec::new(),
            token: CString::new(variables::token::<WingFmu>()).unwrap(),
            foreign: vec![0; words],
            reals,
            integers: all_of(|k| matches!(k, Kind::Enumeration(_))),
            booleans: all_of(|k| k == Kind::Boolean),
            trace: VecDeque::new(),
            report: Report::default(),
            interface: std::marker::PhantomData,
        }
    }

    /// Runs up to `calls` operations (fewer when a fuzz input is used up).
    pub fn run(&mut self, source: &mut Source, calls: usize) {
        let total: usize = I::OPS.iter().map(|(_, w)| w).sum();
        for _ in 0..calls {
            if source.exhausted() {
                break;
            }
            let mut pick = source.below(total);
            let op = I::OPS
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

    /// The instance of `slot` (NULL for none).
    pub fn component(&self, slot: Option<usize>) -> Instance {
        slot.map_or(null_mut(), |k| self.slots[k].c)
    }

    /// Fails the run with `what` and the last calls.
    pub fn fail(&self, what: String) -> ! {
        let mut message = format!("{what}\nlast calls (oldest first):");
        for line in &self.trace {
            let _ = write!(message, "\n  {line}");
        }
        panic!("{message}");
    }

    fn traced(&mut self, line: String) {
        if self.trace.len() >= trace_length() {
            self.trace.pop_front();
        }
        self.trace.push_back(line);
    }

    /// Calls `f` (one function of the C API on `slot`'s instance, described by `what`) and
    /// checks what every call must satisfy (see the module documentation).
    pub fn call(
        &mut self,
        slot: Option<usize>,
        what: String,
        f: impl FnOnce() -> <I::Api as Api>::Status,
    ) -> Status {
        self.traced(format!("slot {slot:?}: {what}"));
        if let Some(k) = slot {
            if self.slots[k].importer.lines() > LOG_LINES {
                self.slots[k].importer.clear();
            }
        }
        let before = slot.map_or(0, |k| self.slots[k].importer.lines());
        let panics_before = panics();
        let status = match catch_unwind(AssertUnwindSafe(f)) {
            Ok(status) => I::Api::status(status),
            Err(_) => self.fail(format!("{what}: a panic escaped the C API")),
        };
        if panics() != panics_before {
            self.fail(format!(
                "{what}: panicked inside the FMU (caught at its boundary)"
            ));
        }
        self.report.calls += 1;
        match status {
            Status::Ok => self.report.ok += 1,
            Status::Warning => self.report.warning += 1,
            Status::Discard => self.report.discard += 1,
            Status::Error => self.report.error += 1,
            Status::Fatal | Status::Pending => self.fail(format!("{what} returned {status:?}")),
        }
        let c = self.component(slot);
        if c.is_null() && status != Status::Error {
            self.fail(format!("{what} on a NULL instance returned {status:?}"));
        }
        if let Some(k) = slot {
            let s = &self.slots[k];
            let new = s.importer.since(before);
            if let Some((_, _, m)) = new.iter().find(|(_, _, m)| m.contains("internal error")) {
                self.fail(format!("{what}: the FMU reported an internal error: {m}"));
            }
            let count = |wanted| new.iter().filter(|(st, _, _)| *st == wanted).count();
            if !c.is_null() && s.logger {
                let error_on = s.filter.errors() == Some(true);
                if status == Status::Error && error_on && count(Status::Error) == 0 {
                    self.fail(format!("{what} returned Error and logged nothing"));
                }
                let discard_on = s.filter.get(Category::Discard.name()) == Some(true);
                if status == Status::Discard && discard_on && count(Status::Discard) == 0 {
                    self.fail(format!("{what} returned Discard and logged nothing"));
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

    /// Calls `f`, a function that takes only the instance.
    pub fn bare(
        &mut self,
        slot: Option<usize>,
        name: &str,
        f: unsafe fn(Instance) -> <I::Api as Api>::Status,
    ) -> Status {
        let c = self.component(slot);
        // SAFETY: c is NULL or live.
        self.call(slot, name.to_owned(), || unsafe { f(c) })
    }

    /// Performs `op` on `slot`'s instance (the NULL instance for `None`).
    pub fn operate(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        let names = &<I::Api as Api>::NAMES;
        match op {
            Op::Instantiate => self.instantiate(slot, source),
            Op::Free => match slot {
                Some(k) => {
                    self.traced(format!("slot {k}: {}", names.free_instance));
                    let free_states_first = source.one_in(2);
                    self.release(k, free_states_first);
                }
                // SAFETY: NULL is ignored.
                None => unsafe { I::Api::free_instance(null_mut()) },
            },
            Op::Setup => {
                let c = self.component(slot);
                let e = self.experiment(source);
                // SAFETY: c is NULL or live.
                self.call(
                    slot,
                    format!("{}({e:?})", names.setup_experiment),
                    || unsafe { I::Api::setup_experiment(c, &e) },
                );
            }
            Op::Enter => {
                let c = self.component(slot);
                let e = if <I::Api as Api>::SETUP_EXPERIMENT {
                    Experiment::from_zero::<I::Api>(None)
                } else {
                    self.experiment(source)
                };
                let what = format!("{}({e:?})", names.enter_initialization);
                // SAFETY: c is NULL or live.
                self.call(slot, what, || unsafe {
                    I::Api::enter_initialization(c, &e)
                });
            }
            Op::Exit => self.exit(slot),
            Op::Terminate => {
                self.bare(slot, names.terminate, I::Api::terminate);
            }
            Op::Reset => {
                self.bare(slot, names.reset, I::Api::reset);
            }
            Op::Logging => self.debug_logging(slot, source),
            Op::Get(ty) => self.get(ty, slot, source),
            Op::Set(ty) => self.set(ty, slot, source),
            Op::GetState => self.get_state(slot, source),
            Op::SetState => self.set_state(slot, source),
            Op::FreeState => self.free_state(slot, source),
            Op::StateSize => self.state_size(slot, source),
            Op::Serialize => self.serialize(slot, source),
            Op::Deserialize => self.deserialize(slot, source),
            Op::DoStep => self.do_step(slot, source),
            Op::Unsupported => self.unsupported(slot, source),
            Op::Start => self.start(slot, source),
            Op::CancelStep
            | Op::StatusQuery
            | Op::GetString
            | Op::SetString
            | Op::EnterStepMode
            | Op::BinaryOrClock
            | Op::Exchange => I::operate(self, op, slot, source),
        }
    }

    /// Frees the instance of slot `k`, and before it the states it made if
    /// `free_states_first` (else freeing the instance must free them: a leak checker sees it).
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
            let status = I::Api::status(unsafe { I::Api::free_fmu_state(c, &mut saved.state) });
            if status != Status::Ok || !saved.state.is_null() {
                self.fail(format!("freeing a saved state returned {status:?}"));
            }
        }
        // SAFETY: c is NULL or a live instance of this harness, forgotten above.
        if catch_unwind(|| unsafe { I::Api::free_instance(c) }).is_err() {
            let name = <I::Api as Api>::NAMES.free_instance;
            self.fail(format!("{name}: a panic escaped"));
        }
    }

    // ---- life cycle ----------------------------------------------------------------------

    fn instantiate(&mut self, slot: Option<usize>, source: &mut Source) {
        let Some(k) = slot else { return };
        self.release(k, false);
        let token = self.token.clone();
        let before = self.slots[k].importer.lines();
        let instantiation = I::instantiation(source, &token, &self.slots[k].importer);
        let what = instantiation.what.clone();
        self.traced(format!("slot {k}: {what}"));
        let (valid, keep) = (instantiation.valid, instantiation.keep);
        let c = match catch_unwind(AssertUnwindSafe(instantiation.call)) {
            Ok(c) => c,
            Err(_) => self.fail(format!("{what}: a panic escaped")),
        };
        self.report.calls += 1;
        if c.is_null() == valid {
            self.fail(format!(
                "{what} returned {c:?} for arguments that are {}",
                if valid { "valid" } else { "invalid" }
            ));
        }
        if c.is_null() && instantiation.logger && self.slots[k].importer.lines() == before {
            self.fail(format!("{what} refused and logged nothing"));
        }
        if !c.is_null() && !keep {
            // SAFETY: live, freed once.
            unsafe { I::Api::free_instance(c) };
            return;
        }
        let s = &mut self.slots[k];
        s.c = c;
        s.logger = instantiation.logger;
        s.filter = Filter::at_instantiation(instantiation.logging_on);
    }

    /// An experiment with drawn arguments, some odd.
    fn experiment(&self, source: &mut Source) -> Experiment<<I::Api as Api>::Boolean> {
        let tolerance_defined = I::Api::boolean(source, &[0, 1, 2, -1]);
        let tolerance = special_real(source);
        let start = if source.one_in(3) {
            special_real(source)
        } else {
            0.0
        };
        let stop_defined = I::Api::boolean(source, &[0, 0, 1, 1, 7]);
        let stop = match source.below(4) {
            0 => special_real(source),
            1 => start - 1.0,
            _ => start + 0.05 + source.unit(),
        };
        Experiment {
            tolerance_defined,
            tolerance,
            start,
            stop_defined,
            stop,
        }
    }

    fn exit(&mut self, slot: Option<usize>) {
        let name = <I::Api as Api>::NAMES.exit_initialization;
        let status = self.bare(slot, name, I::Api::exit_initialization);
        if matches!(status, Status::Ok | Status::Warning) {
            self.assert_finite(slot, &format!("after {name}"));
        }
    }

    /// A valid way into step mode with parameters near their defaults (most sequences would
    /// otherwise rarely get there): instantiate if needed, reset, set, initialize.
    fn start(&mut self, slot: Option<usize>, source: &mut Source) {
        let Some(k) = slot else { return };
        let names = &<I::Api as Api>::NAMES;
        if self.slots[k].c.is_null() {
            // SAFETY: a valid token and callbacks that outlive the instance.
            let c = unsafe { I::instantiate(&self.slots[k].importer, &self.token) };
            assert!(!c.is_null());
            self.report.calls += 1;
            let s = &mut self.slots[k];
            s.c = c;
            s.logger = true;
            s.filter = Filter::at_instantiation(false);
        }
        let c = self.slots[k].c;
        self.bare(slot, names.reset, I::Api::reset);
        // The parameters and inputs, without the independent variable.
        let table = self.reals.len() - usize::from(I::Api::time().is_some());
        for _ in 0..source.below(4) {
            let vr = source.pick(&self.reals[..table]);
            let v = variables::variable::<WingFmu>(vr).unwrap();
            let Some(start) = v.start() else { continue };
            let value = near(source, v, start);
            self.set_real(slot, vr, value);
        }
        let stop = source.one_in(4).then_some(0.5);
        let e = Experiment::from_zero::<I::Api>(stop);
        if <I::Api as Api>::SETUP_EXPERIMENT {
            // SAFETY: c is live.
            self.call(slot, names.setup_experiment.into(), || unsafe {
                I::Api::setup_experiment(c, &e)
            });
        }
        // SAFETY: c is live.
        self.call(slot, names.enter_initialization.into(), || unsafe {
            I::Api::enter_initialization(c, &e)
        });
        self.exit(slot);
        if source.one_in(2) {
            let vr = 0; // V_inf
            let v = source.pick(&[5.0, 15.0, 30.0, 100.0]);
            self.set_real(slot, vr, v);
        }
    }

    /// Sets one Real on a live instance.
    fn set_real(&mut self, slot: Option<usize>, vr: u32, value: f64) {
        let c = self.component(slot);
        let what = format!("{}([{vr}], [{value:e}])", <I::Api as Api>::NAMES.set[0]);
        let values = Values::Real(vec![value]);
        // SAFETY: c is live; one value reference, one value.
        self.call(slot, what, || unsafe {
            I::Api::set(c, (&vr, 1), &values, false)
        });
    }

    fn debug_logging(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let on = I::Api::boolean(source, &[0, 1, 1, 2]);
        let known: Vec<&'static str> = Category::ALL
            .iter()
            .map(|c| c.name())
            .chain(["logAll"])
            .collect();
        let n = source.pick(&[0, 0, 1, 1, 2, 3]);
        let names: Vec<Option<CString>> = (0..n)
            .map(|_| match source.below(12) {
                0 => None,
                1 => Some(CString::new("logNonsense").unwrap()),
                2 => Some(CString::new("").unwrap()),
                _ => Some(CString::new(source.pick(&known)).unwrap()),
            })
            .collect();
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
        let name = <I::Api as Api>::NAMES.debug_logging;
        // SAFETY: array is NULL or holds n pointers, each NULL or a C string.
        let status = self.call(slot, format!("{name}({on:?}, {n}, {texts:?})"), || unsafe {
            I::Api::debug_logging(c, on, n, array)
        });
        if c.is_null() {
            return;
        }
        if valid != (status == Status::Ok) {
            self.fail(format!("{name}({on:?}, {texts:?}) returned {status:?}"));
        }
        if status == Status::Ok {
            let names: Vec<&str> = texts.iter().map(|t| t.unwrap()).collect();
            let on = on.as_f64() != 0.0;
            self.slots[slot.unwrap()].filter.switch(on, &names);
        }
    }

    // ---- values --------------------------------------------------------------------------

    fn own(&self, ty: Type) -> &[u32] {
        match ty {
            Type::Real => &self.reals,
            Type::Integer => &self.integers,
            Type::Boolean => &self.booleans,
        }
    }

    /// A list of value references, mostly of `ty`, some of other types, some unknown.
    pub fn value_references(&self, source: &mut Source, ty: Type) -> Vec<u32> {
        // Every value reference of the version: the table's, and the independent variable at
        // its own fixed number (FMI 3.0); `count` is the first past the table.
        let count = WingFmu::variables().len() as u32;
        let time = I::Api::time();
        let own = self.own(ty);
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
                3 => time.unwrap_or(count),
                4..=6 => source.below(count as usize) as u32,
                _ if n == own.len() => own[i],
                _ => source.pick(own),
            })
            .collect()
    }

    /// Reads `nv` values of type `ty` from `n` value references at `vr` (NULL values if
    /// `null`): the status and the values read.
    #[allow(clippy::too_many_arguments)]
    fn read(
        &mut self,
        slot: Option<usize>,
        what: String,
        ty: Type,
        vr: *const u32,
        n: usize,
        nv: usize,
        null: bool,
    ) -> (Status, Vec<f64>) {
        let c = self.component(slot);
        let mut values = Values::unset(ty, nv);
        // SAFETY: vr is NULL or holds n elements, the values nv.
        let status = self.call(slot, what, || unsafe {
            I::Api::get(c, (vr, n), &mut values, null)
        });
        (status, values.read())
    }

    fn get(&mut self, ty: Type, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, ty);
        let n = vrs.len();
        let nv = I::Api::n_values(source, n);
        let vr = maybe_null(source, vrs.as_ptr(), n);
        let null = nv > 0 && source.one_in(16);
        let name = <I::Api as Api>::NAMES.get[ty as usize];
        let what = format!("{name}({vrs:?}, nValues {nv}, NULL values {null})");
        let (status, values) = self.read(slot, what.clone(), ty, vr, n, nv, null);
        self.expect_refused(&what, c, status, n, nv, vr.is_null() || null);
        if status != Status::Ok {
            return;
        }
        if ty == Type::Real && values.iter().any(|x| !x.is_finite()) {
            self.fail(format!("{what} read {values:?}"));
        }
        if ty == Type::Boolean && values.iter().any(|&b| b != 0.0 && b != 1.0) {
            self.fail(format!("{what} read {values:?}, not true or false"));
        }
    }

    /// A call with a NULL array and a nonzero count, or with nValues != nValueReferences, is an
    /// error.
    fn expect_refused(
        &self,
        what: &str,
        c: Instance,
        status: Status,
        n: usize,
        nv: usize,
        null: bool,
    ) {
        if !c.is_null() && ((n > 0 && null) || n != nv) && status != Status::Error {
            self.fail(format!(
                "{what} with a NULL array or nValues != nValueReferences returned {status:?}"
            ));
        }
    }

    fn set(&mut self, ty: Type, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, ty);
        let n = vrs.len();
        let nv = I::Api::n_values(source, n);
        let values = I::set_values(source, ty, &vrs, nv);
        let vr = maybe_null(source, vrs.as_ptr(), n);
        let null = nv > 0 && source.one_in(16);
        let name = <I::Api as Api>::NAMES.set[ty as usize];
        let set = values.set();
        let what = format!("{name}({vrs:?}, {:?}, NULL values {null})", values.read());
        // SAFETY: vr is NULL or holds n elements, the values nv.
        let status = self.call(slot, what.clone(), || unsafe {
            I::Api::set(c, (vr, n), &values, null)
        });
        self.expect_refused(&what, c, status, n, nv, vr.is_null() || null);
        for (&vr, &value) in vrs.iter().zip(&set) {
            let Some(v) = variables::variable::<WingFmu>(vr) else {
                continue;
            };
            let real = ty == Type::Real && v.kind == Kind::Real;
            if real && v.check_range(value).is_some() && status != Status::Error {
                self.fail(format!(
                    "{what}: {} = {value} is outside its range, and the call returned {status:?}",
                    v.name
                ));
            }
        }
        if I::Api::time().is_some_and(|t| vrs.contains(&t)) && status != Status::Error {
            self.fail(format!(
                "{what}: setting the independent variable returned {status:?}"
            ));
        }
        if status == Status::Ok && n > 0 {
            self.read_back(ty, slot, &vrs, &set);
        }
    }

    /// After a set that succeeded: where values can be read, each variable reads back its last
    /// value set.
    fn read_back(&mut self, ty: Type, slot: Option<usize>, vrs: &[u32], set: &[f64]) {
        let (n, what) = (vrs.len(), format!("read back {vrs:?}"));
        let (status, got) = self.read(slot, what, ty, vrs.as_ptr(), n, n, false);
        if status != Status::Ok {
            return; // not readable in this state, or the parameters do not make a wing
        }
        for (i, &value) in got.iter().enumerate() {
            let last = vrs.iter().rposition(|&v| v == vrs[i]).unwrap();
            if value.to_bits() != set[last].to_bits() && !(value == 0.0 && set[last] == 0.0) {
                self.fail(format!(
                    "value reference {} was set to {} and reads back {value}",
                    vrs[i], set[last]
                ));
            }
        }
    }

    /// Reads every Real variable; `None` when they cannot be read now.
    pub fn values(&mut self, slot: Option<usize>) -> Option<Vec<u64>> {
        let vrs = self.reals.clone();
        let n = vrs.len();
        let what = format!("{}(every Real)", <I::Api as Api>::NAMES.get[0]);
        let (status, values) = self.read(slot, what, Type::Real, vrs.as_ptr(), n, n, false);
        (status == Status::Ok).then(|| values.iter().map(|x| x.to_bits()).collect())
    }

    fn assert_finite(&mut self, slot: Option<usize>, when: &str) {
        let Some(values) = self.values(slot) else {
            self.fail(format!("the values cannot be read {when}"));
        };
        for (&vr, &bits) in self.reals.iter().zip(&values) {
            let x = f64::from_bits(bits);
            if !x.is_finite() {
                let name = variables::variable::<WingFmu>(vr).map_or("time", |v| v.name);
                self.fail(format!("{name} = {x} {when}"));
            }
        }
    }

    // ---- stepping ------------------------------------------------------------------------

    /// The communication point the instance is at, `None` where it cannot be read.
    fn current_time(&mut self, slot: Option<usize>) -> Option<f64> {
        let c = self.component(slot);
        let mut t = f64::NAN;
        let what = <I::Api as Api>::NAMES.current_time.to_owned();
        // SAFETY: t is valid.
        let status = self.call(slot, what, || unsafe { I::Api::current_time(c, &mut t) });
        (status == Status::Ok).then_some(t)
    }

    fn do_step(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let now = self.current_time(slot);
        let t = communication_point(source, now);
        let h = step_size(source);
        let mut step = I::Api::draw_step(source);
        let before = if now.is_some() {
            self.values(slot)
        } else {
            None
        };
        let name = <I::Api as Api>::NAMES.do_step;
        let what = format!("{name}({t:e}, {h:e}, {step:?})");
        // SAFETY: c is NULL or live; the out-arguments NULL or valid.
        let status = self.call(slot, what.clone(), || unsafe {
            I::Api::do_step(c, t, h, &mut step)
        });
        if step.refused() && !c.is_null() && status != Status::Error {
            self.fail(format!("{what} returned {status:?}"));
        }
        if status == Status::Discard {
            // The standard's answer to a step not taken: the outputs stay at the last good
            // values, the last successful time says where.
            let after = self.values(slot);
            if after != before {
                self.fail("a discarded step changed the values".to_owned());
            }
            let last = match step.last_successful_time() {
                Some(t) => Some(t),
                None => self.current_time(slot),
            };
            if last != now {
                self.fail(format!(
                    "after a discarded step the last successful time is {last:?}, not {now:?}"
                ));
            }
            return;
        }
        if !matches!(status, Status::Ok | Status::Warning) {
            return;
        }
        self.report.steps += 1;
        if !(h.is_finite() && h > 0.0) {
            self.fail(format!("{name} accepted the step size {h}"));
        }
        let after = match step.last_successful_time() {
            Some(t) => Some(t),
            None => self.current_time(slot),
        };
        let expected = t + h;
        // NaN (not written) fails too.
        let lands = |a: f64| (a - expected).abs() <= 1e-9 * expected.abs().max(h);
        if !after.is_some_and(lands) {
            self.fail(format!(
                "after {what} the last successful time is {after:?}"
            ));
        }
        if let Some(raised) = step.raised() {
            self.fail(format!("after {what}: {raised}"));
        }
        self.assert_finite(slot, &format!("after an accepted {name}"));
    }

    fn unsupported(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let which = source.below(I::UNSUPPORTED);
        let n = source.pick(&[0, 2]);
        // SAFETY: c is NULL or live; the interface passes arrays valid for n.
        let status = self.call(slot, format!("unsupported function {which}"), || unsafe {
            I::unsupported(c, which, n)
        });
        // The derivative functions are offered (outputs with respect to inputs): with no
        // value references they have nothing to refuse.
        if status != Status::Error && !(which < I::DERIVATIVES && n == 0) {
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
    fn state_argument(&mut self, source: &mut Source) -> (FmuState, Option<usize>) {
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
        let name = <I::Api as Api>::NAMES.fmu_state[0];
        let foreign: FmuState = self.foreign.as_mut_ptr().cast();
        // Into an existing state, a new one (NULL), the foreign pointer, or no place at all.
        let into = match source.below(8) {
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
        let place: *mut FmuState = if into.is_some() { &mut s } else { null_mut() };
        let before = s;
        // SAFETY: place is NULL or points to NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("{name}({before:?})"), || unsafe {
            I::Api::get_fmu_state(c, place)
        });
        if status != Status::Ok {
            if s != before {
                self.fail(format!(
                    "{name} returned {status:?} but changed the state to {s:?}"
                ));
            }
            return;
        }
        let Some((_, existing)) = into else {
            self.fail(format!("{name}(NULL) returned OK"));
        };
        let values = self.values(slot);
        match self.owned_by(existing, slot) {
            Some(k) => {
                if s != before {
                    self.fail(format!("{name} on an existing state moved it"));
                }
                self.states[k].values = values;
            }
            None => {
                if s.is_null() || s == foreign || self.states.iter().any(|saved| saved.state == s) {
                    self.fail(format!("{name} returned OK and the state {s:?}"));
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
        let name = <I::Api as Api>::NAMES.fmu_state[1];
        let (s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        // SAFETY: s is NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("{name}({s:?})"), || unsafe {
            I::Api::set_fmu_state(c, s)
        });
        if k.is_none() && status != Status::Error {
            self.fail(format!("{name}({s:?}) of no state returned {status:?}"));
        }
        if status != Status::Ok {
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
        let name = <I::Api as Api>::NAMES.fmu_state[2];
        let null_place = source.one_in(10);
        let (mut s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let place: *mut FmuState = if null_place { null_mut() } else { &mut s };
        // SAFETY: place is NULL or points to NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("{name}({s:?})"), || unsafe {
            I::Api::free_fmu_state(c, place)
        });
        match (status, k) {
            (Status::Ok, _) if null_place => self.fail(format!("{name}(NULL) returned OK")),
            (Status::Ok, Some(k)) => {
                if !s.is_null() {
                    self.fail(format!("{name} left the pointer set"));
                }
                self.states.swap_remove(k);
            }
            (Status::Ok, None) if !s.is_null() => {
                self.fail(format!("{name} freed the foreign pointer {s:?}"));
            }
            _ => {}
        }
    }

    /// SerializedFMUStateSize of a state argument, into `size` or a NULL pointer; the status
    /// must be OK exactly for a state of the instance and a size pointer.
    fn size_of(
        &mut self,
        slot: Option<usize>,
        s: FmuState,
        k: Option<usize>,
        size: Option<&mut usize>,
    ) -> Status {
        let c = self.component(slot);
        let name = <I::Api as Api>::NAMES.fmu_state[3];
        let null_size = size.is_none();
        let size_ptr: *mut usize = size.map_or(null_mut(), |s| s as *mut usize);
        let what = format!("{name}({s:?}, NULL size {null_size})");
        // SAFETY: s is NULL, one of ours or readable foreign memory; size_ptr NULL or valid.
        let status = self.call(slot, what.clone(), || unsafe {
            I::Api::state_size(c, s, size_ptr)
        });
        if (k.is_some() && !c.is_null() && !null_size) != (status == Status::Ok) {
            self.fail(format!("{what} returned {status:?}"));
        }
        status
    }

    fn state_size(&mut self, slot: Option<usize>, source: &mut Source) {
        let (s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let mut size = usize::MAX;
        let size = (!source.one_in(8)).then_some(&mut size);
        self.size_of(slot, s, k, size);
    }

    fn serialize(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let (s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let mut size = 0usize;
        let null_size = I::null_size(source);
        self.size_of(slot, s, k, (!null_size).then_some(&mut size));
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
            buffer.as_mut_ptr()
        };
        let name = <I::Api as Api>::NAMES.fmu_state[4];
        // SAFETY: ptr is NULL or holds `asked` bytes.
        let status = self.call(slot, format!("{name}({s:?}, {asked})"), || unsafe {
            I::Api::serialize(c, s, ptr, asked)
        });
        let right = k.is_some()
            && !c.is_null()
            && !null_size
            && asked == size
            && (asked == 0 || !null_buffer);
        if right != (status == Status::Ok) {
            self.fail(format!(
                "{name} of {asked} bytes (state takes {size}) returned {status:?}"
            ));
        }
        if status == Status::Ok {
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
        let name = <I::Api as Api>::NAMES.fmu_state[5];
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
        let ptr: *const u8 = if null_bytes { null() } else { bytes.as_ptr() };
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
        let place: *mut FmuState = if into.is_some() { &mut s } else { null_mut() };
        let before = s;
        let what = format!(
            "{name}({} bytes, intact {intact}, resealed {resealed}, into {into:?})",
            bytes.len()
        );
        // SAFETY: ptr is NULL or holds bytes.len() bytes; place is NULL or valid.
        let status = self.call(slot, what, || unsafe {
            I::Api::deserialize(c, ptr, bytes.len(), place)
        });
        if !c.is_null() && into.is_some() && !null_bytes {
            if intact && status != Status::Ok {
                self.fail(format!("intact bytes did not deserialize: {status:?}"));
            }
            if !intact && !resealed && status != Status::Error {
                self.fail(format!("corrupted bytes deserialized: {status:?}"));
            }
        }
        if status != Status::Ok {
            if s != before {
                self.fail(format!("a refused {name} changed the state pointer"));
            }
            return;
        }
        if resealed {
            self.report.resealed_accepted += 1;
        }
        match into {
            Some(k) if k != usize::MAX && self.owned_by(Some(k), slot).is_some() => {
                if s != before {
                    self.fail(format!("{name} into a state moved it"));
                }
                self.states[k].values = values;
            }
            Some(_) => {
                if s.is_null() {
                    self.fail(format!("{name} returned OK and NULL"));
                }
                self.states.push(Saved {
                    state: s,
                    values,
                    owner: slot.unwrap(),
                });
            }
            None => self.fail(format!("{name} into NULL returned OK")),
        }
    }
}

impl<I: Interface> Drop for Calls<I> {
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

/// [`Op::Exchange`]: one Model Exchange function with drawn arguments. Counts mostly right (12
/// states, 12 event indicators), sometimes not; arrays sometimes NULL; states and times
/// sometimes not finite. What an accepted evaluation returns must be finite (the FMU refuses
/// states it cannot evaluate rather than pass on NaN), and the wing asks for no step event.
pub fn exchange<I: Interface>(calls: &mut Calls<I>, slot: Option<usize>, source: &mut Source) {
    let c = calls.component(slot);
    let which = source.below(10);
    let count = |source: &mut Source, right: usize| match source.below(8) {
        0 => 0,
        1 => right + 1,
        _ => right,
    };
    let (nx, nz) = (count(source, 12), count(source, 12));
    let null_array = source.one_in(12);
    let value = |source: &mut Source, scale: f64| {
        if source.one_in(10) {
            special_real(source)
        } else {
            scale * (2.0 * source.unit() - 1.0)
        }
    };
    // Room for the longest count drawn: 12 indicators and one more.
    let mut x = [0.0f64; 13];
    for v in &mut x {
        *v = value(source, 0.05);
    }
    let t = value(source, 1.0);
    let px = if null_array {
        null_mut()
    } else {
        x.as_mut_ptr()
    };
    let arrays = [
        Exchanged::Derivatives,
        Exchanged::EventIndicators,
        Exchanged::States,
        Exchanged::Nominals,
    ];
    let name = <I::Api as Api>::EXCHANGE_NAMES[which];
    let what = format!("{name}(nx {nx}, nz {nz}, t {t}, NULL {null_array})");
    let mut asked = false;
    // SAFETY: c is NULL or live; every array is NULL or holds 11 values (more than any count).
    let status = calls.call(slot, what.clone(), || unsafe {
        match which {
            0 => I::Api::enter_event_mode(c),
            1 => I::Api::event_iteration(c, null_array),
            2 => I::Api::enter_continuous_time_mode(c),
            3 => I::Api::completed_integrator_step(c, &mut asked),
            4 => I::Api::set_time(c, t),
            5 => I::Api::set_continuous_states(c, px, nx),
            6 => I::Api::get_exchanged(c, arrays[0], px, nx),
            7 => I::Api::get_exchanged(c, arrays[1], px, nz),
            8 => I::Api::get_exchanged(c, arrays[2], px, nx),
            _ => I::Api::get_exchanged(c, arrays[3], px, nx),
        }
    });
    if matches!(status, Status::Ok | Status::Warning) && which >= 6 && !null_array {
        let n = if which == 7 { nz } else { nx };
        if let Some(v) = x[..n].iter().find(|v| !v.is_finite()) {
            calls.fail(format!("{what} returned OK with {v}"));
        }
    }
    if status == Status::Ok && asked {
        calls.fail(format!("{what}: asked for a step event or termination"));
    }
}
