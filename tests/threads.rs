//! Eight instances stepped concurrently on eight threads give bit-identical
//! results to the same eight runs done one after the other: instances share
//! nothing mutable (the GUID is computed once, behind a OnceLock).
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::fmi::ffi::exports::*;
use common::*;
use std::sync::Barrier;

/// One run: parameters, inputs and step sizes that differ by `i`, with an
/// FMU-state rollback and a serialization round trip on the way. Returns
/// every value at the end, as bits, and the serialized final state.
fn run(i: usize, barrier: Option<&Barrier>) -> (Vec<u64>, Vec<u8>) {
    let masses = [24.0, 16.0, 200.0, 50.0, 24.0, 80.0, 120.0, 300.0];
    let springs = [73320.0, 10795.0, 10795.0, 40000.0, 73320.0, 20000.0, 30000.0, 10795.0];
    let fmu = Fmu::ready(&[
        ("m", masses[i]),
        ("k", springs[i]),
        ("f", 1.0 + i as f64 * 0.7),
        ("R_load", 10.0 + 60.0 * i as f64),
        ("z0", 1e-3 * i as f64),
    ]);
    let h = [1e-3, 2e-3, 5e-4, 1e-3, 1e-2, 1e-3, 3e-3, 7e-4][i];
    let wait = || {
        if let Some(b) = barrier {
            b.wait();
        }
    };
    wait();
    for block in 0..10 {
        // Inputs and their derivatives change between blocks.
        assert_eq!(fmu.set("a_base", (block as f64 * 0.3 + i as f64).sin()), OK);
        let rate = 0.1 * block as f64;
        assert_eq!(
            unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("a_base"), 1, &1, &rate) },
            OK
        );
        fmu.run(100, h);
        if block == 4 {
            // Save, run on, roll back, run again: the same as without.
            let saved = fmu.state();
            let bytes = fmu.serialize(saved);
            fmu.run(50, h);
            let copy = fmu.deserialize(&bytes).expect("own state deserializes");
            assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, copy) }, OK);
        }
        wait();
    }
    let values = fmu.get_all().into_iter().map(f64::to_bits).collect();
    (values, fmu.serialized_now())
}

#[test]
fn eight_threads_equal_eight_serial_runs() {
    let serial: Vec<_> = (0..8).map(|i| run(i, None)).collect();
    let barrier = Barrier::new(8);
    let parallel: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|i| {
                scope.spawn({
                    let barrier = &barrier;
                    move || run(i, Some(barrier))
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("no panic")).collect()
    });
    for (i, (s, p)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(s.0, p.0, "instance {i}: values differ");
        assert_eq!(s.1, p.1, "instance {i}: FMU states differ");
    }
    // And the eight runs are really different runs.
    for i in 1..8 {
        assert_ne!(serial[0].0, serial[i].0);
    }
}

#[test]
fn concurrent_instantiation_and_free() {
    // Instances made and freed on many threads at once, each stepping a
    // little: no interference, no crash.
    std::thread::scope(|scope| {
        for t in 0..8 {
            scope.spawn(move || {
                for n in 0..50 {
                    let fmu = Fmu::ready(&[("R_load", 10.0 + (t * 50 + n) as f64)]);
                    fmu.run(5, 1e-3);
                    assert!(fmu.get("E_load") > 0.0);
                }
            });
        }
    });
}
