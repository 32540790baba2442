//! The FMI 3.0 C ABI of the shared library inside every FMU: a small audited layer.
//!
//! Rules kept by every function here:
//! - an instance pointer is dereferenced only after it is found in [`LIVE`], the registry of
//!   pointers made by `Box::into_raw` in `fmi3InstantiateCoSimulation` and not yet freed
//!   (null and foreign pointers give `fmi3Error`);
//! - arrays are read only as `(pointer, length)` pairs the FMI contract makes valid for the
//!   call, and a null pointer with a non-zero length is an error, never dereferenced;
//! - no panic crosses the boundary: every body runs inside `catch_unwind` and a panic is
//!   reported as `fmi3Fatal`;
//! - instances are used through shared references only (state in `Cell`/`RefCell`), so an
//!   importer re-entering through the intermediate update creates no aliasing `&mut`.
//!
//! Functions of capabilities the FMUs do not declare (model exchange, scheduled execution,
//! FMU state, clocks, other types) are exported, as FMI 3.0 requires, and return `fmi3Error`.
#![allow(unsafe_code)]
// The argument lists are FMI 3.0's.
#![allow(clippy::too_many_arguments)]

use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::Mutex;

use crate::instance::{Access, CallResult, Instance};
use crate::io::IntermediateUpdateCallback;
use crate::models::ModelKind;

const OK: i32 = 0;
const ERROR: i32 = 3;
const FATAL: i32 = 4;

/// `fmi3LogMessageCallback`.
type LogMessageCallback = unsafe extern "C" fn(
    environment: *mut c_void,
    status: i32,
    category: *const c_char,
    message: *const c_char,
);

/// Addresses of the live instances.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

/// An instance with the importer's logger.
struct Handle {
    instance: Instance,
    log: Option<LogMessageCallback>,
    environment: *mut c_void,
    logging_on: std::cell::Cell<bool>,
    /// The texts last returned by fmi3GetString, kept until the next call of it (FMI 3.0:
    /// the importer copies them before calling the FMU again).
    returned: std::cell::RefCell<Vec<CString>>,
}

impl Handle {
    fn log(&self, status: i32, message: &str) {
        let Some(log) = self.log else { return };
        if !self.logging_on.get() && status == OK {
            return;
        }
        let text =
            CString::new(format!("{}: {message}", self.instance.name).replace('\0', " ")).unwrap_or_default();
        let category = c"logStatusError";
        // SAFETY: `log` is the importer's non-null logMessage callback with its environment,
        // valid for the instance's lifetime (FMI 3.0); both strings are NUL-terminated and
        // outlive the call.
        unsafe { log(self.environment, status, category.as_ptr(), text.as_ptr()) };
    }
}

fn is_live(ptr: *mut c_void) -> bool {
    !ptr.is_null() && LIVE.lock().map(|l| l.contains(&(ptr as usize))).unwrap_or(false)
}

/// Runs `f` on the live instance `ptr` and turns its outcome into a status.
fn call(ptr: *mut c_void, what: &str, f: impl FnOnce(&Handle) -> CallResult) -> i32 {
    if !is_live(ptr) {
        return ERROR;
    }
    // SAFETY: `ptr` is in LIVE, so it came from `Box::into_raw(Box<Handle>)` in
    // fmi3InstantiateCoSimulation and fmi3FreeInstance has not freed it (it leaves LIVE
    // first, and refuses while a step runs). Only a shared reference is made.
    let handle = unsafe { &*(ptr as *const Handle) };
    match catch_unwind(AssertUnwindSafe(|| f(handle))) {
        Ok(Ok(())) => OK,
        Ok(Err(message)) => {
            handle.log(ERROR, &format!("{what}: {message}"));
            ERROR
        }
        Err(_) => {
            handle.log(FATAL, &format!("{what}: internal error (panic caught at the FMI boundary)"));
            FATAL
        }
    }
}

/// The `n` elements at `ptr` (an empty slice for `n == 0`).
fn slice<'a, T>(ptr: *const T, n: usize) -> CallResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("a null array of {n} elements"));
    }
    // SAFETY: non-null and, by the FMI contract of the calling function, pointing to `n`
    // initialised elements valid for the duration of the call (the lifetime is that call's).
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// The `n` writable elements at `ptr`.
fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> CallResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(format!("a null output array of {n} elements"));
    }
    // SAFETY: non-null and, by the FMI contract, `n` writable elements owned by the importer
    // for the duration of the call and not aliased by anything this call reads.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A string argument (`None` for null).
fn string(ptr: *const c_char) -> Option<String> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: non-null, and FMI 3.0 passes NUL-terminated strings valid for the call.
    Some(unsafe { CStr::from_ptr(ptr) }.to_string_lossy().into_owned())
}

/// `fmi3GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3SetDebugLogging(
    instance: *mut c_void,
    logging_on: bool,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> i32 {
    call(instance, "fmi3SetDebugLogging", |h| {
        h.logging_on.set(logging_on);
        Ok(())
    })
}

/// `fmi3InstantiateCoSimulation`: null unless the token names one of the three FMUs.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    _event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const u32,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: Option<LogMessageCallback>,
    intermediate_update: Option<IntermediateUpdateCallback>,
) -> *mut c_void {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let name = string(instance_name).filter(|n| !n.trim().is_empty())?;
        let kind = ModelKind::from_token(&string(instantiation_token)?)?;
        let resources = string(resource_path).map(PathBuf::from);
        let instance = Instance::new(name, kind, resources, intermediate_update, instance_environment);
        let handle = Box::new(Handle {
            instance,
            log: log_message,
            environment: instance_environment,
            logging_on: std::cell::Cell::new(logging_on),
            returned: std::cell::RefCell::new(Vec::new()),
        });
        let ptr = Box::into_raw(handle) as *mut c_void;
        LIVE.lock().ok()?.push(ptr as usize);
        Some(ptr)
    }));
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// `fmi3FreeInstance`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3FreeInstance(instance: *mut c_void) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if !is_live(instance) {
            return;
        }
        {
            // SAFETY: live (see `call`); a shared reference to check that no step runs.
            let handle = unsafe { &*(instance as *const Handle) };
            if handle.instance.in_step() {
                handle.log(ERROR, "fmi3FreeInstance: not allowed inside an intermediate update");
                return;
            }
        }
        let Ok(mut live) = LIVE.lock() else { return };
        live.retain(|&p| p != instance as usize);
        drop(live);
        // SAFETY: `instance` came from `Box::into_raw` and has just left LIVE, so no later call
        // can reach it; no reference to it is held (no step runs), so it is freed exactly once.
        drop(unsafe { Box::from_raw(instance as *mut Handle) });
    }));
}

/// `fmi3EnterInitializationMode`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3EnterInitializationMode(
    instance: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> i32 {
    call(instance, "fmi3EnterInitializationMode", |h| h.instance.enter_initialization(start_time))
}

/// `fmi3ExitInitializationMode`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3ExitInitializationMode(instance: *mut c_void) -> i32 {
    call(instance, "fmi3ExitInitializationMode", |h| h.instance.exit_initialization())
}

/// `fmi3Terminate`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3Terminate(instance: *mut c_void) -> i32 {
    call(instance, "fmi3Terminate", |h| h.instance.terminate())
}

/// `fmi3Reset`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3Reset(instance: *mut c_void) -> i32 {
    call(instance, "fmi3Reset", |h| h.instance.reset())
}

/// `fmi3DoStep`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3DoStep(
    instance: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> i32 {
    call(instance, "fmi3DoStep", |h| {
        let result = h.instance.do_step(current_communication_point, communication_step_size);
        let end = if result.is_ok() {
            current_communication_point + communication_step_size
        } else {
            current_communication_point
        };
        for (flag, value) in
            [(event_handling_needed, false), (terminate_simulation, false), (early_return, false)]
        {
            if let Some(f) = slice_mut(flag, usize::from(!flag.is_null()))?.first_mut() {
                *f = value;
            }
        }
        if let Some(t) =
            slice_mut(last_successful_time, usize::from(!last_successful_time.is_null()))?.first_mut()
        {
            *t = end;
        }
        result
    })
}

fn get_as<T>(
    instance: *mut c_void,
    what: &str,
    vrs: *const u32,
    n_vrs: usize,
    values: *mut T,
    n_values: usize,
    access: Access,
    convert: impl Fn(f64) -> T,
) -> i32 {
    call(instance, what, |h| {
        let vrs = slice(vrs, n_vrs)?;
        let out = slice_mut(values, n_values)?;
        let mut buffer = vec![0.0; n_values];
        h.instance.get(vrs, access, &mut buffer)?;
        for (o, v) in out.iter_mut().zip(buffer) {
            *o = convert(v);
        }
        Ok(())
    })
}

fn set_as<T: Copy>(
    instance: *mut c_void,
    what: &str,
    vrs: *const u32,
    n_vrs: usize,
    values: *const T,
    n_values: usize,
    access: Access,
    convert: impl Fn(T) -> f64,
) -> i32 {
    call(instance, what, |h| {
        let vrs = slice(vrs, n_vrs)?;
        let values: Vec<f64> = slice(values, n_values)?.iter().map(|&v| convert(v)).collect();
        h.instance.set(vrs, access, &values)
    })
}

/// Exports the getter and the setter of one FMI type: `$get`/`$set` move values of C type
/// `$t` through [`get_as`]/[`set_as`] with the access `$access`, converting with `$from`
/// (the table's `f64` to `$t`) and `$to` (back).
macro_rules! typed_access {
    ($($get:ident, $set:ident, $t:ty, $access:expr, $from:expr, $to:expr, $what:literal;)*) => {$(
        #[doc = concat!("`", stringify!($get), "` (", $what, ").")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $get(i: *mut c_void, vr: *const u32, nvr: usize, v: *mut $t, nv: usize) -> i32 {
            get_as(i, stringify!($get), vr, nvr, v, nv, $access, $from)
        }

        #[doc = concat!("`", stringify!($set), "` (", $what, ").")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $set(i: *mut c_void, vr: *const u32, nvr: usize, v: *const $t, nv: usize) -> i32 {
            set_as(i, stringify!($set), vr, nvr, v, nv, $access, $to)
        }
    )*};
}

typed_access! {
    fmi3GetFloat64, fmi3SetFloat64, f64, Access::Float64, |x| x, |x| x, "Float64 variables";
    fmi3GetInt64, fmi3SetInt64, i64, Access::Int64, |x| x as i64, |x| x as f64, "Int64 and Enumeration variables";
    fmi3GetBoolean, fmi3SetBoolean, bool, Access::Boolean, |x| x != 0.0, |x| f64::from(u8::from(x)), "Boolean variables";
}

/// `fmi3GetString`: the texts, valid until the next fmi3GetString on the instance.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetString(
    i: *mut c_void,
    vr: *const u32,
    nvr: usize,
    v: *mut *const c_char,
    nv: usize,
) -> i32 {
    call(i, "fmi3GetString", |h| {
        let vrs = slice(vr, nvr)?;
        let out = slice_mut(v, nv)?;
        if vrs.len() != out.len() {
            return Err(format!("nValues = {nv}: must equal nValueReferences = {nvr} (scalars)"));
        }
        let texts = h.instance.get_texts(vrs)?;
        let mut returned = h.returned.try_borrow_mut().map_err(|_| "fmi3GetString: the instance is busy")?;
        *returned =
            texts.into_iter().map(|t| CString::new(t.replace('\0', " ")).unwrap_or_default()).collect();
        for (o, t) in out.iter_mut().zip(returned.iter()) {
            *o = t.as_ptr();
        }
        Ok(())
    })
}

/// `fmi3SetString` (a null string is refused).
#[unsafe(no_mangle)]
pub extern "C" fn fmi3SetString(
    i: *mut c_void,
    vr: *const u32,
    nvr: usize,
    v: *const *const c_char,
    nv: usize,
) -> i32 {
    call(i, "fmi3SetString", |h| {
        let vrs = slice(vr, nvr)?;
        let texts = slice(v, nv)?
            .iter()
            .map(|&p| string(p).ok_or_else(|| "a null string".to_string()))
            .collect::<CallResult<Vec<String>>>()?;
        h.instance.set_texts(vrs, &texts)
    })
}

/// `fmi3InstantiateModelExchange`: not offered (null).
#[unsafe(no_mangle)]
pub extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _instance_environment: *mut c_void,
    _log_message: *const c_void,
) -> *mut c_void {
    std::ptr::null_mut()
}

/// `fmi3InstantiateScheduledExecution`: not offered (null).
#[unsafe(no_mangle)]
pub extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _instance_environment: *mut c_void,
    _log_message: *const c_void,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> *mut c_void {
    std::ptr::null_mut()
}

fn unsupported(instance: *mut c_void, what: &str) -> i32 {
    let status =
        call(instance, what, |_| Err("not supported by this FMU (see its modelDescription.xml)".into()));
    if status == OK { ERROR } else { status }
}

/// Exports the FMI 3.0 functions of capabilities these FMUs do not declare: each checks its
/// instance, logs and returns `fmi3Error`; no other argument is read.
macro_rules! unsupported {
    ($($name:ident($($arg:ident: $ty:ty),*);)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not supported (`fmi3Error`).")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $name(instance: *mut c_void, $($arg: $ty),*) -> i32 {
            $(let _ = $arg;)*
            unsupported(instance, stringify!($name))
        }
    )*};
}

type Vrs = *const u32;
type Ptr = *const c_void;
type PtrMut = *mut c_void;

unsupported! {
    fmi3EnterEventMode();
    fmi3EnterStepMode();
    fmi3EnterConfigurationMode();
    fmi3ExitConfigurationMode();
    fmi3GetFloat32(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetInt8(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetUInt8(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetInt16(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetUInt16(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetInt32(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetUInt32(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetUInt64(vr: Vrs, nvr: usize, v: PtrMut, nv: usize);
    fmi3GetBinary(vr: Vrs, nvr: usize, sizes: PtrMut, v: PtrMut, nv: usize);
    fmi3GetClock(vr: Vrs, nvr: usize, v: PtrMut);
    fmi3SetFloat32(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetInt8(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetUInt8(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetInt16(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetUInt16(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetInt32(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetUInt32(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetUInt64(vr: Vrs, nvr: usize, v: Ptr, nv: usize);
    fmi3SetBinary(vr: Vrs, nvr: usize, sizes: Ptr, v: Ptr, nv: usize);
    fmi3SetClock(vr: Vrs, nvr: usize, v: Ptr);
    fmi3GetNumberOfVariableDependencies(vr: u32, n: PtrMut);
    fmi3GetVariableDependencies(dependent: u32, element: PtrMut, independents: PtrMut, elements: PtrMut, kinds: PtrMut, n: usize);
    fmi3GetFMUState(state: PtrMut);
    fmi3SetFMUState(state: Ptr);
    fmi3FreeFMUState(state: PtrMut);
    fmi3SerializedFMUStateSize(state: Ptr, size: PtrMut);
    fmi3SerializeFMUState(state: Ptr, bytes: PtrMut, size: usize);
    fmi3DeserializeFMUState(bytes: Ptr, size: usize, state: PtrMut);
    fmi3GetDirectionalDerivative(unknowns: Vrs, nu: usize, knowns: Vrs, nk: usize, seed: Ptr, ns: usize, sensitivity: PtrMut, nsens: usize);
    fmi3GetAdjointDerivative(unknowns: Vrs, nu: usize, knowns: Vrs, nk: usize, seed: Ptr, ns: usize, sensitivity: PtrMut, nsens: usize);
    fmi3GetIntervalDecimal(vr: Vrs, nvr: usize, intervals: PtrMut, qualifiers: PtrMut);
    fmi3GetIntervalFraction(vr: Vrs, nvr: usize, counters: PtrMut, resolutions: PtrMut, qualifiers: PtrMut);
    fmi3GetShiftDecimal(vr: Vrs, nvr: usize, shifts: PtrMut);
    fmi3GetShiftFraction(vr: Vrs, nvr: usize, counters: PtrMut, resolutions: PtrMut);
    fmi3SetIntervalDecimal(vr: Vrs, nvr: usize, intervals: Ptr);
    fmi3SetIntervalFraction(vr: Vrs, nvr: usize, counters: Ptr, resolutions: Ptr);
    fmi3SetShiftDecimal(vr: Vrs, nvr: usize, shifts: Ptr);
    fmi3SetShiftFraction(vr: Vrs, nvr: usize, counters: Ptr, resolutions: Ptr);
    fmi3EvaluateDiscreteStates();
    fmi3UpdateDiscreteStates(a: PtrMut, b: PtrMut, c: PtrMut, d: PtrMut, e: PtrMut, f: PtrMut);
    fmi3EnterContinuousTimeMode();
    fmi3CompletedIntegratorStep(no_set_prior: bool, enter_event_mode: PtrMut, terminate: PtrMut);
    fmi3SetTime(time: f64);
    fmi3SetContinuousStates(x: Ptr, n: usize);
    fmi3GetContinuousStateDerivatives(dx: PtrMut, n: usize);
    fmi3GetEventIndicators(z: PtrMut, n: usize);
    fmi3GetContinuousStates(x: PtrMut, n: usize);
    fmi3GetNominalsOfContinuousStates(x: PtrMut, n: usize);
    fmi3GetNumberOfEventIndicators(n: PtrMut);
    fmi3GetNumberOfContinuousStates(n: PtrMut);
    fmi3GetOutputDerivatives(vr: Vrs, nvr: usize, orders: Ptr, v: PtrMut, nv: usize);
    fmi3ActivateModelPartition(clock: u32, time: f64);
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn null_and_foreign_instances_are_refused_without_being_read() {
        let mut value = 0.0;
        let vr = 0u32;
        assert_eq!(fmi3GetFloat64(std::ptr::null_mut(), &vr, 1, &mut value, 1), ERROR);
        let mut foreign = 0u64;
        let ptr = (&raw mut foreign).cast::<c_void>();
        assert_eq!(
            fmi3DoStep(
                ptr,
                0.0,
                1e-3,
                false,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            ERROR
        );
        assert_eq!(fmi3GetClock(ptr, &vr, 1, std::ptr::null_mut()), ERROR);
        fmi3FreeInstance(ptr); // not ours: ignored
        assert!(
            fmi3InstantiateCoSimulation(
                c"x".as_ptr(),
                c"{not-a-token}".as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                None,
                None
            )
            .is_null()
        );
    }

    #[test]
    fn an_instance_lives_from_instantiate_to_free_and_checks_its_arrays() {
        let info = ModelKind::Damper.info();
        let token = CString::new(info.token()).unwrap();
        let i = fmi3InstantiateCoSimulation(
            c"damper".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!i.is_null());
        let vr = info.vr("c0a").unwrap();
        let mut value = 0.0;
        assert_eq!(fmi3GetFloat64(i, &vr, 1, &mut value, 1), OK);
        assert_eq!(value, 784.0);
        assert_eq!(fmi3GetFloat64(i, std::ptr::null(), 1, &mut value, 1), ERROR, "a null array");
        assert_eq!(fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0), OK);
        assert_eq!(fmi3ExitInitializationMode(i), OK);
        let (mut a, mut b, mut c, mut t) = (true, true, true, 0.0);
        assert_eq!(fmi3DoStep(i, 0.0, 1e-3, false, &mut a, &mut b, &mut c, &mut t), OK);
        assert!(!a && !b && !c && t == 1e-3);
        assert_eq!(fmi3Terminate(i), OK);
        fmi3FreeInstance(i);
        assert_eq!(fmi3GetFloat64(i, &vr, 1, &mut value, 1), ERROR, "freed");
    }
}
