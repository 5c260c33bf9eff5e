//! A tiny in-process importer over the exported C functions, for tests.
#![allow(dead_code, unsafe_code)]

use ballscrew_ehsa::ExportedModel;
use ballscrew_ehsa::fmi::Model;
use ballscrew_ehsa::fmi::ffi::exports::*;
use ballscrew_ehsa::fmi::ffi::*;
use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr;

pub const OK: fmi2Status = 0;
pub const ERROR: fmi2Status = 3;

include!("logger.rs");

/// Value reference of a variable by name.
pub fn vr(name: &str) -> u32 {
    ExportedModel::variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

impl Fmu {
    /// Instantiated, not initialized.
    pub fn instantiate(name: &str) -> Self {
        let log = Box::new(Log::default());
        let functions = callbacks(&log);
        let name = CString::new(name).unwrap();
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), ptr::null(), &functions, 0, 0) };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.messages());
        Self { c, log }
    }

    /// Instantiated with `params`, initialized at t = 0, ready to step.
    pub fn ready(params: &[(&str, f64)]) -> Self {
        let fmu = Self::instantiate("test");
        assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        for &(name, value) in params {
            assert_eq!(fmu.set(name, value), OK, "{:?}", fmu.log.messages());
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
        fmu
    }

    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut value) };
        assert_eq!(status, OK, "get {name}: {:?}", self.log.messages());
        value
    }

    pub fn get_all(&self) -> Vec<f64> {
        let n = ExportedModel::variables().len();
        let vrs: Vec<u32> = (0..n as u32).collect();
        let mut values = vec![0.0; n];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), n, values.as_mut_ptr()) }, OK);
        values
    }

    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(self.c, 2, &mut t) }, OK);
        t
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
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
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) }, OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), size) },
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        match unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) } {
            OK => Ok(s),
            other => Err(other),
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

pub fn c(s: &str) -> CString {
    CString::new(s).unwrap()
}

pub fn null<T>() -> *const T {
    ptr::null()
}

pub fn cstr_ptr(s: &CStr) -> *const c_char {
    s.as_ptr()
}

/// The FMI states an instance of this FMU can be in. It never returns
/// fmi2Discard, fmi2Pending or fmi2Fatal, so the standard's stepFailed,
/// stepInProgress, stepCanceled and fatal are unreachable.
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

impl Fmu {
    /// A fresh instance driven into `state` by the standard's calls, with
    /// values worth comparing (a non-default parameter and, once stepping,
    /// ten steps of history).
    pub fn driven_to(state: Reached) -> Self {
        let fmu = Self::instantiate("driven");
        assert_eq!(fmu.set("R_load", 120.0), OK);
        if state == Reached::Instantiated {
            return fmu;
        }
        assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
        if state == Reached::InitializationMode {
            return fmu;
        }
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
        fmu.run(10, 1e-3);
        match state {
            Reached::Terminated => assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK),
            // A refused call, of the model's own rules: a fixed parameter
            // after initialization.
            Reached::Error => assert_eq!(fmu.set("m", 30.0), ERROR),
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
        values.remove(fmi_state_offset(&values));
        values
    }

    /// The byte of the serialized FMU state that holds the FMI state.
    pub fn fmi_state_byte(&self) -> u8 {
        let bytes = self.serialized_now();
        bytes[fmi_state_offset(&bytes)]
    }

    /// The FMU state now, serialized (fmi2GetFMUstate is allowed in every
    /// state this FMU reaches).
    pub fn serialized_now(&self) -> Vec<u8> {
        let mut s = self.state();
        let bytes = self.serialize(s);
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        bytes
    }
}

/// Where a serialized FMU state holds its FMI state: the state machine's enum
/// index (one byte), right after the header's GUID.
pub fn fmi_state_offset(serialized: &[u8]) -> usize {
    let guid = ExportedModel::guid().as_bytes();
    serialized
        .windows(guid.len())
        .position(|w| w == guid)
        .expect("the serialized state names its GUID")
        + guid.len()
}
