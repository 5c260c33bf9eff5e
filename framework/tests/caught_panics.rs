//! A panic inside a model is caught at the C boundary and reaches the
//! importer only through the logger: fmi2Error with "internal error" and the
//! panic's message, and not one byte on the importer's stderr (std's default
//! hook would print the message and, with RUST_BACKTRACE, a backtrace). The
//! check runs in a child process, whose stderr the parent reads.

use fmu_framework::ffi::{fmi2CallbackFunctions, fmi2ComponentEnvironment, fmi2Status, fmi2String};
use fmu_framework::variables::Validity::Finite;
use fmu_framework::variables::Variability::Continuous;
use fmu_framework::{DefaultExperiment, Model, ModelInfo, Row, Step, Variable, field};
use serde::{Deserialize, Serialize};
use std::ffi::{CStr, CString, c_void};
use std::sync::Mutex;

/// Steps by panicking once `x` is set to 1.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Panicky {
    x: f64,
    time: f64,
}

static VARIABLES: [Row<Panicky>; 2] = [
    Variable::input(
        "x",
        Continuous,
        "1",
        0.0,
        Finite,
        field!(x),
        (),
        "1 makes the next step panic",
    ),
    Variable::output("time", Continuous, "s", |p| p.time, (), &[], "Time"),
];

impl Model for Panicky {
    type Tag = ();
    const INFO: ModelInfo = ModelInfo {
        model_name: "Panicky",
        model_identifier: "Panicky",
        description: "Panics in fmi2DoStep",
        author: "test",
        version: "0",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: 1e-6,
            step_size: 0.1,
        },
        documentation: "",
        variable_step_size: true,
    };
    fn variables() -> &'static [Row<Self>] {
        &VARIABLES
    }
    fn new() -> Self {
        Self { x: 0.0, time: 0.0 }
    }
    fn start(&mut self, start_time: f64) {
        self.time = start_time;
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn do_step(&mut self, time: f64, step: f64) -> Step {
        assert!(self.x != 1.0, "boom at t = {time}");
        self.time = time + step;
        Step::Ok
    }
    fn check_state(&self) -> Result<(), String> {
        Ok(())
    }
}

fmu_framework::export_fmi2!(Panicky);

static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn record(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    MESSAGES.lock().unwrap().push(text);
}

/// In the child: a step that panics, through the exported C functions.
fn provoke() {
    type Exact =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    // SAFETY: the FMU calls the logger with exactly one variadic argument, a string.
    let logger = unsafe { std::mem::transmute::<Exact, unsafe extern "C" fn(_, _, _, _, _, ...)>(record) };
    let functions = fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    };
    let api = fmi2::API;
    let guid = CString::new(fmu_framework::xml::guid::<Panicky>().unwrap().as_str()).unwrap();
    unsafe {
        let c = (api.fmi2Instantiate)(c"p".as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &functions, 0, 0);
        assert!(!c.is_null());
        assert_eq!((api.fmi2EnterInitializationMode)(c), 0);
        assert_eq!((api.fmi2ExitInitializationMode)(c), 0);
        assert_eq!((api.fmi2SetReal)(c, &0, 1, &1.0), 0);
        assert_eq!((api.fmi2DoStep)(c, 0.0, 0.1, 1), 3, "a caught panic is fmi2Error");
        (api.fmi2FreeInstance)(c);
    }
    let messages = MESSAGES.lock().unwrap();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("fmi2DoStep: internal error: boom at t = 0")),
        "{messages:?}"
    );
}

#[test]
fn a_caught_panic_is_logged_and_prints_nothing() {
    if std::env::var_os("CAUGHT_PANICS_CHILD").is_some() {
        provoke();
        return;
    }
    // Under an emulator without binfmt_misc (build/cross/qemu.sh, cargo's
    // runner of the aarch64 tests), the child starts through the runner too.
    let exe = std::env::current_exe().unwrap();
    let mut command = match std::env::var_os("FMU_TEST_RUNNER") {
        Some(runner) => {
            let mut command = std::process::Command::new(runner);
            command.arg(&exe);
            command
        }
        None => std::process::Command::new(&exe),
    };
    let child = command
        .args([
            "--exact",
            "a_caught_panic_is_logged_and_prints_nothing",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("CAUGHT_PANICS_CHILD", "1")
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the test binary runs");
    let stderr = String::from_utf8_lossy(&child.stderr);
    let stdout = String::from_utf8_lossy(&child.stdout);
    assert!(child.status.success(), "child failed:\n{stdout}\n{stderr}");
    assert!(stdout.contains("1 passed"), "{stdout}");
    // libtest writes its report to stdout; stderr is the FMU's alone.
    assert!(stderr.is_empty(), "the caught panic printed on stderr:\n{stderr}");
    assert!(
        !stdout.contains("boom"),
        "the caught panic printed on stdout:\n{stdout}"
    );
}
