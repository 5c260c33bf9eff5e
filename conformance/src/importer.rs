//! A tiny in-process importer over a model's exported C functions.

use fmu_framework::Model;
use fmu_framework::ffi::*;
use std::any::TypeId;
use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{CStr, CString, c_void};
use std::marker::PhantomData;
use std::ptr;

pub const OK: fmi2Status = 0;
pub const WARNING: fmi2Status = 1;
pub const DISCARD: fmi2Status = 2;
pub const ERROR: fmi2Status = 3;

/// `fmi2Type`.
pub const MODEL_EXCHANGE: fmi2Type = 0;
pub const CO_SIMULATION: fmi2Type = 1;

/// A model under test: its type, its exported functions, its crate folder.
pub trait Target: 'static {
    type M: Model;
    const API: Api;
    /// Its FMI 3.0 functions (`export_fmi3!`).
    const API3: Api3;
    const MANIFEST_DIR: &'static str;
}

/// The exported functions of `T`.
pub fn api<T: Target>() -> Api {
    T::API
}

/// Value reference of a variable by name.
pub fn vr<T: Target>(name: &str) -> u32 {
    T::M::variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// What the logger saw: (instance name, status, category, message).
#[derive(Default)]
pub struct Log {
    pub entries: RefCell<Vec<(String, fmi2Status, String, String)>>,
}

impl Log {
    pub fn messages(&self) -> Vec<String> {
        self.entries.borrow().iter().map(|e| e.3.clone()).collect()
    }

    pub fn last(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }

    pub fn clear(&self) {
        self.entries.borrow_mut().clear();
    }
}

/// Receives `(env, name, status, category, "%s", message)`. Declared with the
/// one variadic argument the FMU passes; on x86-64 and AArch64 Linux a
/// variadic call reaches such a function intact.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    let text = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    assert!(!name.is_null() && !category.is_null() && !message.is_null());
    assert_eq!(text(format), "%s", "the message must be passed through a %s format");
    let log = unsafe { &*(env as *const Log) };
    log.entries
        .borrow_mut()
        .push((text(name), status, text(category), text(message)));
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Exact =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    // SAFETY: see `record`.
    let logger = unsafe { std::mem::transmute::<Exact, unsafe extern "C" fn(_, _, _, _, _, ...)>(record) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

/// The model's GUID as the importer passes it.
/// `fmu_framework::xml::guid` renders the whole description, so it is
/// computed once per model and thread (the fuzzer instantiates constantly).
pub fn guid<T: Target>() -> CString {
    thread_local! {
        static GUIDS: RefCell<HashMap<TypeId, CString>> = RefCell::new(HashMap::new());
    }
    GUIDS.with(|guids| {
        guids
            .borrow_mut()
            .entry(TypeId::of::<T>())
            .or_insert_with(|| {
                let guid = fmu_framework::xml::guid::<T::M>().expect("the model's table is exportable");
                CString::new(guid.as_str()).expect("no NUL")
            })
            .clone()
    })
}

/// One instance of `T`'s FMU.
pub struct Fmu<T: Target> {
    pub c: fmi2Component,
    pub log: Box<Log>,
    _target: PhantomData<T>,
}

impl<T: Target> Fmu<T> {
    /// The exported functions.
    pub fn api(&self) -> Api {
        T::API
    }

    /// Instantiated for Co-Simulation, not initialized.
    pub fn instantiate(name: &str) -> Self {
        Self::instantiate_as(name, CO_SIMULATION)
    }

    /// Instantiated as `fmu_type` (fmi2ModelExchange or fmi2CoSimulation).
    pub fn instantiate_as(name: &str, fmu_type: fmi2Type) -> Self {
        let log = Box::new(Log::default());
        let functions = callbacks(&log);
        let name = CString::new(name).unwrap();
        let c = unsafe {
            (T::API.fmi2Instantiate)(
                name.as_ptr(),
                fmu_type,
                guid::<T>().as_ptr(),
                ptr::null(),
                &functions,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.messages());
        Self {
            c,
            log,
            _target: PhantomData,
        }
    }

    /// Instantiated in `config` (its values set, Reals and Integers by
    /// name), initialized at t = 0, ready to step.
    pub fn ready_in(config: &fmu_framework::Configuration) -> Self {
        let fmu = Self::instantiate("test");
        fmu.initialize_in(config);
        fmu
    }

    /// Sets up the experiment at t = 0, sets `config`'s values and
    /// initializes (either interface).
    pub fn initialize_in(&self, config: &fmu_framework::Configuration) {
        assert_eq!(unsafe { (T::API.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        self.configure(config);
        assert_eq!(unsafe { (T::API.fmi2EnterInitializationMode)(self.c) }, OK);
        assert_eq!(
            unsafe { (T::API.fmi2ExitInitializationMode)(self.c) },
            OK,
            "{}: {:?}",
            config.name,
            self.log.messages()
        );
    }

    /// Sets the values of `config`, each of which must be accepted.
    pub fn configure(&self, config: &fmu_framework::Configuration) {
        for &(name, value) in config.values {
            let vr = vr::<T>(name);
            let status = match T::M::variables()[vr as usize].ty() {
                fmu_framework::Type::Real => self.set_vr(vr, value),
                fmu_framework::Type::Integer => unsafe { (T::API.fmi2SetInteger)(self.c, &vr, 1, &(value as i32)) },
            };
            assert_eq!(
                status,
                OK,
                "{}: {name} = {value}: {:?}",
                config.name,
                self.log.messages()
            );
        }
    }

    /// Instantiated with `params` (Reals by name), initialized at t = 0, ready to step.
    pub fn ready(params: &[(&str, f64)]) -> Self {
        let fmu = Self::instantiate("test");
        assert_eq!(unsafe { (T::API.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        for &(name, value) in params {
            assert_eq!(fmu.set(name, value), OK, "{:?}", fmu.log.messages());
        }
        assert_eq!(unsafe { (T::API.fmi2EnterInitializationMode)(fmu.c) }, OK);
        assert_eq!(unsafe { (T::API.fmi2ExitInitializationMode)(fmu.c) }, OK);
        fmu
    }

    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        self.set_vr(vr::<T>(name), value)
    }

    pub fn set_vr(&self, vr: u32, value: f64) -> fmi2Status {
        unsafe { (T::API.fmi2SetReal)(self.c, &vr, 1, &value) }
    }

    pub fn get(&self, name: &str) -> f64 {
        self.get_vr(vr::<T>(name))
    }

    pub fn get_vr(&self, vr: u32) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe { (T::API.fmi2GetReal)(self.c, &vr, 1, &mut value) };
        assert_eq!(status, OK, "get {vr}: {:?}", self.log.messages());
        value
    }

    /// Every variable's value as a Real (Integers converted).
    pub fn get_all(&self) -> Vec<f64> {
        T::M::variables()
            .iter()
            .enumerate()
            .map(|(i, v)| match v.ty() {
                fmu_framework::Type::Real => self.get_vr(i as u32),
                fmu_framework::Type::Integer => {
                    let mut x = 0;
                    assert_eq!(unsafe { (T::API.fmi2GetInteger)(self.c, &(i as u32), 1, &mut x) }, OK);
                    f64::from(x)
                }
            })
            .collect()
    }

    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { (T::API.fmi2GetRealStatus)(self.c, 2, &mut t) }, OK);
        t
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (T::API.fmi2DoStep)(self.c, t, h, 1) }
    }

    /// Steps from the current time `n` times by `h`, as importers do.
    pub fn run(&self, n: usize, h: f64) {
        let t0 = self.time();
        for i in 0..n {
            let t = t0 + i as f64 * h;
            let next = t0 + (i + 1) as f64 * h;
            assert_eq!(self.step(t, next - t), OK, "{:?}", self.log.messages());
        }
    }

    pub fn state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(unsafe { (T::API.fmi2GetFMUstate)(self.c, &mut s) }, OK);
        s
    }

    // An FMU state is an opaque handle that only the FMU dereferences (and checks).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(unsafe { (T::API.fmi2SerializedFMUstateSize)(self.c, s, &mut size) }, OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { (T::API.fmi2SerializeFMUstate)(self.c, s, bytes.as_mut_ptr().cast(), size) },
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        match unsafe { (T::API.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) } {
            OK => Ok(s),
            other => Err(other),
        }
    }

    /// A fresh instance driven into `state` by the standard's calls, with
    /// values worth comparing (an input away from its start and, once
    /// stepping, ten steps of history).
    pub fn driven_to(state: Reached) -> Self {
        let roles = crate::Roles::of::<T>();
        let fmu = Self::instantiate("driven");
        assert_eq!(fmu.set_vr(roles.input, roles.other_value(roles.input)), OK);
        if state == Reached::Instantiated {
            return fmu;
        }
        assert_eq!(unsafe { (T::API.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { (T::API.fmi2EnterInitializationMode)(fmu.c) }, OK);
        if state == Reached::InitializationMode {
            return fmu;
        }
        assert_eq!(unsafe { (T::API.fmi2ExitInitializationMode)(fmu.c) }, OK);
        fmu.run(10, 1e-3);
        match state {
            Reached::Terminated => assert_eq!(unsafe { (T::API.fmi2Terminate)(fmu.c) }, OK),
            // A refused call, of the model's own rules: a fixed parameter
            // after initialization.
            Reached::Error => assert_eq!(fmu.set_vr(roles.parameter, roles.other_value(roles.parameter)), ERROR),
            _ => {}
        }
        fmu.log.clear();
        fmu
    }

    /// Every value of the instance, whatever its FMI state: its FMU state,
    /// serialized, less the one byte that holds the FMI state (see
    /// [`fmi_state_offset`]). Two instances have equal `values()` exactly when
    /// all their parameters, inputs, input derivatives, time and internal
    /// state are equal to the bit.
    pub fn values(&self) -> Vec<u8> {
        let mut values = self.serialized_now();
        values.remove(fmi_state_offset::<T>(&values));
        values
    }

    /// The byte of the serialized FMU state that holds the FMI state.
    pub fn fmi_state_byte(&self) -> u8 {
        let bytes = self.serialized_now();
        bytes[fmi_state_offset::<T>(&bytes)]
    }

    /// The FMU state now, serialized (fmi2GetFMUstate is allowed in every
    /// state this FMU reaches).
    pub fn serialized_now(&self) -> Vec<u8> {
        let mut s = self.state();
        let bytes = self.serialize(s);
        assert_eq!(unsafe { (T::API.fmi2FreeFMUstate)(self.c, &mut s) }, OK);
        bytes
    }
}

impl<T: Target> Drop for Fmu<T> {
    fn drop(&mut self) {
        unsafe { (T::API.fmi2FreeInstance)(self.c) };
    }
}

pub fn c(s: &str) -> CString {
    CString::new(s).unwrap()
}

pub fn null<T>() -> *const T {
    ptr::null()
}

/// The FMI states the suite drives an instance into. The framework returns
/// fmi2Discard only when a model's step says so, and never fmi2Pending or
/// fmi2Fatal, so stepInProgress, stepCanceled and fatal are unreachable, and
/// stepFailed is reached only by a discarding model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reached {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

impl Reached {
    pub const ALL: [Reached; 5] = [
        Reached::Instantiated,
        Reached::InitializationMode,
        Reached::StepComplete,
        Reached::Terminated,
        Reached::Error,
    ];
}

/// Where a serialized FMU state holds its FMI state: the state machine's enum
/// index (one byte), right after the header's GUID.
pub fn fmi_state_offset<T: Target>(serialized: &[u8]) -> usize {
    fmi_state_offset_after(serialized, guid::<T>().as_bytes())
}

/// [`fmi_state_offset`] for a GUID at hand.
pub fn fmi_state_offset_after(serialized: &[u8], guid: &[u8]) -> usize {
    serialized
        .windows(guid.len())
        .position(|w| w == guid)
        .expect("the serialized state names its GUID")
        + guid.len()
}
