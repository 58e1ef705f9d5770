//! Every function of a version's header in every life-cycle state an instance of an interface
//! can reach ([`walk`]), checked against the standard's table ([`Api::TABLE`]), written out
//! from the standard itself ([`Interface::TABLE`]), independently of the layer's table
//! (`fmi-tandem/src/state_machine.rs`):
//!
//! - a call the table allows is not refused as an illegal call sequence (it may still fail for
//!   a reason of its own, such as a function this FMU does not offer);
//! - a call it does not allow returns Error, logs "`f`: Illegal call sequence (`f` is not
//!   allowed in state `S`)", and leaves the instance as it was: its serialized FMU state is
//!   the same byte for byte, and it still does what its state allows
//!   ([`Fixture::still_works`]: steps, initializes, reports the last successful time, resets).
//!
//! Each function is called on a fresh instance brought into the state ([`Fixture::new`]), with
//! valid arguments ([`common_functions`], through [`Api`], and the version's own
//! [`Api::every_function`]).

use super::{Api, Call, Experiment, FmuState, Importer, Instance, Interface, Status, Type, Values};
use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::variables;
use std::ffi::CString;
use std::ptr::null_mut;

fn vr(name: &str) -> u32 {
    variables::value_reference::<WingFmu>(name).unwrap()
}

/// The life-cycle states an instance can be in: the layer's own, which its messages name, so
/// that a state the layer gains breaks the exhaustive match of [`Fixture::still_works`] until
/// the harness knows it. What each state allows stays the harness's own ([`Table`]).
pub use fmi_tandem::LifeState as State;

/// How a fresh instance is brought into a state ([`Fixture::new`]); the interface says which
/// state each ends in ([`Interface::PATHS`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Path {
    /// As instantiated.
    Instantiated,
    /// Into initialization mode (with the experiment set up from t = 0).
    InitializationMode,
    /// Initialized.
    Initialized,
    /// Initialized with so small an internal step that a step of 10 s takes more than the
    /// substeps a step may take: discarded.
    AfterDiscard,
    /// Initialized, one step, terminated.
    Terminated,
    /// Initialization refused: the c.g. so far aft that the mass matrix is indefinite.
    InitializationFailed,
    /// Model Exchange: initialized, one event iteration, into Continuous-Time Mode.
    ContinuousTime,
    /// Model Exchange: initialized and terminated (from Event Mode).
    TerminatedAtEvent,
}

/// A standard's state table, as data: which function is allowed in which of its states.
pub struct Table {
    /// The standard's states, one column each, with the [`State`]s that answer as it (FMI 3.0:
    /// the layer's Error state answers as Terminated).
    pub columns: &'static [(&'static str, &'static [State])],
    /// One row per line: one or more function names, then a mark per column, `x` allowed,
    /// `.` not. Empty lines and lines starting with `#` are no rows.
    pub rows: &'static str,
}

/// A row of a [`Table`]: its functions and cells.
type Row = (Vec<&'static str>, Vec<bool>);

impl Table {
    /// The rows, or what is wrong with a line.
    fn parse(&self) -> Vec<Result<Row, String>> {
        let lines = self.rows.lines().map(str::trim);
        let rows = lines.filter(|line| !line.is_empty() && !line.starts_with('#'));
        rows.map(|line| {
            let words: Vec<&str> = line.split_whitespace().collect();
            let (names, marks) = words.split_at(words.len().saturating_sub(self.columns.len()));
            let cells: Option<Vec<bool>> = marks
                .iter()
                .map(|&m| (m == "x" || m == ".").then_some(m == "x"))
                .collect();
            match cells {
                Some(cells) if !names.is_empty() && names.iter().all(|n| n.starts_with("fmi")) => {
                    Ok((names.to_vec(), cells))
                }
                _ => Err(format!(
                    "not a row of {} columns: {line:?}",
                    self.columns.len()
                )),
            }
        })
        .collect()
    }

    /// What is wrong with the table itself: a line that is no row, a function in two rows, a
    /// state in two columns.
    #[must_use]
    pub fn problems(&self) -> Vec<String> {
        let mut problems: Vec<String> = self.parse().into_iter().filter_map(Result::err).collect();
        let mut functions = self.functions();
        functions.sort_unstable();
        for pair in functions.windows(2).filter(|pair| pair[0] == pair[1]) {
            problems.push(format!("{} is in two rows", pair[0]));
        }
        for (k, (_, states)) in self.columns.iter().enumerate() {
            for state in *states {
                if self.columns[k + 1..].iter().any(|(_, s)| s.contains(state)) {
                    problems.push(format!("{state:?} is in two columns"));
                }
            }
        }
        problems
    }

    /// Every function with a row.
    #[must_use]
    pub fn functions(&self) -> Vec<&'static str> {
        let rows = self.parse().into_iter().flatten();
        rows.flat_map(|(names, _)| names).collect()
    }

    /// Whether the standard allows `function` in `state`.
    #[must_use]
    pub fn allows(&self, function: &str, state: State) -> bool {
        let Some(column) = self.columns.iter().position(|(_, s)| s.contains(&state)) else {
            panic!("{state:?} has no column in the table");
        };
        let mut rows = self.parse().into_iter().flatten();
        match rows.find(|(names, _)| names.contains(&function)) {
            Some((_, cells)) => cells[column],
            None => panic!("{function} has no row in the table"),
        }
    }
}

/// One instance of version `A` in a known state, with the communication point it is at.
pub struct Fixture<A: Api> {
    /// The instance (NULL once freed by the function under test); freed on drop, before the
    /// importer whose log it writes to.
    pub c: Instance,
    pub importer: A::Importer,
    pub time: f64,
}

impl<A: Api> Drop for Fixture<A> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance of this fixture, freed once.
            unsafe { A::free_instance(self.c) }
        }
    }
}

impl<A: Api> Fixture<A> {
    /// A fresh instance of interface `I`, brought along `path`.
    pub fn new<I: Interface<Api = A>>(path: Path) -> Self {
        let importer = A::Importer::new();
        let token = CString::new(variables::token::<WingFmu>()).unwrap();
        // SAFETY: a valid token; the importer outlives the instance (see Drop).
        let c = unsafe { I::instantiate(&importer, &token) };
        assert!(!c.is_null(), "instantiates: {:?}", importer.messages());
        let mut f = Fixture {
            c,
            importer,
            time: 0.0,
        };
        match path {
            Path::Instantiated => {}
            Path::InitializationMode => assert_eq!(f.enter_initialization(), Status::Ok),
            Path::Initialized => assert_eq!(f.initialize(), Status::Ok),
            Path::AfterDiscard => {
                // More than the 10^6 substeps a step may take: discarded.
                assert_eq!(f.set_real("h_internal", 1e-6), Status::Ok);
                assert_eq!(f.initialize(), Status::Ok);
                assert_eq!(f.step(0.0, 10.0), Status::Discard);
            }
            Path::Terminated => {
                assert_eq!(f.initialize(), Status::Ok);
                assert_eq!(f.step(0.0, 0.01), Status::Ok);
                // SAFETY: live.
                assert_eq!(A::status(unsafe { A::terminate(f.c) }), Status::Ok);
                f.time = 0.01;
            }
            Path::InitializationFailed => {
                assert_eq!(f.set_real("r", 0.5), Status::Ok);
                assert_eq!(f.initialize(), Status::Error);
            }
            Path::ContinuousTime => {
                assert_eq!(f.initialize(), Status::Ok);
                // SAFETY: live.
                unsafe {
                    assert_eq!(A::status(A::update_discrete_states(f.c)), Status::Ok);
                    assert_eq!(A::status(A::enter_continuous_time_mode(f.c)), Status::Ok);
                }
            }
            Path::TerminatedAtEvent => {
                assert_eq!(f.initialize(), Status::Ok);
                // SAFETY: live.
                assert_eq!(A::status(unsafe { A::terminate(f.c) }), Status::Ok);
            }
        }
        f
    }

    pub fn set_real(&self, name: &str, value: f64) -> Status {
        let vr = vr(name);
        // SAFETY: live; one value reference, one value.
        A::status(unsafe { A::set(self.c, (&vr, 1), &Values::Real(vec![value]), false) })
    }

    /// The experiment from t = 0 without a stop time, and initialization mode.
    pub fn enter_initialization(&self) -> Status {
        let e = Experiment::from_zero::<A>(None);
        if A::SETUP_EXPERIMENT {
            // SAFETY: live.
            assert_eq!(
                A::status(unsafe { A::setup_experiment(self.c, &e) }),
                Status::Ok
            );
        }
        // SAFETY: live.
        A::status(unsafe { A::enter_initialization(self.c, &e) })
    }

    pub fn initialize(&self) -> Status {
        assert_eq!(self.enter_initialization(), Status::Ok);
        // SAFETY: live.
        A::status(unsafe { A::exit_initialization(self.c) })
    }

    /// A step with valid arguments.
    pub fn step(&self, t: f64, h: f64) -> Status {
        // SAFETY: live.
        A::status(unsafe { A::do_step(self.c, t, h, &mut A::Step::default()) })
    }

    /// A state saved from the instance as it is.
    pub fn saved_state(&self) -> FmuState {
        let mut s: FmuState = null_mut();
        // SAFETY: live; s is a valid place.
        let status = A::status(unsafe { A::get_fmu_state(self.c, &mut s) });
        assert_eq!(status, Status::Ok);
        s
    }

    /// The serialized FMU state: the whole instance, byte for byte.
    pub fn fingerprint(&self) -> Vec<u8> {
        let ok = |status| assert_eq!(A::status(status), Status::Ok);
        let mut s = self.saved_state();
        let mut size = 0;
        // SAFETY: live; s is its state; every pointer valid for its count.
        unsafe {
            ok(A::state_size(self.c, s, &mut size));
            let mut bytes = vec![0u8; size];
            ok(A::serialize(self.c, s, bytes.as_mut_ptr(), size));
            ok(A::free_fmu_state(self.c, &mut s));
            bytes
        }
    }

    /// Whether the instance still does what `state` allows.
    pub fn still_works(&self, state: State) -> bool {
        let c = self.c;
        // SAFETY: live; every pointer valid.
        unsafe {
            match state {
                State::Instantiated => {
                    let e = Experiment::from_zero::<A>(None);
                    A::status(A::enter_initialization(c, &e)) == Status::Ok
                }
                State::InitializationMode => A::status(A::exit_initialization(c)) == Status::Ok,
                State::StepMode => self.step(self.time, 0.01) == Status::Ok,
                State::StepFailed => {
                    let mut t = f64::NAN;
                    A::status(A::current_time(c, &mut t)) == Status::Ok
                        && t == self.time
                        && A::status(A::terminate(c)) == Status::Ok
                }
                State::Terminated | State::Error => A::status(A::reset(c)) == Status::Ok,
                State::EventMode => A::status(A::update_discrete_states(c)) == Status::Ok,
                State::ContinuousTimeMode => A::status(A::enter_event_mode(c)) == Status::Ok,
            }
        }
    }
}

/// Whether a message of the layer says `function` was refused in `state`.
fn refusal(function: &str, state: State) -> String {
    format!("{function}: Illegal call sequence ({function} is not allowed in state {state:?})")
}

/// The outcome of one call: whether the table allows it, what it returned, what it logged.
struct Outcome {
    function: &'static str,
    state: State,
    allowed: bool,
    error: bool,
    logged: Vec<String>,
    unchanged: bool,
}

impl Outcome {
    fn check(&self) -> Result<(), String> {
        let Outcome {
            function, state, ..
        } = *self;
        let illegal = self
            .logged
            .iter()
            .any(|m| m.contains("Illegal call sequence"));
        if self.allowed && illegal {
            return Err(format!(
                "{function} in {state:?}: allowed, but refused: {:?}",
                self.logged
            ));
        }
        if !self.allowed {
            if !self.error {
                return Err(format!(
                    "{function} in {state:?}: not allowed, but not Error"
                ));
            }
            if !self.logged.contains(&refusal(function, state)) {
                return Err(format!(
                    "{function} in {state:?}: no illegal call sequence logged: {:?}",
                    self.logged
                ));
            }
            if !self.unchanged {
                return Err(format!(
                    "{function} in {state:?}: the refused call changed the instance"
                ));
            }
        }
        Ok(())
    }
}

/// What a [`walk`] did and found.
#[derive(Debug)]
pub struct Walk {
    pub interface: &'static str,
    /// Functions called in each state.
    pub functions: usize,
    /// Paths followed ([`Interface::PATHS`]), and the distinct states they end in.
    pub paths: usize,
    pub states: usize,
    /// (function, path) pairs called.
    pub pairs: usize,
    /// Of them, the ones the table does not allow.
    pub refused: usize,
    /// What did not answer as the table says.
    pub failures: Vec<String>,
}

impl Walk {
    pub fn assert_passed(&self) {
        assert!(self.failures.is_empty(), "{}", self.failures.join("\n"));
    }
}

/// Every function of interface `I`'s version in every state of `I`.
pub fn walk<I: Interface>() -> Walk {
    let table = &I::TABLE;
    let problems = table.problems();
    assert!(problems.is_empty(), "the table: {problems:#?}");
    let mut calls = common_functions::<I::Api>();
    calls.extend(I::Api::every_function());
    let mut names: Vec<&str> = calls.iter().map(|(name, _)| *name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), calls.len(), "each function once");
    for function in table.functions() {
        assert!(
            names.contains(&function),
            "{function} has a row but is not called"
        );
    }
    let mut outcomes = Vec::new();
    for &(path, state) in I::PATHS {
        for &(function, call) in &calls {
            let mut f = Fixture::<I::Api>::new::<I>(path);
            let before = f.fingerprint();
            let logged_before = f.importer.lines();
            let status = call(&mut f);
            let logged = f.importer.since(logged_before);
            let allowed = table.allows(function, state);
            let unchanged =
                f.c.is_null() || allowed || (f.fingerprint() == before && f.still_works(state));
            outcomes.push(Outcome {
                function,
                state,
                allowed,
                error: status == Status::Error,
                logged: logged.into_iter().map(|(_, _, m)| m).collect(),
                unchanged,
            });
        }
    }
    let mut states: Vec<State> = Vec::new();
    for &(_, state) in I::PATHS {
        if !states.contains(&state) {
            states.push(state);
        }
    }
    Walk {
        interface: I::NAME,
        functions: calls.len(),
        paths: I::PATHS.len(),
        states: states.len(),
        pairs: outcomes.len(),
        refused: outcomes.iter().filter(|o| !o.allowed).count(),
        failures: outcomes.iter().filter_map(|o| o.check().err()).collect(),
    }
}

/// The rows of [`Api::every_function`] that every version calls alike, through [`Api`].
#[must_use]
pub fn common_functions<A: Api>() -> Vec<(&'static str, Call<A>)> {
    let n = &A::NAMES;
    // SAFETY (every call): a live instance, arrays valid for their counts.
    let mut calls: Vec<(&'static str, Call<A>)> = vec![
        (n.debug_logging, |f| unsafe {
            A::status(A::debug_logging(f.c, A::from_bool(true), 0, [].as_ptr()))
        }),
        (n.free_instance, |f| unsafe {
            A::free_instance(f.c);
            f.c = null_mut();
            Status::Ok
        }),
        (n.enter_initialization, |f| unsafe {
            A::status(A::enter_initialization(
                f.c,
                &Experiment::from_zero::<A>(None),
            ))
        }),
        (n.exit_initialization, |f| unsafe {
            A::status(A::exit_initialization(f.c))
        }),
        (n.terminate, |f| unsafe { A::status(A::terminate(f.c)) }),
        (n.reset, |f| unsafe { A::status(A::reset(f.c)) }),
        (n.get[0], |f| get(f, Type::Real, "m_T")),
        (n.get[1], |f| get(f, Type::Integer, "solver")),
        (n.get[2], |f| {
            get(f, Type::Boolean, "kinematic_nonlinearity")
        }),
        (n.set[0], |f| unsafe {
            A::status(A::set(
                f.c,
                (&vr("F_ext"), 1),
                &Values::Real(vec![0.0]),
                false,
            ))
        }),
        (n.set[1], |f| set_nothing(f, Type::Integer)),
        (n.set[2], |f| set_nothing(f, Type::Boolean)),
        (n.fmu_state[0], |f| unsafe {
            let mut s: FmuState = null_mut();
            let status = A::get_fmu_state(f.c, &mut s);
            A::free_fmu_state(f.c, &mut s);
            A::status(status)
        }),
        (n.fmu_state[1], |f| unsafe {
            let mut s = f.saved_state();
            let status = A::set_fmu_state(f.c, s);
            A::free_fmu_state(f.c, &mut s);
            A::status(status)
        }),
        (n.fmu_state[2], |f| unsafe {
            let mut s = f.saved_state();
            A::status(A::free_fmu_state(f.c, &mut s))
        }),
        (n.fmu_state[3], |f| unsafe {
            let mut s = f.saved_state();
            let status = A::state_size(f.c, s, &mut 0);
            A::free_fmu_state(f.c, &mut s);
            A::status(status)
        }),
        (n.fmu_state[4], |f| unsafe {
            let mut s = f.saved_state();
            let mut size = 0;
            A::state_size(f.c, s, &mut size);
            let mut bytes = vec![0u8; size];
            let status = A::serialize(f.c, s, bytes.as_mut_ptr(), size);
            A::free_fmu_state(f.c, &mut s);
            A::status(status)
        }),
        (n.fmu_state[5], |f| unsafe {
            let bytes = f.fingerprint();
            let mut s: FmuState = null_mut();
            let status = A::deserialize(f.c, bytes.as_ptr(), bytes.len(), &mut s);
            A::free_fmu_state(f.c, &mut s);
            A::status(status)
        }),
        (n.do_step, |f| f.step(f.time, 0.01)),
    ];
    if A::SETUP_EXPERIMENT {
        calls.push((n.setup_experiment, |f| unsafe {
            A::status(A::setup_experiment(f.c, &Experiment::from_zero::<A>(None)))
        }));
    }
    calls
}

/// One value of type `ty` of the variable `name`.
fn get<A: Api>(f: &mut Fixture<A>, ty: Type, name: &str) -> Status {
    // SAFETY: a live instance; one value reference, one value.
    A::status(unsafe { A::get(f.c, (&vr(name), 1), &mut Values::unset(ty, 1), false) })
}

/// A set of no variables of type `ty` (empty arrays): a valid call wherever the setter is allowed.
fn set_nothing<A: Api>(f: &mut Fixture<A>, ty: Type) -> Status {
    // SAFETY: a live instance; no value references, no values.
    A::status(unsafe { A::set(f.c, ([0].as_ptr(), 0), &Values::unset(ty, 0), false) })
}
