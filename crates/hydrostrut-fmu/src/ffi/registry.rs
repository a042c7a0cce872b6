//! The pointers the FMU has handed out and not yet taken back: instances (`fmi2Component`) and
//! saved states (`fmi2FMUstate`). Every call checks its pointer here first, so that freeing
//! twice, or passing a stale or foreign pointer, is an error the host can see instead of memory
//! corruption.

use std::collections::HashSet;
use std::sync::Mutex;

static INSTANCES: Mutex<Option<HashSet<usize>>> = Mutex::new(None);
static STATES: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

fn with_set<R>(set: &Mutex<Option<HashSet<usize>>>, f: impl FnOnce(&mut HashSet<usize>) -> R) -> R {
    let mut guard = set.lock().unwrap_or_else(|e| e.into_inner());
    f(guard.get_or_insert_with(HashSet::new))
}

/// Records a new instance.
pub fn add_instance(p: *const std::ffi::c_void) {
    with_set(&INSTANCES, |s| s.insert(p as usize));
}

/// Whether `p` is a live instance.
pub fn is_instance(p: *const std::ffi::c_void) -> bool {
    with_set(&INSTANCES, |s| s.contains(&(p as usize)))
}

/// Forgets an instance; false if it was not live.
pub fn remove_instance(p: *const std::ffi::c_void) -> bool {
    with_set(&INSTANCES, |s| s.remove(&(p as usize)))
}

/// Records a new saved state.
pub fn add_state(p: *const std::ffi::c_void) {
    with_set(&STATES, |s| s.insert(p as usize));
}

/// Whether `p` is a live saved state.
pub fn is_state(p: *const std::ffi::c_void) -> bool {
    with_set(&STATES, |s| s.contains(&(p as usize)))
}

/// Forgets a saved state; false if it was not live.
pub fn remove_state(p: *const std::ffi::c_void) -> bool {
    with_set(&STATES, |s| s.remove(&(p as usize)))
}
