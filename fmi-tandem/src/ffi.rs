//! What both C adapters need: reading C strings and arrays, and running a call on an instance
//! after the state-machine check, with panics caught (and kept off the host's stderr). With
//! the adapters, the only `unsafe` code of the project.

use crate::instance::Instance;
use crate::logging::{CallResult, Status};
use crate::model::TandemModel;
use crate::state_machine::Function;
use std::borrow::Cow;
use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Once;

/// A C string for the master: `text` with any NUL replaced, so that it is never cut short.
#[must_use]
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

/// The text of a C string, `None` for NULL.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string.
#[must_use]
pub unsafe fn text<'a>(s: *const c_char) -> Option<Cow<'a, str>> {
    (!s.is_null()).then(|| CStr::from_ptr(s).to_string_lossy())
}

/// The bytes of a C string (without its NUL), `None` for NULL.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string.
#[must_use]
pub unsafe fn bytes<'a>(s: *const c_char) -> Option<&'a [u8]> {
    (!s.is_null()).then(|| CStr::from_ptr(s).to_bytes())
}

/// `n` elements at `ptr`: empty for n = 0 (any pointer), `None` for NULL otherwise.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid elements.
#[must_use]
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(ptr, n))
    }
}

/// As [`slice()`], writable.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid, writable elements not aliased elsewhere.
#[must_use]
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(ptr, n))
    }
}

/// The message of a caught panic.
#[must_use]
pub fn panic_text(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("unknown panic")
}

thread_local! {
    /// Whether this thread is inside a call from the master ([`guarded`]).
    static IN_CALL: Cell<bool> = const { Cell::new(false) };
    /// What the panic hook recorded of the last panic inside a call: message and location.
    static PANIC_REPORT: Cell<Option<String>> = const { Cell::new(None) };
}

/// Installs, once per process (per copy of std: the FMU's own in a cdylib), a panic hook that
/// keeps panics inside a call from the master off the host's stderr: it records message and
/// location for the log and prints nothing. A panic anywhere else (a test's own) goes to the
/// hook that was installed before.
///
/// Inline, so that a call from the master pays one load for it; the installing is out of line.
#[inline]
fn install_panic_hook() {
    static HOOK: Once = Once::new();
    if !HOOK.is_completed() {
        HOOK.call_once(set_panic_hook);
    }
}

#[cold]
#[inline(never)]
/// The installing of [`install_panic_hook`].
fn set_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if IN_CALL.with(Cell::get) {
            let report = match info.location() {
                Some(at) => format!(
                    "{} at {}:{}",
                    panic_text(info.payload()),
                    at.file(),
                    at.line()
                ),
                None => panic_text(info.payload()).to_owned(),
            };
            // Gone only while the thread ends; then there is nobody to report to.
            let _ = PANIC_REPORT.try_with(|slot| slot.set(Some(report)));
        } else {
            previous(info);
        }
    }));
}

/// Runs `call` as a call from the master: a panic is caught, printed nowhere, and returned as
/// its message and location ("`message` at `file`:`line`").
pub fn guarded<T>(call: impl FnOnce() -> T) -> Result<T, String> {
    install_panic_hook();
    let result = IN_CALL.with(|inside| {
        let outer = inside.replace(true);
        let result = catch_unwind(AssertUnwindSafe(call));
        inside.set(outer);
        result
    });
    result.map_err(|payload| {
        PANIC_REPORT
            .try_with(Cell::take)
            .ok()
            .flatten()
            .unwrap_or_else(|| panic_text(&*payload).to_owned())
    })
}

/// Runs `call` on the instance behind `c` if the standard allows `function` in the instance's
/// state ([`Instance::check_call`], "Illegal call sequence" otherwise), turning a NULL instance
/// into an error and a panic into an error with a logged message and location (the instance
/// is then in the Error state).
///
/// # Safety
/// `c` is NULL or a pointer made by [`into_handle`] for the same `M`, not yet freed.
#[inline]
pub unsafe fn with_instance<M: TandemModel>(
    c: *mut c_void,
    function: Function,
    call: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let instance = &mut *c.cast::<Instance<M>>();
    if let Err(status) = instance.check_call(function) {
        return status;
    }
    match guarded(|| call(&mut *instance)) {
        Ok(Ok(status) | Err(status)) => status,
        Err(report) => {
            instance.poison();
            instance.fail(&format!("{function}: internal error: {report}"))
        }
    }
}

/// The instance behind `c`, for reading after a call (NULL: `None`).
///
/// # Safety
/// As [`with_instance`].
#[must_use]
pub unsafe fn instance_of<'a, M: TandemModel>(c: *mut c_void) -> Option<&'a Instance<M>> {
    (!c.is_null()).then(|| &*c.cast::<Instance<M>>())
}

/// The handle a master holds for `instance`.
#[must_use]
pub fn into_handle<M: TandemModel>(instance: Instance<M>) -> *mut c_void {
    Box::into_raw(Box::new(instance)).cast()
}

/// Frees the instance behind a handle (NULL is ignored).
///
/// # Safety
/// `c` is NULL or a live handle of [`into_handle`] for the same `M`; it is invalid afterwards.
pub unsafe fn free_handle<M: TandemModel>(c: *mut c_void) {
    if !c.is_null() {
        let instance = Box::from_raw(c.cast::<Instance<M>>());
        let _ = guarded(|| drop(instance));
    }
}

/// Logs that `argument` of `function` is NULL and returns the error status.
pub fn null_argument<M: TandemModel>(
    instance: &Instance<M>,
    function: Function,
    argument: &str,
) -> Status {
    instance.fail(&format!("{function}: argument {argument} is NULL"))
}

/// A call that always refuses with "`function`: not supported: `why`".
pub fn unsupported<M: TandemModel>(
    function: Function,
    why: &'static str,
) -> impl FnOnce(&mut Instance<M>) -> CallResult {
    move |instance| Err(instance.fail(&format!("{function}: not supported: {why}")))
}
