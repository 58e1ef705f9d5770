//! One test harness for every FMI version and interface of the wing FMU, called through the
//! FMU crate's rlib as the packaged binary would be: the random/fuzz call-sequence interpreter
//! ([`calls`]: `tests/random_calls.rs` and the cargo-fuzz targets of `fuzz/`) and the walk of
//! every function through every life-cycle state against the standards' tables
//! ([`state_machine`]: `tests/state_machine.rs`). Both are written once, over two small traits:
//!
//! - [`Api`], one FMI version's C API (`fmi2Functions.h`, `fmi3Functions.h`), as thin as the
//!   header: each method one call of the export, with the version's own status
//!   ([`Api::Status`]), instances and FMU states as raw pointers, arrays as the C API takes
//!   them (so that NULL arrays and counts that do not match can be passed). Besides: how its
//!   arguments are drawn where the versions differ (an `fmi2Boolean` is a C int, an
//!   `fmi3Boolean` a C bool; FMI 3.0 passes nValues), the standard's state table as data
//!   ([`Interface::TABLE`]) and every function of the header with valid arguments
//!   ([`Api::every_function`]). [`fmi2::Fmi2`], [`fmi3::Fmi3`].
//! - [`Interface`], one interface of one version: how its instances are made, the operations a
//!   random sequence is drawn from ([`Interface::OPS`], with weights) and its own ones, what it
//!   does not offer, and the paths into its states ([`Interface::PATHS`]).
//!   [`fmi2::Fmi2Cs`], [`fmi3::Fmi3Cs`] (co-simulation), [`fmi2::Fmi2Me`], [`fmi3::Fmi3Me`]
//!   (Model Exchange, with their own tables: Event Mode and Continuous-Time Mode).
//!
//! [`source`]: where the choices come from (a seeded generator or a fuzz input) and the hostile
//! values drawn from them. A test binary using this module declares `master2` and `master3`
//! beside it (the importers' sides of the C APIs, shared with the other tests).
//!
//! # Model Exchange
//!
//! [`fmi2::Fmi2Me`] and [`fmi3::Fmi3Me`] are the Model Exchange interfaces: their own tables
//! ([`fmi2::ME_TABLE`], [`fmi3::ME_TABLE`], with the standards' Event Mode and Continuous-Time
//! Mode), paths into those states ([`Path::ContinuousTime`], [`Path::TerminatedAtEvent`]), and
//! [`Op::Exchange`]: the Model Exchange functions with drawn arguments (counts right or not,
//! NULL arrays, states and times not finite), whose accepted evaluations must be finite.
//!
//! # Adding an interface
//!
//! 1. States: [`State`] is the layer's own `LifeState` (as its messages name them); a new one
//!    needs a column in the interface's `TABLE`, written out from the standard, never taken
//!    from the layer's (`fmi-tandem/src/state_machine.rs`). The functions of the other interfaces are
//!    marked allowed everywhere: an instance answers them as not supported.
//! 2. Functions the generic code calls become methods of [`Api`], one line each.
//! 3. Paths: a [`Path`] for each new way into a state, followed in [`Fixture::new`], and arms
//!    of [`Fixture::still_works`] for the new states.
//! 4. Operations: the generic ones into [`Op`] and [`Calls::operate`]; one interface's own
//!    into its [`Interface::operate`].
//! 5. A type implementing [`Interface`]: `NAME`, `OPS`, `TABLE`, `PATHS`, `instantiation`,
//!    `instantiate`, `UNSUPPORTED`, `DERIVATIVES` and `unsupported`.
//! 6. Tests: `over_seeds::<I>()` in `tests/random_calls.rs`, `walk::<I>()` in
//!    `tests/state_machine.rs`, and a fuzz target in `fuzz/` like `fmi2_calls.rs`.

#![allow(dead_code)]

/// Rows of [`Api::every_function`] for `$api`: each `function(the arguments after the
/// instance)`, called on the fixture `$f`.
macro_rules! plain_calls {
    ($api:ty, $f:ident: $($function:ident($($arg:expr),*)),* $(,)?) => {
        vec![$((
            stringify!($function),
            // SAFETY: a live instance, arrays valid for their counts.
            (|$f: &mut Fixture<$api>| <$api as Api>::status(unsafe {
                $function($f.c $(, $arg)*)
            })) as Call<$api>,
        )),*]
    };
}

pub mod calls;
pub mod fmi2;
pub mod fmi3;
pub mod source;
pub mod state_machine;

// Each test binary uses some of them.
#[allow(unused_imports)]
pub use calls::{Calls, Op, Report, Type, Values};
#[allow(unused_imports)]
pub use source::Source;
#[allow(unused_imports)]
pub use state_machine::{Fixture, Path, State, Table};

use std::ffi::{c_char, c_void, CStr};
use std::fmt::Debug;

/// The arrays a Model Exchange instance fills.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exchanged {
    Derivatives,
    EventIndicators,
    States,
    Nominals,
}

/// An instance (`fmi2Component`, `fmi3Instance`), NULL when there is none.
pub type Instance = *mut c_void;

/// A saved FMU state (`fmi2FMUstate`, `fmi3FMUState`).
pub type FmuState = *mut c_void;

/// Value references as the accessors take them: the array (NULL or holding `n` of them) and
/// nValueReferences, `n`, which the harness passes as drawn, right or not.
pub type References = (*const u32, usize);

/// A status of either version, as the harness judges it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    /// FMI 2.0 only.
    Pending,
}

/// A function of [`Api::every_function`]: one call with valid arguments on a fixture.
pub type Call<A> = fn(&mut Fixture<A>) -> Status;

/// One FMI version's C API (see the module documentation). Every `unsafe` method takes NULL
/// or pointers valid for the counts given.
pub trait Api: Sized + 'static {
    /// "FMI 2.0".
    const NAME: &'static str;
    /// The names of the functions the generic code calls, as the header spells them.
    const NAMES: Names;
    /// Whether the experiment is set up by a call of its own (fmi2SetupExperiment) rather than
    /// passed to EnterInitializationMode.
    const SETUP_EXPERIMENT: bool;

    /// `fmi2Status`, `fmi3Status`.
    type Status: Copy + Debug + PartialEq;
    /// `fmi2Boolean` (a C int: any value can be passed), `fmi3Boolean` (a C bool).
    type Boolean: Value;
    /// `fmi2Integer`, `fmi3Int64`: the accessor of the enumerations.
    type Integer: Value;
    /// The importer's side of an instance: its callbacks and what it logged.
    type Importer: Importer;
    /// What a step takes besides the communication point and step size.
    type Step: Step;

    fn status(status: Self::Status) -> Status;
    /// The value reference of the independent variable, where the version has one (FMI 3.0:
    /// `time`, the first after the table's).
    fn time() -> Option<u32>;

    // ---- arguments drawn where the versions differ --------------------------------------

    /// A Boolean argument: FMI 2.0 one of `ints` (some neither fmi2True nor fmi2False), FMI
    /// 3.0 true or false.
    fn boolean(source: &mut Source, ints: &[i32]) -> Self::Boolean;
    fn from_bool(b: bool) -> Self::Boolean;
    /// A Boolean value to set.
    fn boolean_value(source: &mut Source) -> Self::Boolean;
    /// An Integer value to set.
    fn integer_value(source: &mut Source) -> Self::Integer;
    /// nValues for `n` value references: FMI 3.0 mostly `n`, sometimes not; FMI 2.0 has no
    /// such argument (`n`, nothing drawn).
    fn n_values(source: &mut Source, n: usize) -> usize;
    fn draw_step(source: &mut Source) -> Self::Step;

    // ---- the functions ------------------------------------------------------------------

    unsafe fn free_instance(c: Instance);
    /// fmi2SetupExperiment (called only where [`Api::SETUP_EXPERIMENT`]).
    unsafe fn setup_experiment(c: Instance, e: &Experiment<Self::Boolean>) -> Self::Status;
    /// FMI 2.0 ignores the experiment.
    unsafe fn enter_initialization(c: Instance, e: &Experiment<Self::Boolean>) -> Self::Status;
    unsafe fn exit_initialization(c: Instance) -> Self::Status;
    unsafe fn terminate(c: Instance) -> Self::Status;
    unsafe fn reset(c: Instance) -> Self::Status;
    /// `n` category names from `names`.
    unsafe fn debug_logging(
        c: Instance,
        on: Self::Boolean,
        n: usize,
        names: *const *const c_char,
    ) -> Self::Status;
    /// Get{Type} of the values' type for `vrs`, nValues the number of values, written into
    /// them (or NULL if `null`).
    unsafe fn get(c: Instance, vrs: References, v: &mut Values<Self>, null: bool) -> Self::Status;
    /// Set{Type} of the values' type.
    unsafe fn set(c: Instance, vrs: References, v: &Values<Self>, null: bool) -> Self::Status;
    unsafe fn get_fmu_state(c: Instance, s: *mut FmuState) -> Self::Status;
    unsafe fn set_fmu_state(c: Instance, s: FmuState) -> Self::Status;
    unsafe fn free_fmu_state(c: Instance, s: *mut FmuState) -> Self::Status;
    unsafe fn state_size(c: Instance, s: FmuState, size: *mut usize) -> Self::Status;
    unsafe fn serialize(c: Instance, s: FmuState, bytes: *mut u8, size: usize) -> Self::Status;
    unsafe fn deserialize(c: Instance, b: *const u8, size: usize, s: *mut FmuState)
        -> Self::Status;
    unsafe fn do_step(c: Instance, t: f64, h: f64, step: &mut Self::Step) -> Self::Status;
    /// The communication point the instance is at (fmi2GetRealStatus(fmi2LastSuccessfulTime),
    /// fmi3GetFloat64(time)).
    unsafe fn current_time(c: Instance, t: *mut f64) -> Self::Status;

    /// Model Exchange: fmi2EnterEventMode, fmi3EnterEventMode.
    unsafe fn enter_event_mode(c: Instance) -> Self::Status;
    /// Model Exchange: one event iteration (fmi2NewDiscreteStates, fmi3UpdateDiscreteStates).
    unsafe fn update_discrete_states(c: Instance) -> Self::Status {
        Self::event_iteration(c, false)
    }
    /// An event iteration whose first out-argument is NULL when `null`.
    unsafe fn event_iteration(c: Instance, null: bool) -> Self::Status;
    /// Model Exchange: EnterContinuousTimeMode.
    unsafe fn enter_continuous_time_mode(c: Instance) -> Self::Status;
    /// Model Exchange: CompletedIntegratorStep; `asked` says whether it asked for an event or
    /// for termination.
    unsafe fn completed_integrator_step(c: Instance, asked: &mut bool) -> Self::Status;
    unsafe fn set_time(c: Instance, t: f64) -> Self::Status;
    unsafe fn set_continuous_states(c: Instance, x: *const f64, n: usize) -> Self::Status;
    /// One of the Model Exchange arrays ([`Exchanged`]) into the `n` values at `x`.
    unsafe fn get_exchanged(c: Instance, what: Exchanged, x: *mut f64, n: usize) -> Self::Status;
    /// The names of the Model Exchange functions [`calls::exchange`] calls, in its order:
    /// enter event mode, event iteration, enter continuous-time mode, completed integrator
    /// step, set time, set states, then the [`Exchanged`] arrays.
    const EXCHANGE_NAMES: [&'static str; 10];

    /// Every function of the header that takes an instance, by its name in [`Interface::TABLE`],
    /// with valid arguments (no NULL pointers, counts of 0 where that is simplest), but those
    /// called alike in every version ([`state_machine::common_functions`]).
    fn every_function() -> Vec<(&'static str, Call<Self>)>;
}

/// One interface of one FMI version (see the module documentation).
pub trait Interface: Sized + 'static {
    type Api: Api;
    /// "FMI 2.0 co-simulation".
    const NAME: &'static str;
    /// The operations a random sequence is made of, with their weights. The order is part of
    /// the choices: changing it changes what every seed replays.
    const OPS: &'static [(Op, usize)];
    /// How many functions [`Interface::unsupported`] knows.
    const UNSUPPORTED: usize;
    /// How many of them, first in its numbering, are derivative functions: offered, so that
    /// with no value references (n = 0) they have nothing to refuse.
    const DERIVATIVES: usize;
    /// How a fresh instance is brought into each state of the interface, and the state it ends
    /// in: the columns of the state-machine walk.
    const PATHS: &'static [(Path, State)];
    /// The standard's state table of this interface (FMI 2.0 has one per interface, FMI 3.0
    /// one per interface's states).
    const TABLE: Table;

    /// An instantiation with arguments drawn from `source`: some invalid, some asking for what
    /// this FMU does not serve.
    fn instantiation<'a>(
        source: &mut Source,
        token: &'a CStr,
        importer: &<Self::Api as Api>::Importer,
    ) -> Instantiation<'a>;

    /// A valid instantiation, logging off.
    unsafe fn instantiate(importer: &<Self::Api as Api>::Importer, token: &CStr) -> Instance;

    /// Function `which` of what this interface does not offer, with arrays of `n`.
    unsafe fn unsupported(c: Instance, which: usize, n: usize) -> <Self::Api as Api>::Status;

    /// An operation of [`Interface::OPS`] that [`Calls::operate`] leaves to the interface.
    fn operate(calls: &mut Calls<Self>, op: Op, slot: Option<usize>, source: &mut Source) {
        let _ = (calls, slot, source);
        panic!("{op:?} is no operation of {}", Self::NAME);
    }

    /// Whether a Serialize operation passes a NULL size pointer this time.
    fn null_size(source: &mut Source) -> bool {
        source.one_in(10)
    }

    /// The values a Set operation passes: `nv` of type `ty` for `vrs`.
    fn set_values(source: &mut Source, ty: Type, vrs: &[u32], nv: usize) -> Values<Self::Api> {
        calls::draw_values(source, ty, vrs, nv)
    }
}

/// An instantiation drawn by [`Interface::instantiation`], not made yet.
pub struct Instantiation<'a> {
    /// The call and its arguments, for the trace.
    pub what: String,
    /// Whether the arguments are valid: an instance must be made exactly if they are.
    pub valid: bool,
    /// Whether a logger is given.
    pub logger: bool,
    pub logging_on: bool,
    /// Whether an instance made is of this interface, kept (else freed at once).
    pub keep: bool,
    pub call: Box<dyn FnOnce() -> Instance + 'a>,
}

/// The experiment (fmi2SetupExperiment, fmi3EnterInitializationMode).
#[derive(Debug, Clone, Copy)]
pub struct Experiment<B> {
    pub tolerance_defined: B,
    pub tolerance: f64,
    pub start: f64,
    pub stop_defined: B,
    pub stop: f64,
}

impl<B: Value> Experiment<B> {
    /// From t = 0, without a tolerance, to `stop` if given.
    pub fn from_zero<A: Api<Boolean = B>>(stop: Option<f64>) -> Self {
        Experiment {
            tolerance_defined: A::from_bool(false),
            tolerance: 0.0,
            start: 0.0,
            stop_defined: A::from_bool(stop.is_some()),
            stop: stop.unwrap_or(0.0),
        }
    }
}

/// The names of the functions the generic code calls, as the header spells them.
pub struct Names {
    pub free_instance: &'static str,
    pub setup_experiment: &'static str,
    pub enter_initialization: &'static str,
    pub exit_initialization: &'static str,
    pub terminate: &'static str,
    pub reset: &'static str,
    pub debug_logging: &'static str,
    /// By [`Type`]: Real, Integer, Boolean.
    pub get: [&'static str; 3],
    pub set: [&'static str; 3],
    /// Get, Set, Free, SerializedSize, Serialize, Deserialize.
    pub fmu_state: [&'static str; 6],
    pub do_step: &'static str,
    pub current_time: &'static str,
}

/// A value of an accessor's array.
pub trait Value: Copy + Debug + 'static {
    /// What an output array holds before a call: a value the FMU has to overwrite.
    const UNSET: Self;
    /// As the harness compares values (a C bool as 0 or 1, an `fmi2Boolean` as it is).
    fn as_f64(self) -> f64;
}

impl Value for f64 {
    const UNSET: Self = f64::NAN;
    fn as_f64(self) -> f64 {
        self
    }
}

impl Value for i32 {
    const UNSET: Self = i32::MIN;
    fn as_f64(self) -> f64 {
        f64::from(self)
    }
}

impl Value for i64 {
    const UNSET: Self = i64::MIN;
    fn as_f64(self) -> f64 {
        self as f64
    }
}

impl Value for bool {
    const UNSET: Self = false;
    fn as_f64(self) -> f64 {
        f64::from(u8::from(self))
    }
}

/// The importer's side of instances (`master2::Master`, `master3::Importer`): what the FMU
/// logged, as (status, category, message).
pub trait Importer {
    fn new() -> Self;
    /// How many lines were logged so far.
    fn lines(&self) -> usize;
    /// The lines logged after the first `n`.
    fn since(&self, n: usize) -> Vec<(Status, String, String)>;
    /// Forgets what was logged (long random runs would otherwise keep every line).
    fn clear(&self);
    fn messages(&self) -> Vec<String> {
        self.since(0).into_iter().map(|(_, _, m)| m).collect()
    }
}

/// What a step takes besides the communication point and step size (FMI 2.0:
/// noSetFMUStatePriorToCurrentPoint; FMI 3.0: that and the out-arguments, which it holds
/// after the call). The default: valid, noSetFMUStatePriorToCurrentPoint true.
pub trait Step: Debug + Default {
    /// Whether the FMU must refuse them (FMI 3.0: a NULL out-argument).
    fn refused(&self) -> bool {
        false
    }
    /// lastSuccessfulTime as the step wrote it (FMI 3.0); `None` where the master asks for it
    /// (FMI 2.0).
    fn last_successful_time(&self) -> Option<f64> {
        None
    }
    /// What an accepted step wrote that it must not have, described.
    fn raised(&self) -> Option<String> {
        None
    }
}

/// `v`'s elements, or NULL.
fn out<T>(v: &mut [T], null: bool) -> *mut T {
    if null {
        std::ptr::null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// `v`'s elements, or NULL.
fn ins<T>(v: &[T], null: bool) -> *const T {
    if null {
        std::ptr::null()
    } else {
        v.as_ptr()
    }
}
