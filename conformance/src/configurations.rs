//! The configurations a model declares beside its defaults
//! ([`fmu_framework::Model::CONFIGURATIONS`], e.g. opt-in physics switched
//! on): each is a valid set of parameters that initializes, and the suite's
//! allocation, thread and FMU-state checks run in every one of them, the
//! defaults first ([`every`]).

use crate::importer::OK;
use crate::{Fmu, Target};
use fmu_framework::{Causality, Configuration, Model};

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

/// In every configuration: an FMU state taken, serialized and restored
/// (into the same instance and into a fresh one with the defaults) resumes
/// the run bit for bit, and an in-place update of a state equals a new one.
/// Bit for bit, as a master that rolls back and retries a step needs: what
/// a model derives again after a restore must be what the run had (e.g.
/// FullCarRide's kept step, whose exponential it computes again).
pub fn fmu_states_resume_in_every_configuration<T: Target>() {
    let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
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
