//! FreeInstance frees everything the instance allocated, FMU states the master never freed
//! included (fmi2FreeInstance: "frees all the allocated memory and other resources that have
//! been allocated by the functions of the FMU interface"; fmi3FreeInstance alike): the bytes
//! live on this thread's heap are the same before fmi2Instantiate and after fmi2FreeInstance.

mod master2;
mod master3;

use aeroelastic_wing_fmu::fmi2_exports::*;
use aeroelastic_wing_fmu::fmi3_exports::*;
use fmi_export::fmi2::fmi2Status;
use fmi_export::fmi3::fmi3Status;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ptr::null_mut;

/// The system allocator, counting the bytes live on the current thread (the default
/// `realloc` goes through `alloc` and `dealloc`, so it is counted too).
struct LiveBytes;

thread_local! {
    static LIVE: Cell<isize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for LiveBytes {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // try_with: the thread-local itself may be gone while a thread ends.
        let _ = LIVE.try_with(|n| n.set(n.get() + layout.size() as isize));
        System.alloc(layout)
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        let _ = LIVE.try_with(|n| n.set(n.get() - layout.size() as isize));
        System.dealloc(ptr, layout);
    }
}

#[global_allocator]
static LIVE_BYTES: LiveBytes = LiveBytes;

fn live() -> isize {
    LIVE.with(Cell::get)
}

/// Heap bytes (held by the instance, measured before the free, and left after it) of an
/// FMI 2.0 instance that saves three states and deserializes a fourth, and frees none of them.
/// The master's log is emptied before each measurement: the messages are the master's bytes.
fn fmi2_states_left_to_free_instance(master: &master2::Master) -> (isize, isize) {
    master.clear();
    let before = live();
    let c = master.instantiate();
    assert_eq!(c.initialize(), fmi2Status::fmi2OK);
    assert_eq!(c.step(0.0, 1e-3), fmi2Status::fmi2OK);
    let mut states = [null_mut(); 4];
    unsafe {
        for state in &mut states[..3] {
            assert_eq!(fmi2GetFMUstate(c.0, state), fmi2Status::fmi2OK);
        }
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(c.0, states[0], &mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0; size];
        assert_eq!(
            fmi2SerializeFMUstate(c.0, states[0], bytes.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(c.0, bytes.as_ptr(), size, &mut states[3]),
            fmi2Status::fmi2OK
        );
    }
    master.clear();
    let held = live() - before;
    drop(c); // fmi2FreeInstance, with the four states still unfreed
    master.clear();
    (held, live() - before)
}

/// As [`fmi2_states_left_to_free_instance`], through FMI 3.0.
fn fmi3_states_left_to_free_instance(importer: &master3::Importer) -> (isize, isize) {
    let clear = || importer.log.lock().unwrap().clear();
    clear();
    let before = live();
    let c = importer.instantiate();
    assert_eq!(c.initialize(), fmi3Status::fmi3OK);
    assert_eq!(c.step(0.0, 1e-3).status, fmi3Status::fmi3OK);
    let mut states = [null_mut(); 4];
    unsafe {
        for state in &mut states[..3] {
            assert_eq!(fmi3GetFMUState(c.0, state), fmi3Status::fmi3OK);
        }
        let mut size = 0;
        assert_eq!(
            fmi3SerializedFMUStateSize(c.0, states[0], &mut size),
            fmi3Status::fmi3OK
        );
        let mut bytes = vec![0; size];
        assert_eq!(
            fmi3SerializeFMUState(c.0, states[0], bytes.as_mut_ptr(), size),
            fmi3Status::fmi3OK
        );
        assert_eq!(
            fmi3DeserializeFMUState(c.0, bytes.as_ptr(), size, &mut states[3]),
            fmi3Status::fmi3OK
        );
    }
    clear();
    let held = live() - before;
    drop(c);
    clear();
    (held, live() - before)
}

#[test]
fn free_instance_frees_the_fmu_states_the_master_did_not() {
    let master = master2::Master::new();
    let importer = master3::Importer::new();
    // Once to fill what is made once per process and thread (the token, the panic hook) and
    // to let the logs' vectors grow to their size, then measured.
    fmi2_states_left_to_free_instance(&master);
    fmi3_states_left_to_free_instance(&importer);
    for (version, (held, left)) in [
        ("FMI 2.0", fmi2_states_left_to_free_instance(&master)),
        ("FMI 3.0", fmi3_states_left_to_free_instance(&importer)),
    ] {
        // The instrument sees the instance and its four states (each a copy of the wing).
        assert!(held > 4 * 1000, "{version}: only {held} bytes held");
        // The logs were emptied and keep their capacity: every byte left is the instance's.
        assert_eq!(left, 0, "{version}: {left} of {held} bytes not freed");
    }
}
