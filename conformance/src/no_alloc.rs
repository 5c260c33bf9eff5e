//! No heap allocation on the step path: with the counting allocator of the
//! suite's test binary, `fmi2DoStep`, `fmi2GetReal` of every output,
//! `fmi2SetReal` of the inputs, `fmi2SetRealInputDerivatives`,
//! `fmi2GetDirectionalDerivative`, `fmi2GetRealOutputDerivatives` and
//! in-place FMU state get/set make none after a warm-up: an FMU stepped a
//! million times a run must not touch the allocator in its inner loop.

use crate::alloc::allocations;
use crate::configurations::every;
use crate::importer::OK;
use crate::{Fmu, Roles, Target};
use fmu_framework::ffi::fmi2FMUstate;
use fmu_framework::{Configuration, capabilities};

pub fn the_counter_counts<T: Target>() {
    assert_eq!(allocations(|| drop(std::hint::black_box(vec![1u8; 10]))), 1);
    assert_eq!(allocations(|| {}), 0);
}

pub fn do_step_allocates_nothing<T: Target>() {
    for config in every::<T>() {
        do_step_allocates_nothing_in::<T>(config);
    }
}

fn do_step_allocates_nothing_in<T: Target>(config: &Configuration) {
    let name = config.name;
    let fmu = Fmu::<T>::ready_in(config);
    let api = fmu.api();
    fmu.run(100, 1e-3); // warm-up: what a model caches for 1 ms is built
    let t0 = fmu.time();
    let n = allocations(|| {
        for i in 0..10_000 {
            let t = t0 + i as f64 * 1e-3;
            let next = t0 + (i + 1) as f64 * 1e-3;
            assert_eq!(unsafe { (api.fmi2DoStep)(fmu.c, t, next - t, 1) }, OK);
        }
    });
    assert_eq!(n, 0, "{name}: allocations in 10,000 fmi2DoStep at 1 ms");
    // Alternating step sizes (after one of each as warm-up).
    let mut t = fmu.time();
    for h in [2.5e-3, 1e-3] {
        assert_eq!(unsafe { (api.fmi2DoStep)(fmu.c, t, h, 1) }, OK);
        t += h;
    }
    let n = allocations(|| {
        for i in 0..1_000 {
            let h = if i % 2 == 0 { 1e-3 } else { 2.5e-3 };
            assert_eq!(unsafe { (api.fmi2DoStep)(fmu.c, t, h, 1) }, OK);
            t += h;
        }
    });
    assert_eq!(n, 0, "{name}: allocations in 1,000 fmi2DoStep of alternating sizes");
}

pub fn get_and_set_allocate_nothing<T: Target>() {
    for config in every::<T>() {
        get_and_set_allocate_nothing_in::<T>(config);
    }
}

fn get_and_set_allocate_nothing_in<T: Target>(config: &Configuration) {
    let name = config.name;
    let roles = Roles::of::<T>();
    let fmu = Fmu::<T>::ready_in(config);
    let api = fmu.api();
    fmu.run(10, 1e-3);
    let vrs = &roles.outputs;
    let mut values = vec![0.0; vrs.len()];
    let out = values.as_mut_ptr();
    let get = || unsafe { (api.fmi2GetReal)(fmu.c, vrs.as_ptr(), vrs.len(), out) };
    assert_eq!(get(), OK); // warm-up
    let n = allocations(|| {
        for _ in 0..10_000 {
            assert_eq!(get(), OK);
        }
    });
    assert_eq!(
        n,
        0,
        "{name}: allocations in 10,000 fmi2GetReal of all {} outputs",
        vrs.len()
    );
    let inputs = &roles.inputs;
    let values: Vec<f64> = inputs.iter().map(|&vr| roles.other_value(vr)).collect();
    let n = allocations(|| {
        for _ in 0..10_000 {
            assert_eq!(
                unsafe { (api.fmi2SetReal)(fmu.c, inputs.as_ptr(), inputs.len(), values.as_ptr()) },
                OK
            );
        }
    });
    assert_eq!(
        n,
        0,
        "{name}: allocations in 10,000 fmi2SetReal of all {} inputs",
        inputs.len()
    );
    // A configuration may refuse output derivatives (and say so): the defaults give them.
    if capabilities::<T::M>().max_output_derivative_order > 0 && config.values.is_empty() {
        let n = allocations(|| {
            for _ in 0..10_000 {
                let mut d = 0.0;
                assert_eq!(
                    unsafe { (api.fmi2GetRealOutputDerivatives)(fmu.c, &roles.output, 1, &1, &mut d) },
                    OK
                );
            }
        });
        assert_eq!(n, 0, "allocations in 10,000 fmi2GetRealOutputDerivatives");
    }
}

pub fn input_derivatives_allocate_nothing<T: Target>() {
    let roles = Roles::of::<T>();
    let (Some(input), true) = (roles.continuous_input, capabilities::<T::M>().can_interpolate_inputs) else {
        return;
    };
    for config in every::<T>() {
        let fmu = Fmu::<T>::ready_in(config);
        let api = fmu.api();
        fmu.run(10, 1e-3);
        // Set and used by a step each time.
        let mut t = fmu.time();
        let n = allocations(|| {
            for i in 0..1_000 {
                let rate = 1e-3 * i as f64;
                assert_eq!(
                    unsafe { (api.fmi2SetRealInputDerivatives)(fmu.c, &input, 1, &1, &rate) },
                    OK
                );
                assert_eq!(unsafe { (api.fmi2DoStep)(fmu.c, t, 1e-3, 1) }, OK);
                t += 1e-3;
            }
        });
        assert_eq!(
            n, 0,
            "{}: allocations in 1,000 fmi2SetRealInputDerivatives + fmi2DoStep",
            config.name
        );
    }
}

pub fn directional_derivatives_allocate_nothing<T: Target>() {
    let roles = Roles::of::<T>();
    let (Some((unknown, known)), true) = (roles.dependency, Roles::provides_directional_derivative::<T>()) else {
        return;
    };
    // In every configuration: a model's opt-in physics may take another
    // path to its derivatives.
    for config in every::<T>() {
        let fmu = Fmu::<T>::ready_in(config);
        let api = fmu.api();
        fmu.run(10, 1e-3);
        let n = allocations(|| {
            for _ in 0..10_000 {
                let mut d = 0.0;
                assert_eq!(
                    unsafe { (api.fmi2GetDirectionalDerivative)(fmu.c, &unknown, 1, &known, 1, &1.0, &mut d) },
                    OK,
                    "{}: {:?}",
                    config.name,
                    fmu.log.last()
                );
            }
        });
        assert_eq!(
            n, 0,
            "{}: allocations in 10,000 fmi2GetDirectionalDerivative",
            config.name
        );
    }
}

pub fn fmu_state_in_place_allocates_nothing<T: Target>() {
    // An FMU state updated in place (fmi2GetFMUstate into a slot holding one
    // of ours) and restored: both copies of the model, in every configuration.
    for config in every::<T>() {
        fmu_state_in_place_allocates_nothing_in::<T>(config);
    }
}

fn fmu_state_in_place_allocates_nothing_in<T: Target>(config: &Configuration) {
    let fmu = Fmu::<T>::ready_in(config);
    let api = fmu.api();
    fmu.run(10, 1e-3);
    let mut s: fmi2FMUstate = fmu.state();
    // Warm-up: a model's derived data (caches) exists in both.
    assert_eq!(unsafe { (api.fmi2SetFMUstate)(fmu.c, s) }, OK);
    fmu.run(1, 1e-3);
    assert_eq!(unsafe { (api.fmi2GetFMUstate)(fmu.c, &mut s) }, OK);
    let n = allocations(|| {
        for _ in 0..1_000 {
            assert_eq!(unsafe { (api.fmi2GetFMUstate)(fmu.c, &mut s) }, OK);
            assert_eq!(unsafe { (api.fmi2SetFMUstate)(fmu.c, s) }, OK);
        }
    });
    assert_eq!(
        n, 0,
        "{}: allocations in 1,000 in-place fmi2GetFMUstate + fmi2SetFMUstate",
        config.name
    );
}

/// The Model Exchange inner loop (what an integrator calls per stage and per
/// step, the event indicators, and an event), after a warm-up, in every
/// configuration: no allocation.
pub fn model_exchange_calls_allocate_nothing<T: Target>() {
    use crate::model_exchange::{me_ready_in, states};
    if !capabilities::<T::M>().model_exchange {
        return;
    }
    let roles = crate::Roles::of::<T>();
    let inputs = [(roles.input, roles.other_value(roles.input))];
    for config in crate::configurations::every::<T>() {
        let fmu = me_ready_in::<T>(config, &inputs);
        let api = fmu.api();
        let mut x = states(&fmu);
        let n = x.len();
        let mut dx = vec![0.0; n];
        let mut z = vec![0.0; fmu_framework::event_indicators::<T::M>().len()];
        let pairs = fmu_framework::continuous_states::<T::M>();
        let (state, derivative) = pairs[0];
        // Where the model refuses derivatives (a configuration's physics),
        // they are not part of the loop: asked of another instance, since a
        // refusal leaves its instance in the Error state.
        let dd = capabilities::<T::M>().provides_directional_derivative && {
            let probe = me_ready_in::<T>(config, &inputs);
            let mut out = 0.0;
            let status =
                unsafe { (api.fmi2GetDirectionalDerivative)(probe.c, &derivative, 1, &state, 1, &1.0, &mut out) };
            status == OK
        };
        let mut info = fmu_framework::ffi::fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        };
        let mut stage = |i: usize| unsafe {
            let t = 0.01 + i as f64 * 1e-5;
            assert_eq!((api.fmi2SetTime)(fmu.c, t), OK, "{}: {:?}", config.name, fmu.log.last());
            assert_eq!((api.fmi2SetContinuousStates)(fmu.c, x.as_ptr(), n), OK);
            assert_eq!((api.fmi2GetDerivatives)(fmu.c, dx.as_mut_ptr(), n), OK);
            for (x, d) in x.iter_mut().zip(&dx) {
                *x += 1e-5 * d;
            }
            let (mut enter, mut terminate) = (0, 0);
            assert_eq!(
                (api.fmi2CompletedIntegratorStep)(fmu.c, 1, &mut enter, &mut terminate),
                OK
            );
            assert_eq!((api.fmi2GetEventIndicators)(fmu.c, z.as_mut_ptr(), z.len()), OK);
            assert_eq!((api.fmi2GetContinuousStates)(fmu.c, x.as_mut_ptr(), n), OK);
            if dd {
                let mut out = 0.0;
                assert_eq!(
                    (api.fmi2GetDirectionalDerivative)(fmu.c, &derivative, 1, &state, 1, &1.0, &mut out),
                    OK
                );
            }
            // An event where an indicator is positive (a regime's exit),
            // and every 100th stage regardless.
            if i.is_multiple_of(100) || z.iter().any(|&g| g > 0.0) {
                assert_eq!((api.fmi2EnterEventMode)(fmu.c), OK);
                assert_eq!((api.fmi2NewDiscreteStates)(fmu.c, &mut info), OK);
                assert_eq!((api.fmi2EnterContinuousTimeMode)(fmu.c), OK);
                assert_eq!((api.fmi2GetContinuousStates)(fmu.c, x.as_mut_ptr(), n), OK);
            }
        };
        stage(0); // warm-up
        let count = allocations(|| (1..10_000).for_each(&mut stage));
        assert_eq!(count, 0, "{}: allocations in 10,000 Model Exchange steps", config.name);
    }
}
