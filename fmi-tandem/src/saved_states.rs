//! The FMU states an instance has handed out (GetFMUState, DeserializeFMUState), owned by the
//! instance.
//!
//! A master holds an opaque pointer per state. The instance keeps every state it made, so that
//!
//! - a pointer from the master is only ever *compared* with the instance's own, never read: a
//!   freed, foreign or made-up pointer is refused without touching its memory;
//! - FreeInstance frees the states the master did not free (fmi2FreeInstance, FMI 2.0 section
//!   2.1.5, "frees all the allocated memory and other resources that have been allocated by the
//!   functions of the FMU interface"; fmi3FreeInstance says the same).
//!
//! A state therefore belongs to one instance: another instance of the same FMU refuses it (the
//! serialized form is the way to move a state between instances). A master holds a handful of
//! states at a time, so a linear search is the right container.

use crate::instance::Snapshot;
use crate::model::TandemModel;
use std::ffi::c_void;

/// The saved states of one instance, each boxed so that its address, the master's handle,
/// stays the same while the list grows and shrinks.
pub struct SavedStates<M: TandemModel> {
    states: Vec<Box<Snapshot<M>>>,
}

impl<M: TandemModel> Default for SavedStates<M> {
    fn default() -> Self {
        SavedStates { states: Vec::new() }
    }
}

impl<M: TandemModel> SavedStates<M> {
    /// The handle the master gets for a state.
    fn handle(state: &Snapshot<M>) -> *mut c_void {
        std::ptr::from_ref(state).cast_mut().cast()
    }

    fn position(&self, handle: *mut c_void) -> Option<usize> {
        self.states
            .iter()
            .position(|state| Self::handle(state) == handle)
    }

    /// Keeps `snapshot` and returns its handle.
    pub fn keep(&mut self, snapshot: Snapshot<M>) -> *mut c_void {
        let state = Box::new(snapshot);
        let handle = Self::handle(&state);
        self.states.push(state);
        handle
    }

    /// The state behind `handle`, if it is one of these.
    #[must_use]
    pub fn get(&self, handle: *mut c_void) -> Option<&Snapshot<M>> {
        self.position(handle).map(|i| &*self.states[i])
    }

    /// The state behind `handle` for overwriting, if it is one of these.
    pub fn get_mut(&mut self, handle: *mut c_void) -> Option<&mut Snapshot<M>> {
        self.position(handle).map(|i| &mut *self.states[i])
    }

    /// Frees the state behind `handle`; false if it is not one of these.
    pub fn free(&mut self, handle: *mut c_void) -> bool {
        match self.position(handle) {
            Some(i) => {
                // The order does not matter: handles are addresses, not indices.
                self.states.swap_remove(i);
                true
            }
            None => false,
        }
    }
}
