//! The configurations a model declares beside its defaults
//! ([`fmu_framework::Model::CONFIGURATIONS`], e.g. opt-in physics switched
//! on): each is a valid set of parameters that initializes, and the suite's
//! allocation, thread and FMU-state checks run in every one of them, the
//! defaults first ([`every`]).

use crate::fmi3::{Fmu3, Kind, update_discrete_states};
use crate::importer::{ERROR, OK};
use crate::{Fmu, Target};
use fmu_framework::{Causality, Configuration, Model, capabilities};

/// The defaults (no values set).
pub const DEFAULT: Configuration = Configuration {
    name: "default",
    values: &[],
};

/// The defaults, then each configuration the model declares.
pub fn every<T: Target>() -> impl Iterator<Item = &'static Configuration> {
    std::iter::once(&DEFAULT).chain(T::M::CONFIGURATIONS)
}

/// Each declared configuration names distinct parameters, changes them
/// from their starts, initializes and steps.
pub fn declared_configurations_are_valid<T: Target>() {
    let table = T::M::variables();
    let mut names: Vec<&str> = T::M::CONFIGURATIONS.iter().map(|c| c.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), T::M::CONFIGURATIONS.len(), "configuration names repeat");
    let defaults = Fmu::<T>::ready(&[]);
    for config in T::M::CONFIGURATIONS {
        assert!(config.name != DEFAULT.name && !config.values.is_empty(), "{config:?}");
        for (name, value) in config.values {
            let var = table.iter().find(|v| v.name == *name);
            let var = var.unwrap_or_else(|| panic!("{}: no variable {name}", config.name));
            assert_eq!(
                var.causality,
                Causality::Parameter,
                "{}: {name} is no parameter",
                config.name
            );
            assert!(
                defaults.get_all()[table.iter().position(|v| v.name == *name).unwrap()] != *value,
                "{}: {name} = {value} is its start value",
                config.name
            );
        }
        let fmu = Fmu::<T>::ready_in(config);
        fmu.run(100, 1e-3);
        assert!(fmu.get_all().iter().all(|x| x.is_finite()), "{}", config.name);
    }
}

/// Two runs resumed alike: every value equal bit for bit, as a master that
/// rolls back and retries a step needs. What a model derives again after a
/// restore must be what the run had (e.g. FullCarRide's kept step, whose
/// exponential it computes again). The FMI 2.0 and FMI 3.0 checks compare
/// with this one rule.
pub fn resumed_alike(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// In every configuration: an FMU state taken, serialized and restored
/// (into the same instance and into a fresh one with the defaults) resumes
/// the run ([`resumed_alike`]), and an in-place update of a state equals a
/// new one.
pub fn fmu_states_resume_in_every_configuration<T: Target>() {
    let close = resumed_alike;
    for config in every::<T>() {
        let fmu = Fmu::<T>::ready_in(config);
        let api = fmu.api();
        fmu.run(100, 1e-3);
        let saved = fmu.state();
        let bytes = fmu.serialize(saved);
        fmu.run(300, 1e-3);
        let ahead = fmu.get_all();
        let again = |how: &str, fmu: &Fmu<T>, state| {
            assert_eq!(unsafe { (api.fmi2SetFMUstate)(fmu.c, state) }, OK, "{}", config.name);
            fmu.run(300, 1e-3);
            let now = fmu.get_all();
            assert!(
                close(&now, &ahead),
                "{}: {how}: a restored state resumes otherwise: {now:?} vs {ahead:?}",
                config.name
            );
        };
        again("restored", &fmu, saved);
        let copy = fmu.deserialize(&bytes).expect("own state deserializes");
        again("deserialized", &fmu, copy);
        let fresh = Fmu::<T>::ready(&[]);
        let copy = fresh
            .deserialize(&bytes)
            .expect("a state deserializes into another instance");
        again("deserialized into another instance", &fresh, copy);
        // In place: `saved` updated to a later point, run past, restored:
        // the same instance, the same derived data, so bit for bit.
        let mut slot = saved;
        fmu.run(50, 1e-3);
        assert_eq!(unsafe { (api.fmi2GetFMUstate)(fmu.c, &mut slot) }, OK);
        assert_eq!(slot, saved, "{}: updated in place", config.name);
        let then = fmu.serialized_now();
        fmu.run(200, 1e-3);
        assert_eq!(unsafe { (api.fmi2SetFMUstate)(fmu.c, slot) }, OK);
        assert_eq!(fmu.serialized_now(), then, "{}: in-place state", config.name);
    }
}

/// FMI 3.0's FMU-state functions in every configuration, Co-Simulation and
/// (where the model offers it) Model Exchange, as
/// [`fmu_states_resume_in_every_configuration`] checks FMI 2.0's: a state
/// taken with fmi3GetFMUState, restored with fmi3SetFMUState, and
/// serialized and deserialized (into the same instance, and into a fresh
/// one, only instantiated, in the next configuration: the state carries
/// every parameter) resumes the run ([`resumed_alike`]); fmi3GetFMUState
/// into a state updates it in place, bit for bit. A configuration the
/// model refuses in Model Exchange (BallScrewEHSA's extensions are
/// Co-Simulation only) must be refused at fmi3ExitInitializationMode with
/// fmi3Error and a message naming Model Exchange; it has no state to resume.
pub fn fmi3_fmu_states_resume_in_every_configuration<T: Target>() {
    let configs: Vec<&Configuration> = every::<T>().collect();
    let mut me_resumed = 0;
    for (i, config) in configs.iter().enumerate() {
        let next = configs[(i + 1) % configs.len()];
        fmi3_resumes::<T>(Kind::CoSimulation, config, next);
        if capabilities::<T::M>().model_exchange && fmi3_resumes::<T>(Kind::ModelExchange, config, next) {
            me_resumed += 1;
        }
    }
    // The defaults always run in Model Exchange where it is offered.
    assert!(!capabilities::<T::M>().model_exchange || me_resumed > 0);
}

/// One instance of `kind` in `config`: run, a state taken, run on, the state
/// restored three ways, each resuming alike. False if Model Exchange
/// refused `config`.
fn fmi3_resumes<T: Target>(kind: Kind, config: &Configuration, next: &Configuration) -> bool {
    let h = 1e-3;
    let fmu = Fmu3::<T>::instantiate(kind);
    let api = fmu.api();
    fmu.configure(config);
    let what = format!("FMI 3.0 {kind:?} in {}", config.name);
    unsafe {
        assert_eq!(
            (api.fmi3EnterInitializationMode)(fmu.c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        match (api.fmi3ExitInitializationMode)(fmu.c) {
            OK => {}
            ERROR if kind == Kind::ModelExchange && config.name != DEFAULT.name => {
                let log = fmu.log.messages();
                assert!(
                    log.iter()
                        .any(|m| m.starts_with("fmi3ExitInitializationMode") && m.contains("Model Exchange")),
                    "{what}: refused without a message saying it is Model Exchange's limit: {log:?}"
                );
                return false;
            }
            other => panic!(
                "{what}: fmi3ExitInitializationMode returned {other}: {:?}",
                fmu.log.messages()
            ),
        }
    }
    // The run and the next time event an importer keeps beside the state.
    let mut event = None;
    if kind == Kind::ModelExchange {
        event = update_discrete_states(&fmu);
        assert_eq!(unsafe { (api.fmi3EnterContinuousTimeMode)(fmu.c) }, OK);
    }
    let run = |fmu: &Fmu3<T>, n: usize, event: Option<f64>| match kind {
        Kind::CoSimulation => {
            fmu.run(n, h);
            None
        }
        Kind::ModelExchange => fmu.integrate(n, h, event),
    };
    // Every value, and in Model Exchange the derivatives too.
    let values = |fmu: &Fmu3<T>| {
        let mut all = fmu.get_all();
        if kind == Kind::ModelExchange {
            all.extend(fmu.derivatives());
        }
        all
    };
    let at_saved = run(&fmu, 100, event);
    let saved = fmu.state();
    let bytes = fmu.serialize(saved);
    run(&fmu, 300, at_saved);
    let ahead = values(&fmu);
    let again = |how: &str, fmu: &Fmu3<T>, state| {
        let status = unsafe { (api.fmi3SetFMUState)(fmu.c, state) };
        assert_eq!(status, OK, "{what}: {how}: {:?}", fmu.log.messages());
        let event = run(fmu, 300, at_saved);
        let now = values(fmu);
        assert!(
            resumed_alike(&now, &ahead),
            "{what}: {how}: a restored state resumes otherwise: {now:?} vs {ahead:?}"
        );
        event
    };
    again("restored", &fmu, saved);
    let copy = fmu.deserialize(&bytes).expect("own state deserializes");
    event = again("deserialized", &fmu, copy);
    let fresh = Fmu3::<T>::instantiate(kind);
    fresh.configure(next);
    let copy = fresh
        .deserialize(&bytes)
        .unwrap_or_else(|_| panic!("{what}: deserializes into another instance: {:?}", fresh.log.messages()));
    again(
        &format!("deserialized into an instance instantiated in {}", next.name),
        &fresh,
        copy,
    );
    // In place: `saved` updated to a later point, run past, restored: the
    // same instance, the same derived data, so bit for bit.
    let mut slot = saved;
    event = run(&fmu, 50, event);
    assert_eq!(unsafe { (api.fmi3GetFMUState)(fmu.c, &mut slot) }, OK);
    assert_eq!(slot, saved, "{what}: updated in place");
    let then = fmu.serialized();
    run(&fmu, 200, event);
    assert_eq!(unsafe { (api.fmi3SetFMUState)(fmu.c, slot) }, OK);
    assert_eq!(fmu.serialized(), then, "{what}: in-place state");
    true
}
