//! The FMI 3.0 counterpart of `call_sequence`: random call sequences over the wing FMU's FMI 3.0
//! C API with the same choices ([`Source`]), the same kinds of hostile arguments and the same
//! checks after every call, plus FMI 3.0's own: `nValues` that does not match, the out-arguments
//! of fmi3DoStep (NULL, and what is written), the instantiation requests this FMU declares it
//! does not serve (Event Mode, early return, intermediate variables, Model Exchange, Scheduled
//! Execution), the Binary and Clock accessors.

#![allow(dead_code)]

use crate::call_sequence::{
    avoiding_known_bugs, garbage, maybe_null, panics, real_for, resealed_corruption, special_real,
    trace_length, Filter, Report, Source, KNOWN_BUGS,
};
use crate::master3::{log_message, Importer};
use aeroelastic_wing_fmu::fmi3_exports::*;
use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::fmi3::*;
use fmi_tandem::variables;
use fmi_tandem::{Category, Kind, TandemModel};
use std::collections::VecDeque;
use std::ffi::{c_char, CString};
use std::fmt::Write as _;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{null, null_mut};

use fmi3Status::{fmi3Discard as DISCARD, fmi3Error as ERROR, fmi3Fatal as FATAL};
use fmi3Status::{fmi3OK as OK, fmi3Warning as WARNING};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Op {
    Instantiate,
    Free,
    Enter,
    Exit,
    EnterStepMode,
    Terminate,
    Reset,
    Logging,
    GetFloat64,
    GetInt64,
    GetBoolean,
    SetFloat64,
    SetInt64,
    SetBoolean,
    BinaryOrClock,
    GetState,
    SetState,
    FreeState,
    Serialize,
    Deserialize,
    DoStep,
    Unsupported,
    Start,
}

const OPS: [(Op, usize); 23] = [
    (Op::Instantiate, 2),
    (Op::Free, 1),
    (Op::Enter, 4),
    (Op::Exit, 3),
    (Op::EnterStepMode, 1),
    (Op::Terminate, 1),
    (Op::Reset, 1),
    (Op::Logging, 2),
    (Op::GetFloat64, 4),
    (Op::GetInt64, 2),
    (Op::GetBoolean, 2),
    (Op::SetFloat64, 10),
    (Op::SetInt64, 2),
    (Op::SetBoolean, 2),
    (Op::BinaryOrClock, 1),
    (Op::GetState, 3),
    (Op::SetState, 3),
    (Op::FreeState, 2),
    (Op::Serialize, 3),
    (Op::Deserialize, 4),
    (Op::DoStep, 14),
    (Op::Unsupported, 1),
    (Op::Start, 3),
];

const SLOTS: usize = 3;
const POOL: usize = 6;
const LOG_LINES: usize = 512;

struct Slot {
    importer: Importer,
    c: fmi3Instance,
    logger: bool,
    filter: Filter,
}

impl Slot {
    fn lines(&self) -> usize {
        self.importer.log.lock().unwrap().len()
    }
}

struct Saved {
    state: fmi3FMUState,
    values: Option<Vec<u64>>,
    /// The slot whose instance made it: only that instance takes it, and fmi3FreeInstance
    /// frees it if the harness has not.
    owner: usize,
}

struct Blob {
    bytes: Vec<u8>,
    values: Option<Vec<u64>>,
}

/// A run of FMI 3.0 calls over [`SLOTS`] instances.
pub struct Calls3 {
    slots: Vec<Slot>,
    states: Vec<Saved>,
    blobs: Vec<Blob>,
    token: CString,
    foreign: Vec<u64>,
    /// The Float64 variables, the independent variable `time` last.
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    time: u32,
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

impl Default for Calls3 {
    fn default() -> Self {
        Self::new()
    }
}

impl Calls3 {
    /// No instance yet, no saved state.
    #[must_use]
    pub fn new() -> Self {
        let words = 64;
        let time = variables::time_value_reference::<WingFmu>();
        let mut reals = all_of(|k| k == Kind::Real);
        reals.push(time);
        Calls3 {
            slots: (0..SLOTS)
                .map(|_| Slot {
                    importer: Importer::new(),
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
            time,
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
            let slot = source.below(SLOTS * 8 + 1) / 8;
            let slot = (slot < SLOTS).then_some(slot);
            self.operate(op, slot, source);
        }
    }

    fn component(&self, slot: Option<usize>) -> fmi3Instance {
        slot.map_or(null_mut(), |k| self.slots[k].c)
    }

    fn fail(&self, what: String) -> ! {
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

    /// As `call_sequence::Calls::call`, for FMI 3.0.
    fn call(
        &mut self,
        slot: Option<usize>,
        what: String,
        f: impl FnOnce() -> fmi3Status,
    ) -> fmi3Status {
        self.traced(format!("slot {slot:?}: {what}"));
        if let Some(k) = slot {
            if self.slots[k].lines() > LOG_LINES {
                self.slots[k].importer.log.lock().unwrap().clear();
            }
        }
        let before = slot.map_or(0, |k| self.slots[k].lines());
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
            FATAL => self.fail(format!("{what} returned {status:?}")),
        }
        let c = self.component(slot);
        if c.is_null() && status != ERROR {
            self.fail(format!("{what} on a NULL instance returned {status:?}"));
        }
        if let Some(k) = slot {
            let s = &self.slots[k];
            let new = s.importer.log.lock().unwrap()[before..].to_vec();
            if let Some((_, _, m)) = new.iter().find(|(_, _, m)| m.contains("internal error")) {
                self.fail(format!("{what}: the FMU reported an internal error: {m}"));
            }
            let count = |wanted| new.iter().filter(|(st, _, _)| *st == wanted).count();
            if !c.is_null() && s.logger {
                if status == ERROR && s.filter.errors() == Some(true) && count(ERROR) == 0 {
                    self.fail(format!("{what} returned fmi3Error and logged nothing"));
                }
                let discard_on = s.filter.get(Category::Discard.name()) == Some(true);
                if status == DISCARD && discard_on && count(DISCARD) == 0 {
                    self.fail(format!("{what} returned fmi3Discard and logged nothing"));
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

    fn simple(
        &mut self,
        slot: Option<usize>,
        name: &str,
        f: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    ) -> fmi3Status {
        let c = self.component(slot);
        // SAFETY: c is NULL or live.
        self.call(slot, name.to_owned(), || unsafe { f(c) })
    }

    fn operate(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        match op {
            Op::Instantiate => self.instantiate(slot, source),
            Op::Free => match slot {
                Some(k) => {
                    self.traced(format!("slot {k}: fmi3FreeInstance"));
                    let free_states_first = source.one_in(2);
                    self.release(k, free_states_first);
                }
                // SAFETY: NULL is ignored.
                None => unsafe { fmi3FreeInstance(null_mut()) },
            },
            Op::Enter => {
                let c = self.component(slot);
                let tolerance_defined = source.one_in(2);
                let tolerance = special_real(source);
                let start = if source.one_in(3) {
                    special_real(source)
                } else {
                    0.0
                };
                let stop_defined = source.one_in(2);
                let stop = match source.below(4) {
                    0 => special_real(source),
                    1 => start - 1.0,
                    _ => start + 0.05 + source.unit(),
                };
                self.call(
                    slot,
                    format!("fmi3EnterInitializationMode({tolerance_defined}, {tolerance:e}, {start:e}, {stop_defined}, {stop:e})"),
                    // SAFETY: c is NULL or live.
                    || unsafe {
                        fmi3EnterInitializationMode(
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
            Op::Exit => self.exit(slot),
            Op::EnterStepMode => {
                self.simple(slot, "fmi3EnterStepMode", fmi3EnterStepMode);
            }
            Op::Terminate => {
                self.simple(slot, "fmi3Terminate", fmi3Terminate);
            }
            Op::Reset => {
                self.simple(slot, "fmi3Reset", fmi3Reset);
            }
            Op::Logging => self.debug_logging(slot, source),
            Op::GetFloat64 | Op::GetInt64 | Op::GetBoolean => self.get(op, slot, source),
            Op::SetFloat64 | Op::SetInt64 | Op::SetBoolean => self.set(op, slot, source),
            Op::BinaryOrClock => self.binary_or_clock(slot, source),
            Op::GetState => self.get_state(slot, source),
            Op::SetState => self.set_state(slot, source),
            Op::FreeState => self.free_state(slot, source),
            Op::Serialize => self.serialize(slot, source),
            Op::Deserialize => self.deserialize(slot, source),
            Op::DoStep => self.do_step(slot, source),
            Op::Unsupported => self.unsupported(slot, source),
            Op::Start => self.start(slot, source),
        }
    }

    /// Frees the instance of slot `k`, and before it the states it made if
    /// `free_states_first` (else fmi3FreeInstance must free them: a leak checker sees it).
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
            let status = unsafe { fmi3FreeFMUState(c, &mut saved.state) };
            if status != OK || !saved.state.is_null() {
                self.fail(format!("freeing a saved state returned {status:?}"));
            }
        }
        // SAFETY: c is NULL or a live instance of this harness, forgotten above.
        if catch_unwind(|| unsafe { fmi3FreeInstance(c) }).is_err() {
            self.fail("fmi3FreeInstance: a panic escaped".to_owned());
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
        let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let right = self.token.clone();
        let token = match source.below(8) {
            0 => None,
            1 => Some(wrong.as_c_str()),
            _ => Some(right.as_c_str()),
        };
        let interface = source.pick(&[0, 0, 0, 0, 0, 1, 2]);
        let event_mode_used = source.one_in(8);
        let early_return = source.one_in(8);
        let required = [0u32, 3];
        let n_required = source.pick(&[0, 0, 0, 0, 0, 0, 1, 2]);
        let logger = !source.one_in(10);
        let logging_on = source.one_in(2);
        let valid = name.is_some_and(|n| !n.is_empty())
            && token == Some(right.as_c_str())
            && (interface == 1
                || interface == 0 && !event_mode_used && !early_return && n_required == 0);
        self.traced(format!(
            "slot {k}: fmi3Instantiate(interface {interface}, {name:?}, {token:?}, event mode \
             {event_mode_used}, early return {early_return}, required {n_required}, logger \
             {logger}, loggingOn {logging_on})"
        ));
        let env = self.slots[k].importer.env();
        let log = if logger { Some(log_message as _) } else { None };
        let before = self.slots[k].lines();
        let name_ptr = name.map_or(null(), |n| n.as_ptr());
        let token_ptr = token.map_or(null(), |t| t.as_ptr());
        let c = match catch_unwind(|| {
            // SAFETY: NULL or NUL-terminated strings, a valid array, a callback and an
            // environment that outlive the instance.
            unsafe {
                match interface {
                    0 => fmi3InstantiateCoSimulation(
                        name_ptr,
                        token_ptr,
                        null(),
                        false,
                        logging_on,
                        event_mode_used,
                        early_return,
                        required.as_ptr(),
                        n_required,
                        env,
                        log,
                        None,
                    ),
                    1 => fmi3InstantiateModelExchange(
                        name_ptr,
                        token_ptr,
                        null(),
                        false,
                        logging_on,
                        env,
                        log,
                    ),
                    _ => fmi3InstantiateScheduledExecution(
                        name_ptr,
                        token_ptr,
                        null(),
                        false,
                        logging_on,
                        env,
                        log,
                        None,
                        None,
                        None,
                    ),
                }
            }
        }) {
            Ok(c) => c,
            Err(_) => self.fail("fmi3Instantiate*: a panic escaped".to_owned()),
        };
        self.report.calls += 1;
        if c.is_null() == valid {
            self.fail(format!(
                "fmi3Instantiate* returned {c:?} for arguments that are {}",
                if valid { "valid" } else { "invalid" }
            ));
        }
        if c.is_null() && logger && self.slots[k].lines() == before {
            self.fail("fmi3Instantiate* refused and logged nothing".to_owned());
        }
        if !c.is_null() && interface != 0 {
            // SAFETY: live, freed once.
            unsafe { fmi3FreeInstance(c) };
            return;
        }
        let s = &mut self.slots[k];
        s.c = c;
        s.logger = logger;
        s.filter = Filter::at_instantiation(logging_on);
    }

    fn exit(&mut self, slot: Option<usize>) {
        let status = self.simple(
            slot,
            "fmi3ExitInitializationMode",
            fmi3ExitInitializationMode,
        );
        if matches!(status, OK | WARNING) {
            self.assert_finite(slot, "after fmi3ExitInitializationMode");
        }
    }

    fn start(&mut self, slot: Option<usize>, source: &mut Source) {
        let Some(k) = slot else { return };
        if self.slots[k].c.is_null() {
            let c = self.slots[k].importer.instantiate_with(
                self.token.to_str().unwrap(),
                crate::master3::Options::default(),
            );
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
            self.call(slot, "fmi3Reset".into(), || fmi3Reset(c));
            for _ in 0..source.below(4) {
                let vr = source.pick(&self.reals[..self.reals.len() - 1]);
                let v = variables::variable::<WingFmu>(vr).unwrap();
                let Some(start) = v.start() else { continue };
                let value = crate::call_sequence::near(source, v, start);
                self.call(slot, format!("fmi3SetFloat64([{vr}], [{value:e}])"), || {
                    fmi3SetFloat64(c, &vr, 1, &value, 1)
                });
            }
            let stop = source.one_in(4);
            self.call(slot, "fmi3EnterInitializationMode".into(), || {
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, stop, 0.5)
            });
        }
        self.exit(slot);
        if source.one_in(2) {
            let vr = 0; // V_inf
            let v = source.pick(&[5.0, 15.0, 30.0, 100.0]);
            // SAFETY: as above.
            self.call(slot, format!("fmi3SetFloat64([V_inf], [{v}])"), || unsafe {
                fmi3SetFloat64(c, &vr, 1, &v, 1)
            });
        }
    }

    fn debug_logging(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let on = source.one_in(2);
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
        // SAFETY: array is NULL or holds n pointers, each NULL or a C string.
        let status = self.call(
            slot,
            format!("fmi3SetDebugLogging({on}, {n}, {texts:?})"),
            || unsafe { fmi3SetDebugLogging(c, on, n, array) },
        );
        if c.is_null() {
            return;
        }
        if valid != (status == OK) {
            self.fail(format!(
                "fmi3SetDebugLogging({on}, {texts:?}) returned {status:?}"
            ));
        }
        if status == OK {
            let names: Vec<&str> = texts.iter().map(|t| t.unwrap()).collect();
            self.slots[slot.unwrap()].filter.switch(on, &names);
        }
    }

    // ---- values --------------------------------------------------------------------------

    fn own(&self, op: Op) -> &[u32] {
        match op {
            Op::GetFloat64 | Op::SetFloat64 => &self.reals,
            Op::GetInt64 | Op::SetInt64 => &self.integers,
            _ => &self.booleans,
        }
    }

    fn value_references(&self, source: &mut Source, op: Op) -> Vec<u32> {
        let count = WingFmu::variables().len() as u32;
        let own = self.own(op);
        let n = match source.below(10) {
            0 => 0,
            1 => 2,
            2 => 3,
            3 => own.len(),
            _ => 1,
        };
        (0..n)
            .map(|i| match source.below(20) {
                0 => count + 1,
                1 => u32::MAX,
                2 => source.word() as u32,
                3..=6 => source.below(count as usize + 1) as u32,
                _ if n == own.len() => own[i],
                _ => source.pick(own),
            })
            .collect()
    }

    /// nValues: mostly right, sometimes not.
    fn n_values(source: &mut Source, n: usize) -> usize {
        match source.below(16) {
            0 => n + 1,
            1 => n.saturating_sub(1),
            _ => n,
        }
    }

    fn get(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, op);
        let n = vrs.len();
        let nv = Self::n_values(source, n);
        let mut reals = vec![f64::NAN; nv];
        let mut ints = vec![i64::MIN; nv];
        let mut bools = vec![false; nv];
        let vr_ptr = maybe_null(source, vrs.as_ptr(), n);
        let null_values = nv > 0 && source.one_in(16);
        let name = format!("{op:?}({vrs:?}, nValues {nv}, NULL values {null_values})");
        // SAFETY: each pointer is NULL or holds its count.
        let status = self.call(slot, name.clone(), || unsafe {
            match op {
                Op::GetFloat64 => {
                    let p = if null_values {
                        null_mut()
                    } else {
                        reals.as_mut_ptr()
                    };
                    fmi3GetFloat64(c, vr_ptr, n, p, nv)
                }
                Op::GetInt64 => {
                    let p = if null_values {
                        null_mut()
                    } else {
                        ints.as_mut_ptr()
                    };
                    fmi3GetInt64(c, vr_ptr, n, p, nv)
                }
                _ => {
                    let p = if null_values {
                        null_mut()
                    } else {
                        bools.as_mut_ptr()
                    };
                    fmi3GetBoolean(c, vr_ptr, n, p, nv)
                }
            }
        });
        self.expect_refused(&name, c, status, n, nv, vr_ptr.is_null() || null_values);
        if status == OK && op == Op::GetFloat64 && reals.iter().any(|x| !x.is_finite()) {
            self.fail(format!("{name} read {reals:?}"));
        }
    }

    fn expect_refused(
        &self,
        name: &str,
        c: fmi3Instance,
        status: fmi3Status,
        n: usize,
        nv: usize,
        null: bool,
    ) {
        if !c.is_null() && ((n > 0 && null) || n != nv) && status != ERROR {
            self.fail(format!(
                "{name} with a NULL array or nValues != nValueReferences returned {status:?}"
            ));
        }
    }

    fn set(&mut self, op: Op, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, op);
        let n = vrs.len();
        let nv = Self::n_values(source, n);
        let reals: Vec<f64> = (0..nv)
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
            .collect();
        let ints: Vec<i64> = (0..nv)
            .map(|_| {
                if source.one_in(3) {
                    source.word() as i64
                } else {
                    source.pick(&[0, 1, 1, 2, 2, 3, -1, i64::MIN, i64::MAX, 1 << 40])
                }
            })
            .collect();
        let bools: Vec<bool> = (0..nv).map(|_| source.one_in(2)).collect();
        let vr_ptr = maybe_null(source, vrs.as_ptr(), n);
        let null_values = nv > 0 && source.one_in(16);
        let shown = match op {
            Op::SetFloat64 => format!("{reals:?}"),
            Op::SetInt64 => format!("{ints:?}"),
            _ => format!("{bools:?}"),
        };
        let name = format!("{op:?}({vrs:?}, {shown}, NULL values {null_values})");
        // SAFETY: each pointer is NULL or holds its count.
        let status = self.call(slot, name.clone(), || unsafe {
            match op {
                Op::SetFloat64 => {
                    let p = if null_values { null() } else { reals.as_ptr() };
                    fmi3SetFloat64(c, vr_ptr, n, p, nv)
                }
                Op::SetInt64 => {
                    let p = if null_values { null() } else { ints.as_ptr() };
                    fmi3SetInt64(c, vr_ptr, n, p, nv)
                }
                _ => {
                    let p = if null_values { null() } else { bools.as_ptr() };
                    fmi3SetBoolean(c, vr_ptr, n, p, nv)
                }
            }
        });
        self.expect_refused(&name, c, status, n, nv, vr_ptr.is_null() || null_values);
        if vrs.contains(&self.time) && status != ERROR {
            self.fail(format!(
                "{name}: setting the independent variable returned {status:?}"
            ));
        }
        if status == OK && n > 0 {
            let set: Vec<f64> = match op {
                Op::SetFloat64 => reals.clone(),
                Op::SetInt64 => ints.iter().map(|&x| x as f64).collect(),
                _ => bools.iter().map(|&b| f64::from(u8::from(b))).collect(),
            };
            self.read_back(op, slot, &vrs, &set);
        }
    }

    fn read_back(&mut self, op: Op, slot: Option<usize>, vrs: &[u32], set: &[f64]) {
        let c = self.component(slot);
        let n = vrs.len();
        let mut reals = vec![f64::NAN; n];
        let mut ints = vec![0i64; n];
        let mut bools = vec![false; n];
        // SAFETY: every array holds n elements.
        let status = self.call(slot, format!("read back {vrs:?}"), || unsafe {
            match op {
                Op::SetFloat64 => fmi3GetFloat64(c, vrs.as_ptr(), n, reals.as_mut_ptr(), n),
                Op::SetInt64 => fmi3GetInt64(c, vrs.as_ptr(), n, ints.as_mut_ptr(), n),
                _ => fmi3GetBoolean(c, vrs.as_ptr(), n, bools.as_mut_ptr(), n),
            }
        });
        if status != OK {
            return;
        }
        for i in 0..n {
            let value = match op {
                Op::SetFloat64 => reals[i],
                Op::SetInt64 => ints[i] as f64,
                _ => f64::from(u8::from(bools[i])),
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

    fn binary_or_clock(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let vrs = self.value_references(source, Op::GetFloat64);
        let n = vrs.len();
        let which = source.below(4);
        let mut sizes = vec![0usize; n];
        let mut binaries: Vec<fmi3Binary> = vec![null(); n];
        let mut clocks = vec![false; n];
        let vr_ptr = maybe_null(source, vrs.as_ptr(), n);
        // SAFETY: every array holds n elements.
        let status = self.call(slot, format!("Binary/Clock {which} ({vrs:?})"), || unsafe {
            match which {
                0 => fmi3GetBinary(c, vr_ptr, n, sizes.as_mut_ptr(), binaries.as_mut_ptr(), n),
                1 => fmi3SetBinary(c, vr_ptr, n, sizes.as_ptr(), binaries.as_ptr(), n),
                2 => fmi3GetClock(c, vr_ptr, n, clocks.as_mut_ptr()),
                _ => fmi3SetClock(c, vr_ptr, n, clocks.as_ptr()),
            }
        });
        if n > 0 && status != ERROR {
            self.fail(format!(
                "Binary/Clock {which} on an FMU without them returned {status:?}"
            ));
        }
    }

    /// Reads every Float64 variable (with `time`); `None` when they cannot be read now.
    fn values(&mut self, slot: Option<usize>) -> Option<Vec<u64>> {
        let c = self.component(slot);
        let vrs = self.reals.clone();
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: both arrays hold vrs.len() elements.
        let status = self.call(slot, "fmi3GetFloat64(every Float64)".into(), || unsafe {
            fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), vrs.len())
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
                self.fail(format!("value reference {vr} = {x} {when}"));
            }
        }
    }

    /// The instance's time, read as the independent variable.
    fn time(&mut self, slot: Option<usize>) -> Option<f64> {
        let c = self.component(slot);
        let vr = self.time;
        let mut t = f64::NAN;
        // SAFETY: one value reference, one value.
        let status = self.call(slot, "fmi3GetFloat64(time)".into(), || unsafe {
            fmi3GetFloat64(c, &vr, 1, &mut t, 1)
        });
        (status == OK).then_some(t)
    }

    // ---- stepping ------------------------------------------------------------------------

    fn do_step(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let now = self.time(slot);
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
        let null_out = source.below(24);
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let before = if now.is_some() {
            self.values(slot)
        } else {
            None
        };
        let name = format!("fmi3DoStep({t:e}, {h:e}, NULL out-argument {null_out})");
        // SAFETY: each out-pointer is NULL or valid.
        let status = self.call(slot, name.clone(), || unsafe {
            fmi3DoStep(
                c,
                t,
                h,
                source_bool(null_out),
                if null_out == 0 {
                    null_mut()
                } else {
                    &mut event
                },
                if null_out == 1 {
                    null_mut()
                } else {
                    &mut terminate
                },
                if null_out == 2 {
                    null_mut()
                } else {
                    &mut early
                },
                if null_out == 3 { null_mut() } else { &mut last },
            )
        });
        if null_out < 4 && !c.is_null() && status != ERROR {
            self.fail(format!(
                "{name} with a NULL out-argument returned {status:?}"
            ));
        }
        if status == DISCARD {
            let after = self.values(slot);
            if after != before {
                self.fail("a discarded step changed the values".to_owned());
            }
            if Some(last) != now {
                self.fail(format!(
                    "a discarded step wrote lastSuccessfulTime = {last}, not {now:?}"
                ));
            }
            return;
        }
        if !matches!(status, OK | WARNING) {
            return;
        }
        self.report.steps += 1;
        if !(h.is_finite() && h > 0.0) {
            self.fail(format!("fmi3DoStep accepted the step size {h}"));
        }
        let expected = t + h;
        let terminate = terminate && !KNOWN_BUGS.stale_terminate_simulation;
        if (last - expected).abs() > 1e-9 * expected.abs().max(h) || event || early || terminate {
            self.fail(format!(
                "after {name}: lastSuccessfulTime {last}, eventHandlingNeeded {event}, \
                 earlyReturn {early}, terminateSimulation {terminate}"
            ));
        }
        self.assert_finite(slot, "after an accepted fmi3DoStep");
    }

    fn unsupported(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let which = source.below(12);
        let vr = [0u32, 3];
        let mut x = [0.0f64; 4];
        let n = source.pick(&[0, 2]);
        let px = x.as_mut_ptr();
        let (mut a, mut b, mut d, mut e, mut f) = (false, false, false, false, false);
        let mut count = 0usize;
        // SAFETY: every array is valid for the counts given.
        let status = self.call(slot, format!("unsupported function {which}"), || unsafe {
            match which {
                0 => fmi3GetDirectionalDerivative(c, vr.as_ptr(), n, vr.as_ptr(), n, px, n, px, n),
                1 => fmi3GetAdjointDerivative(c, vr.as_ptr(), n, vr.as_ptr(), n, px, n, px, n),
                2 => fmi3EnterConfigurationMode(c),
                3 => fmi3EnterEventMode(c),
                4 => fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, px),
                5 => fmi3EnterContinuousTimeMode(c),
                6 => fmi3SetTime(c, 1.0),
                7 => fmi3GetContinuousStates(c, px, n),
                8 => fmi3GetNumberOfContinuousStates(c, &mut count),
                9 => fmi3GetNumberOfVariableDependencies(c, 0, &mut count),
                10 => fmi3EvaluateDiscreteStates(c),
                _ => fmi3ActivateModelPartition(c, 0, 0.0),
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

    fn state_argument(&mut self, source: &mut Source) -> (fmi3FMUState, Option<usize>) {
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
        let foreign: fmi3FMUState = self.foreign.as_mut_ptr().cast();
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
        let place: *mut fmi3FMUState = if into.is_some() { &mut s } else { null_mut() };
        let before = s;
        // SAFETY: place is NULL or points to NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("fmi3GetFMUState({before:?})"), || unsafe {
            fmi3GetFMUState(c, place)
        });
        if status != OK {
            if s != before {
                self.fail(format!(
                    "fmi3GetFMUState returned {status:?} but changed the state"
                ));
            }
            return;
        }
        let Some((_, existing)) = into else {
            self.fail("fmi3GetFMUState(NULL) returned fmi3OK".to_owned());
        };
        let values = self.values(slot);
        match self.owned_by(existing, slot) {
            Some(k) => {
                if s != before {
                    self.fail("fmi3GetFMUState on an existing state moved it".to_owned());
                }
                self.states[k].values = values;
            }
            None => {
                if s.is_null() || s == foreign || self.states.iter().any(|saved| saved.state == s) {
                    self.fail(format!(
                        "fmi3GetFMUState returned fmi3OK and the state {s:?}"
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
        let status = self.call(slot, format!("fmi3SetFMUState({s:?})"), || unsafe {
            fmi3SetFMUState(c, s)
        });
        if k.is_none() && status != ERROR {
            self.fail(format!(
                "fmi3SetFMUState({s:?}) of no state returned {status:?}"
            ));
        }
        if status != OK {
            return;
        }
        if let Some(saved) = k.and_then(|k| self.states[k].values.clone()) {
            let now = self.values(slot);
            if now.as_ref() != Some(&saved) {
                self.fail(
                    "a restored state does not read back the values it was saved with".into(),
                );
            }
            self.report.replays += 1;
        }
    }

    fn free_state(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let null_place = source.one_in(10);
        let (mut s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let place: *mut fmi3FMUState = if null_place { null_mut() } else { &mut s };
        // SAFETY: place is NULL or points to NULL, one of ours or readable foreign memory.
        let status = self.call(slot, format!("fmi3FreeFMUState({s:?})"), || unsafe {
            fmi3FreeFMUState(c, place)
        });
        match (status, k) {
            (OK, _) if null_place => self.fail("fmi3FreeFMUState(NULL) returned fmi3OK".into()),
            (OK, Some(k)) => {
                if !s.is_null() {
                    self.fail("fmi3FreeFMUState left the pointer set".into());
                }
                self.states.swap_remove(k);
            }
            (OK, None) if !s.is_null() => {
                self.fail(format!("fmi3FreeFMUState freed the foreign pointer {s:?}"));
            }
            _ => {}
        }
    }

    fn serialize(&mut self, slot: Option<usize>, source: &mut Source) {
        let c = self.component(slot);
        let (s, k) = self.state_argument(source);
        let k = self.owned_by(k, slot);
        let mut size = 0usize;
        let null_size = source.one_in(10);
        let size_ptr: *mut usize = if null_size { null_mut() } else { &mut size };
        // SAFETY: s is NULL, one of ours or readable foreign memory; size_ptr NULL or valid.
        let status = self.call(
            slot,
            format!("fmi3SerializedFMUStateSize({s:?})"),
            || unsafe { fmi3SerializedFMUStateSize(c, s, size_ptr) },
        );
        if (k.is_some() && !c.is_null() && !null_size) != (status == OK) {
            self.fail(format!("fmi3SerializedFMUStateSize returned {status:?}"));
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
            buffer.as_mut_ptr()
        };
        // SAFETY: ptr is NULL or holds `asked` bytes.
        let status = self.call(
            slot,
            format!("fmi3SerializeFMUState({s:?}, {asked})"),
            || unsafe { fmi3SerializeFMUState(c, s, ptr, asked) },
        );
        let right = k.is_some()
            && !c.is_null()
            && !null_size
            && asked == size
            && (asked == 0 || !null_buffer);
        if right != (status == OK) {
            self.fail(format!(
                "fmi3SerializeFMUState of {asked} bytes (state takes {size}) returned {status:?}"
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
        let place: *mut fmi3FMUState = if into.is_some() { &mut s } else { null_mut() };
        let before = s;
        // SAFETY: ptr is NULL or holds bytes.len() bytes; place is NULL or valid.
        let status = self.call(
            slot,
            format!(
                "fmi3DeserializeFMUState({} bytes, intact {intact}, resealed {resealed}, into {into:?})",
                bytes.len()
            ),
            || unsafe { fmi3DeserializeFMUState(c, ptr, bytes.len(), place) },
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
                self.fail("a refused fmi3DeserializeFMUState changed the state pointer".into());
            }
            return;
        }
        if resealed {
            self.report.resealed_accepted += 1;
        }
        match into {
            Some(k) if k != usize::MAX && self.owned_by(Some(k), slot).is_some() => {
                if s != before {
                    self.fail("fmi3DeserializeFMUState into a state moved it".into());
                }
                self.states[k].values = values;
            }
            Some(_) => {
                if s.is_null() {
                    self.fail("fmi3DeserializeFMUState returned fmi3OK and NULL".into());
                }
                self.states.push(Saved {
                    state: s,
                    values,
                    owner: slot.unwrap(),
                });
            }
            None => self.fail("fmi3DeserializeFMUState into NULL returned fmi3OK".into()),
        }
    }
}

/// noSetFMUStatePriorToCurrentPoint from a choice already made.
fn source_bool(choice: usize) -> bool {
    choice.is_multiple_of(2)
}

impl Drop for Calls3 {
    /// Frees every saved state and every instance.
    fn drop(&mut self) {
        if std::thread::panicking() {
            return;
        }
        for k in 0..SLOTS {
            self.release(k, k % 2 == 0);
        }
    }
}
