//! The FMI 2.0 conformance suite, generic over the model: the standard's
//! state tables (Co-Simulation and Model Exchange), argument checks, bad values, zero heap allocations on the
//! step path, threads, the committed description, the fuzz regressions. It
//! runs on every FMU of the workspace, each in its own test binary (two
//! models' `fmi2*` symbols cannot share one), through the model's real
//! exported functions ([`fmu_framework::ffi::Api`]).
//!
//! A model joins with one file in `tests/`, holding one line:
//!
//! ```ignore
//! fmu_conformance::suite!(my_model_crate);
//! ```
//!
//! This crate is an importer, so it calls C functions: its `unsafe` is the
//! caller's side of the FFI, as any importer's.

pub mod alloc;
pub mod arguments;
pub mod configurations;
pub mod fmi3;
pub mod fuzz;
pub mod importer;
pub mod model_exchange;
pub mod no_alloc;
pub mod roles;
pub mod state_table;
pub mod state_table3;
pub mod threads;

pub use importer::{Fmu, Reached, Target};
pub use roles::Roles;

/// The generated files of a model.
pub mod description {
    use crate::Target;

    /// The committed modelDescription.xml of a model crate equals the generated
    /// one (`cargo fmu --write-generated` rewrites it), and the table passes the
    /// framework's checks (known units, dependencies on inputs, valid starts).
    pub fn committed_description_is_current<T: Target>() {
        fmu_framework::check_table::<T::M>().expect("the variable table is exportable");
        let path = std::path::Path::new(T::MANIFEST_DIR).join("modelDescription/modelDescription.xml");
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        let generated = fmu_framework::xml::model_description::<T::M>().expect("the description renders");
        assert!(
            committed == generated,
            "{} is stale or missing: run `cargo fmu --write-generated`",
            path.display()
        );
    }
}

/// Defines the whole suite as `#[test]`s for the model of crate `$krate`
/// (which invoked `export_fmi2!`), with the counting allocator the
/// allocation tests need.
#[macro_export]
macro_rules! suite {
    ($krate:ident) => {
        #[global_allocator]
        static ALLOCATOR: $crate::alloc::Counting = $crate::alloc::Counting;

        /// The model under test.
        struct Under;

        impl $crate::Target for Under {
            type M = $krate::__Fmi2Model;
            const API: ::fmu_framework::ffi::Api = $krate::fmi2::API;
            const API3: ::fmu_framework::ffi::Api3 = $krate::fmi3::API;
            const MANIFEST_DIR: &'static str = $krate::fmi2::MANIFEST_DIR;
        }

        $crate::suite_tests!(
            description::committed_description_is_current,
            state_table::every_call_in_every_reachable_state,
            state_table::the_table_lists_every_exported_function,
            state_table::calls_without_an_instance,
            state_table::free_instance_in_every_reachable_state,
            state_table::an_error_leads_to_the_error_state_from_every_state,
            state_table::no_call_returns_pending_or_fatal,
            state_table::unreachable_states_cannot_be_smuggled_in_by_a_serialized_state,
            state_table::setters_outside_the_conditions_are_refused_and_change_nothing,
            arguments::null_arrays_with_nonzero_lengths,
            arguments::unknown_value_references,
            arguments::wrong_types,
            arguments::causality_and_variability,
            arguments::values_out_of_range,
            arguments::communication_steps,
            arguments::no_set_fmu_state_prior_to_current_point_either_value,
            arguments::setup_experiment_arguments,
            arguments::fmu_state_arguments,
            arguments::status_kinds,
            arguments::null_and_foreign_instances,
            arguments::instantiate_arguments,
            arguments::capabilities_match_the_calls,
            configurations::declared_configurations_are_valid,
            configurations::fmu_states_resume_in_every_configuration,
            configurations::fmi3_fmu_states_resume_in_every_configuration,
            no_alloc::the_counter_counts,
            no_alloc::do_step_allocates_nothing,
            no_alloc::get_and_set_allocate_nothing,
            no_alloc::input_derivatives_allocate_nothing,
            no_alloc::directional_derivatives_allocate_nothing,
            no_alloc::fmu_state_in_place_allocates_nothing,
            threads::eight_threads_equal_eight_serial_runs,
            threads::concurrent_instantiation_and_free,
            model_exchange::instantiation_as_each_interface,
            model_exchange::every_call_in_every_reachable_me_state,
            model_exchange::bad_arguments_are_refused_and_change_nothing,
            model_exchange::derivatives_integrate_to_the_co_simulation_answer,
            model_exchange::jacobian_matches_finite_differences,
            model_exchange::fmu_states_round_trip_and_stay_in_their_interface,
            model_exchange::four_threads_equal_four_serial_integrations,
            no_alloc::model_exchange_calls_allocate_nothing,
            fmi3::fmi3_every_call_in_every_reachable_state,
            fmi3::fmi3_exports_every_function_of_the_header,
            fmi3::fmi3_committed_description_is_current,
            fmi3::fmi3_instantiation_and_bad_arguments,
            fmi3::fmi3_co_simulation_equals_fmi2,
            fmi3::fmi3_model_exchange_equals_fmi2,
            fmi3::fmi3_co_simulation_with_event_mode,
            fmi3::fmi3_calls_allocate_nothing,
            fmi3::fmi3_four_threads_equal_four_serial_runs,
            fuzz::fuzz_regressions,
            fuzz::fuzz_pseudo_random_inputs,
            fuzz::fuzz_sequences_in_every_configuration,
        );
    };
}

/// One `#[test]` per suite function, named after it.
#[doc(hidden)]
#[macro_export]
macro_rules! suite_tests {
    ($($module:ident :: $test:ident),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                $crate::$module::$test::<Under>();
            }
        )*
    };
}
