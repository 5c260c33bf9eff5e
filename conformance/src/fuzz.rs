//! The fuzz harness, generic over the model: the decoding of a fuzz input
//! into calls and the checks made after each. The libFuzzer targets in
//! `fuzz/fuzz_targets/<crate>.rs` ([`fuzz_target!`](crate::fuzz_target), one
//! per model) and the suite's [`fuzz_regressions`] and
//! [`fuzz_pseudo_random_inputs`] run the very same functions, so that a normal
//! `cargo test` replays the inputs exactly as the fuzzer ran them.
//! Everything goes through the model's exported C functions ([`Target::API`]),
//! as an importer calls them.
//!
//! - [`deserialize_state`]: fmi2DeSerializeFMUstate on arbitrary bytes (raw,
//!   or a valid serialized state with edits), then fmi2SetFMUstate of what
//!   deserializes, a step and fmi2GetReal: no panic, no crash, no non-finite
//!   output.
//! - [`call_sequence`]: the bytes decode to a sequence of calls with arbitrary
//!   arguments on up to three instances (Co-Simulation or Model Exchange). After every call: the status is
//!   fmi2OK or fmi2Error (fmi2DoStep may also return fmi2Warning or
//!   fmi2Discard, which a model's step may ask for, logged); an fmi2Error on
//!   a live instance is logged with the function's name; no panic was caught
//!   inside (no "internal error"); a refused call changed no value of the
//!   instance; every Real handed out by an fmi2OK call is finite.
//! - [`fmi3_call_sequence`]: the same over the FMI 3.0 functions.
//!
//! Both instantiate in the defaults or in a configuration the model declares
//! ([`configuration_of`]: the upper bits of a byte that held one flag before
//! configurations existed, so old inputs decode to the same calls), and
//! [`fuzz_sequences_in_every_configuration`] runs hand-made sequences in each.
//!
//! A fuzz target's input is one byte that picks the function (even:
//! [`deserialize_state`], odd: [`call_sequence`]) and that function's input
//! ([`fuzz_input`]). The regression inputs, in
//! `fuzz/regressions/<modelIdentifier>/<deserialize_state|call_sequence>/`,
//! are the function's input, without that byte.

use crate::Target;
use crate::importer::{DISCARD, ERROR, Log, OK, WARNING, callbacks, fmi_state_offset, guid};
use fmu_framework::ffi::{fmi2Boolean, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2String};
use fmu_framework::{Causality, Model, Type, Variability, capabilities};
use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char};
use std::marker::PhantomData;
use std::path::Path;
use std::ptr;

/// Defines the libFuzzer target of the model of crate `$krate` (which
/// invoked `export_fmi2!`), in a fuzz crate that depends on `libfuzzer-sys`,
/// `fmu_framework`, `fmu_conformance` and `$krate`:
///
/// ```ignore
/// #![no_main]
/// fmu_conformance::fuzz_target!(my_model_crate);
/// ```
///
/// Its input: see [`fuzz_input`].
#[macro_export]
macro_rules! fuzz_target {
    ($krate:ident) => {
        /// The model under fuzzing.
        struct Under;

        impl $crate::Target for Under {
            type M = $krate::__Fmi2Model;
            const API: ::fmu_framework::ffi::Api = $krate::fmi2::API;
            const API3: ::fmu_framework::ffi::Api3 = $krate::fmi3::API;
            const MANIFEST_DIR: &'static str = $krate::fmi2::MANIFEST_DIR;
        }

        ::libfuzzer_sys::fuzz_target!(|data: &[u8]| $crate::fuzz::fuzz_input::<Under>(data));
    };
}

/// The input of a fuzz target: its first byte picks the function, even
/// [`deserialize_state`], 1 mod 4 [`call_sequence`], 3 mod 4
/// [`fmi3_call_sequence`], which gets the rest.
pub fn fuzz_input<T: Target>(data: &[u8]) {
    match data.split_first() {
        Some((&b, rest)) if b & 3 == 3 => fmi3_call_sequence::<T>(rest),
        Some((&b, rest)) if b & 1 == 1 => call_sequence::<T>(rest),
        Some((_, rest)) => deserialize_state::<T>(rest),
        None => {}
    }
}

/// The regression folder of `T`: fuzz/regressions/<modelIdentifier>/.
fn regressions_dir<T: Target>() -> std::path::PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../fuzz/regressions")).join(T::M::INFO.model_identifier)
}

/// The files of fuzz/regressions/<modelIdentifier>/<function>/, sorted, but
/// for dot files (the `.gitkeep` that keeps an empty folder in git). A missing
/// folder is a failure, not an empty set: a wrong path must not pass.
fn regressions<T: Target>(function: &str) -> Vec<(String, Vec<u8>)> {
    let dir = regressions_dir::<T>().join(function);
    let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; every model has fuzz/regressions/<modelIdentifier>/{{deserialize_state,call_sequence}}/ \
             (with a .gitkeep while empty)",
            dir.display()
        )
    });
    let mut inputs: Vec<_> = entries
        .map(|e| e.expect("readable directory").path())
        .filter(|p| p.is_file() && !p.file_name().is_some_and(|n| n.to_string_lossy().starts_with('.')))
        .map(|p| (p.display().to_string(), std::fs::read(&p).expect("readable input")))
        .collect();
    inputs.sort();
    inputs
}

/// Replays every input that once failed, in
/// `fuzz/regressions/<modelIdentifier>/deserialize_state/` and
/// `.../call_sequence/`, through its function.
///
/// With `FUZZ_INPUT=<file>` set, replays only that file, outside the fuzzer,
/// on this test binary's model (a relative path is from the repository root
/// or from conformance/): a file in a folder named `deserialize_state`
/// or `call_sequence` (a regression) goes to that function; any other (an
/// artifact of `cargo fuzz run <crate>`, with its selector byte) to
/// [`fuzz_input`]. E.g.
/// `FUZZ_INPUT=fuzz/artifacts/spring_damper/crash-... cargo test -p fmu_conformance --test spring_damper fuzz_regressions`.
pub fn fuzz_regressions<T: Target>() {
    if let Some(path) = std::env::var_os("FUZZ_INPUT") {
        // cargo test runs in conformance/: a relative path may be from the
        // repository root.
        let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
        let path = match Path::new(&path) {
            p if p.is_relative() && !p.exists() => root.join(p),
            p => p.to_path_buf(),
        };
        let path = path.as_path();
        let data = std::fs::read(path).unwrap_or_else(|e| panic!("FUZZ_INPUT={}: {e}", path.display()));
        let folder = path.parent().and_then(Path::file_name).and_then(|f| f.to_str());
        eprintln!("{}: FUZZ_INPUT={}", T::M::INFO.model_identifier, path.display());
        match folder {
            Some("deserialize_state") => deserialize_state::<T>(&data),
            Some("call_sequence") => call_sequence::<T>(&data),
            Some("fmi3_call_sequence") => fmi3_call_sequence::<T>(&data),
            _ => fuzz_input::<T>(&data),
        }
        return;
    }
    for (function, run) in [
        ("deserialize_state", deserialize_state::<T> as fn(&[u8])),
        ("call_sequence", call_sequence::<T>),
        ("fmi3_call_sequence", fmi3_call_sequence::<T>),
    ] {
        for (name, input) in regressions::<T>(function) {
            eprintln!("{function}: {name}");
            run(&input);
        }
    }
}

/// Both functions on a fixed set of pseudo-random inputs, so that the harness
/// itself is exercised on every run.
pub fn fuzz_pseudo_random_inputs<T: Target>() {
    for input in pseudo_random(0x5eed_0001, 200, 96) {
        deserialize_state::<T>(&input);
    }
    for input in pseudo_random(0x5eed_0002, 200, 400) {
        call_sequence::<T>(&input);
    }
    for input in pseudo_random(0x5eed_0003, 200, 400) {
        fmi3_call_sequence::<T>(&input);
    }
}

/// Hand-made inputs of [`call_sequence`] and [`fmi3_call_sequence`] that
/// pick each configuration in turn ([`configuration_of`]; the defaults, then
/// every one the model declares) and, in it, initialize, step, take an FMU
/// state, step on, restore it (in FMI 3.0 also serialized and deserialized)
/// and step again, in Co-Simulation and in Model Exchange, under the
/// harness's checks after every call. Random inputs rarely get that far in
/// a configuration; these make sure every run of the suite does, and they
/// document the encoding of a configuration's choice.
pub fn fuzz_sequences_in_every_configuration<T: Target>() {
    let roles = crate::Roles::of::<T>();
    // fmi3GetFloat64 of up to five outputs (value-reference bytes below 250
    // are the variables' indices).
    let outputs: Vec<u8> = roles
        .outputs
        .iter()
        .filter_map(|&vr| u8::try_from(vr).ok())
        .filter(|&b| b < 250)
        .take(5)
        .collect();
    let mut get_outputs = vec![26, 0, outputs.len() as u8, 0];
    get_outputs.extend(&outputs);
    get_outputs.push(1); // nValues = the count
    for k in 0..=T::M::CONFIGURATIONS.len() as u8 {
        let flags = k << 1;
        assert_eq!(
            configuration_of::<T>(flags).map(|c| c.name),
            k.checked_sub(1).map(|i| T::M::CONFIGURATIONS[usize::from(i)].name)
        );
        // FMI 2.0 Co-Simulation: instantiate (CS, the GUID, no resources,
        // loggingOn off in configuration k), fmi2SetupExperiment(0, ..),
        // enter and exit initialization, then steps of 1e-3 from the FMU's
        // time around an FMU state taken and set.
        let step2 = [46, 0, 2, 4, 0];
        let mut fmi2 = vec![0, 2, 2, 3, flags, 25, 0, 0, 0, 0, 0, 0, 26, 0, 27, 0];
        fmi2.extend(step2.repeat(20));
        fmi2.extend([38, 0, 2]); // fmi2GetFMUstate into a new slot
        fmi2.extend(step2.repeat(20));
        fmi2.extend([39, 0, 2]); // fmi2SetFMUstate of it
        fmi2.extend(step2.repeat(20));
        fmi2.extend([28, 0]); // fmi2Terminate
        call_sequence::<T>(&fmi2);
        // FMI 3.0: instantiate (the token), fmi3EnterInitializationMode
        // (start 0, no stop, no tolerance), fmi3ExitInitializationMode.
        let init3 = [21, 0, 0, 0, 0, 0, 0, 22, 0];
        // The four runs: to the state, past it, from it restored, from its copy.
        let state3 = |runs: &[Vec<u8>; 4]| {
            let mut d = runs[0].clone();
            d.extend([31, 0, 0]); // fmi3GetFMUState
            d.extend(&runs[1]);
            d.extend([31, 0, 1, 1]); // fmi3SetFMUState of it
            d.extend(&runs[2]);
            d.extend([31, 0, 3, 0, 31, 0, 4, 0]); // serialized, deserialized
            d.extend([31, 0, 1, 1]); // fmi3SetFMUState of the copy
            d.extend(&runs[3]);
            d.extend(&get_outputs);
            d.extend([24, 0]); // fmi3Terminate
            d
        };
        // Co-Simulation: steps of 1e-3 from the FMU's time.
        let mut cs = vec![0, flags, 1];
        cs.extend(init3);
        let steps = [38, 0, 1, 4, 0].repeat(20);
        cs.extend(state3(&[steps.clone(), steps.clone(), steps.clone(), steps]));
        fmi3_call_sequence::<T>(&cs);
        if !capabilities::<T::M>().model_exchange {
            continue;
        }
        // Model Exchange: the event iteration, Continuous-Time Mode, then
        // at t = i/64 s the time, the derivatives, a completed step.
        let mut me = vec![0, flags | 1, 1];
        me.extend(init3);
        me.extend([33, 0, 34, 0, 0]);
        let run = |from: u8| {
            let mut d = Vec::new();
            for i in from..from + 10 {
                d.extend([35, 0, 20, i, 0, 37, 0, 1, 0, 39, 0, 1]);
            }
            d
        };
        me.extend(state3(&[run(1), run(11), run(11), run(11)]));
        fmi3_call_sequence::<T>(&me);
    }
}

/// xorshift64*: the same inputs on every run.
fn pseudo_random(seed: u64, count: usize, max_len: usize) -> Vec<Vec<u8>> {
    let mut x = seed;
    let mut next = move || {
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    (0..count)
        .map(|_| {
            let len = (next() % max_len as u64) as usize;
            (0..len).map(|_| (next() >> 56) as u8).collect()
        })
        .collect()
}

/// Reads the fuzz input front to back; past its end every read is zero.
struct Reader<'a, T> {
    data: &'a [u8],
    _target: PhantomData<T>,
}

impl<'a, T: Target> Reader<'a, T> {
    fn new(data: &'a [u8]) -> Self {
        Self {
            data,
            _target: PhantomData,
        }
    }

    fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    fn u8(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }

    fn bytes<const N: usize>(&mut self) -> [u8; N] {
        std::array::from_fn(|_| self.u8())
    }

    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.bytes())
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.bytes())
    }

    fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    /// Up to `max` bytes, taken as they are.
    fn take(&mut self, max: usize) -> &'a [u8] {
        let n = (self.u16() as usize).min(max).min(self.data.len());
        let (head, rest) = self.data.split_at(n);
        self.data = rest;
        head
    }

    /// A Real: mostly the values that break things, or the model's own
    /// (a start value of its table, its default stop time), or any bit
    /// pattern.
    fn f64(&mut self) -> f64 {
        const START: u8 = 6;
        const STOP_TIME: u8 = 19;
        const SPECIAL: [f64; 20] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-3,
            0.1,
            f64::NAN, // START
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            1e-300,
            1e300,
            1e100,
            1e30,
            f64::EPSILON,
            f64::NAN, // STOP_TIME
        ];
        match self.u8() {
            START => {
                let starts: Vec<f64> = T::M::variables().iter().filter_map(|v| v.start).collect();
                let k = usize::from(self.u8());
                if starts.is_empty() {
                    0.0
                } else {
                    starts[k % starts.len()]
                }
            }
            STOP_TIME => T::M::INFO.default_experiment.stop_time,
            k if (k as usize) < SPECIAL.len() => SPECIAL[k as usize],
            k if k < 160 => f64::from(self.u16() as i16) / 64.0,
            k if k < 200 => 10f64.powi(i32::from(self.u8() as i8) / 4) * if k & 1 == 0 { 1.0 } else { -1.0 },
            _ => f64::from_le_bytes(self.bytes()),
        }
    }

    /// A value reference: mostly a variable of the table, sometimes not.
    fn vr(&mut self) -> u32 {
        let n = T::M::variables().len() as u32;
        match self.u8() {
            250 => u32::MAX,
            251..=255 => self.u32(),
            k => u32::from(k) % (n + 3),
        }
    }
}

/// Whether `status` is one `name` may return: fmi2OK or fmi2Error, and from
/// fmi2DoStep also fmi2Warning and fmi2Discard (a model's step may say so).
fn check_status(name: &str, status: fmi2Status) {
    let step_outcome = name == "fmi2DoStep" && (status == WARNING || status == DISCARD);
    assert!(
        status == OK || status == ERROR || step_outcome,
        "{name} returned {status}"
    );
}

/// One instance with its log and the FMU states it handed out.
struct Slave<T: Target> {
    c: fmi2Component,
    log: Box<Log>,
    states: Vec<fmi2FMUstate>,
    /// The last serialized state, for fmi2DeSerializeFMUstate.
    serialized: Vec<u8>,
    /// Instantiated as fmi2ModelExchange.
    model_exchange: bool,
    _target: PhantomData<T>,
}

impl<T: Target> Slave<T> {
    fn new(fmu_type: i32, guid: &CStr, resources: Option<&CStr>, logging_on: bool) -> Option<Self> {
        let log = Box::new(Log::default());
        let functions = callbacks(&log);
        let c = unsafe {
            (T::API.fmi2Instantiate)(
                c"fuzz".as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.map_or(ptr::null(), CStr::as_ptr),
                &functions,
                0,
                fmi2Boolean::from(logging_on),
            )
        };
        if c.is_null() {
            let entries = log.entries.borrow();
            assert!(
                entries
                    .iter()
                    .any(|(_, s, _, m)| *s == ERROR && m.starts_with("fmi2Instantiate")),
                "a refused fmi2Instantiate is logged: {:?}",
                entries
            );
            return None;
        }
        Some(Self {
            c,
            log,
            states: Vec::new(),
            serialized: Vec::new(),
            model_exchange: fmu_type == 0,
            _target: PhantomData,
        })
    }

    /// Sets the values of `config` (before initialization), each accepted.
    fn configure(&self, config: &fmu_framework::Configuration) {
        for &(name, value) in config.values {
            let vr = crate::importer::vr::<T>(name);
            let status = match T::M::variables()[vr as usize].ty() {
                fmu_framework::Type::Real => unsafe { (T::API.fmi2SetReal)(self.c, &vr, 1, &value) },
                fmu_framework::Type::Integer => unsafe { (T::API.fmi2SetInteger)(self.c, &vr, 1, &(value as i32)) },
            };
            assert_eq!(status, OK, "{}: {name} = {value}", config.name);
        }
    }

    /// Instantiated and initialized with the start values, at t = 0.
    fn ready() -> Self {
        let slave = Self::new(1, &guid::<T>(), None, false).expect("instantiates");
        let api = T::API;
        unsafe {
            assert_eq!((api.fmi2SetupExperiment)(slave.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!((api.fmi2EnterInitializationMode)(slave.c), OK);
            assert_eq!((api.fmi2ExitInitializationMode)(slave.c), OK);
        }
        slave
    }

    /// The FMU's time when it can say (fmi2GetRealStatus), else 0.
    fn time(&self) -> f64 {
        let mut t = 0.0;
        match unsafe { (T::API.fmi2GetRealStatus)(self.c, 2, &mut t) } {
            OK => t,
            _ => 0.0,
        }
    }

    /// Every value of the instance, independent of its FMI state: its FMU
    /// state serialized, without the byte that holds the FMI state (see
    /// [`fmi_state_offset`](crate::importer::fmi_state_offset)). None where fmi2GetFMUstate is not allowed.
    fn values(&self) -> Option<Vec<u8>> {
        let api = T::API;
        let mut s: fmi2FMUstate = ptr::null_mut();
        if unsafe { (api.fmi2GetFMUstate)(self.c, &mut s) } != OK {
            return None;
        }
        let mut values = serialize::<T>(self.c, s).expect("a state just taken serializes");
        assert_eq!(unsafe { (api.fmi2FreeFMUstate)(self.c, &mut s) }, OK);
        values.remove(fmi_state_offset::<T>(&values));
        Some(values)
    }

    fn log_len(&self) -> usize {
        self.log.entries.borrow().len()
    }

    /// Checks what the log got since `from` after a call of `name` that
    /// returned `status`.
    fn check_log(&self, from: usize, name: &str, status: fmi2Status) {
        let entries = self.log.entries.borrow();
        let new = &entries[from.min(entries.len())..];
        for (_, s, category, message) in new {
            assert!(
                !message.contains("internal error"),
                "{name}: a panic was caught inside the FMU: {message}"
            );
            if *s == ERROR {
                assert_eq!(category, "logStatusError");
            }
        }
        if status == ERROR || status == WARNING || status == DISCARD {
            assert!(
                new.iter().any(|(_, s, _, m)| *s == status && m.starts_with(name)),
                "{name} returned {status} without a log message naming it: {new:?}"
            );
        }
    }

    fn free(mut self) {
        // fmi2FreeInstance frees the instance's FMU states too; free some
        // explicitly first.
        for mut s in self.states.drain(..).step_by(2) {
            unsafe { (T::API.fmi2FreeFMUstate)(self.c, &mut s) };
        }
        unsafe { (T::API.fmi2FreeInstance)(self.c) };
    }
}

fn serialize<T: Target>(c: fmi2Component, s: fmi2FMUstate) -> Option<Vec<u8>> {
    let mut size = 0;
    if unsafe { (T::API.fmi2SerializedFMUstateSize)(c, s, &mut size) } != OK {
        return None;
    }
    let mut bytes = vec![0u8; size];
    let status = unsafe { (T::API.fmi2SerializeFMUstate)(c, s, bytes.as_mut_ptr().cast(), size) };
    (status == OK).then_some(bytes)
}

/// The value references of every Real of the table.
fn real_vrs<T: Target>() -> Vec<u32> {
    let table = T::M::variables();
    (0..table.len() as u32)
        .filter(|&i| table[i as usize].ty() == Type::Real)
        .collect()
}

/// fmi2GetReal of every Real variable: fmi2OK with every value finite, or
/// fmi2Error (for the state, or naming a value that is not finite).
fn check_outputs<T: Target>(c: fmi2Component) -> fmi2Status {
    let vrs = real_vrs::<T>();
    let mut values = vec![0.0; vrs.len()];
    let status = unsafe { (T::API.fmi2GetReal)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
    if status == OK {
        assert!(
            values.iter().all(|x| x.is_finite()),
            "fmi2GetReal said fmi2OK: {values:?}"
        );
    }
    status
}

/// fmi2DeSerializeFMUstate on arbitrary bytes.
///
/// First byte even: the rest is the serialized state as it is. Odd: a valid
/// state is made (bits 1-3 pick the scenario) and the rest edits its bytes.
pub fn deserialize_state<T: Target>(data: &[u8]) {
    let api = T::API;
    let mut input = Reader::<T>::new(data);
    let mode = input.u8();
    let slave = Slave::<T>::ready();
    let bytes = if mode & 1 == 0 {
        input.data.to_vec()
    } else {
        let mut bytes = valid_state::<T>(mode >> 1, &mut input);
        while !input.is_empty() && !bytes.is_empty() {
            let at = input.u16() as usize % bytes.len();
            match input.u8() % 6 {
                0 => bytes[at] = input.u8(),
                1 => bytes[at] ^= 1 << (input.u8() % 8),
                2 => {
                    let x = input.f64().to_le_bytes();
                    let end = (at + 8).min(bytes.len());
                    bytes[at..end].copy_from_slice(&x[..end - at]);
                }
                3 => bytes.insert(at, input.u8()),
                4 => {
                    bytes.remove(at);
                }
                _ => bytes.truncate(at),
            }
        }
        bytes
    };
    let from = slave.log_len();
    let mut s: fmi2FMUstate = ptr::null_mut();
    let status = unsafe { (api.fmi2DeSerializeFMUstate)(slave.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
    check_status("fmi2DeSerializeFMUstate", status);
    slave.check_log(from, "fmi2DeSerializeFMUstate", status);
    if status == OK {
        // What deserializes is a state this FMU can be in, with valid values.
        assert!(!s.is_null());
        assert_eq!(unsafe { (api.fmi2SetFMUstate)(slave.c, s) }, OK);
        // It serializes back to a fixed point.
        let again = serialize::<T>(slave.c, s).expect("a deserialized state serializes");
        let mut t: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            unsafe { (api.fmi2DeSerializeFMUstate)(slave.c, again.as_ptr().cast(), again.len(), &mut t) },
            OK
        );
        assert_eq!(serialize::<T>(slave.c, t).as_deref(), Some(&again[..]));
        let time = slave.time();
        let from = slave.log_len();
        let status = unsafe { (api.fmi2DoStep)(slave.c, time, 1e-3, 0) };
        check_status("fmi2DoStep", status);
        slave.check_log(from, "fmi2DoStep", status);
        // The step checks the state; an output that overflows from a finite
        // state (extreme values, each valid) is refused when it is read.
        let from = slave.log_len();
        let status = check_outputs::<T>(slave.c);
        check_status("fmi2GetReal", status);
        slave.check_log(from, "fmi2GetReal", status);
    }
    slave.free();
}

/// A valid serialized state: `scenario` picks the FMI state and history.
fn valid_state<T: Target>(scenario: u8, input: &mut Reader<T>) -> Vec<u8> {
    let api = T::API;
    let slave = Slave::<T>::new(1, &guid::<T>(), None, false).expect("instantiates");
    let c = slave.c;
    unsafe {
        match scenario % 6 {
            0 => {}
            1 => {
                (api.fmi2EnterInitializationMode)(c);
            }
            2..=4 => {
                (api.fmi2EnterInitializationMode)(c);
                (api.fmi2ExitInitializationMode)(c);
                let n = input.u8() % 8;
                let h = [1e-3, 0.1, 0.37][usize::from(input.u8() % 3)];
                for i in 0..n {
                    (api.fmi2DoStep)(c, f64::from(i) * h, h, 1);
                }
                // An input derivative held in the state, where the model
                // takes them: on its first continuous Real input.
                let table = T::M::variables();
                let continuous_input = table.iter().position(|v| {
                    v.ty() == Type::Real && v.causality == Causality::Input && v.variability == Variability::Continuous
                });
                if scenario % 6 == 3
                    && capabilities::<T::M>().can_interpolate_inputs
                    && let Some(vr) = continuous_input
                {
                    let (vr, order, value) = (vr as u32, 1, 2.5);
                    (api.fmi2SetRealInputDerivatives)(c, &vr, 1, &order, &value);
                }
                if scenario % 6 == 4 {
                    (api.fmi2Terminate)(c);
                }
            }
            _ => {
                (api.fmi2DoStep)(c, 0.0, 1.0, 1); // refused: the Error state
            }
        }
    }
    let mut s: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { (api.fmi2GetFMUstate)(c, &mut s) }, OK);
    let bytes = serialize::<T>(c, s).expect("serializes");
    slave.free();
    bytes
}

/// A random sequence of calls with random arguments.
pub fn call_sequence<T: Target>(data: &[u8]) {
    let mut input = Reader::<T>::new(data);
    let mut slaves: Vec<Slave<T>> = Vec::new();
    let mut calls = 0;
    while !input.is_empty() && calls < 200 {
        calls += 1;
        let op = input.u8();
        if op < 8 || slaves.is_empty() {
            instantiate(&mut input, &mut slaves);
            continue;
        }
        let index = usize::from(input.u8()) % slaves.len();
        if op < 12 {
            slaves.swap_remove(index).free();
            continue;
        }
        call(op, &mut input, &mut slaves[index]);
    }
    for slave in slaves {
        slave.free();
    }
}

fn instantiate<T: Target>(input: &mut Reader<T>, slaves: &mut Vec<Slave<T>>) {
    if slaves.len() >= 3 {
        return;
    }
    let fmu_type = match input.u8() % 8 {
        0 => 0,
        1 => i32::from_le_bytes(input.bytes()),
        _ => 1,
    };
    let guid = match input.u8() % 8 {
        0 => c"{00000000-0000-0000-0000-000000000000}".to_owned(),
        1 => c"".to_owned(),
        _ => guid::<T>(),
    };
    let resources = match input.u8() % 4 {
        0 => Some(c"file:///tmp/resources".to_owned()),
        1 => Some(c"not a uri".to_owned()),
        2 => Some(CString::new(input.take(16).iter().map(|&b| b.max(1)).collect::<Vec<u8>>()).unwrap()),
        _ => None,
    };
    // The byte of loggingOn: its upper bits pick the model's configuration
    // (0: the defaults), so that the inputs read as before.
    let flags = input.u8();
    let logging_on = flags & 1 == 1;
    if let Some(slave) = Slave::new(fmu_type, &guid, resources.as_deref(), logging_on) {
        if let Some(config) = configuration_of::<T>(flags) {
            slave.configure(config);
        }
        slaves.push(slave);
    }
}

/// The configuration an instantiation's flag byte picks with its upper
/// seven bits, k = (byte >> 1) mod (1 + the model's configurations): None
/// (the defaults) for k = 0, else the k-th of [`Model::CONFIGURATIONS`].
/// Its lowest bit is the flag the byte held before configurations existed
/// (loggingOn in [`call_sequence`], Model Exchange in
/// [`fmi3_call_sequence`]), so every input decodes to the same calls as
/// before; a model without configurations always gets its defaults.
pub fn configuration_of<T: Target>(flags: u8) -> Option<&'static fmu_framework::Configuration> {
    let configs = T::M::CONFIGURATIONS;
    usize::from(flags >> 1)
        .checked_rem(configs.len() + 1)
        .and_then(|k| k.checked_sub(1))
        .map(|k| &configs[k])
}

/// A count and the arrays of a get or set call: the arrays may be NULL.
struct Arrays {
    n: usize,
    vrs: Vec<u32>,
    null_vrs: bool,
    null_values: bool,
}

fn arrays<T: Target>(input: &mut Reader<T>) -> Arrays {
    let n = usize::from(input.u8() % 6);
    let flags = input.u8();
    Arrays {
        n,
        vrs: (0..n).map(|_| input.vr()).collect(),
        null_vrs: flags % 16 == 1,
        null_values: flags % 16 == 2,
    }
}

impl Arrays {
    fn vr_ptr(&self) -> *const u32 {
        if self.null_vrs { ptr::null() } else { self.vrs.as_ptr() }
    }

    fn ptr<V>(&self, values: &[V]) -> *const V {
        if self.null_values { ptr::null() } else { values.as_ptr() }
    }

    fn mut_ptr<V>(&self, values: &mut [V]) -> *mut V {
        if self.null_values {
            ptr::null_mut()
        } else {
            values.as_mut_ptr()
        }
    }
}

/// One call on `slave`; `op` picks the function.
fn call<T: Target>(op: u8, input: &mut Reader<T>, slave: &mut Slave<T>) {
    let api = T::API;
    let c = slave.c;
    let before = slave.values();
    let from = slave.log_len();
    let mut reals_out: Vec<fmi2Real> = Vec::new();
    // On a Model Exchange instance the Co-Simulation functions' ops mostly
    // call the Model Exchange ones (inputs recorded before Model Exchange
    // existed made no such instance, so they replay as they did).
    if slave.model_exchange && op % 24 >= 20 {
        let sub = input.u8() % 12;
        if sub < 10 {
            return model_exchange_call(sub, input, slave, before, from);
        }
    }
    let (name, status) = unsafe {
        match op % 24 {
            0 => {
                let categories = [
                    c"logCalls".as_ptr(),
                    c"logStatusError".as_ptr(),
                    c"nonsense".as_ptr(),
                    ptr::null(),
                ];
                let n = usize::from(input.u8() % 5);
                let chosen: Vec<*const c_char> = (0..n).map(|_| categories[usize::from(input.u8() % 4)]).collect();
                let status = (api.fmi2SetDebugLogging)(c, fmi2Boolean::from(input.bool()), n, chosen.as_ptr());
                ("fmi2SetDebugLogging", status)
            }
            1 => {
                let (tol_defined, tol, start, stop_defined, stop) = (
                    input.u8() as i32 % 3,
                    input.f64(),
                    input.f64(),
                    input.u8() as i32 % 3,
                    input.f64(),
                );
                let status = (api.fmi2SetupExperiment)(c, tol_defined, tol, start, stop_defined, stop);
                ("fmi2SetupExperiment", status)
            }
            2 => ("fmi2EnterInitializationMode", (api.fmi2EnterInitializationMode)(c)),
            3 => ("fmi2ExitInitializationMode", (api.fmi2ExitInitializationMode)(c)),
            4 => ("fmi2Terminate", (api.fmi2Terminate)(c)),
            5 => ("fmi2Reset", (api.fmi2Reset)(c)),
            6 => ("fmi2CancelStep", (api.fmi2CancelStep)(c)),
            7 => {
                let a = arrays(input);
                reals_out = vec![f64::NAN; a.n];
                let status = (api.fmi2GetReal)(c, a.vr_ptr(), a.n, a.mut_ptr(&mut reals_out));
                if a.null_values {
                    reals_out.clear();
                }
                ("fmi2GetReal", status)
            }
            8 | 9 => {
                let a = arrays(input);
                let values: Vec<f64> = (0..a.n).map(|_| input.f64()).collect();
                ("fmi2SetReal", (api.fmi2SetReal)(c, a.vr_ptr(), a.n, a.ptr(&values)))
            }
            10 => {
                let a = arrays(input);
                let mut values = vec![0; a.n];
                (
                    "fmi2GetInteger",
                    (api.fmi2GetInteger)(c, a.vr_ptr(), a.n, a.mut_ptr(&mut values)),
                )
            }
            11 => {
                let a = arrays(input);
                let values: Vec<fmi2Integer> = (0..a.n).map(|_| i32::from_le_bytes(input.bytes())).collect();
                (
                    "fmi2SetInteger",
                    (api.fmi2SetInteger)(c, a.vr_ptr(), a.n, a.ptr(&values)),
                )
            }
            12 => {
                let a = arrays(input);
                let mut values = vec![0; a.n];
                if input.bool() {
                    (
                        "fmi2GetBoolean",
                        (api.fmi2GetBoolean)(c, a.vr_ptr(), a.n, a.mut_ptr(&mut values)),
                    )
                } else {
                    let values: Vec<fmi2Boolean> = (0..a.n).map(|_| i32::from(input.u8())).collect();
                    (
                        "fmi2SetBoolean",
                        (api.fmi2SetBoolean)(c, a.vr_ptr(), a.n, a.ptr(&values)),
                    )
                }
            }
            13 => {
                let a = arrays(input);
                if input.bool() {
                    let mut values: Vec<fmi2String> = vec![ptr::null(); a.n];
                    (
                        "fmi2GetString",
                        (api.fmi2GetString)(c, a.vr_ptr(), a.n, a.mut_ptr(&mut values)),
                    )
                } else {
                    let values: Vec<fmi2String> = vec![c"text".as_ptr(); a.n];
                    ("fmi2SetString", (api.fmi2SetString)(c, a.vr_ptr(), a.n, a.ptr(&values)))
                }
            }
            14 => {
                // Into a fresh slot, one of ours (updated in place) or NULL.
                match input.u8() % 4 {
                    0 => ("fmi2GetFMUstate", (api.fmi2GetFMUstate)(c, ptr::null_mut())),
                    1 if !slave.states.is_empty() => {
                        let i = usize::from(input.u8()) % slave.states.len();
                        ("fmi2GetFMUstate", (api.fmi2GetFMUstate)(c, &mut slave.states[i]))
                    }
                    _ => {
                        let mut s: fmi2FMUstate = ptr::null_mut();
                        let status = (api.fmi2GetFMUstate)(c, &mut s);
                        if status == OK {
                            slave.states.push(s);
                        }
                        ("fmi2GetFMUstate", status)
                    }
                }
            }
            15 => ("fmi2SetFMUstate", (api.fmi2SetFMUstate)(c, pick_state(input, slave))),
            16 => {
                let status = if input.bool() || slave.states.is_empty() {
                    (api.fmi2FreeFMUstate)(c, ptr::null_mut())
                } else {
                    let i = usize::from(input.u8()) % slave.states.len();
                    let status = (api.fmi2FreeFMUstate)(c, &mut slave.states[i]);
                    if status == OK {
                        slave.states.swap_remove(i);
                    }
                    status
                };
                ("fmi2FreeFMUstate", status)
            }
            17 => {
                let s = pick_state(input, slave);
                let mut size = 0usize;
                let size_status = (api.fmi2SerializedFMUstateSize)(c, s, &mut size);
                if size_status != OK {
                    ("fmi2SerializedFMUstateSize", size_status)
                } else {
                    // The right size, or one off.
                    let n = match input.u8() % 4 {
                        0 => size.saturating_sub(1),
                        1 => size + 1,
                        _ => size,
                    };
                    let mut bytes = vec![0u8; n];
                    let null = input.u8().is_multiple_of(8);
                    let out = if null {
                        ptr::null_mut()
                    } else {
                        bytes.as_mut_ptr().cast()
                    };
                    let status = (api.fmi2SerializeFMUstate)(c, s, out, n);
                    if status == OK {
                        slave.serialized = bytes;
                    }
                    ("fmi2SerializeFMUstate", status)
                }
            }
            18 => {
                let mut bytes = slave.serialized.clone();
                if input.bool() && !bytes.is_empty() {
                    let at = input.u16() as usize % bytes.len();
                    bytes[at] ^= input.u8();
                } else if input.u8().is_multiple_of(4) {
                    bytes = input.take(512).to_vec();
                }
                let mut s: fmi2FMUstate = ptr::null_mut();
                let out = if input.u8().is_multiple_of(8) {
                    ptr::null_mut()
                } else {
                    &mut s as *mut _
                };
                let status = (api.fmi2DeSerializeFMUstate)(c, bytes.as_ptr().cast(), bytes.len(), out);
                if status == OK && !s.is_null() {
                    slave.states.push(s);
                }
                ("fmi2DeSerializeFMUstate", status)
            }
            19 => {
                let unknowns = arrays(input);
                let knowns = arrays(input);
                let seed: Vec<f64> = (0..knowns.n).map(|_| input.f64()).collect();
                reals_out = vec![f64::NAN; unknowns.n];
                let status = (api.fmi2GetDirectionalDerivative)(
                    c,
                    unknowns.vr_ptr(),
                    unknowns.n,
                    knowns.vr_ptr(),
                    knowns.n,
                    knowns.ptr(&seed),
                    unknowns.mut_ptr(&mut reals_out),
                );
                if unknowns.null_values {
                    reals_out.clear();
                }
                ("fmi2GetDirectionalDerivative", status)
            }
            20 => {
                let a = arrays(input);
                let orders: Vec<i32> = (0..a.n).map(|_| i32::from(input.u8() as i8)).collect();
                let values: Vec<f64> = (0..a.n).map(|_| input.f64()).collect();
                let status = (api.fmi2SetRealInputDerivatives)(c, a.vr_ptr(), a.n, orders.as_ptr(), a.ptr(&values));
                ("fmi2SetRealInputDerivatives", status)
            }
            21 => {
                let a = arrays(input);
                let orders: Vec<i32> = (0..a.n).map(|_| i32::from(input.u8() as i8)).collect();
                reals_out = vec![f64::NAN; a.n];
                let status =
                    (api.fmi2GetRealOutputDerivatives)(c, a.vr_ptr(), a.n, orders.as_ptr(), a.mut_ptr(&mut reals_out));
                if a.null_values {
                    reals_out.clear();
                }
                ("fmi2GetRealOutputDerivatives", status)
            }
            22 => {
                // Mostly from the FMU's own time, as a master steps.
                let time = slave.time();
                let from_time = match input.u8() % 4 {
                    0 => input.f64(),
                    1 => time + input.f64() * 1e-14,
                    _ => time,
                };
                let h = input.f64();
                let status = (api.fmi2DoStep)(c, from_time, h, i32::from(input.u8() % 3));
                ("fmi2DoStep", status)
            }
            _ => {
                let kind = match input.u8() % 6 {
                    5 => i32::from_le_bytes(input.bytes()),
                    k => i32::from(k),
                };
                let null = input.u8().is_multiple_of(8);
                match input.u8() % 5 {
                    0 => {
                        let mut v = 0;
                        let out = if null { ptr::null_mut() } else { &mut v as *mut _ };
                        ("fmi2GetStatus", (api.fmi2GetStatus)(c, kind, out))
                    }
                    1 => {
                        let mut v: f64 = 0.0;
                        let out = if null { ptr::null_mut() } else { &mut v as *mut _ };
                        let status = (api.fmi2GetRealStatus)(c, kind, out);
                        if status == OK {
                            assert!(v.is_finite());
                        }
                        ("fmi2GetRealStatus", status)
                    }
                    2 => {
                        let mut v = 0;
                        let out = if null { ptr::null_mut() } else { &mut v as *mut _ };
                        ("fmi2GetIntegerStatus", (api.fmi2GetIntegerStatus)(c, kind, out))
                    }
                    3 => {
                        let mut v = 0;
                        let out = if null { ptr::null_mut() } else { &mut v as *mut _ };
                        ("fmi2GetBooleanStatus", (api.fmi2GetBooleanStatus)(c, kind, out))
                    }
                    _ => {
                        let mut v: fmi2String = ptr::null();
                        let out = if null { ptr::null_mut() } else { &mut v as *mut _ };
                        ("fmi2GetStringStatus", (api.fmi2GetStringStatus)(c, kind, out))
                    }
                }
            }
        }
    };
    after_call(slave, name, status, &reals_out, before, from);
}

/// One Model Exchange call on `slave`; `sub` picks the function.
fn model_exchange_call<T: Target>(
    sub: u8,
    input: &mut Reader<T>,
    slave: &mut Slave<T>,
    before: Option<Vec<u8>>,
    from: usize,
) {
    let api = T::API;
    let c = slave.c;
    let nx = fmu_framework::continuous_states::<T::M>().len();
    // Mostly the right count, sometimes another.
    let count = |input: &mut Reader<T>| match input.u8() % 8 {
        0 => usize::from(input.u8() % 8),
        _ => nx,
    };
    let mut reals_out: Vec<fmi2Real> = Vec::new();
    let (name, status) = unsafe {
        match sub {
            0 => ("fmi2EnterEventMode", (api.fmi2EnterEventMode)(c)),
            1 => {
                let mut info = fmu_framework::ffi::fmi2EventInfo {
                    newDiscreteStatesNeeded: -1,
                    terminateSimulation: -1,
                    nominalsOfContinuousStatesChanged: -1,
                    valuesOfContinuousStatesChanged: -1,
                    nextEventTimeDefined: -1,
                    nextEventTime: f64::NAN,
                };
                let out = if input.u8().is_multiple_of(8) {
                    ptr::null_mut()
                } else {
                    &mut info as *mut _
                };
                let status = (api.fmi2NewDiscreteStates)(c, out);
                if status == OK {
                    assert!(
                        matches!(info.nextEventTimeDefined, 0 | 1),
                        "{}",
                        info.nextEventTimeDefined
                    );
                    if info.nextEventTimeDefined == 1 {
                        assert!(info.nextEventTime.is_finite(), "nextEventTime {}", info.nextEventTime);
                    }
                }
                ("fmi2NewDiscreteStates", status)
            }
            2 => ("fmi2EnterContinuousTimeMode", (api.fmi2EnterContinuousTimeMode)(c)),
            3 => {
                let (mut enter, mut terminate) = (-1, -1);
                let null = input.u8().is_multiple_of(8);
                let out = if null { ptr::null_mut() } else { &mut enter as *mut _ };
                let status = (api.fmi2CompletedIntegratorStep)(c, i32::from(input.u8() % 3), out, &mut terminate);
                if status == OK {
                    assert_eq!((enter, terminate), (0, 0));
                }
                ("fmi2CompletedIntegratorStep", status)
            }
            4 => ("fmi2SetTime", (api.fmi2SetTime)(c, input.f64())),
            5 => {
                let n = count(input);
                let values: Vec<f64> = (0..n).map(|_| input.f64()).collect();
                let null = input.u8().is_multiple_of(8);
                let x = if null { ptr::null() } else { values.as_ptr() };
                ("fmi2SetContinuousStates", (api.fmi2SetContinuousStates)(c, x, n))
            }
            6..=9 => {
                let n = count(input);
                reals_out = vec![f64::NAN; n];
                let null = input.u8().is_multiple_of(8);
                let out = if null { ptr::null_mut() } else { reals_out.as_mut_ptr() };
                let (name, f) = match sub {
                    6 => ("fmi2GetDerivatives", api.fmi2GetDerivatives),
                    7 => ("fmi2GetEventIndicators", api.fmi2GetEventIndicators),
                    8 => ("fmi2GetContinuousStates", api.fmi2GetContinuousStates),
                    _ => (
                        "fmi2GetNominalsOfContinuousStates",
                        api.fmi2GetNominalsOfContinuousStates,
                    ),
                };
                let status = f(c, out, n);
                if null {
                    reals_out.clear();
                }
                (name, status)
            }
            _ => unreachable!("sub < 10"),
        }
    };
    after_call(slave, name, status, &reals_out, before, from);
}

/// The checks after every call: the status, the log, finite Reals from an
/// fmi2OK, and nothing changed by a refused call.
fn after_call<T: Target>(
    slave: &mut Slave<T>,
    name: &str,
    status: fmi2Status,
    reals_out: &[f64],
    before: Option<Vec<u8>>,
    from: usize,
) {
    check_status(name, status);
    slave.check_log(from, name, status);
    if status == OK {
        assert!(
            reals_out.iter().all(|x| x.is_finite()),
            "{name} said fmi2OK: {reals_out:?}"
        );
    }
    // A refused call changes no value. A step the model could not take is
    // the one exception: it is refused after the fact ("the step to t = ..."),
    // and the Error state it leaves shows the values for debugging.
    let after_the_fact = name == "fmi2DoStep"
        && slave.log.entries.borrow()[from..]
            .iter()
            .any(|e| e.3.starts_with("fmi2DoStep: the step to t = "));
    if status == ERROR
        && !after_the_fact
        && let Some(before) = before
    {
        assert_eq!(
            Some(before),
            slave.values(),
            "{name} was refused but changed the instance"
        );
    }
}

/// An FMU state to pass: one of this instance's, NULL, or a foreign pointer.
fn pick_state<T: Target>(input: &mut Reader<T>, slave: &Slave<T>) -> fmi2FMUstate {
    thread_local! {
        static FOREIGN: RefCell<[u64; 4]> = const { RefCell::new([0; 4]) };
    }
    match input.u8() % 8 {
        0 => ptr::null_mut(),
        1 => FOREIGN.with(|f| f.as_ptr().cast()),
        _ if slave.states.is_empty() => ptr::null_mut(),
        k => slave.states[usize::from(k) % slave.states.len()],
    }
}

/// One FMI 3.0 instance of [`fmi3_call_sequence`], with the FMU states it
/// handed out.
struct Slave3<T: Target> {
    c: fmu_framework::ffi::fmi3Instance,
    log: Box<crate::fmi3::Log3>,
    states: Vec<fmu_framework::ffi::fmi3FMUState>,
    serialized: Vec<u8>,
    _target: PhantomData<T>,
}

impl<T: Target> Slave3<T> {
    /// Every value, as in [`Slave::values`]; None where fmi3GetFMUState is refused.
    fn values(&self) -> Option<Vec<u8>> {
        let api = T::API3;
        let mut s: fmi2FMUstate = ptr::null_mut();
        unsafe {
            if (api.fmi3GetFMUState)(self.c, &mut s) != OK {
                return None;
            }
            let mut size = 0;
            assert_eq!((api.fmi3SerializedFMUStateSize)(self.c, s, &mut size), OK);
            let mut bytes = vec![0u8; size];
            assert_eq!((api.fmi3SerializeFMUState)(self.c, s, bytes.as_mut_ptr(), size), OK);
            assert_eq!((api.fmi3FreeFMUState)(self.c, &mut s), OK);
            bytes.remove(fmi_state_offset::<T>(&bytes));
            Some(bytes)
        }
    }

    /// Sets the values of `config` (before initialization), each accepted.
    fn configure(&self, config: &fmu_framework::Configuration) {
        for &(name, value) in config.values {
            let vr = crate::importer::vr::<T>(name);
            let status = match T::M::variables()[vr as usize].ty() {
                Type::Real => unsafe { (T::API3.fmi3SetFloat64)(self.c, &vr, 1, &value, 1) },
                Type::Integer => unsafe { (T::API3.fmi3SetInt32)(self.c, &vr, 1, &(value as i32), 1) },
            };
            assert_eq!(status, OK, "{}: {name} = {value}", config.name);
        }
    }

    fn free(mut self) {
        for mut s in self.states.drain(..).step_by(2) {
            unsafe { (T::API3.fmi3FreeFMUState)(self.c, &mut s) };
        }
        unsafe { (T::API3.fmi3FreeInstance)(self.c) };
    }
}

/// A random sequence of FMI 3.0 calls with random arguments on up to three
/// instances (Model Exchange or Co-Simulation), with the checks of
/// [`call_sequence`] after each: fmi3OK or fmi3Error (fmi3DoStep may also
/// warn or discard), an fmi3Error logged with the function's name, no panic
/// caught inside, a refused call changes no value, every Float64 handed out
/// by an fmi3OK is finite. An instance is configured before initialization
/// as the byte of its interface says ([`configuration_of`]).
pub fn fmi3_call_sequence<T: Target>(data: &[u8]) {
    use crate::fmi3::{Fmu3, Kind, Log3};
    let mut input = Reader::<T>::new(data);
    let mut slaves: Vec<Slave3<T>> = Vec::new();
    let mut calls = 0;
    while !input.is_empty() && calls < 200 {
        calls += 1;
        let op = input.u8();
        if op < 8 || slaves.is_empty() {
            if slaves.len() < 3 {
                // The byte of the interface: its upper bits pick the
                // configuration, as loggingOn's do in `call_sequence`.
                let flags = input.u8();
                let kind = if flags & 1 == 1 {
                    Kind::ModelExchange
                } else {
                    Kind::CoSimulation
                };
                let token = if input.u8().is_multiple_of(8) {
                    c"{0}".to_owned()
                } else {
                    guid::<T>()
                };
                let log = Box::new(Log3::default());
                let c = Fmu3::<T>::try_instantiate(kind, &log, &token, c"fuzz3");
                if c.is_null() {
                    assert!(
                        log.entries.borrow().iter().any(|e| e.0 == ERROR),
                        "a refused instantiation is logged"
                    );
                } else {
                    let slave = Slave3 {
                        c,
                        log,
                        states: Vec::new(),
                        serialized: Vec::new(),
                        _target: PhantomData,
                    };
                    if let Some(config) = configuration_of::<T>(flags) {
                        slave.configure(config);
                    }
                    slaves.push(slave);
                }
            }
            continue;
        }
        let index = usize::from(input.u8()) % slaves.len();
        if op < 12 {
            slaves.swap_remove(index).free();
            continue;
        }
        call3(op, &mut input, &mut slaves[index]);
    }
    for slave in slaves {
        slave.free();
    }
}

fn call3<T: Target>(op: u8, input: &mut Reader<T>, slave: &mut Slave3<T>) {
    let api = T::API3;
    let c = slave.c;
    let before = slave.values();
    let from = slave.log.entries.borrow().len();
    let nx = fmu_framework::continuous_states::<T::M>().len();
    let mut reals_out: Vec<f64> = Vec::new();
    let (name, status) = unsafe {
        match op % 20 {
            0 => (
                "fmi3SetDebugLogging",
                (api.fmi3SetDebugLogging)(c, input.bool(), 0, ptr::null()),
            ),
            1 => {
                let (start, stop_defined, stop) = (input.f64(), input.bool(), input.f64());
                let status = (api.fmi3EnterInitializationMode)(c, input.bool(), input.f64(), start, stop_defined, stop);
                ("fmi3EnterInitializationMode", status)
            }
            2 => ("fmi3ExitInitializationMode", (api.fmi3ExitInitializationMode)(c)),
            3 => ("fmi3EnterEventMode", (api.fmi3EnterEventMode)(c)),
            4 => ("fmi3Terminate", (api.fmi3Terminate)(c)),
            5 => ("fmi3Reset", (api.fmi3Reset)(c)),
            6 => {
                let a = arrays(input);
                let n_values = if input.u8().is_multiple_of(8) { a.n + 1 } else { a.n };
                reals_out = vec![f64::NAN; n_values];
                let out = if a.null_values {
                    ptr::null_mut()
                } else {
                    reals_out.as_mut_ptr()
                };
                let status = (api.fmi3GetFloat64)(c, a.vr_ptr(), a.n, out, n_values);
                if a.null_values {
                    reals_out.clear();
                }
                ("fmi3GetFloat64", status)
            }
            7 | 8 => {
                let a = arrays(input);
                let values: Vec<f64> = (0..a.n).map(|_| input.f64()).collect();
                (
                    "fmi3SetFloat64",
                    (api.fmi3SetFloat64)(c, a.vr_ptr(), a.n, a.ptr(&values), a.n),
                )
            }
            9 => {
                let a = arrays(input);
                if input.bool() {
                    let mut values = vec![0; a.n];
                    (
                        "fmi3GetInt32",
                        (api.fmi3GetInt32)(c, a.vr_ptr(), a.n, a.mut_ptr(&mut values), a.n),
                    )
                } else {
                    let values: Vec<i32> = (0..a.n).map(|_| i32::from_le_bytes(input.bytes())).collect();
                    (
                        "fmi3SetInt32",
                        (api.fmi3SetInt32)(c, a.vr_ptr(), a.n, a.ptr(&values), a.n),
                    )
                }
            }
            10 => {
                let a = arrays(input);
                match input.u8() % 4 {
                    0 => {
                        let mut v = vec![0f32; a.n];
                        (
                            "fmi3GetFloat32",
                            (api.fmi3GetFloat32)(c, a.vr_ptr(), a.n, v.as_mut_ptr(), a.n),
                        )
                    }
                    1 => {
                        let v = vec![false; a.n];
                        (
                            "fmi3SetBoolean",
                            (api.fmi3SetBoolean)(c, a.vr_ptr(), a.n, v.as_ptr(), a.n),
                        )
                    }
                    2 => {
                        let mut v = vec![0u64; a.n];
                        (
                            "fmi3GetUInt64",
                            (api.fmi3GetUInt64)(c, a.vr_ptr(), a.n, v.as_mut_ptr(), a.n),
                        )
                    }
                    _ => {
                        let mut v = vec![false; a.n];
                        ("fmi3GetClock", (api.fmi3GetClock)(c, a.vr_ptr(), a.n, v.as_mut_ptr()))
                    }
                }
            }
            11 => match input.u8() % 5 {
                0 => {
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    let status = (api.fmi3GetFMUState)(c, &mut s);
                    if status == OK {
                        slave.states.push(s);
                    }
                    ("fmi3GetFMUState", status)
                }
                1 => {
                    let s = match input.u8() % 4 {
                        0 => ptr::null_mut(),
                        _ if slave.states.is_empty() => ptr::null_mut(),
                        k => slave.states[usize::from(k) % slave.states.len()],
                    };
                    ("fmi3SetFMUState", (api.fmi3SetFMUState)(c, s))
                }
                2 if !slave.states.is_empty() => {
                    let i = usize::from(input.u8()) % slave.states.len();
                    let status = (api.fmi3FreeFMUState)(c, &mut slave.states[i]);
                    if status == OK {
                        slave.states.swap_remove(i);
                    }
                    ("fmi3FreeFMUState", status)
                }
                3 if !slave.states.is_empty() => {
                    let s = slave.states[usize::from(input.u8()) % slave.states.len()];
                    let mut size = 0;
                    let status = (api.fmi3SerializedFMUStateSize)(c, s, &mut size);
                    if status == OK {
                        let mut bytes = vec![0u8; size];
                        let status = (api.fmi3SerializeFMUState)(c, s, bytes.as_mut_ptr(), size);
                        slave.serialized = bytes;
                        ("fmi3SerializeFMUState", status)
                    } else {
                        ("fmi3SerializedFMUStateSize", status)
                    }
                }
                _ => {
                    let mut bytes = slave.serialized.clone();
                    if !bytes.is_empty() && input.bool() {
                        let at = input.u16() as usize % bytes.len();
                        bytes[at] ^= input.u8();
                    }
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    let status = (api.fmi3DeserializeFMUState)(c, bytes.as_ptr(), bytes.len(), &mut s);
                    if status == OK {
                        slave.states.push(s);
                    }
                    ("fmi3DeserializeFMUState", status)
                }
            },
            12 => {
                let unknowns = arrays(input);
                let knowns = arrays(input);
                let seed: Vec<f64> = (0..knowns.n).map(|_| input.f64()).collect();
                let adjoint = input.bool();
                let (n_seed, n_out) = if adjoint {
                    (unknowns.n, knowns.n)
                } else {
                    (knowns.n, unknowns.n)
                };
                let seed: Vec<f64> = seed.into_iter().chain(std::iter::repeat(1.0)).take(n_seed).collect();
                reals_out = vec![f64::NAN; n_out];
                let f = if adjoint {
                    api.fmi3GetAdjointDerivative
                } else {
                    api.fmi3GetDirectionalDerivative
                };
                let status = f(
                    c,
                    unknowns.vr_ptr(),
                    unknowns.n,
                    knowns.vr_ptr(),
                    knowns.n,
                    seed.as_ptr(),
                    n_seed,
                    reals_out.as_mut_ptr(),
                    n_out,
                );
                let name = if adjoint {
                    "fmi3GetAdjointDerivative"
                } else {
                    "fmi3GetDirectionalDerivative"
                };
                (name, status)
            }
            13 => {
                let (mut a, mut b, mut d, mut e, mut f, mut t) = (false, false, false, false, false, f64::NAN);
                let status = (api.fmi3UpdateDiscreteStates)(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t);
                if status == OK && f {
                    assert!(t.is_finite(), "nextEventTime {t}");
                }
                ("fmi3UpdateDiscreteStates", status)
            }
            14 => match input.u8() % 3 {
                0 => ("fmi3EnterContinuousTimeMode", (api.fmi3EnterContinuousTimeMode)(c)),
                1 => ("fmi3EnterStepMode", (api.fmi3EnterStepMode)(c)),
                _ => ("fmi3EvaluateDiscreteStates", (api.fmi3EvaluateDiscreteStates)(c)),
            },
            15 => ("fmi3SetTime", (api.fmi3SetTime)(c, input.f64())),
            16 => {
                let n = if input.u8().is_multiple_of(8) {
                    usize::from(input.u8() % 8)
                } else {
                    nx
                };
                let x: Vec<f64> = (0..n).map(|_| input.f64()).collect();
                (
                    "fmi3SetContinuousStates",
                    (api.fmi3SetContinuousStates)(c, x.as_ptr(), n),
                )
            }
            17 => {
                let n = if input.u8().is_multiple_of(8) {
                    usize::from(input.u8() % 8)
                } else {
                    nx
                };
                reals_out = vec![f64::NAN; n];
                let (name, f) = match input.u8() % 4 {
                    0 => (
                        "fmi3GetContinuousStateDerivatives",
                        api.fmi3GetContinuousStateDerivatives,
                    ),
                    1 => ("fmi3GetContinuousStates", api.fmi3GetContinuousStates),
                    2 => (
                        "fmi3GetNominalsOfContinuousStates",
                        api.fmi3GetNominalsOfContinuousStates,
                    ),
                    _ => ("fmi3GetEventIndicators", api.fmi3GetEventIndicators),
                };
                (name, f(c, reals_out.as_mut_ptr(), n))
            }
            18 => {
                let (mut event, mut stop, mut early, mut last) = (false, false, false, f64::NAN);
                let mut t = f64::NAN;
                let time = fmu_framework::xml3::time_value_reference::<T::M>();
                let from_time = if input.bool() && (api.fmi3GetFloat64)(c, &time, 1, &mut t, 1) == OK {
                    t
                } else {
                    input.f64()
                };
                let h = input.f64();
                let status = (api.fmi3DoStep)(
                    c,
                    from_time,
                    h,
                    input.bool(),
                    &mut event,
                    &mut stop,
                    &mut early,
                    &mut last,
                );
                if status == OK {
                    assert!(last.is_finite());
                }
                ("fmi3DoStep", status)
            }
            _ => match input.u8() % 4 {
                0 => {
                    let a = arrays(input);
                    let orders: Vec<i32> = (0..a.n).map(|_| i32::from(input.u8() as i8)).collect();
                    reals_out = vec![f64::NAN; a.n];
                    let status = (api.fmi3GetOutputDerivatives)(
                        c,
                        a.vr_ptr(),
                        a.n,
                        orders.as_ptr(),
                        reals_out.as_mut_ptr(),
                        a.n,
                    );
                    ("fmi3GetOutputDerivatives", status)
                }
                1 => {
                    let (mut enter, mut stop) = (false, false);
                    (
                        "fmi3CompletedIntegratorStep",
                        (api.fmi3CompletedIntegratorStep)(c, true, &mut enter, &mut stop),
                    )
                }
                2 => ("fmi3EnterConfigurationMode", (api.fmi3EnterConfigurationMode)(c)),
                _ => {
                    let mut n = 0;
                    let vr = input.vr();
                    (
                        "fmi3GetNumberOfVariableDependencies",
                        (api.fmi3GetNumberOfVariableDependencies)(c, vr, &mut n),
                    )
                }
            },
        }
    };
    let step_outcome = name == "fmi3DoStep" && (status == WARNING || status == DISCARD);
    assert!(
        status == OK || status == ERROR || step_outcome,
        "{name} returned {status}"
    );
    let entries = slave.log.entries.borrow();
    let new = &entries[from.min(entries.len())..];
    for (s, _, message) in new {
        assert!(
            !message.contains("internal error"),
            "{name}: a panic was caught inside the FMU: {message}"
        );
        assert!(*s != ERROR || !message.is_empty());
    }
    if status == ERROR {
        assert!(
            new.iter().any(|(s, _, m)| *s == ERROR && m.starts_with(name)),
            "{name} returned fmi3Error without a message naming it: {new:?}"
        );
    }
    drop(entries);
    if status == OK {
        assert!(
            reals_out.iter().all(|x| x.is_finite()),
            "{name} said fmi3OK: {reals_out:?}"
        );
    }
    let after_the_fact = name == "fmi3DoStep"
        && slave.log.entries.borrow()[from..]
            .iter()
            .any(|e| e.2.starts_with("fmi3DoStep: the step to t = "));
    if status == ERROR
        && !after_the_fact
        && let Some(before) = before
    {
        assert_eq!(
            Some(before),
            slave.values(),
            "{name} was refused but changed the instance"
        );
    }
}
