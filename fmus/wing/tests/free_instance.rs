//! FreeInstance frees everything the instance allocated, FMU states the master never freed
//! included (fmi2FreeInstance: "frees all the allocated memory and other resources that have
//! been allocated by the functions of the FMU interface"; fmi3FreeInstance alike): the bytes
//! live on this thread's heap are the same before fmi2Instantiate and after fmi2FreeInstance.

mod both_versions;
mod harness;
mod master2;
mod master3;
mod packaged;

use both_versions::{instantiate, State, Version, VERSIONS};
use fmi_tandem::Status;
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

/// Heap bytes held (measured before the free) and left (after it) by an instance through
/// `version`'s API that saves three states and deserializes a fourth, and frees none of them.
/// The importer's side, its log included, is made and dropped within the measurement too.
fn states_left_to_free_instance(version: Version) -> (isize, isize) {
    let before = live();
    let c = instantiate(version);
    assert_eq!(c.initialize(), Status::Ok);
    assert_eq!(c.step(0.0, 1e-3), Status::Ok);
    let mut states: [State; 4] = [null_mut(); 4];
    for state in &mut states[..3] {
        assert_eq!(c.get_state(state), Status::Ok);
    }
    let mut size = 0;
    assert_eq!(c.serialized_size(states[0], &mut size), Status::Ok);
    let mut bytes = vec![0; size];
    assert_eq!(c.serialize_into(states[0], &mut bytes), Status::Ok);
    assert_eq!(c.deserialize(&bytes, &mut states[3]), Status::Ok);
    drop(bytes);
    let held = live() - before;
    drop(c); // FreeInstance, with the four states still unfreed, then the importer's log
    (held, live() - before)
}

#[test]
fn free_instance_frees_the_fmu_states_the_master_did_not() {
    for version in VERSIONS {
        // Once to fill what is made once per process and thread (the token, the panic hook),
        // then measured.
        states_left_to_free_instance(version);
        let (held, left) = states_left_to_free_instance(version);
        // The instrument sees the instance and its four states (each a copy of the wing).
        assert!(held > 4 * 1000, "{version:?}: only {held} bytes held");
        assert_eq!(left, 0, "{version:?}: {left} of {held} bytes not freed");
    }
}
