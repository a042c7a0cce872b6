//! The C boundary of the FMU: FMI 2.0 types, the component that wraps an [`Instance`] with the
//! importer's logger, and the exported functions ([`lifecycle`], [`values`]).
//!
//! Every exported function catches panics and checks its arguments (null pointers, negative
//! steps, calls in the wrong state), returning `fmi2Error` with a logged message instead of
//! aborting the host.

pub mod lifecycle;
pub(crate) mod registry;
pub mod values;

use crate::instance::Instance;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `fmi2Status`.
pub type fmi2Status = c_int;
/// `fmi2OK`.
pub const FMI2_OK: fmi2Status = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: fmi2Status = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: fmi2Status = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: fmi2Status = 4;

/// `fmi2CallbackLogger` (variadic in C; called here with a `"%s"` format).
pub type Logger = Option<
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, ...),
>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    /// Logger.
    pub logger: Logger,
    /// Allocator (unused: the FMU uses Rust's allocator).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// Deallocator (unused).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// Asynchronous step callback (unused).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, fmi2Status)>,
    /// The importer's environment pointer, passed back to the logger.
    pub component_environment: *mut c_void,
}

/// What the importer holds as `fmi2Component`: an instance with the importer's logger.
pub struct Component {
    pub(crate) name: CString,
    pub(crate) logger: Logger,
    pub(crate) env: *mut c_void,
    pub(crate) logging: bool,
    /// Which of the categories (errors, warnings, every message) are logged.
    pub(crate) categories: [bool; 3],
    pub(crate) instance: Instance,
}

/// The log categories the model description declares, in the order of
/// [`Component::categories`].
pub(crate) const CATEGORIES: [&str; 3] = ["logStatusError", "logStatusWarning", "logAll"];

/// The categories logged after `fmi2SetDebugLogging(logging_on, names)` from `current`.
pub(crate) fn categories_after(
    current: [bool; 3],
    logging_on: bool,
    names: &[&str],
) -> Result<[bool; 3], String> {
    if names.is_empty() {
        return Ok([logging_on; 3]);
    }
    let mut next = current;
    for n in names {
        match CATEGORIES.iter().position(|c| c == n) {
            Some(2) => next = [logging_on; 3],
            Some(k) => next[k] = logging_on,
            None => {
                return Err(format!(
                    "fmi2SetDebugLogging: unknown log category `{n}` (the FMU has {})",
                    CATEGORIES.join(", ")
                ))
            }
        }
    }
    Ok(next)
}

/// The categories logged after `fmi2Instantiate(loggingOn)`: errors and warnings always, every
/// message only with logging on.
pub(crate) fn initial_categories(logging_on: bool) -> [bool; 3] {
    [true, true, logging_on]
}

/// Sends `message` to the importer's logger, if it has one.
pub(crate) fn log_to(
    logger: Logger,
    env: *mut c_void,
    name: *const c_char,
    status: fmi2Status,
    message: &str,
) {
    if let Some(logger) = logger {
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let category = if status >= FMI2_ERROR {
            c"logStatusError"
        } else if status == FMI2_WARNING {
            c"logStatusWarning"
        } else {
            c"logAll"
        };
        // SAFETY: the importer gave us this logger; we pass a "%s" format and C strings.
        unsafe {
            logger(
                env,
                name,
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

impl Component {
    /// Logs `message` if its category is on (`logStatusError`, `logStatusWarning`, or
    /// `logAll` for the rest).
    pub(crate) fn log(&self, status: fmi2Status, message: &str) {
        let k = if status >= FMI2_ERROR {
            0
        } else if status == FMI2_WARNING {
            1
        } else {
            2
        };
        if !self.categories[k] {
            return;
        }
        log_to(self.logger, self.env, self.name.as_ptr(), status, message);
    }

    /// `fmi2SetDebugLogging`: with no categories `logging_on` applies to every category; with
    /// some, to those named (`logAll` names every one). An unknown name is an error.
    pub(crate) fn set_logging(&mut self, logging_on: bool, names: &[&str]) -> Result<(), String> {
        self.categories = categories_after(self.categories, logging_on, names)?;
        self.logging = self.categories.iter().any(|&c| c);
        Ok(())
    }

    /// Logs an error and returns `fmi2Error`.
    pub(crate) fn fail(&self, message: &str) -> fmi2Status {
        self.log(FMI2_ERROR, message);
        FMI2_ERROR
    }

    /// The status of a result: OK, or the error logged.
    pub(crate) fn status(&self, r: Result<(), String>) -> fmi2Status {
        match r {
            Ok(()) => FMI2_OK,
            Err(e) => self.fail(&e),
        }
    }
}

/// Runs `f` on the component behind `c`, catching panics; a null, freed or foreign component
/// is an error (there is no logger to tell: the status says it).
pub(crate) fn with<F: FnOnce(&mut Component) -> fmi2Status>(c: *mut c_void, f: F) -> fmi2Status {
    if c.is_null() || !registry::is_instance(c) {
        return FMI2_ERROR;
    }
    // SAFETY: `c` was returned by fmi2Instantiate (a boxed Component) and not yet freed.
    let comp = unsafe { &mut *(c as *mut Component) };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *comp))) {
        Ok(s) => s,
        Err(_) => {
            comp.instance.fail();
            comp.log(FMI2_FATAL, "internal error (panic) caught");
            FMI2_ERROR
        }
    }
}

/// A string from the importer (`None` for a null pointer or text that is not UTF-8).
///
/// # Safety
/// `p` must be null or point to a NUL-terminated string.
pub(crate) unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

#[cfg(test)]
mod logging_tests {
    use super::*;

    #[test]
    fn debug_logging_follows_logging_on_and_the_categories() {
        // instantiated with logging off: errors and warnings, no information
        let off = initial_categories(false);
        assert_eq!(off, [true, true, false]);
        // no categories: logging_on applies to all
        assert_eq!(categories_after(off, true, &[]).unwrap(), [true; 3]);
        assert_eq!(categories_after(off, false, &[]).unwrap(), [false; 3]);
        // named categories switch only themselves; logAll switches every one
        let on = [true; 3];
        assert_eq!(
            categories_after(on, false, &["logStatusWarning"]).unwrap(),
            [true, false, true]
        );
        assert_eq!(
            categories_after(on, false, &["logAll"]).unwrap(),
            [false; 3]
        );
        assert_eq!(
            categories_after([false; 3], true, &["logStatusError"]).unwrap(),
            [true, false, false]
        );
        let e = categories_after(on, true, &["logNonsense"]).unwrap_err();
        assert!(
            e.contains("logNonsense") && e.contains("logStatusError"),
            "{e}"
        );
    }
}
