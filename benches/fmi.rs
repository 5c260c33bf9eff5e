//! Criterion benchmarks of the C API, called in process as an importer calls
//! it: `cargo bench --bench fmi`. Target: a 1-ms fmi2DoStep at most 3 times
//! the floor, the bare 4x4 state map plus the energy quadratic form
//! (`floor` below; examples/bench_dostep.rs prints the ratio).
#![allow(unsafe_code)]

#[path = "../tests/common/mod.rs"]
mod common;
mod floor;

use ballscrew_ehsa::ExportedModel;
use ballscrew_ehsa::fmi::ffi::fmi2FMUstate;
use ballscrew_ehsa::fmi::{Causality, Model};
use ballscrew_ehsa::fmi2::*;
use common::*;
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::ptr;
use std::time::Duration;

fn do_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("fmi2DoStep");
    let (phi, gram) = black_box(floor::matrices());
    let (mut x, mut energy) = ([1e-2, 0.0, 0.0, 1.0], 0.0);
    group.bench_function("floor: bare 4x4 state map + energy quadratic form", |b| {
        b.iter(|| floor::bare_update(&phi, &gram, black_box(&mut x), &mut energy))
    });
    // One 1-ms step, the discretisation cached (as in any fixed-step run).
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let mut t = fmu.time();
    group.bench_function("1 ms step", |b| {
        b.iter(|| {
            let status = unsafe { fmi2DoStep(fmu.c, black_box(t), black_box(1e-3), 1) };
            t += 1e-3;
            status
        })
    });
    // The paper's headline run: 0-20 s at 1 ms on a fresh instance,
    // instantiation and initialization included, then the result read.
    group.sample_size(20);
    group.bench_function("20 s run at 1 ms (20,000 steps)", |b| {
        b.iter(|| {
            let fmu = Fmu::ready(&[]);
            for i in 0..20_000 {
                let t = i as f64 * 1e-3;
                let next = (i + 1) as f64 * 1e-3;
                unsafe { fmi2DoStep(fmu.c, t, next - t, 1) };
            }
            fmu.get("P_avg")
        })
    });
    group.finish();
}

fn get_set(c: &mut Criterion) {
    let mut group = c.benchmark_group("values");
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let outputs: Vec<u32> = ExportedModel::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i as u32)
        .collect();
    let mut values = vec![0.0; outputs.len()];
    group.bench_function("fmi2GetReal of all 18 outputs", |b| {
        b.iter(|| unsafe { fmi2GetReal(fmu.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) })
    });
    let r_load = vr("R_load");
    group.bench_function("fmi2SetReal of an input", |b| {
        b.iter(|| unsafe { fmi2SetReal(fmu.c, &r_load, 1, &black_box(490.0)) })
    });
    group.finish();
}

fn fmu_state(c: &mut Criterion) {
    let mut group = c.benchmark_group("FMU state");
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let mut s: fmi2FMUstate = fmu.state();
    group.bench_function("fmi2GetFMUstate (in place)", |b| {
        b.iter(|| unsafe { fmi2GetFMUstate(fmu.c, &mut s) })
    });
    group.bench_function("fmi2SetFMUstate", |b| b.iter(|| unsafe { fmi2SetFMUstate(fmu.c, s) }));
    group.bench_function("fmi2GetFMUstate + fmi2FreeFMUstate (new)", |b| {
        b.iter(|| unsafe {
            let mut fresh: fmi2FMUstate = ptr::null_mut();
            fmi2GetFMUstate(fmu.c, &mut fresh);
            fmi2FreeFMUstate(fmu.c, &mut fresh)
        })
    });
    group.bench_function("fmi2SerializedFMUstateSize + fmi2SerializeFMUstate", |b| {
        b.iter(|| fmu.serialize(s))
    });
    let bytes = fmu.serialize(s);
    group.bench_function("fmi2DeSerializeFMUstate + fmi2FreeFMUstate", |b| {
        b.iter(|| unsafe {
            let mut restored: fmi2FMUstate = ptr::null_mut();
            fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr().cast(), bytes.len(), &mut restored);
            fmi2FreeFMUstate(fmu.c, &mut restored)
        })
    });
    group.finish();
}

fn instances(c: &mut Criterion) {
    let mut group = c.benchmark_group("instances");
    let log = Log::default();
    let functions = callbacks(&log);
    let guid = guid();
    group.bench_function("fmi2Instantiate + fmi2FreeInstance", |b| {
        b.iter(|| unsafe {
            let c = fmi2Instantiate(c"bench".as_ptr(), 1, guid.as_ptr(), ptr::null(), &functions, 0, 0);
            fmi2FreeInstance(black_box(c));
        })
    });
    group.bench_function("instantiate, initialize, first 1-ms step, free", |b| {
        b.iter_batched(
            || (),
            |()| {
                let fmu = Fmu::ready(&[]);
                fmu.step(0.0, 1e-3)
            },
            BatchSize::SmallInput,
        )
    });
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

criterion_group! {
    name = benches;
    config = config();
    targets = do_step, get_set, fmu_state, instances
}
criterion_main!(benches);
