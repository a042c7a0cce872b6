//! An FMI 2.0 co-simulation FMU of the hydrostrut strut.
//!
//! Inputs: relative displacement, relative velocity and the two valve currents, held over each
//! communication step; outputs: every quantity of the step (force, pressures, temperatures, valve
//! drops, flows, equilibrium error); parameters: the numeric parameters of the configuration,
//! with units. The configuration and any data files travel in the FMU's `resources/`. The
//! variables come from the library's tables ([`variables`]).
//!
//! Semantics: after `fmi2ExitInitializationMode` the strut starts in equilibrium at the inputs
//! set then; `fmi2DoStep(t, h)` advances it by `h` to the inputs set before the call (their
//! displacement and velocity are those at `t + h`, the currents are held over the step) and the
//! outputs are those at `t + h`: the same as `hydrostrut simulate` row by row.
//!
//! Every exported function catches panics and checks its arguments (null pointers, negative
//! steps, calls in the wrong state), returning `fmi2Error` instead of aborting the host. Each
//! instance owns its strut and state, so instances in one process are independent.

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]

pub mod variables;

use hydrostrut::config::{StrutConfig, PARAMETERS};
use hydrostrut::strut::{StepOutput, Strut, StrutInput, StrutModel, StrutState};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use variables::{Causality, Variable};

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

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    Failed,
}

/// One FMU instance.
struct Instance {
    name: CString,
    logger: Logger,
    env: *mut c_void,
    logging: bool,
    config: StrutConfig,
    base_dir: PathBuf,
    variables: Vec<Variable>,
    /// Parameter values by index into `PARAMETERS`.
    parameters: Vec<Option<f64>>,
    inputs: [f64; 4],
    strut: Option<Strut>,
    state: Option<StrutState>,
    output: StepOutput,
    phase: Phase,
    start_time: f64,
    time: f64,
}

/// A saved state for `fmi2GetFMUstate` / `fmi2SetFMUstate`.
struct Saved {
    inputs: [f64; 4],
    state: Option<StrutState>,
    output: StepOutput,
    phase: Phase,
    time: f64,
}

impl Instance {
    fn log(&self, status: fmi2Status, message: &str) {
        if status == FMI2_OK && !self.logging {
            return;
        }
        if let Some(logger) = self.logger {
            let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
            let category = CString::new(if status >= FMI2_ERROR {
                "logStatusError"
            } else {
                "logAll"
            })
            .unwrap_or_default();
            // SAFETY: the importer gave us this logger; we pass a "%s" format and a C string.
            unsafe {
                logger(
                    self.env,
                    self.name.as_ptr(),
                    status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            };
        }
    }

    fn fail(&mut self, message: &str) -> fmi2Status {
        self.log(FMI2_ERROR, message);
        FMI2_ERROR
    }

    fn input(&self) -> StrutInput {
        StrutInput {
            displacement_m: self.inputs[0],
            velocity_m_s: self.inputs[1],
            current_1_a: self.inputs[2],
            current_2_a: self.inputs[3],
        }
    }

    /// The configuration with the parameter values set by the importer.
    fn configured(&self) -> Result<StrutConfig, String> {
        let mut value = toml::Value::try_from(&self.config).map_err(|e| e.to_string())?;
        for (k, p) in PARAMETERS.iter().enumerate() {
            if let Some(v) = self.parameters[k] {
                let slot = if p.section.is_empty() {
                    value.get_mut(p.key)
                } else {
                    value.get_mut(p.section).and_then(|s| s.get_mut(p.key))
                };
                if let Some(slot) = slot {
                    *slot = if matches!(slot, toml::Value::Integer(_))
                        && v.fract() == 0.0
                        && v.abs() < 9e15
                    {
                        toml::Value::Integer(v as i64)
                    } else {
                        toml::Value::Float(v)
                    };
                }
            }
        }
        value.try_into().map_err(|e: toml::de::Error| e.to_string())
    }

    fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.iter().find(|v| v.vr == vr)
    }

    fn get(&self, vr: u32) -> Option<f64> {
        let v = self.variable(vr)?;
        Some(match v.causality {
            Causality::Input => self.inputs[v.index],
            Causality::Output => self.output.values()[v.index],
            Causality::Parameter => self.parameters[v.index].or(v.start).unwrap_or(f64::NAN),
        })
    }

    fn set(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let v = self
            .variable(vr)
            .ok_or_else(|| format!("no variable with value reference {vr}"))?
            .clone();
        match v.causality {
            Causality::Input => {
                self.inputs[v.index] = value;
                Ok(())
            }
            Causality::Output => Err(format!("{} is an output and cannot be set", v.name)),
            Causality::Parameter => {
                if matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
                    self.parameters[v.index] = Some(value);
                    Ok(())
                } else {
                    Err(format!(
                        "parameter {} is fixed after initialisation",
                        v.name
                    ))
                }
            }
        }
    }
}

/// Runs `f` on the instance behind `c`, catching panics; a null instance is an error.
fn with<F: FnOnce(&mut Instance) -> fmi2Status>(c: *mut c_void, f: F) -> fmi2Status {
    if c.is_null() {
        return FMI2_ERROR;
    }
    // SAFETY: `c` was returned by fmi2Instantiate (a boxed Instance) and not yet freed.
    let inst = unsafe { &mut *(c as *mut Instance) };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => s,
        Err(_) => {
            inst.phase = Phase::Failed;
            inst.log(FMI2_FATAL, "internal error (panic) caught");
            FMI2_ERROR
        }
    }
}

unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// Percent-decoded path of a `file:` URI (or a plain path).
fn uri_to_path(uri: &str) -> PathBuf {
    let rest = uri
        .strip_prefix("file://")
        .or_else(|| uri.strip_prefix("file:"))
        .unwrap_or(uri);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        if bytes[k] == b'%' && k + 2 < bytes.len() {
            if let Ok(v) = u8::from_str_radix(
                std::str::from_utf8(&bytes[k + 1..k + 3]).unwrap_or("zz"),
                16,
            ) {
                out.push(v);
                k += 3;
                continue;
            }
        }
        out.push(bytes[k]);
        k += 1;
    }
    PathBuf::from(String::from_utf8_lossy(&out).to_string())
}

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
    _n: usize,
    _categories: *const *const c_char,
) -> fmi2Status {
    with(c, |i| {
        i.logging = logging_on != 0;
        FMI2_OK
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
    let made = catch_unwind(|| -> Result<Box<Instance>, (Logger, *mut c_void, String)> {
        let (logger, env) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            // SAFETY: non-null pointer to the importer's callback struct.
            let f = unsafe { &*functions };
            (f.logger, f.component_environment)
        };
        let fail = |m: String| (logger, env, m);
        // SAFETY: NUL-terminated strings from the importer (checked for null).
        let name =
            unsafe { c_str(instance_name) }.ok_or_else(|| fail("instanceName is null".into()))?;
        if fmu_type != 1 {
            return Err(fail(
                "this FMU supports co-simulation only (fmi2CoSimulation)".into(),
            ));
        }
        let resources = unsafe { c_str(resource_location) }
            .ok_or_else(|| fail("fmuResourceLocation is null".into()))?;
        let dir = uri_to_path(resources);
        let path = dir.join("config.toml");
        let text = std::fs::read_to_string(&path)
            .map_err(|e| fail(format!("{}: cannot read: {e}", path.display())))?;
        let config: StrutConfig =
            toml::from_str(&text).map_err(|e| fail(format!("{}: {e}", path.display())))?;
        let expected = variables::guid(&text);
        if let Some(g) = unsafe { c_str(guid) } {
            if g != expected {
                return Err(fail(format!(
                    "GUID {g} does not match the FMU's resources ({expected})"
                )));
            }
        }
        let vars = variables::variables(&config);
        Ok(Box::new(Instance {
            name: CString::new(name).unwrap_or_default(),
            logger,
            env,
            logging: logging_on != 0,
            config,
            base_dir: dir,
            variables: vars,
            parameters: vec![None; PARAMETERS.len()],
            inputs: [0.0; 4],
            strut: None,
            state: None,
            output: StepOutput::default(),
            phase: Phase::Instantiated,
            start_time: 0.0,
            time: 0.0,
        }))
    });
    match made {
        Ok(Ok(b)) => Box::into_raw(b) as *mut c_void,
        Ok(Err((logger, env, message))) => {
            if let Some(l) = logger {
                let msg = CString::new(message).unwrap_or_default();
                // SAFETY: as in Instance::log.
                unsafe {
                    l(
                        env,
                        instance_name,
                        FMI2_ERROR,
                        c"logStatusError".as_ptr(),
                        c"%s".as_ptr(),
                        msg.as_ptr(),
                    )
                };
            }
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    if !c.is_null() {
        let _ = catch_unwind(|| {
            // SAFETY: `c` came from Box::into_raw in fmi2Instantiate.
            drop(unsafe { Box::from_raw(c as *mut Instance) });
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
        if i.phase != Phase::Instantiated {
            return i.fail("fmi2SetupExperiment is allowed only after fmi2Instantiate");
        }
        if !start_time.is_finite() {
            return i.fail("startTime is not finite");
        }
        i.start_time = start_time;
        i.time = start_time;
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        if i.phase != Phase::Instantiated {
            return i.fail("fmi2EnterInitializationMode is allowed only after fmi2Instantiate or fmi2SetupExperiment");
        }
        i.phase = Phase::Initialization;
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        if i.phase != Phase::Initialization {
            return i.fail("fmi2ExitInitializationMode is allowed only in initialisation mode");
        }
        let cfg = match i.configured() {
            Ok(c) => c,
            Err(e) => return i.fail(&format!("parameters: {e}")),
        };
        let strut = match cfg.build(&i.base_dir) {
            Ok(s) => s,
            Err(e) => return i.fail(&e.to_string()),
        };
        match strut.start(i.start_time, &i.input()) {
            Ok((state, out)) => {
                i.state = Some(state);
                i.output = out;
                i.strut = Some(strut);
                i.phase = Phase::Stepping;
                FMI2_OK
            }
            Err(e) => {
                i.phase = Phase::Failed;
                i.fail(&e.to_string())
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        i.phase = Phase::Terminated;
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> fmi2Status {
    with(c, |i| {
        i.phase = Phase::Instantiated;
        i.strut = None;
        i.state = None;
        i.output = StepOutput::default();
        i.inputs = [0.0; 4];
        i.parameters = vec![None; PARAMETERS.len()];
        i.time = 0.0;
        i.start_time = 0.0;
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
    with(c, |i| {
        if nvr == 0 {
            return FMI2_OK;
        }
        if vr.is_null() || value.is_null() {
            return i.fail("fmi2GetReal: null vr or value array");
        }
        // SAFETY: the importer passes arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts_mut(value, nvr),
            )
        };
        for (r, v) in vr.iter().zip(value.iter_mut()) {
            match i.get(*r) {
                Some(x) => *v = x,
                None => {
                    return i.fail(&format!(
                        "fmi2GetReal: no variable with value reference {r}"
                    ))
                }
            }
        }
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const f64,
) -> fmi2Status {
    with(c, |i| {
        if nvr == 0 {
            return FMI2_OK;
        }
        if vr.is_null() || value.is_null() {
            return i.fail("fmi2SetReal: null vr or value array");
        }
        if matches!(i.phase, Phase::Terminated | Phase::Failed) {
            return i.fail("fmi2SetReal after termination or an error");
        }
        // SAFETY: the importer passes arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts(value, nvr),
            )
        };
        for (r, v) in vr.iter().zip(value) {
            if let Err(e) = i.set(*r, *v) {
                return i.fail(&format!("fmi2SetReal: {e}"));
            }
        }
        FMI2_OK
    })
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
                        ": the FMU has only Real variables"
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
                        ": the FMU has only Real variables"
                    ))
                }
            })
        }
    };
}
no_variables_of_type!(fmi2GetInteger, fmi2SetInteger, c_int);
no_variables_of_type!(fmi2GetBoolean, fmi2SetBoolean, c_int);
no_variables_of_type!(fmi2GetString, fmi2SetString, *const c_char);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> fmi2Status {
    with(c, |i| {
        if state.is_null() {
            return i.fail("fmi2GetFMUstate: null pointer");
        }
        let saved = Box::new(Saved {
            inputs: i.inputs,
            state: i.state,
            output: i.output,
            phase: i.phase,
            time: i.time,
        });
        // SAFETY: non-null out-pointer; an existing saved state there is replaced (freed).
        unsafe {
            if !(*state).is_null() {
                drop(Box::from_raw(*state as *mut Saved));
            }
            *state = Box::into_raw(saved) as *mut c_void;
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
        // SAFETY: made by fmi2GetFMUstate.
        let s = unsafe { &*(state as *const Saved) };
        i.inputs = s.inputs;
        i.state = s.state;
        i.output = s.output;
        i.phase = s.phase;
        i.time = s.time;
        FMI2_OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> fmi2Status {
    with(c, |_| {
        if !state.is_null() {
            // SAFETY: made by fmi2GetFMUstate.
            unsafe {
                if !(*state).is_null() {
                    drop(Box::from_raw(*state as *mut Saved));
                    *state = std::ptr::null_mut();
                }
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
    _vr: *const c_uint,
    _n: usize,
    _order: *const c_int,
    _v: *const f64,
) -> fmi2Status {
    with(c, |i| {
        i.fail("input derivatives are not supported (canInterpolateInputs = false)")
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

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: *mut c_void,
    t: f64,
    h: f64,
    _no_set_prior: c_int,
) -> fmi2Status {
    with(c, |i| {
        if i.phase != Phase::Stepping {
            return i.fail("fmi2DoStep is allowed only after fmi2ExitInitializationMode");
        }
        if !(h.is_finite() && h > 0.0) {
            return i.fail(&format!(
                "fmi2DoStep: communication step size {h} must be finite and positive"
            ));
        }
        if !t.is_finite() || (t - i.time).abs() > 1e-9 * h.max(t.abs()).max(1.0) {
            return i.fail(&format!(
                "fmi2DoStep: currentCommunicationPoint {t} differs from the FMU's time {}",
                i.time
            ));
        }
        let input = i.input();
        let (strut, state) = match (&i.strut, &mut i.state) {
            (Some(s), Some(st)) => (s, st),
            _ => return i.fail("fmi2DoStep: not initialised"),
        };
        match strut.step(state, h, &input) {
            Ok(out) => {
                i.output = out;
                i.time = t + h;
                FMI2_OK
            }
            Err(e) => {
                i.phase = Phase::Failed;
                i.fail(&e.to_string())
            }
        }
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
            unsafe { *value = i.time };
            FMI2_OK
        } else {
            FMI2_DISCARD
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut c_int,
) -> fmi2Status {
    with(c, |_| FMI2_DISCARD)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut c_int,
) -> fmi2Status {
    with(c, |_| FMI2_DISCARD)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut *const c_char,
) -> fmi2Status {
    with(c, |_| FMI2_DISCARD)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_become_paths() {
        assert_eq!(
            uri_to_path("file:///tmp/a%20b/resources"),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(uri_to_path("file:/tmp/x"), PathBuf::from("/tmp/x"));
    }

    #[test]
    fn model_description_lists_every_output_in_the_structure() {
        let cfg = StrutConfig::full_layout();
        let text = toml::to_string(&cfg).unwrap();
        let xml = variables::model_description(&cfg, &text);
        let outputs = xml.matches("causality=\"output\"").count();
        assert_eq!(xml.matches("<Unknown ").count(), 2 * outputs);
        assert!(
            xml.contains("name=\"force_n\"")
                && xml.contains("name=\"accumulator_2.charge_volume_m3\"")
        );
        assert_eq!(xml.matches("causality=\"input\"").count(), 4);
    }

    #[test]
    fn null_instances_and_bad_calls_are_errors() {
        unsafe {
            assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 1), FMI2_ERROR);
            assert_eq!(
                fmi2GetReal(
                    std::ptr::null_mut(),
                    std::ptr::null(),
                    1,
                    std::ptr::null_mut()
                ),
                FMI2_ERROR
            );
            assert!(fmi2Instantiate(
                std::ptr::null(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
        }
    }
}
