//! Load/unload leak cycles of packaged FMUs, as a simulation tool loads them:
//!
//! ```sh
//! dlopen_cycles [--cycles N] [--report-only] FMU...
//! ```
//!
//! For each `.fmu`: unzip it into a temporary folder, read its GUID,
//! `modelIdentifier` and variable table from modelDescription.xml, then run N
//! cycles (default 1000) of: `dlopen` the binary (`RTLD_NOW | RTLD_LOCAL`),
//! resolve its `fmi2*` functions, instantiate (Co-Simulation, a logger that
//! records every message), set up, initialize, 5 steps of 1 ms, read every Real
//! output and every Integer, then one of four endings in turn:
//!
//! - k % 4 == 0: two FMU states taken and left for `fmi2FreeInstance` to free;
//! - k % 4 == 1: a refused `fmi2SetReal` of a fixed parameter after
//!   initialization (`fmi2Error`, which must be logged), then `fmi2Reset`;
//! - k % 4 == 2: `fmi2SetDebugLogging` on with `logCalls`, 2 more steps;
//! - k % 4 == 3: twice get, size, serialize, deserialize, set, free both states;
//!
//! An FMI 3.0 FMU (fmiVersion="3.0", binaries/x86_64-linux) gets the same
//! cycles through its `fmi3*` functions: a Co-Simulation instance stepped and
//! read, its FMU states left for fmi3FreeInstance or serialized and restored,
//! and a Model Exchange instance as below.
//!
//! and, where the FMU offers Model Exchange, a second instance of that type in
//! each cycle: initialized, through Event Mode into Continuous-Time Mode, five
//! Euler steps over fmi2GetDerivatives, an event, an FMU state left for
//! fmi2FreeInstance;
//!
//! then `fmi2FreeInstance` and `dlclose`, and a look in /proc/self/maps whether
//! the binary was unmapped (reported, not failed: glibc keeps a library it may
//! not unload, e.g. one with live thread-local destructors).
//!
//! Two memory checks per FMU, both failing the run (exit code 1, reason on
//! stderr):
//!
//! - **Heap, exact.** The bytes in use in glibc's malloc (`mallinfo2`: the
//!   arenas' `uordblks` plus the mmapped chunks' `hblkhd`) after the last cycle
//!   may exceed those after the first cycle by at most [`HEAP_ALLOWANCE`] (the
//!   dynamic loader's own, constant bookkeeping). The FMU's Rust code
//!   allocates with the system malloc, as do glibc's dlopen and this program,
//!   so every byte a load leaves behind shows: over 1000 cycles any leak of
//!   5 B or more per cycle fails (malloc's smallest chunk is 32 B). And from
//!   10% of the cycles on (if that is cycle 2 or later, when the loader's
//!   one-off is done) the bytes in use must not grow at all, which catches a
//!   leak in as few as 11 cycles. The first
//!   cycle is the baseline as it makes the process's one-off allocations;
//!   this program keeps nothing from one cycle to the next. malloc's
//!   per-thread cache is switched off (`GLIBC_TUNABLES=
//!   glibc.malloc.tcache_count=0`, set by re-executing this program):
//!   `mallinfo2` counts chunks parked in the tcache as in use, which made the
//!   figure wander by tens of kB with the allocation pattern.
//! - **RSS.** VmRSS after the last cycle may exceed VmRSS after 10% of the
//!   cycles by at most [`RSS_SLACK_KB`]: catches what is not malloc's, such as
//!   mappings left behind.
//!
//! Under valgrind (detected by its preload library; or with `--report-only`)
//! both are printed but not enforced: valgrind replaces malloc and its RSS
//! holds its translations. Its own leak check (`--leak-check=full`) applies
//! there; build/valgrind_cycles.sh runs both.
//!
//! It measures glibc's malloc, `dlopen` and /proc: a program for Linux with
//! glibc. Built for another target (the cross-built test suites of
//! build/cross/test.sh build every binary of this crate) it only says so.
#![cfg_attr(not(all(target_os = "linux", target_env = "gnu")), allow(dead_code, unused_imports))]

use std::ffi::{CStr, CString};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Allowed growth of the heap in use (bytes) from the end of the first cycle
/// to the end of the last: glibc's own dlopen bookkeeping. Since 2.35 glibc
/// keeps a sorted table of the loaded objects for `_dl_find_object` (the
/// unwinder's lookup) in two copies, updated alternately and never shrunk:
/// the first dlopen of a process allocates one copy, the second the other,
/// then both are reused. Measured on glibc 2.36 (gdb: malloc from
/// `_dlfo_mappings_segment_allocate` in the second dlopen): 2320 B (a 2304 B
/// segment of 63 slots), once per process, and 0 B growth from the second
/// cycle on. 4 kB leaves room for a segment sized for ~110 loaded objects;
/// over 1000 cycles it hides no leak of a malloc chunk per cycle.
const HEAP_ALLOWANCE: usize = 4096;

/// Allowed VmRSS growth (kB) from 10% of the cycles to the end. glibc grows
/// and trims the heap's top in steps of `M_TOP_PAD` (128 kB by default) and
/// only gives memory back once `M_TRIM_THRESHOLD` (128 kB) is free at the
/// top, so the resident heap can sit up to about two such steps apart at two
/// points with the same bytes in use. Measured: +0 kB from 10% to the end of
/// 1000 cycles (+8 kB from cycle 1) for all three FMUs of the workspace.
/// The byte-exact heap check catches smaller leaks than this.
const RSS_SLACK_KB: i64 = 256;

const DEFAULT_CYCLES: usize = 1000;
const STEP: f64 = 1e-3;

/// The tunable that keeps freed chunks out of malloc's per-thread cache.
const NO_TCACHE: &str = "glibc.malloc.tcache_count=0";

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn main() -> ExitCode {
    eprintln!("dlopen_cycles: Linux with glibc only (dlopen, mallinfo2, /proc)");
    ExitCode::FAILURE
}

#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn main() -> ExitCode {
    let tunables = std::env::var("GLIBC_TUNABLES").unwrap_or_default();
    if !ffi::under_valgrind() && !tunables.split(':').any(|t| t == NO_TCACHE) {
        // glibc reads its tunables at startup only: run again with it set.
        use std::os::unix::process::CommandExt;
        let tunables = if tunables.is_empty() {
            NO_TCACHE.to_string()
        } else {
            format!("{tunables}:{NO_TCACHE}")
        };
        let exe = std::env::current_exe().unwrap_or_else(|_| "/proc/self/exe".into());
        let error = std::process::Command::new(exe)
            .args(std::env::args_os().skip(1))
            .env("GLIBC_TUNABLES", tunables)
            .exec();
        eprintln!("dlopen_cycles: cannot re-execute itself with {NO_TCACHE}: {error}");
        return ExitCode::FAILURE;
    }
    let mut args = std::env::args().skip(1);
    let mut cycles = DEFAULT_CYCLES;
    let mut report_only = ffi::under_valgrind();
    let mut fmus = Vec::new();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--cycles" => match args.next().and_then(|n| n.parse().ok()) {
                Some(n) if n > 0 => cycles = n,
                _ => return usage("--cycles takes a positive number"),
            },
            "--report-only" => report_only = true,
            "-h" | "--help" => return usage(""),
            _ if arg.starts_with('-') => return usage(&format!("unknown option {arg}")),
            _ => fmus.push(PathBuf::from(arg)),
        }
    }
    if fmus.is_empty() {
        return usage("no FMU given");
    }
    // Also allocates stdout's buffer before any baseline is taken.
    println!(
        "dlopen_cycles: {} FMU(s) x {cycles} cycles{}",
        fmus.len(),
        if report_only {
            " (memory checks reported only)"
        } else {
            ""
        }
    );
    let mut failed = 0;
    let mut worst = Growth::default();
    for fmu in &fmus {
        match check(fmu, cycles, report_only) {
            Ok(g) => {
                worst.heap = worst.heap.max(g.heap);
                worst.heap_after_tenth = worst.heap_after_tenth.max(g.heap_after_tenth);
                worst.rss_kb = worst.rss_kb.max(g.rss_kb);
            }
            Err(e) => {
                eprintln!("dlopen_cycles: {}: FAILED: {e}", fmu.display());
                failed += 1;
            }
        }
    }
    if failed > 0 {
        eprintln!("dlopen_cycles: {failed} of {} FMU(s) failed", fmus.len());
        return ExitCode::FAILURE;
    }
    // One line for scripts (build/valgrind_cycles.sh).
    println!(
        "dlopen_cycles: all {} FMU(s) passed: heap in use {:+} B from 10% to the end, {:+} B from cycle 1 \
         (allowed {HEAP_ALLOWANCE} B), VmRSS {:+} kB from 10% to the end (allowed {RSS_SLACK_KB} kB), at most",
        fmus.len(),
        worst.heap_after_tenth,
        worst.heap,
        worst.rss_kb
    );
    ExitCode::SUCCESS
}

/// Growth over the cycles of one FMU (or the largest over all).
#[derive(Default)]
struct Growth {
    /// Bytes in use, end minus end of cycle 1.
    heap: i64,
    /// Bytes in use, end minus 10% of the cycles.
    heap_after_tenth: i64,
    /// VmRSS, end minus 10% of the cycles.
    rss_kb: i64,
}

fn usage(problem: &str) -> ExitCode {
    if !problem.is_empty() {
        eprintln!("dlopen_cycles: {problem}");
    }
    eprintln!("usage: dlopen_cycles [--cycles N] [--report-only] FMU...");
    ExitCode::from(2)
}

/// A scalar variable of modelDescription.xml.
struct Variable {
    value_reference: u32,
    causality: String,
    variability: String,
    kind: String,
}

struct Description {
    guid: String,
    model_identifier: String,
    variables: Vec<Variable>,
    /// The number of continuous states, if it offers Model Exchange.
    model_exchange: Option<usize>,
    /// fmiVersion="3.0".
    fmi3: bool,
}

fn parse_description(xml: &str) -> Result<Description, String> {
    use quick_xml::XmlVersion;
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut guid, mut model_identifier, mut variables) = (None, None, Vec::new());
    let (mut model_exchange, mut states, mut fmi3) = (false, 0, false);
    loop {
        let (e, empty) = match reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))? {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::Eof => break,
            _ => continue,
        };
        let attribute = |name: &str| -> Result<Option<String>, String> {
            for a in e.attributes() {
                let a = a.map_err(|e| format!("modelDescription.xml: {e}"))?;
                if a.key.as_ref() == name {
                    let value = a.normalized_value(XmlVersion::Implicit1_0);
                    return Ok(Some(
                        value.map_err(|e| format!("modelDescription.xml: {e}"))?.into_owned(),
                    ));
                }
            }
            Ok(None)
        };
        match e.name().as_ref() {
            "fmiModelDescription" => {
                fmi3 = attribute("fmiVersion")?.as_deref() == Some("3.0");
                guid = if fmi3 {
                    attribute("instantiationToken")?
                } else {
                    attribute("guid")?
                };
            }
            // FMI 3.0 variables: the element is the type.
            kind @ ("Float64" | "Int32") if fmi3 => {
                let value_reference = attribute("valueReference")?
                    .and_then(|v| v.parse().ok())
                    .ok_or("a variable without a valid valueReference")?;
                if attribute("derivative")?.is_some() {
                    states += 1;
                }
                variables.push(Variable {
                    value_reference,
                    causality: attribute("causality")?.unwrap_or_else(|| "local".into()),
                    variability: attribute("variability")?.unwrap_or_else(|| "continuous".into()),
                    kind: if kind == "Float64" { "Real" } else { "Integer" }.to_string(),
                });
            }
            "CoSimulation" => model_identifier = attribute("modelIdentifier")?,
            "ModelExchange" => model_exchange = true,
            "ScalarVariable" if !empty => {
                let value_reference = attribute("valueReference")?
                    .and_then(|v| v.parse().ok())
                    .ok_or("a ScalarVariable without a valid valueReference")?;
                variables.push(Variable {
                    value_reference,
                    causality: attribute("causality")?.unwrap_or_else(|| "local".into()),
                    variability: attribute("variability")?.unwrap_or_else(|| "continuous".into()),
                    kind: String::new(),
                });
            }
            kind @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                if kind == "Real" && attribute("derivative")?.is_some() {
                    states += 1;
                }
                if let Some(v) = variables.last_mut().filter(|v| v.kind.is_empty()) {
                    v.kind = kind.to_string();
                }
            }
            _ => {}
        }
    }
    Ok(Description {
        guid: guid.ok_or("no guid in modelDescription.xml")?,
        model_identifier: model_identifier.ok_or("no <CoSimulation modelIdentifier=...> in modelDescription.xml")?,
        variables,
        model_exchange: model_exchange.then_some(states),
        fmi3,
    })
}

/// A folder removed when dropped.
struct TempDir(PathBuf);

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn unpack(fmu: &Path) -> Result<(TempDir, Description), String> {
    let stem = fmu.file_stem().and_then(|s| s.to_str()).unwrap_or("fmu");
    let dir = std::env::temp_dir().join(format!("dlopen_cycles-{}-{stem}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let dir = TempDir(dir);
    let file = fs::File::open(fmu).map_err(|e| e.to_string())?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("not a zip archive: {e}"))?;
    archive.extract(&dir.0).map_err(|e| format!("unzip: {e}"))?;
    let xml =
        fs::read_to_string(dir.0.join("modelDescription.xml")).map_err(|e| format!("modelDescription.xml: {e}"))?;
    Ok((dir, parse_description(&xml)?))
}

/// What every cycle passes and reads, made once per FMU.
struct Plan {
    binary: CString,
    guid: CString,
    resources: CString,
    real_outputs: Vec<u32>,
    integers: Vec<u32>,
    /// A Real parameter of variability fixed: refused after initialization.
    fixed_real: Option<u32>,
    /// The number of continuous states, if the FMU offers Model Exchange.
    model_exchange: Option<usize>,
    fmi3: bool,
}

fn plan(dir: &Path, description: &Description) -> Result<Plan, String> {
    let folder = if description.fmi3 { "x86_64-linux" } else { "linux64" };
    let binary = dir
        .join("binaries")
        .join(folder)
        .join(format!("{}.so", description.model_identifier));
    if !binary.is_file() {
        return Err(format!("no binaries/{folder}/{}.so", description.model_identifier));
    }
    let c = |s: String| CString::new(s).map_err(|_| "a NUL in a path or the GUID".to_string());
    let vrs = |keep: &dyn Fn(&Variable) -> bool| {
        description
            .variables
            .iter()
            .filter(|v| keep(v))
            .map(|v| v.value_reference)
            .collect::<Vec<_>>()
    };
    Ok(Plan {
        binary: c(binary.to_string_lossy().into_owned())?,
        guid: c(description.guid.clone())?,
        resources: c(format!("file://{}/resources", dir.display()))?,
        real_outputs: vrs(&|v| v.kind == "Real" && v.causality == "output"),
        integers: vrs(&|v| v.kind == "Integer"),
        fixed_real: vrs(&|v| v.kind == "Real" && v.causality == "parameter" && v.variability == "fixed")
            .first()
            .copied(),
        model_exchange: description.model_exchange,
        fmi3: description.fmi3,
    })
}

#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn check(fmu: &Path, cycles: usize, report_only: bool) -> Result<Growth, String> {
    let (dir, description) = unpack(fmu)?;
    let plan = plan(&dir.0, &description)?;
    let name = &description.model_identifier;
    let binary = plan.binary.to_string_lossy().into_owned();
    println!(
        "{name}: GUID {}, {} variables ({} Real outputs, {} Integers){}",
        description.guid,
        description.variables.len(),
        plan.real_outputs.len(),
        plan.integers.len(),
        if plan.fixed_real.is_none() {
            ", no fixed Real parameter: refused-SetReal cycles skip it"
        } else {
            ""
        }
    );
    let tenth = cycles.div_ceil(10);
    let (mut heap_first, mut heap_tenth, mut rss_first, mut rss_tenth) = (0, 0, 0, 0);
    let mut still_mapped = 0;
    for k in 0..cycles {
        cycle(&plan, k).map_err(|e| format!("cycle {}: {e}", k + 1))?;
        let mapped = mappings(&binary);
        if mapped > 0 {
            still_mapped += 1;
        }
        if k == 0 {
            heap_first = ffi::heap_in_use();
            rss_first = vm_rss_kb();
            println!(
                "{name}: after cycle 1: VmRSS {rss_first} kB, heap in use {heap_first} B, \
                 {mapped} mappings of the binary after dlclose"
            );
        }
        if k + 1 == tenth {
            (heap_tenth, rss_tenth) = (ffi::heap_in_use(), vm_rss_kb());
            println!("{name}: after cycle {tenth} (10%): VmRSS {rss_tenth} kB, heap in use {heap_tenth} B");
        }
    }
    let heap_last = ffi::heap_in_use();
    let rss_last = vm_rss_kb();
    let heap_growth = heap_last as i64 - heap_first as i64;
    let rss_growth = rss_last - rss_tenth;
    println!(
        "{name}: after cycle {cycles}: VmRSS {rss_last} kB ({rss_growth:+} kB since 10%, {:+} kB since cycle 1), \
         heap in use {heap_last} B ({heap_growth:+} B since cycle 1)",
        rss_last - rss_first
    );
    if still_mapped > 0 {
        println!(
            "{name}: NOTE: the binary was still mapped after dlclose in {still_mapped} of {cycles} cycles \
             (glibc kept it loaded, so those cycles did not reload it)"
        );
    } else {
        println!("{name}: the binary was unmapped after every dlclose");
    }
    let mut problems = Vec::new();
    if heap_growth > HEAP_ALLOWANCE as i64 {
        problems.push(format!(
            "heap in use grew by {heap_growth} B from cycle 1 to {cycles} (allowed {HEAP_ALLOWANCE} B): \
             {:.1} B per load/unload cycle from cycle {tenth} on",
            (heap_last as f64 - heap_tenth as f64) / (cycles - tenth).max(1) as f64
        ));
    }
    // glibc's one-off is made by the second load: from then on not a byte.
    let heap_after_tenth = heap_last as i64 - heap_tenth as i64;
    if tenth >= 2 && heap_after_tenth > 0 {
        problems.push(format!(
            "heap in use grew by {heap_after_tenth} B from cycle {tenth} to {cycles} (allowed 0 B): \
             {:.1} B per load/unload cycle",
            heap_after_tenth as f64 / (cycles - tenth) as f64
        ));
    }
    if rss_growth > RSS_SLACK_KB {
        problems.push(format!(
            "VmRSS grew by {rss_growth} kB from cycle {tenth} to {cycles} (allowed {RSS_SLACK_KB} kB)"
        ));
    }
    let growth = Growth {
        heap: heap_growth,
        heap_after_tenth,
        rss_kb: rss_growth,
    };
    if problems.is_empty() {
        println!("{name}: OK");
        Ok(growth)
    } else if report_only {
        println!("{name}: (not enforced: report only) {}", problems.join("; "));
        Ok(growth)
    } else {
        Err(problems.join("; "))
    }
}

/// One load/use/unload cycle; `k` picks the ending.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn cycle(plan: &Plan, k: usize) -> Result<(), String> {
    use ffi::{ERROR, OK};
    if plan.fmi3 {
        return fmi3::cycle(plan, k);
    }
    let library = ffi::Library::open(&plan.binary)?;
    if let Some(nx) = plan.model_exchange {
        model_exchange_cycle(&library, plan, nx)?;
    }
    let fmu = library.instantiate(c"dlopen_cycles", &plan.guid, &plan.resources, 1)?;
    let expect = |call: &str, status: i32| -> Result<(), String> {
        if status == OK {
            Ok(())
        } else {
            Err(format!("{call} returned {status}; log: {:?}", fmu.log_messages()))
        }
    };
    expect("fmi2SetupExperiment", fmu.setup_experiment())?;
    expect("fmi2EnterInitializationMode", fmu.enter_initialization_mode())?;
    expect("fmi2ExitInitializationMode", fmu.exit_initialization_mode())?;
    let mut t = 0.0;
    let mut steps = |n: usize| -> Result<(), String> {
        for _ in 0..n {
            expect("fmi2DoStep", fmu.do_step(t, STEP))?;
            t += STEP;
        }
        Ok(())
    };
    steps(5)?;
    let mut reals = vec![0.0; plan.real_outputs.len()];
    expect("fmi2GetReal", fmu.get_real(&plan.real_outputs, &mut reals))?;
    if let Some(i) = reals.iter().position(|v| !v.is_finite()) {
        return Err(format!("output vr {} is {}", plan.real_outputs[i], reals[i]));
    }
    let mut integers = vec![0; plan.integers.len()];
    expect("fmi2GetInteger", fmu.get_integer(&plan.integers, &mut integers))?;
    match k % 4 {
        0 => {
            let (a, b) = (fmu.get_state(), fmu.get_state());
            expect("fmi2GetFMUstate", a.as_ref().err().copied().unwrap_or(OK))?;
            expect("fmi2GetFMUstate", b.as_ref().err().copied().unwrap_or(OK))?;
            // Left for fmi2FreeInstance to free.
        }
        1 => {
            if let Some(vr) = plan.fixed_real {
                let mut value = [0.0];
                expect("fmi2GetReal", fmu.get_real(&[vr], &mut value))?;
                let status = fmu.set_real(&[vr], &value);
                if status != ERROR {
                    return Err(format!(
                        "fmi2SetReal of fixed parameter vr {vr} after init returned {status}"
                    ));
                }
                if !fmu.logged(ERROR) {
                    return Err(format!(
                        "the refused fmi2SetReal of vr {vr} logged no fmi2Error message"
                    ));
                }
            }
            expect("fmi2Reset", fmu.reset())?;
        }
        2 => {
            expect("fmi2SetDebugLogging", fmu.set_debug_logging(c"logCalls"))?;
            let before = fmu.log_len();
            steps(2)?;
            if fmu.log_len() == before {
                return Err("logCalls on, yet 2 steps logged nothing".into());
            }
        }
        _ => {
            for _ in 0..2 {
                let state = fmu.get_state().map_err(|s| format!("fmi2GetFMUstate returned {s}"))?;
                let mut size = 0;
                expect("fmi2SerializedFMUstateSize", fmu.serialized_size(&state, &mut size))?;
                let mut bytes = vec![0u8; size];
                expect("fmi2SerializeFMUstate", fmu.serialize(&state, &mut bytes))?;
                let copy = fmu
                    .deserialize(&bytes)
                    .map_err(|s| format!("fmi2DeSerializeFMUstate returned {s}"))?;
                expect("fmi2SetFMUstate", fmu.set_state(&copy))?;
                expect("fmi2FreeFMUstate", fmu.free_state(state))?;
                expect("fmi2FreeFMUstate", fmu.free_state(copy))?;
            }
        }
    }
    drop(fmu); // fmi2FreeInstance
    library.close()
}

/// A Model Exchange instance's part of a cycle, with `nx` states.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn model_exchange_cycle(library: &ffi::Library, plan: &Plan, nx: usize) -> Result<(), String> {
    use ffi::OK;
    let fmu = library.instantiate(c"dlopen_cycles_me", &plan.guid, &plan.resources, 0)?;
    let expect = |call: &str, status: i32| -> Result<(), String> {
        if status == OK {
            Ok(())
        } else {
            Err(format!("{call} returned {status}; log: {:?}", fmu.log_messages()))
        }
    };
    expect("fmi2SetupExperiment", fmu.setup_experiment())?;
    expect("fmi2EnterInitializationMode", fmu.enter_initialization_mode())?;
    expect("fmi2ExitInitializationMode", fmu.exit_initialization_mode())?;
    expect("fmi2NewDiscreteStates", fmu.new_discrete_states())?;
    expect("fmi2EnterContinuousTimeMode", fmu.enter_continuous_time_mode())?;
    let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
    expect("fmi2GetContinuousStates", fmu.continuous_states(&mut x))?;
    for i in 1..=5 {
        expect("fmi2GetDerivatives", fmu.derivatives(&mut dx))?;
        for (x, d) in x.iter_mut().zip(&dx) {
            *x += STEP * d;
        }
        expect("fmi2SetTime", fmu.set_time(i as f64 * STEP))?;
        expect("fmi2SetContinuousStates", fmu.set_continuous_states(&x))?;
    }
    expect("fmi2EnterEventMode", fmu.enter_event_mode())?;
    expect("fmi2NewDiscreteStates", fmu.new_discrete_states())?;
    let state = fmu.get_state();
    expect("fmi2GetFMUstate", state.as_ref().err().copied().unwrap_or(OK))?;
    drop(fmu); // fmi2FreeInstance, the state with it
    Ok(())
}

/// The FMI 3.0 cycles, through the `fmi3*` functions (non-variadic logger,
/// C `bool` flags).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
mod fmi3 {
    use super::{Plan, STEP};
    use fmu_framework::ffi::*;
    use std::cell::RefCell;
    use std::ffi::{CStr, c_void};
    use std::ptr;

    const OK: fmi3Status = 0;

    #[derive(Default)]
    struct Log(RefCell<Vec<String>>);

    unsafe extern "C" fn record(env: fmi3InstanceEnvironment, _: fmi3Status, _: fmi3String, message: fmi3String) {
        if env.is_null() || message.is_null() {
            return;
        }
        // SAFETY: the environment is this cycle's live Log; FMI passes a
        // NUL-terminated message.
        let (log, text) = unsafe { (&*(env as *const Log), CStr::from_ptr(message)) };
        if let Ok(mut entries) = log.0.try_borrow_mut() {
            entries.push(text.to_string_lossy().into_owned());
        }
    }

    /// `dlsym` of one function, as the standard's type `F`.
    ///
    /// # Safety
    /// `F` must be the C type of the symbol; `handle` a live handle.
    unsafe fn symbol<F: Copy>(handle: *mut c_void, name: &CStr) -> Result<F, String> {
        // SAFETY: a live handle and a NUL-terminated name.
        let f = unsafe { libc::dlsym(handle, name.as_ptr()) };
        if f.is_null() {
            return Err(format!("the binary exports no {}", name.to_string_lossy()));
        }
        // SAFETY: the caller's promise; non-null.
        Ok(unsafe { std::mem::transmute_copy::<*mut c_void, F>(&f) })
    }

    pub fn cycle(plan: &Plan, k: usize) -> Result<(), String> {
        // SAFETY: a NUL-terminated path; loading runs the binary's initializers.
        let handle = unsafe { libc::dlopen(plan.binary.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err("dlopen failed".into());
        }
        // SAFETY: a live handle; the instances and the log live only inside.
        let result = unsafe { use_library(handle, plan, k) };
        // SAFETY: a live handle, closed once; no pointer of it is kept.
        if unsafe { libc::dlclose(handle) } != 0 {
            return Err("dlclose failed".into());
        }
        result
    }

    /// # Safety
    /// `handle` is a live handle of an FMU binary of this framework.
    unsafe fn use_library(handle: *mut c_void, plan: &Plan, k: usize) -> Result<(), String> {
        // SAFETY (the whole body): each symbol is resolved with the type the
        // standard gives it (checked against fmi3FunctionTypes.h by the
        // suite); every array passed holds as many elements as its length.
        unsafe {
            let cs: fmi3InstantiateCoSimulationTYPE = symbol(handle, c"fmi3InstantiateCoSimulation")?;
            let me: fmi3InstantiateModelExchangeTYPE = symbol(handle, c"fmi3InstantiateModelExchange")?;
            let free: fmi3FreeInstanceTYPE = symbol(handle, c"fmi3FreeInstance")?;
            let enter: fmi3EnterInitializationModeTYPE = symbol(handle, c"fmi3EnterInitializationMode")?;
            let exit: fmi3ExitInitializationModeTYPE = symbol(handle, c"fmi3ExitInitializationMode")?;
            let do_step: fmi3DoStepTYPE = symbol(handle, c"fmi3DoStep")?;
            let get: fmi3GetFloat64TYPE = symbol(handle, c"fmi3GetFloat64")?;
            let get_state: fmi3GetFMUStateTYPE = symbol(handle, c"fmi3GetFMUState")?;
            let set_state: fmi3SetFMUStateTYPE = symbol(handle, c"fmi3SetFMUState")?;
            let free_state: fmi3FreeFMUStateTYPE = symbol(handle, c"fmi3FreeFMUState")?;
            let size_of: fmi3SerializedFMUStateSizeTYPE = symbol(handle, c"fmi3SerializedFMUStateSize")?;
            let serialize: fmi3SerializeFMUStateTYPE = symbol(handle, c"fmi3SerializeFMUState")?;
            let deserialize: fmi3DeserializeFMUStateTYPE = symbol(handle, c"fmi3DeserializeFMUState")?;
            let log = Box::new(Log::default());
            let env = &*log as *const Log as *mut c_void;
            let check = |call: &str, status: fmi3Status| {
                if status == OK {
                    Ok(())
                } else {
                    Err(format!("{call} returned {status}; log: {:?}", log.0.borrow()))
                }
            };
            let c = cs(
                c"dlopen_cycles".as_ptr(),
                plan.guid.as_ptr(),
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
            );
            if c.is_null() {
                return Err(format!("fmi3InstantiateCoSimulation failed; log: {:?}", log.0.borrow()));
            }
            let run = || -> Result<(), String> {
                check("fmi3EnterInitializationMode", enter(c, false, 0.0, 0.0, false, 0.0))?;
                check("fmi3ExitInitializationMode", exit(c))?;
                for i in 0..5 {
                    let (mut event, mut stop, mut early, mut last) = (false, false, false, 0.0);
                    let t = i as f64 * STEP;
                    check(
                        "fmi3DoStep",
                        do_step(c, t, STEP, true, &mut event, &mut stop, &mut early, &mut last),
                    )?;
                }
                let outputs = &plan.real_outputs;
                let mut values = vec![0.0; outputs.len()];
                check(
                    "fmi3GetFloat64",
                    get(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr(), values.len()),
                )?;
                if let Some(x) = values.iter().find(|x| !x.is_finite()) {
                    return Err(format!("an output is {x}"));
                }
                let mut s: fmi3FMUState = ptr::null_mut();
                check("fmi3GetFMUState", get_state(c, &mut s))?;
                if k % 2 == 1 {
                    let mut size = 0;
                    check("fmi3SerializedFMUStateSize", size_of(c, s, &mut size))?;
                    let mut bytes = vec![0u8; size];
                    check("fmi3SerializeFMUState", serialize(c, s, bytes.as_mut_ptr(), size))?;
                    let mut copy: fmi3FMUState = ptr::null_mut();
                    check(
                        "fmi3DeserializeFMUState",
                        deserialize(c, bytes.as_ptr(), size, &mut copy),
                    )?;
                    check("fmi3SetFMUState", set_state(c, copy))?;
                    check("fmi3FreeFMUState", free_state(c, &mut copy))?;
                    check("fmi3FreeFMUState", free_state(c, &mut s))?;
                }
                // k even: the state is left for fmi3FreeInstance.
                Ok(())
            };
            let result = run();
            free(c);
            result?;
            let Some(nx) = plan.model_exchange else {
                return Ok(());
            };
            let update: fmi3UpdateDiscreteStatesTYPE = symbol(handle, c"fmi3UpdateDiscreteStates")?;
            let continuous: fmi3EnterContinuousTimeModeTYPE = symbol(handle, c"fmi3EnterContinuousTimeMode")?;
            let set_time: fmi3SetTimeTYPE = symbol(handle, c"fmi3SetTime")?;
            let set_x: fmi3SetContinuousStatesTYPE = symbol(handle, c"fmi3SetContinuousStates")?;
            let get_x: fmi3GetContinuousStatesTYPE = symbol(handle, c"fmi3GetContinuousStates")?;
            let get_dx: fmi3GetContinuousStateDerivativesTYPE = symbol(handle, c"fmi3GetContinuousStateDerivatives")?;
            let c = me(
                c"dlopen_cycles_me".as_ptr(),
                plan.guid.as_ptr(),
                ptr::null(),
                false,
                false,
                env,
                Some(record),
            );
            if c.is_null() {
                return Err(format!(
                    "fmi3InstantiateModelExchange failed; log: {:?}",
                    log.0.borrow()
                ));
            }
            let run = || -> Result<(), String> {
                check("fmi3EnterInitializationMode", enter(c, false, 0.0, 0.0, false, 0.0))?;
                check("fmi3ExitInitializationMode", exit(c))?;
                let (mut a, mut b, mut d, mut e, mut f, mut t) = (false, false, false, false, false, 0.0);
                check(
                    "fmi3UpdateDiscreteStates",
                    update(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t),
                )?;
                check("fmi3EnterContinuousTimeMode", continuous(c))?;
                let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
                check("fmi3GetContinuousStates", get_x(c, x.as_mut_ptr(), nx))?;
                for i in 1..=5 {
                    check("fmi3GetContinuousStateDerivatives", get_dx(c, dx.as_mut_ptr(), nx))?;
                    for (x, d) in x.iter_mut().zip(&dx) {
                        *x += STEP * d;
                    }
                    check("fmi3SetTime", set_time(c, i as f64 * STEP))?;
                    check("fmi3SetContinuousStates", set_x(c, x.as_ptr(), nx))?;
                }
                let mut s: fmi3FMUState = ptr::null_mut();
                check("fmi3GetFMUState", get_state(c, &mut s)) // left for fmi3FreeInstance
            };
            let result = run();
            free(c);
            drop(log);
            result
        }
    }
}

/// The lines of /proc/self/maps that map `path`.
fn mappings(path: &str) -> usize {
    fs::read_to_string("/proc/self/maps").map_or(0, |maps| maps.lines().filter(|l| l.ends_with(path)).count())
}

fn vm_rss_kb() -> i64 {
    fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmRSS:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        })
        .unwrap_or(-1)
}

/// The importer's side of the C API: every `unsafe` of this program.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
mod ffi {
    use super::CStr;
    use fmu_framework::ffi::*;
    use libc::{c_char, c_void};
    use std::cell::RefCell;
    use std::marker::PhantomData;
    use std::ptr;

    pub const OK: fmi2Status = 0;
    pub const ERROR: fmi2Status = 3;

    /// Bytes in use in glibc's malloc: arenas plus mmapped chunks.
    pub fn heap_in_use() -> usize {
        // SAFETY: mallinfo2 has no preconditions; it reads malloc's statistics.
        let info = unsafe { libc::mallinfo2() };
        info.uordblks + info.hblkhd
    }

    /// Whether valgrind's preload library is in this process.
    pub fn under_valgrind() -> bool {
        std::env::var("LD_PRELOAD").is_ok_and(|p| p.contains("vgpreload"))
    }

    macro_rules! api {
        ($($name:ident: $ty:ident),* $(,)?) => {
            /// The functions this program calls, resolved in one loaded binary.
            #[allow(non_snake_case)]
            struct Api { $($name: $ty,)* }

            impl Api {
                /// SAFETY: `handle` is a live handle from dlopen.
                unsafe fn resolve(handle: *mut c_void) -> Result<Self, String> {
                    Ok(Self { $($name: {
                        let name = concat!(stringify!($name), "\0");
                        // SAFETY: a live handle and a NUL-terminated name.
                        let f = unsafe { libc::dlsym(handle, name.as_ptr().cast()) };
                        if f.is_null() {
                            return Err(format!("the binary exports no {}", stringify!($name)));
                        }
                        // SAFETY: FMI 2.0 defines the symbol with this type
                        // (the framework's aliases, checked against the
                        // standard's headers); non-null.
                        unsafe { std::mem::transmute::<*mut c_void, $ty>(f) }
                    },)* })
                }
            }
        };
    }

    api! {
        fmi2Instantiate: fmi2InstantiateTYPE,
        fmi2FreeInstance: fmi2FreeInstanceTYPE,
        fmi2SetupExperiment: fmi2SetupExperimentTYPE,
        fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
        fmi2Reset: fmi2ResetTYPE,
        fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
        fmi2DoStep: fmi2DoStepTYPE,
        fmi2GetReal: fmi2GetRealTYPE,
        fmi2GetInteger: fmi2GetIntegerTYPE,
        fmi2SetReal: fmi2SetRealTYPE,
        fmi2GetFMUstate: fmi2GetFMUstateTYPE,
        fmi2SetFMUstate: fmi2SetFMUstateTYPE,
        fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
        fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
        fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
        fmi2EnterEventMode: fmi2EnterEventModeTYPE,
        fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
        fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
        fmi2SetTime: fmi2SetTimeTYPE,
        fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
        fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
        fmi2GetDerivatives: fmi2GetDerivativesTYPE,
    }

    fn dlerror() -> String {
        // SAFETY: dlerror returns NULL or a NUL-terminated message valid until
        // the next dl* call of this thread; copied at once.
        let e = unsafe { libc::dlerror() };
        if e.is_null() {
            "unknown error".into()
        } else {
            // SAFETY: see above.
            unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
        }
    }

    /// A loaded FMU binary; its functions are valid while this lives.
    pub struct Library {
        handle: *mut c_void,
        api: Api,
    }

    impl Library {
        pub fn open(path: &CStr) -> Result<Self, String> {
            // SAFETY: a NUL-terminated path. Loading runs the binary's
            // initializers: trusting the FMU is what importing it means.
            let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
            if handle.is_null() {
                return Err(format!("dlopen: {}", dlerror()));
            }
            // SAFETY: a live handle.
            match unsafe { Api::resolve(handle) } {
                Ok(api) => Ok(Self { handle, api }),
                Err(e) => {
                    // SAFETY: a live handle, closed once; nothing of it is kept.
                    unsafe { libc::dlclose(handle) };
                    Err(e)
                }
            }
        }

        /// dlclose. Every instance borrows the library, so all are freed.
        pub fn close(self) -> Result<(), String> {
            let handle = self.handle;
            std::mem::forget(self);
            // SAFETY: a live handle, closed once (Drop is skipped); no
            // function pointer of it outlives `self`.
            if unsafe { libc::dlclose(handle) } != 0 {
                return Err(format!("dlclose: {}", dlerror()));
            }
            Ok(())
        }

        /// fmi2Instantiate as `fmu_type` (0 Model Exchange, 1 Co-Simulation), logging off.
        pub fn instantiate(
            &self,
            name: &CStr,
            guid: &CStr,
            resources: &CStr,
            fmu_type: fmi2Type,
        ) -> Result<Instance<'_>, String> {
            let log = Box::new(Log::default());
            // Boxed and kept until fmi2FreeInstance: an FMU may keep the pointer.
            let functions = Box::new(fmi2CallbackFunctions {
                logger: Some(logger()),
                allocateMemory: Some(libc::calloc),
                freeMemory: Some(libc::free),
                stepFinished: None,
                componentEnvironment: ptr::from_ref::<Log>(&log) as *mut c_void,
            });
            // SAFETY: NUL-terminated strings and callbacks that outlive the
            // instance: the struct and the environment (the log) are boxed,
            // owned by the instance and dropped only after fmi2FreeInstance.
            let c = unsafe {
                (self.api.fmi2Instantiate)(
                    name.as_ptr(),
                    fmu_type,
                    guid.as_ptr(),
                    resources.as_ptr(),
                    &*functions,
                    0,
                    0,
                )
            };
            if c.is_null() {
                return Err(format!("fmi2Instantiate failed; log: {:?}", log.messages()));
            }
            Ok(Instance {
                c,
                api: &self.api,
                log,
                _functions: functions,
            })
        }
    }

    impl Drop for Library {
        fn drop(&mut self) {
            // SAFETY: a live handle, closed once; an error path's drop.
            unsafe { libc::dlclose(self.handle) };
        }
    }

    /// What the logger saw: (status, category, message).
    #[derive(Default)]
    struct Log {
        entries: RefCell<Vec<(fmi2Status, String, String)>>,
    }

    impl Log {
        fn messages(&self) -> Vec<String> {
            let entries = self.entries.borrow();
            entries.iter().map(|(s, c, m)| format!("[{s} {c}] {m}")).collect()
        }
    }

    /// The logger, declared with one variadic argument: the one the format
    /// "%s" reads (the framework passes every message so). Any other format is
    /// recorded as it is, its arguments unread: formatting C varargs needs
    /// the unstable `c_variadic`.
    unsafe extern "C" fn record(
        env: fmi2ComponentEnvironment,
        _name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        first: fmi2String,
    ) {
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: FMI passes NUL-terminated strings.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let format = text(format);
        let message = if format == "%s" { text(first) } else { format };
        if env.is_null() {
            return;
        }
        // SAFETY: the environment of every instance is its live boxed Log.
        let log = unsafe { &*(env as *const Log) };
        if let Ok(mut entries) = log.entries.try_borrow_mut() {
            entries.push((status, text(category), message));
        }
    }

    fn logger() -> unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {
        type Exact =
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
        // SAFETY: on x86-64 and AArch64 Linux a variadic call reaches a
        // function declared with its fixed and first variadic argument as
        // ordinary parameters intact; `record` reads the sixth only when the
        // format says it was passed.
        unsafe { std::mem::transmute::<Exact, _>(record as Exact) }
    }

    /// An FMU instance, freed (fmi2FreeInstance) when dropped.
    pub struct Instance<'lib> {
        c: fmi2Component,
        api: &'lib Api,
        log: Box<Log>,
        _functions: Box<fmi2CallbackFunctions>,
    }

    /// An FMU state of an instance; freed by `free_state` or, left, by
    /// fmi2FreeInstance.
    pub struct State<'i>(fmi2FMUstate, PhantomData<&'i ()>);

    // SAFETY (all methods below): `self.c` is a live instance of the loaded
    // binary `self.api` came from (the borrow keeps it loaded); every pointer
    // passed points to as many valid elements as the length passed with it,
    // and states passed are this instance's, not yet freed (`State` is tied
    // to the instance and consumed by `free_state`).
    impl<'lib> Instance<'lib> {
        pub fn setup_experiment(&self) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, 0, 0.0) }
        }

        pub fn enter_initialization_mode(&self) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }
        }

        pub fn exit_initialization_mode(&self) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2ExitInitializationMode)(self.c) }
        }

        pub fn enter_event_mode(&self) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2EnterEventMode)(self.c) }
        }

        pub fn new_discrete_states(&self) -> fmi2Status {
            let mut info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: 0,
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: 0,
                nextEventTimeDefined: 0,
                nextEventTime: 0.0,
            };
            // SAFETY: see the impl; a writable fmi2EventInfo.
            unsafe { (self.api.fmi2NewDiscreteStates)(self.c, &mut info) }
        }

        pub fn enter_continuous_time_mode(&self) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2EnterContinuousTimeMode)(self.c) }
        }

        pub fn set_time(&self, t: f64) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SetTime)(self.c, t) }
        }

        pub fn set_continuous_states(&self, x: &[f64]) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
        }

        pub fn continuous_states(&self, x: &mut [f64]) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2GetContinuousStates)(self.c, x.as_mut_ptr(), x.len()) }
        }

        pub fn derivatives(&self, dx: &mut [f64]) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2GetDerivatives)(self.c, dx.as_mut_ptr(), dx.len()) }
        }

        pub fn reset(&self) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2Reset)(self.c) }
        }

        pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2DoStep)(self.c, t, h, 1) }
        }

        pub fn set_debug_logging(&self, category: &CStr) -> fmi2Status {
            let categories = [category.as_ptr()];
            // SAFETY: see the impl; one NUL-terminated category.
            unsafe { (self.api.fmi2SetDebugLogging)(self.c, 1, 1, categories.as_ptr()) }
        }

        pub fn get_real(&self, vr: &[u32], values: &mut [f64]) -> fmi2Status {
            assert_eq!(vr.len(), values.len());
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2GetReal)(self.c, vr.as_ptr(), vr.len(), values.as_mut_ptr()) }
        }

        pub fn get_integer(&self, vr: &[u32], values: &mut [i32]) -> fmi2Status {
            assert_eq!(vr.len(), values.len());
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2GetInteger)(self.c, vr.as_ptr(), vr.len(), values.as_mut_ptr()) }
        }

        pub fn set_real(&self, vr: &[u32], values: &[f64]) -> fmi2Status {
            assert_eq!(vr.len(), values.len());
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SetReal)(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) }
        }

        pub fn get_state(&self) -> Result<State<'_>, fmi2Status> {
            let mut s = ptr::null_mut();
            // SAFETY: see the impl; a NULL state asks for a new one.
            match unsafe { (self.api.fmi2GetFMUstate)(self.c, &mut s) } {
                OK if !s.is_null() => Ok(State(s, PhantomData)),
                OK => Err(ERROR),
                status => Err(status),
            }
        }

        pub fn set_state(&self, state: &State) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SetFMUstate)(self.c, state.0) }
        }

        pub fn free_state(&self, state: State) -> fmi2Status {
            let mut s = state.0;
            // SAFETY: see the impl; the state is consumed.
            unsafe { (self.api.fmi2FreeFMUstate)(self.c, &mut s) }
        }

        pub fn serialized_size(&self, state: &State, size: &mut usize) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, state.0, size) }
        }

        pub fn serialize(&self, state: &State, bytes: &mut [u8]) -> fmi2Status {
            // SAFETY: see the impl.
            unsafe { (self.api.fmi2SerializeFMUstate)(self.c, state.0, bytes.as_mut_ptr().cast(), bytes.len()) }
        }

        pub fn deserialize(&self, bytes: &[u8]) -> Result<State<'_>, fmi2Status> {
            let mut s = ptr::null_mut();
            // SAFETY: see the impl; a NULL state asks for a new one.
            match unsafe { (self.api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) } {
                OK if !s.is_null() => Ok(State(s, PhantomData)),
                OK => Err(ERROR),
                status => Err(status),
            }
        }

        pub fn log_messages(&self) -> Vec<String> {
            self.log.messages()
        }

        pub fn log_len(&self) -> usize {
            self.log.entries.borrow().len()
        }

        /// Whether a message with `status` was logged.
        pub fn logged(&self, status: fmi2Status) -> bool {
            self.log.entries.borrow().iter().any(|e| e.0 == status)
        }
    }

    impl Drop for Instance<'_> {
        fn drop(&mut self) {
            // SAFETY: see the impl; freed once, and the log it may still call
            // is dropped only after this returns.
            unsafe { (self.api.fmi2FreeInstance)(self.c) }
        }
    }
}
