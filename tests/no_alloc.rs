//! No heap allocation per step: a counting global allocator (in this test
//! binary only) counts the allocations a thread makes while it calls the C
//! API, after a warm-up. fmi2DoStep, fmi2GetReal of every output and
//! fmi2SetReal of an input must make none: an FMU stepped a million times a
//! run must not touch the allocator in its inner loop.
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::ExportedModel;
use ballscrew_ehsa::fmi::ffi::exports::*;
use ballscrew_ehsa::fmi::ffi::fmi2FMUstate;
use ballscrew_ehsa::fmi::{Causality, Model};
use common::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations of the threads that switched counting on.
struct Counting;

thread_local! {
    static ON: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    // try_with: the allocator also runs while thread-locals are torn down.
    if ON.try_with(Cell::get).unwrap_or(false) {
        let _ = COUNT.try_with(|c| c.set(c.get() + 1));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|c| c.set(0));
    ON.with(|on| on.set(true));
    f();
    ON.with(|on| on.set(false));
    COUNT.with(Cell::get)
}

fn outputs() -> Vec<u32> {
    ExportedModel::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i as u32)
        .collect()
}

#[test]
fn the_counter_counts() {
    assert_eq!(allocations(|| drop(std::hint::black_box(vec![1u8; 10]))), 1);
    assert_eq!(allocations(|| {}), 0);
}

#[test]
fn do_step_allocates_nothing() {
    let fmu = Fmu::ready(&[]);
    fmu.run(100, 1e-3); // warm-up: the discretisation for 1 ms is cached
    let t0 = fmu.time();
    let n = allocations(|| {
        for i in 0..10_000 {
            let t = t0 + i as f64 * 1e-3;
            let next = t0 + (i + 1) as f64 * 1e-3;
            assert_eq!(unsafe { fmi2DoStep(fmu.c, t, next - t, 1) }, OK);
        }
    });
    assert_eq!(n, 0, "allocations in 10,000 fmi2DoStep at 1 ms");
    // Changing step sizes rebuild the discretisation: still on the stack.
    let t0 = fmu.time();
    let mut t = t0;
    let n = allocations(|| {
        for i in 0..1_000 {
            let h = if i % 2 == 0 { 1e-3 } else { 2.5e-3 };
            assert_eq!(unsafe { fmi2DoStep(fmu.c, t, h, 1) }, OK);
            t += h;
        }
    });
    assert_eq!(n, 0, "allocations in 1,000 fmi2DoStep of alternating sizes");
}

#[test]
fn get_and_set_real_allocate_nothing() {
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let vrs = outputs();
    let mut values = vec![0.0; vrs.len()];
    let out = values.as_mut_ptr();
    let get = || unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), out) };
    assert_eq!(get(), OK); // warm-up
    let n = allocations(|| {
        for _ in 0..10_000 {
            assert_eq!(get(), OK);
        }
    });
    assert_eq!(n, 0, "allocations in 10,000 fmi2GetReal of all {} outputs", vrs.len());
    let inputs = [vr("R_load"), vr("a_base")];
    let n = allocations(|| {
        for i in 0..10_000 {
            let values = [100.0 + i as f64, 0.1];
            assert_eq!(unsafe { fmi2SetReal(fmu.c, inputs.as_ptr(), 2, values.as_ptr()) }, OK);
        }
    });
    assert_eq!(n, 0, "allocations in 10,000 fmi2SetReal of two inputs");
    let n = allocations(|| {
        for _ in 0..10_000 {
            let mut d = 0.0;
            assert_eq!(
                unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("z"), 1, &1, &mut d) },
                OK
            );
        }
    });
    assert_eq!(n, 0, "allocations in 10,000 fmi2GetRealOutputDerivatives");
}

#[test]
fn fmu_state_in_place_allocates_nothing() {
    // An FMU state updated in place (fmi2GetFMUstate into a slot holding one
    // of ours) and restored: both copies of a model without heap data.
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let mut s: fmi2FMUstate = fmu.state();
    let n = allocations(|| {
        for _ in 0..1_000 {
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, OK);
            assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, OK);
        }
    });
    assert_eq!(n, 0, "allocations in 1,000 in-place fmi2GetFMUstate + fmi2SetFMUstate");
}

#[test]
fn what_allocates_by_design() {
    // For the record: serialization makes its byte vector, a new FMU state
    // its box. Counted, so that a change shows here.
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let s = fmu.state();
    let mut size = 0;
    let n = allocations(|| {
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, s, &mut size) }, OK);
    });
    assert!(n >= 1, "fmi2SerializedFMUstateSize serializes to measure: {n}");
    let n = allocations(|| {
        let mut fresh: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut fresh) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut fresh) }, OK);
    });
    assert!(
        (1..=2).contains(&n),
        "a new FMU state: its box (and the list's growth): {n}"
    );
}
