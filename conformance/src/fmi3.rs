//! The FMI 3.0 side of the suite, generic over the model, through the
//! model's exported `fmi3*` functions ([`Target::API3`]): the FMI 3.0.2 state
//! machine of [`crate::state_table3`] (data copied from the standard) in
//! every state the suite reaches, instantiation and bad arguments, the
//! committed description, and the trajectories against FMI 2.0's.

use crate::importer::{ERROR, OK, guid};
use crate::state_table3::{CO_SIMULATION, MODEL_EXCHANGE};
use crate::{Roles, Target};
use fmu_framework::ffi::{Api3, fmi3FMUState, fmi3Instance, fmi3InstanceEnvironment, fmi3Status, fmi3String};
use fmu_framework::{Causality, Model, State, Type, Variability, capabilities, continuous_states};
use std::cell::RefCell;
use std::ffi::{CStr, c_void};
use std::marker::PhantomData;
use std::ptr;

/// What the logger saw: (status, category, message).
#[derive(Default)]
pub struct Log3 {
    pub entries: RefCell<Vec<(fmi3Status, String, String)>>,
}

impl Log3 {
    pub fn last(&self) -> String {
        self.entries.borrow().last().map(|e| e.2.clone()).unwrap_or_default()
    }
    pub fn messages(&self) -> Vec<String> {
        self.entries.borrow().iter().map(|e| e.2.clone()).collect()
    }
}

unsafe extern "C" fn record(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text = |p: fmi3String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let log = unsafe { &*(env as *const Log3) };
    log.entries.borrow_mut().push((status, text(category), text(message)));
}

/// Model Exchange or Co-Simulation (without Event Mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    ModelExchange,
    CoSimulation,
}

/// One FMI 3.0 instance.
pub struct Fmu3<T: Target> {
    pub c: fmi3Instance,
    pub log: Box<Log3>,
    pub kind: Kind,
    _target: PhantomData<T>,
}

impl<T: Target> Fmu3<T> {
    pub fn api(&self) -> Api3 {
        T::API3
    }

    pub fn instantiate(kind: Kind) -> Self {
        let log = Box::new(Log3::default());
        let c = Self::try_instantiate(kind, &log, &guid::<T>(), c"fmi3");
        assert!(!c.is_null(), "instantiate failed: {:?}", log.messages());
        Self {
            c,
            log,
            kind,
            _target: PhantomData,
        }
    }

    pub(crate) fn try_instantiate(kind: Kind, log: &Log3, token: &CStr, name: &CStr) -> fmi3Instance {
        let env = log as *const Log3 as *mut c_void;
        let api = T::API3;
        unsafe {
            match kind {
                Kind::ModelExchange => (api.fmi3InstantiateModelExchange)(
                    name.as_ptr(),
                    token.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    env,
                    Some(record),
                ),
                Kind::CoSimulation => (api.fmi3InstantiateCoSimulation)(
                    name.as_ptr(),
                    token.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    false,
                    false,
                    ptr::null(),
                    0,
                    env,
                    Some(record),
                    None,
                ),
            }
        }
    }

    pub fn set(&self, vr: u32, value: f64) -> fmi3Status {
        unsafe { (T::API3.fmi3SetFloat64)(self.c, &vr, 1, &value, 1) }
    }

    /// Sets the values of `config`, each of which must be accepted.
    pub fn configure(&self, config: &fmu_framework::Configuration) {
        for &(name, value) in config.values {
            let vr = crate::importer::vr::<T>(name);
            let status = match T::M::variables()[vr as usize].ty() {
                fmu_framework::Type::Real => self.set(vr, value),
                fmu_framework::Type::Integer => unsafe { (T::API3.fmi3SetInt32)(self.c, &vr, 1, &(value as i32), 1) },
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

    pub fn get(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        let status = unsafe { (T::API3.fmi3GetFloat64)(self.c, &vr, 1, &mut x, 1) };
        assert_eq!(status, OK, "{:?}", self.log.messages());
        x
    }

    pub fn initialize(&self) {
        let api = self.api();
        unsafe {
            assert_eq!(
                (api.fmi3EnterInitializationMode)(self.c, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(
                (api.fmi3ExitInitializationMode)(self.c),
                OK,
                "{:?}",
                self.log.messages()
            );
        }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut event, mut stop, mut early, mut last) = (true, true, true, f64::NAN);
        let status = unsafe { (T::API3.fmi3DoStep)(self.c, t, h, true, &mut event, &mut stop, &mut early, &mut last) };
        if status == OK {
            assert!(!event && !stop && !early, "no events, no termination, no early return");
            // The FMU's time: the importer's t + h to the FMU's rounding.
            assert!(
                (last - (t + h)).abs() <= 1e-12 * (t + h).abs().max(1.0),
                "lastSuccessfulTime {last}"
            );
        }
        status
    }

    pub fn states(&self) -> Vec<f64> {
        let n = continuous_states::<T::M>().len();
        let mut x = vec![f64::NAN; n];
        assert_eq!(
            unsafe { (T::API3.fmi3GetContinuousStates)(self.c, x.as_mut_ptr(), n) },
            OK
        );
        x
    }

    /// Every value of the instance: its serialized FMU state without the
    /// byte of the FMI state.
    pub fn values(&self) -> Vec<u8> {
        let mut bytes = self.serialized();
        bytes.remove(crate::importer::fmi_state_offset::<T>(&bytes));
        bytes
    }

    pub fn state_byte(&self) -> u8 {
        let bytes = self.serialized();
        bytes[crate::importer::fmi_state_offset::<T>(&bytes)]
    }

    /// The FMU state now, serialized.
    pub fn serialized(&self) -> Vec<u8> {
        let mut s = self.state();
        let bytes = self.serialize(s);
        assert_eq!(unsafe { (self.api().fmi3FreeFMUState)(self.c, &mut s) }, OK);
        bytes
    }

    /// A new FMU state (fmi3GetFMUState into NULL).
    pub fn state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = ptr::null_mut();
        let status = unsafe { (self.api().fmi3GetFMUState)(self.c, &mut s) };
        assert_eq!(status, OK, "{:?}", self.log.messages());
        s
    }

    // An FMU state is an opaque handle that only the FMU dereferences (and checks).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let api = self.api();
        let mut size = 0;
        assert_eq!(unsafe { (api.fmi3SerializedFMUStateSize)(self.c, s, &mut size) }, OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { (api.fmi3SerializeFMUState)(self.c, s, bytes.as_mut_ptr(), size) },
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi3FMUState, fmi3Status> {
        let mut s: fmi3FMUState = ptr::null_mut();
        match unsafe { (self.api().fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut s) } {
            OK => Ok(s),
            other => Err(other),
        }
    }

    /// The FMU's time (the independent variable, read as a Float64).
    pub fn time(&self) -> f64 {
        self.get(fmu_framework::xml3::time_value_reference::<T::M>())
    }

    /// Every variable's value as a Float64 (Int32s converted), then the time.
    pub fn get_all(&self) -> Vec<f64> {
        let mut all: Vec<f64> = T::M::variables()
            .iter()
            .enumerate()
            .map(|(i, v)| match v.ty() {
                Type::Real => self.get(i as u32),
                Type::Integer => {
                    let mut x = 0;
                    let status = unsafe { (T::API3.fmi3GetInt32)(self.c, &(i as u32), 1, &mut x, 1) };
                    assert_eq!(status, OK, "{:?}", self.log.messages());
                    f64::from(x)
                }
            })
            .collect();
        all.push(self.time());
        all
    }

    /// Steps from the FMU's time `n` times by `h`, as importers do.
    pub fn run(&self, n: usize, h: f64) {
        let t0 = self.time();
        for i in 0..n {
            let t = t0 + i as f64 * h;
            let next = t0 + (i + 1) as f64 * h;
            assert_eq!(self.step(t, next - t), OK, "{:?}", self.log.messages());
        }
    }

    pub fn derivatives(&self) -> Vec<f64> {
        let n = continuous_states::<T::M>().len();
        let mut dx = vec![f64::NAN; n];
        let status = unsafe { (T::API3.fmi3GetContinuousStateDerivatives)(self.c, dx.as_mut_ptr(), n) };
        assert_eq!(status, OK, "{:?}", self.log.messages());
        dx
    }

    /// Model Exchange in Continuous-Time Mode: `n` explicit Euler steps of
    /// at most `h` from the FMU's own time and states, stepping onto the
    /// time event `next_event` and handling it (and any the FMU asks for
    /// at a completed step) as an importer does. Returns the next time event.
    pub fn integrate(&self, n: usize, h: f64, mut next_event: Option<f64>) -> Option<f64> {
        let api = self.api();
        let mut t = self.time();
        let mut x = self.states();
        let k = x.len();
        for _ in 0..n {
            let dx = self.derivatives();
            let target = next_event.map_or(t + h, |e| e.min(t + h));
            for (x, d) in x.iter_mut().zip(&dx) {
                *x += (target - t) * d;
            }
            t = target;
            let (mut enter, mut terminate) = (true, true);
            unsafe {
                assert_eq!((api.fmi3SetTime)(self.c, t), OK);
                assert_eq!((api.fmi3SetContinuousStates)(self.c, x.as_ptr(), k), OK);
                assert_eq!(
                    (api.fmi3CompletedIntegratorStep)(self.c, false, &mut enter, &mut terminate),
                    OK
                );
            }
            assert!(!terminate, "{:?}", self.log.messages());
            if enter || next_event == Some(t) {
                assert_eq!(unsafe { (api.fmi3EnterEventMode)(self.c) }, OK);
                next_event = update_discrete_states(self);
                assert!(
                    next_event.is_none_or(|e| e > t),
                    "the next event {next_event:?} is after {t}"
                );
                assert_eq!(unsafe { (api.fmi3EnterContinuousTimeMode)(self.c) }, OK);
                x = self.states();
            }
        }
        next_event
    }
}

impl<T: Target> Drop for Fmu3<T> {
    fn drop(&mut self) {
        unsafe { (T::API3.fmi3FreeInstance)(self.c) };
    }
}

/// The states the suite reaches, with their column in the tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reached3 {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
}

impl Reached3 {
    fn column(self) -> usize {
        match self {
            Reached3::Instantiated => 1,
            Reached3::InitializationMode => 3,
            Reached3::EventMode => 4,
            Reached3::ContinuousTimeMode => 5,
            Reached3::StepMode => 6,
            Reached3::Terminated => 8,
        }
    }

    fn of(kind: Kind) -> &'static [Reached3] {
        use Reached3::*;
        match kind {
            Kind::ModelExchange => &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
            Kind::CoSimulation => &[Instantiated, InitializationMode, StepMode, Terminated],
        }
    }
}

/// A fresh instance driven into `state`, with an input away from its start
/// and, once running, some history.
pub fn driven_to<T: Target>(kind: Kind, state: Reached3) -> Fmu3<T> {
    driven_to_in(kind, state, &crate::configurations::DEFAULT)
}

/// [`driven_to`] with the values of `config` set first.
pub fn driven_to_in<T: Target>(kind: Kind, state: Reached3, config: &fmu_framework::Configuration) -> Fmu3<T> {
    let roles = Roles::of::<T>();
    let fmu = Fmu3::<T>::instantiate(kind);
    let api = fmu.api();
    fmu.configure(config);
    assert_eq!(fmu.set(roles.input, roles.other_value(roles.input)), OK);
    if state == Reached3::Instantiated {
        return fmu;
    }
    unsafe {
        assert_eq!(
            (api.fmi3EnterInitializationMode)(fmu.c, false, 0.0, 0.0, false, 0.0),
            OK
        )
    };
    if state == Reached3::InitializationMode {
        return fmu;
    }
    assert_eq!(unsafe { (api.fmi3ExitInitializationMode)(fmu.c) }, OK);
    match kind {
        Kind::ModelExchange => {
            update_discrete_states(&fmu);
            if state != Reached3::EventMode {
                assert_eq!(unsafe { (api.fmi3EnterContinuousTimeMode)(fmu.c) }, OK);
                assert_eq!(unsafe { (api.fmi3SetTime)(fmu.c, 0.01) }, OK);
            }
        }
        Kind::CoSimulation => {
            for i in 0..10 {
                assert_eq!(fmu.step(i as f64 * 1e-3, 1e-3), OK, "{:?}", fmu.log.messages());
            }
        }
    }
    if state == Reached3::Terminated {
        assert_eq!(unsafe { (api.fmi3Terminate)(fmu.c) }, OK);
    }
    fmu.log.entries.borrow_mut().clear();
    fmu
}

pub(crate) fn update_discrete_states<T: Target>(fmu: &Fmu3<T>) -> Option<f64> {
    let (mut need, mut stop, mut nominals, mut values, mut defined, mut next) = (true, true, true, true, true, 0.0);
    let status = unsafe {
        (fmu.api().fmi3UpdateDiscreteStates)(
            fmu.c,
            &mut need,
            &mut stop,
            &mut nominals,
            &mut values,
            &mut defined,
            &mut next,
        )
    };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
    // A state may jump at an event (`values`): the caller reads it again.
    let _ = values;
    assert!(!need && !stop && !nominals);
    defined.then_some(next)
}

/// Calls `function` with arguments that meet its cell's condition in
/// `state`, so that only the state (or a documented capability) refuses it.
fn call<T: Target>(function: &str, fmu: &Fmu3<T>, state: Reached3) -> fmi3Status {
    let roles = Roles::of::<T>();
    let api = fmu.api();
    let c = fmu.c;
    let n = continuous_states::<T::M>().len();
    let mut array = vec![0.0; n.max(1)];
    // Co-Simulation ignores the event indicators.
    let indicators = match fmu.kind {
        Kind::ModelExchange => fmu_framework::event_indicators::<T::M>().len(),
        _ => 0,
    };
    let no_vr: *const u32 = ptr::null();
    let (unknown, known) = roles.dependency.unwrap_or((roles.output, roles.input));
    macro_rules! empty_get {
        ($f:ident, $t:ty) => {{
            let mut v: [$t; 0] = [];
            (api.$f)(c, no_vr, 0, v.as_mut_ptr(), 0)
        }};
    }
    macro_rules! empty_set {
        ($f:ident, $t:ty) => {{
            let v: [$t; 0] = [];
            (api.$f)(c, no_vr, 0, v.as_ptr(), 0)
        }};
    }
    unsafe {
        match function {
            "fmi3GetVersion" => {
                assert_eq!(CStr::from_ptr((api.fmi3GetVersion)()).to_str().unwrap(), "3.0");
                OK
            }
            "fmi3SetDebugLogging" => {
                let calls = c"logCalls".as_ptr();
                (api.fmi3SetDebugLogging)(c, false, 1, &calls)
            }
            "fmi3EnterInitializationMode" => (api.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, false, 0.0),
            "fmi3ExitInitializationMode" => (api.fmi3ExitInitializationMode)(c),
            "fmi3EnterEventMode" => (api.fmi3EnterEventMode)(c),
            "fmi3Terminate" => (api.fmi3Terminate)(c),
            "fmi3Reset" => (api.fmi3Reset)(c),
            "fmi3GetFloat64" => {
                let mut x = 0.0;
                (api.fmi3GetFloat64)(c, &roles.output, 1, &mut x, 1)
            }
            "fmi3SetFloat64" => {
                let vr = match state {
                    Reached3::Instantiated | Reached3::InitializationMode => roles.parameter,
                    Reached3::ContinuousTimeMode => roles.continuous_input.expect("a continuous input"),
                    _ => roles.input,
                };
                let value = roles.other_value(vr);
                (api.fmi3SetFloat64)(c, &vr, 1, &value, 1)
            }
            "fmi3GetFloat32" => empty_get!(fmi3GetFloat32, f32),
            "fmi3GetInt8" => empty_get!(fmi3GetInt8, i8),
            "fmi3GetUInt8" => empty_get!(fmi3GetUInt8, u8),
            "fmi3GetInt16" => empty_get!(fmi3GetInt16, i16),
            "fmi3GetUInt16" => empty_get!(fmi3GetUInt16, u16),
            "fmi3GetInt32" => empty_get!(fmi3GetInt32, i32),
            "fmi3GetUInt32" => empty_get!(fmi3GetUInt32, u32),
            "fmi3GetInt64" => empty_get!(fmi3GetInt64, i64),
            "fmi3GetUInt64" => empty_get!(fmi3GetUInt64, u64),
            "fmi3GetBoolean" => empty_get!(fmi3GetBoolean, bool),
            "fmi3GetString" => empty_get!(fmi3GetString, fmi3String),
            "fmi3GetBinary" => (api.fmi3GetBinary)(c, no_vr, 0, ptr::null_mut(), ptr::null_mut(), 0),
            "fmi3GetClock" => (api.fmi3GetClock)(c, no_vr, 0, ptr::null_mut()),
            "fmi3SetFloat32" => empty_set!(fmi3SetFloat32, f32),
            "fmi3SetInt8" => empty_set!(fmi3SetInt8, i8),
            "fmi3SetUInt8" => empty_set!(fmi3SetUInt8, u8),
            "fmi3SetInt16" => empty_set!(fmi3SetInt16, i16),
            "fmi3SetUInt16" => empty_set!(fmi3SetUInt16, u16),
            "fmi3SetInt32" => empty_set!(fmi3SetInt32, i32),
            "fmi3SetUInt32" => empty_set!(fmi3SetUInt32, u32),
            "fmi3SetInt64" => empty_set!(fmi3SetInt64, i64),
            "fmi3SetUInt64" => empty_set!(fmi3SetUInt64, u64),
            "fmi3SetBoolean" => empty_set!(fmi3SetBoolean, bool),
            "fmi3SetString" => empty_set!(fmi3SetString, fmi3String),
            "fmi3SetBinary" => (api.fmi3SetBinary)(c, no_vr, 0, ptr::null(), ptr::null(), 0),
            "fmi3SetClock" => (api.fmi3SetClock)(c, no_vr, 0, ptr::null()),
            "fmi3GetNumberOfVariableDependencies" => {
                let mut k = 0;
                (api.fmi3GetNumberOfVariableDependencies)(c, roles.output, &mut k)
            }
            "fmi3GetVariableDependencies" => {
                let mut k = 0;
                assert_eq!((api.fmi3GetNumberOfVariableDependencies)(c, unknown, &mut k), OK);
                let (mut a, mut b, mut d, mut e) = (vec![0; k], vec![0; k], vec![0; k], vec![0; k]);
                (api.fmi3GetVariableDependencies)(
                    c,
                    unknown,
                    a.as_mut_ptr(),
                    b.as_mut_ptr(),
                    d.as_mut_ptr(),
                    e.as_mut_ptr(),
                    k,
                )
            }
            "fmi3GetFMUState" => {
                let mut s: fmi3FMUState = ptr::null_mut();
                (api.fmi3GetFMUState)(c, &mut s) // freed with the instance
            }
            "fmi3SetFMUState"
            | "fmi3FreeFMUState"
            | "fmi3SerializedFMUStateSize"
            | "fmi3SerializeFMUState"
            | "fmi3DeserializeFMUState" => fmu_state_call(function, fmu),
            "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                let mut d = 0.0;
                let f = if function == "fmi3GetDirectionalDerivative" {
                    api.fmi3GetDirectionalDerivative
                } else {
                    api.fmi3GetAdjointDerivative
                };
                f(c, &unknown, 1, &known, 1, &1.0, 1, &mut d, 1)
            }
            "fmi3EnterConfigurationMode" => (api.fmi3EnterConfigurationMode)(c),
            "fmi3ExitConfigurationMode" => (api.fmi3ExitConfigurationMode)(c),
            "fmi3GetIntervalDecimal" => (api.fmi3GetIntervalDecimal)(c, no_vr, 0, ptr::null_mut(), ptr::null_mut()),
            "fmi3GetIntervalFraction" => {
                (api.fmi3GetIntervalFraction)(c, no_vr, 0, ptr::null_mut(), ptr::null_mut(), ptr::null_mut())
            }
            "fmi3GetShiftDecimal" => (api.fmi3GetShiftDecimal)(c, no_vr, 0, ptr::null_mut()),
            "fmi3GetShiftFraction" => (api.fmi3GetShiftFraction)(c, no_vr, 0, ptr::null_mut(), ptr::null_mut()),
            "fmi3SetIntervalDecimal" => (api.fmi3SetIntervalDecimal)(c, no_vr, 0, ptr::null()),
            "fmi3SetIntervalFraction" => (api.fmi3SetIntervalFraction)(c, no_vr, 0, ptr::null(), ptr::null()),
            "fmi3SetShiftDecimal" => (api.fmi3SetShiftDecimal)(c, no_vr, 0, ptr::null()),
            "fmi3SetShiftFraction" => (api.fmi3SetShiftFraction)(c, no_vr, 0, ptr::null(), ptr::null()),
            "fmi3EvaluateDiscreteStates" => (api.fmi3EvaluateDiscreteStates)(c),
            "fmi3UpdateDiscreteStates" => {
                let (mut a, mut b, mut d, mut e, mut f, mut t) = (false, false, false, false, false, 0.0);
                (api.fmi3UpdateDiscreteStates)(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t)
            }
            "fmi3EnterContinuousTimeMode" => (api.fmi3EnterContinuousTimeMode)(c),
            "fmi3CompletedIntegratorStep" => {
                let (mut enter, mut stop) = (true, true);
                (api.fmi3CompletedIntegratorStep)(c, true, &mut enter, &mut stop)
            }
            "fmi3SetTime" => (api.fmi3SetTime)(c, 0.02),
            "fmi3SetContinuousStates" => {
                let x = vec![0.0; n];
                (api.fmi3SetContinuousStates)(c, x.as_ptr(), n)
            }
            "fmi3GetContinuousStateDerivatives" => (api.fmi3GetContinuousStateDerivatives)(c, array.as_mut_ptr(), n),
            "fmi3GetEventIndicators" => {
                let mut z = vec![0.0; indicators];
                (api.fmi3GetEventIndicators)(c, z.as_mut_ptr(), indicators)
            }
            "fmi3GetContinuousStates" => (api.fmi3GetContinuousStates)(c, array.as_mut_ptr(), n),
            "fmi3GetNominalsOfContinuousStates" => (api.fmi3GetNominalsOfContinuousStates)(c, array.as_mut_ptr(), n),
            "fmi3GetNumberOfEventIndicators" => {
                let mut k = 9;
                let s = (api.fmi3GetNumberOfEventIndicators)(c, &mut k);
                assert!(s != OK || k == indicators);
                s
            }
            "fmi3GetNumberOfContinuousStates" => {
                let mut k = 99;
                let s = (api.fmi3GetNumberOfContinuousStates)(c, &mut k);
                assert!(s != OK || k == n);
                s
            }
            "fmi3EnterStepMode" => (api.fmi3EnterStepMode)(c),
            "fmi3GetOutputDerivatives" => {
                let mut d = 0.0;
                (api.fmi3GetOutputDerivatives)(c, &roles.output, 1, &1, &mut d, 1)
            }
            "fmi3DoStep" => fmu.step(0.01, 1e-3),
            other => panic!("no call for {other}"),
        }
    }
}

fn fmu_state_call<T: Target>(function: &str, fmu: &Fmu3<T>) -> fmi3Status {
    let api = fmu.api();
    let c = fmu.c;
    unsafe {
        let mut s: fmi3FMUState = ptr::null_mut();
        assert_eq!((api.fmi3GetFMUState)(c, &mut s), OK, "allowed in every state reached");
        let mut size = 0;
        assert_eq!((api.fmi3SerializedFMUStateSize)(c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!((api.fmi3SerializeFMUState)(c, s, bytes.as_mut_ptr(), size), OK);
        match function {
            "fmi3SetFMUState" => (api.fmi3SetFMUState)(c, s),
            "fmi3FreeFMUState" => (api.fmi3FreeFMUState)(c, &mut s),
            "fmi3SerializedFMUStateSize" => (api.fmi3SerializedFMUStateSize)(c, s, &mut size),
            "fmi3SerializeFMUState" => (api.fmi3SerializeFMUState)(c, s, bytes.as_mut_ptr(), size),
            _ => {
                let mut copy: fmi3FMUState = ptr::null_mut();
                (api.fmi3DeserializeFMUState)(c, bytes.as_ptr(), size, &mut copy)
            }
        }
    }
}

/// How the framework answers a numbered cell (see the legend of
/// [`crate::state_table3`]): the conditions the suite's arguments meet are
/// plain allowed; the others are refused with a reason, or left to the FMU
/// where the standard is ambiguous.
enum Expect {
    Allowed,
    Illegal,
    Refused(&'static str),
    Either,
}

fn expectation<T: Target>(function: &str, cell: &str) -> Expect {
    match cell {
        "." => Expect::Illegal,
        // Start values in Instantiated, debugging values in Terminated, the
        // setters' conditions (met by the arguments), Step Mode's getters.
        "x" | "1" | "3" | "4" | "5" | "6" | "7" | "9" | "10" | "11" | "12" | "14" | "15" | "17" => match function {
            "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative"
                if !capabilities::<T::M>().provides_directional_derivative =>
            {
                Expect::Refused("providesDirectionalDerivative = false")
            }
            "fmi3GetOutputDerivatives" if capabilities::<T::M>().max_output_derivative_order == 0 => {
                Expect::Refused("maxOutputDerivativeOrder = 0")
            }
            _ => Expect::Allowed,
        },
        // No structural parameters: "must not be called".
        "18" | "19" => Expect::Refused("no structural parameters"),
        // Co-Simulation instantiated with eventModeUsed = false.
        "20" => Expect::Refused("eventModeUsed"),
        // Ambiguous in 3.0.2 (see the legend).
        "13" | "16" | "21" => Expect::Either,
        other => panic!("{function}: cell {other} is for a state the suite does not reach"),
    }
}

fn every_call_of<T: Target>(kind: Kind) {
    let table = match kind {
        Kind::ModelExchange => MODEL_EXCHANGE,
        Kind::CoSimulation => CO_SIMULATION,
    };
    let mut checked = 0;
    for &(function, row) in table {
        if function.starts_with("fmi3Instantiate") || function == "fmi3FreeInstance" {
            continue; // no instance: instantiation_and_bad_arguments
        }
        let cells: Vec<&str> = row.split(' ').collect();
        assert_eq!(cells.len(), 9, "{function}");
        for &state in Reached3::of(kind) {
            let fmu = driven_to::<T>(kind, state);
            let before = fmu.values();
            let status = call(function, &fmu, state);
            let log = fmu.log.messages();
            let illegal = format!("{function}: Illegal call sequence");
            match expectation::<T>(function, cells[state.column()]) {
                Expect::Allowed => assert_eq!(status, OK, "{kind:?}: {function} in {state:?} is allowed: {log:?}"),
                Expect::Either => assert!(status == OK || log.iter().any(|m| m.starts_with(&illegal))),
                Expect::Refused(why) => {
                    assert_eq!(status, ERROR, "{kind:?}: {function} in {state:?}");
                    assert!(
                        log.iter().any(|m| m.contains(why)),
                        "{kind:?}: {function} in {state:?}: {log:?}"
                    );
                }
                Expect::Illegal => {
                    assert_eq!(
                        status, ERROR,
                        "{kind:?}: {function} in {state:?} is not allowed: {log:?}"
                    );
                    assert!(
                        log.iter().any(|m| m.starts_with(&illegal)),
                        "{kind:?}: {function} in {state:?} must log \"{illegal}\": {log:?}"
                    );
                }
            }
            if status == ERROR {
                // No Error state in FMI 3.0: Terminated, and nothing changed.
                assert_eq!(
                    fmu.state_byte(),
                    State::Terminated as u8,
                    "{kind:?}: {function} in {state:?}"
                );
                assert_eq!(
                    fmu.values(),
                    before,
                    "{kind:?}: {function} in {state:?} was refused but changed values"
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 60 * Reached3::of(kind).len() - 10, "{checked}");
}

pub fn fmi3_every_call_in_every_reachable_state<T: Target>() {
    every_call_of::<T>(Kind::CoSimulation);
    if capabilities::<T::M>().model_exchange {
        every_call_of::<T>(Kind::ModelExchange);
    }
}

/// The export macro defines every function of the standard's header.
pub fn fmi3_exports_every_function_of_the_header<T: Target>() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../framework/src/ffi/exports3.rs");
    let source = std::fs::read_to_string(path).expect("exports3.rs");
    let exported: Vec<String> = source
        .split("pub unsafe extern \"C\" fn fmi3")
        .skip(1)
        .map(|rest| format!("fmi3{}", rest.split('(').next().unwrap().trim()))
        .collect();
    let mut sorted = exported.clone();
    sorted.sort_unstable();
    sorted.dedup();
    assert_eq!(sorted.len(), exported.len(), "each once");
    let mut header: Vec<&str> = fmu_framework::ffi::FMI3_FUNCTIONS.to_vec();
    header.sort_unstable();
    assert_eq!(sorted, header, "export_fmi3! and fmi3Functions.h");
    let mut tables: Vec<&str> = MODEL_EXCHANGE.iter().chain(CO_SIMULATION).map(|(f, _)| *f).collect();
    tables.sort_unstable();
    tables.dedup();
    let mut all: Vec<&str> = fmu_framework::ffi::FMI3_FUNCTIONS.to_vec();
    all.retain(|f| !matches!(*f, "fmi3InstantiateScheduledExecution" | "fmi3ActivateModelPartition"));
    all.sort_unstable();
    assert_eq!(tables, all, "the tables list every ME and CS function");
}

/// The committed FMI 3.0 description equals the generated one.
pub fn fmi3_committed_description_is_current<T: Target>() {
    let path = std::path::Path::new(T::MANIFEST_DIR).join("modelDescription/fmi3/modelDescription.xml");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    let generated = fmu_framework::xml3::model_description::<T::M>().expect("renders");
    assert!(
        committed == generated,
        "{} is stale or missing: run `cargo fmu --write-generated`",
        path.display()
    );
}

/// Instantiation: the token, the name, the interface the model offers, and
/// Scheduled Execution, which it does not; then bad arguments of the calls
/// FMI 3.0 adds (nValues, the independent variable, types the model lacks).
pub fn fmi3_instantiation_and_bad_arguments<T: Target>() {
    let log = Log3::default();
    let token = guid::<T>();
    let cases: [(Kind, &CStr, &CStr, Option<&str>); 4] = [
        (Kind::CoSimulation, &token, c"ok", None),
        (
            Kind::CoSimulation,
            c"{00000000-0000-0000-0000-000000000000}",
            c"x",
            Some("does not match"),
        ),
        (Kind::CoSimulation, &token, c" ", Some("instanceName is empty")),
        (
            Kind::ModelExchange,
            &token,
            c"me",
            (!capabilities::<T::M>().model_exchange).then_some("Co-Simulation only"),
        ),
    ];
    for (kind, token, name, refused) in cases {
        let c = Fmu3::<T>::try_instantiate(kind, &log, token, name);
        assert_eq!(
            c.is_null(),
            refused.is_some(),
            "{kind:?} {name:?}: {:?}",
            log.messages()
        );
        match refused {
            Some(why) => assert!(log.last().contains(why), "{}", log.last()),
            None => unsafe { (T::API3.fmi3FreeInstance)(c) },
        }
    }
    let env = &log as *const Log3 as *mut c_void;
    let c = unsafe {
        (T::API3.fmi3InstantiateScheduledExecution)(
            c"se".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            env,
            Some(record),
            None,
            None,
            None,
        )
    };
    assert!(
        c.is_null() && log.last().contains("not Scheduled Execution"),
        "{}",
        log.last()
    );

    let roles = Roles::of::<T>();
    let time = fmu_framework::xml3::time_value_reference::<T::M>();
    let table = T::M::variables();
    let real = roles.output;
    let integer = table.iter().position(|v| v.ty() == Type::Integer).map(|i| i as u32);
    type Case<T> = (&'static str, &'static str, Box<dyn Fn(&Fmu3<T>) -> fmi3Status>);
    let mut cases: Vec<Case<T>> = vec![
        (
            "nValues",
            "nValues = 2",
            Box::new(move |f| {
                let mut x = [0.0; 2];
                unsafe { (f.api().fmi3GetFloat64)(f.c, &real, 1, x.as_mut_ptr(), 2) }
            }),
        ),
        ("time set", "independent variable", Box::new(move |f| f.set(time, 1.0))),
        (
            "Float32 of a Float64",
            "not Float32",
            Box::new(move |f| {
                let mut x = [0f32];
                unsafe { (f.api().fmi3GetFloat32)(f.c, &real, 1, x.as_mut_ptr(), 1) }
            }),
        ),
        (
            "time as Boolean",
            "time is a Float64",
            Box::new(move |f| {
                let mut b = [false];
                unsafe { (f.api().fmi3GetBoolean)(f.c, &time, 1, b.as_mut_ptr(), 1) }
            }),
        ),
        (
            "unknown value reference",
            "unknown value reference",
            Box::new(move |f| {
                let mut x = [0.0];
                unsafe { (f.api().fmi3GetFloat64)(f.c, &(time + 1), 1, x.as_mut_ptr(), 1) }
            }),
        ),
        (
            "nSeed",
            "nSeed",
            Box::new(move |f| {
                let mut d = [0.0];
                unsafe {
                    (f.api().fmi3GetDirectionalDerivative)(
                        f.c,
                        &real,
                        1,
                        &real,
                        1,
                        [1.0, 1.0].as_ptr(),
                        2,
                        d.as_mut_ptr(),
                        1,
                    )
                }
            }),
        ),
    ];
    if let Some(vr) = integer {
        cases.push((
            "Int32 as Float64",
            "not a Real",
            Box::new(move |f| {
                let mut x = [0.0];
                unsafe { (f.api().fmi3GetFloat64)(f.c, &vr, 1, x.as_mut_ptr(), 1) }
            }),
        ));
    }
    for (what, why, bad) in cases {
        let fmu = driven_to::<T>(Kind::CoSimulation, Reached3::StepMode);
        let before = fmu.values();
        assert_eq!(bad(&fmu), ERROR, "{what}");
        assert!(
            fmu.log.last().contains(why),
            "{what}: \"{}\" must say \"{why}\"",
            fmu.log.last()
        );
        assert_eq!(fmu.values(), before, "{what} changed values");
        assert_eq!(
            fmu.state_byte(),
            State::Terminated as u8,
            "{what}: fmi3Error ends in Terminated"
        );
    }
    // A clock function on a variable, where the state allows the call.
    let fmu = driven_to::<T>(Kind::CoSimulation, Reached3::InitializationMode);
    let before = fmu.values();
    let mut x = [0.0];
    assert_eq!(
        unsafe { (fmu.api().fmi3GetShiftDecimal)(fmu.c, &real, 1, x.as_mut_ptr()) },
        ERROR
    );
    assert!(fmu.log.last().contains("not a clock"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
    // Time reads as the model's time.
    let fmu = driven_to::<T>(Kind::CoSimulation, Reached3::StepMode);
    assert!((fmu.get(time) - 0.01).abs() < 1e-15);
    let _ = Causality::Input;
    let _ = Variability::Continuous;
}

/// Co-Simulation through FMI 3.0 is FMI 2.0's, bit for bit: the same
/// instance behind both APIs.
pub fn fmi3_co_simulation_equals_fmi2<T: Target>() {
    let roles = Roles::of::<T>();
    let fmu2 = crate::Fmu::<T>::driven_to(crate::Reached::StepComplete);
    let fmu3 = driven_to::<T>(Kind::CoSimulation, Reached3::StepMode);
    let (t0, h) = (0.01, 2.5e-3);
    for i in 0..400 {
        let t = t0 + i as f64 * h;
        assert_eq!(fmu2.step(t, h), OK);
        assert_eq!(fmu3.step(t, h), OK);
    }
    for &vr in &roles.outputs {
        assert_eq!(
            fmu3.get(vr).to_bits(),
            fmu2.get_vr(vr).to_bits(),
            "{}",
            T::M::variables()[vr as usize].name
        );
    }
}

/// Model Exchange through FMI 3.0 gives FMI 2.0's derivatives, bit for bit,
/// along an RK4 integration over FMI 2.0 (the same instance behind both).
pub fn fmi3_model_exchange_equals_fmi2<T: Target>() {
    if !capabilities::<T::M>().model_exchange {
        return;
    }
    use crate::model_exchange::{MeReached, derivatives, me_driven_to, set_states, set_time, states};
    let fmu2 = me_driven_to::<T>(MeReached::ContinuousTimeMode);
    let fmu3 = driven_to::<T>(Kind::ModelExchange, Reached3::ContinuousTimeMode);
    let n = continuous_states::<T::M>().len();
    let api = fmu3.api();
    let mut x = states(&fmu2);
    for i in 0..200 {
        let t = 0.01 + i as f64 * 1e-3;
        set_time(&fmu2, t);
        set_states(&fmu2, &x);
        unsafe {
            assert_eq!((api.fmi3SetTime)(fmu3.c, t), OK);
            assert_eq!((api.fmi3SetContinuousStates)(fmu3.c, x.as_ptr(), n), OK);
        }
        let d2 = derivatives(&fmu2);
        let mut d3 = vec![f64::NAN; n];
        assert_eq!(
            unsafe { (api.fmi3GetContinuousStateDerivatives)(fmu3.c, d3.as_mut_ptr(), n) },
            OK
        );
        assert_eq!(
            d2.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            d3.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        for (x, d) in x.iter_mut().zip(&d2) {
            *x += 1e-3 * d;
        }
    }
    assert_eq!(fmu3.states(), states(&fmu2));
}

/// The FMI 3.0 step path (fmi3DoStep, fmi3GetFloat64 of every output,
/// fmi3SetFloat64 of an input) and the Model Exchange right-hand side
/// allocate nothing after a warm-up.
pub fn fmi3_calls_allocate_nothing<T: Target>() {
    use crate::alloc::allocations;
    let roles = Roles::of::<T>();
    for config in crate::configurations::every::<T>() {
        let fmu = driven_to_in::<T>(Kind::CoSimulation, Reached3::StepMode, config);
        let api = fmu.api();
        let outputs = &roles.outputs;
        let mut values = vec![0.0; outputs.len()];
        let input = roles.input;
        let value = roles.other_value(input);
        let mut t = 0.01;
        let mut step = |t: &mut f64| unsafe {
            assert_eq!(fmu.step(*t, 1e-3), OK);
            *t += 1e-3;
            assert_eq!(
                (api.fmi3GetFloat64)(
                    fmu.c,
                    outputs.as_ptr(),
                    outputs.len(),
                    values.as_mut_ptr(),
                    outputs.len()
                ),
                OK
            );
            assert_eq!((api.fmi3SetFloat64)(fmu.c, &input, 1, &value, 1), OK);
        };
        step(&mut t); // warm-up
        let n = allocations(|| (0..5_000).for_each(|_| step(&mut t)));
        assert_eq!(n, 0, "{}: allocations in 5,000 FMI 3.0 steps", config.name);
    }
    let api = T::API3;
    if !capabilities::<T::M>().model_exchange {
        return;
    }
    let me = driven_to::<T>(Kind::ModelExchange, Reached3::ContinuousTimeMode);
    let mut x = me.states();
    let k = x.len();
    let mut dx = vec![0.0; k];
    let mut rhs = |i: usize| unsafe {
        assert_eq!((api.fmi3SetTime)(me.c, 0.01 + i as f64 * 1e-5), OK);
        assert_eq!((api.fmi3SetContinuousStates)(me.c, x.as_ptr(), k), OK);
        assert_eq!((api.fmi3GetContinuousStateDerivatives)(me.c, dx.as_mut_ptr(), k), OK);
        for (x, d) in x.iter_mut().zip(&dx) {
            *x += 1e-5 * d;
        }
        let (mut enter, mut stop) = (true, true);
        assert_eq!((api.fmi3CompletedIntegratorStep)(me.c, true, &mut enter, &mut stop), OK);
    };
    rhs(0);
    let n = allocations(|| (1..5_000).for_each(&mut rhs));
    assert_eq!(n, 0, "allocations in 5,000 FMI 3.0 Model Exchange evaluations");
}

/// Four FMI 3.0 instances stepped on four threads equal the same four runs
/// one after the other, bit for bit.
pub fn fmi3_four_threads_equal_four_serial_runs<T: Target>() {
    for config in crate::configurations::every::<T>() {
        fmi3_four_threads_equal_four_serial_runs_in::<T>(config);
    }
}

fn fmi3_four_threads_equal_four_serial_runs_in<T: Target>(config: &fmu_framework::Configuration) {
    let run = |i: usize| -> Vec<u64> {
        let roles = Roles::of::<T>();
        let fmu = Fmu3::<T>::instantiate(Kind::CoSimulation);
        fmu.configure(config);
        assert_eq!(
            fmu.set(roles.input, roles.other_value(roles.input) * (1.0 + i as f64)),
            OK
        );
        fmu.initialize();
        let h = [1e-3, 2e-3, 5e-4, 3e-3][i];
        for j in 0..500 {
            assert_eq!(fmu.step(j as f64 * h, h), OK);
        }
        roles.outputs.iter().map(|&vr| fmu.get(vr).to_bits()).collect()
    };
    let serial: Vec<Vec<u64>> = (0..4).map(run).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4).map(|i| scope.spawn(move || run(i))).collect();
        handles.into_iter().map(|h| h.join().expect("no panic")).collect()
    });
    assert_eq!(serial, parallel, "{}", config.name);
}

/// Co-Simulation with `eventModeUsed`: initialization ends in Event Mode,
/// fmi3EnterStepMode leads to Step Mode, and fmi3EnterEventMode back; the
/// steps equal those of an instance without Event Mode.
pub fn fmi3_co_simulation_with_event_mode<T: Target>() {
    let log = Log3::default();
    let env = &log as *const Log3 as *mut c_void;
    let api = T::API3;
    let token = guid::<T>();
    let c = unsafe {
        (api.fmi3InstantiateCoSimulation)(
            c"events".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            true,
            false,
            ptr::null(),
            0,
            env,
            Some(record),
            None,
        )
    };
    assert!(!c.is_null(), "{:?}", log.messages());
    let plain = Fmu3::<T>::instantiate(Kind::CoSimulation);
    plain.initialize();
    unsafe {
        assert_eq!((api.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, false, 0.0), OK);
        assert_eq!((api.fmi3ExitInitializationMode)(c), OK);
        let (mut a, mut b, mut d, mut e, mut f, mut t) = (true, true, true, true, true, 0.0);
        assert_eq!(
            (api.fmi3UpdateDiscreteStates)(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t),
            OK
        );
        assert!(!a && !b && !d && !e);
        let (mut event, mut stop, mut early, mut last) = (false, false, false, 0.0);
        assert_eq!(
            (api.fmi3DoStep)(c, 0.0, 1e-3, true, &mut event, &mut stop, &mut early, &mut last),
            ERROR
        );
        assert!(
            log.last().contains("Illegal call sequence"),
            "no step in Event Mode: {}",
            log.last()
        );
        // The error ended in Terminated: start again.
        assert_eq!((api.fmi3Reset)(c), OK);
        assert_eq!((api.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, false, 0.0), OK);
        assert_eq!((api.fmi3ExitInitializationMode)(c), OK);
        assert_eq!((api.fmi3EnterStepMode)(c), OK);
        for i in 0..20 {
            let t = i as f64 * 1e-3;
            assert_eq!(
                (api.fmi3DoStep)(c, t, 1e-3, true, &mut event, &mut stop, &mut early, &mut last),
                OK
            );
            assert_eq!(plain.step(t, 1e-3), OK);
            if i == 9 {
                assert_eq!((api.fmi3EnterEventMode)(c), OK, "{:?}", log.messages());
                assert_eq!((api.fmi3EnterStepMode)(c), OK);
            }
        }
        let roles = Roles::of::<T>();
        for &vr in &roles.outputs {
            let mut x = f64::NAN;
            assert_eq!((api.fmi3GetFloat64)(c, &vr, 1, &mut x, 1), OK);
            assert_eq!(x.to_bits(), plain.get(vr).to_bits());
        }
        (api.fmi3FreeInstance)(c);
    }
}
