//! The exported functions that read and write variables and save and restore states.

use super::{fmi2Status, registry, with, FMI2_OK};
use crate::instance::Saved;
use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Get<Type>`: every value of `vr` through `get`, or the first failure logged.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements (the importer's arrays).
unsafe fn get_values<T>(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut T,
    name: &str,
    get: impl Fn(&mut crate::instance::Instance, u32) -> Result<T, String>,
) -> fmi2Status {
    with(c, |i| {
        if nvr == 0 {
            return FMI2_OK;
        }
        if vr.is_null() || value.is_null() {
            return i.fail(&format!("{name}: null vr or value array"));
        }
        // SAFETY: the importer passes arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts_mut(value, nvr),
            )
        };
        for (r, v) in vr.iter().zip(value.iter_mut()) {
            match get(&mut i.instance, *r) {
                Ok(x) => *v = x,
                Err(e) => return i.fail(&format!("{name}: {e}")),
            }
        }
        FMI2_OK
    })
}

/// `fmi2Set<Type>`: every value of `vr` through `set` if `check` passes for all of them (all or
/// none are set), or the first failure logged.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements (the importer's arrays).
unsafe fn set_values<T: Copy>(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const T,
    name: &str,
    integer: bool,
    set: impl Fn(&mut crate::instance::Instance, u32, T) -> Result<(), String>,
) -> fmi2Status {
    with(c, |i| {
        if nvr == 0 {
            return FMI2_OK;
        }
        if vr.is_null() || value.is_null() {
            return i.fail(&format!("{name}: null vr or value array"));
        }
        // SAFETY: the importer passes arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts(value, nvr),
            )
        };
        for r in vr {
            if let Err(e) = i.instance.check_set(*r, integer) {
                return i.fail(&format!("{name}: {e} (no value of this call was set)"));
            }
        }
        for (r, v) in vr.iter().zip(value) {
            if let Err(e) = set(&mut i.instance, *r, *v) {
                return i.fail(&format!("{name}: {e}"));
            }
        }
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut f64,
) -> fmi2Status {
    // SAFETY: the importer's arrays of nvr elements.
    unsafe { get_values(c, vr, nvr, value, "fmi2GetReal", |i, r| i.get_real(r)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const f64,
) -> fmi2Status {
    // SAFETY: the importer's arrays of nvr elements.
    unsafe {
        set_values(c, vr, nvr, value, "fmi2SetReal", false, |i, r, v| {
            i.set_real(r, v)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut c_int,
) -> fmi2Status {
    // SAFETY: the importer's arrays of nvr elements.
    unsafe { get_values(c, vr, nvr, value, "fmi2GetInteger", |i, r| i.get_integer(r)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const c_int,
) -> fmi2Status {
    // SAFETY: the importer's arrays of nvr elements.
    unsafe {
        set_values(c, vr, nvr, value, "fmi2SetInteger", true, |i, r, v| {
            i.set_integer(r, v)
        })
    }
}

macro_rules! no_variables_of_type {
    ($get:ident, $set:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: *mut c_void,
            _vr: *const c_uint,
            nvr: usize,
            _value: *mut $t,
        ) -> fmi2Status {
            with(c, |i| {
                if nvr == 0 {
                    FMI2_OK
                } else {
                    i.fail(concat!(
                        stringify!($get),
                        ": the FMU has only Real and Integer variables"
                    ))
                }
            })
        }
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: *mut c_void,
            _vr: *const c_uint,
            nvr: usize,
            _value: *const $t,
        ) -> fmi2Status {
            with(c, |i| {
                if nvr == 0 {
                    FMI2_OK
                } else {
                    i.fail(concat!(
                        stringify!($set),
                        ": the FMU has only Real and Integer variables"
                    ))
                }
            })
        }
    };
}
no_variables_of_type!(fmi2GetBoolean, fmi2SetBoolean, c_int);
no_variables_of_type!(fmi2GetString, fmi2SetString, *const c_char);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> fmi2Status {
    with(c, |i| {
        if state.is_null() {
            return i.fail("fmi2GetFMUstate: null pointer");
        }
        let saved = Box::new(i.instance.save());
        // SAFETY: non-null out-pointer; a live saved state there is overwritten in place
        // (FMI: the state is updated), anything else is replaced by a new one.
        unsafe {
            let old = *state;
            if !old.is_null() && registry::is_state(old) {
                *(old as *mut Saved) = *saved;
            } else {
                let p = Box::into_raw(saved) as *mut c_void;
                registry::add_state(p);
                *state = p;
            }
        }
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> fmi2Status {
    with(c, |i| {
        if state.is_null() {
            return i.fail("fmi2SetFMUstate: null state");
        }
        if !registry::is_state(state) {
            return i.fail("fmi2SetFMUstate: not a state of this FMU (freed, or never made)");
        }
        // SAFETY: a live state made by fmi2GetFMUstate.
        let s = unsafe { &*(state as *const Saved) };
        let r = i.instance.restore(s);
        i.status(r)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> fmi2Status {
    with(c, |i| {
        if !state.is_null() {
            // SAFETY: non-null pointer to the importer's state handle.
            let p = unsafe { *state };
            if p.is_null() {
                return FMI2_OK;
            }
            if !registry::remove_state(p) {
                return i.fail(
                    "fmi2FreeFMUstate: not a state of this FMU (freed already, or never made)",
                );
            }
            // SAFETY: a live state made by fmi2GetFMUstate, now forgotten by the registry.
            unsafe {
                drop(Box::from_raw(p as *mut Saved));
                *state = std::ptr::null_mut();
            }
        }
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: *mut c_void,
    _s: *mut c_void,
    _size: *mut usize,
) -> fmi2Status {
    with(c, |i| {
        i.fail("serialising the FMU state is not supported (canSerializeFMUstate = false)")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: *mut c_void,
    _s: *mut c_void,
    _b: *mut c_char,
    _n: usize,
) -> fmi2Status {
    with(c, |i| i.fail("serialising the FMU state is not supported"))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: *mut c_void,
    _b: *const c_char,
    _n: usize,
    _s: *mut *mut c_void,
) -> fmi2Status {
    with(c, |i| i.fail("serialising the FMU state is not supported"))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: *mut c_void,
    _a: *const c_uint,
    _na: usize,
    _b: *const c_uint,
    _nb: usize,
    _dv: *const f64,
    _df: *mut f64,
) -> fmi2Status {
    with(c, |i| i.fail("directional derivatives are not provided"))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    order: *const c_int,
    value: *const f64,
) -> fmi2Status {
    with(c, |i| {
        if nvr == 0 {
            return FMI2_OK;
        }
        if vr.is_null() || order.is_null() || value.is_null() {
            return i.fail("fmi2SetRealInputDerivatives: null vr, order or value array");
        }
        // SAFETY: the importer passes arrays of nvr elements.
        let (vr, order, value) = unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts(order, nvr),
                std::slice::from_raw_parts(value, nvr),
            )
        };
        for ((r, o), v) in vr.iter().zip(order).zip(value) {
            if let Err(e) = i.instance.set_input_derivative(*r, *o, *v) {
                return i.fail(&format!("fmi2SetRealInputDerivatives: {e}"));
            }
        }
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: *mut c_void,
    _vr: *const c_uint,
    _n: usize,
    _order: *const c_int,
    _v: *mut f64,
) -> fmi2Status {
    with(c, |i| {
        i.fail("output derivatives are not provided (maxOutputDerivativeOrder = 0)")
    })
}
