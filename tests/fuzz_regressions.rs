//! Replays the fuzz targets' inputs in a normal `cargo test`, through the very
//! decoding and checks the fuzzer ran (fuzz/harness.rs, included here and by
//! fuzz/fuzz_targets/*.rs): every file in fuzz/regressions/<target>/ (inputs
//! that once failed), and a fixed set of pseudo-random inputs so that the
//! harness itself is exercised on every run.
#![allow(unsafe_code)]

mod harness {
    include!("../fuzz/harness.rs");
}

use std::path::Path;

fn regressions(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/regressions")
        .join(target);
    let mut inputs: Vec<_> = std::fs::read_dir(&dir)
        .map(|entries| {
            entries
                .map(|e| e.expect("readable directory").path())
                .filter(|p| p.is_file())
                .map(|p| (p.display().to_string(), std::fs::read(&p).expect("readable input")))
                .collect()
        })
        .unwrap_or_default();
    inputs.sort();
    inputs
}

/// xorshift64*: the same inputs on every run.
fn pseudo_random_inputs(seed: u64, count: usize, max_len: usize) -> Vec<Vec<u8>> {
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

fn replay(target: &str, run: fn(&[u8])) {
    for (name, input) in regressions(target) {
        eprintln!("{target}: {name}");
        run(&input);
    }
}

#[test]
fn deserialize_state_regressions() {
    replay("deserialize_state", harness::deserialize_state);
}

#[test]
fn call_sequence_regressions() {
    replay("call_sequence", harness::call_sequence);
}

#[test]
fn deserialize_state_on_pseudo_random_inputs() {
    for input in pseudo_random_inputs(0x5eed_0001, 200, 96) {
        harness::deserialize_state(&input);
    }
}

#[test]
fn call_sequence_on_pseudo_random_inputs() {
    for input in pseudo_random_inputs(0x5eed_0002, 200, 400) {
        harness::call_sequence(&input);
    }
}

/// `FUZZ_INPUT=path cargo test --test fuzz_regressions one_input -- --ignored`
/// replays one file (an artifact of `cargo fuzz run`) outside the fuzzer.
#[test]
#[ignore = "replays the file named by FUZZ_INPUT"]
fn one_input() {
    let path = std::env::var("FUZZ_INPUT").expect("FUZZ_INPUT names an input file");
    let data = std::fs::read(&path).expect("readable input");
    if path.contains("deserialize_state") {
        harness::deserialize_state(&data);
    } else {
        harness::call_sequence(&data);
    }
}
