//! The exported functions that create, initialise, step, reset and free an instance.

use super::{
    c_str, fmi2Status, log_to, with, CallbackFunctions, Component, Logger, FMI2_DISCARD,
    FMI2_ERROR, FMI2_OK,
};
use crate::instance::Instance;
use crate::uri::uri_to_path;
use std::ffi::{c_char, c_int, c_void, CString};
use std::panic::catch_unwind;

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    logging_on: c_int,
    n: usize,
    categories: *const *const c_char,
) -> fmi2Status {
    with(c, |i| {
        let mut names = Vec::with_capacity(n);
        if n > 0 {
            if categories.is_null() {
                return i.fail("fmi2SetDebugLogging: null categories array");
            }
            // SAFETY: the importer passes an array of n C strings.
            let list = unsafe { std::slice::from_raw_parts(categories, n) };
            for &p in list {
                if p.is_null() {
                    return i.fail("fmi2SetDebugLogging: a null category name");
                }
                // SAFETY: a C string of the importer's.
                match unsafe { std::ffi::CStr::from_ptr(p) }.to_str() {
                    Ok(s) => names.push(s),
                    Err(_) => return i.fail("fmi2SetDebugLogging: a category name is not UTF-8"),
                }
            }
        }
        match i.set_logging(logging_on != 0, &names) {
            Ok(()) => FMI2_OK,
            Err(e) => i.fail(&e),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    let made = catch_unwind(
        || -> Result<Box<Component>, (Logger, *mut c_void, String)> {
            let (logger, env) = if functions.is_null() {
                (None, std::ptr::null_mut())
            } else {
                // SAFETY: non-null pointer to the importer's callback struct.
                let f = unsafe { &*functions };
                (f.logger, f.component_environment)
            };
            let fail = |m: String| (logger, env, m);
            // SAFETY: NUL-terminated strings from the importer (checked for null).
            let name = unsafe { c_str(instance_name) }
                .ok_or_else(|| fail("instanceName is null".into()))?;
            if fmu_type != 1 {
                return Err(fail(
                    "this FMU supports co-simulation only (fmi2CoSimulation)".into(),
                ));
            }
            let resources = unsafe { c_str(resource_location) }
                .ok_or_else(|| fail("fmuResourceLocation is null".into()))?;
            let instance =
                Instance::from_resources(&uri_to_path(resources), unsafe { c_str(guid) })
                    .map_err(fail)?;
            Ok(Box::new(Component {
                name: CString::new(name).unwrap_or_default(),
                logger,
                env,
                logging: logging_on != 0,
                categories: super::initial_categories(logging_on != 0),
                instance,
            }))
        },
    );
    match made {
        Ok(Ok(b)) => {
            let p = Box::into_raw(b) as *mut c_void;
            super::registry::add_instance(p);
            p
        }
        Ok(Err((logger, env, message))) => {
            log_to(logger, env, instance_name, FMI2_ERROR, &message);
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    // a second free, or a pointer this FMU never made, is ignored: there is nothing to free
    if !c.is_null() && super::registry::remove_instance(c) {
        let _ = catch_unwind(|| {
            // SAFETY: `c` came from Box::into_raw in fmi2Instantiate.
            drop(unsafe { Box::from_raw(c as *mut Component) });
        });
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tol_defined: c_int,
    _tol: f64,
    start_time: f64,
    _stop_defined: c_int,
    _stop: f64,
) -> fmi2Status {
    with(c, |i| {
        let r = i.instance.setup_experiment(start_time);
        i.status(r)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        let r = i.instance.enter_initialization();
        i.status(r)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        let r = i.instance.exit_initialization();
        if r.is_ok() {
            // what is doubtful about the data, once, as warnings (the step goes on)
            for w in i.instance.warnings() {
                i.log(super::FMI2_WARNING, &w);
            }
        }
        i.status(r)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        i.instance.terminate();
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        i.instance.reset();
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: *mut c_void,
    t: f64,
    h: f64,
    _no_set_prior: c_int,
) -> fmi2Status {
    with(c, |i| {
        let r = i.instance.do_step(t, h);
        i.status(r)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> fmi2Status {
    with(c, |i| i.fail("fmi2CancelStep: steps are synchronous"))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut c_int,
) -> fmi2Status {
    with(c, |_| FMI2_DISCARD)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: *mut c_void,
    kind: c_int,
    value: *mut f64,
) -> fmi2Status {
    with(c, |i| {
        // fmi2LastSuccessfulTime = 2
        if kind == 2 && !value.is_null() {
            // SAFETY: non-null out-pointer.
            unsafe { *value = i.instance.time() };
            FMI2_OK
        } else {
            FMI2_DISCARD
        }
    })
}

macro_rules! no_status_of_type {
    ($name:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: *mut c_void,
            _kind: c_int,
            _value: *mut $t,
        ) -> fmi2Status {
            with(c, |_| FMI2_DISCARD)
        }
    };
}
no_status_of_type!(fmi2GetIntegerStatus, c_int);
no_status_of_type!(fmi2GetBooleanStatus, c_int);
no_status_of_type!(fmi2GetStringStatus, *const c_char);
