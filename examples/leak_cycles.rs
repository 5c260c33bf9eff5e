//! Leak and memory-error check of the C API, for valgrind:
//!
//! ```sh
//! cargo build --example leak_cycles
//! valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
//!     ./target/debug/examples/leak_cycles
//! ```
//!
//! 10,000 instantiate/initialize/step/free cycles (some with FMU states left
//! for fmi2FreeInstance, some through the Error state and fmi2Reset), and
//! 10,000 FMU-state get/set/serialize/deserialize/free cycles, all through
//! the exported functions with the tests' in-process importer
//! (tests/common). `cycles` on the command line overrides 10,000.
#![allow(unsafe_code)]

#[path = "../tests/common/mod.rs"]
mod common;

use ballscrew_ehsa::fmi2::*;
use ballscrew_ehsa::fmi::ffi::fmi2FMUstate;
use common::*;
use std::ptr;

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .map_or(10_000, |n| n.parse().expect("a number of cycles"));

    // Instances: made, used, freed.
    for i in 0..cycles {
        let fmu = Fmu::ready(&[("R_load", 10.0 + (i % 500) as f64)]);
        fmu.run(5, 1e-3);
        match i % 4 {
            // FMU states still held at fmi2FreeInstance: it frees them.
            0 => {
                let _ = (fmu.state(), fmu.state());
            }
            // Through the Error state (with its log message) and back.
            1 => {
                assert_eq!(fmu.set("m", -1.0), ERROR);
                assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
            }
            // Logging of every call on.
            2 => {
                let calls = c"logCalls";
                assert_eq!(
                    unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, [calls.as_ptr()].as_ptr()) },
                    OK
                );
                fmu.run(2, 1e-3);
            }
            _ => assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK),
        }
        drop(fmu); // fmi2FreeInstance
    }
    // Refused instantiations allocate and free their logger.
    for _ in 0..cycles / 10 {
        let log = Log::default();
        let functions = callbacks(&log);
        let c = unsafe { fmi2Instantiate(c"x".as_ptr(), 0, guid().as_ptr(), ptr::null(), &functions, 0, 0) };
        assert!(c.is_null());
    }

    // FMU states on one instance: taken, updated in place, restored,
    // serialized, deserialized (and corrupt ones refused), freed.
    let fmu = Fmu::ready(&[]);
    let mut bytes = Vec::new();
    for i in 0..cycles {
        fmu.run(1, 1e-3);
        let mut s = fmu.state();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, OK);
        bytes = fmu.serialize(s);
        let mut copy = fmu.deserialize(&bytes).expect("its own state");
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, copy) }, OK);
        if i % 16 == 0 {
            assert_eq!(fmu.deserialize(&bytes[..bytes.len() / 2]), Err(ERROR));
            assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
            assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, copy) }, OK);
        }
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut copy) }, OK);
        fmu.log.clear();
    }
    // A serialized state moves to other instances.
    for _ in 0..cycles / 10 {
        let other = Fmu::instantiate("other");
        let s: fmi2FMUstate = other.deserialize(&bytes).expect("same FMU");
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, s) }, OK);
        other.run(1, 1e-3);
    }
    println!("{cycles} cycles");
}
