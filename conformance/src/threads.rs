//! Eight instances stepped concurrently on eight threads give bit-identical
//! results to the same eight runs done one after the other: instances share
//! nothing mutable; in every configuration the model declares.

use crate::configurations::every;
use crate::importer::OK;
use crate::{Fmu, Roles, Target};
use fmu_framework::{Configuration, capabilities};
use std::sync::Barrier;

/// One run: a parameter, an input and step sizes that differ by `i`, with an
/// FMU-state rollback and a serialization round trip on the way. Returns
/// every value at the end, as bits, and the serialized final state.
fn run<T: Target>(i: usize, barrier: Option<&Barrier>, config: &Configuration) -> (Vec<u64>, Vec<u8>) {
    let roles = Roles::of::<T>();
    let fmu = Fmu::<T>::instantiate("thread");
    let api = fmu.api();
    fmu.configure(config);
    if i % 2 == 1 {
        assert_eq!(fmu.set_vr(roles.parameter, roles.other_value(roles.parameter)), OK);
    }
    assert_eq!(unsafe { (api.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { (api.fmi2EnterInitializationMode)(fmu.c) }, OK);
    assert_eq!(unsafe { (api.fmi2ExitInitializationMode)(fmu.c) }, OK);
    let h = [1e-3, 2e-3, 5e-4, 1e-3, 1e-2, 1e-3, 3e-3, 7e-4][i];
    let wait = || {
        if let Some(b) = barrier {
            b.wait();
        }
    };
    wait();
    let base = roles.other_value(roles.input);
    for block in 0..10 {
        // Inputs and their derivatives change between blocks.
        let value = base * (1.0 + 0.1 * ((block as f64 * 0.3 + i as f64).sin()).abs());
        assert_eq!(fmu.set_vr(roles.input, value), OK, "{:?}", fmu.log.messages());
        if let (Some(input), true) = (roles.continuous_input, capabilities::<T::M>().can_interpolate_inputs) {
            let rate = 0.1 * block as f64;
            assert_eq!(
                unsafe { (api.fmi2SetRealInputDerivatives)(fmu.c, &input, 1, &1, &rate) },
                OK
            );
        }
        fmu.run(100, h);
        if block == 4 {
            // Save, run on, roll back, run again: the same as without.
            let saved = fmu.state();
            let bytes = fmu.serialize(saved);
            fmu.run(50, h);
            let copy = fmu.deserialize(&bytes).expect("own state deserializes");
            assert_eq!(unsafe { (api.fmi2SetFMUstate)(fmu.c, copy) }, OK);
        }
        wait();
    }
    let values = fmu.get_all().into_iter().map(f64::to_bits).collect();
    (values, fmu.serialized_now())
}

/// In every configuration of the model.
pub fn eight_threads_equal_eight_serial_runs<T: Target>() {
    for config in every::<T>() {
        eight_threads_equal_eight_serial_runs_in::<T>(config);
    }
}

fn eight_threads_equal_eight_serial_runs_in<T: Target>(config: &Configuration) {
    let name = config.name;
    let serial: Vec<_> = (0..8).map(|i| run::<T>(i, None, config)).collect();
    let barrier = Barrier::new(8);
    let parallel: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|i| {
                scope.spawn({
                    let barrier = &barrier;
                    move || run::<T>(i, Some(barrier), config)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("no panic")).collect()
    });
    for (i, (s, p)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(s.0, p.0, "{name}: instance {i}: values differ");
        assert_eq!(s.1, p.1, "{name}: instance {i}: FMU states differ");
    }
    // And the eight runs are really different runs.
    for i in 1..8 {
        assert_ne!(serial[0].1, serial[i].1, "{name}");
    }
}

pub fn concurrent_instantiation_and_free<T: Target>() {
    // Instances made and freed on many threads at once, each stepping a
    // little, in each configuration in turn: no interference, no crash.
    let configs: Vec<_> = every::<T>().collect();
    std::thread::scope(|scope| {
        for thread in 0..8 {
            let configs = &configs;
            scope.spawn(move || {
                for i in 0..50 {
                    let fmu = Fmu::<T>::ready_in(configs[(thread + i) % configs.len()]);
                    fmu.run(5, 1e-3);
                    assert!(fmu.get_all().iter().all(|x| x.is_finite()));
                }
            });
        }
    });
}
