//! Benchmark of the FMU through its C API, as an importer sees it:
//!
//! ```text
//! cargo fmu && cargo run --release --example bench_dostep [-- path/to/library.so]
//! ```
//!
//! Loads the packaged binary with dlopen: binaries/linux64/BallScrewEHSA.so
//! extracted (by `unzip`) from target/fmu/BallScrewEHSA.fmu, else
//! target/release/libballscrew_ehsa.so (the file `cargo fmu` packages), or
//! the library given as the argument. Then times, best and median of several
//! repetitions: fmi2DoStep at 1 ms steps, a whole 20-s simulation,
//! fmi2GetFMUstate + fmi2SetFMUstate, serialization + deserialization of a
//! state, fmi2Instantiate + fmi2FreeInstance, and one Model Exchange
//! right-hand side (fmi2SetTime + fmi2SetContinuousStates + fmi2GetDerivatives).
//!
//! Then, without an argument, the same way the vehicle FMUs (each packaged
//! binary from target/fmu/<Model>.fmu, else target/release): fmi2DoStep at
//! 1 ms of FullCarRide (on its default one-sided bump and on an ISO 8608
//! road of 500 cosines per track) and its Model Exchange right-hand side
//! (14 states), of SkyhookController and of BallScrewStrut (inputs held).
//! Measured, not asserted.
//!
//! With `-- --extensions`: whole 20-s runs with the opt-in extensions on, each
//! case against the model with them off, the two run in turn, on fresh copies
//! of the library (a file's placement moves its time).

use fmu_framework::Model;
use libc::{c_char, c_int, c_uint, c_void, size_t};
use std::ffi::{CStr, CString};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

#[path = "../benches/floor.rs"]
mod floor;

type Component = *mut c_void;
type FmuState = *mut c_void;
type Status = c_int;
const OK: Status = 0;
const MODEL_EXCHANGE: c_int = 0;
const CO_SIMULATION: c_int = 1;

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Default)]
struct EventInfo {
    new_discrete_states_needed: c_int,
    terminate_simulation: c_int,
    nominals_changed: c_int,
    values_changed: c_int,
    next_event_time_defined: c_int,
    next_event_time: f64,
}
const FALSE: c_int = 0;
const TRUE: c_int = 1;

/// `fmi2CallbackFunctions`. The logger is variadic, which stable Rust cannot
/// define; it is left NULL (the FMU accepts that), so a failure shows as a
/// status only.
#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate_memory: Option<unsafe extern "C" fn(size_t, size_t) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

/// The functions benchmarked, from dlsym.
struct Api {
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    free_instance: unsafe extern "C" fn(Component),
    setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    enter_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    exit_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    reset: unsafe extern "C" fn(Component) -> Status,
    get_real: unsafe extern "C" fn(Component, *const c_uint, size_t, *mut f64) -> Status,
    set_real: unsafe extern "C" fn(Component, *const c_uint, size_t, *const f64) -> Status,
    set_integer: unsafe extern "C" fn(Component, *const c_uint, size_t, *const c_int) -> Status,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
    get_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    set_fmu_state: unsafe extern "C" fn(Component, FmuState) -> Status,
    free_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    serialized_size: unsafe extern "C" fn(Component, FmuState, *mut size_t) -> Status,
    serialize: unsafe extern "C" fn(Component, FmuState, *mut c_char, size_t) -> Status,
    deserialize: unsafe extern "C" fn(Component, *const c_char, size_t, *mut FmuState) -> Status,
    new_discrete_states: unsafe extern "C" fn(Component, *mut EventInfo) -> Status,
    enter_continuous_time_mode: unsafe extern "C" fn(Component) -> Status,
    set_time: unsafe extern "C" fn(Component, f64) -> Status,
    set_continuous_states: unsafe extern "C" fn(Component, *const f64, size_t) -> Status,
    get_continuous_states: unsafe extern "C" fn(Component, *mut f64, size_t) -> Status,
    get_derivatives: unsafe extern "C" fn(Component, *mut f64, size_t) -> Status,
}

/// `dlsym(handle, name)` as a function pointer of type `F`.
///
/// # Safety
/// `F` must be the C type of the symbol.
unsafe fn symbol<F: Copy>(handle: *mut c_void, name: &str) -> F {
    assert_eq!(size_of::<F>(), size_of::<*mut c_void>());
    let c_name = CString::new(name).expect("symbol name");
    let address = unsafe { libc::dlsym(handle, c_name.as_ptr()) };
    assert!(!address.is_null(), "the library does not export {name}");
    // SAFETY: a non-NULL function address, of type F by the caller's promise.
    unsafe { std::mem::transmute_copy::<*mut c_void, F>(&address) }
}

fn dlerror() -> String {
    // SAFETY: dlerror returns NULL or a C string valid until the next dl call.
    let message = unsafe { libc::dlerror() };
    if message.is_null() {
        "unknown error".into()
    } else {
        unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()
    }
}

impl Api {
    fn load(path: &Path) -> Api {
        let c_path = CString::new(path.as_os_str().as_encoded_bytes()).expect("library path");
        // SAFETY: loads a shared library; its initializers are Rust's (none).
        let handle = unsafe { libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!handle.is_null(), "dlopen({}): {}", path.display(), dlerror());
        // SAFETY: each type is the standard's signature of the symbol.
        unsafe {
            Api {
                instantiate: symbol(handle, "fmi2Instantiate"),
                free_instance: symbol(handle, "fmi2FreeInstance"),
                setup_experiment: symbol(handle, "fmi2SetupExperiment"),
                enter_initialization_mode: symbol(handle, "fmi2EnterInitializationMode"),
                exit_initialization_mode: symbol(handle, "fmi2ExitInitializationMode"),
                reset: symbol(handle, "fmi2Reset"),
                get_real: symbol(handle, "fmi2GetReal"),
                set_real: symbol(handle, "fmi2SetReal"),
                set_integer: symbol(handle, "fmi2SetInteger"),
                do_step: symbol(handle, "fmi2DoStep"),
                get_fmu_state: symbol(handle, "fmi2GetFMUstate"),
                set_fmu_state: symbol(handle, "fmi2SetFMUstate"),
                free_fmu_state: symbol(handle, "fmi2FreeFMUstate"),
                serialized_size: symbol(handle, "fmi2SerializedFMUstateSize"),
                serialize: symbol(handle, "fmi2SerializeFMUstate"),
                deserialize: symbol(handle, "fmi2DeSerializeFMUstate"),
                new_discrete_states: symbol(handle, "fmi2NewDiscreteStates"),
                enter_continuous_time_mode: symbol(handle, "fmi2EnterContinuousTimeMode"),
                set_time: symbol(handle, "fmi2SetTime"),
                set_continuous_states: symbol(handle, "fmi2SetContinuousStates"),
                get_continuous_states: symbol(handle, "fmi2GetContinuousStates"),
                get_derivatives: symbol(handle, "fmi2GetDerivatives"),
            }
        }
    }
}

fn check(status: Status, call: &str) {
    assert_eq!(status, OK, "{call} returned status {status}");
}

const STEP: f64 = 1e-3;
const STEPS: usize = 20_000;

/// An FMU instance; the calls check their status.
struct Fmu<'a> {
    api: &'a Api,
    c: Component,
}

impl<'a> Fmu<'a> {
    fn new(api: &'a Api, guid: &CString, callbacks: &Callbacks) -> Self {
        Self::of_type(api, guid, callbacks, CO_SIMULATION)
    }

    fn of_type(api: &'a Api, guid: &CString, callbacks: &Callbacks, fmu_type: c_int) -> Self {
        let c = unsafe {
            (api.instantiate)(
                c"bench".as_ptr(),
                fmu_type,
                guid.as_ptr(),
                c"file:///tmp/BallScrewEHSA/resources".as_ptr(),
                callbacks,
                FALSE,
                FALSE,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate returned NULL");
        Fmu { api, c }
    }

    fn initialize(&self) {
        unsafe {
            check(
                (self.api.setup_experiment)(self.c, FALSE, 0.0, 0.0, FALSE, 0.0),
                "fmi2SetupExperiment",
            );
            check(
                (self.api.enter_initialization_mode)(self.c),
                "fmi2EnterInitializationMode",
            );
            check(
                (self.api.exit_initialization_mode)(self.c),
                "fmi2ExitInitializationMode",
            );
        }
    }

    fn run(&self, from: usize, to: usize) {
        let do_step = self.api.do_step;
        for i in from..to {
            let status = unsafe { do_step(self.c, i as f64 * STEP, STEP, TRUE) };
            if status != OK {
                check(status, "fmi2DoStep");
            }
        }
    }

    fn get_real(&self, vr: u32) -> f64 {
        let mut value = f64::NAN;
        check(
            unsafe { (self.api.get_real)(self.c, &vr, 1, &mut value) },
            "fmi2GetReal",
        );
        value
    }
}

impl Fmu<'_> {
    fn set_real(&self, vr: u32, value: f64) {
        check(unsafe { (self.api.set_real)(self.c, &vr, 1, &value) }, "fmi2SetReal");
    }

    fn set_integer(&self, vr: u32, value: c_int) {
        check(
            unsafe { (self.api.set_integer)(self.c, &vr, 1, &value) },
            "fmi2SetInteger",
        );
    }

    /// `initialize` with parameters and inputs set after instantiation.
    fn initialize_with(&self, description: &Description, reals: &[(&str, f64)], integers: &[(&str, c_int)]) {
        for &(name, value) in reals {
            self.set_real(description.vr(name), value);
        }
        for &(name, value) in integers {
            self.set_integer(description.vr(name), value);
        }
        self.initialize();
    }
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        unsafe { (self.api.free_instance)(self.c) }
    }
}

/// Times `batch` (which does `per_batch` operations) `repetitions` times;
/// returns the best and the median time per operation in ns.
fn time_per_op(repetitions: usize, per_batch: usize, mut batch: impl FnMut()) -> (f64, f64) {
    batch(); // warm-up
    let mut ns: Vec<f64> = (0..repetitions)
        .map(|_| {
            let start = Instant::now();
            batch();
            start.elapsed().as_secs_f64() * 1e9 / per_batch as f64
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    (ns[0], ns[ns.len() / 2])
}

/// The library given on the command line: the first argument that is not a
/// flag (`--extensions` may come before or after it).
fn given_library() -> Option<std::ffi::OsString> {
    std::env::args_os()
        .skip(1)
        .find(|a| !a.to_string_lossy().starts_with("--"))
}

/// The library to load, where it came from, and the folder to remove once
/// it is loaded.
fn library() -> (PathBuf, String, Option<PathBuf>) {
    if let Some(path) = given_library() {
        return (PathBuf::from(path), "given as the argument".into(), None);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let fmu = target.join("fmu/BallScrewEHSA.fmu");
    let member = "binaries/linux64/BallScrewEHSA.so";
    let dir = std::env::temp_dir().join(format!("bench_dostep-{}", std::process::id()));
    if fmu.is_file() {
        let unzipped = Command::new("unzip")
            .arg("-qo")
            .arg(&fmu)
            .arg(member)
            .arg("-d")
            .arg(&dir)
            .status();
        if matches!(unzipped, Ok(s) if s.success()) && dir.join(member).is_file() {
            let origin = format!("{member} extracted from {}", fmu.display());
            return (dir.join(member), origin, Some(dir));
        }
        eprintln!("cannot extract {member} from {} with unzip", fmu.display());
    }
    let built = target.join("release/libballscrew_ehsa.so");
    assert!(
        built.is_file(),
        "neither {} nor {} exists; run `cargo fmu` first",
        fmu.display(),
        built.display()
    );
    (built, "the release build packaged by `cargo fmu`".into(), None)
}

/// The packaged binary of `identifier` (extracted from target/fmu by
/// `unzip` into `dir`), else the release build `lib<crate>.so`.
fn packaged(identifier: &str, crate_name: &str, dir: &Path) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let fmu = target.join(format!("fmu/{identifier}.fmu"));
    let member = format!("binaries/linux64/{identifier}.so");
    let unzipped = Command::new("unzip")
        .arg("-qo")
        .arg(&fmu)
        .arg(&member)
        .arg("-d")
        .arg(dir)
        .status();
    if matches!(unzipped, Ok(s) if s.success()) && dir.join(&member).is_file() {
        return dir.join(member);
    }
    let built = target.join(format!("release/lib{crate_name}.so"));
    assert!(
        built.is_file(),
        "neither {} nor {} exists; run `cargo fmu` first",
        fmu.display(),
        built.display()
    );
    built
}

/// A committed model description: its GUID and value references by name.
struct Description {
    xml: String,
    guid: CString,
}

impl Description {
    fn of(relative: &str) -> Self {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
        let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let guid = CString::new(attribute(&xml, " guid=\"")).expect("GUID");
        Description { xml, guid }
    }

    fn vr(&self, name: &str) -> u32 {
        let key = format!("name=\"{name}\"");
        let at = self.xml.find(&key).unwrap_or_else(|| panic!("no variable {name}"));
        attribute(&self.xml[at..], "valueReference=\"")
            .parse()
            .expect("valueReference")
    }
}

/// The text between `key` (ending in a quote) and the next quote.
fn attribute(text: &str, key: &str) -> String {
    let start = text.find(key).unwrap_or_else(|| panic!("no {key}")) + key.len();
    text[start..start + text[start..].find('"').expect("closing quote")].to_owned()
}

/// Batches of the vehicle rows: the full car's exact step costs microseconds,
/// not tens of nanoseconds, so fewer and shorter batches than above.
const VEHICLE_REPETITIONS: usize = 9;
const VEHICLE_BATCH: usize = 2_000;

/// fmi2DoStep at 1 ms in a long run, best and median ns per step.
fn time_steps(fmu: &Fmu) -> (f64, f64) {
    let mut done = 0;
    time_per_op(VEHICLE_REPETITIONS, VEHICLE_BATCH, || {
        fmu.run(done, done + VEHICLE_BATCH);
        done += VEHICLE_BATCH;
    })
}

/// One Model Exchange right-hand side of an initialized ME instance with
/// `N` states, as an integrator evaluates it (forward Euler keeps them
/// moving), in `repetitions` batches of `batch`.
fn time_rhs<const N: usize>(api: &Api, me: &Fmu, repetitions: usize, batch: usize) -> (f64, f64) {
    let mut info = EventInfo::default();
    unsafe {
        check((api.new_discrete_states)(me.c, &mut info), "fmi2NewDiscreteStates");
        check((api.enter_continuous_time_mode)(me.c), "fmi2EnterContinuousTimeMode");
    }
    let (mut x, mut dx, mut t) = ([0.0; N], [0.0; N], 0.0);
    check(
        unsafe { (api.get_continuous_states)(me.c, x.as_mut_ptr(), N) },
        "fmi2GetContinuousStates",
    );
    let timing = time_per_op(repetitions, batch, || {
        for _ in 0..batch {
            unsafe {
                check((api.set_time)(me.c, t), "fmi2SetTime");
                check(
                    (api.set_continuous_states)(me.c, x.as_ptr(), N),
                    "fmi2SetContinuousStates",
                );
                check((api.get_derivatives)(me.c, dx.as_mut_ptr(), N), "fmi2GetDerivatives");
            }
            for (x, d) in x.iter_mut().zip(&dx) {
                *x += 1e-5 * d;
            }
            t += 1e-5;
        }
    });
    black_box(x);
    timing
}

/// The vehicle FMUs' rows: FullCarRide, SkyhookController, BallScrewStrut.
fn vehicle_rows(callbacks: &Callbacks) -> Vec<(String, f64, f64)> {
    let dir = std::env::temp_dir().join(format!("bench_dostep-vehicle-{}", std::process::id()));
    let load = |identifier: &str, crate_name: &str| {
        let path = packaged(identifier, crate_name, &dir);
        println!("library: {}", path.display());
        Api::load(&path)
    };
    let mut rows = Vec::new();

    let car = load("FullCarRide", "full_car_ride");
    let car_md = Description::of("models/full_car_ride/modelDescription/modelDescription.xml");
    // Strut forces held (as a master holds its inputs), all four different.
    let forces = [
        ("F_strut_fl", 300.0),
        ("F_strut_fr", -200.0),
        ("F_strut_rl", 100.0),
        ("F_strut_rr", 50.0),
    ];
    // ISO 8608 class C, coherent tracks, 50 km/h: the SSP's iso_c_50 case.
    let iso = [("road", 3), ("road_class", 2), ("tracks", 1)];
    for (road, integers) in [("one-sided bump", &[][..]), ("ISO 8608, 500 cosines/track", &iso[..])] {
        let fmu = Fmu::new(&car, &car_md.guid, callbacks);
        fmu.initialize_with(&car_md, &forces, integers);
        let (best, median) = time_steps(&fmu);
        rows.push((format!("FullCarRide fmi2DoStep, 1 ms, {road}"), best, median));
        let me = Fmu::of_type(&car, &car_md.guid, callbacks, MODEL_EXCHANGE);
        me.initialize_with(&car_md, &forces, integers);
        let (best, median) = time_rhs::<14>(&car, &me, VEHICLE_REPETITIONS, VEHICLE_BATCH);
        rows.push((format!("FullCarRide ME right-hand side, {road}"), best, median));
    }

    let skyhook = load("SkyhookController", "skyhook_controller");
    let skyhook_md = Description::of("models/skyhook_controller/modelDescription/modelDescription.xml");
    let fmu = Fmu::new(&skyhook, &skyhook_md.guid, callbacks);
    fmu.initialize_with(&skyhook_md, &[("v_body", 0.2), ("v_stroke", 0.3)], &[]);
    let (best, median) = time_steps(&fmu);
    rows.push(("SkyhookController fmi2DoStep, 1 ms".to_owned(), best, median));

    let strut = load("BallScrewStrut", "ballscrew_strut");
    let strut_md = Description::of("models/ballscrew_strut/modelDescription/modelDescription.xml");
    let fmu = Fmu::new(&strut, &strut_md.guid, callbacks);
    let motion = [
        ("x_top", 0.01),
        ("v_top", 0.1),
        ("a_top", 1.0),
        ("x_bottom", -0.01),
        ("v_bottom", -0.2),
        ("a_bottom", 3.0),
    ];
    fmu.initialize_with(&strut_md, &motion, &[]);
    let (best, median) = time_steps(&fmu);
    rows.push(("BallScrewStrut fmi2DoStep, 1 ms".to_owned(), best, median));
    drop(fmu);
    // Loaded: the mappings outlive the files.
    let _ = std::fs::remove_dir_all(&dir);
    rows
}

/// BallScrewEHSA's library (see [`library`]), loaded and said which.
fn load_library() -> Api {
    let (path, origin, extracted) = library();
    let api = Api::load(&path);
    if let Some(dir) = extracted {
        // Loaded: the mapping outlives the file.
        let _ = std::fs::remove_dir_all(dir);
    }
    println!("library: {} ({origin})", path.display());
    api
}

/// calloc and free, no logger: nothing is printed while timing.
fn callbacks() -> Callbacks {
    Callbacks {
        logger: std::ptr::null(),
        allocate_memory: Some(libc::calloc),
        free_memory: Some(libc::free),
        step_finished: std::ptr::null(),
        component_environment: std::ptr::null_mut(),
    }
}

/// The GUID and the value reference of P_avg from the committed model description.
fn guid_and_p_avg() -> (CString, u32) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml");
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let after = |text: &str, key: &str| -> String {
        let start = text
            .find(key)
            .unwrap_or_else(|| panic!("no {key} in {}", path.display()))
            + key.len();
        text[start..start + text[start..].find('"').expect("closing quote")].to_owned()
    };
    let guid = after(&xml, " guid=\"");
    let p_avg = &xml[xml.find("name=\"P_avg\"").expect("P_avg variable")..];
    let vr = after(p_avg, "valueReference=\"").parse().expect("valueReference");
    (CString::new(guid).expect("GUID"), vr)
}

/// The extension cases timed as whole 20-s runs: those of
/// physics/examples/bench_extended.rs but its stepper-only reference ("extended,
/// all off") and the two the conformance configurations below stand in for
/// (the coil behind the bridge, every extension with the power flow);
/// `load_type` and `efficiency_model` set as Integers, as the table declares
/// them.
const EXTENSION_CASES: [(&str, &[(&str, f64)]); 11] = [
    ("viscous c_v = 50", &[("c_v", 50.0)]),
    ("friction 300/400 N", &[("F_c", 300.0), ("F_s", 400.0)]),
    (
        "stops +-50 mm",
        &[("stroke_max", 0.05), ("k_stop", 1e6), ("c_stop", 500.0)],
    ),
    ("12 V battery", &[("load_type", 2.0)]),
    ("coil 0.01 H, battery", &[("L_coil", 0.01), ("load_type", 2.0)]),
    (
        "study: stops, battery",
        &[
            ("stroke_max", 0.05),
            ("k_stop", 1e6),
            ("c_stop", 2000.0),
            ("load_type", 2.0),
        ],
    ),
    ("all, +-50 mm stroke", &ALL_50),
    (
        "all together",
        &[
            ("F_c", 300.0),
            ("F_s", 400.0),
            ("c_v", 50.0),
            ("stroke_max", 0.0015),
            ("k_stop", 1e6),
            ("c_stop", 500.0),
            ("load_type", 2.0),
            ("L_coil", 0.01),
        ],
    ),
    ("power flow", &[("efficiency_model", 1.0)]),
    ("power flow, battery", &[("efficiency_model", 1.0), ("load_type", 2.0)]),
    (
        "all with power flow, +-50 mm",
        &with_first(("efficiency_model", 1.0), ALL_50),
    ),
];

/// Every extension but the power flow, with the study's stops.
const ALL_50: [(&str, f64); 8] = [
    ("F_c", 300.0),
    ("F_s", 400.0),
    ("c_v", 50.0),
    ("stroke_max", 0.05),
    ("k_stop", 1e6),
    ("c_stop", 2000.0),
    ("load_type", 2.0),
    ("L_coil", 0.01),
];

/// `settings` with `first` set before them.
const fn with_first(first: (&'static str, f64), settings: [(&'static str, f64); 8]) -> [(&'static str, f64); 9] {
    let mut out = [first; 9];
    let mut i = 0;
    while i < settings.len() {
        out[i + 1] = settings[i];
        i += 1;
    }
    out
}

fn main() {
    if std::env::args().any(|a| a == "--extensions") {
        return extensions();
    }
    let api = load_library();
    // The vehicle FMUs too, unless a library was given.
    let with_vehicle = given_library().is_none();
    let (guid, p_avg_vr) = guid_and_p_avg();
    let callbacks = callbacks();

    // A whole run: instantiate, set up, initialize, 20000 steps, P_avg, free.
    let mut p_avg = f64::NAN;
    let (run_best, run_median) = time_per_op(15, 1, || {
        let fmu = Fmu::new(&api, &guid, &callbacks);
        fmu.initialize();
        fmu.run(0, STEPS);
        p_avg = fmu.get_real(p_avg_vr);
    });
    println!("headline case: P_avg = {p_avg:.4} W after 20 s at 1 ms (expected 1239.6)");

    // fmi2DoStep alone, in a long run: batches of 20000 steps continuing one
    // another (the discretisation for 1 ms built once, as in any run).
    let fmu = Fmu::new(&api, &guid, &callbacks);
    fmu.initialize();
    let mut done = 0;
    let (step_best, step_median) = time_per_op(25, STEPS, || {
        fmu.run(done, done + STEPS);
        done += STEPS;
    });
    check(unsafe { (api.reset)(fmu.c) }, "fmi2Reset");

    // The floor, with a rotation-like Phi so that the state stays bounded.
    let (phi, gram) = black_box(floor::matrices());
    let (mut x, mut energy) = ([1e-2, 0.0, 0.0, 1.0], 0.0);
    let (floor_best, floor_median) = time_per_op(25, STEPS, || {
        for _ in 0..STEPS {
            floor::bare_update(&phi, &gram, black_box(&mut x), &mut energy);
        }
    });
    black_box((x, energy));

    // FMU states, taken at 10 s.
    check(unsafe { (api.reset)(fmu.c) }, "fmi2Reset");
    fmu.initialize();
    fmu.run(0, STEPS / 2);
    let mut state: FmuState = std::ptr::null_mut();
    check(unsafe { (api.get_fmu_state)(fmu.c, &mut state) }, "fmi2GetFMUstate");
    const STATES: usize = 20_000;
    let (state_best, state_median) = time_per_op(15, STATES, || {
        for _ in 0..STATES {
            unsafe {
                check((api.get_fmu_state)(fmu.c, &mut state), "fmi2GetFMUstate");
                check((api.set_fmu_state)(fmu.c, black_box(state)), "fmi2SetFMUstate");
            }
        }
    });

    let mut size: size_t = 0;
    check(
        unsafe { (api.serialized_size)(fmu.c, state, &mut size) },
        "fmi2SerializedFMUstateSize",
    );
    let mut bytes = vec![0 as c_char; size];
    let mut copy: FmuState = std::ptr::null_mut();
    const SERIALIZATIONS: usize = 5_000;
    let (serial_best, serial_median) = time_per_op(15, SERIALIZATIONS, || {
        for _ in 0..SERIALIZATIONS {
            unsafe {
                let mut n: size_t = 0;
                check(
                    (api.serialized_size)(fmu.c, state, &mut n),
                    "fmi2SerializedFMUstateSize",
                );
                check(
                    (api.serialize)(fmu.c, state, bytes.as_mut_ptr(), n),
                    "fmi2SerializeFMUstate",
                );
                check(
                    (api.deserialize)(fmu.c, bytes.as_ptr(), n, &mut copy),
                    "fmi2DeSerializeFMUstate",
                );
            }
        }
    });
    unsafe {
        check((api.free_fmu_state)(fmu.c, &mut state), "fmi2FreeFMUstate");
        check((api.free_fmu_state)(fmu.c, &mut copy), "fmi2FreeFMUstate");
    }
    drop(fmu);

    const INSTANCES: usize = 5_000;
    let (instance_best, instance_median) = time_per_op(15, INSTANCES, || {
        for _ in 0..INSTANCES {
            drop(black_box(Fmu::new(&api, &guid, &callbacks)));
        }
    });

    // One Model Exchange right-hand side (the four states of z, v, E_load,
    // E_int).
    let me = Fmu::of_type(&api, &guid, &callbacks, MODEL_EXCHANGE);
    me.initialize();
    let (rhs_best, rhs_median) = time_rhs::<4>(&api, &me, 25, 20_000);
    drop(me);

    let vehicle = if with_vehicle {
        vehicle_rows(&callbacks)
    } else {
        Vec::new()
    };
    let rows = [
        (
            "fmi2DoStep, 1 ms step (steady state)".to_owned(),
            step_best,
            step_median,
        ),
        (
            "whole 20-s run (instantiate .. 20000 steps .. free)".to_owned(),
            run_best,
            run_median,
        ),
        (
            "floor: bare 4x4 state map + energy quadratic form".to_owned(),
            floor_best,
            floor_median,
        ),
        ("fmi2GetFMUstate + fmi2SetFMUstate".to_owned(), state_best, state_median),
        (
            format!("serialize + deserialize ({size} bytes, with size query)"),
            serial_best,
            serial_median,
        ),
        (
            "fmi2Instantiate + fmi2FreeInstance".to_owned(),
            instance_best,
            instance_median,
        ),
        (
            "ME right-hand side (SetTime + SetContinuousStates + GetDerivatives)".to_owned(),
            rhs_best,
            rhs_median,
        ),
    ];
    let rows: Vec<_> = rows.into_iter().chain(vehicle).collect();
    let duration = |ns: f64| {
        if ns < 1e4 {
            format!("{ns:.1} ns")
        } else {
            format!("{:.1} us", ns / 1e3)
        }
    };
    println!();
    println!("{:<68} {:>12} {:>12}", "operation", "best", "median");
    for (what, best, median) in &rows {
        println!("{what:<68} {:>12} {:>12}", duration(*best), duration(*median));
    }
    println!();
    let ratio = step_best / floor_best;
    let verdict = if ratio <= 3.0 { "met" } else { "NOT met" };
    println!("fmi2DoStep / floor = {ratio:.2} (target at most 3): {verdict}");
}

/// How many fresh copies of the library `--extensions` times: the time of
/// a library's code depends on where its file's pages sit, by up to 20 % on
/// the shared machine (two byte-identical copies, run in turn, 3.0-3.3x and
/// 2.5-2.7x), so one file's ratio is one draw; docs/model-notes.md, Sect. 9.
const COPIES: usize = 4;
/// Pairs of runs on each copy, after a warm-up.
const ROUNDS_PER_COPY: usize = 4;

/// `-- --extensions`: whole 20-s runs at 1 ms with each extension case
/// against the default model, the two taken in turn (the machine's speed
/// drifts within seconds: a ratio of runs taken apart would show the drift),
/// [`ROUNDS_PER_COPY`] times on each of [`COPIES`] fresh copies of the
/// library: the best of each, the median of the ratios of a run to the one
/// before it, and the range of the copies' medians. `ONLY=<text>`: the cases
/// whose names contain it.
fn extensions() {
    let (path, origin, extracted) = library();
    let dir = std::env::temp_dir().join(format!("bench_dostep-copies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a directory for the copies");
    let apis: Vec<Api> = (0..COPIES)
        .map(|k| {
            let copy = dir.join(format!(
                "copy{k}-{}",
                path.file_name().expect("a file").to_string_lossy()
            ));
            std::fs::copy(&path, &copy).unwrap_or_else(|e| panic!("cannot copy {}: {e}", path.display()));
            Api::load(&copy)
        })
        .collect();
    // Loaded: the mappings outlive the files.
    let _ = std::fs::remove_dir_all(&dir);
    if let Some(extracted) = extracted {
        let _ = std::fs::remove_dir_all(extracted);
    }
    println!(
        "library: {} ({origin}), timed from {COPIES} fresh copies",
        path.display()
    );
    let (guid, _) = guid_and_p_avg();
    let callbacks = callbacks();
    let description = Description::of("modelDescription/modelDescription.xml");
    let whole_run = |api: &Api, values: &[(&str, f64)]| {
        let fmu = Fmu::new(api, &guid, &callbacks);
        for &(name, value) in values {
            let vr = description.vr(name);
            let integer = <ballscrew_ehsa::ExportedModel as Model>::variables()
                .iter()
                .any(|v| v.name == name && v.ty() == fmu_framework::Type::Integer);
            let status = if integer {
                unsafe { (api.set_integer)(fmu.c, &vr, 1, &(value as c_int)) }
            } else {
                unsafe { (api.set_real)(fmu.c, &vr, 1, &value) }
            };
            check(status, name);
        }
        fmu.initialize();
        fmu.run(0, STEPS);
    };
    // And the configurations the conformance suite runs, as the model declares them.
    let declared = <ballscrew_ehsa::ExportedModel as Model>::CONFIGURATIONS
        .iter()
        .map(|c| (format!("conformance '{}'", c.name), c.values));
    let cases = EXTENSION_CASES.iter().map(|&(name, values)| (name.to_owned(), values));
    let only = std::env::var("ONLY").unwrap_or_default();
    for (name, values) in cases.chain(declared).filter(|(name, _)| name.contains(only.as_str())) {
        let per_copy: Vec<Vec<(f64, f64)>> = apis
            .iter()
            .map(|api| interleaved(ROUNDS_PER_COPY, || whole_run(api, &[]), || whole_run(api, values)))
            .collect();
        let best = |t: fn(&(f64, f64)) -> f64| per_copy.iter().flatten().map(t).fold(f64::INFINITY, f64::min);
        let ratios = |pairs: &mut dyn Iterator<Item = &(f64, f64)>| median(pairs.map(|(off, on)| on / off).collect());
        let ratio = ratios(&mut per_copy.iter().flatten());
        let copies: Vec<f64> = per_copy.iter().map(|pairs| ratios(&mut pairs.iter())).collect();
        let (low, high) = copies
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &r| (l.min(r), h.max(r)));
        println!(
            "{name:<52} best {:>9.3} ms  {ratio:>6.2}x off (best {:.3} ms; copies {low:.2}-{high:.2}x)",
            best(|p| p.1) * 1e3,
            best(|p| p.0) * 1e3
        );
    }
}

/// The median of `values` (the upper one of an even count).
fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// The seconds of `a` and of `b`, run in turn `rounds` times (after one
/// warm-up each), as pairs.
fn interleaved(rounds: usize, mut a: impl FnMut(), mut b: impl FnMut()) -> Vec<(f64, f64)> {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        f();
        start.elapsed().as_secs_f64()
    };
    time(&mut a);
    time(&mut b);
    (0..rounds).map(|_| (time(&mut a), time(&mut b))).collect()
}
