//! The C side of the framework: the FMI 2.0 C types, and one generic function
//! per API call that turns the importer's pointers into safe values, catches
//! every panic, and calls [`Instance`]. All `unsafe` code of the framework is
//! here; [`export_fmi2!`](crate::export_fmi2) (in `exports.rs`) defines the
//! `#[no_mangle]` symbols of one model, each a line into this layer.

#![allow(
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    clippy::missing_safety_doc
)]

mod exports;
pub use exports::*;
mod exports3;
pub use exports3::*;
pub mod fmi3;
mod fmi3_types;
pub use fmi3_types::*;

/// What the exported functions need in scope.
#[doc(hidden)]
pub mod prelude {
    pub use super::*;
    pub use crate::instance::Call;
    pub use libc::{c_char, c_int, size_t};
    pub use std::ptr;
}

use super::instance::{Call, Failure, Function, Instance, Snapshot, StatusKind};
use super::xml::{self, Guid};
use super::{Model, Status};
use libc::{c_char, c_double, c_int, c_uint, c_void, size_t};
use std::cell::Cell;
use std::ffi::{CStr, CString};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;
use std::sync::{Once, OnceLock};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = c_double;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
/// A C enum, taken as `int` so that no value an importer passes is UB.
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub type fmi2CallbackLogger =
    Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>;
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(size_t, size_t) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (Model Exchange), filled by `fmi2NewDiscreteStates`.
#[repr(C)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// Marks a live component, so that a stale or foreign pointer is refused
/// rather than used (as far as reading one word of it allows).
const LIVE: u64 = 0x4253_4548_5341_0002;
const FREED: u64 = 0xdead_0000_dead_0000;

/// What an `fmi2Component` points to.
struct Component<M: Model> {
    cookie: u64,
    instance: Instance<M>,
    /// FMU states this instance handed out and has not freed.
    states: Vec<*mut Snapshot<M>>,
}

pub fn status(s: Status) -> fmi2Status {
    s as fmi2Status
}

unsafe fn component<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Component<M>> {
    let c = c.cast::<Component<M>>();
    if c.is_null() || !c.is_aligned() {
        return None;
    }
    // SAFETY: non-null and aligned; the cookie tells a live component of ours.
    let component = unsafe { &mut *c };
    (component.cookie == LIVE).then_some(component)
}

thread_local! {
    /// Whether this thread is inside an FMI call, where a panic is caught and
    /// reported through the logger only.
    static IN_FMI_CALL: Cell<bool> = const { Cell::new(false) };
}

/// Replaces std's panic hook once per load so that a panic caught at the C
/// boundary prints nothing on the importer's console (the logger gets it).
/// Outside FMI calls (a Rust program linking the framework) it still says
/// what panicked. The hook is a zero-sized closure: no heap, nothing left
/// behind when the library is unloaded.
fn silence_caught_panics() {
    static INSTALLED: Once = Once::new();
    INSTALLED.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            if !IN_FMI_CALL.try_with(Cell::get).unwrap_or(true) {
                eprintln!("{info}");
            }
        }));
    });
}

/// Runs `f` marked as inside an FMI call, catching any panic.
fn catching<T>(f: impl FnOnce() -> T) -> std::thread::Result<T> {
    let outer = IN_FMI_CALL.with(|flag| flag.replace(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_FMI_CALL.with(|flag| flag.set(outer));
    result
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `body` on the instance behind `c` if `call` is allowed in its state.
/// No panic leaves: one is logged and returns fmi2Error.
unsafe fn guarded<M: Model, C: Function>(
    c: fmi2Component,
    call: C,
    body: impl FnOnce(&mut Instance<M>, &mut Vec<*mut Snapshot<M>>) -> Result<Status, Failure>,
) -> fmi2Status {
    let result = catching(|| {
        // SAFETY: `component` refuses NULL, misaligned and foreign pointers.
        let Some(comp) = (unsafe { component::<M>(c) }) else {
            return Status::Error;
        };
        let Component { instance, states, .. } = comp;
        instance.run(call, |inst| body(inst, states)).unwrap_or_else(|s| s)
    });
    match result {
        Ok(s) => status(s),
        Err(payload) => {
            // SAFETY: the same pointer, checked again by `component` after the panic.
            if let Some(comp) = unsafe { component::<M>(c) } {
                let message = format!("{}: internal error: {}", call.name(), panic_message(&*payload));
                let _ = catching(|| comp.instance.fail(&message));
            }
            status(Status::Error)
        }
    }
}

/// `ptr[..n]`, refusing NULL (when `n > 0`), misaligned or oversized arrays.
unsafe fn slice<'a, T>(ptr: *const T, n: size_t, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    if !ptr.is_aligned() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return Err(format!("{what} is not a valid array of {n} elements"));
    }
    // SAFETY: the importer promises n readable elements at ptr, checked above for
    // what can be checked.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], Failure> {
    // SAFETY: the caller's contract, as for `slice`, checked there.
    unsafe { slice(ptr.cast_const(), n, what) }?;
    if n == 0 {
        return Ok(&mut []);
    }
    // SAFETY: as in `slice`; the importer hands the array over for writing.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A C string, or None for NULL. Invalid UTF-8 is replaced, not refused.
unsafe fn string(ptr: fmi2String) -> Option<String> {
    // SAFETY: a non-NULL fmi2String is a NUL-terminated C string.
    (!ptr.is_null()).then(|| unsafe { CStr::from_ptr(ptr) }.to_string_lossy().into_owned())
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).expect("NULs were replaced")
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2Instantiate`; `cached` holds the model's GUID once computed (a
/// static of the exporting crate).
#[allow(clippy::too_many_arguments)] // fmi2Instantiate's own arguments
pub unsafe fn instantiate<M: Model>(
    cached: &OnceLock<Result<Guid, ()>>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    silence_caught_panics();
    let result = catching(|| {
        if functions.is_null() || !functions.is_aligned() {
            return ptr::null_mut();
        }
        // SAFETY: checked non-NULL; copied, so the importer may free it later.
        let (logger, environment) = unsafe { ((*functions).logger, (*functions).componentEnvironment) };
        // SAFETY: instanceName is NULL or a NUL-terminated C string (FMI 2.0).
        let name = unsafe { string(instance_name) };
        let c_name = c_string(name.as_deref().unwrap_or(""));
        let log: super::instance::Logger = Box::new(move |s: Status, category: &str, message: &str| {
            if let Some(logger) = logger {
                let (category, message) = (c_string(category), c_string(message));
                // SAFETY: the importer's logger, called as fmi2CallbackLogger with
                // "%s" as the format so that a '%' in the text is harmless.
                unsafe {
                    logger(
                        environment,
                        c_name.as_ptr(),
                        status(s),
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        message.as_ptr(),
                    )
                };
            }
        });
        let Some(name) = name else {
            log(Status::Error, "logStatusError", "fmi2Instantiate: instanceName is NULL");
            return ptr::null_mut();
        };
        // SAFETY: fmuGUID is NULL or a NUL-terminated C string.
        let Some(guid) = (unsafe { string(guid) }) else {
            log(Status::Error, "logStatusError", "fmi2Instantiate: fmuGUID is NULL");
            return ptr::null_mut();
        };
        // SAFETY: fmuResourceLocation is NULL or a NUL-terminated C string.
        let resources = unsafe { string(resource_location) };
        // The table's own check fails only for a model that should never have
        // been packaged; the reason is not cached (it would need the heap).
        let expected = match cached.get_or_init(|| xml::guid::<M>().map_err(|_| ())) {
            Ok(expected) => *expected,
            Err(()) => {
                let why = xml::guid::<M>().err().unwrap_or_default();
                log(
                    Status::Error,
                    "logStatusError",
                    &format!("fmi2Instantiate: the model cannot be exported: {why}"),
                );
                return ptr::null_mut();
            }
        };
        let interface =
            match Instance::<M>::check_instantiation(&name, fmu_type, &guid, &expected, resources.as_deref()) {
                Ok(interface) => interface,
                Err(message) => {
                    log(Status::Error, "logStatusError", &message);
                    return ptr::null_mut();
                }
            };
        let instance = Instance::<M>::new(&name, expected, interface, log, logging_on != fmi2False);
        instance.trace(|| {
            format!(
                "fmi2Instantiate: instance \"{name}\" of {} for {}",
                M::INFO.model_identifier,
                interface.name()
            )
        });
        Box::into_raw(Box::new(Component {
            cookie: LIVE,
            instance,
            states: Vec::new(),
        }))
        .cast()
    });
    result.unwrap_or(ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let _ = catching(|| {
        // SAFETY: `component` refuses NULL, misaligned and foreign pointers.
        if let Some(comp) = unsafe { component::<M>(c) } {
            comp.instance.trace(|| "fmi2FreeInstance".into());
            comp.cookie = FREED;
            // SAFETY: every pointer in `states` came from Box::into_raw.
            for state in comp.states.drain(..) {
                // SAFETY: every pointer in `states` came from Box::into_raw and is freed once.
                drop(unsafe { Box::from_raw(state) });
            }
            // SAFETY: a live component of ours (checked above, now marked freed), from Box::into_raw.
            drop(unsafe { Box::from_raw(c.cast::<Component<M>>()) });
        }
    });
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { set_debug_logging_as::<M, _>(Call::SetDebugLogging, c, logging_on, n, categories) }
}

pub unsafe fn set_debug_logging_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let pointers = slice(categories, n, "categories[]")?;
            let mut names = Vec::with_capacity(n);
            for (i, &p) in pointers.iter().enumerate() {
                names.push(string(p).ok_or_else(|| format!("categories[{i}] is NULL"))?);
            }
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            inst.set_debug_logging(logging_on != fmi2False, &names)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, Call::SetupExperiment, |inst, _| {
            inst.trace(|| format!("fmi2SetupExperiment: startTime = {start_time}, stopTime = {stop_time} (defined: {stop_time_defined})"));
            let stop = (stop_time_defined != fmi2False).then_some(stop_time);
            inst.setup_experiment(start_time, stop)?;
            Ok(Status::Ok)
        })
    }
}

/// The calls that take only the instance.
pub unsafe fn simple<M: Model>(c: fmi2Component, call: Call) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            inst.trace(|| call.name().into());
            match call {
                Call::EnterInitializationMode => inst.enter_initialization_mode()?,
                Call::ExitInitializationMode => inst.exit_initialization_mode()?,
                Call::Terminate => inst.terminate()?,
                Call::Reset => inst.reset()?,
                Call::CancelStep => return Err("no asynchronous step is in progress".into()),
                Call::EnterEventMode => inst.enter_event_mode()?,
                Call::EnterContinuousTimeMode => inst.enter_continuous_time_mode()?,
                other => return Err(format!("{} takes arguments", other.name())),
            }
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { get_real_as::<M, _>(Call::GetReal, c, vr, n, value) }
}

pub unsafe fn get_real_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            let values = slice_mut(value, n, "value[]")?;
            inst.get_real(vrs, values)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { set_real_as::<M, _>(Call::SetReal, c, vr, n, value) }
}

pub unsafe fn set_real_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            let values = slice(value, n, "value[]")?;
            inst.trace(|| format!("fmi2SetReal: vr = {vrs:?}, value = {values:?}"));
            inst.set_real(vrs, values)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { get_integer_as::<M, _>(Call::GetInteger, c, vr, n, value) }
}

pub unsafe fn get_integer_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            let values = slice_mut(value, n, "value[]")?;
            inst.get_integer(vrs, values)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { set_integer_as::<M, _>(Call::SetInteger, c, vr, n, value) }
}

pub unsafe fn set_integer_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            let values = slice(value, n, "value[]")?;
            inst.trace(|| format!("fmi2SetInteger: vr = {vrs:?}, value = {values:?}"));
            inst.set_integer(vrs, values)?;
            Ok(Status::Ok)
        })
    }
}

/// Get and set of Boolean and String: checked like the others; this
/// framework's models have no such variables.
pub unsafe fn other_type<M: Model, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const T,
) -> fmi2Status {
    let type_name = match call {
        Call::GetBoolean | Call::SetBoolean => "a Boolean",
        _ => "a String",
    };
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            slice(value, n, "value[]")?;
            inst.no_variables_of_type(type_name, vrs)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { get_fmu_state_as::<M, _>(Call::GetFMUstate, c, state) }
}

pub unsafe fn get_fmu_state_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, states| {
            let slot = slice_mut(state, 1, "FMUstate")?;
            store_current_state(slot, states, inst)
        })
    }
}

/// Puts the instance's state into `*slot`: in place if it holds one of our
/// states (no allocation for a model whose `clone_from` reuses storage),
/// else as a new one.
fn store_current_state<M: Model>(
    slot: &mut [fmi2FMUstate],
    states: &mut Vec<*mut Snapshot<M>>,
    inst: &Instance<M>,
) -> Result<Status, Failure> {
    let existing = slot[0].cast::<Snapshot<M>>();
    if existing.is_null() {
        let fresh = Box::into_raw(Box::new(inst.get_fmu_state()));
        states.push(fresh);
        slot[0] = fresh.cast();
    } else if states.contains(&existing) {
        // SAFETY: one of ours, alive (it is in `states`).
        inst.get_fmu_state_into(unsafe { &mut *existing });
    } else {
        return Err(format!(
            "*FMUstate = {existing:p} is neither NULL nor an FMU state of this instance"
        ));
    }
    Ok(Status::Ok)
}

/// Puts `snapshot` into `*slot`: in place if it holds one of our states,
/// else as a new one.
fn store_state<M: Model>(
    slot: &mut [fmi2FMUstate],
    states: &mut Vec<*mut Snapshot<M>>,
    snapshot: Snapshot<M>,
) -> Result<Status, Failure> {
    let existing = slot[0].cast::<Snapshot<M>>();
    if existing.is_null() {
        let fresh = Box::into_raw(Box::new(snapshot));
        states.push(fresh);
        slot[0] = fresh.cast();
    } else if states.contains(&existing) {
        // SAFETY: one of ours, alive (it is in `states`).
        unsafe { *existing = snapshot };
    } else {
        return Err(format!(
            "*FMUstate = {existing:p} is neither NULL nor an FMU state of this instance"
        ));
    }
    Ok(Status::Ok)
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { set_fmu_state_as::<M, _>(Call::SetFMUstate, c, state) }
}

pub unsafe fn set_fmu_state_as<M: Model, C: Function>(call: C, c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, states| {
            let known = Component::<M>::owns_in(states, state)?;
            inst.set_fmu_state(&*known);
            Ok(Status::Ok)
        })
    }
}

impl<M: Model> Component<M> {
    fn owns_in(states: &[*mut Snapshot<M>], state: fmi2FMUstate) -> Result<*mut Snapshot<M>, Failure> {
        let state = state.cast::<Snapshot<M>>();
        if state.is_null() {
            return Err("the FMU state is NULL".into());
        }
        if states.contains(&state) {
            Ok(state)
        } else {
            Err(format!("{state:p} is not an FMU state of this instance (or was freed)"))
        }
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { free_fmu_state_as::<M, _>(Call::FreeFMUstate, c, state) }
}

pub unsafe fn free_fmu_state_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |_, states| {
            let slot = slice_mut(state, 1, "FMUstate")?;
            if slot[0].is_null() {
                return Ok(Status::Ok);
            }
            let known = Component::<M>::owns_in(states, slot[0])?;
            states.retain(|&s| s != known);
            drop(Box::from_raw(known));
            slot[0] = ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { serialized_fmu_state_size_as::<M, _>(Call::SerializedFMUstateSize, c, state, size) }
}

pub unsafe fn serialized_fmu_state_size_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, states| {
            let out = slice_mut(size, 1, "size")?;
            let known = Component::<M>::owns_in(states, state)?;
            out[0] = inst.serialize(&*known)?.len();
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { serialize_fmu_state_as::<M, _>(Call::SerializeFMUstate, c, state, bytes, size) }
}

pub unsafe fn serialize_fmu_state_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, states| {
            let known = Component::<M>::owns_in(states, state)?;
            let data = inst.serialize(&*known)?;
            if size != data.len() {
                return Err(format!(
                    "size = {size}, but the state serializes to {} bytes (fmi2SerializedFMUstateSize)",
                    data.len()
                ));
            }
            let out = slice_mut(bytes.cast::<u8>(), size, "serializedState[]")?;
            out.copy_from_slice(&data);
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { deserialize_fmu_state_as::<M, _>(Call::DeSerializeFMUstate, c, bytes, size, state) }
}

pub unsafe fn deserialize_fmu_state_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, states| {
            let data = slice(bytes.cast::<u8>(), size, "serializedState[]")?;
            let slot = slice_mut(state, 1, "FMUstate")?;
            let snapshot = inst.deserialize(data)?;
            store_state(slot, states, snapshot)
        })
    }
}

pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: size_t,
    known: *const fmi2ValueReference,
    n_known: size_t,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe {
        get_directional_derivative_as::<M, _>(
            Call::GetDirectionalDerivative,
            c,
            unknown,
            n_unknown,
            known,
            n_known,
            dv_known,
            dv_unknown,
        )
    }
}

#[allow(clippy::too_many_arguments)] // the standard's arguments and the call
pub unsafe fn get_directional_derivative_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: size_t,
    known: *const fmi2ValueReference,
    n_known: size_t,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let unknowns = slice(unknown, n_unknown, "vUnknown_ref[]")?;
            let knowns = slice(known, n_known, "vKnown_ref[]")?;
            let seed = slice(dv_known, n_known, "dvKnown[]")?;
            let out = slice_mut(dv_unknown, n_unknown, "dvUnknown[]")?;
            inst.directional_derivative(unknowns, knowns, seed, out)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, Call::SetRealInputDerivatives, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            let orders = slice(order, n, "order[]")?;
            let values = slice(value, n, "value[]")?;
            inst.trace(|| format!("fmi2SetRealInputDerivatives: vr = {vrs:?}, order = {orders:?}, value = {values:?}"));
            inst.set_real_input_derivatives(vrs, orders, values)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, Call::GetRealOutputDerivatives, |inst, _| {
            let vrs = slice(vr, n, "vr[]")?;
            let orders = slice(order, n, "order[]")?;
            let values = slice_mut(value, n, "value[]")?;
            inst.get_real_output_derivatives(vrs, orders, values)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_point: fmi2Real,
    step: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, Call::DoStep, |inst, _| {
            inst.trace(|| {
                format!("fmi2DoStep: currentCommunicationPoint = {current_point}, communicationStepSize = {step}")
            });
            inst.do_step(current_point, step)
        })
    }
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { set_time_as::<M, _>(Call::SetTime, c, time) }
}

pub unsafe fn set_time_as<M: Model, C: Function>(call: C, c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            inst.trace(|| format!("fmi2SetTime: time = {time}"));
            inst.set_time(time)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn set_continuous_states<M: Model>(c: fmi2Component, x: *const fmi2Real, nx: size_t) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe { set_continuous_states_as::<M, _>(Call::SetContinuousStates, c, x, nx) }
}

pub unsafe fn set_continuous_states_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    x: *const fmi2Real,
    nx: size_t,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's array becomes a slice through `slice`, which refuses NULL,
    // misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let values = slice(x, nx, "x[]")?;
            inst.trace(|| format!("fmi2SetContinuousStates: x = {values:?}"));
            inst.set_continuous_states(values)?;
            Ok(Status::Ok)
        })
    }
}

/// The Model Exchange getters of one array: `get` fills `values[..n]`.
pub unsafe fn get_state_array<M: Model, C: Function>(
    c: fmi2Component,
    call: C,
    values: *mut fmi2Real,
    n: size_t,
    what: &'static str,
    get: impl FnOnce(&mut Instance<M>, &mut [f64]) -> Result<(), Failure>,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's array becomes a slice through `slice_mut`, which refuses
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let out = slice_mut(values, n, what)?;
            get(inst, out)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn new_discrete_states<M: Model>(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses a NULL or misaligned fmi2EventInfo.
    unsafe {
        guarded::<M, _>(c, Call::NewDiscreteStates, |inst, _| {
            let out = slice_mut(info, 1, "fmi2EventInfo")?;
            let answer = inst.new_discrete_states()?;
            inst.trace(|| format!("fmi2NewDiscreteStates: {answer:?}"));
            out[0] = fmi2EventInfo {
                newDiscreteStatesNeeded: bool_to_c(answer.new_discrete_states_needed),
                terminateSimulation: bool_to_c(answer.terminate_simulation),
                nominalsOfContinuousStatesChanged: bool_to_c(answer.nominals_of_continuous_states_changed),
                valuesOfContinuousStatesChanged: bool_to_c(answer.values_of_continuous_states_changed),
                nextEventTimeDefined: bool_to_c(answer.next_event_time.is_some()),
                nextEventTime: answer.next_event_time.unwrap_or(0.0),
            };
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's arguments, passed on as they are.
    unsafe {
        completed_integrator_step_as::<M, _>(
            Call::CompletedIntegratorStep,
            c,
            _no_set_fmu_state_prior,
            enter_event_mode,
            terminate_simulation,
        )
    }
}

pub unsafe fn completed_integrator_step_as<M: Model, C: Function>(
    call: C,
    c: fmi2Component,
    _no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses NULL or misaligned flags.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let enter = slice_mut(enter_event_mode, 1, "enterEventMode")?;
            let terminate = slice_mut(terminate_simulation, 1, "terminateSimulation")?;
            let (event, stop) = inst.completed_integrator_step()?;
            enter[0] = bool_to_c(event);
            terminate[0] = bool_to_c(stop);
            Ok(Status::Ok)
        })
    }
}

/// `fmi2Get*Status`: `write` stores the answer.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    call: Call,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, StatusKind) -> Result<T, Failure>,
) -> fmi2Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // importer's arrays become slices through `slice`/`slice_mut`, which refuse
    // NULL, misaligned and oversized ones.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let out = slice_mut(value, 1, "value")?;
            let kind = StatusKind::from_raw(kind).ok_or_else(|| format!("{kind} is not an fmi2StatusKind"))?;
            out[0] = answer(inst, kind)?;
            Ok(Status::Ok)
        })
    }
}

pub fn bool_to_c(b: bool) -> fmi2Boolean {
    if b { fmi2True } else { fmi2False }
}

/// What [`describe`] writes.
pub const DESCRIBE_MODEL_DESCRIPTION: c_int = 0;
pub const DESCRIBE_DOCUMENTATION: c_int = 1;
pub const DESCRIBE_README_TABLE: c_int = 2;
pub const DESCRIBE_FMI3_MODEL_DESCRIPTION: c_int = 3;

/// The text `what` of model `M` into `buffer[..size]`, NUL-terminated if it
/// fits; returns its length without the NUL, or `size_t::MAX` if `what` is
/// unknown or the model's table cannot be exported.
pub unsafe fn describe<M: Model>(what: c_int, buffer: *mut c_char, size: size_t) -> size_t {
    let text = catching(|| match what {
        DESCRIBE_MODEL_DESCRIPTION => xml::model_description::<M>().ok(),
        DESCRIBE_DOCUMENTATION => super::docs::html::<M>().ok(),
        DESCRIBE_README_TABLE => Some(super::docs::markdown::<M>()),
        DESCRIBE_FMI3_MODEL_DESCRIPTION => super::xml3::model_description::<M>().ok(),
        _ => None,
    });
    let Ok(Some(text)) = text else {
        return size_t::MAX;
    };
    if text.len() < size
        // SAFETY: `buffer` has `size` writable bytes (the caller's contract); slice_mut checks it.
        && let Ok(out) = unsafe { slice_mut(buffer.cast::<u8>(), size, "buffer") }
    {
        out[..text.len()].copy_from_slice(text.as_bytes());
        out[text.len()] = 0;
    }
    text.len()
}

/// The generated files of a built FMU binary, read through its
/// `fmu_framework_describe` (for the packager: it loads each model's
/// library rather than linking it, since two models' `fmi2*` symbols cannot
/// share one program).
#[derive(Debug)]
pub struct Described {
    pub model_description: String,
    pub documentation: String,
    pub readme_table: String,
    /// The FMI 3.0 modelDescription.xml, if the binary exports the FMI 3.0
    /// functions (`export_fmi3!`).
    pub fmi3_model_description: Option<String>,
}

#[cfg(unix)]
pub fn describe_library(path: &std::path::Path) -> Result<Described, String> {
    use std::os::unix::ffi::OsStrExt;
    type Describe = unsafe extern "C" fn(c_int, *mut c_char, size_t) -> size_t;
    let c_path = CString::new(path.as_os_str().as_bytes()).map_err(|e| e.to_string())?;
    // SAFETY: dlopen of a path; the library is one this workspace built.
    let handle = unsafe { libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    if handle.is_null() {
        // SAFETY: dlerror returns NULL or a C string valid until the next dl call.
        let why = unsafe { string(libc::dlerror()) }.unwrap_or_default();
        return Err(format!("cannot load {}: {why}", path.display()));
    }
    // SAFETY: a live handle; the name is a C string.
    let symbol = unsafe { libc::dlsym(handle, c"fmu_framework_describe".as_ptr()) };
    let result = if symbol.is_null() {
        Err(format!(
            "{} has no fmu_framework_describe: not an FMU of this framework",
            path.display()
        ))
    } else {
        // SAFETY: the symbol is the function the export macro defines, of this type.
        let describe = unsafe { std::mem::transmute::<*mut c_void, Describe>(symbol) };
        let read = |what: c_int| -> Result<String, String> {
            // SAFETY: a NULL buffer of size 0 asks for the length only.
            let len = unsafe { describe(what, ptr::null_mut(), 0) };
            if len == size_t::MAX {
                return Err(format!("{} cannot describe its model ({what})", path.display()));
            }
            let mut bytes = vec![0u8; len + 1];
            // SAFETY: bytes has len + 1 writable bytes.
            unsafe { describe(what, bytes.as_mut_ptr().cast(), bytes.len()) };
            bytes.truncate(len);
            String::from_utf8(bytes).map_err(|e| e.to_string())
        };
        (|| {
            Ok(Described {
                model_description: read(DESCRIBE_MODEL_DESCRIPTION)?,
                documentation: read(DESCRIBE_DOCUMENTATION)?,
                readme_table: read(DESCRIBE_README_TABLE)?,
                fmi3_model_description: {
                    // SAFETY: a live handle and a NUL-terminated name.
                    let fmi3 = unsafe { libc::dlsym(handle, c"fmi3GetVersion".as_ptr()) };
                    if fmi3.is_null() {
                        None
                    } else {
                        Some(read(DESCRIBE_FMI3_MODEL_DESCRIPTION)?)
                    }
                },
            })
        })()
    };
    // SAFETY: the handle from dlopen above, no longer used.
    unsafe { libc::dlclose(handle) };
    result
}
